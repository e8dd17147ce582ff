// The lesson as an explorable explanation (issue 21): numbers to scrub in the text, the magnifier, the error
// chart, Predict. Each with a mouse, the keyboard and a touch screen.
import type { Page } from '@playwright/test';
import { appState, expect, openFresh, shots, test } from './support.js';

const val = (page: Page, k: string) => page.locator(`#lesson-text output[data-k="${k}"]`).first();

/** A horizontal drag by touch (Chromium makes pointer events of pointerType "touch" from it). */
async function touchDrag(page: Page, x: number, y: number, dx: number): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let i = 1; i <= 8; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * i) / 8, y }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

test('step 5: the looked-up arc length is a slider in the text; keys, a drag and a touch move it, the worked steps follow, one Undo each drag', async ({ page }) => {
  await openFresh(page, '/#lesson/5');
  const s = page.getByRole('slider', { name: 'Arc length looked up' });
  await expect(s).toHaveAttribute('aria-valuenow', '0.7');
  await expect(val(page, 'printed-rows')).toHaveText('9 and 10');
  await expect(val(page, 'printed-fraction')).toHaveText('0.3975');
  // Keyboard: one step is 0.01; the slider keeps the focus across the redraw.
  await s.focus();
  await page.keyboard.press('ArrowRight');
  await expect(s).toHaveAttribute('aria-valuenow', '0.71');
  await expect(s).toBeFocused();
  expect((await appState(page)).doc.lookup).toBe(0.71);
  // 0.71 is between the printed 0.6872 and 0.7194: (0.71 − 0.6872) / (0.7194 − 0.6872) = 0.7081
  await expect(val(page, 'printed-fraction')).toHaveText('0.7081');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 5 of 10');
  // Shift: ten steps. Beyond 0.7516 (row 11) the rows are 11 and 12.
  await page.keyboard.press('Shift+ArrowRight');
  await expect(s).toHaveAttribute('aria-valuenow', '0.81');
  await expect(val(page, 'printed-rows')).toHaveText('12 and 13');
  await page.keyboard.press('Home');
  await expect(s).toHaveAttribute('aria-valuenow', '0');
  await expect(val(page, 'printed-rows')).toHaveText('0 and 1');
  await page.keyboard.press('End');
  await expect(s).toHaveAttribute('aria-valuenow', '1');
  await expect(val(page, 'printed-rows')).toHaveText('15 and 16');
  // Mouse: 320 px is the whole range; a drag of 64 px to the left from 1 is 0.8. One Undo takes it back.
  const box = (await s.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width / 2 - 8 * i, box.y + box.height / 2);
  await page.mouse.up();
  await expect(page.getByRole('slider', { name: 'Arc length looked up' })).toHaveAttribute('aria-valuenow', '0.8');
  expect((await appState(page)).doc.lookup).toBe(0.8);
  await expect(val(page, 'exact-point')).not.toHaveText('(4.2040, 1.2549)');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('slider', { name: 'Arc length looked up' })).toHaveAttribute('aria-valuenow', '1');
  // The table marks the rows the lookup lies between, 15 and 16 at s = 1, as the text says.
  await expect(page.locator('#sample-table tr.enclosing')).toHaveCount(2);
  await expect(page.locator('#sample-table tr.enclosing').first()).toHaveAttribute('data-row', '15');
});

test('step 5 and step 8 by touch: a finger dragging the number moves it', async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await openFresh(page, '/#lesson/5');
  const s = page.getByRole('slider', { name: 'Arc length looked up' });
  const box = (await s.boundingBox())!;
  await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, -32);
  await expect(s).toHaveAttribute('aria-valuenow', '0.6');
  await expect(val(page, 'printed-rows')).toHaveText('7 and 8');
  await page.goto('/#lesson/8');
  const t1 = page.getByRole('slider', { name: 't1, where the ease-in ends' });
  await expect(t1).toHaveAttribute('aria-valuenow', '0.25');
  const b1 = (await t1.boundingBox())!;
  // Its range is 0 … t2 = 0.75 over 320 px: 64 px is 0.15.
  await touchDrag(page, b1.x + b1.width / 2, b1.y + b1.height / 2, 64);
  await expect(t1).toHaveAttribute('aria-valuenow', '0.4');
  const p = (await appState(page)).doc.profile;
  expect([p.t1, p.t2]).toEqual([0.4, 0.75]);
  await expect(val(page, 'vmax')).toHaveText((2 / (1 + 0.75 - 0.4)).toFixed(4));
  await context.close();
});

test('step 8: t1 and t2 in the vMax formula are sliders, t1 never past t2; step 10: a_lat in the text moves the plan', async ({ page }) => {
  await openFresh(page, '/#lesson/8');
  const t2 = page.getByRole('slider', { name: 't2, where the ease-out begins' });
  await t2.focus();
  await page.keyboard.press('ArrowLeft');
  await expect(t2).toHaveAttribute('aria-valuenow', '0.74');
  await expect(val(page, 'vmax')).toHaveText((2 / (1 + 0.74 - 0.25)).toFixed(4));
  // t1 stops at t2.
  const t1 = page.getByRole('slider', { name: 't1, where the ease-in ends' });
  await t1.focus();
  await page.keyboard.press('End');
  await expect(t1).toHaveAttribute('aria-valuenow', '0.74');
  expect((await appState(page)).doc.profile.t1).toBe(0.74);
  await page.screenshot({ path: `${shots}/scrub-step-8.png` });
  await page.goto('/#lesson/10');
  const lat = page.getByRole('slider', { name: 'Max lateral acceleration' }).first();
  const before = await val(page, 'plan-duration').textContent();
  const scrub = page.locator('#lesson-text [role="slider"][data-scrub="maxLateral"]');
  await expect(scrub).toHaveAttribute('aria-valuenow', '0.5');
  await scrub.focus();
  await page.keyboard.press('ArrowRight');
  await expect(scrub).toHaveAttribute('aria-valuenow', '0.55');
  expect((await appState(page)).doc.profile.maxLateral).toBe(0.55);
  await expect(val(page, 'plan-duration')).not.toHaveText(before!);
  // The step's own range slider shows the same value.
  await expect(lat).toBeAttached();
  await expect(page.locator('#lesson-lateral')).toHaveValue('0.55');
});
