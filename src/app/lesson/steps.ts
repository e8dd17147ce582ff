/**
 * Lesson mode: the lecture's sequence, one step per screen, as data. Each step names the document it loads,
 * which views it shows, what the curve canvas draws, its controls (as Actions), and its explanation as blocks
 * of text whose numbers are computed by the core as they are shown. The only typed numbers are the
 * lecture's printed table (lectureData.ts). No DOM here: the views render what this describes.
 */
import {
  arcLengthPath, locate, parabolicEase, paramAt, pointAtLerp, pointAtSpline, sampleTableFromRows, sineEase, type SampleTable,
} from 'arcpace';
import { createDerive, type Derived } from '../derive/derive.js';
import { alike, chordFacts, controlledFacts, segmentWiseFacts, tightestBend, type SegmentWiseFacts } from '../derive/facts.js';
import { fmt, fmtPoint, plain, sci } from '../derive/format.js';
import { convergenceOf, exactPath } from '../derive/reference.js';
import type { CurveOverlay } from '../derive/lessonView.js';
import { K, S, type Block, type Part } from '../derive/text.js';
import { buildCurve } from '../model/curve.js';
import { fitView, type Doc, type Point } from '../model/doc.js';
import { PRESETS } from '../model/presets.js';
import type { Action, Edit } from '../update/actions.js';
import { LECTURE_NORMALIZED, LECTURE_ROWS, LECTURE_ROWS_WITH_ENDS, LECTURE_SAMPLE_WITH_ENDS } from './lectureData.js';

export interface LessonContext {
  /** Normalized time of the playhead, 0 … 1. */
  time: number;
  /** Rows revealed so far (the row-by-row step). */
  rows: number;
  /** The Predict prompt's state: the choice made, and whether the answer is shown (none made, not shown, if left out). */
  predict?: { choice: number | null; shown: boolean };
  /** The Unrolled curve's lookup steps shown (0 … 3; 0 if left out). */
  reveal?: number;
  /** Whether the playback is running. */
  playing?: boolean;
}

export interface LessonButton { label: string; action: Action; pressed?: boolean; disabled?: boolean; id?: string }
export type { CurveOverlay };

export type LessonControl =
  | { kind: 'buttons'; label: string; buttons: LessonButton[]; prompt?: string }
  | { kind: 'slider'; id: string; label: string; min: number; max: number; step?: number; value: number; toAction: (value: number) => Action };

export interface LessonStep {
  slug: string;
  title: string;
  /** The app views the step needs: any of 'playback', 'profile', 'lookup', 'table'. */
  show: string;
  /** The figures beside them: any of 'magnifier' (the looked-up point enlarged), 'chart' (error against samples per segment). */
  figures?: string;
  doc(): Doc;
  overlay: CurveOverlay;
  /** The table the Sample table shows instead of the document's (the lecture's printed one). */
  table?: () => SampleTable;
  /** The Normalized column as the lecture prints it, shown instead of the table's own quotient. */
  normalized?: () => readonly number[];
  /** Reveal the table row by row. */
  rowByRow?: boolean;
  controls?(d: Derived, ctx: LessonContext): LessonControl[];
  /** What a new value of a number scrubbed in the text does (the Part's scrub id), or null for none of its own. */
  scrub?(d: Derived, id: string, value: number): Edit | null;
  text(d: Derived, ctx: LessonContext): Block[];
}

const FULL: CurveOverlay = { rows: null, chords: false, watsons: 'both', lookup: true, ticks: true };

const memo = <T>(make: () => T): (() => T) => {
  const box: { value?: T } = {};
  return () => ('value' in box ? box.value! : (box.value = make()));
};
export const printedTable = memo(() => sampleTableFromRows(LECTURE_ROWS));
export const printedTableWithEnds = memo(() => sampleTableFromRows(LECTURE_ROWS_WITH_ENDS));
/** The lecture's own curve, on which its printed tables are read (whatever curve is on screen now). */
const lectureCurve = memo(() => buildCurve(PRESETS.lecture.make()).curve);
const LECTURE_KEYS = PRESETS.lecture.make().keyframes.length;

/** Whether the curve is the lecture's kind: uniform Catmull-Rom, open, with duplicated ends (the matrix form's). */
const lectureKind = (doc: Doc) => doc.curve.type === 'catmullRom' && doc.curve.ends === 'duplicate' && !doc.curve.closed;


/** The arc length steps 5 and 6 look up: the document's (0.7 in the lecture), a number the reader scrubs. */
const lookupOf = (d: Derived): number => d.doc.lookup ?? 0.7;
const lookupScrub = (s: number): Part => S('lookup-scrub', plain(s, 4), { id: 'lookup', label: 'Arc length looked up', min: 0, max: 1, step: 0.01, value: s });
const scrubLookup = (_d: Derived, id: string, value: number): Edit | null => (id === 'lookup' ? { type: 'lookup', value } : null);

const sample = (t: SampleTable, r: number) => t.samples.subarray(r * t.dimension, r * t.dimension + 2);

// ---------------------------------------------------------------------------------------------------------
// Documents the steps load.

function lectureDoc(change: (d: Doc) => void = () => {}): Doc {
  const d = PRESETS.lecture.make();
  d.title = 'Lesson: lecture example';
  d.samplesPerSegment = 4;
  d.lookup = 0.7;
  change(d);
  return d;
}

function cosDoc(): Doc {
  const d = PRESETS.cos.make();
  d.title = 'Lesson: cos(x)';
  // One segment of y = cos(x) over [0, 2π], so the samples per segment are the samples of the whole curve.
  d.curve = { ...d.curve, graph: { ...d.curve.graph, segments: 1 } };
  d.keyframes = [[0, 1], [2 * Math.PI, 1]];
  d.tangents = [[Math.PI, 0], [Math.PI, 0]];
  d.profile = { ...d.profile, times: [0, 1] };
  d.samplesPerSegment = 4;
  d.segmentEnds = false;
  // Summed chords, the lecture's way of measuring.
  d.method = 'spline';
  d.lookup = null;
  const pts: Point[] = Array.from({ length: 65 }, (_, i) => [(2 * Math.PI * i) / 64, Math.cos((2 * Math.PI * i) / 64)]);
  d.view = fitView(pts);
  return d;
}

/** Catmull-Rom's four influences for segment c, with the lecture's duplicated ends. */
function influences(c: number, keys: number): string {
  const idx = [c - 1, c, c + 1, c + 2].map((i) => Math.max(0, Math.min(keys - 1, i)));
  return idx.map((i) => `p${i}`).join(' ');
}

const withProfile = (d: Derived, kind: Doc['profile']['kind'], handles?: Point[]): Doc['profile'] =>
  ({ ...d.doc.profile, kind, ...(handles ? { handles } : {}) });

/** Buttons that each put one profile on; the one on show is pressed. */
function profileButtons(d: Derived, options: { label: string; profile: Doc['profile'] }[]): LessonControl[] {
  const now = JSON.stringify(d.doc.profile);
  return [{
    kind: 'buttons',
    label: 'Profiles to try',
    buttons: options.map((o) => ({ label: o.label, action: { type: 'profile', profile: o.profile }, pressed: JSON.stringify(o.profile) === now })),
  }];
}

// ---------------------------------------------------------------------------------------------------------
// Sentences computed from the curve on screen.

