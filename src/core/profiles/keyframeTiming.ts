/**
 * Keyframe timing: arrive at keyframe k at normalized time times[k]. The handles (times[k], s_k), with s_k the
 * normalized arc length of keyframe k on the path, are joined by the monotone cubic of customProfile, so the
 * traveller never turns back between keyframes and passes each one exactly on time.
 */
import type { ArcLengthPath } from '../arclength/path.js';
import { checkFinite, show } from '../validate.js';
import { monotoneProfile, type CustomProfile } from './customProfile.js';

export interface KeyframeTiming extends Omit<CustomProfile, 'kind'> {
  readonly kind: 'keyframeTiming';
  readonly times: readonly number[];
}

export function keyframeTiming(path: ArcLengthPath, times: ArrayLike<number>): KeyframeTiming {
  const fn = 'keyframeTiming';
  if (!path || !(path.segmentStarts instanceof Float64Array)) {
    throw new TypeError(`${fn}: path must be an ArcLengthPath (from arcLengthPath), got ${show(path)}`);
  }
  const count = path.segmentStarts.length;
  if (!times || typeof times.length !== 'number') throw new TypeError(`${fn}: times must be an array of numbers, got ${show(times)}`);
  if (times.length !== count) {
    throw new RangeError(`${fn}: times must hold one time per keyframe (${count}${path.curve.closed ? ', the last one for the return to the start' : ''}), got ${times.length}`);
  }
  const list: number[] = [];
  for (let k = 0; k < count; k++) {
    const t = checkFinite(fn, `times[${k}]`, times[k]);
    if (k === 0 && t !== 0) throw new RangeError(`${fn}: times[0] must be 0 (the start), got ${show(t)}`);
    if (k === count - 1 && t !== 1) throw new RangeError(`${fn}: times[${k}] must be 1 (the end), got ${show(t)}`);
    if (k > 0 && !(t > list[k - 1]!)) {
      throw new RangeError(`${fn}: times[${k}] (${show(t)}) must be later than times[${k - 1}] (${show(list[k - 1])})`);
    }
    list.push(t);
  }
  const handles = list.map((t, k) => ({ t, s: path.segmentStarts[k]! }));
  const inner = monotoneProfile(fn, 'times', handles);
  return { kind: 'keyframeTiming', times: list, handles: inner.handles, distance: inner.distance, velocity: inner.velocity };
}
