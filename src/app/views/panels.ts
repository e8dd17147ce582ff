/**
 * The page's smaller panels: the top bar, the message, the Curve controls, the Keyframes table, the lookup
 * steps, the playback controls and the two Watsons' readouts, the profile's formula and warnings, and the
 * accuracy lens. Each renders its part of the view model into the elements it is given.
 */
import type { KeyRow, KeyRows, ViewModel } from '../derive/viewModel.js';
import type { Message } from '../model/session.js';
import { setAttr, setChecked, setDisabled, setHidden, setText, setValue } from './dom.js';

const q = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

/** The button each offer of a message shows. */
const OFFER_LABELS: Record<NonNullable<Message['offer']>, string> = {
  exportJson: 'Export JSON', takeOtherTab: 'Open the other tab\'s work', undo: 'Undo', downloadRecord: 'Download it',
};

/** Presenter mode scales the page from the root element's font size; the stylesheet does the rest. */
export function renderPresenter(on: boolean): void {
  document.documentElement.classList.toggle('presenter', on);
  document.body.classList.toggle('presenter', on);
  const b = q('presenter-toggle');
  setAttr(b, 'aria-pressed', String(on));
  setText(b, on ? 'Leave presenter mode' : 'Presenter mode');
}

export function renderBar(vm: ViewModel): void {
  setValue(q<HTMLSelectElement>('preset'), vm.bar.preset);
  setText(q('lesson-toggle'), vm.bar.lessonLabel);
  setAttr(q('lesson-toggle'), 'aria-pressed', String(vm.bar.lessonPressed));
  setDisabled(q<HTMLButtonElement>('undo'), !vm.bar.canUndo);
  setDisabled(q<HTMLButtonElement>('redo'), !vm.bar.canRedo);
}

export function renderMessage(vm: ViewModel): void {
  const m = vm.message;
  const el = q('message');
  setHidden(el, !m);
  if (m) {
    setText(q('message-text'), m.text);
    const cls = m.tone === 'ok' ? 'ok' : m.tone === 'info' ? 'info' : '';
    if (el.className !== cls) el.className = cls;
    el.dataset.id = String(m.id);
    const offer = q<HTMLButtonElement>('message-offer');
    setHidden(offer, !m.offer);
    if (m.offer) {
      setText(offer, OFFER_LABELS[m.offer]);
      offer.dataset.offer = m.offer;
    }
  }
  const save = q('save-error');
  setHidden(save, vm.saveError === null);
  if (vm.saveError !== null) setText(q('save-error-text'), vm.saveError);
}

export function renderControls(vm: ViewModel): void {
  const c = vm.controls;
  setValue(q<HTMLSelectElement>('curve-type'), c.curveType);
  setValue(q<HTMLSelectElement>('ends'), c.ends);
  setDisabled(q<HTMLSelectElement>('ends'), c.endsDisabled);
  setChecked(q<HTMLInputElement>('closed'), c.closed);
  setDisabled(q<HTMLInputElement>('closed'), c.closedDisabled);
  setValue(q<HTMLInputElement>('spp'), c.spp);
  setAttr(q('spp'), 'max', String(c.sppMax));
  setValue(q<HTMLInputElement>('spp-range'), c.sppSlider);
  setChecked(q<HTMLInputElement>('segment-ends'), c.segmentEnds);
  setValue(q<HTMLSelectElement>('method'), c.method);
  setHidden(q('spp-note'), c.sppNote === null);
  setText(q('spp-note'), c.sppNote ?? '');
  setValue(q<HTMLSelectElement>('profile-kind'), c.profileKind);
  setChecked(q<HTMLInputElement>('lens'), c.lensOn);
  setHidden(q('physical'), c.physical === 'none');
  for (const el of q('physical').querySelectorAll<HTMLElement>('[data-physical="limits"]')) setHidden(el, c.physical !== 'limits');
  setValue(q<HTMLInputElement>('profile-speed'), c.speed);
  setValue(q<HTMLInputElement>('max-lateral'), c.maxLateral);
  setValue(q<HTMLInputElement>('max-accel'), c.maxAccel);
  const notice = q('notice');
  setHidden(notice, !c.notice);
  setText(notice, c.notice);
  setText(q('stats'), c.stats);
}

