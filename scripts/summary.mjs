#!/usr/bin/env node
// Counts results from the runners' JSON reports in reports/ (type-check, vitest, package check, Playwright).
// Run directly, it prints the one plain line CI reads: "N passed, N failed[, N skipped]".
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const read = (p) => (existsSync(p) ? JSON.parse(readFileSync(p, 'utf8')) : null);

export function summarize(dir = 'reports') {
  let passed = 0, failed = 0, skipped = 0;
  const tc = read(`${dir}/typecheck.json`);
  if (tc) for (const c of tc.checks) c.ok ? passed++ : failed++;
  else failed++;
  const v = read(`${dir}/vitest.json`);
  if (v) {
    passed += v.numPassedTests ?? 0;
    failed += (v.numFailedTests ?? 0) + (v.numFailedTestSuites ?? 0) - countSuiteFailuresWithTests(v);
    skipped += (v.numPendingTests ?? 0) + (v.numTodoTests ?? 0);
  } else failed++;
  const pkg = read(`${dir}/package-check.json`);
  if (pkg) for (const c of pkg.checks) c.ok ? passed++ : failed++;
  else failed++;
  const pw = read(`${dir}/playwright.json`);
  if (pw && pw.stats) {
    passed += (pw.stats.expected ?? 0) + (pw.stats.flaky ?? 0);
    failed += pw.stats.unexpected ?? 0;
    skipped += pw.stats.skipped ?? 0;
    if ((pw.errors ?? []).length > 0 && !pw.stats.unexpected) failed += 1;
  } else failed++;
  return { passed, failed, skipped };
}

// A suite that failed because one of its tests failed is already counted by that test.
function countSuiteFailuresWithTests(v) {
  return (v.testResults ?? []).filter((r) => r.status === 'failed' && (r.assertionResults ?? []).some((a) => a.status === 'failed')).length;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const { passed, failed, skipped } = summarize();
  console.log(`${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
}
