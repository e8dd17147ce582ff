/**
 * Wiring: DOM events → actions → the pure reducer → one requestAnimationFrame render of the derived state.
 * The document is saved to localStorage and the address bar after every committed change.
 */
import { locate, tableRow } from 'arcpace';
import { derive, measuredSpeed, type Derived } from './derive.js';
import { cssAnimation } from './exports.js';
import { lens, samplesNeeded, VIRIDIS } from './lens.js';
import { STEPS, STEP_COUNT, renderBlocks, stepFromHash, type LessonApi, type LessonStep } from './lesson.js';
import { initialStore, reduce, samplesPerSegmentCap, type Action, type Edit, type Store } from './reduce.js';
import {
  LIMITS, decodeFromUrl, defaultDoc, encodeForUrl, parseDocument, serialize, type Doc, type Parsed, type Point, type PresetName,
} from './state.js';
import { COLORS, fmt, type Frame } from './views/canvas.js';
import { drawCurve } from './views/curveCanvas.js';
import { drawProfile, drawSpeedPlot, drawVelocity, type PlotFrame } from './views/plots.js';
import { SampleTableView, renderLookup } from './views/sampleTable.js';

const STORAGE_KEY = 'arcpace.document.v1';
/** Where this browser notes the last document it put in the address bar. */
const OWN_URL_KEY = `${STORAGE_KEY}.url`;
/**
 * The work a shared link displaced, oldest first (at most 10): kept in storage, not only in memory, so that
 * Undo still brings it back after a reload. An entry goes when it is the document again.
 */
const DISPLACED_KEY = `${STORAGE_KEY}.displaced`;
/** The last shared link opened here, as its address had it: its document, unedited, need not be kept aside. */
const LINK_KEY = `${STORAGE_KEY}.link`;
/** The longest encoded document put in an address: servers commonly refuse requests over 8 kB. */
const URL_DOC_LIMIT = 6000;
/** Timers of the address-bar update and of a confirmation's fading (declared before the start-up uses them). */
let saveTimer = 0;
let messageTimer = 0;
const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

// ---------------------------------------------------------------------------------------------------------
// Session state (not saved): playback, selection, the frames of the last drawing.

const session = {
  time: 0,
  playing: false,
  lastTick: 0,
  selected: null as number | null,
  follow: true,
  curveFrame: null as Frame | null,
  profileFrame: null as PlotFrame | null,
  frameTimes: [] as { ms: number; rebuilt: string }[],
  /** Lesson mode: the step shown (1-based), the user's own store kept aside, the rows revealed in step 3. */
  lesson: null as { step: number; saved: Store; rows: number } | null,
  lensOn: false,
  lensEps: 1e-3,
  /** The s the Lookup panel follows when it follows Watson (as last rendered). */
  followS: 0,
};

function startingDocument(): { doc: Doc; message: string | null; displaced: Doc[]; staleUrl?: boolean; note?: boolean; link?: string } {
  const param = new URLSearchParams(location.search).get('doc');
  const stored = fromStorage();
  let own: string | null = null;
  try { own = localStorage.getItem(OWN_URL_KEY); } catch { /* storage may be blocked */ }
  // The address holds the copy this browser last put there: the saved work is as new or newer.
  if (param && param === own && localStorageHas() && stored.message === null) {
    return { ...stored, displaced: displacedWork(stored.doc), staleUrl: true };
  }
  if (param) {
    const parsed = decodeFromUrl(param);
    if (!parsed.ok) return { ...stored, message: `The link's document could not be opened: ${parsed.error}`, displaced: displacedWork(stored.doc) };
    // A shared link opens its own document. The work saved in this browser, if it differs (and is not just an
    // earlier link, unedited), is kept aside in storage and in this session's Undo, even if storage is full.
    let lastLink: string | null = null;
    try { lastLink = localStorage.getItem(LINK_KEY); } catch { /* storage may be blocked */ }
    const earlier = lastLink ? decodeFromUrl(lastLink) : null;
    const uneditedLink = !!earlier?.ok && serialize(earlier.doc) === serialize(stored.doc);
    const differs = localStorageHas() && stored.message === null && serialize(stored.doc) !== serialize(parsed.doc);
    const kept = differs && !uneditedLink ? keepDisplaced(stored.doc) : true;
    const displaced = displacedWork(parsed.doc);
    if (differs && !displaced.some((d) => serialize(d) === serialize(stored.doc))) displaced.push(stored.doc);
    const notes = [
      stored.message,
      differs ? 'Opened the document in the link. Undo brings back the work saved in this browser (after a reload too).' : null,
    ].filter(Boolean);
    return {
      doc: parsed.doc,
      message: notes.length ? notes.join(' ') : null,
      displaced,
      note: stored.message === null,
      // Saved as this browser's only when that cannot lose anything: the old work was kept, and was readable.
      ...(kept && stored.message === null ? { link: param } : {}),
    };
  }
  const displaced = displacedWork(stored.doc);
  // Said once per browser session, not at every reload.
  let noted = false;
  try { noted = sessionStorage.getItem(`${DISPLACED_KEY}.noted`) !== null; sessionStorage.setItem(`${DISPLACED_KEY}.noted`, '1'); } catch { /* ignore */ }
  return {
    ...stored,
    message: stored.message ?? (displaced.length && !noted ? 'Undo brings back the work you had before opening a shared link.' : null),
    displaced,
    note: stored.message === null,
  };
}

function displacedList(): string[] {
  try {
    const list: unknown = JSON.parse(localStorage.getItem(DISPLACED_KEY) ?? '[]');
    return Array.isArray(list) ? list.filter((x): x is string => typeof x === 'string') : [];
  } catch { return []; }
}

/** Writes the list (the first entry, usually the user's own work, is never the one dropped); false if it failed. */
function writeDisplaced(list: string[]): boolean {
  const capped = list.length > 10 ? [list[0]!, ...list.slice(-9)] : list;
  try {
    if (capped.length) localStorage.setItem(DISPLACED_KEY, JSON.stringify(capped));
    else localStorage.removeItem(DISPLACED_KEY);
    return true;
  } catch { return false; /* quota or privacy mode */ }
}

function keepDisplaced(doc: Doc): boolean {
  const text = serialize(doc);
  return writeDisplaced([...displacedList().filter((t) => t !== text), text]);
}

/** The displaced documents that can be read and differ from `current`, oldest first: the start of Undo. */
function displacedWork(current: Doc): Doc[] {
  const now = serialize(current);
  return displacedList().filter((t) => t !== now).map((t) => parseDocument(t)).flatMap((p) => (p.ok ? [p.doc] : []));
}

function localStorageHas(): boolean {
  try { return localStorage.getItem(STORAGE_KEY) !== null; } catch { return false; }
}

