/**
 * Keyframe timing: arrive at keyframe k at normalized time times[k]. The handles (times[k], s_k), with s_k the
 * normalized arc length of keyframe k on the path, are joined by the monotone cubic of customProfile, so the
 * traveller never turns back between keyframes and passes each one exactly on time.
 */
import type { ArcLengthPath } from '../arclength/path.js';
import { checkFinite, rangeError, show, typeError } from '../validate.js';
import { monotoneProfile, type CustomProfile } from './customProfile.js';

export interface KeyframeTiming extends Omit<CustomProfile, 'kind'> {
  readonly kind: 'keyframeTiming';
  readonly times: readonly number[];
}

/**
 * Arrive at keyframe k at normalized time `times[k]` (increasing, 0 first and 1 last): the monotone cubic
 * through (times[k], s of keyframe k on the path), so the traveller passes each keyframe on time.
 */
export function keyframeTiming(path: ArcLengthPath, times: ArrayLike<number>): KeyframeTiming {
  const fn = 'keyframeTiming';
  if (!path || !(path.segmentStarts instanceof Float64Array)) {
    typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  const starts = path.segmentStarts;
  const count = starts.length;
  if (!times || typeof times.length !== 'number') typeError(fn, 'times must be an array of numbers', times);
  if (times.length !== count) {
    rangeError(fn, `times must hold one time per keyframe (${count}${path.curve.closed ? ', the last one for the return to the start' : ''})`, times.length);
  }
  const list: number[] = [];
  for (let k = 0; k < count; k++) {
    const t = checkFinite(fn, `times[${k}]`, times[k]);
    if (k === 0 && t !== 0) rangeError(fn, 'times[0] must be 0 (the start)', t);
    if (k === count - 1 && t !== 1) rangeError(fn, `times[${k}] must be 1 (the end)`, t);
    if (k > 0 && !(t > list[k - 1]!)) {
      throw new RangeError(`${fn}: times[${k}] (${show(t)}) must be later than times[${k - 1}] (${show(list[k - 1])})`);
    }
    list.push(t);
  }
  const { handles, distance, velocity } = monotoneProfile(fn, 'times', list.map((t, k) => ({ t, s: starts[k]! })));
  return { kind: 'keyframeTiming', times: list, handles, distance, velocity };
}
