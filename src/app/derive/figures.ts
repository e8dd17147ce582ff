/**
 * The lesson's two figures, as data from the core (issue 21):
 *  - the Magnifier: the neighbourhood of the looked-up point, with Method 1's point (on a chord), Method 2's
 *    (on the curve, at the lerped t′) and the exact one, and their distances from the exact point;
 *  - "Error against samples per segment": for n = 1, 2, 4 … 64, the chord table's shortfall
 *    (1 − chord total / exact length), Method 1's largest distance from the exact point, and Method 2's speed
 *    ripple, each by the definition the rest of the app uses (lens.ts, speed.ts).
 * Memoized by curve (the chart) and by derived state and s (the magnifier).
 */
import { arcLengthPath, locate, paramAt, pointAtLerp, pointAtSpline, type Curve, type SampleTable } from 'arcpace';
import type { Derived } from './derive.js';
import { maxErrorOf } from './lens.js';
import { exactPath } from './reference.js';
import { RIPPLE_STEPS, rateOn } from './speed.js';

export interface Magnifier {
  /** The normalized arc length looked at. */
  s: number;
  exact: [number, number];
  /** Method 1 (lerp of the two samples around s) and Method 2 (the curve at the lerped t′), on the table on show (the Lookup panel's). */
  m1: [number, number];
  m2: [number, number];
  /** Their distances from the exact point, in curve units. */
  d1: number;
  d2: number;
  /** The rows around s, and their samples: Method 1's chord. */
  rows: [number, number];
  chord: [[number, number], [number, number]];
  /** Half the width shown, in curve units: all three points and a margin. */
  radius: number;
  /** Exact points of the curve across the window (x0 y0 x1 y1 …). */
  curve: Float64Array;
  /** The table's samples inside the window, with their rows. */
  samples: { row: number; x: number; y: number }[];
  samplesPerSegment: number;
}

const xy = (p: ArrayLike<number>): [number, number] => [p[0]!, p[1]!];

const magnifiers = new WeakMap<Derived, Map<number, Magnifier>>();

export function magnifierOf(d: Derived, s: number): Magnifier {
  let byS = magnifiers.get(d);
  if (!byS) magnifiers.set(d, (byS = new Map()));
  const known = byS.get(s);
  if (known) return known;
  const table = d.table;
  // The exact method's own path when that is the method (no second build during a drag), else the reference.
  const exactP = d.path.method === 'exact' ? d.path : exactPath(d.curve);
  const exact = xy(exactP.pointAt(s));
  const m1 = xy(pointAtLerp(table, s));
  const m2 = xy(pointAtSpline(d.curve, table, s));
  const d1 = Math.hypot(m1[0] - exact[0], m1[1] - exact[1]);
  const d2 = Math.hypot(m2[0] - exact[0], m2[1] - exact[1]);
  const { index: i } = locate(table, s);
  const at = (r: number): [number, number] => [table.samples[r * table.dimension]!, table.samples[r * table.dimension + 1]!];
  const L = exactP.length;
  // Wide enough for the three points and a margin; on a curve where all three meet, a thousandth of its length.
  const spread = Math.max(d1, d2, Math.hypot(m1[0] - m2[0], m1[1] - m2[1]));
  const radius = Math.max(1.8 * spread, L * 1e-3, 1e-12);
  // The curve across the window: five radii of arc on each side of s (a wide figure shows more than one).
  const span = L > 0 ? (5 * radius) / L : 0;
  const COUNT = 81;
  const curve = new Float64Array(2 * COUNT);
  const p = [0, 0];
  for (let k = 0; k < COUNT; k++) {
    const u = Math.min(1, Math.max(0, s - span + (2 * span * k) / (COUNT - 1)));
    exactP.pointAt(u, p);
    curve[2 * k] = p[0]!; curve[2 * k + 1] = p[1]!;
  }
  const samples: Magnifier['samples'] = [];
  // The rows near s (a few on each side: a table of thousands of rows has no others in view).
  for (let r = Math.max(0, i - 8); r <= Math.min(table.rows - 1, i + 9); r++) {
    const [x, y] = at(r);
    if (Math.abs(x - exact[0]) <= 2 * radius && Math.abs(y - exact[1]) <= 2 * radius) samples.push({ row: r, x, y });
  }
  const m: Magnifier = { s, exact, m1, m2, d1, d2, rows: [i, i + 1], chord: [at(i), at(i + 1)], radius, curve, samples, samplesPerSegment: d.doc.samplesPerSegment };
  if (byS.size > 64) byS.clear();
  byS.set(s, m);
  return m;
}

/** The sample counts the chart measures. */
export const CHART_COUNTS = [1, 2, 4, 8, 16, 32, 64] as const;
/** Most table rows one count may build (a long curve stops at fewer counts). */
export const CHART_ROWS = 300_000;

export interface ErrorChart {
  /** The counts measured (those of CHART_COUNTS whose table stays under CHART_ROWS rows). */
  n: number[];
  /** 1 − summed chords / exact length, per count (chords between samples, no segment-end rows). */
  shortfall: number[];
  /** Method 1's largest distance from the exact point over 2,000 equal steps of s, in curve units. */
  method1: number[];
  /** Method 2's speed ripple under the uniform profile: (fastest − slowest) / mean over 481 equal steps of time. */
  ripple: number[];
  /** The exact length the shortfall is of. */
  length: number;
}

const charts = new WeakMap<Curve, ErrorChart>();

