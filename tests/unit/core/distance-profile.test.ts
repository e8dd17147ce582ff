// distanceProfile: speed over normalized distance, v² linear in s between handles, integrated exactly.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, checkProfile, distanceProfile, motion, polyline } from 'arcpace';

/** The interpolation rule written out independently: v² linear in s between handles, held outside them. */
function speedRef(handles: [number, number][], s: number): number {
  if (s <= handles[0]![0]) return handles[0]![1];
  for (let i = 0; i + 1 < handles.length; i++) {
    const [s0, v0] = handles[i]!, [s1, v1] = handles[i + 1]!;
    if (s <= s1) return Math.sqrt(v0 * v0 + ((v1 * v1 - v0 * v0) * (s - s0)) / (s1 - s0));
  }
  return handles[handles.length - 1]![1];
}

/** ∫ from a to b of f by adaptive Simpson, to a tolerance relative to a first estimate (f > 0, smooth on [a, b]). */
function simpson(f: (x: number) => number, a: number, b: number, tol: number): number {
  const rule = (x0: number, x1: number, f0: number, fm: number, f1: number) => ((x1 - x0) / 6) * (f0 + 4 * fm + f1);
  const rec = (x0: number, x1: number, f0: number, fm: number, f1: number, whole: number, eps: number, depth: number): number => {
    const m = 0.5 * (x0 + x1), l = f(0.5 * (x0 + m)), r = f(0.5 * (m + x1));
    const left = rule(x0, m, f0, l, fm), right = rule(m, x1, fm, r, f1);
    if (depth > 30 || Math.abs(left + right - whole) <= 15 * eps) return left + right + (left + right - whole) / 15;
    return rec(x0, m, f0, l, fm, left, eps / 2, depth + 1) + rec(m, x1, fm, r, f1, right, eps / 2, depth + 1);
  };
  if (!(b > a)) return 0;
  const f0 = f(a), fm = f(0.5 * (a + b)), f1 = f(b);
  const whole = rule(a, b, f0, fm, f1);
  return rec(a, b, f0, fm, f1, whole, tol * whole, 0);
}

/** Time from 0 to s at the reference speeds, piece by piece (the integrand is smooth inside each). */
function timeRef(handles: [number, number][], s: number): number {
  const cuts = [0, ...handles.map((h) => h[0]).filter((x) => x > 0 && x < s), s];
  let total = 0;
  for (let i = 0; i + 1 < cuts.length; i++) total += simpson((x) => 1 / speedRef(handles, x), cuts[i]!, cuts[i + 1]!, 1e-13);
  return total;
}

/** Random handles: increasing distinct s in [0, 1], v from `minV` to 10. */
const handlesArb = (minV: number) => fc.uniqueArray(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 8, comparator: (a, b) => Math.abs(a - b) < 1e-3 })
  .chain((ss) => fc.array(fc.double({ min: minV, max: 10, noNaN: true }), { minLength: ss.length, maxLength: ss.length })
    .map((vs) => [...ss].sort((a, b) => a - b).map((s, i): [number, number] => [s, vs[i]!])));

