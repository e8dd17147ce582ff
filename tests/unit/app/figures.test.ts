// The lesson's figures (issue 21): the error chart's numbers and the magnifier's points come from the core;
// checked here against the core computed independently (buildSampleTable, pointAtLerp, the exact path).
import { describe, expect, it } from 'vitest';
import { arcLengthPath, buildSampleTable, catmullRom, locate, pointAtLerp, pointAtSpline } from 'arcpace';
import { createDerive } from '../../../src/app/derive/derive.js';
import { controlledFacts } from '../../../src/app/derive/facts.js';
import { CHART_COUNTS, errorChartOf, magnifierOf, unrolledOf } from '../../../src/app/derive/figures.js';
import { withFittedView } from '../../../src/app/model/curve.js';
import { STEPS } from '../../../src/app/lesson/steps.js';

const LECTURE = [[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]] as [number, number][];

describe('Error against samples per segment', () => {
  const curve = catmullRom(LECTURE);
  const chart = errorChartOf(curve);
  const exact = arcLengthPath(curve, { samplesPerSegment: 64 });
  it('measures n = 1, 2, 4 … 64', () => expect(chart.n).toEqual([...CHART_COUNTS]));
  it('the shortfall is 1 − the chord table\'s total / the exact length', () => {
    chart.n.forEach((n, k) => {
      const chords = buildSampleTable(curve, { samplesPerSegment: n, segmentEnds: false }).totalLength;
      expect(chart.shortfall[k]).toBeCloseTo(1 - chords / exact.length, 12);
    });
    // A chord is never longer than its arc, and more of them fall less short.
    for (let k = 1; k < chart.n.length; k++) expect(chart.shortfall[k]).toBeLessThan(chart.shortfall[k - 1]!);
    expect(chart.shortfall[0]).toBeGreaterThan(0);
  });
  it('Method 1\'s largest distance is the largest over 2,000 values of s of |lerp of the table − exact point|', () => {
    chart.n.forEach((n, k) => {
      const table = buildSampleTable(curve, { samplesPerSegment: n });
      let worst = 0;
      for (let i = 0; i < 2000; i++) {
        const s = i / 1999, p = pointAtLerp(table, s), q = exact.pointAt(s);
        worst = Math.max(worst, Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!));
      }
      expect(chart.method1[k]).toBeCloseTo(worst, 10);
    });
    expect(chart.method1[chart.n.length - 1]).toBeLessThan(chart.method1[0]! / 100);
  });
  it('Method 2\'s ripple is the speed-controlled Watson\'s under Method 2 and the uniform profile, as step 7 says it', () => {
    const doc = withFittedView(STEPS[6]!.doc());
    for (const n of [4, 8, 16]) {
      const d = createDerive()({ ...doc, method: 'spline', samplesPerSegment: n, profile: { ...doc.profile, kind: 'uniform' } });
      expect(chart.ripple[chart.n.indexOf(n)]).toBeCloseTo(controlledFacts(d).ripple, 12);
    }
    // 63.2 % at 4 samples per segment on the lecture's curve (the figure step 7 prints).
    expect((100 * chart.ripple[2]!).toFixed(1)).toBe('63.2');
  });
  it('a long curve stops at the counts whose tables stay under the row limit, and still has one', () => {
    const keys = Array.from({ length: 20001 }, (_, i) => [i, Math.sin(i)] as [number, number]);
    const c = errorChartOf(catmullRom(keys));
    expect(c.n).toEqual([1, 2, 4, 8]);
  });
});

describe('the Magnifier', () => {
  const doc = withFittedView(STEPS[4]!.doc());
  const d = createDerive()(doc);
  const m = magnifierOf(d, 0.7);
  const exact = arcLengthPath(d.curve, { samplesPerSegment: 64 });
  it('puts Method 1 on the chord of the document\'s table, Method 2 on the curve and the exact point where the exact path does', () => {
    const q = exact.pointAt(0.7);
    expect(m.exact[0]).toBeCloseTo(q[0]!, 12);
    expect(m.exact[1]).toBeCloseTo(q[1]!, 12);
    const table = buildSampleTable(d.curve, { samplesPerSegment: 4, segmentEnds: false });
    expect(m.m1).toEqual([...pointAtLerp(table, 0.7)]);
    expect(m.m2).toEqual([...pointAtSpline(d.curve, table, 0.7)]);
    expect(m.d1).toBeCloseTo(Math.hypot(m.m1[0] - q[0]!, m.m1[1] - q[1]!), 12);
    // The figures step 5 prints: Method 1 misses by 0.0030; on the chord from row 9 to row 10.
    expect(m.d1.toFixed(4)).toBe('0.0030');
    expect(m.rows).toEqual([9, 10]);
    expect(m.d2).toBeLessThan(m.d1);
  });
  it('shows a window wide enough for all three points', () => {
    for (const p of [m.m1, m.m2]) expect(Math.hypot(p[0] - m.exact[0], p[1] - m.exact[1])).toBeLessThan(m.radius);
    expect(m.curve.length).toBeGreaterThan(10);
  });
});

describe('the Unrolled curve', () => {
  const curve = catmullRom(LECTURE);
  const table = buildSampleTable(curve, { samplesPerSegment: 4, segmentEnds: false });
  it('is the table on a ruler: its total, a tick per row at its normalized arc length, the keyframes where the segments start', () => {
    const u = unrolledOf(curve, table, null, 0.7, null, (c) => `p${c}`);
    expect(u.total).toBe(table.totalLength);
    expect(Array.from(u.normalized)).toEqual(Array.from(table.normalized));
    expect(u.keys.map((k) => k.name)).toEqual(['p0', 'p1', 'p2', 'p3', 'p4']);
    expect(u.keys.map((k) => k.s)).toEqual([0, table.normalized[4], table.normalized[8], table.normalized[12], 1]);
  });
  it('looks s up as Method 1 does: the rows around it, the inverse lerp and the lerped point', () => {
    for (const s of [0, 0.31, 0.7, 1]) {
      const u = unrolledOf(curve, table, null, s, 0.25, (c) => `p${c}`);
      const { index, fraction } = locate(table, s);
      expect(u.lookup.i).toBe(index);
      expect(u.lookup.f).toBeCloseTo(fraction, 12);
      expect(u.lookup.point).toEqual([...pointAtLerp(table, s)]);
      // Method 2: the rows' t lerped, and the curve there (the core's pointAtSpline).
      expect(u.lookup.spline).toEqual([...pointAtSpline(curve, table, s)]);
      expect(u.watson).toBe(0.25);
    }
  });
});
