// Profiles beyond the lecture's, the guideline checker, keyframe timing, and playback.
import { describe, expect, it } from 'vitest';
import {
  arcLengthPath, catmullRom, checkProfile, customProfile, graph, keyframeTiming, motion, parabolicEase,
  polyline, segmentWiseMotion, sineEase, uniform, updateArcLengthPath, bezier, hermite,
} from 'arcpace';
import { LECTURE_KEYFRAMES } from '../../fixtures/lecture.js';
import { randomKeyframes, referenceTotal } from '../../reference.js';

describe('checkProfile names each broken guideline', () => {
  it('passes the built-in profiles', () => {
    for (const p of [uniform(), parabolicEase(0.3, 0.6), sineEase(0.1, 0.9)]) expect(checkProfile(p).problems).toEqual([]);
  });
  it('finds a profile that goes back', () => {
    const r = checkProfile(customProfile([{ t: 0, s: 0 }, { t: 0.4, s: 0.6 }, { t: 0.6, s: 0.3 }, { t: 1, s: 1 }]));
    expect(r).toMatchObject({ monotonic: false, continuous: true, normalized: true });
    expect(r.problems[0]).toMatch(/^Not monotonic: the distance goes back/);
  });
  it('finds a jump', () => {
    const r = checkProfile(customProfile([{ t: 0, s: 0 }, { t: 0.5, s: 0.2 }, { t: 0.5, s: 0.8 }, { t: 1, s: 1 }]));
    expect(r).toMatchObject({ monotonic: true, continuous: false, normalized: true });
    expect(r.problems[0]).toMatch(/jumps by 0.6 at time 0.5/);
  });
  it('finds a profile that does not reach the end', () => {
    const r = checkProfile(customProfile([{ t: 0, s: 0 }, { t: 1, s: 0.8 }]));
    expect(r).toMatchObject({ monotonic: true, continuous: true, normalized: false });
    expect(r.problems[0]).toMatch(/at time 1 is 0.8, not 1/);
  });
  it('reports NaN from a hand-written profile instead of passing it on', () => {
    const r = checkProfile({ distance: (t) => (t > 0.5 ? NaN : t), velocity: () => 1 });
    expect(r.monotonic || r.continuous || r.normalized).toBe(false);
    expect(r.problems[0]).toMatch(/is NaN/);
  });
});

describe('keyframe timing', () => {
  it('arrives at each keyframe at its time and never turns back', () => {
    const path = arcLengthPath(catmullRom(LECTURE_KEYFRAMES));
    const times = [0, 0.1, 0.5, 0.6, 1];
    const profile = keyframeTiming(path, times);
    const m = motion({ path, profile, duration: 4 });
    times.forEach((time, k) => {
      const p = m.pointAt(time * 4);
      expect(p[0]).toBeCloseTo(LECTURE_KEYFRAMES[k]![0], 9);
      expect(p[1]).toBeCloseTo(LECTURE_KEYFRAMES[k]![1], 9);
    });
    expect(checkProfile(profile).problems).toEqual([]);
  });
});

describe('playback', () => {
  const curve = catmullRom(LECTURE_KEYFRAMES);
  const path = arcLengthPath(curve);
  it('speed-controlled motion under the uniform profile covers equal distances in equal times', () => {
    const m = motion({ path, profile: uniform(), duration: 5 });
    expect(m.speedAt(1.3)).toBeCloseTo(path.length / 5, 12);
    const steps: number[] = [];
    for (let i = 0; i < 200; i++) steps.push(m.distanceAt(((i + 1) * 5) / 200) - m.distanceAt((i * 5) / 200));
    for (const d of steps) expect(Math.abs(d - path.length / 200)).toBeLessThan(1e-12);
  });
  it('segment-wise motion spends equal time per segment, so its speed jumps at keyframes', () => {
    const m = segmentWiseMotion({ path, duration: 4 });
    expect(m.paramAt(1.5)).toEqual({ segment: 1, t: 0.5 });
    const before = m.speedAt(0.9999), after = m.speedAt(1.0001);
    // Uniform Catmull-Rom is C1 in t, so the speed per segment-time only jumps with segment length changes
    // through the tangents: here it is the time per unit length that changes, seen in the distance covered.
    expect(Math.abs(before - after) / before).toBeLessThan(1e-2);
    const covered = [0, 1, 2, 3].map((k) => m.distanceAt(k + 1) - m.distanceAt(k));
    expect(Math.max(...covered) / Math.min(...covered)).toBeGreaterThan(2);
  });
  it('loops when asked', () => {
    const m = motion({ path, profile: parabolicEase(0.2, 0.8), duration: 2, loop: true });
    expect(m.pointAt(2.5)).toEqual(m.pointAt(0.5));
    expect(m.pointAt(-1.5)).toEqual(m.pointAt(0.5));
  });
  it('the ease speeds up, holds, and slows down', () => {
    const m = motion({ path, profile: parabolicEase(0.25, 0.75), duration: 1 });
    expect(m.speedAt(0)).toBe(0);
    expect(m.speedAt(0.5)).toBeCloseTo((path.length * 2) / 1.5, 10);
    expect(m.speedAt(1)).toBeCloseTo(0, 12);
  });
});

