// motion's time argument: a wrong kind is a TypeError, NaN a RangeError, as the README's Errors section says.
import { describe, expect, it } from 'vitest';
import { arcLengthPath, motion, polyline, segmentWiseMotion, uniform } from 'arcpace';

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
