/**
 * Data along a path (Unity's SplineData): values keyed by normalized arc length s, or by distance along a
 * given path, read at any s. Interpolation 'linear', 'step' (the last key at or before s), or 'smooth': a
 * monotone piecewise cubic (Fritsch & Carlson 1980) that never overshoots its keys, so a speed multiplier
 * or a lane width never goes past the values given. Before the first key and after the last, the end values.
 * Usable for roll (radians), lane width, speed multipliers, anything a number per place.
 */
import type { ArcLengthPath } from './arclength/path.js';
import { lastAtOrBefore, monotoneProfile } from './profiles/customProfile.js';
import { checkBetween, checkChoice, checkFinite, checkList, checkOptions, rangeError, typeError } from './validate.js';

export type ChannelKey = { s: number; value: number } | { distance: number; value: number };

export interface ChannelOptions {
  /** 'linear' (the default), 'smooth' (monotone cubic) or 'step'. */
  interpolation?: 'linear' | 'smooth' | 'step';
  /** The path whose length turns keys given by `distance` into s = distance / length. */
  path?: ArcLengthPath;
}

export interface Channel {
  readonly interpolation: 'linear' | 'smooth' | 'step';
  /** The keys, by normalized arc length s, in order. */
  readonly keys: readonly { readonly s: number; readonly value: number }[];
  /** The value at normalized arc length s (0 … 1; the end values beyond the first and last key). */
  valueAt(s: number): number;
}

/**
 * Values along a path, keyed by normalized arc length s ({ s, value }) or by distance ({ distance, value },
 * with { path }), interpolated linearly, smoothly (monotone, no overshoot) or in steps.
 * @example
 * import { channel } from 'arcpace';
 * const roll = channel([{ s: 0, value: 0 }, { s: 0.5, value: 0.3 }, { s: 1, value: 0 }], { interpolation: 'smooth' });
 * console.log(roll.valueAt(0.25)); // between 0 and 0.3, never beyond them
 */
export function channel(keys: ArrayLike<ChannelKey>, options?: ChannelOptions): Channel {
  const fn = 'channel';
  const opts = checkOptions(fn, options);
  const interpolation = checkChoice(fn, 'options.interpolation', opts.interpolation, ['linear', 'smooth', 'step'] as const, 'linear');
  const path = opts.path as ArcLengthPath | undefined;
  if (path !== undefined && (!path || typeof path !== 'object' || !(typeof path.length === 'number'))) typeError(fn, 'options.path must be an ArcLengthPath', path);
  const list = checkList(fn, 'keys', keys, 'an array of { s, value } or { distance, value }') as ArrayLike<Record<string, unknown> | undefined>;
  const n = list.length;
  if (n < 1) rangeError(fn, 'keys needs at least one key', n);
  if (n > 1000000) rangeError(fn, 'keys may hold at most 1000000 keys', n);
  const ss = new Float64Array(n), vs = new Float64Array(n);
  const copy: { s: number; value: number }[] = [];
  for (let i = 0; i < n; i++) {
    const k = list[i], at = `keys[${i}]`;
    if (!k || typeof k !== 'object') typeError(fn, `${at} must be { s, value } or { distance, value }`, k);
    let s: number;
    if ('s' in k) s = checkBetween(fn, `${at}.s`, k.s, 0, 1);
    else if ('distance' in k) {
      if (!path) typeError(fn, `${at} gives a distance: options.path must say along which path`, path);
      const dist = checkBetween(fn, `${at}.distance`, k.distance, 0, path.length);
      s = path.length > 0 ? Math.min(1, dist / path.length) : 0;
    } else return typeError(fn, `${at} must have s or distance`, k);
    const value = checkFinite(fn, `${at}.value`, k.value);
    if (i > 0 && s <= ss[i - 1]!) rangeError(fn, `${at} must come after keys[${i - 1}] (s ${ss[i - 1]}): keys go in order of s, one key a place`, s);
    ss[i] = s; vs[i] = value;
    copy.push({ s, value });
  }
  const smooth = interpolation === 'smooth' && n > 1 ? monotoneProfile(fn, 'keys', copy.map((k) => [k.s, k.value] as const)) : null;
  return {
    interpolation,
    keys: copy,
    valueAt(at: number): number {
      const s = checkFinite('channel.valueAt', 's', at);
      if (n === 1 || s <= ss[0]!) return vs[0]!;
      if (s >= ss[n - 1]!) return vs[n - 1]!;
      if (smooth) return smooth.distance(s);
      const i = lastAtOrBefore(ss, s);
      if (interpolation === 'step') return vs[i]!;
      const u = (s - ss[i]!) / (ss[i + 1]! - ss[i]!);
      return vs[i]! + u * (vs[i + 1]! - vs[i]!);
    },
  };
}
