// Arc length where the speed has kinks: a 1-D curve that turns back (|x'| is V-shaped at each turn) and a
// Bézier with a true cusp. A fixed rule, or adaptive quadrature that straddles the kink, is off by 1e-7 or
// more here; splitting at the speed's turning points makes it exact.
import { describe, expect, it } from 'vitest';
import { arcLengthBetween, arcLengthPath, bezier } from 'arcpace';
import { referenceLength } from '../../reference.js';

describe('exact length across kinks in the speed', () => {
  it('a 1-D cubic that turns back twice: the total variation, to 1e-12', () => {
    // x(t) = a + bt + ct² + dt³, the counterexample fast-check found (turns at t ≈ 0.5 and t ≈ 0.99999).
    const a = -999.3497422309326, b = 5996.15578230686, c = -8994.301998342913, d = 3997.495958266986;
    const curve = bezier([[a, 0], [a + b / 3, 0], [a + (2 * b) / 3 + c / 3, 0], [a + b + c + d, 0]]);
    const x = (t: number) => a + t * (b + t * (c + t * d));
    const disc = 4 * c * c - 12 * d * b;
    const roots = [(-2 * c - Math.sqrt(disc)) / (6 * d), (-2 * c + Math.sqrt(disc)) / (6 * d)].filter((t) => t > 0 && t < 1).sort((p, q) => p - q);
    const knots = [0, ...roots, 1];
    let variation = 0;
    for (let i = 1; i < knots.length; i++) variation += Math.abs(x(knots[i]!) - x(knots[i - 1]!));
    expect(roots.length).toBe(2);
    expect(Math.abs(arcLengthBetween(curve) - variation) / variation).toBeLessThan(1e-12);
    expect(Math.abs(arcLengthPath(curve).length - variation) / variation).toBeLessThan(1e-12);
  });
  it('a Bézier with a cusp at t = 0.5, and the point at each s lands at that arc length', () => {
    const curve = bezier([[0, 0], [1, 1], [0, 1], [1, 0]]);
    expect(Math.hypot(...curve.derivative(0, 0.5))).toBeLessThan(1e-15);
    const ref = referenceLength(curve, 0);
    const path = arcLengthPath(curve);
    expect(Math.abs(path.length - ref) / ref).toBeLessThan(1e-10);
    for (const s of [0.1, 0.4999, 0.5, 0.5001, 0.9]) {
      const { t } = path.paramAt(s);
      expect(Math.abs(referenceLength(curve, 0, 0, t) / ref - s)).toBeLessThan(1e-10);
    }
  });
});
