/**
 * The lecture's three guidelines for a speed profile, checked numerically:
 *   1. monotonic  — distance never decreases (the traveller never turns back);
 *   2. continuous — distance never jumps (the traveller never teleports);
 *   3. normalized — time and distance both run over [0, 1]: s(0) = 0, s(1) = 1, 0 ≤ s ≤ 1.
 * The profile is sampled at `samples` + 1 equal times. A step suspected of a jump is bisected down to a
 * width of 1e-12: a continuous profile's step shrinks with the width, a jump's does not.
 */
import { DEFAULTS } from '../defaults.js';
import type { SpeedProfile } from '../types.js';
import { checkInteger, checkOptions, show, typeError } from '../validate.js';

export interface ProfileCheck {
  monotonic: boolean;
  continuous: boolean;
  normalized: boolean;
  /** One plain sentence per broken guideline (or per non-finite value). */
  problems: string[];
}

const round = (x: number) => Number(x.toFixed(4));

export function checkProfile(profile: SpeedProfile, options?: { samples?: number }): ProfileCheck {
  const fn = 'checkProfile';
  if (!profile || typeof profile.distance !== 'function') {
    typeError(fn, 'profile must have a distance(time) function', profile);
  }
  const opts = checkOptions(fn, options);
  const n = opts.samples === undefined ? DEFAULTS.profileChecks : checkInteger(fn, 'options.samples', opts.samples, 8, 1 << 20);
  const problems: string[] = [];
  const s = new Float64Array(n + 1);
  let lowest = Infinity, highest = -Infinity;
  for (let i = 0; i <= n; i++) {
    const v = profile.distance(i / n);
    if (!Number.isFinite(v)) {
      problems.push(`The distance at time ${round(i / n)} is ${show(v)}, not a number the curve can use.`);
      return { monotonic: false, continuous: false, normalized: false, problems };
    }
    s[i] = v;
    lowest = Math.min(lowest, v);
    highest = Math.max(highest, v);
  }
  const eps = 1e-9;
  let worstDrop = 0, dropAt = 0;
  // A step much larger than an even share is a candidate jump; bisect it to see if it shrinks.
  const candidates: number[] = [];
  const step = (i: number) => Math.abs(s[i]! - s[i - 1]!);
  for (let i = 1; i <= n; i++) {
    const d = s[i]! - s[i - 1]!;
    if (d < -eps && d < worstDrop) { worstDrop = d; dropAt = i; }
    if (step(i) > 8 / n) candidates.push(i);
  }
  const monotonic = !(worstDrop < 0);
  if (!monotonic) {
    problems.push(`Not monotonic: the distance goes back from ${round(s[dropAt - 1]!)} to ${round(s[dropAt]!)} between time ${round((dropAt - 1) / n)} and ${round(dropAt / n)}, so the traveller would turn back.`);
  }
  candidates.sort((a, b) => step(b) - step(a));
  let continuous = true;
  for (const i of candidates.slice(0, 16)) {
    let lo = (i - 1) / n, hi = i / n, slo = s[i - 1]!, shi = s[i]!;
    while (hi - lo > 1e-12) {
      const mid = 0.5 * (lo + hi);
      const sm = profile.distance(mid);
      if (Math.abs(sm - slo) >= Math.abs(shi - sm)) { hi = mid; shi = sm; } else { lo = mid; slo = sm; }
    }
    const jump = shi - slo;
    if (Math.abs(jump) > 1e-6) {
      continuous = false;
      problems.push(`Not continuous: the distance jumps by ${round(jump)} at time ${round(lo)}, so the traveller would teleport.`);
      break;
    }
  }
  const before = problems.length;
  const first = s[0]!, last = s[n]!;
  if (Math.abs(first) > eps) problems.push(`Not normalized: the distance at time 0 is ${round(first)}, not 0, so the traveller does not start at the beginning of the curve.`);
  if (Math.abs(last - 1) > eps) problems.push(`Not normalized: the distance at time 1 is ${round(last)}, not 1, so the traveller does not finish at the end of the curve.`);
  if (lowest < -eps || highest > 1 + eps) {
    problems.push(`Not normalized: the distance runs from ${round(lowest)} to ${round(highest)}, outside 0 to 1, so the traveller would be sent off the curve (and held at its end).`);
  }
  return { monotonic, continuous, normalized: problems.length === before, problems };
}
