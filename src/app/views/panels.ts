/**
 * The page's smaller panels: the top bar, the message, the Curve controls, the Keyframes table, the lookup
 * steps, the playback controls and the two Watsons' readouts, the profile's formula and warnings, and the
 * accuracy lens. Each renders its part of the view model into the elements it is given.
 */
import type { KeyRow, ViewModel } from '../derive/viewModel.js';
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

/** The Keyframes table: editable x and y, so a teacher can type the lecture's numbers. */
/** What each row of the keyframe table shows, as one string. */
const keyRows = new WeakMap<Element, string>();

export function renderKeyframes(body: HTMLTableSectionElement, rows: readonly KeyRow[]): void {
  while (body.rows.length > rows.length) body.lastElementChild!.remove();
  while (body.rows.length < rows.length) {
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
    body.append(tr);
  }
  rows.forEach((k, i) => {
    const tr = body.rows[i]!;
    // An unchanged row is not touched (2,000 rows read and written each frame cost about 7 ms of it).
    // (a field whose text the user changed, say a value the app refused, is written again)
    const sign = `${i}|${k.label}|${k.x}|${k.y}|${k.fullX}|${k.fullY}|${k.editable}|${k.removable}|${k.selected}`;
    const [fx, fy] = [1, 2].map((c) => tr.cells[c]!.firstElementChild as HTMLInputElement);
    if (keyRows.get(tr) === sign && fx!.value === k.x && fy!.value === k.y) return;
    keyRows.set(tr, sign);
    tr.dataset.index = String(i);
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
  });
}
