// path.curvatureAt and path.angleAt: against an independent reference, at every scale, in 2, 3 and 5
// dimensions, and where the curve stands still.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, graph, hermite, polyline, type Curve, type MutablePoint } from 'arcpace';
import { curvature } from '../../../src/core/geometry/curvature.js';
import { anyCurve, cuspCurve, keyframes } from '../../geometryArbitraries.js';

/** κ from the textbook formula, C″ by a central difference of curve.derivative (exact for a cubic's quadratic C′). */
function referenceCurvature(curve: Curve, segment: number, t: number): { kappa: number; scale: number; speed: number } {
  // Central inside, (−3f(t) + 4f(t ± h) − f(t ± 2h)) / ±2h at the ends: both exact for a quadratic.
  const h = 1e-5;
  const a = curve.derivative(segment, t);
  const at = (dt: number) => curve.derivative(segment, t + dt);
  const sign = t - h < 0 ? 1 : t + h > 1 ? -1 : 0;
  const b = sign === 0
    ? at(h).map((v, k) => (v - at(-h)[k]!) / (2 * h))
    : a.map((v, k) => (-3 * v + 4 * at(sign * h)[k]! - at(2 * sign * h)[k]!) / (2 * sign * h));
  const aa = a.reduce((s, v) => s + v * v, 0), bb = b.reduce((s, v) => s + v * v, 0);
  const ab = a.reduce((s, v, k) => s + v * b[k]!, 0);
  return { kappa: Math.sqrt(Math.max(0, aa * bb - ab * ab)) / aa ** 1.5, scale: Math.sqrt(bb) / aa, speed: Math.sqrt(aa) };
}

