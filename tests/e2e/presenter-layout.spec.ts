// Issue 18, items 16-18: in presenter mode at 1920×1080 and at 1280×720 at 150 % zoom, every lesson step
// shows its plots whole (inside their panel and the window, not cut by a scroll box) with no text drawn over
// them, and the table steps show the table's total row; at 1280×720 outside presenter mode the Lookup box
// shows all its steps and the canvas keeps its size when a caption grows.
import type { Page } from '@playwright/test';
import { expect, ready, shots, test } from './support.js';

interface Box { x: number; y: number; w: number; h: number }

/** Each visible plot canvas, the panel that holds it, and every visible text box that overlaps it. */
async function measure(page: Page): Promise<{ id: string; plot: Box; panel: Box; over: string[]; clipped: string | null }[]> {
  return page.evaluate(() => {
    const box = (el: Element) => { const r = el.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; };
    const visible = (el: Element) => { const r = el.getBoundingClientRect(); return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden'; };
    const texts = [...document.querySelectorAll('p, figcaption, .formula, .warnings, .legend, .lens-legend, .lookup ol, .lookup-controls, .playback, .readout, h2, .lesson-text')].filter(visible);
    return ['curve', 'speed-plot', 'profile', 'velocity'].map((id) => document.getElementById(id)!).filter(visible).map((c) => {
      const plot = c.getBoundingClientRect();
      const panel = c.closest('section, .stage, .side, .side-profile') as HTMLElement;
      const over = texts.filter((t) => !t.contains(c) && !c.contains(t)).filter((t) => {
        const r = t.getBoundingClientRect();
        const ix = Math.min(r.right, plot.right) - Math.max(r.left, plot.left), iy = Math.min(r.bottom, plot.bottom) - Math.max(r.top, plot.top);
        return ix > 2 && iy > 2;
      }).map((t) => `${t.tagName.toLowerCase()}${t.id ? `#${t.id}` : ''}.${t.className}`);
      // Clipped: an ancestor that hides overflow (or scrolls) and ends before the canvas does, or the window.
      let clipped: string | null = plot.bottom > innerHeight + 1 || plot.right > innerWidth + 1 ? 'the window' : null;
      for (let a = c.parentElement; a && !clipped; a = a.parentElement) {
        const st = getComputedStyle(a);
        if (st.overflowY !== 'visible' || st.overflowX !== 'visible') {
          const r = a.getBoundingClientRect();
          if (plot.bottom > r.bottom + 1 || plot.top < r.top - 1 || plot.right > r.right + 1) clipped = `${a.tagName.toLowerCase()}.${a.className}`;
        }
      }
      return { id: c.id, plot: box(c), panel: box(panel), over, clipped };
    });
  });
}

for (const [width, height, scale] of [[1920, 1080, 1], [1280, 720, 1.5]] as const) {
  test(`presenter mode at ${width}×${height}${scale !== 1 ? ' at 150 %' : ''}: every step's plots whole, no text on a plot, the table's total in view`, async ({ browser }) => {
    const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: scale });
    const page = await context.newPage();
    await page.goto('/');
    await ready(page);
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    for (let n = 1; n <= 10; n++) {
      await page.goto(`/#lesson/${n}`);
      await expect(page.locator('#lesson-counter')).toHaveText(`Step ${n} of 10`);
      await expect.poll(() => page.evaluate(() => window.__arcpace!.vm() !== null)).toBe(true);
      const at = `step ${n} at ${width}×${height}@${scale}`;
      // Step 9's profiles each say something else under the plots (a warning for the non-monotonic one).
      for (const choice of n === 9 ? [null, 'Custom', 'Keyframe timing', 'Non-monotonic', 'Discontinuous'] : [null]) {
        if (choice) await page.getByRole('button', { name: choice, exact: true }).click();
        const where = choice ? `${at}, ${choice}` : at;
        for (const m of await measure(page)) {
          expect(m.over, `${where}: text over #${m.id}`).toEqual([]);
          expect(m.clipped, `${where}: #${m.id} cut off`).toBe(null);
          expect(m.plot.h, `${where}: #${m.id} tall enough to read`).toBeGreaterThanOrEqual(60);
        }
      }
      // A step whose text speaks of the whole table shows its last row (the total) without scrolling.
      if ([4, 5, 6].includes(n)) {
        const last = await page.evaluate(() => {
          const scroller = document.getElementById('table-scroll')!, rows = window.__arcpace!.vm()!.table.table.rows;
          return { fits: scroller.scrollHeight <= scroller.clientHeight + 1, rows, height: scroller.clientHeight };
        });
        expect(last.fits, `${at}: all ${last.rows} rows of the table in view (${last.height} px)`).toBe(true);
      }
      // The speed plot keeps its key on the projector: the Watsons it draws, named in their colours (step 2:
      // only the segment-wise one, the one step 2 has introduced).
      if (n === 2 || n === 7) {
        await expect(page.locator('#speed-caption .c-seg')).toBeVisible();
        if (n === 2) await expect(page.locator('#speed-caption .c-spd')).toBeHidden();
        else await expect(page.locator('#speed-caption .c-spd')).toBeVisible();
      }
      if ((n === 9 || n === 4) && width === 1920) await page.screenshot({ path: `${shots}/presenter-layout-${n}-${width}.png` });
    }
    await context.close();
  });
}