export function renderPlayback(vm: ViewModel): void {
  const p = vm.playback;
  const time = q<HTMLInputElement>('time');
  setAttr(time, 'max', String(p.duration));
  setValue(time, String(p.time));
  setText(q('time-out'), p.timeText);
  setText(q('play'), p.playing ? 'Pause' : 'Play');
  setValue(q<HTMLInputElement>('duration'), p.durationText);
  // A playback whose length comes from a speed (constant speed, slow in bends) shows it, but is not set here.
  setDisabled(q<HTMLInputElement>('duration'), p.durationFixed);
  q('duration').title = p.durationFixed ? 'Set by the speed and the curve\'s length' : '';
  setChecked(q<HTMLInputElement>('loop'), p.loop);
  const r = vm.readouts;
  // A Watson the curve does not draw (a lesson step before he is introduced) has no card either.
  setHidden(document.querySelector<HTMLElement>('.wspd-card')!, !vm.legend.speed);
  setHidden(document.querySelector<HTMLElement>('.wseg-card')!, !vm.legend.segment);
  setText(q('seg-segment'), r.seg.segment);
  setText(q('seg-t'), r.seg.t);
  setText(q('seg-speed'), r.seg.speed);
  setText(q('spd-segment'), r.spd.segment);
  setText(q('spd-t'), r.spd.t);
  setText(q('spd-s'), r.spd.s);
  setText(q('spd-speed'), r.spd.speed);
  setText(q('spd-planned'), r.spd.planned);
  // Speeds are magnitudes; the direction is said beside them (a profile that goes back walks him backwards).
  setHidden(q('spd-backward'), !r.spd.backward);
  setHidden(q('spd-limit-wrap'), r.spd.limit === null);
  setText(q('spd-limit'), r.spd.limit ?? '');
  const ll = vm.limitLegend;
  setHidden(q('limit-legend'), ll === null);
  if (ll) {
    setText(q('limit-legend-lo'), ll.lo);
    setText(q('limit-legend-hi'), ll.hi);
    const ramp = q('limit-legend').querySelector<HTMLElement>('.ramp')!;
    if (ramp.style.background !== ll.ramp) ramp.style.background = ll.ramp;
  }
  setText(q('speed-caption-seg'), vm.speedPlot.segmentWise);
  setText(q('speed-caption-spd'), vm.speedPlot.controlled);
  setHidden(q('speed-caption-seg-wrap'), !vm.speedPlot.show.segment);
  setHidden(q('speed-caption-spd-wrap'), !vm.speedPlot.show.speed);
  setText(q('samples-legend'), vm.samplesLegend);
  for (const el of document.querySelectorAll<HTMLElement>('.legend [data-legend]')) {
    setHidden(el, !vm.legend[el.dataset.legend as keyof ViewModel['legend']]);
  }
}

export function renderProfileText(vm: ViewModel): void {
  setText(q('formula'), vm.profile.formula);
  const warnings = q('profile-warnings');
  const key = vm.profile.warnings.join('|');
  if (warnings.dataset.key !== key) {
    warnings.dataset.key = key;
    warnings.replaceChildren(...vm.profile.warnings.map((p) => Object.assign(document.createElement('p'), { textContent: p })));
  }
}

