#!/usr/bin/env node
// node bench/focus.mjs: bundles bench/focus.ts as bench.mjs bundles run.ts, and runs it once with the
// allocator's defaults (see focus.ts for its environment variables).
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const outdir = path.join(root, 'node_modules', '.cache', 'arcpace-bench');
mkdirSync(outdir, { recursive: true });
const outfile = path.join(outdir, 'focus.mjs');
await build({
  entryPoints: [path.join(root, 'bench', 'focus.ts')], outfile, bundle: true, platform: 'node', format: 'esm',
  target: 'node20', packages: 'external', tsconfig: path.join(root, 'tsconfig.json'), logLevel: 'warning',
});
const env = { ...process.env };
delete env.MALLOC_MMAP_THRESHOLD_;
delete env.MALLOC_TRIM_THRESHOLD_;
const child = spawnSync(process.execPath, [...process.argv.slice(2), outfile], { cwd: root, stdio: 'inherit', env });
process.exit(child.status ?? 1);
