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
import type { Curve, MutablePoint, PointLike } from '../types.js';
import { MAX_COORDINATE, checkBetween, checkFinite, checkList, checkSegment, outFor, rangeError, typeError } from '../validate.js';

/**
 * What a builder makes a chain from, kept so that withKeyframe can make again only the segments a moved
 * point shapes: its input points (flat; the chain keeps its own copy) and the function that writes segment
 * i from them, the same one the builder runs for every segment.
 */
export interface Source {
  readonly points: Float64Array;
  readonly segment: (curve: CubicCurve, points: Float64Array, i: number) => void;
  /** How the builder was called beyond the points (serialize.ts writes it; the builder's name is the kind). */
  readonly recipe?: Recipe;
}

/** A builder's options with its defaults filled in, and the Hermite tangents (flat): what serialize needs. */
export interface Recipe {
  readonly options: Readonly<Record<string, boolean | number | string>>;
  readonly tangents?: Float64Array;
}

/** What a chain was built from (this version's points): for serialize.ts. */
export let recipeOf: (curve: CubicCurve) => { kind: string; dimension: number; points: Float64Array; recipe: Recipe | undefined };

/**
 * The numbers of a chain, and of the versions of it that withKeyframe made: one array for all of them,
 * holding one version's numbers at a time, its owner's. Every other version knows the version it differs
 * from, one step nearer the owner, and its own numbers where they differ (a few segments): reading it first
 * swaps those in along the way (Baker's rerooting of persistent arrays, "Shallow binding makes functional
 * arrays fast", 1991), which costs what the versions between differ by, and nothing for the newest one,
 * which is what a drag reads.
 */
interface Store {
  owner: CubicCurve;
  /** Times the array changed hands: a cache of a chain's numbers (quadrature.ts) is stale when this moved. */
  swaps: number;
}

/**
 * Makes a chain its store's owner (reading its coefficients does) and returns how many times the store has
 * changed hands: code that keeps a chain's numbers (or the coefficients array itself) between calls checks
 * it, since an older version's numbers are swapped in when it is read (see Store).
 */
export let versionOf: (curve: CubicCurve) => number;

export class CubicCurve implements Curve {
  readonly #coefficients: Float64Array;
  readonly #ends: Float64Array;
  /** The input points the chain was built from, flat (withKeyframe moves one). */
  readonly #points: Float64Array;
  readonly #data: Float64Array;
  #store: Store;
  /** While another version owns the store: the version this one differs from, where (start, length pairs into #data), and its numbers there. */
  #next: CubicCurve | null = null;
  #at: Int32Array | null = null;
  #was: Float64Array | null = null;
  private scratch: number[] | undefined;

  /**
   * A chain whose coefficients are still all zero, for a builder to fill with source.segment (which calls
   * put, putHermite or putBezier). `affected` gives the unclamped range of segments a keyframe shapes;
   * segmentRange clamps or wraps it. `keyframeCount` is the number of input points (keyframes or control
   * points) the chain was built from; the chain keeps a copy of them (source.points).
   */
  constructor(
    private readonly name: string,
    readonly dimension: number,
    readonly segmentCount: number,
    readonly closed: boolean,
    private readonly affected: (index: number) => [first: number, last: number],
    private readonly source: Source,
    private readonly keyframeCount: number = closed ? segmentCount : segmentCount + 1,
    store?: { data: Float64Array; owner: Store },
  ) {
    // One allocation for all three: a typed array of more than 64 bytes costs a backing store of its own.
    const size = segmentCount * 4 * dimension, ends = segmentCount * dimension;
    this.#data = store ? store.data : new Float64Array(size + ends + keyframeCount * dimension);
    this.#store = store ? store.owner : { owner: this, swaps: 0 };
    this.#coefficients = this.#data.subarray(0, size);
    this.#ends = this.#data.subarray(size, size + ends);
    this.#points = this.#data.subarray(size + ends);
    if (!store) this.#points.set(source.points.subarray(0, keyframeCount * dimension));
  }

