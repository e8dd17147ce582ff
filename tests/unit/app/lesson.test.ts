// Every sentence that states a fact about the curve on screen is computed from it: checked here against the
// core (computed independently), and against curves where the fact is the other way round (a polyline's
// speed jumps at its keyframes; a Catmull-Rom's does not).
import { describe, expect, it } from 'vitest';
import { arcLengthPath, buildSampleTable, catmullRom, graph, polyline } from 'arcpace';
import { createDerive, type Derived } from '../../../src/app/derive/derive.js';
import { controlledFacts, segmentWiseFacts } from '../../../src/app/derive/facts.js';
import { plainText, type Block, type Part } from '../../../src/app/derive/text.js';
import { speedCaption } from '../../../src/app/derive/viewModel.js';
import { withFittedView } from '../../../src/app/model/curve.js';
import type { Doc } from '../../../src/app/model/doc.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { LECTURE_NORMALIZED, LECTURE_ROWS } from '../../../src/app/lesson/lectureData.js';
import { STEPS, continuity, controlledPrediction, convergenceNote, matrixForm, printedRule, segmentWisePrediction } from '../../../src/app/lesson/steps.js';
import { stepText } from '../../../src/app/lesson/lesson.js';

const LECTURE = [[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]] as [number, number][];

/** The parts of some blocks, flattened, and the number behind each key. */
function parts(blocks: Block[]): Part[] {
  return blocks.flatMap((b) => ('p' in b ? b.p : 'note' in b ? b.note : 'lines' in b ? b.lines.flat() : b.rows.flat()));
}
const value = (blocks: Block[], key: string): string => {
  const p = parts(blocks).find((x) => typeof x !== 'string' && x.k === key);
  if (!p || typeof p === 'string') throw new Error(`no number keyed ${key}`);
  return p.v;
};
const num = (blocks: Block[], key: string) => Number(value(blocks, key));
const text = (blocks: Block[]) => blocks.map((b) => plainText(parts([b]))).join('\n');

function stepState(n: number, change: (d: Doc) => void = () => {}): { d: Derived; blocks: Block[] } {
  const doc = withFittedView(STEPS[n - 1]!.doc());
  change(doc);
  const d = createDerive()(doc);
  return { d, blocks: STEPS[n - 1]!.text(d, { time: 0, rows: 1 }) };
}

describe('step 2: the speed control problem, in numbers true for the curve', () => {
  const { d, blocks } = stepState(2);
  const path = arcLengthPath(catmullRom(LECTURE));
  const starts = path.segmentStarts;

  it('gives each segment\'s average speed, length ÷ time, and their ratio (3.28 on the lecture\'s curve, not 4.55)', () => {
    for (let k = 0; k < 4; k++) {
      const len = (starts[k + 1]! - starts[k]!) * path.length;
      expect(num(blocks, `seg-avg-${k}`)).toBeCloseTo(len / 1.5, 4);
    }
    const lengths = [0, 1, 2, 3].map((k) => starts[k + 1]! - starts[k]!);
    expect(num(blocks, 'speed-ratio')).toBeCloseTo(Math.max(...lengths) / Math.min(...lengths), 2);
    expect(num(blocks, 'speed-ratio')).toBeCloseTo(3.28, 2);
  });

  it('gives the true range of his speed, from a dense scan of |C′(t)|·N / duration', () => {
    const curve = catmullRom(LECTURE);
    let lo = Infinity, hi = 0;
    for (let k = 0; k < 4; k++) for (let j = 0; j <= 2000; j++) {
      const v = curve.derivative(k, j / 2000);
      const s = (Math.hypot(v[0]!, v[1]!) * 4) / 6;
      lo = Math.min(lo, s); hi = Math.max(hi, s);
    }
    expect(num(blocks, 'min-speed')).toBeCloseTo(lo, 2);
    expect(num(blocks, 'max-speed')).toBeCloseTo(hi, 2);
  });

  it('says the speed does not jump at the keyframes of a Catmull-Rom curve, with the speed at p1 from both sides', () => {
    expect(text(blocks)).toMatch(/does not jump at the keyframes: a Catmull-Rom curve is C¹/);
    expect(text(blocks)).not.toMatch(/jumps at every keyframe/);
    const f = segmentWiseFacts(d);
    expect(f.jumps).toBe(false);
    // 1.00347, 0.54422 and 0.53359 at the lecture's three inner keyframes, the same on both sides.
    expect(f.atKeyframes.map(([a]) => Number(a.toFixed(5)))).toEqual([1.00347, 0.54422, 0.53359]);
    for (const [a, b] of f.atKeyframes) expect(Math.abs(a - b) / a).toBeLessThan(1e-12);
    expect(num(blocks, 'speed-at-p1')).toBeCloseTo(1.00347, 4);
  });

  it('says it does jump where the curve is a polyline, and where', () => {
    const { d: p } = stepState(2, (doc) => { doc.curve = { ...doc.curve, type: 'polyline' }; });
    const f = segmentWiseFacts(p);
    expect(f.jumps).toBe(true);
    const b = continuity(p, f);
    expect(plainText('p' in b ? b.p : [])).toMatch(/^On this curve his speed jumps at the keyframes: at p\d from [\d.]+ to [\d.]+ units\/s at once\.$/);
    // A polyline's segment-wise speed is its chord length × N / duration, constant on each segment.
    const line = polyline(LECTURE);
    const want = [0, 1, 2, 3].map((k) => (Math.hypot(LECTURE[k + 1]![0] - LECTURE[k]![0], LECTURE[k + 1]![1] - LECTURE[k]![1]) * 4) / 6);
    expect(f.min).toBeCloseTo(Math.min(...want), 9);
    expect(f.max).toBeCloseTo(Math.max(...want), 9);
    void line;
  });
});