export function renderLookup(vm: ViewModel): void {
  setValue(q<HTMLInputElement>('lookup-s'), vm.lookup.value);
  setHidden(q('picked'), vm.lookup.picked === null);
  setText(q('picked'), vm.lookup.picked ?? '');
  setChecked(q<HTMLInputElement>('follow'), vm.lookup.follow);
  const list = q('lookup-steps');
  const key = vm.lookup.steps.join('\n');
  if (list.dataset.key !== key) {
    list.dataset.key = key;
    list.replaceChildren(...vm.lookup.steps.map((text) => Object.assign(document.createElement('li'), { textContent: text })));
  }
  // The first four steps read two rows: hovering or focusing one marks them (linked highlighting).
  const rows = `${vm.lookup.rows[0]} ${vm.lookup.rows[1]}`;
  [...list.children].forEach((li, i) => {
    const el = li as HTMLElement;
    if (i < 4 && el.dataset.rows !== rows) { el.dataset.rows = rows; el.tabIndex = 0; }
  });
}

/** The lane pair's controls and its readout under the canvas. */
export function renderLanes(vm: ViewModel): void {
  const l = vm.lanes;
  setChecked(q<HTMLInputElement>('lanes'), !!l);
  const width = q<HTMLInputElement>('lane-width');
  setDisabled(width, !l);
  setValue(width, l ? l.width : '');
  setHidden(q('lanes-legend'), !l);
  if (!l) return;
  setText(q('lanes-width'), l.width);
  setText(q('lane-left'), l.left || '…');
  setText(q('lane-right'), l.right || '…');
  setText(q('lane-curve'), l.curve || '…');
  setText(q('lanes-note'), l.text);
}

export function renderLens(vm: ViewModel): void {
  const L = vm.lens;
  setHidden(q('lens-panel'), !L);
  setHidden(q('lens-legend'), !L);
  setHidden(q('err-col'), !L);
  if (!L) return;
  setText(q('lens-max'), L.max);
  q('lens-max').dataset.value = String(L.maxValue);
  setText(q('lens-rel'), L.rel);
  setText(q('lens-mean'), L.mean);
  setText(q('lens-ripple'), L.ripple);
  setText(q('lens-ripple-note'), L.rippleNote);
  q('lens-ripple').dataset.for = L.rippleFor;
  setText(q('lens-legend-hi'), L.legendHi);
  setText(q('lens-needed'), L.needed);
  q('lens-needed').dataset.for = L.neededFor;
  setText(q('lens-needed-error'), L.neededError);
  q('lens-needed-error').dataset.value = String(L.neededErrorValue);
  const apply = q<HTMLButtonElement>('lens-apply');
  setDisabled(apply, L.apply === null);
  apply.dataset.n = L.apply === null ? '' : String(L.apply);
  const ramp = q('lens-legend').querySelector<HTMLElement>('.ramp')!;
  if (ramp.style.background !== L.ramp) ramp.style.background = L.ramp;
}

/** What each row of the keyframe table shows, as one string. */
const keyRows = new WeakMap<Element, string>();
/** The rows a Keyframes table body shows now, by keyframe index (a DOM cache, keyed by the body). */
const keyWindows = new WeakMap<HTMLElement, { first: number; last: number; selected: number | null; around: boolean }>();
/** Rows above and below the ones in view, made ahead of a scroll. */
const KEY_OVERSCAN = 6;

export interface KeyframeRoots { scroller: HTMLElement; body: HTMLTableSectionElement }

/**
 * The Keyframes table, editable x and y (a teacher types the lecture's numbers), virtualized like the Sample
 * table: only the rows in view (and a few either side) are in the page, so a drag on 2,000 keyframes lays
 * out 30 rows, not 2,000 (their layout took 35 ms of each frame at 1,000). Each row stays bound to its
 * keyframe while it is shown: a scroll adds rows at one end and takes them away at the other, never moving
 * the row being typed in, which (with its field focused) stays in the page however far the table scrolls.
 * A keyframe selected elsewhere (on the canvas) is scrolled into view. `box`: the scroller's height, scroll
 * position and one row's height, read before the frame wrote to the page.
 */