describe('curvatureAt', () => {
  it('agrees with the textbook formula on random curves in 2, 3 and 5 dimensions', { timeout: 60_000 }, () => {
    fc.assert(fc.property(anyCurve, fc.double({ min: 0, max: 1, noNaN: true }), (curve, s) => {
      const path = arcLengthPath(curve);
      fc.pre(path.length > 1e-6);
      const { segment, t } = path.paramAt(s);
      const ref = referenceCurvature(curve, segment, t);
      fc.pre(ref.speed > 1e-3 * path.length);
      const kappa = path.curvatureAt(s);
      expect(kappa).toBeGreaterThanOrEqual(0);
      // The reference's own rounding: C″ by a difference of step h carries about 4ε|C′|/h.
      expect(Math.abs(kappa - ref.kappa)).toBeLessThanOrEqual(1e-6 * ref.scale + 1e-9 * ref.kappa + 1e-9 / ref.speed);
    }), { numRuns: 300 });
  });

  it('is a circle’s 1/r on a helix, through the finite-difference fallback of a curve without secondDerivative', () => {
    // C(t) = (r cos ωt, r sin ωt, c·t): κ = r·ω² / (r²ω² + c²) everywhere.
    const r = 2, w = 3, c = 1.5;
    const helix: Curve = {
      dimension: 3, segmentCount: 2, closed: false,
      point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = segment + t;
        o[0] = r * Math.cos(w * u); o[1] = r * Math.sin(w * u); o[2] = c * u;
        return o;
      },
      derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = segment + t;
        o[0] = -r * w * Math.sin(w * u); o[1] = r * w * Math.cos(w * u); o[2] = c;
        return o;
      },
      segmentsAffectedBy: () => [0, 1],
    };
    const path = arcLengthPath(helix);
    const want = (r * w * w) / (r * r * w * w + c * c);
    let worst = 0;
    for (let i = 0; i <= 200; i++) worst = Math.max(worst, Math.abs(path.curvatureAt(i / 200) - want) / want);
    expect(worst).toBeLessThan(1e-9);
  });

  it('is |f″| / (1 + f′²)^(3/2) on a graph, with and without the derivative given, ends included', () => {
    for (const options of [{}, { derivative: (x: number) => -Math.sin(x) }]) {
      const cos = graph(Math.cos, 0, 2 * Math.PI, 8, options);
      const path = arcLengthPath(cos);
      let worst = 0;
      for (let k = 0; k < 8; k++) for (let i = 0; i <= 40; i++) {
        const x = cos.point(k, i / 40)[0]!;
        const want = Math.abs(Math.cos(x)) / (1 + Math.sin(x) ** 2) ** 1.5;
        worst = Math.max(worst, Math.abs(path.curvatureAt(path.sAt(k, i / 40)) - want));
      }
      expect(worst).toBeLessThan(2e-9);
    }
  });

  it('scales as 1/σ for curves scaled by σ from 1e-150 to 1e150', { timeout: 60_000 }, () => {
    // (|coordinates| ≤ 0.4, so that the tangents, differences of two, stay within ±1e150 once scaled: at ≤ 1/2
    // a difference such as −0.5e150 − 0.5e150 rounds to −1.0000000000000002e150, which hermite rightly refuses)
    fc.assert(fc.property(keyframes(2, 3, 6).map((k) => k.map((p) => p.map((v) => v / 250))), fc.integer({ min: -150, max: 150 }), fc.double({ min: 0, max: 1, noNaN: true }), (keys, e, s) => {
      const sigma = 10 ** e;
      const tangents = (k: number[][]) => k.map((p, i) => [k[(i + 1) % k.length]![1]! - p[1]!, p[0]! - k[(i + 1) % k.length]![0]!]);
      const unit = arcLengthPath(hermite(keys, tangents(keys)));
      fc.pre(unit.length > 1e-6);
      const { segment, t } = unit.paramAt(s);
      const ref = referenceCurvature(unit.curve, segment, t);
      fc.pre(ref.speed > 1e-3 * unit.length);
      const big = keys.map((p) => p.map((v) => v * sigma));
      const scaled = hermite(big, tangents(big));
      const kappa = arcLengthPath(unit.curve).curvatureAt(s);
      // The same (segment, t) on the scaled curve: κ·σ must not move.
      const path = arcLengthPath(scaled);
      const back = path.curvatureAt(path.sAt(segment, t));
      expect(Number.isFinite(back)).toBe(true);
      expect(Math.abs(back * sigma - kappa)).toBeLessThanOrEqual(1e-6 * ref.scale + 1e-8 * kappa);
    }), { numRuns: 200 });
  });

  it('is unchanged by a rotation of 5-D space (a planar curve turned out of its plane)', { timeout: 60_000 }, () => {
    fc.assert(fc.property(keyframes(2, 3, 6), fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 25, maxLength: 25 }), fc.double({ min: 0, max: 1, noNaN: true }), (keys, m, s) => {
      // An orthonormal basis of R⁵ by Gram–Schmidt on a random matrix.
      const basis: number[][] = [];
      for (let i = 0; i < 5; i++) {
        let v = m.slice(5 * i, 5 * i + 5).map((x, k) => x + (k === i ? 2 : 0));
        for (const b of basis) { const d = v.reduce((a, x, k) => a + x * b[k]!, 0); v = v.map((x, k) => x - d * b[k]!); }
        const n = Math.hypot(...v);
        basis.push(v.map((x) => x / n));
      }
      const plane = arcLengthPath(hermite(keys, keys.map((p) => [p[1]!, -p[0]!])));
      fc.pre(plane.length > 1e-6);
      const { segment, t } = plane.paramAt(s);
      const ref = referenceCurvature(plane.curve, segment, t);
      fc.pre(ref.speed > 1e-3 * plane.length);
      const turn = (p: number[]) => [0, 1, 2, 3, 4].map((k) => basis[0]![k]! * p[0]! + basis[1]![k]! * p[1]!);
      const space = arcLengthPath(hermite(keys.map(turn), keys.map((p) => turn([p[1]!, -p[0]!]))));
      const a = plane.curvatureAt(s), b = space.curvatureAt(space.sAt(segment, t));
      expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-9 * ref.scale);
    }), { numRuns: 100 });
  });

  it('where the curve stands still: Infinity at a cusp, 0 on a stop along a line or a point', () => {
    fc.assert(fc.property(fc.constantFrom(2, 3, 5).chain((d) => cuspCurve(d)), (curve) => {
      const d = curve.derivative(0, 0.5);
      fc.pre(d.every((v) => v === 0));
      const path = arcLengthPath(curve);
      fc.pre(path.length > 1e-6);
      // A true cusp turns: C″ and C‴ are not parallel there (else it is a stop on a line, tested below).
      // C′(½ ± δ) = ±C″δ + ½C‴δ²: their difference is along C″, their sum along C‴.
      const up = curve.derivative(0, 0.5 + 1e-3), down = curve.derivative(0, 0.5 - 1e-3);
      const c2 = up.map((v, k) => v - down[k]!), c3 = up.map((v, k) => v + down[k]!);
      const cos = c2.reduce((s, v, k) => s + v * c3[k]!, 0) / (Math.hypot(...c2) * Math.hypot(...c3));
      fc.pre(Math.abs(cos) < 0.999);
      const s = path.sAt(0, 0.5);
      // paramAt(s) lands on t = 1/2 to Newton's tolerance; the limit there is infinite, and κ grows towards it.
      expect(path.curvatureAt(s)).toBeGreaterThan(1e3 / path.length);
      expect(curvature(curve, 0, 0.5)).toBe(Infinity);
    }), { numRuns: 50 });
    // A Bézier whose first handle is retracted starts with C′ = 0 and a direction that turns: Infinity.
    expect(arcLengthPath(bezier([[0, 0], [0, 0], [1, 1], [2, 0]])).curvatureAt(0)).toBe(Infinity);
    // Exactly the cusp: b0 b1 b2 b3 = (0,0) (1,1) (0,1) (1,0) has C′(1/2) = 0.
    const cusp = bezier([[0, 0], [1, 1], [0, 1], [1, 0]]);
    expect(cusp.derivative(0, 0.5)).toEqual([0, 0]);
    expect(curvature(cusp, 0, 0.5)).toBe(Infinity);
    expect(curvature(cusp, 0, 0.5 + 1e-6)).toBeGreaterThan(1e5);
    // A Hermite segment that runs out along a line and comes back (C′(1/2) = 0): 0, not Infinity.
    const back = arcLengthPath(hermite([[0, 0], [0, 0]], [[1, 2], [-1, -2]]));
    for (const s of [0, 0.25, 0.5, 0.75, 1]) expect(back.curvatureAt(s)).toBeLessThan(1e-6);
    expect(curvature(back.curve, 0, 0.5)).toBe(0);
    // A single point, and a straight line.
    expect(arcLengthPath(polyline([[3, 4], [3, 4]])).curvatureAt(0.5)).toBe(0);
    expect(arcLengthPath(polyline([[0, 0, 0, 0, 0], [1, 2, 3, 4, 5]])).curvatureAt(0.3)).toBe(0);
  });

  it('never returns NaN or a negative number', () => {
    fc.assert(fc.property(anyCurve, fc.double({ noNaN: true }), (curve, s) => {
      const k = arcLengthPath(curve, { samplesPerSegment: 4 }).curvatureAt(s);
      expect(k >= 0).toBe(true);
    }), { numRuns: 300 });
    expect(() => arcLengthPath(polyline([[0, 0], [1, 1]])).curvatureAt(NaN)).toThrow(/curvatureAt: s must be a number/);
  });
});