  /** segmentCount × 4 × dimension coefficients: [segment][a, b, c, d][coordinate]. Read it when you use it: the array is shared with the versions withKeyframe makes. */
  get coefficients(): Float64Array {
    if (this.#store.owner !== this) this.#own();
    return this.#coefficients;
  }

  /** segmentCount × dimension end points, C(1) of each segment exactly (shared as coefficients is). */
  get ends(): Float64Array {
    if (this.#store.owner !== this) this.#own();
    return this.#ends;
  }

  /** Makes this version the store's owner: each version on the way from the owner swaps its numbers in. */
  #own(): void {
    const way: CubicCurve[] = [];
    for (let v: CubicCurve = this; v.#store.owner !== v; v = v.#next!) way.push(v);
    const data = this.#data;
    for (let i = way.length - 1; i >= 0; i--) {
      const older = way[i]!, newer = older.#next!, at = older.#at!, was = older.#was!;
      for (let r = 0, w = 0; r < at.length; r += 2) {
        for (let j = at[r]!; j < at[r]! + at[r + 1]!; j++, w++) {
          const x = data[j]!;
          data[j] = was[w]!;
          was[w] = x;
        }
      }
      // Now newer differs from older, there, by what `was` holds.
      newer.#next = older;
      newer.#at = at;
      newer.#was = was;
      older.#next = older.#at = older.#was = null;
      this.#store.owner = older;
      this.#store.swaps++;
    }
  }

  point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
    const tt = segmentParam(this.name, 'point', this.segmentCount, segment, t);
    return cubicPoint(this, segment, tt, outFor(`${this.name}.point`, out, this.dimension));
  }

  derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
    const tt = segmentParam(this.name, 'derivative', this.segmentCount, segment, t);
    const o = outFor(`${this.name}.derivative`, out, this.dimension);
    for (let k = 0; k < this.dimension; k++) o[k] = this.velocity(segment, k, tt);
    return o as O;
  }

  /** |C'(t)| without allocating: the integrand of arc length. Trusts its arguments. */
  speed(segment: number, t: number): number {
    const v = this.scratch ??= new Array<number>(this.dimension).fill(0);
    for (let k = 0; k < this.dimension; k++) v[k] = this.velocity(segment, k, t);
    return norm(v, this.dimension);
  }

  segmentsAffectedBy(index: number): [number, number] {
    checkSegment(`${this.name}.segmentsAffectedBy`, 'index', index, this.keyframeCount);
    const [first, last] = this.affected(index);
    return segmentRange(first, last, this.segmentCount, this.closed);
  }

