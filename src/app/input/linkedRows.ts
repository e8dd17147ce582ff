/**
 * Linked highlighting between the Sample table and the curve: a row under the pointer, or focused, marks its
 * sample on the curve with its row number; a sample under the pointer on the curve (within 8 px) marks its row
 * in the table and brings it into view. Leaving either clears the mark.
 */
import { STEPS } from '../lesson/steps.js';
import { byId, type AppContext } from './context.js';
import { frameOf } from './curveHandles.js';

export function mountLinkedRows(ctx: AppContext, body: HTMLTableSectionElement, canvas: HTMLCanvasElement): void {
  const { store } = ctx;
  const rowOf = (e: Event): number | null => {
    const tr = (e.target as HTMLElement).closest<HTMLTableRowElement>('tr[data-row]');
    return tr ? Number(tr.dataset.row) : null;
  };
  const hover = (row: number | null, from: 'table' | 'curve' | 'lookup', to?: number) => {
    const now = store.getState().session.hover;
    if (row === null ? now !== null : now?.row !== row || now.from !== from || now.to !== to) store.dispatch({ type: 'hoverRow', row, from, ...(to !== undefined ? { to } : {}) });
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
    const overlay = state.lesson ? STEPS[state.lesson.step - 1]?.overlay : undefined;
    const shown = overlay?.rows === null || overlay === undefined ? table.rows : Math.min(table.rows, state.lesson!.rows);
    for (let r = 0; r < shown; r += stride) {
      const [x, y] = frame.toScreen(table.samples[r * dim]!, table.samples[r * dim + 1]!);
      const d2 = (x - e.offsetX) ** 2 + (y - e.offsetY) ** 2;
      if (d2 < best) { best = d2; row = r; }
    }
    if (row !== null || !overlay?.chords) { hover(row, 'curve'); return; }
    // Where the chords are drawn (the lesson's first steps): a chord within 6 px marks the two rows it joins.
    let bestChord = 36, chord: number | null = null;
    for (let r = 0; r + stride < shown; r += stride) {
      const [ax, ay] = frame.toScreen(table.samples[r * dim]!, table.samples[r * dim + 1]!);
      const [bx, by] = frame.toScreen(table.samples[(r + stride) * dim]!, table.samples[(r + stride) * dim + 1]!);
      const vx = bx - ax, vy = by - ay, len2 = vx * vx + vy * vy;
      const u = len2 > 0 ? Math.max(0, Math.min(1, ((e.offsetX - ax) * vx + (e.offsetY - ay) * vy) / len2)) : 0;
      const d2 = (ax + u * vx - e.offsetX) ** 2 + (ay + u * vy - e.offsetY) ** 2;
      if (d2 < bestChord) { bestChord = d2; chord = r; }
    }
    hover(chord, 'curve', chord === null ? undefined : chord + stride);
  });
  canvas.addEventListener('pointerleave', () => { if (store.getState().session.hover?.from === 'curve') hover(null, 'curve'); });

  // The numbers of the lookup that name rows: the Lookup panel's first four steps, and the rows a lesson step
  // looks up between ("9 and 10"): under the pointer or focused, they mark those rows everywhere.
  const leaveLookup = () => { if (store.getState().session.hover?.from === 'lookup') hover(null, 'lookup'); };
  const rowsOf = (el: HTMLElement | null): [number, number | undefined] | null => {
    if (!el) return null;
    const ns = (el.dataset.rows ?? el.textContent ?? '').match(/\d+/g)?.map(Number) ?? [];
    return ns.length ? [ns[0]!, ns[1] !== undefined && ns[1] > ns[0]! ? ns[1] : undefined] : null;
  };
  const lookupRows = (e: Event) => rowsOf((e.target as HTMLElement).closest<HTMLElement>('#lookup-steps li[data-rows]'));
  const textRows = (e: Event) => rowsOf((e.target as HTMLElement).closest<HTMLElement>(ROW_NUMBERS));
  for (const [el, find] of [[byId('lookup-steps'), lookupRows], [byId('lesson-text'), textRows]] as const) {
    const mark = (e: Event) => { const r = find(e); if (r) hover(r[0], 'lookup', r[1]); else leaveLookup(); };
    el.addEventListener('pointerover', mark);
    el.addEventListener('focusin', mark);
    el.addEventListener('pointerleave', leaveLookup);
    el.addEventListener('focusout', leaveLookup);
  }
}

/** The numbers in a lesson step's text that are rows of the Sample table (data-k keys of lessonView's steps). */
// ('real-rows' in step 5 counts the real table's rows, not the printed table on show: not linked)
const ROW_NUMBERS = ['row', 'rows', 'printed-rows'].map((k) => `output[data-k="${k}"]`).join(', ');
