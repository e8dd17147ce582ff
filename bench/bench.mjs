#!/usr/bin/env node
// npm run bench: bundles bench/run.ts with esbuild (Node 20 does not run TypeScript) into
// node_modules/.cache/arcpace-bench/, with 'arcpace' resolved to src/core through tsconfig.json's paths and
// three / curve-interpolator left as the published packages, then runs it BENCH_RUNS times (default 3), each
// run in a fresh Node process, and writes one report from all of them (median of the runs, and their spread).
//
// Memory: the runs use the allocator as users get it, glibc malloc's defaults. A page that is mapped fresh for
// a large typed array and unmapped when it is freed costs a page fault on the next build, and that is part of
// what a build costs in an app. BENCH_MALLOC=tuned runs with MALLOC_MMAP_THRESHOLD_ / MALLOC_TRIM_THRESHOLD_
// raised (freed blocks kept and reused) instead; its report says so in its title and on every page, and is
// written to BENCHMARKS-tuned.md / .json, never over the default report.
import { spawnSync } from 'node:child_process';
import { appendFileSync, mkdirSync, rmSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { bundle, root } from './bundle.mjs';
import { runGraphBench } from './graph.mjs';
import { runLiveBench } from './live.mjs';

const outfile = await bundle('run');
const outdir = path.dirname(outfile);

const tuned = process.env.BENCH_MALLOC === 'tuned';
const runs = Math.max(1, Number(process.env.BENCH_RUNS ?? 3));
const env = { ...process.env };
delete env.MALLOC_MMAP_THRESHOLD_;
delete env.MALLOC_TRIM_THRESHOLD_;
if (tuned) {
  env.MALLOC_MMAP_THRESHOLD_ = String(256 * 2 ** 20);
  env.MALLOC_TRIM_THRESHOLD_ = String(512 * 2 ** 20);
}
const runDir = path.join(outdir, 'runs');
rmSync(runDir, { recursive: true, force: true });
mkdirSync(runDir, { recursive: true });
const files = [];
for (let i = 0; i < runs; i++) {
  const file = path.join(runDir, `run-${i + 1}.json`);
  process.stderr.write(`[bench] run ${i + 1} of ${runs}${tuned ? ' (tuned allocator)' : ''}\n`);
  const child = spawnSync(process.execPath, [outfile], {
    cwd: root, stdio: 'inherit',
    env: { ...env, BENCH_PART: 'measure', BENCH_RUN: String(i + 1), BENCH_JSON: file, BENCH_ACCURACY: i === 0 ? '1' : '0' },
  });
  if (child.status !== 0) process.exit(child.status ?? 1);
  files.push(file);
}
process.env.BENCH_PART = 'report';
process.env.BENCH_RUN_FILES = JSON.stringify(files);
process.env.BENCH_TUNED = tuned ? '1' : '0';
process.chdir(root);
await import(pathToFileURL(outfile).href);

// graph() with and without its derivative, against the previous commit's core in one process (bench/graph.mjs),
// appended to the report as its own section.
if (!tuned) {
  process.stderr.write('[bench] graph() with and without its derivative\n');
  const out = process.env.BENCH_OUT ?? root;
  const section = await runGraphBench(path.join(out, 'BENCHMARKS-graph.json'));
  appendFileSync(path.join(out, 'BENCHMARKS.md'), `\n${section}`);
  process.stdout.write(section);
  // What an editor asks after a drag (issue 16), beside the same base core.
  process.stderr.write('[bench] live editing: closestPoint, plans, withKeyframe, drags\n');
  const live = await runLiveBench(path.join(out, 'BENCHMARKS-live.json'));
  appendFileSync(path.join(out, 'BENCHMARKS.md'), `\n${live}`);
  process.stdout.write(live);
}
