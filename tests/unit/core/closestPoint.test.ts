// closestPoint: the global nearest point, against brute force (dense samples, every local minimum refined).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, bezier, catmullRom, closestPoint, graph, hermite, polyline, type Curve, type MutablePoint } from 'arcpace';
import { bruteNearest } from '../../bruteForce.js';
import { anyCurve, coord } from '../../geometryArbitraries.js';
import { mulberry32, randomKeyframes } from '../../../bench/curves.js';

/** The answer is consistent: its point is curve.point(segment, t), at its distance, at s = sAt(segment, t). */
function consistent(path: ReturnType<typeof arcLengthPath>, q: number[], got: ReturnType<typeof closestPoint>): void {
  expect(got.point).toEqual(path.curve.point(got.segment, got.t));
  expect(got.s).toBe(path.sAt(got.segment, got.t));
  const d = Math.hypot(...got.point.map((v, k) => v - q[k]!));
  expect(Math.abs(got.distance - d)).toBeLessThanOrEqual(1e-15 * (1 + d));
}

describe('closestPoint', () => {
  it('agrees with 10⁶ samples + refinement to 1e-9 of the length, on 1000 random keyframes', { timeout: 120_000 }, () => {
    const path = arcLengthPath(catmullRom(randomKeyframes(1000, 0xc1000)));
    const next = mulberry32(0x9e3779b9);
    for (let i = 0; i < 6; i++) {
      const q = [next() * 1200 - 100, next() * 1200 - 100];
      const got = closestPoint(path, q);
      const ref = bruteNearest(path.curve, q, 1000); // 1000 segments × 1000 samples
      expect(Math.abs(got.distance - ref.distance)).toBeLessThanOrEqual(1e-9 * path.length);
      consistent(path, q, got);
    }
  });

  it('agrees with brute force on random curves in 2, 3 and 5 dimensions (closed, cusps, coincident keyframes)', { timeout: 120_000 }, () => {
    fc.assert(fc.property(anyCurve, fc.array(coord, { minLength: 5, maxLength: 5 }), (curve, raw) => {
      const path = arcLengthPath(curve);
      const q = raw.slice(0, curve.dimension);
      const got = closestPoint(path, q);
      const ref = bruteNearest(curve, q, 400);
      // 1e-9 of the length, and the ties: distances within 16 ulps of the largest coordinate are equal.
      let reach = Math.max(...q.map(Math.abs));
      for (let k = 0; k < curve.segmentCount; k++) for (const t of [0, 0.5, 1]) reach = Math.max(reach, ...curve.point(k, t).map(Math.abs));
      // (and at least a few subnormals: coordinates near 5e-324 have only a few bits)
      const tol = 1e-9 * path.length + 32 * Number.EPSILON * reach + 4 * Number.MIN_VALUE;
      expect(Math.abs(got.distance - ref.distance)).toBeLessThanOrEqual(tol);
      consistent(path, q, got);
    }), { numRuns: 200 });
  });

  it('finds the nearest of two far-apart candidates, not the local one (a U with q between its arms)', () => {
    // A U: down one arm, round the bottom, up the other. q sits between the arms, nearer the right one.
    const u = arcLengthPath(hermite([[0, 10], [0, 0], [4, 0], [4, 10]], [[0, -10], [0, -10], [0, 10], [0, 10]]));
    const got = closestPoint(u, [2.5, 8]);
    expect(got.segment).toBe(2);
    expect(Math.abs(got.distance - 1.5)).toBeLessThan(1e-6);
  });

  it('finds the foot of the perpendicular on a straight segment that stops at its end (retracted handles)', () => {
    // b1 = b2 = b3: a straight line walked ever slower, C′(1) = 0. (C − q)·C′ is then zero at t = 1 as well
    // as at the foot, which once let the root finder settle on the end.
    const line = arcLengthPath(bezier([[0, 0, -90], [0, -100, 0], [0, -100, 0], [0, -100, 0]]));
    const got = closestPoint(line, [0, 0, 0]);
    expect(Math.abs(got.distance - 9000 / Math.hypot(90, 100))).toBeLessThan(1e-12);
    // Stopping at both ends (a closed Catmull-Rom through two keyframes: both tangents 0), with the foot
    // 1/500 of the segment from its end: (C − q)·C′ has a double root at the end and one just before it,
    // closer than the root finder's 32 samples (fast-check seeds 4 and 316515810 of the property above).
    const [a, b] = [[-5.570251121852456, -5.005294175759847e-92], [2.6543039189028353e-151, 0.019320900688250224]];
    const there = arcLengthPath(catmullRom([a, b], { closed: true }));
    const q = [4.253447320860697e-23, 5.090222965118868e-93];
    const d = [b[0]! - a[0]!, b[1]! - a[1]!], len = Math.hypot(d[0]!, d[1]!);
    const perpendicular = Math.abs(d[0]! * (q[1]! - a[1]!) - d[1]! * (q[0]! - a[0]!)) / len;
    const foot = closestPoint(there, q);
    expect(Math.abs(foot.distance - perpendicular)).toBeLessThan(1e-15);
    expect(foot.point[0]).toBeCloseTo(a[0]! + (d[0]! * ((q[0]! - a[0]!) * d[0]! + (q[1]! - a[1]!) * d[1]!)) / (len * len), 9);
  });

  it('breaks ties towards the smaller s', () => {
    // The centre of a square is 1/2 from the middle of each side: the first side wins.
    const square = arcLengthPath(polyline([[0, 0], [1, 0], [1, 1], [0, 1]], { closed: true }));
    const centre = closestPoint(square, [0.5, 0.5]);
    expect(centre).toMatchObject({ segment: 0, t: 0.5, s: 0.125, distance: 0.5 });
    // A closed curve's start is also its end: s = 0, not 1.
    expect(closestPoint(square, [-1, -1])).toMatchObject({ segment: 0, t: 0, s: 0 });
    // A polyline that doubles back over itself: the first pass wins.
    const back = arcLengthPath(polyline([[0, 0], [2, 0], [0, 0]]));
    expect(closestPoint(back, [1, 1])).toMatchObject({ segment: 0, t: 0.5, s: 0.25, distance: 1 });
    // Seen from so far that every point of the curve is within the tie of every other: s = 0. (Only the
    // ends of a piece that are local minima used to be offered: these gave s = 1 and s = 0.5.)
    expect(closestPoint(arcLengthPath(polyline([[0, 0], [0, 1]])), [0, 1e140])).toMatchObject({ segment: 0, t: 0, s: 0 });
    expect(closestPoint(arcLengthPath(polyline([[0, 0], [1, 1], [2, 0]])), [1, 1e140])).toMatchObject({ segment: 0, t: 0, s: 0 });
  });

  it('on curves that are not cubic: a graph, and a helix without secondDerivative', () => {
    const cos = graph(Math.cos, 0, 2 * Math.PI, 8);
    const path = arcLengthPath(cos);
    const next = mulberry32(5);
    for (let i = 0; i < 20; i++) {
      const q = [next() * 8 - 1, next() * 4 - 2];
      const got = closestPoint(path, q);
      expect(Math.abs(got.distance - bruteNearest(cos, q, 4000).distance)).toBeLessThanOrEqual(1e-9 * path.length);
      consistent(path, q, got);
    }
    const helix: Curve = {
      dimension: 3, segmentCount: 3, closed: false,
      point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = segment + t;
        o[0] = Math.cos(2 * u); o[1] = Math.sin(2 * u); o[2] = 0.3 * u;
        return o;
      },
      derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
        const o = (out ?? [0, 0, 0]) as O, u = segment + t;
        o[0] = -2 * Math.sin(2 * u); o[1] = 2 * Math.cos(2 * u); o[2] = 0.3;
        return o;
      },
      segmentsAffectedBy: () => [0, 2],
    };
    const hp = arcLengthPath(helix);
    for (let i = 0; i < 10; i++) {
      const q = [next() * 3 - 1.5, next() * 3 - 1.5, next()];
      expect(Math.abs(closestPoint(hp, q).distance - bruteNearest(helix, q, 4000).distance)).toBeLessThanOrEqual(1e-9 * hp.length);
    }
  });

  it('is scale-invariant from 1e-150 to 1e150', { timeout: 60_000 }, () => {
    fc.assert(fc.property(fc.integer({ min: -150, max: 149 }), fc.tuple(coord, coord), (e, [x, y]) => {
      const keys = [[0, 0], [1, 0.5], [1.5, -0.5], [0.25, 0.75]];
      const sigma = 10 ** e;
      const unit = closestPoint(arcLengthPath(catmullRom(keys)), [x / 100, y / 100]);
      const big = closestPoint(arcLengthPath(catmullRom(keys.map((p) => p.map((v) => v * sigma)))), [(x / 100) * sigma, (y / 100) * sigma]);
      expect(Math.abs(big.distance / sigma - unit.distance)).toBeLessThanOrEqual(1e-12 * (1 + unit.distance));
      expect(Math.abs(big.s - unit.s)).toBeLessThan(1e-9);
    }), { numRuns: 100 });
  });

  it('a curve with no length, and a query on the curve', () => {
    const dot = arcLengthPath(polyline([[2, 3], [2, 3]]));
    expect(closestPoint(dot, [5, 7])).toMatchObject({ segment: 0, t: 0, s: 0, point: [2, 3], distance: 5 });
    const line = arcLengthPath(polyline([[0, 0], [4, 0]]));
    expect(closestPoint(line, [1, 0])).toMatchObject({ segment: 0, t: 0.25, s: 0.25, distance: 0 });
  });

  it('refuses what is not a path or not a point of its dimension', () => {
    const path = arcLengthPath(polyline([[0, 0], [1, 1]]));
    expect(() => closestPoint({} as never, [0, 0])).toThrow(new TypeError('closestPoint: path must be an ArcLengthPath (from arcLengthPath), got an object'));
    expect(() => closestPoint(path, [0, 0, 0])).toThrow(new RangeError('closestPoint: point has 3 coordinates, expected 2 like the curve'));
    expect(() => closestPoint(path, [0, NaN])).toThrow(new RangeError('closestPoint: point[1] must be a finite number, got NaN'));
    expect(() => closestPoint(path, [0, 1e200])).toThrow(new RangeError('closestPoint: point[1] must be from -1e+150 to 1e+150, got 1e+200'));
    expect(() => closestPoint(path, 'ab' as never)).toThrow(TypeError);
    expect(() => closestPoint(path, [0, '1'] as never)).toThrow(new TypeError('closestPoint: point[1] must be a number, got "1"'));
  });
});

