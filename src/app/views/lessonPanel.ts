/**
 * The lesson panel: step counter, title, the step's controls and its text. Controls carry `data-control`
 * (and, for buttons, `data-button`) indices; the lesson's input handler finds the Action they stand for.
 * Text is rendered as text nodes and <output data-k> elements, never as HTML.
 */
import type { Block, Part } from '../derive/text.js';
import type { LessonView } from '../derive/lessonView.js';
import { setAttr, setDisabled, setText } from './dom.js';

const q = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

function parts(el: HTMLElement, ps: readonly Part[]): void {
  for (const p of ps) {
    if (typeof p === 'string') el.append(p);
    else {
      const o = document.createElement('output');
      o.dataset.k = p.k;
      o.textContent = p.v;
      el.append(o);
    }
  }
}

export function renderBlocks(container: HTMLElement, blocks: readonly Block[]): void {
  const key = JSON.stringify(blocks);
  if (container.dataset.key === key) return;
  container.dataset.key = key;
  const out: HTMLElement[] = [];
  for (const b of blocks) {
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
      out.push(table);
    } else if ('lines' in b) {
      const fig = document.createElement('div');
      fig.className = 'lesson-formula';
      if (b.caption) fig.append(Object.assign(document.createElement('div'), { className: 'lesson-formula-caption', textContent: b.caption }));
      b.lines.forEach((line, i) => {
        const div = document.createElement('div');
        div.className = b.current === i ? 'line current' : 'line';
        parts(div, line);
        fig.append(div);
      });
      out.push(fig);
    } else {
      const p = document.createElement('p');
      if ('note' in b) { p.className = 'lesson-note'; parts(p, b.note); } else parts(p, b.p);
      out.push(p);
    }
  }
  container.replaceChildren(...out);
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
      return wrap;
    }));
  }
  view.controls.forEach((c, i) => {
    const el = container.children[i] as HTMLElement;
    if (c.kind === 'slider') {
      const input = el.querySelector('input')!;
      if (document.activeElement !== input && input.value !== String(c.value)) input.value = String(c.value);
      return;
    }
    c.buttons.forEach((b, j) => {
      const button = el.children[j] as HTMLButtonElement;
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
