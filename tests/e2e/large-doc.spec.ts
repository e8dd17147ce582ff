// A document at the size the app accepts (2,000 keyframes, issue 17): the Keyframes table shows the rows in
// view and stays usable (scroll, type, a keyframe selected on the canvas brought into view), and a drag ends
// with the same table and curve as a fresh load of its result; mid-drag, the curve drawn from the kept
// bitmap plus the moved segments is the curve a fresh load draws.
import type { Browser, Page } from '@playwright/test';
import { appState, dispatch, expect, openFresh, test } from './support.js';

/** A smooth random walk of n keyframes (the benchmark's), as a catmullRom document at 16 samples per segment. */
async function loadWalk(page: Page, n: number, keyframes?: number[][]): Promise<void> {
  await page.evaluate(([count, given]) => {
    const h = window.__arcpace!, s = h.state();
    let keys = given as number[][] | null;
    if (!keys) {
      let x = 0, y = 0, a = 0, seed = 7;
      const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
      keys = [];
      for (let i = 0; i < (count as number); i++) { a += (rnd() - 0.5) * 1.2; x += 10 * Math.cos(a); y += 10 * Math.sin(a); keys.push([x, y]); }
    }
    h.dispatch({ type: 'load', doc: { ...s.doc, keyframes: keys as never, tangents: keys.map(() => [1, 0]) as never, curve: { ...s.doc.curve, type: 'catmullRom' }, samplesPerSegment: 16, method: 'exact' } });
    h.dispatch({ type: 'fit' });
  }, [n, keyframes ?? null] as const);
  await expect.poll(() => page.evaluate(() => window.__arcpace!.vm()?.doc.keyframes.length)).toBe(keyframes?.length ?? n);
}

/** The curve canvas's pixels, as a string of 0/1 per pixel: 1 where it is not the background. */
const ink = (page: Page) => page.evaluate(() => {
  const c = document.getElementById('curve') as HTMLCanvasElement;
  const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
  let out = '';
  for (let i = 0; i < d.length; i += 4) out += d[i + 3]! > 0 ? '1' : '0';
  return out;
});
const differing = (a: string, b: string) => { let n = 0; for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++; return n; };
const frames = (page: Page, n: number) => page.evaluate((k) => new Promise<void>((done) => { const step = (i: number) => (i === 0 ? done() : requestAnimationFrame(() => step(i - 1))); step(k); }), n);

/** A fresh page of its own (own storage), showing the document `keys`, at the same window size. */
async function freshOf(browser: Browser, keys: number[][]): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page = await context.newPage();
  await openFresh(page);
  await loadWalk(page, keys.length, keys);
  await frames(page, 3);
  return page;
}

test.use({ viewport: { width: 1440, height: 900 } });

test('the Keyframes table of 2,000 keyframes shows the rows in view, scrolls, keeps a field being typed in, and brings a selected keyframe into view', async ({ page }) => {
  await openFresh(page);
  await loadWalk(page, 2000);
  const rows = page.locator('#keyframes tbody tr:not(.spacer)');
  await expect.poll(() => rows.count()).toBeLessThan(60);
  await expect(page.locator('#keyframes')).toHaveAttribute('aria-rowcount', '2001');
  await expect(page.getByLabel('p0 x', { exact: true })).toBeVisible();
  await expect(page.getByLabel('p1999 x', { exact: true })).toHaveCount(0);
  // Scrolled to the end: the last rows, with their values.
  const scroller = page.locator('#keyframes-scroll');
  await scroller.evaluate((el) => { el.scrollTop = el.scrollHeight; });
  const last = (await appState(page)).doc.keyframes[1999]!;
  await expect(page.getByLabel('p1999 x', { exact: true })).toBeInViewport();
  await expect(page.getByLabel('p1999 y', { exact: true })).toHaveValue(String(Number(last[1].toFixed(4))));
  expect(await rows.count()).toBeLessThan(60);
  // A field being typed in stays bound to its keyframe however far the table scrolls.
  await scroller.evaluate((el) => { el.scrollTop = 0; });
  const field = page.getByLabel('p3 x', { exact: true });
  await field.fill('123.5');
  await scroller.evaluate((el) => { el.scrollTop = el.scrollHeight; });
  await frames(page, 2);
  await expect(field).toBeFocused();
  await expect(field).toHaveValue('123.5');
  // (and the table still holds only the rows in view, with the one being typed in)
  expect(await rows.count()).toBeLessThan(60);
  await expect(page.getByLabel('p1999 x', { exact: true })).toBeInViewport();
  await field.press('Enter');
  await expect.poll(async () => (await appState(page)).doc.keyframes[3]![0]).toBe(123.5);
  // A keyframe selected on the canvas (its handle focused) is brought into view in the table.
  await page.getByRole('button', { name: 'Keyframe p1200', exact: true }).focus();
  await dispatch(page, { type: 'select', index: 1200 });
  await expect(page.getByLabel('p1200 x', { exact: true })).toBeInViewport();
  await expect(page.locator('#keyframes tr.selected th')).toHaveText('p1200');
});

test('a drag on 2,000 keyframes ends with the table and curve of a fresh load of its result; mid-drag the curve is drawn as a fresh load draws it', async ({ page, browser }) => {
  await openFresh(page);
  await loadWalk(page, 2000);
  await frames(page, 3);
  const start = (await appState(page)).doc.keyframes;
  const k = 1000, p = start[k]!;
  await dispatch(page, { type: 'dragBegin', target: `key ${k}` });
  // Far out first (its segments then some 50 px long), then back the other way in small steps: a curve
  // kept from an earlier frame of the drag would still show the far segments.
  const moves = [[400, -300], ...Array.from({ length: 10 }, (_, i) => [300 - i * 40, -200 + i * 30])];
  for (const [dx, dy] of moves) {
    await dispatch(page, { type: 'dragMove', edit: { type: 'moveKeyframe', index: k, point: [p[0] + dx!, p[1] + dy!] } });
    await frames(page, 1);
  }
  await frames(page, 2);
  // Mid-drag: the kept bitmap and the moved segments against a fresh page's whole curve.
  expect((await page.evaluate(() => window.__arcpace!.vm()!.scene.moving))?.ranges).toEqual([[998, 1001]]);
  const mid = await ink(page);
  const freshMid = await freshOf(browser, (await appState(page)).doc.keyframes.map((q) => [q[0], q[1]]));
  const want = await ink(freshMid);
  await freshMid.context().close();
  expect(want.length).toBe(mid.length);
  // (0 here; strokes that overlap at the moved segments' ends could be drawn in another order: a few pixels.
  // A kept curve with the far segments in it differs by some 200, one without the moved ones by some 20.)
  expect(differing(mid, want)).toBeLessThan(10);
  await dispatch(page, { type: 'dragCommit' });
  await frames(page, 3);
  const end = await appState(page);
  const freshEnd = await freshOf(browser, end.doc.keyframes.map((q) => [q[0], q[1]]));
  // The table and the curve as a fresh load has them.
  const table = (pg: Page) => pg.evaluate(() => {
    const t = window.__arcpace!.vm()!.table.table;
    return { rows: t.rows, arc: Array.from(t.arcLength), samples: Array.from(t.samples) };
  });
  expect(await table(page)).toEqual(await table(freshEnd));
  expect(differing(await ink(page), await ink(freshEnd))).toBe(0);
  const cells = (pg: Page) => pg.locator('#sample-table tbody tr[data-row]').allTextContents();
  expect(await cells(page)).toEqual(await cells(freshEnd));
  await freshEnd.context().close();
});