/**
 * How the summed chords close in on the true length, said from the numbers: the smallest n from which each
 * doubling cuts the shortfall by at least 3.5 (a second-order rule cuts it by 4), and any counts that give
 * the same length as the count before them.
 */
/**
 * What the sine ease does with its acceleration, computed from the profiles: each ramp is a quarter sine, so
 * the acceleration meets the cruise smoothly at t1 and t2, but it starts at full slope, so the acceleration
 * jumps at the two ends (and further than the parabolic ease's with the same t1 and t2).
 */
export function sineSentence(t1: number, t2: number): string {
  const h = 1e-7;
  const sine = sineEase(t1, t2), parabola = parabolicEase(t1, t2);
  const head = `Sine ease (t1 = ${fmt(t1, 2)}, t2 = ${fmt(t2, 2)}): like the parabolic ease, with each velocity ramp a quarter sine.`;
  if (t1 === 0 && t2 === 1) return `${head} With t1 = 0 and t2 = 1 there are no ramps: it is the uniform profile.`;
  const start = t1 > 0 ? `jumps from 0 to ${fmt(sine.velocity(h) / h, 2)} at the start` : 'is infinite at the start, where it sets off at full speed at once';
  const end = t2 < 1 ? `from −${fmt(sine.velocity(1 - h) / h, 2)} to 0 at the end` : 'is infinite at the end, where it stops at once';
  const flat = t1 > 0 ? parabola.velocity(h) / h : parabola.velocity(1 - h) / h;
  const joins = t1 < t2 ? 'where the ramps meet the cruise (at t1 and t2)' : 'where the two ramps meet (there is no cruise)';
  return `${head} The acceleration changes smoothly ${joins}, but not at the ends: it ${start}, and ${t2 < 1 ? `jumps ${end}` : end} (in distance per time², the whole curve and the whole time each 1; the parabolic ease with these t1 and t2 accelerates at a steady ${fmt(flat, 2)} on its ramp${t1 > 0 && t2 < 1 ? 's' : ''}).`;
}

/**
 * What the lecture's slide says of a row, against the row computed here: a value that agrees to the four
 * decimals shown is said to agree (row 0 is p0 at arc length 0; a keyframe row's sample is the keyframe),
 * the others are the slide's estimates, with the computed value beside them.
 */
export function lectureRowNote(lec: { arcLength: number; sample: readonly number[] }, arc: number, at: ArrayLike<number>): Part[] {
  const same = (a: number, b: number) => fmt(a, 4) === fmt(b, 4);
  const arcSame = same(lec.arcLength, arc), sampleSame = same(lec.sample[0]!, at[0]!) && same(lec.sample[1]!, at[1]!);
  const says = ['The lecture\'s slide gives this row as arc length ', fmt(lec.arcLength, 4), ' and sample ', fmtPoint(lec.sample, 4)];
  if (arcSame && sampleSame) return [...says, ': both as computed here.'];
  if (sampleSame) return [...says, ': the sample as computed here (the curve passes through its keyframes), the arc length an estimate for the slide (computed: ', fmt(arc, 4), ').'];
  if (arcSame) return [...says, ': the arc length as computed here, the sample an estimate for the slide (computed: ', fmtPoint(at, 4), ').'];
  return [...says, ': estimates made for the slide, not computed values (computed: ', fmt(arc, 4), ' and ', fmtPoint(at, 4), ').'];
}

/**
 * How steady a speed is, in words: the same at every step of time to rounding (fastest − slowest under 1e-9 of
 * the mean), or by how many per cent it varies.
 */
function steadily(ripple: number): Part[] {
  if (ripple === 0) return [', the same at every moment (fastest − slowest: ', K('controlled-ripple', '0'), ')'];
  if (ripple < 1e-9) return [', the same at every moment to rounding (fastest − slowest: ', K('controlled-ripple', sci(ripple)), ' of the speed)'];
  return [', varying by ', K('controlled-ripple', sci(ripple)), ' of itself (', fmt(100 * ripple, 2), ' %)'];
}

/** Method 2's wobble for this document at 4, 8 and 16 samples per segment (memoized by document). */
const method2Ripples = new WeakMap<Doc, number[]>();
const RIPPLE_COUNTS = [4, 8, 16] as const;

/**
 * Under the exact method more samples per segment change nothing Watson does (it does not read the rows):
 * said, with what they do under Method 2, measured on this curve by the caption's own definition.
 */
function samplesNote(d: Derived): Block {
  let r = method2Ripples.get(d.doc);
  if (!r) {
    r = RIPPLE_COUNTS.map((n) => controlledFacts(createDerive()({ ...d.doc, method: 'spline', samplesPerSegment: n })).ripple);
    method2Ripples.set(d.doc, r);
  }
  const pct = r.map((x, i) => [K(`m2-ripple-${RIPPLE_COUNTS[i]}`, fmt(100 * x, 1)), ' % at ', String(RIPPLE_COUNTS[i])]);
  return { note: ['More samples per segment do not smooth this Watson: the exact method does not read the table\'s rows, so he is as steady at 4 as at 16. They matter under Method 2, whose wobble here is ',
    ...pct[0]!, ', ', ...pct[1]!, ' and ', ...pct[2]!, ' samples per segment.'] };
}

/** A finer table to compare with: 16 samples per segment, or twice as many as `n` from 16 on. */
const finer = (n: number): number => (n < 16 ? 16 : 2 * n);

export function convergenceNote(curve: Derived['curve'], exact: number): string {
  const c = convergenceOf(curve);
  const short = c.map((x) => exact - x.sum);
  let from = -1;
  for (let i = c.length - 2; i >= 0; i--) {
    if (short[i + 1]! > 0 && short[i]! / short[i + 1]! >= 3.5) from = i; else break;
  }
  const same: string[] = [];
  for (let i = 1; i < c.length; i++) if (Math.abs(c[i]!.sum - c[i - 1]!.sum) <= 1e-12 * exact) same.push(`${c[i - 1]!.n} and ${c[i]!.n}`);
  const rule = from >= 0 ? `From ${c[from]!.n} chords on, each doubling cuts the shortfall to about a quarter.` : 'Each doubling of the chords cuts the shortfall.';
  return same.length ? `${rule} (${same.join(', ')} chords give the same length here: the same zigzag, twice.)` : rule;
}

/** Whether the segment-wise speed jumps at the keyframes, said for this curve. */
export function continuity(d: Derived, f: SegmentWiseFacts): Block {
  if (f.atKeyframes.length === 0) return { note: ['With one segment there is no keyframe in between: the speed changes inside the segment only.'] };
  if (f.jumps) {
    const [k, [a, b]] = f.atKeyframes.map((v, i) => [i, v] as const).reduce((x, y) => (Math.abs(y[1][0] - y[1][1]) > Math.abs(x[1][0] - x[1][1]) ? y : x));
    return { p: ['On this curve his speed jumps at the keyframes: at p', String(d.curve.closed ? (k + 1) % d.curve.segmentCount : k + 1), ' from ', K('jump-before', fmt(a, 2)), ' to ', K('jump-after', fmt(b, 2)), ' units/s at once.'] };
  }
  const cr = d.doc.curve.type === 'catmullRom' || d.doc.curve.type === 'centripetal' || d.doc.curve.type === 'chordal';
  const [a] = f.atKeyframes[0]!;
  const averagesDiffer = !alike(f.longest, f.shortest);
  const after = alike(f.min, f.max) ? ' It is the same everywhere on this curve.'
    : averagesDiffer ? ' It changes inside the segments, and from one segment\'s average to the next.'
      : ' It changes inside the segments, though their averages are the same.';
  return {
    p: ['His speed does not jump at the keyframes: ', cr ? 'a Catmull-Rom curve is C¹, so' : 'this curve is smooth there, so', ' the speed is the same on both sides of each one (', K('speed-at-p1', fmt(a, 4)), ' units/s at p1).', after],
  };
}

