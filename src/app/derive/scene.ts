/**
 * What the curve editor draws, in world coordinates, computed from the derived data: the curve's polyline,
 * the ticks at equal arc length, the table's samples, the ghost trails, the lookup point, the handles'
 * lines and the keyframe labels, and each Watson's position and heading. The canvas view only maps these
 * to the screen with the frame and paints them.
 */
import type { Motion } from 'arcpace';
import { bezierLayout, keyLetter } from '../model/doc.js';
import type { CurveOverlay } from './lessonView.js';
import type { Derived } from './derive.js';
import type { Frame } from './frame.js';
import { viridis } from './lens.js';

export interface Tick { x: number; y: number; nx: number; ny: number; major: boolean }
export interface TrailMark { x: number; y: number; past: boolean }
export interface Label { text: string; x: number; y: number; muted: boolean }
/**
 * A Watson on the canvas: where his feet are (world), the direction he travels (`angle`, radians, y up), and
 * how his sprite, drawn facing right, is turned to face it on screen (y down): rotated by `rotation` and,
 * when he goes left, mirrored rather than turned upside down.
 */
export interface Sprite { kind: 'segment' | 'speed'; x: number; y: number; angle: number; rotation: number; mirrored: boolean }

/** The screen rotation and mirroring that make a right-facing sprite face `angle` (world, y up). */
export function spriteTurn(angle: number): { rotation: number; mirrored: boolean } {
  const mirrored = Math.cos(angle) < 0;
  // On screen (y down) the direction is −angle. A mirrored sprite faces −x, so it is turned by −angle − π.
  let rotation = mirrored ? -angle - Math.PI : -angle;
  rotation = Math.atan2(Math.sin(rotation), Math.cos(rotation));
  return { rotation, mirrored };
}

export interface CurveScene {
  /** The curve as a polyline per segment: `steps` + 1 points each, x y x y … */
  points: Float64Array;
  steps: number;
  segments: number;
  ticks: Tick[];
  /** Table samples to draw (x y …), how many, and the stride between drawn ones. */
  samples: Float64Array;
  rows: number;
  stride: number;
  dotRadius: number;
  showDots: boolean;
  chords: boolean;
  /** The newest sample of the row-by-row step, ringed. */
  ring: number | null;
  /** The Sample table row under the pointer or focus: its sample marked, with its row number (linked highlighting). */
  hover: number | null;
  /** The last row marked with it (a chord's or a lookup step's second row), or null for one row. */
  hoverTo: number | null;
  trails: { segment: TrailMark[]; speed: TrailMark[] };
  lookup: [number, number] | null;
  picked: [number, number] | null;
  /** Dashed lines from each keyframe to its Hermite tangent handle, or a Bézier chain's control polygon. */
  guides: [number, number, number, number][];
  labels: Label[];
  sprites: Sprite[];
  lens: { points: Float64Array; colors: string[] } | null;
  /** The lane pair's points (left and right), when the user asked for them. */
  lanes: { left: Float64Array; right: Float64Array } | null;
  /** Slow in bends: the curve coloured by its speed limit (dark: slow), and the limit's range. */
  limits: { points: Float64Array; colors: string[]; lo: number; hi: number } | null;
  /**
   * During a keyframe drag, the segments it moves (inclusive ranges; first > last wraps round a closed
   * curve) and the drag (an object that stays the same while it lasts): every other segment is as it was when
   * the drag began, so the canvas may keep them drawn and draw only these.
   */
  moving: { drag: object; ranges: [number, number][] } | null;
}

const limitCache = new WeakMap<object, NonNullable<CurveScene['limits']>>();

/** The curve at 600 equal steps of s, each piece coloured by the plan's speed limit there (viridis). */
function limitsOf(d: Derived): CurveScene['limits'] {
  const plan = d.plan;
  if (!plan) return null;
  const known = limitCache.get(plan);
  if (known) return known;
  const n = 600;
  const points = new Float64Array(2 * (n + 1));
  const limit = new Float64Array(n + 1);
  const p = [0, 0];
  for (let i = 0; i <= n; i++) {
    d.path.pointAt(i / n, p);
    points[2 * i] = p[0]!; points[2 * i + 1] = p[1]!;
    limit[i] = plan.limitAt((i / n) * d.path.length);
  }
  const hi = plan.limits.maxSpeed;
  let lo = hi;
  for (const v of limit) lo = Math.min(lo, v);
  const colors: string[] = [];
  for (let i = 0; i < n; i++) colors.push(viridis(Math.min(limit[i]!, limit[i + 1]!) / hi));
  const made = { points, colors, lo, hi };
  limitCache.set(plan, made);
  return made;
}

