/**
 * Undo and redo, and the drag gesture (tldraw's and Excalidraw's pattern): begin remembers the document,
 * every move recomputes from that start plus the pointer's total offset (never from summed deltas), commit
 * makes the whole drag one Undo step, cancel (Escape) restores the start. Undo after any drag, committed or
 * cancelled, reaches the document from before it.
 */
import { HISTORY, type AppState } from '../model/session.js';
import type { Doc } from '../model/doc.js';

/** The state with `doc` as the new document and `before` pushed on the Undo stack (Redo cleared). */
export function commit(state: AppState, before: Doc, doc: Doc): AppState {
  if (doc === before) return state.doc === doc ? state : { ...state, doc };
  return { ...state, doc, past: [...state.past, before].slice(-HISTORY), future: [] };
}

/** Undo and redo bring back a document's content; the view the user is looking at stays. */
const keepView = (doc: Doc, view: Doc['view']): Doc => (doc.view === view ? doc : { ...doc, view });

export function undo(state: AppState): AppState {
  if (state.past.length === 0) return state;
  const doc = state.past[state.past.length - 1]!;
  return { ...state, doc: keepView(doc, state.doc.view), past: state.past.slice(0, -1), future: [state.doc, ...state.future] };
}

export function redo(state: AppState): AppState {
  if (state.future.length === 0) return state;
  const [doc, ...future] = state.future;
  return { ...state, doc: keepView(doc!, state.doc.view), past: [...state.past, state.doc].slice(-HISTORY), future };
}

export function dragBegin(state: AppState, target: string): AppState {
  return state.gesture ? state : { ...state, gesture: { start: state.doc, target } };
}

/** The document a move computes from: the gesture's start. */
export function dragStart(state: AppState): Doc {
  return state.gesture?.start ?? state.doc;
}

export function dragCommit(state: AppState): AppState {
  const g = state.gesture;
  if (!g) return state;
  const ended = { ...state, gesture: null };
  // A drag that only moved the view (a pan) is no Undo step; nor is one that changed nothing.
  if (state.doc === g.start || onlyView(g.start, state.doc)) return ended;
  return commit(ended, g.start, state.doc);
}

export function dragCancel(state: AppState): AppState {
  const g = state.gesture;
  return g ? { ...state, doc: g.start, gesture: null } : state;
}

/** Two documents that differ in their view alone. */
export function onlyView(a: Doc, b: Doc): boolean {
  if (a.view === b.view) return false;
  for (const key of Object.keys(a) as (keyof Doc)[]) if (key !== 'view' && a[key] !== b[key]) return false;
  return true;
}
