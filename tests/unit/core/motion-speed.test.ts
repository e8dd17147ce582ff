// motion: the time argument's errors, constant speed, ping-pong looping, and plans.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, motion, parabolicEase, polyline, segmentWiseMotion, uniform } from 'arcpace';
import { LECTURE_KEYFRAMES } from '../../fixtures/lecture.js';

const path = arcLengthPath(polyline([[0, 0], [2, 0]]));

describe('motion time arguments', () => {
  const m = motion({ path, profile: uniform(), duration: 2 });
  const w = segmentWiseMotion({ path, duration: 2 });
  it('a time given as text is a TypeError in every query', () => {
    for (const q of [m, w]) {
      expect(() => q.pointAt('1' as never)).toThrow(TypeError);
      expect(() => q.pointAt('1' as never)).toThrow(/pointAt: time must be a number of seconds, got "1"/);
      expect(() => q.sAt(null as never)).toThrow(TypeError);
      expect(() => q.speedAt(undefined as never)).toThrow(TypeError);
      expect(() => q.paramAt({} as never)).toThrow(TypeError);
      expect(() => q.distanceAt(true as never)).toThrow(TypeError);
    }
  });
  it('NaN stays a RangeError', () => {
    expect(() => m.pointAt(NaN)).toThrow(RangeError);
    expect(() => w.speedAt(NaN)).toThrow(RangeError);
  });
});

describe('motion({ path, speed }): constant speed in the curve units per second', () => {
  const curve = catmullRom(LECTURE_KEYFRAMES);
  const lecture = arcLengthPath(curve);
  it('takes length / speed seconds, at that speed all the way', () => {
    const m = motion({ path: lecture, speed: 1.5 });
    expect(m.duration).toBe(lecture.length / 1.5);
    for (const time of [0, 0.3, 1.7, m.duration]) {
      expect(m.speedAt(time)).toBe(1.5);
      expect(m.distanceAt(time)).toBeCloseTo(1.5 * time, 12);
      expect(m.pointAt(time)).toEqual(lecture.pointAt((1.5 * time) / lecture.length).map((v) => expect.closeTo(v, 12)));
    }
    expect(m.distanceAt(99)).toBe(lecture.length);
    expect(m.sAt(-1)).toBe(0);
  });
  it('a path of length 0 has duration 0 and stays at its point with speed 0, looping or not', () => {
    const still = arcLengthPath(polyline([[2, 3], [2, 3]]));
    for (const loop of [false, true, 'pingpong'] as const) {
      const m = motion({ path: still, speed: 4, loop });
      expect(m.duration).toBe(0);
      for (const time of [-1, 0, 0.5, 7]) {
        expect(m.pointAt(time)).toEqual([2, 3]);
        expect(m.sAt(time)).toBe(0);
        expect(m.speedAt(time)).toBe(0);
        expect(m.distanceAt(time)).toBe(0);
      }
    }
  });
  it('the errors name what is wrong', () => {
    const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
      ['speed and duration', () => motion({ path, speed: 3, duration: 4 } as never), TypeError,
        /^motion: options\.duration and options\.speed cannot go together: give a profile and a duration, a speed \(the duration is length \/ speed\), or a plan$/],
      ['speed and profile', () => motion({ path, speed: 3, profile: uniform() } as never), TypeError,
        /^motion: options\.profile and options\.speed cannot go together/],
      ['speed 0', () => motion({ path, speed: 0 }), RangeError, /^motion: options\.speed must be more than 0, got 0$/],
      ['negative speed', () => motion({ path, speed: -1 }), RangeError, /options\.speed must be more than 0, got -1/],
      ['speed NaN', () => motion({ path, speed: NaN }), RangeError, /options\.speed must be a finite number, got NaN/],
      ['speed as text', () => motion({ path, speed: '3' as never }), TypeError, /options\.speed must be a number, got "3"/],
      ['a duration that overflows', () => motion({ path: arcLengthPath(polyline([[0, 0], [1e150, 0]])), speed: 1e-200 }), RangeError,
        /^motion: the duration length \/ speed must be a finite number, got Infinity$/],
      ['neither profile nor speed', () => motion({ path } as never), TypeError,
        /^motion: options needs a profile and a duration, a speed \(units per second\), or a plan; it has none of them$/],
      ['a duration without a profile', () => motion({ path, duration: 2 } as never), TypeError,
        /^motion: options\.profile must have distance\(time\) and velocity\(time\), got undefined$/],
      ['a loop word it does not know', () => motion({ path, speed: 1, loop: 'bounce' as never }), RangeError,
        /motion: options\.loop must be true, false, 'repeat' or 'pingpong', got "bounce"/],
      ['a loop of the wrong kind', () => segmentWiseMotion({ path, duration: 1, loop: 1 as never }), TypeError,
        /segmentWiseMotion: options\.loop must be true, false, 'repeat' or 'pingpong', got 1/],
    ];
    for (const [what, f, kind, message] of cases) {
      expect(f, what).toThrow(kind);
      expect(f, what).toThrow(message);
    }
  });
});

