// Linked highlighting (issue 21, its first piece): a Sample table row under the pointer or focused is marked
// (aria-selected) and its sample marked on the curve; a sample under the pointer on the curve marks its row
// and brings it into view; leaving clears both.
import { appState, expect, openFresh, shots, test } from './support.js';

test('a row hovered or focused in the Sample table marks its sample on the curve, and a sample hovered on the curve marks its row', async ({ page }) => {
  await openFresh(page);
  const row = page.locator('#sample-table tr[data-row="5"]');
  await row.hover();
  await expect(row).toHaveAttribute('aria-selected', 'true');
  await expect.poll(() => page.evaluate(() => window.__arcpace!.vm()!.scene.hover)).toBe(5);
  await page.screenshot({ path: `${shots}/linked-row-5.png` });
  // Leaving the table clears the mark.
  await page.mouse.move(5, 5);
  await expect(row).toHaveAttribute('aria-selected', 'false');
  await expect.poll(() => page.evaluate(() => window.__arcpace!.vm()!.scene.hover)).toBe(null);
  // Focus does the same, and the arrow keys move it.
  await row.click();
  await expect(row).toBeFocused();
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('#sample-table tr[data-row="6"]')).toHaveAttribute('aria-selected', 'true');
  await expect.poll(() => page.evaluate(() => window.__arcpace!.state().session.hover)).toEqual({ row: 6, from: 'table' });
  // From the curve: the pointer over a sample of the last segment (between keyframes, where no handle
  // covers it) marks that row and scrolls the table to it.
  const { x, y, last } = await page.evaluate(() => {
    const vm = window.__arcpace!.vm()!, t = vm.table.table, r = t.rows - 3, f = vm.frame;
    const [sx, sy] = f.toScreen(t.samples[2 * r]!, t.samples[2 * r + 1]!);
    const box = document.getElementById('curve')!.getBoundingClientRect();
    return { x: box.x + sx, y: box.y + sy, last: r };
  });
  await expect(page.locator(`#sample-table tr[data-row="${last}"]`)).not.toBeInViewport();
  await page.mouse.move(x + 3, y - 2);
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: last, from: 'curve' });
  const lastRow = page.locator(`#sample-table tr[data-row="${last}"]`);
  await expect(lastRow).toHaveAttribute('aria-selected', 'true');
  await expect(lastRow).toBeInViewport();
  await page.mouse.move(5, 5);
  await expect.poll(async () => (await appState(page)).session.hover).toBe(null);
});

test('a marked row shows on the plots: its s on s(t), and when each Watson passes it on the speed plot', async ({ page }) => {
  await openFresh(page);
  const inkPixels = () => page.locator('#speed-plot').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i]! < 40 && d[i + 1]! < 45 && d[i + 2]! < 55 && d[i + 3]! > 200) n++;
    return n;
  });
  const before = await inkPixels();
  await page.locator('#sample-table tr[data-row="5"]').hover();
  const vm = await page.evaluate(() => { const v = window.__arcpace!.vm()!; return { sp: v.speedPlot.hover, pr: v.profile.hover, s: v.table.table.normalized[5]!, seg: v.table.table.segment[5]!, t: v.table.table.t[5]! }; });
  // Row 5 is segment 1 at t = 0: the segment-wise Watson passes it at 1/4 of the time; under the uniform
  // profile the speed-controlled one at its normalized arc length.
  expect(vm.sp!.segment).toBeCloseTo((vm.seg + vm.t) / 4, 12);
  expect(vm.sp!.speed!).toBeCloseTo(vm.s, 9);
  expect(vm.pr).toEqual({ t: vm.sp!.speed, s: vm.s });
  await expect.poll(inkPixels).toBeGreaterThan(before + 20);
  await page.mouse.move(5, 5);
  await expect.poll(inkPixels).toBe(before);
});

test('a lookup step, a row number in the lesson and a chord on the curve mark the rows they come from', async ({ page }) => {
  await openFresh(page);
  // The Lookup panel's first step names rows 11 and 12 (s = 0.7): under the pointer, both are marked.
  const step = page.locator('#lookup-steps li').first();
  await expect(step).toContainText('between rows 11 and 12');
  await step.hover();
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: 11, to: 12, from: 'lookup' });
  for (const r of [11, 12]) await expect(page.locator(`#sample-table tr[data-row="${r}"]`)).toHaveAttribute('aria-selected', 'true');
  await expect(page.locator('#sample-table tr[data-row="13"]')).toHaveAttribute('aria-selected', 'false');
  await page.mouse.move(5, 5);
  await expect.poll(async () => (await appState(page)).session.hover).toBe(null);
  // By keyboard: the step takes the focus.
  await page.locator('#lookup-steps li').nth(2).focus();
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: 11, to: 12, from: 'lookup' });
  await page.locator('h1').click();
  // In step 5 the rows the text names (the printed table's 9 and 10).
  await page.goto('/#lesson/5');
  await page.locator('#lesson-text output[data-k="printed-rows"]').hover();
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: 9, to: 10, from: 'lookup' });
  await expect(page.locator('#sample-table tr[data-row="10"]')).toHaveAttribute('aria-selected', 'true');
  await page.screenshot({ path: `${shots}/linked-lesson-rows.png` });
  await page.mouse.move(5, 5);
  // In step 4 the chords are drawn: the middle of the chord from row 2 to row 3 marks both.
  await page.goto('/#lesson/4');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 4 of 10');
  const { x, y } = await page.evaluate(() => {
    const vm = window.__arcpace!.vm()!, t = vm.table.table, f = vm.frame;
    const [ax, ay] = f.toScreen(t.samples[4]!, t.samples[5]!), [bx, by] = f.toScreen(t.samples[6]!, t.samples[7]!);
    const box = document.getElementById('curve')!.getBoundingClientRect();
    return { x: box.x + (ax + bx) / 2, y: box.y + (ay + by) / 2 };
  });
  await page.mouse.move(x, y);
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: 2, to: 3, from: 'curve' });
  await expect(page.locator('#sample-table tr[data-row="3"]')).toHaveAttribute('aria-selected', 'true');
});

