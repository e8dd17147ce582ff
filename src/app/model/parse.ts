/**
 * The single gate every document passes through (an imported file, a shared link, this browser's storage):
 * checked field by field and refused with a sentence a teacher can act on, or repaired where the repair
 * loses nothing (a view box too small to draw is widened). Nothing from a document is ever inserted as HTML.
 *
 * Share links carry a compact form: what can be derived is left out (default tangents and keyframe times,
 * a preset's or a graph's unchanged keyframes), then the JSON is deflated (the browser's own
 * CompressionStream, no dependency) and base64url-encoded behind a "z." prefix. Links from before, plain
 * base64url JSON, still open.
 */
import {
  CURVE_TYPES, ENDS, GRAPH_FNS, LIMITS, METHODS, OLD_PROFILE_KINDS, PHYSICAL_DEFAULTS, PROFILE_KINDS, defaultTangents, evenTimes,
  graphKeyframes, maxSamplesPerSegment, sanitizeView, timeCount, VIEW_LIMIT, type Doc, type Point,
} from './doc.js';
import { PRESETS, PRESET_NAMES } from './presets.js';

/** `repaired`: what was changed to bring the document within the rules (only when asked to repair). */
export type Parsed = { ok: true; doc: Doc; note: string | null; repaired?: string[] } | { ok: false; error: string };

class Invalid extends Error {}

function fail(message: string): never {
  throw new Invalid(message);
}

/** A value as a teacher would describe it: "the text "abc"", "a list of 3 items", "nothing". */
function describe(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'an empty value (null)';
  if (typeof v === 'string') return `the text "${v.length > 24 ? `${v.slice(0, 24)}…` : v}"`;
  if (typeof v === 'number') return String(v);
  if (typeof v === 'boolean') return String(v);
  if (Array.isArray(v)) return `a list of ${v.length} item${v.length === 1 ? '' : 's'}`;
  return typeof v === 'object' ? 'a group of settings' : typeof v;
}

const NOT_OURS = 'This file is not an arcpace document';

