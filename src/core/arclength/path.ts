/**
 * An arc-length parameterized path: s ∈ [0, 1] (normalized distance along the curve) → point.
 *
 *   'lerp'   Method 1 of the lecture: chords between table samples.
 *   'spline' Method 2 of the lecture: t′ from the table, then the spline itself.
 *   'exact'  The table holds true arc lengths (adaptive Gauss–Kronrod, Guenter & Parent 1990); t′ is then
 *            refined by Newton's method on L(t) − s·length = 0, whose derivative is the speed |C'(t)|, kept
 *            inside the table's bracket by bisection when a step would leave it (Eberly, "Moving Along a
 *            Curve with Specified Speed", 2008). Each Newton step integrates only from the previous iterate,
 *            so the steps after the first cost a five-point Gauss rule.
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, MutablePoint, SegmentParam } from '../types.js';
import { checkInteger, checkOptions, clampUnit, show } from '../validate.js';
import { findRow, fractionAt, lerpRows, paramAtRow } from './lookup.js';
import { integratorFor, type Integrator } from './quadrature.js';
import { buildSampleTable, checkCurve, rebuildSegments, type SampleTable } from './sampleTable.js';
import { curvature, tangentAngle } from '../geometry/curvature.js';

export type Method = 'lerp' | 'spline' | 'exact';

export interface ArcLengthPathOptions {
  /** 'exact' (default), 'spline' (Method 2) or 'lerp' (Method 1). */
  method?: Method;
  /** Rows per segment of the table, default 16. */
  samplesPerSegment?: number;
}

export interface ArcLengthPath {
  readonly curve: Curve;
  readonly method: Method;
  /** Length of the curve: exact for 'exact', the sum of chords for the lecture's methods. */
  readonly length: number;
  readonly table: SampleTable;
  /** Normalized arc length at the start of each segment (keyframe), and 1 at the end: segmentCount + 1 values. */
  readonly segmentStarts: Float64Array;
  /** The point at normalized arc length s (clamped to [0, 1]). */
  pointAt<O extends MutablePoint = number[]>(s: number, out?: O): O;
  /** Segment and local t at normalized arc length s. */
  paramAt(s: number): SegmentParam;
  /** Unit tangent at s (zero where the curve stands still). */
  tangentAt<O extends MutablePoint = number[]>(s: number, out?: O): O;
  /** Normalized arc length at (segment, t): the forward map, inverse of paramAt. */
  sAt(segment: number, t: number): number;
  /** Curvature κ ≥ 0 at s, in any dimension (Infinity at a cusp; see geometry/curvature.ts). */
  curvatureAt(s: number): number;
  /** Angle in radians of the direction of travel at s, for 2-D curves (a RangeError otherwise). */
  angleAt(s: number): number;
}

export function arcLengthPath(curve: Curve, options?: ArcLengthPathOptions): ArcLengthPath {
  const fn = 'arcLengthPath';
  checkCurve(fn, curve);
  const opts = checkOptions(fn, options);
  const method = (opts.method ?? DEFAULTS.method) as Method;
  if (method !== 'lerp' && method !== 'spline' && method !== 'exact') {
    throw new RangeError(`${fn}: options.method must be 'lerp', 'spline' or 'exact', got ${show(method)}`);
  }
  const samplesPerSegment = opts.samplesPerSegment === undefined ? DEFAULTS.samplesPerSegment
    : checkInteger(fn, 'options.samplesPerSegment', opts.samplesPerSegment, 1, DEFAULTS.maxSamplesPerSegment);
  const table = buildSampleTable(curve, { samplesPerSegment, segmentEnds: true, lengths: method === 'exact' ? 'exact' : 'chords' });
  return makePath(curve, method, table);
}

/**
 * The same path for a curve whose segments first … last changed (a dragged keyframe: curve.segmentsAffectedBy),
 * resampling only those. first > last wraps round a closed curve.
 */
export function updateArcLengthPath(path: ArcLengthPath, curve: Curve, first: number, last: number): ArcLengthPath {
  checkCurve('updateArcLengthPath', curve);
  if (!path || typeof path !== 'object' || !path.table || typeof path.pointAt !== 'function') {
    throw new TypeError(`updateArcLengthPath: path must be an ArcLengthPath (from arcLengthPath), got ${show(path)}`);
  }
  return makePath(curve, path.method, rebuildSegments(path.table, curve, first, last));
}

