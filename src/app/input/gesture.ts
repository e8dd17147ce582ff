/**
 * A pointer drag as a gesture (tldraw's pattern): begin remembers the start, every move is computed from the
 * start plus the pointer's total offset (never summed deltas), pointer-up commits it as one Undo step, and
 * Escape or a cancelled pointer restores the start. While it lasts, the reducer refuses every other edit.
 */
import type { Edit, ViewAction } from '../update/actions.js';
import type { AppContext } from './context.js';

/**
 * `onClick` runs instead, after the (empty) gesture ends, when the pointer went up without moving more than
 * 3 px: a click or a tap.
 */
export function drag(ctx: AppContext, el: HTMLElement, e: PointerEvent, target: string, toEdit: (dx: number, dy: number) => Edit | ViewAction | null, onClick?: () => void): void {
  e.preventDefault();
  el.setPointerCapture(e.pointerId);
  const { store } = ctx;
  const x0 = e.clientX, y0 = e.clientY;
  const moved = { far: false };
  store.dispatch({ type: 'dragBegin', target });
  const move = (ev: PointerEvent) => {
    if (Math.hypot(ev.clientX - x0, ev.clientY - y0) > 3) moved.far = true;
    if (!moved.far) return;
    const edit = toEdit(ev.clientX - x0, ev.clientY - y0);
    if (edit) store.dispatch({ type: 'dragMove', edit });
  };
  const end = (commit: boolean) => {
    el.removeEventListener('pointermove', move);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', cancel);
    window.removeEventListener('keydown', key, true);
    if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
    store.dispatch({ type: commit ? 'dragCommit' : 'dragCancel' });
    if (commit && !moved.far) onClick?.();
  };
  const up = () => end(true);
  const cancel = () => end(false);
  // During the drag, Escape cancels it and no other key reaches the page's shortcuts.
  const key = (ev: KeyboardEvent) => {
    if (ev.key === 'Escape') { ev.preventDefault(); ev.stopPropagation(); end(false); return; }
    if (ev.key !== 'Shift' && ev.key !== 'Control' && ev.key !== 'Alt' && ev.key !== 'Meta') { ev.preventDefault(); ev.stopPropagation(); }
  };
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', cancel);
  window.addEventListener('keydown', key, true);
}
