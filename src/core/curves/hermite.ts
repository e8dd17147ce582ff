/**
 * Cubic Hermite splines (the lecture's "cspline"): each keyframe carries its own tangent.
 * Segment i interpolates p(i) → p(i+1) with tangents m(i), m(i+1) (with respect to t ∈ [0, 1]):
 *   C(t) = h00(t)·p0 + h10(t)·m0 + h01(t)·p1 + h11(t)·m1,  h00 = 2t³ − 3t² + 1, h10 = t³ − 2t² + t,
 *   h01 = −2t³ + 3t², h11 = t³ − t².
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putHermite, segmentRange } from './cubicCurve.js';

export interface HermiteOptions {
  /** Loop from the last keyframe back to the first. */
  closed?: boolean;
}

export function hermite(points: ArrayLike<PointLike>, tangents: ArrayLike<PointLike>, options?: HermiteOptions): CubicCurve {
  const fn = 'hermite';
  const opts = checkOptions(fn, options);
  const closed = checkBoolean(fn, 'options.closed', opts.closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  const tan = flattenPoints(fn, 'tangents', tangents, 0);
  if (tan.count !== n) {
    throw new RangeError(`${fn}: tangents must have one tangent per point (${n}), got ${tan.count}`);
  }
  if (tan.dimension !== dim) {
    throw new RangeError(`${fn}: tangents[0] has ${tan.dimension} coordinates, expected ${dim} like points[0]`);
  }
  const segments = closed ? n : n - 1;
  const coefficients = new Float64Array(segments * 4 * dim);
  const ends = new Float64Array(segments * dim);
  for (let i = 0; i < segments; i++) {
    const j = ((i + 1) % n) * dim;
    putHermite(coefficients, ends, i, dim, flat, i * dim, flat, j,
      tan.flat.subarray(i * dim, i * dim + dim), tan.flat.subarray(j, j + dim));
  }
  // Keyframe k (and its tangent) shapes the segments on either side of it.
  const affected = (index: number) => segmentRange(index - 1, index, segments, closed);
  return new CubicCurve(fn, dim, segments, closed, coefficients, ends, affected);
}
