/**
 * An independent brute-force reference for tests: adaptive Simpson quadrature of the speed, computed from a
 * central-difference-free analytic derivative supplied by the curve, sharing no code with src/core's
 * quadrature. Slow and simple on purpose.
 */
import type { Curve } from 'arcpace';

export function referenceLength(curve: Curve, segment: number, a = 0, b = 1, relTol = 1e-13): number {
  const speed = (t: number) => Math.hypot(...curve.derivative(segment, t));
  const simpson = (fa: number, fm: number, fb: number, h: number) => (h / 6) * (fa + 4 * fm + fb);
  const rec = (x0: number, x1: number, f0: number, fm: number, f1: number, whole: number, eps: number, depth: number): number => {
    const m = (x0 + x1) / 2;
    const lm = speed((x0 + m) / 2), rm = speed((m + x1) / 2);
    const left = simpson(f0, lm, fm, m - x0), right = simpson(fm, rm, f1, x1 - m);
    if (depth > 30 || Math.abs(left + right - whole) <= Math.max(15 * eps, 1e-15 * Math.abs(left + right))) return left + right + (left + right - whole) / 15;
    return rec(x0, m, f0, lm, fm, left, eps / 2, depth + 1) + rec(m, x1, fm, rm, f1, right, eps / 2, depth + 1);
  };
  // Start from 16 panels so that no feature hides between the first few nodes; the tolerance is relative
  // to a first estimate, and panels stop splitting at depth 30 (a width of 1e-10 of the segment).
  let rough = 0;
  for (let i = 0; i < 64; i++) rough += speed(a + ((b - a) * (i + 0.5)) / 64) * ((b - a) / 64);
  const tol = Math.max(rough, 1e-300) * relTol;
  let total = 0;
  for (let i = 0; i < 16; i++) {
    const x0 = a + ((b - a) * i) / 16, x1 = a + ((b - a) * (i + 1)) / 16;
    const f0 = speed(x0), f1 = speed(x1), fm = speed((x0 + x1) / 2);
    total += rec(x0, x1, f0, fm, f1, simpson(f0, fm, f1, x1 - x0), tol / 16, 0);
  }
  return total;
}

export function referenceTotal(curve: Curve): number {
  let total = 0;
  for (let k = 0; k < curve.segmentCount; k++) total += referenceLength(curve, k);
  return total;
}

// The seeded keyframes are the benchmark's (bench/curves.ts shares no code with src/core either).
export { randomKeyframes } from '../bench/curves.js';
