/**
 * An ArcLengthPath's own index, separate from the lecture's table: for each segment only the arc lengths
 * that cannot be derived, local to the segment,
 *   L_k(j) = arc length of segment k from t = 0 to t_j = j / n,   j = 1 … n   (L_k(0) = 0, L_k(n) its length)
 * (summed chords for 'lerp' and 'spline', adaptive Gauss–Kronrod for 'exact'), plus the samples for 'lerp';
 * t and the segment number follow from the position, the normalized column from the total.
 *
 * Segments are grouped up to 32 to a leaf (16 for 'spline' and 'exact', 8 for 'lerp' at 16 per segment): their data, the
 * inclusive prefix sums of their lengths, and a bucket index over the leaf's rows (bucket b of nb holds the
 * row where the leaf's arc length b/nb·total falls, as the lecture table's bucket index does for a whole
 * table). Leaves are grouped FAN to a branch, and those branches FAN to a branch, until at most ROOT nodes
 * are left: the root's children. A branch holds its children's totals, the inclusive prefix sums of those, and
 * a bucket index over them:
 *   s → segment, row:  descend from the root to the first child whose prefix exceeds s·length (its bucket
 *                      and a step), then the leaf's bucket and a step or two: O(depth) = O(log N);
 *   segment → s:       the sum of the prefixes to its left on the way down, O(log N).
 * Nodes are never written after they are built: a keyframe drag (updateIndex) copies the leaves of the
 * segments it changes and the branches above them, O(touched segments + FAN·log N + ROOT), and shares everything else
 * with the index it came from, which stays valid and unchanged (undo relies on it).
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, MutablePoint } from '../types.js';
import { CubicCurve, norm } from '../curves/cubicCurve.js';
import { integratorFor, type Integrator } from './quadrature.js';
import { checkPoint, lerpRows } from './lookup.js';
import { chord, emptyTable, finishTable, type SampleTable } from './sampleTable.js';
import { region, slabOffset } from './slab.js';

export type Method = 'lerp' | 'spline' | 'exact';

/** Children per branch below the root; segments per leaf are leafSize's. */
const FAN = 32;
/**
 * Children the root may have: the levels below it are grouped FAN to a branch only until at most this many
 * nodes remain, and those are the root's children. A wide root saves a level of descent on every query (up to
 * 32 768 segments for 'spline' and 'exact', 16 384 for 'lerp' at 16 per segment, one branch is all there
 * is), and a drag pays for it once, with O(ROOT) copies and sums at the root.
 */
const ROOT = 2048;
/** Row flags per word of a segment's flag words (bits of a double that stay exact through >>>). */
const FLAG_BITS = 32;
/** Rows per bucket of a leaf's index. */
const ROWS_PER_BUCKET = 2;

/**
 * m segments: `data` holds each segment's stride doubles (lengths, then flags or samples), then the m prefix
 * sums; `cells` the bucket index, each entry a row packed as segment·2^16 + row.
 */
class Leaf {
  /** Buckets per unit of arc length (cells.length / total, set by finishLeaf): a multiply, not a divide, per query. */
  scale = 0;
  constructor(readonly data: Float64Array, readonly cells: Int32Array, readonly m: number) {}
}
/**
 * k children: their lengths (totals), the inclusive prefix sums of those (prefix[i]: the total length of
 * children 0 … i) and a bucket index over them (cells[b]: the first child whose prefix passes b/k·total), in
 * one region of the slab.
 */
class Branch {
  constructor(
    readonly kids: readonly Node[],
    readonly totals: Float64Array,
    readonly prefix: Float64Array,
    readonly cells: Int32Array,
    /** Buckets per unit of arc length. */
    readonly scale: number,
  ) {}
}
type Node = Leaf | Branch;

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
  /** Segments per leaf, and the segments under a child at each level (spansOf). */
  readonly leaf: number;
  readonly spans: readonly number[];
  /** Branch levels above the leaves (0: the root is the only leaf). */
  readonly depth: number;
  readonly root: Node;
  /** The curve's length: the root's total. */
  readonly total: number;
  /** The exact method's quadrature (null for the table methods). */
  readonly lengths: Integrator | null;
}

