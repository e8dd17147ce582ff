/**
 * The lesson's inputs: Previous / Next / Leave, the Lesson button, the step's own controls (whose Actions
 * the lesson describes), the arrow keys, and the address (#lesson/N, so Back goes back a step).
 */
import { lessonControls, lessonScrub } from '../lesson/lesson.js';
import { mountScrubs } from './scrub.js';
import { STEPS, STEP_COUNT, stepFromHash } from '../lesson/steps.js';
import { goToStep, leaveLessonAddress, nameStep } from '../platform/address.js';
import { byId, type AppContext } from './context.js';

export function mountLesson(ctx: AppContext): void {
  const { store } = ctx;
  const current = () => store.getState().lesson?.step ?? null;
  const go = (n: number) => goToStep(Math.max(1, Math.min(STEP_COUNT, n)));
  const leave = () => { leaveLessonAddress(); store.dispatch({ type: 'closeLesson' }); };

  const sync = () => {
    const n = stepFromHash(location.hash);
    if (n === null) { if (current() !== null) store.dispatch({ type: 'closeLesson' }); return; }
    // #lesson/0, #lesson/12 or #lesson/abc open the nearest step; the address then names that step.
    nameStep(n);
    if (current() !== n) {
      if (store.getState().gesture) store.dispatch({ type: 'dragCancel' });
      store.dispatch({ type: 'openStep', step: n, doc: STEPS[n - 1]!.doc() });
    }
  };
  window.addEventListener('hashchange', sync);
  sync();
  // A preset or an import leaves the lesson (the reducer keeps it as the user's document): so does the address.
  store.subscribe((s, before) => { if (before.lesson && !s.lesson && stepFromHash(location.hash) !== null) leaveLessonAddress(); });

  byId('lesson-toggle').addEventListener('click', () => (current() !== null ? leave() : go(1)));
  byId('lesson-prev').addEventListener('click', () => { const n = current(); if (n !== null) go(n - 1); });
  byId('lesson-next').addEventListener('click', () => { const n = current(); if (n !== null) go(n + 1); });
  byId('lesson-leave').addEventListener('click', leave);

  // The step's own controls: the lesson says which Action each one stands for.
  const controls = byId('lesson-controls');
  const controlOf = (e: Event) => {
    const el = (e.target as HTMLElement).closest<HTMLElement>('[data-control]');
    const s = store.getState();
    if (!el || !s.lesson) return null;
    return { el, control: lessonControls(s, ctx.derive(s.doc))[Number(el.dataset.control)] };
  };
  controls.addEventListener('click', (e) => {
    const hit = controlOf(e);
    if (hit?.control?.kind !== 'buttons') return;
    const b = hit.control.buttons[Number(hit.el.dataset.button)];
    if (b && !b.disabled) store.dispatch(b.action);
  });
  controls.addEventListener('input', (e) => {
    const hit = controlOf(e);
    if (hit?.control?.kind === 'slider') store.dispatch(hit.control.toAction(Number((hit.el as HTMLInputElement).value)));
  });

  // Numbers scrubbed in the step's text.
  mountScrubs(ctx, byId('lesson-text'), (id, value) => {
    const s = store.getState();
    return lessonScrub(s, ctx.derive(s.doc), id, value);
  });

  window.addEventListener('keydown', (e) => {
    const n = current();
    if (n === null || (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') || e.defaultPrevented || e.altKey || e.ctrlKey || e.metaKey) return;
    const target = e.target as HTMLElement;
    if (target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement || target.closest('.handles')) return;
    e.preventDefault();
    go(n + (e.key === 'ArrowRight' ? 1 : -1));
  });
}
