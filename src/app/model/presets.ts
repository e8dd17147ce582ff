/**
 * The documents the app starts from: the lecture's example (the default) and the other presets. Each is
 * made fresh on every call, so no caller can change another's copy.
 */
import { PHYSICAL_DEFAULTS, defaultTangents, evenTimes, graphKeyframes, type Doc, type Point } from './doc.js';

export const LECTURE_KEYFRAMES: readonly Point[] = Object.freeze([[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]] as Point[]);

function base(keyframes: Point[], title: string): Doc {
  return {
    version: 1,
    title,
    keyframes,
    tangents: defaultTangents(keyframes),
    curve: { type: 'catmullRom', ends: 'duplicate', closed: false, graph: { fn: 'cos', x0: 0, x1: 2 * Math.PI, segments: 8 } },
    // The app opens on a speed-controlled Watson that truly keeps his speed: the exact method. The lecture's
    // 4-sample table is one click away (the Lecture example preset, and the lesson).
    samplesPerSegment: 16,
    segmentEnds: true,
    method: 'exact',
    profile: { kind: 'uniform', t1: 0.25, t2: 0.75, handles: [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]], times: evenTimes(keyframes.length), ...PHYSICAL_DEFAULTS },
    duration: 6,
    loop: true,
    lookup: 0.7,
    // Set to fit the curve by whoever loads the document (fitDocView); this is only a placeholder.
    view: { xmin: 0, xmax: 1, ymin: 0, ymax: 1 },
  };
}

const copy = (points: readonly Point[]): Point[] => points.map((p) => [p[0], p[1]] as Point);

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

const round3 = (v: number) => Math.round(v * 1000) / 1000;

/** A wandering walk in a 160 × 90 box: the heading drifts, the step length varies tenfold. */
function randomWalk(count: number, seed: number): Point[] {
  const r = seeded(seed);
  let x = 80, y = 45, heading = 0;
  const keys: Point[] = [];
  for (let i = 0; i < count; i++) {
    heading += (r() - 0.5) * 1.6;
    const step = 0.8 + r() * 7.2;
    x += Math.cos(heading) * step;
    y += Math.sin(heading) * step;
    if (x < 0 || x > 160) { heading = Math.PI - heading; x = Math.max(0, Math.min(160, x)); }
    if (y < 0 || y > 90) { heading = -heading; y = Math.max(0, Math.min(90, y)); }
    keys.push([round3(x), round3(y)]);
  }
  return keys;
}

export const PRESET_NAMES = ['lectureExact', 'lecture', 'cos', 'random', 'loop'] as const;
export type PresetName = (typeof PRESET_NAMES)[number];

export interface Preset { label: string; make: () => Doc }

export const PRESETS: Readonly<Record<PresetName, Preset>> = {
  lecture: {
    label: 'Lecture example',
    // The lecture's keyframes and its table of 4 samples per segment, looked up with Method 2, as on its
    // slides: a speed-controlled Watson that visibly wobbles, which the lesson explains.
    make: () => ({ ...base(copy(LECTURE_KEYFRAMES), 'Lecture example'), samplesPerSegment: 4, method: 'spline' }),
  },
  lectureExact: {
    label: 'Lecture example, exact',
    // The default: the lecture's curve and its 4-sample table layout, looked up by the exact method, so the
    // speed-controlled Watson keeps one speed to 1e-13.
    make: () => ({ ...base(copy(LECTURE_KEYFRAMES), 'Lecture example, exact'), samplesPerSegment: 4 }),
  },
  cos: {
    label: 'cos(x)',
    make: () => {
      const d = base([], 'cos(x)');
      d.curve = { ...d.curve, type: 'graph' };
      d.keyframes = graphKeyframes(d.curve.graph);
      d.tangents = defaultTangents(d.keyframes);
      d.samplesPerSegment = 4;
      d.lookup = 0.5;
      d.profile.times = evenTimes(d.keyframes.length);
      return d;
    },
  },
  random: {
    label: 'Random, 200 keyframes',
    make: () => {
      const d = base(randomWalk(200, 2026), 'Random, 200 keyframes');
      d.duration = 40;
      d.lookup = null;
      return d;
    },
  },
  loop: {
    label: 'Closed loop',
    make: () => {
      const keys: Point[] = [[0, 0], [3, -1], [5, 1], [4, 3.5], [1.5, 4], [-1, 2.5]];
      const d = base(keys, 'Closed loop');
      d.curve = { ...d.curve, type: 'centripetal', closed: true };
      d.samplesPerSegment = 8;
      d.profile = { ...d.profile, kind: 'parabolicEase', times: evenTimes(keys.length + 1) };
      d.lookup = null;
      return d;
    },
  },
};

/**
 * What makes a document the curve a preset loaded: its title, keyframes, tangents, curve and table settings.
 * (The view, playback, profile and lookup may change: the curve on screen is still the preset's.)
 */
const curveKey = (d: Doc) => JSON.stringify([d.title, d.keyframes, d.tangents, d.curve, d.samplesPerSegment, d.segmentEnds, d.method]);
const presetKeys = new Map<PresetName, string>();
const presetCache = new WeakMap<Doc, PresetName | null>();

/** The preset a document still is (its curve and table as loaded), for the Preset list to show. */
export function presetOf(doc: Doc): PresetName | null {
  let found = presetCache.get(doc);
  if (found !== undefined) return found;
  found = null;
  for (const name of PRESET_NAMES) {
    if (PRESETS[name].label !== doc.title) continue;
    let key = presetKeys.get(name);
    if (key === undefined) presetKeys.set(name, (key = curveKey(PRESETS[name].make())));
    if (key === curveKey(doc)) found = name;
  }
  presetCache.set(doc, found);
  return found;
}

const shapeKey = (d: Doc) => JSON.stringify([d.keyframes, d.tangents, d.curve]);
const presetShapes = new Map<PresetName, string>();

/**
 * A document that still has a preset's title but whose curve (keyframes, tangents, type) has since been
 * edited: its exports say "edited". (Another method or table is not an edit of the curve: the file name
 * names those itself.)
 */
const editedCache = new WeakMap<Doc, boolean>();
export function editedPreset(doc: Doc): boolean {
  const known = editedCache.get(doc);
  if (known !== undefined) return known;
  const name = PRESET_NAMES.find((n) => PRESETS[n].label === doc.title);
  let edited = false;
  if (name !== undefined) {
    let key = presetShapes.get(name);
    if (key === undefined) presetShapes.set(name, (key = shapeKey(PRESETS[name].make())));
    edited = key !== shapeKey(doc);
  }
  editedCache.set(doc, edited);
  return edited;
}
