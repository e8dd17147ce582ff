/**
 * Facts about the curve on screen that the lesson and the captions state in words, computed from it: how the
 * segment-wise Watson's speed behaves (its range, whether it jumps at the keyframes, each segment's average
 * speed) and how steady the speed-controlled one is. A sentence that states a fact is built from these, so it
 * is true for whatever curve is shown.
 */
import type { Derived } from './derive.js';
import { maxErrorOf } from './lens.js';
import { rawSpeed } from './segmentSpeeds.js';
import { controlledSpeed, speedSeries } from './speed.js';

/** Two figures the same to a relative 1e-6: "the same length", "one speed", as a sentence says it. */
export const alike = (a: number, b: number): boolean => Math.abs(a - b) <= 1e-6 * Math.max(Math.abs(a), Math.abs(b));

export interface SegmentWiseFacts {
  /** Seconds each segment takes: duration / N. */
  perSegment: number;
  /** Each segment's length. */
  lengths: number[];
  /** Each segment's average speed, length ÷ time. */
  averages: number[];
  /** The lowest and highest true speed over the whole playback (densely sampled). */
  min: number;
  max: number;
  /** Longest over shortest segment: also the ratio of their average speeds. */
  lengthRatio: number;
  longest: number;
  shortest: number;
  /** The largest relative change of speed across an inner keyframe; 0 when the curve is C¹ there. */
  jump: number;
  /** Whether the speed jumps at some keyframe (a relative change above 1e-6). */
  jumps: boolean;
  /** The speed on either side of each inner keyframe: [before, after]. */
  atKeyframes: [number, number][];
}

const cache = new WeakMap<object, SegmentWiseFacts>();

/** How the segment-wise Watson moves on this curve (memoized by motion). */
export function segmentWiseFacts(d: Derived): SegmentWiseFacts {
  const known = cache.get(d.segmentWise);
  if (known) return known;
  const N = d.curve.segmentCount;
  const duration = d.duration;
  const perSegment = duration / N;
  const lengths = Array.from({ length: N }, (_, k) => (d.segmentStarts[k + 1]! - d.segmentStarts[k]!) * d.path.length);
  const averages = lengths.map((l) => l / perSegment);
  // |C′(t)|·N / duration, sampled 400 times per segment and at each segment's two ends.
  const speed = (k: number, t: number) => (rawSpeed(d.curve, k, t) * N) / duration;
  const { low, high } = d.speeds;
  let min = Infinity, max = 0;
  for (let k = 0; k < N; k++) {
    const a = (low[k]! * N) / duration, b = (high[k]! * N) / duration;
    if (a < min) min = a;
    if (b > max) max = b;
  }
  const atKeyframes: [number, number][] = [];
  let jump = 0;
  const inner = d.curve.closed ? N : N - 1;
  for (let k = 0; k < inner; k++) {
    const before = speed(k, 1), after = speed((k + 1) % N, 0);
    atKeyframes.push([before, after]);
    const scale = Math.max(before, after);
    if (scale > 0) jump = Math.max(jump, Math.abs(before - after) / scale);
  }
  const longest = Math.max(...lengths), shortest = Math.min(...lengths);
  const facts: SegmentWiseFacts = {
    perSegment, lengths, averages, min, max, longest, shortest,
    lengthRatio: shortest > 0 ? longest / shortest : Infinity,
    jump, jumps: jump > 1e-6, atKeyframes,
  };
  cache.set(d.segmentWise, facts);
  return facts;
}

export interface SteadyFacts {
  min: number;
  max: number;
  mean: number;
  /** (max − min) / mean of the true speed over the playback. */
  ripple: number;
}

/** How steady the speed-controlled Watson's true speed is over the playback. */
export function controlledFacts(d: Derived): SteadyFacts {
  const s = speedSeries(d).controlled;
  let min = Infinity, max = 0, sum = 0;
  for (const v of s) { min = Math.min(min, v); max = Math.max(max, v); sum += v; }
  const mean = sum / s.length;
  return { min, max, mean, ripple: mean > 0 ? (max - min) / mean : 0 };
}

/** The speed-controlled Watson's true speed at `time`, and the profile's planned speed there. */
export function controlledAt(d: Derived, time: number): { actual: number; planned: number } {
  return { actual: controlledSpeed(d, time), planned: d.controlled.speedAt(time) };
}

export interface Bend {
  /** The largest curvature on the curve, and where: normalized arc length s. */
  kappa: number;
  s: number;
}

const bends = new WeakMap<object, Bend>();

/**
 * The tightest bend: the largest curvature κ along the path, found by a scan of 2000 equal steps of s and of
 * both sides of every keyframe, and a golden-section search around the largest. A corner (a polyline's
 * keyframe) is not a bend here: the curvature on either side of it is 0. The slow-in-bends plan knows its
 * corners (limitAt is 0 there), and step 10 asks it.
 */
export function tightestBend(d: Derived): Bend {
  const known = bends.get(d.path);
  if (known) return known;
  const n = 2000;
  let best = 0, at = 0;
  const probe = (s: number) => {
    const k = d.path.curvatureAt(s);
    if (k > best) { best = k; at = s; }
  };
  for (let i = 0; i <= n; i++) probe(i / n);
  // Curvature may jump at a keyframe (the curve is C¹, not C²): the largest can be at one of its two sides.
  for (const s of d.segmentStarts) { probe(s); probe(Math.max(0, s - 1e-12)); }
  if (Number.isFinite(best)) {
    let lo = Math.max(0, at - 1 / n), hi = Math.min(1, at + 1 / n);
    const g = (Math.sqrt(5) - 1) / 2;
    for (let i = 0; i < 60; i++) {
      const a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      if (d.path.curvatureAt(a) > d.path.curvatureAt(b)) hi = b; else lo = a;
    }
    const s = 0.5 * (lo + hi), k = d.path.curvatureAt(s);
    if (k > best) { best = k; at = s; }
  }
  const bend = { kappa: best, s: at };
  bends.set(d.path, bend);
  return bend;
}

/**
 * Method 1's Watson runs on the chords between samples: how far that puts him from the exact position, and
 * whether the chords leave the curve at all (a polyline's chords are the curve).
 */
export function chordFacts(d: Derived): { error: number; offCurve: boolean } {
  const error = maxErrorOf(d.path);
  return { error, offCurve: error > 1e-9 * d.path.length };
}

/**
 * The lowest speed limit along the curve, one number wherever it is shown (the limit legend, step 10): 0 at a
 * corner or cusp, where the plan stops; else min(v_max, √(a_lat / κ)) at the tightest bend.
 */
export function lowestLimit(d: Derived): number | null {
  const plan = d.plan;
  if (!plan) return null;
  if (plan.corners.length > 0) return 0;
  const k = tightestBend(d).kappa;
  return k > 0 ? Math.min(plan.limits.maxSpeed, Math.sqrt(plan.limits.maxLateralAcceleration / k)) : plan.limits.maxSpeed;
}
