/**
 * graph() with and without its derivative, measured (run by bench/graph.mjs, and by npm run bench after the
 * main report, whose BENCHMARKS.md gets this section): y = cos(x) on [0, 2π] and y = x^1.5 on [0, 2], 16, 64
 * and 200 segments, the exact method:
 *   - build: graph(…) and arcLengthPath of it, a fresh curve each time, median of interleaved samples;
 *   - exact pointAt at random s on one path (µs a query), median of interleaved rounds;
 *   - the length's relative difference from the derivative's.
 * The ratios (without / with) are taken inside this one process. Beside them, the core of another commit
 * (BENCH_BASE, default HEAD~1), bundled into the same process from git: its build without the derivative at
 * 16 segments (larger ones took 30 s to minutes a build there), and, so that a change to the exact method's
 * tolerance cannot slow the common case unnoticed, a Catmull-Rom path's exact build and queries on both cores.
 * Prints the load average before and after: the machine is shared.
 */
import { loadavg } from 'node:os';
import { arcLengthPath as arcLengthPathNow, catmullRom as catmullRomNow, closestPoint, frames, graph as graphNow, type Curve } from 'arcpace';
import * as base from 'arcpace-base';
import { randomKeyframes } from './curves.js';
import { collect, consume, interleaved, median, timePerCall } from './timing.js';

type Core = { graph: typeof graphNow; arcLengthPath: typeof arcLengthPathNow; catmullRom: typeof catmullRomNow };
const now: Core = { graph: graphNow, arcLengthPath: arcLengthPathNow, catmullRom: catmullRomNow };
const old = base as unknown as Core;
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 5);
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const fmt = (x: number) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));

const CASES: [string, (x: number) => number, (x: number) => number, number, number][] = [
  ['y = cos(x), [0, 2π]', Math.cos, (x) => -Math.sin(x), 0, 2 * Math.PI],
  ['y = x^1.5, [0, 2]', (x) => x ** 1.5, (x) => 1.5 * Math.sqrt(x), 0, 2],
];
const S = Float64Array.from({ length: 4000 }, (_, i) => ((i * 0.6180339887498949) % 1));

function queryUs(path: ReturnType<typeof arcLengthPathNow>): () => number {
  const out = [0, 0];
  for (let i = 0; i < 200; i++) path.pointAt(S[i]!, out);
  return () => {
    const t0 = performance.now();
    let sum = 0;
    for (let i = 0; i < S.length; i++) sum += path.pointAt(S[i]!, out)[0]!;
    consume(sum);
    return ((performance.now() - t0) * 1000) / S.length;
  };
}

export interface GraphRow {
  curve: string; segments: number; buildWithMs: number; buildWithoutMs: number; buildRatio: number;
  queryWithUs: number; queryWithoutUs: number; queryRatio: number; lengthError: number;
}

