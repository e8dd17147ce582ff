/**
 * The speed profile's handles: dragged, or nudged with the arrow keys (0.01, Shift 0.05); Delete removes a
 * custom handle; a double-click on the plot adds one. Positions come from the plot's frame, computed from the
 * state and the canvas's size.
 */
import { profileHandleSpecs, profilePlotFrame } from '../derive/viewModel.js';
import type { Edit } from '../update/actions.js';
import type { AppContext } from './context.js';
import { drag } from './gesture.js';

function profileEdit(ctx: AppContext, i: number, t: number, s: number): Edit | null {
  const p = ctx.store.getState().doc.profile;
  if (p.kind === 'parabolicEase' || p.kind === 'sineEase') return i === 0 ? { type: 'ease', t1: Math.min(t, p.t2), t2: p.t2 } : { type: 'ease', t1: p.t1, t2: Math.max(t, p.t1) };
  if (p.kind === 'custom') return { type: 'profileHandle', index: i, point: [t, s] };
  if (p.kind === 'keyframeTiming') return { type: 'keyframeTime', index: i, time: t };
  return null;
}

export function mountProfileHandles(ctx: AppContext, canvas: HTMLCanvasElement, layer: HTMLElement): void {
  const { store } = ctx;
  const frame = () => profilePlotFrame(ctx.derive(store.getState().doc), canvas.clientWidth, canvas.clientHeight);
  const spec = (i: number) => profileHandleSpecs(ctx.derive(store.getState().doc))[i];

  layer.addEventListener('pointerdown', (e) => {
    const el = (e.target as HTMLElement).closest<HTMLButtonElement>('.handle');
    if (!el || el.disabled || e.button !== 0 || store.getState().gesture) return;
    const i = Number(el.dataset.index);
    const h = spec(i);
    if (!h) return;
    el.focus();
    const f = frame();
    const x0 = f.x(h.t), y0 = f.y(h.s);
    drag(ctx, el, e, `profile ${i}`, (dx, dy) => profileEdit(ctx, i, f.t(x0 + dx), f.v(y0 + dy)));
  });

  layer.addEventListener('keydown', (e) => {
    const el = (e.target as HTMLElement).closest<HTMLElement>('.handle');
    if (!el || store.getState().gesture) return;
    const i = Number(el.dataset.index);
    const h = spec(i);
    if (!h) return;
    const step = e.shiftKey ? 0.05 : 0.01;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    const mv = moves[e.key];
    if (mv) {
      e.preventDefault();
      const edit = profileEdit(ctx, i, h.t + mv[0], h.s + mv[1]);
      if (edit) store.dispatch(edit);
    } else if ((e.key === 'Delete' || e.key === 'Backspace') && store.getState().doc.profile.kind === 'custom') {
      e.preventDefault();
      store.dispatch({ type: 'deleteProfileHandle', index: i });
    }
  });

  canvas.addEventListener('dblclick', (e) => {
    if (store.getState().doc.profile.kind !== 'custom') return;
    const f = frame();
    store.dispatch({ type: 'addProfileHandle', point: [f.t(e.offsetX), f.v(e.offsetY)] });
  });
}