function strideOf(method: Method, n: number, dim: number): number {
  return n + (method === 'exact' ? Math.ceil(n / FLAG_BITS) : method === 'lerp' ? (n + 1) * dim : 0);
}

/**
 * Segments per leaf: 32, fewer where a segment's data is large (16 for 'spline' and 'exact', 8 for 'lerp' at
 * 16 per segment), so that a leaf stays near 3 kB: a drag copies it and rebuilds its buckets (16 segments
 * against 32: a spline drag on 1000 keyframes 16-25% faster, queries on 10 000 the same within the noise).
 * A power of two from 4 to 32.
 */
function leafSize(stride: number): number {
  let size = 32;
  while (size > 4 && size * (stride + 1) > 420) size >>= 1;
  return size;
}

/**
 * Segments under one child of a node at each level (0: a leaf's segments are its children): 1, leaf,
 * leaf·FAN, … Small integers from a table, as are all index computations here (`| 0`): an index that V8
 * holds as a double makes every typed-array access it reaches a slow one.
 */
function spansOf(leaf: number): number[] {
  const spans = [1, leaf];
  while (spans.length < 8) spans.push(spans[spans.length - 1]! * FAN);
  return spans;
}

function totalOf(node: Node): number {
  if (node instanceof Leaf) return node.data[node.data.length - 1]!;
  return node.prefix[node.prefix.length - 1]!;
}

/**
 * The branch over `kids`, whose lengths are `totals` but for the children `changed` (read from them); the
 * prefix sums of `old` are kept below child `from` (sums of the same lengths in the same order, so the same
 * numbers a full build adds up).
 */
function branch(kids: readonly Node[], totals: ArrayLike<number>, changed: readonly number[], old: Float64Array | null, from: number): Branch {
  const k = kids.length;
  const buffer = region(k * 20 + 8);
  const at = slabOffset;
  const prefix = new Float64Array(buffer, at, k);
  const cells = new Int32Array(buffer, at + k * 8, k);
  const mine = new Float64Array(buffer, at + Math.ceil(k / 2) * 8 + k * 8, k);
  mine.set(totals);
  for (const c of changed) mine[c] = totalOf(kids[c]!);
  let sum = 0;
  if (old && from > 0) {
    prefix.set(old.subarray(0, from));
    sum = old[from - 1]!;
  } else from = 0;
  for (let i = from; i < k; i++) {
    sum += mine[i]!;
    prefix[i] = sum;
  }
  // Bucket b: the first child whose prefix passes b/k·sum (children of no length stepped over).
  let i = 0;
  for (let b = 0; b < k; b++) {
    const x = (b / k) * sum;
    while (!(prefix[i]! > x) && i < k - 1) i++;
    cells[b] = i;
  }
  return new Branch(kids, mine, prefix, cells, sum > 0 ? k / sum : 0);
}

/** A new branch over nodes, all built here. */
function branchOver(kids: readonly Node[]): Branch {
  return branch(kids, kids.map(totalOf), [], null, 0);
}

/** Buckets of a leaf of m segments of n rows. */
function bucketsOf(m: number, n: number): number {
  return Math.max(1, Math.ceil((m * n) / ROWS_PER_BUCKET));
}

/** Doubles of a leaf's data (segment data and prefix sums); its buckets follow as Int32, rounded up to doubles. */
function leafDoubles(m: number, n: number, stride: number): number {
  return m * (stride + 1) + Math.ceil(bucketsOf(m, n) / 2);
}

function makeLeaf(buffer: ArrayBuffer, at: number, m: number, n: number, stride: number): Leaf {
  const size = m * (stride + 1);
  return new Leaf(new Float64Array(buffer, at, size), new Int32Array(buffer, at + size * 8, bucketsOf(m, n)), m);
}

/** Fills a segment's lengths (and its flags or samples) into `leaf` from offset o. */
type Filler = (leaf: Float64Array, o: number, k: number) => void;

