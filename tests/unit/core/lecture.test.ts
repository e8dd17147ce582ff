// The lecture's worked numbers, reproduced: the printed table, the lookup of 0.7, Method 1 and Method 2,
// and the same steps on the real Catmull-Rom through the lecture's keyframes.
import { describe, expect, it } from 'vitest';
import {
  arcLengthBetween, arcLengthPath, buildSampleTable, catmullRom, locate, paramAt, parabolicEase, pointAtLerp,
  pointAtSpline, sampleTableFromRows, segmentWiseParam, tableRow,
} from 'arcpace';
import { LECTURE_KEYFRAMES, LECTURE_NORMALIZED, LECTURE_ROWS, LECTURE_ROWS_WITH_ENDS } from '../../fixtures/lecture.js';

describe('the lecture\'s printed table', () => {
  const table = sampleTableFromRows(LECTURE_ROWS);

  it('normalizes to the printed column', () => {
    expect(table.rows).toBe(17);
    expect(table.totalLength).toBeCloseTo(4.7187, 10);
    // The lecture prints four decimals, sometimes truncated (0.10596 as 0.1059): within 1e-4 of each.
    LECTURE_NORMALIZED.forEach((v, i) => expect(Math.abs(table.normalized[i]! - v)).toBeLessThan(1e-4));
  });

  it('finds 0.7 between rows 9 and 10 with an inverse lerp of 0.3975', () => {
    const { index, fraction } = locate(table, 0.7);
    expect(index).toBe(9);
    expect(fraction).toBeCloseTo(0.3975, 3);
    // The lecture's own arithmetic on its rounded column: (0.7 − 0.6872) / (0.7194 − 0.6872).
    expect((0.7 - 0.6872) / (0.7194 - 0.6872)).toBeCloseTo(0.3975, 4);
  });

  it('gives Method 1\'s point (4.21, 1.24)', () => {
    const p = pointAtLerp(table, 0.7);
    expect(p[0]).toBeCloseTo(4.21, 2);
    expect(p[1]).toBeCloseTo(1.24, 2);
    // With the lecture's fraction 0.3975 the lerp is 0.6025·s9 + 0.3975·s10 = (4.209625, 1.2400625).
    expect(0.6025 * 4.15 + 0.3975 * 4.3).toBeCloseTo(4.209625, 9);
  });

  it('gives Method 2\'s t′ ≈ 0.3494 on segment 2 from the 20-row table with segment ends', () => {
    const withEnds = sampleTableFromRows(LECTURE_ROWS_WITH_ENDS);
    expect(withEnds.rows).toBe(20);
    expect(withEnds.segmentEnds).toBe(true);
    const { index, fraction } = locate(withEnds, 0.7);
    expect(tableRow(withEnds, index)).toMatchObject({ segment: 2, t: 0.25 });
    expect(fraction).toBeCloseTo(0.3975, 3);
    const p = paramAt(withEnds, 0.7);
    expect(p.segment).toBe(2);
    expect(p.t).toBeCloseTo(0.3494, 4);
  });

  it('reads t′ across a segment boundary of the 17-row table as (c, 1)', () => {
    const p = paramAt(table, (table.normalized[3]! + table.normalized[4]!) / 2);
    expect(p.segment).toBe(0);
    expect(p.t).toBeCloseTo(0.875, 12);
  });
});

