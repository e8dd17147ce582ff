/**
 * Parabolic easing, as the lecture gives it: velocity ramps up linearly until t1, holds vMax until t2,
 * then ramps down to 0 at t = 1; the area under v(t) is 1, which fixes
 *   vMax = 2 / (1 + t2 − t1)
 *   v(t) = vMax·t/t1                           t < t1
 *        = vMax                                t1 ≤ t ≤ t2
 *        = vMax·(1 − (t − t2)/(1 − t2))        t2 < t
 *   s(t) = vMax·t²/(2·t1)                      t < t1
 *        = vMax·(t − t1/2)                     t1 ≤ t ≤ t2
 *        = vMax·(t − t1/2 − (t − t2)²/(2(1 − t2)))   t2 < t
 * The branches that divide by t1 or 1 − t2 are only reached when those are positive, so t1 = 0 (no ease-in)
 * and t2 = 1 (no ease-out) are the natural limits.
 */
import type { SpeedProfile } from '../types.js';
import { checkEasePair } from './easeParams.js';
import { clampUnit } from '../validate.js';

export interface ParabolicEase extends SpeedProfile {
  readonly kind: 'parabolicEase';
  /** Time the ease-in ends. */
  readonly t1: number;
  /** Time the ease-out begins. */
  readonly t2: number;
  /** Peak velocity, 2 / (1 + t2 − t1). */
  readonly vMax: number;
}

/**
 * The lecture's parabolic ease-in/ease-out: velocity ramps up linearly until `t1`, holds vMax = 2 / (1 + t2 − t1)
 * until `t2` and ramps down to 0 at 1 (normalized time, 0 ≤ t1 ≤ t2 ≤ 1); the distance covered is 1.
 */
export function parabolicEase(t1: number, t2: number): ParabolicEase {
  checkEasePair('parabolicEase', t1, t2);
  const vMax = 2 / (1 + t2 - t1);
  return {
    kind: 'parabolicEase',
    t1,
    t2,
    vMax,
    distance(time: number): number {
      const t = clampUnit('parabolicEase.distance', 'time', time);
      if (t < t1) return vMax * (t * t) / (2 * t1);
      if (t <= t2) return vMax * (t - t1 / 2);
      const s = vMax * (t - t1 / 2 - ((t - t2) * (t - t2)) / (2 * (1 - t2)));
      return t === 1 ? 1 : s;
    },
    velocity(time: number): number {
      const t = clampUnit('parabolicEase.velocity', 'time', time);
      if (t < t1) return vMax * (t / t1);
      if (t <= t2) return vMax;
      return vMax * (1 - (t - t2) / (1 - t2));
    },
  };
}