  /**
   * The same chain with input point `index` (a keyframe, or a Bézier control point) at `point`: a new
   * curve, equal to the last bit to building it again from all its points, in O(the segments that point
   * shapes), segmentsAffectedBy(index): it makes those again and shares the rest with this one, which stays
   * as it was (see Store). For a drag: pass the new curve and that range to updateArcLengthPath. (A chain
   * from svgPath is a Bézier chain: its index is a control point's.)
   */
  withKeyframe(index: number, point: PointLike): CubicCurve {
    const fn = `${this.name}.withKeyframe`, dim = this.dimension;
    checkSegment(fn, 'index', index, this.keyframeCount);
    const list = point as ArrayLike<unknown>;
    if (!list || typeof list !== 'object' || typeof list.length !== 'number') checkList(fn, 'point', point, `an array of ${dim} numbers`);
    if (list.length !== dim) throw new RangeError(`${fn}: point has ${list.length} coordinates, expected ${dim} like the curve`);
    const to = new Array<number>(dim);
    for (let k = 0; k < dim; k++) {
      const v = list[k];
      to[k] = typeof v === 'number' && Math.abs(v) <= MAX_COORDINATE ? v
        : checkBetween(fn, `point[${k}]`, checkFinite(fn, `point[${k}]`, v), -MAX_COORDINATE, MAX_COORDINATE);
    }
    if (this.#store.owner !== this) this.#own();
    // What this version keeps of its own: the changed segments' coefficients and ends, and the point.
    const [first, last] = this.segmentsAffectedBy(index), count = this.segmentCount, data = this.#data;
    const changed = first <= last ? last - first + 1 : count - first + last + 1, size = count * 4 * dim;
    const at = new Int32Array(4 * changed + 2), was = new Float64Array(changed * 5 * dim + dim);
    for (let i = 0, w = 0; i <= changed; i++) {
      const k = (first + i) % count;
      const ranges = i < changed ? [k * 4 * dim, 4 * dim, size + k * dim, dim] : [size + count * dim + index * dim, dim];
      for (let r = 0; r < ranges.length; r += 2) {
        at[(i < changed ? 4 * i : 4 * changed) + r] = ranges[r]!;
        at[(i < changed ? 4 * i : 4 * changed) + r + 1] = ranges[r + 1]!;
        for (let j = 0; j < ranges[r + 1]!; j++) was[w++] = data[ranges[r]! + j]!;
      }
    }
    const next = new CubicCurve(this.name, dim, count, this.closed, this.affected, this.source, this.keyframeCount, { data, owner: this.#store });
    this.#store.owner = next;
    this.#store.swaps++;
    this.#next = next;
    this.#at = at;
    this.#was = was;
    for (let k = 0; k < dim; k++) next.#points[index * dim + k] = to[k]!;
    for (let i = 0; i < changed; i++) this.source.segment(next, next.#points, (first + i) % count);
    return next;
  }

  static {
    recipeOf = (curve) => {
      if (curve.#store.owner !== curve) curve.#own();
      return { kind: curve.name, dimension: curve.dimension, points: curve.#points, recipe: curve.source.recipe };
    };
    versionOf = (curve) => {
      if (curve.#store.owner !== curve) curve.#own();
      return curve.#store.swaps;
    };
  }

  /** Coordinate k of C'(t) = b + 2c·t + 3d·t² on `segment`. */
  private velocity(segment: number, k: number, t: number): number {
    const dim = this.dimension;
    const c = this.coefficients;
    const i = segment * 4 * dim + k;
    return c[i + dim]! + t * (2 * c[i + 2 * dim]! + 3 * t * c[i + 3 * dim]!);
  }
}

/**
 * √(Σ v_k²) of the first dim entries of v, in units of the largest |v_k| when the squares would underflow
 * (below 1e-290: entries under about 1e-145 have lost digits) or come near overflow (above 1e290).
 */
export function norm(v: ArrayLike<number>, dim: number): number {
  let sum = 0;
  for (let k = 0; k < dim; k++) sum += v[k]! * v[k]!;
  if (sum >= 1e-290 && sum <= 1e290) return Math.sqrt(sum);
  let big = 0;
  for (let k = 0; k < dim; k++) big = Math.max(big, Math.abs(v[k]!));
  if (!(big > 0 && big < Infinity)) return big === 0 ? 0 : big === Infinity ? Infinity : NaN;
  sum = 0;
  for (let k = 0; k < dim; k++) sum += (v[k]! / big) ** 2;
  return Math.sqrt(sum) * big;
}

/**
 * point() for trusted arguments (an integer segment of the curve, t in [0, 1]), what a table fills with.
 * Internal: the package's entry point does not export it.
 */
export function cubicPoint<O extends MutablePoint>(curve: CubicCurve, segment: number, t: number, o: O): O {
  const dim = curve.dimension;
  const c = curve.coefficients;
  const base = segment * 4 * dim;
  for (let k = 0; k < dim; k++) {
    const i = base + k;
    // The ends are exact: C(0) = a, and C(1) the end point as given; Horner in between.
    o[k] = t === 1 ? curve.ends[segment * dim + k]!
      : t === 0 ? c[i]!
        : c[i]! + t * (c[i + dim]! + t * (c[i + 2 * dim]! + t * c[i + 3 * dim]!));
  }
  return o;
}

/**
 * A curve's (segment, t) argument to `curve.method`: the segment must be one of the curve's `count`, t is
 * clamped to [0, 1] and NaN is an error. The function's name is only put together for an error: this runs
 * at every point a curve evaluates.
 */
export function segmentParam(curve: string, method: string, count: number, segment: number, t: number): number {
  if (!(Number.isInteger(segment) && segment >= 0 && segment < count)) checkSegment(`${curve}.${method}`, 'segment', segment, count);
  // typeof first: '0.5', null, true and {} compare with numbers too, by coercion.
  if (typeof t !== 'number') typeError(`${curve}.${method}`, 't must be a number', t);
  if (t >= 0) return t > 1 ? 1 : t;
  if (t !== t) rangeError(`${curve}.${method}`, 't must be a number', t);
  return 0;
}

/** Writes coordinate k of segment i, C(t) = a + b·t + c·t² + d·t³, and its end point C(1) as given. */
export function put(curve: CubicCurve, i: number, k: number, a: number, b: number, c: number, d: number, end: number): void {
  const dim = curve.dimension;
  const o = i * 4 * dim + k;
  const cf = curve.coefficients;
  cf[o] = a;
  cf[o + dim] = b;
  cf[o + 2 * dim] = c;
  cf[o + 3 * dim] = d;
  curve.ends[i * dim + k] = end;
}

/** Coordinate k of segment i from its Hermite form (p0, p1, m0, m1). */
export function putHermite(curve: CubicCurve, i: number, k: number, p0: number, p1: number, m0: number, m1: number): void {
  put(curve, i, k, p0, m0, -3 * p0 + 3 * p1 - 2 * m0 - m1, 2 * p0 - 2 * p1 + m0 + m1, p1);
}

/** Coordinate k of segment i from its Bézier form (b0, b1, b2, b3). */
export function putBezier(curve: CubicCurve, i: number, k: number, b0: number, b1: number, b2: number, b3: number): void {
  put(curve, i, k, b0, 3 * (b1 - b0), 3 * (b0 - 2 * b1 + b2), -b0 + 3 * b1 - 3 * b2 + b3, b3);
}

/** Clamps an inclusive segment range to [0, count − 1], or wraps it around a closed curve. */
export function segmentRange(first: number, last: number, count: number, closed: boolean): [number, number] {
  if (!closed) return [Math.max(0, first), Math.min(count - 1, last)];
  if (last - first + 1 >= count) return [0, count - 1];
  // A range that wraps past either end of a loop touches segments on both sides: report the whole
  // span between them that includes the wrap, as [first, last] with first > last meaning "wraps".
  const wrap = (i: number) => ((i % count) + count) % count;
  return [wrap(first), wrap(last)];
}

/**
 * The t in (0, 1) where |C'(t)|² of a cubic segment has a turning point: the roots of
 *   ½·d/dt |C'|² = Σ_k (b + 2c·t + 3d·t²)(2c + 6d·t) = Σ 2bc + (6bd + 4c²)·t + 18cd·t² + 18d²·t³,
 * written into out from `offset` (up to 3, ascending); returns how many. Where the speed dips towards zero
 * (a cusp, or a 1-D curve turning back) |C'| has a kink there; splitting quadrature panels at these points
 * keeps every panel smooth, so Gauss–Kronrod's error estimate can be trusted.
 *
 * The coefficients grow as coordinate⁴, so b, c and d are first scaled by a power of two (exactly) to the
 * segment's own size: the roots are the same, and nothing overflows or underflows at any scale a curve
 * accepts. Each root is bracketed between the turning points of the cubic itself, where it is monotone, and
 * found by Newton's method kept inside the bracket by bisection.
 */
export function speedTurningPoints(curve: CubicCurve, segment: number, out: Float64Array, offset = 0): number {
  const dim = curve.dimension;
  const cf = curve.coefficients;
  const base = segment * 4 * dim;
  let big = 0;
  for (let i = base + dim; i < base + 4 * dim; i++) big = Math.max(big, Math.abs(cf[i]!));
  if (!(big > 0)) return 0;
  // 2^−e with big·2^−e in [1, 2), applied in two halves so that neither factor overflows.
  const e = Math.floor(Math.log2(big));
  const s1 = 2 ** -Math.trunc(e / 2), s2 = 2 ** (Math.trunc(e / 2) - e);
  let p0 = 0, p1 = 0, p2 = 0, p3 = 0;
  for (let k = 0; k < dim; k++) {
    const b = cf[base + dim + k]! * s1 * s2, c = cf[base + 2 * dim + k]! * s1 * s2, d = cf[base + 3 * dim + k]! * s1 * s2;
    p0 += 2 * b * c;
    p1 += 6 * b * d + 4 * c * c;
    p2 += 18 * c * d;
    p3 += 18 * d * d;
  }
  // The cubic's own turning points, roots of p1 + 2p2·t + 3p3·t², in (0, 1) and ascending: u ≤ w.
  let u = NaN, w = NaN;
  if (p3 !== 0) {
    const disc = p2 * p2 - 3 * p3 * p1;
    if (disc > 0) {
      // The root pair without cancellation: q = −(B + sign(B)·√disc) with B = 2p2 halved.
      const q = -(p2 + (p2 < 0 ? -1 : 1) * Math.sqrt(disc));
      const r1 = q / (3 * p3), r2 = q !== 0 ? p1 / q : r1;
      u = Math.min(r1, r2);
      w = Math.max(r1, r2);
    }
  } else if (p2 !== 0) u = -p1 / (2 * p2);
  if (!(u > 0 && u < 1)) { u = w; w = NaN; }
  if (!(u > 0 && u < 1)) u = NaN;
  if (!(w > 0 && w < 1)) w = NaN;
  let count = 0;
  let lo = 0;
  for (let piece = 0; piece < 3; piece++) {
    // Pieces [0, u], [u, w], [w, 1], as far as u and w exist (w only when u does).
    const hi = piece === 0 ? (u === u ? u : 1) : piece === 1 ? (w === w ? w : 1) : 1;
    const root = monotoneRoot(p0, p1, p2, p3, lo, hi);
    if (root > 0 && root < 1 && (count === 0 || root > out[offset + count - 1]!)) out[offset + count++] = root;
    if (hi >= 1) break;
    lo = hi;
  }
  return count;
}

/**
 * The root of p0 + p1·t + p2·t² + p3·t³ in (lo, hi], where it is monotone; NaN when there is none. A root at
 * lo itself belongs to the piece before (or is t = 0, which is no turning point inside the segment).
 */
function monotoneRoot(p0: number, p1: number, p2: number, p3: number, lo: number, hi: number): number {
  const f = (t: number) => p0 + t * (p1 + t * (p2 + t * p3));
  const flo = f(lo), fhi = f(hi);
  if (fhi === 0) return hi;
  // Signs by comparison, not by the product, which could underflow to 0.
  if (flo === 0 || (flo < 0) === (fhi < 0)) return NaN;
  const rising = fhi > 0;
  let a = lo, b = hi;
  let x = 0.5 * (a + b);
  for (let it = 0; it < 100; it++) {
    const fx = f(x);
    if (fx === 0) return x;
    if ((fx > 0) === rising) b = x; else a = x;
    if (!(b - a > 1e-16 * Math.max(1, Math.abs(b)))) break;
    // Newton from x, or bisection when its step leaves the bracket.
    const slope = p1 + x * (2 * p2 + 3 * x * p3);
    let next = x - fx / slope;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (next === x) break;
    x = next;
  }
  return x;
}
