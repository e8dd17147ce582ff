#!/usr/bin/env node
// node bench/graph.mjs: graph() with and without its derivative (bench/graph.ts), beside the core of the commit
// BENCH_BASE (default HEAD~1), which is taken from git into node_modules/.cache/arcpace-base/<commit> and
// bundled into the same process as 'arcpace-base'. Prints a Markdown section; npm run bench appends it to
// BENCHMARKS.md. Runs with the allocator's defaults.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import { bundle, root } from './bundle.mjs';

export async function runGraphBench(json) {
  const rev = process.env.BENCH_BASE ?? 'HEAD~1';
  const commit = execFileSync('git', ['rev-parse', '--short', rev], { cwd: root, encoding: 'utf8' }).trim();
  const dir = path.join(root, 'node_modules', '.cache', 'arcpace-base', commit);
  if (!existsSync(path.join(dir, 'src', 'core', 'index.ts'))) {
    mkdirSync(dir, { recursive: true });
    const tar = execFileSync('git', ['archive', commit, 'src/core'], { cwd: root, maxBuffer: 1 << 28 });
    execFileSync('tar', ['-x', '-C', dir], { input: tar });
  }
  const outfile = await bundle('graph', { 'arcpace-base': path.join(dir, 'src', 'core', 'index.ts') });
  const env = { ...process.env, BENCH_GRAPH_MAIN: '1', BENCH_BASE_NAME: `commit ${commit}`, ...(json ? { BENCH_GRAPH_JSON: json } : {}) };
  delete env.MALLOC_MMAP_THRESHOLD_;
  delete env.MALLOC_TRIM_THRESHOLD_;
  const child = spawnSync(process.execPath, [outfile], { cwd: root, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (child.status !== 0) throw new Error(`bench/graph.ts exited with ${child.status}`);
  return child.stdout;
}

if (import.meta.url === `file://${process.argv[1]}`) process.stdout.write(await runGraphBench());
