/**
 * The app's one document: everything the user made (keyframes, curve options, profile, settings), as a plain
 * JSON-able object. Derived data (curve, tables, plots) is computed from it by the core and never stored in it.
 * parseDocument is the single gate every document passes through: imports, the URL, localStorage.
 */

export type CurveType = 'catmullRom' | 'centripetal' | 'chordal' | 'hermite' | 'bezier' | 'polyline' | 'graph';
export type ProfileKind = 'uniform' | 'parabolic' | 'sine' | 'custom' | 'keyframes';
export type Method = 'lerp' | 'spline' | 'exact';
export type Point = [number, number];

export interface View { xmin: number; xmax: number; ymin: number; ymax: number }

export interface Doc {
  version: 1;
  title: string;
  keyframes: Point[];
  /** Hermite tangents, one per keyframe (used only by the Hermite curve type). */
  tangents: Point[];
  curve: { type: CurveType; ends: 'duplicate' | 'reflect'; closed: boolean; graph: { fn: 'cos' | 'sin'; x0: number; x1: number; segments: number } };
  samplesPerSegment: number;
  segmentEnds: boolean;
  method: Method;
  profile: { kind: ProfileKind; t1: number; t2: number; handles: Point[]; times: number[] };
  duration: number;
  loop: boolean;
  /** The s typed into "Look up arc length", or null to follow the speed-controlled Watson. */
  lookup: number | null;
  view: View;
}

export const LIMITS = { keyframes: 2000, coordinate: 1e6, samplesPerSegment: 4096, handles: 64, title: 120, durationMin: 0.5, duration: 600, rows: 200_000 } as const;

export const LECTURE_KEYFRAMES: Point[] = [[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]];

export function fitView(points: Point[], margin = 0.12): View {
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  for (const [x, y] of points) {
    xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y);
  }
  if (!Number.isFinite(xmin)) return { xmin: 0, xmax: 1, ymin: 0, ymax: 1 };
  const w = Math.max(xmax - xmin, 1e-6), h = Math.max(ymax - ymin, 1e-6);
  const size = Math.max(w, h);
  const mx = Math.max(w * margin, size * 0.04), my = Math.max(h * margin, size * 0.04);
  return { xmin: xmin - mx, xmax: xmax + mx, ymin: ymin - my, ymax: ymax + my };
}

/** Catmull-Rom-like tangents, a sensible start for Hermite handles. */
export function defaultTangents(points: Point[]): Point[] {
  return points.map((_, i) => {
    const a = points[Math.max(0, i - 1)]!, b = points[Math.min(points.length - 1, i + 1)]!;
    return [(b[0] - a[0]) / 2, (b[1] - a[1]) / 2];
  });
}

function base(keyframes: Point[]): Doc {
  return {
    version: 1,
    title: 'Lecture example',
    keyframes,
    tangents: defaultTangents(keyframes),
    curve: { type: 'catmullRom', ends: 'duplicate', closed: false, graph: { fn: 'cos', x0: 0, x1: 2 * Math.PI, segments: 8 } },
    samplesPerSegment: 4,
    segmentEnds: true,
    method: 'spline',
    profile: { kind: 'uniform', t1: 0.25, t2: 0.75, handles: [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]], times: evenTimes(keyframes.length) },
    duration: 6,
    loop: true,
    lookup: 0.7,
    view: fitView(keyframes),
  };
}

export function evenTimes(count: number): number[] {
  return Array.from({ length: count }, (_, i) => (count > 1 ? i / (count - 1) : 0));
}

