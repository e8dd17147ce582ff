// Lesson mode, end to end: every step, its key numbers (the lecture's printed ones, and live ones checked
// against the core), Previous / Next / arrow keys / the URL hash, and leaving the lesson giving back the
// user's own document with its undo history. Screenshots go to reports/screenshots/.
import type { Page } from '@playwright/test';
import {
  arcLengthPath, buildSampleTable, catmullRom, graph, locate, parabolicEase, paramAt, pointAtLerp, pointAtSpline,
  sampleTableFromRows,
} from '../../src/core/index.js';
import { LECTURE_KEYFRAMES, LECTURE_ROWS, LECTURE_ROWS_WITH_ENDS } from '../fixtures/lecture.js';
import { appState, clearStorage, expect, ready, shots, test } from './support.js';


test.beforeEach(async ({ page }) => {
  await clearStorage(page);
});

const val = (page: Page, k: string) => page.locator(`#lesson-text output[data-k="${k}"]`).first();
const num = async (page: Page, k: string) => Number(await val(page, k).textContent());
const point = async (page: Page, k: string) => (await val(page, k).textContent())!.replace(/[()]/g, '').split(',').map(Number);
const f4 = (v: number) => v.toFixed(4);

const lectureCurve = catmullRom(LECTURE_KEYFRAMES);

async function open(page: Page, step: number) {
  await page.goto(`/#lesson/${step}`);
  await expect(page.locator('#lesson-counter')).toHaveText(`Step ${step} of 10`);
}

test('Previous / Next, the arrow keys and the URL walk all ten steps', async ({ page }) => {
  await page.goto('/');
  await ready(page);
  await page.getByRole('button', { name: 'Lesson', exact: true }).click();
  await expect(page).toHaveURL(/#lesson\/1$/);
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Previous' })).toBeDisabled();
  const titles: string[] = [];
  for (let n = 1; n <= 10; n++) {
    await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
    await expect(page).toHaveURL(new RegExp(`#lesson/${n}$`));
    titles.push((await page.locator('#lesson-title').textContent())!);
    await page.screenshot({ path: `${shots}/lesson-${n}-1280x720.png` });
    if (n < 10) await page.getByRole('button', { name: 'Next', exact: true }).click();
  }
  await expect(page.getByRole('button', { name: 'Next', exact: true })).toBeDisabled();
  expect(new Set(titles).size).toBe(10);
  // Arrow keys, with the focus on the page (not in an input).
  await page.locator('#lesson-title').click();
  await page.keyboard.press('ArrowLeft');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 9 of 10');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 10 of 10');
  // The browser's Back button goes back a step.
  await page.goBack();
  await expect(page.locator('#lesson-counter')).toHaveText('Step 9 of 10');
  await page.setViewportSize({ width: 1920, height: 1080 });
  for (const n of [1, 3, 5, 6, 8]) {
    await open(page, n);
    await page.screenshot({ path: `${shots}/lesson-${n}-1920x1080.png` });
  }
});

test('step 1: the summed chords converge on the true length of cos(x), both live from the core', async ({ page }) => {
  await open(page, 1);
  const cos = graph(Math.cos, 0, 2 * Math.PI, 1, { derivative: (x) => -Math.sin(x) });
  const exact = arcLengthPath(cos).length;
  await expect(val(page, 'exact')).toHaveText(exact.toFixed(6));
  for (const n of [4, 16, 100]) {
    await page.getByRole('slider', { name: 'Number of chords' }).fill(String(n));
    await expect(val(page, 'chords')).toHaveText(String(n));
    const sum = buildSampleTable(cos, { samplesPerSegment: n, segmentEnds: false }).totalLength;
    await expect(val(page, 'sum')).toHaveText(sum.toFixed(6));
    expect(await num(page, 'sum')).toBeLessThan(exact);
  }
  expect(exact - (await num(page, 'sum'))).toBeLessThan(1e-3);
});

test('step 2: each segment takes the same time whatever its length; the speed is continuous at the keyframes', async ({ page }) => {
  await open(page, 2);
  const path = arcLengthPath(lectureCurve);
  const lengths = [0, 1, 2, 3].map((k) => (path.segmentStarts[k + 1]! - path.segmentStarts[k]!) * path.length);
  for (let k = 0; k < 4; k++) await expect(val(page, `seg-avg-${k}`)).toHaveText(f4(lengths[k]! / 1.5));
  await expect(val(page, 'speed-ratio')).toHaveText((Math.max(...lengths) / Math.min(...lengths)).toFixed(2));
  await expect(page.locator('#lesson-text')).toContainText('does not jump at the keyframes');
  await expect(page.locator('#lesson-text')).not.toContainText('jumps at every keyframe');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
});

