// closestPoint after a drag: the index a partial update carries to the new curve (refitted, not rebuilt)
// answers as an index built from scratch on the same curve does; so does the finer index that replaces a
// curve's first one after enough queries.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, closestPoint, hermite, polyline, updateArcLengthPath, type Curve, type CubicCurve } from 'arcpace';
import { mulberry32, randomKeyframes } from '../../../bench/curves.js';

type Make = (points: number[][]) => CubicCurve;

/** Same answer to 1e-12 of the length (the nearest point is exact: only its last bits may differ), at the same distance. */
function same(a: ReturnType<typeof closestPoint>, b: ReturnType<typeof closestPoint>, length: number, reach: number): void {
  expect(Math.abs(a.distance - b.distance)).toBeLessThanOrEqual(1e-12 * (length + reach));
  // Two points at the same distance (a tie) may both be right; otherwise the same point.
  if (Math.abs(a.s - b.s) > 1e-12) {
    expect(Math.abs(a.distance - b.distance)).toBeLessThanOrEqual(32 * Number.EPSILON * reach);
  }
}

/**
 * Drags: each moves one keyframe (onto its neighbour sometimes, or far), makes the curve anew from all
 * keyframes, updates the path in the segments it shapes, and queries it; the same queries on the same curve
 * built again (a new object: its own index, from scratch) must agree. The old path is queried too, after
 * its index moved on.
 */
function drags(make: Make, start: number[][], seed: number, steps: number, queries: number): number {
  const next = mulberry32(seed);
  const keys = start.map((p) => p.slice());
  let path = arcLengthPath(make(keys));
  let reach = Math.max(...keys.flat().map(Math.abs));
  const query = () => keys[0]!.map(() => (next() * 1.4 - 0.2) * reach);
  closestPoint(path, query());
  let checked = 0;
  for (let step = 0; step < steps; step++) {
    const before = keys.map((p) => p.slice());
    const k = Math.floor(next() * keys.length), r = next();
    if (r < 0.15 && keys.length > 1) keys[k] = keys[(k + 1) % keys.length]!.slice();
    else if (r < 0.25) keys[k] = keys[k]!.map((v) => v * -3);
    else keys[k] = keys[k]!.map((v) => v + (next() - 0.5) * 0.2 * reach);
    reach = Math.max(reach, ...keys[k]!.map(Math.abs));
    const curve = make(keys), [a, b] = curve.segmentsAffectedBy(k), old = path;
    path = updateArcLengthPath(path, curve, a, b);
    const fresh = arcLengthPath(make(keys));
    for (let i = 0; i < queries; i++) {
      const q = query();
      same(closestPoint(path, q), closestPoint(fresh, q), path.length, reach);
      checked++;
    }
    // The old path keeps answering for its own curve.
    if (step % 7 === 0) {
      const q = query(), oldFresh = arcLengthPath(make(before));
      same(closestPoint(old, q), closestPoint(oldFresh, q), old.length, reach);
    }
  }
  return checked;
}

const circle = (n: number, dim = 2) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n;
  return dim === 2 ? [Math.cos(a) * 100, Math.sin(a) * 100] : [Math.cos(a) * 100, Math.sin(a) * 100, i * 3];
});

