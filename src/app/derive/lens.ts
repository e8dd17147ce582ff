/**
 * The accuracy lens: how wrong the chosen method is, where, and how many samples it takes to stop being wrong.
 * The reference is the exact method, arcLengthPath(curve) (adaptive quadrature + Newton). Everything here is
 * computed by the core and memoized by the derived state's identity (so by document identity); the search
 * for "samples per segment needed" runs only when the lens is on.
 */
import { arcLengthPath, type ArcLengthPath, type Curve } from 'arcpace';
import type { Derived } from './derive.js';
import { exactPath } from './reference.js';
import { positionRate, RIPPLE_STEPS } from './speed.js';

/** How many s values the error is measured at: s = i / (COUNT − 1). */
export const LENS_SAMPLES = 2000;
/** Largest samples per segment the search tries, and the most table rows one trial may build. */
export const SEARCH_MAX = 65536;
export const SEARCH_ROWS = 1_000_000;

export interface Lens {
  method: string;
  length: number;
  /** Exact points at the LENS_SAMPLES values of s, x0 y0 x1 y1 … */
  points: Float64Array;
  /** Position error of the chosen method at each of those s, in curve units. */
  errors: Float64Array;
  maxError: number;
  meanError: number;
  /** maxError / exact length. */
  relative: number;
  /** Error of the chosen method at each displayed table row's normalized s. */
  rowErrors: Float64Array;
  /** (max − min) / mean of the true speed under the uniform profile, at `frames` equal steps of time (the speed plot's own). */
  ripple: number;
  frames: number;
  /** Colours of the curve pieces between consecutive exact points. */
  colors: string[];
}

const sSet = (() => {
  const s = new Float64Array(LENS_SAMPLES);
  for (let i = 0; i < LENS_SAMPLES; i++) s[i] = i / (LENS_SAMPLES - 1);
  return s;
})();

/** The reference's points at the lens's s values, per curve and per reference table (see exactPath's avoid). */
const exactPoints = new WeakMap<Curve, Map<number, Float64Array>>();
function exactPointsOf(curve: Curve, avoid: number): Float64Array {
  const exact = exactPath(curve, avoid);
  let byTable = exactPoints.get(curve);
  if (!byTable) exactPoints.set(curve, (byTable = new Map()));
  let pts = byTable.get(exact.samplesPerSegment);
  if (!pts) {
    pts = new Float64Array(2 * LENS_SAMPLES);
    const p = [0, 0];
    for (let i = 0; i < LENS_SAMPLES; i++) {
      exact.pointAt(sSet[i]!, p);
      pts[2 * i] = p[0]!; pts[2 * i + 1] = p[1]!;
    }
    byTable.set(exact.samplesPerSegment, pts);
  }
  return pts;
}

/** Position errors of `path` against the exact points, over the fixed set of s. */
function errorsOf(path: ArcLengthPath, exact: Float64Array): Float64Array {
  const out = new Float64Array(LENS_SAMPLES);
  const p = [0, 0];
  for (let i = 0; i < LENS_SAMPLES; i++) {
    path.pointAt(sSet[i]!, p);
    out[i] = Math.hypot(p[0]! - exact[2 * i]!, p[1]! - exact[2 * i + 1]!);
  }
  return out;
}

const maxErrors = new WeakMap<ArcLengthPath, number>();

/** The largest distance between `path`'s points and the exact ones over the lens's s values (kept per path). */
export function maxErrorOf(path: ArcLengthPath): number {
  const known = maxErrors.get(path);
  if (known !== undefined) return known;
  let m = 0;
  for (const e of errorsOf(path, exactPointsOf(path.curve, path.samplesPerSegment))) m = Math.max(m, e);
  maxErrors.set(path, m);
  return m;
}

// Viridis (Smith & van der Walt), sampled at 9 stops: colour-blind safe and sequential, dark = small error.
export const VIRIDIS: [number, number, number][] = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141], [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
];

export function viridis(x: number): string {
  const v = Math.max(0, Math.min(1, Number.isFinite(x) ? x : 0)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(v)), f = v - i;
  const a = VIRIDIS[i]!, b = VIRIDIS[i + 1]!;
  return `rgb(${Math.round(a[0] + f * (b[0] - a[0]))}, ${Math.round(a[1] + f * (b[1] - a[1]))}, ${Math.round(a[2] + f * (b[2] - a[2]))})`;
}

