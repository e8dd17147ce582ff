/**
 * Every number and sentence a view shows, computed from the state, the derived data and the elements'
 * sizes. The views only put these on the page.
 */
import { closestPoint, locate, paramAt, pointAtLerp, type SampleTable } from 'arcpace';
import { keyLetter, maxSamplesPerSegment, timedByCurve, type Doc } from '../model/doc.js';
import { editedPreset, presetOf } from '../model/presets.js';
import type { AppState, Message } from '../model/session.js';
import type { LessonView } from './lessonView.js';
import type { Derived } from './derive.js';
import { count, fmt, fmtPoint, plain, sci } from './format.js';
import { curveFrame, plotFrame, type Frame, type PlotFrame } from './frame.js';
import { lens, samplesNeeded, VIRIDIS, type Lens } from './lens.js';
import { alike, chordFacts, controlledFacts, lowestLimit, segmentWiseFacts } from './facts.js';
import { exactPath } from './reference.js';
import { lanesOf, type Lanes } from './lanes.js';
import { errorChartOf, hasErrorChart, magnifierOf, unrolledOf, type ErrorChart, type Magnifier, type Unrolled } from './figures.js';
import { curveScene, type CurveScene } from './scene.js';
import { controlledBackward, controlledSpeed, plannedSpeed, segmentWiseSpeed, speedSeries, type SpeedSeries } from './speed.js';

/** The legend of the lecture's printed samples, with their largest distance from the curve on screen (memoized per curve and table). */
const printedLegends = new WeakMap<object, { table: SampleTable; text: string }>();
function printedSamplesLegend(d: Derived, table: SampleTable): string {
  const kept = printedLegends.get(d.curve);
  if (kept && kept.table === table) return kept.text;
  const path = exactPath(d.curve);
  let off = 0;
  for (let r = 0; r < table.rows; r++) off = Math.max(off, closestPoint(path, table.samples.subarray(r * table.dimension, (r + 1) * table.dimension)).distance);
  const text = off < 5e-5
    ? 'the lecture\'s printed samples (on the curve)'
    : `the lecture's printed samples: estimates for its slides, up to ${fmt(off, 3)} off the curve`;
  printedLegends.set(d.curve, { table, text });
  return text;
}

export interface Sizes {
  curve: { width: number; height: number };
  profile: { width: number; height: number };
}

export interface Handle {
  name: string;
  /** Screen position in the layer, CSS pixels. */
  x: number;
  y: number;
  kind: 'key' | 'tangent' | 'profile';
  index: number;
  title: string;
  selected: boolean;
  disabled: boolean;
  /** Extra classes ('tangent', 'timing'). */
  cls: string;
}

export interface KeyRows { count: number; selected: number | null; row(index: number): KeyRow }

export interface KeyRow { label: string; x: string; y: string; fullX: string; fullY: string; editable: boolean; removable: boolean; selected: boolean }

export interface TableView {
  table: SampleTable;
  /** The lower of the two highlighted (enclosing) rows, or −1. */
  highlight: number;
  /** Scroll the highlighted rows into view. */
  follow: boolean;
  /** Rows revealed (the row-by-row step). */
  limit: number | null;
  errors: Float64Array | null;
  countText: string;
  /** The Normalized column to show instead of the table's own (the lecture's printed one), or null. */
  normalized: readonly number[] | null;
  /**
   * The Normalized column is not known yet: the table is being built row by row, and only its last row holds
   * the total that every row is divided by. Its cells show a dash.
   */
  pending: boolean;
  /** The row under the pointer or focus (here or at its sample on the curve), and whether to scroll it into view. */
  hover: number | null;
  /** The last row marked with it (two rows: a chord, a lookup step), or null. */
  hoverTo: number | null;
  hoverFollow: boolean;
}

export interface LensView {
  max: string; maxValue: number; rel: string; mean: string; ripple: string; rippleNote: string; rippleFor: string;
  needed: string; neededFor: string; neededError: string; neededErrorValue: number;
  /** The n "Use that many samples" applies, or null (disabled). */
  apply: number | null;
  legendHi: string;
  ramp: string;
}

/** The profile sampled for its two plots: s(t) and v(t) at 401 equal times, and v's range. */
export interface ProfilePlot { distance: Float64Array; velocity: Float64Array; lo: number; hi: number; guides: number[] }

