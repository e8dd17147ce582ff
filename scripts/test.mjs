#!/usr/bin/env node
// npm test: type-check, vitest, the package check, Playwright — each writes a JSON report under reports/, then
// one plain line "N passed, N failed" is printed from those reports (scripts/summary.mjs). Exits non-zero on any failure.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { summarize } from './summary.mjs';

rmSync('reports', { recursive: true, force: true });
mkdirSync('reports', { recursive: true });
const run = (cmd, args) => spawnSync(cmd, args, { stdio: 'inherit', shell: false }).status ?? 1;
const npx = process.platform === 'win32' ? 'npx.cmd' : 'npx';

console.log('\n== type-check (tsc, strict; the core also without DOM types) ==');
const checks = [
  ['tsconfig.json', run(npx, ['tsc', '-p', 'tsconfig.json', '--noEmit'])],
  ['tsconfig.core.json', run(npx, ['tsc', '-p', 'tsconfig.core.json', '--noEmit'])],
];
writeFileSync('reports/typecheck.json', JSON.stringify({ checks: checks.map(([name, code]) => ({ name, ok: code === 0 })) }));

console.log('\n== unit tests (vitest) ==');
const unit = run(npx, ['vitest', 'run', '--reporter=default', '--reporter=json', '--outputFile.json=reports/vitest.json']);

console.log('\n== package (build dist/, publint, attw, the packed tarball in a scratch project, size budget) ==');
const pack = run(process.execPath, ['scripts/check-package.mjs', '--report', 'reports/package-check.json']);

console.log('\n== end-to-end tests (Playwright, Chromium) ==');
const browsers = ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser'];
let e2e = 0;
const haveSystem = process.env.PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH || browsers.some((p) => existsSync(p));
const probe = haveSystem ? 0 : spawnSync(process.execPath, ['-e', "const {chromium}=require('@playwright/test');require('fs').accessSync(chromium.executablePath())"]).status;
if (probe !== 0) {
  console.error('No Chromium found for the browser tests. Install one with');
  console.error('  sudo apt-get install -y chromium          (Debian/Ubuntu), or');
  console.error('  npx playwright install chromium           (anywhere with internet access)');
  console.error('or point PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH at a Chromium binary.');
  writeFileSync('reports/playwright-missing.json', JSON.stringify({ reason: 'no browser' }));
  e2e = 1;
} else {
  e2e = run(npx, ['playwright', 'test']);
}

const { passed, failed, skipped } = summarize();
const ok = checks.every(([, c]) => c === 0) && unit === 0 && pack === 0 && e2e === 0 && failed === 0;
console.log(`${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
process.exit(ok ? 0 : 1);
