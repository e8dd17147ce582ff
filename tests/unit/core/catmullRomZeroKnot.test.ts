// Issue 11, defect 4: centripetal and chordal Catmull-Rom keep a zero knot interval zero at every scale.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom } from 'arcpace';
import { keyframes } from '../../geometryArbitraries.js';

describe('catmullRom: a zero knot interval stays zero (defect 4)', () => {
  it('the issue’s keys [[0,0],[1,0],[1,0],[2,0]] with α = 1, at scale 1 and 1e-3: no loop, the repeated key stepped over', () => {
    for (const scale of [1, 1e-3]) {
      const keys = [[0, 0], [1, 0], [1, 0], [2, 0]].map((p) => p.map((v) => v * scale));
      const curve = catmullRom(keys, { alpha: 1 });
      const path = arcLengthPath(curve);
      expect(Math.abs(path.length - 2 * scale) / scale).toBeLessThan(1e-12);
      expect(path.segmentStarts[1]).toBe(path.segmentStarts[2]);
      for (let k = 0; k < 3; k++) for (let i = 0; i <= 20; i++) {
        const [x, y] = curve.point(k, i / 20) as [number, number];
        expect(y).toBe(0);
        expect(x).toBeGreaterThanOrEqual(0);
        expect(x).toBeLessThanOrEqual(2 * scale);
      }
    }
  });

  it('is the same curve at every scale from 1e-150 to 1e150, repeated keyframes included (α = 0.5 and 1)', () => {
    // Scales that are powers of two, so that scaling the keyframes is exact and only the curve's own
    // arithmetic can differ (near-coincident keyframes make a decimal scale's rounding matter).
    fc.assert(fc.property(keyframes(2, 3, 7), fc.constantFrom(0.5, 1), fc.integer({ min: -498, max: 491 }), fc.boolean(), (keys, alpha, e, closed) => {
      // |coordinates| < 1, so < 1e150 once scaled; none below 1e-140, so none subnormal once scaled (where
      // halving is not exact either).
      const unitKeys = keys.map((p) => p.map((v) => (Math.abs(v) < 1e-140 ? 0 : v / 128)));
      const sigma = 2 ** e;
      const unit = catmullRom(unitKeys, { alpha, closed });
      const big = catmullRom(unitKeys.map((p) => p.map((v) => v * sigma)), { alpha, closed });
      let worst = 0, size = 0;
      for (let k = 0; k < unit.segmentCount; k++) for (const t of [0.1, 0.37, 0.5, 0.81]) {
        const a = unit.point(k, t), b = big.point(k, t);
        a.forEach((v, i) => { worst = Math.max(worst, Math.abs(b[i]! / sigma - v)); size = Math.max(size, Math.abs(v)); });
      }
      expect(worst).toBeLessThanOrEqual(1e-12 * (1 + size));
    }), { numRuns: 200 });
  });

  it('a segment between two equal keyframes has no length, at α = 0.5 and 1', () => {
    fc.assert(fc.property(keyframes(2, 2, 6), fc.nat(), fc.constantFrom(0.5, 1), (keys, at, alpha) => {
      const i = at % keys.length;
      const dup = [...keys.slice(0, i + 1), [...keys[i]!], ...keys.slice(i + 1)];
      const curve = catmullRom(dup, { alpha });
      // (== on each coordinate: the point may be +0 where the keyframe says −0)
      for (const t of [0, 0.3, 0.7, 1]) curve.point(i, t).forEach((v, k) => expect(v === dup[i]![k]!).toBe(true));
    }), { numRuns: 200 });
  });
});
