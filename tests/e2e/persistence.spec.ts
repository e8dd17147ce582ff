// Nothing the user made is lost, end to end: reloads, shared links (which keep this tab's work one Undo
// away), a full storage (said at once, work kept, Export offered), two tabs (neither overwrites the other),
// and a reload straight after an edit.
import type { Page } from '@playwright/test';
import { addressHolds, appState, expect, openFresh, ready, shots, test } from './support.js';

test.beforeEach(async ({ page }) => {
  await openFresh(page);
});

const savedDoc = (page: Page) => page.evaluate(() => {
  const tab = sessionStorage.getItem('arcpace.tab');
  const record = tab ? localStorage.getItem(`arcpace.work.v2.${tab}`) : null;
  return record ? JSON.parse(JSON.parse(record).doc) as { keyframes: number[][]; method: string } : null;
});

test('the work survives a reload, and the link carries it', async ({ page, browser }) => {
  await page.getByLabel('p4 y').fill('2');
  await page.getByLabel('p4 y').press('Enter');
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('sineEase');
  await expect.poll(async () => (await savedDoc(page))?.keyframes[4]).toEqual([5.6, 2]);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p4 y')).toHaveValue('2');
  await expect(page.getByRole('combobox', { name: 'Speed profile' })).toHaveValue('sineEase');
  // A fresh browser with only the URL gets the same document.
  await addressHolds(page, (d) => d.keyframes[4]![1] === 2 && d.profile.kind === 'sineEase');
  expect(page.url()).toContain('?doc=z.');
  const other = await browser.newPage();
  await other.goto(page.url());
  await expect(other.getByLabel('p4 y')).toHaveValue('2');
  await other.close();
});

test('a dragged keyframe is saved when the drag ends, and survives a reload', async ({ page }) => {
  const handle = page.getByRole('button', { name: 'Keyframe p2', exact: true });
  const box = (await handle.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 - 60, { steps: 8 });
  // Not saved while the drag lasts (only its end is an edit).
  expect((await savedDoc(page))?.keyframes[2]).toEqual([4, 1.25]);
  await page.mouse.up();
  await expect.poll(async () => Number(await page.getByLabel('p2 y').inputValue())).toBeGreaterThan(1.3);
  const y = await page.getByLabel('p2 y').inputValue();
  await expect.poll(async () => (await savedDoc(page))?.keyframes[2]?.[1]).toBeGreaterThan(1.3);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p2 y')).toHaveValue(y);
});

/**
 * A link to another document (made here by choosing the cos preset and reading the address), and then, in a
 * fresh tab, this tab's own work: the lecture example with Method 1, saved and in the address.
 */
async function linkAndOwnWork(page: Page): Promise<string> {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await addressHolds(page, (d) => d.curve.type === 'graph');
  const link = page.url();
  await openFresh(page);
  await page.getByLabel('Method').selectOption('lerp');
  await expect.poll(async () => (await savedDoc(page))?.method).toBe('lerp');
  await addressHolds(page, (d) => d.method === 'lerp');
  return link;
}

test('a shared link opens its document, and Undo brings back this tab\'s work, after a reload too', async ({ page }) => {
  const link = await linkAndOwnWork(page);
  await page.goto(link);
  await ready(page);
  await expect(page.locator('#message')).toContainText('Undo brings back the work this tab had');
  await page.getByLabel('Method').selectOption('exact');
  await expect.poll(async () => (await savedDoc(page))?.method).toBe('exact');
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('lerp');
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  // Undo, Redo, reload: one's own work is still one Undo away.
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await expect.poll(async () => (await savedDoc(page))?.method).toBe('exact');
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('lerp');
});

test('Back after opening a link shows the document its address holds, and the link is one Forward away', async ({ page }) => {
  const link = await linkAndOwnWork(page);
  await page.goto(link);
  await ready(page);
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await page.goBack();
  await ready(page);
  await expect(page.getByLabel('Curve type')).not.toHaveValue('graph');
  await expect(page.getByLabel('Method')).toHaveValue('lerp');
  await page.goForward();
  await ready(page);
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
});

