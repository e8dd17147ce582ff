/**
 * An ArcLengthPath's own index, separate from the lecture's table: for each segment only the arc lengths
 * that cannot be derived, local to the segment,
 *   L_k(j) = arc length of segment k from t = 0 to t_j = j / n,   j = 1 … n   (L_k(0) = 0, L_k(n) its length)
 * (summed chords for 'lerp' and 'spline', adaptive Gauss–Kronrod for 'exact'), plus the samples for 'lerp';
 * t and the segment number follow from the position, the normalized column from the total. Segments are
 * grouped LEAF to a leaf (one Float64Array: their data, then the inclusive prefix sums of their lengths) and
 * leaves FAN to a branch (the inclusive prefix sums of its children's totals), so that
 *   s → segment:  descend from the root, at each level the first child whose prefix exceeds s·length;
 *   segment → s:  the sum of the prefixes to its left on the way down;
 * both O(log N). Nodes are never written after they are built: a keyframe drag (updateIndex) copies the
 * leaves of the segments it changes and the branches above them, O(touched segments + log N), and shares
 * everything else with the index it came from, which stays valid and unchanged (undo relies on it).
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, MutablePoint } from '../types.js';
import { CubicCurve, cubicPoint } from '../curves/cubicCurve.js';
import { integratorFor, type Integrator } from './quadrature.js';
import { checkPoint } from './lookup.js';
import { chord, emptyTable, finishTable, segmentTolerance, type SampleTable } from './sampleTable.js';

export type Method = 'lerp' | 'spline' | 'exact';

/** Segments per leaf and children per branch. */
const LEAF = 32;
const FAN = 32;
/** Row flags per word of a segment's flag words (bits of a double that stay exact through >>>). */
const FLAG_BITS = 32;

interface Branch {
  /** prefix[i]: the total length of children 0 … i. */
  readonly prefix: readonly number[];
  readonly kids: readonly Node[];
}
type Node = Float64Array | Branch;

export interface PathIndex {
  readonly method: Method;
  readonly curve: Curve;
  /** The curve as a cubic chain, evaluated without re-checking its arguments; null for other curves. */
  readonly cubic: CubicCurve | null;
  /** Samples (rows) per segment. */
  readonly n: number;
  readonly count: number;
  readonly dim: number;
  /** Doubles per segment in a leaf: n lengths, then flag words ('exact') or (n + 1) samples ('lerp'). */
  readonly stride: number;
  /** Branch levels above the leaves (0: the root is the only leaf). */
  readonly depth: number;
  readonly root: Node;
  /** The curve's length: the root's total. */
  readonly total: number;
  /** The exact method's quadrature (null for the table methods). */
  readonly lengths: Integrator | null;
  /** The path this index belongs to, set once by the path when it is made. */
  owner: object | null;
}

function strideOf(method: Method, n: number, dim: number): number {
  return n + (method === 'exact' ? Math.ceil(n / FLAG_BITS) : method === 'lerp' ? (n + 1) * dim : 0);
}

/** Segments under one child of a node at `level` (0: a leaf's segments are its children). */
function spanOf(level: number): number {
  return level === 0 ? 1 : LEAF * FAN ** (level - 1);
}

function totalOf(node: Node): number {
  if (node instanceof Float64Array) return node[node.length - 1]!;
  return node.prefix[node.prefix.length - 1]!;
}

/** Fills a segment's lengths (and its flags or samples) into `leaf` from offset o. */
type Filler = (leaf: Float64Array, o: number, k: number) => void;

