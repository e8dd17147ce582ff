// Every function and class the package exports has a doc comment in its published types (dist/*.d.ts): the
// hover text an editor shows. Reads dist/index.d.ts's re-exports (and arcpace/three's), finds each name's
// declaration in its module's .d.ts, and fails naming those without a /** … */ right before them. Then runs
// every @example of those comments in Node, against dist/ (an example that throws fails the check).
// Run after `npm run build` (the package check does: scripts/check-package.mjs).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const entries = ['dist/index.d.ts', 'dist/three.d.ts'].filter((f) => existsSync(f));
const missing = [];
let checked = 0;
for (const entry of entries) {
  const index = readFileSync(entry, 'utf8');
  for (const m of index.matchAll(/export\s*\{([^}]*)\}\s*from\s*'([^']+)'/g)) {
    const file = join(dirname(entry), m[2].replace(/\.js$/, '.d.ts'));
    const text = readFileSync(file, 'utf8');
    for (const raw of m[1].split(',')) {
      const name = raw.trim().replace(/^type\s+/, '');
      if (!name || raw.trim().startsWith('type ')) continue;
      const decl = new RegExp(`^export declare (?:function|class|const) ${name}\\b`, 'm');
      const at = text.search(decl);
      if (at < 0) continue; // an interface or a type: documented where declared, not a hover on a call
      checked++;
      const before = text.slice(0, at).trimEnd();
      if (!before.endsWith('*/')) missing.push(`${name} (${file})`);
    }
  }
  // Declarations in the entry file itself.
  for (const d of index.matchAll(/^export declare (?:function|class) (\w+)/gm)) {
    checked++;
    if (!index.slice(0, d.index).trimEnd().endsWith('*/')) missing.push(`${d[1]} (${entry})`);
  }
}
if (missing.length) {
  console.error(`check-docs: ${missing.length} of ${checked} exported functions and classes have no doc comment:\n  ${missing.join('\n  ')}`);
  process.exit(1);
}

// The examples: each @example block up to the end of its comment, its `from 'arcpace'` pointed at dist/.
const examples = [];
const seen = new Set();
const files = [...entries];
for (const entry of entries) for (const m of readFileSync(entry, 'utf8').matchAll(/from\s*'(\.[^']+)'/g)) files.push(join(dirname(entry), m[1].replace(/\.js$/, '.d.ts')));
for (const file of files) {
  if (seen.has(file) || !existsSync(file)) continue;
  seen.add(file);
  for (const m of readFileSync(file, 'utf8').matchAll(/@example\n([\s\S]*?)\*\//g)) {
    const code = m[1].split('\n').map((l) => l.replace(/^\s*\* ?/, '')).join('\n').trim();
    examples.push({ file, code });
  }
}
// In the project, so that an example's other imports (three) resolve from its node_modules.
const dir = mkdtempSync(join(process.cwd(), '.arcpace-examples-'));
const failed = [];
try {
  const main = pathToFileURL(resolve('dist/index.js')).href, three = pathToFileURL(resolve('dist/three.js')).href;
  examples.forEach(({ file, code }, i) => {
    const script = join(dir, `example-${i}.mjs`);
    writeFileSync(script, code.replaceAll("from 'arcpace/three'", `from '${three}'`).replaceAll("from 'arcpace'", `from '${main}'`));
    const r = spawnSync(process.execPath, [script], { encoding: 'utf8', cwd: process.cwd() });
    if (r.status !== 0) failed.push(`${file}, example ${i}:\n${code}\n${r.stderr}`);
  });
} finally {
  rmSync(dir, { recursive: true, force: true });
}
if (failed.length) {
  console.error(`check-docs: ${failed.length} of ${examples.length} examples failed:\n${failed.join('\n')}`);
  process.exit(1);
}
console.log(`check-docs: all ${checked} exported functions and classes have a doc comment; all ${examples.length} examples run`);