function makePath(curve: Curve, method: Method, table: SampleTable): ArcLengthPath {
  const dim = curve.dimension;
  const per = table.samplesPerSegment + 1;
  const segmentStarts = new Float64Array(curve.segmentCount + 1);
  for (let k = 0; k < curve.segmentCount; k++) segmentStarts[k] = table.normalized[k * per]!;
  segmentStarts[curve.segmentCount] = 1;
  const lengths = integratorFor(curve);

  const pointAt = <O extends MutablePoint = number[]>(s: number, out?: O): O => {
    const ss = clampUnit('pointAt', 's', s);
    if (method === 'lerp') {
      const i = findRow(table, ss);
      const f = fractionAt(table, i, ss);
      const o = (out ?? new Array<number>(dim)) as O;
      lerpRows(table.samples, i * dim, dim, f, o);
      return o;
    }
    if (method === 'exact') {
      // The row's segment and Newton's t, without a SegmentParam in between.
      const i = findRow(table, ss);
      return curve.point(table.segment[i]!, newton(table, lengths, i, ss), out);
    }
    const p = paramOf(method, table, lengths, ss);
    return curve.point(p.segment, p.t, out);
  };

  return {
    curve,
    method,
    length: table.totalLength,
    table,
    segmentStarts,
    pointAt,
    paramAt: (s: number) => paramOf(method, table, lengths, clampUnit('paramAt', 's', s)),
    tangentAt<O extends MutablePoint = number[]>(s: number, out?: O): O {
      const p = paramOf(method, table, lengths, clampUnit('tangentAt', 's', s));
      const o = curve.derivative(p.segment, p.t, out);
      let sum = 0;
      for (let d = 0; d < dim; d++) sum += o[d]! * o[d]!;
      const len = Math.sqrt(sum);
      for (let d = 0; d < dim; d++) o[d] = len > 0 ? o[d]! / len : 0;
      return o;
    },
    sAt(segment: number, t: number): number {
      if (!Number.isInteger(segment) || segment < 0 || segment >= curve.segmentCount) {
        throw new RangeError(`sAt: segment must be an integer from 0 to ${curve.segmentCount - 1}, got ${show(segment)}`);
      }
      const tt = clampUnit('sAt', 't', t);
      const j = Math.min(table.samplesPerSegment - 1, Math.floor(tt * table.samplesPerSegment));
      const r = segment * per + j;
      const ta = table.t[r]!, tb = table.t[r + 1]!;
      let within: number;
      if (method === 'exact') {
        const tol = (table.arcLength[r + 1]! - table.arcLength[r]!) * DEFAULTS.tolerance;
        within = lengths.length(segment, ta, tt, tol);
      } else {
        within = (table.arcLength[r + 1]! - table.arcLength[r]!) * ((tt - ta) / (tb - ta));
      }
      const total = table.totalLength;
      if (!(total > 0)) return segmentStarts[segment]! + (segmentStarts[segment + 1]! - segmentStarts[segment]!) * tt;
      return Math.min(1, (table.arcLength[r]! + within) / total);
    },
    curvatureAt(s: number): number {
      const p = paramOf(method, table, lengths, clampUnit('curvatureAt', 's', s));
      return curvature(curve, p.segment, p.t);
    },
    angleAt(s: number): number {
      const p = paramOf(method, table, lengths, clampUnit('angleAt', 's', s));
      return tangentAngle('angleAt', curve, p.segment, p.t);
    },
  };
}

/**
 * Segment and t at normalized arc length s ∈ [0, 1]: Newton's on the row for 'exact', the lecture's t′ (lerp
 * of the row's t) otherwise. A plain function of the path's state rather than a closure per path, so the
 * optimized code serves every path.
 */
function paramOf(method: Method, table: SampleTable, lengths: Integrator, s: number): SegmentParam {
  const i = findRow(table, s);
  if (method === 'exact') return { segment: table.segment[i]!, t: newton(table, lengths, i, s) };
  return paramAtRow(table, i, fractionAt(table, i, s));
}

/**
 * Newton's method for t with L(t_i → t) = s·length − arcLength_i inside row i's bracket [t_i, t_(i+1)],
 * falling back to bisection whenever a step leaves the bracket or the speed vanishes. It starts from the
 * monotone cubic Hermite inverse of the row (firstGuess) and bends each step by the speed's slope (Halley's
 * method: f = L − target, f' = |C'|, f'' = d|C'|/dt), so one short step usually meets the tolerance.
 */
function newton(table: SampleTable, lengths: Integrator, i: number, s: number): number {
  const segment = table.segment[i]!;
  const ta = table.t[i]!, tb = table.t[i + 1]!;
  const la = table.arcLength[i]!, span = table.arcLength[i + 1]! - la;
  if (s >= 1) return tb;
  // A row with no length (a curve that stands still): t by the lookup's fraction, as Method 2 would.
  if (!(span > 0)) return ta + (tb - ta) * fractionAt(table, i, s);
  const target = s * table.totalLength - la;
  if (target <= 0) return ta;
  if (target >= span) return tb;
  const tol = span * DEFAULTS.tolerance;
  let lo = ta, hi = tb;
  let x = firstGuess(lengths, segment, ta, tb, span, target);
  let g = lengths.length(segment, ta, x, tol);
  for (let iter = 0; iter < 60; iter++) {
    const f = g - target;
    if (Math.abs(f) <= tol) break;
    if (f > 0) hi = x; else lo = x;
    const v = lengths.speed(segment, x);
    let next = NaN;
    if (v > 0) {
      // Halley: f'' = d|C'|/dt = C'·C'' / |C'|.
      const bent = v - (f * lengths.speedDot(segment, x)) / (2 * v * v);
      next = x - f / (bent > 0 ? bent : v);
    }
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === x || hi - lo <= 2e-16) break;
    const step = Math.abs(next - x) < 1e-3 * (tb - ta)
      ? lengths.step(segment, Math.min(x, next), Math.max(x, next), tol)
      : lengths.length(segment, Math.min(x, next), Math.max(x, next), tol);
    g += next > x ? step : -step;
    x = next;
  }
  return x;
}

/**
 * Where row [ta, tb] (arc length span) reaches arc length `target`, from the speeds at its two ends: the cubic
 * Hermite t(ℓ) with t(0) = ta, t(span) = tb, t'(0) = 1/|C'(ta)|, t'(span) = 1/|C'(tb)|. Its end slopes, scaled
 * to the unit square, lie in [0, 3] when it is monotone (Fritsch & Carlson 1980); otherwise (a speed near
 * zero at an end) the lerp, as the lecture's Method 2 would guess.
 */
function firstGuess(lengths: Integrator, segment: number, ta: number, tb: number, span: number, target: number): number {
  const h = tb - ta;
  const u = target / span;
  const m0 = span / (lengths.speed(segment, ta) * h);
  const m1 = span / (lengths.speed(segment, tb) * h);
  if (!(m0 <= 3 && m1 <= 3)) return ta + h * u;
  return ta + h * (u + u * (1 - u) * ((m0 - 1) * (1 - u) - (m1 - 1) * u));
}
