#!/usr/bin/env node
// node bench/side-by-side.mjs: today's built core (dist/, from npm run build) beside another commit's, both
// imported in one process, on Catmull-Rom curves A (the lecture's), B (100), C (1,000) and D (10,000 random
// keyframes), lerp, spline and exact: build, random-s pointAt, one keyframe drag (updateArcLengthPath), the
// index's payload bytes, the length, and the largest distance of pointAt from the base core's exact path.
// Medians of 5 rounds, the two cores interleaved in each. The base: BASE_DIST, the dist/ of a worktree, e.g.
//   git worktree add /tmp/base <commit> && ln -s "$PWD/node_modules" /tmp/base/ && (cd /tmp/base && npm run build)
//   BASE_DIST=/tmp/base/dist node bench/side-by-side.mjs
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const here = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', 'dist');
const baseDir = process.env.BASE_DIST;
if (!baseDir) { console.error('Set BASE_DIST to the dist/ of the commit to compare with.'); process.exit(2); }
const load = async (dir) => ({
  core: await import(pathToFileURL(path.join(dir, 'index.js')).href),
  // (pathBytes came with the compact index; older cores have none)
  bytes: (await import(pathToFileURL(path.join(dir, 'arclength', 'path.js')).href)).pathBytes ?? (() => NaN),
});
const cores = { base: await load(path.resolve(baseDir)), now: await load(here) };
let seed = 7;
const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
const keys = (n) => Array.from({ length: n }, () => [rnd() * 1000, rnd() * 1000]);
const curves = { A: [[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]], B: keys(100), C: keys(1000), D: keys(10000) };
const S = Float64Array.from({ length: 200000 }, () => rnd());
const med = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const time = (f, ms = 30) => { let n = 0; const t0 = performance.now(); do { f(); n++; } while (performance.now() - t0 < ms); return (performance.now() - t0) / n; };
const ratio = (a, b) => `×${(med(a) / med(b)).toFixed(2)}`;

for (const [name, k] of Object.entries(curves)) {
  const ref = cores.base.core.arcLengthPath(cores.base.core.catmullRom(k), { method: 'exact' });
  for (const method of ['lerp', 'spline', 'exact']) {
    const row = {};
    for (let round = 0; round < 5; round++) {
      for (const which of round % 2 ? ['now', 'base'] : ['base', 'now']) {
        const { core: c, bytes } = cores[which];
        const r = (row[which] ??= { build: [], query: [], drag: [] });
        r.build.push(time(() => c.arcLengthPath(c.catmullRom(k), { method })));
        const p = c.arcLengthPath(c.catmullRom(k), { method });
        const o = [0, 0];
        const t0 = performance.now();
        for (let i = 0; i < S.length; i++) p.pointAt(S[i], o);
        r.query.push(((performance.now() - t0) * 1e6) / S.length);
        const mid = k.length >> 1, moved = k.map((q) => q.slice());
        moved[mid][1] += 1;
        const mc = c.catmullRom(moved), [first, last] = mc.segmentsAffectedBy(mid);
        r.drag.push(time(() => c.updateArcLengthPath(p, mc, first, last), 10));
        r.length = p.length;
        r.bytes = bytes(p);
        let worst = 0;
        const b = [0, 0];
        for (let i = 0; i < 2000; i++) { p.pointAt(S[i], o); ref.pointAt(S[i], b); worst = Math.max(worst, Math.hypot(o[0] - b[0], o[1] - b[1])); }
        r.error = worst / ref.length;
      }
    }
    const n = row.now, b = row.base;
    console.log(`${name} ${method.padEnd(6)} build ${med(n.build).toFixed(3)} / ${med(b.build).toFixed(3)} ms ${ratio(n.build, b.build)} | pointAt ${med(n.query).toFixed(0)} / ${med(b.query).toFixed(0)} ns ${ratio(n.query, b.query)} | drag ${(med(n.drag) * 1000).toFixed(1)} / ${(med(b.drag) * 1000).toFixed(1)} µs ${ratio(n.drag, b.drag)} | bytes ${n.bytes} / ${b.bytes} | length Δ ${Math.abs(n.length - b.length).toExponential(1)} | error ${n.error.toExponential(1)} / ${b.error.toExponential(1)}`);
  }
}
