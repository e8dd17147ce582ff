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
 * it; any other curve gets a fourth-order finite difference of C′ in t, one-sided near a segment's ends so
 * that t never leaves [0, 1].
 *
 * Where the curve stands still (C′ = 0: a cusp, or a stop), κ is its limit along the curve. There
 * C′ ≈ C″·(t − t₀) + ½C‴·(t − t₀)², so κ ≈ |C″ ∧ C‴| / (2|C″|³·|t − t₀|): Infinity where C″ and C‴ are not
 * parallel (a cusp: the direction turns in no distance), and 0 where they are (the curve stops on a
 * straight line, then goes on or turns back) or where the segment is a single point.
 */
import { CubicCurve } from '../curves/cubicCurve.js';
import type { Curve, MutablePoint } from '../types.js';

/** Step in t of the finite differences: a power of two, so t ± k·h is exact at the segment's ends. */
const H = 2 ** -10;

/** Fourth-order first-derivative stencils: offsets (in steps) and weights over 12h. */
const CENTRAL = [[-2, 1], [-1, -8], [1, 8], [2, -1]];
const FORWARD = [[0, -25], [1, 48], [2, -36], [3, 16], [4, -3]];
const BACKWARD = FORWARD.map(([k, w]) => [-k!, -w!]);

type Field = (segment: number, t: number, out: MutablePoint) => MutablePoint;

/** d/dt of g at (segment, t) by a fourth-order difference that stays inside [0, 1]. */
function difference(g: Field, dim: number, segment: number, t: number, out: MutablePoint): MutablePoint {
  const stencil = t < 2 * H ? FORWARD : t > 1 - 2 * H ? BACKWARD : CENTRAL;
  const v = new Array<number>(dim);
  for (let k = 0; k < dim; k++) out[k] = 0;
  for (const [step, w] of stencil) {
    g(segment, t + step! * H, v);
    for (let k = 0; k < dim; k++) out[k] = out[k]! + w! * v[k]!;
  }
  for (let k = 0; k < dim; k++) out[k] = out[k]! / (12 * H);
  return out;
}

/** C″ of (segment, t), written into out. Trusts its arguments. */
export function secondDerivative<O extends MutablePoint>(curve: Curve, segment: number, t: number, out: O): O {
  const dim = curve.dimension;
  if (curve instanceof CubicCurve) {
    const c = curve.coefficients;
    const base = segment * 4 * dim;
    for (let k = 0; k < dim; k++) out[k] = 2 * c[base + 2 * dim + k]! + 6 * t * c[base + 3 * dim + k]!;
    return out;
  }
  if (typeof curve.secondDerivative === 'function') return curve.secondDerivative(segment, t, out);
  return difference((seg, tt, o) => curve.derivative(seg, tt, o), dim, segment, t, out) as O;
}

/** C‴ of (segment, t) into out: 6d of a cubic, else a difference of C″. Only needed where C′ = 0. */
function thirdDerivative(curve: Curve, segment: number, t: number, out: MutablePoint): MutablePoint {
  const dim = curve.dimension;
  if (curve instanceof CubicCurve) {
    const c = curve.coefficients;
    for (let k = 0; k < dim; k++) out[k] = 6 * c[segment * 4 * dim + 3 * dim + k]!;
    return out;
  }
  return difference((seg, tt, o) => secondDerivative(curve, seg, tt, o), dim, segment, t, out);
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

/**
 * κ ≥ 0 of (segment, t): Infinity at a cusp, 0 where the curve stops on a line or is a single point
 * (see the header). Internal; trusts its arguments.
 */
export function curvature(curve: Curve, segment: number, t: number): number {
  const dim = curve.dimension;
  const d1 = curve.derivative(segment, t, new Array<number>(dim));
  const d2 = secondDerivative(curve, segment, t, new Array<number>(dim));
  const k = wedge(d1, d2, dim, true);
  if (k >= 0) return k;
  if (largest(d2, dim) === 0) return 0;
  const d3 = thirdDerivative(curve, segment, t, new Array<number>(dim));
  // Parallel to within rounding: the stop is on a straight line.
  return wedge(d2, d3, dim, false) <= 1e-12 ? 0 : Infinity;
}

/** v / |v| in place, scaled first so that nothing overflows; false (v unchanged) when v = 0. */
function normalize(v: MutablePoint, dim: number): boolean {
  const m = largest(v, dim);
  if (!(m > 0)) return false;
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    v[k] = v[k]! / m;
    sum += v[k]! * v[k]!;
  }
  const len = Math.sqrt(sum);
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
  if (normalize(secondDerivative(curve, segment, t, out), dim)) {
    if (t === 1) for (let k = 0; k < dim; k++) out[k] = -out[k]!;
    return true;
  }
  if (normalize(thirdDerivative(curve, segment, t, out), dim)) return true;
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
