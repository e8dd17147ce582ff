// The app as a teacher uses it at a projector: a default Watson that truly keeps his speed (and the lecture's
// 4-sample table, whose Watson visibly wobbles), a curve that fills the canvas, presenter mode, Watson facing
// where he goes, and a click on the curve that reads its arc length. Screenshots go to reports/screenshots/.
import type { Page } from '@playwright/test';
import { arcLengthPath, catmullRom, curvatureLimited } from '../../src/core/index.js';
import { LECTURE_KEYFRAMES } from '../fixtures/lecture.js';
import { appState, dispatch, expect, manualClock, openFresh, ready, seek, shots, shown, test } from './support.js';

const lecturePath = arcLengthPath(catmullRom(LECTURE_KEYFRAMES));

/** The speed-controlled Watson's speed readout at `count` equal times over one loop. */
async function speedsOverALoop(page: Page, count = 48): Promise<number[]> {
  await manualClock(page);
  const duration = (await appState(page)).doc.duration;
  const out: number[] = [];
  for (let i = 0; i < count; i++) {
    await seek(page, (i + 0.5) * (duration / count));
    out.push(await shown(page, '#spd-speed'));
  }
  return out;
}
const spread = (v: number[]) => (Math.max(...v) - Math.min(...v)) / (v.reduce((a, b) => a + b, 0) / v.length);

test('the default document\'s speed-controlled Watson keeps his speed to 1 %; the lecture\'s 4-sample table makes him wobble by more than 10 %', async ({ page }) => {
  await openFresh(page);
  expect((await appState(page)).doc.profile.kind).toBe('uniform');
  const steady = await speedsOverALoop(page);
  expect(spread(steady)).toBeLessThan(0.01);
  await expect(page.locator('#speed-caption')).toContainText('a steady');
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('lecture');
  await expect(page.getByRole('spinbutton', { name: 'Samples per segment' })).toHaveValue('4');
  await expect(page.getByLabel('Method')).toHaveValue('spline');
  const wobbly = await speedsOverALoop(page);
  expect(spread(wobbly)).toBeGreaterThan(0.1);
  // …and the caption says why, with the numbers of this curve.
  await expect(page.locator('#speed-caption')).toContainText('Method 2 lerps t′ between the table\'s rows');
  await page.screenshot({ path: `${shots}/lecture-preset-wobble.png` });
});

test('Fit curve frames the lecture curve to at least 60 % of the canvas width; zoom and pan work from the keyboard', async ({ page }) => {
  await openFresh(page);
  const canvas = page.getByRole('img', { name: 'Curve editor' });
  const span = async () => {
    const a = (await page.getByRole('button', { name: 'Keyframe p0', exact: true }).boundingBox())!;
    const b = (await page.getByRole('button', { name: 'Keyframe p4', exact: true }).boundingBox())!;
    return (b.x - a.x) / (await canvas.boundingBox())!.width;
  };
  await expect.poll(span).toBeGreaterThan(0.6);
  await page.getByRole('button', { name: 'Zoom out' }).click();
  await page.getByRole('button', { name: 'Zoom out' }).click();
  await expect.poll(span).toBeLessThan(0.6);
  await page.getByRole('button', { name: 'Fit curve' }).click();
  await expect.poll(span).toBeGreaterThan(0.6);
  // The canvas is a Tab stop of its own: + zooms in, arrows pan, 0 fits again. None of it is an Undo step.
  const before = (await appState(page)).doc.view;
  await canvas.focus();
  await page.keyboard.press('+');
  await page.keyboard.press('ArrowRight');
  const after = (await appState(page)).doc.view;
  expect(after.xmax - after.xmin).toBeLessThan(before.xmax - before.xmin);
  expect(after.xmin).toBeGreaterThan(before.xmin);
  await page.keyboard.press('0');
  await expect.poll(span).toBeGreaterThan(0.6);
  expect((await appState(page)).past).toHaveLength(0);
  // The wheel zooms about the pointer.
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await expect.poll(async () => { const v = (await appState(page)).doc.view; return v.xmax - v.xmin; }).toBeLessThan(after.xmax - after.xmin);
});

