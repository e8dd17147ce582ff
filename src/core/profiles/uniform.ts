/** The uniform profile: distance is time, s(t) = t, v(t) = 1 — constant speed along the whole curve. */
import type { SpeedProfile } from '../types.js';
import { clampUnit } from '../validate.js';

export interface UniformProfile extends SpeedProfile {
  readonly kind: 'uniform';
}

/** The uniform speed profile: distance(t) = t, one speed from start to end (normalized time and distance). */
export function uniform(): UniformProfile {
  return {
    kind: 'uniform',
    distance: (time: number) => clampUnit('uniform.distance', 'time', time),
    velocity: (time: number) => (clampUnit('uniform.velocity', 'time', time), 1),
  };
}