const profilePlots = new WeakMap<object, ProfilePlot>();
export function profilePlot(d: Derived): ProfilePlot {
  const key = d.doc.profile.kind === 'keyframeTiming' ? d.timingHandles : d.profile;
  const known = profilePlots.get(key);
  if (known) return known;
  const n = 400;
  const distance = new Float64Array(n + 1), velocity = new Float64Array(n + 1);
  let hi = 1.2, lo = 0;
  for (let i = 0; i <= n; i++) {
    distance[i] = d.profile.distance(i / n);
    const v = d.profile.velocity(i / n);
    velocity[i] = v;
    if (Number.isFinite(v)) { hi = Math.max(hi, v * 1.1); lo = Math.min(lo, v); }
  }
  const guides = d.doc.profile.kind === 'keyframeTiming' ? d.timingHandles.map(([, s]) => s) : [];
  const made = { distance, velocity, lo, hi, guides };
  profilePlots.set(key, made);
  return made;
}

export interface ProfileHandleSpec { name: string; t: number; s: number; cls: string; fixed?: boolean }

export interface ViewModel {
  doc: Doc;
  derived: Derived;
  bar: { preset: string; title: string; lessonLabel: string; lessonPressed: boolean; canUndo: boolean; canRedo: boolean };
  message: Message | null;
  saveError: string | null;
  lesson: LessonView | null;
  controls: {
    curveType: string; ends: string; endsDisabled: boolean; closed: boolean; closedDisabled: boolean;
    spp: string; sppMax: number; sppSlider: string; segmentEnds: boolean; method: string; profileKind: string;
    /** Under the exact method: that the samples per segment set the table only (null otherwise). */
    sppNote: string | null;
    lensOn: boolean; notice: string; stats: string;
    /** The physical profiles' fields: none, the speed alone (constant speed), or the speed and its limits. */
    physical: 'none' | 'speed' | 'limits'; speed: string; maxLateral: string; maxAccel: string;
  };
  /** The Keyframes table: its row count, the selected keyframe, and each row's view when it is shown. */
  keyframes: KeyRows;
  frame: Frame;
  scene: CurveScene;
  handles: Handle[];
  dense: boolean;
  legend: { ticks: boolean; segment: boolean; speed: boolean };
  /** What the dots on the curve are: the table's samples, or the lecture's printed ones (and how far off the curve). */
  samplesLegend: string;
  lens: LensView | null;
  /** The lane pair's readout: on, its half-width, and the lanes' lengths beside the curve's (or why not). */
  lanes: { on: boolean; width: string; text: string; left: string; right: string; curve: string } | null;
  playback: { playing: boolean; time: number; duration: number; timeText: string; durationText: string; loop: boolean; durationFixed: boolean };
  readouts: { seg: { segment: string; t: string; speed: string }; spd: { segment: string; t: string; s: string; speed: string; planned: string; backward: boolean; limit: string | null } };
  /** Slow in bends: the limit's range for the curve's colours (their legend). */
  limitLegend: { lo: string; hi: string; ramp: string } | null;
  /** `show`: the lines drawn (a lesson step that has not met the speed-controlled Watson shows only the segment-wise one). */
  /** `hover`: the marked row's times (0 … 1 of the playback): the segment-wise Watson's, the speed-controlled one's (null: never there). */
  speedPlot: {
    series: SpeedSeries; playhead: number; segmentWise: string; controlled: string; show: { segment: boolean; speed: boolean }; seconds: number; hover: { segment: number; speed: number | null } | null;
    /** When the speed-controlled Watson passes each inner keyframe (0 … 1 of the playback; motion.crossings), where they can be told apart. */
    ticks: { x: number; label: string }[];
  };
  /** `hover`: the marked row's s, and when the profile reaches it. */
  profile: { frame: PlotFrame; plot: ProfilePlot; playhead: number; handles: Handle[]; formula: string; warnings: string[]; hover: { t: number; s: number } | null };
  /** `rows`: the two rows the first four steps read (linked with the table). */
  lookup: { value: string; follow: boolean; steps: string[]; rows: [number, number]; picked: string | null };
  table: TableView;
  /**
   * The figures: the Magnifier (beside the Lookup panel, and in the lesson steps that name it), the error
   * chart (in those steps, and in the accuracy lens), with the document's samples per segment marked.
   */
  figures: {
    magnifier: { m: Magnifier | null } | null; chart: ErrorChart | null; lensChart: ErrorChart | null; n: number; curveScale: number; show: string;
    /** A drag is changing the curve and its chart is not made yet: the charts keep their last picture and say so. */
    chartPaused: boolean;
    /** The Unrolled curve (step 4), and how many of the lookup's steps it shows. */
    unrolled: Unrolled | null; reveal: number;
  };
}

const ROUND = (v: number) => String(Number(v.toFixed(4)));
const rampOf = () => `linear-gradient(to right, ${VIRIDIS.map(([r, g, b]) => `rgb(${r}, ${g}, ${b})`).join(', ')})`;

