// Nothing the user made is lost: each tab's work under its own key (two tabs never overwrite each other),
// a failed save reported (never swallowed) and retried, a shared link keeping this tab's work one Undo away,
// and another tab's work offered, never applied by itself.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { withFittedView } from '../../../src/app/model/curve.js';
import type { Doc } from '../../../src/app/model/doc.js';
import { encodeForUrl, serialize } from '../../../src/app/model/parse.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { defaultDoc, persist, startState } from '../../../src/app/platform/persistence.js';
import { LEGACY_KEY, MAX_KEPT, MAX_RECORDS, UNREADABLE_PREFIX, WORK_PREFIX, capKept, tabStorage, type KV } from '../../../src/app/platform/storage.js';
import { createStore } from '../../../src/app/store.js';
import { reduce } from '../../../src/app/update/reduce.js';

/** An in-memory localStorage; `full` makes every write throw the browser's quota error. */
function memoryKV(): KV & { full: boolean; map: Map<string, string> } {
  const map = new Map<string, string>();
  const kv = {
    full: false,
    map,
    getItem: (k: string) => map.get(k) ?? null,
    setItem: (k: string, v: string) => {
      if (kv.full) throw Object.assign(new Error('The quota has been exceeded.'), { name: 'QuotaExceededError' });
      map.set(k, v);
    },
    removeItem: (k: string) => { map.delete(k); },
    get length() { return map.size; },
    key: (i: number) => [...map.keys()][i] ?? null,
  };
  return kv;
}

const lecture = (): Doc => withFittedView(PRESETS.lecture.make());
const cos = (): Doc => withFittedView(PRESETS.cos.make());
const edited = (d: Doc, y: number): Doc => ({ ...d, keyframes: d.keyframes.map((k, i) => (i === 0 ? [k[0], y] : k)) });

describe('tab storage', () => {
  it('keeps each tab\'s work under its own key: editing in B never replaces A\'s', () => {
    const kv = memoryKV();
    const a = tabStorage(kv, 'A'), b = tabStorage(kv, 'B');
    expect(a.save(edited(lecture(), 2)).ok).toBe(true);
    expect(b.save(edited(lecture(), 3)).ok).toBe(true);
    // Tab A reloads: its own work, not B's (under one shared key, the last writer used to win).
    expect(a.parse(a.own()!.doc)!.keyframes[0]).toEqual([1, 2]);
    expect(b.parse(b.own()!.doc)!.keyframes[0]).toEqual([1, 3]);
    expect(a.isOtherTab(`${WORK_PREFIX}B`)).toBe(true);
    expect(a.isOtherTab(`${WORK_PREFIX}A`)).toBe(false);
  });

  it('reports a full storage instead of swallowing it', () => {
    const kv = memoryKV();
    kv.full = true;
    const r = tabStorage(kv, 'A').save(lecture());
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/could not be saved in this browser: this browser's storage for the page is full.*Export JSON/);
  });

  it('a new tab starts from the newest work of any tab, or the single key of earlier versions', () => {
    const kv = memoryKV();
    expect(tabStorage(kv, 'new').latest()).toBe(null);
    kv.map.set(LEGACY_KEY, serialize(cos()));
    expect(tabStorage(kv, 'new').latest()).toEqual({ doc: serialize(cos()), from: 'legacy' });
    const clock = { t: 1 };
    tabStorage(kv, 'A', () => clock.t++).save(edited(lecture(), 5));
    tabStorage(kv, 'B', () => clock.t++).save(edited(lecture(), 6));
    const latest = tabStorage(kv, 'new').latest()!;
    expect(latest.from).toBe('tab');
    expect(JSON.parse(latest.doc).keyframes[0]).toEqual([1, 6]);
  });

  it('keeps at most MAX_RECORDS tabs (the oldest go), and at most MAX_KEPT displaced documents, never the first', () => {
    const kv = memoryKV();
    for (let i = 0; i < MAX_RECORDS + 5; i++) tabStorage(kv, `t${i}`, () => i).save(lecture());
    const keys = [...kv.map.keys()].filter((k) => k.startsWith(WORK_PREFIX));
    expect(keys).toHaveLength(MAX_RECORDS);
    expect(keys).toContain(`${WORK_PREFIX}t${MAX_RECORDS + 4}`);
    expect(keys).not.toContain(`${WORK_PREFIX}t0`);
    const list = Array.from({ length: 15 }, (_, i) => `d${i}`);
    expect(capKept(list)).toHaveLength(MAX_KEPT);
    expect(capKept(list)[0]).toBe('d0');
    expect(capKept(list).at(-1)).toBe('d14');
  });
});

