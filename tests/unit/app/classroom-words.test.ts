// Issue 18, items 3–9: what the lesson's steps say and show, checked against the curve on screen: the table's
// Normalized column only once it is known, the lecture's rows told apart (exact or estimate), the printed
// samples' legend with their distance from the curve, one definition for each figure shown twice (the ripple,
// the lowest speed limit, the looked-up point), and words a student does not trip on.
import { closestPoint } from 'arcpace';
import { describe, expect, it } from 'vitest';
import { createDerive, type Derived } from '../../../src/app/derive/derive.js';
import { controlledFacts, lowestLimit } from '../../../src/app/derive/facts.js';
import { lens } from '../../../src/app/derive/lens.js';
import { exactPath } from '../../../src/app/derive/reference.js';
import { plainText, type Block, type Part } from '../../../src/app/derive/text.js';
import { viewModel, type ViewModel } from '../../../src/app/derive/viewModel.js';
import { lessonView } from '../../../src/app/lesson/lesson.js';
import { LECTURE_ROWS } from '../../../src/app/lesson/lectureData.js';
import { STEPS, lectureRowNote } from '../../../src/app/lesson/steps.js';
import { withFittedView } from '../../../src/app/model/curve.js';
import type { Doc } from '../../../src/app/model/doc.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { initialState, type AppState } from '../../../src/app/model/session.js';
import { reduce } from '../../../src/app/update/reduce.js';

const SIZES = { curve: { width: 800, height: 500 }, profile: { width: 400, height: 200 } };

function parts(blocks: Block[]): Part[] {
  return blocks.flatMap((b) => ('p' in b ? b.p : 'note' in b ? b.note : 'lines' in b ? b.lines.flat() : b.rows.flat()));
}
const text = (blocks: Block[]) => blocks.map((b) => plainText(parts([b]) as Part[])).join('\n');
const value = (blocks: Block[], key: string): string | null => {
  const p = parts(blocks).find((x) => typeof x !== 'string' && x.k === key);
  return p && typeof p !== 'string' ? p.v : null;
};

/** The app's state and view model at lesson step n (rows revealed: `rows`), as the page would show them. */
function atStep(n: number, rows = 1, change: (d: Doc) => void = () => {}): { state: AppState; d: Derived; vm: ViewModel; blocks: Block[] } {
  const doc = STEPS[n - 1]!.doc();
  change(doc);
  let state = reduce(initialState(withFittedView(PRESETS.lectureExact.make())), { type: 'openStep', step: n, doc });
  if (rows !== 1) state = reduce(state, { type: 'lessonRows', rows });
  const d = createDerive()(state.doc);
  const lv = lessonView(state, d);
  return { state, d, vm: viewModel(state, d, lv, SIZES), blocks: STEPS[n - 1]!.text(d, { time: 0, rows: state.lesson!.rows }) };
}

describe('step 3: the table row by row', () => {
  it('leaves the Normalized column empty until the last row, which holds the total', () => {
    const mid = atStep(3, 6);
    expect(mid.vm.table.limit).toBe(6);
    expect(mid.vm.table.pending).toBe(true);
    expect(text(mid.blocks)).toMatch(/The Normalized column stays empty until the last row/);
    const all = atStep(3, 17);
    expect(all.vm.table.pending).toBe(false);
    expect(text(all.blocks)).toMatch(/Only now can each row be divided by it/);
  });

  it('tells the lecture\'s exact values from its estimates, row by row', () => {
    const d = atStep(3).d;
    const t = d.table;
    const at = (r: number) => t.samples.subarray(2 * r, 2 * r + 2);
    // Row 0: p0 at arc length 0, both exact.
    expect(plainText(lectureRowNote(LECTURE_ROWS[0]!, t.arcLength[0]!, at(0)))).toMatch(/both as computed here/);
    // Row 4 is keyframe p1 (3, 0.85): its sample is exact, its arc length the slide's estimate.
    const row4 = plainText(lectureRowNote(LECTURE_ROWS[4]!, t.arcLength[4]!, at(4)));
    expect(row4).toMatch(/the sample as computed here/);
    expect(row4).toContain(`computed: ${t.arcLength[4]!.toFixed(4)}`);
    // Row 1 is neither.
    expect(plainText(lectureRowNote(LECTURE_ROWS[1]!, t.arcLength[1]!, at(1)))).toMatch(/estimates made for the slide/);
    // Every keyframe row's sample is the keyframe.
    for (const r of [0, 4, 8, 12, 16]) expect(plainText(lectureRowNote(LECTURE_ROWS[r]!, t.arcLength[r]!, at(r)))).not.toMatch(/estimates made/);
  });

  it('numbers the rows from 0, and says so', () => {
    expect(text(atStep(3, 17).blocks)).toContain('Row 16 (rows are numbered from 0 to 16)');
  });
});

