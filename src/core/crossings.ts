/**
 * Events a motion passes between two times (issue 20): keyframes, named markers, the loop's restarts, a
 * ping-pong's turns and the end, each with its time and s, solved rather than sampled. A game loop asks once a
 * frame, with the last time and the current one: crossings(t0, t1) gives what happened in (t0, t1], in order.
 *
 * The playback is cut into legs of one duration each, in which normalized time u runs linearly from 0 to 1
 * (or back, on a ping-pong's way home). In each leg, s(u) − target is scanned at 256 steps of u and every
 * change of sign (or arrival at zero) is refined by bisection to the last bit of u, so a profile that goes
 * back (a custom profile with a dip) reports each pass.
 */
import type { ArcLengthPath } from './arclength/path.js';
import { checkFinite, checkList, rangeError, typeError } from './validate.js';

export type Crossing =
  | { kind: 'keyframe'; index: number; time: number; s: number }
  | { kind: 'marker'; name: string; time: number; s: number }
  | { kind: 'loop' | 'turn' | 'end'; time: number; s: number };

export interface Marker { name: string; s?: number; distance?: number }

/** The motion's loop (motion.ts's Loop, written here so that the two modules do not import each other). */
type Loop = false | 'repeat' | 'pingpong';

/** The markers' s, checked: each { s } in [0, 1] or { distance } along the path, with a name. */
export function checkMarkers(fn: string, path: ArcLengthPath, markers: unknown): { name: string; s: number }[] {
  if (markers === undefined) return [];
  const list = checkList(fn, 'options.markers', markers, 'an array of { s or distance, name }') as ArrayLike<Record<string, unknown> | undefined>;
  const out: { name: string; s: number }[] = [];
  for (let i = 0; i < list.length; i++) {
    const m = list[i], at = `options.markers[${i}]`;
    if (!m || typeof m !== 'object') typeError(fn, `${at} must be { s or distance, name }`, m);
    if (typeof m.name !== 'string') typeError(fn, `${at}.name must be a text`, m.name);
    let s: number;
    if (m.s !== undefined) {
      s = checkFinite(fn, `${at}.s`, m.s);
      if (s < 0 || s > 1) rangeError(fn, `${at}.s must be from 0 to 1`, s);
    } else if (m.distance !== undefined) {
      const d = checkFinite(fn, `${at}.distance`, m.distance);
      if (d < 0 || d > path.length) rangeError(fn, `${at}.distance must be from 0 to the path's length ${path.length}`, d);
      s = path.length > 0 ? Math.min(1, d / path.length) : 0;
    } else return typeError(fn, `${at} must have s or distance`, m);
    out.push({ name: m.name, s });
  }
  return out;
}

/** Most legs (durations) one call may span: a span of thousands of loops is not a frame's. */
const MAX_LEGS = 10000;
const STEPS = 256;

/**
 * The crossings function of a motion: `sOfU(u)` is s at normalized time u of a leg (the profile's distance,
 * clamped to [0, 1]); `keyframes()` the keyframes' s (asked for at the first call, not when the motion is
 * made: an editor makes a motion a frame).
 */