export const TRAIL_STEPS = 24;

const polylines = new WeakMap<object, { points: Float64Array; steps: number }>();

/** The curve sampled at `steps` per segment (memoized by curve), enough to draw it smoothly at any size. */
function curvePoints(d: Derived): { points: Float64Array; steps: number } {
  const known = polylines.get(d.curve);
  if (known) return known;
  const n = d.curve.segmentCount;
  const steps = Math.max(8, Math.min(48, Math.round(4000 / n)));
  const points = new Float64Array(n * (steps + 1) * 2);
  const p = [0, 0];
  for (let k = 0, o = 0; k < n; k++) {
    for (let j = 0; j <= steps; j++, o += 2) {
      d.curve.point(k, j / steps, p);
      points[o] = p[0]!; points[o + 1] = p[1]!;
    }
  }
  const made = { points, steps };
  polylines.set(d.curve, made);
  return made;
}

const tickCache = new WeakMap<object, Tick[]>();

/** 41 ticks at equal steps of s, across the curve (every tenth one longer). */
function ticksOf(d: Derived): Tick[] {
  const known = tickCache.get(d.path);
  if (known) return known;
  const p = [0, 0], tan = [0, 0];
  const out: Tick[] = [];
  for (let i = 0; i <= 40; i++) {
    d.path.pointAt(i / 40, p);
    d.path.tangentAt(i / 40, tan);
    out.push({ x: p[0]!, y: p[1]!, nx: -tan[1]!, ny: tan[0]!, major: i % 10 === 0 });
  }
  tickCache.set(d.path, out);
  return out;
}

const trailCache = new WeakMap<Motion, [number, number][]>();

function trailOf(m: Motion, duration: number): [number, number][] {
  const known = trailCache.get(m);
  if (known) return known;
  const p = [0, 0];
  const out: [number, number][] = [];
  for (let i = 0; i <= TRAIL_STEPS; i++) {
    m.pointAt(Math.min((i / TRAIL_STEPS) * duration, duration * (1 - 1e-9)), p);
    out.push([p[0]!, p[1]!]);
  }
  trailCache.set(m, out);
  return out;
}

/** The direction of travel at `time`: the curve's tangent where the traveller is (radians, y up). */
function heading(d: Derived, m: Motion, time: number): number {
  const at = m.paramAt(time);
  const v = d.curve.derivative(at.segment, at.t);
  if (v[0] === 0 && v[1] === 0) {
    // Standing still at a cusp or a coincident keyframe: face along the chord a little further on.
    const a = m.pointAt(time), b = m.pointAt(Math.min(d.duration, time + d.duration * 1e-3));
    return Math.atan2(b[1]! - a[1]!, b[0]! - a[0]!);
  }
  return Math.atan2(v[1]!, v[0]!);
}

export interface SceneInput {
  d: Derived;
  frame: Frame;
  time: number;
  lookupS: number | null;
  pickedS: number | null;
  overlay: CurveOverlay | null;
  lens: { points: Float64Array; colors: string[] } | null;
  /** The table whose samples are drawn (default: the document's). */
  table: Derived['table'] | null;
  /** The hovered row of that table, if any. */
  hover?: number | null;
  hoverTo?: number | null;
  lanes?: { left: Float64Array; right: Float64Array } | null;
  /** A keyframe drag in progress: the document when it began (the same object while it lasts). */
  drag?: { start: { keyframes: readonly (readonly number[])[]; tangents: readonly (readonly number[])[] } } | null;
}

