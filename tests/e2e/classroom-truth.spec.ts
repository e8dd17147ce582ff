// Issue 18's first two items, as a student meets them in step 9 ("What do these do?"): the sine ease's
// sentence about its acceleration, and the backward readout of a profile that goes back; and item 10, the
// note of a pick, which Undo takes back with the lookup.
import type { Page } from '@playwright/test';
import { dispatch, expect, manualClock, openFresh, seek, shots, shown, test } from './support.js';

async function step9(page: Page): Promise<void> {
  await openFresh(page, '/#lesson/9');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 9 of 10');
}

test('the sine ease says its acceleration jumps at the ends, not that it starts and ends smoothly', async ({ page }) => {
  await step9(page);
  await page.getByRole('button', { name: 'Sine ease', exact: true }).click();
  const text = page.locator('#lesson-text');
  await expect(text).toContainText('The acceleration changes smoothly where the ramps meet the cruise (at t1 and t2), but not at the ends');
  await expect(text).toContainText('jumps from 0 to');
  await expect(text).not.toContainText('starts and ends smoothly');
});

test('a profile that goes back: Watson walks backwards at the planned speed, said as backward, and the warning names the whole way back', async ({ page }) => {
  await step9(page);
  await page.getByRole('button', { name: 'Non-monotonic', exact: true }).click();
  await manualClock(page);
  await seek(page, 2.8);
  await expect(page.locator('#spd-backward')).toBeVisible();
  const speed = await shown(page, '#spd-speed'), planned = await shown(page, '#spd-planned');
  expect(speed).toBeGreaterThan(0.5);
  expect(speed).toBe(planned);
  await expect(page.locator('body')).toContainText('goes back from 0.6 to 0.3 between time 0.4 and 0.6');
  await page.screenshot({ path: `${shots}/backward-readout.png` });
  await seek(page, 1);
  await expect(page.locator('#spd-backward')).toBeHidden();
  await dispatch(page, { type: 'pause' });
});

test('Undo of a pick takes its note with it, so the next Undo is not one that seems to do nothing', async ({ page }) => {
  await openFresh(page);
  await page.getByRole('button', { name: 'Keyframe p2', exact: true }).focus();
  await page.keyboard.press('Enter');
  const note = page.locator('#picked');
  await expect(note).toBeVisible();
  await expect(note).toContainText('Picked on the curve');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(note).toBeHidden();
  await expect(page.getByLabel('Look up arc length')).toHaveValue('0.7');
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(note).toBeVisible();
});

test('Ctrl+Z in a number field is the app\'s Undo: the field and the table agree (issue 18, item 11)', async ({ page }) => {
  await openFresh(page);
  const field = page.getByRole('spinbutton', { name: 'Samples per segment' });
  const start = await field.inputValue();
  const rows = () => page.evaluate(() => window.__arcpace!.state().doc.samplesPerSegment);
  const count = page.locator('#row-count');
  const before = (await count.textContent())!;
  await field.fill('8');
  await field.press('Enter');
  await expect.poll(rows).toBe(8);
  await expect(count).not.toHaveText(before);
  const eight = (await count.textContent())!;
  // Still in the field: Ctrl+Z undoes the document's change, and the field shows it.
  await field.press('Control+z');
  await expect.poll(rows).toBe(Number(start));
  await expect(field).toHaveValue(start);
  await expect(count).toHaveText(before);
  // Ctrl+Shift+Z redoes it, in the field too.
  await field.press('Control+Shift+z');
  await expect.poll(rows).toBe(8);
  await expect(field).toHaveValue('8');
  await expect(count).toHaveText(eight);
  // Typing not yet entered: the first Ctrl+Z puts back what the document holds, and changes nothing else.
  await field.pressSequentially('6');
  await expect(field).toHaveValue('86');
  await field.press('Control+z');
  await expect(field).toHaveValue('8');
  expect(await rows()).toBe(8);
  // The next one undoes the document.
  await field.press('Control+z');
  await expect.poll(rows).toBe(Number(start));
  await expect(field).toHaveValue(start);
});

test('with reduced motion asked for, nothing moves until Play is pressed (issue 18)', async ({ browser }) => {
  const context = await browser.newContext({ reducedMotion: 'reduce' });
  const page = await context.newPage();
  await page.goto('/');
  await expect.poll(() => page.evaluate(() => window.__arcpace?.vm() != null)).toBe(true);
  expect(await page.evaluate(() => matchMedia('(prefers-reduced-motion: reduce)').matches)).toBe(true);
  // Paused at 0, and no CSS animation or transition running anywhere on the page, over several frames.
  for (let i = 0; i < 5; i++) {
    const s = await page.evaluate(() => new Promise<{ playing: boolean; time: number; animations: number }>((resolve) => requestAnimationFrame(() => {
      const st = window.__arcpace!.state().session;
      resolve({ playing: st.playing, time: st.time, animations: document.getAnimations().length });
    })));
    expect(s).toEqual({ playing: false, time: 0, animations: 0 });
  }
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await expect.poll(() => page.evaluate(() => window.__arcpace!.state().session.time)).toBeGreaterThan(0);
  await context.close();
});
