// The exact method keeps its accuracy at every scale the constructors accept (issue 11, defect 3): the
// speed's turning points are found in units of the segment's size (the discriminant grows as coordinate⁴),
// and speeds and chords that would underflow are measured in scaled units. Scaling a curve by 10^e scales its
// length by 10^e and leaves every s → (segment, t) where it was.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, hermite, polyline, type ArcLengthPath, type Curve } from 'arcpace';

const scaled = (points: number[][], f: number) => points.map((p) => p.map((v) => v * f));

/** Curves with kinks in the speed, built from points in [−1, 1]² scaled by f (so never past ±1e150). */
const shapes: [string, (f: number) => Curve][] = [
  // y = −t² + t³: the speed vanishes at t = 0 and turns back at t = 2/3 (the example at f = 1e100).
  ['hermite that turns back', (f) => hermite([[0, 0], [0, 0]], scaled([[0, 0], [0, 1]], f))],
  ['Bézier with a cusp', (f) => bezier(scaled([[0, 0], [1, 1], [0, 1], [1, 0]], f))],
  ['1-D cubic turning twice', (f) => bezier(scaled([[-1, 0], [1, 0], [-1, 0], [1, 0]], f))],
  ['Catmull-Rom', (f) => catmullRom(scaled([[0, 0], [0.25, 0.5], [0.75, 0.25], [0.8, 0.275], [1, 1], [0.25, 0.75]], f))],
  ['polyline', (f) => polyline(scaled([[0, 0], [1, 0], [1, 1]], f))],
];

/** max |sAt(paramAt(s)) − s| over a grid: how well the path inverts its own arc length. */
function roundTrip(path: ArcLengthPath): number {
  let worst = 0;
  for (let i = 0; i <= 400; i++) {
    const s = i / 400;
    const p = path.paramAt(s);
    worst = Math.max(worst, Math.abs(path.sAt(p.segment, p.t) - s));
  }
  return worst;
}

describe('exact arc length at every scale from 1e-150 to 1e150', () => {
  const unit = new Map(shapes.map(([name, make]) => [name, arcLengthPath(make(1), { samplesPerSegment: 1 })]));

  it("the issue's examples: a Hermite at 1e100, a polyline at 1e-170", () => {
    const h = arcLengthPath(hermite([[0, 0], [0, 0]], [[0, 0], [0, 1e100]]), { samplesPerSegment: 1 });
    expect(roundTrip(h)).toBeLessThan(1e-12);
    expect(Math.abs(h.length / 1e100 - unit.get('hermite that turns back')!.length) / h.length * 1e100).toBeLessThan(1e-13);
    for (const method of ['lerp', 'spline', 'exact'] as const) {
      const tiny = arcLengthPath(polyline([[0, 0], [1e-170, 0]]), { method });
      expect(Math.abs(tiny.length - 1e-170) / 1e-170, method).toBeLessThan(1e-15);
      expect(tiny.pointAt(0.25)[0]! / 1e-170, method).toBeCloseTo(0.25, 14);
      expect(tiny.tangentAt(0.5), method).toEqual([1, 0]);
    }
  });

  it.each(shapes)('%s: length scales with the curve, and pointAt(s) with it', (name, make) => {
    const base = unit.get(name)!;
    expect(roundTrip(base)).toBeLessThan(1e-12);
    for (let e = -150; e <= 150; e += 15) {
      const f = 10 ** e;
      const path = arcLengthPath(make(f), { samplesPerSegment: 1 });
      expect(Math.abs(path.length / f - base.length) / base.length, `1e${e}`).toBeLessThan(1e-13);
      expect(roundTrip(path), `1e${e}`).toBeLessThan(1e-12);
      for (const s of [0.1, 0.5, 0.77]) {
        // Positions, not t: at a cusp t is ill-conditioned in s, the point is not.
        const a = path.pointAt(s), b = base.pointAt(s);
        const d = Math.hypot(...a.map((v, k) => v / f - b[k]!));
        expect(d / base.length, `1e${e} s ${s}`).toBeLessThan(1e-12);
      }
    }
  });

  it('random Catmull-Rom curves at random scales (fast-check)', () => {
    const coord = fc.double({ min: -1, max: 1, noNaN: true });
    fc.assert(fc.property(fc.array(fc.tuple(coord, coord), { minLength: 2, maxLength: 8 }), fc.integer({ min: -150, max: 150 }), (points, e) => {
      const keys = points.map(([x, y]) => [x, y]);
      const base = arcLengthPath(catmullRom(keys), { samplesPerSegment: 2 });
      fc.pre(base.length > 1e-6);
      const f = 10 ** e;
      const path = arcLengthPath(catmullRom(scaled(keys, f)), { samplesPerSegment: 2 });
      expect(Math.abs(path.length / f - base.length) / base.length).toBeLessThan(1e-12);
      expect(roundTrip(path)).toBeLessThan(1e-11);
    }), {
      numRuns: 60,
      // Found by this test: a cusp at the start of a row, where one Halley step from the lerp guess barely moves.
      examples: [
        [[[0, 0], [0, 0], [0, -4.354838641809735e-7], [0, 0], [0, 0], [-1.5584430765161245e-14, 0]], 0],
        [[[0, 0], [0, -1.2856942603898203e-17], [0, -4.354838887976934e-7], [0, 0], [0, 0]], -24],
        [[[0, -0.0000018571727928429744], [0, 0], [0, 0]], 84],
        // 1-D curves that turn back: the speed's kink must not pass for a benign turning point.
        [[[-0.0000018103382450340145, 0], [0.08742137285902984, 0], [0, 0], [0, 0]], 0],
        [[[0, 0], [0, -1.2856942603898203e-17], [0, -4.354838887976934e-7], [0, 0], [0, 0]], 0],
      ],
    });
  });
});