describe('the start state', () => {
  it('a fresh browser opens the lecture example with the exact method', async () => {
    const s = await startState(tabStorage(memoryKV(), 'A'), null);
    expect(s.state.doc).toEqual(defaultDoc());
    expect(s.state.doc.method).toBe('exact');
    expect(s.messages).toEqual([]);
  });

  it('a reload opens this tab\'s own work, with the work links displaced one Undo away', async () => {
    const kv = memoryKV();
    const a = tabStorage(kv, 'A');
    a.save(edited(lecture(), 2), { kept: [serialize(edited(lecture(), 7))] });
    const s = await startState(a, null);
    expect(s.state.doc.keyframes[0]).toEqual([1, 2]);
    expect(s.state.past.map((d) => d.keyframes[0])).toEqual([[1, 7]]);
  });

  it('a shared link opens its document and keeps this tab\'s work aside, in storage and in Undo', async () => {
    const kv = memoryKV();
    const a = tabStorage(kv, 'A');
    const mine = edited(lecture(), 2);
    a.save(mine);
    const link = await encodeForUrl(cos());
    const s = await startState(a, link);
    expect(s.state.doc.curve.type).toBe('graph');
    expect(s.state.past).toHaveLength(1);
    expect(s.state.past[0]!.keyframes[0]).toEqual([1, 2]);
    expect(s.messages[0]).toMatchObject({ type: 'message', text: expect.stringMatching(/Undo brings back the work this tab had/) });
    // After an edit and a reload (the address holds the edited copy, noted as this tab's own): still one Undo away.
    const editedLink = await encodeForUrl(edited(cos(), 0.5));
    a.save(edited(s.state.doc, 0.5), { url: editedLink });
    const again = await startState(a, editedLink, true);
    expect(again.state.doc.keyframes[0]![1]).toBe(0.5);
    expect(again.state.past[0]!.keyframes[0]).toEqual([1, 2]);
    // The browser may reload the address from before its last update: an earlier copy of this tab's is its own too.
    const newer = await encodeForUrl(edited(cos(), 0.25));
    a.save(edited(s.state.doc, 0.25), { url: newer });
    const early = await startState(a, editedLink, true);
    expect(early.state.doc.keyframes[0]![1]).toBe(0.25);
    expect(early.messages).toEqual([]);
  });

  it('a link equal to an earlier address of this tab, opened (not reloaded), opens its document and keeps the newer work in Undo', async () => {
    const a = tabStorage(memoryKV(), 'A');
    const older = await encodeForUrl(cos());
    a.save(cos(), { url: older });
    a.save(edited(cos(), 0.25), { url: await encodeForUrl(edited(cos(), 0.25)) });
    const s = await startState(a, older);
    expect(s.state.doc.keyframes[0]![1]).toBe(cos().keyframes[0]![1]);
    expect(s.state.past.map((d) => d.keyframes[0]![1])).toEqual([0.25]);
    expect(s.messages[0]).toMatchObject({ text: expect.stringMatching(/Undo brings back the work this tab had/) });
    // Reloaded, the same address is this tab's own: the newer work stays open.
    a.save(edited(cos(), 0.25), { url: await encodeForUrl(edited(cos(), 0.25)), kept: [] });
    expect((await startState(a, older, true)).state.doc.keyframes[0]![1]).toBe(0.25);
  });

  it('opening this tab\'s own address again leaves its work its own: a later link still keeps it in Undo', async () => {
    const a = tabStorage(memoryKV(), 'A');
    const mine = edited(lecture(), 2);
    const address = await encodeForUrl(mine);
    a.save(mine, { url: address });
    const same = await startState(a, address);
    expect(same.messages).toEqual([]);
    expect(same.state.doc.keyframes[0]).toEqual([1, 2]);
    const other = await startState(a, await encodeForUrl(cos()));
    expect(other.state.past.map((d) => d.keyframes[0])).toEqual([[1, 2]]);
  });

  it('an unedited earlier link is not kept as work when another link replaces it', async () => {
    const a = tabStorage(memoryKV(), 'A');
    const first = await startState(a, await encodeForUrl(cos()));
    expect(first.state.past).toHaveLength(0);
    const second = await startState(a, await encodeForUrl(lecture()));
    expect(second.state.past).toHaveLength(0);
  });

  it('a damaged link or an unreadable record is said, and nothing is overwritten', async () => {
    const kv = memoryKV();
    const a = tabStorage(kv, 'A');
    a.save(edited(lecture(), 2));
    const s = await startState(a, 'z.garbage!!');
    expect(s.state.doc.keyframes[0]).toEqual([1, 2]);
    expect(s.messages[0]).toMatchObject({ tone: 'error', text: expect.stringMatching(/^The link's document could not be opened/) });
    kv.map.set(`${WORK_PREFIX}A`, JSON.stringify({ doc: '{"version":99}', savedAt: 1, kept: [] }));
    const t = await startState(a, null);
    expect(t.messages[0]).toMatchObject({ tone: 'error', offer: 'downloadRecord', text: expect.stringMatching(/could not be read.*kept in this browser's storage untouched/) });
    expect(t.state.session.persistence.record?.text).toBe(JSON.stringify({ doc: '{"version":99}', savedAt: 1, kept: [] }));
    // Set aside under a key of its own, so the next save cannot overwrite it.
    const aside = [...kv.map.keys()].find((k) => k.startsWith(UNREADABLE_PREFIX))!;
    expect(JSON.parse(kv.map.get(aside)!).doc).toBe('{"version":99}');
    expect(kv.map.has(`${WORK_PREFIX}A`)).toBe(false);
  });
});

describe('a stored record that breaks the rules, or is damaged, is repaired or kept: never dropped in silence', () => {
  const store = (kv: ReturnType<typeof memoryKV>, doc: unknown, extra: Record<string, unknown> = {}) =>
    kv.map.set(`${WORK_PREFIX}A`, JSON.stringify({ doc: JSON.stringify(doc), savedAt: 5, kept: [], ...extra }));

  it('a view past the range opens repaired, the message says what changed and offers the record as it was', async () => {
    const kv = memoryKV();
    const doc = { ...edited(lecture(), 0.5), view: { xmin: -4065589, xmax: -4065588, ymin: 0, ymax: 1 } };
    store(kv, doc);
    const before = kv.map.get(`${WORK_PREFIX}A`)!;
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.state.doc.keyframes[0]).toEqual([1, 0.5]);
    expect(s.messages[0]).toMatchObject({ tone: 'info', offer: 'downloadRecord', text: expect.stringMatching(/repaired.*view reached -4065589, past the ±4000000/) });
    // The view opens fitted to the curve, and the record as it was is kept aside and offered for download.
    expect(s.state.doc.view.xmin).toBeGreaterThan(0);
    expect(s.state.session.persistence.record?.text).toBe(before);
    expect([...kv.map.entries()].find(([k]) => k.startsWith(UNREADABLE_PREFIX))?.[1]).toBe(before);
  });

  it('keyframe times past 1 or out of order open sorted within 0 to 1, and it is said', async () => {
    const kv = memoryKV();
    const d = lecture();
    store(kv, { ...d, profile: { ...d.profile, kind: 'keyframeTiming', times: [0, 0.3, 0.2, 1.0004992, 1] } });
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.state.doc.profile.times).toEqual([0, 0.2, 0.3, 1, 1]);
    expect(s.state.doc.profile.kind).toBe('keyframeTiming');
    expect(s.messages[0]!).toMatchObject({ text: expect.stringMatching(/3 keyframe times were out of order or outside 0 to 1/) });
  });

  it('more keyframes than the limit, coordinates past it and a table too large are cut to the limits and said', async () => {
    const kv = memoryKV();
    const d = lecture();
    const keys = Array.from({ length: 2100 }, (_, i) => [i, i === 3 ? 2e6 : Math.sin(i)]);
    store(kv, { ...d, keyframes: keys, tangents: keys.map(() => [1, 0]), samplesPerSegment: 300 });
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.state.doc.keyframes).toHaveLength(2000);
    expect(s.state.doc.keyframes[3]).toEqual([3, 1e6]);
    expect(s.state.doc.samplesPerSegment).toBe(99);
    const text = (s.messages[0] as { text: string }).text;
    expect(text).toMatch(/2100 keyframes.*first 2000 were kept/);
    expect(text).toMatch(/1 keyframe past ±1000000 was moved/);
    expect(text).toMatch(/Samples per segment went from 300 to 99/);
  });

  it('a value of the wrong kind is not guessed at: the record is set aside, said, and offered for download', async () => {
    const kv = memoryKV();
    store(kv, { ...lecture(), method: 'newton' });
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.messages[0]).toMatchObject({ tone: 'error', offer: 'downloadRecord', text: expect.stringMatching(/could not be read.*The method .*newton/) });
    expect(kv.map.has(`${WORK_PREFIX}A`)).toBe(false);
  });

  it('a damaged record whose document can still be found inside opens it, and says so', async () => {
    const kv = memoryKV();
    const doc = serialize(edited(lecture(), 3));
    kv.map.set(`${WORK_PREFIX}A`, `{"doc":${JSON.stringify(doc)},"savedAt":17` /* cut short */);
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.state.doc.keyframes[0]).toEqual([1, 3]);
    expect(s.messages[0]).toMatchObject({ tone: 'info', offer: 'downloadRecord', text: expect.stringMatching(/record was damaged, but the document inside it could be read/) });
    expect([...kv.map.keys()].some((k) => k.startsWith(UNREADABLE_PREFIX))).toBe(true);
  });

  it('a damaged record with nothing to find is set aside and said (before, the lecture example opened with no word)', async () => {
    const kv = memoryKV();
    tabStorage(kv, 'B').save(edited(lecture(), 9));
    kv.map.set(`${WORK_PREFIX}A`, '{"doc": tr');
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.messages[0]).toMatchObject({ tone: 'error', offer: 'downloadRecord', text: expect.stringMatching(/its record is damaged/) });
    expect(s.state.session.persistence.record?.text).toBe('{"doc": tr');
    expect([...kv.map.values()]).toContain('{"doc": tr');
    // Not another tab's work in its place: this tab had work of its own.
    expect(s.state.doc.keyframes[0]).toEqual([1, 1]);
  });

  it('a record whose saved time alone is bad opens its document without a word', async () => {
    const kv = memoryKV();
    store(kv, edited(lecture(), 4), { savedAt: 'yesterday' });
    const s = await startState(tabStorage(kv, 'A'), null);
    expect(s.state.doc.keyframes[0]).toEqual([1, 4]);
    expect(s.messages).toEqual([]);
  });
});

