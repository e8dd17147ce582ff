/**
 * The reducer: (AppState, Action) → AppState, pure, and the only code that writes state. Edits go through
 * edit.ts and become Undo steps; view changes do not; a drag is a gesture (history.ts) during which nothing
 * else may edit the document; the lesson keeps the user's own document and history aside.
 */
import { fitDocView, withFittedView } from '../model/curve.js';
import { panView, sanitizeView, zoomView, type Doc } from '../model/doc.js';
import { validateDocument } from '../model/parse.js';
import type { AppState, Message, Session } from '../model/session.js';
import { actionError } from './check.js';
import { EDIT_TYPES, type Action, type Edit, type ViewAction } from './actions.js';
import { edit } from './edit.js';
import { commit, dragBegin, dragCancel, dragCommit, dragStart, redo, undo } from './history.js';

const clamp = (v: number, lo: number, hi: number) => (v < lo ? lo : v > hi ? hi : v);

/** The playback's length: the one an action brings (derived from the curve), else the Duration field's. */
const durationOf = (state: AppState, given: number | undefined): number => (given !== undefined && given > 0 && Number.isFinite(given) ? given : state.doc.duration);

function say(session: Session, text: string, tone: Message['tone'], offer?: Message['offer']): Session {
  const message: Message = offer ? { id: session.seq, text, tone, offer } : { id: session.seq, text, tone };
  return { ...session, message, seq: session.seq + 1 };
}

function withSession(state: AppState, session: Session): AppState {
  return session === state.session ? state : { ...state, session };
}

/** The document with a changed view: not an Undo step. */
function viewOf(doc: Doc, a: ViewAction): Doc {
  switch (a.type) {
    case 'view': return Object.values(a.value).every(Number.isFinite) ? { ...doc, view: sanitizeView(a.value) } : doc;
    case 'zoom': return Number.isFinite(a.factor) && a.factor > 0 ? { ...doc, view: zoomView(doc.view, a.factor, a.cx, a.cy) } : doc;
    case 'pan': return Number.isFinite(a.dx) && Number.isFinite(a.dy) ? { ...doc, view: panView(doc.view, a.dx, a.dy) } : doc;
    case 'fit': return { ...doc, view: fitDocView(doc) };
  }
}

const isView = (a: Edit | ViewAction): a is ViewAction => a.type === 'view' || a.type === 'zoom' || a.type === 'pan' || a.type === 'fit';

/** After any change of the document: time within the duration, a selection that still exists. */
function settle(before: AppState, state: AppState): AppState {
  if (state.doc === before.doc) return state;
  let s = state.session;
  // The playback time is not clamped here: the duration may come from the curve (constant speed); the view
  // model shows it clamped, and the next tick wraps or stops it.
  if (s.selected !== null && s.selected >= state.doc.keyframes.length) s = { ...s, selected: null };
  // An error said about an earlier document goes once the user has moved on (not during a drag's moves).
  if (!state.gesture && s.message?.tone === 'error' && s.message === before.session.message) s = { ...s, message: null };
  return withSession(state, s);
}

/** Leaves the lesson: the user's own document and history come back as they were. */
function closeLesson(state: AppState): AppState {
  const l = state.lesson;
  if (!l) return state;
  const session: Session = { ...state.session, time: 0, playing: false, selected: null, picked: null };
  return { ...state, doc: l.saved.doc, past: l.saved.past, future: l.saved.future, gesture: null, lesson: null, session };
}

export function reduce(state: AppState, action: Action): AppState {
  // An action of the wrong shape (from the test door or a console) is refused and said, never half applied.
  const wrong = actionError(action);
  if (wrong) return withSession(state, say(state.session, `${wrong} Nothing was changed.`, 'error'));
  // A drag is a gesture: while it lasts, nothing else edits the document (Escape cancels it).
  if (state.gesture && EDIT_TYPES.has(action.type)) return state;
  return withinRules(state, settle(state, apply(state, action)), action);
}

/** In development and tests every document the reducer makes is checked; in a build, each one committed. */
const CHECK_EVERY = import.meta.env.DEV;
/** Under the tests a breach throws; the dev server (`npm start`, which teachers use too) says it in the console. */
const THROW = import.meta.env.MODE === 'test';

