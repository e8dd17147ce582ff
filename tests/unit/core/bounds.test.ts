// bounds(curve): exact extremes, against dense sampling refined by golden section.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezier, bounds, graph, polyline, type Curve } from 'arcpace';
import { anyCurve } from '../../geometryArbitraries.js';

/**
 * Per coordinate, the least and greatest value from dense samples, with golden section around every sampled
 * local extreme (a dip narrower than the samples is still found if a sample sits on its slope).
 */
function bruteBounds(curve: Curve, samples: number): { min: number[]; max: number[] } {
  const dim = curve.dimension;
  const min = new Array<number>(dim).fill(Infinity), max = new Array<number>(dim).fill(-Infinity);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    for (let k = 0; k < dim; k++) {
      for (const sign of [1, -1]) {
        const f = (t: number) => sign * curve.point(segment, t)[k]!;
        const v = Array.from({ length: samples + 1 }, (_, i) => f(i / samples));
        let best = Infinity;
        for (let i = 0; i <= samples; i++) {
          if (!(v[i]! <= (i > 0 ? v[i - 1]! : Infinity) && v[i]! <= (i < samples ? v[i + 1]! : Infinity))) continue;
          let a = Math.max(0, (i - 1) / samples), b = Math.min(1, (i + 1) / samples);
          for (let it = 0; it < 80; it++) {
            const x1 = b - g * (b - a), x2 = a + g * (b - a);
            if (f(x1) <= f(x2)) b = x2; else a = x1;
          }
          best = Math.min(best, v[i]!, f(0.5 * (a + b)));
        }
        if (sign > 0) min[k] = Math.min(min[k]!, best); else max[k] = Math.max(max[k]!, -best);
      }
    }
  }
  return { min, max };
}

describe('bounds', () => {
  it('agrees with refined brute force on random curves in 2, 3 and 5 dimensions', { timeout: 60_000 }, () => {
    fc.assert(fc.property(anyCurve, (curve) => {
      const got = bounds(curve);
      const ref = bruteBounds(curve, 100);
      for (let k = 0; k < curve.dimension; k++) {
        const scale = 1 + Math.abs(ref.min[k]!) + Math.abs(ref.max[k]!);
        expect(Math.abs(got.min[k]! - ref.min[k]!)).toBeLessThanOrEqual(1e-12 * scale);
        expect(Math.abs(got.max[k]! - ref.max[k]!)).toBeLessThanOrEqual(1e-12 * scale);
      }
    }), { numRuns: 200 });
  });

  it('is exact where the answer is known', () => {
    // The Bézier (0,0) (0,1) (1,1) (1,0) peaks at y = 3/4 at t = 1/2.
    expect(bounds(bezier([[0, 0], [0, 1], [1, 1], [1, 0]]))).toEqual({ min: [0, 0], max: [1, 0.75] });
    expect(bounds(polyline([[3, -1, 2], [-4, 5, 2]]))).toEqual({ min: [-4, -1, 2], max: [3, 5, 2] });
    const cos = bounds(graph(Math.cos, 0, 2 * Math.PI, 7));
    expect(cos.min[0]).toBe(0);
    expect(cos.max[0]).toBe(2 * Math.PI);
    expect(cos.max[1]).toBe(1);
    expect(Math.abs(cos.min[1]! + 1)).toBeLessThan(1e-15);
  });

  it('refuses what is not a curve', () => {
    expect(() => bounds({} as never)).toThrow(new TypeError('bounds: curve must be a Curve (from catmullRom, hermite, bezier, polyline or graph), got an object'));
  });
});