describe('persistence while the app runs', () => {
  const listeners = new Map<string, ((e: unknown) => void)[]>();
  const fakeWindow = { addEventListener: (type: string, fn: (e: unknown) => void) => listeners.set(type, [...(listeners.get(type) ?? []), fn]) };
  afterEach(() => { listeners.clear(); vi.unstubAllGlobals(); vi.useRealTimers(); });

  function app(kv: ReturnType<typeof memoryKV>, tab = 'A') {
    vi.useFakeTimers();
    vi.stubGlobal('window', { setTimeout, clearTimeout });
    vi.stubGlobal('location', { search: '', href: 'http://localhost/' });
    vi.stubGlobal('history', { state: null, replaceState: () => {} });
    const store = createStore(initialStateOf(), reduce, () => {});
    const storage = tabStorage(kv, tab);
    persist(store, storage, fakeWindow as unknown as Window);
    return { store, storage };
  }
  const initialStateOf = () => ({ ...withStart() });
  const withStart = () => ({ doc: lecture(), past: [], future: [], gesture: null, lesson: null, session: { ...baseSession() } });
  const baseSession = () => ({ time: 0, playing: false, selected: null, lens: { on: false, eps: 1e-3 }, message: null, seq: 1, persistence: { saveError: null, otherTab: null, record: null }, presenter: false, picked: null, hover: null, lanes: null });

  it('saves each committed edit, says at once when a save fails, and retries at the next edit', () => {
    const kv = memoryKV();
    const { store, storage } = app(kv);
    store.dispatch({ type: 'method', value: 'lerp' });
    expect(storage.parse(storage.own()!.doc)!.method).toBe('lerp');
    kv.full = true;
    store.dispatch({ type: 'method', value: 'exact' });
    expect(store.getState().session.persistence.saveError).toMatch(/storage for the page is full/);
    // The work is still in memory (and Undo works); the next save, with room again, clears the warning.
    expect(store.getState().doc.method).toBe('exact');
    kv.full = false;
    store.dispatch({ type: 'loop', value: false });
    expect(store.getState().session.persistence.saveError).toBe(null);
    expect(storage.parse(storage.own()!.doc)!.loop).toBe(false);
  });

  it('saves a drag once, when it ends, and never a lesson step\'s document', () => {
    const kv = memoryKV();
    const { store, storage } = app(kv);
    store.dispatch({ type: 'dragBegin', target: 'key 1' });
    store.dispatch({ type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: [3, 2] } });
    expect(storage.own()).toBe(null);
    store.dispatch({ type: 'dragCommit' });
    expect(storage.parse(storage.own()!.doc)!.keyframes[1]).toEqual([3, 2]);
    store.dispatch({ type: 'openStep', step: 1, doc: cos() });
    store.dispatch({ type: 'method', value: 'lerp' });
    expect(storage.parse(storage.own()!.doc)!.curve.type).toBe('catmullRom');
  });

  it('another tab\'s save is offered, never applied, and not offered when it holds the same work', () => {
    const kv = memoryKV();
    const { store } = app(kv, 'A');
    const fire = (key: string, doc: Doc) => listeners.get('storage')!.forEach((fn) => fn({ key, newValue: JSON.stringify({ doc: serialize(doc), savedAt: 2, kept: [] }) }));
    fire(`${WORK_PREFIX}B`, cos());
    expect(store.getState().doc.curve.type).toBe('catmullRom');
    expect(store.getState().session.message).toMatchObject({ offer: 'takeOtherTab' });
    store.dispatch({ type: 'dismissMessage' });
    fire(`${WORK_PREFIX}B`, store.getState().doc);
    expect(store.getState().session.message).toBe(null);
    fire(`${WORK_PREFIX}A`, cos());
    expect(store.getState().session.message).toBe(null);
  });
});
