/**
 * npm run bench: arcpace against three.js and curve-interpolator, accuracy and speed. bench.mjs runs this file
 * once per run in a fresh Node process (BENCH_PART=measure, the figures of one run to BENCH_JSON), then once
 * more (BENCH_PART=report) to write BENCHMARKS.md and BENCHMARKS.json from all runs: each figure as the
 * median of the runs with their range, every ratio taken inside one run (one process) first.
 *
 * Environment: BENCH_ROUNDS (default 3) interleaved rounds per timing inside a run; BENCH_OUT (default: the
 * working directory) where the report goes.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { arcLengthPath, buildSampleTable, catmullRom, pointAtLerp, pointAtSpline } from 'arcpace';
import { accuracyPositions, correctness } from './accuracy.js';
import { benchCurves, curveRandom, randomPositions, type BenchCurve } from './curves.js';
import { measureDrag, measurePeerDrag } from './drag.js';
import { probeEdges } from './edges.js';
import { aggregate, renderMarkdown, type CurveRun, type RunResult, type SubjectRun, type TableAgreement } from './report.js';
import { subjects } from './subjects.js';
import { collect, consume, interleaved, median, timePerCall } from './timing.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
const QUERIES = 1_000_000;
const ACCURACY_RANDOM = 10_000;
const STEPS = 1000;
/**
 * A build sample: at least BUILD_CALLS builds over at least MIN_BUILD_MS, per build. A few builds in a row per
 * sample keep one library's allocations from landing on the next one's figure.
 */
const MIN_BUILD_MS = 20;
const BUILD_CALLS = 2;
const OUT = process.env.BENCH_OUT ?? process.cwd();

const started = performance.now();
const log = (msg: string) => process.stderr.write(`[bench ${process.env.BENCH_RUN ?? ''} ${((performance.now() - started) / 1000).toFixed(1).padStart(5)} s] ${msg}\n`);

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

/**
 * How far arcpace's path answers lie from the lecture's table methods (pointAtSpline, pointAtLerp on
 * buildSampleTable of the same settings), the algorithm the path replaced: the largest distance over the
 * accuracy positions, relative to the length.
 */
function tableAgreement(curve: BenchCurve): TableAgreement[] {
  const positions = accuracyPositions(ACCURACY_RANDOM, STEPS);
  const out: TableAgreement[] = [];
  for (const ends of ['reflect', 'duplicate'] as const) {
    const c = catmullRom(curve.keyframes.map(([x, y]) => [x, y]), { ends });
    const table = buildSampleTable(c, { samplesPerSegment: 16 });
    for (const method of ['lerp', 'spline'] as const) {
      const p = arcLengthPath(c, { method, samplesPerSegment: 16 });
      const a = [0, 0], b = [0, 0];
      let worst = 0;
      for (const s of positions) {
        p.pointAt(s, a);
        if (method === 'lerp') pointAtLerp(table, s, b); else pointAtSpline(c, table, s, b);
        worst = Math.max(worst, Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!));
      }
      out.push({ method, ends, worst: worst / p.length });
    }
  }
  return out;
}