test('step 3: "Next sample" builds the table row by row, with the core\'s numbers', async ({ page }) => {
  await open(page, 3);
  const table = buildSampleTable(lectureCurve, { samplesPerSegment: 4, segmentEnds: false });
  await expect(page.locator('#row-count')).toHaveText('1 of 17 rows');
  await expect(val(page, 'row')).toHaveText('0');
  for (let r = 1; r <= 5; r++) {
    await page.getByRole('button', { name: 'Next sample' }).click();
    await expect(page.locator('#row-count')).toHaveText(`${r + 1} of 17 rows`);
    await expect(val(page, 'row')).toHaveText(String(r));
    await expect(val(page, 'arc')).toHaveText(f4(table.arcLength[r]!));
    await expect(page.locator(`#sample-table tr[data-row="${r}"]`)).toBeVisible();
  }
  await expect(val(page, 'sample')).toHaveText(`(${f4(table.samples[10]!)}, ${f4(table.samples[11]!)})`);
  await page.screenshot({ path: `${shots}/lesson-3-row-5.png` });
  await page.getByRole('button', { name: 'Whole table' }).click();
  await expect(page.locator('#row-count')).toHaveText('17 rows');
  await expect(val(page, 'total')).toHaveText(f4(table.totalLength));
  await expect(page.getByRole('button', { name: 'Next sample' })).toBeDisabled();
});

test('step 4: normalized arc length is the table divided by its total', async ({ page }) => {
  await open(page, 4);
  const table = buildSampleTable(lectureCurve, { samplesPerSegment: 4, segmentEnds: false });
  await expect(val(page, 'total')).toHaveText(f4(table.totalLength));
  for (const r of [4, 9, 10]) await expect(val(page, `norm-${r}`)).toHaveText(f4(table.normalized[r]!));
  await expect(page.locator('#row-count')).toHaveText('17 rows');
});

test('step 5: Method 1 on the printed table gives 0.3975 and (4.21, 1.24); the real table beside it', async ({ page }) => {
  await open(page, 5);
  await expect(val(page, 'printed-rows')).toHaveText('9 and 10');
  await expect(val(page, 'printed-fraction')).toHaveText('0.3975');
  await expect(val(page, 'printed-point')).toHaveText('(4.21, 1.24)');
  const printed = sampleTableFromRows(LECTURE_ROWS);
  await expect(val(page, 'printed-fraction-exact')).toHaveText(f4(locate(printed, 0.7).fraction));
  await expect(val(page, 'printed-fraction-exact')).toHaveText('0.3977');
  const [x, y] = pointAtLerp(printed, 0.7);
  await expect(val(page, 'printed-point-exact')).toHaveText(`(${f4(x!)}, ${f4(y!)})`);
  const real = buildSampleTable(lectureCurve, { samplesPerSegment: 4, segmentEnds: false });
  const loc = locate(real, 0.7);
  await expect(val(page, 'real-rows')).toHaveText(`${loc.index} and ${loc.index + 1}`);
  expect(loc.index).toBe(9);
  await expect(val(page, 'real-fraction')).toHaveText(f4(loc.fraction));
  const rp = pointAtLerp(real, 0.7);
  await expect(val(page, 'real-point')).toHaveText(`(${f4(rp[0]!)}, ${f4(rp[1]!)})`);
  // The Sample table shows the printed table, with rows 9 and 10 highlighted.
  await expect(page.locator('#sample-table tr.enclosing').first()).toHaveAttribute('data-row', '9');
  // The Sample column to four places, as the lecture prints it (1.1875 is not rounded to 1.188).
  await expect(page.locator('#sample-table tr[data-row="9"] td').nth(5)).toHaveText('(4.1500, 1.2500)');
  await expect(page.locator('#sample-table tr[data-row="14"] td').nth(5)).toHaveText('(5.1000, 1.1875)');
});

test('the curve legend names only what a step draws', async ({ page }) => {
  const legend = page.locator('.legend');
  await open(page, 5);
  await expect(legend.getByText('segment-wise')).toBeHidden();
  await expect(legend.getByText('speed-controlled')).toBeHidden();
  await expect(legend.getByText('equal arc length')).toBeVisible();
  await open(page, 2);
  await expect(legend.getByText('segment-wise')).toBeVisible();
  await expect(legend.getByText('speed-controlled')).toBeHidden();
  await open(page, 7);
  await expect(legend.getByText('speed-controlled')).toBeVisible();
});

