/**
 * The lesson panel: step counter, title, the step's controls and its text. Controls carry `data-control`
 * (and, for buttons, `data-button`) indices; the lesson's input handler finds the Action they stand for.
 * Text is rendered as text nodes and <output data-k> elements, never as HTML.
 */
import type { Block, Part } from '../derive/text.js';
import type { LessonView } from '../derive/lessonView.js';
import { setAttr, setDisabled, setText } from './dom.js';

const q = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

/** A number of the text: an <output data-k>, or, for a number to scrub, an <output> with a slider's role. */
function output(p: Exclude<Part, string>): HTMLElement {
  const o = document.createElement('output');
  o.dataset.k = p.k;
  if (p.scrub) {
    // A number to scrub: a slider in the sentence (arrow keys, Page Up / Down, Home / End, or drag it sideways).
    o.className = 'scrub';
    o.dataset.scrub = p.scrub.id;
    o.tabIndex = 0;
    o.setAttribute('role', 'slider');
    o.setAttribute('aria-label', p.scrub.label);
    o.title = `${p.scrub.label}: drag sideways or use the arrow keys`;
  }
  setPart(o, p);
  return o;
}

function setPart(o: HTMLElement, p: Exclude<Part, string>): void {
  setText(o, p.v);
  if (!p.scrub) return;
  setAttr(o, 'aria-valuemin', String(p.scrub.min));
  setAttr(o, 'aria-valuemax', String(p.scrub.max));
  setAttr(o, 'aria-valuenow', String(p.scrub.value));
  setAttr(o, 'aria-valuetext', p.v);
  if (o.dataset.step !== String(p.scrub.step)) o.dataset.step = String(p.scrub.step);
}

function parts(el: HTMLElement, ps: readonly Part[]): void {
  for (const p of ps) el.append(typeof p === 'string' ? p : output(p));
}

/** Puts new parts of the same shape into nodes made by parts() (text nodes and outputs, one per part). */
function patchParts(el: HTMLElement, ps: readonly Part[]): void {
  ps.forEach((p, i) => {
    const n = el.childNodes[i]!;
    if (typeof p === 'string') { if ((n as Text).data !== p) (n as Text).data = p; } else setPart(n as HTMLElement, p);
  });
}

/** What a part is, without its value: blocks of the same shape are patched in place. */
const tag = (p: Part) => (typeof p === 'string' ? 's' : p.scrub ? `x:${p.k}:${p.scrub.id}` : `k:${p.k}`);

function shapeOf(b: Block): string {
  if ('head' in b) return `table:${JSON.stringify(b)}`;
  if ('lines' in b) return `lines:${b.caption ?? ''}:${JSON.stringify(b.lines.map((l) => l.map(tag)))}`;
  return `${'note' in b ? 'note' : 'p'}:${('note' in b ? b.note : b.p).map(tag).join(',')}`;
}

/** The shape each block element was made for. */
const shapes = new WeakMap<Element, string>();

function makeBlock(b: Block): HTMLElement {
  if ('head' in b) {
    const table = document.createElement('table');
    table.className = 'lesson-table';
    if (b.caption) table.createCaption().textContent = b.caption;
    const tr = table.createTHead().insertRow();
    for (const h of b.head) { const th = document.createElement('th'); th.scope = 'col'; th.textContent = h; tr.append(th); }
    const body = table.createTBody();
    b.rows.forEach((row, i) => {
      const r = body.insertRow();
      if (b.highlight === i) r.className = 'current';
      for (const c of row) parts(r.insertCell(), [c]);
    });
    return table;
  }
  if ('lines' in b) {
    const fig = document.createElement('div');
    fig.className = 'lesson-formula';
    if (b.caption) fig.append(Object.assign(document.createElement('div'), { className: 'lesson-formula-caption', textContent: b.caption }));
    b.lines.forEach((line, i) => {
      const div = document.createElement('div');
      div.className = b.current === i ? 'line current' : 'line';
      parts(div, line);
      fig.append(div);
    });
    return fig;
  }
  const p = document.createElement('p');
  if ('note' in b) { p.className = 'lesson-note'; parts(p, b.note); } else parts(p, b.p);
  return p;
}

function patchBlock(el: HTMLElement, b: Block): void {
  if ('head' in b) return;
  if ('lines' in b) {
    const lines = [...el.querySelectorAll<HTMLElement>(':scope > .line')];
    b.lines.forEach((line, i) => {
      const div = lines[i]!;
      const cls = b.current === i ? 'line current' : 'line';
      if (div.className !== cls) div.className = cls;
      patchParts(div, line);
    });
    return;
  }
  patchParts(el, 'note' in b ? b.note : b.p);
}

