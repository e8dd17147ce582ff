/**
 * Motion of piecewise constant acceleration, given as speeds v_i at distances s_i (increasing) with v² linear
 * in s between them, which is uniform acceleration on each piece (v² = v_i² + 2a·(s − s_i)): the trapezoidal
 * time scaling of trajectory planning (Lynch & Park, "Modern Robotics", 2017, §9.2). On piece i, with
 * Δs = s_(i+1) − s_i:
 *   a_i  = (v_(i+1)² − v_i²) / (2Δs)
 *   Δt_i = 2Δs / (v_i + v_(i+1))            the mean speed of uniform acceleration, exact
 *   s(τ) = s_i + τ·(v_i + a_i·τ/2),  v(τ) = v_i + a_i·τ,  v(s) = √(v_i² + (v_(i+1)² − v_i²)·(s − s_i)/Δs)
 * Δt_i is finite whenever v_i + v_(i+1) > 0, so a piece may start or end at rest: near v = 0 the speed grows
 * as √(s − s_i), whose ∫ ds / v converges (a speed linear in s towards 0 would take infinitely long).
 * Internal: distanceProfile and curvatureLimited build on it; inputs are trusted.
 */

export interface Ramps {
  /** Distances of the breakpoints, increasing. */
  readonly s: Float64Array;
  /** Speeds at the breakpoints, ≥ 0, never 0 at both ends of a piece. */
  readonly v: Float64Array;
  /** Time at each breakpoint, from 0. */
  readonly t: Float64Array;
  /** Time at the last breakpoint. */
  readonly total: number;
}

export function buildRamps(s: Float64Array, v: Float64Array): Ramps {
  const n = s.length;
  const t = new Float64Array(n);
  for (let i = 1; i < n; i++) t[i] = t[i - 1]! + (2 * (s[i]! - s[i - 1]!)) / (v[i - 1]! + v[i]!);
  return { s, v, t, total: t[n - 1]! };
}

/** Last piece index i (0 … n − 2) whose start in `column` is ≤ x. */
export function pieceAt(column: Float64Array, x: number): number {
  let lo = 0, hi = column.length - 2;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (column[mid]! <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/** Distance reached at time τ (clamped to [0, total]). */
export function rampDistance(r: Ramps, tau: number): number {
  const { s, v, t } = r;
  const n = s.length;
  if (!(tau > 0)) return s[0]!;
  if (tau >= r.total) return s[n - 1]!;
  const i = pieceAt(t, tau);
  const ds = s[i + 1]! - s[i]!;
  const a = (v[i + 1]! * v[i + 1]! - v[i]! * v[i]!) / (2 * ds);
  const x = tau - t[i]!;
  const d = s[i]! + x * (v[i]! + 0.5 * a * x);
  // Rounding may step a hair past either end of the piece; the distance never decreases.
  return d < s[i]! ? s[i]! : d > s[i + 1]! ? s[i + 1]! : d;
}

/** Speed at time τ (clamped to [0, total]). */
export function rampSpeed(r: Ramps, tau: number): number {
  const { s, v, t } = r;
  const n = s.length;
  if (!(tau > 0)) return v[0]!;
  if (tau >= r.total) return v[n - 1]!;
  const i = pieceAt(t, tau);
  const a = (v[i + 1]! * v[i + 1]! - v[i]! * v[i]!) / (2 * (s[i + 1]! - s[i]!));
  const w = v[i]! + a * (tau - t[i]!);
  const lo = Math.min(v[i]!, v[i + 1]!), hi = Math.max(v[i]!, v[i + 1]!);
  return w < lo ? lo : w > hi ? hi : w;
}

/** Speed at distance x (clamped to [s_0, s_(n−1)]). */
export function rampSpeedAt(r: Ramps, x: number): number {
  const { s, v } = r;
  const n = s.length;
  if (!(x > s[0]!)) return v[0]!;
  if (x >= s[n - 1]!) return v[n - 1]!;
  const i = pieceAt(s, x);
  const a = v[i]! * v[i]!, b = v[i + 1]! * v[i + 1]!;
  return Math.sqrt(Math.max(0, a + ((b - a) * (x - s[i]!)) / (s[i + 1]! - s[i]!)));
}
