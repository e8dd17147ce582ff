/**
 * npm run bench: arcpace against three.js and curve-interpolator, accuracy and speed in one Node process.
 * Prints the report and writes it to BENCHMARKS.md, the raw figures to BENCHMARKS.json.
 *
 * Environment: BENCH_ROUNDS (default 5) rounds per timing; BENCH_OUT (default: the working directory)
 * where the two files go.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { catmullRom } from 'arcpace';
import { correctness } from './accuracy.js';
import { benchCurves, randomPositions, type BenchCurve } from './curves.js';
import { measureDrag, measurePeerDrag } from './drag.js';
import { probeEdges } from './edges.js';
import { evaluateTargets, renderMarkdown, type CurveResult, type Results, type SubjectResult } from './report.js';
import { subjects } from './subjects.js';
import { collect, consume, interleaved, median, timePerCall } from './timing.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 5);
const QUERIES = 1_000_000;
const ACCURACY_RANDOM = 10_000;
const STEPS = 1000;
/**
 * A build sample: at least BUILD_CALLS builds over at least MIN_BUILD_MS, per build. Large tables are typed
 * arrays of several MB; bench.mjs keeps glibc from mapping each one fresh (see there), and a few builds in a
 * row per sample keep one library's allocations from landing on the next one's figure.
 */
const MIN_BUILD_MS = 20;
const BUILD_CALLS = 2;
const OUT = process.env.BENCH_OUT ?? process.cwd();

const started = performance.now();
const loadStart = os.loadavg();
const log = (msg: string) => process.stderr.write(`[bench ${((performance.now() - started) / 1000).toFixed(1).padStart(5)} s] ${msg}\n`);

function version(pkg: string): string {
  try {
    return (JSON.parse(readFileSync(path.join(process.cwd(), 'node_modules', pkg, 'package.json'), 'utf8')) as { version: string }).version;
  } catch {
    return 'unknown';
  }
}

function commit(): string {
  try {
    const head = execFileSync('git', ['rev-parse', '--short', 'HEAD'], { encoding: 'utf8' }).trim();
    const dirty = execFileSync('git', ['status', '--porcelain', '--', 'src/core', 'bench'], { encoding: 'utf8' }).trim();
    return dirty ? `${head} with uncommitted changes in src/core or bench/` : head;
  } catch {
    return 'unknown';
  }
}

const positions = randomPositions(QUERIES, 0x5eed);
const warm = positions.subarray(0, 50_000);

function measureCurve(curve: BenchCurve): CurveResult {
  const list = subjects();
  const segments = curve.keyframes.length - 1;
  log(`${curve.label}: accuracy and uniformity`);
  const accuracy = correctness(curve, list, ACCURACY_RANDOM, STEPS, Math.max(100_000, 100 * segments));

  log(`${curve.label}: builds`);
  collect();
  const builders = list.map((s) => s.prepare(curve.keyframes));
  for (let w = 0; w < 2; w++) for (const b of builders) timePerCall(() => { b(); }, 5);
  // catmullRom alone, per end convention, in the same rounds: arcpace's table time is its build minus this
  // (a table reusing one curve would also reuse that curve's cached turning points, which a new curve has
  // to find again).
  const points = curve.keyframes.map(([x, y]) => [x, y]);
  const curveTasks = (['reflect', 'duplicate'] as const).map((ends) => () => { consume(catmullRom(points, { ends }).segmentCount); });
  for (const t of curveTasks) timePerCall(t, 5);
  const timed = [...builders.map((b) => () => { b(); }), ...curveTasks];
  const samples = interleaved(timed.map((f) => () => timePerCall(f, MIN_BUILD_MS, BUILD_CALLS)), ROUNDS);
  const buildSamples = samples.slice(0, builders.length);
  const curveMs = { reflect: median(samples[builders.length]!), duplicate: median(samples[builders.length + 1]!) };

  log(`${curve.label}: warm-up for queries`);
  collect();
  const built = builders.map((b) => b());
  for (const b of built) consume(b.queryLoop(warm));

  log(`${curve.label}: queries`);
  const querySamples = interleaved(built.map((b) => () => {
    const t0 = performance.now();
    consume(b.queryLoop(positions));
    return performance.now() - t0;
  }), ROUNDS);

  const results: SubjectResult[] = list.map((s, i) => {
    const acc = accuracy.get(s.id)!;
    const buildMs = median(buildSamples[i]!);
    return {
      id: s.id,
      library: s.library,
      setting: s.setting,
      budget: s.budget,
      method: s.method,
      ends: s.ends,
      buildMs,
      buildSamples: buildSamples[i]!,
      tableOnlyMs: s.library === 'arcpace' ? Math.max(0, buildMs - curveMs[s.ends]) : null,
      queryMps: QUERIES / 1000 / median(querySamples[i]!),
      querySamples: querySamples[i]!,
      memoryBytes: built[i]!.memoryBytes(),
      accuracy: acc,
    };
  });
  const length = accuracy.get('arcpace/exact/16/reflect')!.length;
  return { name: curve.name, label: curve.label, keyframes: curve.keyframes.length, segments, seed: curve.seed, length, catmullRomMs: curveMs, subjects: results };
}