function fillerOf(fn: string, method: Method, curve: Curve, cubic: CubicCurve | null, n: number, lengths: Integrator | null): Filler {
  const dim = curve.dimension;
  if (lengths) {
    return (leaf, o, k) => {
      lengths.segmentRows(k, n, leaf, o);
      const smooth = lengths.rowSmooth;
      let local = 0;
      let flags = 0;
      for (let j = 1; j <= n; j++) {
        local += leaf[o + j - 1]!;
        leaf[o + j - 1] = local;
        // Rows whose one Kronrod panel was smooth are the ones a query may integrate by 7-point Gauss.
        if (smooth[j - 1]) flags |= 1 << ((j - 1) % FLAG_BITS);
        if (j % FLAG_BITS === 0 || j === n) {
          leaf[o + n + (((j - 1) / FLAG_BITS) | 0)] = flags >>> 0;
          flags = 0;
        }
      }
    };
  }
  const lerp = method === 'lerp';
  // Scratch of this build: a custom curve's sample, the one before, the chord between them.
  const next = new Array<number>(dim).fill(0), prev = next.slice(), diff = next.slice();
  return (leaf, o, k) => chordRows(fn, curve, cubic, k, n, leaf, o, lerp, next, prev, diff);
}

/**
 * The table methods' rows of segment k: summed chords between the samples at t = j/n, and the samples for
 * 'lerp'. A cubic chain's samples are cubicPoint's numbers (the same Horner sums), computed here without a
 * call per sample; the chord is norm's (its sum of squares, or its rescaled fallback).
 */
function chordRows(fn: string, curve: Curve, cubic: CubicCurve | null, k: number, n: number, leaf: Float64Array, o: number,
  lerp: boolean, next: number[], prev: number[], diff: number[]): void {
  const dim = curve.dimension;
  const c = cubic?.coefficients, ends = cubic?.ends;
  const base = k * 4 * dim;
  let local = 0;
  for (let j = 0; j <= n; j++) {
    const t = j === n ? 1 : j / n;
    if (!c) checkPoint(fn, curve.point(k, t, next), dim, k, t);
    let sum = 0;
    for (let d = 0; d < dim; d++) {
      const i = base + d;
      const x = !c ? next[d]! : j === n ? ends![k * dim + d]! : j === 0 ? c[i]!
        : c[i]! + t * (c[i + dim]! + t * (c[i + 2 * dim]! + t * c[i + 3 * dim]!));
      const step = x - prev[d]!;
      diff[d] = step;
      sum += step * step;
      prev[d] = x;
      if (lerp) leaf[o + n + j * dim + d] = x;
    }
    if (j > 0) {
      local += sum >= 1e-290 && sum <= 1e290 ? Math.sqrt(sum) : norm(diff, dim);
      leaf[o + j - 1] = local;
    }
  }
}

/** The leaf's prefix sums of its segments' lengths, after their data, and its bucket index. */
function finishLeaf(leaf: Leaf, stride: number, n: number): void {
  const { data, cells, m } = leaf;
  const at = m * stride;
  let sum = 0;
  for (let i = 0; i < m; i++) {
    sum += data[i * stride + n - 1]!;
    data[at + i] = sum;
  }
  // Bucket b: the row holding arc length b/nb·total, i.e. the first whose end lies past it (rows of no length
  // stepped over). Rows are walked once, in order.
  const nb = cells.length;
  leaf.scale = sum > 0 ? nb / sum : 0;
  let seg = 0, row = 0, base = 0;
  for (let b = 0; b < nb; b++) {
    const x = (b / nb) * sum;
    while (!(base + data[seg * stride + row]! > x) && (seg < m - 1 || row < n - 1)) {
      if (++row === n) {
        row = 0;
        base = data[at + seg]!;
        seg++;
      }
    }
    cells[b] = seg * 65536 + row;
  }
}

