// curvatureTurns: κ of a cubic segment is monotone between its ends and the turning points found, so no
// bend hides between them. Checked by a dense scan of κ² = N / D³ evaluated straight from the coefficients
// (N by Lagrange's identity from C′ and C″ written out per coordinate pair), which stays accurate where the
// curve nearly stops and C′ ∧ C″ of evaluated vectors would cancel.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezier, catmullRom, hermite, type CubicCurve } from 'arcpace';
import { curvatureShape, curvatureTurns } from '../../../src/core/plans/curvatureTurns.js';

/** κ² of segment k at t, with the coefficients scaled by `m` (κ² scales by 1/m², the shape not at all). */
function kappa2(curve: CubicCurve, k: number, t: number, m: number): number {
  const dim = curve.dimension, cf = curve.coefficients, base = k * 4 * dim;
  const b = (i: number) => cf[base + dim + i]! / m, c = (i: number) => cf[base + 2 * dim + i]! / m, d = (i: number) => cf[base + 3 * dim + i]! / m;
  let D = 0, N = 0;
  for (let i = 0; i < dim; i++) {
    const v = b(i) + 2 * c(i) * t + 3 * d(i) * t * t;
    D += v * v;
    for (let j = i + 1; j < dim; j++) {
      const q = 2 * (b(i) * c(j) - b(j) * c(i)) + 6 * (b(i) * d(j) - b(j) * d(i)) * t + 6 * (c(i) * d(j) - c(j) * d(i)) * t * t;
      N += q * q;
    }
  }
  // Where the curve stops (C′ = 0 to rounding) κ is its limit, Infinity unless the curve is straight there.
  if (D < 1e-24) return N < 1e-30 && D === 0 ? 0 : Infinity;
  return N / (D * D * D);
}

// Coordinates in steps of 0.001 up to ±100, so control points 0.001 apart make near-stops where κ peaks
// sharply, all scaled by one power of ten from 1e-100 to 1e100. (Coordinates of very different magnitudes
// within one segment, 1e-9 beside 0.1, leave κ to rounding noise near a stop, in this reference as in any
// evaluation, so they are not generated.)
const pointOf = (dim: number, scale: number) => fc.array(fc.integer({ min: -100000, max: 100000 }).map((i) => (i / 1000) * scale), { minLength: dim, maxLength: dim });
const segments = fc.tuple(fc.constantFrom(2, 3, 5), fc.integer({ min: -100, max: 100 }).map((k) => 10 ** k)).chain(([dim, scale]) => fc.oneof(
  fc.array(pointOf(dim, scale), { minLength: 4, maxLength: 4 }).map((p) => bezier(p)),
  fc.tuple(fc.array(pointOf(dim, scale), { minLength: 2, maxLength: 2 }), fc.array(pointOf(dim, scale), { minLength: 2, maxLength: 2 })).map(([p, m]) => hermite(p, m)),
  fc.array(pointOf(dim, scale), { minLength: 4, maxLength: 4 }).map((p) => catmullRom(p, { alpha: 0.5 })),
  // Near-stops on purpose: the second control point within 0.001 of the first, or the third of the last.
  fc.array(pointOf(dim, scale), { minLength: 3, maxLength: 3 }).chain((p) => pointOf(dim, scale * 1e-5).map((e) => bezier([p[0]!, p[0]!.map((x, k) => x + e[k]!), p[1]!, p[2]!]))),
  fc.array(pointOf(dim, scale), { minLength: 3, maxLength: 3 }).chain((p) => pointOf(dim, scale * 1e-5).map((e) => bezier([p[0]!, p[1]!, p[2]!.map((x, k) => x + e[k]!), p[2]!]))),
));

