/**
 * Numbers to scrub in the lesson's text: a `[data-scrub]` slider in a sentence changes by the arrow keys
 * (Shift or Page Up / Down: ten steps; Home / End: its ends) or by a drag sideways with a mouse, a pen or a
 * finger (a drag is one Undo step, as a keyframe's is). The lesson step says what a value does.
 */
import type { Edit } from '../update/actions.js';
import type { AppContext } from './context.js';
import { drag } from './gesture.js';

/** Pixels of drag across a scrubbed number's whole range. */
const RANGE_PX = 320;

interface Range { id: string; min: number; max: number; step: number; value: number }

function rangeOf(el: HTMLElement): Range {
  return {
    id: el.dataset.scrub!, min: Number(el.getAttribute('aria-valuemin')), max: Number(el.getAttribute('aria-valuemax')),
    step: Number(el.dataset.step), value: Number(el.getAttribute('aria-valuenow')),
  };
}

/** A value put in range and on the step's grid (counted from min), without the grid's rounding noise. */
export function snap(r: Omit<Range, 'id' | 'value'>, v: number): number {
  const n = Math.round((Math.min(r.max, Math.max(r.min, v)) - r.min) / r.step);
  const out = Math.min(r.max, r.min + n * r.step);
  const digits = Math.max(0, Math.ceil(-Math.log10(r.step)) + 1);
  return Number(out.toFixed(digits));
}

export function mountScrubs(ctx: AppContext, container: HTMLElement, resolve: (id: string, value: number) => Edit | null): void {
  const { store } = ctx;
  container.addEventListener('keydown', (e) => {
    const el = (e.target as HTMLElement).closest<HTMLElement>('[data-scrub]');
    if (!el || e.altKey || e.ctrlKey || e.metaKey) return;
    const r = rangeOf(el);
    const big = e.shiftKey ? 10 : 1;
    const to = {
      ArrowRight: r.value + big * r.step, ArrowUp: r.value + big * r.step, ArrowLeft: r.value - big * r.step, ArrowDown: r.value - big * r.step,
      PageUp: r.value + 10 * r.step, PageDown: r.value - 10 * r.step, Home: r.min, End: r.max,
    }[e.key];
    if (to === undefined) return;
    e.preventDefault();
    const v = snap(r, to);
    if (v === r.value) return;
    const a = resolve(r.id, v);
    if (a) store.dispatch(a);
  });
  container.addEventListener('pointerdown', (e) => {
    const el = (e.target as HTMLElement).closest<HTMLElement>('[data-scrub]');
    if (!el || e.button !== 0) return;
    el.focus({ preventScroll: true });
    const r = rangeOf(el);
    // (the sentence is patched in place as the value changes, so the element keeps the pointer: see lessonPanel.ts)
    drag(ctx, el, e, `scrub:${r.id}`, (dx) => resolve(r.id, snap(r, r.value + (dx / RANGE_PX) * (r.max - r.min))));
  });
}