/** The Catmull-Rom matrix form, p(t) = ½·[1 t t² t³]·M·[pc−1 pc pc+1 pc+2]ᵀ, with this row's numbers. */
export function matrixForm(d: Derived, c: number, t: number): Block {
  const M = [[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]];
  const T = [1, t, t * t, t * t * t];
  const w = [0, 1, 2, 3].map((j) => 0.5 * T.reduce((sum, ti, i) => sum + ti * M[i]![j]!, 0));
  const keys = d.keyframes.length;
  const idx = [c - 1, c, c + 1, c + 2].map((i) => Math.max(0, Math.min(keys - 1, i)));
  const p = [0, 1].map((a) => idx.reduce((sum, k, j) => sum + w[j]! * d.doc.keyframes[k]![a]!, 0));
  const row = (r: number[]) => `[${r.map((x) => String(x).padStart(2)).join(' ')}]`;
  return {
    caption: 'Catmull-Rom as a matrix',
    lines: [
      ['p(t) = ½ · [1  t  t²  t³] · M · [pc−1  pc  pc+1  pc+2]ᵀ'],
      [`M = ${M.map(row).join(' ')}`],
      ['t = ', fmt(t, 2), ': ½·[1  ', fmt(T[1]!, 4), '  ', fmt(T[2]!, 4), '  ', fmt(T[3]!, 6), ']·M = weights ', K('weights', `(${w.map((x) => fmt(x, 6)).join(', ')})`)],
      ['p = ', w.map((x, j) => `${fmt(x, 4)}·p${idx[j]}`).join(' + '), ' = ', K('matrix-point', fmtPoint(p, 4))],
    ],
  };
}

/** How the lecture wrote its Normalized column (which is not one rule), counted from its numbers. */
export function printedRule(): Block {
  const total = LECTURE_ROWS[LECTURE_ROWS.length - 1]!.arcLength;
  let rounded = 0, truncated = 0, both = 0;
  const ex: { t?: [number, number]; r?: [number, number] } = {};
  LECTURE_ROWS.forEach((row, i) => {
    const v = row.arcLength / total, printed = LECTURE_NORMALIZED[i]!;
    const r = Number(v.toFixed(4)) === printed, t = Math.floor(v * 1e4 + 1e-9) / 1e4 === printed;
    if (r && t) both++;
    else if (r) { rounded++; ex.r ??= [v, printed]; } else if (t) { truncated++; ex.t ??= [v, printed]; }
  });
  const six = (x: number) => x.toFixed(6), four = (x: number) => x.toFixed(4);
  return {
    note: [
      'The Normalized column here is the lecture\'s, as printed. It follows no one rule: of its ', String(LECTURE_ROWS.length), ' values, ',
      K('printed-truncated', String(truncated)), ' are cut off (', ex.t ? `${six(ex.t[0])} → ${four(ex.t[1])}` : '', '), ',
      K('printed-rounded', String(rounded)), ' rounded (', ex.r ? `${six(ex.r[0])} → ${four(ex.r[1])}` : '', '), and ', String(both), ' the same either way.',
    ],
  };
}

// ---------------------------------------------------------------------------------------------------------
// Predict before you see (steps 2 and 7): a question about where Watson will be at a given time, choices to
// pick from (no score), and "Show me", which puts the playhead there and says the answer, computed.

interface Prediction { question: string; time: number; choices: string[]; answer: Part[] }

const NO_PREDICTION = { choice: null, shown: false };

/** The prompt: its choices and "Show me"; once shown, the choice made (pressed) and "Ask again". */
function predictControl(p: Prediction, ctx: LessonContext): LessonControl {
  const now = ctx.predict ?? NO_PREDICTION;
  if (now.shown) {
    const chosen = now.choice !== null && p.choices[now.choice] ? [{ label: p.choices[now.choice]!, action: { type: 'lessonPredict', choice: now.choice, shown: true } as Action, pressed: true }] : [];
    return { kind: 'buttons', label: 'Predict', prompt: `Predict: ${p.question}`, buttons: [...chosen, { label: 'Ask again', id: 'lesson-predict-again', action: { type: 'lessonPredict', choice: null, shown: false } }] };
  }
  return {
    kind: 'buttons', label: 'Predict', prompt: `Predict: ${p.question}`,
    buttons: [
      ...p.choices.map((label, i): LessonButton => ({ label, action: { type: 'lessonPredict', choice: i, shown: false }, pressed: now.choice === i })),
      { label: 'Show me', id: 'lesson-predict-show', action: { type: 'lessonPredict', choice: now.choice, shown: true, time: p.time } },
    ],
  };
}

/** The answer, first in the step's text once shown (next to the prompt). */
function predictBlocks(p: Prediction | null, ctx: LessonContext): Block[] {
  return p && (ctx.predict ?? NO_PREDICTION).shown ? [{ p: [K('predict-answer-head', 'The answer: '), ...p.answer] }] : [];
}

/** Curves that pass through their keyframes, so the end of segment k is keyframe p(k+1). */
const throughKeys = (d: Derived) => ['catmullRom', 'centripetal', 'chordal', 'hermite', 'polyline'].includes(d.doc.curve.type);

/** Step 2: after 1/N of the time the segment-wise Watson has done segment 0, wherever 1/N of the length is. */
export function segmentWisePrediction(d: Derived): Prediction | null {
  const N = d.curve.segmentCount, L = d.path.length;
  if (N < 2 || !(L > 0)) return null;
  // (1.2 s of 6 s with 5 segments is 0.99999… of a segment in doubles: a hair later, so he is drawn at p1)
  const T = d.segmentWise.paramAt(d.duration / N).segment >= 1 ? d.duration / N : (d.duration / N) * (1 + 1e-12);
  const end = throughKeys(d) ? 'p1' : 'the end of segment 0';
  const share = d.segmentStarts[1]!;
  const where = Math.abs(share - 1 / N) < 5e-5 ? [`, so ${end} is also 1/${N} of the way along.`]
    : share > 1 / N ? [`, so s = ${plain(1 / N, 4)} comes before ${end}.`]
      : [`, so s = ${plain(1 / N, 4)} lies beyond ${end}.`];
  return {
    question: `at ${fmt(T, 2)} s (1/${N} of the ${fmt(d.duration, 1)} s), where will Watson be?`,
    time: T,
    choices: [`At ${end}`, `1/${N} of the way along the curve`, 'Somewhere else'],
    answer: [`at ${end}, `, K('predict-point', fmtPoint(d.curve.point(1, 0), 4)), `: each of the ${N} segments takes 1/${N} of the time. Segment 0 is `,
      K('predict-share', fmt(100 * share, 1)), ' % of the length', ...where],
  };
}