test('a click on the curve at p2 reads its arc length: s = segmentStarts[2] goes into "Look up arc length", and the table shows where', async ({ page }) => {
  await openFresh(page);
  const p2 = (await page.getByRole('button', { name: 'Keyframe p2', exact: true }).boundingBox())!;
  await page.mouse.click(p2.x + p2.width / 2, p2.y + p2.height / 2);
  await expect.poll(async () => Number(await page.getByLabel('Look up arc length').inputValue())).toBeCloseTo(lecturePath.segmentStarts[2]!, 3);
  await expect(page.locator('#picked')).toContainText(`so s = ${lecturePath.segmentStarts[2]!.toFixed(4)}`);
  await expect(page.locator('#picked')).toContainText(`arc length ${(lecturePath.segmentStarts[2]! * lecturePath.length).toFixed(4)}`);
  // The highlighted rows are the two whose normalized arc lengths enclose it.
  const enclosing = await page.locator('#sample-table tr.enclosing td:nth-child(5)').allTextContents();
  expect(enclosing).toHaveLength(2);
  const s2 = lecturePath.segmentStarts[2]!;
  expect(Number(enclosing[0])).toBeLessThanOrEqual(Number(s2.toFixed(4)));
  expect(Number(enclosing[1])).toBeGreaterThanOrEqual(Number(s2.toFixed(4)));
  // A click on the curve between keyframes, away from every handle, reads the arc length there.
  const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
  const vm = await page.evaluate(() => window.__arcpace!.vm()!.scene.points);
  const mid = [vm[2 * 30]!, vm[2 * 30 + 1]!];
  const at = await page.evaluate(([x, y]) => {
    const s = window.__arcpace!.state();
    const w = document.getElementById('curve')!.clientWidth, h = document.getElementById('curve')!.clientHeight;
    const v = s.doc.view, pad = 24;
    const scale = Math.min((w - 2 * pad) / (v.xmax - v.xmin), (h - 2 * pad) / (v.ymax - v.ymin));
    return [(w - (v.xmax - v.xmin) * scale) / 2 + (x! - v.xmin) * scale, (h + (v.ymax - v.ymin) * scale) / 2 - (y! - v.ymin) * scale];
  }, mid);
  await page.mouse.click(canvas.x + at[0]!, canvas.y + at[1]!);
  const picked = lecturePath.sAt(0, 30 / (await page.evaluate(() => window.__arcpace!.vm()!.scene.steps)));
  await expect.poll(async () => Number(await page.getByLabel('Look up arc length').inputValue())).toBeCloseTo(picked, 2);
  // Enter on a selected keyframe reads the arc length there too.
  await page.getByRole('button', { name: 'Keyframe p3', exact: true }).focus();
  await page.keyboard.press('Enter');
  await expect.poll(async () => Number(await page.getByLabel('Look up arc length').inputValue())).toBeCloseTo(lecturePath.segmentStarts[3]!, 3);
});

test('each Watson turns with the tangent where he is, mirrored rather than upside down when going left', async ({ page }) => {
  await openFresh(page);
  await dispatch(page, { type: 'load', doc: { ...(await appState(page)).doc, keyframes: [[0, 0], [4, 3], [8, 0], [4, -3], [0.5, -0.5]] } });
  await manualClock(page);
  for (const time of [0.5, 2, 3.7, 5.2]) {
    await seek(page, time);
    const sprites = await page.evaluate(() => window.__arcpace!.vm()!.scene.sprites);
    const s = await appState(page);
    const curve = catmullRom(s.doc.keyframes);
    const path = arcLengthPath(curve, { samplesPerSegment: s.doc.samplesPerSegment });
    const u = time / s.doc.duration;
    const at = path.paramAt(u);
    const v = curve.derivative(at.segment, at.t);
    const want = Math.atan2(v[1]!, v[0]!);
    const spd = sprites.find((x) => x.kind === 'speed')!;
    expect(spd.angle).toBeCloseTo(want, 6);
    expect(spd.mirrored).toBe(Math.cos(want) < 0);
    // On screen (y down) the sprite faces −angle; mirrored, it is turned by −angle − π: never upside down.
    expect(Math.abs(spd.rotation)).toBeLessThanOrEqual(Math.PI / 2 + 1e-9);
  }
  await page.screenshot({ path: `${shots}/watson-turns.png` });
});

