/**
 * The draggable handles over a canvas: one focusable button per keyframe, tangent or profile handle, placed
 * where the view model puts it. Buttons are reused from render to render (focus stays on the one in use).
 * Keyframe handles are one Tab stop together (a roving tabindex): the selected one, or the first, takes it.
 */
import type { Handle } from '../derive/viewModel.js';
import { place, setAttr, setClass, setDisabled } from './dom.js';

/** What each button shows (its attributes and place, as one string). */
const drawn = new WeakMap<Element, { h: Handle; tabindex: string | null; sign: string }>();

export function renderHandles(layer: HTMLElement, handles: readonly Handle[], dense: boolean): void {
  setClass(layer, 'dense', dense);
  while (layer.children.length > handles.length) layer.lastElementChild!.remove();
  while (layer.children.length < handles.length) {
    const b = document.createElement('button');
    b.type = 'button';
    layer.append(b);
  }
  const keys = handles.filter((h) => h.kind === 'key' && !h.disabled);
  const rover = keys.find((h) => h.selected) ?? keys[0];
  handles.forEach((h, i) => {
    const b = layer.children[i] as HTMLButtonElement;
    const tabindex = h.kind === 'key' ? (h === rover ? '0' : '-1') : null;
    // An unchanged handle is not touched: with 2,000 keyframes, reading and writing every button each frame
    // cost about 5 ms of it.
    // The view model hands back the same object for a keyframe that did not change: no string to build then.
    const last = drawn.get(b);
    if (last && last.h === h && last.tabindex === tabindex) return;
    const cls = `handle ${h.kind === 'profile' ? 'profile ' : ''}${h.cls}${h.selected ? ' selected' : ''}`.trim();
    const sign = `${cls}|${h.name}|${h.title}|${h.index}|${h.kind}|${h.disabled}|${tabindex}|${Math.round(h.x)}|${Math.round(h.y)}`;
    drawn.set(b, { h, tabindex, sign });
    if (last?.sign === sign) return;
    if (b.className !== cls) b.className = cls;
    setAttr(b, 'aria-label', h.name);
    if (b.title !== h.title) b.title = h.title;
    b.dataset.index = String(h.index);
    b.dataset.kind = h.kind;
    setDisabled(b, h.disabled);
    setAttr(b, 'tabindex', tabindex);
    place(b, h.x, h.y);
  });
}
