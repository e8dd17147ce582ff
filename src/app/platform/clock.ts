/**
 * Playback time: while the state says playing, each animation frame dispatches a tick of the time since the
 * last one. A test (or a teacher's screenshot script) can take the clock over through the test hook:
 * `manual(true)` stops the real ticks, `advance(seconds)` plays exactly that much.
 */
import type { Store } from '../store.js';

export interface Clock {
  manual(on: boolean): void;
  advance(seconds: number): void;
}

/** `duration` says how long a playback is now (the profile may make it depend on the curve). */
export function startClock(store: Store, duration: () => number): Clock {
  const state = { manual: false, running: false, last: 0 };
  const frame = (now: number) => {
    if (!store.getState().session.playing) { state.running = false; return; }
    const dt = state.last ? (now - state.last) / 1000 : 0;
    state.last = now;
    if (!state.manual && dt > 0) store.dispatch({ type: 'tick', dt: Math.min(dt, 0.1), duration: duration() });
    requestAnimationFrame(frame);
  };
  const run = () => {
    if (state.running || !store.getState().session.playing) return;
    state.running = true;
    state.last = 0;
    requestAnimationFrame(frame);
  };
  store.subscribe(run);
  run();
  return {
    manual(on) { state.manual = on; state.last = 0; },
    advance(seconds) {
      for (let left = seconds; left > 1e-12; left -= 1 / 60) store.dispatch({ type: 'tick', dt: Math.min(left, 1 / 60), duration: duration() });
    },
  };
}

/** A confirmation (an ok message) fades after 4 s; an error or an offer stays until dealt with. */
export function fadeMessages(store: Store, ms = 4000): void {
  const seen = { id: 0, timer: 0 };
  store.subscribe((state) => {
    const m = state.session.message;
    if (!m || m.id === seen.id) return;
    seen.id = m.id;
    window.clearTimeout(seen.timer);
    if (m.tone === 'ok' && !m.offer) seen.timer = window.setTimeout(() => store.dispatch({ type: 'dismissMessage', id: m.id }), ms);
  });
}