export function renderKeyframes(roots: KeyframeRoots, rows: KeyRows, box: { height: number; top: number; row: number }): void {
  const { scroller, body } = roots;
  const n = rows.count, rowH = box.row > 4 ? box.row : 24, viewHeight = box.height || 240;
  const before = keyWindows.get(body);
  let top = box.top;
  if (rows.selected !== null && rows.selected < n && rows.selected !== before?.selected) {
    const y = rows.selected * rowH;
    if (y < top || y + 2 * rowH > top + viewHeight) top = Math.max(0, y - viewHeight / 2);
  }
  let first = Math.max(0, Math.min(n - 1, Math.floor(top / rowH) - KEY_OVERSCAN));
  let last = Math.min(n - 1, Math.ceil((top + viewHeight) / rowH) + KEY_OVERSCAN);
  if (n === 0) { first = 0; last = -1; }
  // The row being typed in (its field focused) stays in the page, where it is: never moved, never rebound.
  const focusedRow = body.contains(document.activeElement) ? document.activeElement!.closest('tr') : null;
  const focused = focusedRow ? Number(focusedRow.dataset.index) : NaN;
  if (focusedRow && focused >= 0 && focused < n) {
    aroundFocused(body, focusedRow, focused, first, last, n, rowH, rows);
    keyWindows.set(body, { first, last, selected: rows.selected, around: true });
  } else {
    // The data rows in the page now, in order, between the two spacers (rebuilt after a render around a
    // focused row, which may have left a third spacer).
    if (before?.around || body.rows.length < 2 || body.rows[0]!.dataset.spacer !== 'top') body.replaceChildren(keySpacer('top'), keySpacer('bottom'));
    const bottom = body.rows[body.rows.length - 1]!;
    const spare: HTMLTableRowElement[] = [];
    let was = before && !before.around && body.rows.length > 2 ? { first: before.first, last: before.last } : null;
    if (was && (was.last < first || was.first > last)) was = null;
    for (let i = body.rows.length - 2; i >= 1; i--) {
      const tr = body.rows[i]!, k = Number(tr.dataset.index);
      if (!was || !(k >= first && k <= last)) { spare.push(tr); tr.remove(); }
    }
    const make = (): HTMLTableRowElement => spare.pop() ?? keyRow();
    if (!was) {
      const frag = document.createDocumentFragment();
      for (let k = first; k <= last; k++) frag.append(make());
      body.insertBefore(frag, bottom);
    } else {
      const head = document.createDocumentFragment(), tail = document.createDocumentFragment();
      for (let k = first; k < was.first; k++) head.append(make());
      for (let k = was.last + 1; k <= last; k++) tail.append(make());
      body.insertBefore(head, body.rows[1]!);
      body.insertBefore(tail, bottom);
    }
    keyWindows.set(body, { first, last, selected: rows.selected, around: false });
    setSpacer(body.rows[0]!, first * rowH);
    setSpacer(bottom, Math.max(0, n - 1 - last) * rowH);
    for (let k = first; k <= last; k++) writeKeyRow(body.rows[k - first + 1]!, k, rows.row(k));
  }
  const table = body.parentElement;
  if (table) setAttr(table, 'aria-rowcount', String(n + 1));
  // (the box, not scrollTop: reading the page after this frame wrote to it would lay the page out there)
  if (top !== box.top) scroller.scrollTop = top;
}

/**
 * The rows in view with a focused row kept where it is (its element never leaves the page, so its field keeps
 * focus and what is typed in it): every other row and spacer is taken out and put back around it, with a
 * spacer between it and the rows in view when it lies outside them. Only while a field of the table has focus.
 */
