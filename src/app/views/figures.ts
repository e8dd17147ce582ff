/**
 * The figures beside the Lookup panel and in the lesson (issue 21): the Magnifier and "Error against samples
 * per segment". They draw what the view model gives them (derive/figures.ts computes it from the core).
 */
import { CHART_COUNTS, CHART_PAD, chartX, type ErrorChart, type Magnifier, type Unrolled } from '../derive/figures.js';
import { fmt, fmtPoint, plain, sci } from '../derive/format.js';
import { COLORS, measured, surface } from './canvas.js';
import { setAttr, setHidden, setText } from './dom.js';

const q = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

/** The three points' marks, shared by the canvas and the caption's key. */
export const MARKS = { exact: COLORS.ink, m1: COLORS.wseg, m2: COLORS.wspd } as const;

function mark(ctx: CanvasRenderingContext2D, kind: 'exact' | 'm1' | 'm2', x: number, y: number, ui: number): void {
  const r = 5 * ui;
  ctx.lineWidth = 2.5 * ui;
  ctx.strokeStyle = MARKS[kind];
  ctx.fillStyle = kind === 'exact' ? '#ffffff' : MARKS[kind];
  ctx.beginPath();
  if (kind === 'exact') ctx.arc(x, y, r + 1.5 * ui, 0, 2 * Math.PI);
  else if (kind === 'm1') ctx.rect(x - r, y - r, 2 * r, 2 * r);
  else { ctx.moveTo(x, y - r - 1.5 * ui); ctx.lineTo(x + r + 1.5 * ui, y); ctx.lineTo(x, y + r + 1.5 * ui); ctx.lineTo(x - r - 1.5 * ui, y); ctx.closePath(); }
  if (kind === 'exact') ctx.stroke(); else { ctx.globalAlpha = 0.85; ctx.fill(); ctx.globalAlpha = 1; ctx.stroke(); }
}

/**
 * The Magnifier: the exact curve near the looked-up point, Method 1's chord (dashed) and the table's samples in
 * view, and the three points, each labelled. Returns the enlargement against the curve canvas.
 */
