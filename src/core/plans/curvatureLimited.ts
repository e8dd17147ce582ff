/**
 * The fastest motion along a path under limits on speed, lateral acceleration v²κ and tangential
 * acceleration: time-optimal time scaling (Bobrow, Dubowsky & Gibson 1985; Lynch & Park, "Modern Robotics",
 * 2017, §9.4). With w(s) = v(s)², the limits are
 *   w ≤ L²(s) = min(v_max², a_lat / κ(s)),   −2·a_dec ≤ dw/ds ≤ 2·a_acc,   w(0) = v_start², w(S) = v_end²,
 * and the fastest w is the largest that meets them, found by a backward pass (braking) and a forward pass
 * (accelerating) over the limit: w_i = min(L_i², w_(i+1) + 2·a_dec·Δs), then w_(i+1) = min(w_(i+1), w_i + 2·a_acc·Δs).
 *
 * Here the passes run over pieces of the curve on which the limit is bounded by straight lines, not over
 * samples, so they are exact and nothing between samples is missed:
 *   - Each segment is cut where its curvature turns and where 1/κ changes from convex to concave in arc
 *     length (both as roots of polynomials, curvatureTurns.ts), and where a_lat/κ crosses v_max². On every
 *     piece κ is then monotone and L² is flat (v_max²), convex or concave. κ comes from
 *     geometry/curvature.ts.
 *   - Below a concave L² lies its chord, below a convex one its tangent (at the piece's middle in t): a line
 *     under L² all along the piece. Inside a piece the fastest w is min(w_i + 2a_acc·x, line, w_(i+1) +
 *     2a_dec·(Δs − x)): accelerate, follow the line, brake. That is uniform acceleration throughout
 *     (profiles/ramps.ts), so the plan's time, distance(time) and speed are closed forms, and every limit
 *     holds everywhere, to rounding.
 *   - The same passes with lines above L² (the tangent of a concave piece, the chord of a convex one) give a
 *     plan faster than the optimum; both bounds are off by O(h²) on a piece of length h. Each segment's pieces
 *     are halved on their own until the two lines agree to 1 + 4·GAP at both ends (so all along: their ratio
 *     is monotone), which puts the two plans' speeds within about 1 + 2·GAP of each other everywhere; then,
 *     while the two durations still differ by more than GAP (pieces stopped by a budget, next to turns too
 *     sharp for their bounds to meet), the pieces whose times differ most are halved. So `duration` is within
 *     GAP of the optimum.
 *   - A segment's pieces are in its own units (arc length from its start, as the path measures it), so they
 *     hold in every path with that segment: updateCurvatureLimited takes them from the plan before an edit
 *     for every segment whose cubic is unchanged, and gives the plan a fresh start gives.
 *   - A corner (two segments meeting at an angle, or a stop inside a segment where the curve turns back) is
 *     taken at speed 0: the direction turns in no distance. So is a stop whose κ is infinite (a cusp); the
 *     piece ending there is halved towards it until 2·a·Δs·κ(other end) ≤ a_lat, and is then limited only by
 *     the ramp from rest, w ≤ 2a·(s − s_stop): near such a stop of a cubic κ grows as 1/√(s − s_stop), so
 *     the lateral acceleration 2a·(s − s_stop)·κ shrinks towards it.
 * Computed in units of the curve's length and maxSpeed, where every w is at most 1.
 */
import { localLength, segmentBases, type ArcLengthPath } from '../arclength/path.js';
import { CubicCurve } from '../curves/cubicCurve.js';
import { curvature, direction } from '../geometry/curvature.js';
import type { TimedProfile } from '../motion.js';
import { buildRamps, rampDistance, rampSpeed, rampSpeedAt } from '../profiles/ramps.js';
import { checkFinite, checkOptions, clampUnit, rangeError, show, typeError } from '../validate.js';
import { curvatureShape, type CurvatureShape } from './curvatureTurns.js';

export interface CurvatureLimitedOptions {
  /** Top speed, in the curve's units per second. */
  maxSpeed: number;
  /** Largest v²κ, in units per second². */
  maxLateralAcceleration: number;
  /** Largest speeding up, in units per second². */
  maxAcceleration: number;
  /** Largest slowing down, in units per second²; maxAcceleration when not given. */
  maxDeceleration?: number;
  /** Speed at the start, default 0. */
  startSpeed?: number;
  /** Speed at the end, default 0. */
  endSpeed?: number;
}

export interface CurvatureLimitedPlan extends TimedProfile {
  readonly kind: 'curvatureLimited';
  /** The limits, with the defaults filled in. */
  readonly limits: Readonly<Required<CurvatureLimitedOptions>>;
  /** Seconds from start to end. */
  readonly duration: number;
  /** Normalized distance at normalized time (a SpeedProfile). */
  distance(time: number): number;
  /** d(distance)/d(time), normalized (a SpeedProfile). */
  velocity(time: number): number;
  /** The plan's speed at `distance` units along the curve, in units per second. */
  speedAt(distance: number): number;
  /** The speed limit at `distance` units: min(maxSpeed, √(maxLateralAcceleration / κ)), 0 at a corner. */
  limitAt(distance: number): number;
  /** The distances, in the curve's units and in order, of the corners and cusps, where the plan stops. */
  readonly corners: readonly number[];
}

/** How close the plan's duration is brought to the optimum's lower bound, relative. */
const GAP = 5e-4;
/** Rounds of halving, and pieces, after which the (valid, if slower) plan is taken as it is. */
const ROUNDS = 64;
const MAX_PIECES = 1 << 21;

