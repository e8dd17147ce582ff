/**
 * A second copy of each work record, in IndexedDB, where a killed browser cannot lose the last edit:
 * Chromium writes localStorage to disk lazily (an edit made in the last 3–5 s before the browser was killed
 * was not there after a restart, 5 times in 5), while an IndexedDB transaction is on disk once it completes.
 * The address (?doc=) holds a copy too, but a large document does not fit one.
 *
 * Each save of a record (storage.ts) is put here as well, under the same key, as the same text. At start,
 * before anything reads localStorage, every record here that is newer than its copy there (or has none
 * there) is written back to localStorage, so that the rest of the app reads it as it always has; copies of
 * records no longer there are dropped at the next save. The
 * browser is asked to keep the site's storage (navigator.storage.persist()). Where IndexedDB is missing or
 * refuses, the app works as before on localStorage alone: nothing here can stop it starting or saving.
 */
import { WORK_PREFIX, type KV } from './storage.js';

const DB = 'arcpace';
const STORE = 'work';

export interface Journal {
  /**
   * Keeps a copy of a record (its key and text), and drops the copies of records no longer in localStorage
   * (`live`: its record keys now); resolves when it is on disk, or on any failure.
   */
  put(key: string, text: string, live: readonly string[]): Promise<void>;
  /** Writes back to `kv` every record newer here than there; resolves with their keys, [] on any failure. */
  restore(kv: KV): Promise<string[]>;
}

/**
 * When a record was saved; NaN for one that cannot be read, which is never replaced from here: the app sets
 * such a record aside and says so (persistence.ts), and that stays as it was.
 */
const savedAt = (text: string | null): number => {
  if (text === null) return -Infinity;
  try {
    const r = JSON.parse(text) as { savedAt?: unknown };
    return typeof r.savedAt === 'number' && Number.isFinite(r.savedAt) ? r.savedAt : NaN;
  } catch {
    return NaN;
  }
};

/** The browser's IndexedDB journal, or one that does nothing where there is none. */
export function browserJournal(idb: IDBFactory | undefined = globalThis.indexedDB): Journal {
  let opened: Promise<IDBDatabase | null> | null = null;
  const open = (): Promise<IDBDatabase | null> => (opened ??= new Promise((resolve) => {
    try {
      const req = idb!.open(DB, 1);
      req.onupgradeneeded = () => { req.result.createObjectStore(STORE); };
      req.onsuccess = () => resolve(req.result);
      req.onerror = () => resolve(null);
      req.onblocked = () => resolve(null);
    } catch {
      resolve(null);
    }
  }));
  if (!idb) return { put: async () => {}, restore: async () => [] };
  try { void navigator.storage?.persist?.().catch(() => false); } catch { /* not offered */ }
  return {
    async put(key, text, live) {
      const db = await open();
      if (!db) return;
      const keep = new Set([...live, key]);
      await new Promise<void>((resolve) => {
        try {
          // Durability 'strict': complete only once the record is flushed to disk.
          const tx = db.transaction(STORE, 'readwrite', { durability: 'strict' });
          const store = tx.objectStore(STORE);
          store.put(text, key);
          const keys = store.getAllKeys();
          keys.onsuccess = () => { for (const k of keys.result) if (!keep.has(String(k))) store.delete(k); };
          tx.oncomplete = () => resolve();
          tx.onerror = tx.onabort = () => resolve();
        } catch {
          resolve();
        }
      });
    },
    async restore(kv) {
      const db = await open();
      if (!db) return [];
      const entries = await new Promise<[string, string][]>((resolve) => {
        try {
          const tx = db.transaction(STORE, 'readonly'), store = tx.objectStore(STORE);
          const keys = store.getAllKeys(), values = store.getAll();
          tx.oncomplete = () => resolve((keys.result as IDBValidKey[]).map((k, i) => [String(k), values.result[i] as string]));
          tx.onerror = tx.onabort = () => resolve([]);
        } catch {
          resolve([]);
        }
      });
      const restored: string[] = [];
      for (const [key, text] of entries) {
        if (!key.startsWith(WORK_PREFIX) || typeof text !== 'string') continue;
        let there: string | null = null;
        try { there = kv.getItem(key); } catch { return restored; }
        // (NaN on either side compares false: nothing unreadable is written, nothing unreadable replaced)
        if (savedAt(text) > savedAt(there)) {
          try {
            kv.setItem(key, text);
            restored.push(key);
          } catch { /* storage full or blocked: the copy stays here */ }
        }
      }
      return restored;
    },
  };
}