function fillerOf(fn: string, method: Method, curve: Curve, cubic: CubicCurve | null, n: number, lengths: Integrator | null): Filler {
  const dim = curve.dimension;
  if (lengths) {
    return (leaf, o, k) => {
      const tolerance = segmentTolerance(lengths, k);
      let local = 0;
      let flags = 0;
      for (let j = 1; j <= n; j++) {
        local += lengths.rowLength(k, (j - 1) / n, j === n ? 1 : j / n, tolerance / n);
        leaf[o + j - 1] = local;
        // Rows whose one Kronrod panel was smooth are the ones a query may integrate by 7-point Gauss.
        if (lengths.smooth) flags |= 1 << ((j - 1) % FLAG_BITS);
        if (j % FLAG_BITS === 0 || j === n) {
          leaf[o + n + Math.floor((j - 1) / FLAG_BITS)] = flags >>> 0;
          flags = 0;
        }
      }
    };
  }
  const lerp = method === 'lerp';
  let prev = new Array<number>(dim).fill(0);
  let next = new Array<number>(dim).fill(0);
  return (leaf, o, k) => {
    let local = 0;
    for (let j = 0; j <= n; j++) {
      const t = j === n ? 1 : j / n;
      if (cubic) cubicPoint(cubic, k, t, next);
      else checkPoint(fn, curve.point(k, t, next), dim, k, t);
      if (j > 0) {
        local += chord(prev, 0, next, 0, dim);
        leaf[o + j - 1] = local;
      }
      if (lerp) for (let d = 0; d < dim; d++) leaf[o + n + j * dim + d] = next[d]!;
      const swap = prev;
      prev = next;
      next = swap;
    }
  };
}

/** The leaf's inclusive prefix sums of its m segments' lengths, after their data. */
function sumLeaf(leaf: Float64Array, m: number, stride: number, n: number): void {
  const at = m * stride;
  let sum = 0;
  for (let i = 0; i < m; i++) {
    sum += leaf[i * stride + n - 1]!;
    leaf[at + i] = sum;
  }
}

function branch(kids: Node[]): Branch {
  const prefix = new Array<number>(kids.length);
  let sum = 0;
  for (let i = 0; i < kids.length; i++) {
    sum += totalOf(kids[i]!);
    prefix[i] = sum;
  }
  return { prefix, kids };
}

export function buildIndex(fn: string, curve: Curve, method: Method, n: number): PathIndex {
  const count = curve.segmentCount;
  const dim = curve.dimension;
  const cubic = curve instanceof CubicCurve ? curve : null;
  const lengths = method === 'exact' ? integratorFor(curve, fn) : null;
  const stride = strideOf(method, n, dim);
  const fill = fillerOf(fn, method, curve, cubic, n, lengths);
  // Every leaf in one ArrayBuffer: one allocation for the whole index.
  const size = count * (stride + 1);
  const buffer = count > LEAF ? new ArrayBuffer(size * 8) : null;
  let level: Node[] = [];
  for (let first = 0; first < count; first += LEAF) {
    const m = Math.min(LEAF, count - first);
    const leaf = buffer ? new Float64Array(buffer, first * (stride + 1) * 8, m * (stride + 1)) : new Float64Array(size);
    for (let i = 0; i < m; i++) fill(leaf, i * stride, first + i);
    sumLeaf(leaf, m, stride, n);
    level.push(leaf);
  }
  let depth = 0;
  while (level.length > 1) {
    const up: Node[] = [];
    for (let i = 0; i < level.length; i += FAN) up.push(branch(level.slice(i, i + FAN)));
    level = up;
    depth++;
  }
  const root = level[0]!;
  return { method, curve, cubic, n, count, dim, stride, depth, root, total: totalOf(root), lengths, owner: null };
}

/**
 * The index for `curve`, whose segments first … last (wrapping round when first > last) changed and whose
 * others are those of `ix.curve`: only the leaves holding changed segments, and their branches, are new.
 */