function aroundFocused(body: HTMLTableSectionElement, focusedRow: HTMLTableRowElement, f: number, first: number, last: number, n: number, rowH: number, rows: KeyRows): void {
  const spare: HTMLTableRowElement[] = [];
  for (const tr of Array.from(body.rows)) if (tr !== focusedRow) { tr.remove(); if (!tr.dataset.spacer) spare.push(tr); }
  const row = (k: number): HTMLTableRowElement => { const tr = spare.pop() ?? keyRow(); writeKeyRow(tr, k, rows.row(k)); return tr; };
  const gap = (height: number, which: 'top' | 'bottom'): HTMLTableRowElement => { const tr = keySpacer(which); setSpacer(tr, height); return tr; };
  const before = document.createDocumentFragment(), after = document.createDocumentFragment();
  const lo = Math.min(first, f), hi = Math.max(last, f);
  before.append(gap(lo * rowH, 'top'));
  for (let k = Math.max(first, 0); k <= last && k < f; k++) before.append(row(k));
  // (between the rows in view and a focused row above or below them)
  if (f < first) after.append(gap((first - f - 1) * rowH, 'top'));
  if (f > last && last >= first) before.append(gap((f - last - 1) * rowH, 'top'));
  for (let k = Math.max(first, f + 1); k <= last; k++) after.append(row(k));
  after.append(gap(Math.max(0, n - 1 - hi) * rowH, 'bottom'));
  writeKeyRow(focusedRow, f, rows.row(f));
  body.insertBefore(before, focusedRow);
  body.insertBefore(after, focusedRow.nextSibling);
}

function keySpacer(which: 'top' | 'bottom'): HTMLTableRowElement {
  const tr = document.createElement('tr');
  tr.dataset.spacer = which;
  tr.setAttribute('aria-hidden', 'true');
  tr.className = 'spacer';
  const td = document.createElement('td');
  td.colSpan = 4;
  tr.append(td);
  return tr;
}

function setSpacer(tr: HTMLTableRowElement, height: number): void {
  const td = tr.cells[0]!, h = `${height}px`;
  if (td.style.height !== h) td.style.height = h;
  if (tr.hidden !== (height === 0)) tr.hidden = height === 0;
}

function keyRow(): HTMLTableRowElement {
  const tr = document.createElement('tr');
  const name = document.createElement('th');
  name.scope = 'row';
  tr.append(name);
  for (const axis of [0, 1] as const) {
    const td = document.createElement('td');
    const input = document.createElement('input');
    input.type = 'number';
    input.step = 'any';
    input.dataset.axis = String(axis);
    td.append(input);
    tr.append(td);
  }
  const td = document.createElement('td');
  const del = document.createElement('button');
  del.type = 'button';
  del.textContent = '✕';
  td.append(del);
  tr.append(td);
  return tr;
}

function writeKeyRow(tr: HTMLTableRowElement, i: number, k: KeyRow): void {
  // An unchanged row is not touched. (a field whose text the user changed, say a value the app refused, is
  // written again)
  const sign = `${i}|${k.label}|${k.x}|${k.y}|${k.fullX}|${k.fullY}|${k.editable}|${k.removable}|${k.selected}`;
  const fx = tr.cells[1]!.firstElementChild as HTMLInputElement, fy = tr.cells[2]!.firstElementChild as HTMLInputElement;
  if (keyRows.get(tr) === sign && fx.value === k.x && fy.value === k.y) return;
  keyRows.set(tr, sign);
  tr.dataset.index = String(i);
  setAttr(tr, 'aria-rowindex', String(i + 2));
  tr.classList.toggle('selected', k.selected);
  setText(tr.cells[0]!, k.label);
  for (const axis of [0, 1] as const) {
    const input = tr.cells[axis + 1]!.firstElementChild as HTMLInputElement;
    setAttr(input, 'aria-label', `${k.label} ${axis === 0 ? 'x' : 'y'}`);
    setDisabled(input, !k.editable);
    // Four decimals fit the field (a drag makes many more); the full value is in the tooltip.
    setValue(input, axis === 0 ? k.x : k.y);
    const full = axis === 0 ? k.fullX : k.fullY;
    if (input.title !== full) input.title = full;
  }
  const del = tr.cells[3]!.firstElementChild as HTMLButtonElement;
  setAttr(del, 'aria-label', `Remove ${k.label}`);
  setDisabled(del, !k.removable);
}
