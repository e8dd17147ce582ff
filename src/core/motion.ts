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
import { segmentWiseParam } from './curves/segmentWise.js';
import { speedOf } from './arclength/quadrature.js';
import { checkBoolean, checkFinite, checkOptions, show } from './validate.js';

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
    throw new TypeError(`${fn}: options.path must be an ArcLengthPath (from arcLengthPath), got ${show(path)}`);
  }
  const duration = checkFinite(fn, 'options.duration', opts.duration);
  if (!(duration > 0)) throw new RangeError(`${fn}: options.duration must be more than 0 seconds, got ${show(duration)}`);
  const loop = checkBoolean(fn, 'options.loop', opts.loop, false);
  const unit = (name: string, time: number): number => {
    if (typeof time !== 'number' || time !== time) throw new RangeError(`${fn}.${name}: time must be a number of seconds, got ${show(time)}`);
    if (loop && Number.isFinite(time)) {
      const r = time % duration;
      return (r < 0 ? r + duration : r) / duration;
    }
    return time <= 0 ? 0 : time >= duration ? 1 : time / duration;
  };
  return { opts, path, duration, loop, unit };
}

/** Arc-length controlled playback: the traveller follows `profile` along `path`. */
export function motion(options: MotionOptions): Motion {
  const fn = 'motion';
  const { opts, path, duration, loop, unit } = timing(fn, options);
  const profile = opts.profile as SpeedProfile | undefined;
  if (!profile || typeof profile.distance !== 'function' || typeof profile.velocity !== 'function') {
    throw new TypeError(`${fn}: options.profile must be a SpeedProfile with distance(time) and velocity(time), got ${show(profile)}`);
  }
  const sAt = (time: number): number => {
    const s = profile.distance(unit('sAt', time));
    if (s !== s) throw new RangeError(`${fn}: the profile returned NaN at time ${time}`);
    return s < 0 ? 0 : s > 1 ? 1 : s;
  };
  return {
    duration,
    loop,
    pointAt: <O extends MutablePoint = number[]>(time: number, out?: O): O => path.pointAt(sAt(time), out),
    paramAt: (time: number) => path.paramAt(sAt(time)),
    sAt,
    distanceAt: (time: number) => sAt(time) * path.length,
    speedAt: (time: number) => (profile.velocity(unit('speedAt', time)) * path.length) / duration,
  };
}

/**
 * Segment-wise playback, the lecture's problem: every segment takes duration / N seconds whatever its length.
 * The path is used for distance and speed readouts only.
 */
export function segmentWiseMotion(options: { path: ArcLengthPath; duration: number; loop?: boolean }): Motion {
  const fn = 'segmentWiseMotion';
  const { path, duration, loop, unit } = timing(fn, options);
  const curve = path.curve;
  const speed = speedOf(curve);
  const n = curve.segmentCount;
  const paramAt = (time: number): SegmentParam => segmentWiseParam(curve, unit('paramAt', time));
  const sAt = (time: number): number => {
    const p = paramAt(time);
    return path.sAt(p.segment, p.t);
  };
  return {
    duration,
    loop,
    pointAt: <O extends MutablePoint = number[]>(time: number, out?: O): O => {
      const p = paramAt(time);
      return curve.point(p.segment, p.t, out);
    },
    paramAt,
    sAt,
    distanceAt: (time: number) => sAt(time) * path.length,
    speedAt: (time: number) => {
      const p = paramAt(time);
      return (speed(p.segment, p.t) * n) / duration;
    },
  };
}
