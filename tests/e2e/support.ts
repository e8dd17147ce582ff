// Shared set-up of the browser tests: every test fails on a console error or an uncaught exception, and
// starts from a clean page (no saved work). Tests reach the app through its one typed hook, window.__arcpace
// (src/app/testHook.ts), and never sleep: they wait for what they read, or drive the playback clock.
import { test as base, expect, type Page } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import type { Action } from '../../src/app/update/actions.js';
import type { AppState } from '../../src/app/model/session.js';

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

/** Waits until the app has booted and drawn its first frame. */
export async function ready(page: Page): Promise<void> {
  await expect.poll(() => page.evaluate(() => window.__arcpace?.vm() != null)).toBe(true);
}

/**
 * Empties the origin's storage. The app's start-up save finishes a moment after the page loads (once the
 * address holds the document); the clear waits for it, or that save would write the work back after it.
 */
export async function clearStorage(page: Page): Promise<void> {
  await page.goto('/');
  await ready(page);
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).has('doc'))).toBe(true);
  await page.evaluate(() => {
    localStorage.clear();
    sessionStorage.clear();
    // The journal's copies too (src/app/platform/journal.ts): deleted once this page's connection closes.
    indexedDB.deleteDatabase('arcpace');
  });
}

/** Opens the app with no saved work. */
export async function openFresh(page: Page, path = '/'): Promise<void> {
  await clearStorage(page);
  await page.goto(path);
  await ready(page);
}

/** The app's state, as the reducer last made it. */
export const appState = (page: Page): Promise<AppState> => page.evaluate(() => window.__arcpace!.state());

/** Reads one value of the app's state. */
export const read = <T>(page: Page, pick: (s: AppState) => T): Promise<T> =>
  page.evaluate(`(${pick.toString()})(window.__arcpace.state())`) as Promise<T>;

export const dispatch = (page: Page, action: Action): Promise<void> => page.evaluate((a) => window.__arcpace!.dispatch(a), action);

/** Takes the playback clock over: from now on time moves only by seek or advance. */
export const manualClock = (page: Page): Promise<void> => page.evaluate(() => window.__arcpace!.clock.manual(true));

/** The number shown in an element (its text). */
export const shown = async (page: Page, selector: string): Promise<number> => Number(await page.locator(selector).textContent());

/** Seeks to `time` and waits for the readouts to show that moment. */
export async function seek(page: Page, time: number): Promise<void> {
  await dispatch(page, { type: 'seek', time });
  await expect(page.locator('#time-out')).toHaveText(new RegExp(`^${time.toFixed(2)} s /`));
}

/** A pointer drag of the handle named `name` by (dx, dy), left pressed until `finish()`. */
export async function drag(page: Page, name: string, dx: number, dy: number, steps = 8) {
  const handle = page.getByRole('button', { name, exact: true });
  const box = (await handle.boundingBox())!;
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps });
  return { x, y, finish: () => page.mouse.up() };
}

/** Waits until the address's ?doc= holds a document that passes `test` (the address updates a moment after an edit). */
export async function addressHolds(page: Page, test: (doc: AppState['doc']) => boolean): Promise<void> {
  await expect.poll(async () => {
    const doc = await page.evaluate(() => window.__arcpace!.addressDoc());
    return doc !== null && test(doc);
  }).toBe(true);
}