for (const [width, height, scale] of [[1920, 1080, 1], [1280, 720, 1], [1280, 720, 1.5]] as const) {
  test(`presenter mode at ${width}×${height}${scale !== 1 ? ` at ${scale * 100} % zoom` : ''}: 24 px text on a 1920-wide screen, only what the step needs, no lesson step scrolls`, async ({ browser }) => {
    const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: scale });
    const page = await context.newPage();
    await page.goto('/');
    await ready(page);
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    await expect(page.getByRole('button', { name: 'Leave presenter mode' })).toBeVisible();
    // Body text, in device pixels: 24 at 1920×1080, and on a 1920×1080 screen at 150 % zoom (1280×720 CSS px).
    const bodyPx = await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('.stage')!).fontSize) * devicePixelRatio);
    if (width === 1920 || scale === 1.5) expect(bodyPx, `${width}×${height}@${scale}`).toBeGreaterThanOrEqual(24);
    // Editing controls and exports step aside.
    await expect(page.getByRole('region', { name: 'Controls' })).toBeHidden();
    await expect(page.getByRole('button', { name: 'Export JSON' })).toBeHidden();
    await page.screenshot({ path: `${shots}/presenter-${width}x${height}@${scale}.png` });
    for (let n = 1; n <= 10; n++) {
      await page.goto(`/#lesson/${n}`);
      await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
      const m = await page.evaluate(() => {
        const panel = document.querySelector<HTMLElement>('.lesson')!;
        const table = document.querySelector<HTMLElement>('.side-table .table-scroll');
        const p = document.querySelector('.lesson-text p');
        return {
          panel: panel.scrollHeight - panel.clientHeight,
          page: document.documentElement.scrollHeight - innerHeight,
          table: table && table.offsetParent ? table.scrollWidth - table.clientWidth : 0,
          text: p ? parseFloat(getComputedStyle(p).fontSize) * devicePixelRatio : 0,
          presenter: document.body.classList.contains('presenter'),
        };
      });
      const at = `step ${n} at ${width}×${height}@${scale}`;
      expect(m.presenter, at).toBe(true);
      expect(m.panel, `${at}: the lesson text scrolls`).toBe(0);
      expect(m.page, `${at}: the page scrolls`).toBeLessThanOrEqual(1);
      expect(m.table, `${at}: the table scrolls sideways`).toBe(0);
      if (width === 1920 || scale === 1.5) expect(m.text, `${at}: lesson text`).toBeGreaterThanOrEqual(24);
      if (width === 1920 && [2, 3, 5, 8].includes(n)) await page.screenshot({ path: `${shots}/presenter-lesson-${n}-${width}x${height}.png` });
    }
    await page.getByRole('button', { name: 'Leave presenter mode' }).click();
    await expect(page.getByRole('button', { name: 'Presenter mode' })).toBeVisible();
    await context.close();
  });
}

test('the P key toggles presenter mode, except while typing', async ({ page }) => {
  await openFresh(page);
  await page.locator('h1').click();
  await page.keyboard.press('p');
  await expect.poll(async () => (await appState(page)).session.presenter).toBe(true);
  await page.keyboard.press('p');
  await expect.poll(async () => (await appState(page)).session.presenter).toBe(false);
  await page.getByLabel('Duration (s)').focus();
  await page.keyboard.press('p');
  expect((await appState(page)).session.presenter).toBe(false);
});

test('the legend explains the ghost trails, the stats line agrees with the table, and Preset shows what it loaded', async ({ page }) => {
  await openFresh(page);
  await expect(page.locator('.legend')).toContainText('where he is every 1/24 of the time');
  await page.getByLabel('Segment ends (t = 1 rows)').uncheck();
  await expect(page.locator('#row-count')).toHaveText('17 rows');
  await expect(page.locator('#stats')).toContainText('17 rows');
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('loop');
  await expect(page.getByRole('combobox', { name: 'Preset' })).toHaveValue('loop');
  await expect(page.locator('#message')).toContainText('Loaded the preset "Closed loop"');
});

test('Slow in bends on the Lecture example: Watson stays under the limit at the tightest bend and reaches the top speed where the curve is straighter', async ({ page }) => {
  await openFresh(page);
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('lecture');
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('curvatureLimited');
  // The plan needs exact arc lengths: the method follows, and says so.
  await expect(page.getByLabel('Method')).toHaveValue('exact');
  await expect(page.locator('#message')).toContainText('Slow in bends plans on exact arc lengths');
  await page.getByRole('spinbutton', { name: 'Speed' }).fill('1.2');
  await page.getByRole('spinbutton', { name: 'Speed' }).press('Enter');
  await page.getByRole('spinbutton', { name: 'Max lateral acceleration' }).fill('0.5');
  await page.getByRole('spinbutton', { name: 'Max lateral acceleration' }).press('Enter');
  await page.getByRole('spinbutton', { name: 'Max acceleration' }).fill('1');
  await page.getByRole('spinbutton', { name: 'Max acceleration' }).press('Enter');
  await expect(page.locator('#limit-legend')).toBeVisible();
  await manualClock(page);
  // Walk the playback; at each moment the true speed is at most the limit shown; find the tightest point.
  const duration = await page.evaluate(() => window.__arcpace!.vm()!.playback.duration);
  const readings: { speed: number; limit: number }[] = [];
  for (let i = 1; i < 60; i++) {
    await dispatch(page, { type: 'seek', time: (i / 60) * duration, duration });
    await expect(page.locator('#time-out')).toHaveText(new RegExp(`^${((i / 60) * duration).toFixed(2)} s`));
    readings.push({ speed: await shown(page, '#spd-speed'), limit: await shown(page, '#spd-limit') });
  }
  for (const r of readings) expect(r.speed).toBeLessThanOrEqual(r.limit + 1e-3);
  const tightest = readings.reduce((a, b) => (b.limit < a.limit ? b : a));
  expect(tightest.limit).toBeLessThan(0.6);
  expect(tightest.speed).toBeLessThanOrEqual(tightest.limit + 1e-3);
  // Where the limit is the top speed, he gets there.
  expect(Math.max(...readings.map((r) => r.speed))).toBeCloseTo(1.2, 2);
  await page.screenshot({ path: `${shots}/slow-in-bends.png` });
});

