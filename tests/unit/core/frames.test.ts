// frames: orthonormal, continuous, rotation-minimizing against another method, closed loops that match up.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, frames, hermite, polyline, type Curve, type MutablePoint } from 'arcpace';
import { referenceNormals } from '../../rmfReference.js';
import { curvesOf, cuspCurve, keyframes } from '../../geometryArbitraries.js';

const dot = (a: number[], b: number[]) => a.reduce((s, v, k) => s + v * b[k]!, 0);
const cross = (a: number[], b: number[]) => [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
/** The angle between two unit vectors, without acos's loss of digits near 0. */
const angle = (a: number[], b: number[]) => Math.atan2(Math.hypot(...cross(a, b)), dot(a, b));

/**
 * Keyframes the reference's uniform steps can resolve, by construction: a walk of 3 to 6 points whose steps
 * are 1 to 3 long and whose direction turns by at most 44° at each (an offset of at most 0.08·5·√3 ≈ 0.69 added to a unit vector). Random points (pointOf) make curves
 * with tight loops that the preconditions below reject 99 % of the time, so that a run could end on fast-check's
 * "too many pre-condition failures" (seed -1414721256 did).
 */
const gentleWalk = fc.array(fc.tuple(fc.integer({ min: 10, max: 30 }), fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 3, maxLength: 3 })), { minLength: 2, maxLength: 5 })
  .map((steps) => {
    const keys = [[0, 0, 0]];
    let dir = [1, 0, 0];
    for (const [length, turn] of steps) {
      const d = dir.map((v, k) => v + 0.08 * turn[k]!), len = Math.hypot(...d);
      dir = d.map((v) => v / len);
      const last = keys[keys.length - 1]!;
      keys.push(last.map((v, k) => v + (length / 10) * dir[k]!));
    }
    return keys;
  });