describe('the lecture\'s keyframes through the real Catmull-Rom', () => {
  const curve = catmullRom(LECTURE_KEYFRAMES);

  it('has 4 segments, and the 17-row and 20-row tables', () => {
    expect(curve.segmentCount).toBe(4);
    expect(buildSampleTable(curve, { samplesPerSegment: 4, segmentEnds: false }).rows).toBe(17);
    expect(buildSampleTable(curve, { samplesPerSegment: 4 }).rows).toBe(20);
  });

  it('uses p0, p0, p1, p2 for the first segment and p2, p3, p4, p4 for the last', () => {
    // Uniform Catmull-Rom in matrix form, 0.5·[(2P1) + (−P0 + P2)t + (2P0 − 5P1 + 4P2 − P3)t² + (−P0 + 3P1 − 3P2 + P3)t³].
    const cr = (P0: number, P1: number, P2: number, P3: number, t: number) =>
      0.5 * (2 * P1 + (-P0 + P2) * t + (2 * P0 - 5 * P1 + 4 * P2 - P3) * t * t + (-P0 + 3 * P1 - 3 * P2 + P3) * t ** 3);
    const [p0, p1, p2, p3, p4] = LECTURE_KEYFRAMES as [number, number][];
    for (const t of [0.25, 0.5, 0.75]) {
      const first = curve.point(0, t);
      const last = curve.point(3, t);
      for (const d of [0, 1]) {
        expect(first[d]).toBeCloseTo(cr(p0![d]!, p0![d]!, p1![d]!, p2![d]!, t), 12);
        expect(last[d]).toBeCloseTo(cr(p2![d]!, p3![d]!, p4![d]!, p4![d]!, t), 12);
      }
    }
  });

  it('builds a table whose rows follow the lecture\'s accumulation of chords', () => {
    const table = buildSampleTable(curve, { samplesPerSegment: 4, segmentEnds: false });
    let acc = 0;
    for (let r = 1; r < table.rows; r++) {
      acc += Math.hypot(table.samples[2 * r]! - table.samples[2 * r - 2]!, table.samples[2 * r + 1]! - table.samples[2 * r - 1]!);
      expect(table.arcLength[r]).toBeCloseTo(acc, 12);
    }
    expect(table.totalLength).toBeCloseTo(4.7104, 4);
    // The chord sum is shorter than the true length, which the exact method measures.
    expect(arcLengthBetween(curve)).toBeGreaterThan(table.totalLength);
    expect(arcLengthBetween(curve)).toBeCloseTo(4.714512, 5);
  });

  it('runs both methods at s = 0.7 and keeps them within a few thousandths of the exact point', () => {
    const table = buildSampleTable(curve, { samplesPerSegment: 4 });
    const lerp = pointAtLerp(table, 0.7);
    const spline = pointAtSpline(curve, table, 0.7);
    const exact = arcLengthPath(curve).pointAt(0.7);
    expect(Math.hypot(lerp[0]! - exact[0]!, lerp[1]! - exact[1]!)).toBeLessThan(0.01);
    expect(Math.hypot(spline[0]! - exact[0]!, spline[1]! - exact[1]!)).toBeLessThan(0.01);
    expect(paramAt(table, 0.7).segment).toBe(2);
  });

  it('plays segment-wise with equal time per segment', () => {
    expect(segmentWiseParam(curve, 0.3)).toEqual({ segment: 1, t: expect.closeTo(0.2, 12) });
    expect(segmentWiseParam(curve, 1)).toEqual({ segment: 3, t: 1 });
  });
});

describe('the lecture\'s parabolic easing', () => {
  it('has vMax = 2 / (1 + t2 − t1) and the three-piece v(t) and s(t)', () => {
    const t1 = 0.2, t2 = 0.7;
    const e = parabolicEase(t1, t2);
    const vMax = 2 / (1 + t2 - t1);
    expect(e.vMax).toBeCloseTo(vMax, 15);
    expect(e.velocity(0.1)).toBeCloseTo(vMax * (0.1 / t1), 14);
    expect(e.velocity(0.5)).toBeCloseTo(vMax, 14);
    expect(e.velocity(0.85)).toBeCloseTo(vMax * (1 - (0.85 - t2) / (1 - t2)), 14);
    expect(e.distance(0.1)).toBeCloseTo(vMax * (0.01 / (2 * t1)), 14);
    expect(e.distance(0.5)).toBeCloseTo(vMax * (0.5 - t1 / 2), 14);
    expect(e.distance(0.85)).toBeCloseTo(vMax * (0.85 - t1 / 2 - (0.85 - t2) ** 2 / (2 * (1 - t2))), 14);
    expect(e.distance(0)).toBe(0);
    expect(e.distance(1)).toBeCloseTo(1, 14);
  });
});
