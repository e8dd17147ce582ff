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
 * image 2·p0 − p1 (and 2·p(n−1) − p(n−2)), as three.js does.
 *
 * Coincident keyframes with alpha > 0 make a zero knot interval, and it stays zero. A segment whose own
 * interval d1 is zero (p1 = p2) is the limit d1 → 0 of the formulas above, m1 = m2 = 0: the single point
 * p1, which arc length steps over. A zero neighbouring interval d0 or d2 (a duplicated end, or a repeated
 * keyframe next door) takes the segment's own d1, which keeps the tangent finite. Every interval is a length
 * raised to alpha, computed without squaring underflow or overflow, so the curve is the same at every scale
 * (keyframes scaled by σ give the curve scaled by σ). Uniform Catmull-Rom (alpha 0) has no knot intervals:
 * by its definition, a repeated keyframe gives a small loop there.
 */
import { DEFAULTS } from '../defaults.js';
import { checkBetween, checkBoolean, checkChoice, checkOptions, flattenPoints } from '../validate.js';
import type { PointLike } from '../types.js';
import { CubicCurve, putHermite } from './cubicCurve.js';

export interface CatmullRomOptions {
  /** 'duplicate' (default, the lecture's) or 'reflect' (three.js's) for the missing end neighbours. */
  ends?: 'duplicate' | 'reflect';
  /** Loop back from the last keyframe to the first (the lecture's "looping"). */
  closed?: boolean;
  /** Knot exponent from 0 to 1: 0 uniform (default), 0.5 centripetal, 1 chordal. */
  alpha?: number;
}

/**
 * A Catmull-Rom spline through `points` (2-D or 3-D keyframes, in your own units): one cubic segment between
 * each pair of neighbours, uniform by default (the lecture's), centripetal with `alpha: 0.5`, chordal with 1.
 * `{ alpha: 0.5, ends: 'reflect' }` is three.js's CatmullRomCurve3 (its `'centripetal'` type).
 *
 * @example
 * import { catmullRom, arcLengthPath } from 'arcpace';
 * const curve = catmullRom([[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]]);
 * const path = arcLengthPath(curve);
 * console.log(curve.segmentCount, path.length.toFixed(4)); // 4 4.7145
 */
export function catmullRom(points: ArrayLike<PointLike>, options?: CatmullRomOptions): CubicCurve {
  const fn = 'catmullRom';
  const opts = checkOptions(fn, options);
  const closed = checkBoolean(fn, 'options.closed', opts.closed, false);
  const ends = checkChoice(fn, 'options.ends', opts.ends, ['duplicate', 'reflect'], DEFAULTS.ends);
  const alpha = opts.alpha === undefined ? DEFAULTS.alpha : checkBetween(fn, 'options.alpha', opts.alpha, 0, 1);

  const { flat, count: n, dimension: dim } = flattenPoints(fn, 'points', points, 2);
  // Keyframe k shapes segments k − 2 … k + 1 (it is a neighbour of two, an end of two).
  const segment = (curve: CubicCurve, pts: Float64Array, i: number) => catmullRomSegment(curve, pts, n, i, closed, ends, alpha);
  const curve = new CubicCurve(fn, dim, closed ? n : n - 1, closed, (index) => [index - 2, index + 1], { points: flat, segment, recipe: { options: { closed, ends, alpha } } });
  for (let i = 0; i < curve.segmentCount; i++) segment(curve, flat, i);
  return curve;
}

/** p(i−1) … p(i+2) of the segment being made (no code of yours runs meanwhile: one for all). */
let ext = new Float64Array(8);

/**
 * Segment i of a Catmull-Rom chain through the n keyframes in pts, from p(i−1), p(i), p(i+1), p(i+2): past
 * an open chain's ends the neighbour is the end keyframe again ('duplicate') or its mirror image 2·p0 − p1
 * ('reflect'); a closed chain wraps round.
 */
function catmullRomSegment(curve: CubicCurve, pts: Float64Array, n: number, i: number, closed: boolean, ends: string, alpha: number): void {
  const dim = curve.dimension;
  // Indices into src of p(i−1), p(i), p(i+1), p(i+2): the keyframes themselves inside the chain, else
  // copies in ext with the neighbours past the ends.
  let src = pts, j0 = (i - 1) * dim, j1 = j0 + dim, j2 = j1 + dim, j3 = j2 + dim;
  if (i < 1 || i + 2 >= n) {
    if (ext.length < 4 * dim) ext = new Float64Array(4 * dim);
    for (let j = 0; j < 4; j++) {
      const at = i - 1 + j;
      for (let k = 0; k < dim; k++) {
        let v: number;
        if (closed) v = pts[((at + n) % n) * dim + k]!;
        else if (at < 0) v = ends === 'duplicate' ? pts[k]! : 2 * pts[k]! - pts[dim + k]!;
        else if (at >= n) v = ends === 'duplicate' ? pts[(n - 1) * dim + k]! : 2 * pts[(n - 1) * dim + k]! - pts[(n - 2) * dim + k]!;
        else v = pts[at * dim + k]!;
        ext[j * dim + k] = v;
      }
    }
    [src, j0, j1, j2, j3] = [ext, 0, dim, 2 * dim, 3 * dim];
  }
  let d0 = 1, d1 = 1, d2 = 1;
  if (alpha !== 0) {
    d1 = knot(src, j1, j2, dim, alpha);
    d0 = knot(src, j0, j1, dim, alpha);
    d2 = knot(src, j2, j3, dim, alpha);
    if (!(d0 > 0)) d0 = d1;
    if (!(d2 > 0)) d2 = d1;
  }
  // p1 = p2 with alpha > 0: the segment is the point p1 (m1 = m2 = 0, the limit d1 → 0).
  const still = alpha !== 0 && !(d1 > 0);
  for (let k = 0; k < dim; k++) {
    const p0 = src[j0 + k]!, p1 = src[j1 + k]!, p2 = src[j2 + k]!, p3 = src[j3 + k]!;
    const m1 = alpha === 0 ? (p2 - p0) / 2 : still ? 0 : d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
    const m2 = alpha === 0 ? (p3 - p1) / 2 : still ? 0 : d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
    putHermite(curve, i, k, p1, p2, m1, m2);
  }
}

/** |p(b) − p(a)|^alpha, the distance scaled by its largest coordinate first so that no square under- or overflows. */
function knot(ext: Float64Array, a: number, b: number, dim: number, alpha: number): number {
  let largest = 0;
  for (let k = 0; k < dim; k++) largest = Math.max(largest, Math.abs(ext[b + k]! - ext[a + k]!));
  if (largest === 0) return 0;
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    const d = (ext[b + k]! - ext[a + k]!) / largest;
    sum += d * d;
  }
  return Math.pow(largest * Math.sqrt(sum), alpha);
}
