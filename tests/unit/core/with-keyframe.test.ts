// curve.withKeyframe(index, point): the curve a moved keyframe makes, without building it again from all the
// keyframes — the same to the last bit as building it again, sharing nothing with the old curve.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, closestPoint, hermite, polyline, svgPath, updateArcLengthPath, type CubicCurve } from 'arcpace';
import { mulberry32 } from '../../../bench/curves.js';

type Make = (points: number[][]) => CubicCurve;

/** Every coefficient and end point, and what the curve says about itself. */
function identical(a: CubicCurve, b: CubicCurve): void {
  expect(Array.from(a.coefficients)).toEqual(Array.from(b.coefficients));
  expect(Array.from(a.ends)).toEqual(Array.from(b.ends));
  expect([a.dimension, a.segmentCount, a.closed]).toEqual([b.dimension, b.segmentCount, b.closed]);
  for (let k = 0; k < Math.min(4, a.closed ? a.segmentCount : a.segmentCount + 1); k++) expect(a.segmentsAffectedBy(k)).toEqual(b.segmentsAffectedBy(k));
}

const families: [string, number, Make][] = [
  ['catmullRom', 2, (p) => catmullRom(p)],
  ['catmullRom reflect', 2, (p) => catmullRom(p, { ends: 'reflect' })],
  ['catmullRom closed centripetal', 3, (p) => catmullRom(p, { closed: true, alpha: 0.5 })],
  ['catmullRom chordal', 3, (p) => catmullRom(p, { alpha: 1 })],
  // (the tangents stay as they were: withKeyframe moves a point)
  ['hermite', 2, (p) => hermite(p, p.map((_, i) => [i, 1 - i]))],
  ['hermite closed', 2, (p) => hermite(p, p.map((_, i) => [-i, 0.5 * i]), { closed: true })],
  ['polyline', 2, (p) => polyline(p)],
  ['polyline closed', 3, (p) => polyline(p, { closed: true })],
];

