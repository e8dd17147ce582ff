/**
 * Lesson mode: the lecture's sequence, one step per screen, as data. Each step names the document it loads,
 * which views it shows, what the curve canvas draws, its controls (as Actions), and its explanation as blocks
 * of text whose numbers are computed by the core as they are shown. The only typed numbers are the
 * lecture's printed table (lectureData.ts). No DOM here: the views render what this describes.
 */
import {
  locate, paramAt, pointAtLerp, pointAtSpline, sampleTableFromRows, type SampleTable,
} from 'arcpace';
import type { Derived } from '../derive/derive.js';
import { fmt, fmtPoint } from '../derive/format.js';
import { convergenceOf, exactPath } from '../derive/reference.js';
import type { CurveOverlay } from '../derive/lessonView.js';
import { K, type Block, type Part } from '../derive/text.js';
import { fitView, type Doc, type Point } from '../model/doc.js';
import { PRESETS } from '../model/presets.js';
import type { Action } from '../update/actions.js';
import { LECTURE_NORMALIZED, LECTURE_ROWS, LECTURE_ROWS_WITH_ENDS } from './lectureData.js';

export interface LessonContext {
  /** Normalized time of the playhead, 0 … 1. */
  time: number;
  /** Rows revealed so far (the row-by-row step). */
  rows: number;
}

export interface LessonButton { label: string; action: Action; pressed?: boolean; disabled?: boolean; id?: string }
export type { CurveOverlay };

export type LessonControl =
  | { kind: 'buttons'; label: string; buttons: LessonButton[] }
  | { kind: 'slider'; id: string; label: string; min: number; max: number; value: number; toAction: (value: number) => Action };

export interface LessonStep {
  slug: string;
  title: string;
  /** The app views the step needs: any of 'playback', 'profile', 'lookup', 'table'. */
  show: string;
  doc(): Doc;
  overlay: CurveOverlay;
  /** The table the Sample table shows instead of the document's (the lecture's printed one). */
  table?: () => SampleTable;
  /** Reveal the table row by row. */
  rowByRow?: boolean;
  controls?(d: Derived, ctx: LessonContext): LessonControl[];
  text(d: Derived, ctx: LessonContext): Block[];
}

const FULL: CurveOverlay = { rows: null, chords: false, watsons: 'both', lookup: true, ticks: true };

const memo = <T>(make: () => T): (() => T) => {
  const box: { value?: T } = {};
  return () => ('value' in box ? box.value! : (box.value = make()));
};
export const printedTable = memo(() => sampleTableFromRows(LECTURE_ROWS));
export const printedTableWithEnds = memo(() => sampleTableFromRows(LECTURE_ROWS_WITH_ENDS));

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
// The steps.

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
    doc: () => lectureDoc((d) => { d.method = 'exact'; d.lookup = null; d.profile = { ...d.profile, kind: 'parabolicEase', t1: 0.25, t2: 0.75 }; }),
    overlay: { ...FULL, watsons: 'both', lookup: false },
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
      const core = (d.profile as unknown as { vMax: number }).vMax;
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
        sineEase: `Sine ease (t1 = ${fmt(p.t1, 2)}, t2 = ${fmt(p.t2, 2)}): like the parabolic ease, with the velocity ramps shaped by a quarter sine, so the acceleration starts and ends smoothly.`,
        custom: `Custom: a piecewise cubic through the ${p.handles.length} handles you drag (double-click the plot to add one) that never overshoots them (Fritsch–Carlson): it goes down where they go down, and jumps where two share a time.`,
        keyframeTiming: 'Keyframe timing: arrive at each keyframe at its handle\'s time; in between, the distance follows a piecewise cubic that never overshoots the handles.',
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
