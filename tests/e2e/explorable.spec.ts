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
  const lat = page.getByRole('slider', { name: 'Max lateral acceleration' });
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

/** Starts a drag of keyframe `index` and moves it to `point` (the drag stays open until dragCommit). */
const dragKeyframe = (page: Page, index: number, point: [number, number]) => page.evaluate(([i, p]) => {
  const a = window.__arcpace!;
  a.dispatch({ type: 'dragBegin', target: `key:${i}` });
  a.dispatch({ type: 'dragMove', edit: { type: 'moveKeyframe', index: i, point: p } });
}, [index, point] as const);

/** The colours a canvas has, counted (pixels of each exact colour). */
async function inkOf(page: Page, selector: string, colors: Record<string, [number, number, number]>): Promise<Record<string, number>> {
  return page.locator(selector).evaluate((c: HTMLCanvasElement, want) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const out: Record<string, number> = {};
    for (const [k, [r, g, b]] of Object.entries(want)) {
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - r) < 6 && Math.abs(d[i + 1]! - g) < 6 && Math.abs(d[i + 2]! - b) < 6) n++;
      out[k] = n;
    }
    return out;
  }, colors);
}
const MARK_COLORS = { m1: [0xd5, 0x5e, 0x00], m2: [0x00, 0x9e, 0x73], curve: [0x00, 0x72, 0xb2] } as Record<string, [number, number, number]>;

test('the Magnifier in steps 5 to 7 and beside the Lookup panel: the three points enlarged, their distances as the step computes them', async ({ page }) => {
  await openFresh(page, '/#lesson/5');
  const fig = page.getByRole('figure', { name: 'Magnifier' });
  await expect(fig).toBeVisible();
  // Step 5 says Method 1 misses the exact point by 0.0030 on the real table; the Magnifier shows the same.
  await expect(page.locator('#lesson-text')).toContainText('Method 1 misses it by 0.0030');
  await expect(fig.locator('output[data-k="magnifier-m1"]')).toHaveText('0.0030');
  const zoom = Number((await fig.locator('output[data-k="zoom"]').textContent())!.replace(/,/g, ''));
  expect(zoom).toBeGreaterThanOrEqual(20);
  const ink = await inkOf(page, '#magnifier', MARK_COLORS);
  for (const k of ['m1', 'm2', 'curve']) expect(ink[k], k).toBeGreaterThan(20);
  await page.screenshot({ path: `${shots}/magnifier-step-5.png` });
  // It follows the scrubbed arc length; its distance is the step's sentence's, at the new s too.
  const s = page.getByRole('slider', { name: 'Arc length looked up' });
  await s.focus();
  await page.keyboard.press('Shift+ArrowLeft');
  await expect(s).toHaveAttribute('aria-valuenow', '0.6');
  const said = /Method 1 (?:misses it by ([0-9.]+)|lands on the same point)/.exec((await page.locator('#lesson-text').textContent())!)!;
  await expect(fig.locator('output[data-k="magnifier-m1"]')).toHaveText(said[1] ?? /^[0-9.e-]+$/);
  await expect(fig).toContainText('around s = 0.6');
  // Steps 6 and 7 show it too; step 8 does not.
  for (const [n, shown] of [[6, true], [7, true], [8, false]] as const) {
    await page.goto(`/#lesson/${n}`);
    await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
    if (shown) await expect(fig).toBeVisible(); else await expect(fig).toBeHidden();
  }
  // Beside the Lookup panel, outside the lesson: a one-line caption that follows the typed arc length.
  await page.locator('#lesson-leave').click();
  await expect(fig).toBeVisible();
  await page.getByLabel('Look up arc length').fill('0.3');
  await page.getByLabel('Look up arc length').press('Enter');
  await expect(fig.locator('output[data-k="magnifier-m1"]')).toBeVisible();
  const lookupBox = (await page.getByRole('region', { name: 'Lookup' }).boundingBox())!, figBox = (await fig.boundingBox())!;
  expect(figBox.y).toBeGreaterThanOrEqual(lookupBox.y - 1);
  expect(figBox.y + figBox.height).toBeLessThanOrEqual(lookupBox.y + lookupBox.height + 1);
  await page.screenshot({ path: `${shots}/magnifier-lookup.png` });
  // During a keyframe drag it keeps its last picture and says so; at the drag's end it follows the new curve.
  const before = await fig.locator('output[data-k="magnifier-m1"]').textContent();
  await dragKeyframe(page, 1, [3, 0.5]);
  await expect(fig.locator('figcaption')).toHaveText('The Magnifier follows when the drag ends.');
  await page.evaluate(() => window.__arcpace!.dispatch({ type: 'dragCommit' }));
  await expect(fig.locator('output[data-k="magnifier-m1"]')).toBeVisible();
  await expect(fig.locator('output[data-k="magnifier-m1"]')).not.toHaveText(before!);
});