function fromStorage(): { doc: Doc; message: string | null } {
  let text: string | null = null;
  try { text = localStorage.getItem(STORAGE_KEY); } catch { /* storage may be blocked */ }
  if (!text) return { doc: defaultDoc(), message: null };
  const parsed: Parsed = parseDocument(text);
  if (parsed.ok) return { doc: parsed.doc, message: null };
  // Keep the unreadable text aside rather than overwrite it: nothing the user made is thrown away.
  try { localStorage.setItem(`${STORAGE_KEY}.unreadable`, text); } catch { /* ignore */ }
  return { doc: defaultDoc(), message: `Your saved work could not be read (${parsed.error}) It is kept aside; starting from the lecture example.` };
}

const start = startingDocument();
let store: Store = start.displaced.length ? { ...initialStore(start.doc), past: start.displaced } : initialStore(start.doc);
if (start.message) showMessage(start.message, !!start.note);
if (start.link) {
  // The link's document is now this browser's: saved, and its address noted as this browser's own copy, so
  // a reload (even straight after an edit) keeps working on it instead of opening the link afresh.
  try {
    localStorage.setItem(STORAGE_KEY, serialize(store.doc));
    localStorage.setItem(OWN_URL_KEY, start.link);
    localStorage.setItem(LINK_KEY, start.link);
  } catch { /* storage may be blocked: the address still has it */ }
}
if (start.staleUrl) save(store.doc);

function dispatch(action: Action): void {
  const before = store;
  store = reduce(store, action);
  if (store === before) return;
  // In a lesson the user's own document is kept aside, untouched: lesson edits are not saved.
  // A drag saves once, when it is committed (its moves change the document while dragStart is set).
  const committedDrag = action.type === 'dragCommit' && before.dragStart !== null && before.dragStart !== store.doc;
  if ((committedDrag || (store.doc !== before.doc && !store.dragStart)) && !session.lesson) save(store.doc);
  if (store.doc !== before.doc && !$('message').hidden && !$('message').classList.contains('ok')) hideMessage();
  if (action.type === 'preset' || action.type === 'load') session.selected = null;
  if (session.selected !== null && session.selected >= store.doc.keyframes.length) session.selected = null;
  requestRender();
}

function save(doc: Doc): void {
  const text = serialize(doc);
  try { localStorage.setItem(STORAGE_KEY, text); } catch { /* quota or privacy mode: the URL still has it */ }
  // Displaced work stays kept even when Undo brings it back: a Redo and a reload must not lose it. It is only
  // left out of Undo while it is the document itself (displacedWork).
  // The address bar carries the document too, so a reload or a shared link restores it. Its update waits
  // for a pause in the edits (browsers limit how often it may change); the copy it writes is noted, so a
  // reload before the next update knows the address holds this browser's own older copy, not a shared link.
  window.clearTimeout(saveTimer);
  saveTimer = window.setTimeout(() => {
    const url = new URL(location.href);
    const encoded = encodeForUrl(doc);
    // A document too large for an address (servers refuse those over about 8 kB, and the page would not load
    // again) is not put there: the address loses its ?doc=, and the saved copy is what a reload opens.
    if (encoded.length > URL_DOC_LIMIT) url.searchParams.delete('doc');
    else url.searchParams.set('doc', encoded);
    history.replaceState(null, '', url);
    try {
      if (encoded.length > URL_DOC_LIMIT) localStorage.removeItem(OWN_URL_KEY);
      else localStorage.setItem(OWN_URL_KEY, encoded);
    } catch { /* ignore */ }
  }, 150);
}

/**
 * A message above the page: a confirmation (ok) goes after 4 s; an error stays until it is dismissed or the
 * document changes (the user has moved on), so it cannot be missed but does not linger.
 */
function showMessage(text: string, ok = false, sticky = false): void {
  const el = $('message');
  $('message-text').textContent = text;
  el.className = ok ? 'ok' : '';
  el.hidden = false;
  window.clearTimeout(messageTimer);
  if (ok && !sticky) messageTimer = window.setTimeout(hideMessage, 4000);
}
function hideMessage(): void {
  window.clearTimeout(messageTimer);
  $('message').hidden = true;
}
$('message-close').addEventListener('click', () => { hideMessage(); requestRender(); });

// ---------------------------------------------------------------------------------------------------------
// Rendering: at most once per animation frame, only when something changed or playback runs.

let renderQueued = false;
function requestRender(): void {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(frame);
}

// ---------------------------------------------------------------------------------------------------------
// Focus: a control that disables, hides or replaces itself (Next on the last step, the last Undo, Dismiss,
// Leave lesson, a lesson step's own buttons) must not drop keyboard users back at the top of the page.

/** The two elements focused last: [before, latest]. */
const focusTrail: [HTMLElement | null, HTMLElement | null] = [null, null];
document.addEventListener('focusin', (e) => {
  const el = e.target as HTMLElement;
  if (el !== focusTrail[1]) { focusTrail[0] = focusTrail[1]; focusTrail[1] = el; }
});
let focusCheckDue = false;
for (const type of ['keydown', 'click']) document.addEventListener(type, () => { focusCheckDue = true; }, true);
// A click on the canvas or the page puts focus on the page on purpose: nothing to rescue after that.
document.addEventListener('pointerdown', (e) => {
  if (!(e.target as HTMLElement).closest('button, input, select, textarea, a, [tabindex]')) focusTrail[1] = null;
}, true);
/** Where focus goes when the element with this id can no longer hold it. */
const FOCUS_NEXT: Record<string, string> = {
  'lesson-next': 'lesson-prev', 'lesson-prev': 'lesson-next', 'lesson-leave': 'lesson-toggle', 'lesson-toggle': 'lesson-toggle',
  undo: 'redo', redo: 'undo',
};
function usable(el: HTMLElement | null): boolean {
  return !!el && el.isConnected && !(el as HTMLButtonElement).disabled && el.offsetParent !== null;
}
function rescueFocus(): void {
  // Only in the frame after a key or a click: that is what can disable or hide the focused control, and the
  // check reads layout (offsetParent), which playback frames should not pay for.
  if (!focusCheckDue) return;
  focusCheckDue = false;
  // Focus is lost when it fell back to the page, or still sits on a control that is now disabled or hidden.
  const active = document.activeElement as HTMLElement | null;
  const lost = active && active !== document.body ? active : focusTrail[1];
  if (!lost || usable(lost)) return;
  const candidates = [
    FOCUS_NEXT[lost.id] ? $(FOCUS_NEXT[lost.id]!) : null,
    // Dismiss: back to where the user was before the message took focus.
    lost.id === 'message-close' ? focusTrail[0] : null,
    // A lesson step's own control, replaced by the next step's: the step's Next (or Previous) button.
    !lost.isConnected && session.lesson ? $('lesson-next') : null,
    !lost.isConnected && session.lesson ? $('lesson-prev') : null,
  ];
  candidates.find((c): c is HTMLElement => usable(c))?.focus();
}

