#!/usr/bin/env node
// npm run bench:app (issue 17): what the app costs a person, in the built app in Chromium (the system one, as
// the end-to-end tests use), 1440×900. For documents of 200, 1,000 and 2,000 keyframes (a smooth random walk,
// 16 samples per segment, exact) and the lecture's 5, and for every profile: an import of the document as a
// JSON file until it is on screen; a scripted drag of the middle keyframe (60 frames, one move a frame,
// through the app's test door: dragBegin, dragMove, dragCommit), with the gaps between animation frames a
// person sees (median, 95th percentile), the longest task (PerformanceObserver 'longtask') and the app's own
// render per frame; then a click on the freshly edited curve until its arc length is on screen. BENCH_RUNS
// runs (default 3), each a fresh page; figures are medians over the runs. Writes the section "The app while
// editing" into BENCHMARKS.md (BENCH_APP_WRITE=0: print only), with the load average before and after. Not a
// test and not in CI: timings on a shared 2-core machine. BENCH_SIZES and BENCH_PROFILES (comma-separated) pick rows.
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';

const port = Number(process.env.BENCH_APP_PORT ?? 4399);
const RUNS = Number(process.env.BENCH_RUNS ?? 3);
const browsers = ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser'];
const executablePath = process.env.PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH ?? browsers.find((p) => existsSync(p));
const PROFILES = process.env.BENCH_PROFILES ? process.env.BENCH_PROFILES.split(',') : ['uniform', 'parabolicEase', 'sineEase', 'custom', 'keyframeTiming', 'constantSpeed', 'curvatureLimited'];
const SIZES = process.env.BENCH_SIZES ? process.env.BENCH_SIZES.split(',').map(Number) : [5, 200, 1000, 2000];
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const commit = execFileSync('git', ['rev-parse', '--short', 'HEAD']).toString().trim();

execFileSync('npx', ['vite', 'build'], { stdio: 'ignore' });
const server = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort'], { stdio: 'ignore', detached: true });
await new Promise((r) => setTimeout(r, 2500));
const browser = await chromium.launch({ ...(executablePath ? { executablePath } : {}), args: ['--no-sandbox', '--disable-gpu'] });
const loadStart = load(), started = new Date().toISOString();
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s.length ? s[Math.floor((s.length - 1) / 2)] : NaN; };
const quantile = (a, f) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(s.length * f))]; };

/** One document: the walk of n keyframes (the lecture's own curve for 5) with the given profile, as a JSON file. */
async function documentOf(page, n, kind) {
  return page.evaluate(([count, kind]) => {
    const s = window.__arcpace.state();
    let keys = s.doc.keyframes;
    if (count > 5) {
      let x = 0, y = 0, a = 0, seed = 7;
      const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
      keys = [];
      for (let i = 0; i < count; i++) { a += (rnd() - 0.5) * 1.2; x += 10 * Math.cos(a); y += 10 * Math.sin(a); keys.push([x, y]); }
    }
    const xs = keys.map((k) => k[0]), ys = keys.map((k) => k[1]);
    const view = { xmin: Math.min(...xs) - 1, xmax: Math.max(...xs) + 1, ymin: Math.min(...ys) - 1, ymax: Math.max(...ys) + 1 };
    const scale = count > 5 ? 1000 : 5;
    const profile = { ...s.doc.profile, kind, speed: scale / 20, maxLateral: scale / 40, maxAccel: scale / 50 };
    return JSON.stringify({ ...s.doc, keyframes: keys, tangents: keys.map(() => [1, 0]), curve: { ...s.doc.curve, type: 'catmullRom' }, samplesPerSegment: count > 5 ? 16 : 4, method: 'exact', profile, view });
  }, [n, kind]);
}