/** The index of `curve`; `rootWidth`, the most children its root may have, is ROOT but in tests of deeper trees. */
export function buildIndex(fn: string, curve: Curve, method: Method, n: number, rootWidth = ROOT): PathIndex {
  const count = curve.segmentCount;
  const dim = curve.dimension;
  const cubic = curve instanceof CubicCurve ? curve : null;
  const lengths = method === 'exact' ? integratorFor(curve, fn) : null;
  const stride = strideOf(method, n, dim);
  const fill = fillerOf(fn, method, curve, cubic, n, lengths);
  // Every leaf in one ArrayBuffer (a region of the shared slab for a small index): one allocation at most.
  const LEAF = leafSize(stride);
  const full = leafDoubles(LEAF, n, stride);
  const leaves = Math.ceil(count / LEAF);
  const buffer = region(((leaves - 1) * full + leafDoubles(count - (leaves - 1) * LEAF, n, stride)) * 8);
  const at = slabOffset;
  let level: Node[] = [];
  for (let first = 0; first < count; first += LEAF) {
    const m = Math.min(LEAF, count - first);
    const leaf = makeLeaf(buffer, at + (first / LEAF) * full * 8, m, n, stride);
    for (let i = 0; i < m; i++) fill(leaf.data, i * stride, first + i);
    finishLeaf(leaf, stride, n);
    level.push(leaf);
  }
  let depth = 0;
  while (level.length > rootWidth) {
    const up: Node[] = [];
    for (let i = 0; i < level.length; i += FAN) up.push(branchOver(level.slice(i, i + FAN)));
    level = up;
    depth++;
  }
  if (level.length > 1) {
    level = [branchOver(level)];
    depth++;
  }
  const root = level[0]!;
  return { method, curve, cubic, n, count, dim, stride, leaf: LEAF, spans: spansOf(LEAF), depth, root, total: totalOf(root), lengths };
}

/**
 * The index for `curve`, whose segments first … last (wrapping round when first > last) changed and whose
 * others are those of `ix.curve`: only the leaves holding changed segments, and their branches, are new.
 */
export function updateIndex(fn: string, ix: PathIndex, curve: Curve, first: number, last: number): PathIndex {
  const cubic = curve instanceof CubicCurve ? curve : null;
  const lengths = ix.method === 'exact' ? integratorFor(curve, fn) : null;
  const fill = fillerOf(fn, ix.method, curve, cubic, ix.n, lengths);
  const { count, stride, n, spans } = ix;
  // The changed segments as one or two inclusive ranges.
  const ranges = first <= last ? [first, last] : [0, last, first, count - 1];
  // A node (at `level`, its first segment `start`) that holds changed segments: its copy with them renewed.
  const renew = (node: Node, level: number, start: number): Node => {
    if (node instanceof Leaf) {
      const m = node.m;
      const buffer = region(leafDoubles(m, n, stride) * 8);
      const leaf = makeLeaf(buffer, slabOffset, m, n, stride);
      leaf.data.set(node.data);
      for (let r = 0; r < ranges.length; r += 2) {
        const a = Math.max(ranges[r]!, start), b = Math.min(ranges[r + 1]!, start + m - 1);
        for (let k = a; k <= b; k++) fill(leaf.data, (k - start) * stride, k);
      }
      finishLeaf(leaf, stride, n);
      return leaf;
    }
    const span = spans[level]!;
    const kids = node.kids.slice();
    const totals = node.totals;
    let from = kids.length;
    const changed: number[] = [];
    for (let r = 0; r < ranges.length; r += 2) {
      if (ranges[r + 1]! < start) continue;
      const a = Math.max(0, Math.floor((ranges[r]! - start) / span));
      const b = Math.min(kids.length - 1, Math.floor((ranges[r + 1]! - start) / span));
      for (let i = a; i <= b; i++) {
        kids[i] = renew(kids[i]!, level - 1, start + i * span);
        changed.push(i);
        if (i < from) from = i;
      }
    }
    return branch(kids, totals, changed, node.prefix, from);
  };
  const root = renew(ix.root, ix.depth, 0);
  return { ...ix, curve, cubic, root, total: totalOf(root), lengths };
}

