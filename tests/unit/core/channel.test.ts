// channel (issue 20): values along a path, checked against hand values.
import { describe, expect, it } from 'vitest';
import { arcLengthPath, channel, polyline } from 'arcpace';

describe('channel', () => {
  const keys = [{ s: 0, value: 0 }, { s: 0.25, value: 1 }, { s: 0.5, value: 1 }, { s: 1, value: 3 }];
  it('linear: straight between keys, the end values beyond them', () => {
    const c = channel(keys);
    expect(c.interpolation).toBe('linear');
    expect(c.valueAt(0.125)).toBe(0.5);
    expect(c.valueAt(0.4)).toBe(1);
    expect(c.valueAt(0.75)).toBe(2);
    expect(c.valueAt(1)).toBe(3);
    const inner = channel([{ s: 0.2, value: 5 }, { s: 0.8, value: 7 }]);
    expect(inner.valueAt(0)).toBe(5);
    expect(inner.valueAt(0.9)).toBe(7);
    expect(inner.valueAt(0.5)).toBe(6);
  });
  it('step: the last key at or before s', () => {
    const c = channel(keys, { interpolation: 'step' });
    expect(c.valueAt(0.1)).toBe(0);
    expect(c.valueAt(0.25)).toBe(1);
    expect(c.valueAt(0.99)).toBe(1);
    expect(c.valueAt(1)).toBe(3);
  });
  it('smooth: through every key, monotone where the keys are (flat between the two 1s, no overshoot)', () => {
    const c = channel(keys, { interpolation: 'smooth' });
    for (const k of keys) expect(c.valueAt(k.s)).toBeCloseTo(k.value, 12);
    let last = -Infinity;
    for (let i = 0; i <= 1000; i++) {
      const v = c.valueAt(i / 1000);
      expect(v).toBeGreaterThanOrEqual(last - 1e-12);
      expect(v).toBeLessThanOrEqual(3 + 1e-12);
      last = v;
    }
    for (const s of [0.3, 0.4, 0.45]) expect(c.valueAt(s)).toBeCloseTo(1, 12);
    // Fritsch–Carlson on 0 → 1 over [0, 0.25]: the secant is 4, the end tangents 4 and 0, so at the middle
    // (2·u³ − 3u² + 1)·0 + (u³ − 2u² + u)·h·4 + (−2u³ + 3u²)·1 + (u³ − u²)·h·0 with u = 1/2, h = 1/4: 0.125 + 0.5.
    expect(c.valueAt(0.125)).toBeCloseTo(0.625, 12);
  });
  it('keys by distance along a path', () => {
    const path = arcLengthPath(polyline([[0, 0], [8, 0]]));
    const width = channel([{ distance: 0, value: 3 }, { distance: 2, value: 4 }, { distance: 8, value: 4 }], { path });
    expect(width.keys.map((k) => k.s)).toEqual([0, 0.25, 1]);
    expect(width.valueAt(0.125)).toBe(3.5);
  });
  it('one key: a constant', () => {
    expect(channel([{ s: 0.5, value: 2 }], { interpolation: 'smooth' }).valueAt(0.9)).toBe(2);
  });
  it('refuses keys out of order, out of range, or a distance without a path, naming the key', () => {
    expect(() => channel([{ s: 0.5, value: 1 }, { s: 0.2, value: 2 }])).toThrow(/channel: keys\[1\] must come after keys\[0\]/);
    expect(() => channel([{ s: 1.5, value: 1 }])).toThrow(/channel: keys\[0\]\.s/);
    expect(() => channel([{ s: 0, value: Number.NaN }])).toThrow(/channel: keys\[0\]\.value/);
    expect(() => channel([{ distance: 1, value: 1 }])).toThrow(/channel: keys\[0\] gives a distance/);
    expect(() => channel([])).toThrow(/at least one key/);
    expect(() => channel(keys, { interpolation: 'cubic' as never })).toThrow(/channel: options\.interpolation/);
    expect(() => channel(keys).valueAt(Number.NaN)).toThrow(/channel\.valueAt: s/);
  });
});
