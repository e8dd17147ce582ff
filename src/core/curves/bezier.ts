/**
 * A chain of cubic Bézier segments. An open chain of k segments has 3k + 1 control points
 * b0 b1 b2 b3 b4 … where b(3i) are the keyframes the curve passes through and b(3i+1), b(3i+2) the handles;
 * a closed chain has 3k points and its last segment ends at b0.
 *   C(t) = (1−t)³·b0 + 3(1−t)²t·b1 + 3(1−t)t²·b2 + t³·b3
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putBezier, segmentRange } from './cubicCurve.js';

export interface BezierOptions {
  /** The last segment returns to the first control point; then the count is 3k instead of 3k + 1. */
  closed?: boolean;
}

export function bezier(controlPoints: ArrayLike<PointLike>, options?: BezierOptions): CubicCurve {
  const fn = 'bezier';
  const opts = checkOptions(fn, options);
  const closed = checkBoolean(fn, 'options.closed', opts.closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'controlPoints', controlPoints, closed ? 3 : 4);
  if (closed ? n % 3 !== 0 : n % 3 !== 1) {
    const shape = closed ? '3k (a closed chain of k segments)' : '3k + 1 (a chain of k segments)';
    throw new RangeError(`${fn}: controlPoints must number ${shape}, got ${n}`);
  }
  const segments = closed ? n / 3 : (n - 1) / 3;
  const coefficients = new Float64Array(segments * 4 * dim);
  const ends = new Float64Array(segments * dim);
  for (let i = 0; i < segments; i++) {
    const i0 = 3 * i;
    putBezier(coefficients, ends, i, dim, flat, i0 * dim, (i0 + 1) * dim, (i0 + 2) * dim, ((i0 + 3) % n) * dim);
  }
  // Control point k belongs to segment floor(k / 3); a keyframe (k = 3i) also ends segment i − 1.
  const affected = (index: number) => {
    const seg = Math.floor(index / 3);
    return segmentRange(index % 3 === 0 ? seg - 1 : seg, seg, segments, closed);
  };
  return new CubicCurve(fn, dim, segments, closed, coefficients, ends, affected);
}