describe('closestPoint at the ends of the number line', () => {
  it('works on curves whose coordinates are subnormal, and names a curve that gives no finite point', () => {
    const tiny = arcLengthPath(polyline([[0, 0], [0, 5e-324]]));
    expect(closestPoint(tiny, [0, 0])).toMatchObject({ segment: 0, t: 0, distance: 0 });
    expect(closestPoint(tiny, [0, 1e-323])).toMatchObject({ segment: 0, t: 1 });
    // From afar both ends are at distance 1 in double precision: a tie, so the smaller s.
    expect(closestPoint(tiny, [0, 1])).toMatchObject({ segment: 0, t: 0 });
    const broken: Curve = {
      dimension: 2, segmentCount: 1, closed: false,
      point: <O extends MutablePoint = number[]>(_s: number, _t: number, out?: O): O => { const o = (out ?? [0, 0]) as O; o[0] = NaN; o[1] = 0; return o; },
      derivative: <O extends MutablePoint = number[]>(_s: number, _t: number, out?: O): O => { const o = (out ?? [0, 0]) as O; o[0] = 1; o[1] = 0; return o; },
      segmentsAffectedBy: () => [0, 0],
    };
    // (arcLengthPath itself may refuse such a curve; closestPoint must not loop or return NaN either way.)
    let path: ReturnType<typeof arcLengthPath> | null = null;
    try { path = arcLengthPath(broken); } catch { /* refused at the path: fine */ }
    if (path) expect(() => closestPoint(path!, [0, 0])).toThrow(/closestPoint: the curve gave no finite point/);
  });
});
