// closestPoint's follower (issue 19): with options.near and options.within only the arc within that distance
// of near is searched, so a point followed frame to frame stays on its branch at a crossing, where the global
// nearest point jumps to the other branch. Checked on a figure-eight against the global search, and against a
// dense scan of the window's arc on random curves.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, closestPoint } from 'arcpace';

/** A figure-eight (Gerono's lemniscate) through 24 keyframes, closed: it crosses itself at the origin. */
const eight = () => catmullRom(Array.from({ length: 24 }, (_, i) => {
  const a = (2 * Math.PI * i) / 24;
  return [Math.cos(a), Math.sin(a) * Math.cos(a)];
}), { closed: true });

describe('the follower', () => {
  it('follows one branch through the crossing of a figure-eight, where the global nearest point jumps', () => {
    const path = arcLengthPath(eight());
    // A point moving along the branch through the crossing (s from 0.2 to 0.3), a little to its left.
    const steps = 200, offset = 0.08;
    let globalJumps = 0, followerJumps = 0;
    let prevGlobal = closestPoint(path, path.pointAt(0.2)).s, prev = prevGlobal;
    for (let i = 1; i <= steps; i++) {
      const s = 0.2 + (0.1 * i) / steps, p = path.pointAt(s), tan = path.tangentAt(s);
      const q = [p[0]! - offset * tan[1]!, p[1]! + offset * tan[0]!];
      const g = closestPoint(path, q).s;
      const f = closestPoint(path, q, { near: prev, within: 0.05 * path.length }).s;
      if (Math.abs(g - prevGlobal) > 0.1) globalJumps++;
      if (Math.abs(f - prev) > 0.01) followerJumps++;
      expect(Math.abs(f - s)).toBeLessThan(0.05);
      prevGlobal = g;
      prev = f;
    }
    expect(globalJumps).toBeGreaterThan(0);
    expect(followerJumps).toBe(0);
  });

  it('is the nearest point of the window\'s arc: no point of a dense scan of it is nearer, and it lies in it', () => {
    const coord = fc.integer({ min: -20, max: 20 });
    fc.assert(fc.property(
      fc.array(fc.tuple(coord, coord), { minLength: 3, maxLength: 8 }), fc.boolean(), fc.double({ min: 0, max: 1, noNaN: true }),
      fc.double({ min: 0.01, max: 0.6, noNaN: true }), fc.tuple(coord, coord),
      (keys, closed, near, frac, q) => {
        const path = arcLengthPath(catmullRom(keys, { closed }));
        fc.pre(path.length > 1);
        const within = frac * path.length;
        const hit = closestPoint(path, q, { near, within });
        // Its s within the window (going round on a closed curve).
        const gap = closed ? Math.min(Math.abs(hit.s - near), 1 - Math.abs(hit.s - near)) : Math.abs(hit.s - near);
        expect(gap * path.length).toBeLessThanOrEqual(within * (1 + 1e-9) + 1e-9);
        let best = Infinity;
        for (let i = 0; i <= 4000; i++) {
          let s = near - frac + (2 * frac * i) / 4000;
          if (closed) s -= Math.floor(s); else if (s < 0 || s > 1) continue;
          const p = path.pointAt(s);
          best = Math.min(best, Math.hypot(p[0]! - q[0], p[1]! - q[1]));
        }
        expect(hit.distance).toBeLessThanOrEqual(best + 1e-9 * path.length);
        // Never nearer than the global nearest point, and equal to it when the window holds the whole curve.
        const global = closestPoint(path, q);
        expect(hit.distance).toBeGreaterThanOrEqual(global.distance - 1e-12 * path.length);
        expect(closestPoint(path, q, { near, within: path.length }).distance).toBe(global.distance);
      }), { numRuns: 150 });
  });

  it('names what is wrong with its options', () => {
    const path = arcLengthPath(eight());
    expect(() => closestPoint(path, [0, 0], { near: 0.5 })).toThrow(/^closestPoint: options.near and options.within go together .* got only options.near$/);
    expect(() => closestPoint(path, [0, 0], { within: 1 })).toThrow(/got only options.within$/);
    expect(() => closestPoint(path, [0, 0], { near: 2, within: 1 })).toThrow(/^closestPoint: options.near must be from 0 to 1, got 2/);
    expect(() => closestPoint(path, [0, 0], { near: 0.5, within: -1 })).toThrow(/^closestPoint: options.within must be 0 or more/);
    expect(() => closestPoint(path, [0, 0], { near: 0.5, within: NaN })).toThrow(/options.within/);
    // within 0: the point at near itself.
    const at = closestPoint(path, [3, 3], { near: 0.3, within: 0 });
    expect(at.s).toBeCloseTo(0.3, 9);
  });
});
