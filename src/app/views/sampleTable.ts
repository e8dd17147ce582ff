/**
 * The Sample table (virtualized: only the rows in view are in the DOM, so a 3400-row table updates as cheaply
 * as a 20-row one) and the Lookup panel, which spells out the lecture's steps with the actual numbers.
 */
import { locate, paramAt, pointAtLerp, type SampleTable } from 'arcpace';
import type { Derived } from '../derive.js';
import { fmt, fmtPoint } from './canvas.js';

const ROW_HEIGHT = 22;
const OVERSCAN = 8;

export class SampleTableView {
  private readonly body: HTMLTableSectionElement;
  private lastKey = '';
  constructor(private readonly scroller: HTMLElement, table: HTMLTableElement, private readonly count: HTMLOutputElement) {
    this.body = table.tBodies[0]!;
    scroller.addEventListener('scroll', () => this.render(this.table, this.enclosing, false, this.options));
  }
  private table: SampleTable | null = null;
  private enclosing = -1;
  private options: { limit?: number; errors?: Float64Array | null } = {};

  /** Shows `table`, highlights rows `enclosing` and `enclosing + 1`; scrolls them into view when `follow`. */
  render(table: SampleTable | null, enclosing: number, follow: boolean, options: { limit?: number; errors?: Float64Array | null } = {}): void {
    if (!table) return;
    this.table = table;
    this.enclosing = enclosing;
    this.options = options;
    const rows = Math.min(table.rows, options.limit ?? Infinity);
    const viewHeight = this.scroller.clientHeight || 300;
    if (follow && enclosing >= 0) {
      const top = enclosing * ROW_HEIGHT, bottom = top + 2 * ROW_HEIGHT;
      const head = 24;
      if (top < this.scroller.scrollTop || bottom + head > this.scroller.scrollTop + viewHeight) {
        this.scroller.scrollTop = Math.max(0, top - viewHeight / 2);
      }
    }
    const first = Math.max(0, Math.floor(this.scroller.scrollTop / ROW_HEIGHT) - OVERSCAN);
    const last = Math.min(rows - 1, Math.ceil((this.scroller.scrollTop + viewHeight) / ROW_HEIGHT) + OVERSCAN);
    const errors = options.errors ?? null;
    const key = `${first}:${last}:${enclosing}:${rows}:${errors ? tableId(errors) : 0}`;
    const sameTable = this.body.dataset.table === String(tableId(table));
    if (sameTable && key === this.lastKey) return;
    this.lastKey = key;
    this.body.dataset.table = String(tableId(table));
    this.count.value = rows < table.rows ? `${rows} of ${table.rows} rows` : `${rows} rows`;
    const frag = document.createDocumentFragment();
    frag.append(spacer(first * ROW_HEIGHT));
    for (let r = first; r <= last; r++) frag.append(this.row(table, r, r === enclosing || r === enclosing + 1, errors));
    frag.append(spacer(Math.max(0, rows - 1 - last) * ROW_HEIGHT));
    this.body.replaceChildren(frag);
  }

  private row(table: SampleTable, r: number, hl: boolean, errors: Float64Array | null): HTMLTableRowElement {
    const tr = document.createElement('tr');
    tr.dataset.row = String(r);
    if (hl) tr.className = 'enclosing';
    const cells = [String(r), String(table.segment[r]), fmt(table.t[r]!, 4), fmt(table.arcLength[r]!, 4), fmt(table.normalized[r]!, 4),
      fmtPoint(table.samples.subarray(r * table.dimension, r * table.dimension + 2), 3)];
    if (errors) cells.push(errors[r]!.toExponential(2));
    cells.forEach((text, i) => {
      const td = document.createElement('td');
      td.textContent = text;
      if (i === 5) td.className = 'sample';
      if (i === 6) td.className = 'error';
      tr.append(td);
    });
    return tr;
  }
}

const ids = new WeakMap<object, number>();
let nextId = 1;
function tableId(t: object): number {
  let id = ids.get(t);
  if (!id) { id = nextId++; ids.set(t, id); }
  return id;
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

/** The lecture's lookup, step by step, for normalized arc length s. Returns the lower enclosing row. */
export function renderLookup(list: HTMLOListElement, d: Derived, s: number): number {
  const table = d.table;
  const { index: i, fraction: f } = locate(table, s);
  const v0 = table.normalized[i]!, v1 = table.normalized[i + 1]!;
  const dim = table.dimension;
  const s0 = table.samples.subarray(i * dim, i * dim + 2), s1 = table.samples.subarray((i + 1) * dim, (i + 1) * dim + 2);
  const lerp = pointAtLerp(table, s);
  const tp = paramAt(table, s);
  const spline = d.curve.point(tp.segment, tp.t);
  const t0 = table.t[i]!, t1 = table.t[i + 1]! + (table.segment[i + 1]! - table.segment[i]!);
  const steps = [
    `s = ${fmt(s, 4)} lies between rows ${i} and ${i + 1} (normalized ${fmt(v0, 4)} and ${fmt(v1, 4)}).`,
    `Inverse lerp: f = (${fmt(s, 4)} − ${fmt(v0, 4)}) / (${fmt(v1, 4)} − ${fmt(v0, 4)}) = ${fmt(f, 4)}.`,
    `Method 1 (LERP): p = (1 − ${fmt(f, 4)})·s${i} + ${fmt(f, 4)}·s${i + 1} = (1 − f)·${fmtPoint(s0)} + f·${fmtPoint(s1)} = ${fmtPoint(lerp)}.`,
    `Method 2: t′ = (1 − f)·${fmt(t0, 4)} + f·${fmt(t1, 4)} = ${fmt(tp.t, 4)} on segment ${tp.segment}; the spline there is ${fmtPoint(spline)}.`,
  ];
  if (d.doc.method === 'exact') {
    const e = d.path.paramAt(s);
    steps.push(`Exact: Newton's method refines t′ to ${fmt(e.t, 6)} on segment ${e.segment}, where the arc length is exactly ${fmt(s, 4)} of ${fmt(d.path.length, 4)}: ${fmtPoint(d.path.pointAt(s))}.`);
  } else {
    steps.push(`Final point (${d.doc.method === 'lerp' ? 'Method 1' : 'Method 2'}): ${fmtPoint(d.path.pointAt(s))}.`);
  }
  const items = steps.map((text) => {
    const li = document.createElement('li');
    li.textContent = text;
    return li;
  });
  list.replaceChildren(...items);
  return i;
}