export function updateIndex(fn: string, ix: PathIndex, curve: Curve, first: number, last: number): PathIndex {
  const cubic = curve instanceof CubicCurve ? curve : null;
  const lengths = ix.method === 'exact' ? integratorFor(curve, fn) : null;
  const fill = fillerOf(fn, ix.method, curve, cubic, ix.n, lengths);
  const { count, stride, n } = ix;
  // Does [a, b) meet the changed range?
  const meets = first <= last ? (a: number, b: number) => a <= last && b > first : (a: number, b: number) => a <= last || b > first;
  const renew = (node: Node, level: number, start: number): Node => {
    const size = spanOf(level + 1);
    if (!meets(start, Math.min(count, start + size))) return node;
    if (node instanceof Float64Array) {
      const leaf = node.slice();
      const m = leaf.length / (stride + 1);
      for (let i = 0; i < m; i++) if (meets(start + i, start + i + 1)) fill(leaf, i * stride, start + i);
      sumLeaf(leaf, m, stride, n);
      return leaf;
    }
    const span = spanOf(level);
    return branch(node.kids.map((kid, i) => renew(kid, level - 1, start + i * span)));
  };
  const root = renew(ix.root, ix.depth, 0);
  return { ...ix, curve, cubic, root, total: totalOf(root), lengths, owner: null };
}

/*
 * Where the last locate() landed: segment k, row j (0 … n − 1) of it, the arc length past the row's start
 * (target) and the row's own length (span), the leaf and the segment's offset in it. Module registers, not
 * an object, so that a query allocates nothing; tAt leaves its segment in hitSegment for its caller.
 */
export let hitSegment = 0;
let hitRow = 0;
let hitTarget = 0;
let hitSpan = 0;
let hitLeaf: Float64Array = new Float64Array(0);
let hitOffset = 0;

/** First i with prefix[i] > x; past the end, the last child with a length of its own (x is then its end). */
function childAt(prefix: ArrayLike<number>, at: number, length: number, x: number): number {
  let lo = 0, hi = length - 1;
  if (!(prefix[at + hi]! > x)) {
    while (hi > 0 && !(prefix[at + hi]! > prefix[at + hi - 1]!)) hi--;
    return hi;
  }
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (prefix[at + mid]! > x) hi = mid; else lo = mid + 1;
  }
  return lo;
}

/**
 * Finds the row holding arc length s·total, for 0 < s < 1 on a path with a length: the first segment, and
 * in it the first row, whose end lies past it (so rows and segments of no length are stepped over).
 */
function locate(ix: PathIndex, s: number): void {
  let x = s * ix.total;
  let node = ix.root;
  let first = 0;
  for (let level = ix.depth; level > 0; level--) {
    const b = node as Branch;
    const i = childAt(b.prefix, 0, b.prefix.length, x);
    if (i > 0) x -= b.prefix[i - 1]!;
    first += i * spanOf(level);
    node = b.kids[i]!;
  }
  const leaf = node as Float64Array;
  const { stride, n } = ix;
  const m = leaf.length / (stride + 1);
  const i = childAt(leaf, m * stride, m, x);
  if (i > 0) x -= leaf[m * stride + i - 1]!;
  const o = i * stride;
  // The row: a guess from the segment's mean speed, then a step or two either way.
  const whole = leaf[o + n - 1]!;
  let j = whole > 0 ? Math.floor((x / whole) * n) : 0;
  if (!(j < n)) j = n - 1;
  if (j < 0) j = 0;
  while (j < n - 1 && !(leaf[o + j]! > x)) j++;
  while (j > 0 && leaf[o + j - 1]! > x) j--;
  // At or past the segment's end (by rounding): the last row with a length of its own, at its end.
  if (!(leaf[o + j]! > x)) while (j > 0 && !(leaf[o + j]! > leaf[o + j - 1]!)) j--;
  const a = j > 0 ? leaf[o + j - 1]! : 0;
  hitSegment = first + i;
  hitRow = j;
  hitTarget = x - a;
  hitSpan = leaf[o + j]! - a;
  hitLeaf = leaf;
  hitOffset = o;
}

/** The row's parameters t_j and t_(j+1): j / n, and exactly 1 at the segment's end. */
function rowStart(j: number, n: number): number {
  return j / n;
}
function rowEnd(j: number, n: number): number {
  return j + 1 === n ? 1 : (j + 1) / n;
}

/**
 * Segment and t at normalized arc length s ∈ [0, 1] (already checked and clamped): Method 2's t′ (the lerp of
 * the row's t) for 'lerp' and 'spline', Newton's for 'exact'. The segment is left in `hitSegment`.
 */