test('step 10, beyond the lecture: the tightest bend, its limit and the plan\'s duration, from the core', async ({ page }) => {
  await page.goto('/#lesson/10');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 10 of 10');
  // The largest curvature: a dense scan, and both sides of each keyframe (where κ may jump: Catmull-Rom is C¹).
  let kMax = 0;
  for (let i = 0; i <= 20000; i++) kMax = Math.max(kMax, lecturePath.curvatureAt(i / 20000));
  for (const s of lecturePath.segmentStarts) kMax = Math.max(kMax, lecturePath.curvatureAt(s), lecturePath.curvatureAt(Math.max(0, s - 1e-12)));
  const val = (k: string) => page.locator(`#lesson-text output[data-k="${k}"]`);
  await expect.poll(async () => Number(await val('kappa-max').textContent())).toBeCloseTo(kMax, 3);
  await expect.poll(async () => Number(await val('limit-at-bend').textContent())).toBeCloseTo(Math.sqrt(0.5 / kMax), 3);
  await expect(val('constant-duration')).toHaveText((lecturePath.length / 1.2).toFixed(3));
  const plan = curvatureLimited(lecturePath, { maxSpeed: 1.2, maxLateralAcceleration: 0.5, maxAcceleration: 1 });
  await expect(val('plan-duration')).toHaveText(plan.duration.toFixed(3));
});

test('under a touch screen\'s coarse pointer every handle, button and checkbox is at least 44 px to hit (issue 18)', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, hasTouch: true });
  const page = await context.newPage();
  await page.goto('/');
  await expect.poll(() => page.evaluate(() => window.__arcpace?.vm() != null)).toBe(true);
  expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
  const small = await page.evaluate(() => {
    const out: string[] = [];
    const shown = (el: Element) => { const r = el.getBoundingClientRect(); return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden'; };
    for (const b of document.querySelectorAll<HTMLElement>('button:not(.handle), select, .file-button')) {
      if (!shown(b)) continue;
      const r = b.getBoundingClientRect();
      if (r.width < 44 - 0.5 || r.height < 44 - 0.5) out.push(`${b.getAttribute('aria-label') ?? b.textContent?.trim()} ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
    }
    for (const c of document.querySelectorAll<HTMLInputElement>('input[type="checkbox"]')) {
      if (!shown(c)) continue;
      const target = c.closest('label') ?? c, r = target.getBoundingClientRect();
      if (r.height < 44 - 0.5) out.push(`checkbox ${c.id || c.name} ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
    }
    // A handle takes a touch anywhere within 20 px of its centre (the point a finger lands on).
    for (const h of document.querySelectorAll<HTMLElement>('.handle')) {
      if (!shown(h)) continue;
      const r = h.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;
      for (const [dx, dy] of [[20, 0], [-20, 0], [0, 20], [0, -20], [14, 14]] as [number, number][]) {
        const at = document.elementFromPoint(x + dx, y + dy);
        if (at !== h && !h.contains(at) && !(at instanceof HTMLElement && at.classList.contains('handle'))) out.push(`${h.getAttribute('aria-label')} misses (${dx}, ${dy}): ${at?.tagName}#${at?.id}`);
      }
    }
    return out;
  });
  expect(small).toEqual([]);
  await page.screenshot({ path: `${shots}/touch-1280x800.png` });
  // A touch 14 px off p3 grabs it: the keyframe moves, the view does not pan.
  const p3 = page.getByRole('button', { name: 'Keyframe p3', exact: true });
  const box = (await p3.boundingBox())!;
  const before = await page.evaluate(() => ({ view: window.__arcpace!.state().doc.view, p3: window.__arcpace!.state().doc.keyframes[3] }));
  const cx = box.x + box.width / 2 + 14, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 30, cy + 20, { steps: 4 });
  await page.mouse.up();
  const after = await page.evaluate(() => ({ view: window.__arcpace!.state().doc.view, p3: window.__arcpace!.state().doc.keyframes[3] }));
  expect(after.view).toEqual(before.view);
  expect(after.p3).not.toEqual(before.p3);
  await context.close();
});
