#!/usr/bin/env node
// npm run bench:closest: bundles bench/closestPoint.ts with esbuild ('arcpace' → src/core through
// tsconfig.json's paths; Node 20 does not run TypeScript) into node_modules/.cache/arcpace-bench/ and runs it.
import { build } from 'esbuild';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const outdir = path.join(root, 'node_modules', '.cache', 'arcpace-bench');
mkdirSync(outdir, { recursive: true });
const outfile = path.join(outdir, 'closestPoint.mjs');
await build({
  entryPoints: [path.join(root, 'bench', 'closestPoint.ts')],
  outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external',
  tsconfig: path.join(root, 'tsconfig.json'), logLevel: 'warning',
});
process.chdir(root);
await import(pathToFileURL(outfile).href);
