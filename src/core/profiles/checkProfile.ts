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

/**
 * Checks a profile against the lecture's guidelines: monotonic (never goes back), continuous (no jumps),
 * normalized (from 0 at t = 0 to 1 at t = 1), with each problem said in words and where.
 */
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
  // The largest way back: a run of falling steps, from where the distance turns back to where it turns
  // forward again (a single step's fall understated a return from 0.6 to 0.3 as one from 0.4544 to 0.45).
  let worstDrop = 0, backFrom = 0, backTo = 0, runFrom = -1;
  // A step much larger than an even share is a candidate jump; bisect it to see if it shrinks.
  const candidates: number[] = [];
  const step = (i: number) => Math.abs(s[i]! - s[i - 1]!);
  for (let i = 1; i <= n; i++) {
    const d = s[i]! - s[i - 1]!;
    if (d < 0) {
      if (runFrom < 0) runFrom = i - 1;
      const drop = s[runFrom]! - s[i]!;
      if (drop > eps && drop > worstDrop) { worstDrop = drop; backFrom = runFrom; backTo = i; }
    } else runFrom = -1;
    if (step(i) > 8 / n) candidates.push(i);
  }
  const monotonic = !(worstDrop > 0);
  if (!monotonic) {
    // The turning points between the samples: the highest distance next to the run's start, the lowest next to its end.
    const peak = extremum(profile, Math.max(0, backFrom - 1) / n, Math.min(n, backFrom + 1) / n, 1);
    const trough = extremum(profile, Math.max(0, backTo - 1) / n, Math.min(n, backTo + 1) / n, -1);
    problems.push(`Not monotonic: the distance goes back from ${round(peak[1])} to ${round(trough[1])} between time ${round(peak[0])} and ${round(trough[0])}, so the traveller would turn back.`);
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

/** [time, distance] of the largest (sign 1) or smallest (sign −1) distance on [a, b], by golden-section search. */
function extremum(profile: SpeedProfile, a: number, b: number, sign: 1 | -1): [number, number] {
  const g = 0.5 * (Math.sqrt(5) - 1);
  const f = (t: number) => sign * profile.distance(t);
  let lo = a, hi = b;
  let x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (let i = 0; i < 80 && hi - lo > 1e-12; i++) {
    if (f1 >= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2); }
  }
  // The ends of the bracket too: a maximum may sit on one (a kink at a handle, the edge of time).
  let best: [number, number] = [x1, f1];
  for (const t of [a, b, x2]) { const v = f(t); if (v > best[1]) best = [t, v]; }
  return [best[0], sign * best[1]];
}
