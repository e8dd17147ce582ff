// Bundles one of bench/*.ts with esbuild (Node 20 does not run TypeScript) into
// node_modules/.cache/arcpace-bench/<name>.mjs, with 'arcpace' resolved to src/core through tsconfig.json's
// paths and every npm package (three, curve-interpolator) left as published. Returns the bundle's path.
import { build } from 'esbuild';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** `alias`: extra import names mapped to paths (graph.mjs bundles another commit's core as 'arcpace-base'). */
export async function bundle(name, alias = {}) {
  const outdir = path.join(root, 'node_modules', '.cache', 'arcpace-bench');
  mkdirSync(outdir, { recursive: true });
  const outfile = path.join(outdir, `${name}.mjs`);
  await build({
    entryPoints: [path.join(root, 'bench', `${name}.ts`)], outfile, bundle: true, platform: 'node', format: 'esm',
    target: 'node20', packages: 'external', tsconfig: path.join(root, 'tsconfig.json'), logLevel: 'warning', alias,
  });
  return outfile;
}