describe('closestPoint after updateArcLengthPath', () => {
  it('answers as a rebuild from scratch, drag after drag, on open and closed Catmull-Rom, polylines, Hermite corners and Bézier cusps', { timeout: 120_000 }, () => {
    let checked = 0;
    checked += drags((p) => catmullRom(p), randomKeyframes(60, 0x51), 1, 40, 8);
    checked += drags((p) => catmullRom(p, { closed: true, alpha: 0.5 }), circle(40), 2, 40, 8);
    checked += drags((p) => catmullRom(p, { ends: 'reflect' }), circle(30, 3), 3, 30, 8);
    checked += drags((p) => polyline(p, { closed: true }), randomKeyframes(50, 0x52), 4, 40, 8);
    // Corners: every tangent zero, so each segment is straight and stops at both ends.
    checked += drags((p) => hermite(p, p.map((x) => x.map(() => 0))), randomKeyframes(30, 0x53), 5, 30, 8);
    // Random control points: loops, and handles that cross (near-cusps).
    checked += drags((p) => bezier(p), randomKeyframes(31, 0x54), 6, 40, 8);
    expect(checked).toBeGreaterThanOrEqual(1500);
  });

  it('agrees with a rebuild on random curves and random drags (property)', { timeout: 120_000 }, () => {
    fc.assert(fc.property(fc.integer({ min: 2, max: 40 }), fc.integer(), fc.boolean(), (n, seed, closed) => {
      const keys = randomKeyframes(n + (closed ? 1 : 0), seed >>> 0, 1000);
      drags((p) => catmullRom(p, { closed }), keys, seed, 6, 3);
    }), { numRuns: 60 });
  });

  it('carries the index through a long drag (past the refit limit it builds anew) and across a change of scale', () => {
    // 300 drags of one keyframe on 40 segments: more than half the pieces refitted many times over.
    const checked = drags((p) => catmullRom(p), randomKeyframes(41, 0x55, 1), 7, 300, 1);
    expect(checked).toBe(300);
    // A keyframe dragged from 1 to 1e6 and back: the largest coordinate crosses powers of two.
    const keys = [[0, 0], [1, 0], [1, 1], [0, 1]];
    let path = arcLengthPath(catmullRom(keys));
    closestPoint(path, [0.5, 0.5]);
    for (const x of [2, 1e3, 1e6, 0.5, 1]) {
      keys[2] = [x, x];
      const curve = catmullRom(keys);
      path = updateArcLengthPath(path, curve, ...curve.segmentsAffectedBy(2));
      for (const q of [[0.5, 0.5], [x, 0], [-3, 2 * x]]) same(closestPoint(path, q), closestPoint(arcLengthPath(catmullRom(keys)), q), path.length, Math.max(x, 3));
    }
  });

  it('refits every range when one edit updates the same new curve twice (two keyframes moved: found in review)', () => {
    const P = Array.from({ length: 40 }, (_, i) => [i, Math.sin(i)]);
    let path = arcLengthPath(catmullRom(P));
    closestPoint(path, [0, 0]);
    const Q = P.map((p) => p.slice());
    Q[5] = [5, 20];
    Q[30] = [30, 20];
    const moved = catmullRom(Q);
    for (const k of [5, 30]) path = updateArcLengthPath(path, moved, ...moved.segmentsAffectedBy(k));
    const fresh = arcLengthPath(catmullRom(Q));
    for (const q of [[30, 19.5], [5, 19.5], [17, 0]]) same(closestPoint(path, q), closestPoint(fresh, q), path.length, 40);
  });

  it('refits a curve that is not a cubic chain from its new pieces only (a leaf holds four: found in review)', () => {
    // Quadratic segments through your own Curve: searched through stand-ins, whose boxes come from the pieces.
    const make = (segs: number[][][]): Curve => ({
      dimension: 2, segmentCount: segs.length, closed: false,
      point: (k: number, t: number, out: number[] = [0, 0]) => {
        const [p, q, r] = segs[k]!;
        for (let d = 0; d < 2; d++) out[d] = (1 - t) * (1 - t) * p![d]! + 2 * (1 - t) * t * q![d]! + t * t * r![d]!;
        return out;
      },
      derivative: (k: number, t: number, out: number[] = [0, 0]) => {
        const [p, q, r] = segs[k]!;
        for (let d = 0; d < 2; d++) out[d] = 2 * (1 - t) * (q![d]! - p![d]!) + 2 * t * (r![d]! - q![d]!);
        return out;
      },
      segmentsAffectedBy: (i: number) => [Math.max(0, i - 1), Math.min(segs.length - 1, i)],
    }) as Curve;
    const A = [[[0, 0], [0.5, 0], [1, 0]], [[-3, 0], [-3, 100], [-3, 200]]];
    const B = [[[0, 0], [0, 50], [0, 100]], [[-3, 0], [-3, 100], [-3, 200]]];
    const pA = arcLengthPath(make(A));
    closestPoint(pA, [0, 0]);
    const pB = updateArcLengthPath(pA, make(B), 0, 0);
    for (const q of [[-1, 95], [0.5, 50], [-2, 10]]) same(closestPoint(pB, q), closestPoint(arcLengthPath(make(B)), q), pB.length, 200);
  });

  it('answers the same before and after a curve\'s finer index replaces its first one', () => {
    const path = arcLengthPath(catmullRom(randomKeyframes(200, 0x56)));
    const next = mulberry32(0x57);
    const queries = Array.from({ length: 600 }, () => [next() * 1200 - 100, next() * 1200 - 100]);
    // The first index serves until it has answered an eighth of its pieces' count (about 400 here).
    const first = queries.map((q) => closestPoint(path, q));
    const again = queries.map((q) => closestPoint(path, q));
    for (let i = 0; i < queries.length; i++) same(first[i]!, again[i]!, path.length, 1100);
  });
});
