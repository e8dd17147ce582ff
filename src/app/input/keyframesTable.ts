/** The Keyframes table: typed coordinates (applied on Enter or when the field is left) and the remove buttons. */
import type { AppContext } from './context.js';

/** Marks a field as being typed in (the views leave it alone) until its change event. */
export function trackEditing(root: HTMLElement): void {
  root.addEventListener('input', (e) => {
    const el = e.target as HTMLInputElement;
    if (el.matches('input[type=number], input[type=text]')) el.dataset.editing = '1';
  });
  root.addEventListener('change', (e) => { delete (e.target as HTMLElement).dataset.editing; }, true);
  root.addEventListener('blur', (e) => { delete (e.target as HTMLElement).dataset.editing; }, true);
}

export function mountKeyframesTable(ctx: AppContext, body: HTMLTableSectionElement): void {
  body.addEventListener('change', (e) => {
    const input = e.target as HTMLInputElement;
    const tr = input.closest('tr');
    if (!tr || input.dataset.axis === undefined) return;
    ctx.store.dispatch({ type: 'keyframeField', index: Number(tr.dataset.index), axis: Number(input.dataset.axis) as 0 | 1, text: input.value });
    // The field shows the value in use at once, even while it keeps focus.
    ctx.store.refresh();
  });
  body.addEventListener('click', (e) => {
    const b = (e.target as HTMLElement).closest('button');
    const tr = b?.closest('tr');
    if (b && tr) ctx.store.dispatch({ type: 'deleteKeyframe', index: Number(tr.dataset.index) });
  });
}
