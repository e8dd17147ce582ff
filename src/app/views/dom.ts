/**
 * Small DOM writes that change nothing when the value is already there (so a render costs little when little
 * changed), and the one rule about fields: a field the user is typing in is not overwritten until the typing
 * is done (its input handler marks it `data-editing`; its change handler clears the mark).
 */

export function setText(el: Element, value: string): void {
  if (el.textContent !== value) el.textContent = value;
}

export function setValue(el: HTMLInputElement | HTMLSelectElement, value: string): void {
  // What the document holds, kept for Ctrl+Z during typing (shortcuts.ts puts it back).
  if (el.dataset.committed !== value) el.dataset.committed = value;
  if (el.dataset.editing === '1') return;
  if (el.value !== value) el.value = value;
}

export function setChecked(el: HTMLInputElement, value: boolean): void {
  if (el.checked !== value) el.checked = value;
}

export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}

export function setDisabled(el: HTMLButtonElement | HTMLInputElement | HTMLSelectElement, disabled: boolean): void {
  if (el.disabled !== disabled) el.disabled = disabled;
}

export function setAttr(el: Element, name: string, value: string | null): void {
  if (value === null) { if (el.hasAttribute(name)) el.removeAttribute(name); }
  else if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

export function setClass(el: Element, name: string, on: boolean): void {
  if (el.classList.contains(name) !== on) el.classList.toggle(name, on);
}

/** Places an absolutely positioned element at (x, y) CSS pixels. */
export function place(el: HTMLElement, x: number, y: number): void {
  // A transform, not left and top: moving one handle needs no layout. To the whole pixel: a drag moves every
  // keyframe-timing handle by a fraction of one each frame, and 2,000 of them written each frame were
  // 10 ms of it (a handle's ring is 18 px across; half a pixel cannot be seen).
  const at = `translate(${Math.round(x)}px, ${Math.round(y)}px)`;
  if (el.style.transform !== at) el.style.transform = at;
}
