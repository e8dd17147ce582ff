#!/usr/bin/env node
// node bench/live.mjs: what an editor asks after a drag (bench/live.ts), beside the core of the commit
// BENCH_BASE (default HEAD~1) in the same process as 'arcpace-base'. Prints a Markdown section; npm run bench
// appends it to BENCHMARKS.md. Runs with the allocator's defaults.
import { baseCore, bundle, runSection } from './bundle.mjs';

export async function runLiveBench(json) {
  const { commit, index } = baseCore(process.env.BENCH_BASE ?? 'HEAD~1');
  const outfile = await bundle('live', { 'arcpace-base': index });
  return runSection(outfile, { BENCH_LIVE_MAIN: '1', BENCH_BASE_NAME: `commit ${commit}`, ...(json ? { BENCH_LIVE_JSON: json } : {}) });
}

if (import.meta.url === `file://${process.argv[1]}`) process.stdout.write(await runLiveBench());
