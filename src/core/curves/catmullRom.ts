/**
 * Catmull-Rom splines through keyframes, uniform (alpha 0, the lecture's), centripetal (0.5) or chordal (1).
 *
 * Segment i runs from keyframe p(i) to p(i+1) and is shaped by its neighbours p(i−1) and p(i+2). It is
 * built in Hermite form with the tangents of the non-uniform Catmull-Rom spline (Barry & Goldman 1988,
 * as written by Yuksel, Schaefer & Keyser 2011), with knot intervals d_j = |p(j+1) − p(j)|^alpha:
 *   m1 = d1 · ((p1 − p0)/d0 − (p2 − p0)/(d0 + d1) + (p2 − p1)/d1)
 *   m2 = d1 · ((p2 − p1)/d1 − (p3 − p1)/(d1 + d2) + (p3 − p2)/d2)
 * With alpha = 0 every d is 1 and this is the lecture's matrix form, tangents (p(i+1) − p(i−1)) / 2.
 *
 * Ends of an open curve: 'duplicate' (the lecture's convention) repeats the end keyframe, so the first
 * segment uses p0, p0, p1, p2 and the last p(n−3), p(n−2), p(n−1), p(n−1); 'reflect' uses the mirror
 * image 2·p0 − p1 (and 2·p(n−1) − p(n−2)), as three.js does. A zero knot interval (coincident keyframes,
 * or a duplicated end with alpha > 0) borrows the segment's own interval, which keeps the tangent finite.
 */
import { DEFAULTS } from '../defaults.js';
import { checkBoolean, checkFinite, checkOptions, flattenPoints, show } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putHermite, segmentRange } from './cubicCurve.js';

export interface CatmullRomOptions {
  /** 'duplicate' (default, the lecture's) or 'reflect' (three.js's) for the missing end neighbours. */
  ends?: 'duplicate' | 'reflect';
  /** Loop back from the last keyframe to the first (the lecture's "looping"). */
  closed?: boolean;
  /** Knot exponent from 0 to 1: 0 uniform (default), 0.5 centripetal, 1 chordal. */
  alpha?: number;
}

export function catmullRom(points: ArrayLike<PointLike>, options?: CatmullRomOptions): CubicCurve {
  const fn = 'catmullRom';
  const opts = checkOptions(fn, options);
  const closed = checkBoolean(fn, 'options.closed', opts.closed, false);
  const ends = opts.ends ?? DEFAULTS.ends;
  if (ends !== 'duplicate' && ends !== 'reflect') {
    throw new RangeError(`${fn}: options.ends must be 'duplicate' or 'reflect', got ${show(ends)}`);
  }
  const alpha = opts.alpha === undefined ? DEFAULTS.alpha : checkFinite(fn, 'options.alpha', opts.alpha);
  if (alpha < 0 || alpha > 1) throw new RangeError(`${fn}: options.alpha must be from 0 to 1, got ${show(alpha)}`);

  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  const segments = closed ? n : n - 1;
  // Keyframes with one virtual neighbour on each side: ext[j + 1] = p(j) for j = −1 … n.
  const ext = new Float64Array((n + 3) * dim);
  ext.set(flat, dim);
  for (let k = 0; k < dim; k++) {
    const first = flat[k]!, second = flat[dim + k]!;
    const last = flat[(n - 1) * dim + k]!, before = flat[(n - 2) * dim + k]!;
    if (closed) {
      ext[k] = last;
      ext[(n + 1) * dim + k] = first;
      ext[(n + 2) * dim + k] = second;
    } else if (ends === 'duplicate') {
      ext[k] = first;
      ext[(n + 1) * dim + k] = last;
    } else {
      ext[k] = 2 * first - second;
      ext[(n + 1) * dim + k] = 2 * last - before;
    }
  }

  const coefficients = new Float64Array(segments * 4 * dim);
  const endPoints = new Float64Array(segments * dim);
  const m1 = new Float64Array(dim);
  const m2 = new Float64Array(dim);
  for (let i = 0; i < segments; i++) {
    // Indices into ext of p(i−1), p(i), p(i+1), p(i+2).
    const j0 = i * dim, j1 = (i + 1) * dim, j2 = (i + 2) * dim, j3 = (i + 3) * dim;
    if (alpha === 0) {
      for (let k = 0; k < dim; k++) {
        m1[k] = (ext[j2 + k]! - ext[j0 + k]!) / 2;
        m2[k] = (ext[j3 + k]! - ext[j1 + k]!) / 2;
      }
    } else {
      const d1raw = knot(ext, j1, j2, dim, alpha);
      const d1 = d1raw > 0 ? d1raw : 1;
      let d0 = knot(ext, j0, j1, dim, alpha);
      let d2 = knot(ext, j2, j3, dim, alpha);
      if (!(d0 > 0)) d0 = d1;
      if (!(d2 > 0)) d2 = d1;
      for (let k = 0; k < dim; k++) {
        const p0 = ext[j0 + k]!, p1 = ext[j1 + k]!, p2 = ext[j2 + k]!, p3 = ext[j3 + k]!;
        m1[k] = d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
        m2[k] = d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
      }
    }
    putHermite(coefficients, endPoints, i, dim, ext, j1, ext, j2, m1, m2);
  }
  // Keyframe k shapes segments k − 2 … k + 1 (it is a neighbour of two, an end of two).
  const affected = (index: number) => segmentRange(index - 2, index + 1, segments, closed);
  return new CubicCurve(fn, dim, segments, closed, coefficients, endPoints, affected);
}

function knot(ext: Float64Array, a: number, b: number, dim: number, alpha: number): number {
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    const d = ext[b + k]! - ext[a + k]!;
    sum += d * d;
  }
  return Math.pow(sum, alpha / 2);
}
