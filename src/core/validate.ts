/**
 * Checks made at the library's boundary. Inside the core inputs are trusted; here every bad value is
 * turned into a RangeError or TypeError that names the function, the argument, the index and the value.
 */
import type { PointLike } from './types.js';

/** Short, safe rendering of a value for an error message. */
export function show(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? value.slice(0, 40) + '…' : value);
  if (value === null) return 'null';
  if (value === undefined) return 'undefined';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (typeof value === 'function') return 'a function';
  return typeof value === 'object' ? 'an object' : String(value);
}

export function checkFinite(fn: string, name: string, value: unknown): number {
  if (typeof value !== 'number') throw new TypeError(`${fn}: ${name} must be a number, got ${show(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${fn}: ${name} must be a finite number, got ${show(value)}`);
  return value;
}

export function checkInteger(fn: string, name: string, value: unknown, min: number, max: number): number {
  if (typeof value !== 'number') throw new TypeError(`${fn}: ${name} must be an integer, got ${show(value)}`);
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new RangeError(`${fn}: ${name} must be an integer from ${min} to ${max}, got ${show(value)}`);
  }
  return value;
}

/** A query parameter such as s or time: NaN is an error, anything else is clamped to [0, 1]. */
export function clampUnit(fn: string, name: string, value: number): number {
  if (!(value >= 0)) {
    if (value !== value || typeof value !== 'number') {
      throw new RangeError(`${fn}: ${name} must be a number, got ${show(value)}`);
    }
    return 0;
  }
  return value > 1 ? 1 : value;
}

function isArrayLike(value: unknown): value is ArrayLike<unknown> {
  return Array.isArray(value) || ArrayBuffer.isView(value);
}

/**
 * Flattens a list of points into one Float64Array, checking that there are at least `minCount`, that each
 * is an array of finite numbers, and that all share the first point's dimension.
 */
export function flattenPoints(fn: string, name: string, points: unknown, minCount: number): { flat: Float64Array; count: number; dimension: number } {
  if (!isArrayLike(points)) throw new TypeError(`${fn}: ${name} must be an array of points, got ${show(points)}`);
  const count = points.length;
  if (count < minCount) {
    throw new RangeError(`${fn}: ${name} needs at least ${minCount} points, got ${count}`);
  }
  const first = points[0];
  if (!isArrayLike(first)) throw new TypeError(`${fn}: ${name}[0] must be an array of numbers, got ${show(first)}`);
  const dimension = first.length;
  if (dimension < 1) throw new RangeError(`${fn}: ${name}[0] must have at least one coordinate, got none`);
  const flat = new Float64Array(count * dimension);
  for (let i = 0; i < count; i++) {
    const p = points[i];
    if (!isArrayLike(p)) throw new TypeError(`${fn}: ${name}[${i}] must be an array of numbers, got ${show(p)}`);
    if (p.length !== dimension) {
      throw new RangeError(`${fn}: ${name}[${i}] has ${p.length} coordinates, expected ${dimension} like ${name}[0]`);
    }
    for (let d = 0; d < dimension; d++) {
      const v = (p as ArrayLike<unknown>)[d];
      if (typeof v !== 'number') throw new TypeError(`${fn}: ${name}[${i}][${d}] must be a number, got ${show(v)}`);
      if (!Number.isFinite(v)) throw new RangeError(`${fn}: ${name}[${i}][${d}] must be a finite number, got ${show(v)}`);
      flat[i * dimension + d] = v;
    }
  }
  return { flat, count, dimension };
}

export function checkOptions(fn: string, opts: unknown): Record<string, unknown> {
  if (opts === undefined) return {};
  if (opts === null || typeof opts !== 'object' || Array.isArray(opts)) {
    throw new TypeError(`${fn}: options must be an object, got ${show(opts)}`);
  }
  return opts as Record<string, unknown>;
}

export function checkBoolean(fn: string, name: string, value: unknown, fallback: boolean): boolean {
  if (value === undefined) return fallback;
  if (typeof value !== 'boolean') throw new TypeError(`${fn}: ${name} must be true or false, got ${show(value)}`);
  return value;
}

export function checkSegment(fn: string, segment: number, count: number): void {
  if (!Number.isInteger(segment) || segment < 0 || segment >= count) {
    throw new RangeError(`${fn}: segment must be an integer from 0 to ${count - 1}, got ${show(segment)}`);
  }
}

export type { PointLike };
