/**
 * Keys that work anywhere on the page: Ctrl/⌘+Z undo, Ctrl/⌘+Shift+Z or Ctrl+Y redo (in a field too: the app's, not the browser's), Space to play and
 * pause (except where Space already means something: a box to tick, a button, a field), P for presenter
 * mode, and keeping focus
 * on the page when a control disables or hides itself.
 */
import type { AppContext } from './context.js';

export function mountShortcuts(ctx: AppContext): void {
  const { store } = ctx;
  window.addEventListener('keydown', (e) => {
    if (store.getState().gesture) return;
    const target = e.target as HTMLElement;
    const typing = target instanceof HTMLInputElement && target.type !== 'checkbox' && target.type !== 'range';
    if ((e.ctrlKey || e.metaKey) && (e.key === 'z' || e.key === 'Z' || e.key === 'y')) {
      // Always the app's Undo, in a field too (the browser's own would change the field's text behind the
      // document's back: field 4, table still 8 per segment). In a field with typing not yet entered, Undo
      // first puts back what the document holds; the next one undoes the document.
      e.preventDefault();
      const redo = e.key === 'y' || e.shiftKey;
      const field = typing ? (target as HTMLInputElement) : null;
      if (field && field.dataset.editing === '1') {
        if (!redo && field.dataset.committed !== undefined) field.value = field.dataset.committed;
        if (!redo) delete field.dataset.editing;
        return;
      }
      store.dispatch({ type: redo ? 'redo' : 'undo' });
    } else if (e.key === ' ' && !target.closest('input:not([type=range]), select, textarea, button, a, [contenteditable]')) {
      e.preventDefault();
      store.dispatch({ type: 'togglePlay', duration: ctx.derive(store.getState().doc).duration });
    } else if ((e.key === 'p' || e.key === 'P') && !e.ctrlKey && !e.metaKey && !e.altKey && !target.closest('input, select, textarea, [contenteditable]')) {
      e.preventDefault();
      store.dispatch({ type: 'presenter', on: !store.getState().session.presenter });
    }
  });
}

/** Where focus goes when the control with this id can no longer hold it. */
const FOCUS_NEXT: Record<string, string> = {
  'lesson-next': 'lesson-prev', 'lesson-prev': 'lesson-next', 'lesson-leave': 'lesson-toggle', 'lesson-toggle': 'lesson-toggle',
  undo: 'redo', redo: 'undo',
  // The lesson's buttons that replace themselves: Show me becomes Ask again and back; Play Watson, Pause Watson.
  'lesson-predict-show': 'lesson-predict-again', 'lesson-predict-again': 'lesson-predict-show', 'lesson-unrolled-play': 'lesson-unrolled-play',
};

/**
 * A control that disables, hides or replaces itself (Next on the last step, the last Undo, Dismiss, Leave
 * lesson, a step's own buttons) must not drop keyboard users back at the top of the page. Returns the check
 * to run after each render; it does work only in the frame after a key press or a click.
 */
export function focusKeeper(): () => void {
  const trail: { before: HTMLElement | null; latest: HTMLElement | null; due: boolean } = { before: null, latest: null, due: false };
  document.addEventListener('focusin', (e) => {
    const el = e.target as HTMLElement;
    if (el !== trail.latest) { trail.before = trail.latest; trail.latest = el; }
  });
  for (const type of ['keydown', 'click']) document.addEventListener(type, () => { trail.due = true; }, true);
  // A click on the canvas or the page puts focus on the page on purpose: nothing to rescue after that.
  document.addEventListener('pointerdown', (e) => {
    if (!(e.target as HTMLElement).closest('button, input, select, textarea, a, [tabindex]')) trail.latest = null;
  }, true);
  const usable = (el: HTMLElement | null): boolean => !!el && el.isConnected && !(el as HTMLButtonElement).disabled && el.offsetParent !== null;
  const byId = (id: string | undefined) => (id ? document.getElementById(id) : null);
  return () => {
    if (!trail.due) return;
    trail.due = false;
    const active = document.activeElement as HTMLElement | null;
    const lost = active && active !== document.body ? active : trail.latest;
    if (!lost || usable(lost)) return;
    const inLesson = document.body.classList.contains('lesson-mode');
    const candidates = [
      byId(FOCUS_NEXT[lost.id]),
      lost.id === 'message-close' ? trail.before : null,
      !lost.isConnected && inLesson ? byId('lesson-next') : null,
      !lost.isConnected && inLesson ? byId('lesson-prev') : null,
    ];
    candidates.find((c): c is HTMLElement => usable(c))?.focus();
  };
}
