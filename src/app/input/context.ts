/** What every input needs: the store to dispatch to and read from, and the derived data of a document. */
import type { DeriveFn } from '../derive/derive.js';
import type { Store } from '../store.js';

export interface AppContext {
  store: Store;
  derive: DeriveFn;
}

export const byId = <T extends HTMLElement = HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`The page has no element #${id}`);
  return el as T;
};
