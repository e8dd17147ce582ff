/**
 * curvatureLimited, measured (run by bench/plan.mjs):
 *   1. planning time on seeded random Catmull-Rom curves of 10, 100 and 1000 keyframes (bench/curves.ts's
 *      generator, 1000 × 1000 box), median and spread of 7 fresh plans on one path, beside the time of building
 *      that path and of the 10⁶-step forward–backward pass of tests/planReference.ts (the textbook method,
 *      which samples κ and can miss a bend between samples), in the same process;
 *   2. the duration against that pass on N random curves (3 to 12 keyframes, random limits): the relative
 *      error's distribution. The pass's own error is below 1e-6 at 10⁶ steps.
 * Prints os.loadavg() before and after: the machine is shared.
 */
import { loadavg } from 'node:os';
import { performance } from 'node:perf_hooks';
import { arcLengthPath, catmullRom, curvatureLimited, type CubicCurve, type CurvatureLimitedOptions } from 'arcpace';
import { mulberry32, randomKeyframes } from './curves.js';
import { bruteForceDuration, sampleCurve } from '../tests/planReference.js';

const arg = process.argv.indexOf('--curves');
const curves = arg > 0 ? Number(process.argv[arg + 1]) : 100;
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
const ms = (x: number) => x.toFixed(x < 10 ? 2 : 1);

console.log(`== curvatureLimited: planning time and optimality (load average ${load()}) ==`);
const limits: CurvatureLimitedOptions = { maxSpeed: 50, maxLateralAcceleration: 20, maxAcceleration: 10 };
console.log(`limits: ${JSON.stringify(limits)}; curve units in a 1000 × 1000 box`);
console.log('keyframes | build path (ms) | plan (ms, median of 7) | plan min–max | 10⁶-step pass (ms) | plan / pass | duration (s) | pass error');
for (const n of [10, 100, 1000]) {
  const curve = catmullRom(randomKeyframes(n, 0x91a0 + n));
  let t0 = performance.now();
  const path = arcLengthPath(curve);
  const buildMs = performance.now() - t0;
  const times: number[] = [];
  let duration = 0;
  for (let r = 0; r < 7; r++) {
    t0 = performance.now();
    duration = curvatureLimited(path, limits).duration;
    times.push(performance.now() - t0);
  }
  t0 = performance.now();
  const best = bruteForceDuration(sampleCurve(curve, 1e6), limits);
  const passMs = performance.now() - t0;
  const plan = median(times);
  console.log(`${n} | ${ms(buildMs)} | ${ms(plan)} | ${ms(Math.min(...times))}–${ms(Math.max(...times))} | ${ms(passMs)} | ${(plan / passMs).toFixed(2)} | ${duration.toFixed(3)} | ${((duration - best) / best).toExponential(2)}`);
}

console.log(`\n== duration against the 10⁶-step pass on ${curves} random curves ==`);
const next = mulberry32(0x12);
const errors: number[] = [];
for (let i = 0; i < curves; i++) {
  const count = 3 + Math.floor(next() * 10);
  const keys = Array.from({ length: count }, () => [Math.round(next() * 200 - 100), Math.round(next() * 200 - 100)]);
  const curve = catmullRom(keys, { alpha: [0, 0.5, 1][Math.floor(next() * 3)]!, closed: next() < 0.3 }) as CubicCurve;
  const path = arcLengthPath(curve);
  if (!(path.length > 1)) continue;
  const lim: CurvatureLimitedOptions = {
    maxSpeed: 1 + next() * 99, maxLateralAcceleration: 0.5 + next() * 49.5,
    maxAcceleration: 0.2 + next() * 19.8, maxDeceleration: 0.2 + next() * 19.8,
  };
  const plan = curvatureLimited(path, lim);
  const best = bruteForceDuration(sampleCurve(curve, 1e6), lim);
  errors.push((plan.duration - best) / best);
}
const sorted = [...errors].sort((a, b) => a - b);
const pct = (p: number) => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]!.toExponential(2);
console.log(`${errors.length} curves: relative error (plan − pass) / pass: min ${sorted[0]!.toExponential(2)}, median ${pct(0.5)}, 90 % ${pct(0.9)}, max ${sorted[sorted.length - 1]!.toExponential(2)}; above 1e-3: ${errors.filter((e) => Math.abs(e) > 1e-3).length}`);
console.log(`load average after: ${load()}`);
