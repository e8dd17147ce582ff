/**
 * fast-check arbitraries shared by the geometry tests: curves of every family in 2, 3 and 5 dimensions,
 * open and closed, with coincident keyframes and cusps mixed in.
 */
import fc from 'fast-check';
import { bezier, catmullRom, hermite, polyline, type Curve } from 'arcpace';

export const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
export const pointOf = (dim: number) => fc.array(coord, { minLength: dim, maxLength: dim });

/** Points with, now and then, a keyframe repeated (coincident keyframes). */
export function keyframes(dim: number, min: number, max: number): fc.Arbitrary<number[][]> {
  return fc.tuple(fc.array(pointOf(dim), { minLength: min, maxLength: max }), fc.array(fc.nat(), { maxLength: 2 }))
    .map(([pts, dups]) => {
      const out = pts.map((p) => [...p]);
      for (const d of dups) {
        const i = d % out.length;
        out.splice(i, 0, [...out[i]!]);
      }
      return out;
    });
}

/** A cubic Bézier with a cusp (C′ = 0) at t = 1/2, from small integers so that C′(1/2) is exactly zero. */
export function cuspCurve(dim: number): fc.Arbitrary<Curve> {
  // C′(t) = 3[(1−t)²u + 2(1−t)t·v + t²w] with u = b1 − b0, v = b2 − b1, w = b3 − b2 vanishes at t = 1/2
  // when u + 2v + w = 0.
  const ints = fc.array(fc.integer({ min: -20, max: 20 }), { minLength: dim, maxLength: dim });
  return fc.tuple(ints, ints, ints).map(([b0, u, v]) => {
    const b1 = b0.map((x, k) => x + u[k]!);
    const b2 = b1.map((x, k) => x + v[k]!);
    const b3 = b2.map((x, k) => x - u[k]! - 2 * v[k]!);
    return bezier([b0, b1, b2, b3]);
  });
}

export function curvesOf(dim: number): fc.Arbitrary<Curve> {
  const opts = fc.record({
    ends: fc.constantFrom('duplicate' as const, 'reflect' as const),
    closed: fc.boolean(),
    alpha: fc.constantFrom(0, 0.5, 1),
  });
  return fc.oneof(
    fc.tuple(keyframes(dim, 2, 8), opts).map(([p, o]) => catmullRom(p, o)),
    keyframes(dim, 2, 6).chain((p) => fc.array(pointOf(dim), { minLength: p.length, maxLength: p.length }).map((m) => hermite(p, m))),
    fc.integer({ min: 1, max: 3 }).chain((k) => fc.array(pointOf(dim), { minLength: 3 * k + 1, maxLength: 3 * k + 1 })).map((p) => bezier(p)),
    fc.tuple(keyframes(dim, 2, 6), fc.boolean()).map(([p, closed]) => polyline(p, { closed })),
    cuspCurve(dim),
  );
}

/** Curves of dimension 2, 3 or 5. */
export const anyCurve: fc.Arbitrary<Curve> = fc.constantFrom(2, 3, 5).chain((d) => curvesOf(d));