const lenses = new WeakMap<Derived, Lens>();

export function lens(d: Derived): Lens {
  const known = lenses.get(d);
  if (known) return known;
  const exact = exactPath(d.curve, d.doc.samplesPerSegment);
  const points = exactPointsOf(d.curve, d.doc.samplesPerSegment);
  const errors = errorsOf(d.path, points);
  let maxError = 0, sum = 0;
  for (const e of errors) { maxError = Math.max(maxError, e); sum += e; }
  const table = d.table;
  const rowErrors = new Float64Array(table.rows);
  const p = [0, 0], q = [0, 0];
  for (let r = 0; r < table.rows; r++) {
    const s = table.normalized[r]!;
    d.path.pointAt(s, p);
    exact.pointAt(s, q);
    rowErrors[r] = Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!);
  }
  // Speed ripple: the speed-controlled Watson's true speed under the uniform profile, by the one definition the
  // speed plot's caption uses too (speedSeries, controlledFacts): |dP/ds| where the method puts him (speed.ts),
  // at the same RIPPLE_STEPS + 1 equal steps of time. Under the uniform profile s is the time's fraction, so
  // the duration only scales it. (Distances per frame averaged the peaks away: 60.7 % against the caption's
  // 63.2 %, and the exact method's constant speed read as a rounding, "6.36e-15 of itself".)
  let lo = Infinity, hi = 0, total = 0;
  for (let i = 0; i <= RIPPLE_STEPS; i++) {
    const v = positionRate(d, Math.min(i / RIPPLE_STEPS, 1 - 1e-9));
    lo = Math.min(lo, v); hi = Math.max(hi, v); total += v;
  }
  const frames = RIPPLE_STEPS + 1;
  const mean = total / frames;
  const ripple = mean > 0 ? (hi - lo) / mean : 0;
  const scale = maxError > 0 ? maxError : 1;
  const colors: string[] = [];
  for (let i = 0; i < LENS_SAMPLES - 1; i++) colors.push(viridis(Math.max(errors[i]!, errors[i + 1]!) / scale));
  const l: Lens = {
    method: d.path.method, length: exact.length, points, errors, maxError, meanError: sum / LENS_SAMPLES,
    relative: exact.length > 0 ? maxError / exact.length : 0, rowErrors, ripple, frames, colors,
  };
  lenses.set(d, l);
  return l;
}

export interface Needed {
  /** Smallest samples per segment whose max position error is ≤ ε, or null when none up to the limits is. */
  n: number | null;
  /** That n's max error. */
  error: number;
  /** Largest n tried. */
  tried: number;
  trials: number;
}

const searches = new WeakMap<Curve, Map<string, Needed>>();

/**
 * Samples per segment needed for max position error ≤ eps with `method`: doubling from 1, then bisection over
 * the integers, each trial an arcLengthPath(curve, { method, samplesPerSegment: n }) measured against the exact
 * points at the fixed set of s. The n returned is one that was measured to meet eps.
 */
export function samplesNeeded(curve: Curve, method: 'lerp' | 'spline' | 'exact', eps: number): Needed {
  let byCurve = searches.get(curve);
  if (!byCurve) { byCurve = new Map(); searches.set(curve, byCurve); }
  const key = `${method}:${eps}`;
  const known = byCurve.get(key);
  if (known) return known;
  const cache = new Map<number, number>();
  let trials = 0;
  const err = (n: number) => {
    let e = cache.get(n);
    if (e === undefined) { e = maxErrorOf(arcLengthPath(curve, { method, samplesPerSegment: n })); cache.set(n, e); trials++; }
    return e;
  };
  const maxN = Math.max(1, Math.min(SEARCH_MAX, Math.floor(SEARCH_ROWS / curve.segmentCount) - 1));
  let lo = 0, hi = 1;
  let result: Needed;
  while (hi <= maxN && err(hi) > eps) { lo = hi; hi *= 2; }
  if (hi > maxN) {
    if (lo < maxN && err(maxN) <= eps) hi = maxN;
    else { result = { n: null, error: err(lo || 1), tried: lo || 1, trials }; byCurve.set(key, result); return result; }
  }
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (err(mid) <= eps) hi = mid; else lo = mid;
  }
  result = { n: hi, error: err(hi), tried: Math.max(...cache.keys()), trials };
  byCurve.set(key, result);
  return result;
}