export function crossingsOf(fn: string, duration: number, loop: Loop, sOfU: (u: number) => number,
  keyframes: () => readonly { index: number; s: number }[], markers: readonly { name: string; s: number }[]) {
  /** The places, in order of s (made at the first call), each the event it makes but its time. */
  const made: { places?: (Omit<Crossing, 'time'> & { s: number; key: string })[] } = {};
  const places = () => (made.places ??= [
    ...keyframes().map((k) => ({ kind: 'keyframe' as const, index: k.index, s: k.s, key: `k${k.index}` })),
    ...markers.map((m) => ({ kind: 'marker' as const, name: m.name, s: m.s, key: `m${m.name}` })),
  ].sort((x, y) => x.s - y.s));
  const ss = new Float64Array(STEPS + 1);
  return (t0: number, t1: number): Crossing[] => {
    const name = `${fn}.crossings`;
    checkFinite(name, 't0', t0);
    checkFinite(name, 't1', t1);
    if (t1 < t0) rangeError(name, `t1 must not come before t0 (${t0})`, t1);
    if (!(duration > 0) || t1 === t0) return [];
    const out: (Crossing & { key?: string })[] = [];
    const first = loop ? Math.floor(t0 / duration) : 0, last = loop ? Math.floor(t1 / duration) : 0;
    if (last - first > MAX_LEGS) rangeError(name, `t0 … t1 spans more than ${MAX_LEGS} durations; ask for a shorter span`, t1 - t0);
    const targets = places();
    /** The first place with s above v, or at or above it when `at`. */
    const above = (v: number, at: boolean): number => {
      let lo = 0, hi = targets.length;
      while (lo < hi) { const mid = (lo + hi) >> 1; if (targets[mid]!.s > v || (at && targets[mid]!.s === v)) hi = mid; else lo = mid + 1; }
      return lo;
    };
    for (let leg = first; leg <= last; leg++) {
      const start = leg * duration;
      const backward = loop === 'pingpong' && ((leg % 2) + 2) % 2 === 1;
      // u of a time of this leg, and the time of a u.
      const uOf = (time: number) => (backward ? 1 - (time - start) / duration : (time - start) / duration);
      const timeOf = (u: number) => start + (backward ? 1 - u : u) * duration;
      // The part of (t0, t1] in this leg (a held motion's only leg is [0, duration]).
      const a = Math.max(t0, start), b = Math.min(t1, start + duration);
      if (!(b > a) && !(b === a && b === t1 && a > t0)) continue;
      const lo = Math.min(uOf(a), uOf(b)), hi = Math.max(uOf(a), uOf(b));
      const x = (i: number) => (i === STEPS ? hi : lo + ((hi - lo) * i) / STEPS);
      // s at the scan's steps, once for all the places.
      for (let i = 0; i <= STEPS; i++) ss[i] = sOfU(x(i));
      /** Bisection on [p, q], s − target of one sign at p and of the other (or zero) at q: to the last bit. */
      const root = (target: number, p: number, q: number): number => {
        const up = sOfU(p) > target;
        for (let i = 0; i < 80; i++) {
          const m = 0.5 * (p + q);
          if (m === p || m === q) break;
          const fm = sOfU(m) - target;
          if (fm === 0 || (fm > 0) !== up) q = m; else p = m;
        }
        return q;
      };
      // At the start, the places s is at; then, step by step, those it reaches or passes: s strictly between
      // the two steps' values, or at the second (the first's were counted a step before).
      for (let j = above(ss[0]!, true); j < targets.length && targets[j]!.s === ss[0]; j++) out.push({ ...targets[j]!, time: timeOf(lo) } as Crossing);
      for (let i = 1; i <= STEPS; i++) {
        const sa = ss[i - 1]!, sb = ss[i]!;
        if (sa === sb) continue;
        for (let j = sb > sa ? above(sa, false) : above(sb, true); j < targets.length; j++) {
          const t = targets[j]!.s;
          if (sb > sa ? t > sb : t >= sa) break;
          out.push({ ...targets[j]!, time: timeOf(t === sb && i === STEPS ? hi : root(t, x(i - 1), x(i))) } as Crossing);
        }
      }
      // The end of the leg: the end of a held motion, a loop's restart, a ping-pong's turn.
      const end = start + duration;
      if (end > t0 && end <= t1) out.push({ kind: !loop ? 'end' : loop === 'repeat' ? 'loop' : 'turn', time: end, s: sOfU(loop === 'repeat' || backward ? 0 : 1) });
    }
    // In time order; at one time, the places before the loop's own events; each event once (one arriving at a
    // leg's end and leaving at the next's start is one).
    const rank = (c: Crossing) => (c.kind === 'keyframe' || c.kind === 'marker' ? 0 : 1);
    out.sort((p, q) => p.time - q.time || rank(p) - rank(q));
    const kept: (Crossing & { key?: string })[] = [];
    for (const c of out) {
      if (!(c.time > t0 && c.time <= t1)) continue;
      const key = c.key ?? c.kind, eps = 1e-12 * Math.max(1, Math.abs(c.time));
      let k = kept.length - 1;
      while (k >= 0 && c.time - kept[k]!.time <= eps && (kept[k]!.key ?? kept[k]!.kind) !== key) k--;
      if (k < 0 || c.time - kept[k]!.time > eps) kept.push(c);
    }
    // (the places' sort key stays out of what is returned)
    return kept.map(({ key: _, ...c }) => c as Crossing);
  };
}