describe('step 1: the chords close in on the true length', () => {
  it('says what the numbers show: a quarter per doubling from 8 chords on, and 2 and 4 chords giving the same length', () => {
    const cos = graph(Math.cos, 0, 2 * Math.PI, 1, { derivative: (x) => -Math.sin(x) });
    const exact = arcLengthPath(cos).length;
    const note = convergenceNote(cos, exact);
    expect(note).toMatch(/^From 8 chords on, each doubling cuts the shortfall to about a quarter\./);
    expect(note).toContain('2 and 4 chords give the same length');
    const at = (n: number) => exact - buildSampleTable(cos, { samplesPerSegment: n, segmentEnds: false }).totalLength;
    for (const n of [8, 16, 32, 64, 128]) expect(at(n) / at(2 * n)).toBeGreaterThan(3.5);
    expect(at(4) / at(8)).toBeLessThan(3.5);
    expect(at(2)).toBeCloseTo(at(4), 12);
  });

  it('a curve of no length falls short by 0, 0 %, not NaN (issue 24)', () => {
    const { blocks } = stepState(1, (doc) => {
      doc.curve = { ...doc.curve, type: 'polyline' };
      doc.keyframes = doc.keyframes.map(() => [1, 1]);
    });
    expect(Number(value(blocks, 'exact'))).toBe(0);
    expect(value(blocks, 'shortfall-pct')).toBe('0');
    expect(text(blocks)).not.toContain('NaN');
  });
});

describe('step 3: the Catmull-Rom matrix, with the row\'s numbers', () => {
  it('gives the weights ½·[1 t t² t³]·M and a point that is the table\'s sample', () => {
    const { d } = stepState(3);
    const table = buildSampleTable(catmullRom(LECTURE), { samplesPerSegment: 4, segmentEnds: false });
    for (const r of [1, 5, 9, 14]) {
      const b = matrixForm(d, table.segment[r]!, table.t[r]!);
      const p = value([b], 'matrix-point').replace(/[()]/g, '').split(', ').map(Number);
      expect(p[0]).toBeCloseTo(table.samples[2 * r]!, 4);
      expect(p[1]).toBeCloseTo(table.samples[2 * r + 1]!, 4);
      const w = value([b], 'weights').replace(/[()]/g, '').split(', ').map(Number);
      expect(w.reduce((a, x) => a + x, 0)).toBeCloseTo(1, 6);
    }
    // t = 0.25: the lecture's s1 = CatmullRom(p0 p0 p1 p2; 0.25).
    expect(value([matrixForm(d, 0, 0.25)], 'weights')).toBe('(-0.070313, 0.867188, 0.226563, -0.023438)');
  });
});