export function tAt(ix: PathIndex, s: number): number {
  const n = ix.n;
  if (s <= 0) {
    hitSegment = 0;
    return 0;
  }
  if (s >= 1) {
    hitSegment = ix.count - 1;
    return 1;
  }
  if (!(ix.total > 0)) {
    // No length to share out: s by parameter, (segment + t) / segments.
    const x = s * ix.count;
    hitSegment = Math.min(ix.count - 1, Math.floor(x));
    return x - hitSegment;
  }
  locate(ix, s);
  const ta = rowStart(hitRow, n), tb = rowEnd(hitRow, n);
  if (ix.lengths) return solveRow(ix.lengths, hitSegment, ta, tb, hitSpan, hitTarget, rowIsSmooth(ix, hitLeaf, hitOffset, hitRow));
  return ta + fraction(hitTarget, hitSpan) * (tb - ta);
}

/** (x − a) / span clamped to [0, 1]; 0 across a row of no length. */
function fraction(target: number, span: number): number {
  if (!(span > 0)) return 0;
  const f = target / span;
  return f < 0 ? 0 : f > 1 ? 1 : f;
}

function rowIsSmooth(ix: PathIndex, leaf: Float64Array, o: number, j: number): boolean {
  return ((leaf[o + ix.n + Math.floor(j / FLAG_BITS)]! >>> (j % FLAG_BITS)) & 1) === 1;
}

/** Method 1: the point at s, lerped between the two samples of its row (for a 'lerp' index). */
export function lerpAt(ix: PathIndex, s: number, o: MutablePoint): MutablePoint {
  const { n, dim } = ix;
  if (s >= 1) {
    lerpSamples(leafOf(ix, ix.count - 1), offsetOf(ix, ix.count - 1) + n + n * dim, dim, 0, o);
    return o;
  }
  if (s <= 0 || !(ix.total > 0)) {
    // The start; and every sample of a path of no length is that same point.
    lerpSamples(ix.root instanceof Float64Array ? ix.root : leafOf(ix, 0), n, dim, 0, o);
    return o;
  }
  locate(ix, s);
  lerpSamples(hitLeaf, hitOffset + n + hitRow * dim, dim, fraction(hitTarget, hitSpan), o);
  return o;
}

/** o = lerp(sample at offset a, the next sample, f); the samples themselves at f = 0 and f = 1. */
function lerpSamples(leaf: Float64Array, a: number, dim: number, f: number, o: MutablePoint): void {
  if (f === 0) for (let d = 0; d < dim; d++) o[d] = leaf[a + d]!;
  else if (f === 1) for (let d = 0; d < dim; d++) o[d] = leaf[a + dim + d]!;
  else for (let d = 0; d < dim; d++) o[d] = leaf[a + d]! + f * (leaf[a + dim + d]! - leaf[a + d]!);
}

/** The leaf holding segment k, descending by index. */
function leafOf(ix: PathIndex, k: number): Float64Array {
  let node = ix.root;
  let rest = k;
  for (let level = ix.depth; level > 0; level--) {
    const span = spanOf(level);
    const i = Math.floor(rest / span);
    rest -= i * span;
    node = (node as Branch).kids[i]!;
  }
  return node as Float64Array;
}

/** Offset of segment k's data in its leaf. */
function offsetOf(ix: PathIndex, k: number): number {
  return (k % LEAF) * ix.stride;
}

/** Arc length from the curve's start to the start of segment k: the prefixes to its left, top down. */
function baseOf(ix: PathIndex, k: number): number {
  let node = ix.root;
  let rest = k;
  let base = 0;
  for (let level = ix.depth; level > 0; level--) {
    const span = spanOf(level);
    const i = Math.floor(rest / span);
    rest -= i * span;
    const b = node as Branch;
    if (i > 0) base += b.prefix[i - 1]!;
    node = b.kids[i]!;
  }
  const leaf = node as Float64Array;
  if (rest > 0) base += leaf[(leaf.length / (ix.stride + 1)) * ix.stride + rest - 1]!;
  return base;
}