/**
 * Where the last locate() landed: segment k, row j (0 … n − 1) of it, the arc length past the row's start
 * (target) and the row's own length (span), the leaf's data and the segment's offset in it. One object of
 * registers, not a result per call, so that a query allocates nothing; tAt leaves its segment in
 * HIT.segment for its caller.
 */
export const HIT = { segment: 0, row: 0, target: 0, span: 0, data: new Float64Array(0) as Float64Array, offset: 0 };

/**
 * First i with prefix[i] > x; past the end, the last child with a length of its own (x is then its end).
 * The bucket of x gives the first child that can hold it, usually the one; the step back guards against the
 * bucket's rounding.
 */
function childAt(b: Branch, x: number): number {
  const { prefix, cells } = b;
  const length = prefix.length;
  let i = length - 1;
  if (!(prefix[i]! > x)) {
    while (i > 0 && !(prefix[i]! > prefix[i - 1]!)) i--;
    return i;
  }
  let c = (x * b.scale) | 0;
  if (c >= length) c = length - 1;
  i = cells[c]!;
  while (i > 0 && prefix[i - 1]! > x) i--;
  while (!(prefix[i]! > x)) i++;
  return i;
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
    const i = childAt(b, x);
    if (i > 0) x -= b.prefix[i - 1]!;
    first += i * ix.spans[level]!;
    node = b.kids[i]!;
  }
  const { data, cells, m, scale } = node as Leaf;
  const { stride, n } = ix;
  const at = m * stride;
  let seg: number, row: number, base: number;
  if (x < data[at + m - 1]!) {
    let b = (x * scale) | 0;
    if (b >= cells.length) b = cells.length - 1;
    const cell = cells[b]!;
    seg = cell >>> 16;
    row = cell & 0xffff;
    base = seg > 0 ? data[at + seg - 1]! : 0;
    while (!(base + data[seg * stride + row]! > x)) {
      if (++row === n) {
        row = 0;
        base = data[at + seg]!;
        seg++;
      }
    }
  } else {
    // At or past the leaf's end (by rounding): the last row with a length of its own, at its end.
    seg = m - 1;
    while (seg > 0 && !(data[at + seg]! > data[at + seg - 1]!)) seg--;
    base = seg > 0 ? data[at + seg - 1]! : 0;
    row = n - 1;
    while (row > 0 && !(data[seg * stride + row]! > data[seg * stride + row - 1]!)) row--;
  }
  const o = seg * stride;
  const a = row > 0 ? data[o + row - 1]! : 0;
  HIT.segment = first + seg;
  HIT.row = row;
  HIT.target = x - base - a;
  HIT.span = data[o + row]! - a;
  HIT.data = data;
  HIT.offset = o;
}

/**
 * Segment and t at normalized arc length s ∈ [0, 1] (already checked and clamped): Method 2's t′ (the lerp of
 * the row's t) for 'lerp' and 'spline', Newton's for 'exact'. The segment is left in HIT.segment.
 */
export function tAt(ix: PathIndex, s: number): number {
  const n = ix.n;
  if (s <= 0) {
    HIT.segment = 0;
    return 0;
  }
  if (s >= 1) {
    HIT.segment = ix.count - 1;
    return 1;
  }
  if (!(ix.total > 0)) {
    // No length to share out: s by parameter, (segment + t) / segments.
    const x = s * ix.count;
    const segment = Math.min(ix.count - 1, x | 0);
    HIT.segment = segment;
    return x - segment;
  }
  locate(ix, s);
  const j = HIT.row;
  const ta = j / n, tb = j + 1 === n ? 1 : (j + 1) / n;
  if (ix.lengths) {
    const smooth = ((HIT.data[HIT.offset + n + ((j / FLAG_BITS) | 0)]! >>> (j % FLAG_BITS)) & 1) === 1;
    return solveRow(ix.lengths, HIT.segment, ta, tb, HIT.span, HIT.target, smooth);
  }
  return ta + fraction(HIT.target, HIT.span) * (tb - ta);
}

