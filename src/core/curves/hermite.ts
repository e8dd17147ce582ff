/**
 * Cubic Hermite splines (the lecture's "cspline"): each keyframe carries its own tangent.
 * Segment i interpolates p(i) → p(i+1) with tangents m(i), m(i+1) (with respect to t ∈ [0, 1]):
 *   C(t) = h00(t)·p0 + h10(t)·m0 + h01(t)·p1 + h11(t)·m1,  h00 = 2t³ − 3t² + 1, h10 = t³ − 2t² + t,
 *   h01 = −2t³ + 3t², h11 = t³ − t².
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putHermite } from './cubicCurve.js';

export interface HermiteOptions {
  /** Loop from the last keyframe back to the first. */
  closed?: boolean;
}

/**
 * A cubic Hermite chain through `points`, with `tangents[i]` the velocity dC/dt at point i (curve units per
 * unit of t; a segment runs t = 0 … 1). A zero tangent makes the curve stop there.
 */
export function hermite(points: ArrayLike<PointLike>, tangents: ArrayLike<PointLike>, options?: HermiteOptions): CubicCurve {
  const fn = 'hermite';
  const closed = checkBoolean(fn, 'options.closed', checkOptions(fn, options).closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  const tan = flattenPoints(fn, 'tangents', tangents, 0);
  if (tan.count !== n) {
    throw new RangeError(`${fn}: tangents must have one tangent per point (${n}), got ${tan.count}`);
  }
  if (tan.dimension !== dim) {
    throw new RangeError(`${fn}: tangents[0] has ${tan.dimension} coordinates, expected ${dim} like points[0]`);
  }
  // Keyframe k (and its tangent) shapes the segments on either side of it.
  const m = tan.flat;
  const segment = (curve: CubicCurve, pts: Float64Array, i: number) => {
    const a = i * dim, b = ((i + 1) % n) * dim;
    for (let k = 0; k < dim; k++) putHermite(curve, i, k, pts[a + k]!, pts[b + k]!, m[a + k]!, m[b + k]!);
  };
  const curve = new CubicCurve(fn, dim, closed ? n : n - 1, closed, (index) => [index - 1, index], { points: flat, segment, recipe: { options: { closed }, tangents: m } });
  for (let i = 0; i < curve.segmentCount; i++) segment(curve, flat, i);
  return curve;
}