/**
 * The step's text. A block whose shape (its kind and which numbers it has) is unchanged is patched in place,
 * so a number being scrubbed stays the same element under the pointer, the finger and the keyboard focus.
 */
export function renderBlocks(container: HTMLElement, blocks: readonly Block[]): void {
  const key = JSON.stringify(blocks);
  if (container.dataset.key === key) return;
  container.dataset.key = key;
  const old = [...container.children] as HTMLElement[];
  blocks.forEach((b, i) => {
    const shape = shapeOf(b);
    const was = old[i];
    if (was && shapes.get(was) === shape) { patchBlock(was, b); return; }
    const el = makeBlock(b);
    shapes.set(el, shape);
    if (was) was.replaceWith(el); else container.append(el);
  });
  for (let i = blocks.length; i < old.length; i++) old[i]!.remove();
}

/** Builds the controls' elements once per step (their structure), then keeps their state (pressed, value) current. */
function renderControls(container: HTMLElement, view: LessonView): void {
  const shape = `${view.step}:${JSON.stringify(view.controls.map((c) => (c.kind === 'buttons' ? c.buttons.map((b) => b.label) : c.id)))}`;
  if (container.dataset.shape !== shape) {
    container.dataset.shape = shape;
    container.replaceChildren(...view.controls.map((c, i) => {
      if (c.kind === 'slider') {
        const label = document.createElement('label');
        label.className = 'lesson-slider';
        label.textContent = `${c.label} `;
        const input = document.createElement('input');
        input.type = 'range';
        input.min = String(c.min);
        input.max = String(c.max);
        if (c.step !== undefined) input.step = String(c.step);
        input.id = c.id;
        input.dataset.control = String(i);
        input.setAttribute('aria-label', c.label);
        label.append(input);
        return label;
      }
      const wrap = document.createElement('div');
      wrap.className = 'lesson-buttons';
      wrap.setAttribute('role', 'group');
      wrap.setAttribute('aria-label', c.label);
      wrap.append(...c.buttons.map((b, j) => {
        const el = document.createElement('button');
        el.type = 'button';
        el.textContent = b.label;
        if (b.id) el.id = b.id;
        el.dataset.control = String(i);
        el.dataset.button = String(j);
        return el;
      }));
      if (!c.prompt) return wrap;
      // A question before its choices (the Predict prompt): the group is named by its label, described by it.
      const box = document.createElement('div');
      box.className = 'lesson-predict';
      const prompt = document.createElement('p');
      prompt.className = 'lesson-prompt';
      prompt.id = `lesson-prompt-${i}`;
      wrap.setAttribute('aria-describedby', prompt.id);
      box.append(prompt, wrap);
      return box;
    }));
  }
  view.controls.forEach((c, i) => {
    const el = container.children[i] as HTMLElement;
    if (c.kind === 'slider') {
      const input = el.querySelector('input')!;
      if (document.activeElement !== input && input.value !== String(c.value)) input.value = String(c.value);
      return;
    }
    const group = el.classList.contains('lesson-buttons') ? el : el.querySelector<HTMLElement>('.lesson-buttons')!;
    setAttr(group, 'aria-label', c.label);
    if (c.prompt) setText(el.querySelector('.lesson-prompt')!, c.prompt);
    c.buttons.forEach((b, j) => {
      const button = group.children[j] as HTMLButtonElement;
      setAttr(button, 'aria-pressed', b.pressed === undefined ? null : String(b.pressed));
      setDisabled(button, !!b.disabled);
    });
  });
}

export function renderLesson(view: LessonView | null): void {
  const panel = q('lesson');
  const body = document.body;
  if (!view) {
    if (!panel.hidden) {
      panel.hidden = true;
      body.classList.remove('lesson-mode');
      delete body.dataset.show;
      q('lesson-controls').replaceChildren();
      delete q('lesson-controls').dataset.shape;
      delete q('lesson-text').dataset.key;
    }
    return;
  }
  panel.hidden = false;
  body.classList.add('lesson-mode');
  if (body.dataset.show !== view.show) body.dataset.show = view.show;
  setText(q('lesson-counter'), `Step ${view.step} of ${view.count}`);
  setText(q('lesson-title'), view.title);
  setDisabled(q<HTMLButtonElement>('lesson-prev'), view.step <= 1);
  setDisabled(q<HTMLButtonElement>('lesson-next'), view.step >= view.count);
  renderControls(q('lesson-controls'), view);
  renderBlocks(q('lesson-text'), view.blocks);
}
