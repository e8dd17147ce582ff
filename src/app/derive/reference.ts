/**
 * The references the lesson and the accuracy lens compare with, memoized by curve identity: the exact method
 * on a table of its own, and the summed chords at doubling sample counts.
 */
import { arcLengthPath, buildSampleTable, type ArcLengthPath, type Curve } from 'arcpace';

const exactPaths = new WeakMap<Curve, ArcLengthPath>();
const otherExactPaths = new WeakMap<Curve, ArcLengthPath>();

/**
 * The exact method on a table of its own, 31 samples per segment (twice the default's density, and never the
 * app's own: see `avoid`), so the exact method chosen in the app is compared with an independent solve
 * rather than with itself, and its error shows as what it is (about 1e-14), not 0.
 */
export const REFERENCE_SAMPLES = 31;
export function exactPath(curve: Curve, avoid?: number): ArcLengthPath {
  // Never the very table the app uses: a document at 31 samples per segment is compared with 29.
  const n = avoid === REFERENCE_SAMPLES ? REFERENCE_SAMPLES - 2 : REFERENCE_SAMPLES;
  const cache = n === REFERENCE_SAMPLES ? exactPaths : otherExactPaths;
  let p = cache.get(curve);
  if (!p) { p = arcLengthPath(curve, { samplesPerSegment: n }); cache.set(curve, p); }
  return p;
}

const convergence = new WeakMap<Curve, { n: number; sum: number }[]>();

/** The summed chords of the whole curve at 1, 2, 4 … 256 samples per segment. */
export function convergenceOf(curve: Curve): { n: number; sum: number }[] {
  let c = convergence.get(curve);
  if (!c) {
    c = [1, 2, 4, 8, 16, 32, 64, 128, 256].map((n) => ({ n, sum: buildSampleTable(curve, { samplesPerSegment: n, segmentEnds: false }).totalLength }));
    convergence.set(curve, c);
  }
  return c;
}