/** Normalized arc length at (segment, t ∈ [0, 1]), the inverse of tAt. */
export function sOf(ix: PathIndex, segment: number, t: number): number {
  const n = ix.n;
  if (!(ix.total > 0)) {
    const a = segment / ix.count, b = (segment + 1) / ix.count;
    return a + (b - a) * t;
  }
  const j = Math.min(n - 1, Math.floor(t * n));
  const leaf = leafOf(ix, segment);
  const o = offsetOf(ix, segment);
  const la = j > 0 ? leaf[o + j - 1]! : 0;
  const span = leaf[o + j]! - la;
  const ta = rowStart(j, n), tb = rowEnd(j, n);
  const within = ix.lengths ? ix.lengths.length(segment, ta, t, span * DEFAULTS.tolerance) : span * ((t - ta) / (tb - ta));
  return Math.min(1, (baseOf(ix, segment) + la + within) / ix.total);
}

/** segmentCount + 1 values: sOf at each segment's start (the same sums, in the same order), and 1. */
export function segmentStartsOf(ix: PathIndex): Float64Array {
  const out = new Float64Array(ix.count + 1);
  const total = ix.total;
  const { stride } = ix;
  const walk = (node: Node, level: number, start: number, base: number): void => {
    if (node instanceof Float64Array) {
      const m = node.length / (stride + 1);
      for (let i = 0; i < m; i++) {
        const b = i > 0 ? base + node[m * stride + i - 1]! : base;
        out[start + i] = total > 0 ? b / total : (start + i) / ix.count;
      }
      return;
    }
    const span = spanOf(level);
    node.kids.forEach((kid, i) => walk(kid, level - 1, start + i * span, i > 0 ? base + node.prefix[i - 1]! : base));
  };
  walk(ix.root, ix.depth, 0, 0);
  out[ix.count] = 1;
  return out;
}

/**
 * The lecture's table of this path, with segment ends, as buildSampleTable would make it from the same
 * curve and settings (the same lengths, summed in the same order): a new table at every call.
 */
export function tableOf(ix: PathIndex): SampleTable {
  const { n, dim, count, stride, curve, cubic } = ix;
  const per = n + 1;
  const table = emptyTable(count * per, dim, count, n, true, ix.method === 'exact' ? 'exact' : 'chords');
  const { segment: seg, t: ts, arcLength: arc, samples } = table;
  const point = new Array<number>(dim).fill(0);
  let base = 0;
  let k = 0;
  const walk = (node: Node): void => {
    if (!(node instanceof Float64Array)) {
      for (const kid of node.kids) walk(kid);
      return;
    }
    const m = node.length / (stride + 1);
    for (let i = 0; i < m; i++, k++) {
      const o = i * stride;
      for (let j = 0; j <= n; j++) {
        const r = k * per + j;
        const t = j === n ? 1 : j / n;
        seg[r] = k;
        ts[r] = t;
        arc[r] = (j > 0 ? node[o + j - 1]! : 0) + base;
        if (ix.method === 'lerp') for (let d = 0; d < dim; d++) samples[r * dim + d] = node[o + n + j * dim + d]!;
        else {
          if (cubic) cubicPoint(cubic, k, t, point); else curve.point(k, t, point);
          for (let d = 0; d < dim; d++) samples[r * dim + d] = point[d]!;
        }
      }
      base = arc[k * per + n]!;
    }
  };
  walk(ix.root);
  return finishTable(table);
}

/** Payload bytes of the index (8 a number: leaves, and the branches' prefix sums), for the benchmark. */
export function indexBytes(ix: PathIndex): number {
  const walk = (node: Node): number => (node instanceof Float64Array ? node.byteLength
    : node.prefix.length * 8 + node.kids.reduce((sum, kid) => sum + walk(kid), 0));
  return walk(ix.root);
}

