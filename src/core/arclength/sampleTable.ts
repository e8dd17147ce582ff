/**
 * The lecture's table of values: for each segment and each of n samples per segment, the segment index,
 * the t used, the accumulated arc length and the sample itself, then the arc length normalized by the total.
 *
 *   arclength(s_0) = 0,   arclength(s_i) = ‖s_i − s_(i−1)‖ + arclength(s_(i−1))      (lengths: 'chords')
 *
 * With segmentEnds every segment also stores its t = 1 row, the duplicate the lecture adds for Method 2,
 * so rows = segments × (n + 1); without, rows = segments × n + 1 (the lecture's first, 17-row table).
 * lengths: 'exact' replaces each chord by the segment's true arc length between the two samples
 * (adaptive Gauss–Kronrod), which is what the exact method looks up.
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, SampleRow } from '../types.js';
import { checkBoolean, checkFinite, checkInteger, checkOptions, show } from '../validate.js';
import { integratorFor, type Integrator } from './quadrature.js';

export interface SampleTable {
  /** Number of rows. */
  readonly rows: number;
  /** Coordinates per sample. */
  readonly dimension: number;
  /** Segments the table covers. */
  readonly segmentCount: number;
  /** Samples per segment it was built with (0 for a table made from given rows). */
  readonly samplesPerSegment: number;
  /** Whether each segment has its own t = 1 row. */
  readonly segmentEnds: boolean;
  /** How arcLength was measured: summed chords (the lecture) or exact arc length. */
  readonly lengths: 'chords' | 'exact' | 'given';
  /** The last row's accumulated arc length. */
  readonly totalLength: number;
  readonly segment: Int32Array;
  readonly t: Float64Array;
  readonly arcLength: Float64Array;
  /** arcLength / totalLength (row / (rows − 1) when the curve has no length at all). */
  readonly normalized: Float64Array;
  /** rows × dimension sample coordinates. */
  readonly samples: Float64Array;
  /**
   * Lookup index: bucket b of rows buckets holds the last row i ≤ rows − 2 with normalized[i] ≤ b / rows,
   * so finding the rows around any s costs O(1) on average, whatever the table's size.
   */
  readonly buckets: Int32Array;
}

export interface SampleTableOptions {
  /** Rows per segment (1 … 65536), default 16. The lecture's slides use 4. */
  samplesPerSegment?: number;
  /** Store each segment's t = 1 row (default true). */
  segmentEnds?: boolean;
  /** 'chords' (default, the lecture's accumulation) or 'exact' arc length between samples. */
  lengths?: 'chords' | 'exact';
}

interface MutableTable {
  rows: number; dimension: number; segmentCount: number; samplesPerSegment: number; segmentEnds: boolean;
  lengths: 'chords' | 'exact' | 'given'; totalLength: number;
  segment: Int32Array; t: Float64Array; arcLength: Float64Array; normalized: Float64Array; samples: Float64Array; buckets: Int32Array;
  /** Length from each segment's last stored row to its end (0 with segment ends). */
  tails: Float64Array;
}

export function buildSampleTable(curve: Curve, options?: SampleTableOptions): SampleTable {
  const settings = tableSettings('buildSampleTable', curve, options);
  const table = allocate(curve, settings.samplesPerSegment, settings.segmentEnds, settings.lengths);
  const ctx = context(curve, table);
  for (let k = 0; k < curve.segmentCount; k++) fillSegment(ctx, k);
  return finish(table);
}

/**
 * A new table for `curve` that reuses `table`'s rows for every segment outside [first, last] and samples only
 * those inside (first > last means the range wraps round a closed curve). The table must have been built for
 * a curve of the same segment count and dimension, with the same settings.
 */
