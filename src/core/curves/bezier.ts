/**
 * A chain of cubic Bézier segments. An open chain of k segments has 3k + 1 control points
 * b0 b1 b2 b3 b4 … where b(3i) are the keyframes the curve passes through and b(3i+1), b(3i+2) the handles;
 * a closed chain has 3k points and its last segment ends at b0.
 *   C(t) = (1−t)³·b0 + 3(1−t)²t·b1 + 3(1−t)t²·b2 + t³·b3
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putBezier } from './cubicCurve.js';

export interface BezierOptions {
  /** The last segment returns to the first control point; then the count is 3k instead of 3k + 1. */
  closed?: boolean;
}

/**
 * A chain of cubic Bézier segments from 3k + 1 control points: every third point is on the curve, the two
 * between are its handles (as in SVG's C command). With `closed`, 3k points: the last segment returns to the
 * first point.
 */
export function bezier(controlPoints: ArrayLike<PointLike>, options?: BezierOptions): CubicCurve {
  const fn = 'bezier';
  const closed = checkBoolean(fn, 'options.closed', checkOptions(fn, options).closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'controlPoints', controlPoints, closed ? 3 : 4);
  if (closed ? n % 3 !== 0 : n % 3 !== 1) {
    const shape = closed ? '3k (a closed chain of k segments)' : '3k + 1 (a chain of k segments)';
    throw new RangeError(`${fn}: controlPoints must number ${shape}, got ${n}`);
  }
  // Control point k belongs to segment floor(k / 3); a keyframe (k = 3i) also ends segment i − 1.
  const affected = (index: number): [number, number] => {
    const seg = Math.floor(index / 3);
    return [index % 3 === 0 ? seg - 1 : seg, seg];
  };
  const segment = (curve: CubicCurve, pts: Float64Array, i: number) => {
    // b0, b1, b2 start at 3i·dim, one point apart; b3 is the next keyframe (b0 again at the end of a loop).
    const a = 3 * i * dim, b = ((3 * i + 3) % n) * dim;
    for (let k = 0; k < dim; k++) putBezier(curve, i, k, pts[a + k]!, pts[a + dim + k]!, pts[a + 2 * dim + k]!, pts[b + k]!);
  };
  const curve = new CubicCurve(fn, dim, Math.floor(n / 3), closed, affected, { points: flat, segment, recipe: { options: { closed } } }, n);
  for (let i = 0; i < curve.segmentCount; i++) segment(curve, flat, i);
  return curve;
}