function frame(now: number): void {
  renderQueued = false;
  const doc = store.doc;
  if (session.playing) {
    const dt = session.lastTick ? Math.min(0.1, (now - session.lastTick) / 1000) : 0;
    session.lastTick = now;
    let t = session.time + dt;
    if (t >= doc.duration) {
      if (doc.loop) t %= doc.duration;
      else { t = doc.duration; session.playing = false; }
    }
    session.time = t;
  }
  const started = performance.now();
  const d = derive(doc);
  render(d);
  const ms = performance.now() - started;
  rescueFocus();
  session.frameTimes.push({ ms, rebuilt: d.rebuilt });
  if (session.frameTimes.length > 600) session.frameTimes.shift();
  if (session.playing) requestRender();
}

const tableView = new SampleTableView($('table-scroll'), $('sample-table') as HTMLTableElement, $('row-count') as HTMLOutputElement);

const legendItems = Array.from(document.querySelectorAll<HTMLElement>('.legend [data-legend]'));

function render(d: Derived): void {
  const doc = d.doc;
  session.time = Math.min(session.time, doc.duration);
  const time = session.time;
  const lookupS = doc.lookup ?? d.controlled.sAt(Math.min(time, doc.duration * (1 - 1e-9)));
  // Following Watson, the field shows the s being looked up.
  session.followS = lookupS;
  if (doc.lookup === null) setValue('lookup-s', lookupS.toFixed(4));
  const step = currentStep();
  const lesson = session.lesson;
  const overlay = step && lesson ? { ...step.overlay, rows: step.rowByRow ? Math.min(lesson.rows, d.table.rows) : step.overlay.rows } : null;
  const L = session.lensOn && !step ? lens(d) : null;

  session.curveFrame = drawCurve($<HTMLCanvasElement>('curve'), { derived: d, time, lookupS, selected: session.selected, overlay, lens: L }, requestRender);
  // The legend names only what the canvas draws (a lesson step may leave out the Watsons or the ticks).
  const drawn = { ticks: !overlay || overlay.ticks, segment: !overlay || overlay.watsons !== 'none', speed: !overlay || overlay.watsons === 'both' };
  for (const el of legendItems) el.hidden = !drawn[el.dataset.legend as keyof typeof drawn];
  renderKeyframeHandles(d);
  const tf = Math.min(1, time / doc.duration);
  session.profileFrame = drawProfile($<HTMLCanvasElement>('profile'), d, tf);
  renderProfileHandles(d);
  drawVelocity($<HTMLCanvasElement>('velocity'), d, tf);
  drawSpeedPlot($<HTMLCanvasElement>('speed-plot'), d, tf);

  const enclosing = renderLookup($('lookup-steps') as HTMLOListElement, d, lookupS);
  const shown = step?.table ? step.table() : d.table;
  $('err-col').hidden = !L;
  $('sample-table').classList.toggle('with-error', !!L);
  if (step && lesson && step.rowByRow) {
    tableView.render(shown, Math.min(lesson.rows, shown.rows) - 1, true, { limit: lesson.rows });
  } else if (step?.table) {
    tableView.render(shown, locate(shown, lookupS).index, true);
  } else {
    tableView.render(shown, enclosing, doc.lookup === null || !session.playing, { errors: L ? L.rowErrors : null });
  }
  renderControls(d);
  renderLens(d, L);
  renderLesson(d, step);
  renderKeyframesList(d);
  renderReadouts(d, time);
}

// ---------------------------------------------------------------------------------------------------------
// Lesson mode. The step is in the URL hash (#lesson/N); each step loads its own document into a store of its
// own, and the user's store (document and undo history) is kept aside until the lesson is left.

function currentStep(): LessonStep | null {
  return session.lesson ? STEPS[session.lesson.step - 1]! : null;
}

const lessonApi: LessonApi = {
  dispatch: (a) => dispatch(a),
  store: () => store,
  rows: () => session.lesson?.rows ?? 1,
  setRows: (n) => {
    if (!session.lesson) return;
    const max = derive(store.doc).table.rows;
    session.lesson.rows = Math.max(1, Math.min(max, n));
    requestRender();
  },
};

function openStep(n: number): void {
  const saved = session.lesson ? session.lesson.saved : store;
  if (!session.lesson && store.dragStart) store = reduce(store, { type: 'dragCancel' });
  const step = STEPS[n - 1]!;
  session.lesson = { step: n, saved, rows: 1 };
  store = initialStore(step.doc());
  session.time = 0;
  session.playing = false;
  session.selected = null;
  document.body.classList.add('lesson-mode');
  document.body.dataset.show = step.show;
  $('lesson').hidden = false;
  $('lesson-controls').replaceChildren(...(step.controls?.(lessonApi) ?? []));
  $('lesson-text').dataset.key = '';
  requestRender();
}

function closeLesson(): void {
  if (!session.lesson) return;
  store = session.lesson.saved;
  session.lesson = null;
  session.time = 0;
  session.playing = false;
  session.selected = null;
  document.body.classList.remove('lesson-mode');
  delete document.body.dataset.show;
  $('lesson').hidden = true;
  $('lesson-controls').replaceChildren();
  requestRender();
}

function syncLessonFromHash(): void {
  const n = stepFromHash(location.hash);
  if (n === null) { closeLesson(); return; }
  // #lesson/0, #lesson/12 or #lesson/abc open the nearest step; the address then names that step.
  if (location.hash !== `#lesson/${n}`) history.replaceState(null, '', `#lesson/${n}`);
  if (session.lesson?.step !== n) openStep(n);
}

function goToStep(n: number): void {
  const target = Math.max(1, Math.min(STEP_COUNT, n));
  if (location.hash !== `#lesson/${target}`) location.hash = `#lesson/${target}`;
  else syncLessonFromHash();
}

function leaveLesson(): void {
  history.pushState(null, '', `${location.pathname}${location.search}`);
  closeLesson();
}

function renderLesson(d: Derived, step: LessonStep | null): void {
  if (!step || !session.lesson) return;
  const n = session.lesson.step;
  setText('lesson-counter', `Step ${n} of ${STEP_COUNT}`);
  setText('lesson-title', `${n}. ${step.title}`);
  $<HTMLButtonElement>('lesson-prev').disabled = n <= 1;
  $<HTMLButtonElement>('lesson-next').disabled = n >= STEP_COUNT;
  const rowsButton = document.getElementById('lesson-next-sample') as HTMLButtonElement | null;
  if (rowsButton) rowsButton.disabled = session.lesson.rows >= d.table.rows;
  const slider = document.getElementById('lesson-samples') as HTMLInputElement | null;
  if (slider && document.activeElement !== slider) slider.value = String(d.doc.samplesPerSegment);
  const time = Math.min(1, session.time / d.doc.duration);
  renderBlocks($('lesson-text'), step.text(d, { time, rows: session.lesson.rows }));
  for (const el of $('lesson-controls').children) el.dispatchEvent(new Event('lesson-render'));
}

