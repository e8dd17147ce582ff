// Bad input gets a clear error naming the argument, index and value; degenerate input gets a defined,
// finite result. One case per line of the contract.
import { describe, expect, it } from 'vitest';
import {
  arcLengthBetween, updateArcLengthPath, arcLengthPath, bezier, buildSampleTable, catmullRom, customProfile, graph, hermite, keyframeTiming, locate, motion,
  parabolicEase, pointAtLerp, polyline, sampleTableFromRows, segmentWise, sineEase, uniform,
} from 'arcpace';

const good = [[0, 0], [1, 1], [2, 0]];

describe('bad input is refused when the curve or table is built', () => {
  it.each([
    ['fewer than 2 points', () => catmullRom([[1, 2]]), RangeError, /points needs at least 2 points, got 1/],
    ['no points at all', () => polyline([]), RangeError, /at least 2 points, got 0/],
    ['not an array', () => catmullRom('abc' as never), TypeError, /points must be an array of points, got "abc"/],
    ['a point that is not an array', () => catmullRom([[0, 0], 5 as never]), TypeError, /points\[1\] must be an array of numbers, got 5/],
    ['mismatched dimensions', () => catmullRom([[0, 0], [1, 1, 1]]), RangeError, /points\[1\] has 3 coordinates, expected 2/],
    ['NaN coordinate', () => catmullRom([[0, 0], [1, NaN]]), RangeError, /points\[1\]\[1\] must be a finite number, got NaN/],
    ['Infinity coordinate', () => hermite([[0, Infinity], [1, 1]], [[1, 0], [1, 0]]), RangeError, /points\[0\]\[1\] must be a finite number, got Infinity/],
    ['a string coordinate', () => polyline([[0, 0], [1, '2' as never]]), TypeError, /points\[1\]\[1\] must be a number, got "2"/],
    ['wrong Bézier count', () => bezier([[0, 0], [1, 1], [2, 2], [3, 3], [4, 4]]), RangeError, /3k \+ 1 .* got 5/],
    ['wrong closed Bézier count', () => bezier([[0, 0], [1, 1], [2, 2], [3, 3]], { closed: true }), RangeError, /3k .* got 4/],
    ['wrong tangent count', () => hermite(good, [[1, 0]]), RangeError, /one tangent per point \(3\), got 1/],
    ['NaN tangent', () => hermite(good, [[1, 0], [0, NaN], [1, 0]]), RangeError, /tangents\[1\]\[1\] must be a finite number, got NaN/],
    ['bad ends', () => catmullRom(good, { ends: 'mirror' as never }), RangeError, /options.ends must be 'duplicate' or 'reflect', got "mirror"/],
    ['bad alpha', () => catmullRom(good, { alpha: 2 }), RangeError, /options.alpha must be from 0 to 1, got 2/],
    ['samplesPerSegment 0', () => buildSampleTable(polyline(good), { samplesPerSegment: 0 }), RangeError, /samplesPerSegment must be an integer from 1 to 65536, got 0/],
    ['samplesPerSegment 2.5', () => buildSampleTable(polyline(good), { samplesPerSegment: 2.5 }), RangeError, /got 2.5/],
    ['samplesPerSegment absurd', () => arcLengthPath(polyline(good), { samplesPerSegment: 1e9 }), RangeError, /got 1000000000/],
    ['too many rows in all', () => buildSampleTable(polyline(Array.from({ length: 2001 }, (_, i) => [i, 0])), { samplesPerSegment: 65536 }), RangeError, /more than the 16777216 a table may hold/],
    ['bad method', () => arcLengthPath(polyline(good), { method: 'fast' as never }), RangeError, /options.method must be 'lerp', 'spline' or 'exact', got "fast"/],
    ['not a curve', () => arcLengthPath({} as never), TypeError, /curve must be a Curve/],
    ['graph with x1 ≤ x0', () => graph(Math.cos, 1, 1, 4), RangeError, /x1 must be greater than x0/],
    ['graph of a function that fails', () => graph((x) => 1 / (x - 1), 0, 2, 4), RangeError, /f\(1\) must be a finite number, got Infinity/],
    ['table rows out of order', () => sampleTableFromRows([{ segment: 0, t: 0.5, arcLength: 0, sample: [0] }, { segment: 0, t: 0.25, arcLength: 1, sample: [1] }]), RangeError, /rows\[1\] .* does not come after rows\[0\]/],
    ['table arc length decreasing', () => sampleTableFromRows([{ segment: 0, t: 0, arcLength: 1, sample: [0] }, { segment: 0, t: 1, arcLength: 0.5, sample: [1] }]), RangeError, /rows\[1\].arcLength 0.5 is less than/],
    ['table NaN sample', () => sampleTableFromRows([{ segment: 0, t: 0, arcLength: 0, sample: [0] }, { segment: 0, t: 1, arcLength: 1, sample: [NaN] }]), RangeError, /rows\[1\].sample\[0\] must be a finite number, got NaN/],
    ['t1 > t2', () => parabolicEase(0.6, 0.4), RangeError, /t1 \(0.6\) must not be greater than t2 \(0.4\)/],
    ['t1 < 0', () => parabolicEase(-0.1, 0.4), RangeError, /t1 .* must be from 0 to 1, got -0.1/],
    ['t2 > 1', () => sineEase(0.2, 1.5), RangeError, /t2 .* must be from 0 to 1, got 1.5/],
    ['NaN t1', () => sineEase(NaN, 0.5), RangeError, /t1 must be a finite number, got NaN/],
    ['custom handles out of order', () => customProfile([{ t: 0, s: 0 }, { t: 0.5, s: 0.5 }, { t: 0.3, s: 1 }]), RangeError, /handles\[2\].t \(0.3\) comes before handles\[1\].t \(0.5\)/],
    ['custom handle t outside [0, 1]', () => customProfile([{ t: 0, s: 0 }, { t: 1.2, s: 1 }]), RangeError, /handles\[1\].t must be from 0 to 1, got 1.2/],
    ['keyframe times of the wrong count', () => keyframeTiming(arcLengthPath(polyline(good)), [0, 1]), RangeError, /one time per keyframe \(3\), got 2/],
    ['keyframe times not starting at 0', () => keyframeTiming(arcLengthPath(polyline(good)), [0.1, 0.5, 1]), RangeError, /times\[0\] must be 0 \(the start\), got 0.1/],
    ['keyframe times going back', () => keyframeTiming(arcLengthPath(polyline([...good, [3, 1]])), [0, 0.7, 0.6, 1]), RangeError, /times\[2\] \(0.6\) must be later than times\[1\] \(0.7\)/],
    ['keyframe times equal', () => keyframeTiming(arcLengthPath(polyline([...good, [3, 1]])), [0, 0.5, 0.5, 1]), RangeError, /times\[2\] \(0.5\) must be later than times\[1\] \(0.5\)/],
    ['a coordinate too large to square', () => polyline([[0, 0], [1e300, 1e300]]), RangeError, /points\[1\]\[0\] must be from -1e\+150 to 1e\+150, got 1e\+300/],
    ['segmentsAffectedBy past the last keyframe', () => catmullRom(good).segmentsAffectedBy(3), RangeError, /catmullRom.segmentsAffectedBy: index must be an integer from 0 to 2, got 3/],
    ['segmentsAffectedBy of a Bézier control point that is not there', () => bezier([[0, 0], [1, 1], [2, 1], [3, 0]]).segmentsAffectedBy(4), RangeError, /index must be an integer from 0 to 3, got 4/],
    ['segmentsAffectedBy NaN', () => graph(Math.cos, 0, 1, 4).segmentsAffectedBy(NaN), RangeError, /index must be an integer from 0 to 4, got NaN/],
    ['graph wider than the coordinate cap', () => graph((x) => x, -1e308, 1e308, 2), RangeError, /graph: x0 must be from -1e\+150 to 1e\+150, got -1e\+308/],
    ['arcLengthBetween without a curve', () => arcLengthBetween(null as never), TypeError, /arcLengthBetween: curve must be a Curve/],
    ['updateArcLengthPath without a path', () => updateArcLengthPath(null as never, polyline(good), 0, 1), TypeError, /updateArcLengthPath: path must be an ArcLengthPath/],
    ['s given as text', () => arcLengthPath(polyline(good)).pointAt('0.5' as never), TypeError, /pointAt: s must be a number, got "0.5"/],
    ['profile time given as text', () => uniform().distance('0.5' as never), TypeError, /time must be a number, got "0.5"/],
    ['motion with duration 0', () => motion({ path: arcLengthPath(polyline(good)), profile: uniform(), duration: 0 }), RangeError, /duration must be more than 0 seconds, got 0/],
  ] as const)('%s', (_name, build, type, message) => {
    expect(build).toThrow(type);
    expect(build).toThrow(message);
  });
});