/** A small seeded generator, so the random preset is the same on every laptop in the room. */
function seeded(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export const PRESETS = {
  lecture: { label: 'Lecture example', make: (): Doc => base(LECTURE_KEYFRAMES.map((p) => [p[0], p[1]] as Point)) },
  cos: {
    label: 'cos(x)',
    make: (): Doc => {
      const d = base([]);
      d.title = 'cos(x)';
      d.curve = { ...d.curve, type: 'graph' };
      d.keyframes = graphKeyframes(d);
      d.tangents = defaultTangents(d.keyframes);
      d.samplesPerSegment = 4;
      d.lookup = 0.5;
      d.view = fitView(d.keyframes);
      d.profile.times = evenTimes(d.keyframes.length);
      return d;
    },
  },
  random: {
    label: 'Random, 200 keyframes',
    make: (): Doc => {
      const r = seeded(2026);
      // A wandering walk in a 160 × 90 box: the heading drifts, the step length varies tenfold, so the
      // segments have very different lengths and the curve fills the canvas.
      let x = 80, y = 45, heading = 0;
      const keys: Point[] = [];
      for (let i = 0; i < 200; i++) {
        heading += (r() - 0.5) * 1.6;
        const step = 0.8 + r() * 7.2;
        x += Math.cos(heading) * step;
        y += Math.sin(heading) * step;
        if (x < 0 || x > 160) { heading = Math.PI - heading; x = Math.max(0, Math.min(160, x)); }
        if (y < 0 || y > 90) { heading = -heading; y = Math.max(0, Math.min(90, y)); }
        keys.push([round(x), round(y)]);
      }
      const d = base(keys);
      d.title = 'Random, 200 keyframes';
      d.samplesPerSegment = 16;
      d.method = 'exact';
      d.duration = 40;
      d.lookup = null;
      return d;
    },
  },
  loop: {
    label: 'Closed loop',
    make: (): Doc => {
      const keys: Point[] = [[0, 0], [3, -1], [5, 1], [4, 3.5], [1.5, 4], [-1, 2.5]];
      const d = base(keys);
      d.title = 'Closed loop';
      d.curve = { ...d.curve, type: 'centripetal', closed: true };
      d.samplesPerSegment = 8;
      d.method = 'exact';
      d.profile = { ...d.profile, kind: 'parabolic' };
      d.lookup = null;
      d.profile.times = evenTimes(keys.length + 1);
      return d;
    },
  },
} as const;
export type PresetName = keyof typeof PRESETS;

const round = (v: number) => Math.round(v * 1000) / 1000;

/** The keyframes of a graph curve: (x_i, f(x_i)) at its segment boundaries. */
export function graphKeyframes(doc: Pick<Doc, 'curve'>): Point[] {
  const g = doc.curve.graph;
  const f = g.fn === 'sin' ? Math.sin : Math.cos;
  return Array.from({ length: g.segments + 1 }, (_, i) => {
    const x = g.x0 + ((g.x1 - g.x0) * i) / g.segments;
    return [x, f(x)] as Point;
  });
}

export function defaultDoc(): Doc {
  return PRESETS.lecture.make();
}

// ---------------------------------------------------------------------------------------------------------
// Validation: an imported, linked or stored document is checked field by field, and refused with a message
// that says what is wrong. Nothing from it is ever inserted as HTML.

export type Parsed = { ok: true; doc: Doc } | { ok: false; error: string };

class Invalid extends Error {}

function fail(message: string): never {
  throw new Invalid(message);
}

function num(v: unknown, where: string, min: number = -LIMITS.coordinate, max: number = LIMITS.coordinate): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${where} must be a finite number, not ${describe(v)}.`);
  if (v < min || v > max) fail(`${where} must be between ${min} and ${max}, not ${v}.`);
  return v;
}

function describe(v: unknown): string {
  if (v === null) return 'null';
  if (typeof v === 'string') return `the text "${v.length > 24 ? v.slice(0, 24) + '…' : v}"`;
  if (typeof v === 'number') return String(v);
  if (Array.isArray(v)) return `a list of ${v.length}`;
  return typeof v;
}

function pointList(v: unknown, where: string, min: number, max: number): Point[] {
  if (!Array.isArray(v)) fail(`${where} must be a list of [x, y] pairs, not ${describe(v)}.`);
  if (v.length < min) fail(`${where} needs at least ${min} points, not ${v.length}.`);
  if (v.length > max) fail(`${where} may hold at most ${max} points, not ${v.length}.`);
  return v.map((p, i) => {
    if (!Array.isArray(p) || p.length !== 2) fail(`${where}[${i}] must be an [x, y] pair, not ${describe(p)}.`);
    return [num(p[0], `${where}[${i}] x`), num(p[1], `${where}[${i}] y`)] as Point;
  });
}

function oneOf<T extends string>(v: unknown, where: string, options: readonly T[]): T {
  if (typeof v !== 'string' || !options.includes(v as T)) fail(`${where} must be one of ${options.join(', ')}, not ${describe(v)}.`);
  return v as T;
}

function bool(v: unknown, where: string): boolean {
  if (typeof v !== 'boolean') fail(`${where} must be true or false, not ${describe(v)}.`);
  return v;
}

function obj(v: unknown, where: string): Record<string, unknown> {
  if (!v || typeof v !== 'object' || Array.isArray(v)) fail(`${where} must be an object, not ${describe(v)}.`);
  return v as Record<string, unknown>;
}

export function validateDocument(input: unknown): Doc {
  const d = obj(input, 'The document');
  if (d.version !== 1) fail(`This is not an arcpace document (version must be 1, not ${describe(d.version)}).`);
  const title = d.title === undefined ? 'Untitled' : d.title;
  if (typeof title !== 'string' || title.length > LIMITS.title) fail(`title must be text of at most ${LIMITS.title} characters.`);
  const c = obj(d.curve, 'curve');
  const type = oneOf(c.type, 'curve.type', ['catmullRom', 'centripetal', 'chordal', 'hermite', 'bezier', 'polyline', 'graph'] as const);
  const g = obj(c.graph, 'curve.graph');
  const graph = {
    fn: oneOf(g.fn, 'curve.graph.fn', ['cos', 'sin'] as const),
    x0: num(g.x0, 'curve.graph.x0', -1000, 1000),
    x1: num(g.x1, 'curve.graph.x1', -1000, 1000),
    segments: num(g.segments, 'curve.graph.segments', 1, 512),
  };
  if (!Number.isInteger(graph.segments)) fail('curve.graph.segments must be a whole number.');
  if (!(graph.x1 > graph.x0)) fail('curve.graph.x1 must be greater than curve.graph.x0.');
  const keyframes = pointList(d.keyframes, 'keyframes', 2, LIMITS.keyframes);
  const tangents = pointList(d.tangents, 'tangents', 0, LIMITS.keyframes);
  if (tangents.length !== keyframes.length) fail(`tangents must hold one tangent per keyframe (${keyframes.length}), not ${tangents.length}.`);
  const spp = num(d.samplesPerSegment, 'samplesPerSegment', 1, LIMITS.samplesPerSegment);
  if (!Number.isInteger(spp)) fail('samplesPerSegment must be a whole number.');
  if (spp > 256 && keyframes.length * (spp + 1) > LIMITS.rows) fail(`samplesPerSegment ${spp} with ${keyframes.length} keyframes makes more than ${LIMITS.rows} table rows.`);
  const p = obj(d.profile, 'profile');
  const t1 = num(p.t1, 'profile.t1', 0, 1), t2 = num(p.t2, 'profile.t2', 0, 1);
  if (t1 > t2) fail('profile.t1 must not be later than profile.t2.');
  const handles = pointList(p.handles, 'profile.handles', 2, LIMITS.handles);
  handles.forEach(([t], i) => {
    if (t < 0 || t > 1) fail(`profile.handles[${i}] time must be between 0 and 1.`);
    if (i > 0 && t < handles[i - 1]![0]) fail(`profile.handles[${i}] comes before the handle ahead of it.`);
  });
  if (!Array.isArray(p.times)) fail('profile.times must be a list of numbers.');
  const times = (p.times as unknown[]).map((t, i) => num(t, `profile.times[${i}]`, 0, 1));
  const v = obj(d.view, 'view');
  const view = { xmin: num(v.xmin, 'view.xmin'), xmax: num(v.xmax, 'view.xmax'), ymin: num(v.ymin, 'view.ymin'), ymax: num(v.ymax, 'view.ymax') };
  if (!(view.xmax > view.xmin) || !(view.ymax > view.ymin)) fail('view must have xmax > xmin and ymax > ymin.');
  const lookup = d.lookup === null ? null : num(d.lookup, 'lookup', 0, 1);
  return {
    version: 1,
    title,
    keyframes,
    tangents,
    curve: { type, ends: oneOf(c.ends, 'curve.ends', ['duplicate', 'reflect'] as const), closed: bool(c.closed, 'curve.closed'), graph },
    samplesPerSegment: spp,
    segmentEnds: bool(d.segmentEnds, 'segmentEnds'),
    method: oneOf(d.method, 'method', ['lerp', 'spline', 'exact'] as const),
    profile: { kind: oneOf(p.kind, 'profile.kind', ['uniform', 'parabolic', 'sine', 'custom', 'keyframes'] as const), t1, t2, handles, times },
    duration: num(d.duration, 'duration', LIMITS.durationMin, LIMITS.duration),
    loop: bool(d.loop, 'loop'),
    lookup,
    view,
  };
}

/** Parses a document from JSON text; never throws. */
export function parseDocument(text: string): Parsed {
  if (typeof text !== 'string') return { ok: false, error: 'The file is not text.' };
  if (text.length > 2_000_000) return { ok: false, error: `The file is too large (${Math.round(text.length / 1000)} kB; at most 2000 kB).` };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, error: `The file is not valid JSON (${(e as Error).message}).` };
  }
  try {
    return { ok: true, doc: validateDocument(data) };
  } catch (e) {
    if (e instanceof Invalid) return { ok: false, error: e.message };
    throw e;
  }
}

export function serialize(doc: Doc): string {
  return JSON.stringify(doc);
}

/** base64url of the UTF-8 JSON, for the share link. */
export function encodeForUrl(doc: Doc): string {
  const bytes = new TextEncoder().encode(serialize(doc));
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function decodeFromUrl(text: string): Parsed {
  try {
    const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
    return parseDocument(new TextDecoder().decode(bytes));
  } catch {
    return { ok: false, error: 'The link does not hold a readable document.' };
  }
}