$('lesson-toggle').addEventListener('click', () => (session.lesson ? leaveLesson() : goToStep(1)));
$('lesson-prev').addEventListener('click', () => session.lesson && goToStep(session.lesson.step - 1));
$('lesson-next').addEventListener('click', () => session.lesson && goToStep(session.lesson.step + 1));
$('lesson-leave').addEventListener('click', leaveLesson);
window.addEventListener('hashchange', syncLessonFromHash);

// ---------------------------------------------------------------------------------------------------------
// The accuracy lens: the chosen method against the exact one.

function renderLens(d: Derived, L: ReturnType<typeof lens> | null): void {
  $('lens-panel').hidden = !L;
  $('lens-legend').hidden = !L;
  setChecked('lens', session.lensOn);
  if (!L) return;
  const e = (v: number) => v.toExponential(2);
  setText('lens-max', e(L.maxError));
  $('lens-max').dataset.value = String(L.maxError);
  setText('lens-rel', e(L.relative));
  setText('lens-mean', e(L.meanError));
  setText('lens-ripple', fmt(100 * L.ripple, 3));
  setText('lens-ripple-note', `(uniform profile, ${L.frames} equal time steps)`);
  $('lens-ripple').dataset.for = `${d.doc.method} ${d.doc.samplesPerSegment}`;
  setText('lens-legend-hi', e(L.maxError));
  const apply = $<HTMLButtonElement>('lens-apply');
  if (store.dragStart) { setText('lens-needed', '…'); $('lens-needed').dataset.for = ''; apply.disabled = true; return; }
  const need = samplesNeeded(d.curve, d.doc.method, session.lensEps);
  setText('lens-needed', need.n === null ? `more than ${need.tried}` : String(need.n));
  $('lens-needed').dataset.for = `${d.doc.method} ${session.lensEps}`;
  setText('lens-needed-error', e(need.error));
  $('lens-needed-error').dataset.value = String(need.error);
  apply.disabled = need.n === null || need.n === d.doc.samplesPerSegment;
  apply.dataset.n = need.n === null ? '' : String(need.n);
}

$('lens').addEventListener('change', (e) => { session.lensOn = (e.currentTarget as HTMLInputElement).checked; requestRender(); });
$('lens-eps').addEventListener('change', (e) => {
  const el = e.currentTarget as HTMLInputElement;
  const v = Number(el.value);
  if (el.value.trim() === '' || !(v > 0) || !Number.isFinite(v)) {
    showMessage(`ε must be a positive number; kept ${session.lensEps}.`);
    el.value = String(session.lensEps);
    return;
  }
  session.lensEps = v;
  // ε is not part of the document, so its own good value clears its error.
  hideMessage();
  requestRender();
});
$('lens-apply').addEventListener('click', (e) => {
  const n = Number((e.currentTarget as HTMLElement).dataset.n);
  if (n > 0) dispatch({ type: 'samplesPerSegment', value: n });
});
$('lens-legend').querySelector<HTMLElement>('.ramp')!.style.background =
  `linear-gradient(to right, ${VIRIDIS.map(([r, g, b]) => `rgb(${r}, ${g}, ${b})`).join(', ')})`;

function setValue(id: string, value: string): void {
  const el = $<HTMLInputElement>(id);
  if (document.activeElement !== el && el.value !== value) el.value = value;
}
function setChecked(id: string, value: boolean): void {
  const el = $<HTMLInputElement>(id);
  if (el.checked !== value) el.checked = value;
}
function setText(id: string, value: string): void {
  const el = $(id);
  if (el.textContent !== value) el.textContent = value;
}

function renderControls(d: Derived): void {
  const doc = d.doc;
  setValue('curve-type', doc.curve.type);
  setValue('ends', doc.curve.ends);
  $<HTMLSelectElement>('ends').disabled = !['catmullRom', 'centripetal', 'chordal'].includes(doc.curve.type) || doc.curve.closed;
  setChecked('closed', doc.curve.closed);
  $<HTMLInputElement>('closed').disabled = doc.curve.type === 'graph';
  setValue('spp', String(doc.samplesPerSegment));
  setValue('spp-range', String(Math.min(64, doc.samplesPerSegment)));
  setChecked('segment-ends', doc.segmentEnds);
  setValue('method', doc.method);
  setValue('profile-kind', doc.profile.kind);
  setValue('duration', String(doc.duration));
  setChecked('loop', doc.loop);
  const time = $<HTMLInputElement>('time');
  if (time.max !== String(doc.duration)) time.max = String(doc.duration);
  setValue('time', String(session.time));
  setText('time-out', `${session.time.toFixed(2)} s / ${doc.duration.toFixed(2)} s`);
  setText('play', session.playing ? 'Pause' : 'Play');
  $<HTMLButtonElement>('undo').disabled = store.past.length === 0;
  $<HTMLButtonElement>('redo').disabled = store.future.length === 0;
  setText('lesson-toggle', session.lesson ? 'Leave lesson' : 'Lesson');
  $('lesson-toggle').setAttribute('aria-pressed', String(!!session.lesson));
  setChecked('follow', doc.lookup === null);
  if (doc.lookup !== null) setValue('lookup-s', String(doc.lookup));
  const notice = $('notice');
  const noticeText = [d.notice, d.profileError].filter(Boolean).join(' ');
  notice.hidden = !noticeText;
  setText('notice', noticeText);
  const exactNote = d.path.method === 'exact' ? 'exact' : `sum of chords, ${fmt(d.path.length, 4)}`;
  setText('stats', `${d.curve.segmentCount} segment${d.curve.segmentCount === 1 ? '' : 's'} · ${d.path.table.rows} rows per path table · length ${d.path.method === 'exact' ? fmt(d.path.length, 6) : exactNote}`);
  // Profile guidelines, in words.
  const warnings = $('profile-warnings');
  const problems = d.check.problems;
  if (warnings.dataset.key !== problems.join('|')) {
    warnings.dataset.key = problems.join('|');
    warnings.replaceChildren(...problems.map((p) => Object.assign(document.createElement('p'), { textContent: p })));
  }
  setText('formula', formula(d));
}

function formula(d: Derived): string {
  const p = d.doc.profile;
  const t = Math.min(1, session.time / d.doc.duration);
  const now = `now: t = ${fmt(t, 3)}, s(t) = ${fmt(d.profile.distance(t), 4)}, v(t) = ${fmt(d.profile.velocity(t), 4)}`;
  if (p.kind === 'parabolic') return `Parabolic ease: vMax = 2 / (1 + t2 − t1) = 2 / (1 + ${fmt(p.t2, 3)} − ${fmt(p.t1, 3)}) = ${fmt(2 / (1 + p.t2 - p.t1), 4)}; ${now}`;
  if (p.kind === 'sine') return `Sine ease, t1 = ${fmt(p.t1, 3)}, t2 = ${fmt(p.t2, 3)}; ${now}`;
  if (p.kind === 'uniform') return `Uniform: s(t) = t, v(t) = 1; ${now}`;
  if (p.kind === 'custom') return `Custom: a piecewise cubic through the ${p.handles.length} handles that never overshoots them (double-click the plot to add one); ${now}`;
  return `Keyframe timing: keyframe k is reached at its handle's time; ${now}`;
}

