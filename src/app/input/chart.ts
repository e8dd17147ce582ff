/**
 * The error chart's current count, draggable (issue 21): a press or a drag on the chart (mouse, pen or
 * finger) sets the samples per segment to the count under it, on the chart's log scale (one Undo step a
 * drag); its slider takes the arrow keys (±1), Page Up / Down (×2, ÷2), Home and End (1, 64).
 */
import { CHART_PAD, chartN } from '../derive/figures.js';
import { byId, type AppContext } from './context.js';
import { drag } from './gesture.js';
import { uiScale } from '../platform/scale.js';


export function mountChart(ctx: AppContext, prefix: '' | 'lens-'): void {
  const { store } = ctx;
  const canvas = byId<HTMLCanvasElement>(`${prefix}error-chart`);
  const handle = byId(`${prefix}chart-n`);
  const wrap = canvas.parentElement!;
  const current = () => store.getState().doc.samplesPerSegment;
  const set = (n: number) => { if (n !== current()) store.dispatch({ type: 'samplesPerSegment', value: n }); };

  handle.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const n = current();
    const to = {
      ArrowRight: n + 1, ArrowUp: n + 1, ArrowLeft: n - 1, ArrowDown: n - 1,
      PageUp: n * 2, PageDown: Math.floor(n / 2), Home: 1, End: 64,
    }[e.key];
    if (to === undefined) return;
    e.preventDefault();
    // The chart spans 1 … 64; a larger count (the lens allows more) is left alone by the keys that would raise it.
    if (to > n && n >= 64) return;
    set(Math.max(1, Math.min(64, to)));
  });

  wrap.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    handle.focus({ preventScroll: true });
    // (the drawing's x is from the canvas's content box, inside its border)
    const at = (x: number) => chartN(x - canvas.getBoundingClientRect().left - canvas.clientLeft, canvas.clientWidth, CHART_PAD(uiScale()));
    const x0 = e.clientX;
    // A drag is one Undo step; a click (or a tap) sets the count under it.
    drag(ctx, wrap, e, `chart:${prefix || 'lesson'}`, (dx) => ({ type: 'samplesPerSegment', value: at(x0 + dx) }), () => set(at(x0)));
  });
}
