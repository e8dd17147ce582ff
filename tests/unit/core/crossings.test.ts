// motion.crossings(t0, t1) and markers (issue 20): checked against the profile's inverse at each keyframe's s,
// found here by an independent bisection on profile.distance, and against the loop's own times.
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, customProfile, motion, parabolicEase, segmentWiseMotion } from 'arcpace';

const path = arcLengthPath(catmullRom([[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]]));
/** The normalized time at which a monotone profile reaches s (bisection, 200 steps). */
function inverse(distance: (t: number) => number, s: number): number {
  let lo = 0, hi = 1;
  for (let i = 0; i < 200; i++) { const m = (lo + hi) / 2; if (distance(m) < s) lo = m; else hi = m; }
  return hi;
}

describe('motion.crossings', () => {
  const ease = parabolicEase(0.25, 0.75);
  const m = motion({ path, profile: ease, duration: 6, markers: [{ name: 'halfway', s: 0.5 }, { name: 'at 1 unit', distance: 1 }] });
  it('passes every keyframe at the time the profile reaches its s, in order, then the end', () => {
    const all = m.crossings(0, 6);
    const keys = all.filter((c) => c.kind === 'keyframe');
    expect(keys.map((c) => c.kind === 'keyframe' && c.index)).toEqual([1, 2, 3, 4]);
    for (const c of keys) {
      const k = (c as { index: number }).index;
      expect(c.s).toBe(path.segmentStarts[k]);
      // Solved: the profile is at the keyframe's s then, to rounding; and that is the inverse's time (to 1e-6
      // at the last keyframe, where the ease arrives at zero speed and s hardly moves with time).
      expect(Math.abs(ease.distance(c.time / 6) - c.s)).toBeLessThan(1e-12);
      expect(c.time).toBeCloseTo(6 * inverse((t) => ease.distance(t), path.segmentStarts[k]!), k === 4 ? 6 : 10);
    }
    expect(all[all.length - 1]).toEqual({ kind: 'end', time: 6, s: 1 });
    for (let i = 1; i < all.length; i++) expect(all[i]!.time).toBeGreaterThanOrEqual(all[i - 1]!.time);
  });
  it('markers by s and by distance, at their times', () => {
    const marks = m.crossings(0, 6).filter((c) => c.kind === 'marker');
    expect(marks.map((c) => (c as { name: string }).name)).toEqual(['at 1 unit', 'halfway']);
    expect(marks[1]!.time).toBeCloseTo(3, 10);
    expect(marks[0]!.s).toBeCloseTo(1 / path.length, 15);
    expect(marks[0]!.time).toBeCloseTo(6 * inverse((t) => ease.distance(t), 1 / path.length), 10);
  });
  it('a frame at a time: (t0, t1] cut anywhere gives each event once', () => {
    const whole = m.crossings(0, 6);
    const frames: typeof whole = [];
    for (let i = 0; i < 360; i++) frames.push(...m.crossings((i * 6) / 360, ((i + 1) * 6) / 360));
    expect(frames.map((c) => c.kind)).toEqual(whole.map((c) => c.kind));
    frames.forEach((c, i) => expect(c.time).toBeCloseTo(whole[i]!.time, 12));
    expect(m.crossings(6, 100)).toEqual([]);
    expect(m.crossings(2, 2)).toEqual([]);
  });
  it('loops: a restart each duration; ping-pong: turns, and the keyframes again on the way back', () => {
    const rep = motion({ path, profile: ease, duration: 6, loop: 'repeat' });
    const two = rep.crossings(0, 12);
    expect(two.filter((c) => c.kind === 'loop').map((c) => c.time)).toEqual([6, 12]);
    const k2 = two.filter((c) => c.kind === 'keyframe' && c.index === 2).map((c) => c.time);
    expect(k2.length).toBe(2);
    expect(k2[1]! - k2[0]!).toBeCloseTo(6, 9);
    const pp = motion({ path, profile: ease, duration: 6, loop: 'pingpong' });
    const back = pp.crossings(0, 12);
    expect(back.filter((c) => c.kind === 'turn').map((c) => [c.time, c.s])).toEqual([[6, 1], [12, 0]]);
    const k1 = back.filter((c) => c.kind === 'keyframe' && c.index === 1).map((c) => c.time);
    expect(k1.length).toBe(2);
    expect(k1[0]! + k1[1]!).toBeCloseTo(12, 9);
  });
  it('a profile that goes back passes a keyframe three times', () => {
    const dip = customProfile([[0, 0], [0.4, 0.75], [0.6, 0.5], [1, 1]]);
    const s2 = path.segmentStarts[2]!;
    expect(s2).toBeGreaterThan(0.5);
    expect(s2).toBeLessThan(0.75);
    const passes = motion({ path, profile: dip, duration: 1 }).crossings(0, 1).filter((c) => c.kind === 'keyframe' && c.index === 2);
    expect(passes.length).toBe(3);
    for (const c of passes) expect(dip.distance(c.time)).toBeCloseTo(s2, 12);
  });
  it('segment-wise playback passes keyframe k at k/N of the duration', () => {
    const seg = segmentWiseMotion({ path, duration: 8 });
    const times = seg.crossings(0, 8).filter((c) => c.kind === 'keyframe').map((c) => c.time);
    expect(times.length).toBe(4);
    times.forEach((t, i) => expect(t).toBeCloseTo(2 * (i + 1), 12));
  });
  it('a closed curve: its last keyframe is its first', () => {
    const ring = arcLengthPath(catmullRom([[0, 0], [1, 0], [1, 1], [0, 1]], { closed: true }));
    const c = motion({ path: ring, speed: 1 }).crossings(0, ring.length);
    expect(c.filter((x) => x.kind === 'keyframe').map((x) => (x as { index: number }).index)).toEqual([1, 2, 3, 0]);
  });
  it('on 2,000 keyframes, every keyframe once and in order, at the time the profile reaches it, frame by frame too', () => {
    const keys = Array.from({ length: 2001 }, (_, i) => [i, Math.sin(i / 7)] as [number, number]);
    const long = arcLengthPath(catmullRom(keys));
    const run = motion({ path: long, profile: ease, duration: 10 });
    const all = run.crossings(0, 10).filter((c) => c.kind === 'keyframe');
    expect(all.map((c) => (c as { index: number }).index)).toEqual(Array.from({ length: 2000 }, (_, i) => i + 1));
    for (const c of all) expect(Math.abs(ease.distance(c.time / 10) - c.s)).toBeLessThan(1e-12);
    const framed = [];
    for (let i = 0; i < 600; i++) framed.push(...run.crossings((i * 10) / 600, ((i + 1) * 10) / 600).filter((c) => c.kind === 'keyframe'));
    expect(framed.map((c) => (c as { index: number }).index)).toEqual(all.map((c) => (c as { index: number }).index));
  });
  it('refuses bad times and markers by name', () => {
    expect(() => m.crossings(2, 1)).toThrow(/motion.crossings: t1 must not come before t0/);
    expect(() => m.crossings(Number.NaN, 1)).toThrow(/motion.crossings: t0/);
    expect(() => motion({ path, speed: 1, markers: [{ name: 'x', s: 2 }] })).toThrow(/motion: options.markers\[0\].s must be from 0 to 1/);
    expect(() => motion({ path, speed: 1, markers: [{ s: 0.2 } as never] })).toThrow(/motion: options.markers\[0\].name/);
    expect(() => motion({ path, speed: 1, loop: true }).crossings(0, 1e9)).toThrow(/spans more than 10000 durations/);
  });
});
