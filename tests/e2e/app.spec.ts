// The classroom app, end to end in Chromium: editing, the live table, lookup, playback, profiles, undo,
// and refusal of bad imports. Screenshots go to reports/screenshots/.
import type { Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { addressHolds, appState, dispatch, drag, expect, manualClock, openFresh, seek, shots, shown, test } from './support.js';

test.beforeEach(async ({ page }) => {
  await openFresh(page);
  // The first render has happened: tests read its values as their starting point.
  await expect(page.locator('#row-count')).toHaveText('20 rows');
});

const table = (page: Page) => page.getByRole('table', { name: 'Sample table' });
const rowCells = async (page: Page, row: number) => table(page).locator(`tr[data-row="${row}"] td`).allTextContents();
const keyframe = (page: Page, i: number) => page.getByRole('button', { name: `Keyframe p${i}`, exact: true });
const samples = (page: Page) => page.getByRole('spinbutton', { name: 'Samples per segment' });

async function setSamples(page: Page, n: number) {
  await samples(page).fill(String(n));
  await samples(page).press('Enter');
  await expect(samples(page)).toHaveValue(String(n));
}

test('the lecture example opens with its table, lookup and both Watsons', async ({ page }) => {
  await expect(keyframe(page, 4)).toBeVisible();
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  await expect(page.getByLabel('Segment-wise Watson')).toContainText('segment 0');
  await expect(page.getByRole('combobox', { name: 'Preset' })).toHaveValue('lectureExact');
  await page.screenshot({ path: `${shots}/lecture-1280x720.png` });
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.screenshot({ path: `${shots}/lecture-1920x1080.png` });
});

test('dragging a keyframe changes its Sample table rows and Keyframes values, live', async ({ page }) => {
  // Rows 10..14 are segment 2 (4 samples per segment with ends): they move when p2 moves.
  const before = await rowCells(page, 12);
  const g = await drag(page, 'Keyframe p2', 0, -60);
  await expect.poll(async () => (await rowCells(page, 12))[5]).not.toBe(before[5]);
  await g.finish();
  await expect.poll(async () => (await rowCells(page, 12))[3]).not.toBe(before[3]);
  await expect.poll(async () => Number(await page.getByLabel('p2 y').inputValue())).toBeGreaterThan(1.3);
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  await page.screenshot({ path: `${shots}/after-drag.png` });
});

test('typing a keyframe moves it; Escape during a drag cancels it; undo reverts a drag', async ({ page }) => {
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  await expect(keyframe(page, 1)).toHaveAttribute('title', /0\.500\)/);
  const g = await drag(page, 'Keyframe p3', 40, 40);
  await page.keyboard.press('Escape');
  await g.finish();
  await expect(page.getByLabel('p3 x')).toHaveValue('4.6');
  const h = await drag(page, 'Keyframe p3', 50, 0);
  await h.finish();
  await expect.poll(async () => Number(await page.getByLabel('p3 x').inputValue())).toBeGreaterThan(4.7);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p3 x')).toHaveValue('4.6');
  await page.keyboard.press('Control+Shift+Z');
  await expect.poll(async () => Number(await page.getByLabel('p3 x').inputValue())).toBeGreaterThan(4.7);
  await page.keyboard.press('Control+Z');
  await page.keyboard.press('Control+Z');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.85');
});

test('Delete or an arrow key during a drag edits nothing, and Undo after the drag reaches the state before it', async ({ page }) => {
  const before = (await appState(page)).doc.keyframes;
  const g = await drag(page, 'Keyframe p2', 30, -50);
  await expect.poll(async () => (await appState(page)).doc.keyframes[2]![1]).toBeGreaterThan(1.3);
  await page.keyboard.press('Delete');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Control+ArrowUp');
  await page.mouse.move(g.x + 40, g.y - 60, { steps: 3 });
  await g.finish();
  const after = (await appState(page)).doc.keyframes;
  // p2 was not deleted, p3 did not jump to the pointer, and nothing else moved.
  expect(after).toHaveLength(5);
  expect(after[3]).toEqual(before[3]);
  expect(after[2]![1]).toBeGreaterThan(1.3);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await appState(page)).doc.keyframes).toEqual(before);
});

