// The accuracy lens (error column, error colouring with its legend, speed ripple, samples needed for an ε,
// which must meet that ε when applied) and the exports (CSS animation that parses in the browser, PNG).
import type { Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { expect, openFresh, shots, test } from './support.js';

test.beforeEach(async ({ page }) => {
  await openFresh(page);
  await expect(page.getByRole('img', { name: 'Curve editor' })).toBeVisible();
});

const text = async (page: Page, id: string) => (await page.locator(`#${id}`).textContent())!;
/** The full-precision value behind a displayed figure. */
const value = async (page: Page, id: string) => Number(await page.locator(`#${id}`).getAttribute('data-value'));

async function setEps(page: Page, eps: string) {
  await page.getByLabel('ε, largest position error allowed').fill(eps);
  await page.getByLabel('ε, largest position error allowed').press('Enter');
}

test('the lens: error column, colour legend, ripple, and samples needed that meet ε when applied', async ({ page }, info) => {
  await page.getByRole('checkbox', { name: 'Accuracy lens' }).check();
  await expect(page.getByRole('region', { name: 'Accuracy lens figures' })).toBeVisible();
  await expect(page.locator('#lens-legend')).toBeVisible();
  // All seven columns, the Error column included, fit the side panel at 1280×720.
  await expect.poll(() => page.locator('.side-table .table-scroll').evaluate((el) => el.scrollWidth - el.clientWidth)).toBe(0);
  await expect(page.locator('#err-col')).toBeVisible();
  // An error in scientific notation, or 0 where the two solves agree to the last bit.
  await expect(page.locator('#sample-table tr[data-row="2"] td.error')).toHaveText(/^(\d\.\d\de[-+]\d+|0)$/);
  const figures: Record<string, unknown> = {};
  for (const method of ['lerp', 'spline', 'exact'] as const) {
    await page.getByLabel('Method').selectOption(method);
    await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('4');
    await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
    await expect(page.locator('#lens-ripple')).toHaveAttribute('data-for', `${method} 4`);
    const ripple4 = Number(await text(page, 'lens-ripple'));
    for (const eps of ['0.001', '0.000001']) {
      await setEps(page, eps);
      await expect(page.locator('#lens-needed')).toHaveAttribute('data-for', `${method} ${Number(eps)}`);
      // The exact method's positions do not come from the rows: where 1 is enough, the lens says any count is.
      if (method === 'exact' && (await text(page, 'lens-needed')).startsWith('any')) {
        await expect(page.locator('#lens-needed')).toHaveText('any (the exact method does not use the rows)');
        expect(await value(page, 'lens-max')).toBeLessThanOrEqual(Number(eps));
        continue;
      }
      await expect(page.locator('#lens-needed')).toHaveText(/^\d+$/);
      const n = Number(await text(page, 'lens-needed'));
      const apply = page.getByRole('button', { name: 'Use that many samples' });
      if (await apply.isEnabled()) await apply.click();
      await expect(page.getByRole('spinbutton', { name: 'Samples per segment' })).toHaveValue(String(n));
      const max = await value(page, 'lens-max');
      expect(await value(page, 'lens-needed-error')).toBe(max);
      expect(max, `${method} at n = ${n}`).toBeLessThanOrEqual(Number(eps));
      // One sample fewer is not enough (the search found the smallest n).
      if (n > 1) {
        await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill(String(n - 1));
        await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
        await expect(page.locator('#lens-max')).not.toHaveAttribute('data-value', String(max));
        expect(await value(page, 'lens-max')).toBeGreaterThan(Number(eps));
      }
      figures[`${method} ε=${eps}`] = { n, maxError: max, rippleAt4PerSegmentPct: ripple4 };
    }
  }
  writeFileSync('reports/lens-figures.json', JSON.stringify(figures, null, 2));
  info.annotations.push({ type: 'lens figures (lecture curve)', description: JSON.stringify(figures) });
  console.log('lens figures (lecture curve):', JSON.stringify(figures));
  await page.getByLabel('Method').selectOption('lerp');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('4');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
  await page.screenshot({ path: `${shots}/lens-1280x720.png` });
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.screenshot({ path: `${shots}/lens-1920x1080.png` });
});

test('the lens stays usable on the 200-keyframe preset', async ({ page }, info) => {
  await page.getByRole('combobox', { name: 'Preset' }).selectOption('random');
  await page.getByLabel('Method').selectOption('lerp');
  const started = Date.now();
  await page.getByRole('checkbox', { name: 'Accuracy lens' }).check();
  // Reported, not asserted (timings belong to the benchmark); the wait only bounds a hang.
  await expect(page.locator('#lens-needed')).toHaveText(/^\d+|more than/, { timeout: 20_000 });
  const ms = Date.now() - started;
  info.annotations.push({ type: 'lens on, 200 keyframes (ms)', description: String(ms) });
  console.log('lens on 200 keyframes, lerp, ε = 1e-3:', ms, 'ms, n =', await text(page, 'lens-needed'));
  await page.screenshot({ path: `${shots}/lens-random.png` });
  // The exact method's ripple is the distance truly travelled per frame, so it is ~0 even at the preset's
  // sharp bends (measured by straight lines between frames it read 85 %); Method 2 with 4 samples ripples.
  await page.getByLabel('Method').selectOption('exact');
  await expect(page.locator('#lens-ripple')).toHaveAttribute('data-for', /^exact /);
  expect(Number(await text(page, 'lens-ripple'))).toBeLessThan(0.01);
  await page.getByLabel('Method').selectOption('spline');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('4');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
  await expect(page.locator('#lens-ripple')).toHaveAttribute('data-for', 'spline 4');
  expect(Number(await text(page, 'lens-ripple'))).toBeGreaterThan(1);
});

async function downloaded(page: Page, button: string) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: button }).click()]);
  const bytes = Buffer.concat(await (await file.createReadStream()).toArray());
  return { name: file.suggestedFilename(), bytes };
}

