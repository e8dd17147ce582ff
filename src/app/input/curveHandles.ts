/**
 * The curve editor's inputs: dragging a keyframe or a Hermite tangent handle, the keyframes as one Tab stop
 * (arrow keys move between them, Ctrl/⌘/Alt + arrows nudge on a 0.01 grid, with Shift 0.1), Delete, a click
 * or tap on the curve (or Enter on a keyframe) to read its arc length, a double-click to add a keyframe to
 * the nearest segment (or split a Bézier segment), and the view: the wheel (or a pinch) zooms about the
 * pointer, a drag on empty canvas pans, and the canvas itself takes the keys arrows / + / − / 0.
 */
import { curveFrame } from '../derive/frame.js';
import { nearestOnCurve } from '../derive/pick.js';
import { bezierLayout } from '../model/doc.js';
import type { AppContext } from './context.js';
import { drag } from './gesture.js';

/** The curve canvas's frame now: from the state's view and the canvas's size, never from the last paint. */
export function frameOf(ctx: AppContext, canvas: HTMLElement) {
  return curveFrame(ctx.store.getState().doc.view, canvas.clientWidth, canvas.clientHeight);
}

export function mountCurveHandles(ctx: AppContext, canvas: HTMLCanvasElement, layer: HTMLElement): void {
  const { store } = ctx;
  const handleOf = (e: Event) => (e.target as HTMLElement).closest<HTMLButtonElement>('.handle');

  layer.addEventListener('pointerdown', (e) => {
    const el = handleOf(e);
    if (!el || el.disabled || e.button !== 0 || store.getState().gesture) return;
    const i = Number(el.dataset.index);
    const doc = store.getState().doc;
    const frame = frameOf(ctx, canvas);
    const scale = frame.scale;
    el.focus();
    if (el.dataset.kind === 'tangent') {
      const m = doc.tangents[i]!;
      drag(ctx, el, e, `tangent ${i}`, (dx, dy) => ({ type: 'setTangent', index: i, vector: [m[0] + (3 * dx) / scale, m[1] - (3 * dy) / scale] }));
      return;
    }
    store.dispatch({ type: 'select', index: i });
    const k = doc.keyframes[i]!;
    // A click without a drag reads the arc length where the keyframe meets the curve.
    const pick = () => store.dispatch({ type: 'pick', s: nearestOnCurve(ctx.derive(store.getState().doc), k[0], k[1]).s });
    // A keyframe stays on the canvas (8 px inside its edges): dragged past an edge, it waits there, where it
    // can still be grabbed. One already outside (typed there) may stay where it is.
    const [left, top] = frame.toWorld(8, 8), [right, bottom] = frame.toWorld(canvas.clientWidth - 8, canvas.clientHeight - 8);
    const within = (v: number, a: number, b: number, start: number) => Math.min(Math.max(v, Math.min(a, b, start)), Math.max(a, b, start));
    drag(ctx, el, e, `key ${i}`, (dx, dy) => ({
      type: 'moveKeyframe', index: i,
      point: [within(k[0] + dx / scale, left, right, k[0]), within(k[1] - dy / scale, top, bottom, k[1])],
    }), pick);
  });

  // Empty canvas: a drag pans the view; a click (or tap) near the curve reads its arc length there.
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || store.getState().gesture) return;
    const frame = frameOf(ctx, canvas);
    const [x, y] = frame.toWorld(e.offsetX, e.offsetY);
    const click = () => {
      const near = nearestOnCurve(ctx.derive(store.getState().doc), x, y);
      // Within 24 px of the curve: a click on empty space far from it picks nothing.
      if (near.distance * frame.scale <= 24) store.dispatch({ type: 'pick', s: near.s });
    };
    drag(ctx, canvas, e, 'pan', (dx, dy) => ({ type: 'pan', dx: -dx / frame.scale, dy: dy / frame.scale }), click);
  });
  canvas.addEventListener('wheel', (e) => {
    if (store.getState().gesture) return;
    e.preventDefault();
    const [x, y] = frameOf(ctx, canvas).toWorld(e.offsetX, e.offsetY);
    // A trackpad's pinch arrives as a wheel with Ctrl; both zoom about the pointer.
    const factor = Math.exp(Math.max(-1, Math.min(1, e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.002))));
    store.dispatch({ type: 'zoom', factor, cx: x, cy: y });
  }, { passive: false });
  canvas.addEventListener('keydown', (e) => {
    const v = store.getState().doc.view;
    const w = v.xmax - v.xmin, h = v.ymax - v.ymin;
    const pans: Record<string, [number, number]> = { ArrowLeft: [-0.1 * w, 0], ArrowRight: [0.1 * w, 0], ArrowUp: [0, 0.1 * h], ArrowDown: [0, -0.1 * h] };
    const pan = pans[e.key];
    if (pan) store.dispatch({ type: 'pan', dx: pan[0], dy: pan[1] });
    else if (e.key === '+' || e.key === '=') store.dispatch({ type: 'zoom', factor: 0.8 });
    else if (e.key === '-' || e.key === '_') store.dispatch({ type: 'zoom', factor: 1.25 });
    else if (e.key === '0' || e.key === 'f' || e.key === 'F') store.dispatch({ type: 'fit' });
    else return;
    e.preventDefault();
  });

  layer.addEventListener('focusin', (e) => {
    const el = handleOf(e);
    if (el?.dataset.kind === 'key') store.dispatch({ type: 'select', index: Number(el.dataset.index) });
    // A tangent handle is not a keyframe: focusing one leaves no keyframe highlighted.
    else if (el?.dataset.kind === 'tangent') store.dispatch({ type: 'select', index: null });
  });

  const focusKey = (i: number) => {
    store.dispatch({ type: 'select', index: i });
    // The handle is placed by the next render; focus it then.
    requestAnimationFrame(() => layer.querySelector<HTMLElement>(`.handle[data-kind="key"][data-index="${i}"]`)?.focus());
  };

  layer.addEventListener('keydown', (e) => {
    const el = handleOf(e);
    if (!el || store.getState().gesture) return;
    const i = Number(el.dataset.index);
    const doc = store.getState().doc;
    const dir: Record<string, [-1 | 0 | 1, -1 | 0 | 1]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const d = dir[e.key];
    if (el.dataset.kind === 'tangent') {
      // The handle sits at p + m/3, so moving it by one step (1/200 of the view) changes m by three.
      const m = doc.tangents[i];
      if (!d || !m) return;
      e.preventDefault();
      const step = ((doc.view.xmax - doc.view.xmin) / 200) * (e.shiftKey ? 10 : 1);
      store.dispatch({ type: 'setTangent', index: i, vector: [m[0] + 3 * d[0] * step, m[1] + 3 * d[1] * step] });
      return;
    }
    const last = doc.keyframes.length - 1;
    if (d && (e.ctrlKey || e.metaKey || e.altKey)) {
      e.preventDefault();
      store.dispatch({ type: 'nudgeKeyframe', index: i, dx: d[0], dy: d[1], grid: e.shiftKey ? 0.1 : 0.01 });
    } else if (d) {
      e.preventDefault();
      const next = e.key === 'ArrowLeft' || e.key === 'ArrowDown' ? Math.max(0, i - 1) : Math.min(last, i + 1);
      if (next !== i) focusKey(next);
    } else if (e.key === 'Home' || e.key === 'End') {
      e.preventDefault();
      focusKey(e.key === 'Home' ? 0 : last);
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      store.dispatch({ type: 'deleteKeyframe', index: i });
      focusKey(Math.max(0, i - 1));
    } else if (e.key === 'Enter') {
      // Read the arc length at this keyframe: the curve's nearest point to it.
      e.preventDefault();
      const k = doc.keyframes[i]!;
      store.dispatch({ type: 'pick', s: nearestOnCurve(ctx.derive(doc), k[0], k[1]).s });
    }
  });

  canvas.addEventListener('dblclick', (e) => {
    const state = store.getState();
    if (state.gesture) return;
    const [x, y] = frameOf(ctx, canvas).toWorld(e.offsetX, e.offsetY);
    const near = nearestOnCurve(ctx.derive(state.doc), x, y);
    const doc = state.doc;
    if (doc.curve.type === 'bezier' && bezierLayout(doc.keyframes.length, doc.curve.closed).valid) {
      // A Bézier chain gains a whole on-curve point with its two handles (three points), so its end stays put.
      store.dispatch({ type: 'splitBezier', segment: near.segment, t: Math.min(0.9, Math.max(0.1, near.t)), point: [x, y] });
      store.dispatch({ type: 'select', index: near.segment * 3 + 3 });
      return;
    }
    store.dispatch({ type: 'addKeyframe', point: [x, y], after: near.segment });
    store.dispatch({ type: 'select', index: near.segment + 1 });
  });
}
