/**
 * The form controls: each turns its DOM event into an Action. Number fields send what was typed and the
 * reducer says what it did with it; a select whose choice replaces work (a preset, a curve type that may
 * replace the keyframes) waits for Enter when used from the keyboard.
 */
import type { CurveType, Ends, Method, ProfileKind } from '../model/doc.js';
import type { PresetName } from '../model/presets.js';
import type { Action, NumberField } from '../update/actions.js';
import { defaultLaneWidth } from '../derive/lanes.js';
import { byId, type AppContext } from './context.js';

type Field = HTMLInputElement & HTMLSelectElement;

/**
 * A closed select changes its value at every arrow key or typed letter, so a choice made from the keyboard
 * waits for Enter (or for leaving the field, which puts the select back); a mouse or touch choice applies at once.
 */
function deliberateSelect(el: HTMLSelectElement, apply: (value: string) => void, current: () => string): void {
  el.title = 'Arrow keys choose, Enter applies';
  const state = { browsing: false };
  const revert = () => { state.browsing = false; el.value = current(); };
  el.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey) return; // Ctrl+Z and the like are not browsing
    // Keys that open the list: choices made in the open list arrive as a change and apply.
    if (e.altKey || e.key === 'F4' || e.key === ' ') { if (state.browsing) revert(); return; }
    if (e.key === 'Escape') { if (state.browsing) revert(); return; }
    if (e.key === 'Enter') { if (state.browsing) { state.browsing = false; e.preventDefault(); apply(el.value); } return; }
    if (e.key.startsWith('Arrow') || e.key === 'Home' || e.key === 'End' || e.key === 'PageUp' || e.key === 'PageDown' || e.key.length === 1) state.browsing = true;
  });
  // A pointer opens the list afresh: what the keys browsed to is put back first.
  el.addEventListener('pointerdown', () => { if (state.browsing) revert(); });
  el.addEventListener('change', () => { if (!state.browsing) apply(el.value); });
  el.addEventListener('blur', () => { if (state.browsing) revert(); });
}

export function mountControls(ctx: AppContext): void {
  const { store } = ctx;
  const dispatch = (a: Action) => store.dispatch(a);
  const on = (id: string, event: string, fn: (el: Field) => Action | null) =>
    byId(id).addEventListener(event, (e) => { const a = fn(e.currentTarget as Field); if (a) dispatch(a); });
  const field = (id: string, name: NumberField) => {
    const el = byId<HTMLInputElement>(id);
    el.addEventListener('change', () => { dispatch({ type: 'field', field: name, text: el.value }); store.refresh(); });
  };

  deliberateSelect(byId<HTMLSelectElement>('curve-type'), (value) => dispatch({ type: 'curveType', value: value as CurveType }), () => store.getState().doc.curve.type);
  deliberateSelect(byId<HTMLSelectElement>('preset'), (value) => {
    if (value) dispatch({ type: 'preset', name: value as PresetName });
    store.refresh();
  }, () => '');
  on('ends', 'change', (el) => ({ type: 'ends', value: el.value as Ends }));
  on('closed', 'change', (el) => ({ type: 'closed', value: el.checked }));
  field('spp', 'samplesPerSegment');
  on('spp-range', 'input', (el) => ({ type: 'samplesPerSegment', value: Number(el.value) }));
  on('segment-ends', 'change', (el) => ({ type: 'segmentEnds', value: el.checked }));
  on('method', 'change', (el) => ({ type: 'method', value: el.value as Method }));
  on('profile-kind', 'change', (el) => ({ type: 'profileKind', value: el.value as ProfileKind }));
  field('duration', 'duration');
  field('profile-speed', 'speed');
  field('max-lateral', 'maxLateral');
  field('max-accel', 'maxAccel');
  on('loop', 'change', (el) => ({ type: 'loop', value: el.checked }));
  // The lookup follows what is typed, live; when the field is left or Enter is pressed it shows the s in use.
  on('lookup-s', 'input', (el) => (el.value.trim() !== '' && Number.isFinite(Number(el.value)) ? { type: 'lookup', value: Number(el.value) } : null));
  field('lookup-s', 'lookup');
  on('follow', 'change', (el) => {
    if (el.checked) return { type: 'lookup', value: null };
    const s = store.getState();
    const d = ctx.derive(s.doc);
    return { type: 'lookup', value: Number(d.controlled.sAt(Math.min(s.session.time, d.duration * (1 - 1e-9))).toFixed(4)) };
  });
  const duration = () => ctx.derive(store.getState().doc).duration;
  on('time', 'input', (el) => ({ type: 'seek', time: Number(el.value), duration: duration() }));
  on('play', 'click', () => ({ type: 'togglePlay', duration: duration() }));
  on('restart', 'click', () => ({ type: 'restart' }));
  on('undo', 'click', () => ({ type: 'undo' }));
  on('redo', 'click', () => ({ type: 'redo' }));
  on('lens', 'change', (el) => ({ type: 'lens', on: el.checked }));
  // The lane pair: on at a fortieth of the curve's length (one significant digit), or the width typed.
  on('lanes', 'change', (el) => ({ type: 'lanes', width: el.checked ? defaultLaneWidth(ctx.derive(store.getState().doc).path.length) : null }));
  on('lane-width', 'change', (el) => (Number(el.value) > 0 ? { type: 'lanes', width: Number(el.value) } : null));
  field('lens-eps', 'lensEps');
  on('lens-apply', 'click', (el) => (Number(el.dataset.n) > 0 ? { type: 'samplesPerSegment', value: Number(el.dataset.n) } : null));
  on('message-close', 'click', () => ({ type: 'dismissMessage' }));
  on('zoom-in', 'click', () => ({ type: 'zoom', factor: 0.8 }));
  on('zoom-out', 'click', () => ({ type: 'zoom', factor: 1.25 }));
  on('fit-curve', 'click', () => ({ type: 'fit' }));
  on('presenter-toggle', 'click', () => ({ type: 'presenter', on: !store.getState().session.presenter }));
}