function renderReadouts(d: Derived, time: number): void {
  const t = Math.min(time, d.doc.duration * (1 - 1e-9));
  const a = d.segmentWise.paramAt(t), b = d.controlled.paramAt(t);
  setText('seg-segment', String(a.segment));
  setText('seg-t', fmt(a.t, 3));
  setText('seg-speed', fmt(measuredSpeed(d.segmentWise, t), 3));
  setText('spd-segment', String(b.segment));
  setText('spd-t', fmt(b.t, 3));
  setText('spd-s', fmt(d.controlled.sAt(t), 3));
  setText('spd-speed', fmt(measuredSpeed(d.controlled, t), 3));
}

// ---------------------------------------------------------------------------------------------------------
// Keyframe handles: one focusable button per keyframe, positioned over the canvas.

const handleLayer = $('handles');

function renderKeyframeHandles(d: Derived): void {
  const frame = session.curveFrame!;
  const editable = d.doc.curve.type !== 'graph';
  const keys = d.doc.keyframes;
  const hermite = d.doc.curve.type === 'hermite';
  const want = keys.length + (hermite ? keys.length : 0);
  handleLayer.classList.toggle('dense', keys.length > 40);
  while (handleLayer.children.length > want) handleLayer.lastElementChild!.remove();
  while (handleLayer.children.length < want) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'handle';
    handleLayer.append(b);
  }
  keys.forEach((k, i) => {
    const b = handleLayer.children[i] as HTMLButtonElement;
    place(b, frame.toScreen(k[0], k[1]));
    const name = `Keyframe p${i}`;
    if (b.getAttribute('aria-label') !== name) b.setAttribute('aria-label', name);
    b.dataset.index = String(i);
    b.dataset.kind = 'key';
    // A button that was a tangent handle before keyframes were added takes the keyframe's look.
    b.classList.remove('tangent');
    b.title = `${name}: (${fmt(k[0], 3)}, ${fmt(k[1], 3)})`;
    b.classList.toggle('selected', session.selected === i);
    b.disabled = !editable;
  });
  if (hermite) {
    keys.forEach((k, i) => {
      const b = handleLayer.children[keys.length + i] as HTMLButtonElement;
      const m = d.doc.tangents[i]!;
      place(b, frame.toScreen(k[0] + m[0] / 3, k[1] + m[1] / 3));
      b.className = 'handle tangent';
      b.setAttribute('aria-label', `Tangent m${i}`);
      b.title = `Tangent m${i}: (${fmt(m[0], 3)}, ${fmt(m[1], 3)})`;
      b.dataset.index = String(i);
      b.dataset.kind = 'tangent';
      b.disabled = false;
    });
  }
}

function place(el: HTMLElement, [x, y]: [number, number]): void {
  const left = `${x.toFixed(1)}px`, top = `${y.toFixed(1)}px`;
  if (el.style.left !== left) el.style.left = left;
  if (el.style.top !== top) el.style.top = top;
}

/** A pointer drag of a handle: begin / move from the start plus the total offset / commit / cancel. */
function gesture(el: HTMLElement, e: PointerEvent, toEdit: (dx: number, dy: number) => Edit | null): void {
  e.preventDefault();
  el.setPointerCapture(e.pointerId);
  el.focus();
  const x0 = e.clientX, y0 = e.clientY;
  dispatch({ type: 'dragBegin' });
  const move = (ev: PointerEvent) => {
    const ed = toEdit(ev.clientX - x0, ev.clientY - y0);
    if (ed) dispatch({ type: 'dragMove', edit: ed });
  };
  const end = (commit: boolean) => {
    el.removeEventListener('pointermove', move);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', cancel);
    window.removeEventListener('keydown', esc, true);
    dispatch({ type: commit ? 'dragCommit' : 'dragCancel' });
  };
  const up = () => end(true);
  const cancel = () => end(false);
  const esc = (ev: KeyboardEvent) => {
    if (ev.key === 'Escape') { ev.preventDefault(); ev.stopPropagation(); end(false); el.releasePointerCapture(e.pointerId); }
  };
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', cancel);
  window.addEventListener('keydown', esc, true);
}

handleLayer.addEventListener('pointerdown', (e) => {
  const el = (e.target as HTMLElement).closest<HTMLButtonElement>('.handle');
  if (!el || el.disabled || e.button !== 0) return;
  const i = Number(el.dataset.index);
  const doc = store.doc;
  const scale = session.curveFrame!.scale;
  if (el.dataset.kind === 'tangent') {
    const m = doc.tangents[i]!;
    gesture(el, e, (dx, dy) => ({ type: 'setTangent', index: i, vector: [m[0] + (3 * dx) / scale, m[1] - (3 * dy) / scale] }));
    return;
  }
  session.selected = i;
  const k = doc.keyframes[i]!;
  // A keyframe stays on the canvas (8 px inside its edges): dragged past an edge, it waits there, where it
  // can still be grabbed, instead of leaving the view.
  const canvas = $<HTMLCanvasElement>('curve');
  const frame = session.curveFrame!;
  // A keyframe already outside (typed there) may stay where it is: the bounds include where it starts.
  const [left, top] = frame.toWorld(8, 8), [right, bottom] = frame.toWorld(canvas.clientWidth - 8, canvas.clientHeight - 8);
  const within = (v: number, a: number, b: number, start: number) =>
    Math.min(Math.max(v, Math.min(a, b, start)), Math.max(a, b, start));
  gesture(el, e, (dx, dy) => ({
    type: 'moveKeyframe', index: i,
    point: [within(k[0] + dx / scale, left, right, k[0]), within(k[1] - dy / scale, top, bottom, k[1])],
  }));
});

handleLayer.addEventListener('focusin', (e) => {
  const el = (e.target as HTMLElement).closest<HTMLElement>('.handle');
  if (el?.dataset.kind === 'key') { session.selected = Number(el.dataset.index); requestRender(); }
  // A tangent handle is not a keyframe: focusing one leaves no keyframe highlighted.
  else if (el?.dataset.kind === 'tangent' && session.selected !== null) { session.selected = null; requestRender(); }
});

