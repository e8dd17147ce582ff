/**
 * Curvature and direction of travel of a curve, in any dimension.
 *
 *   κ = |C′ ∧ C″| / |C′|³ = √(|C′|²·|C″|² − (C′·C″)²) / |C′|³        (do Carmo, Differential Geometry of
 *                                                                     Curves and Surfaces, §1-5 and §1-6)
 *
 * |C′ ∧ C″|² is summed as Σ_{i<j} (C′_i·C″_j − C′_j·C″_i)² (Lagrange's identity), not as the difference
 * above, which cancels on nearly straight stretches; C′ and C″ are first divided by their largest
 * coordinates, so no square overflows or underflows at any scale the constructors accept (±1e150).
 *
 * C″ of a cubic chain is 2c + 6d·t from its power-basis coefficients; a curve with `secondDerivative` uses
 * it; any other curve gets a second-order difference of C′ with a step of 2⁻¹⁶ in t, one-sided near a
 * segment's ends so that t never leaves [0, 1] (about 1e-10 relative on smooth curves).
 *
 * Where the curve stands still (C′ = 0: a cusp, or a stop), κ is its limit along the curve. There
 * C′ ≈ C″·(t − t₀) + ½C‴·(t − t₀)², so κ ≈ |C″ ∧ C‴| / (2|C″|³·|t − t₀|): Infinity where C″ and C‴ are not
 * parallel (a cusp: the direction turns in no distance), and 0 where they are (the curve stops on a
 * straight line, then goes on or turns back) or where the segment is a single point.
 */
import { CubicCurve } from '../curves/cubicCurve.js';
import type { Curve, MutablePoint } from '../types.js';

/** Step in t of the finite differences: a power of two, so that t ± H is exact near the segment's ends. */
const H = 2 ** -16;

/**
 * d/dt of g at t: the slope at t of the parabola through g at a, a + H, a + 2H, the three steps placed
 * round t but inside [0, 1]. Second order: error about H²·|g‴|/3 (1e-10 of g‴), rounding about 3ε·|g|/H.
 */
function difference(g: (t: number, out: MutablePoint) => MutablePoint, dim: number, t: number, out: MutablePoint): MutablePoint {
  const a = Math.min(1 - 2 * H, Math.max(0, t - H)), u = (t - a) / H;
  const f0 = g(a, new Array<number>(dim)), f1 = g(a + H, new Array<number>(dim)), f2 = g(a + 2 * H, new Array<number>(dim));
  for (let k = 0; k < dim; k++) out[k] = ((u - 1.5) * f0[k]! - (2 * u - 2) * f1[k]! + (u - 0.5) * f2[k]!) / H;
  return out;
}

/** C″ of (segment, t), written into out. Trusts its arguments. */
export function secondDerivative<O extends MutablePoint>(curve: Curve, segment: number, t: number, out: O): O {
  return higher(2, curve, segment, t, out);
}

/**
 * C″ (order 2) or C‴ (order 3) of (segment, t) into out: from a cubic's coefficients (2c + 6d·t, 6d), the
 * curve's own secondDerivative, or a difference of the order below.
 */
function higher<O extends MutablePoint>(order: 2 | 3, curve: Curve, segment: number, t: number, out: O): O {
  const dim = curve.dimension;
  if (curve instanceof CubicCurve) {
    const c = curve.coefficients, base = segment * 4 * dim;
    for (let k = 0; k < dim; k++) out[k] = (order === 2 ? 2 * c[base + 2 * dim + k]! : 0) + 6 * (order === 2 ? t : 1) * c[base + 3 * dim + k]!;
    return out;
  }
  if (order === 2 && typeof curve.secondDerivative === 'function') return curve.secondDerivative(segment, t, out);
  return difference((tt, o) => (order === 2 ? curve.derivative(segment, tt, o) : higher(2, curve, segment, tt, o)), dim, t, out) as O;
}

function largest(v: ArrayLike<number>, dim: number): number {
  let m = 0;
  for (let k = 0; k < dim; k++) m = Math.max(m, Math.abs(v[k]!));
  return m;
}

/**
 * |a ∧ b| / |a|³ when `cube` (κ, for a = C′ and b = C″), else |a ∧ b| / (|a|·|b|), the sine of the angle
 * between a and b; −1 when a = 0.
 */
