// frames(path, count, { roll }) (issue 20): each frame turned about its tangent by the roll, checked against
// the unrolled frames rotated by hand (n cos a + b sin a), for a number, a function of s and a channel.
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, channel, frames } from 'arcpace';

const helix = catmullRom(Array.from({ length: 9 }, (_, i) => [Math.cos(i), Math.sin(i), 0.3 * i] as [number, number, number]));
const path = arcLengthPath(helix);
const dot = (a: number[], b: number[]) => a.reduce((s, v, k) => s + v * b[k]!, 0);

describe('frames with roll', () => {
  const plain = frames(path, 33);
  const check = (rolled: ReturnType<typeof frames>, angle: (s: number) => number) => {
    rolled.forEach((f, i) => {
      const p = plain[i]!, a = angle(f.s);
      expect(f.point).toEqual(p.point);
      expect(f.tangent).toEqual(p.tangent);
      // The rolled normal is the plain one turned by a towards the binormal.
      for (let k = 0; k < 3; k++) expect(f.normal[k]).toBeCloseTo(Math.cos(a) * p.normal[k]! + Math.sin(a) * p.binormal![k]!, 12);
      expect(dot(f.normal, f.tangent)).toBeCloseTo(0, 12);
      expect(dot(f.binormal!, f.normal)).toBeCloseTo(0, 12);
      expect(Math.atan2(dot(f.normal, p.binormal!), dot(f.normal, p.normal))).toBeCloseTo(Math.atan2(Math.sin(a), Math.cos(a)), 10);
    });
  };
  it('a constant roll', () => check(frames(path, 33, { roll: 0.3 }), () => 0.3));
  it('a roll that is a function of s', () => check(frames(path, 33, { roll: (s) => 2 * s }), (s) => 2 * s));
  it('a roll that is a channel', () => {
    const bank = channel([{ s: 0, value: 0 }, { s: 0.5, value: 0.6 }, { s: 1, value: -0.2 }], { interpolation: 'smooth' });
    check(frames(path, 33, { roll: bank }), (s) => bank.valueAt(s));
  });
  it('is for 3-D curves, and a roll that is not a number is refused with its s', () => {
    expect(() => frames(arcLengthPath(catmullRom([[0, 0], [1, 1]])), 3, { roll: 0.1 })).toThrow(/frames: options.roll is for 3-D curves/);
    expect(() => frames(path, 3, { roll: (s) => (s > 0.4 ? Number.NaN : 0) })).toThrow(/frames: options.roll at s = 0.5/);
    expect(() => frames(path, 3, { roll: 'left' as never })).toThrow(/frames: options.roll must be/);
  });
});