describe('step 5: the lecture\'s printed Normalized column, and the rule it does not follow', () => {
  it('counts the printed values that are cut off and those that are rounded, from the lecture\'s own numbers', () => {
    const b = printedRule();
    const total = LECTURE_ROWS.at(-1)!.arcLength;
    let trunc = 0, round = 0;
    LECTURE_ROWS.forEach((r, i) => {
      const v = r.arcLength / total, printed = LECTURE_NORMALIZED[i]!;
      const byRound = Math.round(v * 1e4) / 1e4 === printed, byTrunc = Math.floor(v * 1e4) / 1e4 === printed;
      if (byTrunc && !byRound) trunc++;
      if (byRound && !byTrunc) round++;
    });
    expect([num([b], 'printed-truncated'), num([b], 'printed-rounded')]).toEqual([trunc, round]);
    expect([trunc, round]).toEqual([2, 5]);
    expect(plainText('note' in b ? b.note : [])).toContain('0.105961 → 0.1059');
    expect(plainText('note' in b ? b.note : [])).toContain('0.479475 → 0.4795');
  });

  it('shows the printed column in the Sample table', () => {
    expect(STEPS[4]!.normalized!()).toEqual(LECTURE_NORMALIZED);
  });
});

describe('step 7 and the speed plot\'s caption', () => {
  it('step 7: the speed-controlled Watson keeps length / duration, and the plot is described as it is', () => {
    const { d, blocks } = stepState(7);
    expect(num(blocks, 'controlled-speed')).toBeCloseTo(arcLengthPath(catmullRom(LECTURE)).length / 6, 4);
    expect(Number(value(blocks, 'controlled-ripple'))).toBeLessThan(1e-9);
    expect(text(blocks)).toMatch(/one that rises and falls, with no jump at the keyframes/);
    expect(text(blocks)).not.toMatch(/staircase/);
    expect(controlledFacts(d).ripple).toBeLessThan(1e-9);
  });

  it('step 7 with the lecture\'s Method 2 on 4 samples per segment: the wobble, measured, and why', () => {
    const { d, blocks } = stepState(7, (doc) => { doc.method = 'spline'; });
    const c = controlledFacts(d);
    expect(d.path.method).toBe('spline');
    expect(c.ripple).toBeGreaterThan(0.1);
    expect(num(blocks, 'controlled-min')).toBeCloseTo(c.min, 2);
    expect(num(blocks, 'controlled-max')).toBeCloseTo(c.max, 2);
    expect(num(blocks, 'controlled-ripple-pct')).toBeCloseTo(100 * c.ripple, 1);
    expect(text(blocks)).toMatch(/Method 2 finds t′ by a straight line between two rows/);
    expect(text(blocks)).toMatch(/one that wobbles from row to row/);
    expect(text(blocks)).not.toMatch(/one flat line/);
    // The buttons say which method is on, and switch it.
    const buttons = STEPS[6]!.controls!(d, { time: 0, rows: 1 })[0]!;
    expect(buttons.kind === 'buttons' && buttons.buttons.map((b) => [b.label, !!b.pressed])).toEqual([['Exact method', false], ['Method 2', true], ['Method 1', false]]);
  });

  it('step 7 with Method 1: steady along the chords, and how far from the exact position', () => {
    const { d, blocks } = stepState(7, (doc) => { doc.method = 'lerp'; });
    expect(Number(value(blocks, 'controlled-ripple'))).toBeLessThan(1e-6);
    const exact = arcLengthPath(catmullRom(LECTURE));
    let worst = 0;
    for (let i = 0; i <= 4000; i++) {
      const s = i / 4000, a = d.path.pointAt(s), b = exact.pointAt(s);
      worst = Math.max(worst, Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!));
    }
    // The lens's 2000 s values miss a little of the worst case between them, never more than that.
    expect(num(blocks, 'lerp-error')).toBeGreaterThan(0.9 * worst);
    expect(num(blocks, 'lerp-error')).toBeLessThanOrEqual(worst + 1e-4);
    expect(text(blocks)).toMatch(/along the chords between samples, not the curve/);
  });

  it('the caption calls the exact method\'s Watson steady, and says why Method 2 at 4 samples per segment wobbles', () => {
    const exact = createDerive()(withFittedView(PRESETS.lectureExact.make()));
    expect(speedCaption(exact).controlled).toMatch(/^a steady 0\.786 units\/s \(the exact method\)\.$/);
    expect(speedCaption(exact).segmentWise).toMatch(/no jump at the keyframes/);
    const lecture = createDerive()(withFittedView(PRESETS.lecture.make()));
    const c = controlledFacts(lecture);
    expect(c.ripple).toBeGreaterThan(0.1);
    expect(speedCaption(lecture).controlled).toBe(`from ${c.min.toFixed(2)} to ${c.max.toFixed(2)} units/s under the uniform profile, a ${(100 * c.ripple).toFixed(1)} % wobble: Method 2 lerps t′ between the table's rows, so his speed changes from row to row; more samples per segment, or the exact method, make it steady.`);
    const lerp = createDerive()(withFittedView({ ...PRESETS.lectureExact.make(), method: 'lerp' }));
    expect(speedCaption(lerp).controlled).toMatch(/^a steady 0\.7\d\d units\/s, but along the chords between samples \(Method 1\), not the curve: up to 0\.0\d\d from where the exact method puts him\.$/);
    const chordsAreCurve = createDerive()(withFittedView({ ...PRESETS.lectureExact.make(), method: 'lerp', curve: { ...PRESETS.lectureExact.make().curve, type: 'polyline' } }));
    expect(speedCaption(chordsAreCurve).controlled).toMatch(/along the chords between samples \(Method 1\), which here are the curve itself\.$/);
    const poly = createDerive()(withFittedView({ ...PRESETS.lectureExact.make(), curve: { ...PRESETS.lectureExact.make().curve, type: 'polyline' } }));
    expect(speedCaption(poly).segmentWise).toMatch(/jumping at the keyframes/);
  });
});

