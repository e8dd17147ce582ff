// Curve units (issue 19): path.pointAtDistance and tangentAtDistance take curve units, not a fraction, and
// refuse a distance past the ends instead of clamping it; spacedPoints writes into a Float32Array too (what a
// three.js BufferAttribute takes).
import { describe, expect, it } from 'vitest';
import { arcLengthPath, catmullRom, spacedPoints } from 'arcpace';

const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1], [4, 3]]));

describe('distances in curve units', () => {
  it('pointAtDistance(d) is pointAt(d / length), to the last bit, for d from 0 to the length', () => {
    for (let i = 0; i <= 50; i++) {
      const d = (path.length * i) / 50;
      expect(path.pointAtDistance(d)).toEqual(path.pointAt(d / path.length));
      expect(path.tangentAtDistance(d)).toEqual(path.tangentAt(d / path.length));
    }
    const out = [0, 0];
    expect(path.pointAtDistance(1, out)).toBe(out);
  });

  it('a distance past an end is a RangeError that says what pointAt takes (a rounding past it is the end)', () => {
    expect(() => path.pointAtDistance(path.length * 1.01)).toThrow(/^pointAtDistance: distance must be from 0 to the path's length, [\d.]+ curve units \(pointAt takes a fraction of the length, 0 to 1\), got [\d.]+$/);
    expect(() => path.tangentAtDistance(-0.5)).toThrow(RangeError);
    expect(() => path.pointAtDistance(NaN)).toThrow(RangeError);
    expect(() => path.pointAtDistance('1' as never)).toThrow(/^pointAtDistance: distance must be a number of curve units/);
    expect(path.pointAtDistance(path.length * (1 + 1e-12))).toEqual(path.pointAt(1));
    expect(path.pointAtDistance(-1e-15)).toEqual(path.pointAt(0));
  });
});

describe('spacedPoints into a Float32Array', () => {
  it('writes the same points, rounded to float, and refuses other arrays', () => {
    const f64 = spacedPoints(path, 9), f32 = spacedPoints(path, 9, new Float32Array(18));
    expect(f32).toBeInstanceOf(Float32Array);
    for (let i = 0; i < 18; i++) expect(f32[i]).toBe(Math.fround(f64[i]!));
    expect(() => spacedPoints(path, 9, new Float32Array(17))).toThrow(/out must hold 9 × 2 = 18 numbers/);
    expect(() => spacedPoints(path, 9, new Int32Array(18) as never)).toThrow(TypeError);
  });
});