test('keyboard: the keyframes are one Tab stop; arrows move between them, Ctrl+arrows nudge on a 0.01 grid, Delete removes one', async ({ page }) => {
  const tabStops = await page.locator('#handles .handle[tabindex="0"]').count();
  expect(tabStops).toBe(1);
  await keyframe(page, 0).focus();
  await page.keyboard.press('ArrowRight');
  await expect(keyframe(page, 1)).toBeFocused();
  await expect(keyframe(page, 1)).toHaveAttribute('tabindex', '0');
  await page.keyboard.press('Control+ArrowUp');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.86');
  await page.keyboard.press('Control+Shift+ArrowUp');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.9');
  await page.keyboard.press('Control+ArrowLeft');
  await expect(page.getByLabel('p1 x')).toHaveValue('2.99');
  await page.keyboard.press('Delete');
  await expect(keyframe(page, 4)).toHaveCount(0);
  await expect(page.locator('#row-count')).toHaveText('15 rows');
  const canvas = page.getByRole('img', { name: 'Curve editor' });
  const box = (await canvas.boundingBox())!;
  await page.mouse.dblclick(box.x + box.width * 0.35, box.y + box.height * 0.3);
  await expect(keyframe(page, 4)).toHaveCount(1);
  await expect(page.locator('#row-count')).toHaveText('20 rows');
});

test('Hermite: a tangent handle is dragged or nudged with the arrow keys, and Undo takes it back', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('hermite');
  const tangent = async (i: number) => (await appState(page)).doc.tangents[i]!;
  const m = page.getByRole('button', { name: 'Tangent m2', exact: true });
  await expect(m).toBeVisible();
  const before = await tangent(2);
  const row = await rowCells(page, 12);
  await m.focus();
  await page.keyboard.press('ArrowUp');
  // One step of the handle (1/200 of the view's width) is three of the tangent, which sits at p + m/3.
  await expect.poll(async () => (await tangent(2))[1]! - before[1]!).toBeGreaterThan(0);
  const after = await tangent(2);
  expect(after[0]).toBe(before[0]);
  await expect.poll(async () => (await rowCells(page, 12))[5]).not.toBe(row[5]);
  await page.keyboard.press('Shift+ArrowLeft');
  await expect.poll(async () => (await tangent(2))[0]!).toBeLessThan(before[0]!);
  const nudged = await tangent(2);
  // As the app writes numbers: three decimals, and no "-0.000".
  const f3 = (v: number) => (Math.abs(v) < 5e-4 ? 0 : v).toFixed(3);
  await expect(m).toHaveAttribute('title', `Tangent m2: (${f3(nudged[0]!)}, ${f3(nudged[1]!)})`);
  const g = await drag(page, 'Tangent m2', 30, 0);
  await g.finish();
  await expect.poll(async () => (await tangent(2))[0]!).toBeGreaterThan(nudged[0]!);
  for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(() => tangent(2)).toEqual(before);
  // A keyframe added by double-click gets its own tangent; no keyframe button keeps a tangent's look.
  const canvas = page.getByRole('img', { name: 'Curve editor' });
  const box = (await canvas.boundingBox())!;
  await page.mouse.dblclick(box.x + box.width * 0.35, box.y + box.height * 0.3);
  await expect(page.getByRole('button', { name: /^Tangent m\d+$/ })).toHaveCount(6);
  for (let i = 0; i <= 5; i++) await expect(keyframe(page, i)).not.toHaveClass(/tangent/);
});

test('samples per segment sets the row count: segments × (n + 1) with segment ends, × n + 1 without', async ({ page }) => {
  for (const n of [1, 7, 16, 256]) {
    await setSamples(page, n);
    await expect(page.locator('#row-count')).toHaveText(`${4 * (n + 1)} rows`);
  }
  await setSamples(page, 4);
  await page.getByLabel('Segment ends (t = 1 rows)').uncheck();
  await expect(page.locator('#row-count')).toHaveText('17 rows');
  await expect(page.locator('#stats')).toContainText('17 rows');
});

