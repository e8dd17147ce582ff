// curvatureLimited: the fastest motion under limits on speed, lateral and tangential acceleration.
// Checked against tests/planReference.ts (10⁶ samples and the textbook passes, no shared code), on closed
// forms, and for every error message.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type ArcLengthPath, arcLengthPath, bezier, catmullRom, checkProfile, curvatureLimited, graph, hermite, motion, polyline,
  updateArcLengthPath, updateCurvatureLimited, type CubicCurve, type CurvatureLimitedOptions, type CurvatureLimitedPlan,
} from 'arcpace';
import { bruteForceDuration, sampleCurve, type Samples } from '../../planReference.js';
// Internal: the packed pieces a plan keeps per segment, to see which an update shared.
import { planSegments } from '../../../src/core/plans/curvatureLimited.js';

/**
 * The worst ratio of each limit over the samples (speed, v²κ, dv/dt both ways), for the plan's speeds. With
 * `exact`, each sample's s is the path's own s of the sample's t (where a user's object is when the plan
 * puts it there) instead of the reference's sum, which is off by up to 6e-14 of the length: next to a
 * turn 1e-8 wide, where κ changes by a factor of five in 3e-10, that alone reads as 1.6 % of v²κ.
 */
function worst(plan: CurvatureLimitedPlan, sm: Samples, lim: CurvatureLimitedOptions, exact?: ArcLengthPath) {
  const dec = lim.maxDeceleration ?? lim.maxAcceleration;
  const sOf = exact ? (i: number) => exact.sAt(sm.seg[i]!, sm.t[i]!) * exact.length : (i: number) => sm.s[i]!;
  let speed = 0, lateral = 0, accel = 0, brake = 0, previous = plan.speedAt(sOf(0)), from = sOf(0);
  for (let i = 0; i < sm.s.length; i++) {
    const v = plan.speedAt(sOf(i));
    speed = Math.max(speed, v / lim.maxSpeed);
    // Where κ is infinite (a stop or cusp) the speed must be 0, to within the ramp from rest over the 1e-14
    // by which the reference's sample and the plan's stop can differ.
    if (sm.kappa[i] === Infinity) lateral = Math.max(lateral, v <= 1e-6 * lim.maxSpeed ? 0 : Infinity);
    else if (v > 0) lateral = Math.max(lateral, (v * v * sm.kappa[i]!) / lim.maxLateralAcceleration);
    // dv/dt = ½ d(v²)/ds: a chord of v² over s has a slope within the limits whenever v² does. Chords are
    // taken between samples at least 1e-9 of the length apart (a shorter one is joined to the next): over
    // the reference's shortest steps, where the curve's parameter runs fast, the rounding of v² alone made
    // slopes 1.4e-6 too steep (seed 1477075579), the plan's own being within 5e-10.
    if (i > 0 && sOf(i) - from >= 1e-9 * sm.length) {
      const a = (v * v - previous * previous) / (2 * (sOf(i) - from));
      accel = Math.max(accel, a / lim.maxAcceleration);
      brake = Math.max(brake, -a / dec);
      previous = v;
      from = sOf(i);
    }
  }
  return { speed, lateral, accel, brake };
}

/** The curve's exact path, its plan and the 10⁶-step reference; every limit held to 1 + 1e-6 against the path's own s. */
function limitsHeld(make: () => CubicCurve, lim: CurvatureLimitedOptions): { path: ArcLengthPath; plan: CurvatureLimitedPlan; sm: Samples } {
  const path = arcLengthPath(make());
  const plan = curvatureLimited(path, lim);
  const sm = sampleCurve(make(), 1e6);
  const w = worst(plan, sm, lim, path);
  for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
  return { path, plan, sm };
}

const limitsArb = fc.record({
  maxSpeed: fc.double({ min: 1, max: 100, noNaN: true }),
  maxLateralAcceleration: fc.double({ min: 0.5, max: 50, noNaN: true }),
  maxAcceleration: fc.double({ min: 0.2, max: 20, noNaN: true }),
  maxDeceleration: fc.option(fc.double({ min: 0.2, max: 20, noNaN: true }), { nil: undefined }),
}).map((l) => (l.maxDeceleration === undefined ? { maxSpeed: l.maxSpeed, maxLateralAcceleration: l.maxLateralAcceleration, maxAcceleration: l.maxAcceleration } : l) as CurvatureLimitedOptions);
const keysArb = fc.array(fc.tuple(fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 })), { minLength: 3, maxLength: 9 });
const curveArb = fc.tuple(keysArb, fc.constantFrom(0, 0.5, 1), fc.boolean()).map(([k, alpha, closed]) => catmullRom(k, { alpha, closed }));