/** (x − a) / span clamped to [0, 1]; 0 across a row of no length. */
function fraction(target: number, span: number): number {
  if (!(span > 0)) return 0;
  const f = target / span;
  return f < 0 ? 0 : f > 1 ? 1 : f;
}

/** Method 1: the point at s, lerped between the two samples of its row (for a 'lerp' index). */
export function lerpAt(ix: PathIndex, s: number, o: MutablePoint): MutablePoint {
  const { n, dim } = ix;
  if (s >= 1) {
    const leaf = leafOf(ix, ix.count - 1);
    lerpRows(leaf.data, ((ix.count - 1) % ix.leaf) * ix.stride + n + n * dim, dim, 0, o);
    return o;
  }
  if (s <= 0 || !(ix.total > 0)) {
    // The start; and every sample of a path of no length is that same point.
    lerpRows(leafOf(ix, 0).data, n, dim, 0, o);
    return o;
  }
  locate(ix, s);
  lerpRows(HIT.data, HIT.offset + n + HIT.row * dim, dim, fraction(HIT.target, HIT.span), o);
  return o;
}

/**
 * The leaf holding segment k, descending by index; the arc length from the curve's start to the start of
 * segment k (the prefixes to its left, top down) is left in BASE[0].
 */
const BASE = [0];
function leafOf(ix: PathIndex, k: number): Leaf {
  let node = ix.root;
  let rest = k;
  let base = 0;
  for (let level = ix.depth; level > 0; level--) {
    const i = (rest / ix.spans[level]!) | 0;
    rest -= i * ix.spans[level]!;
    const b = node as Branch;
    if (i > 0) base += b.prefix[i - 1]!;
    node = b.kids[i]!;
  }
  const leaf = node as Leaf;
  BASE[0] = rest > 0 ? base + leaf.data[leaf.m * ix.stride + rest - 1]! : base;
  return leaf;
}

/** Normalized arc length at (segment, t ∈ [0, 1]), the inverse of tAt. */
export function sOf(ix: PathIndex, segment: number, t: number): number {
  const n = ix.n;
  if (!(ix.total > 0)) {
    const a = segment / ix.count, b = (segment + 1) / ix.count;
    return a + (b - a) * t;
  }
  const j = Math.min(n - 1, (t * n) | 0);
  const data = leafOf(ix, segment).data;
  const o = (segment % ix.leaf) * ix.stride;
  const la = j > 0 ? data[o + j - 1]! : 0;
  return Math.min(1, (BASE[0]! + la + within(ix, data, o, segment, j, t)) / ix.total);
}

/** Arc length from row j's start to t (inside row j) of a segment whose leaf data start at o. */
function within(ix: PathIndex, data: Float64Array, o: number, segment: number, j: number, t: number): number {
  const n = ix.n;
  const la = j > 0 ? data[o + j - 1]! : 0;
  const span = data[o + j]! - la;
  const ta = j / n, tb = j + 1 === n ? 1 : (j + 1) / n;
  const L = ix.lengths;
  if (!L) return span * ((t - ta) / (tb - ta));
  // A smooth row (as in solveRow): the 7-point rule from the nearer end, without the turning points.
  if (((data[o + n + ((j / FLAG_BITS) | 0)]! >>> (j % FLAG_BITS)) & 1) === 1) return t - ta <= tb - t ? L.gauss7(segment, ta, t) : span - L.gauss7(segment, t, tb);
  return L.length(segment, ta, t, span * L.tolerance);
}

/** segmentCount + 1 values: sOf at each segment's start (the same sums, in the same order), and 1. */
export function segmentStartsOf(ix: PathIndex): Float64Array {
  const out = segmentBasesOf(ix);
  const total = ix.total;
  for (let k = 0; k < ix.count; k++) out[k] = total > 0 ? out[k]! / total : k / ix.count;
  out[ix.count] = 1;
  return out;
}