export function measureGraph(): { rows: GraphRow[]; baseRows: { curve: string; segments: number; baseMs: number; nowMs: number }[]; common: string[]; loadStart: string; loadEnd: string } {
  const loadStart = load();
  const rows: GraphRow[] = [];
  for (const [name, f, df, x0, x1] of CASES) {
    for (const n of [16, 64, 200]) {
      collect();
      const build = (d: boolean) => () => { consume(now.arcLengthPath(now.graph(f, x0, x1, n, d ? { derivative: df } : {})).length); };
      for (const d of [true, false]) timePerCall(build(d), 5);
      const [withB, withoutB] = interleaved([true, false].map((d) => () => timePerCall(build(d), 20, 2)), ROUNDS);
      const pw = now.arcLengthPath(now.graph(f, x0, x1, n, { derivative: df }));
      const pn = now.arcLengthPath(now.graph(f, x0, x1, n));
      const [withQ, withoutQ] = interleaved([queryUs(pw), queryUs(pn)], ROUNDS);
      const row: GraphRow = {
        curve: name, segments: n, buildWithMs: median(withB!), buildWithoutMs: median(withoutB!), buildRatio: 0,
        queryWithUs: median(withQ!), queryWithoutUs: median(withoutQ!), queryRatio: 0,
        lengthError: Math.abs(pn.length - pw.length) / pw.length,
      };
      row.buildRatio = row.buildWithoutMs / row.buildWithMs;
      row.queryRatio = row.queryWithoutUs / row.queryWithUs;
      rows.push(row);
      process.stderr.write(`[graph] ${name} ${n}: build ×${row.buildRatio.toFixed(2)}, query ×${row.queryRatio.toFixed(2)}\n`);
    }
  }
  // The other core, 16 segments without the derivative: one build each (x^1.5 took seconds there).
  const baseRows = CASES.map(([name, f, , x0, x1]) => {
    const time = (core: Core) => { const t0 = performance.now(); consume(core.arcLengthPath(core.graph(f, x0, x1, 16)).length); return performance.now() - t0; };
    const baseMs = time(old);
    const nowMs = median([time(now), time(now), time(now)]);
    return { curve: name, segments: 16, baseMs, nowMs };
  });
  // The common case on both cores: a 1,000-keyframe Catmull-Rom, exact build and queries, interleaved.
  const keys = randomKeyframes(1000, 0xc0de);
  const common: string[] = [];
  const builds = interleaved([now, old].map((core) => () => timePerCall(() => { consume(core.arcLengthPath(core.catmullRom(keys)).length); }, 40, 2)), ROUNDS);
  const queries = interleaved([now, old].map((core) => queryUs(core.arcLengthPath(core.catmullRom(keys)) as ReturnType<typeof arcLengthPathNow>)), ROUNDS);
  common.push(`exact build, 1,000 random keyframes: ${fmt(median(builds[0]!))} ms here, ${fmt(median(builds[1]!))} ms on the base core (×${(median(builds[0]!) / median(builds[1]!)).toFixed(2)})`);
  common.push(`exact pointAt, random s: ${fmt(median(queries[0]!))} µs here, ${fmt(median(queries[1]!))} µs on the base core (×${(median(queries[0]!) / median(queries[1]!)).toFixed(2)})`);
  // A custom curve without secondDerivative (cos with f′ given, as a plain object): the core differentiates
  // its derivative for curvature, frames and closestPoint's Newton steps. Against the graph that has one.
  const g = now.graph(Math.cos, 0, 2 * Math.PI, 64, { derivative: (x) => -Math.sin(x) });
  const custom: Curve = { dimension: 2, segmentCount: 64, closed: false, point: g.point.bind(g), derivative: g.derivative.bind(g), segmentsAffectedBy: g.segmentsAffectedBy.bind(g) };
  const tasks = [g, custom].map((c) => {
    const path = now.arcLengthPath(c);
    return [
      () => timePerCall(() => { consume(now.arcLengthPath(c).length); }, 20, 2),
      () => timePerCall(() => { for (let i = 0; i < 50; i++) consume(closestPoint(path, [i * 0.125, 0.3]).s); }, 20, 2) / 50,
      () => timePerCall(() => { consume(frames(path, 200).length); }, 20, 2),
    ];
  });
  const t = interleaved([...tasks[0]!, ...tasks[1]!], ROUNDS).map(median);
  const names = ['build', 'closestPoint', 'frames(200)'];
  common.push(`a custom curve without secondDerivative (cos, 64 segments, f′ given) against the graph that has one: ${names.map((n, i) => `${n} ×${(t[3 + i]! / t[i]!).toFixed(2)}`).join(', ')}`);
  return { rows, baseRows, common, loadStart, loadEnd: load() };
}

export function graphMarkdown(r: ReturnType<typeof measureGraph>, baseName: string): string {
  const lines = [
    '## graph() without its derivative',
    '',
    `The exact method on y = f(x) when only f is given (a finite difference, good to about 1e-11 of the speed), against the same curve with f′ given, in one process; medians of ${ROUNDS} interleaved samples. Load average ${r.loadStart} before, ${r.loadEnd} after. Targets: build and exact pointAt without f′ at most 5× with it, length within 1e-10.`,
    '',
    '| curve | segments | build with f′ (ms) | without (ms) | × | exact pointAt with f′ (µs) | without (µs) | × | length difference |',
    '|---|--:|--:|--:|--:|--:|--:|--:|--:|',
    ...r.rows.map((x) => `| ${x.curve} | ${x.segments} | ${fmt(x.buildWithMs)} | ${fmt(x.buildWithoutMs)} | ${x.buildRatio.toFixed(2)} | ${fmt(x.queryWithUs)} | ${fmt(x.queryWithoutUs)} | ${x.queryRatio.toFixed(2)} | ${x.lengthError.toExponential(1)} |`),
    '',
    `Against the core of ${baseName}, in the same process: build without f′ at 16 segments, ${r.baseRows.map((b) => `${b.curve} ${fmt(b.baseMs)} ms there, ${fmt(b.nowMs)} ms here`).join('; ')} (64 and 200 segments took 30 s to minutes a build there). ${r.common.join('; ')}.`,
    '',
  ];
  return lines.join('\n');
}

if (process.env.BENCH_GRAPH_MAIN === '1') {
  const r = measureGraph();
  process.stdout.write(graphMarkdown(r, process.env.BENCH_BASE_NAME ?? 'the base commit'));
  if (process.env.BENCH_GRAPH_JSON) (await import('node:fs')).writeFileSync(process.env.BENCH_GRAPH_JSON, `${JSON.stringify(r, null, 1)}\n`);
}