function num(v: unknown, what: string, min: number, max: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${what} must be a number, but the document has ${describe(v)}.`);
  if (v < min || v > max) fail(`${what} must be from ${min} to ${max}, but the document has ${v}.`);
  return v;
}

const coordinate = (v: unknown, what: string) => num(v, what, -LIMITS.coordinate, LIMITS.coordinate);

function whole(v: unknown, what: string, min: number, max: number): number {
  const n = num(v, what, min, max);
  if (!Number.isInteger(n)) fail(`${what} must be a whole number, but the document has ${n}.`);
  return n;
}

function pointList(v: unknown, what: string, name: (i: number) => string, min: number, max: number, coord = coordinate): Point[] {
  if (!Array.isArray(v)) fail(`${what} must be a list of [x, y] points, but the document has ${describe(v)}.`);
  if (v.length < min) fail(`${what} needs at least ${min} points, but the document has ${v.length}.`);
  if (v.length > max) fail(`${what} may hold at most ${max} points, but the document has ${v.length}.`);
  return v.map((p, i) => {
    if (!Array.isArray(p) || p.length !== 2) fail(`${name(i)} must be two numbers [x, y], but the document has ${describe(p)}.`);
    return [coord(p[0], `The x of ${name(i)}`), coord(p[1], `The y of ${name(i)}`)] as Point;
  });
}

function oneOf<T extends string>(v: unknown, what: string, options: readonly T[]): T {
  if (typeof v !== 'string' || !options.includes(v as T)) fail(`${what} ${describe(v)} is not one arcpace knows (it knows ${options.join(', ')}).`);
  return v as T;
}

function bool(v: unknown, what: string): boolean {
  if (typeof v !== 'boolean') fail(`${what} must be true or false, but the document has ${describe(v)}.`);
  return v;
}

function group(v: unknown, what: string): Record<string, unknown> {
  if (v === undefined) fail(`${NOT_OURS}: it has no ${what}.`);
  if (!v || typeof v !== 'object' || Array.isArray(v)) fail(`${NOT_OURS}: its ${what} is ${describe(v)}, not a group of settings.`);
  return v as Record<string, unknown>;
}

/** Checks a parsed JSON value and returns the document it describes (a fresh object), or throws Invalid. */
function validate(input: unknown): { doc: Doc; note: string | null } {
  if (!input || typeof input !== 'object' || Array.isArray(input)) fail(`${NOT_OURS}: it holds ${describe(input)}, not a document.`);
  const d = input as Record<string, unknown>;
  if (d.version !== 1) {
    fail(d.version === undefined ? `${NOT_OURS}: it has no version number.` : `${NOT_OURS} that this app can read: its version is ${describe(d.version)}, and this app reads version 1.`);
  }
  const title = d.title === undefined ? 'Untitled' : d.title;
  // (characters as a person counts them: code points, not UTF-16 units, so 120 emoji fit)
  if (typeof title !== 'string' || characters(title) > LIMITS.title) fail(`The title must be text of at most ${LIMITS.title} characters.`);
  const c = group(d.curve, 'curve');
  const type = oneOf(c.type, 'The curve type', CURVE_TYPES);
  const g = group(c.graph, 'graph settings (curve.graph)');
  const graph = {
    fn: oneOf(g.fn, 'The graph function', GRAPH_FNS),
    x0: num(g.x0, 'The graph\'s first x (curve.graph.x0)', -LIMITS.graphX, LIMITS.graphX),
    x1: num(g.x1, 'The graph\'s last x (curve.graph.x1)', -LIMITS.graphX, LIMITS.graphX),
    segments: whole(g.segments, 'The graph\'s number of segments', 1, LIMITS.graphSegments),
  };
  if (!(graph.x1 > graph.x0)) fail(`The graph's last x (${graph.x1}) must be greater than its first (${graph.x0}).`);
  const letter = type === 'bezier' ? 'b' : 'p';
  if (d.keyframes === undefined) fail(`${NOT_OURS}: it has no keyframes.`);
  const keyframes = pointList(d.keyframes, 'The keyframes', (i) => `keyframe ${letter}${i}`, 2, LIMITS.keyframes);
  const tangents = pointList(d.tangents, 'The tangents', (i) => `tangent m${i}`, 0, LIMITS.keyframes);
  if (tangents.length !== keyframes.length) fail(`The document has ${keyframes.length} keyframes but ${tangents.length} tangents; it needs one tangent per keyframe.`);
  const spp = whole(d.samplesPerSegment, 'Samples per segment', 1, LIMITS.samplesPerSegment);
  const cap = maxSamplesPerSegment(keyframes.length);
  if (spp > cap) {
    fail(`This document asks for ${spp} samples per segment with ${keyframes.length} keyframes, a table of up to ${keyframes.length * (spp + 1)} rows: more than the ${LIMITS.rows} this app can keep live. With ${keyframes.length} keyframes, use at most ${cap}.`);
  }
  const p = group(d.profile, 'speed profile');
  const rawKind = typeof p.kind === 'string' ? (OLD_PROFILE_KINDS[p.kind] ?? p.kind) : p.kind;
  const kind = oneOf(rawKind, 'The speed profile', PROFILE_KINDS);
  const t1 = num(p.t1, 'The ease-in end t1', 0, 1), t2 = num(p.t2, 'The ease-out start t2', 0, 1);
  if (t1 > t2) fail(`The ease-in end t1 (${t1}) must not be later than the ease-out start t2 (${t2}).`);
  const handles = pointList(p.handles, 'The profile handles', (i) => `profile handle ${i + 1}`, 2, LIMITS.handles, (v, what) => num(v, what, -0.5, 1.5));
  handles.forEach(([t], i) => {
    if (t < 0 || t > 1) fail(`The time of profile handle ${i + 1} must be from 0 to 1, but the document has ${t}.`);
    if (i > 0 && t < handles[i - 1]![0]) fail(`Profile handle ${i + 1} comes before the handle ahead of it; handles go in time order.`);
  });
  if (!Array.isArray(p.times)) fail(`The keyframe times must be a list of numbers, but the document has ${describe(p.times)}.`);
  const times = (p.times as unknown[]).map((t, i) => num(t, `The time of keyframe ${i}`, 0, 1));
  // Settings of the physical profiles, which documents from before them do not have.
  const physical = (v: unknown, what: string, fallback: number) => (v === undefined ? fallback : num(v, what, LIMITS.speedMin, LIMITS.speed));
  const speed = physical(p.speed, 'The speed (units per second)', PHYSICAL_DEFAULTS.speed);
  const maxLateral = physical(p.maxLateral, 'The largest lateral acceleration', PHYSICAL_DEFAULTS.maxLateral);
  const maxAccel = physical(p.maxAccel, 'The largest acceleration', PHYSICAL_DEFAULTS.maxAccel);
  const v = group(d.view, 'view');
  const raw = {
    xmin: coordView(v.xmin, 'left'), xmax: coordView(v.xmax, 'right'), ymin: coordView(v.ymin, 'bottom'), ymax: coordView(v.ymax, 'top'),
  };
  if (!(raw.xmax > raw.xmin) || !(raw.ymax > raw.ymin)) fail('The view\'s right edge must be right of its left edge, and its top above its bottom.');
  const view = sanitizeView(raw);
  const widened = view.xmin !== raw.xmin || view.xmax !== raw.xmax || view.ymin !== raw.ymin || view.ymax !== raw.ymax;
  const lookup = d.lookup === null || d.lookup === undefined ? null : num(d.lookup, 'The looked-up arc length', 0, 1);
  const doc: Doc = {
    version: 1,
    title,
    keyframes,
    tangents,
    curve: { type, ends: oneOf(c.ends, 'The end convention', ENDS), closed: bool(c.closed, 'Closed curve'), graph },
    samplesPerSegment: spp,
    segmentEnds: bool(d.segmentEnds, 'Segment ends'),
    method: oneOf(d.method, 'The method', METHODS),
    profile: { kind, t1, t2, handles, times, speed, maxLateral, maxAccel },
    duration: num(d.duration, 'The duration', LIMITS.durationMin, LIMITS.duration),
    loop: bool(d.loop, 'Loop playback'),
    lookup,
    view,
  };
  return { doc, note: widened ? 'Its view was too small to draw, so it was widened.' : null };
}