describe('frames', () => {
  it('are orthonormal and right-handed, with the path’s points and tangents (3-D, closed, cusps, coincident keyframes)', { timeout: 60_000 }, () => {
    fc.assert(fc.property(fc.oneof(curvesOf(3), cuspCurve(3)), fc.integer({ min: 2, max: 40 }), (curve, count) => {
      const path = arcLengthPath(curve);
      const f = frames(path, count);
      expect(f.length).toBe(count);
      f.forEach((fr, i) => {
        expect(fr.s).toBe(i === count - 1 ? 1 : i / (count - 1));
        const { tangent: t, normal: n, binormal: b } = fr;
        for (const v of [t, n, b!]) expect(Math.abs(Math.hypot(...v) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(dot(t, n))).toBeLessThan(1e-12);
        const txn = cross(t, n);
        b!.forEach((v, k) => expect(Math.abs(v - txn[k]!)).toBeLessThan(1e-12));
        const p = path.paramAt(fr.s);
        expect(fr.point).toEqual(curve.point(p.segment, p.t));
        const d = curve.derivative(p.segment, p.t), len = Math.hypot(...d);
        if (len > 1e-6 * Math.max(path.length, 1e-300)) d.forEach((v, k) => expect(Math.abs(v / len - t[k]!)).toBeLessThan(1e-9));
      });
    }), { numRuns: 150 });
  });

  it('agree with a rotation-method reference, to within that reference’s own error, whatever the count', { timeout: 120_000 }, () => {
    fc.assert(fc.property(gentleWalk, fc.constantFrom(0, 0.5, 1), fc.constantFrom(5, 17, 65), (keys, alpha, count) => {
      // Features the reference's uniform steps can resolve: keyframes apart (no segment too small for its
      // samples to see, where the frame may turn by anything), and a tangent that turns by under 0.3 rad per 1/400.
      const gaps = keys.slice(1).map((p, i) => Math.hypot(...p.map((v, k) => v - keys[i]![k]!)));
      fc.pre(Math.min(...gaps) > 0.01 * Math.max(...gaps));
      const path = arcLengthPath(catmullRom(keys, { alpha }));
      fc.pre(path.length > 1e-3);
      let before: number[] | null = null;
      for (let i = 0; i <= 400; i++) {
        const p = path.paramAt(i / 400), d = path.curve.derivative(p.segment, p.t), len = Math.hypot(...d);
        fc.pre(len > 0);
        const tan = d.map((v) => v / len);
        if (before) fc.pre(angle(before, tan) < 0.3);
        before = tan;
      }
      const f = frames(path, count);
      // The reference converges at first order: its error at N steps is about its change from N/2 to N.
      const n = 2 ** 15 - (2 ** 15 % (count - 1));
      const coarse = referenceNormals(path, count, f[0]!.normal, n / 2 - ((n / 2) % (count - 1)));
      const fine = referenceNormals(path, count, f[0]!.normal, n);
      f.forEach((fr, i) => expect(angle(fr.normal, fine[i]!)).toBeLessThan(2 * angle(coarse[i]!, fine[i]!) + 1e-7));
    }), { numRuns: 8 });
  });

  it('do not flip at an inflection: a planar S keeps its normal on the plane’s normal', () => {
    const s = arcLengthPath(bezier([[0, 0, 0], [1, 2, 0], [2, -2, 0], [3, 0, 0]]));
    for (const fr of frames(s, 50, { up: [0, 0, 1] })) {
      expect(fr.normal[2]).toBeGreaterThan(1 - 1e-12);
      expect(Math.abs(fr.binormal![2]!)).toBeLessThan(1e-12);
    }
  });

  it('follow `up` at the start, or lean on the axis least aligned with the tangent', () => {
    const line = arcLengthPath(polyline([[0, 0, 0], [1, 1, 0]]));
    const f = frames(line, 3, { up: [0, 0, 5] });
    expect(f[0]!.normal).toEqual([0, 0, 1]);
    expect(f[2]!.normal.map((v) => Math.round(v * 1e12) / 1e12)).toEqual([0, 0, 1]);
    // Without up (or up along the tangent), z is the axis least aligned with (1, 1, 0)/√2.
    expect(frames(line, 2)[0]!.normal).toEqual([0, 0, 1]);
    expect(frames(line, 2, { up: [2, 2, 0] })[0]!.normal).toEqual([0, 0, 1]);
  });

  it('match up on a closed curve: the last frame is the first', { timeout: 60_000 }, () => {
    fc.assert(fc.property(keyframes(3, 3, 7), fc.constantFrom(0, 0.5), (keys, alpha) => {
      const path = arcLengthPath(catmullRom(keys, { closed: true, alpha }));
      fc.pre(path.length > 1e-3);
      const f = frames(path, 33);
      const a = f[0]!, z = f[32]!;
      fc.pre(angle(a.tangent, z.tangent) < 1e-9); // a loop whose tangent is continuous where it closes
      expect(angle(a.normal, z.normal)).toBeLessThan(1e-9);
    }), { numRuns: 40 });
    // The twist is spread evenly along s: the closed curve's frames are those of the same curve drawn open
    // (a Hermite chain with the loop's tangents) turned about the tangent by −φ·s, φ the open one's mismatch.
    const keys = [[0, 0, 0], [3, 0, 1], [2, 2, -1], [0, 1, 2], [-1, 0.5, 0]];
    const tangents = keys.map((_, i) => keys[(i + 1) % 5]!.map((v, k) => (v - keys[(i + 4) % 5]![k]!) / 2));
    const closed = frames(arcLengthPath(catmullRom(keys, { closed: true })), 9);
    const open = frames(arcLengthPath(hermite([...keys, keys[0]!], [...tangents, tangents[0]!])), 9);
    const about = (fr: (typeof open)[number], n: number[]) => Math.atan2(dot(cross(fr.normal, n), fr.tangent), dot(fr.normal, n));
    const phi = about(open[0]!, open[8]!.normal); // from the first normal to the last, about the tangent
    expect(Math.abs(phi)).toBeGreaterThan(0.01); // this loop does twist
    open.forEach((fr, i) => {
      const turned = about(fr, closed[i]!.normal);
      expect(Math.abs(turned + phi * fr.s)).toBeLessThan(1e-7);
    });
  });

  it('on a helix, turn against the Frenet frame at the rate of its torsion', () => {
    // C(u) = (cos u, sin u, c·u) on u ∈ [0, 4π] (one segment): κ and τ are constant, τ = c / (1 + c²), and
    // an RMF normal turns about the tangent, relative to Frenet's, by −τ per unit of arc length.
    const c = 0.5, U = 4 * Math.PI;
    const helix: Curve = {
      dimension: 3, segmentCount: 1, closed: false,
      point<O extends MutablePoint = number[]>(_s: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = U * t;
        o[0] = Math.cos(u); o[1] = Math.sin(u); o[2] = c * u;
        return o;
      },
      derivative<O extends MutablePoint = number[]>(_s: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = U * t;
        o[0] = -U * Math.sin(u); o[1] = U * Math.cos(u); o[2] = U * c;
        return o;
      },
      segmentsAffectedBy: () => [0, 0],
    };
    const path = arcLengthPath(helix);
    const tau = c / (1 + c * c), length = U * Math.sqrt(1 + c * c);
    const f = frames(path, 9);
    const frenet = (fr: (typeof f)[number]) => {
      const u = U * fr.s, N = [-Math.cos(u), -Math.sin(u), 0];
      return { N, B: cross(fr.tangent, N) };
    };
    const start = frenet(f[0]!), a0 = Math.atan2(dot(f[0]!.normal, start.B), dot(f[0]!.normal, start.N));
    for (const fr of f) {
      const { N, B } = frenet(fr);
      const a = Math.atan2(dot(fr.normal, B), dot(fr.normal, N));
      const want = a0 - tau * length * fr.s;
      expect(Math.abs(Math.atan2(Math.sin(a - want), Math.cos(a - want)))).toBeLessThan(1e-7);
    }
  });

  it('2-D: the tangent and its left normal; no binormal', () => {
    const f = frames(arcLengthPath(catmullRom([[0, 0], [1, 1], [2, 0]])), 5);
    for (const fr of f) {
      expect(fr.normal).toEqual([-fr.tangent[1]!, fr.tangent[0]!]);
      expect(fr.binormal).toBeUndefined();
    }
    expect(f[0]!.tangent.map((v) => +v.toFixed(12))).toEqual([0.707106781187, 0.707106781187]);
  });

  it('where the curve stands still or is one point: the direction it leaves in, never NaN', () => {
    const corner = frames(arcLengthPath(bezier([[0, 0, 0], [0, 0, 0], [1, 1, 0], [2, 0, 0]])), 4);
    expect(corner[0]!.tangent.map((v) => +v.toFixed(12))).toEqual([0.707106781187, 0.707106781187, 0]);
    const dot3 = frames(arcLengthPath(polyline([[1, 2, 3], [1, 2, 3]])), 3);
    for (const fr of dot3) expect([...fr.tangent, ...fr.normal, ...fr.binormal!].every(Number.isFinite)).toBe(true);
    const dups = frames(arcLengthPath(catmullRom([[0, 0], [0, 0], [1, 0], [1, 0], [2, 1]], { alpha: 0.5 })), 9);
    for (const fr of dups) expect(Math.abs(Math.hypot(...fr.tangent) - 1)).toBeLessThan(1e-12);
  });

  it('refuses other dimensions, a bad count or a bad up', () => {
    const p3 = arcLengthPath(polyline([[0, 0, 0], [1, 0, 0]]));
    expect(() => frames(arcLengthPath(polyline([[0, 0, 0, 0, 0], [1, 2, 3, 4, 5]])), 3))
      .toThrow(new RangeError('frames: frames are defined for 2-D and 3-D curves, got a curve of dimension 5'));
    expect(() => frames(p3, 1)).toThrow(new RangeError('frames: count must be an integer from 2 to 16777216, got 1'));
    expect(() => frames(p3, 3, { up: [0, 0, 0] })).toThrow(new RangeError('frames: options.up must not be the zero vector'));
    expect(() => frames(p3, 3, { up: [0, 1] })).toThrow(new RangeError('frames: options.up must have 3 coordinates, got 2'));
    expect(() => frames(p3, 3, { up: [0, NaN, 1] })).toThrow(new RangeError('frames: options.up[1] must be a finite number, got NaN'));
    expect(() => frames(arcLengthPath(polyline([[0, 0], [1, 0]])), 3, { up: [0, 0, 1] })).toThrow(/options.up is for 3-D curves/);
    expect(() => frames(p3, 3, 'up' as never)).toThrow(new TypeError('frames: options must be an object, got "up"'));
  });
});
