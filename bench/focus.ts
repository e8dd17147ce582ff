/**
 * A quick look at a few of `npm run bench`'s ratios, for working on them: `node bench/focus.mjs` runs this
 * file (bundled as bench.mjs bundles run.ts) in one Node process, with the allocator's defaults.
 *
 * Environment: FOCUS_CURVES (default "D") the curves; FOCUS_PART "query" (default: pointAt throughput, random
 * s, against three.js at 16 chords per segment) or "build" (build from keyframes against three.js at 16);
 * FOCUS_METHODS (default "lerp,spline") arcpace's methods; FOCUS_ROUNDS (default 7) rounds. Each round
 * interleaves the subjects and prints each arcpace ratio of that round; the last line gives their medians.
 * FOCUS_PART "drag": the keyframe drag of run.ts (middle keyframe; FOCUS_KEY a fraction of the keyframes
 * instead) on the curves (C and E are the report's), updateArcLengthPath against the full rebuild.
 */
import os from 'node:os';
import type { Method } from 'arcpace';
import { benchCurves, curveRandom, randomPositions, type BenchCurve } from './curves.js';
import { measureDrag } from './drag.js';
import { subjects, type Subject } from './subjects.js';
import { collect, consume, median, timePerCall } from './timing.js';

const names = (process.env.FOCUS_CURVES ?? 'D').split(',');
const part = process.env.FOCUS_PART === 'build' ? 'build' : process.env.FOCUS_PART === 'drag' ? 'drag' : 'query';
const methods = (process.env.FOCUS_METHODS ?? 'lerp,spline').split(',') as Method[];
const rounds = Number(process.env.FOCUS_ROUNDS ?? 7);
const QUERIES = 1_000_000;

const list = subjects().filter((s) => s.id === 'three.js/16'
  || (s.library === 'arcpace' && s.budget === 16 && s.ends === 'reflect' && methods.includes(s.method!)));
const positions = randomPositions(QUERIES, 0x5eed);

function sample(curve: BenchCurve, s: Subject): () => number {
  const build = s.prepare(curve.keyframes);
  if (part === 'build') return () => timePerCall(() => { build(); }, 20, 2);
  const built = build();
  consume(built.queryLoop(positions.subarray(0, 50_000)));
  return () => {
    const t0 = performance.now();
    consume(built.queryLoop(positions));
    return performance.now() - t0;
  };
}

process.stdout.write(`load ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}\n`);
if (part === 'drag') {
  for (const name of names) {
    const curve = name === 'A' ? benchCurves()[0]! : curveRandom(name as 'B' | 'C' | 'D' | 'E');
    const key = Math.floor(curve.keyframes.length * Number(process.env.FOCUS_KEY ?? 0.5));
    for (const method of methods) {
      const d = measureDrag(curve.keyframes, key, method, 'duplicate', rounds, 20);
      process.stdout.write(`${name} drag ${method} key ${key}: update ${(d.partialUpdate * 1000).toPrecision(3)} µs, full rebuild ${d.fullWithCurve.toPrecision(3)} ms, 1/${(1 / d.ratio).toFixed(0)}${d.agreement === 0 ? ', bit for bit' : `, differs by ${d.agreement}`}\n`);
    }
  }
}
for (const curve of part === 'drag' ? [] : benchCurves().filter((c) => names.includes(c.name))) {
  collect();
  const tasks = list.map((s) => sample(curve, s));
  for (const t of tasks) t();
  const ratios: number[][] = list.map(() => []);
  const best = list.map(() => Infinity);
  for (let r = 0; r < rounds; r++) {
    const ms = list.map(() => 0);
    for (let j = 0; j < tasks.length; j++) {
      const i = (j + r) % tasks.length;
      ms[i] = tasks[i]!();
      best[i] = Math.min(best[i]!, ms[i]!);
    }
    // Query: throughput ratio (three's time / ours); build: time ratio (ours / three's).
    const line = list.map((s, i) => {
      if (i > 0) ratios[i]!.push(part === 'build' ? ms[i]! / ms[0]! : ms[0]! / ms[i]!);
      return `${s.id} ${ms[i]!.toPrecision(3)} ms${i > 0 ? ` (${ratios[i]![r]!.toFixed(3)}×)` : ''}`;
    });
    process.stdout.write(`${curve.name} ${part} round ${r + 1}: ${line.join(', ')}\n`);
  }
  process.stdout.write(`${curve.name} ${part} medians: ${list.slice(1).map((s, i) => `${s.id} ${median(ratios[i + 1]!).toFixed(3)}× (${Math.min(...ratios[i + 1]!).toFixed(3)}–${Math.max(...ratios[i + 1]!).toFixed(3)})`).join(', ')}\n`);
  // The fastest sample of each, the one least disturbed by other work on the machine.
  const ratio = (i: number) => (part === 'build' ? best[i]! / best[0]! : best[0]! / best[i]!);
  process.stdout.write(`${curve.name} ${part} best of each: ${list.map((s, i) => `${s.id} ${best[i]!.toPrecision(3)} ms${i > 0 ? ` (${ratio(i).toFixed(3)}×)` : ''}`).join(', ')}\n`);
}
process.stdout.write(`load ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}\n`);
