// spacedPoints: equal arc length between neighbours, against an independent quadrature.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, polyline, spacedPoints } from 'arcpace';
import { bruteLength } from '../../bruteForce.js';
import { anyCurve } from '../../geometryArbitraries.js';

describe('spacedPoints', () => {
  it('spaces points equally to 1e-12 of the length with the exact method (2, 3, 5 dimensions, closed, cusps)', { timeout: 120_000 }, () => {
    fc.assert(fc.property(anyCurve, fc.integer({ min: 2, max: 12 }), (curve, count) => {
      const path = arcLengthPath(curve);
      fc.pre(path.length > 1e-9);
      const pts = spacedPoints(path, count);
      expect(pts.length).toBe(count * curve.dimension);
      const params = Array.from({ length: count }, (_, i) => path.paramAt(i / (count - 1)));
      // The points are the path's own.
      params.forEach((p, i) => expect(Array.from(pts.subarray(i * curve.dimension, (i + 1) * curve.dimension))).toEqual(curve.point(p.segment, p.t)));
      const step = path.length / (count - 1);
      for (let i = 1; i < count; i++) {
        const a = params[i - 1]!, b = params[i]!;
        let arc = 0;
        for (let k = a.segment; k <= b.segment; k++) arc += bruteLength(curve, k, k === a.segment ? a.t : 0, k === b.segment ? b.t : 1);
        fc.pre(!Number.isNaN(arc)); // (a reference that would need more than its budget of panels)
        expect(Math.abs(arc - step)).toBeLessThanOrEqual(1e-12 * path.length);
      }
    }), { numRuns: 60 });
  });

  it('writes into out and returns it; ends included', () => {
    const path = arcLengthPath(polyline([[0, 0], [3, 4]]));
    const out = new Float64Array(8);
    expect(spacedPoints(path, 3, out)).toBe(out);
    expect(Array.from(out)).toEqual([0, 0, 1.5, 2, 3, 4, 0, 0]);
    const loop = spacedPoints(arcLengthPath(catmullRom([[0, 0], [1, 0], [1, 1], [0, 1]], { closed: true })), 5);
    expect(Array.from(loop.subarray(8))).toEqual([0, 0]);
  });

  it('refuses a bad count or out', () => {
    const path = arcLengthPath(polyline([[0, 0], [3, 4]]));
    expect(() => spacedPoints(path, 1)).toThrow(new RangeError('spacedPoints: count must be an integer from 2 to 8388608, got 1'));
    expect(() => spacedPoints(path, 2.5)).toThrow(RangeError);
    expect(() => spacedPoints(path, '3' as never)).toThrow(new TypeError('spacedPoints: count must be an integer, got "3"'));
    expect(() => spacedPoints(path, 3, new Float64Array(5))).toThrow(new RangeError('spacedPoints: out must hold 3 × 2 = 6 numbers, got 5'));
    expect(() => spacedPoints(path, 3, [0, 0, 0, 0, 0, 0] as never)).toThrow(new TypeError('spacedPoints: out must be a Float64Array or a Float32Array (for a three.js BufferAttribute), got an array of length 6'));
    expect(() => spacedPoints({} as never, 3)).toThrow(TypeError);
  });
});