export function profileHandleSpecs(d: Derived): ProfileHandleSpec[] {
  const p = d.doc.profile;
  if (p.kind === 'parabolicEase' || p.kind === 'sineEase') {
    return [{ name: 'Profile handle t1', t: p.t1, s: d.profile.distance(p.t1), cls: '' }, { name: 'Profile handle t2', t: p.t2, s: d.profile.distance(p.t2), cls: '' }];
  }
  if (p.kind === 'custom') return p.handles.map(([t, s], i) => ({ name: `Profile handle ${i + 1}`, t, s, cls: '' }));
  if (p.kind === 'keyframeTiming') {
    return d.timingHandles.map(([t, s], k, all) => ({ name: `Profile handle p${k}`, t, s, cls: 'timing', fixed: k === 0 || k === all.length - 1 }));
  }
  return [];
}

/**
 * Neighbouring profile handles drawn on top of each other (the ease's t2 dragged onto t1): both are marked
 * `stacked`, drawn as a double ring, and their titles say that two lie there and that the top one moves first.
 * Handles are in order of t, so only neighbours can meet: O(handles).
 */
export const STACK_PX = 12;
function stackHandles(hs: Handle[]): void {
  for (let i = 0; i + 1 < hs.length; i++) {
    const a = hs[i]!, b = hs[i + 1]!;
    if (Math.hypot(a.x - b.x, a.y - b.y) >= STACK_PX) continue;
    for (const [h, other] of [[a, b], [b, a]] as const) {
      if (!h.cls.includes('stacked')) h.cls = `${h.cls} stacked`.trim();
      h.title += `; ${other.name} is in the same place (a drag here moves ${b.name}, the one on top)`;
    }
  }
}

/** The s(t) plot's vertical range: [0, 1], widened to what a custom profile reaches. */
export function profileRange(d: Derived): [number, number] {
  let lo = 0, hi = 1;
  for (let i = 0; i <= 200; i++) {
    const s = d.profile.distance(i / 200);
    lo = Math.min(lo, s); hi = Math.max(hi, s);
  }
  return [lo, hi];
}

const profileFrames = new WeakMap<object, { w: number; h: number; f: PlotFrame }>();
export function profilePlotFrame(d: Derived, width: number, height: number): PlotFrame {
  const known = profileFrames.get(d.profile);
  if (known && known.w === width && known.h === height) return known.f;
  const [lo, hi] = profileRange(d);
  const f = plotFrame(width, height, lo, hi);
  profileFrames.set(d.profile, { w: width, h: height, f });
  return f;
}

function formula(d: Derived, t: number): string {
  const p = d.doc.profile;
  const now = `now: t = ${fmt(t, 3)}, s(t) = ${fmt(d.profile.distance(t), 4)}, v(t) = ${fmt(d.profile.velocity(t), 4)}`;
  switch (p.kind) {
    case 'parabolicEase': return `Parabolic ease: vMax = 2 / (1 + t2 − t1) = 2 / (1 + ${fmt(p.t2, 3)} − ${fmt(p.t1, 3)}) = ${fmt(2 / (1 + p.t2 - p.t1), 4)}; ${now}`;
    case 'sineEase': return `Sine ease, t1 = ${fmt(p.t1, 3)}, t2 = ${fmt(p.t2, 3)}; ${now}`;
    case 'uniform': return `Uniform: s(t) = t, v(t) = 1; ${now}`;
    case 'custom': return `Custom: a piecewise cubic through the ${p.handles.length} handles that never overshoots them (double-click the plot to add one); ${now}`;
    case 'keyframeTiming': return `Keyframe timing: keyframe k is reached at its handle's time; ${now}`;
    case 'constantSpeed': return `Constant speed: ${fmt(p.speed, 3)} units/s, so the whole curve (${fmt(d.path.length, 4)}) takes ${fmt(d.duration, 3)} s; ${now}`;
    case 'curvatureLimited': return d.plan
      ? `Slow in bends: at most ${fmt(p.speed, 3)} units/s, v²κ ≤ ${fmt(p.maxLateral, 3)}, |dv/dt| ≤ ${fmt(p.maxAccel, 3)}: the fastest such motion takes ${fmt(d.duration, 3)} s (${fmt(d.path.length / p.speed, 3)} s at the top speed throughout); ${now}`
      : `Slow in bends could not be planned; ${now}`;
  }
}