test('Error against samples per segment: in steps 6 and 7 and the lens; its n marked, moved by keys, a click, a drag and a finger; a table for screen readers', async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await openFresh(page, '/#lesson/6');
  const fig = page.getByRole('figure', { name: 'Error against samples per segment' });
  await expect(fig).toBeVisible();
  // The data table: the header names the count and the three measures; a row per count, 1 to 64.
  const table = fig.getByRole('table');
  await expect(table.locator('th')).toHaveText([/samples per segment/, /shortfall/, /Method 1/, /Method 2/]);
  await expect(table.locator('tbody tr')).toHaveCount(7);
  await expect(table.locator('tbody tr td:first-child')).toHaveText(['1', '2', '4', '8', '16', '32', '64']);
  // Method 2's ripple at 4 per segment is the one step 7 prints (63.2 %).
  await expect(table.locator('tbody tr').nth(2).locator('td').nth(3)).toHaveText(/^63\.2\d %$/);
  const n = fig.getByRole('slider', { name: 'Current n on the error chart' });
  await expect(n).toHaveAttribute('aria-valuenow', '4');
  await n.focus();
  await page.keyboard.press('ArrowRight');
  await expect(n).toHaveAttribute('aria-valuenow', '5');
  expect((await appState(page)).doc.samplesPerSegment).toBe(5);
  await page.keyboard.press('PageUp');
  await expect(n).toHaveAttribute('aria-valuenow', '10');
  await page.keyboard.press('End');
  await expect(n).toHaveAttribute('aria-valuenow', '64');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 6 of 10');
  // A click where 16 is on the log axis sets 16; the step's text follows (its real table has 16 per segment).
  const box = (await page.locator('#error-chart').boundingBox())!;
  // Where a count is on the chart's log axis: from the canvas's content box, 36 and 10 px of axis margins.
  const xAt = (c: number) => page.locator('#error-chart').evaluate((el: HTMLCanvasElement, c) => {
    const ui = parseFloat(getComputedStyle(document.documentElement).fontSize) / 15;
    const left = 36 * ui, right = 10 * ui;
    return el.clientLeft + left + (Math.log2(c) / 6) * (el.clientWidth - left - right);
  }, c);
  await page.mouse.click(box.x + await xAt(16), box.y + box.height / 2);
  await expect(n).toHaveAttribute('aria-valuenow', '16');
  await expect(page.locator('#lesson-text')).toContainText('real table, 16 per segment');
  // A drag from 16 to 2 is one Undo step.
  await page.mouse.move(box.x + await xAt(16), box.y + 20);
  await page.mouse.down();
  for (const c of [8, 4, 2]) await page.mouse.move(box.x + await xAt(c), box.y + 20);
  await page.mouse.up();
  await expect(n).toHaveAttribute('aria-valuenow', '2');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(n).toHaveAttribute('aria-valuenow', '16');
  // By touch: a finger from 16 to 32.
  const cdp = await page.context().newCDPSession(page);
  const y = box.y + 30;
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: box.x + await xAt(16), y }] });
  for (const c of [20, 26, 32]) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: box.x + await xAt(c), y }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await expect(n).toHaveAttribute('aria-valuenow', '32');
  const ink = await inkOf(page, '#error-chart', MARK_COLORS);
  for (const k of ['m1', 'm2', 'curve']) expect(ink[k], k).toBeGreaterThan(20);
  await page.screenshot({ path: `${shots}/error-chart-step-6.png` });
  await page.goto('/#lesson/7');
  await expect(fig).toBeVisible();
  await page.goto('/#lesson/5');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 5 of 10');
  await expect(fig).toBeHidden();
  // The accuracy lens has its own.
  await page.locator('#lesson-leave').click();
  await page.locator('#lens').check();
  const lensFig = page.getByRole('region', { name: 'Accuracy lens figures' }).getByRole('figure', { name: 'Error against samples per segment' });
  await expect(lensFig).toBeVisible();
  await expect(lensFig.getByRole('table').locator('tbody tr')).toHaveCount(7);
  // A drag of a keyframe changes the curve every frame: the chart keeps its picture and says it follows after.
  await dragKeyframe(page, 2, [4, 1.5]);
  await expect(page.locator('#lens-chart-now')).toHaveText('The chart follows when the drag ends.');
  await page.evaluate(() => window.__arcpace!.dispatch({ type: 'dragCommit' }));
  await expect(page.locator('#lens-chart-now')).toContainText('per segment');
  // Past the chart's 64 (the lens allows more): said so, and the keys that would raise it leave it alone.
  await page.evaluate(() => window.__arcpace!.dispatch({ type: 'samplesPerSegment', value: 100 }));
  await expect(page.locator('#lens-chart-now')).toHaveText('100 per segment: beyond the counts measured here (1 … 64).');
  const lensN = lensFig.getByRole('slider', { name: 'Current n on the error chart' });
  await expect(lensN).toHaveAttribute('aria-valuenow', '64');
  await lensN.focus();
  await page.keyboard.press('ArrowRight');
  expect((await appState(page)).doc.samplesPerSegment).toBe(100);
  // Down from there, into the chart's range: its top, 64.
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await appState(page)).doc.samplesPerSegment).toBe(64);
  await expect(page.locator('#lens-chart-now')).toContainText('At 64 per segment');
  await context.close();
});