/**
 * The invariant: every state the reducer returns holds a document that the document rules (parse.ts, the gate
 * a reload, a link and an import pass through) accept, so no edit can make work that would be refused when it
 * is read back. Actions clamp into the rules themselves; this is the check that they did. In development and
 * tests a breach throws, naming the action and the rule (in the dev server it is logged). Elsewhere it cannot
 * lose work either: the document is repaired into the rules (or, where it cannot be, the action is refused and
 * the user is told).
 */
function withinRules(before: AppState, state: AppState, action: Action): AppState {
  const changed = state.doc !== before.doc || action.type === 'dragCommit';
  // During a drag only its end is kept; a build checks that (a check per move would cost a frame its time).
  if (!changed || (!CHECK_EVERY && state.gesture)) return state;
  const checked = validateDocument(state.doc);
  if (checked.ok) return state;
  const breach = `The action ${JSON.stringify(action).slice(0, 200)} made a document the rules refuse: ${checked.error}`;
  if (THROW) throw new Error(breach);
  if (CHECK_EVERY) console.error(`${breach} (repaired; this is a defect of the app)`);
  const fixed = validateDocument(state.doc, { repair: true });
  if (!fixed.ok) return withSession(before, say(before.session, `That change was not made: ${checked.error}`, 'error'));
  return { ...state, doc: fixed.doc };
}

