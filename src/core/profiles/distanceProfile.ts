/**
 * A speed profile given as speed over distance: handles (s, v), s the normalized distance, v ≥ 0 a speed in
 * any unit ("10 m/s, slowing to 0 from 60 % on"). Between handles v² is interpolated linearly in s, so v is
 * monotone between handles and each piece is uniform acceleration (see ramps.ts). Then
 *   time(s) = ∫ ds / v,  exactly: 2Δs / (v_i + v_(i+1)) per piece,
 * and s(time) inverts it in closed form, s = s_i + τ·(v_i + a_i·τ/2). The total T = ∫₀¹ ds / v is the profile's
 * `time`; normalized, distance(time) = s(time·T) and velocity(time) = T·v.
 * v = 0 is allowed at a single handle, at an end or between two moving pieces (a stop for an instant): with v²
 * linear, the time to or from rest is finite, 2Δs / v. v = 0 at two neighbouring handles, an interval at rest,
 * would never arrive and is an error. Before the first handle and after the last, v holds its value.
 */
import type { SpeedProfile } from '../types.js';
import { checkBetween, checkFinite, checkList, clampUnit, rangeError, show, typeError } from '../validate.js';
import { buildRamps, rampDistance, rampSpeed } from './ramps.js';

export interface DistanceHandle {
  /** Normalized distance, from 0 to 1. */
  s: number;
  /** Speed there, 0 or more, in any unit. */
  v: number;
}

export interface DistanceProfile extends SpeedProfile {
  readonly kind: 'distance';
  /** The handles, as given (copied). */
  readonly handles: readonly Readonly<DistanceHandle>[];
  /**
   * ∫₀¹ ds / v: the time of the whole curve at the handles' speeds, with v in curve lengths per unit of time
   * (for v in the curve's units per second, the seconds are time · path.length).
   */
  readonly time: number;
}

/**
 * A profile given as speed over distance: handles (s, v), s the normalized distance and v ≥ 0 a speed in any
 * unit, v² linear in s between them (uniform acceleration); `time` is the whole curve's time at those speeds.
 */
export function distanceProfile(handles: ArrayLike<DistanceHandle | readonly [number, number]>): DistanceProfile {
  const fn = 'distanceProfile';
  const list = checkList(fn, 'handles', handles, 'an array of { s, v }') as ArrayLike<DistanceHandle | readonly number[] | undefined>;
  const n = list.length;
  if (n < 1) rangeError(fn, 'handles needs at least 1 handle', n);
  if (n > 100000) rangeError(fn, 'handles may hold at most 100000 handles', n);
  const copy: DistanceHandle[] = [];
  let top = 0;
  for (let i = 0; i < n; i++) {
    const h = list[i];
    const at = `handles[${i}]`;
    if (!h || typeof h !== 'object') typeError(fn, `${at} must be { s, v }`, h);
    const pair = Array.isArray(h) ? h : [(h as DistanceHandle).s, (h as DistanceHandle).v];
    const s = checkBetween(fn, `${at}.s`, pair[0], 0, 1);
    const v = checkFinite(fn, `${at}.v`, pair[1]);
    if (v < 0) rangeError(fn, `${at}.v must be 0 or more (a speed)`, v);
    if (i > 0 && !(s > copy[i - 1]!.s)) {
      throw new RangeError(`${fn}: ${at}.s (${show(s)}) must be greater than handles[${i - 1}].s (${show(copy[i - 1]!.s)}); handles go in increasing s`);
    }
    copy.push({ s, v });
    top = Math.max(top, v);
  }
  const first = copy[0]!, last = copy[n - 1]!;
  const head = first.s > 0 ? 1 : 0, tail = last.s < 1 ? 1 : 0;
  const m = n + head + tail;
  const ss = new Float64Array(m), vv = new Float64Array(m);
  if (head) vv[0] = first.v;
  for (let i = 0; i < n; i++) { ss[i + head] = copy[i]!.s; vv[i + head] = copy[i]!.v; }
  if (tail) { ss[m - 1] = 1; vv[m - 1] = last.v; }
  for (let i = 0; i + 1 < m; i++) {
    if (vv[i] === 0 && vv[i + 1] === 0) {
      const a = i - head, b = i + 1 - head;
      const which = a < 0 ? 'before handles[0]' : b >= n ? `after handles[${n - 1}]` : `between handles[${a}] and handles[${b}]`;
      throw new RangeError(`${fn}: v is 0 from s = ${show(ss[i])} to s = ${show(ss[i + 1])} (${which}), so the traveller would never arrive`);
    }
  }
  // The shape of v is what matters: scaled to a top speed of 1, no v² can overflow or underflow.
  for (let i = 0; i < m; i++) vv[i] = vv[i]! / top;
  const ramps = buildRamps(ss, vv);
  const T = ramps.total;
  return {
    kind: 'distance',
    handles: copy,
    time: T / top,
    distance(time: number): number {
      const t = clampUnit('distanceProfile.distance', 'time', time);
      return t === 1 ? 1 : rampDistance(ramps, t * T);
    },
    velocity(time: number): number {
      const t = clampUnit('distanceProfile.velocity', 'time', time);
      return rampSpeed(ramps, t * T) * T;
    },
  };
}