describe('NaN queries are errors; out-of-range ones are clamped', () => {
  const path = arcLengthPath(catmullRom(good));
  it('NaN s and NaN time are RangeErrors', () => {
    expect(() => path.pointAt(NaN)).toThrow(RangeError);
    expect(() => path.paramAt(NaN)).toThrow(/s must be a number, got NaN/);
    expect(() => locate(path.table, NaN)).toThrow(RangeError);
    expect(() => uniform().distance(NaN)).toThrow(RangeError);
    expect(() => parabolicEase(0.2, 0.8).velocity(NaN)).toThrow(RangeError);
    expect(() => motion({ path, profile: uniform(), duration: 2 }).pointAt(NaN)).toThrow(/time must be a number of seconds, got NaN/);
    expect(() => segmentWise(path.curve, NaN)).toThrow(RangeError);
  });
  it('s outside [0, 1] is clamped, and 1 + 2⁻⁵² works', () => {
    for (const method of ['lerp', 'spline', 'exact'] as const) {
      const p = arcLengthPath(catmullRom(good), { method });
      expect(p.pointAt(-3)).toEqual([0, 0]);
      expect(p.pointAt(7)).toEqual([2, 0]);
      expect(p.pointAt(1 + 2 ** -52)).toEqual([2, 0]);
      expect(p.pointAt(-Infinity)).toEqual([0, 0]);
      expect(p.pointAt(Infinity)).toEqual([2, 0]);
    }
    expect(parabolicEase(0.2, 0.8).distance(1.5)).toBe(1);
    expect(motion({ path, profile: uniform(), duration: 2 }).pointAt(99)).toEqual([2, 0]);
  });
});

