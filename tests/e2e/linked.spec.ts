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