test('Export CSS animation: a linear() easing and @keyframes that parse in the browser', async ({ page }) => {
  await page.getByRole('combobox', { name: 'Speed profile' }).selectOption('parabolicEase');
  const { name, bytes } = await downloaded(page, 'Export CSS animation');
  expect(name).toMatch(/\.css$/);
  const css = bytes.toString('utf8');
  expect(css).toContain('@keyframes arcpace-along');
  expect(css).toMatch(/animation-timing-function: linear\(0 0%, /);
  const result = await page.evaluate((text) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(text);
    const rules = [...sheet.cssRules];
    const along = rules.find((r): r is CSSStyleRule => r instanceof CSSStyleRule && r.selectorText === '.arcpace-along')!;
    const frames = rules.filter((r): r is CSSKeyframesRule => r instanceof CSSKeyframesRule);
    const easing = along.style.getPropertyValue('animation-timing-function');
    // Play it: an element with the rules, half way through the animation, is where the profile says.
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
    const el = document.createElement('div');
    el.className = 'arcpace-along';
    document.body.append(el);
    const anim = el.getAnimations()[0]!;
    anim.pause();
    anim.currentTime = (anim.effect!.getComputedTiming().duration as number) / 2;
    const distance = getComputedStyle(el).offsetDistance;
    el.remove();
    return {
      rules: rules.length,
      supportsLinear: CSS.supports('animation-timing-function', 'linear(0, 0.5 50%, 1)'),
      supportsOurs: CSS.supports('animation-timing-function', easing),
      easing: easing.slice(0, 30),
      offsetPath: along.style.getPropertyValue('offset-path').slice(0, 8),
      keyframes: frames.map((f) => [f.name, f.cssRules.length]),
      distance,
    };
  }, css);
  expect(result.rules).toBeGreaterThan(0);
  expect(result.supportsLinear).toBe(true);
  expect(result.supportsOurs).toBe(true);
  expect(result.easing).toMatch(/^linear\(0 0%/);
  expect(result.offsetPath).toMatch(/^path\(/);
  expect(result.keyframes).toEqual([['arcpace-along', 2], ['arcpace-translate', 101]]);
  // Half the time of a symmetric parabolic ease is half the way.
  expect(Number.parseFloat(result.distance)).toBeCloseTo(50, 0);
});

test('Export PNG: the curve at slide size (at least 1920 px wide), on white, with its keyframes and a legend', async ({ page }) => {
  const { name, bytes } = await downloaded(page, 'Export PNG');
  // Named after what the document is now.
  expect(name).toBe('arcpace-lecture-example-exact-catmullrom-exact-4-per-segment.png');
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const pixels = await page.evaluate(async (b64) => {
    const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const data = ctx.getImageData(0, 0, img.width, img.height).data;
    const at = (x: number, y: number) => Array.from(data.subarray(4 * (y * img.width + x), 4 * (y * img.width + x) + 4));
    // Ink (#1d232b: every channel dark) in the legend strip at the bottom: its text.
    let legendInk = 0;
    for (let y = img.height - 60; y < img.height; y++) for (let x = 0; x < img.width; x += 2) { const p = at(x, y); if (p[0]! < 80 && p[1]! < 80 && p[2]! < 80) legendInk++; }
    // The keyframe rings: white discs ringed with ink, drawn where the keyframes are.
    let white = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] === 255 && data[i + 1] === 255 && data[i + 2] === 255) white++;
    return { width: img.width, height: img.height, corner: at(1, 1), legendInk, whiteShare: white / (data.length / 4) };
  }, Buffer.from(bytes).toString('base64'));
  expect(pixels.width).toBeGreaterThanOrEqual(1920);
  expect(pixels.corner).toEqual([255, 255, 255, 255]);
  expect(pixels.legendInk).toBeGreaterThan(500);
  expect(pixels.whiteShare).toBeGreaterThan(0.5);
});