describe('steps 5 and 6: the lecture\'s printed samples', () => {
  for (const n of [5, 6]) {
    it(`step ${n}: the legend calls the dots the lecture's estimates and says how far off the curve they are`, () => {
      const { vm, d } = atStep(n);
      const table = lessonView(atStep(n).state, d)!.table!;
      let off = 0;
      for (let r = 0; r < table.rows; r++) off = Math.max(off, closestPoint(exactPath(d.curve), table.samples.subarray(2 * r, 2 * r + 2)).distance);
      expect(off).toBeGreaterThan(0.01);
      expect(vm.samplesLegend).toBe(`the lecture's printed samples: estimates for its slides, up to ${off.toFixed(3)} off the curve`);
    });
  }
  it('outside the lesson the dots are the table\'s samples', () => {
    const doc = withFittedView(PRESETS.lectureExact.make());
    const s = initialState(doc), d = createDerive()(doc);
    expect(viewModel(s, d, null, SIZES).samplesLegend).toBe('samples');
  });

  it('step 5 shows one figure for the looked-up point: the table and the note agree', () => {
    const { blocks } = atStep(5);
    const note = value(blocks, 'printed-point-exact')!;
    const table = blocks.find((b) => 'rows' in b && !!b.caption?.includes('unrounded'));
    expect(table && 'rows' in table ? table.rows.find((r) => r[0] === 'point')![1] : null).toBe(note);
  });

  it('step 6 names the lecture\'s samples of the rows it reads, and measures a finer table instead of pointing at a hidden lens', () => {
    const { blocks } = atStep(6);
    expect(value(blocks, 'rows')).toBe('11 and 12');
    expect(text(blocks)).toContain('rows 11 and 12 (the lecture\'s samples s9 and s10)');
    expect(text(blocks)).not.toMatch(/accuracy lens/);
    expect(Number(value(blocks, 't-prime-off-finer'))).toBeLessThan(Number(value(blocks, 't-prime-off')));
  });
});

describe('one definition for figures shown twice', () => {
  it('the lens\'s speed ripple is the caption\'s wobble for the same curve and method', () => {
    for (const method of ['spline', 'lerp', 'exact'] as const) {
      const doc = { ...withFittedView(PRESETS.lecture.make()), method };
      const d = createDerive()(doc);
      expect(doc.profile.kind).toBe('uniform');
      const L = lens(d);
      expect(Math.abs(L.ripple - controlledFacts(d).ripple), method).toBeLessThanOrEqual(1e-12);
      if (method === 'spline') expect(L.ripple).toBeGreaterThan(0.1);
    }
  });

  it('the lens under the exact method does not ask for 1 sample per segment as if it mattered', () => {
    const doc = withFittedView(PRESETS.lectureExact.make());
    const state = reduce(initialState(doc), { type: 'lens', on: true });
    const vm = viewModel(state, createDerive()(doc), null, SIZES);
    expect(vm.lens!.needed).toBe('any (the exact method does not use the rows)');
  });

  it('step 10: the limit legend\'s low end is the sentence\'s limit at the tightest bend, at the same digits', () => {
    const { vm, blocks, d } = atStep(10);
    expect(vm.limitLegend!.lo).toBe(value(blocks, 'limit-at-bend'));
    expect(Number(vm.limitLegend!.lo)).toBeCloseTo(lowestLimit(d)!, 4);
    // w = v² is used in the plan's lines, not only named.
    const lines = blocks.find((b) => 'lines' in b);
    expect(lines && 'lines' in lines ? lines.lines.map((l) => l[0]).join(' ') : '').toMatch(/w ≤ w_prev/);
  });
});