describe('curvatureLimited against the 10⁶-step brute force', () => {
  it('meets every limit at every sample, and its duration is within 0.1 % of the optimum', () => {
    fc.assert(fc.property(curveArb, limitsArb, (curve, lim) => {
      const path = arcLengthPath(curve);
      fc.pre(path.length > 1);
      const plan = curvatureLimited(path, lim);
      const sm = sampleCurve(curve, 1e6);
      const w = worst(plan, sm, lim);
      for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
      const best = bruteForceDuration(sm, lim);
      // The reference is the optimum only where its samples see every stop: a stop the plan finds from the
      // curve's coefficients inside a loop narrower than a sample (seed 1477075579: a chordal closed
      // Catmull-Rom, two stops, none in the samples) is one the samples drive through (5.5 % faster).
      const missed = plan.corners.length > sm.corner.reduce((a, b) => a + b, 0);
      if (!missed) expect(Math.abs(plan.duration - best) / best).toBeLessThanOrEqual(1e-3);
      else expect(plan.duration).toBeGreaterThanOrEqual(best * (1 - 1e-3));
      expect(checkProfile(plan).problems).toEqual([]);
    }), { numRuns: 6, endOnFailure: true });
  }, 120000);

  it('every curve family, with corners and given start and end speeds: limits met, duration near the optimum, or a named error', () => {
    const coord = fc.integer({ min: -50, max: 50 });
    const pts = (n: number) => fc.array(fc.tuple(coord, coord), { minLength: n, maxLength: n });
    const anyCurve: fc.Arbitrary<CubicCurve> = fc.oneof(
      fc.integer({ min: 1, max: 3 }).chain((k) => pts(3 * k + 1)).map((p) => bezier(p)),
      fc.integer({ min: 2, max: 5 }).chain((n) => fc.tuple(pts(n), pts(n))).map(([p, m]) => hermite(p, m)),
      fc.integer({ min: 2, max: 6 }).chain(pts).map((p) => polyline(p)),
      curveArb,
    );
    const ends = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.boolean());
    fc.assert(fc.property(anyCurve, limitsArb, ends, (curve, base, [f0, f1, still]) => {
      const path = arcLengthPath(curve);
      fc.pre(path.length > 1);
      const lim = still ? base : { ...base, startSpeed: f0 * base.maxSpeed, endSpeed: f1 * base.maxSpeed };
      let plan: CurvatureLimitedPlan;
      try {
        plan = curvatureLimited(path, lim);
      } catch (e) {
        expect(e).toBeInstanceOf(RangeError);
        expect(String(e)).toMatch(/options\.(startSpeed|endSpeed) \(.*\) (is too fast to keep to the limits|cannot be reached by the end|is above the speed limit at the end)/);
        return;
      }
      const sm = sampleCurve(curve, 2e5);
      const w = worst(plan, sm, lim);
      for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
      expect(plan.speedAt(0)).toBeCloseTo(lim.startSpeed ?? 0, 9);
      expect(plan.speedAt(path.length)).toBeCloseTo(lim.endSpeed ?? 0, 9);
      const best = bruteForceDuration(sm, lim);
      expect(Math.abs(plan.duration - best) / best).toBeLessThanOrEqual(1e-3);
    }), { numRuns: 25, endOnFailure: true });
  }, 120000);

  it('slows for a bend at the start of a Bézier whose first handle is retracted (κ = ∞ there)', () => {
    const curve = bezier([[0, 0], [0, 0], [10, 10], [20, 0], [30, -10], [40, 0], [50, 0]]);
    const lim = { maxSpeed: 10, maxLateralAcceleration: 2, maxAcceleration: 3 };
    const plan = curvatureLimited(arcLengthPath(curve), lim);
    const sm = sampleCurve(curve, 1e6);
    const w = worst(plan, sm, lim);
    for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
    expect(Math.abs(plan.duration - bruteForceDuration(sm, lim)) / plan.duration).toBeLessThanOrEqual(1e-3);
  }, 30000);
});