test('looking up 0.7 spells out the lecture\'s steps with live numbers', async ({ page }) => {
  await page.getByLabel('Method').selectOption('spline');
  await page.getByLabel('Segment ends (t = 1 rows)').uncheck();
  await page.getByLabel('Look up arc length').fill('0.7');
  const steps = page.getByRole('region', { name: 'Lookup' }).locator('li');
  await expect(steps).toHaveCount(5);
  // The real Catmull-Rom table puts 0.7 between rows 9 and 10, as the lecture's does.
  await expect(steps.nth(0)).toContainText('between rows 9 and 10');
  await expect(steps.nth(1)).toContainText('Inverse lerp: f =');
  await expect(steps.nth(2)).toContainText('Method 1 (LERP): p =');
  await expect(steps.nth(3)).toContainText('on segment 2');
  await expect(table(page).locator('tr.enclosing')).toHaveCount(2);
  await expect(table(page).locator('tr.enclosing').first()).toHaveAttribute('data-row', '9');
  await page.getByRole('region', { name: 'Lookup' }).screenshot({ path: `${shots}/lookup.png` });
});

test('playing: both Watsons move; under the uniform profile only the speed-controlled one keeps its speed', async ({ page }) => {
  await page.getByLabel('Duration (s)').fill('4');
  await page.getByLabel('Duration (s)').press('Enter');
  await manualClock(page);
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  const seg: number[] = [], spd: number[] = [], segments = new Set<string>();
  for (let i = 0; i < 12; i++) {
    const t0 = (await appState(page)).session.time;
    await page.evaluate(() => window.__arcpace!.clock.advance(1 / 3));
    await expect.poll(async () => (await appState(page)).session.time).toBeCloseTo((t0 + 1 / 3) % 4, 6);
    await expect(page.locator('#time-out')).toHaveText(new RegExp(`^${((t0 + 1 / 3) % 4).toFixed(2)} s`));
    seg.push(await shown(page, '#seg-speed'));
    spd.push(await shown(page, '#spd-speed'));
    segments.add((await page.locator('#spd-segment').textContent())!);
  }
  await page.getByRole('button', { name: 'Pause' }).click();
  expect(segments.size).toBeGreaterThan(1);
  const spread = (v: number[]) => (Math.max(...v) - Math.min(...v)) / (v.reduce((a, b) => a + b, 0) / v.length);
  expect(spread(spd)).toBeLessThan(0.01);
  expect(spread(seg)).toBeGreaterThan(0.3);
  await page.screenshot({ path: `${shots}/playing.png` });
});

test('scrubbing shows the exact frame', async ({ page }) => {
  const time = page.getByRole('slider', { name: 'Time' });
  await time.fill('3');
  await expect(page.locator('#time-out')).toHaveText('3.00 s / 6.00 s');
  // Half the time under the uniform profile is half the way: s = 0.5.
  await expect(page.locator('#spd-s')).toHaveText('0.500');
  await expect(page.locator('#seg-segment')).toHaveText('2');
  await expect(page.locator('#seg-t')).toHaveText('0.000');
});

test('dragging a profile handle changes the plot and the motion; a broken guideline is named', async ({ page }) => {
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('parabolicEase');
  await page.getByRole('slider', { name: 'Time' }).fill('1');
  await expect(page.locator('#time-out')).toHaveText('1.00 s / 6.00 s');
  await expect(page.locator('#formula')).toContainText('(1 + 0.750 − 0.250) = 1.3333; now: t = 0.167');
  const sBefore = await page.locator('#spd-s').textContent();
  const plot = page.getByRole('img', { name: 'Speed profile' });
  const pixelsBefore = await plot.screenshot();
  const g = await drag(page, 'Profile handle t1', 60, 0);
  await g.finish();
  await expect.poll(async () => (await plot.screenshot()).equals(pixelsBefore)).toBe(false);
  await expect(page.locator('#formula')).toContainText('vMax = 2 / (1 +');
  await expect(page.locator('#spd-s')).not.toHaveText(sBefore ?? '');
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('custom');
  const h = await drag(page, 'Profile handle 3', 0, 150);
  await h.finish();
  await expect(page.locator('#profile-warnings')).toContainText('Not monotonic');
  await page.locator('.side').screenshot({ path: `${shots}/profile-warning.png` });
});

