/**
 * Lesson mode: the lecture's sequence, one step per screen. Each step names the document it loads into the app
 * (a preset from state.ts, adjusted), which views it shows, and its explanation as blocks of text whose numbers
 * are computed by the core at render time. The only typed numbers are the lecture's printed table (data, in
 * lectureData.ts). The step number lives in the URL hash (#lesson/N), never in the document.
 */
import {
  arcLengthPath, buildSampleTable, locate, paramAt, pointAtLerp, pointAtSpline, sampleTableFromRows,
  type ArcLengthPath, type Curve, type SampleTable,
} from 'arcpace';
import type { Derived } from './derive.js';
import { LECTURE_NORMALIZED, LECTURE_ROWS, LECTURE_ROWS_WITH_ENDS } from './lectureData.js';
import type { Action, Store } from './reduce.js';
import { PRESETS, fitView, type Doc, type Point } from './state.js';
import { fmt, fmtPoint } from './views/canvas.js';

/** A piece of text, or a number tagged with a key (rendered as <output data-k="key">, which the tests read). */
export type Part = string | { k: string; v: string };
export type Block = { p: Part[] } | { head: string[]; rows: Part[][]; caption?: string } | { note: Part[] };

/** What the curve canvas draws in a step. */
export interface CurveOverlay {
  /** Draw only the table's first `rows` samples (null: all). */
  rows: number | null;
  /** Join the drawn samples by their chords. */
  chords: boolean;
  watsons: 'both' | 'segment' | 'none';
  lookup: boolean;
  ticks: boolean;
}

export interface LessonContext {
  /** Normalized time of the playhead, 0 … 1. */
  time: number;
  /** Rows revealed so far (step 3). */
  rows: number;
}

export interface LessonApi {
  dispatch(action: Action): void;
  store(): Store;
  setRows(rows: number): void;
  rows(): number;
}

export interface LessonStep {
  slug: string;
  title: string;
  /** The app views the step needs: any of 'playback', 'profile', 'lookup', 'table'. */
  show: string;
  doc(): Doc;
  overlay: CurveOverlay;
  /** The table the Sample table shows instead of the document's (the lecture's printed one). */
  table?: () => SampleTable;
  /** Reveal the table row by row (step 3). */
  rowByRow?: boolean;
  controls?(api: LessonApi): HTMLElement[];
  text(d: Derived, ctx: LessonContext): Block[];
}

const K = (k: string, v: string): Part => ({ k, v });
const FULL: CurveOverlay = { rows: null, chords: false, watsons: 'both', lookup: true, ticks: true };

// ---------------------------------------------------------------------------------------------------------
// Memoized core results (by curve identity).

const exactPaths = new WeakMap<Curve, ArcLengthPath>();
const otherExactPaths = new WeakMap<Curve, ArcLengthPath>();
/**
 * The reference of the lesson and the lens: the exact method on a table of its own, 31 samples per segment
 * (twice the default's density, and never the app's own: see `avoid`), so the exact method chosen in the
 * app is compared with an independent solve rather than with itself, and its error shows as what it is
 * (about 1e-14), not 0.
 */
export const REFERENCE_SAMPLES = 31;
export function exactPath(curve: Curve, avoid?: number): ArcLengthPath {
  // Never the very table the app uses: a document at 31 samples per segment is compared with 29.
  const n = avoid === REFERENCE_SAMPLES ? REFERENCE_SAMPLES - 2 : REFERENCE_SAMPLES;
  const cache = n === REFERENCE_SAMPLES ? exactPaths : otherExactPaths;
  let p = cache.get(curve);
  if (!p) { p = arcLengthPath(curve, { samplesPerSegment: n }); cache.set(curve, p); }
  return p;
}

