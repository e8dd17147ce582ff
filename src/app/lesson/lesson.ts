/**
 * What the lesson panel and the views show for the current step: its title, controls, text and overlay,
 * computed from the state and the derived data. Pure; the views draw it.
 */
import type { Derived } from '../derive/derive.js';
import type { ControlLook, LessonView } from '../derive/lessonView.js';
import type { AppState } from '../model/session.js';
import type { Block } from '../derive/text.js';
import type { Edit } from '../update/actions.js';
import { STEPS, STEP_COUNT, type LessonContext, type LessonControl, type LessonStep } from './steps.js';

/**
 * The step's text for this curve. A sentence that cannot be computed for it (a step written for the
 * lecture's curve, met with one it did not foresee) is said, instead of leaving the page drawn from a
 * curve that is gone.
 */
export function stepText(step: LessonStep, d: Derived, ctx: LessonContext): Block[] {
  try {
    return step.text(d, ctx);
  } catch (e) {
    return [{ note: [`This step's explanation cannot be computed for the curve on screen (${e instanceof Error ? e.message : String(e)}). Undo goes back; Previous and Next open the steps with the lecture's curve.`] }];
  }
}

/** What a step's text and controls are computed from, besides the curve: the playhead, the rows, the prediction. */
function contextOf(state: AppState, d: Derived): LessonContext {
  const l = state.lesson!;
  return {
    time: Math.min(1, state.session.time / d.duration), rows: Math.min(l.rows, d.table.rows), predict: l.predict ?? { choice: null, shown: false },
    reveal: l.reveal ?? 0, playing: state.session.playing,
  };
}

/** The current step's controls, with what they do (the input handler dispatches their Actions). */
export function lessonControls(state: AppState, d: Derived): LessonControl[] {
  const l = state.lesson;
  if (!l) return [];
  const step = STEPS[l.step - 1]!;
  return step.controls?.(d, contextOf(state, d)) ?? [];
}

/** What a number scrubbed in the current step's text (by its id) to `value` does, or null. */
export function lessonScrub(state: AppState, d: Derived, id: string, value: number): Edit | null {
  const l = state.lesson;
  if (!l) return null;
  return STEPS[l.step - 1]!.scrub?.(d, id, value) ?? null;
}

/** How a control looks, without what it does. */
const look = (c: LessonControl): ControlLook => (c.kind === 'slider'
  ? { kind: 'slider', id: c.id, label: c.label, min: c.min, max: c.max, value: c.value, ...(c.step !== undefined ? { step: c.step } : {}) }
  : { kind: 'buttons', label: c.label, buttons: c.buttons.map(({ action: _, ...b }) => b), ...(c.prompt ? { prompt: c.prompt } : {}) });

export function lessonView(state: AppState, d: Derived): LessonView | null {
  const l = state.lesson;
  if (!l) return null;
  const step = STEPS[l.step - 1]!;
  const rows = Math.min(l.rows, d.table.rows);
  const ctx = contextOf(state, d);
  return {
    step: l.step,
    count: STEP_COUNT,
    title: `${l.step}. ${step.title}`,
    show: step.show,
    figures: step.figures ?? '',
    overlay: { ...step.overlay, rows: step.rowByRow ? rows : step.overlay.rows },
    controls: (step.controls?.(d, ctx) ?? []).map(look),
    blocks: stepText(step, d, ctx),
    table: step.table ? step.table() : null,
    normalized: step.normalized ? step.normalized() : null,
    rowLimit: step.rowByRow ? rows : null,
  };
}