test('a bad import is refused with a message a teacher can act on, and nothing is lost', async ({ page }) => {
  await page.getByLabel('p0 x').fill('1.5');
  await page.getByLabel('p0 x').press('Enter');
  const cases: [string, string, RegExp][] = [
    ['not-json.json', '{ oops', /not an arcpace document: it is not valid JSON/],
    ['wrong.json', JSON.stringify({ version: 1, keyframes: 'abc' }), /This file is not an arcpace document: it has no curve\./],
    ['nan.json', '{"version":1,"curve":{"type":"polyline","ends":"duplicate","closed":false,"graph":{"fn":"cos","x0":0,"x1":1,"segments":2}},"keyframes":[[0,0],[1,NaN]]}', /not valid JSON/],
    ['huge.json', JSON.stringify({ version: 1, curve: { type: 'polyline', ends: 'duplicate', closed: false, graph: { fn: 'cos', x0: 0, x1: 1, segments: 2 } }, keyframes: Array.from({ length: 100000 }, (_, i) => [i, 0]) }), /at most 2000 points|too large/],
    ['html.json', JSON.stringify({ version: 1, title: '<img src=x onerror=alert(1)>', curve: { type: '<b>bold</b>' } }), /The curve type the text "<b>bold<\/b>" is not one arcpace knows/],
  ];
  for (const [name, text, message] of cases) {
    await page.locator('#import-json').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
    await expect(page.getByRole('alert').first()).toContainText(message);
    await expect(page.getByRole('alert').first()).toContainText('Your document is unchanged');
    await expect(page.getByLabel('p0 x')).toHaveValue('1.5');
  }
  await expect(page.locator('img[src=x]')).toHaveCount(0);
  await page.screenshot({ path: `${shots}/import-refused.png` });
});