test('the lens compares the exact method with an independent solve, never with itself', async ({ page }) => {
  await page.getByRole('checkbox', { name: 'Accuracy lens' }).check();
  await page.getByLabel('Method').selectOption('exact');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('16');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
  await expect(page.locator('#lens-ripple')).toHaveAttribute('data-for', 'exact 16');
  // Not 0 (the exact method against itself), but the size of its real error.
  const max = await value(page, 'lens-max');
  expect(max).toBeGreaterThan(0);
  expect(max).toBeLessThan(1e-11);
  // At 31 samples per segment (the reference's own density) the reference moves to 29: still not 0.
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).fill('31');
  await page.getByRole('spinbutton', { name: 'Samples per segment' }).press('Enter');
  await expect(page.locator('#lens-ripple')).toHaveAttribute('data-for', 'exact 31');
  expect(await value(page, 'lens-max')).toBeGreaterThan(0);
});

test('Export PNG with the longest title: the legend\'s entries and the title each have their own lines, none runs off the right edge (issue 18, item 19)', async ({ page }) => {
  const measure = async () => {
    const { bytes } = await downloaded(page, 'Export PNG');
    return page.evaluate(async (b64) => {
      const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      // Dark pixels in the last 16 px columns of the legend strip (its bottom 80 rows): text that reached the edge.
      const data = ctx.getImageData(img.width - 16, img.height - 80, 16, 80).data;
      let edge = 0;
      for (let i = 0; i < data.length; i += 4) if (data[i]! < 140 && data[i + 1]! < 140 && data[i + 2]! < 140) edge++;
      return { height: img.height, edge };
    }, Buffer.from(bytes).toString('base64'));
  };
  const short = await measure();
  const doc = await page.evaluate(() => window.__arcpace!.state().doc);
  // As long as a title may be (120 characters), in wide letters.
  const title = 'WWWW Lecture example with the longest title the app allows, written in wide letters to fill the line WWWWWWWWWWWWWWWWWW'.slice(0, 120);
  await page.evaluate((d) => window.__arcpace!.dispatch({ type: 'load', doc: d }), { ...doc, title });
  await expect.poll(() => page.evaluate(() => window.__arcpace!.state().doc.title)).toBe(title);
  const long = await measure();
  expect(long.height).toBeGreaterThanOrEqual(short.height);
  expect(long.edge).toBe(0);
  expect(short.edge).toBe(0);
});