handleLayer.addEventListener('keydown', (e) => {
  const el = (e.target as HTMLElement).closest<HTMLElement>('.handle');
  if (!el || (el.dataset.kind !== 'key' && el.dataset.kind !== 'tangent')) return;
  const i = Number(el.dataset.index);
  const doc = store.doc;
  const step = ((doc.view.xmax - doc.view.xmin) / 200) * (e.shiftKey ? 10 : 1);
  const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
  const mv = moves[e.key];
  if (el.dataset.kind === 'tangent') {
    // The handle sits at p + m/3, so moving it by one step changes the tangent m by three.
    const m = doc.tangents[i];
    if (!mv || !m) return;
    e.preventDefault();
    dispatch({ type: 'setTangent', index: i, vector: [m[0] + 3 * mv[0], m[1] + 3 * mv[1]] });
    return;
  }
  const k = doc.keyframes[i]!;
  if (mv) {
    e.preventDefault();
    dispatch({ type: 'moveKeyframe', index: i, point: [k[0] + mv[0], k[1] + mv[1]] });
  } else if (e.key === 'Delete' || e.key === 'Backspace') {
    e.preventDefault();
    dispatch({ type: 'deleteKeyframe', index: i });
    session.selected = null;
    const next = handleLayer.children[Math.max(0, i - 1)] as HTMLElement | undefined;
    requestAnimationFrame(() => next?.focus());
  }
});

$('curve').addEventListener('dblclick', (e) => {
  const frame = session.curveFrame;
  if (!frame) return;
  const [x, y] = frame.toWorld(e.offsetX, e.offsetY);
  // Insert into the nearest segment: the segment of the nearest sample in the table.
  const d = derive(store.doc);
  const t = d.path.table;
  let best = 0, bestD = Infinity;
  for (let r = 0; r < t.rows; r++) {
    const dd = (t.samples[2 * r]! - x) ** 2 + (t.samples[2 * r + 1]! - y) ** 2;
    if (dd < bestD) { bestD = dd; best = r; }
  }
  const row = tableRow(t, best);
  const keys = store.doc.keyframes.length, closed = store.doc.curve.closed;
  if (store.doc.curve.type === 'bezier' && keys >= (closed ? 3 : 4)) {
    // A Bézier chain gains a whole on-curve point with its two handles (three points), so its end stays put.
    dispatch({ type: 'splitBezier', segment: row.segment, t: Math.min(0.9, Math.max(0.1, row.t)), point: [x, y] });
    session.selected = row.segment * 3 + 3;
    return;
  }
  dispatch({ type: 'addKeyframe', point: [x, y], after: row.segment });
  session.selected = row.segment + 1;
});

// ---------------------------------------------------------------------------------------------------------
// Profile handles.

const profileLayer = $('profile-handles');

function profileHandles(d: Derived): { name: string; t: number; s: number; cls: string; fixed?: boolean }[] {
  const p = d.doc.profile;
  if (p.kind === 'parabolic' || p.kind === 'sine') {
    return [{ name: 'Profile handle t1', t: p.t1, s: d.profile.distance(p.t1), cls: '' }, { name: 'Profile handle t2', t: p.t2, s: d.profile.distance(p.t2), cls: '' }];
  }
  if (p.kind === 'custom') return p.handles.map(([t, s], i) => ({ name: `Profile handle ${i + 1}`, t, s, cls: '' }));
  if (p.kind === 'keyframes') {
    return d.timingHandles.map(([t, s], k, all) => ({ name: `Profile handle p${k}`, t, s, cls: 'timing', fixed: k === 0 || k === all.length - 1 }));
  }
  return [];
}

function renderProfileHandles(d: Derived): void {
  const f = session.profileFrame!;
  const hs = profileHandles(d);
  while (profileLayer.children.length > hs.length) profileLayer.lastElementChild!.remove();
  while (profileLayer.children.length < hs.length) {
    const b = document.createElement('button');
    b.type = 'button';
    profileLayer.append(b);
  }
  hs.forEach((h, i) => {
    const b = profileLayer.children[i] as HTMLButtonElement;
    b.className = `handle profile ${h.cls}`;
    if (b.getAttribute('aria-label') !== h.name) b.setAttribute('aria-label', h.name);
    b.dataset.index = String(i);
    b.title = `${h.name}: t = ${fmt(h.t, 3)}, s = ${fmt(h.s, 3)}`;
    b.disabled = !!h.fixed;
    place(b, [f.x(h.t), f.y(h.s)]);
  });
}

function profileEdit(i: number, t: number, s: number): Edit | null {
  const p = store.doc.profile;
  if (p.kind === 'parabolic' || p.kind === 'sine') return i === 0 ? { type: 'ease', t1: Math.min(t, p.t2), t2: p.t2 } : { type: 'ease', t1: p.t1, t2: Math.max(t, p.t1) };
  if (p.kind === 'custom') return { type: 'profileHandle', index: i, point: [t, s] };
  if (p.kind === 'keyframes') return { type: 'keyframeTime', index: i, time: t };
  return null;
}

profileLayer.addEventListener('pointerdown', (e) => {
  const el = (e.target as HTMLElement).closest<HTMLButtonElement>('.handle');
  if (!el || el.disabled || e.button !== 0) return;
  const i = Number(el.dataset.index);
  const f = session.profileFrame!;
  const h = profileHandles(derive(store.doc))[i]!;
  const x0 = f.x(h.t), y0 = f.y(h.s);
  gesture(el, e, (dx, dy) => profileEdit(i, f.t(x0 + dx), f.v(y0 + dy)));
});

profileLayer.addEventListener('keydown', (e) => {
  const el = (e.target as HTMLElement).closest<HTMLElement>('.handle');
  if (!el) return;
  const i = Number(el.dataset.index);
  const h = profileHandles(derive(store.doc))[i]!;
  const step = e.shiftKey ? 0.05 : 0.01;
  const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
  const mv = moves[e.key];
  if (mv) {
    e.preventDefault();
    const ed = profileEdit(i, h.t + mv[0], h.s + mv[1]);
    if (ed) dispatch(ed);
  } else if ((e.key === 'Delete' || e.key === 'Backspace') && store.doc.profile.kind === 'custom') {
    e.preventDefault();
    dispatch({ type: 'deleteProfileHandle', index: i });
  }
});

$('profile').addEventListener('dblclick', (e) => {
  if (store.doc.profile.kind !== 'custom' || !session.profileFrame) return;
  const f = session.profileFrame;
  dispatch({ type: 'addProfileHandle', point: [f.t(e.offsetX), f.v(e.offsetY)] });
});

// ---------------------------------------------------------------------------------------------------------
// Keyframes list: editable x and y, so a teacher can type the lecture's numbers.

const keyBody = ($('keyframes') as HTMLTableElement).tBodies[0]!;

