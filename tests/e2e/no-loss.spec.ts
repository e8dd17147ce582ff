// No edit may make a document the app refuses to reopen: the two ways an attacker pass lost work on reload
// (a far zoom, a keyframe-timing nudge of a 2,000-keyframe walk), driven through the UI as the user did, and a
// stored record out of the rules, which opens repaired with a message that says what changed.
import type { Page } from '@playwright/test';
import { appState, expect, openFresh, ready, shots, test } from './support.js';

test.beforeEach(async ({ page }) => {
  await openFresh(page);
});

/** This tab's saved record's document, as JSON text (what a reload reads). */
const savedText = (page: Page) => page.evaluate(() => {
  const tab = sessionStorage.getItem('arcpace.tab');
  const record = tab ? localStorage.getItem(`arcpace.work.v2.${tab}`) : null;
  return record ? (JSON.parse(record) as { doc: string }).doc : null;
});

/** Waits until the saved record holds the document the app shows now. */
async function saved(page: Page): Promise<void> {
  await expect.poll(async () => (await savedText(page)) === JSON.stringify((await appState(page)).doc)).toBe(true);
}

test('a far zoom out, then the wheel at the canvas corner: the work survives a reload', async ({ page }) => {
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  const canvas = page.locator('#curve');
  await canvas.focus();
  for (let i = 0; i < 75; i++) await page.keyboard.press('-');
  const box = (await canvas.boundingBox())!;
  // At the corner, inside the canvas's rounded (6 px) corner: a pixel from the edge the hit goes to its box.
  await page.mouse.move(box.x + 5, box.y + box.height - 5);
  for (let i = 0; i < 40; i++) await page.mouse.wheel(0, -100);
  await expect.poll(async () => (await appState(page)).doc.view.xmax - (await appState(page)).doc.view.xmin).toBeLessThan(8e6);
  const view = (await appState(page)).doc.view;
  expect(view.xmin).toBeGreaterThanOrEqual(-4e6);
  expect(view.ymin).toBeGreaterThanOrEqual(-4e6);
  await saved(page);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  await expect(page.locator('#message')).not.toContainText('could not be read');
});

/** A smooth walk of n keyframes with the keyframe-timing profile, as a file to import. */
async function walkFile(page: Page, n: number): Promise<string> {
  const doc = (await appState(page)).doc;
  const keys: [number, number][] = [];
  let x = 0, y = 0, a = 0;
  for (let i = 0; i < n; i++) { a += Math.sin(i * 0.37) * 0.4; x += Math.cos(a); y += Math.sin(a); keys.push([x, y]); }
  return JSON.stringify({
    ...doc, title: `Walk of ${n}`, keyframes: keys, tangents: keys.map(() => [1, 0]), samplesPerSegment: 16,
    profile: { ...doc.profile, kind: 'keyframeTiming', times: keys.map((_, i) => i / (n - 1)) },
  });
}

test('2,000 keyframes with keyframe timing: nudging the last handles keeps the times in order, and the work survives a reload', async ({ page }) => {
  await page.locator('#import-json').setInputFiles({ name: 'walk.json', mimeType: 'application/json', buffer: Buffer.from(await walkFile(page, 2000)) });
  await expect.poll(async () => (await appState(page)).doc.keyframes.length).toBe(2000);
  for (const name of ['Profile handle p1997', 'Profile handle p1998']) {
    await page.getByRole('button', { name, exact: true }).focus();
    await page.keyboard.press('ArrowLeft');
  }
  const times = (await appState(page)).doc.profile.times;
  expect(times[1998]).toBeLessThan(1);
  expect(times.every((t, i) => i === 0 || t > times[i - 1]!)).toBe(true);
  await expect(page.locator('body')).not.toContainText('playing the uniform profile instead');
  await saved(page);
  await page.reload();
  await ready(page);
  const after = await appState(page);
  expect(after.doc.keyframes).toHaveLength(2000);
  expect(after.doc.profile.times).toEqual(times);
  await expect(page.locator('#message')).not.toContainText('could not be read');
});