/** The lecture's lookup, step by step, for normalized arc length s in the shown table. */
export function lookupSteps(d: Derived, table: SampleTable, s: number): { steps: string[]; index: number } {
  const { index: i, fraction: f } = locate(table, s);
  const v0 = table.normalized[i]!, v1 = table.normalized[i + 1]!;
  const dim = table.dimension;
  const s0 = table.samples.subarray(i * dim, i * dim + 2), s1 = table.samples.subarray((i + 1) * dim, (i + 1) * dim + 2);
  const lerp = pointAtLerp(table, s);
  const tp = paramAt(table, s);
  const spline = d.curve.point(tp.segment, tp.t);
  const t0 = table.t[i]!, t1 = table.t[i + 1]! + (table.segment[i + 1]! - table.segment[i]!);
  const steps = [
    `s = ${fmt(s, 4)} lies between rows ${i} and ${i + 1} (normalized ${fmt(v0, 4)} and ${fmt(v1, 4)}).`,
    `Inverse lerp: f = (${fmt(s, 4)} − ${fmt(v0, 4)}) / (${fmt(v1, 4)} − ${fmt(v0, 4)}) = ${fmt(f, 4)}.`,
    `Method 1 (LERP): p = (1 − ${fmt(f, 4)})·s${i} + ${fmt(f, 4)}·s${i + 1} = (1 − f)·${fmtPoint(s0)} + f·${fmtPoint(s1)} = ${fmtPoint(lerp)}.`,
    `Method 2: t′ = (1 − f)·${fmt(t0, 4)} + f·${fmt(t1, 4)} = ${fmt(tp.t, 4)} on segment ${tp.segment}; the spline there is ${fmtPoint(spline)}.`,
  ];
  if (d.doc.method === 'exact') {
    const e = d.path.paramAt(s);
    steps.push(`Exact: Newton's method refines t′ to ${fmt(e.t, 6)} on segment ${e.segment}, where the arc length is exactly ${fmt(s, 4)} of ${fmt(d.path.length, 4)}: ${fmtPoint(d.path.pointAt(s))}.`);
  } else {
    steps.push(`Final point (${d.doc.method === 'lerp' ? 'Method 1' : 'Method 2'}): ${fmtPoint(d.path.pointAt(s))}.`);
  }
  return { steps, index: i };
}

function lensView(d: Derived, L: Lens, eps: number, dragging: boolean): LensView {
  const base = {
    max: sci(L.maxError), maxValue: L.maxError, rel: sci(L.relative), mean: sci(L.meanError), ripple: fmt(100 * L.ripple, 3),
    rippleNote: `(uniform profile, true speed at ${L.frames} equal steps of time)`, rippleFor: `${d.doc.method} ${d.doc.samplesPerSegment}`,
    legendHi: sci(L.maxError), ramp: rampOf(),
  };
  // The search builds many tables: not while a drag is under way.
  if (dragging) return { ...base, needed: '…', neededFor: '', neededError: '', neededErrorValue: NaN, apply: null };
  const need = samplesNeeded(d.curve, d.doc.method, eps);
  return {
    ...base,
    // The exact method's positions do not come from the table's rows: any count is enough when 1 is.
    needed: need.n === null ? `more than ${need.tried}` : d.doc.method === 'exact' && need.n === 1 ? 'any (the exact method does not use the rows)' : String(need.n),
    neededFor: `${d.doc.method} ${eps}`,
    neededError: sci(need.error),
    neededErrorValue: need.error,
    apply: need.n === null || need.n === d.doc.samplesPerSegment ? null : need.n,
  };
}

const METHOD_LABEL = { lerp: 'Method 1', spline: 'Method 2', exact: 'the exact method' } as const;
const PROFILE_LABEL = {
  uniform: 'uniform', parabolicEase: 'parabolic ease', sineEase: 'sine ease', custom: 'custom', keyframeTiming: 'keyframe timing',
  constantSpeed: 'constant speed', curvatureLimited: 'slow-in-bends',
} as const;

