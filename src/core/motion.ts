/**
 * Playback: time in seconds → normalized time → distance → point.
 *
 *   speed-controlled:  s = profile.distance(time / duration),  p = path.pointAt(s)
 *                      speed = profile.velocity(time / duration) · length / duration
 *   segment-wise:      u = time / duration, p = curve.point(floor(u·N), u·N − floor(u·N))   (the lecture's problem)
 *                      speed = |C'(t)| · N / duration, which jumps at every keyframe
 * Time outside [0, duration] is clamped, or wrapped when loop is on; NaN is an error.
 */
import type { ArcLengthPath } from './arclength/path.js';
import type { MutablePoint, SegmentParam, SpeedProfile } from './types.js';
import { segmentWise, segmentWiseParam } from './curves/segmentWise.js';
import { speedOf } from './arclength/quadrature.js';
import { checkBoolean, checkFinite, checkOptions, rangeError, typeError } from './validate.js';

export interface Motion {
  readonly duration: number;
  readonly loop: boolean;
  /** Where the traveller is at `time` seconds. */
  pointAt<O extends MutablePoint = number[]>(time: number, out?: O): O;
  /** Segment and local t at `time`. */
  paramAt(time: number): SegmentParam;
  /** Normalized arc length s reached at `time`. */
  sAt(time: number): number;
  /** Distance travelled along the curve at `time`, in the curve's units. */
  distanceAt(time: number): number;
  /** Speed at `time`, in the curve's units per second. */
  speedAt(time: number): number;
}

export interface MotionOptions {
  path: ArcLengthPath;
  profile: SpeedProfile;
  /** Seconds for the whole curve. */
  duration: number;
  /** Wrap time round the duration instead of holding at the end. */
  loop?: boolean;
}

function timing(fn: string, options: unknown) {
  const opts = checkOptions(fn, options);
  const path = opts.path as ArcLengthPath | undefined;
  if (!path || typeof path.pointAt !== 'function' || !(path.segmentStarts instanceof Float64Array)) {
    typeError(fn, 'options.path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  const duration = checkFinite(fn, 'options.duration', opts.duration);
  if (!(duration > 0)) rangeError(fn, 'options.duration must be more than 0 seconds', duration);
  const loop = checkBoolean(fn, 'options.loop', opts.loop, false);
  const unit = (name: string, time: number): number => {
    // A wrong kind is a TypeError, NaN a RangeError, as the README's Errors section says.
    if (typeof time !== 'number') typeError(`${fn}.${name}`, 'time must be a number of seconds', time);
    if (time !== time) rangeError(`${fn}.${name}`, 'time must be a number of seconds', time);
    if (loop && Number.isFinite(time)) {
      const r = time % duration;
      return (r < 0 ? r + duration : r) / duration;
    }
    return time <= 0 ? 0 : time >= duration ? 1 : time / duration;
  };
  /** The Motion, from where the traveller is (sAt, pointAt, paramAt) and how fast it goes at `time`. */
  const playback = (
    sAt: (time: number) => number, pointAt: Motion['pointAt'], paramAt: Motion['paramAt'], speedAt: Motion['speedAt'],
  ): Motion => {
    const distanceAt = (time: number) => (unit('distanceAt', time), sAt(time) * path.length);
    return { duration, loop, pointAt, paramAt, sAt, distanceAt, speedAt };
  };
  return { opts, path, duration, unit, playback };
}

/** Arc-length controlled playback: the traveller follows `profile` along `path`. */
export function motion(options: MotionOptions): Motion {
  const fn = 'motion';
  const { opts, path, duration, unit, playback } = timing(fn, options);
  const profile = opts.profile as SpeedProfile | undefined;
  if (!profile || typeof profile.distance !== 'function' || typeof profile.velocity !== 'function') {
    typeError(fn, 'options.profile must be a SpeedProfile with distance(time) and velocity(time)', profile);
  }
  const sAt = (time: number): number => {
    const s = profile.distance(unit('sAt', time));
    if (s !== s) throw new RangeError(`${fn}: the profile returned NaN at time ${time}`);
    return s < 0 ? 0 : s > 1 ? 1 : s;
  };
  return playback(
    sAt,
    (time, out) => (unit('pointAt', time), path.pointAt(sAt(time), out)),
    (time) => (unit('paramAt', time), path.paramAt(sAt(time))),
    (time) => (profile.velocity(unit('speedAt', time)) * path.length) / duration,
  );
}

/**
 * Segment-wise playback, the lecture's problem: every segment takes duration / N seconds whatever its length.
 * The path is used for distance and speed readouts only.
 */
export function segmentWiseMotion(options: { path: ArcLengthPath; duration: number; loop?: boolean }): Motion {
  const { path, duration, unit, playback } = timing('segmentWiseMotion', options);
  const curve = path.curve;
  const speed = speedOf(curve);
  const paramAt = (time: number): SegmentParam => segmentWiseParam(curve, unit('paramAt', time));
  return playback(
    (time) => {
      const p = paramAt(time);
      return path.sAt(p.segment, p.t);
    },
    (time, out) => segmentWise(curve, unit('pointAt', time), out),
    paramAt,
    (time) => {
      const p = paramAt(time);
      return (speed(p.segment, p.t) * curve.segmentCount) / duration;
    },
  );
}