function coordView(v: unknown, edge: string): number {
  return num(v, `The view's ${edge} edge`, -VIEW_LIMIT, VIEW_LIMIT);
}

/** Checks an already-parsed value (for example a document built in code). */
/** Characters of a text, as code points (an emoji is one, not two UTF-16 units). */
const characters = (text: string): number => {
  let n = 0;
  for (const _ of text) n++;
  return n;
};

export function validateDocument(input: unknown, options: { repair?: boolean } = {}): Parsed {
  try {
    return { ok: true, ...validate(input) };
  } catch (e) {
    if (!(e instanceof Invalid)) throw e;
    if (!options.repair) return { ok: false, error: e.message };
    const fixed = repairDocument(input);
    if (fixed.changes.length === 0) return { ok: false, error: e.message };
    try {
      const r = validate(fixed.value);
      return { ok: true, doc: r.doc, note: [...fixed.changes, ...(r.note ? [r.note] : [])].join(' '), repaired: fixed.changes };
    } catch (again) {
      if (again instanceof Invalid) return { ok: false, error: e.message };
      throw again;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Repair: what a stored record or a link may need after an earlier version (or a defect) let a value leave
// the rules. Only values of the right kind are changed, each to the nearest one the rules allow, and each
// change is said; a value of the wrong kind (a text for a number, an unknown curve type) is not guessed at.

const isNum = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isObj = (v: unknown): v is Record<string, unknown> => !!v && typeof v === 'object' && !Array.isArray(v);
const isPair = (p: unknown): p is [number, number] => Array.isArray(p) && p.length === 2 && isNum(p[0]) && isNum(p[1]);
const within = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));
const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/**
 * The document with every repairable value brought within the rules, and a sentence for each kind of change.
 * `changes` is empty when there was nothing it could repair. The caller validates the result as usual.
 */
export function repairDocument(input: unknown): { value: unknown; changes: string[] } {
  if (!isObj(input)) return { value: input, changes: [] };
  const changes: string[] = [];
  const d: Record<string, unknown> = { ...input };
  if (typeof d.title === 'string' && characters(d.title) > LIMITS.title) {
    d.title = [...d.title].slice(0, LIMITS.title).join('');
    changes.push(`Its title was cut to ${LIMITS.title} characters.`);
  }
  // Keyframes and tangents: at most the limit, coordinates within it, one tangent per keyframe.
  let keys = Array.isArray(d.keyframes) && d.keyframes.every(isPair) ? (d.keyframes as [number, number][]) : null;
  if (keys) {
    if (keys.length > LIMITS.keyframes) {
      changes.push(`It had ${keys.length} keyframes, more than the ${LIMITS.keyframes} the app keeps live: the first ${LIMITS.keyframes} were kept.`);
      keys = keys.slice(0, LIMITS.keyframes);
    }
    const lim = LIMITS.coordinate;
    const moved = keys.filter((p) => Math.abs(p[0]) > lim || Math.abs(p[1]) > lim).length;
    if (moved) {
      keys = keys.map((p) => [within(p[0], -lim, lim), within(p[1], -lim, lim)]);
      changes.push(`${plural(moved, 'keyframe')} past ±${lim} ${moved === 1 ? 'was' : 'were'} moved to that limit.`);
    }
    d.keyframes = keys;
    if (Array.isArray(d.tangents) && d.tangents.every(isPair)) {
      const given = d.tangents as [number, number][];
      let tangents = given.map((t): [number, number] => [within(t[0], -lim, lim), within(t[1], -lim, lim)]);
      if (tangents.some((t, i) => t[0] !== given[i]![0] || t[1] !== given[i]![1])) changes.push(`Tangents past ±${lim} were shortened to that limit.`);
      // Cut with the keyframes (said above), or one per keyframe where the counts did not match.
      if (tangents.length !== keys.length && tangents.length !== (input.keyframes as unknown[]).length) {
        changes.push(`It had ${tangents.length} tangents for ${keys.length} keyframes: ${tangents.length > keys.length ? 'the extra ones were dropped' : 'the missing ones were made from the neighbouring keyframes'}.`);
      }
      tangents = tangents.length >= keys.length ? tangents.slice(0, keys.length) : [...tangents, ...defaultTangents(keys).slice(tangents.length)];
      d.tangents = tangents;
    }
  }
  if (isNum(d.samplesPerSegment) && keys) {
    const cap = maxSamplesPerSegment(keys.length);
    const v = within(Math.round(d.samplesPerSegment), 1, cap);
    if (v !== d.samplesPerSegment) {
      changes.push(`Samples per segment went from ${d.samplesPerSegment} to ${v}, ${v === cap ? `the most the app keeps live with ${keys.length} keyframes` : 'a whole number in range'}.`);
      d.samplesPerSegment = v;
    }
  }
  const c = d.curve;
  if (isObj(c) && isObj(c.graph)) {
    const g = { ...c.graph };
    let fixed = false;
    for (const k of ['x0', 'x1'] as const) if (isNum(g[k]) && Math.abs(g[k]) > LIMITS.graphX) { g[k] = within(g[k], -LIMITS.graphX, LIMITS.graphX); fixed = true; }
    if (isNum(g.segments)) {
      const n = within(Math.round(g.segments), 1, LIMITS.graphSegments);
      if (n !== g.segments) { g.segments = n; fixed = true; }
    }
    if (fixed) {
      d.curve = { ...c, graph: g };
      changes.push('The graph\'s settings were brought within range.');
    }
  }
  const p = d.profile;
  if (isObj(p)) {
    const q: Record<string, unknown> = { ...p };
    if (isNum(q.t1) || isNum(q.t2)) {
      const t1 = isNum(q.t1) ? within(q.t1, 0, 1) : q.t1, t2 = isNum(q.t2) ? within(q.t2, 0, 1) : q.t2;
      const t2b = isNum(t1) && isNum(t2) && t2 < t1 ? t1 : t2;
      if (t1 !== q.t1 || t2b !== q.t2) {
        changes.push(`The ease times (t1 ${q.t1}, t2 ${q.t2}) were brought within 0 to 1, t1 no later than t2.`);
        q.t1 = t1; q.t2 = t2b;
      }
    }
    if (Array.isArray(q.handles) && q.handles.every(isPair)) {
      const hs = (q.handles as [number, number][]).map((h): [number, number] => [within(h[0], 0, 1), within(h[1], -0.5, 1.5)]);
      hs.sort((a, b) => a[0] - b[0]);
      const kept = hs.slice(0, LIMITS.handles);
      if (JSON.stringify(kept) !== JSON.stringify(q.handles)) {
        changes.push(`The custom profile's handles were put in time order within range${hs.length > LIMITS.handles ? ` and cut to ${LIMITS.handles}` : ''}.`);
        q.handles = kept;
      }
    }
    if (Array.isArray(q.times) && q.times.every(isNum)) {
      const ts = (q.times as number[]).map((t) => within(t, 0, 1)).sort((a, b) => a - b);
      const moved = ts.filter((t, i) => t !== (q.times as number[])[i]).length;
      if (moved) {
        changes.push(`${plural(moved, 'keyframe time')} ${moved === 1 ? 'was' : 'were'} out of order or outside 0 to 1, and ${moved === 1 ? 'was' : 'were'} put back in order within it.`);
        q.times = ts;
      }
    } else if (q.times !== undefined && keys) {
      const closed = isObj(c) && c.closed === true;
      q.times = evenTimes(keys.length + (closed ? 1 : 0));
      changes.push('The keyframe times could not be read, so they were spaced evenly.');
    }
    for (const [k, label] of [['speed', 'speed'], ['maxLateral', 'largest lateral acceleration'], ['maxAccel', 'largest acceleration']] as const) {
      const v = q[k];
      if (isNum(v) && (v < LIMITS.speedMin || v > LIMITS.speed)) {
        q[k] = within(v, LIMITS.speedMin, LIMITS.speed);
        changes.push(`The ${label} ${v} was brought within ${LIMITS.speedMin} to ${LIMITS.speed}.`);
      }
    }
    d.profile = q;
  }
  if (isNum(d.duration) && (d.duration < LIMITS.durationMin || d.duration > LIMITS.duration)) {
    changes.push(`The duration ${d.duration} s was brought within ${LIMITS.durationMin} to ${LIMITS.duration} s.`);
    d.duration = within(d.duration, LIMITS.durationMin, LIMITS.duration);
  }
  if (d.lookup !== null && d.lookup !== undefined && (!isNum(d.lookup) || d.lookup < 0 || d.lookup > 1)) {
    changes.push(isNum(d.lookup) ? `The looked-up arc length ${d.lookup} was brought within 0 to 1.` : 'The looked-up arc length could not be read, so the lookup follows Watson.');
    d.lookup = isNum(d.lookup) ? within(d.lookup, 0, 1) : null;
  }
  // The view: the app fits it to the curve when it opens a stored record or a link, so an unreadable one is
  // replaced, and one out of range is brought back into it.
  const v = d.view;
  const edges = isObj(v) ? [v.xmin, v.xmax, v.ymin, v.ymax] : [];
  if (edges.length === 4 && edges.every(isNum)) {
    const [xmin, xmax, ymin, ymax] = edges as number[];
    const out = edges.some((e) => Math.abs(e as number) > VIEW_LIMIT) || !(xmax! > xmin!) || !(ymax! > ymin!);
    if (out) {
      const far = (edges as number[]).reduce((a, b) => (Math.abs(b) > Math.abs(a) ? b : a));
      d.view = sanitizeView({ xmin: Math.min(xmin!, xmax!), xmax: Math.max(xmin!, xmax!), ymin: Math.min(ymin!, ymax!), ymax: Math.max(ymin!, ymax!) });
      changes.push(Math.abs(far) > VIEW_LIMIT ? `Its view reached ${far}, past the ±${VIEW_LIMIT} the app keeps, so it was brought back within it.` : 'Its view had an edge the wrong way round, so it was turned.');
    }
  } else if (v !== undefined) {
    d.view = { xmin: 0, xmax: 1, ymin: 0, ymax: 1 };
    changes.push('Its view could not be read, so it was reset.');
  }
  return { value: d, changes };
}

/** The most characters a document's JSON may have. */
export const MAX_DOCUMENT_CHARS = 2_000_000;

/** Parses a document from JSON text; never throws. */
export function parseDocument(text: unknown, options: { repair?: boolean } = {}): Parsed {
  if (typeof text !== 'string') return { ok: false, error: `${NOT_OURS}: it is not text.` };
  if (text.length > MAX_DOCUMENT_CHARS) return { ok: false, error: `The file is too large (${Math.round(text.length / 1000)} kB; a document may be at most ${MAX_DOCUMENT_CHARS / 1000} kB).` };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, error: `${NOT_OURS}: it is not valid JSON (${(e as Error).message}).` };
  }
  return validateDocument(data, options);
}