describe('step 8: the lecture\'s three pieces, the current one marked', () => {
  it('marks the piece for the time shown, and its numbers are the profile\'s', () => {
    const doc = withFittedView(STEPS[7]!.doc());
    const d = createDerive()(doc);
    for (const [time, piece] of [[0.1, 0], [0.5, 1], [0.9, 2]] as const) {
      const blocks = STEPS[7]!.text(d, { time, rows: 1 });
      const marked = blocks.filter((b): b is Extract<Block, { lines: Part[][] }> => 'lines' in b).map((b) => b.current);
      expect(marked).toEqual([piece, piece]);
      expect(num(blocks, 'v-formula')).toBeCloseTo(d.profile.velocity(time), 4);
      expect(num(blocks, 's-formula')).toBeCloseTo(d.profile.distance(time), 4);
    }
  });
});

describe('step 10: speed limits from curvature', () => {
  it('states the tightest bend, its limit and the plan\'s duration for the curve shown', () => {
    const { d, blocks } = stepState(10);
    const path = d.path;
    let k = 0;
    for (let i = 0; i <= 20000; i++) k = Math.max(k, path.curvatureAt(i / 20000));
    for (const s of path.segmentStarts) k = Math.max(k, path.curvatureAt(s), path.curvatureAt(Math.max(0, s - 1e-12)));
    expect(num(blocks, 'kappa-max')).toBeCloseTo(k, 4);
    expect(num(blocks, 'limit-at-bend')).toBeCloseTo(Math.sqrt(d.doc.profile.maxLateral / k), 4);
    expect(num(blocks, 'plan-duration')).toBeCloseTo(d.plan!.duration, 3);
    expect(num(blocks, 'constant-duration')).toBeCloseTo(path.length / d.doc.profile.speed, 3);
    expect(d.duration).toBe(d.plan!.duration);
  });

  it('says which limit binds: the bend, the top speed when the bend allows more, or a corner', () => {
    const bent = stepState(10);
    expect(text(bent.blocks)).toMatch(/the bend sets the limit/);
    // a_lat = 10: √(10 / 2.2656) ≈ 2.10 > 1.2, so the top speed binds everywhere.
    const fast = stepState(10, (doc) => { doc.profile = { ...doc.profile, maxLateral: 10 }; });
    const k = num(fast.blocks, 'kappa-max');
    expect(num(fast.blocks, 'bend-allows')).toBeCloseTo(Math.sqrt(10 / k), 4);
    expect(num(fast.blocks, 'bend-allows')).toBeGreaterThan(fast.d.doc.profile.speed);
    expect(num(fast.blocks, 'limit-at-bend')).toBe(fast.d.doc.profile.speed);
    expect(text(fast.blocks)).toMatch(/even there the top speed is the limit/);
    expect(text(fast.blocks)).not.toMatch(/under the top speed/);
    // A polyline turns at its keyframes with no radius at all: the plan stops there.
    const poly = stepState(10, (doc) => { doc.curve = { ...doc.curve, type: 'polyline' }; });
    expect(poly.d.plan!.limitAt(poly.d.path.segmentStarts[1]! * poly.d.path.length)).toBe(0);
    expect(num(poly.blocks, 'corner-s')).toBeCloseTo(poly.d.path.segmentStarts[1]!, 3);
    expect(num(poly.blocks, 'limit-at-bend')).toBe(0);
    expect(() => num(poly.blocks, 'kappa-max')).toThrow();
    expect(text(poly.blocks)).toMatch(/stops at each corner/);
    // A curve that turns back inside a segment, on a straight line: no bend anywhere, but a stop.
    const back = stepState(10, (doc) => { doc.keyframes = [[1, 1], [3, 1], [2, 1]]; });
    const corners = back.d.plan!.corners;
    expect(corners.length).toBeGreaterThan(0);
    expect(num(back.blocks, 'corner-s')).toBeCloseTo(corners[0]! / back.d.path.length, 3);
    expect(text(back.blocks)).not.toMatch(/does not bend/);
    // A straight line: only the top speed and the acceleration limit him.
    const line = stepState(10, (doc) => { doc.keyframes = [[1, 1], [3, 1], [5, 1]]; });
    expect(line.d.plan!.corners).toEqual([]);
    expect(num(line.blocks, 'limit-at-bend')).toBe(line.d.doc.profile.speed);
    expect(text(line.blocks)).toMatch(/does not bend/);
    expect(text(line.blocks)).toMatch(/brakes only to stop at the end/);
  });

  it('says why there is no plan when the method is not exact, instead of numbers', () => {
    const { d, blocks } = stepState(10, (doc) => { doc.method = 'spline'; });
    expect(d.plan).toBe(null);
    expect(text(blocks)).toMatch(/exact/);
    expect(() => num(blocks, 'plan-duration')).toThrow();
  });
});

