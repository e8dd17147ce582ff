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
 *     plan faster than the optimum. The pieces where the two plans differ most are halved until their
 *     durations agree to 5e-4, which bounds the plan's distance from the optimum; both bounds are off by
 *     O(h²) on a piece of length h.
 *   - A corner (two segments meeting at an angle, or a stop inside a segment where the curve turns back) is
 *     taken at speed 0: the direction turns in no distance. So is a stop whose κ is infinite (a cusp); the
 *     piece ending there is halved towards it until 2·a·Δs·κ(other end) ≤ a_lat, and is then limited only by
 *     the ramp from rest, w ≤ 2a·(s − s_stop): near such a stop of a cubic κ grows as 1/√(s − s_stop), so
 *     the lateral acceleration 2a·(s − s_stop)·κ shrinks towards it.
 * Computed in units of the curve's length and maxSpeed, where every w is at most 1.
 */
import type { ArcLengthPath } from '../arclength/path.js';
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
  const fn = 'curvatureLimited';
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
    if (typeof d !== 'number') typeError(`${fn}.${name}`, 'distance must be a number of curve units', d);
    if (d !== d) rangeError(`${fn}.${name}`, 'distance must be a number of curve units', d);
    return d <= 0 ? 0 : d >= length ? 1 : d / length;
  };
  /** The limit at normalized distance s, with κ there. */
  const limitOf = (kappa: number) => (kappa > 0 ? Math.min(vmax, Math.sqrt(alat / kappa)) : vmax);

  if (!(length > 0)) {
    return {
      kind: 'curvatureLimited', path, limits, duration: 0,
      distance: (time) => clampUnit(`${fn}.distance`, 'time', time),
      velocity: (time) => (clampUnit(`${fn}.velocity`, 'time', time), 1),
      speedAt: (d) => (checkDistance('speedAt', d), 0),
      limitAt: (d) => limitOf(path.curvatureAt(checkDistance('limitAt', d))),
      corners: Object.freeze([]),
    };
  }

  const { s, v, corners } = plan(path, curve, { vmax, alat, acc, dec, startSpeed, endSpeed });
  const ramps = buildRamps(s, v);
  const T = ramps.total;
  return {
    kind: 'curvatureLimited',
    path,
    limits,
    corners: Object.freeze(corners.map((c) => c * length)),
    duration: (T * length) / vmax,
    distance(time: number): number {
      const t = clampUnit(`${fn}.distance`, 'time', time);
      return t === 1 ? 1 : rampDistance(ramps, t * T);
    },
    velocity(time: number): number {
      return rampSpeed(ramps, clampUnit(`${fn}.velocity`, 'time', time) * T) * T;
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
}

interface Limits { vmax: number; alat: number; acc: number; dec: number; startSpeed: number; endSpeed: number }

/** A line w = c0 + slope·x over a piece, x from the piece's start. */
interface Line { c0: number; slope: number }

/**
 * One piece of a segment: [ta, tb] in t, [sa, sb] in normalized distance, κ at both ends and at tm, the
 * middle in t. Its limit lines: `lower` ≤ L² ≤ `upper` all along it.
 */
interface Piece {
  seg: number; ta: number; tb: number; sa: number; sb: number; ka: number; kb: number;
  tm: number; sm: number; km: number;
  pole: boolean; corner: boolean; lower: Line; upper: Line;
}

/** The passes over pieces, in units of w = (v / vmax)². */
interface Solved { w: Float64Array; time: Float64Array; total: number; startMax: number; endMax: number; endCap: number }

/**
 * Plans in normalized units: distance s ∈ [0, 1] (of the length) and speed v / vmax. Returns the breakpoints
 * of the plan's uniform-acceleration pieces and the s of every corner.
 */
function plan(path: ArcLengthPath, curve: CubicCurve, lim: Limits): { s: Float64Array; v: Float64Array; corners: number[] } {
  const fn = 'curvatureLimited';
  const L = path.length, vmax = lim.vmax;
  // w = (v/vmax)², s = distance/L: a_acc becomes a_acc·L/vmax², and κ·v² ≤ a_lat becomes w ≤ lat/κ.
  const a2 = 2 * (lim.acc / vmax) * (L / vmax), d2 = 2 * (lim.dec / vmax) * (L / vmax);
  const lat = (lim.alat / vmax) / vmax;
  const limit2 = (kappa: number) => (kappa > 0 ? lat / kappa : Infinity);
  const start2 = (lim.startSpeed / vmax) ** 2, end2 = (lim.endSpeed / vmax) ** 2;
  const starts = path.segmentStarts;
  const sOf = (seg: number, t: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, t === 0 ? starts[seg]! : t === 1 ? starts[seg + 1]! : path.sAt(seg, t)));
  const shapes = new Map<number, CurvatureShape>();
  const shapeOf = (seg: number) => {
    let sh = shapes.get(seg);
    if (!sh) shapes.set(seg, (sh = curvatureShape(curve, seg)));
    return sh;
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

  /** The limit lines of a piece from its ends and middle (see the file's header). */
  const lines = (p: Piece): void => {
    const A = limit2(p.ka), B = limit2(p.kb), ds = p.sb - p.sa;
    if (p.pole || (A >= 1 && B >= 1)) { p.lower = p.upper = flat; return; }
    const least = Math.min(A, B);
    if (!(ds > 0) || !(A < 1 && B < 1)) {
      // No length, or ends either side of 1 (a crossing found to rounding): the smaller end below, 1 above.
      p.lower = { c0: least, slope: 0 };
      p.upper = flat;
      return;
    }
    const chord: Line = { c0: A, slope: (B - A) / ds };
    // The tangent of L² at the middle: dL²/ds = −lat·(dκ/dt) / (|C′|·κ²), per unit of normalized distance.
    const speed = curve.speed(p.seg, p.tm);
    const M = limit2(p.km), xm = p.sm - p.sa;
    const slope = -(lat * L * shapeOf(p.seg).slope(p.tm, p.km)) / (speed * p.km * p.km);
    const tangent: Line = Number.isFinite(slope) && speed > 0 ? { c0: M - slope * xm, slope } : { c0: least, slope: 0 };
    if (shapeOf(p.seg).bend(p.tm) < 0) {
      p.lower = chord;
      p.upper = tangent;
    } else {
      // Convex: the tangent is below; far from the middle it may fall below the smaller end, even below 0.
      const low = Math.min(tangent.c0, tangent.c0 + tangent.slope * ds);
      p.lower = low >= 0.5 * least ? tangent : { c0: least, slope: 0 };
      p.upper = chord;
    }
  };
  const make = (seg: number, ta: number, tb: number, sa: number, sb: number, ka: number, kb: number, corner: boolean): Piece => {
    const tm = 0.5 * (ta + tb);
    const p: Piece = { seg, ta, tb, sa, sb, ka, kb, tm, sm: sOf(seg, tm, sa, sb), km: kappa(seg, tm), pole: false, corner, lower: flat, upper: flat };
    lines(p);
    return p;
  };
  const half = (p: Piece): [Piece, Piece] | null => {
    if (!(p.tm > p.ta && p.tm < p.tb)) return null;
    return [make(p.seg, p.ta, p.tm, p.sa, p.sm, p.ka, p.km, p.corner), make(p.seg, p.tm, p.tb, p.sm, p.sb, p.km, p.kb, false)];
  };

  // The pieces, segment by segment, cut where κ turns or 1/κ changes its bend; corners where consecutive
  // segments meet at an angle.
  let pieces: Piece[] = [];
  const here = new Array<number>(curve.dimension), there = new Array<number>(curve.dimension);
  let previous = -1;
  for (let seg = 0; seg < curve.segmentCount; seg++) {
    if (!(starts[seg + 1]! > starts[seg]!)) continue;
    let corner = false;
    if (previous >= 0) {
      direction(curve, previous, 1, here);
      direction(curve, seg, 0, there);
      let gap = 0;
      for (let k = 0; k < curve.dimension; k++) gap += (here[k]! - there[k]!) ** 2;
      corner = gap > 1e-18;
    }
    previous = seg;
    const shape = shapeOf(seg);
    const knots = [0, ...shape.knots, 1];
    let ta = 0, sa = starts[seg]!, ka = kappa(seg, 0);
    for (let i = 1; i < knots.length; i++) {
      const tb = knots[i]!, kb = kappa(seg, tb);
      // Where L² crosses 1 (the lateral limit meets maxSpeed) the piece is cut, so that each part is flat or bent.
      if ((limit2(ka) - 1) * (limit2(kb) - 1) < 0) {
        let lo = ta, hi = tb;
        for (let it = 0; it < 60; it++) {
          const mid = 0.5 * (lo + hi);
          if ((limit2(kappa(seg, mid)) < 1) === (limit2(ka) < 1)) lo = mid; else hi = mid;
        }
        const tc = 0.5 * (lo + hi), kc = kappa(seg, tc), sc = sOf(seg, tc, sa, 1);
        if (tc > ta && tc < tb) {
          pieces.push(make(seg, ta, tc, sa, sc, ka, kc, corner));
          corner = false;
          ta = tc; sa = sc; ka = kc;
        }
      }
      const sb = sOf(seg, tb, sa, 1);
      pieces.push(make(seg, ta, tb, sa, sb, ka, kb, corner));
      // A stop that turns back inside the segment is a corner too (the knots hold every such stop).
      corner = shape.stops.includes(tb);
      ta = tb; sa = sb; ka = kb;
    }
  }

  // Pieces ending at a stop with κ = ∞: halved towards the stop until the ramp from rest keeps v²κ ≤ a_lat.
  const ramp2 = Math.max(a2, d2);
  const resolved: Piece[] = [];
  const resolve = (p: Piece, depth: number): void => {
    const infA = p.ka === Infinity, infB = p.kb === Infinity;
    if (!infA && !infB) { resolved.push(p); return; }
    const outer = infA ? p.kb : p.ka;
    // (a piece with a stop at both ends lies between two stops, within a stop found to rounding: the ramps
    // from rest at its ends limit it; halving it would halve both halves, 2^200 pieces)
    const h = depth < 200 && !(infA && infB) && !(outer < Infinity && ramp2 * (p.sb - p.sa) * outer <= lat) ? half(p) : null;
    if (!h) {
      p.pole = true;
      lines(p);
      resolved.push(p);
      return;
    }
    resolve(h[0], depth + 1);
    resolve(h[1], depth + 1);
  };
  for (const p of pieces) resolve(p, 0);
  // Pieces of no length stay: their ends' limits still hold at that point, and they take no time.
  pieces = resolved;

  let best: Solved | null = null;
  for (let round = 0; ; round++) {
    const M = pieces.length;
    const ds = new Float64Array(M);
    const lowC = new Float64Array(M), lowS = new Float64Array(M), upC = new Float64Array(M), upS = new Float64Array(M);
    const point = new Float64Array(M + 1), optimistic = new Float64Array(M + 1);
    for (let j = 0; j < M; j++) {
      const p = pieces[j]!;
      ds[j] = p.sb - p.sa;
      lowC[j] = p.lower.c0; lowS[j] = p.lower.slope;
      upC[j] = p.upper.c0; upS[j] = p.upper.slope;
    }
    for (let j = 0; j <= M; j++) {
      const left = j > 0 ? pieces[j - 1]! : null, right = j < M ? pieces[j]! : null;
      const here2 = right?.corner ? 0 : Math.min(1, limit2(Math.max(left ? left.kb : 0, right ? right.ka : 0)));
      optimistic[j] = here2;
      let sure = here2;
      if (left) sure = Math.min(sure, lowC[j - 1]! + lowS[j - 1]! * ds[j - 1]!);
      if (right) sure = Math.min(sure, lowC[j]!);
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
    // Halve the pieces whose times differ most between the two plans, largest first, until what is left would
    // meet the target: halving a piece cuts its difference about eightfold (both bounds are off by h² over a
    // length h). While the start or end speed is out of reach, also the pieces around the limit that holds it.
    const split = new Uint8Array(M);
    const excess = sure.total - fast.total - 0.5 * GAP * sure.total;
    if (excess > 0) {
      // A piece whose two bounds agree (flat at maxSpeed) differs only by what its neighbours hand it.
      const diff = new Float64Array(M);
      for (let j = 0; j < M; j++) {
        const p = pieces[j]!;
        diff[j] = p.lower !== p.upper ? Math.max(0, sure.time[j]! - fast.time[j]!) : 0;
      }
      // The smallest difference still worth halving: largest first, until the cuts cover the excess.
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
        const s = j < M ? pieces[j]!.sa : 1;
        const b = sure.startMax < start2 * (1 - 1e-12) ? point[j]! + d2 * s : point[j]! + a2 * (1 - s);
        if (b < bound) { bound = b; at = j; }
      }
      if (at > 0) split[at - 1] = 1;
      if (at < M) split[at] = 1;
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
  }

  // The plan's breakpoints: each piece's boundary, and inside it where the active line changes.
  const w = best.w;
  const S: number[] = [pieces[0]!.sa], V: number[] = [Math.sqrt(w[0]!)];
  const push = (s: number, w2: number) => {
    const v = Math.sqrt(Math.max(0, w2)), last = S.length - 1;
    // Two stops a rounding apart (the ends of a stop found to rounding: 1e-16 of the length) are one stop:
    // at speed 0 at both ends, a stretch between them would take forever.
    if (v === 0 && V[last] === 0 && s - S[last]! <= 1e-12) S[last] = Math.max(S[last]!, s);
    else if (s > S[last]!) { S.push(s); V.push(v); }
    // A breakpoint that rounds onto the last one (a ramp of 1e-20 onto a limit line, on a piece 1e-12 long
    // next to a sharp turn) keeps the smaller speed: the two are one point of the envelope, which is concave
    // on each piece, so with the larger one the straight run on to the next breakpoint could pass above a
    // convex limit (by 0.5 % of v²κ at the 1e-6 hairpin's turn, where adjacent tangents do not meet).
    else {
      V[last] = Math.min(V[last]!, v);
      // (and a stop that lands so is one stop with one a rounding before it, as above)
      if (V[last] === 0 && last > 0 && V[last - 1] === 0 && S[last]! - S[last - 1]! <= 1e-12) { S[last - 1] = S[last]!; S.pop(); V.pop(); }
    }
  };
  for (let j = 0; j < pieces.length; j++) {
    const p = pieces[j]!;
    const ds = p.sb - p.sa;
    const n = envelope(w[j]!, w[j + 1]!, p.lower.c0, p.lower.slope, ds, a2, d2);
    for (let k = 0; k < n; k += 2) push(p.sa + inner[k]!, inner[k + 1]!);
    push(p.sb, w[j + 1]!);
  }
  // A run between two stops whose top rounded onto one of them (braking far stronger than speeding up, or the
  // reverse: the top lies within an ulp of a stop) is left at rest at both ends, which would take forever. Its
  // top is put back where the two ramps from rest meet (at least an ulp from each stop), no faster than either.
  for (let i = 0; i + 1 < S.length; i++) {
    if (V[i] !== 0 || V[i + 1] !== 0 || !(S[i + 1]! - S[i]! > 1e-12)) continue;
    const ds = S[i + 1]! - S[i]!, ulp = Math.max(Number.MIN_VALUE, S[i + 1]! * Number.EPSILON);
    const x = Math.min(ds - ulp, Math.max(ulp, (ds * d2) / (a2 + d2)));
    S.splice(i + 1, 0, S[i]! + x);
    V.splice(i + 1, 0, Math.sqrt(Math.max(0, Math.min(a2 * x, d2 * (ds - x)))));
    i++;
  }
  // Rounding may leave the last breakpoint a hair short of 1.
  S[S.length - 1] = 1;
  // (a corner at each end of a segment of no length, a keyframe repeated, is one corner)
  const corners: number[] = [];
  for (const p of pieces) if (p.corner && !(corners.length > 0 && p.sa - corners[corners.length - 1]! <= 1e-12)) corners.push(p.sa);
  return { s: Float64Array.from(S), v: Float64Array.from(V), corners };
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
