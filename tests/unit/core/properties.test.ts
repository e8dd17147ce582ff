// Property tests with fast-check over random keyframes, options and parameters.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcLengthBetween, arcLengthPath, bezier, buildSampleTable, catmullRom, checkProfile, customProfile, hermite,
  keyframeTiming, parabolicEase, polyline, sineEase, uniform, type Curve,
} from 'arcpace';
import { referenceLength } from '../../reference.js';

const coord = fc.double({ min: -1000, max: 1000, noNaN: true, noDefaultInfinity: true });
const point2 = fc.tuple(coord, coord);
const points = (min: number, max: number) => fc.array(point2, { minLength: min, maxLength: max });
const options = fc.record({
  ends: fc.constantFrom('duplicate' as const, 'reflect' as const),
  closed: fc.boolean(),
  alpha: fc.constantFrom(0, 0.5, 1),
});
const unit = fc.double({ min: 0, max: 1, noNaN: true });

function curves(): fc.Arbitrary<Curve> {
  return fc.oneof(
    fc.tuple(points(2, 12), options).map(([p, o]) => catmullRom(p, o)),
    points(2, 10).chain((p) => fc.array(point2, { minLength: p.length, maxLength: p.length }).map((m) => hermite(p, m))),
    fc.integer({ min: 1, max: 4 }).chain((k) => points(3 * k + 1, 3 * k + 1)).map((p) => bezier(p)),
    points(2, 10).map((p) => polyline(p)),
  );
}

describe('sample tables', () => {
  it('are non-decreasing in arc length and normalized, from 0 to 1', () => {
    fc.assert(fc.property(curves(), fc.integer({ min: 1, max: 20 }), fc.boolean(), (curve, n, ends) => {
      const table = buildSampleTable(curve, { samplesPerSegment: n, segmentEnds: ends });
      expect(table.normalized[0]).toBe(0);
      expect(table.normalized[table.rows - 1]).toBe(1);
      for (let r = 1; r < table.rows; r++) {
        expect(table.arcLength[r]).toBeGreaterThanOrEqual(table.arcLength[r - 1]!);
        expect(table.normalized[r]).toBeGreaterThanOrEqual(table.normalized[r - 1]!);
      }
    }));
  });
});

describe('curves', () => {
  it('Catmull-Rom passes through every keyframe', () => {
    fc.assert(fc.property(points(2, 12), options, (p, o) => {
      const curve = catmullRom(p, o);
      for (let k = 0; k < curve.segmentCount; k++) {
        expect(curve.point(k, 0)).toEqual(p[k]);
        expect(curve.point(k, 1)).toEqual(p[(k + 1) % p.length]);
      }
    }));
  });

  it('derivative matches a central finite difference', () => {
    fc.assert(fc.property(curves(), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (curve, t) => {
      const h = 1e-6;
      for (let k = 0; k < curve.segmentCount; k++) {
        const d = curve.derivative(k, t);
        const a = curve.point(k, t - h), b = curve.point(k, t + h);
        const scale = 1 + Math.hypot(...d);
        for (let i = 0; i < curve.dimension; i++) expect(Math.abs(d[i]! - (b[i]! - a[i]!) / (2 * h)) / scale).toBeLessThan(1e-4);
      }
    }));
  });

  it('a straight line\'s length is exact, by every method', () => {
    fc.assert(fc.property(point2, point2, fc.integer({ min: 2, max: 8 }), (a, b, n) => {
      const keys = Array.from({ length: n }, (_, i) => [a[0] + ((b[0] - a[0]) * i) / (n - 1), a[1] + ((b[1] - a[1]) * i) / (n - 1)]);
      const exact = Math.hypot(b[0] - a[0], b[1] - a[1]);
      for (const method of ['lerp', 'spline', 'exact'] as const) {
        expect(Math.abs(arcLengthPath(polyline(keys), { method }).length - exact)).toBeLessThanOrEqual(1e-12 * (1 + exact));
      }
      // Evenly spaced keyframes on a line make uniform Catmull-Rom a straight, evenly paced line too.
      expect(Math.abs(arcLengthPath(catmullRom(keys, { ends: 'reflect' })).length - exact)).toBeLessThanOrEqual(1e-10 * (1 + exact));
    }));
  });
});

