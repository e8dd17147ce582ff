/**
 * Where this browser keeps the user's work, each tab under its own key:
 *   arcpace.work.v2.<tab>  { doc, savedAt, kept, url }   this tab's document (JSON text), when it was saved,
 *                          the documents a shared link displaced from this tab (kept for Undo, oldest first,
 *                          at most 10, the first never dropped), and the ?doc= value it last put in its address.
 * The tab's id lives in sessionStorage, which a reload keeps and a new tab does not. A new tab starts from the
 * most recently saved work of any tab; two tabs never overwrite each other's key, and a tab told (by a
 * `storage` event) that another saved different work offers it, never applies it by itself. A failed save
 * is reported to the caller, never swallowed.
 */
import { parseDocument, serialize, type Parsed } from '../model/parse.js';
import type { Doc } from '../model/doc.js';

/** The part of the Web Storage API used here (localStorage, or a stand-in in tests). */
export interface KV {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
  readonly length: number;
  key(index: number): string | null;
}

export const WORK_PREFIX = 'arcpace.work.v2.';
/** The single key the app used before work was kept per tab: read once, as a new tab's start. */
export const LEGACY_KEY = 'arcpace.document.v1';
/** Where a record that could not be read is moved, untouched. */
export const UNREADABLE_PREFIX = 'arcpace.unreadable.';
/** The most tab records kept; beyond it the oldest are dropped (their work is older than every other tab's). */
export const MAX_RECORDS = 12;
export const MAX_KEPT = 10;
/** The address values a record remembers as this tab's own. */
export const MAX_URLS = 8;

export interface WorkRecord {
  doc: string;
  savedAt: number;
  kept: string[];
  url: string | null;
  /**
   * The last few ?doc= values this tab put in its address. A reload may carry any of them, not only the
   * last: the browser can reload the address from before its latest update, a moment after an edit.
   */
  urls: string[];
  /** The document is a shared link's, opened and not edited since: replacing it loses nothing. */
  fromLink: boolean;
}

export type SaveResult = { ok: true } | { ok: false; error: string };

function readRecord(kv: KV, key: string): WorkRecord | null {
  let text: string | null = null;
  try { text = kv.getItem(key); } catch { return null; }
  if (!text) return null;
  try {
    const r = JSON.parse(text) as Partial<WorkRecord>;
    // Only the document is needed; a damaged time reads as "long ago" (the document inside is still the work).
    if (!r || typeof r !== 'object' || typeof r.doc !== 'string') return null;
    return {
      doc: r.doc, savedAt: typeof r.savedAt === 'number' && Number.isFinite(r.savedAt) ? r.savedAt : 0, kept: Array.isArray(r.kept) ? r.kept.filter((x): x is string => typeof x === 'string') : [],
      url: typeof r.url === 'string' ? r.url : null, fromLink: r.fromLink === true,
      urls: Array.isArray(r.urls) ? r.urls.filter((x): x is string => typeof x === 'string') : typeof r.url === 'string' ? [r.url] : [],
    };
  } catch {
    return null;
  }
}

function recordKeys(kv: KV): string[] {
  const keys: string[] = [];
  try {
    for (let i = 0; i < kv.length; i++) {
      const k = kv.key(i);
      if (k && k.startsWith(WORK_PREFIX)) keys.push(k);
    }
  } catch { /* storage blocked */ }
  return keys;
}

