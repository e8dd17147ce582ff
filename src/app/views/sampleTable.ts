/**
 * The Sample table, virtualized: only the rows in view are in the DOM, so a 3400-row table updates as cheaply
 * as a 20-row one. It renders the table view model; the rows in view come from the scroller's position.
 */
import { fmt, fmtPoint, sci } from '../derive/format.js';
import type { TableView } from '../derive/viewModel.js';
import { setText } from './dom.js';

const ROW_HEIGHT = 22;
const OVERSCAN = 8;

export interface TableRoots { scroller: HTMLElement; table: HTMLTableElement; count: HTMLElement }

/** What each table body shows now (a DOM cache, keyed by the element): an unchanged window is not rebuilt. */
const shown = new WeakMap<HTMLElement, { table: object; errors: object | null; key: string; normalized: object | null; pending: boolean }>();

/** `box`: the scroller's height and scroll position, read before the frame wrote to the page (else read here). */
export function renderTable(roots: TableRoots, v: TableView, scrollToHighlight: boolean, box?: { height: number; top: number }): void {
  const { scroller, table: el, count } = roots;
  const body = el.tBodies[0]!;
  const table = v.table;
  const rows = Math.min(table.rows, v.limit ?? Infinity);
  setText(count, v.countText);
  el.classList.toggle('with-error', !!v.errors);
  const viewHeight = (box ? box.height : scroller.clientHeight) || 300;
  // Where the scroller should be: where it is, or (following the lookup) with the highlighted rows in view.
  // It is set after the rows are in place: before, the browser would clamp it to the old content's height.
  let scrollTop = box ? box.top : scroller.scrollTop;
  if (scrollToHighlight && v.follow && v.highlight >= 0) {
    const top = v.highlight * ROW_HEIGHT, bottom = top + 2 * ROW_HEIGHT;
    const head = 24;
    if (top < scrollTop || bottom + head > scrollTop + viewHeight) scrollTop = Math.max(0, top - viewHeight / 2);
  }
  // A sample hovered on the curve brings its row into view.
  if (v.hoverFollow && v.hover !== null) {
    const top = v.hover * ROW_HEIGHT;
    if (top < scrollTop || top + ROW_HEIGHT + 24 > scrollTop + viewHeight) scrollTop = Math.max(0, top - viewHeight / 2);
  }
  const first = Math.max(0, Math.floor(scrollTop / ROW_HEIGHT) - OVERSCAN);
  const last = Math.min(rows - 1, Math.ceil((scrollTop + viewHeight) / ROW_HEIGHT) + OVERSCAN);
  const key = `${first}:${last}:${v.highlight}:${rows}:${v.hover}:${v.hoverTo}`;
  const before = shown.get(body);
  if (before && before.table === table && before.errors === v.errors && before.key === key && before.normalized === v.normalized && before.pending === v.pending) {
    if ((box ? box.top : scroller.scrollTop) !== scrollTop) scroller.scrollTop = scrollTop;
    return;
  }
  shown.set(body, { table, errors: v.errors, key, normalized: v.normalized, pending: v.pending });
  // (none in view where the table shrank below the scroller's old position: the browser clamps it after)
  const dim = table.dimension, width = v.errors ? 7 : 6, inView = Math.max(0, last - first + 1);
  // The rows in view are written in place when the window keeps its size and columns (a drag changes the
  // numbers, not the rows): making 30 rows of 7 cells anew each frame cost 10 ms of it.
  const reuse = body.rows.length === inView + 2 && (inView === 0 || body.rows[1]!.cells.length === width);
  if (!reuse) {
    const frag = document.createDocumentFragment();
    frag.append(spacer(0));
    for (let r = first; r <= last; r++) {
      const tr = document.createElement('tr');
      for (let i = 0; i < width; i++) {
        const td = document.createElement('td');
        if (i === 5) td.className = 'sample';
        if (i === 6) td.className = 'error';
        tr.append(td);
      }
      frag.append(tr);
    }
    frag.append(spacer(0));
    body.replaceChildren(frag);
  }
  setHeight(body.rows[0]!, first * ROW_HEIGHT);
  setHeight(body.rows[inView + 1]!, Math.max(0, rows - 1 - last) * ROW_HEIGHT);
  for (let r = first; r <= last; r++) {
    const tr = body.rows[r - first + 1]!;
    const at = String(r);
    if (tr.dataset.row !== at) tr.dataset.row = at;
    const marked = v.hover !== null && (r === v.hover || (v.hoverTo !== null && r > v.hover && r <= v.hoverTo));
    // (highlight −1: no lookup on show, no rows enclose it)
    const cls = `${v.highlight >= 0 && (r === v.highlight || r === v.highlight + 1) ? 'enclosing' : ''}${marked ? ' hovered' : ''}`.trim();
    if (tr.className !== cls) tr.className = cls;
    const selected = marked ? 'true' : 'false';
    if (tr.getAttribute('aria-selected') !== selected) tr.setAttribute('aria-selected', selected);
    if (!tr.hasAttribute('tabindex')) tr.setAttribute('tabindex', '-1');
    const normalized = v.normalized?.[r] ?? table.normalized[r]!;
    const cells = [at, String(table.segment[r]), fmt(table.t[r]!, 4), fmt(table.arcLength[r]!, 4), v.pending ? '—' : fmt(normalized, 4),
      fmtPoint(table.samples.subarray(r * dim, r * dim + 2), 4)];
    if (v.errors) cells.push(sci(v.errors[r]!));
    for (let i = 0; i < width; i++) setText(tr.cells[i]!, cells[i]!);
  }
  if ((box ? box.top : scroller.scrollTop) !== scrollTop) scroller.scrollTop = scrollTop;
}

function setHeight(tr: HTMLTableRowElement, height: number): void {
  const td = tr.cells[0]!, h = `${height}px`;
  if (td.style.height !== h) td.style.height = h;
}

function spacer(height: number): HTMLTableRowElement {
  const tr = document.createElement('tr');
  tr.setAttribute('aria-hidden', 'true');
  const td = document.createElement('td');
  td.colSpan = 7;
  td.style.height = `${height}px`;
  td.style.padding = '0';
  td.style.border = '0';
  tr.append(td);
  return tr;
}