describe('arc-length paths', () => {
  it('pointAt(0) and pointAt(1) are the end keyframes', () => {
    fc.assert(fc.property(points(2, 12), options, fc.constantFrom('lerp' as const, 'spline' as const, 'exact' as const), (p, o, method) => {
      const path = arcLengthPath(catmullRom(p, o), { method, samplesPerSegment: 8 });
      expect(path.pointAt(0)).toEqual(p[0]);
      expect(path.pointAt(1)).toEqual(o.closed ? p[0] : p[p.length - 1]);
      expect(path.pointAt(1 + 2 ** -52)).toEqual(path.pointAt(1));
    }));
  });

  it('exact lengths agree with a brute-force reference to 1e-10 relative', () => {
    fc.assert(fc.property(curves(), (curve) => {
      let ref = 0;
      for (let k = 0; k < curve.segmentCount; k++) ref += referenceLength(curve, k);
      const exact = arcLengthPath(curve).length;
      expect(Math.abs(exact - ref)).toBeLessThanOrEqual(1e-10 * ref + 1e-12);
      expect(Math.abs(arcLengthBetween(curve) - ref)).toBeLessThanOrEqual(1e-10 * ref + 1e-12);
    }), { numRuns: 60 });
  });

  it('paramAt inverts arc length', () => {
    fc.assert(fc.property(curves(), unit, (curve, s) => {
      const path = arcLengthPath(curve);
      // A curve with no length has no arc-length parameter to invert (the degenerate sweep covers it).
      fc.pre(path.length > 1e-9);
      const { segment, t } = path.paramAt(s);
      let before = 0;
      for (let k = 0; k < segment; k++) before += referenceLength(curve, k);
      const reached = (before + referenceLength(curve, segment, 0, t)) / path.length;
      expect(Math.abs(reached - s)).toBeLessThan(1e-9);
      expect(Math.abs(path.sAt(segment, t) - s)).toBeLessThan(1e-10);
    }), { numRuns: 60 });
  });

  it('no finite input yields NaN', () => {
    fc.assert(fc.property(curves(), fc.double({ noNaN: true }), fc.constantFrom('lerp' as const, 'spline' as const, 'exact' as const), (curve, s, method) => {
      const path = arcLengthPath(curve, { method, samplesPerSegment: 4 });
      expect(path.pointAt(s).every(Number.isFinite)).toBe(true);
      expect(path.tangentAt(s).every(Number.isFinite)).toBe(true);
      const p = path.paramAt(s);
      expect(Number.isFinite(p.t) && Number.isInteger(p.segment)).toBe(true);
    }));
  });
});

describe('speed profiles', () => {
  const ease = fc.tuple(unit, unit).map(([a, b]) => (a <= b ? [a, b] : [b, a]) as [number, number]);
  const handles = fc.array(unit, { minLength: 0, maxLength: 8 }).map((inner) => {
    // Handles at least 1e-3 apart: closer ones are a jump in all but name, which checkProfile rightly reports.
    const ts = inner.map((x) => Math.round(x * 1000) / 1000).filter((x, i, all) => x > 0 && x < 1 && all.indexOf(x) === i).sort((a, b) => a - b);
    const ss = ts.map((_, i) => (i + 1) / (ts.length + 1));
    return [{ t: 0, s: 0 }, ...ts.map((t, i) => ({ t, s: ss[i]! })), { t: 1, s: 1 }];
  });

  it('each satisfies its own contract: monotonic, continuous, normalized, velocity = d(distance)/dt', () => {
    fc.assert(fc.property(ease, handles, (e, h) => {
      const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]));
      const times = [0, 0.2, 0.7, 1];
      for (const profile of [uniform(), parabolicEase(...e), sineEase(...e), customProfile(h), keyframeTiming(path, times)]) {
        const check = checkProfile(profile);
        expect(check.problems).toEqual([]);
        expect(check.monotonic && check.continuous && check.normalized).toBe(true);
        for (const t of [0.13, 0.5, 0.77]) {
          const dh = 1e-6;
          const fd = (profile.distance(t + dh) - profile.distance(t - dh)) / (2 * dh);
          expect(Math.abs(profile.velocity(t) - fd)).toBeLessThan(1e-3 * (1 + Math.abs(fd)));
        }
      }
    }), { numRuns: 40 });
  });
});
