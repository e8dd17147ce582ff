/**
 * A brute-force reference for curvatureLimited, sharing no code with src/core/plans: n steps spread over the
 * curve's segments by length, κ at every step from the cubic's own coefficients (|C′ ∧ C″| / |C′|³ with
 * C″ = 2c + 6d·t), arc length between steps by 5-point Gauss–Legendre of |C′|, then the textbook passes
 * (braking backward, accelerating forward) over the samples. v = 0 where two segments meet at an angle.
 */
import type { CubicCurve } from 'arcpace';

export interface Limits { maxSpeed: number; maxLateralAcceleration: number; maxAcceleration: number; maxDeceleration?: number; startSpeed?: number; endSpeed?: number }

export interface Samples { s: Float64Array; kappa: Float64Array; corner: Uint8Array; length: number; /** Each sample's segment and t. */ seg: Uint32Array; t: Float64Array }

const GX = [-0.906179845938664, -0.5384693101056831, 0, 0.5384693101056831, 0.906179845938664];
const GW = [0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891];

/** C′ and C″ of segment k at t, from the power-basis coefficients. */
function derivatives(curve: CubicCurve, k: number, t: number, d1: number[], d2: number[]): void {
  const dim = curve.dimension, c = curve.coefficients, base = k * 4 * dim;
  for (let i = 0; i < dim; i++) {
    const b1 = c[base + dim + i]!, c1 = c[base + 2 * dim + i]!, e1 = c[base + 3 * dim + i]!;
    d1[i] = b1 + t * (2 * c1 + 3 * e1 * t);
    d2[i] = 2 * c1 + 6 * e1 * t;
  }
}

export function sampleCurve(curve: CubicCurve, n: number): Samples {
  const dim = curve.dimension, d1 = new Array<number>(dim), d2 = new Array<number>(dim);
  const speed = (k: number, t: number) => {
    derivatives(curve, k, t, d1, d2);
    let sum = 0;
    for (let i = 0; i < dim; i++) sum += d1[i]! * d1[i]!;
    return Math.sqrt(sum);
  };
  // Five-point Gauss on each step, and on its halves where the speed varies by more than 2x across the step:
  // at a turn narrower than a step (the 1e-6 hairpin's tip, |C′| 1e-6 between speeds of 0.1) one rule put
  // the samples' s 4e-10 off, where κ changes fivefold in 3e-10.
  const arc = (k: number, a: number, b: number, depth = 0): number => {
    let sum = 0, lo = Infinity, hi = 0;
    for (let g = 0; g < 5; g++) {
      const v = speed(k, 0.5 * (a + b) + 0.5 * (b - a) * GX[g]!);
      sum += GW[g]! * v;
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
    if (depth < 40 && lo < 0.5 * hi) return arc(k, a, 0.5 * (a + b), depth + 1) + arc(k, 0.5 * (a + b), b, depth + 1);
    return 0.5 * (b - a) * sum;
  };
  const lengths: number[] = [];
  for (let k = 0; k < curve.segmentCount; k++) {
    let l = 0;
    for (let i = 0; i < 64; i++) l += arc(k, i / 64, (i + 1) / 64);
    lengths.push(l);
  }
  const total = lengths.reduce((x, y) => x + y, 0);
  const s: number[] = [], kappa: number[] = [], corner: number[] = [], segs: number[] = [], ts: number[] = [];
  let along = 0, last: number[] | null = null;
  for (let k = 0; k < curve.segmentCount; k++) {
    if (!(lengths[k]! > 1e-12 * total)) continue;
    const steps = Math.max(8, Math.round((n * lengths[k]!) / total));
    for (let i = 0; i <= steps; i++) {
      const t = i / steps;
      if (i > 0) along += arc(k, (i - 1) / steps, t);
      derivatives(curve, k, t, d1, d2);
      let aa = 0;
      for (let p = 0; p < dim; p++) aa += d1[p]! * d1[p]!;
      let cross = 0;
      for (let p = 0; p < dim; p++) for (let q = p + 1; q < dim; q++) cross += (d1[p]! * d2[q]! - d1[q]! * d2[p]!) ** 2;
      // Where the curve stands still, its bend is taken as infinite: the reference stops there.
      const kap = aa > 0 ? Math.sqrt(cross) / aa ** 1.5 : Infinity;
      if (i === 0 && last) {
        // The join: one sample, at the larger κ of its two sides; a corner when the directions differ.
        const u = d1.map((v) => (aa > 0 ? v / Math.sqrt(aa) : 0));
        const turn = Math.hypot(...u.map((v, j) => v - last![j]!));
        kappa[kappa.length - 1] = Math.max(kappa[kappa.length - 1]!, kap);
        if (turn > 1e-9) corner[corner.length - 1] = 1;
        continue;
      }
      s.push(along);
      segs.push(k);
      ts.push(t);
      kappa.push(kap);
      corner.push(0);
    }
    derivatives(curve, k, 1, d1, d2);
    const len = Math.hypot(...d1);
    last = d1.map((v) => (len > 0 ? v / len : 0));
  }
  return { s: Float64Array.from(s), kappa: Float64Array.from(kappa), corner: Uint8Array.from(corner), length: along, seg: Uint32Array.from(segs), t: Float64Array.from(ts) };
}

/** The optimum's duration by the sampled passes. */
export function bruteForceDuration(sm: Samples, lim: Limits): number {
  const { s, kappa, corner } = sm;
  const m = s.length;
  const vmax = lim.maxSpeed, acc = lim.maxAcceleration, dec = lim.maxDeceleration ?? acc;
  const w = new Float64Array(m);
  for (let i = 0; i < m; i++) w[i] = corner[i] ? 0 : Math.min(vmax * vmax, kappa[i]! > 0 ? lim.maxLateralAcceleration / kappa[i]! : Infinity);
  w[0] = Math.min(w[0]!, (lim.startSpeed ?? 0) ** 2);
  w[m - 1] = Math.min(w[m - 1]!, (lim.endSpeed ?? 0) ** 2);
  for (let i = m - 2; i >= 0; i--) w[i] = Math.min(w[i]!, w[i + 1]! + 2 * dec * (s[i + 1]! - s[i]!));
  for (let i = 1; i < m; i++) w[i] = Math.min(w[i]!, w[i - 1]! + 2 * acc * (s[i]! - s[i - 1]!));
  let time = 0;
  for (let i = 1; i < m; i++) {
    const ds = s[i]! - s[i - 1]!;
    if (ds > 0) time += (2 * ds) / (Math.sqrt(w[i - 1]!) + Math.sqrt(w[i]!));
  }
  return time;
}
