/**
 * Linked highlighting between the Sample table and the curve: a row under the pointer, or focused, marks its
 * sample on the curve with its row number; a sample under the pointer on the curve (within 8 px) marks its row
 * in the table and brings it into view. Leaving either clears the mark.
 */
import { STEPS } from '../lesson/steps.js';
import type { AppContext } from './context.js';
import { frameOf } from './curveHandles.js';

export function mountLinkedRows(ctx: AppContext, body: HTMLTableSectionElement, canvas: HTMLCanvasElement): void {
  const { store } = ctx;
  const rowOf = (e: Event): number | null => {
    const tr = (e.target as HTMLElement).closest<HTMLTableRowElement>('tr[data-row]');
    return tr ? Number(tr.dataset.row) : null;
  };
  const hover = (row: number | null, from: 'table' | 'curve') => {
    const now = store.getState().session.hover;
    if (row === null ? now !== null : now?.row !== row || now.from !== from) store.dispatch({ type: 'hoverRow', row, from });
  };
  body.addEventListener('pointerover', (e) => { const r = rowOf(e); if (r !== null) hover(r, 'table'); });
  // Leaving clears only the table's own mark: a focused row scrolled out of the page (the table follows a
  // sample hovered on the curve) loses its focus, and must not clear the mark the curve has just made.
  const leave = () => { if (store.getState().session.hover?.from === 'table') hover(null, 'table'); };
  body.addEventListener('pointerleave', leave);
  body.addEventListener('focusin', (e) => { const r = rowOf(e); if (r !== null) hover(r, 'table'); });
  body.addEventListener('focusout', leave);
  // Arrow keys move the focused row (the rows are focusable by click; Tab reaches the table's scroller).
  body.addEventListener('keydown', (e) => {
    const r = rowOf(e);
    if (r === null || (e.key !== 'ArrowDown' && e.key !== 'ArrowUp')) return;
    const next = body.querySelector<HTMLTableRowElement>(`tr[data-row="${r + (e.key === 'ArrowDown' ? 1 : -1)}"]`);
    if (next) { e.preventDefault(); next.focus(); }
  });

  canvas.addEventListener('pointermove', (e) => {
    const state = store.getState();
    if (e.buttons !== 0 || state.gesture) return;
    const d = ctx.derive(state.doc);
    // The table the Sample table shows: a lesson step's own (the lecture's printed one), else the document's.
    const table = (state.lesson ? STEPS[state.lesson.step - 1]?.table?.() : undefined) ?? d.table;
    const frame = frameOf(ctx, canvas);
    // Only where the samples are drawn as dots (scene.ts: 3 px apart or more, every stride-th of a big table):
    // then the nearest drawn sample within 8 px of the pointer, O(drawn dots), 3,000 at most.
    const stride = Math.max(1, Math.ceil(table.rows / 3000));
    if (!((Math.max(table.totalLength, d.path.length) * frame.scale * stride) / Math.max(1, table.rows) >= 3)) {
      hover(null, 'curve');
      return;
    }
    let best = 64, row: number | null = null;
    const dim = table.dimension;
    for (let r = 0; r < table.rows; r += stride) {
      const [x, y] = frame.toScreen(table.samples[r * dim]!, table.samples[r * dim + 1]!);
      const d2 = (x - e.offsetX) ** 2 + (y - e.offsetY) ** 2;
      if (d2 < best) { best = d2; row = r; }
    }
    hover(row, 'curve');
  });
  canvas.addEventListener('pointerleave', () => { if (store.getState().session.hover?.from === 'curve') hover(null, 'curve'); });
}
