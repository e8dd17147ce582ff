/**
 * A polyline: straight segments between keyframes, C(t) = (1 − t)·p(i) + t·p(i+1). Its arc length is
 * exact from a single chord, which makes it the reference case for every length computation.
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, put } from './cubicCurve.js';

export interface PolylineOptions {
  /** Join the last keyframe back to the first. */
  closed?: boolean;
}

/**
 * Straight segments between neighbouring points, each a cubic that moves at constant speed: arc length is the
 * sum of the sides, and every keyframe is a corner.
 */
export function polyline(points: ArrayLike<PointLike>, options?: PolylineOptions): CubicCurve {
  const fn = 'polyline';
  const closed = checkBoolean(fn, 'options.closed', checkOptions(fn, options).closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  // Keyframe k is an end of the segments on either side of it.
  const segment = (curve: CubicCurve, pts: Float64Array, i: number) => {
    const a = i * dim, b = ((i + 1) % n) * dim;
    for (let k = 0; k < dim; k++) put(curve, i, k, pts[a + k]!, pts[b + k]! - pts[a + k]!, 0, 0, pts[b + k]!);
  };
  const curve = new CubicCurve(fn, dim, closed ? n : n - 1, closed, (index) => [index - 1, index], { points: flat, segment, recipe: { options: { closed } } });
  for (let i = 0; i < curve.segmentCount; i++) segment(curve, flat, i);
  return curve;
}
