/**
 * Points at equal arc length: count points at s = i / (count − 1), i = 0 … count − 1, ends included, written
 * one after another into a Float64Array (count × dimension). They are the path's own pointAt(s): with the
 * exact method the arc length between neighbours is length / (count − 1) to about 1e-13 of each segment's
 * length (the path's tolerance); with the lecture's methods it is as even as their table makes it.
 */
import type { ArcLengthPath } from '../arclength/path.js';
import { checkCurve } from '../arclength/sampleTable.js';
import { DEFAULTS } from '../defaults.js';
import { checkInteger, rangeError, typeError } from '../validate.js';

/**
 * `count` points at equal arc length along the path, ends included, one after another in a Float64Array of
 * count × dimension numbers, or in `out`, a Float64Array or a Float32Array (what a three.js BufferAttribute
 * takes) that holds that many.
 *
 * @example
 * import { catmullRom, arcLengthPath, spacedPoints } from 'arcpace';
 * const xy = spacedPoints(arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1]])), 11);
 * console.log(xy.length); // 22: 11 points of x, y
 */
export function spacedPoints(path: ArcLengthPath, count: number): Float64Array;
export function spacedPoints<O extends Float64Array | Float32Array>(path: ArcLengthPath, count: number, out: O): O;
export function spacedPoints(path: ArcLengthPath, count: number, out?: Float64Array | Float32Array): Float64Array | Float32Array;
export function spacedPoints(path: ArcLengthPath, count: number, out?: Float64Array | Float32Array): Float64Array | Float32Array {
  const fn = 'spacedPoints';
  if (!path || typeof path !== 'object' || typeof path.pointAt !== 'function') {
    typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  checkCurve(fn, path.curve);
  const dim = path.curve.dimension;
  checkInteger(fn, 'count', count, 2, Math.floor(DEFAULTS.maxRows / dim));
  if (out !== undefined && !(out instanceof Float64Array) && !(out instanceof Float32Array)) typeError(fn, 'out must be a Float64Array or a Float32Array (for a three.js BufferAttribute)', out);
  if (out && out.length < count * dim) rangeError(fn, `out must hold ${count} × ${dim} = ${count * dim} numbers`, out.length);
  const o: Float64Array | Float32Array = out ?? new Float64Array(count * dim);
  const p = new Array<number>(dim).fill(0);
  for (let i = 0; i < count; i++) {
    // i / (count − 1) reaches 1 exactly at the last point.
    path.pointAt(i === count - 1 ? 1 : i / (count - 1), p);
    for (let k = 0; k < dim; k++) o[i * dim + k] = p[k]!;
  }
  return o;
}
