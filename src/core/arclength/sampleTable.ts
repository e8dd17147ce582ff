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
import {
  checkBetween, checkBoolean, checkChoice, checkFinite, checkInteger, checkList, checkOptions, rangeError, typeError,
} from '../validate.js';
import { CubicCurve, cubicPoint, norm } from '../curves/cubicCurve.js';
import { integratorFor, nonFinite, type Integrator } from './quadrature.js';

/**
 * A table is a frozen object: none of its fields can be replaced. Its columns are typed arrays, which
 * JavaScript cannot make read-only; a table belongs to whoever asked for it (every call returns a new one,
 * and `path.table` too), so what is written into one reaches no other table and no path.
 */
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
  /**
   * arcLength / totalLength; when the curve has no length at all, (segment + t) / segmentCount (row / (rows − 1)
   * for a table made from given rows).
   */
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

/**
 * The only maker of SampleTables, so that every function given one can tell a real table (instanceof) from
 * something shaped like one. All columns share one ArrayBuffer: one allocation per table.
 */
class Table implements SampleTable {
  totalLength = 0;
  readonly segment: Int32Array;
  readonly t: Float64Array;
  readonly arcLength: Float64Array;
  readonly normalized: Float64Array;
  readonly samples: Float64Array;
  readonly buckets: Int32Array;
  /** Length from each segment's last stored row to its end (0 with segment ends). */
  readonly tails: Float64Array;
  /**
   * Each row's arc length from its segment's start, as fill measured it: rebuildSegments keeps the unchanged
   * segments' rows from these, so its table is the one a fresh build makes, bit for bit (subtracting a
   * segment's start from the running sum would round).
   */
  readonly local: Float64Array;

  constructor(
    readonly rows: number, readonly dimension: number, readonly segmentCount: number, readonly samplesPerSegment: number,
    public segmentEnds: boolean, readonly lengths: SampleTable['lengths'],
  ) {
    // A table from given rows has no tails (and its segment numbers are only what the rows say).
    const tails = lengths === 'given' ? 0 : segmentCount;
    const locals = lengths === 'given' ? 0 : rows;
    const doubles = rows * (3 + dimension) + tails + locals;
    const buffer = new ArrayBuffer(doubles * 8 + (2 * rows + 1) * 4);
    let at = 0;
    const f64 = (n: number) => { const a = new Float64Array(buffer, at, n); at += n * 8; return a; };
    this.t = f64(rows);
    this.arcLength = f64(rows);
    this.normalized = f64(rows);
    this.samples = f64(rows * dimension);
    this.tails = f64(tails);
    this.local = f64(locals);
    this.segment = new Int32Array(buffer, at, rows);
    this.buckets = new Int32Array(buffer, at + rows * 4, rows + 1);
  }
}

/** A new, empty table of the given shape (filled by fill, or by an ArcLengthPath from its index). */
export function emptyTable(
  rows: number, dimension: number, segmentCount: number, samplesPerSegment: number, segmentEnds: boolean,
  lengths: SampleTable['lengths'],
): Table {
  return new Table(rows, dimension, segmentCount, samplesPerSegment, segmentEnds, lengths);
}

/** Indexes a filled table (totalLength, normalized, buckets) and freezes it. */
export function finishTable(table: Table): SampleTable {
  index(table);
  return Object.freeze(table);
}

/** The `table` argument of `fn`: a SampleTable made by this library, or a TypeError. */
export function checkTable(fn: string, table: unknown): asserts table is SampleTable {
  if (!(table instanceof Table)) {
    typeError(fn, 'table must be a SampleTable (from buildSampleTable, sampleTableFromRows or path.table)', table);
  }
}

/**
 * The lecture's sample table of a curve: `samplesPerSegment` rows per segment at t = j / n, each with its
 * segment, t, arc length so far (summed chords, curve units), normalized arc length (0 … 1) and sample point.
 */
export function buildSampleTable(curve: Curve, options?: SampleTableOptions): SampleTable {
  const fn = 'buildSampleTable';
  checkCurve(fn, curve);
  const opts = checkOptions(fn, options);
  const n = opts.samplesPerSegment === undefined
    ? DEFAULTS.samplesPerSegment
    : checkInteger(fn, 'options.samplesPerSegment', opts.samplesPerSegment, 1, DEFAULTS.maxSamplesPerSegment);
  const segmentEnds = checkBoolean(fn, 'options.segmentEnds', opts.segmentEnds, DEFAULTS.segmentEnds);
  const lengths = checkChoice(fn, 'options.lengths', opts.lengths, ['chords', 'exact'], 'chords');
  const count = curve.segmentCount;
  const rows = segmentEnds ? count * (n + 1) : count * n + 1;
  if (rows > DEFAULTS.maxRows) {
    throw new RangeError(`${fn}: ${count} segments × ${n} samples per segment make ${rows} rows, more than the ${DEFAULTS.maxRows} a table may hold`);
  }
  const table = new Table(rows, curve.dimension, count, n, segmentEnds, lengths);
  fill(fn, curve, table, 0, count - 1);
  return finishTable(table);
}

