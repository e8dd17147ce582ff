// Fast, build-free checks of the npm package's shape. The full check (build, pack, publint, attw, a scratch
// consumer in Node and TypeScript, size budget) is scripts/check-package.mjs, run by `npm test`.
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error — plain .mjs script without types
import { summarize } from '../../../scripts/summary.mjs';

const root = new URL('../../../', import.meta.url);
const pkg = JSON.parse(readFileSync(new URL('package.json', root), 'utf8'));

function sources(dir: URL): URL[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sources(new URL(`${e.name}/`, dir)) : e.name.endsWith('.ts') ? [new URL(e.name, dir)] : []);
}

describe('package.json', () => {
  it('is ESM with an exports map whose types come first, and exports ./package.json', () => {
    expect(pkg.type).toBe('module');
    expect(Object.keys(pkg.exports['.'])[0]).toBe('types');
    expect(pkg.exports['.']).toEqual({ types: './dist/index.d.ts', default: './dist/index.js' });
    expect(pkg.exports['./package.json']).toBe('./package.json');
    expect(pkg.exports['./three']).toEqual({ types: './dist/three.d.ts', default: './dist/three.js' });
    expect(pkg.types).toBe('./dist/index.d.ts');
  });
  it('is side-effect free, ships only dist/ and the docs, has engines, MIT and no runtime dependencies', () => {
    expect(pkg.sideEffects).toBe(false);
    expect(pkg.files).toEqual(['dist', 'CHANGELOG.md']);
    expect(pkg.engines.node).toMatch(/^>=\d+/);
    expect(pkg.license).toBe('MIT');
    expect(readFileSync(new URL('LICENSE', root), 'utf8')).toMatch(/^MIT License/);
    expect(pkg.dependencies ?? {}).toEqual({});
    // The one peer, for arcpace/three only, and optional: installing arcpace installs nothing else.
    expect(pkg.peerDependencies ?? {}).toEqual({ three: '>=0.150.0' });
    expect(pkg.peerDependenciesMeta).toEqual({ three: { optional: true } });
  });
  it('builds with the library tsconfig and checks the package in check:package', () => {
    expect(pkg.scripts.build).toContain('tsc -p tsconfig.lib.json');
    expect(pkg.scripts['check:package']).toBe('node scripts/check-package.mjs');
  });
});

describe('src/core', () => {
  const files = sources(new URL('src/core/', root));
  it('imports nothing but its own modules, with .js endings (so the emitted ESM runs in Node as is)', () => {
    expect(files.length).toBeGreaterThan(10);
    let seen = 0;
    for (const file of files) {
      const text = readFileSync(file, 'utf8');
      const specs = [
        ...text.matchAll(/^\s*(?:import|export)\b[^;'"]*?\bfrom\s*['"]([^'"]+)['"]/gm),
        ...text.matchAll(/^\s*import\s*['"]([^'"]+)['"]/gm),
        ...text.matchAll(/\bimport\(\s*['"]([^'"]+)['"]/g),
      ].map((m) => m[1]!);
      for (const spec of specs) {
        expect(spec, `${file.pathname}`).toMatch(/^\.\.?\/.*\.js$/);
        seen++;
      }
    }
    expect(seen).toBeGreaterThan(files.length);
  });
});

describe('summary', () => {
  it('counts the package check, and a missing package report as a failure', () => {
    const dir = mkdtempSync(join(tmpdir(), 'arcpace-summary-'));
    try {
      writeFileSync(join(dir, 'typecheck.json'), JSON.stringify({ checks: [{ name: 'a', ok: true }] }));
      writeFileSync(join(dir, 'vitest.json'), JSON.stringify({ numPassedTests: 2, numFailedTests: 0, testResults: [] }));
      writeFileSync(join(dir, 'playwright.json'), JSON.stringify({ stats: { expected: 1, unexpected: 0 }, errors: [] }));
      expect(summarize(dir)).toEqual({ passed: 4, failed: 1, skipped: 0 });
      writeFileSync(join(dir, 'package-check.json'), JSON.stringify({ checks: [{ name: 'x', ok: true }, { name: 'y', ok: false }] }));
      expect(summarize(dir)).toEqual({ passed: 5, failed: 1, skipped: 0 });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
