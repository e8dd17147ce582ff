/**
 * Nothing the user made is lost: the start state from this tab's storage or a shared link (keeping this
 * tab's work one Undo away when a link replaces it), a save after every committed change (a failure is said
 * at once and retried at the next change), the address kept up to date, and other tabs' saves offered,
 * never applied by themselves.
 */
import { withFittedView } from '../model/curve.js';
import type { Doc } from '../model/doc.js';
import { decodeFromUrl, encodeForUrl, serialize } from '../model/parse.js';
import { PRESETS } from '../model/presets.js';
import { initialState, type AppState } from '../model/session.js';
import type { Store } from '../store.js';
import type { Action } from '../update/actions.js';
import { showDocInAddress, URL_DOC_LIMIT } from './address.js';
import type { Journal } from './journal.js';
import { capKept, WORK_PREFIX, type TabStorage, type WorkRecord } from './storage.js';

export const defaultDoc = (): Doc => withFittedView(PRESETS.lectureExact.make());

export interface Start {
  state: AppState;
  /** Messages to say at start, in order. */
  messages: Action[];
}

/** The documents a list of kept texts holds that can be read and differ from `current`, oldest first. */
function keptDocs(storage: TabStorage, kept: readonly string[], current: Doc): Doc[] {
  const now = serialize(current);
  return kept.filter((t) => t !== now).map((t) => storage.parse(t)).filter((d): d is Doc => d !== null);
}

/**
 * `reload`: the page was reloaded, so its address is one this tab put there. Otherwise (a link opened, an
 * address typed, Back or Forward) the ?doc= is a link, even when it equals an earlier address of this tab's:
 * its document opens, and this tab's work, if it differs, is kept in Undo.
 */
export async function startState(storage: TabStorage, param: string | null, reload = false): Promise<Start> {
  const { own, ownDoc, messages, record } = readOwn(storage);
  const done = (state: AppState): Start => ({ state: record ? withRecord(state, record) : state, messages });
  const fallback = (): Doc => {
    if (ownDoc) return ownDoc;
    const latest = own || record ? null : storage.latest();
    return (latest && storage.parse(latest.doc)) ?? defaultDoc();
  };

  // A reload of an address this tab put there: the saved work is as new or newer (the browser may reload the
  // address from before its last update, a moment after an edit).
  if (reload && param && own && own.urls.includes(param) && ownDoc) {
    return done(initialState(withFittedView(ownDoc), keptDocs(storage, own.kept, ownDoc)));
  }
  if (param) {
    const parsed = await decodeFromUrl(param, { repair: true });
    if (!parsed.ok) {
      const doc = withFittedView(fallback());
      messages.push({ type: 'message', tone: 'error', text: `The link's document could not be opened: ${parsed.error} ${ownDoc ? 'This tab\'s work is open instead.' : 'The lecture example is open instead.'}` });
      return done(initialState(doc, own && ownDoc ? keptDocs(storage, own.kept, doc) : []));
    }
    const doc = withFittedView(parsed.doc);
    // This tab's own work, if the link replaces it (and it is not just an earlier link, unedited), is kept
    // aside in storage and in Undo, after reloads too.
    let kept = own?.kept ?? [];
    const same = !!ownDoc && serialize(withFittedView(ownDoc)) === serialize(doc);
    const displaced = !!own && !!ownDoc && !own.fromLink && !same;
    if (displaced) kept = capKept([...kept.filter((t) => t !== own.doc), own.doc]);
    // A link to this tab's own document (its address, opened again) leaves it this tab's work.
    const saved = storage.save(doc, { kept, url: param, fromLink: same ? own!.fromLink : true });
    // Said until dismissed (not a confirmation that fades): it tells where the user's own work went.
    if (displaced) messages.push({ type: 'message', tone: 'info', text: 'Opened the document in the link. Undo brings back the work this tab had (after a reload too).' });
    if (!saved.ok) messages.push({ type: 'saveFailed', error: saved.error });
    if (parsed.note) messages.push({ type: 'message', tone: 'info', text: `The link's document was opened. ${parsed.note}` });
    return done(initialState(doc, keptDocs(storage, kept, doc)));
  }
  const doc = withFittedView(fallback());
  return done(initialState(doc, own && ownDoc ? keptDocs(storage, own.kept, doc) : []));
}

const withRecord = (state: AppState, record: { name: string; text: string }): AppState => ({
  ...state, session: { ...state.session, persistence: { ...state.session.persistence, record } },
});

/** The document text inside a record whose outer JSON is damaged, when its "doc" string can still be found. */
export function docInside(raw: string): string | null {
  const m = /"doc"\s*:\s*("(?:[^"\\]|\\.)*")/.exec(raw);
  if (!m) return null;
  try {
    const text: unknown = JSON.parse(m[1]!);
    return typeof text === 'string' ? text : null;
  } catch {
    return null;
  }
}

/**
 * This tab's own record, read: its document (repaired where the rules allow, and said), or, where it cannot be
 * read at all, set aside under a key of its own and offered for download. Nothing is dropped without a word.
 */