/**
 * A new table for `curve` that reuses `table`'s rows for every segment outside [first, last] and samples only
 * those inside (first > last means the range wraps round a closed curve). The table must have been built for
 * a curve of the same segment count and dimension, with the same settings.
 */
export function rebuildSegments(table: SampleTable, curve: Curve, first: number, last: number): SampleTable {
  const fn = 'rebuildSegments';
  checkTable(fn, table);
  checkCurve(fn, curve);
  if (table.lengths === 'given') throw new RangeError(`${fn}: a table made from given rows cannot be resampled`);
  const count = curve.segmentCount;
  if (count !== table.segmentCount || curve.dimension !== table.dimension) {
    throw new RangeError(`${fn}: the curve has ${count} segments of dimension ${curve.dimension}, the table ${table.segmentCount} of dimension ${table.dimension}`);
  }
  checkInteger(fn, 'first', first, 0, count - 1);
  checkInteger(fn, 'last', last, 0, count - 1);
  const old = table as Table;
  const next = new Table(table.rows, table.dimension, count, table.samplesPerSegment, table.segmentEnds, table.lengths);
  next.segment.set(table.segment);
  next.t.set(table.t);
  next.samples.set(table.samples);
  next.tails.set(old.tails);
  next.local.set(old.local);
  fill(fn, curve, next, first, last);
  return finishTable(next);
}

/** Builds a table from rows as they stand, e.g. the lecture's printed one. */
export function sampleTableFromRows(rows: ArrayLike<SampleRow>): SampleTable {
  const fn = 'sampleTableFromRows';
  const what = '{ segment, t, arcLength, sample }';
  const list = checkList(fn, 'rows', rows, `an array of ${what}`) as ArrayLike<SampleRow>;
  const n = list.length;
  if (n < 2) rangeError(fn, 'rows needs at least 2 rows', n);
  const first = list[0];
  const dimension = first && first.sample && typeof first.sample.length === 'number' ? first.sample.length : 0;
  if (dimension < 1) typeError(fn, 'rows[0].sample must be an array of numbers', first?.sample);
  const last = list[n - 1];
  const segmentCount = last && typeof last === 'object' && Number.isInteger(last.segment) && last.segment >= 0 ? last.segment + 1 : 0;
  const table = new Table(n, dimension, segmentCount, 0, false, 'given');
  const { segment: segments, t: ts, arcLength: arcs } = table;
  for (let i = 0; i < n; i++) {
    const row = list[i];
    const at = `rows[${i}]`;
    if (!row || typeof row !== 'object') typeError(fn, `${at} must be an object ${what}`, row);
    const segment = checkInteger(fn, `${at}.segment`, row.segment, 0, 1 << 30);
    const t = checkBetween(fn, `${at}.t`, row.t, 0, 1);
    const arcLength = checkFinite(fn, `${at}.arcLength`, row.arcLength);
    if (i > 0) {
      const prevSeg = segments[i - 1]!, prevT = ts[i - 1]!, before = `rows[${i - 1}]`;
      if (segment < prevSeg || (segment === prevSeg && t <= prevT)) {
        throw new RangeError(`${fn}: ${at} (segment ${segment}, t ${t}) does not come after ${before} (segment ${prevSeg}, t ${prevT})`);
      }
      if (arcLength < arcs[i - 1]!) {
        throw new RangeError(`${fn}: ${at}.arcLength ${arcLength} is less than ${before}.arcLength ${arcs[i - 1]}; arc length never decreases`);
      }
      if (segment === prevSeg && t === 1) table.segmentEnds = true;
    }
    const sample = row.sample;
    if (!sample || typeof sample.length !== 'number') typeError(fn, `${at}.sample must be an array of numbers`, sample);
    if (sample.length !== dimension) throw new RangeError(`${fn}: ${at}.sample has ${sample.length} coordinates, expected ${dimension} like rows[0]`);
    for (let d = 0; d < dimension; d++) table.samples[i * dimension + d] = checkFinite(fn, `${at}.sample[${d}]`, sample[d]);
    segments[i] = segment;
    ts[i] = t;
    arcs[i] = arcLength;
  }
  return finishTable(table);
}