describe('words', () => {
  it('no step says "of itself" for a steady speed, nor names a function of the API', () => {
    for (let n = 1; n <= STEPS.length; n++) {
      for (const method of ['exact', 'lerp', 'spline'] as const) {
        const { blocks } = atStep(n, 1, (doc) => { if (n === 7) doc.method = method; });
        const said = text(blocks);
        expect(said, `step ${n}`).not.toMatch(/varies by 0 of itself|e-\d+ of itself|pointAtLerp|pointAtSpline|the lecture's\)/);
      }
    }
    const exact = atStep(7);
    expect(text(exact.blocks)).toMatch(/the same at every moment/);
  });

  it('step 2 draws only the segment-wise Watson\'s speed, whom it has introduced, and says what the plot is', () => {
    const { vm, blocks } = atStep(2);
    expect(vm.speedPlot.show).toEqual({ segment: true, speed: false });
    expect(text(blocks)).toMatch(/his true speed, in units\/s, over the seconds of the playback/);
    expect(atStep(7).vm.speedPlot.show).toEqual({ segment: true, speed: true });
  });

  it('step 4 highlights no rows (it shows no lookup)', () => {
    expect(atStep(4).vm.table.highlight).toBe(-1);
    expect(atStep(5).vm.table.highlight).toBeGreaterThanOrEqual(0);
  });
});

describe('more samples per segment, under the exact method (item 12)', () => {
  it('step 7 says they do not change this Watson, and what they do under Method 2, measured', () => {
    const { blocks, d } = atStep(7);
    expect(d.doc.method).toBe('exact');
    const r = [4, 8, 16].map((n) => Number(value(blocks, `m2-ripple-${n}`)));
    expect(r[0]).toBeGreaterThan(r[1]!);
    expect(r[1]).toBeGreaterThan(r[2]!);
    const at4 = controlledFacts(createDerive()({ ...d.doc, method: 'spline', samplesPerSegment: 4 })).ripple;
    expect(r[0]).toBeCloseTo(100 * at4, 1);
    expect(text(blocks)).toMatch(/the exact method does not read the table's rows/);
    expect(text(atStep(7, 1, (doc) => { doc.method = 'spline'; }).blocks)).not.toMatch(/does not read the table's rows/);
  });

  it('the controls say so beside Samples per segment under the exact method only', () => {
    const doc = withFittedView(PRESETS.lectureExact.make());
    expect(viewModel(initialState(doc), createDerive()(doc), null, SIZES).controls.sppNote).toMatch(/samples per segment change the table only/);
    const spline = { ...doc, method: 'spline' as const };
    expect(viewModel(initialState(spline), createDerive()(spline), null, SIZES).controls.sppNote).toBe(null);
  });
});

describe('handles (items 14 and 15)', () => {
  it('a graph\'s keyframes are fixed points, said so, not handles', () => {
    const doc = withFittedView(PRESETS.cos.make());
    expect(doc.curve.type).toBe('graph');
    const keys = viewModel(initialState(doc), createDerive()(doc), null, SIZES).handles.filter((h) => h.kind === 'key');
    expect(keys.length).toBeGreaterThan(1);
    for (const h of keys) {
      expect(h.disabled).toBe(true);
      expect(h.cls).toBe('fixed');
      expect(h.title).toMatch(/cannot be dragged/);
    }
    const own = withFittedView(PRESETS.lectureExact.make());
    expect(viewModel(initialState(own), createDerive()(own), null, SIZES).handles.filter((h) => h.kind === 'key').every((h) => !h.disabled && h.cls === '')).toBe(true);
  });

  it('t2 dragged onto t1: both handles say there are two, and only then', () => {
    const base = withFittedView(PRESETS.lectureExact.make());
    const at = (t1: number, t2: number) => {
      const doc = { ...base, profile: { ...base.profile, kind: 'parabolicEase' as const, t1, t2 } };
      return viewModel(initialState(doc), createDerive()(doc), null, SIZES).profile.handles;
    };
    const apart = at(0.3, 0.7);
    expect(apart.map((h) => h.cls)).toEqual(['', '']);
    const together = at(0.5, 0.5);
    expect(together.map((h) => h.cls)).toEqual(['stacked', 'stacked']);
    expect(together[0]!.title).toMatch(/Profile handle t2 is in the same place/);
    expect(together[1]!.title).toMatch(/Profile handle t1 is in the same place/);
  });
});

describe('numbers written for people (item 19)', () => {
  it('a picked lookup is written at 6 decimals in its field; the document keeps the whole number', () => {
    const doc = withFittedView(PRESETS.lectureExact.make());
    const s = reduce(initialState(doc), { type: 'pick', s: 0.5574567407521672 });
    expect(s.doc.lookup).toBe(0.5574567407521672);
    expect(viewModel(s, createDerive()(s.doc), null, SIZES).lookup.value).toBe('0.557457');
    // A value typed by hand shows as typed.
    const typed = reduce(initialState(doc), { type: 'field', field: 'lookup', text: '0.125' });
    expect(viewModel(typed, createDerive()(typed.doc), null, SIZES).lookup.value).toBe('0.125');
  });

  it('the CSV holds the table\'s 4 decimals, or every digit when asked', async () => {
    const { tableCsv } = await import('../../../src/app/derive/exports.js');
    const doc = { ...withFittedView(PRESETS.lectureExact.make()), samplesPerSegment: 10, segmentEnds: false };
    const table = createDerive()(doc).table;
    const rounded = tableCsv(table).trim().split('\n'), full = tableCsv(table, true).trim().split('\n');
    expect(rounded.every((line) => line.split(',').every((v) => !/\.\d{5,}/.test(v)))).toBe(true);
    expect(full.some((line) => line.split(',').some((v) => /\.\d{10,}/.test(v)))).toBe(true);
    // The same numbers, to the table's 4 decimals.
    for (let r = 1; r < rounded.length; r++) {
      const a = rounded[r]!.split(',').map(Number), b = full[r]!.split(',').map(Number);
      a.forEach((v, i) => expect(Math.abs(v - b[i]!)).toBeLessThanOrEqual(5e-5 + 1e-12));
    }
  });
});
