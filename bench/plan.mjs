#!/usr/bin/env node
// node bench/plan.mjs [--curves N]: how long curvatureLimited takes to plan, and how far its duration is from
// the optimum of a 10⁶-step forward–backward pass. Bundles bench/plan.ts with esbuild ('arcpace' resolved to
// src/core through tsconfig.json's paths), as bench/bench.mjs does, and runs it with the allocator's defaults.
import { build } from 'esbuild';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const outdir = path.join(root, 'node_modules', '.cache', 'arcpace-bench');
mkdirSync(outdir, { recursive: true });
const outfile = path.join(outdir, 'plan.mjs');
await build({
  entryPoints: [path.join(root, 'bench', 'plan.ts')],
  outfile,
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  packages: 'external',
  tsconfig: path.join(root, 'tsconfig.json'),
  logLevel: 'warning',
});
await import(pathToFileURL(outfile).href);
