// Issue 11, defects 1 and 2: graph samples f only inside [x0, x1], and refuses overflowing values by name.
import { describe, expect, it } from 'vitest';
import { arcLengthPath, graph } from 'arcpace';

describe('graph: f is only sampled inside [x0, x1] (defect 1)', () => {
  it('takes x^1.5 on [0, 1] and log on [1e-4, 1], whose f is NaN left of x0', () => {
    const pow = arcLengthPath(graph((x) => x ** 1.5, 0, 1, 4));
    // ∫₀¹ √(1 + 9x/4) dx = (8/27)((13/4)^(3/2) − 1)
    expect(Math.abs(pow.length - (8 / 27) * ((13 / 4) ** 1.5 - 1))).toBeLessThan(1e-6);
    const log = arcLengthPath(graph(Math.log, 1e-4, 1, 4));
    // ∫ √(1 + 1/x²) dx = √(1 + x²) − asinh(1/x)
    const F = (x: number) => Math.sqrt(1 + x * x) - Math.asinh(1 / x);
    expect(Math.abs(log.length - (F(1) - F(1e-4))) / log.length).toBeLessThan(1e-6);
  });

  it('never calls f (or the derivative given) outside [x0, x1], whatever is asked of the curve', { timeout: 60_000 }, () => {
    for (const withDerivative of [false, true]) {
      const seen: number[] = [];
      const f = (x: number) => { seen.push(x); return Math.sqrt(x) * Math.cos(3 * x); };
      const df = (x: number) => { seen.push(x); return x > 0 ? Math.cos(3 * x) / (2 * Math.sqrt(x)) - 3 * Math.sqrt(x) * Math.sin(3 * x) : 1e6; };
      const curve = graph(f, 0, 2, 5, withDerivative ? { derivative: df } : {});
      const path = arcLengthPath(curve);
      for (let i = 0; i <= 50; i++) {
        const s = i / 50;
        path.pointAt(s);
        path.tangentAt(s);
        path.curvatureAt(s);
      }
      for (const t of [0, 1e-9, 0.5, 1 - 1e-9, 1]) { curve.derivative(0, t); curve.derivative(4, t); curve.secondDerivative!(0, t); curve.secondDerivative!(4, t); }
      expect(seen.reduce((a, b) => Math.min(a, b), Infinity)).toBeGreaterThanOrEqual(0);
      expect(seen.reduce((a, b) => Math.max(a, b), -Infinity)).toBeLessThanOrEqual(2);
    }
  });

  it('has accurate one-sided derivatives at the ends', () => {
    const cos = graph(Math.cos, 0, Math.PI, 4);
    expect(Math.abs(cos.derivative(0, 0)[1]! / cos.derivative(0, 0)[0]! - 0)).toBeLessThan(1e-9);
    const lin = graph((x) => 2 * x + 1, 3, 5, 2);
    expect(lin.derivative(1, 1)[1]! / lin.derivative(1, 1)[0]!).toBeCloseTo(2, 9);
    const exp = graph(Math.exp, 0, 1, 2);
    expect(Math.abs(exp.derivative(1, 1)[1]! / exp.derivative(1, 1)[0]! - Math.E) / Math.E).toBeLessThan(1e-9);
  });
});

describe('graph: a function that overflows is a named RangeError (defect 2)', () => {
  it('refuses exp on [0, 400], naming x, instead of a length of Infinity', () => {
    expect(() => arcLengthPath(graph(Math.exp, 0, 400, 8))).toThrow(RangeError);
    expect(() => graph(Math.exp, 0, 400, 8)).toThrow(/graph: f\(350\) must be from -1e\+150 to 1e\+150, got 1\.0\d*e\+152/);
    expect(() => graph(Math.exp, 0, 1000, 8)).toThrow(/graph: f\(375\) must be from -1e\+150 to 1e\+150, got \d\.\d*e\+162/);
    expect(() => graph(Math.exp, 0, 8000, 8)).toThrow(/graph: f\(1000\) must be a finite number, got Infinity/);
    expect(() => graph((x) => x, -1e200, 0, 2)).toThrow(/graph: x0 must be from -1e\+150 to 1e\+150, got -1e\+200/);
  });

  it('refuses a value beyond the cap between keyframes, where the curve is first evaluated there', () => {
    // Within the cap at every keyframe (x = 0, 1, 2), beyond it in between.
    const spike = (x: number) => (Math.abs(x - 0.5) < 0.01 ? 1e200 : x);
    const curve = graph(spike, 0, 2, 2);
    expect(() => curve.point(0, 0.5)).toThrow(/graph: f\(0\.5\) must be from -1e\+150 to 1e\+150, got 1e\+200/);
  });
});