test('export JSON and import it back; export the table as CSV', async ({ page }) => {
  await page.getByLabel('p2 y').fill('1.6');
  await page.getByLabel('p2 y').press('Enter');
  const [json] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON' }).click()]);
  const text = await (await json.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
  expect(JSON.parse(text).keyframes[2]).toEqual([4, 1.6]);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export table CSV' }).click()]);
  const lines = (await (await csv.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'))).trim().split('\n');
  expect(lines[0]).toBe('row,segment,t,arcLength,normalized,x,y');
  expect(lines).toHaveLength(21);
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await page.locator('#import-json').setInputFiles({ name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect(page.getByLabel('p2 y')).toHaveValue('1.6');
});

test('presets: cos(x), the closed loop, and the 200-keyframe curve', async ({ page }) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await expect(page.locator('#row-count')).toHaveText('40 rows');
  await page.screenshot({ path: `${shots}/preset-cos.png` });
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('loop');
  await expect(page.getByLabel('Closed curve (loop)')).toBeChecked();
  await page.screenshot({ path: `${shots}/preset-loop.png` });
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  await expect(keyframe(page, 199)).toHaveCount(1);
  await expect(page.locator('#row-count')).toHaveText(`${199 * 17} rows`);
  // Far down a large table, the rows around the lookup are scrolled into view (the scroller was clamped
  // to the old content's height before).
  await seek(page, 12);
  await expect(table(page).locator('tr.enclosing').first()).toBeInViewport();
  expect(Number(await table(page).locator('tr.enclosing').first().getAttribute('data-row'))).toBeGreaterThan(900);
  await page.screenshot({ path: `${shots}/preset-random.png` });
});

test('per-frame work while dragging a keyframe of the 200-keyframe curve (reported, not asserted)', async ({ page }, info) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  await page.evaluate(() => { window.__arcpace!.frames.length = 0; });
  const g = await drag(page, 'Keyframe p100', 30, -40, 60);
  await g.finish();
  const frames = await page.evaluate(() => window.__arcpace!.frames);
  const ms = frames.map((f) => f.ms).sort((a, b) => a - b);
  const report = {
    frames: ms.length,
    partialRebuilds: frames.filter((f) => f.rebuilt === 'partial').length,
    medianMs: ms[Math.floor(ms.length / 2)],
    p95Ms: ms[Math.floor(ms.length * 0.95)],
    maxMs: ms[ms.length - 1],
  };
  writeFileSync('reports/drag-frames.json', JSON.stringify(report, null, 2));
  info.annotations.push({ type: 'per-frame work', description: JSON.stringify(report) });
  console.log('per-frame work while dragging (200 keyframes):', JSON.stringify(report));
  expect(report.frames).toBeGreaterThan(5);
  expect(report.partialRebuilds).toBeGreaterThan(0);
});

test('editing a Bézier control point the chain does not use changes nothing and breaks nothing', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('bezier');
  await expect(page.locator('#notice')).toContainText('using the first 4 of 5');
  await page.getByLabel('b4 y').fill('2');
  await page.getByLabel('b4 y').press('Enter');
  await page.getByLabel('b0 y').fill('0.5');
  await page.getByLabel('b0 y').press('Enter');
  await expect(table(page).locator('tr[data-row="0"] td').nth(5)).toHaveText('(1.0000, 0.5000)');
});

test('Space ticks a focused checkbox instead of starting playback; elsewhere it plays and pauses', async ({ page }) => {
  const loop = page.getByLabel('Loop playback');
  await expect(loop).toBeChecked();
  await loop.focus();
  await page.keyboard.press(' ');
  await expect(loop).not.toBeChecked();
  // The keydown handler runs at once, so playback would already be on if Space had reached it.
  expect((await appState(page)).session.playing).toBe(false);
  await page.getByRole('slider', { name: 'Time' }).focus();
  await page.keyboard.press(' ');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.keyboard.press(' ');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await page.locator('h1').click();
  await page.keyboard.press(' ');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.keyboard.press(' ');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
});

test('number fields show the value in use: out of range is clamped and said, not a number is refused', async ({ page }) => {
  const spp = samples(page);
  await spp.fill('100000');
  await spp.press('Enter');
  await expect(spp).toHaveValue('4096');
  await expect(page.getByRole('alert').first()).toContainText('Samples per segment takes a whole number from 1 to 4096: 100000 became 4096.');
  await expect(page.locator('#row-count')).toHaveText(`${4 * 4097} rows`);
  await spp.fill('');
  await spp.press('Enter');
  await expect(spp).toHaveValue('4096');
  await expect(page.getByRole('alert').first()).toContainText('Samples per segment must be a number; kept 4096.');
  const duration = page.getByLabel('Duration (s)');
  await duration.fill('0');
  await duration.press('Enter');
  await expect(duration).toHaveValue('0.5');
  await expect(page.getByRole('alert').first()).toContainText('Duration takes 0.5 to 600 seconds: 0 became 0.5.');
  await expect(page.locator('#time-out')).toHaveText('0.00 s / 0.50 s');
  const lookup = page.getByLabel('Look up arc length');
  await lookup.fill('2');
  await lookup.press('Enter');
  await expect(lookup).toHaveValue('1');
});

test('an error message can be dismissed, and goes by itself when the document next changes', async ({ page }) => {
  const spp = samples(page);
  await spp.fill('');
  await spp.press('Enter');
  const alert = page.locator('#message');
  await expect(alert).toContainText('must be a number');
  await page.getByRole('button', { name: 'Dismiss message' }).click();
  await expect(alert).toBeHidden();
  await spp.fill('');
  await spp.press('Enter');
  await expect(alert).toBeVisible();
  await page.getByLabel('Method').selectOption('lerp');
  await expect(alert).toBeHidden();
});

test('a keyframe dragged past the canvas edge stays on the canvas, where it can be grabbed again', async ({ page }) => {
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  const g = await drag(page, 'Keyframe p2', -2000, -2000, 12);
  await g.finish();
  const handle = keyframe(page, 2);
  await expect.poll(async () => (await handle.boundingBox())!.x).toBeLessThan(canvas.x + 30);
  const box = (await handle.boundingBox())!;
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  expect(cx).toBeGreaterThanOrEqual(canvas.x);
  expect(cy).toBeGreaterThanOrEqual(canvas.y);
  const h = await drag(page, 'Keyframe p2', 200, 150);
  await h.finish();
  await expect.poll(async () => (await handle.boundingBox())!.x).toBeGreaterThan(cx + 150);
});

test('switching to a graph y = f(x) says the keyframes were replaced, and Undo brings them back', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('graph');
  await expect(page.locator('#message')).toContainText('your keyframes were replaced: Undo brings them back');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  await expect(page.getByLabel('Curve type')).toHaveValue('catmullRom');
});

test('from the keyboard, Preset and Curve type apply on Enter, not at every arrow key', async ({ page }) => {
  const preset = page.getByRole('combobox', { name: 'Preset' });
  await preset.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  expect((await appState(page)).past.length).toBe(0);
  await page.keyboard.press('Enter');
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Curve type')).toHaveValue('catmullRom');
  const type = page.getByLabel('Curve type');
  await type.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await page.getByLabel('Method').focus();
  // Left without Enter: nothing applied (the undone preset is still there to redo), and the select shows the type in use.
  await expect(type).toHaveValue('catmullRom');
  const s = await appState(page);
  expect(s.future.length).toBe(1);
  expect(s.doc.curve.type).toBe('catmullRom');
  await type.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Enter');
  await expect(type).toHaveValue('centripetal');
  await expect(page.getByRole('button', { name: 'Redo' })).toBeDisabled();
});

test('focus stays on the page when a control disables itself: the last Undo, Next on the last step', async ({ page }) => {
  await page.getByLabel('Method').selectOption('lerp');
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toBeEnabled();
  await undo.focus();
  await page.keyboard.press('Enter');
  await expect(undo).toBeDisabled();
  await expect(page.getByRole('button', { name: 'Redo' })).toBeFocused();
  await page.goto('/#lesson/9');
  await page.getByRole('button', { name: 'Next', exact: true }).focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 10 of 10');
  await expect(page.getByRole('button', { name: 'Previous', exact: true })).toBeFocused();
  await page.locator('#lesson-leave').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#lesson-toggle')).toBeFocused();
});

test('a Keyframes field shows the value in use: a cleared field refills, a huge one is clamped, said, and kept in view', async ({ page }) => {
  const y = page.getByLabel('p1 y');
  await y.fill('');
  await y.press('Enter');
  await expect(y).toHaveValue('0.85');
  await expect(page.locator('#message')).toContainText('p1 y must be a number; kept 0.85.');
  await y.fill('1e9');
  await y.press('Enter');
  await expect(y).toHaveValue('1000000');
  await expect(page.locator('#message')).toContainText('p1 y takes −1000000 to 1000000: 1e9 became 1000000.');
  await expect.poll(async () => (await appState(page)).doc.view.ymax).toBeGreaterThan(1e6);
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  await expect.poll(async () => (await keyframe(page, 1).boundingBox())!.y).toBeGreaterThanOrEqual(canvas.y);
  const handle = (await keyframe(page, 1).boundingBox())!;
  expect(handle.y + handle.height / 2).toBeLessThanOrEqual(canvas.y + canvas.height);
  await page.getByRole('checkbox', { name: 'Accuracy lens' }).check();
  await page.getByLabel('ε, largest position error allowed').fill('0');
  await page.getByLabel('ε, largest position error allowed').press('Enter');
  await expect(page.locator('#message')).toContainText('ε must be a positive number');
  await page.getByLabel('ε, largest position error allowed').fill('0.01');
  await page.getByLabel('ε, largest position error allowed').press('Enter');
  await expect(page.locator('#message')).toBeHidden();
});

test('double-click on a Bézier chain adds an on-curve point with its two handles, and the chain keeps its end', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('bezier');
  await expect(page.locator('#stats')).toContainText('1 segment ·');
  const keys = async () => (await appState(page)).doc.keyframes;
  const before = await keys();
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  const p1 = (await keyframe(page, 1).boundingBox())!;
  await page.mouse.dblclick(p1.x + p1.width / 2 + 20, Math.min(canvas.y + canvas.height - 10, p1.y + 40));
  await expect(page.locator('#stats')).toContainText('2 segments ·');
  const after = await keys();
  expect(after).toHaveLength(before.length + 3);
  expect(after[6]).toEqual(before[3]);
  expect(after[7]).toEqual(before[4]);
  expect(after[0]).toEqual(before[0]);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator('#stats')).toContainText('1 segment ·');
});