function readOwn(storage: TabStorage): { own: WorkRecord | null; ownDoc: Doc | null; messages: Action[]; record: { name: string; text: string } | null } {
  const raw = storage.ownText();
  const own = storage.own();
  const messages: Action[] = [];
  if (raw === null) return { own: null, ownDoc: null, messages, record: null };
  const record = { name: `arcpace-saved-work-${new Date().toISOString().slice(0, 10)}.txt`, text: raw };
  if (!own) {
    // The record itself is damaged (its outer JSON): the document may still be found inside it.
    const inner = docInside(raw);
    const parsed = inner === null ? null : storage.read(inner);
    storage.setAside();
    if (parsed?.ok) {
      messages.push({ type: 'message', tone: 'info', offer: 'downloadRecord', text: `This tab's saved record was damaged, but the document inside it could be read, and it is open.${parsed.repaired ? ` ${parsed.note}` : ''} The damaged record is kept in this browser's storage; Download it to keep a copy.` });
      return { own: null, ownDoc: parsed.doc, messages, record };
    }
    messages.push({ type: 'message', tone: 'error', offer: 'downloadRecord', text: 'This tab\'s saved work could not be read: its record is damaged. It is kept in this browser\'s storage untouched, and you can Download it; starting from the lecture example.' });
    return { own: null, ownDoc: null, messages, record };
  }
  const parsed = storage.read(own.doc);
  if (!parsed.ok) {
    storage.setAside();
    messages.push({ type: 'message', tone: 'error', offer: 'downloadRecord', text: `This tab's saved work could not be read (it may come from a newer version of arcpace): ${parsed.error} It is kept in this browser's storage untouched, and you can Download it; starting from the lecture example.` });
    return { own: null, ownDoc: null, messages, record };
  }
  if (parsed.repaired) {
    // Opened repaired; the record as it was stays in storage too (the next save replaces this tab's copy).
    storage.setAside(true);
    messages.push({ type: 'message', tone: 'info', offer: 'downloadRecord', text: `This tab's saved work is open, repaired where it broke the app's rules: ${parsed.note} The record as it was is kept in this browser's storage; Download it to keep a copy.` });
    return { own, ownDoc: parsed.doc, messages, record };
  }
  return { own, ownDoc: parsed.doc, messages, record: null };
}

/**
 * Saves every committed document of the user's own (not a lesson step's, not a drag's moves), updates the
 * address a moment later (browsers limit how often it may change), and watches other tabs' saves.
 */
export function persist(store: Store, storage: TabStorage, events: Pick<Window, 'addEventListener'> = window, journal?: Journal): void {
  // Each record saved is copied to the journal too (journal.ts), where a killed browser keeps it.
  const copy = () => {
    if (!journal) return;
    const { key, text, live } = storage.journalEntry();
    if (text !== null) void journal.put(key, text, live);
  };
  let savedDoc: Doc = store.getState().doc;
  let timer = 0;
  let pending: Doc | null = null;
  /** The document the address holds now, if any (a reload would open it). */
  let addressDoc: Doc | null = docInAddressAtStart(store);
  const updateAddress = async (doc: Doc) => {
    const encoded = await encodeForUrl(doc);
    // A newer edit has come in since: its own update will run.
    if (pending !== doc) return;
    const inAddress = showDocInAddress(encoded);
    addressDoc = inAddress ? doc : null;
    const r = storage.save(doc, { url: inAddress });
    if (!r.ok) store.dispatch({ type: 'saveFailed', error: r.error });
    else copy();
  };
  // The address is brought up to date at start too: after a reload straight after an edit it still holds the
  // copy from before the edit.
  pending = savedDoc;
  // The address is a convenience: a browser that refuses to change it (a sandboxed frame) loses nothing.
  const update = (doc: Doc) => updateAddress(doc).catch(() => {});
  void update(savedDoc);
  store.subscribe((state) => {
    if (state.lesson || state.gesture || state.doc === savedDoc) return;
    savedDoc = state.doc;
    const r = storage.save(state.doc);
    if (r.ok) copy();
    store.dispatch(r.ok ? { type: 'saved' } : { type: 'saveFailed', error: r.error });
    pending = state.doc;
    window.clearTimeout(timer);
    timer = window.setTimeout(() => { void update(state.doc); }, 150);
  });
  // Another tab saved its work: offer it when it differs from this tab's, never take it by itself.
  events.addEventListener('storage', (e: StorageEvent) => {
    if (!e.key || !e.key.startsWith(WORK_PREFIX) || !storage.isOtherTab(e.key) || !e.newValue) return;
    let text: string | null = null;
    try { text = (JSON.parse(e.newValue) as { doc?: unknown }).doc as string; } catch { return; }
    if (typeof text !== 'string' || text === serialize(store.getState().doc)) return;
    const doc = storage.parse(text);
    if (doc) store.dispatch({ type: 'otherTabSaved', doc });
  });
  // Work that could not be saved and is not in the address is lost with the tab: the browser asks first.
  events.addEventListener('beforeunload', (e: Event) => {
    const s = store.getState();
    if (s.session.persistence.saveError !== null && addressDoc !== s.doc) e.preventDefault();
  });
}

/** At start the address holds the document only if it came from there. */
function docInAddressAtStart(store: Store): Doc | null {
  return new URLSearchParams(location.search).get('doc') ? store.getState().doc : null;
}

export { URL_DOC_LIMIT };