export function serialize(doc: Doc): string {
  return JSON.stringify(doc);
}

// ---------------------------------------------------------------------------------------------------------
// The share link's compact form.

const samePoints = (a: readonly Point[], b: readonly Point[]) => a.length === b.length && a.every((p, i) => p[0] === b[i]![0] && p[1] === b[i]![1]);
const sameNumbers = (a: readonly number[], b: readonly number[]) => a.length === b.length && a.every((x, i) => x === b[i]);

/** The document without what can be derived from the rest: what a link carries. */
export function compact(doc: Doc): Record<string, unknown> {
  const out: Record<string, unknown> = { ...doc, profile: { ...doc.profile } };
  if (samePoints(doc.tangents, defaultTangents(doc.keyframes))) delete out.tangents;
  if (sameNumbers(doc.profile.times, evenTimes(timeCount(doc)))) delete (out.profile as Record<string, unknown>).times;
  if (doc.curve.type === 'graph' && samePoints(doc.keyframes, graphKeyframes(doc.curve.graph))) out.keyframes = { graph: true };
  else {
    const preset = PRESET_NAMES.find((name) => samePoints(doc.keyframes, PRESETS[name].make().keyframes));
    if (preset) out.keyframes = { preset };
  }
  return out;
}

/** compact's inverse, on untrusted input: fills in what was left out, for validate to check. */
export function expand(data: unknown): unknown {
  if (!data || typeof data !== 'object' || Array.isArray(data)) return data;
  const d = { ...(data as Record<string, unknown>) };
  const keys = d.keyframes as Record<string, unknown> | undefined;
  const curve = d.curve as Doc['curve'] | undefined;
  if (keys && typeof keys === 'object' && !Array.isArray(keys)) {
    if (keys.graph === true && curve && typeof curve === 'object' && curve.graph && typeof curve.graph === 'object') {
      const g = curve.graph;
      const ok = GRAPH_FNS.includes(g.fn) && Number.isFinite(g.x0) && Number.isFinite(g.x1) && Number.isInteger(g.segments)
        && g.segments >= 1 && g.segments <= LIMITS.graphSegments;
      d.keyframes = ok ? graphKeyframes(g) : undefined;
    } else if (typeof keys.preset === 'string' && (PRESET_NAMES as readonly string[]).includes(keys.preset)) {
      d.keyframes = PRESETS[keys.preset as (typeof PRESET_NAMES)[number]].make().keyframes;
    }
  }
  const points = Array.isArray(d.keyframes) ? (d.keyframes as Point[]) : null;
  const numeric = points !== null && points.every((p) => Array.isArray(p) && p.length === 2 && p.every(Number.isFinite));
  if (d.tangents === undefined && numeric) d.tangents = defaultTangents(points);
  const profile = d.profile as Record<string, unknown> | undefined;
  if (profile && typeof profile === 'object' && profile.times === undefined && numeric) {
    const closed = !!(curve && typeof curve === 'object' && curve.closed === true);
    d.profile = { ...profile, times: evenTimes(points.length + (closed ? 1 : 0)) };
  }
  return d;
}

