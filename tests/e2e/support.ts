// Shared set-up of the browser tests: every test fails on a console error or an uncaught exception, and
// starts from a clean page (no saved document). Screenshots go to reports/screenshots/.
import { test as base, expect, type Page } from '@playwright/test';
import { mkdirSync } from 'node:fs';

export const shots = 'reports/screenshots';
mkdirSync(shots, { recursive: true });

export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: [async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await use(errors);
    expect(errors, 'console errors').toEqual([]);
  }, { auto: true }],
});
export { expect };

/** Opens the app with no saved document. */
export async function openFresh(page: Page, path = '/'): Promise<void> {
  await page.goto('/');
  await page.evaluate(() => localStorage.clear());
  await page.goto(path);
}