/**
 * The exact method's t in row [ta, tb] of segment k (length span) where the arc length past ta is target:
 * L(ta → t) − target = 0, whose derivative is the speed |C'(t)|.
 *
 * The first guess is the monotone cubic Hermite inverse of the row (firstGuess), usually within 1e-7 of the
 * row. In a smooth row (its one Kronrod panel agreed with its own Gauss rule to SMOOTH at build time, and no
 * turning point of the speed lies inside) the 7-point Gauss rule from the nearer end of the row gives
 * f = L(guess) − target to well within the tolerance, and one Halley step δ (Newton bent by the speed's
 * slope) is accepted when the step is a small correction of Newton's (|f·v'| ≤ v²/10) and the Taylor
 * remainder it leaves, at most (v'²/(2v) + |v''|/3)·|δ|³, is a quarter of the tolerance: 10 square roots in
 * all. Otherwise Newton's method safeguarded by bisection inside the row (Eberly, "Moving Along a Curve with
 * Specified Speed", 2008), each step integrated only from the previous iterate.
 */
function solveRow(lengths: Integrator, k: number, ta: number, tb: number, span: number, target: number, smooth: boolean): number {
  if (!(span > 0) || target <= 0) return ta;
  if (target >= span) return tb;
  const tol = span * DEFAULTS.tolerance;
  const x = firstGuess(lengths, k, ta, tb, span, target);
  if (smooth) {
    const g = x - ta <= tb - x ? lengths.gauss7(k, ta, x) : span - lengths.gauss7(k, x, tb);
    const f = g - target;
    const v = lengths.speedBends(k, x);
    const b1 = lengths.bend1, b2 = lengths.bend2;
    // Halley: f' = v, f'' = v' = b1·v; the bent denominator v − f·v'/(2v).
    const bend = 0.5 * f * b1;
    if (v > 0 && Math.abs(bend) <= 0.1 * v) {
      const step = -f / (v - bend);
      const next = x + step;
      const a = Math.abs(step);
      if (next > ta && next < tb && v * (0.5 * b1 * b1 + Math.abs(b2) / 3) * a * a * a <= 0.25 * tol) return next;
    }
  }
  return newton(lengths, k, ta, tb, target, tol, x);
}

/** Newton's method from x inside [ta, tb] for L(ta → t) = target, falling back to bisection. */
function newton(lengths: Integrator, k: number, ta: number, tb: number, target: number, tol: number, start: number): number {
  let lo = ta, hi = tb;
  let x = start;
  let g = lengths.length(k, ta, x, tol);
  for (let iter = 0; iter < 60; iter++) {
    const f = g - target;
    if (Math.abs(f) <= tol) break;
    if (f > 0) hi = x; else lo = x;
    const v = lengths.speed(k, x);
    let next = NaN;
    if (v > 0) {
      const bend = lengths.bend(k, x);
      const bent = bend === bend ? v - 0.5 * f * bend : v;
      next = x - f / (bent > 0 ? bent : v);
    }
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === x || hi - lo <= 2e-16) break;
    const step = Math.abs(next - x) < 1e-3 * (tb - ta)
      ? lengths.step(k, Math.min(x, next), Math.max(x, next), tol)
      : lengths.length(k, Math.min(x, next), Math.max(x, next), tol);
    g += next > x ? step : -step;
    x = next;
  }
  return x;
}

/**
 * Where row [ta, tb] (arc length span) reaches arc length `target`, from the speeds at its two ends: the cubic
 * Hermite t(ℓ) with t(0) = ta, t(span) = tb, t'(0) = 1/|C'(ta)|, t'(span) = 1/|C'(tb)|. Its end slopes, scaled
 * to the unit square, lie in [0, 3] when it is monotone (Fritsch & Carlson 1980); otherwise (a speed near
 * zero at an end) the lerp, as the lecture's Method 2 would guess.
 */
function firstGuess(lengths: Integrator, k: number, ta: number, tb: number, span: number, target: number): number {
  const h = tb - ta;
  const u = target / span;
  const m0 = span / (lengths.speed(k, ta) * h);
  const m1 = span / (lengths.speed(k, tb) * h);
  if (!(m0 <= 3 && m1 <= 3)) return ta + h * u;
  return ta + h * (u + u * (1 - u) * ((m0 - 1) * (1 - u) - (m1 - 1) * u));
}