test('step 6: Method 2 gives t′ ≈ 0.3494 on segment 2 (the lecture prints 0.349375), then Catmull-Rom there', async ({ page }) => {
  await open(page, 6);
  await expect(val(page, 't-prime')).toHaveText('0.3494');
  await expect(val(page, 'segment')).toHaveText('2');
  await expect(val(page, 't-prime-lecture')).toHaveText('0.349375');
  const printed = sampleTableFromRows(LECTURE_ROWS_WITH_ENDS);
  const tp = paramAt(printed, 0.7);
  const p = lectureCurve.point(tp.segment, tp.t);
  await expect(val(page, 'spline-point')).toHaveText(`(${f4(p[0]!)}, ${f4(p[1]!)})`);
  const real = buildSampleTable(lectureCurve, { samplesPerSegment: 4 });
  await expect(val(page, 'real-t-prime')).toHaveText(f4(paramAt(real, 0.7).t));
  const rs = pointAtSpline(lectureCurve, real, 0.7);
  await expect(val(page, 'real-point')).toHaveText(`(${f4(rs[0]!)}, ${f4(rs[1]!)})`);
  await expect(val(page, 'exact-t-prime')).toHaveText(f4(arcLengthPath(lectureCurve).paramAt(0.7).t));
  await expect(page.locator('#row-count')).toHaveText('20 rows');
});

test('step 7: both Watsons; the speed-controlled one keeps length / duration', async ({ page }) => {
  await open(page, 7);
  await expect(val(page, 'controlled-speed')).toHaveText(f4(arcLengthPath(lectureCurve).length / 6));
  await expect(page.getByLabel('Segment-wise Watson')).toBeVisible();
  await expect(page.getByLabel('Speed-controlled Watson')).toBeVisible();
  // The lecture's own setting is one click away, and the step says why its Watson wobbles.
  await page.getByRole('button', { name: 'Method 2', exact: true }).click();
  await expect(page.getByRole('button', { name: 'Method 2', exact: true })).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => Number(await val(page, 'controlled-ripple-pct').textContent())).toBeGreaterThan(10);
  await expect(page.locator('#lesson-text')).toContainText('Watson wobbles');
  await page.getByRole('button', { name: 'Exact method' }).click();
  await expect(val(page, 'controlled-speed')).toHaveText(f4(arcLengthPath(lectureCurve).length / 6));
});

