/**
 * The one door tests (and the curious) use into the running app: window.__arcpace. Read the state and the
 * last view model, dispatch actions, take over the playback clock, and read what each frame cost.
 */
import type { ViewModel } from './derive/viewModel.js';
import type { Doc } from './model/doc.js';
import type { AppState } from './model/session.js';
import type { Clock } from './platform/clock.js';
import type { FrameReport } from './render.js';
import type { Action } from './update/actions.js';

export interface TestHook {
  state(): AppState;
  dispatch(action: Action): void;
  /** The view model of the last render: every number and sentence on screen. */
  vm(): ViewModel | null;
  clock: Clock;
  /** Milliseconds of derive + draw per frame, and how the path was made (the last 600 frames). */
  frames: FrameReport[];
  /** The document the address's ?doc= holds now (null if none, or unreadable). */
  addressDoc(): Promise<Doc | null>;
}

declare global {
  interface Window { __arcpace?: TestHook }
}

export function installTestHook(hook: TestHook): void {
  window.__arcpace = hook;
}