/**
 * The fastest motion along an exact path under a top speed, a lateral acceleration v²κ and a tangential
 * acceleration (units per second and per second², the curve's units): a timed profile whose `duration` is in
 * seconds, within 5e-4 of the optimum, every limit held between samples too.
 *
 * @example
 * import { catmullRom, arcLengthPath, curvatureLimited } from 'arcpace';
 * const path = arcLengthPath(catmullRom([[0, 0], [4, 0], [4, 3], [0, 3]]));
 * const plan = curvatureLimited(path, { maxSpeed: 2, maxLateralAcceleration: 1, maxAcceleration: 1 });
 * console.log(plan.duration.toFixed(3), plan.speedAt(path.length / 2).toFixed(3));
 */
export function curvatureLimited(path: ArcLengthPath, options: CurvatureLimitedOptions): CurvatureLimitedPlan {
  return planned('curvatureLimited', path, options, null);
}

/**
 * The plan of `plan`'s limits on `path`, a path of the same curve after an edit (from updateArcLengthPath,
 * or built anew): the same plan `curvatureLimited(path, plan.limits)` gives, but the pieces of every segment
 * whose cubic is the same, bit for bit, are taken from `plan` instead of found again (their curvature's
 * turns, bounds and halvings), so a keyframe drag costs what its few segments cost plus one pass of the
 * passes over all pieces.
 *
 * @example
 * import { catmullRom, arcLengthPath, updateArcLengthPath, curvatureLimited, updateCurvatureLimited } from 'arcpace';
 * const keys = [[0, 0], [4, 0], [4, 3], [0, 3], [0, 6]];
 * const path = arcLengthPath(catmullRom(keys));
 * const plan = curvatureLimited(path, { maxSpeed: 2, maxLateralAcceleration: 1, maxAcceleration: 1 });
 * keys[2] = [4.5, 3];
 * const curve = catmullRom(keys), [first, last] = curve.segmentsAffectedBy(2);
 * const moved = updateCurvatureLimited(plan, updateArcLengthPath(path, curve, first, last));
 * console.log(plan.duration.toFixed(3), moved.duration.toFixed(3));
 */
export function updateCurvatureLimited(plan: CurvatureLimitedPlan, path: ArcLengthPath): CurvatureLimitedPlan {
  const fn = 'updateCurvatureLimited';
  if (!plan || typeof plan !== 'object' || plan.kind !== 'curvatureLimited' || !plan.limits || typeof plan.limits !== 'object') {
    typeError(fn, 'plan must be a CurvatureLimitedPlan (from curvatureLimited)', plan);
  }
  return planned(fn, path, plan.limits, keptPieces.get(plan) ?? null);
}

function planned(fn: string, path: ArcLengthPath, options: CurvatureLimitedOptions, before: Kept | null): CurvatureLimitedPlan {
  if (!path || typeof path.pointAt !== 'function' || !(path.segmentStarts instanceof Float64Array)) {
    typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  if (path.method !== 'exact') {
    throw new RangeError(`${fn}: the path's method is ${show(path.method)}; a plan needs method 'exact' (the default of arcLengthPath), whose lengths are exact, where a table's chords shift every distance and limit`);
  }
  const curve = path.curve;
  if (!(curve instanceof CubicCurve)) {
    typeError(fn, "the path's curve must be a cubic chain (catmullRom, hermite, bezier or polyline), whose curvature maxima can be found; a graph or a custom Curve can bend between any two samples", curve);
  }
  const opts = checkOptions(fn, options);
  const positive = (name: string): number => {
    const v = checkFinite(fn, `options.${name}`, opts[name]);
    if (!(v > 0)) rangeError(fn, `options.${name} must be more than 0`, v);
    return v;
  };
  const vmax = positive('maxSpeed');
  const alat = positive('maxLateralAcceleration');
  const acc = positive('maxAcceleration');
  const dec = opts.maxDeceleration === undefined ? acc : positive('maxDeceleration');
  const endSpeedOf = (name: string): number => {
    if (opts[name] === undefined) return 0;
    const v = checkFinite(fn, `options.${name}`, opts[name]);
    if (v < 0) rangeError(fn, `options.${name} must be 0 or more`, v);
    if (v > vmax) throw new RangeError(`${fn}: options.${name} (${show(v)}) must not be more than options.maxSpeed (${show(vmax)})`);
    return v;
  };
  const startSpeed = endSpeedOf('startSpeed'), endSpeed = endSpeedOf('endSpeed');
  const limits = Object.freeze({ maxSpeed: vmax, maxLateralAcceleration: alat, maxAcceleration: acc, maxDeceleration: dec, startSpeed, endSpeed });
  const length = path.length;
  const checkDistance = (name: string, d: number): number => {
    if (typeof d !== 'number') typeError(`curvatureLimited.${name}`, 'distance must be a number of curve units', d);
    if (d !== d) rangeError(`curvatureLimited.${name}`, 'distance must be a number of curve units', d);
    return d <= 0 ? 0 : d >= length ? 1 : d / length;
  };
  /** The limit at normalized distance s, with κ there. */
  const limitOf = (kappa: number) => (kappa > 0 ? Math.min(vmax, Math.sqrt(alat / kappa)) : vmax);

  if (!(length > 0)) {
    return {
      kind: 'curvatureLimited', path, limits, duration: 0,
      distance: (time) => clampUnit(`curvatureLimited.distance`, 'time', time),
      velocity: (time) => (clampUnit(`curvatureLimited.velocity`, 'time', time), 1),
      speedAt: (d) => (checkDistance('speedAt', d), 0),
      limitAt: (d) => limitOf(path.curvatureAt(checkDistance('limitAt', d))),
      corners: Object.freeze([]),
    };
  }

  const { s, v, corners, kept } = plan(fn, path, curve, { vmax, alat, acc, dec, startSpeed, endSpeed }, before);
  const ramps = buildRamps(s, v);
  const T = ramps.total;
  const made: CurvatureLimitedPlan = {
    kind: 'curvatureLimited',
    path,
    limits,
    corners: Object.freeze(corners.map((c) => c * length)),
    duration: (T * length) / vmax,
    distance(time: number): number {
      const t = clampUnit(`curvatureLimited.distance`, 'time', time);
      return t === 1 ? 1 : rampDistance(ramps, t * T);
    },
    velocity(time: number): number {
      return rampSpeed(ramps, clampUnit(`curvatureLimited.velocity`, 'time', time) * T) * T;
    },
    speedAt(d: number): number {
      return rampSpeedAt(ramps, checkDistance('speedAt', d)) * vmax;
    },
    limitAt(d: number): number {
      const x = checkDistance('limitAt', d);
      // The corners are in order: the nearest one by binary search.
      let lo = 0, hi = corners.length;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (corners[mid]! < x) lo = mid + 1; else hi = mid;
      }
      for (const c of [corners[lo - 1], corners[lo]]) if (c !== undefined && Math.abs(c - x) <= 1e-12) return 0;
      return limitOf(path.curvatureAt(x));
    },
  };
  keptPieces.set(made, kept);
  return made;
}

