/**
 * Inputs at and just outside [0, 1], as a playback loop produces them (u = k·Δ rounding past 1): what each
 * library's pointAt returns, against the end keyframe it should reach.
 */
import type { Point2 } from './curves.js';
import type { Subject } from './subjects.js';

export interface EdgeCase {
  input: string;
  u: number;
  /** The keyframe the point should be: the first for u ≤ 0, the last for u ≥ 1. */
  expect: 'first' | 'last';
}

export const EDGE_CASES: EdgeCase[] = [
  { input: '0', u: 0, expect: 'first' },
  { input: '−2⁻¹⁰⁷⁴', u: -Number.MIN_VALUE, expect: 'first' },
  { input: '1', u: 1, expect: 'last' },
  { input: '1 + 2⁻⁵²', u: 1 + Number.EPSILON, expect: 'last' },
  { input: '1.001', u: 1.001, expect: 'last' },
];

export interface EdgeResult {
  subject: string;
  results: { input: string; outcome: string }[];
}

export function probeEdges(subject: Subject, keyframes: readonly Point2[]): EdgeResult {
  const built = subject.prepare(keyframes)();
  const results = EDGE_CASES.map(({ input, u, expect }) => {
    const want = expect === 'first' ? keyframes[0]! : keyframes[keyframes.length - 1]!;
    let outcome: string;
    try {
      const p = built.pointAt(u, [0, 0]);
      const d = Math.hypot(p[0]! - want[0], p[1]! - want[1]);
      if (!(p[0] === p[0] && p[1] === p[1])) outcome = 'NaN';
      else if (d === 0) outcome = `the ${expect} keyframe, exactly`;
      else outcome = `${d.toExponential(1)} from the ${expect} keyframe`;
    } catch (e) {
      const err = e as Error;
      outcome = `throws ${err.constructor.name}: ${String(err.message).slice(0, 60)}`;
    }
    return { input, outcome };
  });
  return { subject: `${subject.library}, ${subject.setting}`, results };
}