/** The table's row r as a plain object, for display and export. */
export function tableRow(table: SampleTable, r: number): SampleRow & { normalized: number } {
  checkTable('tableRow', table);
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

export function checkCurve(fn: string, curve: unknown): asserts curve is Curve {
  const c = curve as Curve | null;
  if (!c || typeof c !== 'object' || typeof c.point !== 'function' || typeof c.derivative !== 'function'
    || !Number.isInteger(c.segmentCount) || c.segmentCount < 1 || !Number.isInteger(c.dimension) || c.dimension < 1) {
    typeError(fn, 'curve must be a Curve (from catmullRom, hermite, bezier, polyline or graph)', curve);
  }
}

/**
 * The absolute tolerance of exact lengths on segment k, from a first estimate of the segment's length (a
 * point-like segment gets a floor).
 */
export function segmentTolerance(lengths: Integrator, k: number): number {
  return Math.max(lengths.length(k, 0, 1, Infinity), 1e-300) * lengths.tolerance;
}

/** Rows [start, end) of segment k. */
function segmentRows(table: Table, k: number): [number, number] {
  const per = table.segmentEnds ? table.samplesPerSegment + 1 : table.samplesPerSegment;
  const start = k * per;
  return [start, table.segmentEnds || k < table.segmentCount - 1 ? start + per : table.rows];
}

/** |p − q| of the points at offsets a of xs and b of ys (dim coordinates each), via diff (scratch). */
export function chord(xs: ArrayLike<number>, a: number, ys: ArrayLike<number>, b: number, dim: number, diff: number[]): number {
  for (let d = 0; d < dim; d++) diff[d] = ys[b + d]! - xs[a + d]!;
  return norm(diff, dim);
}

/**
 * Samples segments first … last (wrapping round when first > last) into their rows, with arc lengths local
 * to each segment, then accumulates the lengths of all segments (indexing is left to finishTable). A custom
 * curve's non-finite point is an error that names it.
 */
function fill(fn: string, curve: Curve, table: Table, first: number, last: number): void {
  const scratch = new Array<number>(curve.dimension).fill(0);
  const diff = scratch.slice();
  // A cubic chain is sampled without re-checking each (segment, t): this loop makes them.
  const cubic = curve instanceof CubicCurve ? curve : null;
  const exact = table.lengths === 'exact';
  const lengths = exact ? integratorFor(curve, fn) : null;
  const n = table.samplesPerSegment;
  const dim = table.dimension;
  const samples = table.samples;
  const steps = lengths ? new Float64Array(n) : null;
  for (let k = first; ; k = (k + 1) % table.segmentCount) {
    // Segment k, its first row at arc length 0. Without segment ends, the length from the segment's last
    // stored row to its end goes to tails[k].
    const [start, end] = segmentRows(table, k);
    if (lengths) lengths.segmentRows(k, n, steps!, 0);
    let local = 0;
    let step = 0;
    for (let j = 0; j <= n; j++) {
      const t = j === n ? 1 : j / n;
      if (cubic) cubicPoint(cubic, k, t, scratch);
      else {
        curve.point(k, t, scratch);
        for (let d = 0; d < dim; d++) if (!(Math.abs(scratch[d]!) < Infinity)) nonFinite(fn, 'point', k, t, scratch, dim);
      }
      if (j > 0) {
        step = steps ? steps[j - 1]! : chord(samples, (start + j - 1) * dim, scratch, 0, dim, diff);
        local += step;
      }
      const r = start + j;
      if (r >= end) break;
      table.segment[r] = k;
      table.t[r] = t;
      table.local[r] = local;
      for (let d = 0; d < dim; d++) samples[r * dim + d] = scratch[d]!;
    }
    table.tails[k] = end - start === n ? step : 0;
    if (k === last) break;
  }
  const arc = table.arcLength, locals = table.local;
  let base = 0;
  for (let k = 0; k < table.segmentCount; k++) {
    const [start, end] = segmentRows(table, k);
    for (let r = start; r < end; r++) arc[r] = locals[r]! + base;
    base = arc[end - 1]! + table.tails[k]!;
  }
}

/**
 * totalLength, the normalized column (arc length past the first row's, over the total) and the bucket index.
 * A curve with no length at all has no arc length to normalize: its rows are spread by parameter instead,
 * (segment + t) / segments, so every segment still gets an equal share of s and sAt inverts paramAt.
 */
function index(table: Table): void {
  const { rows, arcLength: arc, normalized: norm, segment, t } = table;
  const a0 = arc[0]!;
  const total = arc[rows - 1]! - a0;
  table.totalLength = total;
  const byParam = table.samplesPerSegment > 0;
  for (let r = 0; r < rows; r++) {
    norm[r] = total > 0 ? (arc[r]! - a0) / total : byParam ? (segment[r]! + t[r]!) / table.segmentCount : r / (rows - 1);
  }
  norm[rows - 1] = 1;
  let i = 0;
  for (let b = 0; b <= rows; b++) {
    while (i < rows - 2 && norm[i + 1]! <= b / rows) i++;
    table.buckets[b] = i;
  }
}