test('step 8: uniform, then parabolic ease with draggable t1 and t2 and live vMax, v(t), s(t)', async ({ page }) => {
  await open(page, 8);
  await expect(val(page, 'vmax')).toHaveText(f4(parabolicEase(0.25, 0.75).vMax));
  await page.getByRole('slider', { name: 'Time' }).fill('1');
  const e = parabolicEase(0.25, 0.75);
  await expect(val(page, 's-formula')).toHaveText(f4(e.distance(1 / 6)));
  await expect(val(page, 'v-formula')).toHaveText(f4(e.velocity(1 / 6)));
  const handle = page.getByRole('button', { name: 'Profile handle t1', exact: true });
  const box = (await handle.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  const { t1, t2 } = (await appState(page)).doc.profile;
  expect(t1).toBeGreaterThan(0.3);
  await expect(val(page, 't1')).toHaveText(t1.toFixed(3));
  await expect(val(page, 'vmax')).toHaveText(f4(parabolicEase(t1, t2).vMax));
  await expect(page.getByRole('button', { name: 'Parabolic ease' })).toHaveAttribute('aria-pressed', 'true');
  await page.getByRole('button', { name: 'Uniform' }).click();
  await expect(page.getByRole('button', { name: 'Uniform' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByRole('button', { name: 'Parabolic ease' })).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#lesson-text')).toContainText('s(t) = t');
  await expect(val(page, 'v')).toHaveText('1.0000');
});

test('step 9: other profiles, and the guideline warnings for a non-monotonic and a discontinuous one', async ({ page }) => {
  await open(page, 9);
  await expect(val(page, 'monotonic')).toHaveText('yes');
  for (const name of ['Custom', 'Keyframe timing']) {
    await page.getByRole('button', { name, exact: true }).click();
    await expect(val(page, 'monotonic')).toHaveText('yes');
  }
  await page.getByRole('button', { name: 'Non-monotonic' }).click();
  await expect(val(page, 'monotonic')).toHaveText('NO');
  await expect(page.locator('#lesson-text')).toContainText('Not monotonic');
  await expect(page.locator('#profile-warnings')).toContainText('Not monotonic');
  await page.getByRole('button', { name: 'Discontinuous' }).click();
  await expect(val(page, 'continuous')).toHaveText('NO');
  await expect(page.locator('#lesson-text')).toContainText('Not continuous');
  await page.screenshot({ path: `${shots}/lesson-9-discontinuous.png` });
});

test('leaving the lesson brings back the user\'s own document, and its undo still works', async ({ page }) => {
  await page.goto('/');
  await ready(page);
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  await page.getByRole('button', { name: 'Lesson', exact: true }).click();
  await page.getByRole('button', { name: 'Next', exact: true }).click();
  await page.getByRole('button', { name: 'Next', exact: true }).click();
  // An edit inside the lesson stays in the lesson.
  await page.getByRole('button', { name: 'Next sample' }).click();
  await page.getByRole('button', { name: 'Leave lesson' }).first().click();
  await expect(page.getByRole('region', { name: 'Lesson' })).toBeHidden();
  expect(new URL(page.url()).hash).toBe('');
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('p1 y')).toHaveValue('0.85');
  // The saved work survives a reload that lands in a lesson, too.
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  await expect.poll(() => page.evaluate(() => Object.keys(localStorage).some((k) => k.startsWith('arcpace.work.v2.') && localStorage.getItem(k)!.includes('[3,0.5]')))).toBe(true);
  await page.goto('/#lesson/4');
  await expect(page.locator('#lesson-counter')).toHaveText('Step 4 of 10');
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Leave lesson' }).first().click();
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
});

test('on a 1280×720 or 1366×768 projector no step scrolls, and at 1024×768 none scrolls sideways', async ({ page }) => {
  for (const [width, height] of [[1280, 720], [1366, 768]] as const) {
    await page.setViewportSize({ width, height });
    for (let n = 1; n <= 10; n++) {
      await open(page, n);
      const overflow = await page.evaluate(() => {
        const panel = document.querySelector<HTMLElement>('.lesson')!;
        const table = document.querySelector<HTMLElement>('.side-table .table-scroll');
        return {
          panel: panel.scrollHeight - panel.clientHeight,
          page: document.documentElement.scrollHeight - window.innerHeight,
          tableWidth: table && table.offsetParent ? table.scrollWidth - table.clientWidth : 0,
        };
      });
      const at = `step ${n} at ${width}×${height}`;
      expect(overflow.panel, `${at}: the text panel scrolls`).toBe(0);
      expect(overflow.tableWidth, `${at}: the sample table scrolls sideways`).toBe(0);
      expect(overflow.page, `${at}: the page scrolls`).toBeLessThanOrEqual(1);
    }
  }
  // A 1024-pixel laptop stacks the table under the lesson and the curve: it may scroll down, never sideways.
  await page.setViewportSize({ width: 1024, height: 768 });
  for (let n = 1; n <= 10; n++) {
    await open(page, n);
    const sideways = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    expect(sideways, `step ${n} at 1024×768 scrolls sideways`).toBeLessThanOrEqual(0);
  }
});

test('in the table steps at 1280×720 the curve stands above the table, wide enough to read: p1 to p4 (0.45 units) is at least 50 px tall', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  const centre = async (name: string) => {
    const b = (await page.getByRole('button', { name, exact: true }).boundingBox())!;
    return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  };
  for (const n of [3, 4, 5, 6]) {
    await open(page, n);
    const canvas = (await page.getByRole('img', { name: 'Curve editor' }).boundingBox())!;
    const table = (await page.getByRole('table', { name: 'Sample table' }).boundingBox())!;
    // Read once the fitted view has been drawn at this step's layout.
    await expect.poll(async () => (await centre('Keyframe p1')).y - (await centre('Keyframe p4')).y, `step ${n}`).toBeGreaterThan(50);
    expect(canvas.y + canvas.height, `step ${n}: the curve is above the table`).toBeLessThanOrEqual(table.y);
    expect(((await centre('Keyframe p4')).x - (await centre('Keyframe p0')).x) / canvas.width, `step ${n}`).toBeGreaterThan(0.6);
  }
  await page.screenshot({ path: `${shots}/lesson-5-table-layout.png` });
});

test('step 6 keeps working when a keyframe is deleted: the printed table is read on the lecture\'s curve', async ({ page }) => {
  await open(page, 6);
  await page.getByRole('button', { name: 'Keyframe p4', exact: true }).focus();
  await page.keyboard.press('Delete');
  await expect(page.getByRole('button', { name: 'Keyframe p4', exact: true })).toHaveCount(0);
  await page.getByRole('button', { name: 'Keyframe p3', exact: true }).focus();
  await page.keyboard.press('Delete');
  await expect(page.getByRole('button', { name: 'Keyframe p3', exact: true })).toHaveCount(0);
  // The lecture's part is unchanged; the real table's row follows the 2-segment curve on screen.
  await expect(page.locator('#lesson-text')).toContainText('the lecture\'s Catmull-Rom curve on segment 2');
  await expect(page.locator('#lesson-text')).toContainText('(4.2233, 1.2510)');
});