describe('angleAt', () => {
  it('is atan2 of the unit tangent on 2-D curves', () => {
    fc.assert(fc.property(fc.constantFrom(2).chain(() => anyCurve.filter((c) => c.dimension === 2)), fc.double({ min: 0, max: 1, noNaN: true }), (curve, s) => {
      const path = arcLengthPath(curve);
      const { segment, t } = path.paramAt(s);
      const [x, y] = curve.derivative(segment, t) as [number, number];
      fc.pre(x !== 0 || y !== 0);
      expect(Math.abs(path.angleAt(s) - Math.atan2(y, x))).toBeLessThan(1e-15);
    }), { numRuns: 200 });
  });

  it('where the curve stands still, is the direction it leaves in (or, at the very end, arrives from)', () => {
    // Retracted first handle: leaves (0,0) towards b2 = (1, 1).
    expect(arcLengthPath(bezier([[0, 0], [0, 0], [1, 1], [2, 0]])).angleAt(0)).toBeCloseTo(Math.PI / 4, 12);
    // Retracted last handle: arrives at (2, 0) from b1 = (1, 1), heading down and right.
    expect(arcLengthPath(bezier([[0, 0], [1, 1], [2, 0], [2, 0]])).angleAt(1)).toBeCloseTo(-Math.PI / 4, 12);
    // Out along (1, 1) and back: at the turn (t = 1/2) it leaves heading back, towards (−1, −1).
    const back = hermite([[0, 0], [0, 0]], [[1, 1], [-1, -1]]);
    const path = arcLengthPath(back);
    expect(path.angleAt(path.sAt(0, 0.5))).toBeCloseTo(-3 * Math.PI / 4, 12);
    expect(arcLengthPath(polyline([[1, 1], [1, 1]])).angleAt(0.5)).toBe(0);
  });

  it('is a named RangeError for curves that are not 2-D', () => {
    expect(() => arcLengthPath(catmullRom([[0, 0, 0], [1, 1, 1]])).angleAt(0.5))
      .toThrow(new RangeError('angleAt: angles are defined for 2-D curves only, got a curve of dimension 3'));
  });
});