test('a large document stays within the row limit, and even the 200-keyframe preset, edited, travels in a link', async ({ page, browser }) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  const spp = samples(page);
  await spp.fill('999');
  await spp.press('Enter');
  await expect(spp).toHaveValue('999');
  // On the canvas itself, not on one of the 200 handles: the point nearest its centre where the canvas is hit.
  const at = await page.evaluate(() => {
    const r = document.getElementById('curve')!.getBoundingClientRect();
    for (let d = 0; d < 200; d += 4) {
      for (const [dx, dy] of [[d, 0], [-d, 0], [0, d], [0, -d]] as const) {
        const x = r.x + r.width / 2 + dx, y = r.y + r.height / 2 + dy;
        if (document.elementFromPoint(x, y)?.id === 'curve') return [x, y] as const;
      }
    }
    return [r.x + r.width / 2, r.y + r.height / 2] as const;
  });
  await page.mouse.dblclick(at[0], at[1]);
  await expect(keyframe(page, 200)).toHaveCount(1);
  // 201 keyframes allow at most floor(200 000 / 201) − 1 = 994 samples per segment.
  await expect(spp).toHaveValue('994');
  // Compressed, without what can be derived, it fits in the address: another browser opens it.
  await addressHolds(page, (d) => d.keyframes.length === 201);
  expect(new URL(page.url()).searchParams.get('doc')!.startsWith('z.')).toBe(true);
  const other = await browser.newPage();
  await other.goto(page.url());
  await expect(other.getByRole('button', { name: 'Keyframe p200', exact: true })).toHaveCount(1);
  await expect(other.getByRole('spinbutton', { name: 'Samples per segment' })).toHaveValue('994');
  await other.close();
  await page.reload();
  await expect(keyframe(page, 200)).toHaveCount(1);
  await expect(spp).toHaveValue('994');
});