const convergence = new WeakMap<Curve, { n: number; sum: number }[]>();
function convergenceOf(curve: Curve): { n: number; sum: number }[] {
  let c = convergence.get(curve);
  if (!c) {
    c = [1, 2, 4, 8, 16, 32, 64, 128, 256].map((n) => ({ n, sum: buildSampleTable(curve, { samplesPerSegment: n, segmentEnds: false }).totalLength }));
    convergence.set(curve, c);
  }
  return c;
}

let printed: SampleTable | null = null, printedEnds: SampleTable | null = null;
export const printedTable = () => (printed ??= sampleTableFromRows(LECTURE_ROWS));
export const printedTableWithEnds = () => (printedEnds ??= sampleTableFromRows(LECTURE_ROWS_WITH_ENDS));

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

function button(label: string, onClick: () => void, extra: Partial<HTMLButtonElement> = {}): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  Object.assign(b, extra);
  b.addEventListener('click', onClick);
  return b;
}

function profileButtons(api: LessonApi, options: { label: string; apply: (d: Doc) => Doc }[]): HTMLElement[] {
  const wrap = document.createElement('div');
  wrap.className = 'lesson-buttons';
  wrap.setAttribute('role', 'group');
  wrap.setAttribute('aria-label', 'Profiles to try');
  // The button of the profile on show is pressed (aria-pressed, styled), so the class can see which it is.
  const same = (o: { apply: (d: Doc) => Doc }) => {
    const doc = api.store().doc;
    return JSON.stringify(o.apply(doc).profile) === JSON.stringify(doc.profile);
  };
  const buttons = options.map((o) => button(o.label, () => {
    api.dispatch({ type: 'load', doc: o.apply(api.store().doc) });
    mark();
  }));
  // Asked at every render (during playback, every frame): compares only when the document has changed.
  let markedFor: Doc | null = null;
  const mark = () => {
    if (api.store().doc === markedFor) return;
    markedFor = api.store().doc;
    buttons.forEach((b, i) => {
      const pressed = String(same(options[i]!));
      if (b.getAttribute('aria-pressed') !== pressed) b.setAttribute('aria-pressed', pressed);
    });
  };
  mark();
  // The page asks again at every render: undo, redo or a dragged handle change the profile too.
  wrap.addEventListener('lesson-render', mark);
  wrap.append(...buttons);
  return [wrap];
}

const withProfile = (kind: Doc['profile']['kind'], handles?: Point[]) => (d: Doc): Doc =>
  ({ ...d, profile: { ...d.profile, kind, ...(handles ? { handles } : {}) } });

// ---------------------------------------------------------------------------------------------------------
// The steps.

