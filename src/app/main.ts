/**
 * The app's boot: find the page's roots, load the start state (this tab's work or a shared link), make the
 * store, and mount the renderer, the inputs and the side effects. Everything else lives in its own module.
 */
import { createDerive } from './derive/derive.js';
import { byId, type AppContext } from './input/context.js';
import { mountControls } from './input/controls.js';
import { mountCurveHandles } from './input/curveHandles.js';
import { mountFiles } from './input/files.js';
import { mountKeyframesTable, trackEditing } from './input/keyframesTable.js';
import { mountLinkedRows } from './input/linkedRows.js';
import { mountLesson } from './input/lessonControls.js';
import { mountChart } from './input/chart.js';
import { mountProfileHandles } from './input/profileHandles.js';
import { focusKeeper, mountShortcuts } from './input/shortcuts.js';
import { decodeFromUrl } from './model/parse.js';
import { docParam, reloaded } from './platform/address.js';
import { fadeMessages, startClock } from './platform/clock.js';
import { followFullscreen, wasPresenting } from './platform/fullscreen.js';
import { browserJournal } from './platform/journal.js';
import { persist, startState } from './platform/persistence.js';
import { browserStorage, tabId, tabStorage } from './platform/storage.js';
import { createRenderer, type Roots } from './render.js';
import { createStore } from './store.js';
import { makeLensChart } from './views/figures.js';
import { installTestHook } from './testHook.js';
import { reduce } from './update/reduce.js';
import type { Sprites } from './views/curveCanvas.js';

function loadImage(src: string): Promise<HTMLImageElement> {
  const img = new Image();
  img.src = src;
  // A sprite that fails to load is drawn as nothing; the app still works.
  return img.decode().then(() => img, () => img);
}

async function boot(): Promise<void> {
  makeLensChart();
  const roots: Roots = {
    curve: byId<HTMLCanvasElement>('curve'),
    handles: byId('handles'),
    profile: byId<HTMLCanvasElement>('profile'),
    profileHandles: byId('profile-handles'),
    velocity: byId<HTMLCanvasElement>('velocity'),
    speedPlot: byId<HTMLCanvasElement>('speed-plot'),
    magnifier: byId<HTMLCanvasElement>('magnifier'),
    chart: byId<HTMLCanvasElement>('error-chart'),
    lensChart: byId<HTMLCanvasElement>('lens-error-chart'),
    unrolled: byId<HTMLCanvasElement>('unrolled'),
    keyframes: { scroller: byId('keyframes-scroll'), body: byId<HTMLTableElement>('keyframes').tBodies[0]! },
    table: { scroller: byId('table-scroll'), table: byId<HTMLTableElement>('sample-table'), count: byId('row-count') },
  };
  const kv = browserStorage(), journal = browserJournal();
  const storage = tabStorage(kv, tabId());
  const [start, segment, speed, outline] = await Promise.all([
    // Records the browser was killed before it wrote to localStorage come back from the journal first
    // (while the sprites load: the page is ready no later than it was).
    journal.restore(kv).then(() => startState(storage, docParam(), reloaded())),
    loadImage('/watson-segment.svg'), loadImage('/watson-speed.svg'), loadImage('/watson-segment-outline.svg'),
  ]);
  const sprites: Sprites = { segment, speed, outline };
  const store = createStore(start.state, reduce);
  const derive = createDerive();
  const ctx: AppContext = { store, derive };
  const renderer = createRenderer(roots, derive, sprites, store.getState, focusKeeper());

  fadeMessages(store);
  for (const action of start.messages) store.dispatch(action);
  persist(store, storage, window, journal);
  const clock = startClock(store, () => derive(store.getState().doc).duration);
  followFullscreen(store);
  if (wasPresenting()) store.dispatch({ type: 'presenter', on: true });

  trackEditing(document.body);
  mountControls(ctx);
  mountCurveHandles(ctx, roots.curve, roots.handles);
  mountProfileHandles(ctx, roots.profile, roots.profileHandles);
  mountKeyframesTable(ctx, roots.keyframes.body);
  mountLinkedRows(ctx, roots.table.table.tBodies[0]!, roots.curve);
  mountFiles(ctx, renderer.png);
  mountLesson(ctx);
  mountChart(ctx, '');
  mountChart(ctx, 'lens-');
  mountShortcuts(ctx);
  // A canvas whose size changes (the window, a lesson step's layout, presenter mode) is drawn again.
  const resized = new ResizeObserver(() => store.refresh());
  for (const el of [roots.curve, roots.profile, roots.velocity, roots.speedPlot]) resized.observe(el);
  roots.table.scroller.addEventListener('scroll', store.refresh);
  roots.keyframes.scroller.addEventListener('scroll', store.refresh);

  const addressDoc = async () => { const p = docParam(); const r = p ? await decodeFromUrl(p) : null; return r?.ok ? r.doc : null; };
  installTestHook({ state: store.getState, dispatch: store.dispatch, vm: renderer.last, clock, frames: renderer.frames, addressDoc });
  store.onRender(renderer.render);
}

void boot();
