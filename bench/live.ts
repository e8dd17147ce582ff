/**
 * What an editor asks after a drag (issue 16), measured: run by bench/live.mjs, and by npm run bench after the
 * main report, whose BENCHMARKS.md gets this section. One process, the allocator's defaults; every figure is
 * the median of BENCH_ROUNDS (default 3) samples on fresh curves (nothing cached from the sample before),
 * taken as a ratio of building the same curve's exact path, arcLengthPath(catmullRom(keys)), timed beside it.
 * The core of another commit (BENCH_BASE, default HEAD~1) runs in the same process as 'arcpace-base', on the
 * sizes it can do in seconds. Every function is warmed up on a small curve first (a long session is warm).
 *
 * Curves: `random` (keyframes uniform in a 1000 × 1000 box: long segments that cross each other), `walk` (a
 * smooth random walk, steps of 10), `spiral` (an opening spiral: strands side by side).
 */
import { loadavg } from 'node:os';
import * as now from 'arcpace';
import * as baseCore from 'arcpace-base';
import { mulberry32, randomKeyframes } from './curves.js';
import { collect, consume, median } from './timing.js';

type Core = typeof now;
const base = baseCore as unknown as Core;
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const ms = (f: () => void) => { const t0 = performance.now(); f(); return performance.now() - t0; };
const fmt = (x: number) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x >= 1 ? x.toFixed(2) : x.toPrecision(2));

export function walk(n: number, seed: number): number[][] {
  const next = mulberry32(seed);
  const out: number[][] = [];
  let x = 0, y = 0, a = 0;
  for (let i = 0; i < n; i++) {
    a += (next() - 0.5) * 1.2;
    x += 10 * Math.cos(a);
    y += 10 * Math.sin(a);
    out.push([x, y]);
  }
  return out;
}
export function spiral(n: number): number[][] {
  return Array.from({ length: n }, (_, i) => { const a = i * 0.2, r = 1 + i * 0.05; return [r * Math.cos(a), r * Math.sin(a)]; });
}
export const SHAPES: Record<string, (n: number) => number[][]> = {
  random: (n) => randomKeyframes(n, 0xc1000 + n),
  walk: (n) => walk(n, 0x3a1c + n),
  spiral,
};
const LIMITS = { maxSpeed: 20, maxLateralAcceleration: 5, maxAcceleration: 4 };

export interface LiveRow { figure: string; keys: number; curve: string; nowMs: number; baseMs: number | null; buildMs: number; ratio: number; baseRatio: number | null; target: string }

/** Medians of ROUNDS samples of f(core, keys) next to the exact build of the same keys, now and (if asked) on the base core. */
function measure(figure: string, curve: string, keys: number[][], target: string, f: (c: Core, keys: number[][]) => number, withBase: boolean): LiveRow {
  const nowT: number[] = [], baseT: number[] = [], build: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    collect();
    build.push(ms(() => { consume(now.arcLengthPath(now.catmullRom(keys)).length); }));
    nowT.push(f(now, keys));
    if (withBase) baseT.push(f(base, keys));
  }
  const b = median(build), n = median(nowT), o = withBase ? median(baseT) : null;
  const row: LiveRow = { figure, keys: keys.length, curve, nowMs: n, baseMs: o, buildMs: b, ratio: n / b, baseRatio: o === null ? null : o / b, target };
  process.stderr.write(`[live] ${figure} ${curve} ${keys.length}: ${fmt(n)} ms (×${row.ratio.toFixed(3)} of the build${o === null ? '' : `; base ${fmt(o)} ms`})\n`);
  return row;
}

/** The first closestPoint on a fresh curve (its index is built then). */
const firstQuery = (c: Core, keys: number[][]) => {
  const p = c.arcLengthPath(c.catmullRom(keys));
  return ms(() => { consume(c.closestPoint(p, keys[keys.length >> 1]!).s); });
};
/** The first closestPoint after a drag: a path with an index, updateArcLengthPath'd for one moved keyframe. */
const afterDrag = (c: Core, keys: number[][]) => {
  const moved = keys.map((p) => p.slice());
  let p = c.arcLengthPath(c.catmullRom(moved));
  consume(c.closestPoint(p, [0, 0]).s);
  const k = keys.length >> 1;
  moved[k]![0]! += 3;
  const curve = c.catmullRom(moved), [a, b] = curve.segmentsAffectedBy(k);
  p = c.updateArcLengthPath(p, curve, a, b);
  return ms(() => { consume(c.closestPoint(p, moved[k]!).s); });
};
const planOf = (c: Core, keys: number[][]) => {
  const p = c.arcLengthPath(c.catmullRom(keys));
  return ms(() => { consume(c.curvatureLimited(p, LIMITS).duration); });
};

