// Bundles one of bench/*.ts with esbuild (Node 20 does not run TypeScript) into
// node_modules/.cache/arcpace-bench/<name>.mjs, with 'arcpace' resolved to src/core through tsconfig.json's
// paths and every npm package (three, curve-interpolator) left as published. Returns the bundle's path.
import { build } from 'esbuild';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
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

/**
 * The core of commit `rev` (git rev-parse), taken from git into node_modules/.cache/arcpace-base/<commit>
 * once: its short name and the path of its index.ts, for bundle()'s alias 'arcpace-base'.
 */
export function baseCore(rev) {
  const commit = execFileSync('git', ['rev-parse', '--short', rev], { cwd: root, encoding: 'utf8' }).trim();
  const dir = path.join(root, 'node_modules', '.cache', 'arcpace-base', commit);
  if (!existsSync(path.join(dir, 'src', 'core', 'index.ts'))) {
    mkdirSync(dir, { recursive: true });
    const tar = execFileSync('git', ['archive', commit, 'src/core'], { cwd: root, maxBuffer: 1 << 28 });
    execFileSync('tar', ['-x', '-C', dir], { input: tar });
  }
  return { commit, index: path.join(dir, 'src', 'core', 'index.ts') };
}

/**
 * Runs a bundled bench file in a fresh Node process with the allocator's defaults and `env` added; returns
 * what it printed (its Markdown section).
 */
export function runSection(outfile, env) {
  const all = { ...process.env, ...env };
  delete all.MALLOC_MMAP_THRESHOLD_;
  delete all.MALLOC_TRIM_THRESHOLD_;
  const child = spawnSync(process.execPath, [outfile], { cwd: root, env: all, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 26 });
  if (child.status !== 0) throw new Error(`${path.basename(outfile)} exited with ${child.status}`);
  return child.stdout;
}
