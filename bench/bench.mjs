#!/usr/bin/env node
// npm run bench: bundles bench/run.ts with esbuild (Node 20 does not run TypeScript) into
// node_modules/.cache/arcpace-bench/, with 'arcpace' resolved to src/core through tsconfig.json's paths and
// three / curve-interpolator left as the published packages, then runs it in this same Node process.
//
// On Linux it first re-executes itself once with glibc's malloc told to keep freed blocks
// (MALLOC_MMAP_THRESHOLD_, MALLOC_TRIM_THRESHOLD_; glibc reads them only at start-up). A table of a
// 10 000-keyframe curve is several MB of typed arrays; by default each such block is mapped fresh and
// unmapped on free, and on a microVM every fresh page is a fault to the host, which made the same build
// take 7 or 30 ms depending on what the previous library had freed. With the blocks kept, every library's
// allocations are reused as a long-running app's would be. BENCH_MALLOC=system measures with the defaults.
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

if (process.platform === 'linux' && process.env.BENCH_MALLOC !== 'system' && !process.env.MALLOC_MMAP_THRESHOLD_) {
  const env = { ...process.env, MALLOC_MMAP_THRESHOLD_: String(256 * 2 ** 20), MALLOC_TRIM_THRESHOLD_: String(512 * 2 ** 20) };
  const child = spawnSync(process.execPath, [fileURLToPath(import.meta.url)], { stdio: 'inherit', env });
  process.exit(child.status ?? 1);
}

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const outdir = path.join(root, 'node_modules', '.cache', 'arcpace-bench');
mkdirSync(outdir, { recursive: true });
const outfile = path.join(outdir, 'run.mjs');

await build({
  entryPoints: [path.join(root, 'bench', 'run.ts')],
  outfile,
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  packages: 'external',
  tsconfig: path.join(root, 'tsconfig.json'),
  logLevel: 'warning',
});
process.chdir(root);
await import(pathToFileURL(outfile).href);