function apply(state: AppState, action: Action): AppState {
  const session = state.session;
  switch (action.type) {
    case 'undo': return undo(state);
    case 'redo': return redo(state);
    case 'dragBegin': return dragBegin(state, action.target);
    case 'dragMove': {
      if (!state.gesture) return state;
      const start = dragStart(state);
      const doc = isView(action.edit) ? viewOf(start, action.edit) : edit(start, action.edit).doc;
      return doc === state.doc ? state : { ...state, doc };
    }
    case 'dragCommit': return dragCommit(state);
    case 'dragCancel': return dragCancel(state);

    case 'view': case 'zoom': case 'pan': case 'fit': {
      const doc = viewOf(state.doc, action);
      return doc === state.doc ? state : { ...state, doc };
    }

    case 'tick': {
      if (!session.playing || !(action.dt > 0)) return state;
      const d = durationOf(state, action.duration);
      let time = session.time + Math.min(action.dt, 0.25);
      let playing = true;
      if (time >= d) {
        if (state.doc.loop) time %= d;
        else { time = d; playing = false; }
      }
      return withSession(state, { ...session, time, playing });
    }
    case 'seek':
      return Number.isFinite(action.time) ? withSession(state, { ...session, time: clamp(action.time, 0, durationOf(state, action.duration)), playing: false }) : state;
    case 'play': case 'pause': case 'togglePlay': {
      const playing = action.type === 'play' ? true : action.type === 'pause' ? false : !session.playing;
      if (playing === session.playing) return state;
      const time = playing && session.time >= durationOf(state, action.type === 'pause' ? undefined : action.duration) ? 0 : session.time;
      return withSession(state, { ...session, playing, time });
    }
    case 'restart':
      return withSession(state, { ...session, time: 0 });
    case 'select': {
      const i = action.index;
      const selected = i !== null && Number.isInteger(i) && i >= 0 && i < state.doc.keyframes.length ? i : null;
      return selected === session.selected ? state : withSession(state, { ...session, selected });
    }
    case 'lanes': {
      const width = action.width === null ? null : Number.isFinite(action.width) && action.width > 0 && action.width < 1e150 ? action.width : session.lanes;
      return width === session.lanes ? state : withSession(state, { ...session, lanes: width });
    }
    case 'lens':
      return action.on === session.lens.on ? state : withSession(state, { ...session, lens: { ...session.lens, on: action.on } });
    case 'message':
      return withSession(state, say(session, action.text, action.tone, action.offer));
    case 'dismissMessage':
      if (!session.message || (action.id !== undefined && action.id !== session.message.id)) return state;
      return withSession(state, { ...session, message: null });
    case 'saveFailed': {
      const persistence = { ...session.persistence, saveError: action.error };
      return withSession(state, { ...session, persistence });
    }
    case 'saved': {
      if (session.persistence.saveError === null) return state;
      const s = { ...session, persistence: { ...session.persistence, saveError: null } };
      return withSession(state, say(s, 'Your work is saved in this browser again.', 'ok'));
    }
    case 'otherTabSaved': {
      const s = { ...session, persistence: { ...session.persistence, otherTab: action.doc } };
      return withSession(state, say(s, `Another tab saved different work ("${action.doc.title}"). This tab keeps its own; open the other tab's here if you want it (Undo comes back).`, 'info', 'takeOtherTab'));
    }
    case 'takeOtherTab': {
      const other = session.persistence.otherTab;
      if (!other || state.lesson) return state;
      const next = commit(state, state.doc, other);
      const s = { ...next.session, persistence: { ...next.session.persistence, otherTab: null } };
      return withSession(next, say(s, 'Opened the other tab\'s work. Undo brings back what this tab had.', 'ok'));
    }
    case 'hoverRow': {
      const row = action.row !== null && action.row >= 0 ? action.row : null;
      const from = action.from ?? 'table';
      const to = row !== null && action.to !== undefined && action.to > row ? action.to : undefined;
      const same = row === null ? session.hover === null : session.hover?.row === row && session.hover.from === from && session.hover.to === to;
      return same ? state : withSession(state, { ...session, hover: row === null ? null : { row, from, ...(to !== undefined ? { to } : {}) } });
    }
    case 'presenter':
      return action.on === session.presenter ? state : withSession(state, { ...session, presenter: action.on });
    case 'pick': {
      if (!Number.isFinite(action.s)) return state;
      const s = clamp(action.s, 0, 1);
      const next = commit(state, state.doc, edit(state.doc, { type: 'lookup', value: s }).doc);
      return withSession(next, { ...next.session, picked: { s } });
    }

    case 'openStep': {
      const saved = state.lesson ? state.lesson.saved : { doc: state.doc, past: state.past, future: state.future };
      const s: Session = { ...session, time: 0, playing: false, selected: null, picked: null };
      return { ...state, doc: withFittedView(action.doc), past: [], future: [], gesture: null, lesson: { step: action.step, rows: 1, saved }, session: s };
    }
    case 'closeLesson': return closeLesson(state);
    case 'lessonPredict': {
      if (!state.lesson) return state;
      const predict = { choice: action.choice !== null && action.choice >= 0 ? action.choice : null, shown: action.shown };
      const lesson = { ...state.lesson, predict };
      if (action.time === undefined || !Number.isFinite(action.time)) return { ...state, lesson };
      return { ...state, lesson, session: { ...session, time: clamp(action.time, 0, durationOf(state, undefined)), playing: false } };
    }
    case 'lessonReveal': {
      if (!state.lesson) return state;
      const reveal = Math.max(0, Math.min(4, action.stage));
      return reveal === (state.lesson.reveal ?? 0) ? state : { ...state, lesson: { ...state.lesson, reveal } };
    }
    case 'lessonRows': {
      if (!state.lesson || !Number.isFinite(action.rows)) return state;
      const rows = Math.max(1, Math.round(Math.min(action.rows, 1e9)));
      return rows === state.lesson.rows ? state : { ...state, lesson: { ...state.lesson, rows } };
    }

    case 'field':
      if (action.field === 'lensEps') {
        const typed = action.text.trim();
        const v = Number(typed);
        if (typed === '' || !(v > 0) || !Number.isFinite(v)) return withSession(state, say(session, `ε must be a positive number; kept ${session.lens.eps}.`, 'error'));
        // ε is not part of the document, so its own good value clears its error.
        const cleared = session.message?.tone === 'error' ? { ...session, message: null } : session;
        return withSession(state, { ...cleared, lens: { ...session.lens, eps: v } });
      }
      return applyEdit(state, action);
    case 'preset': case 'load': {
      // A preset or an import is the user's own document: in a lesson, leave it first so that it is kept.
      const out = closeLesson(state);
      const next = applyEdit(out, action);
      return withSession(next, { ...next.session, time: 0, playing: false, selected: null, picked: null });
    }
    default:
      return applyEdit(state, action);
  }
}

function applyEdit(state: AppState, e: Edit): AppState {
  const r = edit(state.doc, e);
  const next = commit(state, state.doc, r.doc);
  return r.message ? withSession(next, say(next.session, r.message.text, r.message.tone)) : next;
}