/** Step 7: at half the time the speed-controlled Watson is halfway along the curve; the segment-wise one is where half the segments end. */
export function controlledPrediction(d: Derived): Prediction | null {
  const L = d.path.length;
  if (!(L > 0)) return null;
  const T = d.duration / 2;
  const s = d.controlled.sAt(Math.min(T, d.duration * (1 - 1e-9)));
  const at = d.path.pointAt(s);
  // The segment-wise Watson at half the time: segment floor(N/2), t the rest (as the app plays him).
  const { segment: c, t } = d.segmentWise.paramAt(T);
  const segS = d.path.sAt(c, t);
  const segAt = d.curve.point(c, t);
  const segWhere = t === 0 ? (throughKeys(d) ? `at p${c}` : `at the start of segment ${c}`) : `at t = ${fmt(t, 2)} of segment ${c}`;
  const method = d.doc.method === 'exact' ? '' : ` (where ${d.doc.method === 'lerp' ? 'Method 1' : 'Method 2'} draws him)`;
  return {
    question: `at ${fmt(T, 2)} s, half the time, where will the speed-controlled Watson be?`,
    time: T,
    choices: ['Halfway along the curve', 'Where the segment-wise Watson is', 'Somewhere else'],
    answer: ['halfway along the curve, s = ', K('predict-s', fmt(s, 4)), ', at ', K('predict-point', fmtPoint(at, 4)), method, ': equal times, equal distances. The segment-wise Watson is ', segWhere, ', ',
      fmtPoint(segAt, 4), ', s = ', K('predict-seg-s', fmt(segS, 4)),
      Math.abs(segS - 0.5) < 5e-5 ? ': the same place, as half the segments are half the length here.' : ': elsewhere, as half the segments are not half the length.'],
  };
}

// ---------------------------------------------------------------------------------------------------------
// The steps.

/**
 * Step 10's sentence on where the curve is slowest, by whichever limit binds there: a corner of the curve (the
 * plan must stop: its limit is 0), the tightest bend's √(a_lat / κ), or the top speed when even that bend
 * allows more.
 */
function bendSentence(d: Derived, bend: { kappa: number; s: number }, bendLimit: number): Block {
  const p = d.doc.profile;
  const plan = d.plan!;
  const L = d.path.length;
  // Corners (a polyline's keyframes, a curve turning back inside a segment) and cusps: the plan stops there.
  if (plan.corners.length > 0) {
    const corner = plan.corners[0]! / L;
    const more = plan.corners.length > 1 ? [' (and ', String(plan.corners.length - 1), ' more)'] : [];
    return { p: ['This curve has a corner at s = ', K('corner-s', fmt(corner, 3)), ...more, ': no speed can take it, so the plan stops there (its limit is ', K('limit-at-bend', '0'), ' units/s).'] };
  }
  if (!(bend.kappa > 0)) return { p: ['This curve does not bend, so the top speed ', K('limit-at-bend', fmt(p.speed, 4)), ' units/s is its only limit.'] };
  const where = ['The tightest bend of this curve has κ = ', K('kappa-max', fmt(bend.kappa, 4)), ' (radius ', fmt(1 / bend.kappa, 4), ') at s = ', fmt(bend.s, 3), ': there √(a_lat / κ) = √(', fmt(p.maxLateral, 3), ' / ', fmt(bend.kappa, 4), ') = '];
  return bendLimit < p.speed
    ? { p: [...where, K('limit-at-bend', fmt(bendLimit, 4)), ' units/s, under the top speed ', fmt(p.speed, 3), ': the bend sets the limit.'] }
    : { p: [...where, K('bend-allows', fmt(bendLimit, 4)), ' units/s, more than the top speed ', K('limit-at-bend', fmt(p.speed, 3)), ': even there the top speed is the limit, and Watson slows only to start and stop.'] };
}

/** What Watson does where the curve limits him, for step 10's note. */
function stopsOrBrakes(d: Derived, bend: { kappa: number }, bendLimit: number): string {
  if (d.plan!.corners.length > 0) return 'stops at each corner and speeds up after it';
  if (bend.kappa > 0 && bendLimit < d.doc.profile.speed) return 'brakes before each tight bend and speeds up after it';
  return 'speeds up to at most the top speed and brakes only to stop at the end';
}

