/**
 * Where the curvature of a cubic segment turns (its local maxima and minima in t), found as roots, so that a
 * plan sampling κ there and at the segment's ends knows κ is monotone between its samples: no bend can hide
 * between two of them. The values of κ come from geometry/curvature.ts; this file only finds where they turn.
 *
 * With C′ = b + 2c·t + 3d·t² and C″ = 2c + 6d·t (power-basis coefficients), κ² = N / D³ where
 *   D = |C′|²                                   (degree 4)
 *   N = Σ_{i<j} q_ij²,  q_ij = C′_i·C″_j − C′_j·C″_i
 *     = 2(b_i c_j − b_j c_i) + 6(b_i d_j − b_j d_i)·t + 6(c_i d_j − c_j d_i)·t²   (the t³ terms cancel; degree 4)
 *   d(κ²)/dt = (N′·D − 3·N·D′) / D⁴,
 * so κ turns exactly where P = N′·D − 3·N·D′ (degree 7) changes sign. P's real roots in (0, 1) are isolated
 * by the roots of its derivatives (P is monotone between consecutive roots of P′, and so on down to degree 1).
 * A stop inside the segment (C′ = 0, κ → ∞ from both sides) is such a sign change too. Near a stop D is tiny
 * and P, expanded in powers of t about 0, would be lost to cancellation (a control point 0.004 from the end
 * of a segment 140 long hides its peak at t ≈ 0.99996), so the search is split where the speed dips and each
 * part expands P about its slower end. The coefficients are first divided by the segment's largest one: the
 * roots do not change, and no power of a coordinate can overflow. Coordinates of very different magnitude
 * within one segment (1e-9 beside 0.1) leave κ near a stop to rounding, here as in any evaluation of κ.
 */
import type { CubicCurve } from '../curves/cubicCurve.js';

/** n zeros, as a plain array: a small typed array costs several times as much to make, and these are many. */
const zeros = (n: number): number[] => new Array<number>(n).fill(0);

/** a·b of two ascending coefficient lists, added into out (long enough). */
function mulAdd(a: ArrayLike<number>, b: ArrayLike<number>, scale: number, out: number[]): void {
  for (let i = 0; i < a.length; i++) {
    for (let j = 0; j < b.length; j++) out[i + j] = out[i + j]! + scale * a[i]! * b[j]!;
  }
}

function derivative(p: number[]): number[] {
  const d = zeros(Math.max(1, p.length - 1));
  for (let i = 1; i < p.length; i++) d[i - 1] = i * p[i]!;
  return d;
}

function horner(p: number[], t: number): number {
  let v = 0;
  for (let i = p.length - 1; i >= 0; i--) v = v * t + p[i]!;
  return v;
}

/**
 * The x in (lo, hi) where p changes sign, ascending. p is monotone between consecutive roots of p′ (found the
 * same way, down to degree 1), so each such stretch holds at most one sign change, found by Newton's method
 * kept inside its bracket by bisection, to the last bits of x (x is measured from the slower end of a part,
 * so a sharp turn next to a near-stop is found to the precision of its small distance from it).
 */
function signChanges(p: number[], lo: number, hi: number): number[] {
  let n = p.length - 1;
  while (n > 0 && p[n] === 0) n--;
  if (n === 0) return [];
  const q = n === p.length - 1 ? p : p.slice(0, n + 1);
  const dq = derivative(q);
  const edges = [lo, ...(n > 1 ? signChanges(dq, lo, hi) : []), hi];
  const roots: number[] = [];
  for (let i = 0; i + 1 < edges.length; i++) {
    let a = edges[i]!, b = edges[i + 1]!;
    const fa = horner(q, a), fb = horner(q, b);
    if (!((fa < 0 && fb > 0) || (fa > 0 && fb < 0))) continue;
    const rising = fb > 0;
    let x = 0.5 * (a + b);
    for (let it = 0; it < 200 && b - a > 2e-16 * Math.max(Math.abs(a), Math.abs(b)); it++) {
      const fx = horner(q, x);
      if (fx === 0) { a = b = x; break; }
      if ((fx > 0) === rising) b = x; else a = x;
      const step = x - fx / horner(dq, x);
      const next = step > a && step < b ? step : 0.5 * (a + b);
      if (next === x) break;
      x = next;
    }
    const root = a === b ? a : x;
    if (root > lo && root < hi && (roots.length === 0 || root > roots[roots.length - 1]!)) roots.push(root);
  }
  return roots;
}