/** Why a write failed, in a sentence for the user. */
function reason(e: unknown): string {
  const name = e instanceof Error ? e.name : '';
  if (name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED') return 'this browser\'s storage for the page is full';
  if (name === 'SecurityError') return 'this browser does not let the page keep data (private mode or a blocked site)';
  return `the browser refused (${e instanceof Error ? e.message : String(e)})`;
}

export interface TabStorage {
  readonly tab: string;
  /** This tab's own record (a reload of the tab finds it), or null (none, or one whose outer JSON is damaged). */
  own(): WorkRecord | null;
  /** This tab's record as stored, unread (null when there is none): what is set aside when it cannot be read. */
  ownText(): string | null;
  /** The most recently saved record of any other tab, or the legacy document, as a new tab's start. */
  latest(): { doc: string; from: 'tab' | 'legacy' } | null;
  /** Saves this tab's document (keeping its kept list and url unless given). */
  save(doc: Doc, changes?: { kept?: string[]; url?: string | null; fromLink?: boolean }): SaveResult;
  /** Reads one document text, repairing what the rules allow (the changes are in `repaired`); never throws. */
  read(text: string): Parsed;
  /** read's document, or null when it cannot be read (a record that cannot be read is reported, never used). */
  parse(text: string): Doc | null;
  /** Whether a storage key is another tab's work record. */
  isOtherTab(key: string | null): boolean;
  /** This tab's record as the journal (journal.ts) keeps it: its key, its text, and every record key there is now. */
  journalEntry(): { key: string; text: string | null; live: string[] };
  /**
   * Copies this tab's record, unread, to a key of its own (arcpace.unreadable.…), so no save overwrites it,
   * and removes it from this tab's key unless `keep`. Returns the key it went to, or null.
   */
  setAside(keep?: boolean): string | null;
}

export function tabStorage(kv: KV, tab: string, now: () => number = Date.now): TabStorage {
  const key = WORK_PREFIX + tab;
  const prune = () => {
    const records = recordKeys(kv).filter((k) => k !== key).map((k) => ({ k, at: readRecord(kv, k)?.savedAt ?? 0 }));
    records.sort((a, b) => b.at - a.at);
    for (const r of records.slice(MAX_RECORDS - 1)) { try { kv.removeItem(r.k); } catch { /* ignore */ } }
  };
  return {
    tab,
    own: () => readRecord(kv, key),
    ownText() {
      try { return kv.getItem(key); } catch { return null; }
    },
    latest() {
      let best: WorkRecord | null = null;
      for (const k of recordKeys(kv)) {
        if (k === key) continue;
        const r = readRecord(kv, k);
        if (r && (!best || r.savedAt > best.savedAt)) best = r;
      }
      if (best) return { doc: best.doc, from: 'tab' };
      let legacy: string | null = null;
      try { legacy = kv.getItem(LEGACY_KEY); } catch { /* blocked */ }
      return legacy ? { doc: legacy, from: 'legacy' } : null;
    },
    save(doc, changes = {}) {
      const before = readRecord(kv, key);
      const kept = capKept(changes.kept ?? before?.kept ?? []);
      const text = serialize(doc);
      const url = changes.url !== undefined ? changes.url : before?.url ?? null;
      const urls = [...(before?.urls ?? []).filter((u) => u !== url), ...(url ? [url] : [])].slice(-MAX_URLS);
      const record: WorkRecord = {
        doc: text, savedAt: now(), kept, url, urls,
        // Still a link's document only while it is unchanged.
        fromLink: changes.fromLink ?? (!!before?.fromLink && before.doc === text),
      };
      try {
        kv.setItem(key, JSON.stringify(record));
      } catch (e) {
        return { ok: false, error: `Your work could not be saved in this browser: ${reason(e)}. It is safe while this tab stays open; use Export JSON to keep a copy. The app tries again at your next change.` };
      }
      prune();
      return { ok: true };
    },
    read: (text) => parseDocument(text, { repair: true }),
    parse(text) {
      const p = parseDocument(text, { repair: true });
      return p.ok ? p.doc : null;
    },
    isOtherTab: (k) => !!k && k.startsWith(WORK_PREFIX) && k !== key,
    journalEntry() {
      let text: string | null = null;
      try { text = kv.getItem(key); } catch { /* blocked */ }
      return { key, text, live: recordKeys(kv) };
    },
    setAside(keep = false) {
      try {
        const text = kv.getItem(key);
        if (text === null) return null;
        const to = `${UNREADABLE_PREFIX}${tab}.${now()}`;
        kv.setItem(to, text);
        if (!keep) kv.removeItem(key);
        return to;
      } catch { return null; /* it stays where it is; the next save may fail or overwrite, and says so if it fails */ }
    },
  };
}

/** At most MAX_KEPT documents; the first (usually the user's own work from before any link) is never dropped. */
export function capKept(list: string[]): string[] {
  return list.length > MAX_KEPT ? [list[0]!, ...list.slice(-(MAX_KEPT - 1))] : list;
}

/** The browser's localStorage, or a KV that refuses everything where the browser blocks it. */
export function browserStorage(): KV {
  try {
    const s = window.localStorage;
    s.getItem(LEGACY_KEY);
    return s;
  } catch (e) {
    const refuse = () => { throw e; };
    return { getItem: () => null, setItem: refuse, removeItem: () => {}, length: 0, key: () => null };
  }
}

/** This tab's id: kept in sessionStorage (a reload keeps it, a new tab gets a new one). */
export function tabId(): string {
  const fresh = () => `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;
  try {
    const known = sessionStorage.getItem('arcpace.tab');
    if (known) return known;
    const id = fresh();
    sessionStorage.setItem('arcpace.tab', id);
    return id;
  } catch {
    return fresh();
  }
}
