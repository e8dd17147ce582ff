/**
 * Playback: time in seconds → normalized time → distance → point.
 *
 *   speed-controlled:  s = profile.distance(time / duration),  p = path.pointAt(s)
 *                      speed = profile.velocity(time / duration) · length / duration
 *   constant speed:    the same with s = time / duration and duration = length / speed
 *   segment-wise:      u = time / duration, p = curve.point(floor(u·N), u·N − floor(u·N))   (the lecture's problem)
 *                      speed = |C'(t)| · N / duration, which jumps at every keyframe
 * Time outside [0, duration] is clamped, or wrapped when loop is on: 'repeat' (or true) starts again from the
 * beginning, 'pingpong' runs the way back in the mirrored time, normalized time 2 − time / duration, over a
 * period of 2 · duration, with speedAt negative on the way back (speedAt is always d(distanceAt)/d(time)).
 * A wrong kind of time is a TypeError, NaN a RangeError.
 */
import type { ArcLengthPath } from './arclength/path.js';
import type { MutablePoint, SegmentParam, SpeedProfile } from './types.js';
import { segmentWise, segmentWiseParam } from './curves/segmentWise.js';
import { speedOf } from './arclength/quadrature.js';
import { checkFinite, checkOptions, rangeError, show, typeError } from './validate.js';
import { checkMarkers, crossingsOf, type Crossing, type Marker } from './crossings.js';

/** How time beyond the duration is played: held at the end (false), from the start again, or back and forth. */
export type Loop = false | 'repeat' | 'pingpong';

export interface Motion {
  /** Seconds for one way along the whole curve (a ping-pong period is twice this). */
  readonly duration: number;
  /** false, 'repeat' or 'pingpong' (an option of `true` reads back as 'repeat'). */
  readonly loop: Loop;
  /** Where the traveller is at `time` seconds. */
  pointAt<O extends MutablePoint = number[]>(time: number, out?: O): O;
  /** Segment and local t at `time`. */
  paramAt(time: number): SegmentParam;
  /** Normalized arc length s reached at `time`. */
  sAt(time: number): number;
  /** Distance along the curve from its start at `time`, in the curve's units. */
  distanceAt(time: number): number;
  /** d(distanceAt)/d(time), in the curve's units per second: negative on a ping-pong's way back. */
  speedAt(time: number): number;
  /**
   * What the traveller passed in (t0, t1], in time order: keyframes, markers, a loop's restart, a ping-pong's
   * turn, the end; each with its time and s, solved (a game loop asks with the last time and the current one).
   */
  crossings(t0: number, t1: number): Crossing[];
}

/** A SpeedProfile that carries its own duration in seconds and the path it was made for (a plan). */
export interface TimedProfile extends SpeedProfile {
  readonly duration: number;
  readonly path: ArcLengthPath;
}

interface MotionCommon {
  path: ArcLengthPath;
  /** Named places to be told about (crossings): each at normalized arc length s or a distance along the path. */
  markers?: readonly Marker[];
  /** false (default): hold at the end; true or 'repeat': start again; 'pingpong': out and back. */
  loop?: boolean | 'repeat' | 'pingpong';
}

/** A profile and a duration, a constant speed, or a plan: exactly one of the three. */
export type MotionOptions =
  | (MotionCommon & { profile: SpeedProfile; /** Seconds for the whole curve. */ duration: number; speed?: never; plan?: never })
  | (MotionCommon & { /** Curve units per second; the duration is length / speed. */ speed: number; profile?: never; duration?: never; plan?: never })
  | (MotionCommon & { /** A plan, such as curvatureLimited's, played with its own duration. */ plan: TimedProfile; profile?: never; duration?: never; speed?: never });

export interface SegmentWiseMotionOptions {
  path: ArcLengthPath;
  markers?: readonly Marker[];
  duration: number;
  loop?: boolean | 'repeat' | 'pingpong';
}