describe('sentences stay true when the curve is not the lecture\'s', () => {
  /** Five keyframes on a straight line, equally spaced: equal segments, and a straight curve. */
  const line = (doc: Doc) => { doc.keyframes = [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]]; };
  /** The same keyframes as a polyline: one speed everywhere, and chords that are the curve. */
  const evenPolyline = (doc: Doc) => { line(doc); doc.curve = { ...doc.curve, type: 'polyline' }; };

  it('step 2 on equal segments says so, and gives no ratio of lengths', () => {
    const { d, blocks } = stepState(2, line);
    const f = segmentWiseFacts(d);
    expect(f.longest / f.shortest).toBeCloseTo(1, 9);
    expect(text(blocks)).toMatch(/happen to be the same length/);
    expect(text(blocks)).not.toMatch(/not the same length|times as long/);
    // The end segments (duplicated ends) speed up and slow down; the inner ones are steady.
    expect(text(blocks)).toMatch(/changes inside the segments, though their averages are the same/);
  });

  it('step 2 with one segment, and with a segment of no length, says what happens there', () => {
    const one = stepState(2, (doc) => { doc.keyframes = [[0, 0], [1, 1]]; });
    expect(text(one.blocks)).toMatch(/one segment, so it takes the whole playback/);
    expect(text(one.blocks)).not.toMatch(/times as long|Infinity/);
    const zero = stepState(2, (doc) => { doc.keyframes = [[0, 0], [1, 0], [1, 0], [2, 0]]; doc.curve = { ...doc.curve, type: 'polyline' }; });
    expect(text(zero.blocks)).toMatch(/One segment has no length at all/);
    expect(text(zero.blocks)).not.toMatch(/Infinity/);
  });

  it('step 2 on a closed polyline names a keyframe that exists where the speed jumps', () => {
    const { blocks } = stepState(2, (doc) => {
      doc.keyframes = [[0, 0], [4, 0], [4, 1], [0, 3]];
      doc.curve = { ...doc.curve, type: 'polyline', closed: true };
    });
    const named = /jumps at the keyframes: at p(\d+)/.exec(text(blocks));
    expect(named).not.toBeNull();
    expect(Number(named![1])).toBeLessThan(4);
  });

  it('step 3 gives the matrix form only for the lecture\'s kind of curve', () => {
    expect(text(stepState(3).blocks)).toMatch(/Catmull-Rom as a matrix|CatmullRom\(p0 p0 p1 p2/);
    const reflect = stepState(3, (doc) => { doc.curve = { ...doc.curve, ends: 'reflect' }; });
    expect(text(reflect.blocks)).not.toMatch(/CatmullRom\(/);
    expect(text(reflect.blocks)).toMatch(/matrix form of the lecture holds for uniform Catmull-Rom/);
    expect(reflect.blocks.some((b) => 'lines' in b)).toBe(false);
  });

  it('steps 5 and 6 on a straight line give no cause for an error that is not there', () => {
    const five = stepState(5, line);
    expect(text(five.blocks)).toMatch(/lands on the same point to four decimals/);
    expect(text(five.blocks)).not.toMatch(/cuts the corners/);
    const six = stepState(6, evenPolyline);
    expect(text(six.blocks)).toMatch(/agrees with the exact t′ to four decimals/);
  });

  it('step 6 reads the printed table on the lecture\'s curve, so it works on a curve of fewer segments', () => {
    const { blocks } = stepState(6, (doc) => { doc.keyframes = doc.keyframes.slice(0, 3); });
    expect(text(blocks)).toMatch(/the lecture's Catmull-Rom curve on segment 2 \(between p2 and p3, influences p1 p2 p3 p4\)/);
    const lecture = catmullRom(LECTURE);
    const printed = stepState(6).blocks;
    expect(value(blocks, 'spline-point')).toBe(value(printed, 'spline-point'));
    expect(lecture.segmentCount).toBe(4);
  });

  it('the speed plot\'s caption: one speed on an evenly spaced polyline, no keyframe in between on one segment', () => {
    expect(speedCaption(stepState(7, evenPolyline).d).segmentWise).toMatch(/one speed all along this curve/);
    expect(speedCaption(stepState(7, (doc) => { doc.keyframes = [[0, 0], [1, 1]]; }).d).segmentWise).toMatch(/one segment, so no keyframe in between/);
    expect(speedCaption(stepState(7).d).segmentWise).toMatch(/every segment takes the same time, long or short/);
  });

  it('step 7 on an evenly spaced polyline: no wobble for Method 2, and the orange line is flat too', () => {
    const { d, blocks } = stepState(7, (doc) => { evenPolyline(doc); doc.method = 'spline'; });
    expect(controlledFacts(d).ripple).toBeLessThan(1e-3);
    expect(text(blocks)).not.toMatch(/Watson wobbles|wobbles from row to row|nearly evenly/);
    expect(text(blocks)).toMatch(/a second flat line/);
    expect(text(blocks)).toMatch(/and so are the orange squares here/);
  });
});

describe('a step whose text cannot be computed for the curve', () => {
  it('says so in the panel instead of throwing out of the render', () => {
    const { d } = stepState(6);
    const broken = { ...STEPS[5]!, text: () => { throw new RangeError('segment must be 0 to 1, got 2'); } };
    const blocks = stepText(broken, d, { time: 0, rows: 1 });
    expect(text(blocks)).toMatch(/cannot be computed for the curve on screen \(segment must be 0 to 1, got 2\)/);
    expect(stepText(STEPS[5]!, d, { time: 0, rows: 1 })).toEqual(STEPS[5]!.text(d, { time: 0, rows: 1 }));
  });
});

describe('steps 5 and 6 with the looked-up arc length scrubbed away from 0.7 (issue 21)', () => {
  it('step 5 finds the printed rows around s, its inverse lerp and the exact point at s, and claims (4.21, 1.24) only where it holds', () => {
    for (const s of [0, 0.31, 0.7, 0.8, 1]) {
      const { d, blocks } = stepState(5, (doc) => { doc.lookup = s; });
      const i = Math.max(0, Math.min(LECTURE_NORMALIZED.length - 2, LECTURE_NORMALIZED.findIndex((v, r) => r > 0 && v >= s) - 1));
      expect(value(blocks, 'printed-rows')).toBe(`${i} and ${i + 1}`);
      const v0 = LECTURE_NORMALIZED[i]!, v1 = LECTURE_NORMALIZED[i + 1]!;
      expect(num(blocks, 'printed-fraction')).toBeCloseTo((s - v0) / (v1 - v0), 4);
      const exact = arcLengthPath(catmullRom(LECTURE)).pointAt(s);
      expect(value(blocks, 'exact-point')).toBe(`(${exact[0]!.toFixed(4)}, ${exact[1]!.toFixed(4)})`);
      expect(value(blocks, 'lookup-scrub')).toBe(String(s));
      expect(text(blocks).includes('(4.21, 1.24) to two places')).toBe(s === 0.7);
      expect(d.doc.lookup).toBe(s);
    }
  });
  it('step 6 says "the lecture prints" t′ only at 0.7, and its scrub sets the lookup', () => {
    expect(text(stepState(6).blocks)).toContain('The lecture prints t′ = 0.349375');
    const { d, blocks } = stepState(6, (doc) => { doc.lookup = 0.4; });
    expect(text(blocks)).not.toContain('The lecture prints t′');
    expect(STEPS[5]!.scrub!(d, 'lookup', 0.42)).toEqual({ type: 'lookup', value: 0.42 });
    expect(STEPS[5]!.scrub!(d, 'other', 0.42)).toBe(null);
  });
});

describe('Predict (issue 21): the answers are computed for the curve on screen', () => {
  const partsOf = (ps: Part[]) => plainText(ps);
  const keyed = (ps: Part[], k: string) => (ps.find((p) => typeof p !== 'string' && p.k === k) as { v: string }).v;
  it('step 2: after 1/N of the time the segment-wise Watson is at p1; where 1/N of the length is depends on segment 0', () => {
    const { d } = stepState(2);
    const p = segmentWisePrediction(d)!;
    const path = arcLengthPath(catmullRom(LECTURE));
    expect(p.time).toBe(d.duration / 4);
    const share = path.segmentStarts[1]!;
    expect(keyed(p.answer, 'predict-share')).toBe((100 * share).toFixed(1));
    expect(share).toBeGreaterThan(0.25);
    expect(partsOf(p.answer)).toContain('so s = 0.25 comes before p1');
    // Where the app plays him then: the start of segment 1.
    expect(d.segmentWise.paramAt(p.time)).toEqual({ segment: 1, t: 0 });
    // Four equal chords: p1 is 1/4 of the way along too.
    const { d: even } = stepState(2, (doc) => { doc.curve = { ...doc.curve, type: 'polyline' }; doc.keyframes = [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]]; });
    expect(partsOf(segmentWisePrediction(even)!.answer)).toContain('so p1 is also 1/4 of the way along');
    // Five segments: 1.2 s of 6 s is 0.99999… of a segment in doubles; Show me's time puts him at p1 still.
    const { d: five } = stepState(2, (doc) => { doc.keyframes = [...doc.keyframes, [6.5, 1.1]]; doc.tangents = [...doc.tangents, [1, 0]]; doc.profile = { ...doc.profile, times: [0, 0.2, 0.4, 0.6, 0.8, 1] }; });
    const p5 = segmentWisePrediction(five)!;
    expect(five.curve.segmentCount).toBe(5);
    expect(five.segmentWise.paramAt(p5.time).segment).toBe(1);
    expect(p5.question).toContain('at 1.20 s (1/5 of the 6.0 s)');
    // One segment: nothing to predict about keyframes.
    const { d: one } = stepState(2, (doc) => { doc.keyframes = doc.keyframes.slice(0, 2); doc.profile = { ...doc.profile, times: [0, 1] }; });
    expect(segmentWisePrediction(one)).toBe(null);
  });
  it('step 7: at half the time the speed-controlled Watson is at s = 0.5, the segment-wise one at p2, elsewhere on this curve', () => {
    const { d } = stepState(7);
    const p = controlledPrediction(d)!;
    expect(p.time).toBe(d.duration / 2);
    expect(keyed(p.answer, 'predict-s')).toBe('0.5000');
    const path = arcLengthPath(catmullRom(LECTURE));
    const q = path.pointAt(0.5);
    expect(keyed(p.answer, 'predict-point')).toBe(`(${q[0]!.toFixed(4)}, ${q[1]!.toFixed(4)})`);
    expect(keyed(p.answer, 'predict-seg-s')).toBe(path.segmentStarts[2]!.toFixed(4));
    expect(partsOf(p.answer)).toContain('The segment-wise Watson is at p2');
    expect(partsOf(p.answer)).toContain('elsewhere');
  });
});