interface Limits { vmax: number; alat: number; acc: number; dec: number; startSpeed: number; endSpeed: number }

/** A line w = c0 + slope·x over a piece, x from the piece's start. */
interface Line { c0: number; slope: number }

/**
 * One piece of a segment: [ta, tb] in t, [la, lb] in curve units from the segment's start, κ at both ends
 * and at tm, the middle in t (lm from the segment's start). Its limit lines, slopes per curve unit:
 * `lower` ≤ L² ≤ `upper` all along it. `stop`: it starts at a stop inside its segment where the curve turns
 * back (a corner). Pieces are shared between a plan and the plans updated from it: never changed once made.
 */
interface Piece {
  seg: number; ta: number; tb: number; la: number; lb: number; ka: number; kb: number;
  tm: number; lm: number; km: number;
  pole: boolean; stop: boolean; lower: Line; upper: Line;
}

const sameLimits = (a: Limits, b: Limits): boolean =>
  a.vmax === b.vmax && a.alat === b.alat && a.acc === b.acc && a.dec === b.dec && a.startSpeed === b.startSpeed && a.endSpeed === b.endSpeed;

/** The passes over pieces, in units of w = (v / vmax)². */
interface Solved { w: Float64Array; time: Float64Array; total: number; startMax: number; endMax: number; endCap: number }

/**
 * What a plan keeps so that updateCurvatureLimited can reuse it: each segment's pieces (in the segment's own
 * units, so they hold in any path with that segment), and what they were made for.
 */
interface Kept {
  /**
   * A copy of the curve's coefficients, as this plan was made for them: a curve and the versions withKeyframe
   * makes of it share one array (an older version's numbers are swapped in when it is read), so the old curve's
   * own cannot be read beside the new one's.
   */
  coefficients: Float64Array;
  dimension: number; n: number; limits: Limits;
  /** The path's length to a power of 2, by which pieces too short to count were left whole. */
  scale: number;
  /** Each segment's pieces, packed (FIELDS numbers a piece), or null for a segment of no length. */
  segments: readonly (Float64Array | null)[];
}

/** The passes' arrays, reused from plan to plan and grown as needed (plans are made one at a time). */
const SCRATCH: { size: number; f: Float64Array[]; u: Uint8Array[] } = { size: 0, f: [], u: [] };

/**
 * Pieces packed for the passes and for the plans updated from this one, FIELDS numbers a piece: la, lb, ta,
 * tb, ka, kb, the lower line's c0 and slope, the upper's, and flags (FLAT: the two are one line; STOP: it
 * starts at a stop inside its segment; POLE: it ends at a stop with κ = ∞). Typed arrays: a plan of 10,000
 * segments keeps some 480,000 pieces, which as objects made the collector most of its cost.
 */
const FIELDS = 11, FLAT = 1, STOP = 2, POLE = 4;

function pack(p: Piece, out: Float64Array, o: number): void {
  out[o] = p.la; out[o + 1] = p.lb; out[o + 2] = p.ta; out[o + 3] = p.tb; out[o + 4] = p.ka; out[o + 5] = p.kb;
  out[o + 6] = p.lower.c0; out[o + 7] = p.lower.slope; out[o + 8] = p.upper.c0; out[o + 9] = p.upper.slope;
  out[o + 10] = (p.lower === p.upper ? FLAT : 0) | (p.stop ? STOP : 0) | (p.pole ? POLE : 0);
}

const keptPieces = new WeakMap<object, Kept>();

/** Internal (for tests, not exported by the package): each segment's packed pieces a plan keeps, or null. */
export function planSegments(plan: CurvatureLimitedPlan): readonly (Float64Array | null)[] | null {
  return keptPieces.get(plan)?.segments ?? null;
}

/**
 * Plans in normalized units: distance s ∈ [0, 1] (of the length) and speed v / vmax. Returns the breakpoints
 * of the plan's uniform-acceleration pieces, the s of every corner, and the pieces per segment. `before`: a
 * plan's pieces whose segments, where their coefficients are the same bit for bit, are reused.
 */
