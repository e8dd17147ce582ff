/**
 * Looking a normalized arc length s up in a sample table, and the lecture's two ways to turn it into a point.
 *
 *   locate:  the rows i, i+1 with normalized[i] ≤ s < normalized[i+1], and the inverse lerp
 *            f = lerp⁻¹(v0, v1, s) = (s − v0) / (v1 − v0)
 *   Method 1 (pointAtLerp):   p = lerp(sample_i, sample_(i+1), f) — the curve as a chain of chords
 *   Method 2 (paramAt):       t′ = lerp(t_i, t_(i+1), f) on row i's segment, then
 *            (pointAtSpline): p = curve.point(segment, t′) — back on the real spline
 * Rows of zero length (coincident keyframes) are stepped over, so the inverse lerp never divides by zero.
 */
import type { Curve, MutablePoint, SegmentParam } from '../types.js';
import { clampUnit, outFor } from '../validate.js';
import { CubicCurve } from '../curves/cubicCurve.js';
import { nonFinite } from './quadrature.js';
import { checkCurve, checkTable, type SampleTable } from './sampleTable.js';

export interface Location {
  /** Row i: the lower of the two rows that enclose s. */
  index: number;
  /** Where s lies between rows i and i+1, from 0 to 1: the inverse lerp. */
  fraction: number;
}

/**
 * Where normalized arc length `s` (0 … 1) falls in a table: the row `index` with normalized[index] ≤ s ≤
 * normalized[index + 1], and the `fraction` between them (the lecture's inverse lerp).
 */
export function locate(table: SampleTable, s: number): Location {
  return find('locate', table, s);
}

/** Rows and fraction of s (table and s checked, s clamped, for `fn`). */
function find(fn: string, table: SampleTable, s: number): Location {
  checkTable(fn, table);
  const ss = clampUnit(fn, 's', s);
  const index = findRow(table, ss);
  return { index, fraction: fractionAt(table, index, ss) };
}

/** The lower enclosing row of s, through the bucket index (O(1) on average). Trusts s ∈ [0, 1]. */
export function findRow(table: SampleTable, s: number): number {
  const rows = table.rows;
  if (s >= 1) return rows - 2;
  if (s <= 0) return 0;
  const norm = table.normalized;
  let i = table.buckets[Math.floor(s * rows)]!;
  while (i < rows - 2 && norm[i + 1]! <= s) i++;
  return i;
}

/** lerp⁻¹(normalized[i], normalized[i+1], s), clamped to [0, 1]; 0 across a zero-length row. */
export function fractionAt(table: SampleTable, i: number, s: number): number {
  const v0 = table.normalized[i]!;
  const v1 = table.normalized[i + 1]!;
  if (s >= 1) return 1;
  if (!(v1 > v0)) return 0;
  const f = (s - v0) / (v1 - v0);
  return f < 0 ? 0 : f > 1 ? 1 : f;
}

/** Method 1: the point at normalized arc length s, lerped between the two enclosing samples. */
export function pointAtLerp<O extends MutablePoint = number[]>(table: SampleTable, s: number, out?: O): O {
  const { index, fraction } = find('pointAtLerp', table, s);
  const dim = table.dimension;
  const o = outFor('pointAtLerp', out, dim);
  lerpRows(table.samples, index * dim, dim, fraction, o);
  return o;
}

/**
 * Method 2's t′: the segment of row i and t′ = lerp(t_i, t_(i+1), f). A table without segment ends has
 * rows (c, 0.75) → (c+1, 0), which count as (c, 0.75) → (c, 1).
 */
export function paramAt(table: SampleTable, s: number): SegmentParam {
  const { index, fraction } = find('paramAt', table, s);
  return paramAtRow(table, index, fraction);
}

export function paramAtRow(table: SampleTable, i: number, f: number): SegmentParam {
  const segment = table.segment[i]!;
  const t0 = table.t[i]!;
  const t1 = table.t[i + 1]! + (table.segment[i + 1]! - segment);
  const t = t0 + f * (t1 - t0);
  return t > 1 ? { segment: segment + 1, t: Math.min(1, t - 1) } : { segment, t };
}

/** Method 2: the point at normalized arc length s, by evaluating the curve at t′ on its segment. */
export function pointAtSpline<O extends MutablePoint = number[]>(curve: Curve, table: SampleTable, s: number, out?: O): O {
  const fn = 'pointAtSpline';
  checkCurve(fn, curve);
  checkTable(fn, table);
  checkMatch(fn, curve, table);
  const { index, fraction } = find(fn, table, s);
  const { segment, t } = paramAtRow(table, index, fraction);
  const o = curve.point(segment, t, outFor(fn, out, curve.dimension));
  if (!(curve instanceof CubicCurve)) checkPoint(fn, o, curve.dimension, segment, t);
  return o;
}

/** A custom curve's point must be finite: a RangeError naming segment and t otherwise. */
export function checkPoint(fn: string, o: MutablePoint, dim: number, segment: number, t: number): void {
  for (let d = 0; d < dim; d++) if (!(Math.abs(o[d]!) < Infinity)) nonFinite(fn, 'point', segment, t, o, dim);
}

export function checkMatch(fn: string, curve: Curve, table: SampleTable): void {
  if (curve.dimension !== table.dimension || curve.segmentCount < table.segmentCount) {
    throw new RangeError(`${fn}: the table (${table.segmentCount} segments, dimension ${table.dimension}) was not built from this curve (${curve.segmentCount} segments, dimension ${curve.dimension})`);
  }
}

/** o = lerp(sample at offset a, the next sample, f); the samples themselves at f = 0 and f = 1. */
export function lerpRows(samples: Float64Array, a: number, dim: number, f: number, o: MutablePoint): void {
  if (f === 0) for (let d = 0; d < dim; d++) o[d] = samples[a + d]!;
  else if (f === 1) for (let d = 0; d < dim; d++) o[d] = samples[a + dim + d]!;
  else for (let d = 0; d < dim; d++) o[d] = samples[a + d]! + f * (samples[a + dim + d]! - samples[a + d]!);
}
