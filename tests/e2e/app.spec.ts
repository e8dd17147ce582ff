// The classroom app, end to end in Chromium: editing, the live table, lookup, playback, profiles,
// persistence, undo and refusal of bad imports. Screenshots go to reports/screenshots/.
import type { Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { expect, openFresh, shots, test } from './support.js';

test.beforeEach(async ({ page }) => {
  await openFresh(page);
  await expect(page.getByRole('img', { name: 'Curve editor' })).toBeVisible();
  // The first render has happened: tests read its values as their starting point.
  await expect(page.locator('#row-count')).toHaveText('20 rows');
});

const table = (page: Page) => page.getByRole('table', { name: 'Sample table' });
const rowCells = async (page: Page, row: number) => table(page).locator(`tr[data-row="${row}"] td`).allTextContents();
const num = async (page: Page, id: string) => Number(await page.locator(`#${id}`).textContent());

async function drag(page: Page, name: string, dx: number, dy: number, steps = 8) {
  const handle = page.getByRole('button', { name, exact: true });
  const box = (await handle.boundingBox())!;
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps });
  return { x, y, finish: () => page.mouse.up() };
}

test('the lecture example opens with its table, lookup and both Watsons', async ({ page }) => {
  await expect(page.locator('#row-count')).toHaveText('20 rows');
  await expect(page.getByRole('button', { name: 'Keyframe p4' })).toBeVisible();
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  await expect(page.getByLabel('Segment-wise Watson')).toContainText('segment 0');
  await page.screenshot({ path: `${shots}/lecture-1280x720.png` });
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.screenshot({ path: `${shots}/lecture-1920x1080.png` });
});

test('dragging a keyframe changes its Sample table rows and Keyframes values, live', async ({ page }) => {
  // Rows 10..14 are segment 2 (4 samples per segment with ends): they move when p2 moves.
  const before = await rowCells(page, 12);
  const g = await drag(page, 'Keyframe p2', 0, -60);
  // The view updates on the next animation frame: poll for it.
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
  await expect(page.getByRole('button', { name: 'Keyframe p1' })).toHaveAttribute('title', /0\.500\)/);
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
  // The view updates on the next animation frame: poll for it.
  await expect.poll(async () => Number(await page.getByLabel('p3 x').inputValue())).toBeGreaterThan(4.7);
  await page.keyboard.press('Control+Z');
  await page.keyboard.press('Control+Z');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.85');
});

test('keyboard: arrows nudge the focused keyframe, Delete removes it, double-click adds one', async ({ page }) => {
  const p1 = page.getByRole('button', { name: 'Keyframe p1' });
  await p1.focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => Number(await page.getByLabel('p1 y').inputValue())).toBeGreaterThan(0.85);
  await page.keyboard.press('Delete');
  await expect(page.getByRole('button', { name: 'Keyframe p4' })).toHaveCount(0);
  await expect(page.locator('#row-count')).toHaveText('15 rows');
  const canvas = page.getByRole('img', { name: 'Curve editor' });
  const box = (await canvas.boundingBox())!;
  await page.mouse.dblclick(box.x + box.width * 0.35, box.y + box.height * 0.3);
  await expect(page.getByRole('button', { name: 'Keyframe p4' })).toHaveCount(1);
  await expect(page.locator('#row-count')).toHaveText('20 rows');
});

test('Hermite: a tangent handle is dragged or nudged with the arrow keys, and Undo takes it back', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('hermite');
  const tangent = async (i: number) => page.evaluate((k) => (window as unknown as { __arcpace: { store: () => { doc: { tangents: number[][] } } } }).__arcpace.store().doc.tangents[k]!, i);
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
  // The handle moves on the next frame: wait for it there before grabbing it.
  const nudged = await tangent(2);
  await expect(m).toHaveAttribute('title', `Tangent m2: (${nudged[0]!.toFixed(3)}, ${nudged[1]!.toFixed(3)})`);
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
  for (let i = 0; i <= 5; i++) await expect(page.getByRole('button', { name: `Keyframe p${i}`, exact: true })).not.toHaveClass(/tangent/);
});

test('samples per segment sets the row count: segments × (n + 1) with segment ends, × n + 1 without', async ({ page }) => {
  for (const n of [1, 7, 16, 256]) {
    await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill(String(n));
    await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
    await expect(page.locator('#row-count')).toHaveText(`${4 * (n + 1)} rows`);
  }
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('4');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
  await page.getByLabel('Segment ends (t = 1 rows)').uncheck();
  await expect(page.locator('#row-count')).toHaveText('17 rows');
});

