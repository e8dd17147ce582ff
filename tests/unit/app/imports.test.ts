// The app's shape, checked: imports go one way (main → input / views / platform → derive / update → model →
// arcpace), there is no import cycle in src/app, views import no update, store or lesson, derive imports no
// lesson, views and inputs import only types from arcpace, and the only module-level `let` is in store.ts.
import { readdirSync, readFileSync } from 'node:fs';
import { join, posix, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = new URL('../../../src/app/', import.meta.url).pathname;

function files(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? files(join(dir, e.name)) : e.name.endsWith('.ts') ? [join(dir, e.name)] : []));
}

interface Import { from: string; to: string; typeOnly: boolean; names: string }

/** Every import and re-export of every file, resolved to a path relative to src/app (or 'arcpace'). */
function imports(): Import[] {
  const out: Import[] = [];
  for (const file of files(root)) {
    const text = readFileSync(file, 'utf8');
    const from = relative(root, file).split('\\').join('/');
    for (const m of text.matchAll(/^(import|export)\s+(type\s+)?([^'";]*?)\s*from\s+'([^']+)'/gm)) {
      const spec = m[4]!;
      const to = spec === 'arcpace' ? 'arcpace' : posix.normalize(posix.join(posix.dirname(from), spec)).replace(/\.js$/, '.ts');
      out.push({ from, to, typeOnly: !!m[2] || /^\{\s*(type\s+[^,}]+,?\s*)+\}$/.test(m[3]!.trim()), names: m[3]! });
    }
  }
  return out;
}

/** The layer of a file: its folder, with main.ts and its two helpers at the top. */
const layer = (path: string): string => (path === 'arcpace' ? 'arcpace' : path.includes('/') ? path.split('/')[0]! : path === 'store.ts' ? 'store' : 'main');

/** What each layer may import (besides itself). */
const ALLOWED: Record<string, string[]> = {
  main: ['input', 'views', 'platform', 'derive', 'update', 'model', 'lesson', 'store', 'arcpace', 'main'],
  store: ['model', 'update'],
  input: ['derive', 'update', 'model', 'lesson', 'platform', 'store', 'arcpace'],
  views: ['derive', 'model', 'arcpace'],
  platform: ['derive', 'update', 'model', 'store', 'arcpace'],
  lesson: ['derive', 'update', 'model', 'arcpace'],
  derive: ['model', 'arcpace'],
  update: ['model', 'arcpace'],
  model: ['arcpace'],
};

describe('the app\'s import rules', () => {
  const all = imports();

  it('finds the app\'s files and their imports', () => {
    expect(all.length).toBeGreaterThan(50);
    expect(new Set(all.map((i) => layer(i.from)))).toEqual(new Set(Object.keys(ALLOWED)));
  });

  it('imports go one way: each layer imports only the layers below it', () => {
    const wrong = all.filter((i) => layer(i.to) !== layer(i.from) && !ALLOWED[layer(i.from)]!.includes(layer(i.to)));
    expect(wrong.map((i) => `${i.from} → ${i.to}`)).toEqual([]);
  });

  it('views import no update, store or lesson; derive imports no lesson', () => {
    const bad = all.filter((i) => (layer(i.from) === 'views' && ['update', 'store', 'lesson'].includes(layer(i.to)))
      || (layer(i.from) === 'derive' && layer(i.to) === 'lesson'));
    expect(bad.map((i) => `${i.from} → ${i.to}`)).toEqual([]);
  });

  it('views and inputs import only types from arcpace', () => {
    const bad = all.filter((i) => ['views', 'input'].includes(layer(i.from)) && i.to === 'arcpace' && !i.typeOnly);
    expect(bad.map((i) => `${i.from}: ${i.names}`)).toEqual([]);
  });

  it('has no import cycle', () => {
    const edges = new Map<string, string[]>();
    for (const i of all) if (i.to !== 'arcpace') edges.set(i.from, [...(edges.get(i.from) ?? []), i.to]);
    const state = new Map<string, 'open' | 'done'>();
    const cycles: string[] = [];
    const visit = (f: string, path: string[]) => {
      if (state.get(f) === 'done') return;
      if (state.get(f) === 'open') { cycles.push([...path.slice(path.indexOf(f)), f].join(' → ')); return; }
      state.set(f, 'open');
      for (const g of edges.get(f) ?? []) visit(g, [...path, f]);
      state.set(f, 'done');
    };
    for (const f of edges.keys()) visit(f, []);
    expect(cycles).toEqual([]);
  });

  it('the only module-level let is in store.ts, and main.ts is boot only (under 100 lines)', () => {
    const lets = files(root).flatMap((f) => readFileSync(f, 'utf8').split('\n').map((line, n) => ({ f: relative(root, f), line, n })))
      .filter(({ line }) => /^(export\s+)?let\s/.test(line));
    expect(lets.filter((l) => l.f !== 'store.ts').map((l) => `${l.f}:${l.n + 1}`)).toEqual([]);
    expect(readFileSync(join(root, 'main.ts'), 'utf8').split('\n').length).toBeLessThan(100);
  });

  it('the checker sees a forbidden import when there is one', () => {
    // A check that cannot fail proves nothing: feed the rules a made-up bad import.
    const fake: Import = { from: 'views/x.ts', to: 'update/reduce.ts', typeOnly: false, names: '' };
    expect(ALLOWED[layer(fake.from)]!.includes(layer(fake.to))).toBe(false);
  });
});