test('at 1280×720: the Lookup box shows all its steps, the keyframe hint can be read whole, and the canvas keeps its size when the speed caption grows (issue 18, item 18)', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.goto('/');
  await ready(page);
  for (const kind of ['uniform', 'curvatureLimited', 'parabolicEase']) {
    await page.locator('#profile-kind').selectOption(kind);
    // The render follows the choice on the next frame: wait for it (CI's slower machine measured the frame before).
    if (kind === 'curvatureLimited') await expect(page.locator('#limit-legend')).toBeVisible();
    else await expect(page.locator('#limit-legend')).toBeHidden();
    const m = await page.evaluate(() => {
      const side = document.querySelector('.side')!.getBoundingClientRect();
      const steps = [...document.querySelectorAll('.lookup .steps li')].map((li) => li.getBoundingClientRect());
      const list = document.querySelector('.lookup .steps')!;
      return { count: steps.length, cut: steps.filter((r) => r.bottom > Math.min(side.bottom, innerHeight) + 1).length, scrolls: list.scrollHeight > list.clientHeight + 1 };
    });
    expect(m.count, kind).toBeGreaterThanOrEqual(5);
    expect(m.cut, `${kind}: lookup steps cut off`).toBe(0);
    expect(m.scrolls, `${kind}: the lookup steps scroll`).toBe(false);
    // The slow-in-bends colour legend sits above the Play row, not on it.
    const legend = await page.evaluate(() => {
      const l = document.getElementById('limit-legend')!, p = document.querySelector('.playback')!.getBoundingClientRect();
      return l.hidden ? null : { bottom: l.getBoundingClientRect().bottom, play: p.top };
    });
    if (kind === 'curvatureLimited') expect(legend && legend.bottom <= legend.play + 1, JSON.stringify(legend)).toBe(true);
  }
  // The hint under the keyframes: inside its panel once scrolled to, not clipped.
  const hint = page.locator('.controls .hint').last();
  await hint.scrollIntoViewIfNeeded();
  const clip = await hint.evaluate((el) => {
    const r = el.getBoundingClientRect(), p = el.closest('.panel')!.getBoundingClientRect();
    return { inside: r.top >= p.top - 1 && r.bottom <= p.bottom + 1, bottom: r.bottom, panel: p.bottom };
  });
  expect(clip.inside, `hint ${clip.bottom} within panel ${clip.panel}`).toBe(true);
  // The caption of the speed plot says more for Method 2 (its wobble) than for the exact method: the canvas stays.
  await page.locator('#profile-kind').selectOption('uniform');
  await expect(page.locator('#limit-legend')).toBeHidden();
  const height = () => page.locator('#curve').evaluate((c) => c.getBoundingClientRect().height);
  const captionLines = () => page.locator('#speed-caption').evaluate((c) => Math.round(c.getBoundingClientRect().height / parseFloat(getComputedStyle(c).lineHeight || '16')));
  const before = await height();
  await page.getByLabel('Method').selectOption('spline');
  await expect.poll(() => page.locator('#speed-caption').textContent()).toContain('wobble');
  expect(await height()).toBe(before);
  await page.getByLabel('Method').selectOption('lerp');
  await expect.poll(() => page.locator('#speed-caption').textContent()).toContain('chords');
  expect(await height()).toBe(before);
  expect(await captionLines()).toBeGreaterThan(0);
});
