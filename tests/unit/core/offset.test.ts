// offset(curve, d) and offsetCusps (issue 20): checked against independent references: the offset's length
// against ∫|C′|·|1 − dκ| dt by composite Simpson on a fine grid (κ from C′ and a difference of C′), its points
// against C ± d·n, its derivative against a difference of its points, and the cusps of a parabola's offset
// against the closed form (κ(x) = 2a / (1 + 4a²x²)^{3/2} = 1/d).
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, closestPoint, graph, offset, offsetCusps, polyline } from 'arcpace';

/** ∫ |C′|·|1 − dκ| dt over the curve, Simpson with 4,000 panels a segment, C″ by a central difference of C′. */
function referenceLength(curve: ReturnType<typeof catmullRom>, d: number): number {
  const N = 4000, h = 1e-6;
  let total = 0;
  for (let c = 0; c < curve.segmentCount; c++) {
    const f = (t: number) => {
      const v = curve.derivative(c, t);
      const a = curve.derivative(c, Math.min(1, t + h)), b = curve.derivative(c, Math.max(0, t - h));
      const dt = Math.min(1, t + h) - Math.max(0, t - h);
      const acc = [(a[0]! - b[0]!) / dt, (a[1]! - b[1]!) / dt];
      const speed = Math.hypot(v[0]!, v[1]!);
      const kappa = (v[0]! * acc[1]! - v[1]! * acc[0]!) / speed ** 3;
      return speed * Math.abs(1 - d * kappa);
    };
    let sum = f(0) + f(1);
    for (let i = 1; i < N; i++) sum += (i % 2 ? 4 : 2) * f(i / N);
    total += (sum / (3 * N));
  }
  return total;
}

describe('offset', () => {
  const road = catmullRom([[0, 0], [4, 1], [8, -1], [12, 2], [16, 0]]);
  it('a straight line moves to the left of travel, and keeps its length', () => {
    const line = polyline([[0, 0], [10, 0]]);
    const left = offset(line, 2), right = offset(line, -2);
    expect(left.point(0, 0.5)).toEqual([5, 2]);
    expect(right.point(0, 0.5)).toEqual([5, -2]);
    expect(arcLengthPath(left).length).toBeCloseTo(10, 12);
  });
  it('its points are C + d·n: |P − C| = |d|, perpendicular to C′, on the left', () => {
    const lane = offset(road, 0.75);
    for (let c = 0; c < road.segmentCount; c++) {
      for (const t of [0, 0.13, 0.5, 0.87, 1]) {
        const p = lane.point(c, t), q = road.point(c, t), v = road.derivative(c, t);
        const dx = p[0]! - q[0]!, dy = p[1]! - q[1]!;
        expect(Math.hypot(dx, dy)).toBeCloseTo(0.75, 12);
        expect(dx * v[0]! + dy * v[1]!).toBeCloseTo(0, 10);
        expect(v[0]! * dy - v[1]! * dx).toBeGreaterThan(0);
      }
    }
  });
  it('its derivative is C′·(1 − dκ), the slope of its points', () => {
    const lane = offset(road, -1.2);
    for (let c = 0; c < road.segmentCount; c++) {
      for (const t of [0.1, 0.4, 0.9]) {
        const h = 1e-6, a = lane.point(c, t + h), b = lane.point(c, t - h), v = lane.derivative(c, t);
        expect(v[0]).toBeCloseTo((a[0]! - b[0]!) / (2 * h), 5);
        expect(v[1]).toBeCloseTo((a[1]! - b[1]!) / (2 * h), 5);
      }
    }
  });
  it('its own arc length is ∫|C′|·|1 − dκ| dt (both sides, where it does not fold)', () => {
    for (const d of [0.5, -0.5, 1.5]) {
      const exact = arcLengthPath(offset(road, d)).length;
      expect(Math.abs(exact - referenceLength(road, d)) / exact).toBeLessThan(1e-8);
    }
  });
  it('works with the rest of the core: closestPoint finds a point of the lane on the lane', () => {
    const lane = arcLengthPath(offset(road, 1));
    const p = lane.pointAt(0.37);
    const hit = closestPoint(lane, p);
    expect(hit.distance).toBeLessThan(1e-9);
    expect(hit.s).toBeCloseTo(0.37, 8);
  });
  it('refuses what it cannot offset, by name', () => {
    expect(() => offset(catmullRom([[0, 0, 0], [1, 1, 1]]), 1)).toThrow(/offset: curve must be 2-D/);
    expect(() => offset(road, Number.NaN)).toThrow(/offset: distance/);
    expect(() => offset({} as never, 1)).toThrow(/offset: curve must be a Curve/);
  });
});

describe('offsetCusps', () => {
  // y = x² on [−1, 1]: κ = 2 / (1 + 4x²)^{3/2}, largest (2) at x = 0. To the left of travel (+x) is the
  // concave side, so the offset at d folds where κ > 1/d: for d = 1, between x = ±√((2^{2/3} − 1) / 4).
  const parabola = graph((x) => x * x, -1, 1, 4, { derivative: (x) => 2 * x });
  const arc = (x: number) => (x * Math.sqrt(1 + 4 * x * x)) / 2 + Math.asinh(2 * x) / 4;
  it('finds the two cusps of the parabola\'s inner offset where 1 − dκ = 0, as s of the curve', () => {
    const x = Math.sqrt((2 ** (2 / 3) - 1) / 4);
    const L = arc(1) - arc(-1);
    const want = [(arc(-x) - arc(-1)) / L, (arc(x) - arc(-1)) / L];
    const got = offsetCusps(parabola, 1);
    expect(got.length).toBe(2);
    expect(got[0]).toBeCloseTo(want[0]!, 9);
    expect(got[1]).toBeCloseTo(want[1]!, 9);
  });
  it('none on the outer side, none below the fold, none at d = 0', () => {
    expect(offsetCusps(parabola, -1)).toEqual([]);
    expect(offsetCusps(parabola, 0.49)).toEqual([]);
    expect(offsetCusps(parabola, 0)).toEqual([]);
  });
});
