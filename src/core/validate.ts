/**
 * Checks made at the library's boundary. Inside the core inputs are trusted; here every bad value is
 * turned into a RangeError or TypeError that names the function, the argument, the index and the value.
 */
import type { PointLike } from './types.js';
import { float64s } from './arclength/slab.js';

/** Short, safe rendering of a value for an error message. */
export function show(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? value.slice(0, 40) + '…' : value);
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (typeof value === 'function') return 'a function';
  // null, undefined, booleans and bigints as written; other objects by kind only.
  return value && typeof value === 'object' ? 'an object' : String(value);
}

/** Throws the RangeError `fn: problem, got value` (a value of the right kind, but wrong). */
export function rangeError(fn: string, problem: string, value: unknown): never {
  throw new RangeError(`${fn}: ${problem}, got ${show(value)}`);
}

/** Throws the TypeError `fn: problem, got value` (a value of the wrong kind). */
export function typeError(fn: string, problem: string, value: unknown): never {
  throw new TypeError(`${fn}: ${problem}, got ${show(value)}`);
}

export function checkFinite(fn: string, name: string, value: unknown): number {
  if (typeof value !== 'number') typeError(fn, `${name} must be a number`, value);
  if (!Number.isFinite(value)) rangeError(fn, `${name} must be a finite number`, value);
  return value;
}

/** A finite number from min to max. */
export function checkBetween(fn: string, name: string, value: unknown, min: number, max: number): number {
  const v = checkFinite(fn, name, value);
  if (v < min || v > max) rangeError(fn, `${name} must be from ${min} to ${max}`, v);
  return v;
}

export function checkInteger(fn: string, name: string, value: unknown, min: number, max: number): number {
  if (typeof value !== 'number') typeError(fn, `${name} must be an integer`, value);
  if (!Number.isInteger(value) || value < min || value > max) {
    rangeError(fn, `${name} must be an integer from ${min} to ${max}`, value);
  }
  return value;
}

/** A segment index of a curve of `count` segments: a TypeError for a non-number, a RangeError for a wrong one. */
export function checkSegment(fn: string, name: string, segment: number, count: number): void {
  if (!Number.isInteger(segment) || segment < 0 || segment >= count) {
    if (typeof segment !== 'number') typeError(fn, `${name} must be an integer`, segment);
    rangeError(fn, `${name} must be an integer from 0 to ${count - 1}`, segment);
  }
}

/**
 * The `out` argument of a function that writes a point of `dimension` coordinates: a new array when
 * undefined, else an array-like with at least `dimension` entries (the rest are left as they are).
 */
export function outFor<O>(fn: string, out: O | undefined, dimension: number): O {
  if (out === undefined) return new Array<number>(dimension) as O;
  const length = out !== null && typeof out === 'object' ? (out as { length?: unknown }).length : undefined;
  if (typeof length !== 'number') typeError(fn, 'out must be an array or typed array to write the point into', out);
  if (length < dimension) throw new RangeError(`${fn}: out must have at least ${dimension} entries (one per coordinate), got ${length}`);
  return out;
}

/** A query parameter such as s or time: NaN is an error, anything else is clamped to [0, 1]. */
export function clampUnit(fn: string, name: string, value: number): number {
  if (typeof value !== 'number') typeError(fn, `${name} must be a number`, value);
  if (!(value >= 0)) {
    if (value !== value) rangeError(fn, `${name} must be a number`, value);
    return 0;
  }
  return value > 1 ? 1 : value;
}

/** Something with a length to read items from: an array, a typed array, an array-like object. */
export function checkList(fn: string, name: string, value: unknown, what: string): ArrayLike<unknown> {
  const list = value as ArrayLike<unknown> | null;
  if (!list || typeof list !== 'object' || typeof list.length !== 'number') typeError(fn, `${name} must be ${what}`, value);
  return list;
}

function isArrayLike(value: unknown): value is ArrayLike<unknown> {
  return Array.isArray(value) || ArrayBuffer.isView(value);
}

/**
 * Flattens a list of points into one Float64Array, checking that there are at least `minCount`, that each
 * is an array of finite numbers, and that all share the first point's dimension.
 */
/** Largest coordinate magnitude accepted: its square, summed over a few coordinates, stays finite. */
export const MAX_COORDINATE = 1e150;

export function flattenPoints(fn: string, name: string, points: unknown, minCount: number): { flat: Float64Array; count: number; dimension: number } {
  if (!isArrayLike(points)) typeError(fn, `${name} must be an array of points`, points);
  const count = points.length;
  if (count < minCount) rangeError(fn, `${name} needs at least ${minCount} points`, count);
  const first = points[0];
  const dimension = isArrayLike(first) ? first.length : 0;
  if (dimension < 1 && count > 0) {
    // A three.js Vector3 (or any { x, y }): said as such, with the two ways in.
    if (first && typeof first === 'object' && typeof (first as { x?: unknown }).x === 'number') {
      typeError(fn, `${name}[0] is an object with x and y (a three.js Vector3?); points are arrays: pass v.toArray(), or use fromThree from 'arcpace/three'`, first);
    }
    if (!isArrayLike(first)) typeError(fn, `${name}[0] must be an array of numbers`, first);
    throw new RangeError(`${fn}: ${name}[0] must have at least one coordinate, got none`);
  }
  // No closure or other allocation but the result (from the slab; a chain keeps it, for withKeyframe).
  const flat = float64s(count * dimension);
  for (let i = 0; i < count; i++) {
    const p = points[i];
    if (!isArrayLike(p)) typeError(fn, `${name}[${i}] must be an array of numbers`, p);
    if (p.length !== dimension) {
      throw new RangeError(`${fn}: ${name}[${i}] has ${p.length} coordinates, expected ${dimension} like ${name}[0]`);
    }
    for (let d = 0; d < dimension; d++) {
      const v = p[d];
      // The name is only spelled out when there is something to report. Beyond ±1e150 squared lengths
      // overflow a double, so such coordinates are refused rather than turned into wrong answers.
      flat[i * dimension + d] = Number.isFinite(v) && Math.abs(v as number) <= MAX_COORDINATE ? (v as number)
        : checkBetween(fn, `${name}[${i}][${d}]`, checkFinite(fn, `${name}[${i}][${d}]`, v), -MAX_COORDINATE, MAX_COORDINATE);
    }
  }
  return { flat, count, dimension };
}

export function checkOptions(fn: string, opts: unknown): Record<string, unknown> {
  if (opts === undefined) return {};
  if (opts === null || typeof opts !== 'object' || Array.isArray(opts)) typeError(fn, 'options must be an object', opts);
  return opts as Record<string, unknown>;
}

export function checkBoolean(fn: string, name: string, value: unknown, fallback: boolean): boolean {
  if (value === undefined) return fallback;
  if (typeof value !== 'boolean') typeError(fn, `${name} must be true or false`, value);
  return value;
}

/** One of a few strings, the fallback when undefined or null: `${name} must be 'a', 'b' or 'c'`. */
export function checkChoice<T extends string>(fn: string, name: string, value: unknown, choices: readonly T[], fallback: T): T {
  const v = (value ?? fallback) as T;
  if (!choices.includes(v)) {
    const quoted = choices.map((c) => `'${c}'`);
    rangeError(fn, `${name} must be ${quoted.slice(0, -1).join(', ')} or ${quoted[quoted.length - 1]}`, v);
  }
  return v;
}

export type { PointLike };