/** What the speed plot shows, in words that are true for this curve: each Watson's true speed. */
export function speedCaption(d: Derived): { segmentWise: string; controlled: string } {
  const f = segmentWiseFacts(d);
  const c = controlledFacts(d);
  const how = f.jumps ? ', jumping at the keyframes'
    : alike(f.min, f.max) ? ': one speed all along this curve'
      : f.atKeyframes.length === 0 ? ': one segment, so no keyframe in between'
        : alike(f.longest, f.shortest) ? ': no jump at the keyframes, and the segments are the same length here'
          : ': no jump at the keyframes, but every segment takes the same time, long or short';
  const seg = `from ${fmt(f.min, 2)} to ${fmt(f.max, 2)} units/s${how}.`;
  let spd: string;
  const profile = d.doc.profile.kind;
  if (c.ripple < 1e-6 && d.path.method === 'lerp') {
    const chords = chordFacts(d);
    spd = chords.offCurve
      ? `a steady ${fmt(c.mean, 3)} units/s, but along the chords between samples (Method 1), not the curve: up to ${fmt(chords.error, 3)} from where the exact method puts him.`
      : `a steady ${fmt(c.mean, 3)} units/s along the chords between samples (Method 1), which here are the curve itself.`;
  } else if (c.ripple < 1e-6) spd = `a steady ${fmt(c.mean, 3)} units/s (${METHOD_LABEL[d.path.method]}).`;
  else if (profile === 'uniform') {
    const why = d.path.method === 'spline'
      ? `Method 2 lerps t′ between the table's rows, so his speed changes from row to row; more samples per segment, or the exact method, make it steady`
      : d.path.method === 'lerp' ? 'Method 1 runs along the chords between samples' : 'the exact method';
    spd = `from ${fmt(c.min, 2)} to ${fmt(c.max, 2)} units/s under the uniform profile, a ${fmt(100 * c.ripple, 1)} % wobble: ${why}.`;
  } else {
    spd = `from ${fmt(c.min, 2)} to ${fmt(c.max, 2)} units/s, as the ${PROFILE_LABEL[profile]} profile plans${d.path.method === 'spline' ? ', with Method 2\'s row-to-row wobble on top' : ''}.`;
  }
  return { segmentWise: seg, controlled: spd };
}

/** Rows of the path's own table (with segment ends): one more per segment than its samples. */
const pathRows = (d: Derived) => d.curve.segmentCount * (d.doc.samplesPerSegment + 1);

/** The last handle made for each keyframe point, with the view it was placed in. */
const keyHandleCache = new WeakMap<object, { view: string; h: Handle }>();

function keyHandle(k: readonly number[], i: number, frame: Frame, editable: boolean, selected: boolean): Handle {
  const [x, y] = frame.toScreen(k[0]!, k[1]!);
  const name = `Keyframe p${i}`;
  // A graph's keyframes are points of y = f(x), set by its x range and segments: drawn as fixed points, not handles.
  const title = editable ? `${name}: (${fmt(k[0]!, 3)}, ${fmt(k[1]!, 3)})` : `${name}: (${fmt(k[0]!, 3)}, ${fmt(k[1]!, 3)}), a point of the graph; it follows the graph's x range and segments, and cannot be dragged`;
  return { name, x, y, kind: 'key', index: i, title, selected, disabled: !editable, cls: editable ? '' : 'fixed' };
}

/** What the lanes' readout says: their lengths beside the curve's, and where they fold. */
function lanesView(d: Derived, lanes: Lanes | null, width: number | null): ViewModel['lanes'] {
  if (width === null) return null;
  const w = String(Number(width.toPrecision(6)));
  if (!lanes) return { on: true, width: w, text: 'Lanes are drawn for plane curves only.', left: '', right: '', curve: '' };
  const L = lanes.lengths;
  if (!L) return { on: true, width: w, text: 'Lane lengths follow when the drag ends.', left: '', right: '', curve: '' };
  const fold = (side: string, n: number) => (n ? `the ${side} lane folds at ${n} cusp${n === 1 ? '' : 's'} (it lies farther in than the bend's radius)` : '');
  const folds = [fold('left', L.leftFolds), fold('right', L.rightFolds)].filter(Boolean).join('; ');
  const exact = d.path.method === 'exact' ? d.path.length : exactPath(d.curve).length;
  return { on: true, width: w, text: folds ? `${folds[0]!.toUpperCase()}${folds.slice(1)}.` : '', left: fmt(L.left, 4), right: fmt(L.right, 4), curve: fmt(exact, 4) };
}

/** Keyframe crossings drawn as ticks on the speed plot: up to this many inner keyframes (more cannot be told apart). */
export const TICK_KEYS = 64;
const tickMemo = new WeakMap<object, { x: number; label: string }[]>();

/** When the speed-controlled Watson passes each inner keyframe in one playback, from the core's crossings. */
export function keyframeTicks(d: Derived, letter: string): { x: number; label: string }[] {
  const known = tickMemo.get(d.controlled);
  if (known) return known;
  const n = d.curve.segmentCount, dur = d.duration;
  const ticks = n - 1 > TICK_KEYS || !(dur > 0) ? [] : d.controlled.crossings(0, dur)
    .filter((c) => c.kind === 'keyframe' && c.index > 0 && c.index < n && c.time < dur)
    .map((c) => ({ x: c.time / dur, label: `${letter}${(c as { index: number }).index}` }));
  tickMemo.set(d.controlled, ticks);
  return ticks;
}