for (const [width, height, scale] of [[1920, 1080, 1], [1280, 720, 1.5]] as const) {
  test(`presenter mode at ${width}×${height}${scale !== 1 ? ' at 150 %' : ''}: the figures of steps 5 to 7 are whole, in the window, and their captions shown`, async ({ browser }) => {
    const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: scale });
    const page = await context.newPage();
    await openFresh(page, '/');
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    for (const [n, figs] of [[4, ['Unrolled curve']], [5, ['Magnifier']], [6, ['Magnifier', 'Error against samples per segment']], [7, ['Magnifier', 'Error against samples per segment']]] as const) {
      await page.goto(`/#lesson/${n}`);
      await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
      for (const name of figs) {
        const fig = page.getByRole('figure', { name });
        await expect(fig).toBeVisible();
        const r = await fig.evaluate((el) => {
          const b = el.getBoundingClientRect(), cap = el.querySelector('figcaption')!.getBoundingClientRect(), c = el.querySelector('canvas')!.getBoundingClientRect();
          return { bottom: Math.max(b.bottom, cap.bottom), right: b.right, canvas: c.height, caption: cap.height };
        });
        expect(r.bottom, `step ${n}: ${name} ends in the window`).toBeLessThanOrEqual(height + 1);
        expect(r.right, `step ${n}: ${name}`).toBeLessThanOrEqual(width + 1);
        expect(r.canvas, `step ${n}: ${name} tall enough to read`).toBeGreaterThanOrEqual(60);
        expect(r.caption, `step ${n}: ${name} caption shown`).toBeGreaterThan(10);
      }
      if (width === 1920) await page.screenshot({ path: `${shots}/presenter-figures-${n}.png` });
    }
    // The Predict prompts with their answers shown, and step 4 with the whole lookup revealed: nothing scrolls.
    for (const [n, press] of [[2, 'Show me'], [7, 'Show me'], [4, 'Lerp']] as const) {
      await page.goto(`/#lesson/${n}`);
      await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
      await page.getByRole('button', { name: press, exact: true }).click();
      if (n !== 4) await expect(page.locator('#lesson-text')).toContainText('The answer');
      const over = await page.evaluate(() => {
        const panel = document.querySelector<HTMLElement>('.lesson')!, table = document.getElementById('table-scroll')!;
        return { panel: panel.scrollHeight - panel.clientHeight, page: document.documentElement.scrollHeight - innerHeight, table: table.offsetParent ? table.scrollHeight - table.clientHeight : 0 };
      });
      expect(over, `step ${n} after ${press}`).toEqual({ panel: 0, page: 0, table: 0 });
    }
    await context.close();
  });
}