describe('rebuilding only what a drag touched', () => {
  it('matches a full rebuild for every curve family', () => {
    const keys = randomKeyframes(40, 7);
    const moved = keys.map((p) => [...p]);
    moved[17] = [moved[17]![0]! + 31, moved[17]![1]! - 12];
    const builders = [
      (k: number[][]) => catmullRom(k),
      (k: number[][]) => catmullRom(k, { alpha: 0.5, closed: true }),
      (k: number[][]) => polyline(k),
      (k: number[][]) => hermite(k, k.map(() => [10, 5])),
      (k: number[][]) => bezier(k.slice(0, 40)),
    ];
    for (const build of builders) {
      const before = build(keys), after = build(moved);
      for (const method of ['spline', 'exact'] as const) {
        const path = arcLengthPath(before, { method });
        const [first, last] = after.segmentsAffectedBy(17);
        const updated = updateArcLengthPath(path, after, first, last);
        const full = arcLengthPath(after, { method });
        expect(updated.length).toBeCloseTo(full.length, 9);
        for (let r = 0; r < full.table.rows; r += 7) expect(updated.table.arcLength[r]).toBeCloseTo(full.table.arcLength[r]!, 9);
        expect(updated.pointAt(0.37)).toEqual(full.pointAt(0.37).map((v) => expect.closeTo(v, 9)));
      }
    }
  });
  it('handles a range that wraps round a closed curve', () => {
    const keys = randomKeyframes(10, 3);
    const moved = keys.map((p, i) => (i === 0 ? [p[0]! + 50, p[1]!] : p));
    const after = catmullRom(moved, { closed: true });
    const range = after.segmentsAffectedBy(0);
    expect(range[0]).toBeGreaterThan(range[1]);
    const updated = updateArcLengthPath(arcLengthPath(catmullRom(keys, { closed: true })), after, ...range);
    expect(updated.length).toBeCloseTo(arcLengthPath(after).length, 9);
  });
});

describe('the cos(x) graph and a 1000-keyframe random curve', () => {
  it('cos(x) on [0, 2π]: summed chords converge on the exact length from below', () => {
    const exact = arcLengthPath(graph(Math.cos, 0, 2 * Math.PI, 8, { derivative: (x) => -Math.sin(x) })).length;
    expect(exact).toBeCloseTo(7.640395578055424, 10);
    let previous = 0;
    for (const n of [1, 2, 4, 8, 16, 64]) {
      const chords = arcLengthPath(graph(Math.cos, 0, 2 * Math.PI, n), { method: 'lerp', samplesPerSegment: 1 }).length;
      expect(chords).toBeGreaterThanOrEqual(previous); // nested refinements never get shorter
      expect(chords).toBeLessThanOrEqual(exact + 1e-12);
      previous = chords;
    }
    expect(exact - previous).toBeLessThan(2e-3);
  });
  it('exact length of 1000 random keyframes is within 1e-10 of the brute-force reference', () => {
    const curve = catmullRom(randomKeyframes(1000, 42));
    const ref = referenceTotal(curve);
    expect(Math.abs(arcLengthPath(curve).length - ref) / ref).toBeLessThan(1e-10);
  });
});