test('looking up 0.7 spells out the lecture\'s steps with live numbers', async ({ page }) => {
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
  await page.getByLabel('Method').selectOption('exact');
  await page.getByLabel('Duration (s)').fill('4');
  await page.getByLabel('Duration (s)').press('Enter');
  await page.getByRole('button', { name: 'Play' }).click();
  const seg: number[] = [], spd: number[] = [], segments = new Set<string>();
  for (let i = 0; i < 12; i++) {
    await page.waitForTimeout(250);
    seg.push(await num(page, 'seg-speed'));
    spd.push(await num(page, 'spd-speed'));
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
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('parabolic');
  await page.getByRole('slider', { name: 'Time' }).fill('1');
  // Read the starting values once the parabolic profile at time 1 is on screen.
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

test('the work survives a reload, and the link carries it', async ({ page }) => {
  await page.getByLabel('p4 y').fill('2');
  await page.getByLabel('p4 y').press('Enter');
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('sine');
  await page.waitForTimeout(300);
  await page.reload();
  await expect(page.getByLabel('p4 y')).toHaveValue('2');
  await expect(page.getByRole('combobox', { name: 'Speed profile' })).toHaveValue('sine');
  // A fresh browser with only the URL gets the same document.
  const url = page.url();
  expect(url).toContain('?doc=');
  const other = await page.context().browser()!.newPage();
  await other.goto(url);
  await expect(other.getByLabel('p4 y')).toHaveValue('2');
  await other.close();
});

test('a bad import is refused with a message, and nothing is lost', async ({ page }) => {
  await page.getByLabel('p0 x').fill('1.5');
  await page.getByLabel('p0 x').press('Enter');
  const cases: [string, string, RegExp][] = [
    ['not-json.json', '{ oops', /not valid JSON/],
    ['wrong.json', JSON.stringify({ version: 1, keyframes: 'abc' }), /curve must be an object|keyframes must be a list/],
    ['nan.json', '{"version":1,"curve":{"type":"polyline","ends":"duplicate","closed":false,"graph":{"fn":"cos","x0":0,"x1":1,"segments":2}},"keyframes":[[0,0],[1,NaN]]}', /not valid JSON/],
    ['huge.json', JSON.stringify({ version: 1, curve: { type: 'polyline', ends: 'duplicate', closed: false, graph: { fn: 'cos', x0: 0, x1: 1, segments: 2 } }, keyframes: Array.from({ length: 100000 }, (_, i) => [i, 0]) }), /at most 2000 points|too large/],
    ['html.json', JSON.stringify({ version: 1, title: '<img src=x onerror=alert(1)>', curve: { type: '<b>bold</b>' } }), /curve.type must be one of/],
  ];
  for (const [name, text, message] of cases) {
    await page.locator('#import-json').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
    await expect(page.getByRole('alert')).toContainText(message);
    await expect(page.getByRole('alert')).toContainText('Your document is unchanged');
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
  await expect(page.getByRole('button', { name: 'Keyframe p199' })).toHaveCount(1);
  await expect(page.locator('#row-count')).toHaveText(`${199 * 17} rows`);
  await page.screenshot({ path: `${shots}/preset-random.png` });
});

test('per-frame work while dragging a keyframe of the 200-keyframe curve (reported, not asserted)', async ({ page }, info) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  await page.getByRole('button', { name: 'Keyframe p100' }).scrollIntoViewIfNeeded();
  await page.evaluate(() => { (window as unknown as { __arcpace: { frames: unknown[] } }).__arcpace.frames.length = 0; });
  const g = await drag(page, 'Keyframe p100', 30, -40, 60);
  await g.finish();
  const frames = await page.evaluate(() => (window as unknown as { __arcpace: { frames: { ms: number; rebuilt: string }[] } }).__arcpace.frames);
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

test('a dragged keyframe is saved when the drag ends, and survives a reload', async ({ page }) => {
  const g = await drag(page, 'Keyframe p2', 0, -60);
  await g.finish();
  await expect.poll(async () => Number(await page.getByLabel('p2 y').inputValue())).toBeGreaterThan(1.3);
  const y = await page.getByLabel('p2 y').inputValue();
  await page.waitForTimeout(300);
  await page.reload();
  await expect(page.getByLabel('p2 y')).toHaveValue(y);
});

test('editing a Bézier control point the chain does not use changes nothing and breaks nothing', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('bezier');
  await expect(page.locator('#notice')).toContainText('using the first 4 of 5');
  await page.getByLabel('b4 y').fill('2');
  await page.getByLabel('b4 y').press('Enter');
  await page.getByLabel('b0 y').fill('0.5');
  await page.getByLabel('b0 y').press('Enter');
  await expect(table(page).locator('tr[data-row="0"] td').nth(5)).toHaveText('(1.000, 0.500)');
});

test('a shared link opens its document, and Undo brings back the work saved in this browser', async ({ page }) => {
  await page.getByLabel('p0 y').fill('3');
  await page.getByLabel('p0 y').press('Enter');
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('loop');
  await page.waitForTimeout(300);
  const shared = page.url();
  // Back to my own work (undo saves it again), then open the link to the loop.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p0 y')).toHaveValue('3');
  await page.waitForTimeout(300);
  await page.goto(shared);
  await expect(page.getByLabel('Closed curve (loop)')).toBeChecked();
  await expect(page.getByRole('alert')).toContainText('Undo brings back the work saved in this browser');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p0 y')).toHaveValue('3');
});

test('choosing a preset during a lesson leaves the lesson and keeps the preset as your document', async ({ page }) => {
  await page.getByRole('button', { name: 'Lesson', exact: true }).click();
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeVisible();
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeHidden();
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await page.waitForTimeout(300);
  await page.reload();
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
});

test('Space ticks a focused checkbox instead of starting playback; elsewhere it plays and pauses', async ({ page }) => {
  const loop = page.getByLabel('Loop playback');
  await expect(loop).toBeChecked();
  await loop.focus();
  await page.keyboard.press(' ');
  await expect(loop).not.toBeChecked();
  // The keydown handler runs at once, so playback would already be on if Space had reached it.
  expect(await page.evaluate(() => (window as unknown as { __arcpace: { session: { playing: boolean } } }).__arcpace.session.playing)).toBe(false);
  // On the Time slider Space still plays.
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
  const spp = page.getByRole('spinbutton', { name: 'Samples per segment' });
  await spp.fill('100000');
  await spp.press('Enter');
  await expect(spp).toHaveValue('4096');
  await expect(page.getByRole('alert')).toContainText('Samples per segment takes a whole number from 1 to 4096: 100000 became 4096.');
  await expect(page.locator('#row-count')).toHaveText(`${4 * 4097} rows`);
  await spp.fill('');
  await spp.press('Enter');
  await expect(spp).toHaveValue('4096');
  await expect(page.getByRole('alert')).toContainText('Samples per segment must be a number; kept 4096.');
  const duration = page.getByLabel('Duration (s)');
  await duration.fill('0');
  await duration.press('Enter');
  await expect(duration).toHaveValue('0.5');
  await expect(page.getByRole('alert')).toContainText('Duration takes 0.5 to 600 seconds: 0 became 0.5.');
  await expect(page.locator('#time-out')).toHaveText('0.00 s / 0.50 s');
  const lookup = page.getByLabel('Look up arc length');
  await lookup.fill('2');
  await lookup.press('Enter');
  await expect(lookup).toHaveValue('1');
});

test('an error message can be dismissed, and goes by itself when the document next changes', async ({ page }) => {
  const spp = page.getByRole('spinbutton', { name: 'Samples per segment' });
  await spp.fill('');
  await spp.press('Enter');
  const alert = page.getByRole('alert');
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
  const handle = page.getByRole('button', { name: 'Keyframe p2', exact: true });
  await expect.poll(async () => (await handle.boundingBox())!.x).toBeLessThan(canvas.x + 30);
  const box = (await handle.boundingBox())!;
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  expect(cx).toBeGreaterThanOrEqual(canvas.x);
  expect(cy).toBeGreaterThanOrEqual(canvas.y);
  // And back: it can be dragged onto the curve again.
  const h = await drag(page, 'Keyframe p2', 200, 150);
  await h.finish();
  await expect.poll(async () => (await handle.boundingBox())!.x).toBeGreaterThan(cx + 150);
});

test('a reload straight after an edit keeps the edit', async ({ page }) => {
  const p1 = page.getByRole('button', { name: 'Keyframe p1' });
  await p1.focus();
  await page.keyboard.press('Shift+ArrowUp');
  // The address bar now carries this first edit…
  await expect(page).toHaveURL(/[?&]doc=/);
  const first = page.url();
  const firstY = Number(await page.getByLabel('p1 y').inputValue());
  // …and a second edit, reloaded in the same task (before the address's 150 ms update can run), must not
  // lose out to that older copy.
  await Promise.all([
    page.waitForEvent('load'),
    page.evaluate(() => {
      document.querySelector('.handle[aria-label="Keyframe p1"]')!.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', shiftKey: true, bubbles: true }));
      location.reload();
    }).catch(() => { /* the reload ends the evaluation */ }),
  ]);
  const saved = await page.evaluate(() => (JSON.parse(localStorage.getItem('arcpace.document.v1')!) as { keyframes: number[][] }).keyframes[1]![1]!);
  expect(saved - firstY).toBeGreaterThan(0.1);
  // No "Opened the document in the link, Undo brings back…": the address held this browser's own copy.
  expect(await page.getByRole('alert').isHidden()).toBe(true);
  await expect.poll(async () => Number(await page.getByLabel('p1 y').inputValue())).toBeCloseTo(saved, 3);
  // The address is brought up to date too.
  await expect.poll(() => page.url()).not.toBe(first);
});

test('Copy link in a lesson copies the step; an odd lesson address opens the nearest step and names it', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/#lesson/5');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 5 of 9');
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByRole('alert')).toContainText('it opens step 5 of the lesson');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(new URL(link).hash).toBe('#lesson/5');
  expect(new URL(link).search).toBe('');
  for (const [hash, step] of [['#lesson/0', 1], ['#lesson/12', 9], ['#lesson/abc', 1]] as const) {
    await page.goto(`/${hash}`);
    await expect(page.locator('#lesson-counter')).toHaveText(`Step ${step} of 9`);
    await expect(page).toHaveURL(new RegExp(`#lesson/${step}$`));
  }
});

test('switching to a graph y = f(x) says the keyframes were replaced, and Undo brings them back', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('graph');
  await expect(page.getByRole('alert')).toContainText('your keyframes were replaced: Undo brings them back');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  await expect(page.getByLabel('Curve type')).toHaveValue('catmullRom');
});

test('work displaced by a shared link survives an edit and a reload: Undo still brings it back', async ({ page }) => {
  // A link to another document (made here by choosing a preset and reading the address).
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('cos');
  await expect(page).toHaveURL(/[?&]doc=/);
  const link = page.url();
  // This browser's own work: the lecture example with Method 1.
  await openFresh(page);
  await page.getByLabel('Method').selectOption('lerp');
  await expect.poll(() => page.evaluate(() => localStorage.getItem('arcpace.document.v1') ?? '')).toContain('"lerp"');
  await page.goto(link);
  await expect(page.getByRole('alert')).toContainText('Undo brings back the work saved in this browser');
  await page.getByLabel('Method').selectOption('exact');
  await page.reload();
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  // The edit made on the link's document survived the reload too.
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('lerp');
  await expect(page.getByLabel('p2 x')).toHaveValue('4');
  // Undo, Redo, reload: one's own work is still one Undo away.
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await page.reload();
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Method')).toHaveValue('lerp');
});

test('from the keyboard, Preset and Curve type apply on Enter, not at every arrow key', async ({ page }) => {
  const preset = page.getByRole('combobox', { name: 'Preset' });
  await preset.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  // Browsing past 'Lecture example' to 'cos(x)' has loaded nothing yet.
  expect(await page.evaluate(() => (window as unknown as { __arcpace: { store: () => { past: unknown[] } } }).__arcpace.store().past.length)).toBe(0);
  await page.keyboard.press('Enter');
  await expect(page.getByLabel('Curve type')).toHaveValue('graph');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Curve type')).toHaveValue('catmullRom');
  const type = page.getByLabel('Curve type');
  await type.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await page.getByLabel('Method').focus();
  // Left without Enter: nothing applied (the undone preset is still there to redo), and the select shows the
  // type in use again.
  await expect(type).toHaveValue('catmullRom');
  expect(await page.evaluate(() => (window as unknown as { __arcpace: { store: () => { future: unknown[]; doc: { curve: { type: string } } } } }).__arcpace.store().future.length)).toBe(1);
  expect(await page.evaluate(() => (window as unknown as { __arcpace: { store: () => { doc: { curve: { type: string } } } } }).__arcpace.store().doc.curve.type)).toBe('catmullRom');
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
  await page.goto('/#lesson/8');
  await page.getByRole('button', { name: 'Next', exact: true }).focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 9 of 9');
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
  await expect(page.getByRole('alert')).toContainText('p1 y must be a number; kept 0.85.');
  await y.fill('1e9');
  await y.press('Enter');
  await expect(y).toHaveValue('1000000');
  await expect(page.getByRole('alert')).toContainText('p1 y takes −1000000 to 1000000: 1e9 became 1000000.');
  // The view widens to show it (in the document), and then the handle is drawn on the canvas.
  const viewTop = () => page.evaluate(() => (window as unknown as { __arcpace: { store: () => { doc: { view: { ymax: number } } } } }).__arcpace.store().doc.view.ymax);
  await expect.poll(viewTop).toBeGreaterThan(1e6);
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  await expect.poll(async () => (await page.getByRole('button', { name: 'Keyframe p1' }).boundingBox())!.y).toBeGreaterThanOrEqual(canvas.y);
  const handle = (await page.getByRole('button', { name: 'Keyframe p1' }).boundingBox())!;
  expect(handle.y + handle.height / 2).toBeLessThanOrEqual(canvas.y + canvas.height);
  // And ε's own error goes once ε is good again.
  await page.getByRole('checkbox', { name: 'Accuracy lens' }).check();
  await page.getByLabel('ε, largest position error allowed').fill('0');
  await page.getByLabel('ε, largest position error allowed').press('Enter');
  await expect(page.getByRole('alert')).toContainText('ε must be a positive number');
  await page.getByLabel('ε, largest position error allowed').fill('0.01');
  await page.getByLabel('ε, largest position error allowed').press('Enter');
  await expect(page.getByRole('alert')).toBeHidden();
});

test('double-click on a Bézier chain adds an on-curve point with its two handles, and the chain keeps its end', async ({ page }) => {
  await page.getByLabel('Curve type').selectOption('bezier');
  // The lecture's five points: b0…b3 make one segment, b4 is unused.
  await expect(page.locator('#stats')).toContainText('1 segment ·');
  const keys = () => page.evaluate(() => (window as unknown as { __arcpace: { store: () => { doc: { keyframes: number[][] } } } }).__arcpace.store().doc.keyframes);
  const before = await keys();
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  const p1 = (await page.getByRole('button', { name: 'Keyframe p1', exact: true }).boundingBox())!;
  await page.mouse.dblclick(p1.x + p1.width / 2 + 20, Math.min(canvas.y + canvas.height - 10, p1.y + 40));
  await expect(page.locator('#stats')).toContainText('2 segments ·');
  const after = await keys();
  expect(after).toHaveLength(before.length + 3);
  // The old end b3 is now b6, unchanged, and the unused point stays unused after it.
  expect(after[6]).toEqual(before[3]);
  expect(after[7]).toEqual(before[4]);
  expect(after[0]).toEqual(before[0]);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator('#stats')).toContainText('1 segment ·');
});

test('a large document stays within the row limit and out of the address, so it opens again after a reload', async ({ page }) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  const spp = page.getByRole('spinbutton', { name: 'Samples per segment' });
  await spp.fill('999');
  await spp.press('Enter');
  await expect(spp).toHaveValue('999');
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  await page.mouse.dblclick(canvas.x + canvas.width * 0.5, canvas.y + canvas.height * 0.5);
  await expect(page.getByRole('button', { name: 'Keyframe p200', exact: true })).toHaveCount(1);
  // 201 keyframes allow at most floor(200 000 / 201) − 1 = 994 samples per segment.
  await expect(spp).toHaveValue('994');
  // 201 keyframes are too many for an address (a server would refuse it, and the page would not load):
  // the address carries no document, the saved copy does, and Copy link says to export instead.
  await expect.poll(() => new URL(page.url()).searchParams.has('doc')).toBe(false);
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByRole('alert')).toContainText('too large for a link (201 keyframes)');
  await page.reload();
  await expect(page.getByRole('button', { name: 'Keyframe p200', exact: true })).toHaveCount(1);
  await expect(spp).toHaveValue('994');
});