test('Predict in steps 2 and 7: pick where Watson will be, then Show me puts the playhead there and says where he is; by mouse, keyboard and touch', async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await openFresh(page, '/#lesson/2');
  const predict = page.getByRole('group', { name: 'Predict' });
  await expect(page.locator('.lesson-prompt')).toHaveText('Predict: at 1.50 s (1/4 of the 6.0 s), where will Watson be?');
  await expect(page.locator('#lesson-text')).not.toContainText('The answer');
  // A tap picks a choice (marked, nothing else changes: no score, no answer yet).
  await predict.getByRole('button', { name: '1/4 of the way along the curve' }).tap();
  await expect(predict.getByRole('button', { name: '1/4 of the way along the curve' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#lesson-text')).not.toContainText('The answer');
  expect((await appState(page)).session.time).toBe(0);
  // The keyboard: Show me is a button.
  await predict.getByRole('button', { name: 'Show me' }).focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#lesson-text')).toContainText('The answer: at p1');
  // The keyboard stays on the prompt (Show me became Ask again), not on Next: Enter again would leave the step.
  await expect(page.locator('#lesson-predict-again')).toBeFocused();
  const s = await appState(page);
  expect(s.session.time).toBe(1.5);
  expect(s.session.playing).toBe(false);
  // What it says is where the segment-wise Watson is drawn: at p1, the start of segment 1.
  await expect(val(page, 'predict-point')).toHaveText('(3.0000, 0.8500)');
  await expect(page.locator('#seg-segment')).toHaveText('1');
  await expect(page.locator('#seg-t')).toHaveText('0.000');
  // The choice stays marked; Ask again clears it.
  await expect(predict.getByRole('button', { name: '1/4 of the way along the curve' })).toHaveAttribute('aria-pressed', 'true');
  await predict.getByRole('button', { name: 'Ask again' }).click();
  await expect(page.locator('#lesson-text')).not.toContainText('The answer');
  await expect(predict.getByRole('button', { name: 'Show me' })).toBeVisible();
  // Step 7: the speed-controlled Watson at half the time is halfway along (s = 0.5), the segment-wise one at p2.
  await page.goto('/#lesson/7');
  await expect(page.locator('.lesson-prompt')).toContainText('at 3.00 s, half the time');
  await page.getByRole('group', { name: 'Predict' }).getByRole('button', { name: 'Halfway along the curve' }).click();
  await page.getByRole('group', { name: 'Predict' }).getByRole('button', { name: 'Show me' }).click();
  await expect(val(page, 'predict-s')).toHaveText('0.5000');
  await expect(page.locator('#spd-s')).toHaveText('0.500');
  await expect(page.locator('#lesson-text')).toContainText('The segment-wise Watson is at p2');
  await page.screenshot({ path: `${shots}/predict-step-7.png` });
  // A new step starts with no prediction.
  await page.goto('/#lesson/2');
  await expect(page.locator('#lesson-text')).not.toContainText('The answer');
  await context.close();
});

test('step 4: the Unrolled curve, a ruler of arc length with a tick per row; the lookup revealed on it step by step; Watson\'s s while he plays', async ({ page }) => {
  await openFresh(page, '/#lesson/4');
  const fig = page.getByRole('figure', { name: 'Unrolled curve' });
  await expect(fig).toBeVisible();
  await expect(fig.locator('figcaption')).toContainText('0 to 4.7104');
  // A tick per row: the ruler's ink where each row's normalized value puts it.
  const ticks = await page.locator('#unrolled').evaluate((c: HTMLCanvasElement) => {
    const vm = window.__arcpace!.vm()!, t = vm.table.table, ctx = c.getContext('2d')!, dpr = c.width / c.clientWidth;
    const ui = parseFloat(getComputedStyle(document.documentElement).fontSize) / 15, left = 16 * ui, right = 16 * ui, y = Math.round(c.clientHeight * 0.5);
    let hits = 0;
    for (let r = 0; r < t.rows; r++) {
      const x = left + t.normalized[r]! * (c.clientWidth - left - right);
      const d = ctx.getImageData(Math.round((x - 1) * dpr), Math.round((y + 5 * ui) * dpr), Math.round(3 * dpr), 1).data;
      for (let i = 0; i < d.length; i += 4) if (d[i]! < 60 && d[i + 1]! < 60 && d[i + 2]! < 70 && d[i + 3]! > 150) { hits++; break; }
    }
    return { hits, rows: t.rows };
  });
  expect(ticks.hits).toBe(ticks.rows);
  // The lookup of s = 0.7, one step at a time; the table marks the two rows from the first.
  await expect(fig).not.toContainText('lies between rows');
  await page.getByRole('button', { name: 'Find the rows', exact: true }).click();
  await expect(fig.locator('output[data-k="unrolled-rows"]')).toHaveText('9 and 10');
  await expect(page.locator('#sample-table tr.enclosing')).toHaveCount(2);
  await expect(fig.locator('output[data-k="unrolled-f"]')).toHaveCount(0);
  await page.getByRole('button', { name: 'Inverse lerp', exact: true }).click();
  // The real table's fraction, as step 5 gives it for the real table (0.2677).
  await expect(fig.locator('output[data-k="unrolled-f"]')).toHaveText('0.2677');
  await page.getByRole('button', { name: 'Lerp', exact: true }).focus();
  await page.keyboard.press('Enter');
  await expect(fig.locator('output[data-k="unrolled-point"]')).toHaveText('(4.2039, 1.2519)');
  // Or Method 2: t′ from the rows' t (0.25 and 0.50 of segment 2), the curve there, as step 6 gives it on the real table.
  await page.getByRole('button', { name: 'Evaluate at t′', exact: true }).click();
  await expect(fig.locator('output[data-k="unrolled-t-prime"]')).toHaveText('0.3169');
  await expect(fig.locator('output[data-k="unrolled-spline"]')).toHaveText('(4.2060, 1.2545)');
  await expect(fig.locator('output[data-k="unrolled-point"]')).toHaveCount(0);
  // Watson: not on the ruler until the playback starts; then his s, as the app moves him.
  await expect(fig.locator('output[data-k="unrolled-watson"]')).toHaveCount(0);
  await page.evaluate(() => window.__arcpace!.clock.manual(true));
  await page.getByRole('button', { name: 'Play Watson' }).click();
  await page.evaluate(() => window.__arcpace!.dispatch({ type: 'seek', time: 3 }));
  await expect(fig.locator('output[data-k="unrolled-watson"]')).toHaveText('0.500');
  await page.screenshot({ path: `${shots}/unrolled-step-4.png` });
});
