#!/usr/bin/env node
// node bench/app-frames.mjs: what a keyframe drag costs in the built app (issue 17). Builds it (vite build),
// serves it (vite preview on BENCH_APP_PORT, default 4399), opens it in Chromium (the system one, as the
// end-to-end tests do) at 1440×900, loads a smooth random walk of N keyframes (200, 1,000, 2,000; 16 samples
// per segment, exact), and drags the middle keyframe through 60 frames through the app's test door
// (dragBegin, one dragMove a frame, dragCommit). Prints, per size and profile, the app's own render time per
// frame (derive, view model, every view: the renderer's frame report) and the gaps between animation frames
// as a person sees them (render and the browser's style, layout and paint), median and 95th percentile.
// Not part of npm run bench (it needs a browser); the machine's load average is printed with it.
import { spawn, execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';

const port = Number(process.env.BENCH_APP_PORT ?? 4399);
const browsers = ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser'];
const executablePath = process.env.PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH ?? browsers.find((p) => existsSync(p));
execFileSync('npx', ['vite', 'build'], { stdio: 'ignore' });
const server = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort'], { stdio: 'ignore', detached: true });
await new Promise((r) => setTimeout(r, 2500));
const browser = await chromium.launch({ ...(executablePath ? { executablePath } : {}), args: ['--no-sandbox', '--disable-gpu'] });
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
console.log(`load ${load()}`);
try {
  for (const n of [200, 1000, 2000]) {
    for (const profile of ['uniform', 'curvatureLimited']) {
      const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
      await page.goto(`http://127.0.0.1:${port}/`);
      await page.waitForFunction(() => !!window.__arcpace);
      const r = await page.evaluate(async ([count, kind]) => {
        const h = window.__arcpace, s = h.state();
        let x = 0, y = 0, a = 0, seed = 7;
        const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
        const keys = [];
        for (let i = 0; i < count; i++) { a += (rnd() - 0.5) * 1.2; x += 10 * Math.cos(a); y += 10 * Math.sin(a); keys.push([x, y]); }
        const frame = () => new Promise((done) => requestAnimationFrame(() => done()));
        const t0 = performance.now();
        h.dispatch({ type: 'load', doc: { ...s.doc, keyframes: keys, tangents: keys.map(() => [1, 0]), curve: { ...s.doc.curve, type: 'catmullRom' }, samplesPerSegment: 16, method: 'exact', profile: { ...s.doc.profile, kind } } });
        await frame(); await frame();
        const shown = performance.now() - t0;
        h.dispatch({ type: 'fit' });
        for (let i = 0; i < 10; i++) await frame();
        const k = count >> 1, p = h.state().doc.keyframes[k];
        h.frames.length = 0;
        h.dispatch({ type: 'dragBegin', target: `Keyframe p${k}` });
        const gaps = [];
        let last = performance.now();
        for (let i = 0; i < 60; i++) {
          h.dispatch({ type: 'dragMove', edit: { type: 'moveKeyframe', index: k, point: [p[0] + i * 0.3, p[1] + i * 0.2] } });
          await frame();
          const now = performance.now();
          gaps.push(now - last);
          last = now;
        }
        h.dispatch({ type: 'dragCommit' });
        return { shown, gaps, renders: h.frames.map((f) => f.ms) };
      }, [n, profile]);
      const q = (a, f) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(a.length * f))];
      console.log(`${String(n).padStart(5)} keyframes, ${profile.padEnd(16)} load to screen ${r.shown.toFixed(0)} ms | render ${q(r.renders, 0.5).toFixed(1)} / ${q(r.renders, 0.95).toFixed(1)} ms | frames ${q(r.gaps, 0.5).toFixed(1)} / ${q(r.gaps, 0.95).toFixed(1)} ms (median / p95)`);
      await page.close();
    }
  }
} finally {
  await browser.close();
  process.kill(-server.pid);
}
console.log(`load ${load()}`);
