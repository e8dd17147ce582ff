// The benchmark's correctness part (bench/accuracy.ts against bench/reference.ts) on curves A and B, with the
// same positions and steps as npm run bench, so BENCHMARKS.md's accuracy claims cannot silently regress.
// No timings here.
import { beforeAll, describe, expect, it } from 'vitest';
import { correctness, type Accuracy } from '../../../bench/accuracy.js';
import { curveA, curveRandom, type BenchCurve } from '../../../bench/curves.js';
import { ReferenceCurve } from '../../../bench/reference.js';
import { subjects } from '../../../bench/subjects.js';

const EXACT = ['arcpace/exact/16/reflect', 'arcpace/exact/64/reflect', 'arcpace/exact/16/duplicate'];
const DEFAULTS = 'arcpace/exact/16/duplicate';

describe.each([curveA(), curveRandom('B')])('benchmark correctness on $name', (curve: BenchCurve) => {
  let results: Map<string, Accuracy>;
  beforeAll(() => {
    const segments = curve.keyframes.length - 1;
    results = correctness(curve, subjects(), 10_000, 1000, Math.max(100_000, 100 * segments));
  });
  const get = (id: string): Accuracy => {
    const a = results.get(id);
    if (!a) throw new Error(`no result for ${id}`);
    return a;
  };

  it('measures every library against the curve it actually draws (end conventions match)', () => {
    for (const [id, a] of results) expect(a.curveCheck, id).toBeLessThan(1e-13);
  });

  it('exact method: maximum position error ≤ 1e-10 of the length, length to 1e-13', () => {
    for (const id of EXACT) {
      expect(get(id).maxRelLength, id).toBeLessThanOrEqual(1e-10);
      expect(Math.abs(get(id).lengthError), id).toBeLessThanOrEqual(1e-13);
    }
  });

  it('exact method: no backward steps, in playback or in the dense sweep', () => {
    for (const id of EXACT) {
      expect(get(id).backwardSteps, id).toBe(0);
      expect(get(id).denseBackward, id).toBe(0);
    }
  });

  it("speed uniformity at arcpace's defaults ≤ 1e-3 (and far below it)", () => {
    expect(get(DEFAULTS).uniformity).toBeLessThanOrEqual(1e-3);
    expect(get(DEFAULTS).uniformity).toBeLessThanOrEqual(1e-9);
  });

  it("Methods 1 and 2 have the chord table's error, and more samples shrink it", () => {
    for (const m of ['lerp', 'spline']) {
      const at16 = get(`arcpace/${m}/16/reflect`), at64 = get(`arcpace/${m}/64/reflect`);
      expect(at64.maxRelLength).toBeLessThan(at16.maxRelLength);
      expect(at16.maxRelLength).toBeLessThan(1e-3);
      expect(at16.lengthError).toBeLessThan(0); // chords are shorter than the curve
    }
  });
});

describe('the reference', () => {
  it("reproduces a straight line's length and points exactly enough", () => {
    const line = new ReferenceCurve([[0, 0], [1, 0], [2, 0], [3, 0]], 'reflect');
    expect(Math.abs(line.length - 3)).toBeLessThan(1e-14);
    const p = line.pointAtS(0.5);
    expect(Math.abs(p[0]! - 1.5)).toBeLessThan(1e-14);
  });

  it("matches a parabola's closed-form arc length, which uniform Catmull-Rom reproduces between its ends", () => {
    // Keyframes (x, c·x²) at x = 0 … 10: every interior segment is exactly the parabola, whose length from
    // x0 to x1 is [x·√(1 + 4c²x²)/2 + asinh(2cx)/(4c)] from x0 to x1.
    const c = 0.7;
    const ref = new ReferenceCurve(Array.from({ length: 11 }, (_, x) => [x, c * x * x]), 'reflect');
    const F = (x: number) => (x * Math.sqrt(1 + 4 * c * c * x * x)) / 2 + Math.asinh(2 * c * x) / (4 * c);
    const exact = F(9) - F(1);
    const measured = ref.cumulative[9]! - ref.cumulative[1]!;
    expect(Math.abs(measured - exact) / exact).toBeLessThan(1e-14);
    // And the inverse: the point at the arc length where x = 5 is (5, 25c).
    const at = ref.paramAtLength(ref.cumulative[1]! + F(5) - F(1));
    const p = ref.point(at.segment, at.t);
    expect(Math.hypot(p[0]! - 5, p[1]! - 25 * c)).toBeLessThan(1e-12);
  });
});
