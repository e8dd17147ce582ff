/**
 * A polyline: straight segments between keyframes, C(t) = (1 − t)·p(i) + t·p(i+1). Its arc length is
 * exact from a single chord, which makes it the reference case for every length computation.
 */
import { checkBoolean, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, segmentRange } from './cubicCurve.js';

export interface PolylineOptions {
  /** Join the last keyframe back to the first. */
  closed?: boolean;
}

export function polyline(points: ArrayLike<PointLike>, options?: PolylineOptions): CubicCurve {
  const fn = 'polyline';
  const opts = checkOptions(fn, options);
  const closed = checkBoolean(fn, 'options.closed', opts.closed, false);
  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  const segments = closed ? n : n - 1;
  const coefficients = new Float64Array(segments * 4 * dim);
  const ends = new Float64Array(segments * dim);
  for (let i = 0; i < segments; i++) {
    const a = i * dim, b = ((i + 1) % n) * dim;
    const base = i * 4 * dim;
    for (let k = 0; k < dim; k++) {
      coefficients[base + k] = flat[a + k]!;
      coefficients[base + dim + k] = flat[b + k]! - flat[a + k]!;
      ends[i * dim + k] = flat[b + k]!;
    }
  }
  const affected = (index: number) => segmentRange(index - 1, index, segments, closed);
  return new CubicCurve(fn, dim, segments, closed, coefficients, ends, affected);
}
