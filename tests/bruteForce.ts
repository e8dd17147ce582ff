/**
 * Brute-force references for the geometry tests, sharing no code with src/core/geometry: dense sampling of
 * curve.point, then golden-section refinement around every sampled local minimum.
 */
import type { Curve } from 'arcpace';

export interface Nearest { segment: number; t: number; distance: number }

/** The nearest point of `curve` to q from `samples` samples per segment, each local minimum refined. */
export function bruteNearest(curve: Curve, q: readonly number[], samples: number): Nearest {
  // Math.hypot: squares of subnormal differences would underflow to 0.
  const dist = (segment: number, t: number) => {
    const p = curve.point(segment, t);
    return Math.hypot(...p.map((v, k) => v - q[k]!));
  };
  let best: Nearest = { segment: 0, t: 0, distance: Infinity };
  const d = new Float64Array(samples + 1);
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    for (let i = 0; i <= samples; i++) d[i] = dist(segment, i / samples);
    for (let i = 0; i <= samples; i++) {
      const before = i > 0 ? d[i - 1]! : Infinity, after = i < samples ? d[i + 1]! : Infinity;
      if (!(d[i]! <= before && d[i]! <= after)) continue;
      // Golden section on the two intervals around sample i.
      let a = Math.max(0, (i - 1) / samples), b = Math.min(1, (i + 1) / samples);
      const g = (Math.sqrt(5) - 1) / 2;
      let x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = dist(segment, x1), f2 = dist(segment, x2);
      for (let it = 0; it < 80; it++) {
        if (f1 <= f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = dist(segment, x1); }
        else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = dist(segment, x2); }
      }
      for (const t of [i / samples, x1, x2]) {
        const dt = dist(segment, t);
        if (dt < best.distance) best = { segment, t, distance: dt };
      }
    }
  }
  return best;
}