function plan(fn: string, path: ArcLengthPath, curve: CubicCurve, lim: Limits, before: Kept | null): { s: Float64Array; v: Float64Array; corners: number[]; kept: Kept } {
  const L = path.length, vmax = lim.vmax;
  // w = (v/vmax)², s = distance/L: a_acc becomes a_acc·L/vmax², and κ·v² ≤ a_lat becomes w ≤ lat/κ.
  const a2 = 2 * (lim.acc / vmax) * (L / vmax), d2 = 2 * (lim.dec / vmax) * (L / vmax);
  const lat = (lim.alat / vmax) / vmax;
  const limit2 = (kappa: number) => (kappa > 0 ? lat / kappa : Infinity);
  const start2 = (lim.startSpeed / vmax) ** 2, end2 = (lim.endSpeed / vmax) ** 2;
  const count = curve.segmentCount;
  // Each segment's start in curve units (the sums the path's s makes), the total last; a piece's distances
  // are from its segment's start, so a segment's pieces are the same in every path that holds it.
  const bases = segmentBases(path);
  const scale = 2 ** Math.floor(Math.log2(L));
  const local = (seg: number, t: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, t === 0 ? 0 : localLength(path, seg, t)));
  let shape: CurvatureShape | null = null, shapeSeg = -1;
  const shapeOf = (seg: number) => {
    if (shapeSeg !== seg) { shape = curvatureShape(curve, seg); shapeSeg = seg; }
    return shape!;
  };
  const flat: Line = { c0: 1, slope: 0 };
  // κ, where a stop of C′ found only to rounding (|C′| within 1e-10 of |C″|: a zero tangent of a Hermite
  // end, a root of the speed) counts as the stop it is: Infinity at a cusp, 0 where the curve stops on a
  // line. Its huge finite κ (1e30 at a Hermite end with a zero tangent) would otherwise be a limit of
  // nearly 0 over a length of one ulp, which no halving can shorten.
  const dim = curve.dimension, cf = curve.coefficients;
  const kappa = (seg: number, t: number): number => {
    let v2 = 0, a2 = 0, cross = 0;
    const o = seg * 4 * dim;
    for (let k = 0; k < dim; k++) {
      const v = cf[o + dim + k]! + t * (2 * cf[o + 2 * dim + k]! + 3 * t * cf[o + 3 * dim + k]!), a = 2 * cf[o + 2 * dim + k]! + 6 * t * cf[o + 3 * dim + k]!;
      v2 += v * v;
      a2 += a * a;
    }
    if (!(a2 > 0 && v2 <= 1e-20 * a2 && v2 > 0)) return curvature(curve, seg, t);
    // C″ ∧ C‴ with C‴ = 6d, as curvature() decides at an exact stop; and C′ ∧ C″, since a C′ across C″ (a
    // turn in the width of a rounding) is a sharp bend, not a line: 0 only where both vanish.
    let d2 = 0, turn = 0;
    for (let k = 0; k < dim; k++) {
      const a = 2 * cf[o + 2 * dim + k]! + 6 * t * cf[o + 3 * dim + k]!, j = 6 * cf[o + 3 * dim + k]!;
      const v = cf[o + dim + k]! + t * (2 * cf[o + 2 * dim + k]! + 3 * t * cf[o + 3 * dim + k]!);
      d2 += j * j;
      for (let m = k + 1; m < dim; m++) {
        const am = 2 * cf[o + 2 * dim + m]! + 6 * t * cf[o + 3 * dim + m]!;
        const x = a * 6 * cf[o + 3 * dim + m]! - am * j;
        const y = v * am - (cf[o + dim + m]! + t * (2 * cf[o + 2 * dim + m]! + 3 * t * cf[o + 3 * dim + m]!)) * a;
        cross += x * x;
        turn += y * y;
      }
    }
    return cross <= 1e-24 * a2 * d2 && turn <= 1e-24 * v2 * a2 ? 0 : Infinity;
  };

  /** The limit lines of a piece from its ends and middle (see the file's header), slopes per curve unit. */
  const lines = (p: Piece): void => {
    const A = limit2(p.ka), B = limit2(p.kb), dl = p.lb - p.la;
    if (p.pole || (A >= 1 && B >= 1)) { p.lower = p.upper = flat; return; }
    const least = Math.min(A, B);
    if (!(dl > 0) || !(A < 1 && B < 1)) {
      // No length, or ends either side of 1 (a crossing found to rounding): the smaller end below, 1 above.
      p.lower = { c0: least, slope: 0 };
      p.upper = flat;
      return;
    }
    const chord: Line = { c0: A, slope: (B - A) / dl };
    // The tangent of L² at the middle: dL²/dl = −lat·(dκ/dt) / (|C′|·κ²), per curve unit.
    const speed = curve.speed(p.seg, p.tm);
    const M = limit2(p.km), xm = p.lm - p.la;
    const slope = -(lat * shapeOf(p.seg).slope(p.tm, p.km)) / (speed * p.km * p.km);
    const tangent: Line = Number.isFinite(slope) && speed > 0 ? { c0: M - slope * xm, slope } : { c0: least, slope: 0 };
    if (shapeOf(p.seg).bend(p.tm) < 0) {
      p.lower = chord;
      p.upper = tangent;
    } else {
      // Convex: the tangent is below; far from the middle it may fall below the smaller end, even below 0.
      const low = Math.min(tangent.c0, tangent.c0 + tangent.slope * dl);
      p.lower = low >= 0.5 * least ? tangent : { c0: least, slope: 0 };
      p.upper = chord;
    }
  };
  const make = (seg: number, ta: number, tb: number, la: number, lb: number, ka: number, kb: number, stop: boolean): Piece => {
    const tm = 0.5 * (ta + tb);
    const p: Piece = { seg, ta, tb, la, lb, ka, kb, tm, lm: local(seg, tm, la, lb), km: kappa(seg, tm), pole: false, stop, lower: flat, upper: flat };
    lines(p);
    return p;
  };
  /** A packed piece as a piece again (its middle measured anew), for a round that halves it. */
  const unpack = (seg: number, d: Float64Array, o: number): Piece => {
    const flags = d[o + 10]!, lower = { c0: d[o + 6]!, slope: d[o + 7]! }, ta = d[o + 2]!, tb = d[o + 3]!, tm = 0.5 * (ta + tb);
    return {
      seg, la: d[o]!, lb: d[o + 1]!, ta, tb, tm, lm: local(seg, tm, d[o]!, d[o + 1]!), ka: d[o + 4]!, kb: d[o + 5]!, km: kappa(seg, tm),
      lower, upper: flags & FLAT ? lower : { c0: d[o + 8]!, slope: d[o + 9]! }, stop: (flags & STOP) !== 0, pole: (flags & POLE) !== 0,
    };
  };
  const half = (p: Piece): [Piece, Piece] | null => {
    if (!(p.tm > p.ta && p.tm < p.tb)) return null;
    return [make(p.seg, p.ta, p.tm, p.la, p.lm, p.ka, p.km, p.stop), make(p.seg, p.tm, p.tb, p.lm, p.lb, p.km, p.kb, false)];
  };
  // Within 1 + 2·GAP of each other at both ends (so all along: the ratio of two lines is monotone), the two
  // bounds give speeds within 1 + GAP everywhere, and so durations within GAP of each other and of the optimum.
  const close = (p: Piece): boolean => {
    if (p.lower === p.upper) return true;
    const dl = p.lb - p.la;
    const lo0 = p.lower.c0, lo1 = p.lower.c0 + p.lower.slope * dl, up0 = p.upper.c0, up1 = p.upper.c0 + p.upper.slope * dl;
    return up0 <= (1 + 4 * GAP) * lo0 && up1 <= (1 + 4 * GAP) * lo1;
  };
  // A stop with κ = ∞: the piece ending there is halved towards it until the ramp from rest keeps v²κ ≤ a_lat.
  const ramp2 = (2 * Math.max(lim.acc, lim.dec)) / (vmax * vmax);
  const resolve = (p: Piece, depth: number, out: Piece[]): void => {
    const infA = p.ka === Infinity, infB = p.kb === Infinity;
    if (infA || infB) {
      const outer = infA ? p.kb : p.ka;
      // (a piece with a stop at both ends lies between two stops, within a stop found to rounding: the ramps
      // from rest at its ends limit it; halving it would halve both halves, 2^200 pieces)
      const h = depth < 200 && !(infA && infB) && !(outer < Infinity && ramp2 * (p.lb - p.la) * outer <= lat) ? half(p) : null;
      if (!h) {
        p.pole = true;
        lines(p);
        out.push(p);
        return;
      }
      resolve(h[0], depth + 1, out);
      resolve(h[1], depth + 1, out);
      return;
    }
    // Halved until its two bounds agree, or until the time it can take at its lower bound is below 1e-4 · GAP
    // of the path's length at maxSpeed (a piece next to a turn so sharp that its bounds never meet, or in a
    // segment 1e-7 long, whose time hardly counts), within a budget of pieces a segment; the passes below
    // halve further where it still matters (the global test of the durations). The length is taken to a power
    // of 2 (`scale`), so that a segment's pieces hold for every path of about its length (updates compare it).
    const h = depth < 40 && budget > 0 && made < MAX_PIECES / 2 && !close(p) && !negligible(p) ? half(p) : null;
    if (!h) { out.push(p); return; }
    budget--;
    made++;
    resolve(h[0], depth + 1, out);
    resolve(h[1], depth + 1, out);
  };
  /**
   * Halvings left for the segment being cut (segmentPieces sets it), and made for this plan: past MAX_PIECES / 2
   * of them (a curve of thousands of turns too sharp for their bounds) the rest is left to the global rounds,
   * and an updated plan may then differ from a fresh one by up to GAP (both keep every limit).
   */
  let budget = 0, made = 0;
  const negligible = (p: Piece): boolean => {
    const dl = p.lb - p.la, low = Math.min(p.lower.c0, p.lower.c0 + p.lower.slope * dl);
    return low > 0 && dl / Math.sqrt(low) <= 1e-4 * GAP * scale;
  };

  /** A segment's pieces: cut where κ turns or 1/κ changes its bend, and where the lateral limit meets maxSpeed. */
  const segmentPieces = (seg: number): Piece[] => {
    const sh = shapeOf(seg);
    const knots = [0, ...sh.knots, 1];
    const first: Piece[] = [];
    const total = localLength(path, seg, 1);
    budget = 4096;
    let ta = 0, la = 0, ka = kappa(seg, 0), stop = false;
    for (let i = 1; i < knots.length; i++) {
      const tb = knots[i]!, kb = kappa(seg, tb);
      if ((limit2(ka) - 1) * (limit2(kb) - 1) < 0) {
        let lo = ta, hi = tb;
        for (let it = 0; it < 60; it++) {
          const mid = 0.5 * (lo + hi);
          if ((limit2(kappa(seg, mid)) < 1) === (limit2(ka) < 1)) lo = mid; else hi = mid;
        }
        const tc = 0.5 * (lo + hi), kc = kappa(seg, tc), lc = local(seg, tc, la, total);
        if (tc > ta && tc < tb) {
          first.push(make(seg, ta, tc, la, lc, ka, kc, stop));
          stop = false;
          ta = tc; la = lc; ka = kc;
        }
      }
      const lb = local(seg, tb, la, total);
      first.push(make(seg, ta, tb, la, lb, ka, kb, stop));
      // A stop that turns back inside the segment is a corner (the knots hold every such stop).
      stop = sh.stops.includes(tb);
      ta = tb; la = lb; ka = kb;
    }
    const out: Piece[] = [];
    for (const p of first) resolve(p, 0, out);
    return out;
  };

  // Every segment's pieces: kept from `before` where the segment's coefficients are the same bit for bit
  // (and the samples per segment and limits, by which its distances and lines were made), else made. Each
  // segment's packed pieces are an array of their own, shared with the plan before: nothing is copied.
  const same = before && before.n === path.samplesPerSegment && before.segments.length === count && before.dimension === dim
    && before.scale === scale && sameLimits(before.limits, lim) ? before : null;
  const oldCf = same?.coefficients;
  const segments: (Float64Array | null)[] = new Array(count).fill(null);
  const here = new Array<number>(dim), there = new Array<number>(dim);
  // (and the first piece of each segment: a corner where the segment before it ends in another direction)
  const cornerAt = new Uint8Array(count);
  let previous = -1, M0 = 0;
  for (let seg = 0; seg < count; seg++) {
    if (!(bases[seg + 1]! > bases[seg]!)) continue;
    if (previous >= 0) {
      direction(curve, previous, 1, here);
      direction(curve, seg, 0, there);
      let gap = 0;
      for (let k = 0; k < dim; k++) gap += (here[k]! - there[k]!) ** 2;
      cornerAt[seg] = gap > 1e-18 ? 1 : 0;
    }
    previous = seg;
    let kept = same ? same.segments[seg] ?? null : null;
    if (kept) {
      const o = seg * 4 * dim;
      for (let k = 0; k < 4 * dim && kept; k++) if (!Object.is(cf[o + k], oldCf![o + k])) kept = null;
    }
    if (!kept) {
      const list = segmentPieces(seg);
      kept = new Float64Array(FIELDS * list.length);
      for (let i = 0; i < list.length; i++) pack(list[i]!, kept, FIELDS * i);
    }
    segments[seg] = kept;
    M0 += kept.length / FIELDS;
  }

  // The pieces along the path, for the passes (in arrays reused from plan to plan: a drag asks for one a
  // frame), from the packed numbers, or, once a round has halved some, from the pieces themselves.
  const none: Float64Array = new Float64Array(0), noFlags: Uint8Array = new Uint8Array(0);
  let sa = none, sb = none, ds = none, lowC = none, lowS = none, upC = none, upS = none, ka = none, kb = none;
  let flatLine = noFlags, corner = noFlags;
  const arrays = (M: number): void => {
    if (SCRATCH.size < M) {
      const size = Math.max(M, 2 * SCRATCH.size);
      SCRATCH.f = Array.from({ length: 9 }, () => new Float64Array(size));
      SCRATCH.u = [new Uint8Array(size), new Uint8Array(size)];
      SCRATCH.size = size;
    }
    [sa, sb, ds, lowC, lowS, upC, upS, ka, kb] = SCRATCH.f.map((a) => a.subarray(0, M)) as [Float64Array, Float64Array, Float64Array, Float64Array, Float64Array, Float64Array, Float64Array, Float64Array, Float64Array];
    [flatLine, corner] = SCRATCH.u.map((a) => a.subarray(0, M)) as [Uint8Array, Uint8Array];
  };
  // (a segment's last piece ends where the next segment starts: its sums, not this one's start plus its length)
  const fill = (j: number, seg: number, first: boolean, last: boolean, la: number, lb: number, kA: number, kB: number, lc: number, ls: number, uc: number, us: number, flat: boolean, stop: boolean): void => {
    const base = bases[seg]!;
    sa[j] = Math.min(1, (base + la) / L);
    sb[j] = Math.min(1, (last ? bases[seg + 1]! : base + lb) / L);
    ds[j] = sb[j]! - sa[j]!;
    ka[j] = kA; kb[j] = kB;
    lowC[j] = lc; lowS[j] = ls * L; upC[j] = uc; upS[j] = us * L;
    flatLine[j] = flat ? 1 : 0;
    corner[j] = stop || (first && cornerAt[seg] === 1) ? 1 : 0;
  };
  arrays(M0);
  for (let seg = 0, j = 0; seg < count; seg++) {
    const d = segments[seg];
    if (!d) continue;
    const n = d.length / FIELDS;
    for (let i = 0, o = 0; i < n; i++, o += FIELDS, j++) {
      const flags = d[o + 10]!;
      fill(j, seg, i === 0, i + 1 === n, d[o]!, d[o + 1]!, d[o + 4]!, d[o + 5]!, d[o + 6]!, d[o + 7]!, d[o + 8]!, d[o + 9]!, (flags & FLAT) !== 0, (flags & STOP) !== 0);
    }
  }
  let pieces: Piece[] | null = null;
  const fromPieces = (list: readonly Piece[]): void => {
    arrays(list.length);
    let lastSeg = -1;
    for (let j = 0; j < list.length; j++) {
      const p = list[j]!;
      fill(j, p.seg, p.seg !== lastSeg, j + 1 === list.length || list[j + 1]!.seg !== p.seg, p.la, p.lb, p.ka, p.kb, p.lower.c0, p.lower.slope, p.upper.c0, p.upper.slope, p.lower === p.upper, p.stop);
      lastSeg = p.seg;
    }
  };

  let best: Solved | null = null;
  for (let round = 0; ; round++) {
    const M = sa.length;
    const point = new Float64Array(M + 1), optimistic = new Float64Array(M + 1);
    for (let j = 0; j <= M; j++) {
      const here2 = j < M && corner[j] ? 0 : Math.min(1, limit2(Math.max(j > 0 ? kb[j - 1]! : 0, j < M ? ka[j]! : 0)));
      optimistic[j] = here2;
      let sure = here2;
      if (j > 0) sure = Math.min(sure, lowC[j - 1]! + lowS[j - 1]! * ds[j - 1]!);
      if (j < M) sure = Math.min(sure, lowC[j]!);
      point[j] = Math.max(0, sure);
    }
    const sure = solve(ds, lowC, lowS, point, a2, d2, start2, end2);
    const fast = solve(ds, upC, upS, optimistic, a2, d2, start2, end2);
    // The optimistic plan relaxes every limit, so where it cannot start or end as asked, nothing can.
    infeasible(fn, fast, start2, end2, vmax, true);
    best = sure;
    const ok = sure.startMax >= start2 * (1 - 1e-12) && sure.endCap >= end2 * (1 - 1e-12) && sure.endMax >= end2 * (1 - 1e-12);
    if (ok && sure.total - fast.total <= GAP * sure.total) break;
    if (round >= ROUNDS || M > MAX_PIECES) {
      infeasible(fn, sure, start2, end2, vmax, false);
      break;
    }
    // Rarely reached (every piece's bounds already agree): halve the pieces whose times differ most between
    // the two plans, largest first, until what is left would meet the target: halving a piece cuts its
    // difference about eightfold (both bounds are off by h² over a length h). While the start or end speed
    // is out of reach, also the pieces around the limit that holds it.
    const split = new Uint8Array(M);
    const excess = sure.total - fast.total - 0.5 * GAP * sure.total;
    if (excess > 0) {
      // A piece whose two bounds agree (flat at maxSpeed) differs only by what its neighbours hand it.
      const diff = new Float64Array(M);
      for (let j = 0; j < M; j++) diff[j] = flatLine[j] ? 0 : Math.max(0, sure.time[j]! - fast.time[j]!);
      const sorted = diff.slice().sort();
      let cut = 0, threshold = Infinity;
      for (let k = M - 1; k >= 0 && cut < excess && sorted[k]! > 0; k--) {
        threshold = sorted[k]!;
        cut += 0.875 * threshold;
      }
      // Not those far smaller than the largest, though: where one piece holds most of the excess (next to a
      // turn so sharp that its bound needs many halvings), halving all the others would double the pieces
      // each round for nothing.
      threshold = Math.max(threshold, sorted[M - 1]! / 16);
      for (let j = 0; j < M; j++) if (diff[j]! >= threshold && diff[j]! > 0) split[j] = 1;
    }
    if (!ok) {
      let at = 0, bound = Infinity;
      for (let j = 0; j <= M; j++) {
        const s = j < M ? sa[j]! : 1;
        const b = sure.startMax < start2 * (1 - 1e-12) ? point[j]! + d2 * s : point[j]! + a2 * (1 - s);
        if (b < bound) { bound = b; at = j; }
      }
      if (at > 0) split[at - 1] = 1;
      if (at < M) split[at] = 1;
    }
    if (!pieces) {
      pieces = [];
      for (let seg = 0; seg < count; seg++) {
        const d = segments[seg];
        if (d) for (let o = 0; o < d.length; o += FIELDS) pieces.push(unpack(seg, d, o));
      }
    }
    const next: Piece[] = [];
    let changed = false;
    for (let j = 0; j < M; j++) {
      const h = split[j] ? half(pieces[j]!) : null;
      if (h) {
        changed = true;
        next.push(h[0], h[1]);
      } else next.push(pieces[j]!);
    }
    if (!changed) {
      infeasible(fn, sure, start2, end2, vmax, false);
      break;
    }
    pieces = next;
    fromPieces(pieces);
  }
  M0 = sa.length;

  // (a very large plan's arrays are not kept for the next: 74 bytes a piece)
  if (SCRATCH.size > 1 << 18) { SCRATCH.size = 0; SCRATCH.f = []; SCRATCH.u = []; }

  // The plan's breakpoints: each piece's boundary, and inside it where the active line changes.
  const w = best.w;
  // (typed arrays of room enough: each piece adds at most three breakpoints)
  const S = new Float64Array(3 * M0 + 2), V = new Float64Array(3 * M0 + 2);
  S[0] = sa[0]!; V[0] = Math.sqrt(w[0]!);
  let nb = 1;
  const push = (s: number, w2: number) => {
    const v = Math.sqrt(Math.max(0, w2)), last = nb - 1;
    // Two stops a rounding apart (the ends of a stop found to rounding: 1e-16 of the length) are one stop:
    // at speed 0 at both ends, a stretch between them would take forever.
    if (v === 0 && V[last] === 0 && s - S[last]! <= 1e-12) S[last] = Math.max(S[last]!, s);
    else if (s > S[last]!) { S[nb] = s; V[nb] = v; nb++; }
    // A breakpoint that rounds onto the last one (a ramp of 1e-20 onto a limit line, on a piece 1e-12 long
    // next to a sharp turn) keeps the smaller speed: the two are one point of the envelope, which is concave
    // on each piece, so with the larger one the straight run on to the next breakpoint could pass above a
    // convex limit (by 0.5 % of v²κ at the 1e-6 hairpin's turn, where adjacent tangents do not meet).
    else {
      V[last] = Math.min(V[last]!, v);
      // (and a stop that lands so is one stop with one a rounding before it, as above)
      if (V[last] === 0 && last > 0 && V[last - 1] === 0 && S[last]! - S[last - 1]! <= 1e-12) { S[last - 1] = S[last]!; nb--; }
    }
  };
  for (let j = 0; j < M0; j++) {
    const n = envelope(w[j]!, w[j + 1]!, lowC[j]!, lowS[j]!, ds[j]!, a2, d2);
    for (let k = 0; k < n; k += 2) push(sa[j]! + inner[k]!, inner[k + 1]!);
    push(sb[j]!, w[j + 1]!);
  }
  // A run between two stops whose top rounded onto one of them (braking far stronger than speeding up, or the
  // reverse: the top lies within an ulp of a stop) is left at rest at both ends, which would take forever. Its
  // top is put back where the two ramps from rest meet (at least an ulp from each stop), no faster than either.
  const outS = new Float64Array(2 * nb), outV = new Float64Array(2 * nb);
  let out = 0;
  for (let i = 0; i < nb; i++) {
    outS[out] = S[i]!; outV[out] = V[i]!; out++;
    if (i + 1 === nb || V[i] !== 0 || V[i + 1] !== 0 || !(S[i + 1]! - S[i]! > 1e-12)) continue;
    const ds = S[i + 1]! - S[i]!, ulp = Math.max(Number.MIN_VALUE, S[i + 1]! * Number.EPSILON);
    const x = Math.min(ds - ulp, Math.max(ulp, (ds * d2) / (a2 + d2)));
    outS[out] = S[i]! + x;
    outV[out] = Math.sqrt(Math.max(0, Math.min(a2 * x, d2 * (ds - x))));
    out++;
  }
  outS[out - 1] = 1;
  // (a corner at each end of a segment of no length, a keyframe repeated, is one corner)
  const corners: number[] = [];
  for (let j = 0; j < M0; j++) if (corner[j] && !(corners.length > 0 && sa[j]! - corners[corners.length - 1]! <= 1e-12)) corners.push(sa[j]!);
  return { s: outS.slice(0, out), v: outV.slice(0, out), corners, kept: { coefficients: cf.slice(), dimension: dim, n: path.samplesPerSegment, limits: lim, scale, segments } };
}