export const STEPS: LessonStep[] = [
  {
    slug: 'arc-length',
    title: 'Arc length by sampling',
    show: '',
    doc: cosDoc,
    overlay: { rows: null, chords: true, watsons: 'none', lookup: false, ticks: false },
    controls(api) {
      const label = document.createElement('label');
      label.className = 'lesson-slider';
      label.textContent = 'Number of chords ';
      const input = document.createElement('input');
      input.type = 'range';
      input.min = '1';
      input.max = '256';
      input.id = 'lesson-samples';
      input.setAttribute('aria-label', 'Number of chords');
      input.value = String(api.store().doc.samplesPerSegment);
      input.addEventListener('input', () => api.dispatch({ type: 'samplesPerSegment', value: Number(input.value) }));
      label.append(input);
      return [label];
    },
    text(d) {
      const n = d.table.rows - 1;
      const sum = d.table.totalLength;
      const exact = exactPath(d.curve).length;
      return [
        { p: ['We do not know every point of y = cos(x) from 0 to 2π, but we can take samples of it and add up the straight distances (chords) between neighbours: arclength(sᵢ) = ‖sᵢ − sᵢ₋₁‖ + arclength(sᵢ₋₁), starting from 0.'] },
        { p: [K('samples', String(d.table.rows)), ' samples, ', K('chords', String(n)), ' chords: summed length ', K('sum', fmt(sum, 6)), '.'] },
        { p: ['True length (adaptive quadrature): ', K('exact', fmt(exact, 6)), '. The chords fall short by ', K('shortfall', fmt(exact - sum, 6)), ' (', K('shortfall-pct', fmt((100 * (exact - sum)) / exact, 3)), ' %): a chord is never longer than the arc it cuts.'] },
        {
          caption: 'More samples, closer to the true length',
          head: ['chords', 'summed length', 'short by'],
          rows: convergenceOf(d.curve).map((c) => [String(c.n), fmt(c.sum, 6), fmt(exact - c.sum, 6)]),
        },
        { note: ['Move the slider: the dots are the samples, the straight lines their chords. From 8 chords on, doubling them cuts the shortfall to about a quarter (2 and 4 chords happen to give the same length: the same zigzag, twice).'] },
      ];
    },
  },
  {
    slug: 'problem',
    title: 'The speed control problem',
    show: 'playback',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; }),
    overlay: { ...FULL, watsons: 'segment', lookup: false },
    text(d) {
      const N = d.curve.segmentCount;
      const per = d.doc.duration / N;
      const rows: Part[][] = [];
      let lo = Infinity, hi = 0;
      for (let k = 0; k < N; k++) {
        const len = (d.path.segmentStarts[k + 1]! - d.path.segmentStarts[k]!) * d.path.length;
        const v = d.segmentWise.speedAt((k + 0.5) * per);
        lo = Math.min(lo, v); hi = Math.max(hi, v);
        rows.push([String(k), fmt(len, 4), fmt(per, 3), K(`seg-speed-${k}`, fmt(v, 4))]);
      }
      return [
        { p: ['Played segment by segment, Watson spends the same time on every segment: p = CatmullRom(pc−1, pc, pc+1, pc+2, t), with c = floor(u·N) and t the rest. But the segments are not the same length.'] },
        { caption: 'Segment-wise playback, from the core', head: ['segment', 'length', 'time (s)', 'speed'], rows },
        { p: ['His speed jumps at every keyframe, from ', K('min-speed', fmt(lo, 3)), ' to ', K('max-speed', fmt(hi, 3)), ' units/s: ', K('speed-ratio', fmt(hi / lo, 2)), ' times faster on the longest segment than on the shortest.'] },
        { note: ['Press Play. The ghost trail marks where he is at equal steps of time: far apart where he runs, close together where he crawls. The plot below the canvas is his measured speed.'] },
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
    controls(api) {
      const next = button('Next sample', () => api.setRows(api.rows() + 1), { id: 'lesson-next-sample' });
      const all = button('Whole table', () => api.setRows(Infinity));
      const again = button('Start over', () => api.setRows(1));
      const wrap = document.createElement('div');
      wrap.className = 'lesson-buttons';
      wrap.append(next, all, again);
      return [wrap];
    },
    text(d, ctx) {
      const t = d.table;
      const shown = Math.min(ctx.rows, t.rows);
      const r = shown - 1;
      const c = t.segment[r]!;
      const blocks: Block[] = [
        { p: ['4 samples per segment, so dt = 1/4 = 0.25. For each segment, for each sample: evaluate the curve, measure the chord from the previous sample, and add it to the arc length so far.'] },
        { p: ['Row ', K('row', String(r)), ' of ', String(t.rows), ': segment ', K('segment', String(c)), ', t = ', K('t', fmt(t.t[r]!, 2)), '; sample s', String(r), ' = CatmullRom(', influences(c, d.keyframes.length), '; ', fmt(t.t[r]!, 2), ') = ', K('sample', fmtPoint(sample(t, r), 4)), '.'] },
      ];
      if (r === 0) blocks.push({ p: ['The first sample is p0 itself, and its arc length is 0.'] });
      else {
        const chord = t.arcLength[r]! - t.arcLength[r - 1]!;
        blocks.push({ p: ['Chord ‖s', String(r), ' − s', String(r - 1), '‖ = ', K('chord', fmt(chord, 4)), '; arc length = ', fmt(t.arcLength[r - 1]!, 4), ' + ', fmt(chord, 4), ' = ', K('arc', fmt(t.arcLength[r]!, 4)), '.'] });
      }
      const lec = LECTURE_ROWS[r];
      if (lec) blocks.push({ note: ['The lecture\'s slide gives this row as arc length ', fmt(lec.arcLength, 4), ' and sample ', fmtPoint(lec.sample, 4), ': "example estimates", not computed values.'] });
      if (shown === t.rows) blocks.push({ p: ['The table is complete: the last row holds the total, ', K('total', fmt(t.totalLength, 4)), '.'] });
      return blocks;
    },
  },
  {
    slug: 'normalized',
    title: 'Normalized arc length',
    show: 'table',
    doc: () => lectureDoc((d) => { d.segmentEnds = false; d.lookup = null; }),
    overlay: { rows: null, chords: true, watsons: 'none', lookup: false, ticks: true },
    text(d) {
      const t = d.table;
      const rows = [0, 4, 8, 9, 10, 12, 16].filter((r) => r < t.rows).map((r) => [String(r), fmt(t.arcLength[r]!, 4), K(`norm-${r}`, fmt(t.normalized[r]!, 4)), LECTURE_NORMALIZED[r] === undefined ? '' : fmt(LECTURE_NORMALIZED[r]!, 4)]);
      return [
        { p: ['Divide every arc length by the total, ', K('total', fmt(t.totalLength, 4)), ': now 0 is the start of the path and 1 its end, one control value s for the whole curve instead of one t per segment.'] },
        { caption: 'Some rows (the whole table is on the right)', head: ['row', 'arc length', '÷ total', 'lecture'], rows },
        { note: ['The ticks across the curve are at equal steps of s: equal distances, whatever the segment.'] },
      ];
    },
  },
  {
    slug: 'method-1',
    title: 'Method 1: lerp the samples',
    show: 'table',
    doc: () => lectureDoc((d) => { d.segmentEnds = false; d.method = 'lerp'; }),
    overlay: { ...FULL, watsons: 'none' },
    table: printedTable,
    text(d) {
      const s = 0.7;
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
      return [
        { p: ['Look s = 0.7 up in the lecture\'s printed table: it lies between rows ', K('printed-rows', `${i} and ${i + 1}`), ' (normalized ', fmt(v0, 4), ' and ', fmt(v1, 4), ').'] },
        { p: ['Inverse lerp, where 0.7 sits between them: t = (v − v0) / (v1 − v0) = (0.7 − ', fmt(v0, 4), ') / (', fmt(v1, 4), ' − ', fmt(v0, 4), ') = ', fmt(s - v0, 4), ' / ', fmt(v1 - v0, 4), ' ≈ ', K('printed-fraction', fmt(fRounded, 4)), '.'] },
        { p: ['Lerp the two samples: p = (1 − t)·s', String(i), ' + t·s', String(i + 1), ' = ', fmt(1 - fRounded, 4), '·', fmtPoint(sample(P, i), 3), ' + ', fmt(fRounded, 4), '·', fmtPoint(sample(P, i + 1), 3), ' ≈ ', K('printed-point', fmtPoint(pRounded, 2)), '.'] },
        { note: ['The lecture\'s 0.3975 comes from its rounded normalized column. From its own arc lengths (', fmt(LECTURE_ROWS[i]!.arcLength, 4), ' and ', fmt(LECTURE_ROWS[i + 1]!.arcLength, 4), ' of ', fmt(P.totalLength, 4), ') the fraction is ', K('printed-fraction-exact', fmt(f, 4)), ', and pointAtLerp gives ', K('printed-point-exact', fmtPoint(pl, 4)), ', still (4.21, 1.24) to two places.'] },
        {
          caption: 'The same steps on the real Catmull-Rom table (4 samples per segment)',
          head: ['', 'lecture\'s table', 'real table'],
          rows: [
            ['rows', `${i}, ${i + 1}`, K('real-rows', `${real.index} and ${real.index + 1}`)],
            ['fraction', fmt(fRounded, 4), K('real-fraction', fmt(real.fraction, 4))],
            [`s${i}`, fmtPoint(sample(P, i), 4), fmtPoint(sample(R, real.index), 4)],
            [`s${i + 1}`, fmtPoint(sample(P, i + 1), 4), fmtPoint(sample(R, real.index + 1), 4)],
            ['total length', fmt(P.totalLength, 4), fmt(R.totalLength, 4)],
            ['point', fmtPoint(pRounded, 4), K('real-point', fmtPoint(rl, 4))],
          ],
        },
        { p: ['Why they differ: the lecture\'s samples are estimates made for the slides ("example estimates will be used"), not Catmull-Rom values, so the same lookup lands ', K('printed-vs-real', fmt(Math.hypot(pRounded[0]! - rl[0]!, pRounded[1]! - rl[1]!), 4)), ' away. The exact point at s = 0.7 is ', K('exact-point', fmtPoint(exact, 4)), '; Method 1 on the real table is ', fmt(Math.hypot(rl[0]! - exact[0]!, rl[1]! - exact[1]!), 4), ' from it, because it cuts the corners between samples.'] },
      ];
    },
  },
  {
    slug: 'method-2',
    title: 'Method 2: evaluate the spline at t′',
    show: 'table',
    doc: () => lectureDoc((d) => { d.segmentEnds = true; d.method = 'spline'; }),
    overlay: { ...FULL, watsons: 'none' },
    table: printedTableWithEnds,
    text(d) {
      const s = 0.7;
      const P = printedTableWithEnds();
      const { index: i, fraction: f } = locate(P, s);
      const tp = paramAt(P, s);
      const v0 = P.arcLength[i]!, v1 = P.arcLength[i + 1]!;
      const fRounded = Number(((s - v0) / (v1 - v0)).toFixed(4));
      const t0 = P.t[i]!, t1 = P.t[i + 1]!;
      const tLecture = (1 - fRounded) * t0 + fRounded * t1;
      const onCurve = d.curve.point(tp.segment, tp.t);
      const spline = pointAtSpline(d.curve, P, s);
      const R = d.path.table;
      const rp = paramAt(R, s);
      const rs = pointAtSpline(d.curve, R, s);
      const ex = exactPath(d.curve);
      const ep = ex.paramAt(s);
      return [
        { p: ['Method 2 keeps the curve: the table also stores each segment\'s end (its t = 1 row repeats the next segment\'s first sample), ', String(P.rows), ' rows in all.'] },
        { note: ['The lecture prints this table with its arc lengths already divided by the total, so here the Arc length column runs from 0 to 1, like Normalized.'] },
        { p: ['The lookup is the same: 0.7 lies between rows ', K('rows', `${i} and ${i + 1}`), ', fraction ', fmt(f, 4), '. Now lerp their t values instead of their samples: t′ = (1 − f)·', fmt(t0, 2), ' + f·', fmt(t1, 2), ' ≈ ', K('t-prime', fmt(tp.t, 4)), ' on segment ', K('segment', String(tp.segment)), '.'] },
        { note: ['The lecture prints t′ = ', K('t-prime-lecture', String(Number(tLecture.toFixed(6)))), ', from the fraction rounded to ', fmt(fRounded, 4), ' first.'] },
        { p: ['Then evaluate Catmull-Rom on segment ', String(tp.segment), ' (between p', String(tp.segment), ' and p', String(tp.segment + 1), ', influences ', influences(tp.segment, d.keyframes.length), ') at t′: p = ', K('spline-point', fmtPoint(onCurve, 4)), ' (pointAtSpline: ', fmtPoint(spline, 4), '). It lies on the curve, not on a chord.'] },
        {
          caption: 'The same on the real table, and the exact answer',
          head: ['', 't′', 'point'],
          rows: [
            ['lecture\'s table', fmt(tp.t, 4), fmtPoint(onCurve, 4)],
            ['real table, 4 per segment', K('real-t-prime', fmt(rp.t, 4)), K('real-point', fmtPoint(rs, 4))],
            ['exact (quadrature + Newton)', K('exact-t-prime', fmt(ep.t, 4)), fmtPoint(ex.pointAt(s), 4)],
          ],
        },
        { note: ['t′ still comes from a lerp between rows, so with 4 samples per segment it is off by ', fmt(Math.abs(rp.t - ep.t), 4), ' in t; more samples per segment bring it closer (try the accuracy lens).'] },
      ];
    },
  },
  {
    slug: 'constant-speed',
    title: 'Constant speed',
    show: 'playback',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; }),
    overlay: { ...FULL, lookup: false },
    text(d) {
      const N = d.curve.segmentCount, per = d.doc.duration / N;
      let lo = Infinity, hi = 0;
      for (let k = 0; k < N; k++) { const v = d.segmentWise.speedAt((k + 0.5) * per); lo = Math.min(lo, v); hi = Math.max(hi, v); }
      const v = d.controlled.speedAt(d.doc.duration / 2);
      return [
        { p: ['Both Watsons cover the whole curve in ', fmt(d.doc.duration, 1), ' s. The speed-controlled one asks the table for the point at s = time / duration, so equal times mean equal distances.'] },
        { p: ['Speed-controlled: ', K('controlled-speed', fmt(v, 4)), ' units/s everywhere (length ', fmt(d.path.length, 4), ' / ', fmt(d.doc.duration, 1), ' s). Segment-wise: from ', K('min-speed', fmt(lo, 3)), ' to ', K('max-speed', fmt(hi, 3)), ' units/s.'] },
        { note: ['Press Play and watch the two ghost trails: the green circles are evenly spaced, the orange squares are not. The speed plot shows one flat line and one staircase.'] },
      ];
    },
  },
  {
    slug: 'profiles',
    title: 'Speed profiles: uniform and parabolic ease',
    show: 'playback profile',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'parabolic', t1: 0.25, t2: 0.75 }; }),
    overlay: { ...FULL, watsons: 'both', lookup: false },
    controls: (api) => profileButtons(api, [
      { label: 'Uniform', apply: withProfile('uniform') },
      { label: 'Parabolic ease', apply: withProfile('parabolic') },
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
      if (p.kind !== 'parabolic') return [{ p: ['This step is about the uniform and parabolic profiles; choose one above.'] }];
      const vMax = 2 / (1 + p.t2 - p.t1);
      const core = (d.profile as unknown as { vMax?: number }).vMax ?? vMax;
      const phase = t < p.t1 ? 'ease in' : t <= p.t2 ? 'constant' : 'ease out';
      const formulaS = t < p.t1 ? `vMax·t² / (2·t1) = ${fmt(core, 4)}·${fmt(t, 3)}² / (2·${fmt(p.t1, 3)})`
        : t <= p.t2 ? `vMax·(t − t1/2) = ${fmt(core, 4)}·(${fmt(t, 3)} − ${fmt(p.t1 / 2, 4)})`
          : `1 − vMax·(1 − t)² / (2·(1 − t2)) = 1 − ${fmt(core, 4)}·${fmt(1 - t, 3)}² / (2·${fmt(1 - p.t2, 3)})`;
      const formulaV = t < p.t1 ? `vMax·t / t1 = ${fmt(core, 4)}·${fmt(t, 3)} / ${fmt(p.t1, 3)}`
        : t <= p.t2 ? 'vMax' : `vMax·(1 − t) / (1 − t2) = ${fmt(core, 4)}·${fmt(1 - t, 3)} / ${fmt(1 - p.t2, 3)}`;
      return [
        { p: ['Parabolic ease: the velocity ramps up linearly until t1, holds vMax until t2, and ramps down to 0 at t = 1. The area under v(t) must be 1 (the whole curve), which fixes vMax.'] },
        { p: ['vMax = 2 / (1 + t2 − t1) = 2 / (1 + ', K('t2', fmt(p.t2, 3)), ' − ', K('t1', fmt(p.t1, 3)), ') = ', K('vmax', fmt(core, 4)), '.'] },
        { p: ['At t = ', fmt(t, 3), ' (', phase, '): v(t) = ', formulaV, ' = ', K('v-formula', fmt(d.profile.velocity(t), 4)), '; s(t) = ', formulaS, ' = ', K('s-formula', fmt(d.profile.distance(t), 4)), '.'] },
        { p: now },
        { note: ['Drag the two handles on the s(t) plot to move t1 and t2; scrub the time slider to move t.'] },
      ];
    },
  },
  {
    slug: 'what-do-these-do',
    title: 'What do these do?',
    show: 'playback profile',
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'sine', t1: 0.3, t2: 0.7 }; }),
    overlay: { ...FULL, lookup: false },
    controls: (api) => profileButtons(api, [
      { label: 'Sine ease', apply: withProfile('sine') },
      { label: 'Custom', apply: withProfile('custom', [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]]) },
      { label: 'Keyframe timing', apply: withProfile('keyframes') },
      { label: 'Non-monotonic', apply: withProfile('custom', [[0, 0], [0.4, 0.6], [0.6, 0.3], [1, 1]]) },
      { label: 'Discontinuous', apply: withProfile('custom', [[0, 0], [0.5, 0.2], [0.5, 0.8], [1, 1]]) },
    ]),
    text(d) {
      const p = d.doc.profile;
      const what = {
        uniform: 'Uniform: the same speed all the way.',
        parabolic: 'Parabolic ease: speed up, cruise, slow down.',
        sine: `Sine ease (t1 = ${fmt(p.t1, 2)}, t2 = ${fmt(p.t2, 2)}): like the parabolic ease, with the velocity ramps shaped by a quarter sine, so the acceleration starts and ends smoothly.`,
        custom: `Custom: a piecewise cubic through the ${p.handles.length} handles you drag (double-click the plot to add one) that never overshoots them (Fritsch–Carlson): it goes down where they go down, and jumps where two share a time.`,
        keyframes: 'Keyframe timing: arrive at each keyframe at its handle\'s time; in between, the distance follows a piecewise cubic that never overshoots the handles.',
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

// ---------------------------------------------------------------------------------------------------------
// Rendering the blocks (text only, never HTML).

function parts(el: HTMLElement, ps: Part[]): void {
  for (const p of ps) {
    if (typeof p === 'string') el.append(p);
    else {
      const o = document.createElement('output');
      o.dataset.k = p.k;
      o.textContent = p.v;
      el.append(o);
    }
  }
}

export function renderBlocks(container: HTMLElement, blocks: Block[]): void {
  const key = JSON.stringify(blocks);
  if (container.dataset.key === key) return;
  container.dataset.key = key;
  const out: HTMLElement[] = [];
  for (const b of blocks) {
    if ('head' in b) {
      const table = document.createElement('table');
      table.className = 'lesson-table';
      if (b.caption) table.createCaption().textContent = b.caption;
      const tr = table.createTHead().insertRow();
      for (const h of b.head) { const th = document.createElement('th'); th.scope = 'col'; th.textContent = h; tr.append(th); }
      const body = table.createTBody();
      for (const row of b.rows) { const r = body.insertRow(); for (const c of row) parts(r.insertCell(), [c]); }
      out.push(table);
    } else {
      const p = document.createElement('p');
      if ('note' in b) { p.className = 'lesson-note'; parts(p, b.note); } else parts(p, b.p);
      out.push(p);
    }
  }
  container.replaceChildren(...out);
}