/**
 * A plan after a drag step (updateCurvatureLimited from the plan before it, on the path updateArcLengthPath
 * made): the median of 5 steps, after 5 that warm it up, each moving the middle keyframe by a little.
 */
const planAfterDrag = (c: Core, keys: number[][]) => {
  const moved = keys.map((p) => p.slice());
  let curve = c.catmullRom(moved), p = c.arcLengthPath(curve);
  let plan = c.curvatureLimited(p, LIMITS);
  const k = moved.length >> 1, times: number[] = [];
  for (let i = 0; i < 10; i++) {
    moved[k]![0]! += 0.3; moved[k]![1]! -= 0.2;
    curve = curve.withKeyframe(k, moved[k]!);
    const [a, b] = curve.segmentsAffectedBy(k);
    p = c.updateArcLengthPath(p, curve, a, b);
    const before = plan;
    times.push(ms(() => { plan = c.updateCurvatureLimited(before, p); consume(plan.duration); }));
  }
  return median(times.slice(5));
};

export function measureLive(): { rows: LiveRow[]; drags: { keys: number; withKeyframeUs: number; updateUs: number; rebuildMs: number }[]; warm: { nowUs: number; baseUs: number; scanUs: number }; curve: { nowUs: number; baseCatmullRomMs: number; catmullRomMs: number }; loadStart: string; loadEnd: string } {
  const loadStart = load();
  // Warm-up, on both cores.
  for (const c of [now, base]) for (let i = 0; i < 3; i++) { firstQuery(c, SHAPES.walk!(300)); afterDrag(c, SHAPES.walk!(300)); planOf(c, SHAPES.walk!(30)); }
  const rows: LiveRow[] = [];
  for (const n of [1000, 10000]) {
    for (const name of ['random', 'walk', 'spiral']) {
      // (the base core's index took 4-5 s a first query on 10,000 random keyframes: not repeated here)
      rows.push(measure('closestPoint, first query on a new curve', name, SHAPES[name]!(n), '≤ 1×', firstQuery, n === 1000 || name !== 'random'));
    }
  }
  rows.push(measure('closestPoint, first query after a drag (updateArcLengthPath)', 'walk', SHAPES.walk!(10000), '≤ 1/20', afterDrag, true));
  for (const n of [100, 1000, 10000]) rows.push(measure('curvatureLimited (plan)', 'walk', SHAPES.walk!(n), '≤ 1×', planOf, n <= 1000));
  // (the base core has no updateCurvatureLimited when it is older than issue 16's second round)
  const baseUpdates = typeof (base as { updateCurvatureLimited?: unknown }).updateCurvatureLimited === 'function';
  for (const n of [100, 1000, 10000]) rows.push(measure('curvatureLimited after a drag (updateCurvatureLimited)', 'walk', SHAPES.walk!(n), '—', planAfterDrag, baseUpdates && n <= 1000));

  // Warm closestPoint queries on 1,000 random keyframes against scanning the path's table (16 rows a segment).
  const keys = SHAPES.random!(1000), next = mulberry32(0xc105e);
  const queries = Array.from({ length: 20000 }, () => [next() * 1200 - 100, next() * 1200 - 100]);
  const perQuery = (c: Core) => {
    const p = c.arcLengthPath(c.catmullRom(keys));
    for (const q of queries) consume(c.closestPoint(p, q).s);
    return () => { const t0 = performance.now(); for (const q of queries) consume(c.closestPoint(p, q).s); return ((performance.now() - t0) * 1000) / queries.length; };
  };
  const table = now.arcLengthPath(now.catmullRom(keys)).table, rowsN = table.rows, samples = table.samples;
  const scan = () => {
    const t0 = performance.now();
    for (const q of queries.slice(0, 2000)) {
      let best = Infinity;
      for (let r = 0; r < rowsN; r++) best = Math.min(best, (samples[2 * r]! - q[0]!) ** 2 + (samples[2 * r + 1]! - q[1]!) ** 2);
      consume(best);
    }
    return ((performance.now() - t0) * 1000) / 2000;
  };
  const qn = perQuery(now), qb = perQuery(base), wn: number[] = [], wb: number[] = [], ws: number[] = [];
  for (let r = 0; r < ROUNDS + 2; r++) { wn.push(qn()); wb.push(qb()); ws.push(scan()); }
  const warm = { nowUs: median(wn), baseUs: median(wb), scanUs: median(ws) };

  // A moved keyframe's new curve, 10,000 keyframes: withKeyframe against catmullRom of all of them.
  const k10 = SHAPES.walk!(10000);
  let c10 = now.catmullRom(k10);
  const wk: number[] = [], cr: number[] = [], crb: number[] = [];
  for (let r = 0; r < ROUNDS + 2; r++) {
    const t0 = performance.now();
    for (let i = 0; i < 200; i++) c10 = c10.withKeyframe(5000, [i, r]);
    wk.push(((performance.now() - t0) * 1000) / 200);
    cr.push(ms(() => { for (let i = 0; i < 10; i++) consume(now.catmullRom(k10).segmentCount); }) / 10);
    crb.push(ms(() => { for (let i = 0; i < 10; i++) consume(base.catmullRom(k10).segmentCount); }) / 10);
  }
  const curve = { nowUs: median(wk), catmullRomMs: median(cr), baseCatmullRomMs: median(crb) };

  // One drag step as an editor does it: withKeyframe, then updateArcLengthPath over segmentsAffectedBy.
  const drags = [1000, 10000, 100000].map((n) => {
    const ks = randomKeyframes(n, 0xd2a + n);
    let c = now.catmullRom(ks), p = now.arcLengthPath(c);
    const k = n >> 1, w: number[] = [], u: number[] = [];
    for (let r = 0; r < 200; r++) {
      const t0 = performance.now();
      c = c.withKeyframe(k, [ks[k]![0]! + (r % 2), ks[k]![1]!]);
      const t1 = performance.now();
      p = now.updateArcLengthPath(p, c, ...c.segmentsAffectedBy(k));
      const t2 = performance.now();
      if (r >= 20) { w.push((t1 - t0) * 1000); u.push((t2 - t1) * 1000); }
    }
    const rebuild = median([0, 1, 2].map(() => ms(() => { consume(now.arcLengthPath(now.catmullRom(ks)).length); })));
    return { keys: n, withKeyframeUs: median(w), updateUs: median(u), rebuildMs: rebuild };
  });
  return { rows, drags, warm, curve, loadStart, loadEnd: load() };
}