/** Whether the chart of this curve is made already (a drag shows it only then). */
export const hasErrorChart = (curve: Curve): boolean => charts.has(curve);

export function errorChartOf(curve: Curve): ErrorChart {
  const known = charts.get(curve);
  if (known) return known;
  const length = exactPath(curve).length;
  const chart: ErrorChart = { n: [], shortfall: [], method1: [], ripple: [], length };
  for (const n of CHART_COUNTS) {
    if (n * curve.segmentCount + curve.segmentCount > CHART_ROWS && chart.n.length > 0) break;
    const lerp = arcLengthPath(curve, { method: 'lerp', samplesPerSegment: n });
    const spline = arcLengthPath(curve, { method: 'spline', samplesPerSegment: n });
    // The summed chords: the lerp path's table (with segment ends, whose extra rows add chords of length 0).
    chart.n.push(n);
    chart.shortfall.push(length > 0 ? Math.max(0, 1 - lerp.table.totalLength / length) : 0);
    chart.method1.push(maxErrorOf(lerp));
    let lo = Infinity, hi = 0, total = 0;
    const table = spline.table;
    for (let i = 0; i <= RIPPLE_STEPS; i++) {
      const v = rateOn(spline, table, curve, Math.min(i / RIPPLE_STEPS, 1 - 1e-9));
      lo = Math.min(lo, v); hi = Math.max(hi, v); total += v;
    }
    const mean = total / (RIPPLE_STEPS + 1);
    chart.ripple.push(mean > 0 ? (hi - lo) / mean : 0);
  }
  charts.set(curve, chart);
  return chart;
}

// Where the counts are on the chart (its x axis is log 2 of n): shared by the drawing and the chart's input.

const LOG_N_MAX = Math.log2(CHART_COUNTS[CHART_COUNTS.length - 1]!);

export interface ChartLayout { left: number; right: number; top: number; bottom: number }

export const CHART_PAD = (ui: number): ChartLayout => ({ left: 36 * ui, right: 10 * ui, top: 8 * ui, bottom: 20 * ui });

/** The x of a sample count on the chart (log 2), in CSS pixels. */
export function chartX(n: number, width: number, pad: ChartLayout): number {
  return pad.left + (Math.log2(Math.max(1, Math.min(64, n))) / LOG_N_MAX) * (width - pad.left - pad.right);
}
/** The sample count at an x on the chart: a whole number, and a measured count (1, 2, 4 … 64) when within a few pixels of one. */
export function chartN(x: number, width: number, pad: ChartLayout): number {
  const u = Math.max(0, Math.min(1, (x - pad.left) / (width - pad.left - pad.right))) * LOG_N_MAX;
  const near = Math.round(u);
  return Math.max(1, Math.min(64, Math.abs(u - near) < 0.12 ? 2 ** near : Math.round(2 ** u)));
}


// ---------------------------------------------------------------------------------------------------------
// The Unrolled curve: the curve laid straight on a ruler of arc length.

export interface Unrolled {
  /** The table's total (the ruler's length) and each row's arc length and normalized value. */
  total: number;
  arc: ArrayLike<number>;
  normalized: ArrayLike<number>;
  /** Where each segment starts on the ruler (normalized), with its keyframe's name. */
  keys: { name: string; s: number }[];
  /**
   * The lookup: s, the rows around it, its fraction between them, the lerped point (Method 1), and Method 2's
   * t′ (the rows' t lerped, on its segment) and the curve's point there.
   */
  lookup: { s: number; i: number; f: number; v0: number; v1: number; point: [number, number]; t0: number; t1: number; tPrime: { segment: number; t: number }; spline: [number, number] };
  /** The speed-controlled Watson's s now, or null when the playback is at its start and stopped. */
  watson: number | null;
}

/** The ruler for the shown table (its normalized column: the lecture's printed one, or the table's own). */
/**
 * `nameOf(c)`: the name of the keyframe where segment c starts (c = the segment count: where the last ends; p0
 * again on a closed curve, b3c on a Bézier chain, '' where no keyframe is there).
 */
export function unrolledOf(curve: Curve, table: SampleTable, normalized: readonly number[] | null, s: number, watson: number | null, nameOf: (segment: number) => string): Unrolled {
  const norm: ArrayLike<number> = normalized ?? table.normalized;
  const keys: Unrolled['keys'] = [];
  let last = -1;
  for (let r = 0; r < table.rows; r++) {
    const seg = table.segment[r]!;
    if (table.t[r] === 0 && seg !== last) { keys.push({ name: nameOf(seg), s: norm[r]! }); last = seg; }
  }
  keys.push({ name: nameOf(table.segment[table.rows - 1]! + 1), s: 1 });
  const { index: i } = locate(table, s);
  const v0 = norm[i]!, v1 = norm[i + 1]!;
  const f = v1 > v0 ? (s - v0) / (v1 - v0) : 0;
  const p = pointAtLerp(table, s);
  const tPrime = paramAt(table, s);
  const q = curve.point(tPrime.segment, tPrime.t);
  const t0 = table.t[i]!, t1 = table.t[i + 1]! + (table.segment[i + 1]! - table.segment[i]!);
  return { total: table.totalLength, arc: table.arcLength, normalized: norm, keys, lookup: { s, i, f, v0, v1, point: [p[0]!, p[1]!], t0, t1, tPrime, spline: [q[0]!, q[1]!] }, watson };
}