/** The first normalized time at which the profile reaches s (a scan of 256 steps, then bisection), or null if it never does. */
export function timeAtS(distance: (t: number) => number, s: number): number | null {
  const n = 256;
  if (s <= distance(0)) return 0;
  for (let i = 1; i <= n; i++) {
    if (distance(i / n) < s) continue;
    let lo = (i - 1) / n, hi = i / n;
    for (let k = 0; k < 40; k++) { const mid = (lo + hi) / 2; if (distance(mid) >= s) hi = mid; else lo = mid; }
    return hi;
  }
  return null;
}

/** Where a row of the shown table is on the plots: its s, the segment-wise Watson's time there ((segment + t) / N), the profile's. */
function rowOnPlots(d: Derived, table: SampleTable, normalized: readonly number[] | null, row: number | null) {
  if (row === null || row >= table.rows) return { speed: null, profile: null };
  const s = normalized?.[row] ?? table.normalized[row]!;
  const tau = timeAtS((t) => d.profile.distance(t), s);
  const segment = Math.min(1, (table.segment[row]! + table.t[row]!) / d.curve.segmentCount);
  return { speed: { segment, speed: tau }, profile: tau === null ? null : { t: tau, s } };
}

export function viewModel(state: AppState, d: Derived, lessonV: LessonView | null, sizes: Sizes): ViewModel {
  const doc = state.doc;
  const session = state.session;
  const time = Math.min(session.time, d.duration);
  const playT = Math.min(time, d.duration * (1 - 1e-9));
  const lookupS = doc.lookup ?? d.controlled.sAt(playT);
  const frame = curveFrame(doc.view, sizes.curve.width, sizes.curve.height);
  const L = session.lens.on && !lessonV ? lens(d) : null;
  const shownTable = lessonV?.table ?? d.table;
  const overlay = lessonV?.overlay ?? null;
  // The lane pair (when asked for): measured but during a drag of a long curve (offset paths of their own).
  const lanes = session.lanes !== null && !lessonV ? lanesOf(d.curve, session.lanes, !(state.gesture && d.curve.segmentCount > 200)) : null;
  const scene = curveScene({
    d, frame, time, lookupS, pickedS: session.picked?.s ?? null, overlay,
    lens: L ? { points: L.points, colors: L.colors } : null, table: lessonV?.table ?? null, hover: session.hover?.row ?? null, hoverTo: session.hover?.to ?? null,
    lanes: lanes ? { left: lanes.left, right: lanes.right } : null,
    drag: state.gesture && state.gesture.target !== 'pan' ? state.gesture : null,
  });
  const editable = doc.curve.type !== 'graph';
  const letter = keyLetter(doc.curve.type);

  // A keyframe's handle is the last frame's object while its point, place and view are: a drag of one of
  // 2,000 keyframes makes one handle, not 2,000 (with their titles' numbers written out).
  const view = doc.view, viewKey = `${view.xmin}|${view.xmax}|${view.ymin}|${view.ymax}|${sizes.curve.width}|${sizes.curve.height}|${doc.curve.type}`;
  const keyHandles: Handle[] = doc.keyframes.map((k, i) => {
    const kept = keyHandleCache.get(k), selected = session.selected === i;
    if (kept && kept.view === viewKey && kept.h.index === i && kept.h.selected === selected) return kept.h;
    const h = keyHandle(k, i, frame, editable, selected);
    keyHandleCache.set(k, { view: viewKey, h });
    return h;
  });
  const tangentHandles: Handle[] = doc.curve.type !== 'hermite' ? [] : doc.keyframes.map((k, i) => {
    const m = doc.tangents[i]!;
    const [x, y] = frame.toScreen(k[0] + m[0] / 3, k[1] + m[1] / 3);
    return { name: `Tangent m${i}`, x, y, kind: 'tangent', index: i, title: `Tangent m${i}: (${fmt(m[0], 3)}, ${fmt(m[1], 3)})`, selected: false, disabled: false, cls: 'tangent' };
  });

  const pf = profilePlotFrame(d, sizes.profile.width, sizes.profile.height);
  const tf = Math.min(1, time / d.duration);
  const profileHandles: Handle[] = profileHandleSpecs(d).map((h, i) => ({
    name: h.name, x: pf.x(h.t), y: pf.y(h.s), kind: 'profile', index: i, title: `${h.name}: t = ${fmt(h.t, 3)}, s = ${fmt(h.s, 3)}`,
    selected: false, disabled: !!h.fixed, cls: h.cls,
  }));
  stackHandles(profileHandles);

  const lookup = lookupSteps(d, d.table, lookupS);
  let table: TableView;
  if (lessonV?.rowLimit !== null && lessonV?.rowLimit !== undefined) {
    table = { table: shownTable, highlight: lessonV.rowLimit - 1, follow: true, limit: lessonV.rowLimit, errors: null, countText: '', normalized: null, pending: lessonV.rowLimit < shownTable.rows, hover: null, hoverTo: null, hoverFollow: false };
  } else if (lessonV?.table) {
    table = { table: shownTable, highlight: locate(shownTable, lookupS).index, follow: true, limit: null, errors: null, countText: '', normalized: lessonV.normalized, pending: false, hover: null, hoverTo: null, hoverFollow: false };
  } else {
    // (a lesson step that shows no lookup highlights no rows: nothing on screen would say why those two)
    table = { table: shownTable, highlight: overlay && !overlay.lookup ? -1 : lookup.index, follow: doc.lookup === null || !session.playing, limit: null, errors: L ? L.rowErrors : null, countText: '', normalized: null, pending: false, hover: null, hoverTo: null, hoverFollow: false };
  }
  table.hover = session.hover && session.hover.row < table.table.rows ? session.hover.row : null;
  table.hoverTo = table.hover !== null && session.hover!.to !== undefined && session.hover!.to < table.table.rows ? session.hover!.to : null;
  table.hoverFollow = session.hover?.from === 'curve';
  const chartPaused = !!state.gesture && !hasErrorChart(d.curve);
  // The Unrolled curve (step 4): the shown table straightened, the lookup of s revealed step by step (and the
  // table marks the two rows once the first step is shown), Watson's s once the playback has started.
  const reveal = state.lesson?.reveal ?? 0;
  const unrolled = lessonV?.figures.includes('unrolled')
    ? unrolledOf(d.curve, table.table, table.normalized, doc.lookup ?? 0.7, session.playing || time > 0 ? d.controlled.sAt(playT) : null,
      (c) => (doc.curve.type === 'bezier' ? `b${3 * c}` : doc.curve.type === 'graph' ? '' : doc.curve.closed && c === d.curve.segmentCount ? `${letter}0` : `${letter}${c}`)) : null;
  if (unrolled && reveal >= 1) table.highlight = unrolled.lookup.i;
  const marked = rowOnPlots(d, table.table, table.normalized, table.hover);
  const shownRows = Math.min(table.table.rows, table.limit ?? Infinity);
  table.countText = shownRows < table.table.rows ? `${shownRows} of ${table.table.rows} rows` : `${shownRows} rows`;

  const a = d.segmentWise.paramAt(playT), b = d.controlled.paramAt(playT);
  const lengthNote = d.path.method === 'exact' ? fmt(d.path.length, 6) : `sum of chords, ${fmt(d.path.length, 4)}`;
  const drawn = { ticks: !overlay || overlay.ticks, segment: !overlay || overlay.watsons !== 'none', speed: !overlay || overlay.watsons === 'both' };

  return {
    doc,
    derived: d,
    bar: {
      preset: presetOf(doc) ?? '',
      /** The document's title, marked once a preset's curve has been edited (the PNG's legend says it). */
      title: editedPreset(doc) ? `${doc.title} (edited)` : doc.title,
      lessonLabel: state.lesson ? 'Leave lesson' : 'Lesson',
      lessonPressed: !!state.lesson,
      canUndo: state.past.length > 0,
      canRedo: state.future.length > 0,
    },
    message: session.message,
    saveError: session.persistence.saveError,
    lesson: lessonV,
    controls: {
      curveType: doc.curve.type,
      ends: doc.curve.ends,
      endsDisabled: !(['catmullRom', 'centripetal', 'chordal'] as string[]).includes(doc.curve.type) || doc.curve.closed,
      closed: doc.curve.closed,
      closedDisabled: doc.curve.type === 'graph',
      spp: String(doc.samplesPerSegment),
      sppNote: doc.method === 'exact' ? 'The exact method places Watson by quadrature, not by the rows: samples per segment change the table only. Under Method 1 or 2 they change his motion.' : null,
      sppMax: maxSamplesPerSegment(doc.keyframes.length),
      sppSlider: String(Math.min(64, doc.samplesPerSegment)),
      segmentEnds: doc.segmentEnds,
      method: doc.method,
      profileKind: doc.profile.kind,
      lensOn: session.lens.on,
      physical: doc.profile.kind === 'constantSpeed' ? 'speed' : doc.profile.kind === 'curvatureLimited' ? 'limits' : 'none',
      speed: String(doc.profile.speed), maxLateral: String(doc.profile.maxLateral), maxAccel: String(doc.profile.maxAccel),
      notice: [d.notice, d.profileError].filter(Boolean).join(' '),
      // The rows of the table on screen; the path's own table, which keeps every segment's end, only when it differs.
      stats: `${count(d.curve.segmentCount, 'segment')} · ${count(d.table.rows, 'row')}${d.table.rows !== pathRows(d) ? ` (the path looks up ${pathRows(d)}, with segment ends)` : ''} · length ${lengthNote}`,
    },
    // Rows made when the table shows them (it shows the rows in view): not 2,000 rows of text each frame.
    keyframes: {
      count: doc.keyframes.length,
      selected: session.selected,
      row: (i: number): KeyRow => {
        const k = doc.keyframes[i]!;
        return {
          label: `${letter}${i}`, x: ROUND(k[0]), y: ROUND(k[1]), fullX: String(k[0]), fullY: String(k[1]),
          editable, removable: editable && doc.keyframes.length > 2, selected: session.selected === i,
        };
      },
    },
    frame,
    scene,
    handles: [...keyHandles, ...tangentHandles],
    dense: doc.keyframes.length > 40,
    legend: drawn,
    samplesLegend: lessonV?.table ? printedSamplesLegend(d, lessonV.table) : 'samples',
    lens: L ? lensView(d, L, session.lens.eps, !!state.gesture) : null,
    lanes: lanesView(d, lanes, session.lanes),
    figures: {
      // m is null while a keyframe is dragged outside the lesson: beside the Lookup panel the figure keeps its last
      // picture, dimmed, and says it follows when the drag ends (drawing it every frame cost the slow-in-bends
      // drag on the lecture's curve 1.5 ms a frame, past the frame's 16.7); in the lesson it follows live.
      magnifier: !lessonV || lessonV.figures.includes('magnifier')
        ? { m: state.gesture && state.gesture.target !== 'pan' && !lessonV ? null : magnifierOf(d, lookupS) } : null,
      // (a chart builds 14 tables: 8 ms on the lecture's curve, 110-160 ms on 2,000 keyframes; not every frame of a drag)
      chart: lessonV?.figures.includes('chart') && !chartPaused ? errorChartOf(d.curve) : null,
      lensChart: L && !chartPaused ? errorChartOf(d.curve) : null,
      chartPaused,
      n: doc.samplesPerSegment,
      curveScale: frame.scale,
      show: lessonV ? lessonV.figures : 'magnifier',
      unrolled, reveal,
    },
    playback: {
      playing: session.playing, time, duration: d.duration, loop: doc.loop,
      timeText: `${time.toFixed(2)} s / ${d.duration.toFixed(2)} s`, durationText: timedByCurve(doc.profile.kind) ? d.duration.toFixed(3) : String(doc.duration),
      durationFixed: timedByCurve(doc.profile.kind),
    },
    readouts: {
      seg: { segment: String(a.segment), t: fmt(a.t, 3), speed: fmt(segmentWiseSpeed(d, playT), 3) },
      spd: {
        segment: String(b.segment), t: fmt(b.t, 3), s: fmt(d.controlled.sAt(playT), 3), speed: fmt(controlledSpeed(d, playT), 3), planned: fmt(Math.abs(plannedSpeed(d, playT)), 3),
        backward: controlledBackward(d, playT),
        limit: d.plan ? fmt(d.plan.limitAt(d.controlled.distanceAt(playT)), 3) : null,
      },
    },
    // The legend's low end is step 10's number (lowestLimit), at its digits: not the least of the 600 colour samples.
    limitLegend: scene.limits ? { lo: fmt(lowestLimit(d) ?? scene.limits.lo, 4), hi: fmt(scene.limits.hi, 3), ramp: rampOf() } : null,
    speedPlot: { series: speedSeries(d), playhead: tf, ...speedCaption(d), show: { segment: drawn.segment || !drawn.speed, speed: drawn.speed }, seconds: d.duration, hover: marked.speed, ticks: drawn.speed ? keyframeTicks(d, letter) : [] },
    profile: { frame: pf, plot: profilePlot(d), playhead: tf, handles: profileHandles, formula: formula(d, tf), warnings: d.check.problems, hover: marked.profile },
    lookup: {
      // Written for people: a pick's s (0.5574567407521672) at 6 decimals; the document keeps it whole.
      value: doc.lookup === null ? lookupS.toFixed(4) : plain(doc.lookup, 6), follow: doc.lookup === null, steps: lookup.steps, rows: [lookup.index, lookup.index + 1],
      // The note about a pick stays while the lookup is the picked s: Undo takes both back (it left the note).
      picked: session.picked && doc.lookup === session.picked.s ? `Picked on the curve: arc length ${fmt(session.picked.s * d.path.length, 4)} of ${fmt(d.path.length, 4)}, so s = ${fmt(session.picked.s, 4)}.` : null,
    },
    table,
  };
}