describe('curvatureLimited on closed forms', () => {
  it('a straight line is the trapezoid: accelerate, cruise, brake', () => {
    const path = arcLengthPath(polyline([[0, 0], [100, 0]]));
    const plan = curvatureLimited(path, { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 2, maxDeceleration: 5 });
    // 25 m to reach 10 m/s in 5 s, 10 m to stop in 2 s, 65 m at 10 m/s in 6.5 s.
    expect(plan.duration).toBeCloseTo(13.5, 12);
    expect(plan.speedAt(25)).toBeCloseTo(10, 12);
    expect(plan.speedAt(6.25)).toBeCloseTo(5, 12);
    expect(plan.speedAt(97.5)).toBeCloseTo(5, 12);
    expect(plan.limitAt(50)).toBe(10);
    const m = motion({ path, plan });
    expect(m.duration).toBe(plan.duration);
    expect(m.distanceAt(5)).toBeCloseTo(25, 10);
    expect(m.speedAt(2.5)).toBeCloseTo(5, 10);
    expect(m.speedAt(12.5)).toBeCloseTo(5, 10);
    // The same plan as a profile with its own duration: the same positions.
    const asProfile = motion({ path, profile: plan, duration: plan.duration });
    expect(asProfile.pointAt(7.3)).toEqual(m.pointAt(7.3));
  });

  it('a short line is a triangle, and start and end speeds are kept', () => {
    const path = arcLengthPath(polyline([[0, 0], [4, 0]]));
    const tri = curvatureLimited(path, { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 2 });
    expect(tri.duration).toBeCloseTo(2 * Math.sqrt(2), 12); // 2 m up at 2 m/s², 2 m down
    expect(tri.speedAt(2)).toBeCloseTo(2 * Math.SQRT2, 12);
    const cruise = curvatureLimited(path, { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 2, startSpeed: 4, endSpeed: 4 });
    expect(cruise.speedAt(0)).toBeCloseTo(4, 12);
    expect(cruise.speedAt(4)).toBeCloseTo(4, 12);
    expect(cruise.speedAt(2)).toBeCloseTo(Math.sqrt(16 + 8), 12);
  });

  it('a circle of radius r is taken at √(a_lat · r)', () => {
    // Four Bézier quarters of a circle of radius 50; maxSpeed above the lateral limit √(2 · 50) = 10.
    const k = (4 / 3) * (Math.SQRT2 - 1) * 50;
    const circle = bezier([[50, 0], [50, k], [k, 50], [0, 50], [-k, 50], [-50, k], [-50, 0], [-50, -k], [-k, -50], [0, -50], [k, -50], [50, -k], [50, 0]]);
    const path = arcLengthPath(circle);
    const plan = curvatureLimited(path, { maxSpeed: 20, maxLateralAcceleration: 2, maxAcceleration: 1, startSpeed: 9, endSpeed: 9 });
    const half = path.length / 2;
    // The cubic quarters' κ stays within 2 % of 1/50 (the classic 4/3·(√2 − 1) handles).
    expect(plan.limitAt(half)).toBeCloseTo(Math.sqrt(2 / path.curvatureAt(0.5)), 12);
    expect(Math.abs(plan.limitAt(half) / 10 - 1)).toBeLessThan(0.02);
    for (const d of [0.2, 0.4, 0.5, 0.6, 0.8].map((f) => f * path.length)) {
      expect(plan.speedAt(d)).toBeLessThanOrEqual(plan.limitAt(d) * (1 + 1e-9));
      expect(plan.speedAt(d)).toBeGreaterThan(0.97 * 10);
    }
  });

  it('stops at every corner of a polyline', () => {
    const path = arcLengthPath(polyline([[0, 0], [10, 0], [10, 10], [0, 10]]));
    const plan = curvatureLimited(path, { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    for (const d of [10, 20]) {
      expect(plan.speedAt(d)).toBe(0);
      expect(plan.limitAt(d)).toBe(0);
    }
    expect(plan.corners).toEqual([10, 20]);
    expect(Object.isFrozen(plan.corners)).toBe(true);
    expect(plan.speedAt(5)).toBeCloseTo(Math.sqrt(10), 12); // the top of a triangle on each 10-unit side: √(2 · 1 · 5)
    expect(plan.duration).toBeCloseTo(3 * 2 * Math.sqrt(10), 10);
    // A zigzag of 60 corners: 0 at each, and the straight limit just beside it.
    const zigzag = arcLengthPath(polyline(Array.from({ length: 61 }, (_, i) => [i, i % 2])));
    const z = curvatureLimited(zigzag, { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    for (let k = 1; k < 60; k++) {
      const d = zigzag.segmentStarts[k]! * zigzag.length;
      expect(z.limitAt(d)).toBe(0);
      expect(z.speedAt(d)).toBeLessThan(1e-6);
      expect(z.limitAt(d + 0.01)).toBe(5);
    }
  });

  it('stops at a cusp, where κ is infinite', () => {
    const cusp = bezier([[0, 0], [2, 2], [0, 2], [2, 0]]);
    const path = arcLengthPath(cusp);
    const plan = curvatureLimited(path, { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    expect(plan.speedAt(path.length / 2)).toBeLessThan(1e-6);
    expect(Number.isFinite(plan.duration)).toBe(true);
    const w = worst(plan, sampleCurve(cusp, 2e5), { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
  });

  it('a path of length 0 takes no time', () => {
    const plan = curvatureLimited(arcLengthPath(polyline([[1, 1], [1, 1]])), { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    expect(plan.duration).toBe(0);
    expect(plan.distance(0.3)).toBe(0.3);
    expect(plan.speedAt(0)).toBe(0);
    expect(checkProfile(plan).problems).toEqual([]);
  });

  it('works in 3-D and 5-D', () => {
    for (const dim of [3, 5]) {
      const keys = [0, 1, 2, 3, 4, 5].map((i) => Array.from({ length: dim }, (_, k) => 10 * Math.sin(i * (k + 1))));
      const curve = catmullRom(keys);
      const lim = { maxSpeed: 8, maxLateralAcceleration: 3, maxAcceleration: 2 };
      const plan = curvatureLimited(arcLengthPath(curve), lim);
      const sm = sampleCurve(curve, 2e5);
      const w = worst(plan, sm, lim);
      for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
      expect(Math.abs(plan.duration - bruteForceDuration(sm, lim)) / plan.duration).toBeLessThanOrEqual(1e-3);
    }
  });
});

describe('curvatureLimited errors', () => {
  const path = arcLengthPath(polyline([[0, 0], [4, 0]]));
  const lim = { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 2 };
  const q = (4 / 3) * (Math.SQRT2 - 1);
  const bend = arcLengthPath(bezier([[1, 0], [1, q], [q, 1], [0, 1]])); // a quarter circle of radius 1: limit about 1 at the end
  it('names what is wrong', () => {
    const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
      ['no path', () => curvatureLimited(null as never, lim), TypeError, /^curvatureLimited: path must be an ArcLengthPath \(from arcLengthPath\), got null$/],
      ['a table method', () => curvatureLimited(arcLengthPath(polyline([[0, 0], [1, 0]]), { method: 'spline' }), lim), RangeError,
        /^curvatureLimited: the path's method is "spline"; a plan needs method 'exact' \(the default of arcLengthPath\), whose lengths are exact, where a table's chords shift every distance and limit$/],
      ['a graph', () => curvatureLimited(arcLengthPath(graph(Math.cos, 0, 6, 4)), lim), TypeError,
        /the path's curve must be a cubic chain \(catmullRom, hermite, bezier or polyline\), whose curvature maxima can be found; a graph or a custom Curve can bend between any two samples, got an object/],
      ['no options', () => curvatureLimited(path, undefined as never), TypeError, /options\.maxSpeed must be a number, got undefined/],
      ['options not an object', () => curvatureLimited(path, 3 as never), TypeError, /^curvatureLimited: options must be an object, got 3$/],
      ['maxSpeed 0', () => curvatureLimited(path, { ...lim, maxSpeed: 0 }), RangeError, /^curvatureLimited: options\.maxSpeed must be more than 0, got 0$/],
      ['lateral infinite', () => curvatureLimited(path, { ...lim, maxLateralAcceleration: Infinity }), RangeError, /options\.maxLateralAcceleration must be a finite number, got Infinity/],
      ['acceleration as text', () => curvatureLimited(path, { ...lim, maxAcceleration: '2' as never }), TypeError, /options\.maxAcceleration must be a number, got "2"/],
      ['negative deceleration', () => curvatureLimited(path, { ...lim, maxDeceleration: -1 }), RangeError, /options\.maxDeceleration must be more than 0, got -1/],
      ['negative start speed', () => curvatureLimited(path, { ...lim, startSpeed: -1 }), RangeError, /^curvatureLimited: options\.startSpeed must be 0 or more, got -1$/],
      ['start above maxSpeed', () => curvatureLimited(path, { ...lim, startSpeed: 11 }), RangeError, /^curvatureLimited: options\.startSpeed \(11\) must not be more than options\.maxSpeed \(10\)$/],
      ['end NaN', () => curvatureLimited(path, { ...lim, endSpeed: NaN }), RangeError, /options\.endSpeed must be a finite number, got NaN/],
      ['too fast to brake', () => curvatureLimited(path, { ...lim, startSpeed: 9 }), RangeError,
        /^curvatureLimited: options\.startSpeed \(9\) is too fast to keep to the limits \(a bend or the end comes too soon to brake for\); it can be at most about 4$/],
      ['end out of reach', () => curvatureLimited(path, { ...lim, endSpeed: 9 }), RangeError,
        /^curvatureLimited: options\.endSpeed \(9\) cannot be reached by the end within maxAcceleration and the limits; at most about 4$/],
      ['end above its limit', () => curvatureLimited(bend, { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 100, endSpeed: 2 }), RangeError,
        /^curvatureLimited: options\.endSpeed \(2\) is above the speed limit at the end of the curve, 1\.0109$/],
      ['speedAt of text', () => curvatureLimited(path, lim).speedAt('1' as never), TypeError, /^curvatureLimited\.speedAt: distance must be a number of curve units, got "1"$/],
      ['limitAt of NaN', () => curvatureLimited(path, lim).limitAt(NaN), RangeError, /^curvatureLimited\.limitAt: distance must be a number of curve units, got NaN$/],
      ['distance of NaN', () => curvatureLimited(path, lim).distance(NaN), RangeError, /curvatureLimited\.distance: time must be a number, got NaN/],
    ];
    for (const [what, f, kind, message] of cases) {
      expect(f, what).toThrow(kind);
      expect(f, what).toThrow(message);
    }
  });
  it('clamps distances and times like every query', () => {
    const plan = curvatureLimited(path, lim);
    expect(plan.speedAt(-5)).toBe(plan.speedAt(0));
    expect(plan.speedAt(99)).toBe(plan.speedAt(4));
    expect(plan.distance(2)).toBe(1);
    expect(plan.velocity(-1)).toBe(plan.velocity(0));
  });
  it('stops where the curve turns back on a straight line inside a segment', () => {
    // Out along a line and back: C′ = 0 at t = 1/2 with C″ ≠ 0, and κ = 0 there by geometry/curvature.ts's
    // rule, yet the direction reverses in no distance, so the plan stops there as at a corner.
    const back = arcLengthPath(hermite([[0, 0], [0, 0]], [[4, 4], [-4, -4]]));
    const plan = curvatureLimited(back, { maxSpeed: 5, maxLateralAcceleration: 1, maxAcceleration: 1 });
    expect(plan.speedAt(back.length / 2)).toBeLessThan(1e-6);
    expect(plan.limitAt(back.length / 2)).toBe(0);
    expect(plan.corners).toHaveLength(1);
    expect(plan.corners[0]).toBeCloseTo(back.length / 2, 9);
    // Each half is a triangle from rest to rest over back.length / 2 at 1 unit/s².
    expect(plan.duration).toBeCloseTo(2 * 2 * Math.sqrt(back.length / 2), 9);
  });
});

describe('curvatureLimited on small, sharp and degenerate curves (an attacker pass found plans of 20 s and answers that changed with the table)', () => {
  /** The plan's duration for each table size: a plan reads the exact lengths, never the table. */
  const durations = (make: () => CubicCurve, lim: CurvatureLimitedOptions, sizes = [1, 2, 3, 4, 5, 8, 16, 64]) =>
    sizes.map((n) => curvatureLimited(arcLengthPath(make(), { samplesPerSegment: n }), lim).duration);

  it('a Hermite that stops at both ends (zero tangents): one duration at every table size, near the brute force, the limits met', () => {
    const make = () => hermite([[1.29, 2.98], [2.16, 0.49], [3.07, 1.03]], [[0, 0], [-0.59, -0.93], [0, 0]]);
    const lim = { maxSpeed: 1.2, maxLateralAcceleration: 0.5, maxAcceleration: 1 };
    const all = durations(make, lim);
    // 5 and 8 samples per segment planned 9.31 s (Watson standing still for 3.5 s) where the others planned 5.81 s.
    for (const d of all) expect(Math.abs(d - all[0]!) / all[0]!).toBeLessThanOrEqual(1e-6);
    const sm = sampleCurve(make(), 1e6), best = bruteForceDuration(sm, lim);
    expect(Math.abs(all[0]! - best) / best).toBeLessThanOrEqual(1e-3);
    // The reference's κ at the ends is 1.75e30, not Infinity (its C′ there is 1e-16, not 0): a stop, where
    // the speed must be 0 as at an infinite κ. Its last samples' s differ from the path's by 5e-14, so the
    // braking into the stop is checked to 1e-5.
    const stops = { ...sm, kappa: Float64Array.from(sm.kappa, (k) => (k > 1e15 ? Infinity : k)) };
    const w = worst(curvatureLimited(arcLengthPath(make(), { samplesPerSegment: 5 }), lim), stops, lim);
    for (const ratio of [w.speed, w.lateral]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
    for (const ratio of [w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-5);
  });

  it('a hairpin 1e-6 wide: near the brute force, every limit met, at the turn too', () => {
    const make = () => catmullRom([[0, 0], [1, 0], [1, 1e-6], [2, 0]]);
    const lim = { maxSpeed: 100, maxLateralAcceleration: 0.001, maxAcceleration: 1e6 };
    const { path, plan, sm } = limitsHeld(make, lim);
    // The turn itself (κ from 4.6e8 to 2.4e12 within 1e-5 of it), 2·10⁵ steps of 1e-9 in t, κ computed
    // here from the coefficients: v²κ reached 1.005 of the limit at κ 3.4e9, where two breakpoints of the
    // plan fell on one double and the larger speed was kept. At the peak one ulp of s (1.1e-16 of the
    // length) moves κ by up to 7e-4 of itself, so no plan in doubles can say where within an ulp it is: the
    // speed at s(t) is held to the smallest κ within 2 ulps of s either side.
    const c = make().coefficients, o = 8;
    const kappa = (t: number) => {
      const x1 = c[o + 2]! + t * (2 * c[o + 4]! + 3 * t * c[o + 6]!), y1 = c[o + 3]! + t * (2 * c[o + 5]! + 3 * t * c[o + 7]!);
      const x2 = 2 * c[o + 4]! + 6 * t * c[o + 6]!, y2 = 2 * c[o + 5]! + 6 * t * c[o + 7]!;
      return { k: Math.abs(x1 * y2 - y1 * x2) / (x1 * x1 + y1 * y1) ** 1.5, speed: Math.hypot(x1, y1) };
    };
    let turn = 0, strict = 0;
    for (let i = 0; i <= 200_000; i++) {
      const t = 0.7886 + i * 1e-9, { k, speed } = kappa(t);
      const v = plan.speedAt(path.sAt(1, t) * path.length);
      const dt = (2 * Number.EPSILON * 0.6) / (speed / path.length);
      const least = Math.min(k, kappa(t - dt).k, kappa(t + dt).k);
      strict = Math.max(strict, (v * v * k) / lim.maxLateralAcceleration);
      turn = Math.max(turn, (v * v * least) / lim.maxLateralAcceleration);
    }
    expect(turn).toBeGreaterThan(0.5);
    expect(turn).toBeLessThanOrEqual(1 + 1e-6);
    expect(strict).toBeLessThanOrEqual(1 + 1e-3);
    // The brute force's samples (1e-6 apart) miss the turn's peak (about 1e-8 wide), so it is faster than
    // the true optimum, by more than the plan's own two bounds differ (2.9e-4): the plan is within 3e-3
    // above it. (This plan took 18 s; it now takes tens of ms.)
    const best = bruteForceDuration(sm, lim);
    expect(plan.duration).toBeGreaterThanOrEqual(best * (1 - 1e-3));
    expect(plan.duration).toBeLessThanOrEqual(best * (1 + 3e-3));
  });

  it('a hairpin 1e-3 wide and 1e6 long (near-stops at both of its keyframes): every limit met against the exact s', () => {
    // The attacker pass measured v²κ at 1.19 of the limit here. At the stop at 2e6 one ulp of s is 4.7e-10,
    // more than the near-stop's whole width (5e-14), so κ read back through s (path.curvatureAt) is the
    // stop's 2e13 one ulp after it; through t, as here, it is where the curve is.
    const make = () => catmullRom([[0, 0], [1e6, 0], [0, 1e-3], [1e6, 1e-3]]);
    const lim = { maxSpeed: 1.2, maxLateralAcceleration: 0.5, maxAcceleration: 1 };
    const { plan, sm } = limitsHeld(make, lim);
    expect(plan.corners).toEqual([2e6]);
    expect(Number.isFinite(plan.duration)).toBe(true);
    const best = bruteForceDuration(sm, lim);
    expect(Math.abs(plan.duration - best) / best).toBeLessThanOrEqual(1e-3);
  });

  it('1-D Hermites at 1e-140 scale: a finite duration every time (the attacker pass saw an infinite one)', () => {
    // Keyframes and tangents from values at 1e-140 with zeros, unit values and 1e-300 among them: the lengths
    // run from 0 to 1, so a duration of 1e-70 s sits beside one of seconds.
    const P = [0, 1e-140, 2e-140, -1e-140, 3e-140, 1], M = [0, 1e-140, -1e-140, 1e-150, -2e-140, 1e-300, 1];
    const lim = { maxSpeed: 1.2, maxLateralAcceleration: 0.5, maxAcceleration: 1 };
    fc.assert(fc.property(fc.array(fc.tuple(fc.constantFrom(...P), fc.constantFrom(...M)), { minLength: 2, maxLength: 4 }), (keys) => {
      const path = arcLengthPath(hermite(keys.map(([p]) => [p]), keys.map(([, m]) => [m])));
      const plan = curvatureLimited(path, lim);
      expect(Number.isFinite(plan.duration)).toBe(true);
      // Never faster than the top speed, nor than accelerating all the way to the middle and braking after.
      expect(plan.duration).toBeGreaterThanOrEqual(Math.max(path.length / lim.maxSpeed, 2 * Math.sqrt(path.length / lim.maxAcceleration)) * (1 - 1e-9));
    }), { numRuns: 2000 });
  });

  it('braking a million times stronger than speeding up, or the reverse, between two corners: a finite plan that stops at them', () => {
    // The run's top lies within an ulp of a corner, and rounded onto it: the plan was at rest at both ends of
    // the run, and its duration Infinity (a reviewer's cases; the reverse was Infinity before this session too).
    const cases: [CubicCurve, CurvatureLimitedOptions][] = [
      [polyline([[0, 0], [1, 0], [1, 1e-10], [2, 1e-10]]), { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 1, maxDeceleration: 1e6 }],
      [polyline([[0, 0], [1, 0], [1, 1], [2, 1]]), { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 1, maxDeceleration: 1e16 }],
      [polyline([[0, 0], [1, 0], [1, 1], [2, 1]]), { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 1, maxDeceleration: 1e-17 }],
      [polyline([[0, 0], [1, 0], [1, 1], [2, 1]]), { maxSpeed: 10, maxLateralAcceleration: 1, maxAcceleration: 1e16, maxDeceleration: 1 }],
    ];
    for (const [curve, lim] of cases) {
      const path = arcLengthPath(curve), plan = curvatureLimited(path, lim);
      const label = JSON.stringify(lim);
      expect(Number.isFinite(plan.duration), label).toBe(true);
      // Never faster than running each side from rest to rest at the two limits (the lower bound of a side).
      const dec = lim.maxDeceleration ?? lim.maxAcceleration;
      const side = (L: number) => Math.sqrt((2 * L) / lim.maxAcceleration + (2 * L) / dec) ;
      const sides = [0, 1, 2].map((k) => (path.segmentStarts[k + 1]! - path.segmentStarts[k]!) * path.length);
      expect(plan.duration, label).toBeGreaterThanOrEqual(sides.reduce((t, L) => t + Math.max(L / lim.maxSpeed, side(L)), 0) * (1 - 1e-9));
      // At rest at each corner and at the ends, to the rounding of s there.
      for (const c of [...plan.corners, 0, path.length]) expect(plan.speedAt(c), label).toBeLessThanOrEqual(Math.sqrt(2 * Math.max(lim.maxAcceleration, dec) * 4e-16 * path.length) + 1e-12);
      expect(checkProfile(plan).problems, label).toEqual([]);
    }
  });

  it('a keyframe repeated three times: one duration at every table size, each corner listed once', () => {
    const make = () => catmullRom([[0, 0], [3, 1], [3, 1], [3, 1], [5, 4], [7, 2]]);
    const lim = { maxSpeed: 1.2, maxLateralAcceleration: 0.5, maxAcceleration: 1 };
    const all = durations(make, lim, [2, 4, 16]);
    for (const d of all) expect(Math.abs(d - all[0]!) / all[0]!).toBeLessThanOrEqual(1e-6);
    const corners = curvatureLimited(arcLengthPath(make()), lim).corners;
    for (let i = 1; i < corners.length; i++) expect(corners[i]! - corners[i - 1]!).toBeGreaterThan(1e-9);
  });
});

describe('curvatureLimited on a fuzz of small degenerate curves (issue 24)', () => {
  it('plans every one: a finite duration (or a named error), the same at 4 and 5 samples per segment, the limits met at samples', { timeout: 120_000 }, () => {
    // Keyframes and tangents from a few values that make trouble: 0, 1e-10 (a stop found only to rounding),
    // repeats; the limits from far apart (a hairpin taken at 0.01 units per second, an acceleration of 1e6).
    const value = fc.constantFrom(0, 1, -1, 1e-10, 2.5, 4);
    const point = fc.tuple(value, value);
    const curveOf = fc.oneof(
      fc.tuple(fc.array(point, { minLength: 2, maxLength: 5 }), fc.array(point, { minLength: 5, maxLength: 5 }))
        .map(([p, m]) => hermite(p, p.map((_, i) => m[i]!))),
      fc.tuple(fc.array(point, { minLength: 2, maxLength: 5 }), fc.constantFrom(0, 0.5, 1), fc.boolean())
        .map(([p, alpha, closed]) => catmullRom(p, { alpha, closed: closed && p.length > 2 })),
      fc.array(point, { minLength: 4, maxLength: 4 }).map((p) => bezier(p)),
    );
    const limits = fc.record({
      maxSpeed: fc.constantFrom(0.01, 1.2, 100), maxLateralAcceleration: fc.constantFrom(0.001, 0.5, 50), maxAcceleration: fc.constantFrom(0.01, 1, 1e6),
    });
    let planned = 0;
    fc.assert(fc.property(curveOf, limits, (curve, lim) => {
      const plans = [4, 5].map((n) => {
        try {
          return curvatureLimited(arcLengthPath(curve, { samplesPerSegment: n }), lim);
        } catch (e) {
          expect(e).toBeInstanceOf(RangeError);
          return null;
        }
      });
      if (!plans[0] || !plans[1]) return;
      planned++;
      for (const p of plans) expect(Number.isFinite(p!.duration) && p!.duration >= 0).toBe(true);
      expect(Math.abs(plans[0].duration - plans[1].duration)).toBeLessThanOrEqual(1e-6 * plans[0].duration);
      // Speed and dv/dt at 20,000 distances along the path itself (its own s: the plan is linear in v² over
      // s between its breakpoints, so no chord of it is steeper than the limit). v²κ is left to the tests
      // above, whose reference handles stops: here κ next to a stop found to rounding is rounding too.
      const plan = plans[0], L = plan.path.length, n = 20000;
      if (!(L > 0)) return;
      let previous = plan.speedAt(0), fastest = 0, steepest = 0;
      for (let i = 1; i <= n; i++) {
        const v = plan.speedAt((i / n) * L), a = (v * v - previous * previous) / (2 * (L / n));
        fastest = Math.max(fastest, v);
        steepest = Math.max(steepest, Math.abs(a));
        previous = v;
      }
      expect(fastest).toBeLessThanOrEqual(lim.maxSpeed * (1 + 1e-9));
      expect(steepest).toBeLessThanOrEqual(lim.maxAcceleration * (1 + 1e-6));
    }), { numRuns: 150 });
    expect(planned).toBeGreaterThan(50);
  });
});

describe('updateCurvatureLimited: a plan after an edit, from the plan before it', () => {
  /** The same plan: duration, corners and speeds to 1e-12, and where it is at 200 times. */
  function samePlan(a: CurvatureLimitedPlan, b: CurvatureLimitedPlan, label: string): void {
    expect(Math.abs(a.duration - b.duration) / b.duration, label).toBeLessThanOrEqual(1e-12);
    expect(a.corners.length, label).toBe(b.corners.length);
    const L = b.path.length;
    a.corners.forEach((c, i) => expect(Math.abs(c - b.corners[i]!) / L, label).toBeLessThanOrEqual(1e-12));
    for (let i = 0; i <= 200; i++) {
      expect(Math.abs(a.speedAt((i / 200) * L) - b.speedAt((i / 200) * L)), `${label}, speed at ${i}/200`).toBeLessThanOrEqual(1e-12 * b.limits.maxSpeed);
      expect(Math.abs(a.distance(i / 200) - b.distance(i / 200)), `${label}, distance at ${i}/200`).toBeLessThanOrEqual(1e-12);
    }
  }
  const lim = { maxSpeed: 20, maxLateralAcceleration: 5, maxAcceleration: 4, maxDeceleration: 6 };
  const walk = (n: number, seed: number): [number, number][] => {
    let x = 0, y = 0, a = 0, z = seed;
    const next = () => ((z = (z * 1103515245 + 12345) % 2147483648) / 2147483648);
    return Array.from({ length: n }, () => { a += (next() - 0.5) * 1.2; x += 10 * Math.cos(a); y += 10 * Math.sin(a); return [x, y] as [number, number]; });
  };
  const cases: [string, (k: [number, number][]) => CubicCurve][] = [
    ['catmullRom', (k) => catmullRom(k)],
    ['catmullRom, closed', (k) => catmullRom(k, { closed: true })],
    ['centripetal', (k) => catmullRom(k, { alpha: 0.5 })],
    ['polyline (corners)', (k) => polyline(k)],
    ['hermite, zero tangents (cusps)', (k) => hermite(k, k.map(() => [0, 0]))],
  ];

  it('after a drag step is the plan built afresh (to 1e-12), on open and closed curves, corners and cusps, and a keyframe moved onto its neighbour', () => {
    for (const [name, make] of cases) {
      const keys = walk(40, 11);
      let path = arcLengthPath(make(keys));
      let plan = curvatureLimited(path, lim);
      // Moves in a row: a small one, a large one, the first keyframe (a closed curve's range wraps round),
      // the last, and keyframe 20 onto keyframe 21.
      const moves: [number, [number, number]][] = [[20, [0.3, -0.2]], [20, [6, 4]], [0, [1, 2]], [keys.length - 1, [-2, 1]], [20, [0, 0]]];
      for (const [k, [dx, dy]] of moves) {
        keys[k] = k === 20 && dx === 0 ? [keys[21]![0], keys[21]![1]] : [keys[k]![0] + dx, keys[k]![1] + dy];
        const curve = make(keys), [first, last] = curve.segmentsAffectedBy(k);
        path = updateArcLengthPath(path, curve, first, last);
        plan = updateCurvatureLimited(plan, path);
        samePlan(plan, curvatureLimited(arcLengthPath(make(keys)), lim), `${name}, keyframe ${k} moved by (${dx}, ${dy})`);
      }
    }
  });

  it('with curves made by withKeyframe (whose versions share one array of numbers), the same', () => {
    const keys = walk(30, 17);
    let curve = catmullRom(keys);
    let path = arcLengthPath(curve);
    let plan = curvatureLimited(path, lim);
    for (const [k, dx] of [[10, 2], [10, -1], [11, 3]] as const) {
      keys[k] = [keys[k]![0] + dx, keys[k]![1]];
      curve = curve.withKeyframe(k, keys[k]!);
      const [first, last] = curve.segmentsAffectedBy(k);
      path = updateArcLengthPath(path, curve, first, last);
      plan = updateCurvatureLimited(plan, path);
      samePlan(plan, curvatureLimited(arcLengthPath(catmullRom(keys)), lim), `withKeyframe ${k}`);
    }
  });

  it('shares the pieces of every segment the edit left as it was, and makes those of the others anew', () => {
    const keys = walk(40, 23);
    let curve = catmullRom(keys);
    const path = arcLengthPath(curve);
    const before = curvatureLimited(path, lim);
    keys[20] = [keys[20]![0] + 1, keys[20]![1] - 1];
    curve = curve.withKeyframe(20, keys[20]!);
    const [first, last] = curve.segmentsAffectedBy(20);
    const after = updateCurvatureLimited(before, updateArcLengthPath(path, curve, first, last));
    const a = planSegments(before)!, b = planSegments(after)!;
    expect(b.length).toBe(a.length);
    for (let k = 0; k < a.length; k++) {
      if (k >= first && k <= last) expect(b[k], `segment ${k} moved`).not.toBe(a[k]);
      else expect(b[k], `segment ${k} kept`).toBe(a[k]);
    }
    // A fresh plan shares nothing.
    const fresh = planSegments(curvatureLimited(arcLengthPath(catmullRom(keys)), lim))!;
    expect(fresh.some((x, k) => x === a[k])).toBe(false);
  });

  it('keeps every limit after an edit (against 10⁶ samples of the moved curve)', () => {
    const keys = walk(12, 5);
    const before = curvatureLimited(arcLengthPath(catmullRom(keys)), lim);
    keys[6] = [keys[6]![0] + 5, keys[6]![1] - 3];
    const path = arcLengthPath(catmullRom(keys));
    const plan = updateCurvatureLimited(before, path);
    const w = worst(plan, sampleCurve(catmullRom(keys), 1e6), lim, path);
    for (const ratio of [w.speed, w.lateral, w.accel, w.brake]) expect(ratio).toBeLessThanOrEqual(1 + 1e-6);
  });

  it('on a path of another curve, or another table size, plans it afresh; its limits are the old plan\'s', () => {
    const a = walk(20, 3), b = walk(20, 4);
    const plan = curvatureLimited(arcLengthPath(catmullRom(a)), lim);
    samePlan(updateCurvatureLimited(plan, arcLengthPath(catmullRom(b))), curvatureLimited(arcLengthPath(catmullRom(b)), lim), 'another curve');
    samePlan(updateCurvatureLimited(plan, arcLengthPath(catmullRom(a), { samplesPerSegment: 5 })), curvatureLimited(arcLengthPath(catmullRom(a), { samplesPerSegment: 5 }), lim), 'another table size');
    samePlan(updateCurvatureLimited(plan, arcLengthPath(catmullRom(a.slice(0, 12)))), curvatureLimited(arcLengthPath(catmullRom(a.slice(0, 12))), lim), 'fewer segments');
    expect(updateCurvatureLimited(plan, arcLengthPath(catmullRom(b))).limits).toEqual(plan.limits);
  });

  it('names what is wrong', () => {
    const path = arcLengthPath(catmullRom([[0, 0], [1, 1], [2, 0]]));
    const plan = curvatureLimited(path, lim);
    expect(() => updateCurvatureLimited(null as never, path)).toThrow(/updateCurvatureLimited: plan must be a CurvatureLimitedPlan/);
    expect(() => updateCurvatureLimited({ kind: 'uniform' } as never, path)).toThrow(/updateCurvatureLimited: plan must be a CurvatureLimitedPlan/);
    expect(() => updateCurvatureLimited(plan, arcLengthPath(path.curve, { method: 'lerp' }))).toThrow(/updateCurvatureLimited: the path's method is "lerp"/);
    expect(() => updateCurvatureLimited(plan, null as never)).toThrow(/updateCurvatureLimited: path must be an ArcLengthPath/);
    expect(() => updateCurvatureLimited({ ...plan, limits: 5 } as never, path)).toThrow(/updateCurvatureLimited: plan must be a CurvatureLimitedPlan/);
  });
});