export function rebuildSegments(table: SampleTable, curve: Curve, first: number, last: number): SampleTable {
  const fn = 'rebuildSegments';
  if (table.lengths === 'given') throw new RangeError(`${fn}: a table made from given rows cannot be resampled`);
  if (curve.segmentCount !== table.segmentCount || curve.dimension !== table.dimension) {
    throw new RangeError(`${fn}: the curve has ${curve.segmentCount} segments of dimension ${curve.dimension}, the table ${table.segmentCount} of dimension ${table.dimension}`);
  }
  checkInteger(fn, 'first', first, 0, curve.segmentCount - 1);
  checkInteger(fn, 'last', last, 0, curve.segmentCount - 1);
  const next: MutableTable = {
    ...table,
    segment: table.segment.slice(),
    t: table.t.slice(),
    arcLength: table.arcLength.slice(),
    normalized: new Float64Array(table.rows),
    samples: table.samples.slice(),
    buckets: new Int32Array(table.rows + 1),
    tails: (table as MutableTable).tails.slice(),
  };
  // Make every segment's arc lengths local (starting at 0) so the changed ones can be refilled alone.
  const arc = next.arcLength;
  for (let k = 0; k < curve.segmentCount; k++) {
    const [start, end] = segmentRows(next, k);
    const base = arc[start]!;
    for (let r = start; r < end; r++) arc[r] = arc[r]! - base;
  }
  const ctx = context(curve, next);
  if (first <= last) for (let k = first; k <= last; k++) fillSegment(ctx, k);
  else {
    for (let k = first; k < curve.segmentCount; k++) fillSegment(ctx, k);
    for (let k = 0; k <= last; k++) fillSegment(ctx, k);
  }
  return finish(next);
}

/** Builds a table from rows as they stand, e.g. the lecture's printed one. */
export function sampleTableFromRows(rows: ArrayLike<SampleRow>): SampleTable {
  const fn = 'sampleTableFromRows';
  if (!rows || typeof rows !== 'object' || typeof rows.length !== 'number') {
    throw new TypeError(`${fn}: rows must be an array of { segment, t, arcLength, sample }, got ${show(rows)}`);
  }
  const n = rows.length;
  if (n < 2) throw new RangeError(`${fn}: rows needs at least 2 rows, got ${n}`);
  const first = rows[0];
  const dimension = first && first.sample && typeof first.sample.length === 'number' ? first.sample.length : 0;
  if (dimension < 1) throw new TypeError(`${fn}: rows[0].sample must be an array of numbers, got ${show(first?.sample)}`);
  const table: MutableTable = {
    rows: n, dimension, segmentCount: 0, samplesPerSegment: 0, segmentEnds: false, lengths: 'given', totalLength: 0,
    segment: new Int32Array(n), t: new Float64Array(n), arcLength: new Float64Array(n),
    normalized: new Float64Array(n), samples: new Float64Array(n * dimension), buckets: new Int32Array(n + 1),
    tails: new Float64Array(0),
  };
  let ends = false;
  for (let i = 0; i < n; i++) {
    const row = rows[i];
    if (!row || typeof row !== 'object') throw new TypeError(`${fn}: rows[${i}] must be an object { segment, t, arcLength, sample }, got ${show(row)}`);
    const segment = checkInteger(fn, `rows[${i}].segment`, row.segment, 0, 1 << 30);
    const t = checkFinite(fn, `rows[${i}].t`, row.t);
    if (t < 0 || t > 1) throw new RangeError(`${fn}: rows[${i}].t must be from 0 to 1, got ${show(t)}`);
    const arcLength = checkFinite(fn, `rows[${i}].arcLength`, row.arcLength);
    if (i > 0) {
      const prevSeg = table.segment[i - 1]!, prevT = table.t[i - 1]!;
      if (segment < prevSeg || (segment === prevSeg && t <= prevT)) {
        throw new RangeError(`${fn}: rows[${i}] (segment ${segment}, t ${t}) does not come after rows[${i - 1}] (segment ${prevSeg}, t ${prevT})`);
      }
      if (arcLength < table.arcLength[i - 1]!) {
        throw new RangeError(`${fn}: rows[${i}].arcLength ${arcLength} is less than rows[${i - 1}].arcLength ${table.arcLength[i - 1]}; arc length never decreases`);
      }
      if (segment === prevSeg && t === 1) ends = true;
    }
    const sample = row.sample;
    if (!sample || typeof sample.length !== 'number') throw new TypeError(`${fn}: rows[${i}].sample must be an array of numbers, got ${show(sample)}`);
    if (sample.length !== dimension) throw new RangeError(`${fn}: rows[${i}].sample has ${sample.length} coordinates, expected ${dimension} like rows[0]`);
    for (let d = 0; d < dimension; d++) table.samples[i * dimension + d] = checkFinite(fn, `rows[${i}].sample[${d}]`, sample[d]);
    table.segment[i] = segment;
    table.t[i] = t;
    table.arcLength[i] = arcLength;
  }
  table.segmentEnds = ends;
  table.segmentCount = table.segment[n - 1]! + 1;
  const a0 = table.arcLength[0]!;
  const total = table.arcLength[n - 1]! - a0;
  table.totalLength = total;
  for (let i = 0; i < n; i++) table.normalized[i] = total > 0 ? (table.arcLength[i]! - a0) / total : i / (n - 1);
  table.normalized[n - 1] = 1;
  buildBuckets(table);
  return table;
}