/** segmentCount + 1 values: the arc length (curve units) at each segment's start, the sums sOf makes, and the total. */
export function segmentBasesOf(ix: PathIndex): Float64Array {
  const out = new Float64Array(ix.count + 1);
  const { stride } = ix;
  const walk = (node: Node, level: number, start: number, base: number): void => {
    if (node instanceof Leaf) {
      const at = node.m * stride;
      for (let i = 0; i < node.m; i++) out[start + i] = i > 0 ? base + node.data[at + i - 1]! : base;
      return;
    }
    const span = ix.spans[level]!;
    node.kids.forEach((kid, i) => walk(kid, level - 1, start + i * span, i > 0 ? base + node.prefix[i - 1]! : base));
  };
  walk(ix.root, ix.depth, 0, 0);
  out[ix.count] = ix.total;
  return out;
}

/**
 * Arc length (curve units) from segment `segment`'s start to t ∈ [0, 1], as sOf measures it: a function of
 * the segment alone (its coefficients and the samples per segment), the same in every path that holds it.
 */
export function localOf(ix: PathIndex, segment: number, t: number): number {
  const n = ix.n;
  const j = Math.min(n - 1, (t * n) | 0);
  const data = leafOf(ix, segment).data;
  const o = (segment % ix.leaf) * ix.stride;
  // (the whole segment: its last row's end, as stored)
  if (t >= 1) return data[o + n - 1]!;
  return (j > 0 ? data[o + j - 1]! : 0) + within(ix, data, o, segment, j, t);
}

/**
 * The lecture's table of this path, with segment ends, as buildSampleTable would make it from the same
 * curve and settings (the same lengths, summed in the same order): a new table at every call.
 */
export function tableOf(ix: PathIndex): SampleTable {
  const { n, dim, count, stride, curve } = ix;
  const per = n + 1;
  const table = emptyTable(count * per, dim, count, n, true, ix.method === 'exact' ? 'exact' : 'chords');
  const { segment: seg, t: ts, arcLength: arc, samples } = table;
  const point = new Array<number>(dim).fill(0);
  let base = 0;
  let k = 0;
  const walk = (node: Node): void => {
    if (!(node instanceof Leaf)) {
      for (const kid of node.kids) walk(kid);
      return;
    }
    const data = node.data;
    for (let i = 0; i < node.m; i++, k++) {
      const o = i * stride;
      for (let j = 0; j <= n; j++) {
        const r = k * per + j;
        const t = j === n ? 1 : j / n;
        seg[r] = k;
        ts[r] = t;
        arc[r] = (table.local[r] = j > 0 ? data[o + j - 1]! : 0) + base;
        if (ix.method === 'lerp') for (let d = 0; d < dim; d++) samples[r * dim + d] = data[o + n + j * dim + d]!;
        else {
          curve.point(k, t, point);
          for (let d = 0; d < dim; d++) samples[r * dim + d] = point[d]!;
        }
      }
      base = arc[k * per + n]!;
    }
  };
  walk(ix.root);
  return finishTable(table);
}

/** Payload bytes of the index (leaves' data and buckets, and the branches' prefix sums), for the benchmark. */
export function indexBytes(ix: PathIndex): number {
  const walk = (node: Node): number => (node instanceof Leaf ? node.data.byteLength + node.cells.byteLength
    : node.prefix.byteLength + node.totals.byteLength + node.cells.byteLength + node.kids.reduce((sum, kid) => sum + walk(kid), 0));
  return walk(ix.root);
}