describe('withKeyframe', () => {
  it('gives the curve that building again from all the keyframes gives, to the last bit (every family, any keyframe, onto its neighbour, chained)', () => {
    const coord = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    for (const [, dim, make] of families) {
      fc.assert(fc.property(fc.array(fc.array(coord, { minLength: dim, maxLength: dim }), { minLength: 2, maxLength: 9 }), fc.array(fc.tuple(fc.nat(), fc.array(coord, { minLength: dim, maxLength: dim }), fc.boolean()), { minLength: 1, maxLength: 6 }), (start, moves) => {
        const keys = start.map((p) => p.slice());
        let curve = make(keys);
        for (const [at, point, onto] of moves) {
          const k = at % keys.length, to = onto ? keys[(k + 1) % keys.length]!.slice() : point;
          const before = Array.from(curve.coefficients);
          const next = curve.withKeyframe(k, to);
          keys[k] = to.slice();
          identical(next, make(keys));
          // The old curve is as it was.
          expect(Array.from(curve.coefficients)).toEqual(before);
          curve = next;
        }
      }), { numRuns: 60 });
    }
  });

  it('keeps every version as it was, read in any order, after branches (the versions share one array)', () => {
    const next = mulberry32(0x7e5);
    const keys0 = Array.from({ length: 12 }, () => [next() * 10, next() * 10]);
    const versions: { curve: CubicCurve; keys: number[][] }[] = [{ curve: catmullRom(keys0, { closed: true, alpha: 0.5 }), keys: keys0 }];
    for (let i = 0; i < 60; i++) {
      // From any earlier version, not only the newest: a tree of versions.
      const from = versions[Math.floor(next() * versions.length)]!, k = Math.floor(next() * 12);
      const keys = from.keys.map((p) => p.slice());
      keys[k] = [next() * 10, next() * 10];
      versions.push({ curve: from.curve.withKeyframe(k, keys[k]!), keys });
    }
    for (let i = 0; i < 200; i++) {
      const v = versions[Math.floor(next() * versions.length)]!;
      identical(v.curve, catmullRom(v.keys, { closed: true, alpha: 0.5 }));
      const t = next(), s = Math.floor(next() * 12);
      expect(v.curve.point(s, t)).toEqual(catmullRom(v.keys, { closed: true, alpha: 0.5 }).point(s, t));
    }
  });

  it('leaves the old path answering for the old curve (undo), queried in turn with the new one, every method', () => {
    const next = mulberry32(0x0bd);
    for (const method of ['exact', 'spline', 'lerp'] as const) {
      const keys = Array.from({ length: 30 }, () => [next() * 100, next() * 100]);
      const c1 = catmullRom(keys), p1 = arcLengthPath(c1, { method });
      const c2 = c1.withKeyframe(14, [500, -500]);
      const p2 = updateArcLengthPath(p1, c2, ...c2.segmentsAffectedBy(14));
      const moved = keys.map((p) => p.slice());
      moved[14] = [500, -500];
      const f1 = arcLengthPath(catmullRom(keys), { method }), f2 = arcLengthPath(catmullRom(moved), { method });
      for (let i = 0; i < 40; i++) {
        // In turn: each read of one version swaps the other's segments out of the shared array.
        const s = next(), [path, fresh] = i % 2 ? [p1, f1] : [p2, f2];
        expect(path.pointAt(s)).toEqual(fresh.pointAt(s));
        expect(path.sAt(13, s)).toBe(fresh.sAt(13, s));
        expect(path.curvatureAt(s)).toBe(fresh.curvatureAt(s));
      }
      expect(p1.length).toBe(f1.length);
      expect(p2.length).toBe(f2.length);
    }
  });

  it('moves a Bézier chain\'s control points, keyframes and handles, open and closed', () => {
    const next = mulberry32(0xbe2);
    for (const closed of [false, true]) {
      const points = Array.from({ length: closed ? 12 : 13 }, () => [next() * 10, next() * 10]);
      let curve = bezier(points, { closed });
      for (let i = 0; i < 40; i++) {
        const k = Math.floor(next() * points.length), p = [next() * 10, next() * 10];
        curve = curve.withKeyframe(k, p);
        points[k] = p;
        identical(curve, bezier(points, { closed }));
      }
    }
  });

  it('drives a drag: withKeyframe, then updateArcLengthPath over segmentsAffectedBy, as a rebuild does', () => {
    const next = mulberry32(0xd2a);
    const keys = Array.from({ length: 200 }, () => [next() * 1000, next() * 1000]);
    let curve = catmullRom(keys, { closed: true });
    let path = arcLengthPath(curve);
    closestPoint(path, [500, 500]);
    for (let i = 0; i < 30; i++) {
      const k = Math.floor(next() * keys.length);
      keys[k] = [next() * 1000, next() * 1000];
      curve = curve.withKeyframe(k, keys[k]!);
      path = updateArcLengthPath(path, curve, ...curve.segmentsAffectedBy(k));
      const fresh = arcLengthPath(catmullRom(keys, { closed: true }));
      expect(Math.abs(path.length - fresh.length)).toBeLessThanOrEqual(1e-12 * fresh.length);
      const q = [next() * 1000, next() * 1000];
      expect(Math.abs(closestPoint(path, q).distance - closestPoint(fresh, q).distance)).toBeLessThanOrEqual(1e-9);
      for (const s of [0, 0.3, 0.77, 1]) {
        const [a, b] = [path.pointAt(s), fresh.pointAt(s)];
        expect(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!)).toBeLessThanOrEqual(1e-9 * fresh.length);
      }
    }
  });

  it('refuses what it cannot move, naming the argument', () => {
    const curve = catmullRom([[0, 0], [1, 0], [1, 1]]);
    expect(() => curve.withKeyframe(3, [0, 0])).toThrow(/catmullRom\.withKeyframe: index must be an integer from 0 to 2, got 3/);
    expect(() => curve.withKeyframe(-1, [0, 0])).toThrow(/index must be an integer from 0 to 2/);
    expect(() => curve.withKeyframe(1.5, [0, 0])).toThrow(/index must be an integer/);
    expect(() => curve.withKeyframe(0, [0, 0, 0])).toThrow(/point has 3 coordinates, expected 2/);
    expect(() => curve.withKeyframe(0, [0, Number.NaN])).toThrow(/point\[1\]/);
    expect(() => curve.withKeyframe(0, [1e200, 0])).toThrow(/point\[0\]/);
    expect(() => curve.withKeyframe(0, 5 as never)).toThrow(/point/);
    expect(() => bezier([[0, 0], [1, 0], [1, 1], [2, 1]]).withKeyframe(4, [0, 0])).toThrow(/bezier\.withKeyframe: index must be an integer from 0 to 3/);
  });

  it('moves a control point of a chain from svgPath (a Bézier chain)', () => {
    const moved = svgPath('M0 0 C 1 0 1 1 2 1 S 4 3 4 0').withKeyframe(2, [1.5, 2]);
    identical(moved, bezier([[0, 0], [1, 0], [1.5, 2], [2, 1], [3, 1], [4, 3], [4, 0]]));
  });
});
