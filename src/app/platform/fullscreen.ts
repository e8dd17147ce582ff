/**
 * Presenter mode's full screen: asked for when presenter mode turns on, left when it turns off; leaving full
 * screen with the browser's own key (Escape) turns presenter mode off too. Where the browser refuses full
 * screen (an iframe, a headless test), presenter mode still scales the page. The mode itself survives a reload
 * of the tab (the browser always leaves full screen then).
 */
import type { Store } from '../store.js';

const KEY = 'arcpace.presenter';

/** Whether this tab was in presenter mode before a reload (kept in sessionStorage, per tab). */
export function wasPresenting(): boolean {
  try { return sessionStorage.getItem(KEY) === '1'; } catch { return false; }
}

export function followFullscreen(store: Store): void {
  const state = { entered: false };
  store.subscribe((s, before) => {
    if (s.session.presenter === before.session.presenter) return;
    try { sessionStorage.setItem(KEY, s.session.presenter ? '1' : '0'); } catch { /* not kept: no harm */ }
    const el = document.documentElement;
    if (s.session.presenter && !document.fullscreenElement && el.requestFullscreen) {
      el.requestFullscreen().then(() => { state.entered = true; }, () => { state.entered = false; });
    } else if (!s.session.presenter && document.fullscreenElement && state.entered) {
      state.entered = false;
      void document.exitFullscreen().catch(() => {});
    }
  });
  document.addEventListener('fullscreenchange', () => {
    if (!document.fullscreenElement && state.entered) {
      state.entered = false;
      if (store.getState().session.presenter) store.dispatch({ type: 'presenter', on: false });
    }
  });
}