export const STEPS: readonly LessonStep[] = [
  {
    slug: 'arc-length',
    title: 'Arc length by sampling',
    show: '',
    doc: cosDoc,
    overlay: { rows: null, chords: true, watsons: 'none', lookup: false, ticks: false },
    controls: (d) => [{
      kind: 'slider', id: 'lesson-samples', label: 'Number of chords', min: 1, max: 256, value: d.doc.samplesPerSegment,
      toAction: (value) => ({ type: 'samplesPerSegment', value }),
    }],
    text(d) {
      const n = d.table.rows - 1;
      const sum = d.table.totalLength;
      const exact = exactPath(d.curve).length;
      return [
        { p: ['Sample y = cos(x) from 0 to 2π and add up the straight distances (chords) between neighbouring samples: arclength(sᵢ) = ‖sᵢ − sᵢ₋₁‖ + arclength(sᵢ₋₁), with arclength(s₀) = 0.'] },
        { p: [K('samples', String(d.table.rows)), ' samples, ', K('chords', String(n)), ' chords: ', K('sum', fmt(sum, 6)), '. The true length (adaptive quadrature) is ', K('exact', fmt(exact, 6)), ': the chords fall short by ', K('shortfall', fmt(exact - sum, 6)), ' (', K('shortfall-pct', exact > 0 ? fmt((100 * (exact - sum)) / exact, 3) : '0'), ' %), as a chord is never longer than the arc it cuts.'] },
        {
          caption: 'More samples, closer to the true length',
          head: ['chords', 'summed length', 'short by'],
          rows: convergenceOf(d.curve).map((c) => [String(c.n), fmt(c.sum, 6), fmt(exact - c.sum, 6)]),
        },
        { note: ['Move the slider: the dots are the samples, the lines their chords. ', convergenceNote(d.curve, exact)] },
      ];
    },
  },
  {
    slug: 'problem',
    title: 'The speed control problem',
    show: 'playback',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; }),
    overlay: { ...FULL, watsons: 'segment', lookup: false },
    controls: (d, ctx) => { const p = segmentWisePrediction(d); return p ? [predictControl(p, ctx)] : []; },
    text(d, ctx) {
      const f = segmentWiseFacts(d);
      const rows: Part[][] = f.lengths.map((len, k) => [String(k), fmt(len, 4), fmt(f.perSegment, 3), K(`seg-avg-${k}`, fmt(f.averages[k]!, 4))]);
      const N = d.curve.segmentCount;
      const equal = alike(f.longest, f.shortest);
      const type = d.doc.curve.type;
      const formula = type === 'catmullRom' || type === 'centripetal' || type === 'chordal' ? 'p = CatmullRom(pc−1, pc, pc+1, pc+2, t)' : 'p = segment c of the curve at t';
      const lengths = N === 1 ? ' Here there is one segment, so it takes the whole playback.'
        : equal ? ' Here the segments happen to be the same length: drag a keyframe to change that.'
          : ' But the segments are not the same length.';
      const range: Part[] = ['His speed ranges from ', K('min-speed', fmt(f.min, 2)), ' to ', K('max-speed', fmt(f.max, 2)), ' units/s.'];
      const ratio: Part[] = N === 1 || equal ? []
        : f.shortest === 0 ? [' One segment has no length at all: he stands still there for ', fmt(f.perSegment, 2), ' s, as long as the longest segment takes.']
          : [' The longest segment takes as long as the shortest, though it is ', K('length-ratio', fmt(f.lengthRatio, 2)), ' times as long: its average speed is ', K('speed-ratio', fmt(f.lengthRatio, 2)), ' times as high.'];
      return [
        ...predictBlocks(segmentWisePrediction(d), ctx),
        { p: ['Played segment by segment, Watson spends the same time on every segment: ', formula, ', with c = floor(u·N) and t the rest.', lengths] },
        { caption: 'Segment-wise playback, from the core', head: ['segment', 'length', 'time (s)', 'average speed'], rows },
        { p: [...range, ...ratio] },
        continuity(d, f),
        { note: ['Press Play. The ghost trail marks where he is at equal steps of time: far apart where he runs, close together where he crawls. The plot below the canvas is his true speed, in units/s, over the seconds of the playback.'] },
      ];
    },
  },
  {
    slug: 'table',
    title: 'Building the sample table, row by row',
    show: 'table',
    doc: () => lectureDoc((d) => { d.segmentEnds = false; d.lookup = null; }),
    overlay: { rows: 1, chords: true, watsons: 'none', lookup: false, ticks: false },
    rowByRow: true,
    controls: (d, ctx) => [{
      kind: 'buttons',
      label: 'Build the table',
      buttons: [
        { label: 'Next sample', id: 'lesson-next-sample', action: { type: 'lessonRows', rows: ctx.rows + 1 }, disabled: ctx.rows >= d.table.rows },
        { label: 'Whole table', action: { type: 'lessonRows', rows: d.table.rows } },
        { label: 'Start over', action: { type: 'lessonRows', rows: 1 } },
      ],
    }],
    text(d, ctx) {
      const t = d.table;
      const shown = Math.min(ctx.rows, t.rows);
      const r = shown - 1;
      const c = t.segment[r]!;
      const blocks: Block[] = [
        { p: ['4 samples per segment, so dt = 1/4 = 0.25. For each segment, for each sample: evaluate the curve, measure the chord from the previous sample, and add it to the arc length so far.'] },
        { p: ['Row ', K('row', String(r)), ' (rows are numbered from 0 to ', String(t.rows - 1), '): segment ', K('segment', String(c)), ', t = ', K('t', fmt(t.t[r]!, 2)), '; sample s', String(r), ' = ',
          ...(lectureKind(d.doc) ? ['CatmullRom(', influences(c, d.keyframes.length), '; ', fmt(t.t[r]!, 2), ') = '] : ['the curve\'s segment ', String(c), ' at t = ', fmt(t.t[r]!, 2), ': ']),
          K('sample', fmtPoint(sample(t, r), 4)), '.'] },
        lectureKind(d.doc) ? matrixForm(d, c, t.t[r]!)
          : { note: ['The matrix form of the lecture holds for uniform Catmull-Rom, open, with duplicated ends; this curve is not that kind, so the sample comes from its own formula.'] },
      ];
      if (r === 0) blocks.push({ p: ['The first sample is p0 itself, and its arc length is 0.'] });
      else {
        const chord = t.arcLength[r]! - t.arcLength[r - 1]!;
        blocks.push({ p: ['Chord ‖s', String(r), ' − s', String(r - 1), '‖ = ', K('chord', fmt(chord, 4)), '; arc length = ', fmt(t.arcLength[r - 1]!, 4), ' + ', fmt(chord, 4), ' = ', K('arc', fmt(t.arcLength[r]!, 4)), '.'] });
      }
      const lec = LECTURE_ROWS[r];
      if (lec) blocks.push({ note: lectureRowNote(lec, t.arcLength[r]!, sample(t, r)) });
      if (shown === t.rows) blocks.push({ p: ['The table is complete: the last row holds the total, ', K('total', fmt(t.totalLength, 4)), '. Only now can each row be divided by it: the Normalized column (the next step).'] });
      else blocks.push({ note: ['The Normalized column stays empty until the last row: it divides each arc length by the total, which only the last row holds.'] });
      return blocks;
    },
  },
  {
    slug: 'normalized',
    title: 'Normalized arc length',
    show: 'table',
    figures: 'unrolled',
    doc: () => lectureDoc((d) => { d.segmentEnds = false; d.lookup = null; }),
    overlay: { rows: null, chords: true, watsons: 'none', lookup: false, ticks: true },
    controls: (d, ctx) => {
      const reveal = ctx.reveal ?? 0, s = plain(lookupOf(d), 4);
      return [{
        kind: 'buttons', label: `Look up s = ${s} on the ruler`,
        buttons: [
          ...['Find the rows', 'Inverse lerp', 'Lerp', 'Evaluate at t′'].map((label, k): LessonButton => ({ label, action: { type: 'lessonReveal', stage: k + 1 }, pressed: reveal === k + 1 })),
          { label: ctx.playing ? 'Pause Watson' : 'Play Watson', id: 'lesson-unrolled-play', action: { type: 'togglePlay' } },
        ],
      }];
    },
    text(d) {
      const t = d.table;
      const rows = [0, 4, 8, 9, 10, 12, 16].filter((r) => r < t.rows).map((r) => [String(r), fmt(t.arcLength[r]!, 4), K(`norm-${r}`, fmt(t.normalized[r]!, 4)), LECTURE_NORMALIZED[r] === undefined ? '' : fmt(LECTURE_NORMALIZED[r]!, 4)]);
      return [
        { p: ['Divide every arc length by the total, ', K('total', fmt(t.totalLength, 4)), ': now 0 is the start of the path and 1 its end, one control value s for the whole curve instead of one t per segment.'] },
        { caption: 'Some rows (the whole table is on the right)', head: ['row', 'arc length', '÷ total', 'lecture'], rows },
        { note: ['The lecture\'s column divides its own example arc lengths, not these. The ticks across the curve are at equal steps of s: equal distances, whatever the segment. Under the curve it is laid straight, a ruler of arc length with a tick per row: the buttons look s up on it, step by step.'] },
      ];
    },
  },
  {
    slug: 'method-1',
    title: 'Method 1: lerp the samples',
    show: 'table',
    figures: 'magnifier',
    doc: () => lectureDoc((d) => { d.segmentEnds = false; d.method = 'lerp'; }),
    overlay: { ...FULL, watsons: 'none' },
    table: printedTable,
    normalized: () => LECTURE_NORMALIZED,
    scrub: scrubLookup,
    text(d) {
      const s = lookupOf(d);
      const P = printedTable();
      const { index: i, fraction: f } = locate(P, s);
      const v0 = LECTURE_NORMALIZED[i]!, v1 = LECTURE_NORMALIZED[i + 1]!;
      const fRounded = (s - v0) / (v1 - v0);
      const pl = pointAtLerp(P, s);
      const pRounded = [0, 1].map((a) => (1 - fRounded) * sample(P, i)[a]! + fRounded * sample(P, i + 1)[a]!);
      const R = d.table;
      const real = locate(R, s);
      const rl = pointAtLerp(R, s);
      const exact = exactPath(d.curve).pointAt(s);
      const miss = Math.hypot(rl[0]! - exact[0]!, rl[1]! - exact[1]!);
      const chords = chordFacts(d);
      const missSays: Part[] = miss < 5e-5
        ? ['; Method 1 lands on the same point to four decimals', chords.offCurve ? '.' : ': on this curve the chords between samples lie on the curve.']
        : ['; Method 1 misses it by ', fmt(miss, 4), chords.offCurve ? ', because it cuts the corners between samples.' : '.'];
      return [
        { p: ['Look s = ', lookupScrub(s), ' up in the lecture\'s printed table: it lies between rows ', K('printed-rows', `${i} and ${i + 1}`), ' (normalized ', fmt(v0, 4), ' and ', fmt(v1, 4), ').'] },
        printedRule(),
        { p: ['Inverse lerp, where ', plain(s, 4), ' sits between them: t = (v − v0) / (v1 − v0) = (', plain(s, 4), ' − ', fmt(v0, 4), ') / (', fmt(v1, 4), ' − ', fmt(v0, 4), ') = ', fmt(s - v0, 4), ' / ', fmt(v1 - v0, 4), ' ≈ ', K('printed-fraction', fmt(fRounded, 4)), '.'] },
        { p: ['Lerp the two samples: p = (1 − t)·s', String(i), ' + t·s', String(i + 1), ' = ', fmt(1 - fRounded, 4), '·', fmtPoint(sample(P, i), 3), ' + ', fmt(fRounded, 4), '·', fmtPoint(sample(P, i + 1), 3), ' ≈ ', K('printed-point', fmtPoint(pRounded, 2)), '.'] },
        { note: ['From the lecture\'s own arc lengths (', fmt(LECTURE_ROWS[i]!.arcLength, 4), ' and ', fmt(LECTURE_ROWS[i + 1]!.arcLength, 4), ' of ', fmt(P.totalLength, 4), '), unrounded, the fraction is ', K('printed-fraction-exact', fmt(f, 4)), ' and the lerp gives ', K('printed-point-exact', fmtPoint(pl, 4)),
          ...(fmtPoint(pl, 2) === fmtPoint(pRounded, 2) ? [': still ', fmtPoint(pRounded, 2), ' to two places.'] : [': ', fmtPoint(pl, 2), ' to two places, where the rounded fraction gave ', fmtPoint(pRounded, 2), '.'])] },
        {
          caption: 'The same steps, unrounded (4 samples per segment)',
          head: ['', 'lecture\'s table', 'real table'],
          rows: [
            ['rows', `${i}, ${i + 1}`, K('real-rows', `${real.index} and ${real.index + 1}`)],
            // The lecture's column unrounded, as the note above gives it (one figure for one point on screen).
            ['fraction', fmt(f, 4), K('real-fraction', fmt(real.fraction, 4))],
            ['total length', fmt(P.totalLength, 4), fmt(R.totalLength, 4)],
            ['point', fmtPoint(pl, 4), K('real-point', fmtPoint(rl, 4))],
          ],
        },
        { p: ['The lecture\'s samples are estimates made for its slides, not Catmull-Rom values, so the same lookup lands ', K('printed-vs-real', fmt(Math.hypot(pl[0]! - rl[0]!, pl[1]! - rl[1]!), 4)), ' away. The exact point at s = ', plain(s, 4), ' is ', K('exact-point', fmtPoint(exact, 4)), ...missSays] },
      ];
    },
  },
  {
    slug: 'method-2',
    title: 'Method 2: evaluate the spline at t′',
    show: 'table',
    figures: 'magnifier chart',
    doc: () => lectureDoc((d) => { d.segmentEnds = true; d.method = 'spline'; }),
    overlay: { ...FULL, watsons: 'none' },
    table: printedTableWithEnds,
    scrub: scrubLookup,
    text(d) {
      const s = lookupOf(d);
      const P = printedTableWithEnds();
      const { index: i, fraction: f } = locate(P, s);
      const tp = paramAt(P, s);
      const R = d.pathTable();
      const rp = paramAt(R, s);
      const rs = pointAtSpline(d.curve, R, s);
      const ex = exactPath(d.curve);
      const ep = ex.paramAt(s);
      const v0 = P.arcLength[i]!, v1 = P.arcLength[i + 1]!;
      const fRounded = Number(((s - v0) / (v1 - v0)).toFixed(4));
      const t0 = P.t[i]!, t1 = P.t[i + 1]!;
      const tLecture = (1 - fRounded) * t0 + fRounded * t1;
      // The printed table belongs to the lecture's curve: it is read there, whatever curve is on screen.
      const lecture = lectureCurve();
      const onCurve = lecture.point(tp.segment, tp.t);
      const spline = pointAtSpline(lecture, P, s);
      const off = Math.abs(rp.t - ep.t);
      return [
        { p: ['Method 2 keeps the curve: the table also stores each segment\'s end (its t = 1 row repeats the next segment\'s first sample), ', String(P.rows), ' rows in all.'] },
        { note: ['The lecture prints this table with its arc lengths already divided by the total, so here the Arc length column runs from 0 to 1, like Normalized.'] },
        { p: ['The lookup is the same: ', lookupScrub(s), ' lies between rows ', K('rows', `${i} and ${i + 1}`), ' (the lecture\'s samples s', String(LECTURE_SAMPLE_WITH_ENDS[i]), ' and s', String(LECTURE_SAMPLE_WITH_ENDS[i + 1]), '), fraction ', fmt(f, 4), '. Now lerp their t values instead of their samples: t′ = (1 − f)·', fmt(t0, 2), ' + f·', fmt(t1, 2), ' ≈ ', K('t-prime', fmt(tp.t, 4)), ' on segment ', K('segment', String(tp.segment)), '.'] },
        { note: s === 0.7
          ? ['The lecture prints t′ = ', K('t-prime-lecture', String(Number(tLecture.toFixed(6)))), ', from the fraction rounded to ', fmt(fRounded, 4), ' first.']
          : ['With the fraction rounded to ', fmt(fRounded, 4), ' first, as the lecture does for 0.7, t′ = ', K('t-prime-lecture', String(Number(tLecture.toFixed(6)))), '.'] },
        { p: ['Then evaluate the lecture\'s Catmull-Rom curve on segment ', String(tp.segment), ' (between p', String(tp.segment), ' and p', String(tp.segment + 1), ', influences ', influences(tp.segment, LECTURE_KEYS), ') at t′: p = ', K('spline-point', fmtPoint(onCurve, 4)), ' (the core\'s Method 2 on this table: ', fmtPoint(spline, 4), '). It lies on the curve, not on a chord.'] },
        {
          caption: 'The same on the real table, and the exact answer',
          head: ['', 't′', 'point'],
          rows: [
            ['lecture\'s table', fmt(tp.t, 4), fmtPoint(onCurve, 4)],
            [`real table, ${d.doc.samplesPerSegment} per segment`, K('real-t-prime', fmt(rp.t, 4)), K('real-point', fmtPoint(rs, 4))],
            ['exact (quadrature + Newton)', K('exact-t-prime', fmt(ep.t, 4)), fmtPoint(ex.pointAt(s), 4)],
          ],
        },
        { note: off < 5e-5
          ? ['t′ still comes from a lerp between rows; on this curve it agrees with the exact t′ to four decimals.']
          : ['t′ still comes from a lerp between rows, so with ', String(d.doc.samplesPerSegment), ' samples per segment it is off by ', K('t-prime-off', fmt(off, 4)), ' in t; more samples per segment bring it closer: with ', String(finer(d.doc.samplesPerSegment)), ' it is off by ', K('t-prime-off-finer', fmt(Math.abs(arcLengthPath(d.curve, { method: 'spline', samplesPerSegment: finer(d.doc.samplesPerSegment) }).paramAt(s).t - ep.t), 4)), '.'] },
      ];
    },
  },
  {
    slug: 'constant-speed',
    title: 'Constant speed',
    show: 'playback',
    figures: 'magnifier chart',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; }),
    overlay: { ...FULL, lookup: false },
    controls: (d, ctx) => [{
      kind: 'buttons',
      label: 'Look up s by',
      buttons: [
        { label: 'Exact method', action: { type: 'method', value: 'exact' }, pressed: d.doc.method === 'exact' },
        { label: 'Method 2', action: { type: 'method', value: 'spline' }, pressed: d.doc.method === 'spline' },
        { label: 'Method 1', action: { type: 'method', value: 'lerp' }, pressed: d.doc.method === 'lerp' },
      ],
    }, ...((p) => (p ? [predictControl(p, ctx)] : []))(controlledPrediction(d))],
    text(d, ctx) {
      const seg = segmentWiseFacts(d);
      const { min: lo, max: hi } = seg;
      const c = controlledFacts(d);
      // Method 2 wobbles only where arc length is not linear in t inside a row (0.1 % and more is visible).
      const wobbles = c.ripple >= 1e-3;
      const segSteady = alike(lo, hi);
      const v = c.mean;
      const method = d.doc.method;
      const n = d.doc.samplesPerSegment;
      const chords = chordFacts(d);
      const controlled: Block = method === 'spline'
        ? { p: ['Speed-controlled, by Method 2 on the table of ', String(n), ' samples per segment: from ', K('controlled-min', fmt(c.min, 2)), ' to ', K('controlled-max', fmt(c.max, 2)), ' units/s, a ', K('controlled-ripple-pct', fmt(100 * c.ripple, 1)), ' % wobble. ',
          wobbles ? 'Method 2 finds t′ by a straight line between two rows, but inside a row arc length does not grow in a straight line with t: equal times give unequal distances, and Watson wobbles. The exact method solves for t instead.'
            : 'Method 2 finds t′ by a straight line between two rows, and on this curve arc length grows in a straight line with t inside each row, so Watson keeps his speed. Where the speed along the curve changes inside a row, he would wobble.',
          ' Segment-wise: from ', K('min-speed', fmt(lo, 2)), ' to ', K('max-speed', fmt(hi, 2)), ' units/s.'] }
        : method === 'lerp'
          ? { p: ['Speed-controlled, by Method 1 on the table of ', String(n), ' samples per segment: ', K('controlled-speed', fmt(v, 4)), ' units/s', ...steadily(c.ripple), ', ', ...(chords.offCurve ? ['but along the chords between samples, not the curve: up to ', K('lerp-error', fmt(chords.error, 4)), ' from where the exact method puts him.'] : ['along the chords between samples, which here are the curve itself (', K('lerp-error', fmt(chords.error, 4)), ' from the exact position).']), ' Segment-wise: from ', K('min-speed', fmt(lo, 2)), ' to ', K('max-speed', fmt(hi, 2)), ' units/s.'] }
          : { p: ['Speed-controlled: ', K('controlled-speed', fmt(v, 4)), ' units/s everywhere (length ', fmt(d.path.length, 4), ' / ', fmt(d.duration, 1), ' s)', ...steadily(c.ripple), '. Segment-wise: from ', K('min-speed', fmt(lo, 2)), ' to ', K('max-speed', fmt(hi, 2)), ' units/s.'] };
      const wobbly = method === 'spline' && wobbles;
      const flat = wobbly ? 'one that wobbles from row to row (speed-controlled, Method 2)' : 'one flat line (speed-controlled)';
      const orange = segSteady ? 'a second flat line: on this curve the segment-wise Watson keeps one speed too'
        : seg.jumps ? 'one that jumps at the keyframes (segment-wise)' : 'one that rises and falls, with no jump at the keyframes (segment-wise)';
      return [
        ...predictBlocks(controlledPrediction(d), ctx),
        { p: ['Both Watsons cover the whole curve in ', fmt(d.duration, 1), ' s. The speed-controlled one asks the table for the point at s = time / duration, so equal times mean equal distances.'] },
        controlled,
        ...(method === 'exact' ? [samplesNote(d)] : []),
        { note: ['Press Play and watch the two ghost trails: the green circles are ', wobbly ? 'nearly evenly spaced' : 'evenly spaced', segSteady ? ', and so are the orange squares here.' : ', the orange squares are not.', ' The speed plot shows ', flat, ' and ', orange, '.'] },
      ];
    },
  },
  {
    slug: 'profiles',
    title: 'Speed profiles: uniform and parabolic ease',
    show: 'playback profile',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'parabolicEase', t1: 0.25, t2: 0.75 }; }),
    overlay: { ...FULL, watsons: 'both', lookup: false },
    scrub: (d, id, value) => (id === 't1' ? { type: 'ease', t1: value, t2: d.doc.profile.t2 } : id === 't2' ? { type: 'ease', t1: d.doc.profile.t1, t2: value } : null),
    controls: (d) => profileButtons(d, [
      { label: 'Uniform', profile: withProfile(d, 'uniform') },
      { label: 'Parabolic ease', profile: withProfile(d, 'parabolicEase') },
    ]),
    text(d, ctx) {
      const t = ctx.time;
      const p = d.doc.profile;
      const now: Part[] = ['Now: t = ', K('t', fmt(t, 3)), ', s(t) = ', K('s', fmt(d.profile.distance(t), 4)), ', v(t) = ', K('v', fmt(d.profile.velocity(t), 4)), '.'];
      if (p.kind === 'uniform') {
        return [
          { p: ['A speed profile says how far along the curve (s, 0 to 1) the traveller is at each moment (t, 0 to 1). Uniform: s(t) = t and v(t) = 1, the constant speed of the last step.'] },
          { p: now },
          { note: ['Choose Parabolic ease to speed up, cruise and slow down.'] },
        ];
      }
      if (p.kind !== 'parabolicEase') return [{ p: ['This step is about the uniform and parabolic profiles; choose one above.'] }];
      const vMax = (d.profile as unknown as { vMax: number }).vMax;
      const piece = t < p.t1 ? 0 : t <= p.t2 ? 1 : 2;
      const n3 = (x: number) => fmt(x, 3), n4 = (x: number) => fmt(x, 4);
      // The lecture's own form of each piece, and the current one with today's numbers in it.
      const withNumbers = [
        [`v = ${n4(vMax)}·(${n3(t)} / ${n3(p.t1)})`, `s = ${n4(vMax)}·(${n3(t)}² / (2·${n3(p.t1)}))`],
        [`v = ${n4(vMax)}`, `s = ${n4(vMax)}·(${n3(t)} − ${n3(p.t1)}/2)`],
        [`v = ${n4(vMax)}·(1 − (${n3(t)} − ${n3(p.t2)}) / (1 − ${n3(p.t2)}))`, `s = ${n4(vMax)}·(${n3(t)} − ${n3(p.t1)}/2 − (${n3(t)} − ${n3(p.t2)})² / (2·(1 − ${n3(p.t2)})))`],
      ][piece]!;
      return [
        { p: ['Parabolic ease: the velocity ramps up linearly until t1, holds vMax until t2, and ramps down to 0 at t = 1. The area under v(t) must be 1 (the whole curve), which fixes vMax.'] },
        { p: ['vMax = 2 / (1 + t2 − t1) = 2 / (1 + ', S('t2', fmt(p.t2, 3), { id: 't2', label: 't2, where the ease-out begins', min: p.t1, max: 1, step: 0.01, value: p.t2 }), ' − ',
          S('t1', fmt(p.t1, 3), { id: 't1', label: 't1, where the ease-in ends', min: 0, max: p.t2, step: 0.01, value: p.t1 }), ') = ', K('vmax', fmt(vMax, 4)), '.'] },
        { caption: 'velocity', current: piece, lines: [['v(t) = vMax·(t / t1)', '  if t < t1'], ['v(t) = vMax', '  if t1 ≤ t ≤ t2'], ['v(t) = vMax·(1 − (t − t2) / (1 − t2))', '  if t2 < t']] },
        { caption: 'distance', current: piece, lines: [['s(t) = vMax·(t² / (2·t1))', '  if t < t1'], ['s(t) = vMax·(t − t1/2)', '  if t1 ≤ t ≤ t2'], ['s(t) = vMax·(t − t1/2 − (t − t2)² / (2(1 − t2)))', '  if t2 < t']] },
        { p: ['Now t = ', K('t', fmt(t, 3)), ' (', ['ease in', 'constant', 'ease out'][piece]!, '): ', withNumbers[0]!, ' = ', K('v-formula', fmt(d.profile.velocity(t), 4)), '; ', withNumbers[1]!, ' = ', K('s-formula', fmt(d.profile.distance(t), 4)), '.'] },
        { note: ['Drag t1 and t2 in the formula above (or the two handles on the s(t) plot) to move them; scrub the time slider to move t.'] },
      ];
    },
  },
  {
    slug: 'what-do-these-do',
    title: 'What do these do?',
    show: 'playback profile',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'sineEase', t1: 0.3, t2: 0.7 }; }),
    overlay: { ...FULL, lookup: false },
    controls: (d) => profileButtons(d, [
      { label: 'Sine ease', profile: withProfile(d, 'sineEase') },
      { label: 'Custom', profile: withProfile(d, 'custom', [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]]) },
      { label: 'Keyframe timing', profile: withProfile(d, 'keyframeTiming') },
      { label: 'Non-monotonic', profile: withProfile(d, 'custom', [[0, 0], [0.4, 0.6], [0.6, 0.3], [1, 1]]) },
      { label: 'Discontinuous', profile: withProfile(d, 'custom', [[0, 0], [0.5, 0.2], [0.5, 0.8], [1, 1]]) },
    ]),
    text(d) {
      const p = d.doc.profile;
      const what = {
        uniform: 'Uniform: the same speed all the way.',
        parabolicEase: 'Parabolic ease: speed up, cruise, slow down.',
        sineEase: sineSentence(p.t1, p.t2),
        custom: `Custom: a piecewise cubic through the ${p.handles.length} handles you drag (double-click the plot to add one) that never overshoots them (Fritsch–Carlson): it goes down where they go down, and jumps where two share a time.`,
        keyframeTiming: 'Keyframe timing: arrive at each keyframe at its handle\'s time; in between, the distance follows a piecewise cubic that never overshoots the handles.',
        constantSpeed: `Constant speed: ${fmt(p.speed, 3)} units per second, the whole way.`,
        curvatureLimited: 'Slow in bends: as fast as the limits on speed, lateral and forward acceleration allow (the next step).',
      }[p.kind];
      const c = d.check;
      const mark = (ok: boolean) => (ok ? 'yes' : 'NO');
      return [
        { p: [what] },
        { p: ['The lecture\'s guidelines for a profile: monotonic (never goes back): ', K('monotonic', mark(c.monotonic)), '; continuous (no teleporting): ', K('continuous', mark(c.continuous)), '; normalized (starts at 0, ends at 1): ', K('normalized', mark(c.normalized)), '.'] },
        ...(c.problems.length ? c.problems.map((m): Block => ({ note: [K('problem', m)] })) : [{ note: ['All three hold: Watson moves forward, without jumps, from the start to the end.'] } as Block]),
        { note: ['Try each button, press Play, and watch what Watson does.'] },
      ];
    },
  },
  {
    slug: 'speed-limits',
    title: 'Beyond the lecture: speed limits from curvature',
    show: 'playback',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'curvatureLimited' }; }),
    overlay: { ...FULL, lookup: false },
    scrub: (_d, id, value) => (id === 'maxLateral' ? { type: 'field', field: 'maxLateral', text: String(value) } : null),
    controls: (d) => [
      {
        kind: 'slider', id: 'lesson-lateral', label: 'Max lateral acceleration', min: 0.05, max: 3, step: 0.05, value: d.doc.profile.maxLateral,
        toAction: (value) => ({ type: 'field', field: 'maxLateral', text: String(value) }),
      },
    ],
    text(d) {
      const p = d.doc.profile;
      const bend = tightestBend(d);
      const bendLimit = Math.sqrt(p.maxLateral / bend.kappa);
      const atTop = d.path.length / p.speed;
      const blocks: Block[] = [
        { p: ['A car, a camera dolly or a robot cannot take a bend at full speed: its lateral acceleration v²κ must stay under a limit, a_lat = ',
          S('lateral-scrub', fmt(p.maxLateral, 2), { id: 'maxLateral', label: 'Lateral limit a_lat, in the text', min: 0.05, max: 3, step: 0.05, value: p.maxLateral }), ' units/s² here. With exact arc length and curvature the fastest motion under the limits can be planned (as in robot trajectory planning):'] },
        {
          caption: 'the plan, in w = v² (a steady acceleration a makes w grow by 2·a per unit of distance: a straight line)',
          lines: [
            ['w(s) ≤ min(v_max², a_lat / κ(s))', '   the limit at each point'],
            ['w ≤ w_prev + 2·a_acc·Δs', '   forward: it cannot speed up faster'],
            ['w ≤ w_next + 2·a_dec·Δs', '   backward: it must brake in time'],
            ['v = √w', '   the speed'],
          ],
        },
      ];
      if (!d.plan) return [...blocks, { note: [d.profileError ?? 'This profile needs the exact method.'] }];
      return [
        ...blocks,
        bendSentence(d, bend, bendLimit),
        { p: ['Planned so, from rest to rest, the curve takes ', K('plan-duration', fmt(d.duration, 3)), ' s; at the top speed all the way it would take ', K('constant-duration', fmt(atTop, 3)), ' s.'] },
        { note: ['The curve is coloured by its speed limit (dark: slow). In the speed plot the dashed line is the limit where Watson is: his speed stays under it, so he ', stopsOrBrakes(d, bend, bendLimit), '. Move the slider to change a_lat.'] },
      ];
    },
  },
];

export const STEP_COUNT = STEPS.length;

/**
 * The step a hash asks for: #lesson/N, clamped to 1 … STEP_COUNT; #lesson, or #lesson/ followed by anything
 * that is not a whole number, is step 1. Any other hash is no lesson (null).
 */
export function stepFromHash(hash: string): number | null {
  const m = /^#lesson(?:\/(.*))?$/.exec(hash);
  if (!m) return null;
  const n = m[1] !== undefined && /^\d+$/.test(m[1]) ? Number(m[1]) : 1;
  return Math.max(1, Math.min(STEP_COUNT, n));
}
