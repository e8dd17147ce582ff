/**
 * node bench/closestPoint.mjs — closestPoint against the obvious alternative: scanning the path's own sample
 * table (16 rows per segment, the default) for the nearest row. On curve C (1000 seeded random keyframes,
 * uniform Catmull-Rom, exact method), the same seeded query points for both, in interleaved rounds; every
 * figure is the median of the rounds, with the spread (min … max) beside it, and the load average
 * (os.loadavg) at the start and the end. Each round is timed twice: by the wall clock, and by this process's
 * CPU time (process.cpuUsage), which time spent waiting for a core on a loaded machine does not inflate.
 * Also: the first query on a fresh curve (which builds the search index) and the index's memory, and how
 * far the table scan's answer is from the true nearest distance.
 *
 * Environment: BENCH_ROUNDS (default 7) rounds; BENCH_QUERIES (default 20 000) queries per round.
 */
import os from 'node:os';
import { arcLengthPath, catmullRom, closestPoint, type SampleTable } from 'arcpace';
import { curveRandom, mulberry32 } from './curves.js';
import { collect, consume, interleaved, median } from './timing.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 7);
const QUERIES = Number(process.env.BENCH_QUERIES ?? 20_000);
const loadStart = os.loadavg();

const keyframes = curveRandom('C').keyframes.map(([x, y]) => [x, y]);
const path = arcLengthPath(catmullRom(keyframes));
// Query points over the keyframes' box and a margin around it.
const next = mulberry32(0xc105e);
const queries = Array.from({ length: QUERIES }, () => [next() * 1200 - 100, next() * 1200 - 100]);

/**
 * The nearest row of the path's own table: O(rows) per query, the baseline. `path.table` makes a new table
 * at every read, so the table is read once, here, and the scan runs over its samples.
 */
const table = path.table;
function scanTable(p: SampleTable, q: number[]): number {
  const samples = p.samples, rows = p.rows, qx = q[0]!, qy = q[1]!;
  let best = Infinity, row = 0;
  for (let r = 0; r < rows; r++) {
    const dx = samples[2 * r]! - qx, dy = samples[2 * r + 1]! - qy;
    const d = dx * dx + dy * dy;
    if (d < best) { best = d; row = r; }
  }
  consume(row);
  return Math.sqrt(best);
}

const cpu: number[][] = [[], []];
const perQuery = (f: (q: number[]) => number, which: number) => () => {
  const start = performance.now(), startCpu = process.cpuUsage();
  let sum = 0;
  for (const q of queries) sum += f(q);
  consume(sum);
  const used = process.cpuUsage(startCpu);
  cpu[which]!.push((used.user + used.system) / queries.length); // µs per query
  return ((performance.now() - start) * 1000) / queries.length;
};
const tasks = [perQuery((q) => closestPoint(path, q).distance, 0), perQuery((q) => scanTable(table, q), 1)];
collect();
for (const t of tasks) t(); // warm-up (and the index of `path` is built here)
cpu[0]!.length = cpu[1]!.length = 0;
const [closest, scan] = interleaved(tasks, ROUNDS) as [number[], number[]];

// The first query on a fresh curve pays for the index: measured on new curves, one query each.
const firstSamples: number[] = [], firstCpu: number[] = [];
for (let r = 0; r < ROUNDS; r++) {
  const fresh = arcLengthPath(catmullRom(keyframes));
  const start = performance.now(), startCpu = process.cpuUsage();
  consume(closestPoint(fresh, queries[r]!).distance);
  const used = process.cpuUsage(startCpu);
  firstCpu.push((used.user + used.system) / 1000);
  firstSamples.push(performance.now() - start);
}
// The index's memory: the heap a fresh curve's first query leaves behind, after a full collection; the
// median of three fresh curves (one sample can be off by megabytes, whatever a collection left or took).
const heldBytes: number[] = [];
let fresh = path;
for (let r = 0; r < 3; r++) {
  collect();
  fresh = arcLengthPath(catmullRom(keyframes));
  collect();
  const heapBefore = process.memoryUsage();
  consume(closestPoint(fresh, queries[0]!).distance);
  collect();
  const heapAfter = process.memoryUsage();
  heldBytes.push(heapAfter.heapUsed + heapAfter.arrayBuffers - heapBefore.heapUsed - heapBefore.arrayBuffers);
}
const indexBytes = median(heldBytes);
const t = fresh.table;
const tableBytes = t.segment.byteLength + t.t.byteLength + t.arcLength.byteLength + t.normalized.byteLength + t.samples.byteLength + t.buckets.byteLength;

// How far the table scan lands from the true nearest distance (as a fraction of the length).
let worstScan = 0;
for (const q of queries.slice(0, 2000)) worstScan = Math.max(worstScan, scanTable(table, q) - closestPoint(path, q).distance);

const spread = (v: number[]) => `${Math.min(...v).toFixed(2)} … ${Math.max(...v).toFixed(2)}`;
const ratios = closest.map((c, i) => scan[i]! / c);
const cpuRatios = cpu[0]!.map((c, i) => cpu[1]![i]! / c);
console.log(`closestPoint on curve C (1000 random keyframes, ${path.table.rows} table rows), ${QUERIES} queries × ${ROUNDS} rounds`);
console.log(`  closestPoint:          ${median(closest).toFixed(2)} µs per query by the clock (rounds ${spread(closest)}), ${median(cpu[0]!).toFixed(2)} µs of CPU (${spread(cpu[0]!)})`);
console.log(`  table scan (16/seg):   ${median(scan).toFixed(2)} µs per query by the clock (rounds ${spread(scan)}), ${median(cpu[1]!).toFixed(2)} µs of CPU (${spread(cpu[1]!)})`);
console.log(`  speed ratio scan / closestPoint: ${median(ratios).toFixed(1)}× by the clock (rounds ${spread(ratios)}), ${median(cpuRatios).toFixed(1)}× by CPU time (${spread(cpuRatios)})`);
console.log(`  first query on a fresh curve (builds the index): ${median(firstSamples).toFixed(2)} ms by the clock (${spread(firstSamples)}), ${median(firstCpu).toFixed(2)} ms of CPU (${spread(firstCpu)})`);
console.log(`  the index's memory: about ${(indexBytes / 1e6).toFixed(1)} MB (the path's table: ${(tableBytes / 1e6).toFixed(1)} MB)`);
console.log(`  table scan's worst excess distance: ${(worstScan / path.length).toExponential(1)} of the length (${worstScan.toFixed(3)} units)`);
console.log(`  load average: ${loadStart.map((v) => v.toFixed(2)).join(' ')} at the start, ${os.loadavg().map((v) => v.toFixed(2)).join(' ')} at the end (${os.cpus().length} cores)`);
