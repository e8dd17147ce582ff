/**
 * Sinusoidal ease-in / ease-out with a constant-speed middle (Parent, Computer Animation, 3rd ed., §3.2.3):
 * a quarter sine wave accelerates until t1, constant speed until t2, a quarter sine decelerates to t = 1.
 * With f = 2·t1/π + (t2 − t1) + 2·(1 − t2)/π, the normalizing area:
 *   s(t) = (2·t1/π)·(1 − cos(π·t/(2·t1))) / f                              t < t1
 *        = (2·t1/π + t − t1) / f                                           t1 ≤ t ≤ t2
 *        = (2·t1/π + t2 − t1 + (2(1 − t2)/π)·sin(π(t − t2)/(2(1 − t2)))) / f    t2 < t
 *   v(t) = sin(π·t/(2·t1))/f,  1/f,  cos(π(t − t2)/(2(1 − t2)))/f
 */
import type { SpeedProfile } from '../types.js';
import { checkEasePair } from './easeParams.js';
import { clampUnit } from '../validate.js';

export interface SineEase extends SpeedProfile {
  readonly kind: 'sineEase';
  readonly t1: number;
  readonly t2: number;
  /** Peak velocity, 1 / f. */
  readonly vMax: number;
}

/**
 * Ease-in/ease-out with quarter-sine velocity ramps until `t1` and after `t2` (normalized time): the ramps meet
 * the cruise smoothly at t1 and t2; at 0 and 1 the speed starts and stops at full slope.
 */
export function sineEase(t1: number, t2: number): SineEase {
  checkEasePair('sineEase', t1, t2);
  const f = (2 * t1) / Math.PI + (t2 - t1) + (2 * (1 - t2)) / Math.PI;
  const rampIn = (2 * t1) / Math.PI;
  return {
    kind: 'sineEase',
    t1,
    t2,
    vMax: 1 / f,
    distance(time: number): number {
      const t = clampUnit('sineEase.distance', 'time', time);
      if (t < t1) return (rampIn * (1 - Math.cos((Math.PI * t) / (2 * t1)))) / f;
      if (t <= t2) return (rampIn + t - t1) / f;
      if (t === 1) return 1;
      return (rampIn + t2 - t1 + ((2 * (1 - t2)) / Math.PI) * Math.sin((Math.PI * (t - t2)) / (2 * (1 - t2)))) / f;
    },
    velocity(time: number): number {
      const t = clampUnit('sineEase.velocity', 'time', time);
      if (t < t1) return Math.sin((Math.PI * t) / (2 * t1)) / f;
      if (t <= t2) return 1 / f;
      return Math.cos((Math.PI * (t - t2)) / (2 * (1 - t2))) / f;
    },
  };
}