/** The table's row r as a plain object, for display and export. */
export function tableRow(table: SampleTable, r: number): SampleRow & { normalized: number } {
  checkInteger('tableRow', 'row', r, 0, table.rows - 1);
  const d = table.dimension;
  return {
    segment: table.segment[r]!,
    t: table.t[r]!,
    arcLength: table.arcLength[r]!,
    normalized: table.normalized[r]!,
    sample: Array.from(table.samples.subarray(r * d, r * d + d)),
  };
}

function tableSettings(fn: string, curve: Curve, options?: SampleTableOptions) {
  checkCurve(fn, curve);
  const opts = checkOptions(fn, options);
  const samplesPerSegment = opts.samplesPerSegment === undefined
    ? DEFAULTS.samplesPerSegment
    : checkInteger(fn, 'options.samplesPerSegment', opts.samplesPerSegment, 1, DEFAULTS.maxSamplesPerSegment);
  const segmentEnds = checkBoolean(fn, 'options.segmentEnds', opts.segmentEnds, DEFAULTS.segmentEnds);
  const lengths = (opts.lengths ?? 'chords') as 'chords' | 'exact';
  if (lengths !== 'chords' && lengths !== 'exact') {
    throw new RangeError(`${fn}: options.lengths must be 'chords' or 'exact', got ${show(lengths)}`);
  }
  const rows = segmentEnds ? curve.segmentCount * (samplesPerSegment + 1) : curve.segmentCount * samplesPerSegment + 1;
  if (rows > DEFAULTS.maxRows) {
    throw new RangeError(`${fn}: ${curve.segmentCount} segments × ${samplesPerSegment} samples per segment make ${rows} rows, more than the ${DEFAULTS.maxRows} a table may hold`);
  }
  return { samplesPerSegment, segmentEnds, lengths };
}

export function checkCurve(fn: string, curve: unknown): asserts curve is Curve {
  const c = curve as Curve | null;
  if (!c || typeof c !== 'object' || typeof c.point !== 'function' || typeof c.derivative !== 'function'
    || !Number.isInteger(c.segmentCount) || c.segmentCount < 1 || !Number.isInteger(c.dimension) || c.dimension < 1) {
    throw new TypeError(`${fn}: curve must be a Curve (from catmullRom, hermite, bezier, polyline or graph), got ${show(curve)}`);
  }
}