describe("loop: 'pingpong'", () => {
  it('reads back true as repeat', () => {
    expect(motion({ path, speed: 1, loop: true }).loop).toBe('repeat');
    expect(motion({ path, speed: 1 }).loop).toBe(false);
    expect(motion({ path, speed: 1, loop: 'pingpong' }).loop).toBe('pingpong');
  });
  it('goes out and back: positions mirrored in time, speed negated, period twice the duration', () => {
    const profile = fc.oneof(
      fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
        .map(([a, b]) => parabolicEase(Math.min(a, b), Math.max(a, b))),
      fc.constant(uniform()),
    );
    const keys = fc.array(fc.tuple(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true })), { minLength: 2, maxLength: 8 });
    fc.assert(fc.property(keys, profile, fc.double({ min: 0.1, max: 10, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: -3, max: 3 }),
      (k, prof, duration, f, turns) => {
        const p = arcLengthPath(catmullRom(k));
        const m = motion({ path: p, profile: prof, duration, loop: 'pingpong' });
        const x = f * duration;
        const out = m.pointAt(x), home = m.pointAt(2 * duration - x), again = m.pointAt(x + 2 * duration * turns), mirror = m.pointAt(-x);
        const tol = 1e-9 * (1 + p.length);
        for (const q of [home, again, mirror]) q.forEach((v, d) => expect(Math.abs(v - out[d]!)).toBeLessThanOrEqual(tol));
        expect(Math.abs(m.sAt(2 * duration - x) - m.sAt(x))).toBeLessThan(1e-9);
        expect(m.sAt(x)).toBeCloseTo(prof.distance(f), 12);
        if (f > 1e-6 && f < 1 - 1e-6) {
          expect(m.speedAt(x)).toBeGreaterThanOrEqual(0);
          const back = m.speedAt(2 * duration - x), forth = m.speedAt(x);
          expect(back).toBeLessThanOrEqual(0);
          expect(Math.abs(back + forth)).toBeLessThanOrEqual(1e-6 * (1 + Math.abs(forth)));
        }
      }));
  });
  it('speedAt is the derivative of distanceAt on the way back too', () => {
    const m = motion({ path: arcLengthPath(catmullRom(LECTURE_KEYFRAMES)), profile: parabolicEase(0.2, 0.7), duration: 3, loop: 'pingpong' });
    for (const time of [0.4, 1.9, 3.6, 4.4, 5.2, 7.9]) {
      const h = 1e-5;
      const slope = (m.distanceAt(time + h) - m.distanceAt(time - h)) / (2 * h);
      expect(m.speedAt(time)).toBeCloseTo(slope, 5);
    }
    expect(m.speedAt(4)).toBeLessThan(0);
    expect(m.distanceAt(6)).toBe(0);
    expect(m.distanceAt(3)).toBeCloseTo(m.distanceAt(3 + 6), 12);
  });
  it('segment-wise playback ping-pongs as well', () => {
    const m = segmentWiseMotion({ path: arcLengthPath(catmullRom(LECTURE_KEYFRAMES)), duration: 4, loop: 'pingpong' });
    expect(m.pointAt(5)).toEqual(m.pointAt(3));
    expect(m.paramAt(5)).toEqual({ segment: 3, t: 0 });
    expect(m.speedAt(5.5)).toBeCloseTo(-m.speedAt(2.5), 12);
    expect(m.speedAt(2.5)).toBeGreaterThan(0);
  });
});

describe('motion({ path, plan })', () => {
  const plan = { distance: (t: number) => t * t, velocity: (t: number) => 2 * t, duration: 3, path };
  it('plays a plan with its own duration', () => {
    const m = motion({ path, plan });
    expect(m.duration).toBe(3);
    expect(m.sAt(1.5)).toBe(0.25);
    expect(m.speedAt(1.5)).toBeCloseTo((1 * path.length) / 3, 12);
  });
  it('the errors name what is wrong', () => {
    const other = arcLengthPath(polyline([[0, 0], [2, 0]]));
    const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
      ['with a duration', () => motion({ path, plan, duration: 2 } as never), TypeError,
        /^motion: options\.duration and options\.plan cannot go together: give a profile and a duration, a speed \(the duration is length \/ speed\), or a plan$/],
      ['with a speed', () => motion({ path, plan, speed: 2 } as never), TypeError, /^motion: options\.speed and options\.plan cannot go together/],
      ['another path', () => motion({ path: other, plan }), RangeError,
        /^motion: options\.plan was made for another path$/],
      ['not a plan', () => motion({ path, plan: { duration: 1 } as never }), TypeError,
        /^motion: options\.plan must have distance\(time\) and velocity\(time\), got an object$/],
      ['a plan without a duration', () => motion({ path, plan: { ...plan, duration: '1' as never } }), TypeError, /^motion: options\.plan\.duration must be a number, got "1"$/],
      ['a plan with no time', () => motion({ path, plan: { ...plan, duration: 0 } }), RangeError,
        /^motion: the duration must be more than 0 seconds, got 0$/],
    ];
    for (const [what, f, kind, message] of cases) {
      expect(f, what).toThrow(kind);
      expect(f, what).toThrow(message);
    }
  });
});