function renderKeyframesList(d: Derived): void {
  const keys = d.doc.keyframes;
  const editable = d.doc.curve.type !== 'graph';
  while (keyBody.rows.length > keys.length) keyBody.lastElementChild!.remove();
  while (keyBody.rows.length < keys.length) {
    const i = keyBody.rows.length;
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
    tr.dataset.index = String(i);
    keyBody.append(tr);
  }
  keys.forEach((k, i) => {
    const tr = keyBody.rows[i]!;
    tr.dataset.index = String(i);
    tr.classList.toggle('selected', session.selected === i);
    const label = d.doc.curve.type === 'bezier' ? `b${i}` : `p${i}`;
    if (tr.cells[0]!.textContent !== label) tr.cells[0]!.textContent = label;
    for (const axis of [0, 1] as const) {
      const input = tr.cells[axis + 1]!.firstElementChild as HTMLInputElement;
      input.setAttribute('aria-label', `${label} ${axis === 0 ? 'x' : 'y'}`);
      input.disabled = !editable;
      // Four decimals fit the field (a drag makes many more); the full value is in the tooltip.
      const v = String(Number(k[axis].toFixed(4)));
      if (document.activeElement !== input && input.value !== v) input.value = v;
      const full = String(k[axis]);
      if (input.title !== full) input.title = full;
    }
    const del = tr.cells[3]!.firstElementChild as HTMLButtonElement;
    del.setAttribute('aria-label', `Remove ${label}`);
    del.disabled = !editable || keys.length <= 2;
  });
}

keyBody.addEventListener('change', (e) => {
  const input = e.target as HTMLInputElement;
  const tr = input.closest('tr');
  if (!tr || input.dataset.axis === undefined) return;
  const typed = input.value.trim();
  const value = Number(typed);
  const index = Number(tr.dataset.index), axis = Number(input.dataset.axis) as 0 | 1;
  const label = input.getAttribute('aria-label');
  // The field shows the value in use at once, even while it has focus (as the number fields do).
  const inUse = () => store.doc.keyframes[index]?.[axis];
  const show = (v: number | undefined) => { if (v !== undefined) input.value = String(Number(v.toFixed(4))); };
  if (typed === '' || !Number.isFinite(value)) {
    show(inUse());
    showMessage(`${label} must be a number; kept ${inUse()}.`);
    return;
  }
  dispatch({ type: 'setKeyframe', index, axis, value });
  const now = inUse();
  show(now);
  if (now !== undefined && now !== value) {
    showMessage(`${label} takes −${LIMITS.coordinate} to ${LIMITS.coordinate}: ${typed} became ${now}.`, true);
  } else if (!$('message').hidden) hideMessage();
});
keyBody.addEventListener('click', (e) => {
  const b = (e.target as HTMLElement).closest('button');
  const tr = b?.closest('tr');
  if (b && tr) dispatch({ type: 'deleteKeyframe', index: Number(tr.dataset.index) });
});

// ---------------------------------------------------------------------------------------------------------
// Controls.

const on = (id: string, event: string, fn: (el: HTMLInputElement & HTMLSelectElement) => void) =>
  $(id).addEventListener(event, (e) => fn(e.currentTarget as HTMLInputElement & HTMLSelectElement));

/**
 * A select whose choice replaces work (a preset, or a curve type that may replace the keyframes): a closed
 * select changes its value at every arrow key or typed letter, so a choice made from the keyboard waits
 * for Enter (or for leaving the field, which puts the select back); a mouse or touch choice applies at once.
 */
function deliberateSelect(id: string, apply: (el: HTMLSelectElement) => void, current: () => string): void {
  const el = $<HTMLSelectElement>(id);
  el.title = 'Arrow keys choose, Enter applies';
  let browsing = false;
  const revert = () => { browsing = false; el.value = current(); };
  el.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey) return; // Ctrl+Z and the like are not browsing
    // Keys that open the list: choices made in the open list arrive as a change and apply.
    if (e.altKey || e.key === 'F4' || e.key === ' ') { if (browsing) revert(); return; }
    if (e.key === 'Escape') { if (browsing) revert(); return; }
    if (e.key === 'Enter') { if (browsing) { browsing = false; e.preventDefault(); apply(el); } return; }
    if (e.key.startsWith('Arrow') || e.key === 'Home' || e.key === 'End' || e.key === 'PageUp' || e.key === 'PageDown' || e.key.length === 1) browsing = true;
  });
  // A pointer opens the list afresh: what the keys browsed to is put back first.
  el.addEventListener('pointerdown', () => { if (browsing) revert(); });
  el.addEventListener('change', () => { if (!browsing) apply(el); });
  el.addEventListener('blur', () => { if (browsing) revert(); });
}

deliberateSelect('curve-type', (el) => {
  const before = store.doc.keyframes;
  dispatch({ type: 'curveType', value: el.value as Doc['curve']['type'] });
  if (el.value === 'graph' && store.doc.keyframes !== before) {
    showMessage('A graph y = f(x) puts its keyframes on f, so your keyframes were replaced: Undo brings them back.', true);
  }
}, () => store.doc.curve.type);
on('ends', 'change', (el) => dispatch({ type: 'ends', value: el.value as 'duplicate' | 'reflect' }));
on('closed', 'change', (el) => dispatch({ type: 'closed', value: el.checked }));
/**
 * A number field. The reducer keeps values in range (clamping them); the field then shows the value in use
 * at once, even while it has focus, and a note says when that is not what was typed. Text that is not a
 * number changes nothing and is named.
 */
function numberField(id: string, label: string, used: () => number, allowed: () => string, toAction: (v: number) => Action): void {
  on(id, 'change', (el) => {
    const typed = el.value.trim();
    const v = Number(typed);
    if (typed === '' || !Number.isFinite(v)) {
      el.value = String(used());
      showMessage(`${label} must be a number; kept ${used()}.`);
      return;
    }
    dispatch(toAction(v));
    const now = used();
    el.value = String(now);
    if (now !== v) showMessage(`${label} takes ${allowed()}: ${typed} became ${now}.`, true);
    else if (!$('message').hidden) hideMessage();
  });
}
numberField('spp', 'Samples per segment', () => store.doc.samplesPerSegment,
  () => `a whole number from 1 to ${samplesPerSegmentCap(store.doc)}`,
  (v) => ({ type: 'samplesPerSegment', value: v }));
on('spp-range', 'input', (el) => dispatch({ type: 'samplesPerSegment', value: Number(el.value) }));
on('segment-ends', 'change', (el) => dispatch({ type: 'segmentEnds', value: el.checked }));
on('method', 'change', (el) => dispatch({ type: 'method', value: el.value as Doc['method'] }));
on('profile-kind', 'change', (el) => dispatch({ type: 'profileKind', value: el.value as Doc['profile']['kind'] }));
numberField('duration', 'Duration', () => store.doc.duration, () => `${LIMITS.durationMin} to ${LIMITS.duration} seconds`, (v) => ({ type: 'duration', value: v }));
on('loop', 'change', (el) => dispatch({ type: 'loop', value: el.checked }));
on('lookup-s', 'input', (el) => {
  const v = Number(el.value);
  if (el.value.trim() !== '' && Number.isFinite(v)) dispatch({ type: 'lookup', value: v });
});
// Live while typing (above); when the field is left or Enter is pressed, it shows the s in use.
numberField('lookup-s', 'Look up arc length', () => store.doc.lookup ?? Number(session.followS.toFixed(4)), () => 'an s from 0 to 1',
  (v) => ({ type: 'lookup', value: v }));