const curves = benchCurves();
const curveResults: CurveResult[] = [];
for (const c of curves) curveResults.push(measureCurve(c));

log('keyframe drag on C');
const C = curves.find((c) => c.name === 'C')!;
const dragKey = Math.floor(C.keyframes.length / 2);
const dragArcpace = [
  measureDrag(C.keyframes, dragKey, 'exact', 'duplicate', ROUNDS, MIN_BUILD_MS),
  measureDrag(C.keyframes, dragKey, 'spline', 'duplicate', ROUNDS, MIN_BUILD_MS),
];
const dragPeers = measurePeerDrag(C.keyframes, dragKey, ROUNDS, MIN_BUILD_MS);

log('edge inputs');
const A = curves.find((c) => c.name === 'A')!;
const edges = subjects()
  .filter((s) => s.budget === 'default' || s.id === 'arcpace/exact/16/duplicate')
  .map((s) => probeEdges(s, A.keyframes));

const cpus = os.cpus();
const results: Results = {
  meta: {
    date: new Date().toISOString().replace(/\.\d+Z$/, 'Z'),
    machine: cpus[0]?.model.trim() ?? 'unknown',
    cores: cpus.length,
    memoryGB: Math.round(os.totalmem() / 2 ** 30),
    os: `${os.type()} ${os.release()} ${os.arch()}`,
    node: process.version,
    v8: process.versions.v8,
    versions: { three: version('three'), 'curve-interpolator': version('curve-interpolator'), arcpace: (JSON.parse(readFileSync(path.join(process.cwd(), 'package.json'), 'utf8')) as { version: string }).version },
    commit: commit(),
    malloc: process.env.MALLOC_MMAP_THRESHOLD_
      ? `MALLOC_MMAP_THRESHOLD_=${process.env.MALLOC_MMAP_THRESHOLD_}, MALLOC_TRIM_THRESHOLD_=${process.env.MALLOC_TRIM_THRESHOLD_ ?? 'default'}`
      : 'system',
    loadAverage: { start: loadStart, end: os.loadavg() },
    seconds: (performance.now() - started) / 1000,
  },
  config: { rounds: ROUNDS, queries: QUERIES, accuracyRandomPositions: ACCURACY_RANDOM, playbackSteps: STEPS, minBuildMs: MIN_BUILD_MS, buildCalls: BUILD_CALLS },
  curves: curveResults,
  drag: { curve: 'C', arcpace: dragArcpace, peers: dragPeers },
  edges,
  targets: evaluateTargets(curveResults, dragArcpace),
};

const markdown = renderMarkdown(results);
process.stdout.write(markdown);
writeFileSync(path.join(OUT, 'BENCHMARKS.md'), markdown);
writeFileSync(path.join(OUT, 'BENCHMARKS.json'), `${JSON.stringify(results, null, 1)}\n`);
log(`wrote ${path.join(OUT, 'BENCHMARKS.md')} and BENCHMARKS.json`);