/** D, N and P of a segment whose C′ = b + 2c·τ + 3d·τ² (coordinate k of b, c, d at k), in powers of τ. */
function polynomials(dim: number, b: number[], c: number[], d: number[]): { D: number[]; N: number[]; P: number[] } {
  const D = zeros(5), N = zeros(5);
  for (let k = 0; k < dim; k++) {
    const v = [b[k]!, 2 * c[k]!, 3 * d[k]!];
    mulAdd(v, v, 1, D);
    for (let j = k + 1; j < dim; j++) {
      const q = [2 * (b[k]! * c[j]! - b[j]! * c[k]!), 6 * (b[k]! * d[j]! - b[j]! * d[k]!), 6 * (c[k]! * d[j]! - c[j]! * d[k]!)];
      mulAdd(q, q, 1, N);
    }
  }
  const P = zeros(8);
  mulAdd(derivative(N), D, 1, P);
  mulAdd(N, derivative(D), -3, P);
  return { D, N, P };
}

/**
 * Q = 3P² − 2·N·D·P′ + 9·N·P·D′ (degree 14), whose sign is that of d²(1/κ)/ds², the bend of 1/κ along the arc:
 * with f = κ² = N/D³, f′ = P/D⁴, f″ = (P′D − 4PD′)/D⁵ and d/ds = D^(−1/2)·d/dt,
 *   d²(f^(−1/2))/ds² = f^(−5/2)·(3D·f′² − 2D·f·f″ + D′·f·f′) / (4D²) = f^(−5/2)·Q / (4D⁹).
 */
function bendPolynomial(D: number[], N: number[], P: number[]): number[] {
  const Q = zeros(15);
  mulAdd(P, P, 3, Q);
  const ND = zeros(9);
  mulAdd(N, D, 1, ND);
  mulAdd(ND, derivative(P), -2, Q);
  const NP = zeros(12);
  mulAdd(N, P, 1, NP);
  mulAdd(NP, derivative(D), 9, Q);
  return Q;
}

/** A segment's coefficients divided by the largest (b, c, d of C′ per coordinate), or null for a point. */
function scaled(curve: CubicCurve, segment: number): { b: number[]; c: number[]; d: number[]; m: number } | null {
  const dim = curve.dimension;
  const cf = curve.coefficients;
  const base = segment * 4 * dim;
  let m = 0;
  for (let k = dim; k < 4 * dim; k++) m = Math.max(m, Math.abs(cf[base + k]!));
  if (!(m > 0)) return null;
  const b = zeros(dim), c = zeros(dim), d = zeros(dim);
  for (let k = 0; k < dim; k++) {
    b[k] = cf[base + dim + k]! / m;
    c[k] = cf[base + 2 * dim + k]! / m;
    d[k] = cf[base + 3 * dim + k]! / m;
  }
  return { b, c, d, m };
}

/**
 * The parts [lo, hi] of (0, 1) between the points where the speed dips (roots of d|C′|²/dt), each with the
 * coefficients re-expanded about its slower end t₀: C(t₀ + τ) has C′ = b′ + 2c′τ + 3dτ² with b′ = C′(t₀),
 * c′ = c + 3d·t₀, whose small values near a stop are then leading coefficients, not differences.
 */
function parts(dim: number, b: number[], c: number[], d: number[]): { lo: number; hi: number; t0: number; b: number[]; c: number[] }[] {
  const speed2 = zeros(4);
  for (let k = 0; k < dim; k++) mulAdd([b[k]!, 2 * c[k]!, 3 * d[k]!], [2 * c[k]!, 6 * d[k]!], 1, speed2);
  const cuts = [0, ...signChanges(speed2, 0, 1), 1];
  const speedAt = (t: number) => {
    let sum = 0;
    for (let k = 0; k < dim; k++) {
      const v = b[k]! + t * (2 * c[k]! + 3 * t * d[k]!);
      sum += v * v;
    }
    return sum;
  };
  const out = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = cuts[i]!, hi = cuts[i + 1]!;
    const t0 = speedAt(lo) <= speedAt(hi) ? lo : hi;
    const bb = zeros(dim), cc = zeros(dim);
    for (let k = 0; k < dim; k++) {
      bb[k] = b[k]! + t0 * (2 * c[k]! + 3 * t0 * d[k]!);
      cc[k] = c[k]! + 3 * d[k]! * t0;
    }
    out.push({ lo, hi, t0, b: bb, c: cc });
  }
  return out;
}