async function one(n, kind) {
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.waitForFunction(() => !!window.__arcpace);
  const json = await documentOf(page, n, kind);
  // Import: from the file input's change to the first frame that shows the document.
  await page.evaluate(() => {
    window.__bench = {};
    document.getElementById('import-json').addEventListener('change', () => { window.__bench.picked = performance.now(); }, { capture: true, once: true });
  });
  await page.setInputFiles('#import-json', { name: 'walk.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  const imported = await page.evaluate((count) => new Promise((done) => {
    const check = () => {
      const vm = window.__arcpace.vm();
      if (vm && vm.doc.keyframes.length === count) requestAnimationFrame(() => done(performance.now() - window.__bench.picked));
      else requestAnimationFrame(check);
    };
    check();
  }), n);
  const r = await page.evaluate(async () => {
    const h = window.__arcpace;
    const frame = () => new Promise((done) => requestAnimationFrame(() => done()));
    for (let i = 0; i < 10; i++) await frame();
    const longest = { ms: 0 };
    const observer = new PerformanceObserver((list) => { for (const e of list.getEntries()) longest.ms = Math.max(longest.ms, e.duration); });
    observer.observe({ type: 'longtask' });
    // (steps of 1/300 of the view's width: the keyframe stays on the canvas)
    const doc = h.state().doc, keys = doc.keyframes, k = keys.length >> 1, p = keys[k], step = (doc.view.xmax - doc.view.xmin) / 300;
    h.frames.length = 0;
    h.dispatch({ type: 'dragBegin', target: `key ${k}` });
    const gaps = [];
    let last = performance.now();
    for (let i = 0; i < 60; i++) {
      h.dispatch({ type: 'dragMove', edit: { type: 'moveKeyframe', index: k, point: [p[0] + i * step, p[1] + i * step * 0.66] } });
      await frame();
      const now = performance.now();
      gaps.push(now - last);
      last = now;
    }
    h.dispatch({ type: 'dragCommit' });
    await frame();
    await new Promise((done) => setTimeout(done, 50));
    observer.disconnect();
    // The point to click: a sample in the middle of a segment (t = 0.5, away from the keyframes' handles),
    // a third of the way along, on screen.
    const vm = h.vm(), t = vm.table.table;
    let row = Math.floor(t.rows / 3);
    while (row < t.rows - 1 && t.t[row] !== 0.5) row++;
    const [x, y] = vm.frame.toScreen(t.samples[2 * row], t.samples[2 * row + 1]);
    const box = document.getElementById('curve').getBoundingClientRect();
    return { gaps, renders: h.frames.map((f) => f.ms), longest: longest.ms, click: [box.x + x, box.y + y + 1] };
  });
  // Click-to-read on the freshly edited curve: from the pointer's press to the frame that shows the pick.
  await page.evaluate(() => {
    const picked = window.__arcpace.state().session.picked;
    window.__bench.before = picked;
    window.__bench.down = null;
    document.addEventListener('pointerdown', () => { window.__bench.down = performance.now(); }, { capture: true, once: true });
  });
  if (process.env.BENCH_DEBUG) console.error('click', r.click, await page.evaluate(([x, y]) => { const e = document.elementFromPoint(x, y); return `${e?.tagName}#${e?.id}.${e?.className}`; }, r.click));
  await page.mouse.click(r.click[0], r.click[1]);
  if (process.env.BENCH_DEBUG) console.error('after', await page.evaluate(() => JSON.stringify({ picked: window.__arcpace.state().session.picked, lookup: window.__arcpace.state().doc.lookup, down: window.__bench.down })));
  const read = await page.evaluate(() => new Promise((done) => {
    const since = performance.now();
    const check = () => {
      const vm = window.__arcpace.vm();
      if (vm && vm.lookup.picked && window.__bench.down !== null) requestAnimationFrame(() => done(performance.now() - window.__bench.down));
      else if (performance.now() - since > 10000) done(NaN);
      else requestAnimationFrame(check);
    };
    check();
  }));
  await page.close();
  return { imported, gapMedian: median(r.gaps), gapP95: quantile(r.gaps, 0.95), longest: r.longest, render: median(r.renders), renderP95: quantile(r.renders, 0.95), read };
}