test('on a touch screen a tap on a Sample table row marks it and its sample, as focus does', async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await openFresh(page);
  await page.locator('#sample-table tr[data-row="3"]').tap();
  await expect(page.locator('#sample-table tr[data-row="3"]')).toHaveAttribute('aria-selected', 'true');
  await expect.poll(() => page.evaluate(() => window.__arcpace!.vm()!.scene.hover)).toBe(3);
  await page.locator('#lookup-steps li').first().tap();
  await expect.poll(async () => (await appState(page)).session.hover).toEqual({ row: 11, to: 12, from: 'lookup' });
  await context.close();
});

test('the speed plot ticks when the speed-controlled Watson passes each keyframe (motion.crossings), where he is then', async ({ page }) => {
  await openFresh(page);
  const ticks = await page.evaluate(() => window.__arcpace!.vm()!.speedPlot.ticks);
  expect(ticks.map((t) => t.label)).toEqual(['p1', 'p2', 'p3']);
  // At each tick's time the speed-controlled Watson is on that keyframe's segment start: segment k, t = 0.
  for (const [k, t] of ticks.entries()) {
    const at = await page.evaluate((x) => { const a = window.__arcpace!; const d = a.vm()!.derived; return d.controlled.paramAt(x * d.duration); }, t.x);
    expect(at.segment === k + 1 ? at.t : 1 - at.t).toBeLessThan(1e-9);
  }
  for (let i = 1; i < ticks.length; i++) expect(ticks[i]!.x).toBeGreaterThan(ticks[i - 1]!.x);
  // Drawn: green ink where the first tick is, at the top of the plot.
  const green = await page.locator('#speed-plot').evaluate((c: HTMLCanvasElement, x) => {
    const ctx = c.getContext('2d')!, dpr = c.width / c.clientWidth, ui = parseFloat(getComputedStyle(document.documentElement).fontSize) / 15;
    const left = 40 * ui, px = left + x * (c.clientWidth - left - 10);
    const d = ctx.getImageData(Math.round((px - 1) * dpr), Math.round(10 * dpr), Math.round(3 * dpr), Math.round(5 * dpr)).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i]! < 40 && d[i + 1]! > 120 && d[i + 2]! > 90 && d[i + 2]! < 150) n++;
    return n;
  }, ticks[0]!.x);
  expect(green).toBeGreaterThan(0);
});

test('Lanes: a pair at ±d drawn beside the curve, with their own lengths (left + right = twice the curve\'s, where they do not fold)', async ({ page }) => {
  await openFresh(page);
  await expect(page.locator('#lanes-legend')).toBeHidden();
  await page.getByLabel('Lanes', { exact: true }).check();
  await expect(page.locator('#lanes-legend')).toBeVisible();
  await expect(page.getByLabel('Lane half-width')).toHaveValue('0.1');
  const read = async () => Object.fromEntries(await Promise.all(['lane-left', 'lane-right', 'lane-curve'].map(async (id) => [id, Number(await page.locator(`#${id}`).textContent())])));
  const a = await read();
  // On a curve that turns by Δθ overall, the left lane is L − dΔθ and the right L + dΔθ: their mean is L.
  expect((a['lane-left'] + a['lane-right']) / 2).toBeCloseTo(a['lane-curve'], 3);
  expect(a['lane-left']).toBeLessThan(a['lane-curve']);
  expect(a['lane-right']).toBeGreaterThan(a['lane-curve']);
  // Drawn: the dashed lanes' colour beside the curve.
  expect(await page.evaluate(() => window.__arcpace!.vm()!.scene.lanes!.left.length)).toBeGreaterThan(20);
  // A wider pair: twice the difference from the curve.
  await page.getByLabel('Lane half-width').fill('0.2');
  await page.getByLabel('Lane half-width').press('Enter');
  await expect(page.locator('#lanes-width')).toHaveText('0.2');
  const b = await read();
  expect(b['lane-curve'] - b['lane-left']).toBeCloseTo(2 * (a['lane-curve'] - a['lane-left']), 3);
  // A width of 0 is not a lane pair: kept as it was.
  await page.getByLabel('Lane half-width').fill('0');
  await page.getByLabel('Lane half-width').press('Enter');
  expect((await appState(page)).session.lanes).toBe(0.2);
  await page.getByLabel('Lanes', { exact: true }).uncheck();
  await expect(page.locator('#lanes-legend')).toBeHidden();
  expect(await page.evaluate(() => window.__arcpace!.vm()!.scene.lanes)).toBe(null);
});