on('follow', 'change', (el) => dispatch({ type: 'lookup', value: el.checked ? null : Number(store.doc.lookup ?? derive(store.doc).controlled.sAt(session.time).toFixed(4)) }));
deliberateSelect('preset', (el) => {
  if (!el.value) return;
  // A preset or an import is the user's own document: leave the lesson first, so it is kept.
  if (session.lesson) leaveLesson();
  dispatch({ type: 'preset', name: el.value as PresetName });
  session.time = 0;
  el.value = '';
}, () => '');
on('time', 'input', (el) => {
  session.time = Number(el.value);
  session.playing = false;
  requestRender();
});
$('play').addEventListener('click', togglePlay);
$('restart').addEventListener('click', () => { session.time = 0; session.lastTick = 0; requestRender(); });
$('undo').addEventListener('click', () => dispatch({ type: 'undo' }));
$('redo').addEventListener('click', () => dispatch({ type: 'redo' }));

function togglePlay(): void {
  session.playing = !session.playing;
  session.lastTick = 0;
  if (session.playing && session.time >= store.doc.duration) session.time = 0;
  requestRender();
}

window.addEventListener('keydown', (e) => {
  const target = e.target as HTMLElement;
  const typing = target instanceof HTMLInputElement && target.type !== 'checkbox' && target.type !== 'range';
  if (session.lesson && (e.key === 'ArrowLeft' || e.key === 'ArrowRight') && !e.defaultPrevented && !e.altKey && !e.ctrlKey && !e.metaKey
    && !(target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement) && !target.closest('.handles')) {
    e.preventDefault();
    goToStep(session.lesson.step + (e.key === 'ArrowRight' ? 1 : -1));
    return;
  }
  if ((e.ctrlKey || e.metaKey) && !typing && (e.key === 'z' || e.key === 'Z' || e.key === 'y')) {
    e.preventDefault();
    dispatch({ type: e.key === 'y' || e.shiftKey ? 'redo' : 'undo' });
  } else if (e.key === ' ' && !target.closest('input:not([type=range]), select, textarea, button, a, [contenteditable]')) {
    // Space plays and pauses (on the Time slider too), except where it already means something: ticking a
    // box, pressing a button, typing.
    e.preventDefault();
    togglePlay();
  }
});

// Import / export.

function download(name: string, type: string, text: string): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

const fileName = (doc: Doc, ext: string) => `arcpace-${doc.title.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'document'}.${ext}`;

$('export-json').addEventListener('click', () => download(fileName(store.doc, 'json'), 'application/json', JSON.stringify(store.doc, null, 2)));
$('export-csv').addEventListener('click', () => {
  const t = derive(store.doc).table;
  const lines = ['row,segment,t,arcLength,normalized,x,y'];
  for (let r = 0; r < t.rows; r++) {
    lines.push([r, t.segment[r], t.t[r], t.arcLength[r], t.normalized[r], t.samples[2 * r], t.samples[2 * r + 1]].join(','));
  }
  download(fileName(store.doc, 'csv'), 'text/csv', `${lines.join('\n')}\n`);
});
on('import-json', 'change', (el) => {
  const file = el.files?.[0];
  el.value = '';
  if (!file) return;
  if (file.size > 2_000_000) { showMessage(`Import refused: ${file.name} is ${Math.round(file.size / 1000)} kB, more than the 2000 kB a document may be. Your document is unchanged.`); return; }
  file.text().then((text) => {
    const parsed = parseDocument(text);
    if (!parsed.ok) { showMessage(`Import refused: ${parsed.error} Your document is unchanged.`); return; }
    if (session.lesson) leaveLesson();
    dispatch({ type: 'load', doc: parsed.doc });
    session.time = 0;
    showMessage(`Imported ${file.name} (undo brings back what you had).`, true);
  }, () => showMessage('Import refused: the file could not be read. Your document is unchanged.'));
});
$('copy-link').addEventListener('click', () => {
  const url = new URL(location.href);
  // In a lesson, the link opens the lesson at this step (and carries none of the user's own work).
  const step = session.lesson?.step;
  const encoded = step ? '' : encodeForUrl(store.doc);
  if (encoded.length > URL_DOC_LIMIT) {
    showMessage(`This document is too large for a link (${store.doc.keyframes.length} keyframes): share it with Export JSON instead.`);
    return;
  }
  if (step) url.search = '';
  else url.searchParams.set('doc', encoded);
  url.hash = step ? `lesson/${step}` : '';
  const text = url.toString();
  navigator.clipboard?.writeText(text).then(
    () => showMessage(step ? `Link copied: it opens step ${step} of the lesson.` : 'Link copied: it opens this exact document.', true),
    () => showMessage(`Copy this link: ${text}`, true, true),
  ) ?? showMessage(`Copy this link: ${text}`, true, true);
});

$('export-css').addEventListener('click', () => download(fileName(store.doc, 'css'), 'text/css', cssAnimation(derive(store.doc))));
$('export-png').addEventListener('click', () => {
  // The canvas as drawn, on an opaque background, with the keyframes it does not draw itself (on screen
  // they are the buttons over it).
  const shown = $<HTMLCanvasElement>('curve');
  const canvas = document.createElement('canvas');
  canvas.width = shown.width;
  canvas.height = shown.height;
  const ctx = canvas.getContext('2d')!;
  ctx.fillStyle = '#fcfdfe';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(shown, 0, 0);
  const frame = session.curveFrame;
  if (frame) {
    const dpr = shown.width / Math.max(1, shown.clientWidth);
    const keys = store.doc.keyframes;
    const radius = (keys.length > 40 ? 4.5 : 8) * dpr;
    ctx.lineWidth = 2 * dpr;
    ctx.strokeStyle = COLORS.ink;
    ctx.fillStyle = '#ffffff';
    for (const k of keys) {
      const [x, y] = frame.toScreen(k[0], k[1]);
      ctx.beginPath();
      ctx.arc(x * dpr, y * dpr, radius, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
  }
  canvas.toBlob((blob) => {
    if (!blob) { showMessage('The canvas could not be turned into a PNG.'); return; }
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = fileName(store.doc, 'png');
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }, 'image/png');
});

window.addEventListener('resize', requestRender);
// Tests and the curious can read what each frame cost (milliseconds of derive + draw).
(window as unknown as { __arcpace: unknown }).__arcpace = { frames: session.frameTimes, store: () => store, session };
void COLORS;
syncLessonFromHash();
requestRender();
