#!/usr/bin/env node
// node bench/graph.mjs: graph() with and without its derivative (bench/graph.ts), beside the core of the commit
// BENCH_BASE (default HEAD~1), which is taken from git into node_modules/.cache/arcpace-base/<commit> and
// bundled into the same process as 'arcpace-base'. Prints a Markdown section; npm run bench appends it to
// BENCHMARKS.md. Runs with the allocator's defaults.
import { baseCore, bundle, runSection } from './bundle.mjs';

export async function runGraphBench(json) {
  const { commit, index } = baseCore(process.env.BENCH_BASE ?? 'HEAD~1');
  const outfile = await bundle('graph', { 'arcpace-base': index });
  return runSection(outfile, { BENCH_GRAPH_MAIN: '1', BENCH_BASE_NAME: `commit ${commit}`, ...(json ? { BENCH_GRAPH_JSON: json } : {}) });
}

if (import.meta.url === `file://${process.argv[1]}`) process.stdout.write(await runGraphBench());
