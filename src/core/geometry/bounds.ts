/**
 * The axis-aligned bounding box of a curve: per coordinate, the least and greatest value it takes.
 *
 * A cubic coordinate x(t) = a + b·t + c·t² + d·t³ takes its extremes on [0, 1] at the ends or where
 * x′(t) = b + 2c·t + 3d·t² = 0, so each segment contributes its two end points and x at the roots of x′
 * in (0, 1) (the quadratic formula in its cancellation-free form, q = −(B + sign(B)·√(B² − 4AC)) / 2,
 * roots q / A and C / q): exact, not sampled.
 *
 * A curve that is not a cubic chain (graph, your own) has its coordinates' turning points found where C′
 * changes sign between 64 samples a segment, refined by bisection: exact unless a coordinate turns back and
 * forth between two samples (1/64 of a segment).
 */
import { checkCurve } from '../arclength/sampleTable.js';
import { CubicCurve } from '../curves/cubicCurve.js';
import type { Curve } from '../types.js';

export interface Bounds {
  /** The least value of each coordinate over the whole curve. */
  min: number[];
  /** The greatest. */
  max: number[];
}

const SAMPLES = 64;

/**
 * The axis-aligned bounding box of a curve, `{ min, max }` per coordinate in curve units: exact for cubic
 * chains (the roots of each coordinate's derivative), from 64 samples a segment refined by bisection for
 * other curves.
 */
export function bounds(curve: Curve): Bounds {
  checkCurve('bounds', curve);
  const dim = curve.dimension;
  const min = new Array<number>(dim).fill(Infinity), max = new Array<number>(dim).fill(-Infinity);
  const p = new Array<number>(dim).fill(0);
  const take = (segment: number, t: number, k: number) => {
    curve.point(segment, t, p);
    const v = p[k]!;
    if (v < min[k]!) min[k] = v;
    if (v > max[k]!) max[k] = v;
  };
  const cubic = curve instanceof CubicCurve ? curve : null;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    // The ends, exactly as the curve gives them.
    for (const t of [0, 1]) {
      curve.point(segment, t, p);
      for (let k = 0; k < dim; k++) {
        if (p[k]! < min[k]!) min[k] = p[k]!;
        if (p[k]! > max[k]!) max[k] = p[k]!;
      }
    }
    for (let k = 0; k < dim; k++) {
      if (cubic) {
        const c = cubic.coefficients, o = segment * 4 * dim + k;
        const b = c[o + dim]!, cc = c[o + 2 * dim]!, d = c[o + 3 * dim]!;
        for (const t of quadraticRoots(3 * d, 2 * cc, b)) if (t > 0 && t < 1) take(segment, t, k);
      } else {
        turns(curve, segment, k, (t) => take(segment, t, k));
      }
    }
  }
  return { min, max };
}

/** The real roots of A·t² + B·t + C (a linear or constant one when A, or A and B, are 0). */
function quadraticRoots(A: number, B: number, C: number): number[] {
  if (A === 0) return B === 0 ? [] : [-C / B];
  // Scaled by the largest coefficient, so that B² − 4AC neither overflows nor underflows.
  const m = Math.max(Math.abs(A), Math.abs(B), Math.abs(C));
  const a = A / m, b = B / m, c = C / m;
  const disc = b * b - 4 * a * c;
  if (disc < 0) return [];
  const q = -0.5 * (b + (b < 0 ? -1 : 1) * Math.sqrt(disc));
  return q === 0 ? [0] : [q / a, c / q];
}

/** Calls found(t) at each t of (0, 1) where coordinate k of C′ changes sign between samples, bisected. */
function turns(curve: Curve, segment: number, k: number, found: (t: number) => void): void {
  const v = new Array<number>(curve.dimension).fill(0);
  const slope = (t: number) => curve.derivative(segment, t, v)[k]!;
  let t0 = 0, s0 = slope(0);
  for (let i = 1; i <= SAMPLES; i++) {
    const t1 = i / SAMPLES, s1 = slope(t1);
    if ((s0 < 0 && s1 > 0) || (s0 > 0 && s1 < 0)) {
      let lo = t0, hi = t1;
      const rising = s1 > 0;
      for (let it = 0; it < 60 && hi - lo > 1e-16; it++) {
        const mid = 0.5 * (lo + hi);
        if ((slope(mid) > 0) === rising) hi = mid; else lo = mid;
      }
      found(0.5 * (lo + hi));
    } else if (s1 === 0 && i < SAMPLES) {
      found(t1);
    }
    t0 = t1;
    s0 = s1;
  }
}