/**
 * The exact method's t in row [ta, tb] of segment k (length span) where the arc length past ta is target:
 * f(t) = L(ta → t) − target = 0, whose derivative is the speed v = |C'(t)|.
 *
 * The first guess is the quintic Hermite inverse of the row: t(ℓ) with the row's ends, slopes 1/v and
 * curvatures −v'/v³ at both ends (firstGuess), usually within 1e-9 of the row. f there comes from the 7-point
 * Gauss rule from the nearer end of the row in a smooth row (its one Kronrod panel agreed with its own Gauss
 * rule to SMOOTH at build time, and no turning point of the speed lies inside), else from the adaptive rule
 * split at the turning points. Then Halley steps (Newton bent by the speed's slope), kept inside the row by
 * bisection (Eberly, "Moving Along a Curve with Specified Speed", 2008). A Halley step δ is the answer when it
 * is a small correction of Newton's (|f·v'| ≤ v²/10) and the Taylor remainder it leaves, at most
 * (v'²/(2v) + |v''|/3)·|δ|³, is a quarter of the tolerance; typically the first one is: 10 square roots.
 * Otherwise f at the new point is integrated from the last (five-point Gauss on short steps) and the next step
 * taken, until |f| is within the tolerance.
 */
function solveRow(lengths: Integrator, k: number, ta: number, tb: number, span: number, target: number, smooth: boolean): number {
  if (!(span > 0) || target <= 0) return ta;
  if (target >= span) return tb;
  const tol = span * lengths.tolerance;
  let x = firstGuess(lengths, k, ta, tb, span, target);
  let g = !smooth ? lengths.length(k, ta, x, 0.1 * tol)
    : x - ta <= tb - x ? lengths.gauss7(k, ta, x) : span - lengths.gauss7(k, x, tb);
  let lo = ta, hi = tb;
  for (let iter = 0; iter < 60; iter++) {
    const f = g - target;
    if (Math.abs(f) <= tol) break;
    if (f > 0) hi = x; else lo = x;
    const v = lengths.speedBends(k, x);
    const b1 = lengths.bend1, b2 = lengths.bend2;
    let next = NaN;
    if (v > 0) {
      // Halley: f' = v, f'' = v' = b1·v, so the bent denominator is v − f·v'/(2v) = v − f·b1/2.
      const bend = 0.5 * f * b1;
      const halley = Math.abs(bend) <= 0.1 * v;
      const step = -f / (halley ? v - bend : v);
      next = x + step;
      const a = Math.abs(step);
      if (halley && next > lo && next < hi && v * (0.5 * b1 * b1 + Math.abs(b2) / 3) * a * a * a <= 0.25 * tol) return next;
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
 * Where row [ta, tb] (arc length span) reaches arc length `target`: the quintic Hermite t(ℓ) on [0, span]
 * with t(0) = ta, t(span) = tb, t' = 1/v and t'' = −v'/v³ at both ends (the derivatives of the inverse of
 * L(t), whose derivatives are v and v'). In the unit square its end slopes are m = span/(h·v) and its end
 * curvatures q = −m²·h·(v'/v). Where a speed at an end is near zero (m > 3) or the quintic leaves the row,
 * the cubic Hermite of the slopes alone or, failing that, the lerp, as the lecture's Method 2 would guess.
 */
function firstGuess(lengths: Integrator, k: number, ta: number, tb: number, span: number, target: number): number {
  const h = tb - ta;
  const u = target / span;
  const va = lengths.speedBend(k, ta), ba = lengths.bend1;
  const vb = lengths.speedBend(k, tb), bb = lengths.bend1;
  const m0 = span / (va * h);
  const m1 = span / (vb * h);
  if (!(m0 <= 3 && m1 <= 3)) return ta + h * u;
  const q0 = -m0 * m0 * h * ba, q1 = -m1 * m1 * h * bb;
  const u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  // Quintic Hermite basis: values 0 and 1, slopes m0 and m1, second derivatives q0 and q1.
  const tau = (10 * u3 - 15 * u4 + 6 * u5)
    + m0 * (u - 6 * u3 + 8 * u4 - 3 * u5)
    + q0 * 0.5 * (u2 - 3 * u3 + 3 * u4 - u5)
    + m1 * (-4 * u3 + 7 * u4 - 3 * u5)
    + q1 * 0.5 * (u3 - 2 * u4 + u5);
  if (tau > 0 && tau < 1) return ta + h * tau;
  return ta + h * (u + u * (1 - u) * ((m0 - 1) * (1 - u) - (m1 - 1) * u));
}