/** The inner breakpoints envelope() found: [x, w, x, w], `count` numbers of them. */
const inner = new Float64Array(4);

/**
 * Inside a piece of length ds, w = min(w0 + a2·x, c0 + slope·x, w1 + d2·(ds − x)): accelerate, follow the
 * limit line, brake. The minimum of three lines is concave, so they take turns in order of falling slope;
 * the limit line takes part only with a slope between −d2 and a2 (a steeper one stays above a ramp, as
 * w0 ≤ c0 and w1 ≤ c0 + slope·ds). Writes the inner breakpoints into `inner` as x, w pairs; returns how
 * many numbers it wrote.
 */
function envelope(w0: number, w1: number, c0: number, slope: number, ds: number, a2: number, d2: number): number {
  if (slope < a2 && slope > -d2) {
    const x1 = (c0 - w0) / (a2 - slope), x2 = (w1 + d2 * ds - c0) / (slope + d2);
    if (x1 < x2) {
      inner[0] = x1; inner[1] = w0 + a2 * x1; inner[2] = x2; inner[3] = c0 + slope * x2;
      return 4;
    }
  }
  const x = Math.min(ds, Math.max(0, (w1 + d2 * ds - w0) / (a2 + d2)));
  inner[0] = x; inner[1] = Math.min(w0 + a2 * x, c0 + slope * x);
  return 2;
}

