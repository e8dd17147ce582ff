/**
 * A profile through handles (t, s) that a user drags: a monotone piecewise cubic (Fritsch & Carlson 1980,
 * "Monotone Piecewise Cubic Interpolation"). Tangents start as the mean of the neighbouring secants (0 where
 * the data turn or are flat) and are then scaled so that α² + β² ≤ 9 on every interval, which keeps the
 * cubic monotone wherever the handles are. Handles that go down are followed faithfully, so checkProfile
 * can tell the user; two handles at the same t make a jump (the distance takes the second value there).
 * Before the first handle and after the last the distance holds still.
 */
import type { SpeedProfile } from '../types.js';
import { checkFinite, show } from '../validate.js';

export interface ProfileHandle {
  t: number;
  s: number;
}

export interface CustomProfile extends SpeedProfile {
  readonly kind: 'custom';
  /** The handles, as given (copied). */
  readonly handles: readonly Readonly<ProfileHandle>[];
}

export function customProfile(handles: ArrayLike<ProfileHandle | readonly [number, number]>): CustomProfile {
  return monotoneProfile('customProfile', 'handles', handles);
}

export function monotoneProfile(fn: string, name: string, handles: ArrayLike<ProfileHandle | readonly [number, number]>): CustomProfile {
  if (!handles || typeof handles !== 'object' || typeof handles.length !== 'number') {
    throw new TypeError(`${fn}: ${name} must be an array of { t, s }, got ${show(handles)}`);
  }
  const n = handles.length;
  if (n < 2) throw new RangeError(`${fn}: ${name} needs at least 2 handles, got ${n}`);
  if (n > 100000) throw new RangeError(`${fn}: ${name} may hold at most 100000 handles, got ${n}`);
  const xs = new Float64Array(n);
  const ys = new Float64Array(n);
  const copy: ProfileHandle[] = [];
  for (let i = 0; i < n; i++) {
    const h = handles[i] as ProfileHandle | readonly [number, number] | undefined;
    if (!h || typeof h !== 'object') throw new TypeError(`${fn}: ${name}[${i}] must be { t, s }, got ${show(h)}`);
    const pair = Array.isArray(h);
    const t = checkFinite(fn, `${name}[${i}].t`, pair ? (h as readonly number[])[0] : (h as ProfileHandle).t);
    const s = checkFinite(fn, `${name}[${i}].s`, pair ? (h as readonly number[])[1] : (h as ProfileHandle).s);
    if (t < 0 || t > 1) throw new RangeError(`${fn}: ${name}[${i}].t must be from 0 to 1, got ${show(t)}`);
    if (i > 0 && t < xs[i - 1]!) {
      throw new RangeError(`${fn}: ${name}[${i}].t (${show(t)}) comes before ${name}[${i - 1}].t (${show(xs[i - 1])}); handles go in time order`);
    }
    if (i > 1 && t === xs[i - 1] && t === xs[i - 2]) {
      throw new RangeError(`${fn}: ${name}[${i - 2}], [${i - 1}] and [${i}] all sit at t = ${show(t)}; at most two handles may share a time (a jump)`);
    }
    xs[i] = t;
    ys[i] = s;
    copy.push({ t, s });
  }
  const m = tangents(xs, ys);
  const locate = (t: number): number => {
    // Last handle index i with xs[i] ≤ t (binary search), so equal times resolve to the later handle.
    let lo = 0, hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (xs[mid]! <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  };
  const clampTime = (fnName: string, time: number): number => {
    if (time !== time) throw new RangeError(`${fnName}: time must be a number, got NaN`);
    return time < 0 ? 0 : time > 1 ? 1 : time;
  };
  return {
    kind: 'custom',
    handles: copy,
    distance(time: number): number {
      const t = clampTime('customProfile.distance', time);
      if (t <= xs[0]!) return t === xs[0] ? ys[locate(t)]! : ys[0]!;
      if (t >= xs[n - 1]!) return ys[n - 1]!;
      const i = locate(t);
      const h = xs[i + 1]! - xs[i]!;
      const u = (t - xs[i]!) / h;
      const u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * ys[i]! + (u3 - 2 * u2 + u) * h * m[i]! + (-2 * u3 + 3 * u2) * ys[i + 1]! + (u3 - u2) * h * m[i + 1]!;
    },
    velocity(time: number): number {
      const t = clampTime('customProfile.velocity', time);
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

/** Fritsch–Carlson tangents for each run of handles between jumps. */
function tangents(xs: Float64Array, ys: Float64Array): Float64Array {
  const n = xs.length;
  const m = new Float64Array(n);
  let start = 0;
  for (let i = 1; i <= n; i++) {
    if (i === n || xs[i] === xs[i - 1]) {
      runTangents(xs, ys, m, start, i - 1);
      start = i;
    }
  }
  return m;
}

function runTangents(xs: Float64Array, ys: Float64Array, m: Float64Array, a: number, b: number): void {
  if (b <= a) {
    if (b === a) m[a] = 0;
    return;
  }
  const secant = (i: number) => (ys[i + 1]! - ys[i]!) / (xs[i + 1]! - xs[i]!);
  m[a] = secant(a);
  m[b] = secant(b - 1);
  for (let i = a + 1; i < b; i++) {
    const d0 = secant(i - 1), d1 = secant(i);
    m[i] = d0 * d1 <= 0 ? 0 : 0.5 * (d0 + d1);
  }
  for (let i = a; i < b; i++) {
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