export function drawMagnifier(canvas: HTMLCanvasElement, m: Magnifier, ui: number): void {
  const { ctx, width, height } = surface(canvas);
  const k = magnifierScale(m, width, height, ui);
  const [cx, cy] = m.exact;
  const X = (x: number) => width / 2 + (x - cx) * k, Y = (y: number) => height / 2 - (y - cy) * k;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  ctx.save();
  ctx.beginPath(); ctx.rect(0, 0, width, height); ctx.clip();
  // The curve.
  ctx.strokeStyle = COLORS.seg0;
  ctx.lineWidth = 3 * ui;
  ctx.lineJoin = 'round';
  ctx.beginPath();
  for (let i = 0; i < m.curve.length; i += 2) {
    const x = X(m.curve[i]!), y = Y(m.curve[i + 1]!);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.stroke();
  // Method 1's chord, between the two rows around s.
  ctx.strokeStyle = COLORS.wseg;
  ctx.lineWidth = 1.5 * ui;
  ctx.setLineDash([6 * ui, 4 * ui]);
  ctx.beginPath(); ctx.moveTo(X(m.chord[0][0]), Y(m.chord[0][1])); ctx.lineTo(X(m.chord[1][0]), Y(m.chord[1][1])); ctx.stroke();
  ctx.setLineDash([]);
  ctx.font = `${11 * ui}px system-ui, sans-serif`;
  for (const sm of m.samples) {
    ctx.fillStyle = COLORS.ink;
    ctx.beginPath(); ctx.arc(X(sm.x), Y(sm.y), 3.5 * ui, 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = COLORS.muted;
    ctx.fillText(`row ${sm.row}`, X(sm.x) + 6 * ui, Y(sm.y) + 14 * ui);
  }
  // The points, labelled; labels kept apart vertically.
  const pts = ([['exact', m.exact, 'exact'], ['m1', m.m1, 'Method 1'], ['m2', m.m2, 'Method 2']] as const)
    .map(([kind, p, label]) => ({ kind, x: X(p[0]), y: Y(p[1]), label }));
  for (const p of pts) mark(ctx, p.kind, p.x, p.y, ui);
  ctx.font = `600 ${12 * ui}px system-ui, sans-serif`;
  const labels = pts.map((p) => ({ ...p, ly: p.y - 8 * ui })).sort((a, b) => a.ly - b.ly);
  const gap = 14 * ui, topmost = 11 * ui, lowest = height - 3 * ui;
  labels[0]!.ly = Math.max(labels[0]!.ly, topmost);
  for (let i = 1; i < labels.length; i++) labels[i]!.ly = Math.max(labels[i]!.ly, labels[i - 1]!.ly + gap);
  // Past the bottom: all moved up together, the first no higher than the top.
  const over = labels[labels.length - 1]!.ly - lowest;
  if (over > 0) for (const l of labels) l.ly = Math.max(topmost, l.ly - over);
  for (const l of labels) {
    const w = ctx.measureText(l.label).width;
    const lx = Math.min(width - w - 3, l.x + 9 * ui);
    ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
    ctx.fillRect(lx - 2, l.ly - 11 * ui, w + 4, 14 * ui);
    ctx.fillStyle = l.kind === 'exact' ? COLORS.ink : MARKS[l.kind];
    ctx.fillText(l.label, lx, l.ly);
  }
  ctx.restore();
  ctx.strokeStyle = COLORS.axis;
  ctx.lineWidth = 1;
  ctx.strokeRect(0.5, 0.5, width - 1, height - 1);
}

/** The Magnifier's pixels per curve unit at a size: its radius fills the shorter side. */
export function magnifierScale(m: Magnifier, width: number, height: number, ui: number): number {
  // The two methods' points, with a margin, in a box centred on the exact point (a wide box zooms further
  // when they lie side by side), but never closer than a fifth of the radius (where all three meet).
  const floor = m.radius / 5;
  const ex = Math.max(floor, Math.abs(m.m1[0] - m.exact[0]), Math.abs(m.m2[0] - m.exact[0])) * 1.35;
  const ey = Math.max(floor, Math.abs(m.m1[1] - m.exact[1]), Math.abs(m.m2[1] - m.exact[1])) * 1.35;
  return Math.min(Math.max(1, width / 2 - 40 * ui) / ex, Math.max(1, height / 2 - 10 * ui) / ey);
}

/** The zoom as a round number: ×20, ×350, ×1,200. */
const zoomText = (z: number) => (z >= 10 ? Math.round(z / 10 ** Math.floor(Math.log10(z) - 1)) * 10 ** Math.floor(Math.log10(z) - 1) : Math.round(z * 10) / 10).toLocaleString('en-US');

function output(k: string, v: string): HTMLOutputElement {
  const o = document.createElement('output');
  o.dataset.k = k;
  o.textContent = v;
  return o;
}

/** The Magnifier's caption: the zoom, and each method's distance from the exact point in curve units. */
export function renderMagnifierCaption(el: HTMLElement, m: Magnifier | null, zoom: number, compact: boolean): void {
  const dist = (d: number) => (d === 0 ? '0' : d < 5e-5 ? sci(d) : fmt(d, 4));
  // Keyed by what it says, not by the numbers behind it: a drag changes the DOM only when the text changes.
  const key = m ? `${plain(m.s, 4)}|${dist(m.d1)}|${dist(m.d2)}|${zoomText(zoom)}|${m.rows[0]}|${m.samplesPerSegment}|${compact}` : 'paused';
  if (el.dataset.key === key) return;
  el.dataset.key = key;
  if (!m) { el.replaceChildren('The Magnifier follows when the drag ends.'); return; }
  const near = Math.max(m.d1, m.d2) < 1e-12 * Math.max(1, Math.abs(m.exact[0]) + Math.abs(m.exact[1]));
  // Beside the Lookup panel, one line: the zoom and the two distances.
  if (compact && !near) {
    el.replaceChildren('×', output('zoom', zoomText(zoom)), ' · from exact: Method 1 ', output('magnifier-m1', dist(m.d1)), ', Method 2 ', output('magnifier-m2', dist(m.d2)));
    return;
  }
  el.replaceChildren(
    '×', output('zoom', zoomText(zoom)), ` around s = ${plain(m.s, 4)}. `,
    ...(near ? ['The three points are one here, to 1e-12 (curve units, ', String(m.samplesPerSegment), ' samples per segment).']
      : ['Method 1, on the chord from row ', String(m.rows[0]), ' to row ', String(m.rows[1]), ': ', output('magnifier-m1', dist(m.d1)),
        ' from the exact point; Method 2, on the curve: ', output('magnifier-m2', dist(m.d2)), ' (curve units, ', String(m.samplesPerSegment), ' samples per segment).']),
  );
}

// ---------------------------------------------------------------------------------------------------------
// Error against samples per segment.

export const CHART_SERIES = [
  { key: 'shortfall', label: 'chord shortfall', color: COLORS.seg0 },
  { key: 'method1', label: 'Method 1 largest distance', color: COLORS.wseg },
  { key: 'ripple', label: 'Method 2 speed ripple', color: COLORS.wspd },
] as const;

export function drawChart(canvas: HTMLCanvasElement, chart: ErrorChart, n: number, ui: number): void {
  const { ctx, width, height } = surface(canvas);
  const pad = CHART_PAD(ui);
  const values = CHART_SERIES.flatMap((s) => chart[s.key]).filter((v) => v > 0 && Number.isFinite(v));
  const lo = values.length ? Math.floor(Math.log10(Math.min(...values))) : -6;
  const hi = values.length ? Math.ceil(Math.log10(Math.max(...values))) : 0;
  const top = hi > lo ? hi : lo + 1;
  const Y = (v: number) => pad.top + ((top - Math.log10(v)) / (top - lo)) * (height - pad.top - pad.bottom);
  ctx.font = `${10 * ui}px system-ui, sans-serif`;
  ctx.strokeStyle = COLORS.grid;
  ctx.fillStyle = COLORS.muted;
  ctx.lineWidth = 1;
  // Decades, labelled at most 5 times.
  const every = Math.max(1, Math.ceil((top - lo) / 5));
  for (let e = lo; e <= top; e++) {
    ctx.beginPath(); ctx.moveTo(pad.left, Y(10 ** e)); ctx.lineTo(width - pad.right, Y(10 ** e)); ctx.stroke();
    if ((top - e) % every === 0) ctx.fillText(`1e${e}`, 2, Y(10 ** e) + 3 * ui);
  }
  for (const c of CHART_COUNTS) {
    const x = chartX(c, width, pad);
    ctx.beginPath(); ctx.moveTo(x, pad.top); ctx.lineTo(x, height - pad.bottom); ctx.stroke();
    const label = String(c), w = ctx.measureText(label).width;
    ctx.fillText(label, Math.min(width - w - 1, x - w / 2), height - 6 * ui);
  }
  // The current count.
  const xn = chartX(n, width, pad);
  ctx.strokeStyle = COLORS.lookup;
  ctx.lineWidth = 2.5 * ui;
  ctx.beginPath(); ctx.moveTo(xn, pad.top); ctx.lineTo(xn, height - pad.bottom); ctx.stroke();
  for (const [k, s] of CHART_SERIES.entries()) {
    ctx.strokeStyle = s.color;
    ctx.fillStyle = s.color;
    ctx.lineWidth = 2 * ui;
    ctx.beginPath();
    let open = false;
    chart[s.key].forEach((v, i) => {
      if (!(v > 0)) { open = false; return; }
      const x = chartX(chart.n[i]!, width, pad), y = Y(v);
      if (open) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      open = true;
    });
    ctx.stroke();
    chart[s.key].forEach((v, i) => {
      if (!(v > 0)) return;
      const x = chartX(chart.n[i]!, width, pad), y = Y(v), r = 3 * ui;
      ctx.beginPath();
      if (k === 0) ctx.arc(x, y, r, 0, 2 * Math.PI);
      else if (k === 1) ctx.rect(x - r, y - r, 2 * r, 2 * r);
      else { ctx.moveTo(x, y - r - ui); ctx.lineTo(x + r + ui, y + r); ctx.lineTo(x - r - ui, y + r); ctx.closePath(); }
      ctx.fill();
    });
  }
}

const pct = (v: number) => `${fmt(100 * v, v >= 0.001 ? 2 : 4)} %`;

/** A chart a drag is changing: its figure stays, with a line that says when it follows. */
export function pauseChart(prefix: '' | 'lens-'): void {
  setText(q(`${prefix}chart-now`), 'The chart follows when the drag ends.');
}

/** The figure's caption line for the current count, its slider's state and the data table for screen readers. */
export function renderChart(prefix: '' | 'lens-', chart: ErrorChart | null, n: number, ui: number, width: number): void {
  const fig = q(`${prefix}chart-figure`);
  setHidden(fig, !chart);
  if (!chart) return;
  const handle = q(`${prefix}chart-n`);
  const pad = CHART_PAD(ui);
  const x = chartX(n, width, pad);
  const place = `translateX(${Math.round(x)}px)`;
  if (handle.style.transform !== place) handle.style.transform = place;
  // (past 64, which the chart does not measure, the slider stands at its end and says the count)
  setAttr(handle, 'aria-valuenow', String(Math.min(n, 64)));
  setAttr(handle, 'aria-valuetext', `${n} samples per segment`);
  const i = chart.n.indexOf(n);
  const top = chart.n[chart.n.length - 1]!;
  const now = i >= 0
    ? `At ${n} per segment: chords ${pct(chart.shortfall[i]!)} short, Method 1 up to ${sci(chart.method1[i]!)} off, Method 2 ripple ${pct(chart.ripple[i]!)}.`
    : n > top ? `${n} per segment: beyond the counts measured here (1 … ${top}).`
      : `${n} per segment (between the counts measured; drag onto 1, 2, 4 … ${top} to read them).`;
  setText(q(`${prefix}chart-now`), now);
  const body = q<HTMLTableElement>(`${prefix}chart-table`).tBodies[0]!;
  const key = `${chart.length}|${chart.n.join(',')}|${chart.method1.join(',')}`;
  if (body.dataset.key === key) return;
  body.dataset.key = key;
  body.replaceChildren(...chart.n.map((c, j) => {
    const tr = document.createElement('tr');
    for (const v of [String(c), pct(chart.shortfall[j]!), sci(chart.method1[j]!), pct(chart.ripple[j]!)]) {
      const td = document.createElement('td');
      td.textContent = v;
      tr.append(td);
    }
    return tr;
  }));
}

// ---------------------------------------------------------------------------------------------------------
// The Unrolled curve.

/** The ruler: the segments in their colours, a tick per row, the keyframes named, the lookup's steps as far as revealed, Watson's s. */
export function drawUnrolled(canvas: HTMLCanvasElement, u: Unrolled, reveal: number, ui: number): void {
  const { ctx, width, height } = surface(canvas);
  const left = 16 * ui, right = 16 * ui, y = Math.round(height * 0.5);
  const X = (s: number) => left + s * (width - left - right);
  ctx.font = `${10 * ui}px system-ui, sans-serif`;
  ctx.textBaseline = 'alphabetic';
  // The segments, as on the curve.
  u.keys.forEach((k, j) => {
    const next = u.keys[j + 1];
    if (!next) return;
    ctx.strokeStyle = j % 2 === 0 ? COLORS.seg0 : COLORS.seg1;
    ctx.lineWidth = 4 * ui;
    ctx.beginPath(); ctx.moveTo(X(k.s), y); ctx.lineTo(X(next.s), y); ctx.stroke();
  });
  // A tick per row.
  ctx.strokeStyle = COLORS.ink;
  ctx.lineWidth = 1.2 * ui;
  for (let r = 0; r < u.normalized.length; r++) {
    const x = X(u.normalized[r]!);
    ctx.beginPath(); ctx.moveTo(x, y - 6 * ui); ctx.lineTo(x, y + 6 * ui); ctx.stroke();
  }
  // The keyframes above, the ends' arc lengths below.
  ctx.fillStyle = COLORS.ink;
  ctx.font = `600 ${11 * ui}px system-ui, sans-serif`;
  for (const k of u.keys) { const w = ctx.measureText(k.name).width; ctx.fillText(k.name, Math.min(width - w - 2, Math.max(2, X(k.s) - w / 2)), y - 10 * ui); }
  ctx.font = `${10 * ui}px system-ui, sans-serif`;
  ctx.fillStyle = COLORS.muted;
  // Below: the arc length at the ends, and the normalized value where each inner keyframe is.
  ctx.fillText('0', X(0) - 3 * ui, y + 18 * ui);
  const end = `${fmt(u.total, 4)} (s = 1)`, we = ctx.measureText(end).width;
  ctx.fillText(end, width - we - 2, y + 18 * ui);
  for (const k of u.keys.slice(1, -1)) { const label = fmt(k.s, 3), w = ctx.measureText(label).width; ctx.fillText(label, X(k.s) - w / 2, y + 18 * ui); }
  const L = u.lookup;
  if (reveal >= 1) {
    // The two rows around s, and s.
    ctx.strokeStyle = COLORS.lookup;
    ctx.lineWidth = 2.5 * ui;
    for (const v of [L.v0, L.v1]) { ctx.beginPath(); ctx.moveTo(X(v), y - 11 * ui); ctx.lineTo(X(v), y + 11 * ui); ctx.stroke(); }
    ctx.fillStyle = COLORS.ink;
    ctx.font = `600 ${10 * ui}px system-ui, sans-serif`;
    ctx.beginPath(); ctx.moveTo(X(L.s), y - 3 * ui); ctx.lineTo(X(L.s) - 5 * ui, y - 12 * ui); ctx.lineTo(X(L.s) + 5 * ui, y - 12 * ui); ctx.closePath(); ctx.fill();
  }
  if (reveal >= 2) {
    // The fraction: a bracket from row i to s.
    ctx.strokeStyle = COLORS.wseg;
    ctx.lineWidth = 2 * ui;
    const by = y + 13 * ui;
    ctx.beginPath(); ctx.moveTo(X(L.v0), by - 3 * ui); ctx.lineTo(X(L.v0), by); ctx.lineTo(X(L.s), by); ctx.lineTo(X(L.s), by - 3 * ui); ctx.stroke();
  }
  if (u.watson !== null) {
    const x = X(u.watson);
    ctx.fillStyle = COLORS.wspd;
    ctx.beginPath(); ctx.arc(x, y, 5 * ui, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 1.5 * ui;
    ctx.stroke();
  }
}

/** The Unrolled curve's caption: what it shows, then the lookup's steps as far as revealed, and Watson's s. */
export function renderUnrolledCaption(el: HTMLElement, u: Unrolled, reveal: number): void {
  const L = u.lookup;
  const key = `${u.total}|${L.s}|${L.i}|${reveal}|${u.watson === null ? '' : fmt(u.watson, 3)}`;
  if (el.dataset.key === key) return;
  el.dataset.key = key;
  const s = plain(L.s, 4);
  const parts: (string | HTMLElement)[] = [`The curve laid straight: a tick per row at its arc length, 0 to ${fmt(u.total, 4)} (normalized 0 to 1), the keyframes where the segments meet.`];
  if (reveal >= 1) parts.push(` s = ${s} lies between rows `, output('unrolled-rows', `${L.i} and ${L.i + 1}`), ` (${fmt(L.v0, 4)} and ${fmt(L.v1, 4)}).`);
  if (reveal >= 2) parts.push(` Inverse lerp: f = (${s} − ${fmt(L.v0, 4)}) / (${fmt(L.v1, 4)} − ${fmt(L.v0, 4)}) = `, output('unrolled-f', fmt(L.f, 4)), '.');
  // Then Method 1 (lerp the samples) or Method 2 (lerp the t values, evaluate the curve there).
  if (reveal === 3) parts.push(` Lerp (Method 1): p = (1 − f)·s${L.i} + f·s${L.i + 1} = `, output('unrolled-point', fmtPoint(L.point, 4)), '.');
  if (reveal === 4) {
    parts.push(` Evaluate (Method 2): t′ = (1 − f)·${fmt(L.t0, 4)} + f·${fmt(L.t1, 4)} = `, output('unrolled-t-prime', fmt(L.tPrime.t, 4)), ` on segment ${L.tPrime.segment}; the curve there is `,
      output('unrolled-spline', fmtPoint(L.spline, 4)), '.');
  }
  if (u.watson !== null) parts.push(' Watson (green) is at s = ', output('unrolled-watson', fmt(u.watson, 3)), '.');
  el.replaceChildren(...parts);
}

/**
 * The accuracy lens's error chart: a copy of the lesson's figure, its ids prefixed "lens-" (one markup for
 * both). Made once at start-up, before the app looks its elements up.
 */
export function makeLensChart(): void {
  if (document.getElementById('lens-chart-figure')) return;
  const copy = document.getElementById('chart-figure')!.cloneNode(true) as HTMLElement;
  for (const el of [copy, ...copy.querySelectorAll<HTMLElement>('[id]')]) el.id = `lens-${el.id}`;
  document.getElementById('lens-panel')!.append(copy);
}

/** Fades what a canvas shows (its last picture, kept while it cannot follow), without redrawing it. */
export function fadeCanvas(canvas: HTMLCanvasElement): void {
  const ctx = canvas.getContext('2d')!;
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = 'rgba(255, 255, 255, 0.65)';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.restore();
  measured.delete(canvas);
}