export function curveScene({ d, frame, time, lookupS, pickedS, overlay, lens, table: shownTable, hover = null, hoverTo = null, lanes = null, drag = null }: SceneInput): CurveScene {
  const ov: CurveOverlay = overlay ?? { rows: null, chords: false, watsons: 'both', lookup: true, ticks: true };
  const { points, steps } = curvePoints(d);
  const table = shownTable ?? d.table;
  const rows = ov.rows === null ? table.rows : Math.min(table.rows, ov.rows);
  const stride = Math.max(1, Math.ceil(rows / 3000));
  // The dots shrink as they crowd and are left out below 3 px apart (unless a step is about the samples).
  const spacing = (Math.max(table.totalLength, d.path.length) * frame.scale * stride) / Math.max(1, rows);
  const duration = d.duration;
  const t = Math.min(time, duration * (1 - 1e-9));
  const movers = ov.watsons === 'none' ? [] : ov.watsons === 'segment' ? ['segment' as const] : ['segment' as const, 'speed' as const];
  const motionOf = (k: 'segment' | 'speed') => (k === 'segment' ? d.segmentWise : d.controlled);
  const trail = (k: 'segment' | 'speed'): TrailMark[] => (movers.includes(k)
    ? trailOf(motionOf(k), duration).map(([x, y], i) => ({ x, y, past: (i / TRAIL_STEPS) * duration <= time + 1e-9 }))
    : []);
  const at = (s: number | null): [number, number] | null => {
    if (s === null) return null;
    const p = d.path.pointAt(s);
    return [p[0]!, p[1]!];
  };
  const sprites = movers.map((kind): Sprite => {
    const m = motionOf(kind);
    const p = m.pointAt(t);
    const angle = heading(d, m, t);
    return { kind, x: p[0]!, y: p[1]!, angle, ...spriteTurn(angle) };
  });
  return {
    points, steps, segments: d.curve.segmentCount,
    ticks: ov.ticks ? ticksOf(d) : [],
    samples: table.samples, rows, stride,
    dotRadius: Math.max(0.8, Math.min(2.3, spacing * 0.18)),
    showDots: spacing >= 3 || ov.rows !== null || ov.chords,
    chords: ov.chords && rows > 1,
    ring: ov.rows !== null && rows > 0 ? rows - 1 : null,
    hover: hover !== null && hover < rows ? hover : null,
    hoverTo: hover !== null && hoverTo !== null && hoverTo > hover && hoverTo < rows ? hoverTo : null,
    trails: { segment: trail('segment'), speed: trail('speed') },
    lookup: ov.lookup ? at(lookupS) : null,
    picked: at(pickedS),
    guides: guidesOf(d),
    labels: labelsOf(d),
    sprites,
    lens,
    lanes,
    limits: limitsOf(d),
    moving: drag ? movingOf(d, drag) : null,
  };
}

/** The segments a keyframe drag has moved so far (one or two keyframes), or null where more changed. */
function movingOf(d: Derived, drag: NonNullable<SceneInput['drag']>): CurveScene['moving'] {
  const a = drag.start.keyframes, b = d.doc.keyframes, ta = drag.start.tangents, tb = d.doc.tangents;
  const hermite = d.doc.curve.type === 'hermite';
  if (a.length !== b.length || ta.length !== tb.length || d.doc.curve.type === 'graph') return null;
  const ranges: [number, number][] = [];
  for (let i = 0; i < b.length; i++) {
    if (a[i]![0] === b[i]![0] && a[i]![1] === b[i]![1] && (!hermite || (ta[i]![0] === tb[i]![0] && ta[i]![1] === tb[i]![1]))) continue;
    if (ranges.length === 2) return null;
    ranges.push(i < d.used ? d.curve.segmentsAffectedBy(i) : [0, -1]);
  }
  return { drag, ranges: ranges.filter(([f, l]) => l >= 0) };
}

function guidesOf(d: Derived): [number, number, number, number][] {
  const doc = d.doc;
  const out: [number, number, number, number][] = [];
  if (doc.curve.type === 'hermite') {
    doc.keyframes.forEach((k, i) => {
      const m = doc.tangents[i];
      if (m) out.push([k[0], k[1], k[0] + m[0] / 3, k[1] + m[1] / 3]);
    });
  }
  const layout = bezierLayout(doc.keyframes.length, doc.curve.closed);
  if (doc.curve.type === 'bezier' && layout.valid && doc.keyframes.length <= 400) {
    // Each on-curve point b(3k) joined to the two points that pull the curve out of it and into the next.
    const all = doc.keyframes, used = layout.used;
    const pairs = doc.curve.closed ? used : used - 1;
    for (let i = 0; i < pairs; i++) {
      if (i % 3 === 1) continue; // b(3k+1) to b(3k+2) is not a handle
      const a = all[i]!, b = all[(i + 1) % used]!;
      out.push([a[0], a[1], b[0], b[1]]);
    }
  }
  return out;
}

function labelsOf(d: Derived): Label[] {
  const doc = d.doc;
  const keys = doc.keyframes;
  const every = keys.length > 40 ? 10 * Math.ceil(keys.length / 400) : 1;
  const letter = keyLetter(doc.curve.type);
  const layout = bezierLayout(keys.length, doc.curve.closed);
  const chain = doc.curve.type === 'bezier' && layout.valid;
  const out: Label[] = [];
  keys.forEach((k, i) => {
    const unused = chain && i >= layout.used;
    if (i % every !== 0 && !unused) return;
    out.push({ text: unused ? `${letter}${i} (unused)` : `${letter}${i}`, x: k[0], y: k[1], muted: unused });
  });
  return out;
}