test('a stored record with its view and times out of range opens repaired, says what changed, and offers the record', async ({ page }) => {
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  await saved(page);
  // As an earlier version saved it: the view past the range, a keyframe time past 1.
  await page.evaluate(() => {
    const key = `arcpace.work.v2.${sessionStorage.getItem('arcpace.tab')}`;
    const record = JSON.parse(localStorage.getItem(key)!) as { doc: string };
    const doc = JSON.parse(record.doc);
    doc.view.xmin = -4065589.2;
    doc.profile.times[3] = 1.0004992;
    localStorage.setItem(key, JSON.stringify({ ...record, doc: JSON.stringify(doc) }));
  });
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  const message = page.locator('#message');
  await expect(message).toContainText('repaired where it broke the app\'s rules');
  await expect(message).toContainText('Its view reached -4065589.2');
  await expect(message).toContainText('1 keyframe time was out of order or outside 0 to 1');
  await page.screenshot({ path: `${shots}/record-repaired.png` });
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download it' }).click()]);
  const text = await (await file.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
  expect(JSON.parse(JSON.parse(text).doc).view.xmin).toBe(-4065589.2);
  // The repaired document is saved as this tab's work: the next reload opens it without a word.
  await saved(page);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
  await expect(message).not.toContainText('repaired');
});

test('an edit survives the browser being killed straight after it, for a document too big for the address (issue 24)', async ({ baseURL }) => {
  // Chromium writes localStorage to disk lazily: edits made 0–3 s before a kill were lost 5 times in 5. The
  // journal (IndexedDB, src/app/platform/journal.ts) has them on disk when its transaction completes.
  // (Without it, waiting instead for the edit to be in localStorage before the kill, the app reopened the
  // 5-keyframe example: the 1,500 keyframes and the edit were both lost.)
  const { chromium } = await import('@playwright/test');
  const { existsSync, mkdtempSync, rmSync } = await import('node:fs');
  const { spawn } = await import('node:child_process');
  const os = await import('node:os');
  const dir = mkdtempSync(`${os.tmpdir()}/arcpace-kill-`);
  const executable = process.env.PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH
    ?? ['/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => existsSync(p)) ?? chromium.executablePath();
  // The browser is started here, not by Playwright, so that its process is ours to kill (on any system);
  // Playwright drives it through its DevTools endpoint.
  const running: import('node:child_process').ChildProcess[] = [];
  /** SIGKILL to the browser's whole process group (its own process only, where there are no groups). */
  const killAll = (p: import('node:child_process').ChildProcess) => {
    try {
      if (process.platform !== 'win32' && p.pid) process.kill(-p.pid, 'SIGKILL');
      else p.kill('SIGKILL');
    } catch { /* the group has already gone */ }
  };
  const launch = async () => {
    // In a process group of its own, so that a kill reaches all of its processes (renderers, utilities, its
    // crash handler), as a crash or a power cut does, and none is left writing into the profile.
    const proc = spawn(executable, ['--headless=new', '--no-sandbox', '--disable-gpu', '--no-first-run', `--user-data-dir=${dir}`, '--remote-debugging-port=0', 'about:blank'], { stdio: ['ignore', 'ignore', 'pipe'], detached: process.platform !== 'win32' });
    running.push(proc);
    const endpoint = await new Promise<string>((resolve, reject) => {
      let text = '';
      proc.stderr!.on('data', (chunk: Buffer) => {
        text += chunk.toString();
        const m = /DevTools listening on (ws:\/\/\S+)/.exec(text);
        if (m) resolve(m[1]!);
      });
      proc.on('exit', () => reject(new Error(`the browser exited: ${text.slice(0, 400)}`)));
    });
    const browser = await chromium.connectOverCDP(endpoint);
    const ctx = browser.contexts()[0]!;
    return { proc, browser, page: ctx.pages()[0] ?? await ctx.newPage() };
  };
  try {
    let { proc, browser, page } = await launch();
    await page.goto(baseURL!);
    await page.waitForFunction(() => !!window.__arcpace?.vm());
    // 1,500 keyframes of a random walk: far more than the 6,000 characters an address may hold.
    await page.evaluate(() => {
      const h = window.__arcpace!, s = h.state();
      let x = 0, y = 0, a = 0, seed = 3;
      const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
      const keys: [number, number][] = [];
      for (let i = 0; i < 1500; i++) { a += (rnd() - 0.5) * 1.2; x += 10 * Math.cos(a); y += 10 * Math.sin(a); keys.push([x, y]); }
      h.dispatch({ type: 'load', doc: { ...s.doc, keyframes: keys, tangents: keys.map(() => [1, 0] as [number, number]), curve: { ...s.doc.curve, type: 'catmullRom' } } });
    });
    const moved = await page.evaluate(() => {
      const h = window.__arcpace!;
      h.dispatch({ type: 'moveKeyframe', index: 700, point: [12345, 6789] });
      return h.state().doc.keyframes[700];
    });
    expect(moved).toEqual([12345, 6789]);
    // Until the journal holds the edit (its transaction has completed), then the browser is killed at once.
    await expect.poll(() => page.evaluate(() => new Promise<boolean>((resolve) => {
      const req = indexedDB.open('arcpace');
      req.onsuccess = () => {
        try {
          const all = req.result.transaction('work').objectStore('work').getAll();
          all.onsuccess = () => { resolve((all.result as string[]).some((t) => t.includes('12345'))); req.result.close(); };
          all.onerror = () => resolve(false);
        } catch { resolve(false); }
      };
      req.onerror = () => resolve(false);
    }))).toBe(true);
    expect(new URL(page.url()).searchParams.get('doc') ?? '').not.toContain('12345');
    // SIGKILL to the browser and all its processes: no shutdown, nothing flushed.
    const gone = new Promise((resolve) => proc.once('exit', resolve));
    killAll(proc);
    await gone;
    await browser.close().catch(() => {});
    ({ proc, browser, page } = await launch());
    await page.goto(baseURL!);
    await page.waitForFunction(() => !!window.__arcpace?.vm());
    expect(await page.evaluate(() => window.__arcpace!.state().doc.keyframes.length)).toBe(1500);
    expect(await page.evaluate(() => window.__arcpace!.state().doc.keyframes[700])).toEqual([12345, 6789]);
    await browser.close();
  } finally {
    // Whatever is still running is stopped before its profile is removed.
    for (const p of running) {
      const alive = p.exitCode === null && p.signalCode === null;
      const gone = alive ? new Promise((resolve) => p.once('exit', resolve)) : null;
      killAll(p);
      await gone;
    }
    rmSync(dir, { recursive: true, force: true, maxRetries: 20, retryDelay: 250 });
  }
});

test('ill-typed actions through the test door are refused and said; the work is as it was, and survives a reload', async ({ page }) => {
  await page.getByLabel('p1 y').fill('0.5');
  await page.getByLabel('p1 y').press('Enter');
  await saved(page);
  const before = JSON.stringify((await appState(page)).doc);
  const bad: unknown[] = [
    { type: 'moveKeyframe', index: 1, point: 'abc' }, { type: 'keyframeField', index: 1, axis: 1, text: 7 },
    { type: 'profile', profile: null }, { type: 'load', doc: { keyframes: [] } }, { type: 'curveType', value: 'spiral' },
    { type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: [1, '2'] } }, { type: 'teleport' }, null,
  ];
  for (const a of bad) {
    await page.evaluate((x) => window.__arcpace!.dispatch(x as never), a);
    await expect(page.locator('#message')).toContainText('Nothing was changed.');
  }
  await expect(page.locator('#message')).toContainText('An action must be an object with a type, not null.');
  expect(JSON.stringify((await appState(page)).doc)).toBe(before);
  await page.reload();
  await ready(page);
  await expect(page.getByLabel('p1 y')).toHaveValue('0.5');
});