function allocate(curve: Curve, n: number, segmentEnds: boolean, lengths: 'chords' | 'exact'): MutableTable {
  const rows = segmentEnds ? curve.segmentCount * (n + 1) : curve.segmentCount * n + 1;
  const dim = curve.dimension;
  return {
    rows, dimension: dim, segmentCount: curve.segmentCount, samplesPerSegment: n, segmentEnds, lengths, totalLength: 0,
    segment: new Int32Array(rows), t: new Float64Array(rows), arcLength: new Float64Array(rows),
    normalized: new Float64Array(rows), samples: new Float64Array(rows * dim), buckets: new Int32Array(rows + 1),
    tails: new Float64Array(curve.segmentCount),
  };
}

interface FillContext {
  curve: Curve;
  table: MutableTable;
  scratch: number[];
  lengths: Integrator;
}

function context(curve: Curve, table: MutableTable): FillContext {
  return {
    curve, table, scratch: new Array<number>(curve.dimension).fill(0), lengths: integratorFor(curve),
  };
}

/** Rows [start, end) of segment k. */
function segmentRows(table: MutableTable, k: number): [number, number] {
  const per = table.segmentEnds ? table.samplesPerSegment + 1 : table.samplesPerSegment;
  const start = k * per;
  return [start, table.segmentEnds || k < table.segmentCount - 1 ? start + per : table.rows];
}

/**
 * Samples segment k into its rows, with arc lengths local to the segment (its first row at 0). Without
 * segment ends, the length from the segment's last stored row to its end goes to tails[k].
 */
function fillSegment(ctx: FillContext, k: number): void {
  const { curve, table, scratch, lengths } = ctx;
  const n = table.samplesPerSegment;
  const dim = table.dimension;
  const [start, end] = segmentRows(table, k);
  const exact = table.lengths === 'exact';
  const samples = table.samples;
  let tolerance = 0;
  if (exact) {
    // Absolute tolerance from a first estimate of the segment's length; a point-like segment gets a floor.
    const rough = lengths.length(k, 0, 1, Infinity);
    tolerance = Math.max(rough, 1e-300) * DEFAULTS.tolerance;
  }
  let local = 0;
  let step = 0;
  for (let j = 0; j <= n; j++) {
    const t = j === n ? 1 : j / n;
    curve.point(k, t, scratch);
    if (j > 0) {
      if (exact) step = lengths.length(k, (j - 1) / n, t, tolerance / n);
      else {
        const o = (start + j - 1) * dim;
        let sum = 0;
        for (let d = 0; d < dim; d++) {
          const diff = scratch[d]! - samples[o + d]!;
          sum += diff * diff;
        }
        step = Math.sqrt(sum);
      }
      local += step;
    }
    const r = start + j;
    if (r >= end) break;
    table.segment[r] = k;
    table.t[r] = t;
    table.arcLength[r] = local;
    for (let d = 0; d < dim; d++) samples[r * dim + d] = scratch[d]!;
  }
  table.tails[k] = end - start === n ? step : 0;
}

/** Turns per-segment local lengths into accumulated ones, normalizes, and indexes the table. */
function finish(table: MutableTable): SampleTable {
  const arc = table.arcLength;
  let base = 0;
  for (let k = 0; k < table.segmentCount; k++) {
    const [start, end] = segmentRows(table, k);
    for (let r = start; r < end; r++) arc[r] = arc[r]! + base;
    base = arc[end - 1]! + table.tails[k]!;
  }
  const rows = table.rows;
  const total = arc[rows - 1]!;
  table.totalLength = total;
  const norm = table.normalized;
  if (total > 0) for (let r = 0; r < rows; r++) norm[r] = arc[r]! / total;
  else for (let r = 0; r < rows; r++) norm[r] = r / (rows - 1);
  norm[rows - 1] = 1;
  buildBuckets(table);
  return table;
}

function buildBuckets(table: MutableTable): void {
  const rows = table.rows;
  const norm = table.normalized;
  const buckets = table.buckets;
  const count = rows;
  let i = 0;
  for (let b = 0; b <= count; b++) {
    const s = b / count;
    while (i < rows - 2 && norm[i + 1]! <= s) i++;
    buckets[b] = i;
  }
}
