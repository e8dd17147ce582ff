// graph() without a derivative: the exact method aims at what the finite difference can give (Curve.accuracy,
// 1e-11 of the speed) instead of refining towards digits it does not have, and the difference uses one step
// per segment where one step serves it, so it is a smooth function of x. Its answers stay within the README's
// promise of the derivative's: lengths and points within 1e-10 of the length. (Its cost, builds and queries
// against the derivative's, is measured by npm run bench, never here.)
import { describe, expect, it } from 'vitest';
import { arcLengthPath, graph, type Curve, type MutablePoint } from 'arcpace';
import { DIFFERENCE_ACCURACY } from '../../../src/core/curves/graph.js';

const CASES: [string, (x: number) => number, (x: number) => number, number, number][] = [
  ['cos(x) on [0, 2π]', Math.cos, (x) => -Math.sin(x), 0, 2 * Math.PI],
  ['x^1.5 on [0, 2] (a steep end: f″ is infinite at 0)', (x) => x ** 1.5, (x) => 1.5 * Math.sqrt(x), 0, 2],
  ['sin(5x) on [-1, 3]', (x) => Math.sin(5 * x), (x) => 5 * Math.cos(5 * x), -1, 3],
  ['log(x) on [0.01, 5] (steep near its start)', Math.log, (x) => 1 / x, 0.01, 5],
  ['1e4·x² on [0, 1e-2] (a small range)', (x) => 1e4 * x * x, (x) => 2e4 * x, 0, 1e-2],
];

describe('graph without a derivative', () => {
  for (const [name, f, df, x0, x1] of CASES) {
    it(`${name}: length and points within 1e-10 of the length of the derivative's, at 16, 64 and 200 segments`, { timeout: 60_000 }, () => {
      for (const n of [16, 64, 200]) {
        const given = arcLengthPath(graph(f, x0, x1, n, { derivative: df }));
        const diff = arcLengthPath(graph(f, x0, x1, n));
        const L = given.length;
        expect(Math.abs(diff.length - L) / L, `${n} segments: length`).toBeLessThan(1e-10);
        const a = [0, 0], b = [0, 0];
        let worst = 0;
        for (let i = 0; i <= 400; i++) {
          const s = i / 400 + (i % 7) * 1e-4;
          given.pointAt(Math.min(1, s), a);
          diff.pointAt(Math.min(1, s), b);
          worst = Math.max(worst, Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!));
        }
        expect(worst / L, `${n} segments: points`).toBeLessThan(1e-10);
        // And the inverse: sAt of a point's parameter gives its s back to the same accuracy.
        const p = diff.paramAt(0.37);
        expect(Math.abs(diff.sAt(p.segment, p.t) - 0.37)).toBeLessThan(1e-10);
      }
    });
  }

  it('declares its accuracy only when it differentiates: with the derivative the exact method keeps 1e-13', () => {
    expect(graph(Math.cos, 0, 1, 4).accuracy).toBe(DIFFERENCE_ACCURACY);
    expect(graph(Math.cos, 0, 1, 4, { derivative: (x) => -Math.sin(x) }).accuracy).toBeUndefined();
  });

  it('its difference is within 1e-10 of f′ (relative to 1 + |f′|), in segments on one step and near a steep end alike', () => {
    for (const [, f, df, x0, x1] of CASES) {
      const n = 16, c = graph(f, x0, x1, n), dx = (x1 - x0) / n;
      for (let k = 0; k < n; k++) {
        for (const t of [0, 1e-6, 0.013, 0.25, 0.5, 0.77, 1 - 1e-6, 1]) {
          const x = Math.min(x1, x0 + (k + t) * dx);
          if (x === x0 && df(x0) === 0) continue;
          const want = df(x), got = c.derivative(k, t)[1]! / dx;
          // x^1.5 within 1e-6 of 0, where f″ is infinite: the step stops at 1e-7 of the segment (the rounding
          // of x), so the difference is good to 2e-10 at 1.25e-7 and to 1e-3 at 0 itself (a region too short to
          // change a length by 1e-13).
          const tol = x - x0 < 1e-9 ? 1e-3 : x - x0 < 1e-6 ? 1e-9 : 1e-10;
          expect(Math.abs(got - want) / (1 + Math.abs(want)), `x = ${x}`).toBeLessThan(tol);
        }
      }
    }
  });
});

describe('Curve.accuracy on a custom curve', () => {
  /** cos(x) on [0, 2π] as a custom curve whose derivative is a plain central difference (noise near 1e-11). */
  const differenced = (accuracy?: number): Curve => {
    const n = 8, dx = (2 * Math.PI) / n, h = 1e-5;
    return {
      dimension: 2, segmentCount: n, closed: false,
      ...(accuracy === undefined ? {} : { accuracy }),
      point<O extends MutablePoint = number[]>(k: number, t: number, out?: O): O {
        const o = (out ?? [0, 0]) as O, x = (k + t) * dx;
        o[0] = x;
        o[1] = Math.cos(x);
        return o;
      },
      derivative<O extends MutablePoint = number[]>(k: number, t: number, out?: O): O {
        const o = (out ?? [0, 0]) as O, x = (k + t) * dx;
        o[0] = dx;
        o[1] = ((Math.cos(x + h) - Math.cos(x - h)) / (2 * h)) * dx;
        return o;
      },
      segmentsAffectedBy: (i) => [Math.max(0, i - 1), Math.min(n - 1, i)],
    };
  };

  it('a declared accuracy gives lengths within it of the exact curve\'s', () => {
    const exact = arcLengthPath(graph(Math.cos, 0, 2 * Math.PI, 8, { derivative: (x) => -Math.sin(x) })).length;
    const declared = arcLengthPath(differenced(1e-9)).length;
    expect(Math.abs(declared - exact) / exact).toBeLessThan(1e-9);
  });

  it('an accuracy that is not a number from 0 to 1e-3 is a RangeError that names it', () => {
    for (const bad of [-1, 0.01, Number.NaN, Infinity]) {
      expect(() => arcLengthPath(differenced(bad)), String(bad)).toThrow(/curve\.accuracy must be a number from 0 to 0\.001/);
    }
  });
});
