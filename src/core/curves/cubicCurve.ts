/**
 * A chain of cubic polynomial segments, the common form of every spline family here.
 *
 * Each segment is stored in the power basis, C(t) = a + b·t + c·t² + d·t³ per coordinate, so a point costs
 * three multiply-adds per coordinate (Horner) and the derivative C'(t) = b + 2c·t + 3d·t² two. Hermite and
 * Bézier forms are converted once, when the curve is built:
 *   Hermite (p0, p1, m0, m1):  a = p0, b = m0, c = −3p0 + 3p1 − 2m0 − m1, d = 2p0 − 2p1 + m0 + m1
 *   Bézier  (b0, b1, b2, b3):  a = b0, b = 3(b1 − b0), c = 3(b0 − 2b1 + b2), d = −b0 + 3b1 − 3b2 + b3
 * The end points of each segment are kept as given, so C(0) and C(1) are the keyframes to the last bit.
 */
import type { Curve, MutablePoint } from '../types.js';
import { show } from '../validate.js';

export class CubicCurve implements Curve {
  readonly dimension: number;
  readonly segmentCount: number;
  readonly closed: boolean;
  /** segmentCount × 4 × dimension coefficients: [segment][a, b, c, d][coordinate]. */
  readonly coefficients: Float64Array;
  /** segmentCount × dimension end points, C(1) of each segment exactly. */
  readonly ends: Float64Array;
  private readonly affected: (index: number) => [number, number];
  private readonly name: string;

  constructor(
    name: string,
    dimension: number,
    segmentCount: number,
    closed: boolean,
    coefficients: Float64Array,
    ends: Float64Array,
    affected: (index: number) => [number, number],
  ) {
    this.name = name;
    this.dimension = dimension;
    this.segmentCount = segmentCount;
    this.closed = closed;
    this.coefficients = coefficients;
    this.ends = ends;
    this.affected = affected;
  }

  point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
    const dim = this.dimension;
    const o = (out ?? new Array<number>(dim)) as O;
    const tt = this.checkParam(segment, t);
    const c = this.coefficients;
    if (tt === 1) {
      const e = this.ends;
      for (let k = 0, j = segment * dim; k < dim; k++) o[k] = e[j + k]!;
      return o;
    }
    const base = segment * 4 * dim;
    if (tt === 0) {
      for (let k = 0; k < dim; k++) o[k] = c[base + k]!;
      return o;
    }
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      o[k] = c[i]! + tt * (c[i + dim]! + tt * (c[i + 2 * dim]! + tt * c[i + 3 * dim]!));
    }
    return o;
  }

  derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
    const dim = this.dimension;
    const o = (out ?? new Array<number>(dim)) as O;
    const tt = this.checkParam(segment, t);
    const c = this.coefficients;
    const base = segment * 4 * dim;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      o[k] = c[i + dim]! + tt * (2 * c[i + 2 * dim]! + 3 * tt * c[i + 3 * dim]!);
    }
    return o;
  }

  /** |C'(t)| without allocating: the integrand of arc length. Trusts its arguments. */
  speed(segment: number, t: number): number {
    const dim = this.dimension;
    const c = this.coefficients;
    const base = segment * 4 * dim;
    let sum = 0;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      const v = c[i + dim]! + t * (2 * c[i + 2 * dim]! + 3 * t * c[i + 3 * dim]!);
      sum += v * v;
    }
    return Math.sqrt(sum);
  }

  segmentsAffectedBy(index: number): [number, number] {
    return this.affected(index);
  }

  private checkParam(segment: number, t: number): number {
    if (!(segment >= 0 && segment < this.segmentCount) || (segment | 0) !== segment) {
      throw new RangeError(`${this.name}.point: segment must be an integer from 0 to ${this.segmentCount - 1}, got ${show(segment)}`);
    }
    if (t >= 0) return t > 1 ? 1 : t;
    if (t !== t) throw new RangeError(`${this.name}.point: t must be a number, got NaN`);
    return 0;
  }
}

/** Writes one segment's Hermite form (p0, p1, m0, m1) into power-basis coefficients. */
export function putHermite(
  coefficients: Float64Array,
  ends: Float64Array,
  segment: number,
  dim: number,
  p0: Float64Array, i0: number,
  p1: Float64Array, i1: number,
  m0: ArrayLike<number>,
  m1: ArrayLike<number>,
): void {
  const base = segment * 4 * dim;
  for (let k = 0; k < dim; k++) {
    const a = p0[i0 + k]!;
    const b = p1[i1 + k]!;
    const ma = m0[k]!;
    const mb = m1[k]!;
    coefficients[base + k] = a;
    coefficients[base + dim + k] = ma;
    coefficients[base + 2 * dim + k] = -3 * a + 3 * b - 2 * ma - mb;
    coefficients[base + 3 * dim + k] = 2 * a - 2 * b + ma + mb;
    ends[segment * dim + k] = b;
  }
}

