/**
 * How fast each Watson truly moves, in curve units per second, from the analytic derivative of where he is
 * drawn (not from chords between frames, which cut the bends):
 *
 *   segment-wise:      |C′(t)| · N / duration                       (u = time / duration, t = u·N − c)
 *   speed-controlled:  |dP/ds| · v(τ) / duration,  τ = time / duration, s = profile(τ)
 *     exact   P = C(t(s)) with t(s) the true inverse:      |dP/ds| = L, the curve's length
 *     spline  t′ = lerp of the row's t by the inverse lerp:  |dP/ds| = |C′(t′)| · Δt / Δs of the row
 *     lerp    P = lerp of the row's samples:                 |dP/ds| = ‖sᵢ₊₁ − sᵢ‖ / Δs of the row
 * The profile's planned speed (the core's motion.speedAt) is v(τ)·L/duration: the two agree for the exact
 * method, and differ for the table methods by exactly the ripple the lecture's table causes.
 */
import { locate, type ArcLengthPath, type Curve, type SampleTable } from 'arcpace';
import type { Derived } from './derive.js';

/** The normalized playback time τ of `time` seconds (wrapped when looping, clamped otherwise). */
export function normalizedTime(d: Derived, time: number): number {
  const dur = d.duration;
  if (d.doc.loop) {
    const r = time % dur;
    return (r < 0 ? r + dur : r) / dur;
  }
  return time <= 0 ? 0 : time >= dur ? 1 : time / dur;
}

/** |dP/ds|: distance along the drawn position per unit of normalized arc length s, at s. */
export function positionRate(d: Derived, s: number): number {
  return d.path.method === 'exact' ? d.path.length : rateOn(d.path, d.pathTable(), d.curve, s);
}

/** |dP/ds| at s for a path, its own table and its curve (any path: the error chart's have no Derived). */
export function rateOn(path: ArcLengthPath, table: SampleTable, curve: Curve, s: number): number {
  if (path.method === 'exact') return path.length;
  const { index: i } = locate(table, s);
  const ds = table.normalized[i + 1]! - table.normalized[i]!;
  if (!(ds > 0)) return 0;
  if (path.method === 'lerp') {
    const dim = table.dimension;
    let sum = 0;
    for (let k = 0; k < dim; k++) {
      const diff = table.samples[(i + 1) * dim + k]! - table.samples[i * dim + k]!;
      sum += diff * diff;
    }
    return Math.sqrt(sum) / ds;
  }
  const dt = table.t[i + 1]! + (table.segment[i + 1]! - table.segment[i]!) - table.t[i]!;
  const at = path.paramAt(s);
  const v = curve.derivative(at.segment, at.t);
  let sum = 0;
  for (const x of v) sum += x * x;
  return (Math.sqrt(sum) * dt) / ds;
}

/**
 * The speed-controlled Watson's true speed at `time` seconds: how fast he moves, whichever way (a profile that
 * goes back walks him backwards, at the speed its slope says; see controlledBackward).
 */
export function controlledSpeed(d: Derived, time: number): number {
  const tau = normalizedTime(d, time);
  const s = d.controlled.sAt(time);
  const v = d.profile.velocity(tau);
  return (positionRate(d, s) * Math.abs(v)) / d.duration;
}

/** Whether the speed-controlled Watson is walking backwards at `time` (the profile's distance decreasing). */
export function controlledBackward(d: Derived, time: number): boolean {
  return d.profile.velocity(normalizedTime(d, time)) < 0;
}

/** The segment-wise Watson's true speed at `time` seconds: the analytic |C′(t)|·N / duration. */
export function segmentWiseSpeed(d: Derived, time: number): number {
  return d.segmentWise.speedAt(time);
}

/** The planned speed of the profile (what the core's motion.speedAt reports), for comparison. */
export function plannedSpeed(d: Derived, time: number): number {
  return d.controlled.speedAt(time);
}

export interface SpeedSeries {
  segmentWise: Float64Array;
  controlled: Float64Array;
  /** Slow in bends: the speed limit where the speed-controlled Watson is, min(v_max, √(a_lat / κ)). */
  limit: Float64Array | null;
}

const series = new WeakMap<Derived['controlled'], SpeedSeries>();

/** Steps of time of the speed plot, its caption's figures and the lens's ripple (one definition for all three). */
export const RIPPLE_STEPS = 480;

/** Both true speeds at `count` + 1 equal times over the duration, for the Speed over time plot. */
export function speedSeries(d: Derived, count = RIPPLE_STEPS): SpeedSeries {
  const known = series.get(d.controlled);
  if (known && known.controlled.length === count + 1) return known;
  const plan = d.plan;
  const out: SpeedSeries = { segmentWise: new Float64Array(count + 1), controlled: new Float64Array(count + 1), limit: plan ? new Float64Array(count + 1) : null };
  const dur = d.duration;
  for (let i = 0; i <= count; i++) {
    // The last sample just before the end, where playback is still under way.
    const time = Math.min((i / count) * dur, dur * (1 - 1e-9));
    out.segmentWise[i] = segmentWiseSpeed(d, time);
    out.controlled[i] = controlledSpeed(d, time);
    if (plan && out.limit) out.limit[i] = plan.limitAt(d.controlled.distanceAt(time));
  }
  series.set(d.controlled, out);
  return out;
}
