/**
 * The one store: getState / dispatch / subscribe. Only the reducer makes new states; listeners (the
 * persistence and the clock) see every change as it happens; the views are drawn at most once per animation
 * frame, when something changed (or refresh() asks, after a resize or a scroll).
 */
import type { AppState } from './model/session.js';
import type { Action } from './update/actions.js';

export type Reducer = (state: AppState, action: Action) => AppState;
export type Listener = (state: AppState, before: AppState, action: Action) => void;

export interface Store {
  getState(): AppState;
  dispatch(action: Action): void;
  /** Called after every dispatch that changed the state. Returns the unsubscribe function. */
  subscribe(listener: Listener): () => void;
  /** The function that draws the state; called once per animation frame after a change. */
  onRender(render: (state: AppState) => void): void;
  /** Asks for a render without a change of state (the page's layout changed). */
  refresh(): void;
}

export function createStore(initial: AppState, reducer: Reducer, schedule: (frame: () => void) => void = (f) => requestAnimationFrame(f)): Store {
  let state = initial;
  let queued = false;
  let render: ((state: AppState) => void) | null = null;
  const listeners = new Set<Listener>();
  const frame = () => {
    queued = false;
    render?.(state);
  };
  const refresh = () => {
    if (queued) return;
    queued = true;
    schedule(frame);
  };
  return {
    getState: () => state,
    dispatch(action) {
      const before = state;
      const next = reducer(state, action);
      if (next === before) return;
      state = next;
      for (const l of listeners) l(state, before, action);
      refresh();
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    onRender(fn) {
      render = fn;
      refresh();
    },
    refresh,
  };
}