function measureCurve(curve: BenchCurve, withAccuracy: boolean, positions: Float64Array, sorted: Float64Array): CurveRun {
  const list = subjects();
  const segments = curve.keyframes.length - 1;
  let accuracy = null;
  let agreement: TableAgreement[] | null = null;
  if (withAccuracy) {
    log(`${curve.label}: accuracy and uniformity`);
    accuracy = correctness(curve, list, ACCURACY_RANDOM, STEPS, Math.max(100_000, 100 * segments));
    agreement = tableAgreement(curve);
  }

  log(`${curve.label}: builds`);
  collect();
  const builders = list.map((s) => s.prepare(curve.keyframes));
  for (let w = 0; w < 2; w++) for (const b of builders) timePerCall(() => { b(); }, 5);
  // catmullRom alone, per end convention, in the same rounds: arcpace's table time is its build minus this.
  const points = curve.keyframes.map(([x, y]) => [x, y]);
  const curveTasks = (['reflect', 'duplicate'] as const).map((ends) => () => { consume(catmullRom(points, { ends }).segmentCount); });
  for (const t of curveTasks) timePerCall(t, 5);
  const timed = [...builders.map((b) => () => { b(); }), ...curveTasks];
  const samples = interleaved(timed.map((f) => () => timePerCall(f, MIN_BUILD_MS, BUILD_CALLS)), ROUNDS);
  const buildSamples = samples.slice(0, builders.length);
  const curveMs = { reflect: median(samples[builders.length]!), duplicate: median(samples[builders.length + 1]!) };

  log(`${curve.label}: queries, random and sorted`);
  collect();
  const built = builders.map((b) => b());
  const warm = positions.subarray(0, 50_000);
  for (const b of built) consume(b.queryLoop(warm));
  const pass = (us: Float64Array) => built.map((b) => () => {
    const t0 = performance.now();
    consume(b.queryLoop(us));
    return performance.now() - t0;
  });
  const randomSamples = interleaved(pass(positions), ROUNDS);
  const sortedSamples = interleaved(pass(sorted), ROUNDS);

  const results: SubjectRun[] = list.map((s, i) => {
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
      queryMps: QUERIES / 1000 / median(randomSamples[i]!),
      querySamples: randomSamples[i]!,
      sortedMps: QUERIES / 1000 / median(sortedSamples[i]!),
      sortedSamples: sortedSamples[i]!,
      memoryBytes: built[i]!.memoryBytes(),
      accuracy: accuracy?.get(s.id) ?? null,
    };
  });
  return {
    name: curve.name, label: curve.label, keyframes: curve.keyframes.length, segments, seed: curve.seed,
    length: accuracy?.get('arcpace/exact/16/reflect')?.length ?? null, catmullRomMs: curveMs, subjects: results, agreement,
  };
}

function measure(): void {
  const loadStart = os.loadavg();
  const withAccuracy = process.env.BENCH_ACCURACY !== '0';
  const positions = randomPositions(QUERIES, 0x5eed);
  const sorted = Float64Array.from(positions).sort();
  const curves = benchCurves();
  const curveResults = curves.map((c) => measureCurve(c, withAccuracy, positions, sorted));

  const drags = [];
  for (const c of [curves.find((x) => x.name === 'C')!, curveRandom('E')]) {
    log(`keyframe drag on ${c.label}`);
    const key = Math.floor(c.keyframes.length / 2);
    const arcpace = (['lerp', 'spline', 'exact'] as const).map((m) => measureDrag(c.keyframes, key, m, 'duplicate', ROUNDS, MIN_BUILD_MS));
    const peers = measurePeerDrag(c.keyframes, key, ROUNDS, MIN_BUILD_MS);
    drags.push({ curve: c.name, label: c.label, keyframes: c.keyframes.length, arcpace, peers });
  }

  let edges = null;
  if (withAccuracy) {
    log('edge inputs');
    const A = curves.find((c) => c.name === 'A')!;
    edges = subjects().filter((s) => s.budget === 'default' || s.id === 'arcpace/exact/16/duplicate').map((s) => probeEdges(s, A.keyframes));
  }

  const cpus = os.cpus();
  const run: RunResult = {
    meta: {
      run: Number(process.env.BENCH_RUN ?? 1),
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
    drags,
    edges,
  };
  writeFileSync(process.env.BENCH_JSON ?? path.join(OUT, 'bench-run.json'), `${JSON.stringify(run)}\n`);
  log('done');
}

function report(): void {
  const files = JSON.parse(process.env.BENCH_RUN_FILES ?? '[]') as string[];
  const runs = files.map((f) => JSON.parse(readFileSync(f, 'utf8')) as RunResult);
  const tuned = process.env.BENCH_TUNED === '1';
  const results = aggregate(runs, tuned);
  const markdown = renderMarkdown(results);
  process.stdout.write(markdown);
  const name = tuned ? 'BENCHMARKS-tuned' : 'BENCHMARKS';
  writeFileSync(path.join(OUT, `${name}.md`), markdown);
  writeFileSync(path.join(OUT, `${name}.json`), `${JSON.stringify(results, null, 1)}\n`);
  process.stderr.write(`[bench] wrote ${path.join(OUT, `${name}.md`)} and ${name}.json\n`);
}

if (process.env.BENCH_PART === 'report') report();
else measure();