describe('distanceProfile', () => {
  it('its time and s(time) agree with numeric integration of dt = ds / v', () => {
    fc.assert(fc.property(handlesArb(0.05), fc.double({ min: 0, max: 1, noNaN: true }), (handles, s) => {
      const p = distanceProfile(handles);
      const total = timeRef(handles, 1);
      expect(Math.abs(p.time - total)).toBeLessThanOrEqual(1e-9 * total);
      // The time the reference takes to reach s, normalized, brings the profile to s.
      expect(Math.abs(p.distance(timeRef(handles, s) / total) - s)).toBeLessThanOrEqual(1e-9);
    }), { numRuns: 200 });
  });

  it('velocity is time · v at the distance reached, and the derivative of distance, even through stops', () => {
    // Zeros allowed at single handles: make some speeds exactly 0, never two neighbours.
    const withStops = handlesArb(1e-3).chain((h) => fc.array(fc.boolean(), { minLength: h.length, maxLength: h.length })
      .map((zero) => h.map(([s, v], i): [number, number] => [s, zero[i] && !zero[i - 1] ? 0 : v])))
      .filter((h) => !(h.length === 1 && h[0]![1] === 0) && !(h[0]![1] === 0 && h[0]![0] > 0) && !(h[h.length - 1]![1] === 0 && h[h.length - 1]![0] < 1));
    fc.assert(fc.property(withStops, fc.double({ min: 0, max: 1, noNaN: true }), (handles, time) => {
      const p = distanceProfile(handles);
      const s = p.distance(time);
      const top = Math.max(...handles.map((h) => h[1]));
      // s is the distance rounded to a double: the reference is taken over the doubles next to it, which matters
      // next to a stop, where v ∝ √(distance left) and one ulp of s moves the reference by √ulp (seed -858701128:
      // the last handle a stop at s = 1, time 1 − 1.4e-8).
      const near = [s, Math.max(0, s - 2 * Number.EPSILON), Math.min(1, s + 2 * Number.EPSILON)].map((x) => p.time * speedRef(handles, x));
      const v = p.velocity(time);
      const off = v < Math.min(...near) ? Math.min(...near) - v : v > Math.max(...near) ? v - Math.max(...near) : 0;
      expect(off).toBeLessThanOrEqual(1e-9 * p.time * top);
      const h = 1e-7;
      if (time > 2 * h && time < 1 - 2 * h) {
        const slope = (p.distance(time + h) - p.distance(time - h)) / (2 * h);
        expect(Math.abs(slope - p.velocity(time))).toBeLessThanOrEqual(1e-5 * (1 + p.time * top));
      }
      expect(checkProfile(p).problems).toEqual([]);
    }), { numRuns: 200 });
  });

  it('a start from rest takes a finite time: v = √s gives t = 2√s', () => {
    const p = distanceProfile([[0, 0], [1, 1]]);
    expect(p.time).toBe(2);
    for (const time of [0, 0.1, 0.5, 0.9, 1]) {
      expect(p.distance(time)).toBeCloseTo(time * time, 15);
      expect(p.velocity(time)).toBeCloseTo(2 * time, 14);
    }
  });

  it('a stop for an instant in the middle: the traveller slows to 0 at s = 0.5 and sets off again', () => {
    const p = distanceProfile([{ s: 0, v: 2 }, { s: 0.5, v: 0 }, { s: 1, v: 2 }]);
    expect(p.time).toBeCloseTo(1, 15); // 2 · 0.5 / 2 for each half
    expect(p.distance(0.5)).toBe(0.5);
    expect(p.velocity(0.5)).toBe(0);
    expect(p.distance(0.25)).toBeCloseTo(0.375, 15); // s = 2τ − 2τ²
    expect(checkProfile(p).problems).toEqual([]);
  });

  it('holds the first and last speeds outside the handles, and one handle is constant speed', () => {
    const p = distanceProfile([[0.2, 1], [0.8, 1]]);
    expect(p.time).toBe(1);
    expect(p.distance(0.37)).toBeCloseTo(0.37, 15);
    const q = distanceProfile([[0.4, 3]]);
    expect(q.time).toBeCloseTo(1 / 3, 15);
    expect(q.distance(0.6)).toBeCloseTo(0.6, 15);
    expect(q.velocity(0.6)).toBeCloseTo(1, 15);
  });

  it('is scale-free: speeds of 1e-300 or 1e300 make the same profile', () => {
    const shape = [[0, 0.5], [0.3, 2], [1, 0]] as [number, number][];
    const p = distanceProfile(shape);
    for (const k of [1e-300, 1e300]) {
      const q = distanceProfile(shape.map(([s, v]) => [s, v * k] as [number, number]));
      expect(q.distance(0.4)).toBeCloseTo(p.distance(0.4), 14);
      expect(q.time * k).toBeCloseTo(p.time, 12);
    }
  });

  it('plays in motion with speeds in the curve units per second', () => {
    const path = arcLengthPath(polyline([[0, 0], [100, 0]]));
    const station = distanceProfile([[0, 10], [0.6, 10], [1, 0]]);
    const train = motion({ path, profile: station, duration: station.time * path.length });
    expect(train.duration).toBeCloseTo(14, 12);
    expect(train.speedAt(3)).toBeCloseTo(10, 12);
    expect(train.speedAt(10)).toBeCloseTo(5, 12);
    expect(train.distanceAt(10)).toBeCloseTo(60 + 40 - 10, 10);
  });

  it('the errors name what is wrong', () => {
    const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
      ['not an array', () => distanceProfile(5 as never), TypeError, /^distanceProfile: handles must be an array of \{ s, v \}, got 5$/],
      ['no handles', () => distanceProfile([]), RangeError, /^distanceProfile: handles needs at least 1 handle, got 0$/],
      ['too many', () => distanceProfile({ length: 100001 } as never), RangeError, /handles may hold at most 100000 handles, got 100001/],
      ['a handle that is not one', () => distanceProfile([[0, 1], 3 as never]), TypeError, /^distanceProfile: handles\[1\] must be \{ s, v \}, got 3$/],
      ['s out of range', () => distanceProfile([{ s: 1.5, v: 1 }]), RangeError, /handles\[0\]\.s must be from 0 to 1, got 1\.5/],
      ['s as text', () => distanceProfile([['0' as never, 1]]), TypeError, /handles\[0\]\.s must be a number, got "0"/],
      ['v NaN', () => distanceProfile([[0, NaN]]), RangeError, /handles\[0\]\.v must be a finite number, got NaN/],
      ['negative v', () => distanceProfile([[0, 1], [1, -2]]), RangeError, /^distanceProfile: handles\[1\]\.v must be 0 or more \(a speed\), got -2$/],
      ['s out of order', () => distanceProfile([[0, 1], [0.5, 1], [0.5, 2]]), RangeError,
        /^distanceProfile: handles\[2\]\.s \(0\.5\) must be greater than handles\[1\]\.s \(0\.5\); handles go in increasing s$/],
      ['v = 0 on an interval', () => distanceProfile([[0, 1], [0.3, 0], [0.6, 0], [1, 1]]), RangeError,
        /^distanceProfile: v is 0 from s = 0\.3 to s = 0\.6 \(between handles\[1\] and handles\[2\]\), so the traveller would never arrive$/],
      ['v = 0 before the first handle', () => distanceProfile([[0.2, 0], [1, 1]]), RangeError, /v is 0 from s = 0 to s = 0\.2 \(before handles\[0\]\)/],
      ['v = 0 after the last handle', () => distanceProfile([[0, 1], [0.9, 0]]), RangeError, /v is 0 from s = 0\.9 to s = 1 \(after handles\[1\]\)/],
      ['v = 0 everywhere', () => distanceProfile([[0, 0]]), RangeError, /v is 0 from s = 0 to s = 1 \(after handles\[0\]\)/],
      ['time as text', () => distanceProfile([[0, 1]]).distance('0.5' as never), TypeError, /distanceProfile\.distance: time must be a number, got "0\.5"/],
      ['time NaN', () => distanceProfile([[0, 1]]).velocity(NaN), RangeError, /distanceProfile\.velocity: time must be a number, got NaN/],
    ];
    for (const [what, f, kind, message] of cases) {
      expect(f, what).toThrow(kind);
      expect(f, what).toThrow(message);
    }
  });
});