/** Time over a piece whose w is the envelope above, between w0 at x = 0 and w1 at ds. */
function pieceTime(w0: number, w1: number, c0: number, slope: number, ds: number, a2: number, d2: number): number {
  if (!(ds > 0)) return 0;
  const n = envelope(w0, w1, c0, slope, ds, a2, d2);
  let t = 0, x = 0, w = w0;
  for (let k = 0; k <= n; k += 2) {
    const nx = k < n ? inner[k]! : ds, nw = k < n ? inner[k + 1]! : w1;
    if (nx > x) t += (2 * (nx - x)) / (Math.sqrt(Math.max(0, w)) + Math.sqrt(Math.max(0, nw)));
    x = Math.max(x, nx);
    w = nw;
  }
  return t;
}

function solve(ds: Float64Array, c0: Float64Array, slope: Float64Array, point: Float64Array, a2: number, d2: number, start2: number, end2: number): Solved {
  const M = ds.length;
  const w = new Float64Array(M + 1);
  const endCap = point[M]!;
  // How fast the end can be reached at all: braking for every limit but not for the end's own speed, then
  // accelerating from the start.
  w[M] = endCap;
  for (let j = M - 1; j >= 0; j--) w[j] = Math.min(point[j]!, w[j + 1]! + d2 * ds[j]!);
  let reach = Math.min(start2, w[0]!);
  for (let j = 0; j < M; j++) reach = Math.min(w[j + 1]!, reach + a2 * ds[j]!);
  // The plan: brake for every limit and for the end speed, then accelerate from the start speed.
  w[M] = Math.min(end2, endCap);
  for (let j = M - 1; j >= 0; j--) w[j] = Math.min(point[j]!, w[j + 1]! + d2 * ds[j]!);
  const startMax = w[0]!;
  w[0] = Math.min(start2, startMax);
  for (let j = 0; j < M; j++) w[j + 1] = Math.min(w[j + 1]!, w[j]! + a2 * ds[j]!);
  const time = new Float64Array(M);
  let total = 0;
  for (let j = 0; j < M; j++) total += time[j] = pieceTime(w[j]!, w[j + 1]!, c0[j]!, slope[j]!, ds[j]!, a2, d2);
  return { w, time, total, startMax, endMax: reach, endCap };
}

/** Throws when the passes could not start or end at the speeds asked ("about" when from the optimistic plan). */
function infeasible(fn: string, r: Solved, start2: number, end2: number, vmax: number, optimistic: boolean): void {
  const speed = (w2: number) => show(Number((Math.sqrt(Math.max(0, w2)) * vmax).toPrecision(6)));
  const about = optimistic ? 'about ' : '';
  if (r.endCap < end2 * (1 - 1e-12)) {
    throw new RangeError(`${fn}: options.endSpeed (${speed(end2)}) is above the speed limit at the end of the curve, ${speed(r.endCap)}`);
  }
  if (r.startMax < start2 * (1 - 1e-12)) {
    throw new RangeError(`${fn}: options.startSpeed (${speed(start2)}) is too fast to keep to the limits (a bend or the end comes too soon to brake for); it can be at most ${about}${speed(r.startMax)}`);
  }
  if (r.endMax < end2 * (1 - 1e-12)) {
    throw new RangeError(`${fn}: options.endSpeed (${speed(end2)}) cannot be reached by the end within maxAcceleration and the limits; at most ${about}${speed(r.endMax)}`);
  }
}
