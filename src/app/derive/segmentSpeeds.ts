/**
 * How fast a curve's parameter runs, segment by segment: the least and the greatest |C′| of each segment, for
 * the segment-wise Watson's facts (facts.ts). Kept by the geometry (derive.ts) and sampled again for the
 * segments a drag changed only.
 */
import type { Curve } from 'arcpace';

/** |C′(t)| of a segment. */
export function rawSpeed(curve: Curve, k: number, t: number): number {
  const v = curve.derivative(k, t);
  let sum = 0;
  for (const x of v) sum += x * x;
  return Math.sqrt(sum);
}

/**
 * The least and the greatest |C′| of segments first … last (wrapping when first > last) over 401 samples
 * (t = 0, 1/400, … 1), written into `into` (or new arrays): the geometry keeps them, and a drag samples again
 * only the segments it changed (401 derivatives a segment, on 2,000 keyframes, were 16 ms of every frame).
 */
export function segmentSpeeds(curve: Curve, into?: { low: Float64Array; high: Float64Array }, first = 0, last = curve.segmentCount - 1): { low: Float64Array; high: Float64Array } {
  const N = curve.segmentCount;
  const out = into ?? { low: new Float64Array(N), high: new Float64Array(N) };
  const count = first <= last ? last - first + 1 : N - first + last + 1;
  for (let i = 0; i < count; i++) {
    const k = (first + i) % N;
    let a = Infinity, b = 0;
    for (let j = 0; j <= 400; j++) {
      const v = rawSpeed(curve, k, j / 400);
      if (v < a) a = v;
      if (v > b) b = v;
    }
    out.low[k] = a;
    out.high[k] = b;
  }
  return out;
}