function wedge(a: ArrayLike<number>, b: ArrayLike<number>, dim: number, cube: boolean): number {
  const ma = largest(a, dim), mb = largest(b, dim);
  if (ma === 0) return -1;
  if (mb === 0) return 0;
  let aa = 0, bb = 0, cross = 0;
  for (let i = 0; i < dim; i++) {
    const ai = a[i]! / ma, bi = b[i]! / mb;
    aa += ai * ai;
    bb += bi * bi;
    for (let j = i + 1; j < dim; j++) {
      const m = ai * (b[j]! / mb) - (a[j]! / ma) * bi;
      cross += m * m;
    }
  }
  if (cross === 0) return 0;
  const root = Math.sqrt(cross);
  return cube ? (root / (aa * Math.sqrt(aa))) * (mb / ma / ma) : root / Math.sqrt(aa * bb);
}

let scratch1 = new Float64Array(3), scratch2 = new Float64Array(3);

/**
 * κ ≥ 0 of (segment, t): Infinity at a cusp, 0 where the curve stops on a line or is a single point
 * (see the header). Internal; trusts its arguments.
 */
export function curvature(curve: Curve, segment: number, t: number): number {
  const dim = curve.dimension, cubic = curve instanceof CubicCurve;
  // (a cubic chain runs no code of yours: its C′ and C″ go into arrays kept for it, not new ones)
  if (cubic && scratch1.length < dim) [scratch1, scratch2] = [new Float64Array(dim), new Float64Array(dim)];
  const d1 = curve.derivative(segment, t, cubic ? scratch1 : new Array<number>(dim));
  const d2 = higher(2, curve, segment, t, cubic ? scratch2 : new Array<number>(dim));
  const k = wedge(d1, d2, dim, true);
  if (k >= 0) return k;
  if (largest(d2, dim) === 0) return 0;
  const d3 = higher(3, curve, segment, t, new Array<number>(dim));
  // Parallel to within rounding: the stop is on a straight line.
  return wedge(d2, d3, dim, false) <= 1e-12 ? 0 : Infinity;
}

/**
 * v / |v| in place, v first divided by its largest coordinate (Math.hypot alone loses a subnormal vector's
 * direction: |(0, −5e-324, 5e-324)| rounds to 5e-324); false when v = 0.
 */
function normalize(v: MutablePoint, dim: number): boolean {
  const m = largest(v, dim);
  if (!(m > 0)) return false;
  for (let k = 0; k < dim; k++) v[k] = v[k]! / m;
  const len = Math.hypot(...Array.from({ length: dim }, (_, k) => v[k]!));
  for (let k = 0; k < dim; k++) v[k] = v[k]! / len;
  return true;
}

/**
 * The unit direction of travel at (segment, t), written into out. Where the curve stands still it is the
 * direction the curve leaves in (t → t₀ from above; at t = 1, the one it arrives from): C″ (−C″ at t = 1)
 * where C′ ≈ C″·(t − t₀), else C‴ where C′ ≈ ½C‴·(t − t₀)². Returns false, with out all zero, on a segment
 * that is a single point.
 */
export function direction(curve: Curve, segment: number, t: number, out: MutablePoint): boolean {
  const dim = curve.dimension;
  if (normalize(curve.derivative(segment, t, out), dim)) return true;
  if (normalize(higher(2, curve, segment, t, out), dim)) {
    if (t === 1) for (let k = 0; k < dim; k++) out[k] = -out[k]!;
    return true;
  }
  if (normalize(higher(3, curve, segment, t, out), dim)) return true;
  for (let k = 0; k < dim; k++) out[k] = 0;
  return false;
}

/**
 * The angle of the direction of travel of a 2-D curve, atan2(y, x) in [−π, π], at (segment, t); 0 on a
 * segment that is a single point. A RangeError for any other dimension, under the name `fn`.
 */
export function tangentAngle(fn: string, curve: Curve, segment: number, t: number): number {
  if (curve.dimension !== 2) {
    throw new RangeError(`${fn}: angles are defined for 2-D curves only, got a curve of dimension ${curve.dimension}`);
  }
  const v = [0, 0];
  direction(curve, segment, t, v);
  return Math.atan2(v[1]!, v[0]!);
}