describe('degenerate curves give finite results', () => {
  it('a graph over a very narrow range still measures its length without a given derivative', () => {
    // f is only sampled inside [x0, x1] (issue 11), so over a width w its slope is known to about
    // ε·|f| / w, and the length as well as that allows.
    for (const w of [1e-6, 1e-9, 1e-12]) {
      const estimated = arcLengthPath(graph(Math.cos, 1, 1 + w, 4)).length;
      const exact = arcLengthPath(graph(Math.cos, 1, 1 + w, 4, { derivative: (x) => -Math.sin(x) })).length;
      expect(Math.abs(estimated - exact) / exact).toBeLessThan(Math.max(1e-9, (100 * Number.EPSILON) / w));
    }
  });
  const finite = (p: number[]) => p.every(Number.isFinite);
  it('coincident consecutive keyframes', () => {
    const keys = [[0, 0], [1, 1], [1, 1], [1, 1], [3, 0]];
    for (const alpha of [0, 0.5, 1]) for (const method of ['lerp', 'spline', 'exact'] as const) {
      const path = arcLengthPath(catmullRom(keys, { alpha }), { method, samplesPerSegment: 4 });
      for (let i = 0; i <= 100; i++) {
        const p = path.pointAt(i / 100);
        expect(finite(p)).toBe(true);
      }
      expect(path.pointAt(1)).toEqual([3, 0]);
      expect(Number.isFinite(path.length) && path.length > 0).toBe(true);
    }
  });
  it('all-identical keyframes: zero length, and every query returns the point', () => {
    for (const curve of [
      catmullRom([[2, 3], [2, 3], [2, 3]], { alpha: 0.5 }), catmullRom([[2, 3], [2, 3], [2, 3], [2, 3]], { closed: true }),
      polyline([[2, 3], [2, 3]]), hermite([[2, 3], [2, 3]], [[0, 0], [0, 0]]), bezier([[2, 3], [2, 3], [2, 3], [2, 3]]),
    ]) {
      for (const method of ['lerp', 'spline', 'exact'] as const) {
        const path = arcLengthPath(curve, { method });
        expect(path.length).toBe(0);
        for (const s of [0, 0.3, 1]) expect(path.pointAt(s)).toEqual([2, 3]);
        expect(path.tangentAt(0.5)).toEqual([0, 0]);
        // No length to share out: each segment gets an equal share of s, and sAt inverts paramAt.
        const n = curve.segmentCount;
        expect(Array.from(path.segmentStarts)).toEqual(Array.from({ length: n + 1 }, (_, k) => k / n));
        for (const s of [0, 0.1, 0.3, 0.5, 0.77, 1]) {
          const p = path.paramAt(s);
          expect(Math.abs(path.sAt(p.segment, p.t) - s)).toBeLessThan(1e-12);
        }
        const m = motion({ path, profile: parabolicEase(0.2, 0.8), duration: 1 });
        expect(m.pointAt(0.5)).toEqual([2, 3]);
        expect(m.speedAt(0.5)).toBe(0);
      }
      for (const segmentEnds of [true, false]) {
        // Spread by parameter: (segment + t) / segments, never decreasing, from 0 to exactly 1.
        const { normalized, segment, t, segmentCount } = buildSampleTable(curve, { samplesPerSegment: 3, segmentEnds });
        const spread = Array.from(normalized, (_, r) => (segment[r]! + t[r]!) / segmentCount);
        expect(Array.from(normalized)).toEqual(spread);
        expect(normalized[0]).toBe(0);
        expect(normalized[normalized.length - 1]).toBe(1);
      }
      const table = buildSampleTable(curve, { samplesPerSegment: 3 });
      expect(Array.from(table.normalized).every(Number.isFinite)).toBe(true);
      expect(pointAtLerp(table, 0.5)).toEqual([2, 3]);
    }
  });
  it('a zero-length row inside a table does not divide by zero', () => {
    const table = sampleTableFromRows([
      { segment: 0, t: 0, arcLength: 0, sample: [0, 0] },
      { segment: 0, t: 0.5, arcLength: 1, sample: [1, 0] },
      { segment: 0, t: 1, arcLength: 1, sample: [1, 0] },
      { segment: 1, t: 0.5, arcLength: 2, sample: [2, 0] },
    ]);
    expect(locate(table, 0.5)).toEqual({ index: 2, fraction: 0 });
    expect(pointAtLerp(table, 0.5)).toEqual([1, 0]);
    expect(pointAtLerp(table, 0.75)).toEqual([1.5, 0]);
  });
  it('the eases\' edge cases t1 = 0 and t2 = 1 work', () => {
    const none = parabolicEase(0, 1);
    expect(none.vMax).toBe(1);
    expect(none.distance(0.3)).toBeCloseTo(0.3, 15);
    const onlyOut = parabolicEase(0, 0.5);
    expect(onlyOut.velocity(0)).toBeCloseTo(onlyOut.vMax, 15);
    expect(onlyOut.distance(1)).toBe(1);
    const onlyIn = parabolicEase(0.5, 1);
    expect(onlyIn.velocity(1)).toBeCloseTo(onlyIn.vMax, 15);
    expect(onlyIn.distance(1)).toBeCloseTo(1, 15);
    const triangle = parabolicEase(0.5, 0.5);
    expect(triangle.vMax).toBe(2);
    for (const e of [sineEase(0, 1), sineEase(0, 0), sineEase(1, 1), sineEase(0.5, 0.5)]) {
      for (let i = 0; i <= 20; i++) {
        expect(Number.isFinite(e.distance(i / 20)) && Number.isFinite(e.velocity(i / 20))).toBe(true);
      }
      expect(e.distance(0)).toBe(0);
      expect(e.distance(1)).toBeCloseTo(1, 14);
    }
  });
});