export function liveMarkdown(r: ReturnType<typeof measureLive>, baseName: string): string {
  const lines = [
    '## Live editing: what an editor asks after a drag (issue 16)',
    '',
    `Each figure against building the same curve's exact path (arcLengthPath(catmullRom(keys)), fresh curves), medians of ${ROUNDS} samples in one process, beside the core of ${baseName} where it runs in seconds. Load average ${r.loadStart} before, ${r.loadEnd} after.`,
    '',
    '| after a drag, the editor asks… | curve | keys | now (ms) | × the build | base (ms) | base × the build | target |',
    '|---|---|--:|--:|--:|--:|--:|---|',
    ...r.rows.map((x) => `| ${x.figure} | ${x.curve} | ${x.keys.toLocaleString('en')} | ${fmt(x.nowMs)} | ${x.ratio.toFixed(3)} | ${x.baseMs === null ? '—' : fmt(x.baseMs)} | ${x.baseRatio === null ? '—' : x.baseRatio.toFixed(2)} | ${x.target} |`),
    '',
    `Warm closestPoint queries, 1,000 random keyframes: ${fmt(r.warm.nowUs)} µs a query here, ${fmt(r.warm.baseUs)} µs on the base core; scanning the path's table (16 rows a segment) ${fmt(r.warm.scanUs)} µs: ${(r.warm.scanUs / r.warm.nowUs).toFixed(1)}× the scan (target ≥ 10×; the base core ${(r.warm.scanUs / r.warm.baseUs).toFixed(1)}×).`,
    '',
    `A moved keyframe's new curve, 10,000 keyframes: curve.withKeyframe ${fmt(r.curve.nowUs)} µs, catmullRom of all the keyframes ${fmt(r.curve.catmullRomMs)} ms (1/${Math.round((r.curve.catmullRomMs * 1000) / r.curve.nowUs)}; target ≤ 1/20); the base core's catmullRom ${fmt(r.curve.baseCatmullRomMs)} ms.`,
    '',
    '| one drag step, random keyframes | withKeyframe (µs) | updateArcLengthPath (µs) | rebuild from the keyframes (ms) | drag / rebuild |',
    '|--:|--:|--:|--:|--:|',
    ...r.drags.map((d) => `| ${d.keys.toLocaleString('en')} | ${fmt(d.withKeyframeUs)} | ${fmt(d.updateUs)} | ${fmt(d.rebuildMs)} | 1/${Math.round((d.rebuildMs * 1000) / (d.withKeyframeUs + d.updateUs)).toLocaleString('en')} |`),
    '',
  ];
  return lines.join('\n');
}

if (process.env.BENCH_LIVE_MAIN === '1') {
  const r = measureLive();
  process.stdout.write(liveMarkdown(r, process.env.BENCH_BASE_NAME ?? 'the base commit'));
  if (process.env.BENCH_LIVE_JSON) (await import('node:fs')).writeFileSync(process.env.BENCH_LIVE_JSON, `${JSON.stringify(r, null, 1)}\n`);
}