const toBase64Url = (bytes: Uint8Array): string => {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};
const fromBase64Url = (text: string): Uint8Array => Uint8Array.from(atob(text.replace(/-/g, '+').replace(/_/g, '/')), (c) => c.charCodeAt(0));

async function through(bytes: Uint8Array, stream: CompressionStream | DecompressionStream): Promise<Uint8Array> {
  return new Uint8Array(await new Response(new Blob([bytes as BlobPart]).stream().pipeThrough(stream)).arrayBuffer());
}

/**
 * Inflates a link's bytes, reading at most `limit` bytes of output: a few kilobytes of deflate can unpack to
 * gigabytes, and are refused as soon as they pass the limit, not after. Null when they do.
 */
async function inflateAtMost(bytes: Uint8Array, limit: number): Promise<Uint8Array | null> {
  const reader = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > limit) {
      await reader.cancel().catch(() => {});
      return null;
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

/** The prefix of a compressed link document; '.' is not a base64url character, so old links never have it. */
export const LINK_PREFIX = 'z.';

/** The ?doc= value of a document: its compact form, deflated, base64url. */
export async function encodeForUrl(doc: Doc): Promise<string> {
  const json = new TextEncoder().encode(JSON.stringify(compact(doc)));
  return LINK_PREFIX + toBase64Url(await through(json, new CompressionStream('deflate-raw')));
}

/** Reads a ?doc= value, compressed or (from older links) plain; never throws. */
export async function decodeFromUrl(text: string, options: { repair?: boolean } = {}): Promise<Parsed> {
  const unreadable: Parsed = { ok: false, error: 'The link does not hold a readable document (it may have been cut short when it was copied).' };
  try {
    const compressed = text.startsWith(LINK_PREFIX);
    const bytes = fromBase64Url(compressed ? text.slice(LINK_PREFIX.length) : text);
    if (bytes.length > MAX_DOCUMENT_CHARS) return unreadable;
    // UTF-8 takes at most 4 bytes a character: more than 4 × the limit cannot decode to a document it allows.
    const raw = compressed ? await inflateAtMost(bytes, 4 * MAX_DOCUMENT_CHARS) : bytes;
    if (raw === null) return { ok: false, error: `The link's document is larger than arcpace opens (over ${MAX_DOCUMENT_CHARS.toLocaleString('en')} characters once unpacked).` };
    const json = new TextDecoder('utf-8', { fatal: true }).decode(raw);
    if (json.length > MAX_DOCUMENT_CHARS) return unreadable;
    let data: unknown;
    try { data = JSON.parse(json); } catch { return unreadable; }
    return validateDocument(compressed ? expand(data) : data, options);
  } catch {
    return unreadable;
  }
}