test('a reload straight after an edit keeps the edit (the address still held the copy before it)', async ({ page }) => {
  const p1 = page.getByRole('button', { name: 'Keyframe p1' });
  await p1.focus();
  await page.keyboard.press('Control+Shift+ArrowUp');
  await addressHolds(page, (d) => d.keyframes[1]![1] === 0.9);
  const first = page.url();
  await Promise.all([
    page.waitForEvent('load'),
    page.evaluate(() => {
      document.querySelector('.handle[aria-label="Keyframe p1"]')!.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', ctrlKey: true, shiftKey: true, bubbles: true }));
      location.reload();
    }).catch(() => { /* the reload ends the evaluation */ }),
  ]);
  await ready(page);
  const saved = (await savedDoc(page))!.keyframes[1]![1]!;
  expect(saved).toBe(1);
  // No "Opened the document in the link": the address held this tab's own copy.
  await expect(page.locator('#message')).toBeHidden();
  await expect(page.getByLabel('p1 y')).toHaveValue('1');
  await expect.poll(() => page.url()).not.toBe(first);
});

test('a full storage is said at once, the work stays, Export JSON is offered, and the next save tries again', async ({ page }) => {
  await page.evaluate(() => {
    const real = Storage.prototype.setItem;
    (window as unknown as { __fill: boolean }).__fill = true;
    Storage.prototype.setItem = function (this: Storage, k: string, v: string) {
      if ((window as unknown as { __fill: boolean }).__fill && this === localStorage) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return real.call(this, k, v);
    };
  });
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  const banner = page.locator('#save-error');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('could not be saved in this browser: this browser\'s storage for the page is full');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  const [file] = await Promise.all([page.waitForEvent('download'), banner.getByRole('button', { name: 'Export JSON' }).click()]);
  const text = Buffer.concat(await (await file.createReadStream()).toArray()).toString('utf8');
  expect(JSON.parse(text).keyframes[1]).toEqual([3, 0.5]);
  await page.screenshot({ path: `${shots}/storage-full.png` });
  // Room again: the next change saves, and the banner goes.
  await page.evaluate(() => { (window as unknown as { __fill: boolean }).__fill = false; });
  await page.getByLabel('p1 y').fill('0.6');
  await page.getByLabel('p1 y').press('Enter');
  await expect(banner).toBeHidden();
  await expect.poll(async () => (await savedDoc(page))?.keyframes[1]).toEqual([3, 0.6]);
});

test('two tabs: editing in B never replaces A\'s work; A is offered B\'s, and keeps its own after a reload', async ({ page, context }) => {
  await page.getByLabel('p0 y').fill('2');
  await page.getByLabel('p0 y').press('Enter');
  await expect.poll(async () => (await savedDoc(page))?.keyframes[0]).toEqual([1, 2]);
  const b = await context.newPage();
  await b.goto('/');
  await ready(b);
  // A new tab starts from the newest work, then keeps its own.
  await expect(b.getByLabel('p0 y')).toHaveValue('2');
  await b.getByLabel('p0 y').fill('3');
  await b.getByLabel('p0 y').press('Enter');
  await expect.poll(async () => (await savedDoc(b))?.keyframes[0]).toEqual([1, 3]);
  // A hears of it, and is offered B's work, but nothing changes by itself.
  await expect(page.locator('#message')).toContainText('Another tab saved different work');
  await expect(page.getByLabel('p0 y')).toHaveValue('2');
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p0 y')).toHaveValue('2');
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
  // Taking the offer is one Undo step.
  await b.getByLabel('p0 y').fill('3.5');
  await b.getByLabel('p0 y').press('Enter');
  await page.getByRole('button', { name: 'Open the other tab\'s work' }).click();
  await expect(page.getByLabel('p0 y')).toHaveValue('3.5');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p0 y')).toHaveValue('2');
  await b.close();
});

test('choosing a preset during a lesson leaves the lesson and keeps the preset as your document', async ({ page }) => {
  await page.getByRole('button', { name: 'Lesson', exact: true }).click();
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeVisible();
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeHidden();
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  expect(new URL(page.url()).hash).toBe('');
  await expect.poll(async () => JSON.stringify((await savedDoc(page))?.keyframes ?? '').length).toBeGreaterThan(10);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
});

test('Copy link in a lesson copies the step; an odd lesson address opens the nearest step and names it', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/#lesson/5');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 5 of 10');
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.locator('#message')).toContainText('it opens step 5 of the lesson');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(new URL(link).hash).toBe('#lesson/5');
  expect(new URL(link).search).toBe('');
  for (const [hash, step] of [['#lesson/0', 1], ['#lesson/12', 10], ['#lesson/abc', 1]] as const) {
    await page.goto(`/${hash}`);
    await expect(page.locator('#lesson-counter')).toHaveText(`Step ${step} of 10`);
    await expect(page).toHaveURL(new RegExp(`#lesson/${step}$`));
  }
});

