/**
 * A profile through handles (t, s) that a user drags: a monotone piecewise cubic (Fritsch & Carlson 1980,
 * "Monotone Piecewise Cubic Interpolation"). Tangents start as the mean of the neighbouring secants (0 where
 * the data turn or are flat) and are then scaled so that α² + β² ≤ 9 on every interval, which keeps the
 * cubic monotone wherever the handles are. Handles that go down are followed faithfully, so checkProfile
 * can tell the user; two handles at the same t make a jump (the distance takes the second value there).
 * Before the first handle and after the last the distance holds still.
 */
import type { SpeedProfile } from '../types.js';
import { checkBetween, checkFinite, checkList, clampUnit, rangeError, show, typeError } from '../validate.js';

export interface ProfileHandle {
  t: number;
  s: number;
}

export interface CustomProfile extends SpeedProfile {
  readonly kind: 'custom';
  /** The handles, as given (copied). */
  readonly handles: readonly Readonly<ProfileHandle>[];
}

/**
 * A profile through your handles (t, s), normalized time and distance: a monotone piecewise cubic (Fritsch &
 * Carlson), which never overshoots between handles. Handles that go down are followed (checkProfile says so).
 */
export function customProfile(handles: ArrayLike<ProfileHandle | readonly [number, number]>): CustomProfile {
  return monotoneProfile('customProfile', 'handles', handles);
}

export function monotoneProfile(fn: string, name: string, handles: ArrayLike<ProfileHandle | readonly [number, number]>): CustomProfile {
  const list = checkList(fn, name, handles, 'an array of { t, s }') as ArrayLike<ProfileHandle | readonly number[] | undefined>;
  const n = list.length;
  if (n < 2) rangeError(fn, `${name} needs at least 2 handles`, n);
  if (n > 100000) rangeError(fn, `${name} may hold at most 100000 handles`, n);
  const xs = new Float64Array(n);
  const ys = new Float64Array(n);
  const copy: ProfileHandle[] = [];
  for (let i = 0; i < n; i++) {
    const h = list[i];
    const at = `${name}[${i}]`;
    if (!h || typeof h !== 'object') typeError(fn, `${at} must be { t, s }`, h);
    const pair = Array.isArray(h) ? h : [(h as ProfileHandle).t, (h as ProfileHandle).s];
    const t = checkBetween(fn, `${at}.t`, pair[0], 0, 1);
    const s = checkFinite(fn, `${at}.s`, pair[1]);
    if (i > 0 && t < xs[i - 1]!) {
      throw new RangeError(`${fn}: ${at}.t (${show(t)}) comes before ${name}[${i - 1}].t (${show(xs[i - 1])}); handles go in time order`);
    }
    if (i > 1 && t === xs[i - 1] && t === xs[i - 2]) {
      throw new RangeError(`${fn}: ${name}[${i - 2}], [${i - 1}] and [${i}] all sit at t = ${show(t)}; at most two handles may share a time (a jump)`);
    }
    xs[i] = t;
    ys[i] = s;
    copy.push({ t, s });
  }
  const m = tangents(xs, ys);
  // (equal times resolve to the later handle)
  const locate = (t: number): number => lastAtOrBefore(xs, t);
  return {
    kind: 'custom',
    handles: copy,
    distance(time: number): number {
      const t = clampUnit('customProfile.distance', 'time', time);
      if (t <= xs[0]!) return t === xs[0] ? ys[locate(t)]! : ys[0]!;
      if (t >= xs[n - 1]!) return ys[n - 1]!;
      const i = locate(t);
      const h = xs[i + 1]! - xs[i]!;
      const u = (t - xs[i]!) / h;
      const u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * ys[i]! + (u3 - 2 * u2 + u) * h * m[i]! + (-2 * u3 + 3 * u2) * ys[i + 1]! + (u3 - u2) * h * m[i + 1]!;
    },
    velocity(time: number): number {
      const t = clampUnit('customProfile.velocity', 'time', time);
      if (t < xs[0]! || t > xs[n - 1]!) return 0;
      const i = Math.min(locate(t), n - 2);
      const h = xs[i + 1]! - xs[i]!;
      if (!(h > 0)) return 0;
      const u = (t - xs[i]!) / h;
      const u2 = u * u;
      return ((6 * u2 - 6 * u) * ys[i]! + (-6 * u2 + 6 * u) * ys[i + 1]!) / h + (3 * u2 - 4 * u + 1) * m[i]! + (3 * u2 - 2 * u) * m[i + 1]!;
    },
  };
}

/** The last index i with xs[i] ≤ x (binary search; 0 when x comes before xs[0]); xs in increasing order. */
export function lastAtOrBefore(xs: ArrayLike<number>, x: number): number {
  let lo = 0, hi = xs.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (xs[mid]! <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/** Fritsch–Carlson tangents, for each run a … b of handles between jumps. */
function tangents(xs: Float64Array, ys: Float64Array): Float64Array {
  const n = xs.length;
  const m = new Float64Array(n);
  const secant = (i: number) => (ys[i + 1]! - ys[i]!) / (xs[i + 1]! - xs[i]!);
  for (let a = 0, b = 1; b <= n; b++) {
    if (b < n && xs[b] !== xs[b - 1]) continue;
    // Handles a … b − 1 form a run (a lone handle keeps the tangent 0).
    const last = b - 1;
    if (last > a) {
      m[a] = secant(a);
      m[last] = secant(last - 1);
      for (let i = a + 1; i < last; i++) {
        const d0 = secant(i - 1), d1 = secant(i);
        m[i] = d0 * d1 <= 0 ? 0 : 0.5 * (d0 + d1);
      }
      for (let i = a; i < last; i++) {
        const d = secant(i);
        if (d === 0) {
          m[i] = 0;
          m[i + 1] = 0;
          continue;
        }
        const alpha = m[i]! / d, beta = m[i + 1]! / d;
        const r = alpha * alpha + beta * beta;
        if (r > 9) {
          const tau = 3 / Math.sqrt(r);
          m[i] = tau * alpha * d;
          m[i + 1] = tau * beta * d;
        }
      }
    }
    a = b;
  }
  return m;
}