/** Sorted, distinct, inside (0, 1). */
const knotsOf = (ts: number[]) => [...new Set(ts.filter((t) => t > 0 && t < 1))].sort((x, y) => x - y);

/**
 * The t in (0, 1), ascending, where κ of `segment` may turn: its local maxima and minima (and stops), and the
 * points where the search is split. κ is monotone between consecutive ones.
 */
export function curvatureTurns(curve: CubicCurve, segment: number): number[] {
  const sc = scaled(curve, segment);
  if (!sc) return [];
  const turns: number[] = [];
  for (const part of parts(curve.dimension, sc.b, sc.c, sc.d)) {
    const { P } = polynomials(curve.dimension, part.b, part.c, sc.d);
    for (const tau of signChanges(P, part.lo - part.t0, part.hi - part.t0)) turns.push(part.t0 + tau);
    // A turn right at a cut can fall between the two expansions: the cut is kept as a knot as well.
    turns.push(part.hi);
  }
  return knotsOf(turns);
}

/** What a plan needs to know of a segment's curvature between samples. */
export interface CurvatureShape {
  /**
   * t in (0, 1), ascending, between which (and the ends) κ is monotone and 1/κ is either convex or concave
   * in arc length: the turns of κ, the roots of Q, and the splits of the search.
   */
  readonly knots: number[];
  /**
   * t in (0, 1) where the curve stops and turns back inside the segment: C′ = 0 (to 1e-10 of |C″|) with
   * C″ ≠ 0, so the direction reverses in no distance (κ is then Infinity, or 0 on a straight line).
   */
  readonly stops: number[];
  /** The sign of d²(1/κ)/ds² at t: +1 convex, −1 concave (0 where it vanishes). */
  bend(t: number): number;
  /** dκ/dt at t, given κ there (> 0). */
  slope(t: number, kappa: number): number;
}

export function curvatureShape(curve: CubicCurve, segment: number): CurvatureShape {
  const dim = curve.dimension;
  const sc = scaled(curve, segment);
  if (!sc) return { knots: [], stops: [], bend: () => 0, slope: () => 0 };
  const list = parts(dim, sc.b, sc.c, sc.d).map((part) => {
    const { D, N, P } = polynomials(dim, part.b, part.c, sc.d);
    return { ...part, D, P, Q: bendPolynomial(D, N, P) };
  });
  const knots: number[] = [];
  for (const part of list) {
    const lo = part.lo - part.t0, hi = part.hi - part.t0;
    for (const tau of signChanges(part.P, lo, hi)) knots.push(part.t0 + tau);
    for (const tau of signChanges(part.Q, lo, hi)) knots.push(part.t0 + tau);
    knots.push(part.hi);
  }
  const at = (t: number) => {
    for (let i = 0; i + 1 < list.length; i++) if (t <= list[i]!.hi) return list[i]!;
    return list[list.length - 1]!;
  };
  const m = sc.m;
  const stops: number[] = [];
  for (let i = 1; i < list.length; i++) {
    const t = list[i]!.lo;
    let v2 = 0, a2 = 0;
    for (let k = 0; k < dim; k++) {
      const v = sc.b[k]! + t * (2 * sc.c[k]! + 3 * t * sc.d[k]!), a = 2 * sc.c[k]! + 6 * t * sc.d[k]!;
      v2 += v * v;
      a2 += a * a;
    }
    if (a2 > 0 && v2 <= 1e-20 * a2) stops.push(t);
  }
  return {
    knots: knotsOf(knots),
    stops,
    bend(t: number): number {
      const part = at(t);
      return Math.sign(horner(part.Q, t - part.t0));
    },
    slope(t: number, kappa: number): number {
      // κ of the scaled segment is m·κ, and d(κ²)/dt = P / D⁴ there: dκ/dt = P / (2·m·κ·D⁴) / m.
      const part = at(t);
      const D = horner(part.D, t - part.t0);
      return horner(part.P, t - part.t0) / (2 * m * m * kappa * D * D * D * D);
    },
  };
}