test('a document whose view box is too small to draw opens, widened, instead of hanging the page', async ({ page }) => {
  const doc = (await appState(page)).doc;
  const tiny = { ...doc, view: { xmin: 1, xmax: 1.0000000000000002, ymin: 0, ymax: 1 } };
  const param = Buffer.from(JSON.stringify(tiny)).toString('base64url');
  await page.goto(`/?doc=${param}`);
  await expect.poll(() => page.evaluate(() => window.__arcpace?.vm() != null)).toBe(true);
  await expect(page.locator('#message')).toContainText('too small to draw');
  const view = (await appState(page)).doc.view;
  expect(view.xmax - view.xmin).toBeGreaterThan(1e-3);
  // The plain address opens too (the document saved in this tab is the widened one).
  await page.goto('/');
  await expect.poll(() => page.evaluate(() => window.__arcpace?.vm() != null)).toBe(true);
  await dispatch(page, { type: 'zoom', factor: 1e-9 });
  await expect(page.getByRole('img', { name: 'Curve editor' })).toBeVisible();
  await seek(page, 1);
});

test('in a small window, keyframes panned far off the canvas do not make the page wider', async ({ page }) => {
  await page.setViewportSize({ width: 600, height: 500 });
  await openFresh(page);
  const width = () => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  const before = await width();
  await dispatch(page, { type: 'pan', dx: -1000, dy: 0 });
  await expect.poll(async () => (await appState(page)).doc.view.xmin).toBeLessThan(-100);
  await page.getByRole('button', { name: 'Keyframe p4', exact: true }).focus();
  expect(await width()).toBeLessThanOrEqual(Math.max(0, before));
});

test('the Sample table shrinking under a scrolled-down view while it plays draws again (no exception frame after frame)', async ({ page }) => {
  // Found in review: with a lookup set and the playback running, the table does not jump to its highlight, so
  // its old scroll position can lie below a table made much shorter.
  await dispatch(page, { type: 'samplesPerSegment', value: 64 });
  await dispatch(page, { type: 'lookup', value: 0.3 });
  await dispatch(page, { type: 'play' });
  const scroller = page.locator('#table-scroll');
  await scroller.evaluate((el) => { el.scrollTop = el.scrollHeight; });
  await expect.poll(() => scroller.evaluate((el) => el.scrollTop)).toBeGreaterThan(2000);
  await dispatch(page, { type: 'samplesPerSegment', value: 1 });
  // The rows in view once the browser has clamped the scroll position (the console-error check of every
  // test also holds: no TypeError frame after frame).
  await expect(page.locator('#sample-table tbody tr[data-row]').first()).toBeVisible();
  await expect(page.locator('#row-count')).toHaveText(/rows/);
  await dispatch(page, { type: 'pause' });
});