describe('curvatureTurns', () => {
  it('between consecutive turning points κ is monotone: a dense scan finds no bend the ends and turns miss', () => {
    let checked = 0;
    fc.assert(fc.property(segments, (curve: CubicCurve) => {
      for (let k = 0; k < curve.segmentCount; k++) {
        const m = Math.max(...curve.coefficients.subarray(k * 4 * curve.dimension + curve.dimension, (k + 1) * 4 * curve.dimension).map(Math.abs));
        if (!(m > 0)) continue;
        const turns = curvatureTurns(curve, k);
        const knots = [0, ...turns, 1];
        for (let i = 1; i < knots.length; i++) expect(knots[i]).toBeGreaterThan(knots[i - 1]!);
        for (let i = 0; i + 1 < knots.length; i++) {
          const a = knots[i]!, b = knots[i + 1]!;
          const ka = kappa2(curve, k, a, m), kb = kappa2(curve, k, b, m);
          const top = Math.max(ka, kb);
          // Between knots 1e-12 apart, the doubles near t = 1 (1.1e-16 apart) are all there is to sample.
          if (!Number.isFinite(top) || b - a < 1e-12) continue;
          for (let j = 1; j < 100; j++) {
            // The maxima are what a plan relies on (its limit on a piece comes from the larger κ of its ends),
            // to 1e-6; κ² below 1e-18 (κ below 1e-9 of 1 / the segment's size) is a straight line's rounding.
            expect(kappa2(curve, k, a + ((b - a) * j) / 100, m)).toBeLessThanOrEqual(top * (1 + 1e-6) + 1e-18);
            checked++;
          }
        }
      }
    }), { numRuns: 250 });
    expect(checked).toBeGreaterThan(30000);
  }, 30000);

  it('finds the apex of a parabola and the cusp of a cusp Bézier', () => {
    // y = x² for x from −1 to 2 as a cubic: κ peaks at the vertex, x = 0, t = 1/3 .
    const parabola = bezier([[-1, 1], [0, -1], [1, 0], [2, 4]]);
    expect(curvatureTurns(parabola, 0)).toEqual([expect.closeTo(1 / 3, 12)]);
    // C′(1/2) = 0: κ → ∞ there from both sides.
    const cusp = bezier([[0, 0], [2, 2], [0, 2], [2, 0]]);
    expect(curvatureTurns(cusp, 0).some((t) => Math.abs(t - 0.5) < 1e-9)).toBe(true);
    // A straight segment never turns.
    expect(curvatureTurns(bezier([[0, 0], [1, 1], [2, 2], [3, 3]]), 0)).toEqual([]);
  });
});

describe('curvatureShape', () => {
  it('lists the stops that turn back inside a segment, and only those', () => {
    expect(curvatureShape(hermite([[0, 0], [0, 0]], [[4, 4], [-4, -4]]), 0).stops).toEqual([expect.closeTo(0.5, 12)]);
    expect(curvatureShape(bezier([[0, 0], [2, 2], [0, 2], [2, 0]]), 0).stops).toEqual([expect.closeTo(0.5, 12)]);
    // A tight turn that keeps moving is no stop; nor is a straight segment.
    expect(curvatureShape(bezier([[0, 0], [2, 2], [0, 2.001], [2, 0]]), 0).stops).toEqual([]);
    expect(curvatureShape(bezier([[0, 0], [1, 1], [2, 2], [3, 3]]), 0).stops).toEqual([]);
  });

  /** Arc length of segment k from a to b by composite Simpson of |C′| (smooth away from stops). */
  const arc = (curve: CubicCurve, k: number, a: number, b: number) => {
    const n = 64, h = (b - a) / n;
    const speed = (t: number) => Math.hypot(...curve.derivative(k, t));
    let sum = speed(a) + speed(b);
    for (let i = 1; i < n; i++) sum += (i % 2 ? 4 : 2) * speed(a + i * h);
    return (sum * h) / 3;
  };
  it('1/κ bends one way between knots, as bend() says, and slope() is dκ/dt', () => {
    let checked = 0;
    fc.assert(fc.property(segments, (curve: CubicCurve) => {
      for (let k = 0; k < curve.segmentCount; k++) {
        const m = Math.max(...curve.coefficients.subarray(k * 4 * curve.dimension + curve.dimension, (k + 1) * 4 * curve.dimension).map(Math.abs));
        if (!(m > 0)) continue;
        const shape = curvatureShape(curve, k);
        const knots = [0, ...shape.knots, 1];
        for (let i = 0; i + 1 < knots.length; i++) {
          const a = knots[i]!, b = knots[i + 1]!;
          if (b - a < 1e-3) continue;
          // Three points equally spaced in arc length (by bisection on the Simpson length), 1/κ at each.
          const total = arc(curve, k, a, b);
          const tAt = (f: number) => {
            let lo = a, hi = b;
            for (let it = 0; it < 60; it++) { const mid = 0.5 * (lo + hi); if (arc(curve, k, a, mid) < f * total) lo = mid; else hi = mid; }
            return 0.5 * (lo + hi);
          };
          const ts = [0.2, 0.5, 0.8].map(tAt);
          const inv = ts.map((t) => 1 / Math.sqrt(kappa2(curve, k, t, m)));
          if (!inv.every(Number.isFinite)) continue;
          const second = inv[0]! - 2 * inv[1]! + inv[2]!;
          if (Math.abs(second) < 1e-6 * Math.max(...inv.map(Math.abs))) continue;
          expect(Math.sign(second)).toBe(shape.bend(ts[1]!));
          // dκ/dt against a central difference of κ (κ of the scaled segment divided by m).
          const kap = (t: number) => Math.sqrt(kappa2(curve, k, t, m)) / m;
          const t = ts[1]!, h = 1e-6 * (b - a);
          const diff = (kap(t + h) - kap(t - h)) / (2 * h);
          expect(Math.abs(shape.slope(t, kap(t)) - diff)).toBeLessThanOrEqual(1e-3 * (Math.abs(diff) + kap(t)));
          checked++;
        }
      }
    }), { numRuns: 200 });
    expect(checked).toBeGreaterThan(200);
  }, 30000);
});