function checkPath(fn: string, path: unknown): ArcLengthPath {
  const p = path as ArcLengthPath | undefined;
  if (!p || typeof p.pointAt !== 'function' || !(p.segmentStarts instanceof Float64Array)) {
    typeError(fn, 'options.path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  return p;
}

function checkLoop(fn: string, value: unknown): Loop {
  if (value === undefined || value === false) return false;
  if (value === true || value === 'repeat') return 'repeat';
  if (value === 'pingpong') return value;
  const problem = "options.loop must be true, false, 'repeat' or 'pingpong'";
  return typeof value === 'string' ? rangeError(fn, problem, value) : typeError(fn, problem, value);
}

/**
 * The clock of a motion: `unit` turns seconds into normalized time in [0, 1] (clamped, wrapped or mirrored),
 * `back` says whether a ping-pong is on its way back at that time. A duration of 0 (a path of no length) holds
 * normalized time at 0.
 */
function clock(fn: string, duration: number, loop: Loop) {
  const period = loop === 'pingpong' ? 2 * duration : duration;
  /** time wrapped into [0, period), or NaN when it is held instead. */
  const wrapped = (time: number): number => {
    const r = loop && duration > 0 ? time % period : NaN;
    return r < 0 ? r + period : r;
  };
  const unit = (name: string, time: number): number => {
    const problem = 'time must be a number of seconds';
    if (typeof time !== 'number') typeError(`${fn}.${name}`, problem, time);
    if (time !== time) rangeError(`${fn}.${name}`, problem, time);
    const r = wrapped(time);
    if (r === r) return r <= duration ? r / duration : (period - r) / duration;
    return time > 0 && duration > 0 ? Math.min(1, time / duration) : 0;
  };
  return { unit, back: (time: number) => wrapped(time) > duration };
}

/** The Motion, from where the traveller is at `time` (s, named for the query's errors) and how fast it goes. */
function playback(
  fn: string, path: ArcLengthPath, duration: number, loop: Loop, markers: unknown, sOfU: (u: number) => number,
  s: (name: string, time: number) => number, pointAt: Motion['pointAt'], paramAt: Motion['paramAt'], speedAt: Motion['speedAt'],
): Motion {
  // The keyframes where segments start and end (a closed curve's last is its first again).
  const curve = path.curve, n = curve.segmentCount;
  // (segmentStarts is a fresh array at each read: read once)
  const keyframes = () => Array.from(path.segmentStarts, (s, k) => ({ index: curve.closed && k === n ? 0 : k, s }));
  const crossings = crossingsOf(fn, duration, loop, sOfU, keyframes, checkMarkers(fn, path, markers));
  return {
    duration, loop, pointAt, paramAt, speedAt, crossings,
    sAt: (time) => s('sAt', time),
    distanceAt: (time) => s('distanceAt', time) * path.length,
  };
}

/**
 * Arc-length controlled playback. Give a `profile` and a `duration`, a constant `speed` in the curve's units per
 * second (duration = length / speed; a path of length 0 then has duration 0 and stays at its point, speed 0),
 * or a `plan` (from curvatureLimited), which carries both.
 */
export function motion(options: MotionOptions): Motion {
  const fn = 'motion';
  const opts = checkOptions(fn, options);
  const path = checkPath(fn, opts.path);
  const plan = opts.plan as TimedProfile | undefined;
  const speed = opts.speed === undefined ? undefined : checkFinite(fn, 'options.speed', opts.speed);
  const given = ['profile', 'duration', 'speed', 'plan'].filter((key) => opts[key] !== undefined);
  if (given.length > 1 && given.join() !== 'profile,duration') {
    throw new TypeError(`${fn}: options.${given.join(' and options.')} cannot go together: give a profile and a duration, a speed (the duration is length / speed), or a plan`);
  }
  if (given.length === 0) throw new TypeError(`${fn}: options needs a profile and a duration, a speed (units per second), or a plan; it has none of them`);
  const profile = speed === undefined ? plan ?? (opts.profile as SpeedProfile | undefined) : undefined;
  if (speed === undefined && (!profile || typeof profile.distance !== 'function' || typeof profile.velocity !== 'function')) {
    typeError(fn, `options.${plan ? 'plan' : 'profile'} must have distance(time) and velocity(time)`, profile);
  }
  if (plan && plan.path !== path) throw new RangeError(`${fn}: options.plan was made for another path`);
  if (speed !== undefined && !(speed > 0)) rangeError(fn, 'options.speed must be more than 0', speed);
  const duration = speed === undefined
    ? checkFinite(fn, plan ? 'options.plan.duration' : 'options.duration', plan ? plan.duration : opts.duration)
    : checkFinite(fn, 'the duration length / speed', path.length / speed);
  // Only a path of no length, timed by a speed or a plan, may take no time.
  if (!(duration > 0) && !(duration === 0 && !(path.length > 0) && !opts.profile)) rangeError(fn, 'the duration must be more than 0 seconds', duration);
  const loop = checkLoop(fn, opts.loop);
  const { unit, back } = clock(fn, duration, loop);
  const p = profile;
  const sOfU = (u: number): number => {
    if (!p) return u;
    const d = p.distance(u);
    if (d !== d) throw new RangeError(`${fn}: the profile returned NaN at normalized time ${u}`);
    return d < 0 ? 0 : d > 1 ? 1 : d;
  };
  const s = (name: string, time: number): number => sOfU(unit(name, time));
  return playback(
    fn, path, duration, loop, opts.markers, sOfU, s,
    (time, out) => path.pointAt(s('pointAt', time), out),
    (time) => path.paramAt(s('paramAt', time)),
    (time) => {
      const u = unit('speedAt', time);
      if (!(duration > 0)) return 0;
      const v = speed ?? (p!.velocity(u) * path.length) / duration;
      return back(time) ? -v : v;
    },
  );
}

/**
 * Segment-wise playback, the lecture's problem: every segment takes duration / N seconds whatever its length.
 * The path is used for distance and speed readouts only.
 */
export function segmentWiseMotion(options: SegmentWiseMotionOptions): Motion {
  const fn = 'segmentWiseMotion';
  const opts = checkOptions(fn, options);
  const path = checkPath(fn, opts.path);
  const duration = checkFinite(fn, 'options.duration', opts.duration);
  if (!(duration > 0)) rangeError(fn, 'options.duration must be more than 0 seconds', duration);
  const loop = checkLoop(fn, opts.loop);
  const { unit, back } = clock(fn, duration, loop);
  const curve = path.curve;
  const speed = speedOf(curve);
  const param = (name: string, time: number): SegmentParam => segmentWiseParam(curve, unit(name, time));
  return playback(
    fn, path, duration, loop, opts.markers,
    (u) => { const q = segmentWiseParam(curve, u); return path.sAt(q.segment, q.t); },
    (name, time) => {
      const p = param(name, time);
      return path.sAt(p.segment, p.t);
    },
    (time, out) => segmentWise(curve, unit('pointAt', time), out),
    (time) => param('paramAt', time),
    (time) => {
      const p = param('speedAt', time);
      const v = (speed(p.segment, p.t) * curve.segmentCount) / duration;
      return back(time) ? -v : v;
    },
  );
}