const rows = [];
try {
  for (const n of SIZES) {
    for (const kind of PROFILES) {
      const runs = [];
      for (let i = 0; i < RUNS; i++) runs.push(await one(n, kind));
      const m = (key) => median(runs.map((x) => x[key]));
      const range = (key) => `${Math.min(...runs.map((x) => x[key])).toFixed(1)}–${Math.max(...runs.map((x) => x[key])).toFixed(1)}`;
      const row = { n, kind, gapMedian: m('gapMedian'), gapP95: m('gapP95'), gapRange: range('gapMedian'), longest: m('longest'), render: m('render'), renderP95: m('renderP95'), read: m('read'), imported: m('imported') };
      rows.push(row);
      console.error(`${String(n).padStart(5)} keyframes, ${kind.padEnd(16)} frames ${row.gapMedian.toFixed(1)} / ${row.gapP95.toFixed(1)} ms, longest task ${row.longest.toFixed(0)} ms, render ${row.render.toFixed(1)} ms, click-to-read ${row.read.toFixed(0)} ms, import ${row.imported.toFixed(0)} ms`);
    }
  }
} finally {
  await browser.close();
  process.kill(-server.pid);
}
const loadEnd = load();
const f = (x) => (Number.isFinite(x) ? (x >= 100 ? x.toFixed(0) : x.toFixed(1)) : '—');
const mark = (x, limit) => (x <= limit ? f(x) : `**${f(x)}**`);
// (the browser reports tasks of 50 ms or more only)
const task = (x) => (x > 0 ? mark(x, 50) : '< 50');
const lines = [
  '## The app while editing (issue 17)',
  '',
  `Output of \`npm run bench:app\` (bench/app.mjs): the built app in Chromium ${execFileSync(executablePath ?? 'chromium', ['--version']).toString().trim().replace(/^Chromium /, '')} (headless, software rendering, as on the machines here), 1440×900, ${RUNS} runs a row, each a fresh page; medians over the runs (the range of the frame-gap medians in brackets). Commit ${commit}, ${started}. Load average (1, 5, 15 min) ${loadStart} before, ${loadEnd} after, on the 2-core machine. Documents: a smooth random walk of N keyframes (the lecture's own 5 for N = 5), catmullRom, exact, 16 samples per segment (4 for the lecture's), imported as a JSON file. A scripted drag moves the middle keyframe once a frame for 60 frames; frames are the gaps between animation frames (median / 95th percentile), the longest task is the longest the browser reported during the drag, render is the app's own work a frame (derive, view model, every view). Click-to-read: a click on the curve just edited until its arc length is on screen. Bold: over the issue's targets (frames 17.5 / 34 ms, longest task 50 ms, click-to-read 100 ms, import 500 ms).`,
  '',
  '| keyframes | profile | frames, median / p95 (ms) | longest task (ms) | render, median / p95 (ms) | click-to-read (ms) | import until on screen (ms) |',
  '|--:|---|--:|--:|--:|--:|--:|',
  ...rows.map((r) => `| ${r.n.toLocaleString('en-US')} | ${r.kind} | ${mark(r.gapMedian, 17.5)} (${r.gapRange}) / ${mark(r.gapP95, 34)} | ${task(r.longest)} | ${f(r.render)} / ${f(r.renderP95)} | ${mark(r.read, 100)} | ${mark(r.imported, 500)} |`),
  '',
];
const section = lines.join('\n');
process.stdout.write(`${section}\n`);
if (process.env.BENCH_APP_WRITE !== '0') {
  const file = new URL('../BENCHMARKS.md', import.meta.url);
  const text = readFileSync(file, 'utf8');
  const at = text.indexOf('## The app while editing');
  const next = at >= 0 ? text.indexOf('\n## ', at + 1) : -1;
  const updated = at < 0 ? `${text.trimEnd()}\n\n${section}` : `${text.slice(0, at)}${section}${next >= 0 ? text.slice(next) : ''}`;
  writeFileSync(file, updated.endsWith('\n') ? updated : `${updated}\n`);
}