/** Writes one cubic Bézier segment, control points at flat offsets i0..i3, into power-basis coefficients. */
export function putBezier(
  coefficients: Float64Array,
  ends: Float64Array,
  segment: number,
  dim: number,
  flat: Float64Array,
  i0: number, i1: number, i2: number, i3: number,
): void {
  const base = segment * 4 * dim;
  for (let k = 0; k < dim; k++) {
    const b0 = flat[i0 + k]!, b1 = flat[i1 + k]!, b2 = flat[i2 + k]!, b3 = flat[i3 + k]!;
    coefficients[base + k] = b0;
    coefficients[base + dim + k] = 3 * (b1 - b0);
    coefficients[base + 2 * dim + k] = 3 * (b0 - 2 * b1 + b2);
    coefficients[base + 3 * dim + k] = -b0 + 3 * b1 - 3 * b2 + b3;
    ends[segment * dim + k] = b3;
  }
}

/** Clamps an inclusive segment range to [0, count − 1], or wraps it around a closed curve. */
export function segmentRange(first: number, last: number, count: number, closed: boolean): [number, number] {
  if (closed && last - first + 1 >= count) return [0, count - 1];
  if (closed) {
    // A range that wraps past either end of a loop touches segments on both sides: report the whole
    // span between them that includes the wrap, as [first, last] with first > last meaning "wraps".
    const f = ((first % count) + count) % count;
    const l = ((last % count) + count) % count;
    return [f, l];
  }
  return [Math.max(0, first), Math.min(count - 1, last)];
}

/**
 * The t in (0, 1) where |C'(t)|² of a cubic segment has a turning point: the roots of
 *   ½·d/dt |C'|² = Σ_k (b + 2c·t + 3d·t²)(2c + 6d·t) = Σ 2bc + (6bd + 4c²)·t + 18cd·t² + 18d²·t³,
 * written into out (up to 3, ascending); returns how many. Where the speed dips towards zero (a cusp, or a
 * 1-D curve turning back) |C'| has a kink there; splitting quadrature panels at these points keeps every
 * panel smooth, so Gauss–Kronrod's error estimate can be trusted.
 */
export function speedTurningPoints(curve: CubicCurve, segment: number, out: Float64Array): number {
  const dim = curve.dimension;
  const cf = curve.coefficients;
  const base = segment * 4 * dim;
  let p0 = 0, p1 = 0, p2 = 0, p3 = 0;
  for (let k = 0; k < dim; k++) {
    const b = cf[base + dim + k]!, c = cf[base + 2 * dim + k]!, d = cf[base + 3 * dim + k]!;
    p0 += 2 * b * c;
    p1 += 6 * b * d + 4 * c * c;
    p2 += 18 * c * d;
    p3 += 18 * d * d;
  }
  const f = (t: number) => p0 + t * (p1 + t * (p2 + t * p3));
  // The cubic is monotone between the roots of its derivative p1 + 2p2·t + 3p3·t²: bracket there, bisect.
  const edges = [0];
  if (p3 !== 0) {
    const disc = p2 * p2 - 3 * p3 * p1;
    if (disc > 0) {
      const r = Math.sqrt(disc);
      for (const e of [(-p2 - r) / (3 * p3), (-p2 + r) / (3 * p3)].sort((x, y) => x - y)) if (e > 0 && e < 1) edges.push(e);
    }
  } else if (p2 !== 0) {
    const e = -p1 / (2 * p2);
    if (e > 0 && e < 1) edges.push(e);
  }
  edges.push(1);
  let count = 0;
  for (let i = 0; i + 1 < edges.length; i++) {
    let lo = edges[i]!, hi = edges[i + 1]!;
    let flo = f(lo);
    const fhi = f(hi);
    if (flo === 0 && lo > 0) { out[count++] = lo; continue; }
    if (!(flo * fhi < 0)) continue;
    for (let it = 0; it < 64 && hi - lo > 1e-16; it++) {
      const mid = 0.5 * (lo + hi);
      const fm = f(mid);
      if (fm === 0) { lo = hi = mid; break; }
      if ((fm < 0) === (flo < 0)) { lo = mid; flo = fm; } else hi = mid;
    }
    const root = 0.5 * (lo + hi);
    if (root > 0 && root < 1 && (count === 0 || root > out[count - 1]!)) out[count++] = root;
  }
  return count;
}
