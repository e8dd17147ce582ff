/**
 * The point of a path nearest to a given point q: the global minimum of |C(t) − q| over every segment, by
 * branch and bound.
 *
 * Pieces. Each segment is cut into 16 pieces [t0, t1] of equal h = t1 − t0 (a straight one is one piece).
 * Reparameterized to τ ∈ [0, 1], a piece of a cubic C(t) = a + b·t + c·t² + d·t³ is
 *   P(τ) = A + B·τ + C·τ² + D·τ³,  A = C(t0), B = h·C′(t0), C = h²·(c + 3d·t0), D = h³·d,
 * and it lies in the convex hull of its Bézier control points b0 = A, b1 = A + B/3, b2 = A + (2B + C)/3,
 * b3 = A + B + C + D (Farin, Curves and Surfaces for CAGD, §4.3): so in their bounding box, and in the
 * capsule round the chord b0 b3 whose radius reaches b1 and b2.
 *
 * Search. A k-d tree of space (cut by the pieces' boxes) lists each piece in every leaf region its capsule
 * reaches, so leaves do not overlap: a query goes straight down to its own leaf first, stacking each side
 * it does not take with its distance from the cut, and only then looks at the stacked regions that are
 * within reach, nearest first. In a leaf the capsules within reach are taken nearest first, and each offers
 * the piece's point at q's projection on the chord, so the best distance tightens at once; a region or a
 * capsule farther than the best distance so far is never opened. A query on a large curve is mostly cache
 * misses, so what it reads is laid out to be read together: 16 bytes a node on the way down, and one record
 * a piece (capsule first, then the coefficients), numbered in the order the leaves list them.
 *
 * Refinement. On an opened piece the minima of |P(τ) − q|² are where the quintic
 *   f(τ) = (P − q)·P′ = f0 + f1·τ + … + f5·τ⁵,  with E = A − q:
 *   f0 = E·B, f1 = 2E·C + B·B, f2 = 3(E·D + B·C), f3 = 4B·D + 2C·C, f4 = 5C·D, f5 = 3D·D
 * turns from negative to positive. Its roots are isolated in the Bernstein basis, whose coefficients have
 * at least as many sign changes as there are roots and the same parity (one change: exactly one root;
 * more: split by de Casteljau) — Schneider, "Solving the Nearest-Point-on-Curve Problem", Graphics Gems
 * (1990) — and each is found by Newton's method safeguarded by bisection. A piece's ends are candidates too.
 *
 * Curves that are not cubic chains (graph, your own) are searched through cubic Hermite stand-ins matching
 * C and C′ at each piece's ends, their bounds widened by twice the gap measured at a quarter, a half and
 * three quarters of the piece, and each candidate is polished by Newton's method on the curve itself: exact
 * for curves that are smooth on the scale of a piece, but not certified.
 *
 * Everything runs in coordinates divided by a power of two at or above the curve's largest coordinate, so
 * no square overflows or underflows. Ties (distances equal to within 16 ulps of the coordinates) go to the
 * smaller s. A curve's pieces and tree are built at its first query and kept, in a WeakMap, while the curve
 * lives (curves are values: a moved keyframe makes a new curve).
 */
import type { ArcLengthPath } from '../arclength/path.js';
import { checkCurve } from '../arclength/sampleTable.js';
import { CubicCurve } from '../curves/cubicCurve.js';
import type { Curve, PointLike } from '../types.js';
import { MAX_COORDINATE, checkBetween, checkFinite, checkList, typeError } from '../validate.js';
import { secondDerivative } from './curvature.js';

export interface ClosestPoint {
  /** Normalized arc length of the nearest point (path.sAt(segment, t)). */
  s: number;
  segment: number;
  t: number;
  /** The nearest point itself, curve.point(segment, t). */
  point: number[];
  /** Its distance from the query point. */
  distance: number;
}

/** Pieces per segment (one for a straight one). */
const PIECES = 16;
/** A leaf lists at most LEAF pieces, unless halving its region leaves a side with more than SEPARATES of them. */
const LEAF = 12;
const SEPARATES = 0.85;
/** Halvings of a piece before a cluster of roots of f is taken as one. */
const DEPTH = 40;

interface Index {
  readonly curve: Curve;
  readonly dim: number;
  readonly cubic: boolean;
  /** 1 / the power of two all coordinates are divided by; the largest |coordinate| of any box, scaled. */
  readonly inv: number;
  readonly reach: number;
  /**
   * Per piece, in one run of 5·dim + 4 numbers (what the search reads of a piece, together): first what its
   * capsule is measured with, A and the chord B + C + D (2·dim), the radius (measured round that chord), then
   * its segment and parameter range [t0, t1], then B, C, D (3·dim) for its points.
   */
  readonly rec: Float64Array;
  /**
   * Per node, 16 bytes (small, so that the way down stays in the cache): as a float64 its cut, or a leaf's
   * end b; as 32-bit integers (at 4i + 2 and 4i + 3) its split axis (−1 for a leaf), and its children a and
   * a + 1, or a leaf's refs[a, b). Its region (2·dim, shrunk to what it lists) is in `regions`.
   */
  readonly tree: Int32Array;
  readonly cuts: Float64Array;
  readonly regions: Float64Array;
  readonly refs: Int32Array;
  /** Per piece, the query that last looked at it (a piece is listed in several leaves). */
  readonly seen: Int32Array;
  query: number;
  /** The search's stack (the tree is a few dozen levels deep at most: two entries a level), and state. */
  readonly stack: Int32Array;
  readonly bounds: Float64Array;
  readonly st: Search;
}

interface Search {
  q: Float64Array;
  /** The tie, the least squared distance found and the bound (√least + tie)² beyond which anything is pruned. */
  tie: number;
  least: number;
  bound: number;
  /** The chosen candidate (squared distance, segment, t): the earliest within the tie of the least. */
  d: number;
  segment: number;
  t: number;
  /** q's projection on the chord of the piece being opened: Newton's first guess. */
  u: number;
  /** The quintic's power coefficients and Bernstein coefficients, for the piece being opened. */
  f: Float64Array;
  beta: number[];
  /** Pieces to open: lower bound, piece, u, for each (it grows to the most a query needed, and stays); a leaf's pieces by box distance. */
  open: number[];
  near: Float64Array;
}

function newSearch(dim: number, leaf: number): Search {
  return { q: new Float64Array(dim), tie: 0, least: 0, bound: 0, d: 0, segment: -1, t: 0, u: 0, f: new Float64Array(6), beta: [0, 0, 0, 0, 0, 0], open: [], near: new Float64Array(3 * leaf) };
}

const indexes = new WeakMap<Curve, Index>();

export function closestPoint(path: ArcLengthPath, point: PointLike): ClosestPoint {
  const fn = 'closestPoint';
  if (!path || typeof path !== 'object' || typeof path.sAt !== 'function') {
    typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  const curve = path.curve;
  checkCurve(fn, curve);
  const dim = curve.dimension;
  const list = point as ArrayLike<unknown>;
  if (!list || typeof list !== 'object' || typeof list.length !== 'number') checkList(fn, 'point', point, `an array of ${dim} numbers`);
  if (list.length !== dim) throw new RangeError(`${fn}: point has ${list.length} coordinates, expected ${dim} like the curve`);
  for (let k = 0; k < dim; k++) {
    const v = list[k];
    if (!(typeof v === 'number' && Math.abs(v) <= MAX_COORDINATE)) {
      checkBetween(fn, `point[${k}]`, checkFinite(fn, `point[${k}]`, v), -MAX_COORDINATE, MAX_COORDINATE);
    }
  }
  let index = indexes.get(curve);
  if (!index) indexes.set(curve, (index = build(curve)));
  // One search state per index, reused (a stand-in's curve runs your code, which might query again: a new one).
  const st = index.cubic ? index.st : newSearch(dim, index.st.near.length / 3), q = st.q;
  let reach = index.reach;
  for (let k = 0; k < dim; k++) {
    const v = (list[k] as number) * index.inv;
    reach = Math.max(reach, Math.abs(v));
    // So far from a curve this small that all of it ties: clamped so that squares stay finite.
    q[k] = Math.min(2 ** 500, Math.max(-(2 ** 500), v));
  }
  st.tie = 16 * Number.EPSILON * reach;
  st.least = st.bound = st.d = Infinity;
  st.segment = -1;
  search(index, st);
  const { segment, t } = st;
  // Only a custom curve whose points are not finite numbers leaves no candidate.
  if (segment < 0) throw new RangeError(`${fn}: the curve gave no finite point to measure (its point() returned NaN or ±Infinity)`);
  const at = curve.point(segment, t);
  let largest = 0, sum = 0;
  for (let k = 0; k < dim; k++) largest = Math.max(largest, Math.abs(at[k]! - (list[k] as number)));
  // |at − q| scaled by its largest coordinate, so that no square under- or overflows
  for (let k = 0; k < dim && largest > 0; k++) sum += ((at[k]! - (list[k] as number)) / largest) ** 2;
  return { s: path.sAt(segment, t), segment, t, point: at, distance: largest * Math.sqrt(sum) };
}

// ——— pieces and the tree ———

function build(curve: Curve): Index {
  const dim = curve.dimension, box2 = 2 * dim, capN = dim + 2;
  const cubic = curve instanceof CubicCurve ? curve : null;
  const one = new Float64Array(4 * dim + 2);
  const counts = Array.from({ length: curve.segmentCount }, (_, k) => {
    if (!cubic) return PIECES;
    piece(curve, cubic, k, 0, 1, one, 0);
    return capsule(one, 0, dim, one, 4 * dim) <= 1e-12 * Math.sqrt(one[4 * dim]!) ? 1 : PIECES;
  });
  const n = counts.reduce((x, y) => x + y, 0);
  const seg = new Int32Array(n), t0 = new Float64Array(n), t1 = new Float64Array(n);
  const coef = new Float64Array(n * 4 * dim), box = new Float64Array(n * box2), cap = new Float64Array(n * capN);
  const scratch = new Float64Array(2);
  let largest = 0;
  for (let k = 0, i = 0; k < curve.segmentCount; k++) {
    const m = counts[k]!;
    for (let j = 0; j < m; j++, i++) {
      seg[i] = k;
      t0[i] = j / m;
      t1[i] = j === m - 1 ? 1 : (j + 1) / m;
      const c = i * 4 * dim, slack = piece(curve, cubic, k, t0[i]!, t1[i]!, coef, c);
      for (let d = 0; d < dim; d++) {
        const A = coef[c + d]!, B = coef[c + dim + d]!, C = coef[c + 2 * dim + d]!, D = coef[c + 3 * dim + d]!;
        const b1 = A + B / 3, b2 = A + (2 * B + C) / 3, b3 = A + B + C + D;
        box[i * box2 + d] = Math.min(A, b1, b2, b3) - slack;
        box[i * box2 + dim + d] = Math.max(A, b1, b2, b3) + slack;
        largest = Math.max(largest, Math.abs(box[i * box2 + d]!), Math.abs(box[i * box2 + dim + d]!));
        cap[i * capN + d] = b3 - A;
      }
      cap[i * capN + dim + 1] = capsule(coef, c, dim, scratch, 0) + slack;
    }
  }
  // Divided by a power of two at or above the largest coordinate (no lower than 2⁻¹⁰⁰⁰, whose inverse is
  // finite): exact, and every square stays in range.
  const scale = largest > 0 ? 2 ** Math.max(-1000, Math.ceil(Math.log2(largest))) : 1, inv = 1 / scale;
  for (let j = 0; j < coef.length; j++) coef[j]! *= inv;
  for (let j = 0; j < box.length; j++) box[j]! *= inv;
  for (let i = 0; i < n; i++) {
    for (let d = 0; d < dim; d++) cap[i * capN + d]! *= inv;
    cap[i * capN + dim + 1]! *= inv;
  }

  // The k-d tree (see the header), breadth first. A piece straddling a cut is listed on a side when its
  // capsule reaches it: the chord clipped to that side widened by the radius (a test that may say yes
  // wrongly, which costs a look, never no wrongly).
  const reaches = (p: number, region: Float64Array): boolean => {
    const c = p * 4 * dim, h = p * capN, r = cap[h + dim + 1]!;
    let lo = 0, hi = 1;
    for (let d = 0; d < dim && lo <= hi; d++) {
      const from = coef[c + d]!, v = cap[h + d]!, min = region[d]! - r, max = region[dim + d]! + r;
      if (v === 0) {
        if (from < min || from > max) return false;
      } else {
        const x = (min - from) / v, y = (max - from) / v;
        lo = Math.max(lo, Math.min(x, y));
        hi = Math.min(hi, Math.max(x, y));
      }
    }
    return lo <= hi;
  };
  const regions: Float64Array[] = [], axis: number[] = [], split: number[] = [], a: number[] = [], b: number[] = [], refs: number[] = [];
  const queue: [number, number[], Float64Array, number][] = [];
  let depth = 0;
  const add = (list: number[], region: Float64Array, level: number): number => {
    depth = Math.max(depth, level);
    // The region, shrunk to the boxes it lists.
    for (let d = 0; d < dim; d++) {
      let lo = Infinity, hi = -Infinity;
      for (let j = 0; j < list.length; j++) {
        const o = list[j]! * box2;
        if (box[o + d]! < lo) lo = box[o + d]!;
        if (box[o + dim + d]! > hi) hi = box[o + dim + d]!;
      }
      region[d] = Math.max(region[d]!, lo);
      region[dim + d] = Math.min(region[dim + d]!, hi);
    }
    axis.push(-1); split.push(0); a.push(0); b.push(0); regions.push(region);
    queue.push([axis.length - 1, list, region, level]);
    return axis.length - 1;
  };
  add(Array.from({ length: n }, (_, i) => i), new Float64Array(box2).map((_, j) => (j < dim ? -Infinity : Infinity)), 0);
  let listed = n, widest = 0;
  const order: number[] = [];
  for (let head = 0; head < queue.length; head++) {
    const [node, list, region, level] = queue[head]!;
    queue[head] = undefined as never;
    // Halve across the longest axis that separates: line-like pieces crossing a region drop to about 3/4
    // per halving, while capsules covering all of it do not drop, and copying them on would be waste.
    // (the axes longest first, ties to the lower axis: an insertion sort into `order`)
    for (let d = 0, i = 0; d < dim && list.length > LEAF; d++, i = d) {
      const w = region[dim + d]! - region[d]!;
      for (; i > 0 && region[dim + order[i - 1]!]! - region[order[i - 1]!]! < w; i--) order[i] = order[i - 1]!;
      order[i] = d;
    }
    for (let i = 0; i < dim && list.length > LEAF && listed <= 32 * n && axis[node]! < 0; i++) {
      const d = order[i]!, at = 0.5 * (region[d]! + region[dim + d]!);
      if (!(at > region[d]! && at < region[dim + d]!)) continue;
      const lower = region.slice(), upper = region.slice();
      lower[dim + d] = upper[d] = at;
      const below: number[] = [], above: number[] = [];
      for (let j = 0; j < list.length; j++) {
        const p = list[j]!, lo = box[p * box2 + d]!, hi = box[p * box2 + dim + d]!;
        if (hi < at) below.push(p);
        else if (lo > at) above.push(p);
        else {
          if (reaches(p, lower)) below.push(p);
          if (reaches(p, upper)) above.push(p);
        }
      }
      if (Math.max(below.length, above.length) > SEPARATES * list.length) continue;
      listed += below.length + above.length - list.length;
      axis[node] = d;
      split[node] = at;
      a[node] = add(below, lower, level + 1);
      b[node] = add(above, upper, level + 1);
    }
    if (axis[node]! < 0) {
      widest = Math.max(widest, list.length);
      a[node] = refs.length;
      for (let j = 0; j < list.length; j++) refs.push(list[j]!);
      b[node] = refs.length;
    }
  }
  // Pieces renumbered in the order the leaves list them, so that a leaf's pieces lie together in memory.
  const id = new Int32Array(n).fill(-1);
  let next = 0;
  for (const p of refs) if (id[p]! < 0) id[p] = next++;
  for (let p = 0; p < n; p++) if (id[p]! < 0) id[p] = next++;
  for (let j = 0; j < refs.length; j++) refs[j] = id[refs[j]!]!;
  const W = 5 * dim + 4, rec = new Float64Array(n * W);
  for (let p = 0; p < n; p++) {
    const o = id[p]! * W, c = p * 4 * dim;
    for (let k = 0; k < dim; k++) {
      const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!, D = coef[c + 3 * dim + k]!;
      rec[o + k] = coef[c + k]!;
      rec[o + dim + k] = B + C + D;
      rec[o + 2 * dim + 4 + k] = B;
      rec[o + 3 * dim + 4 + k] = C;
      rec[o + 4 * dim + 4 + k] = D;
    }
    rec[o + 2 * dim] = cap[p * capN + dim + 1]!;
    rec[o + 2 * dim + 1] = seg[p]!;
    rec[o + 2 * dim + 2] = t0[p]!;
    rec[o + 2 * dim + 3] = t1[p]!;
  }
  const tree = new Int32Array(4 * axis.length), cuts = new Float64Array(tree.buffer), nodes = new Float64Array(axis.length * box2);
  for (let i = 0; i < axis.length; i++) {
    nodes.set(regions[i]!, i * box2);
    cuts[2 * i] = axis[i]! < 0 ? b[i]! : split[i]!;
    tree[4 * i + 2] = axis[i]!;
    tree[4 * i + 3] = a[i]!;
  }
  return {
    curve, dim, cubic: !!cubic, inv, reach: largest * inv, rec, tree, cuts, regions: nodes,
    refs: Int32Array.from(refs), seen: new Int32Array(n), query: 0,
    stack: new Int32Array(2 * depth + 4), bounds: new Float64Array(2 * depth + 4), st: newSearch(dim, widest),
  };
}

/**
 * A, B, C, D of the piece [t0, t1] of a segment (see the header), into out at o: from a cubic's own
 * coefficients, or for any other curve its cubic Hermite stand-in. Returns the stand-in's slack (twice its
 * largest gap from the curve at τ = ¼, ½, ¾), 0 for a cubic.
 */
function piece(curve: Curve, cubic: CubicCurve | null, segment: number, t0: number, t1: number, out: Float64Array, o: number): number {
  const dim = curve.dimension, h = t1 - t0;
  if (cubic) {
    const c = cubic.coefficients, base = segment * 4 * dim;
    for (let k = 0; k < dim; k++) {
      const a = c[base + k]!, b = c[base + dim + k]!, cc = c[base + 2 * dim + k]!, d = c[base + 3 * dim + k]!;
      out[o + k] = a + t0 * (b + t0 * (cc + t0 * d));
      out[o + dim + k] = h * (b + t0 * (2 * cc + 3 * t0 * d));
      out[o + 2 * dim + k] = h * h * (cc + 3 * d * t0);
      out[o + 3 * dim + k] = h * h * h * d;
    }
    return 0;
  }
  const p0 = curve.point(segment, t0), p1 = curve.point(segment, t1);
  const m0 = curve.derivative(segment, t0), m1 = curve.derivative(segment, t1);
  for (let k = 0; k < dim; k++) {
    const v0 = h * m0[k]!, v1 = h * m1[k]!;
    out[o + k] = p0[k]!;
    out[o + dim + k] = v0;
    out[o + 2 * dim + k] = 3 * (p1[k]! - p0[k]!) - 2 * v0 - v1;
    out[o + 3 * dim + k] = 2 * (p0[k]! - p1[k]!) + v0 + v1;
  }
  let gap = 0;
  for (const tau of [0.25, 0.5, 0.75]) {
    const p = curve.point(segment, t0 + tau * h);
    for (let k = 0; k < dim; k++) {
      gap = Math.max(gap, Math.abs(p[k]! - (out[o + k]! + tau * (out[o + dim + k]! + tau * (out[o + 2 * dim + k]! + tau * out[o + 3 * dim + k]!)))));
    }
  }
  return 2 * gap;
}

/**
 * The radius of the capsule round the chord b0 b3 of the piece at c that holds b1 and b2 (the farther of the
 * two from the chord, as a segment); |b3 − b0|² is left in out[o].
 */
function capsule(coef: Float64Array, c: number, dim: number, out: Float64Array, o: number): number {
  const v = (third: number, k: number) => {
    const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!;
    return third === 3 ? B + C + coef[c + 3 * dim + k]! : third === 1 ? B / 3 : (2 * B + C) / 3;
  };
  let chord2 = 0, r2 = 0;
  for (let k = 0; k < dim; k++) chord2 += v(3, k) ** 2;
  for (const third of [1, 2]) {
    let along = 0, d2 = 0;
    for (let k = 0; k < dim; k++) along += v(third, k) * v(3, k);
    const u = chord2 > 0 ? Math.min(1, Math.max(0, along / chord2)) : 0;
    for (let k = 0; k < dim; k++) d2 += (v(third, k) - u * v(3, k)) ** 2;
    r2 = Math.max(r2, d2);
  }
  out[o] = chord2;
  return Math.sqrt(r2);
}

// ——— the search ———

/** Squared distance from q to the box (min corner then max corner) at boxes[o]. */
function boxDistance(boxes: Float64Array, o: number, dim: number, q: Float64Array): number {
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    const v = q[k]!, lo = boxes[o + k]!, hi = boxes[o + dim + k]!;
    const e = v < lo ? lo - v : v > hi ? v - hi : 0;
    sum += e * e;
  }
  return sum;
}

/**
 * Straight down to q's own leaf first, each side not taken stacked with its distance from the cut (a lower
 * bound for all it holds), so that the best distance is small before any other region is measured; then
 * every stacked region within reach, nearest side first. In a leaf, every piece listed has its box, then its
 * capsule measured (which offers a point of the piece near q); the pieces still within reach are then opened,
 * nearest capsule first, while they stay within it.
 */
function search(index: Index, st: Search): void {
  const { dim, tree, cuts, regions } = index, q = st.q;
  const query = ++index.query;
  // (a stand-in's curve runs your code, which might query again: its own stack then)
  const stack = index.cubic ? index.stack : index.stack.slice(), bounds = index.cubic ? index.bounds : index.bounds.slice();
  let top = 0, node = 0, m = 0;
  for (let d = tree[2]!; d >= 0; d = tree[4 * node + 2]!) {
    const e = q[d]! - cuts[2 * node]!, kid = tree[4 * node + 3]!;
    stack[top] = e <= 0 ? kid + 1 : kid;
    bounds[top++] = e * e;
    node = e <= 0 ? kid : kid + 1;
  }
  m = leaf(index, st, node, query, m);
  while (top > 0) {
    node = stack[--top]!;
    if (bounds[top]! > st.bound) continue;
    const lb = boxDistance(regions, node * 2 * dim, dim, q);
    if (lb > st.bound) continue;
    const d = tree[4 * node + 2]!;
    if (d < 0) {
      m = leaf(index, st, node, query, m);
      continue;
    }
    // The far side first onto the stack, so that q's own is taken first.
    const e = q[d]! - cuts[2 * node]!, kid = tree[4 * node + 3]!;
    stack[top] = e <= 0 ? kid + 1 : kid;
    bounds[top++] = Math.max(lb, e * e);
    stack[top] = e <= 0 ? kid : kid + 1;
    bounds[top++] = lb;
  }
  // Nearest capsule first (an insertion sort of the triples: there are few).
  const open = st.open;
  for (let i = 3; i < m; i += 3) {
    for (let j = i; j > 0 && open[j - 3]! > open[j]!; j -= 3) {
      for (let k = 0; k < 3; k++) {
        const x = open[j + k]!;
        open[j + k] = open[j - 3 + k]!;
        open[j - 3 + k] = x;
      }
    }
  }
  for (let i = 0; i < m && open[i]! <= st.bound; i += 3) {
    st.u = open[i + 2]!;
    interior(index, st, open[i + 1]!);
  }
}

/** A leaf's pieces not seen yet in this query: measured, and those within reach added to st.open after its first m; returns its new length. */
function leaf(index: Index, st: Search, node: number, query: number, m: number): number {
  const { dim, rec, refs, seen, tree, cuts } = index, q = st.q, near = st.near, open = st.open, W = 5 * dim + 4;
  // The leaf's capsules within reach, nearest first (an insertion sort: there are at most LEAF or so), so
  // that the first point offered is near the best and the bound is tight for the rest. A capsule's bound is
  // (distance from q to its chord − its radius)², 0 inside; u is q's projection on the chord.
  let count = 0;
  for (let j = tree[4 * node + 3]!, r = cuts[2 * node]!; j < r; j++) {
    const p = refs[j]!;
    if (seen[p] === query) continue;
    seen[p] = query;
    const o = p * W;
    let along = 0, chord2 = 0, d2 = 0;
    for (let k = 0; k < dim; k++) {
      const v = rec[o + dim + k]!;
      along += (q[k]! - rec[o + k]!) * v;
      chord2 += v * v;
    }
    const u = chord2 > 0 ? Math.min(1, Math.max(0, along / chord2)) : 0;
    for (let k = 0; k < dim; k++) {
      const e = q[k]! - rec[o + k]! - u * rec[o + dim + k]!;
      d2 += e * e;
    }
    const gap = Math.sqrt(d2) - rec[o + 2 * dim]!, lb = gap > 0 ? gap * gap : 0;
    if (lb > st.bound) continue;
    let i = count;
    for (; i > 0 && near[i - 3]! > lb; i -= 3) {
      near[i] = near[i - 3]!;
      near[i + 1] = near[i - 2]!;
      near[i + 2] = near[i - 1]!;
    }
    near[i] = lb;
    near[i + 1] = p;
    near[i + 2] = u;
    count += 3;
  }
  // Each offers its point at u (which may tighten the bound, never below its own), and is to be opened.
  for (let i = 0; i < count && near[i]! <= st.bound; i += 3) {
    const p = near[i + 1]!, u = near[i + 2]!;
    candidate(index, st, p, u, false);
    open[m] = near[i]!;
    open[m + 1] = p;
    open[m + 2] = u;
    m += 3;
  }
  return m;
}

/** Records a candidate at squared distance d2: the earliest (smaller segment, then t) within the tie of the least. */
function offer(st: Search, d2: number, segment: number, t: number): void {
  if (d2 < st.least) {
    st.least = d2;
    st.bound = (Math.sqrt(d2) + st.tie) ** 2;
  }
  // (all squared: st.least, st.d and the bound)
  if (d2 <= st.bound && (st.segment < 0 || st.d > st.bound || segment < st.segment || (segment === st.segment && t < st.t))) {
    st.d = d2;
    st.segment = segment;
    st.t = t;
  }
}

/** The segment's t at τ of a piece (its ends exactly). */
function tAt(index: Index, p: number, tau: number): number {
  const o = p * (5 * index.dim + 4) + 2 * index.dim, t0 = index.rec[o + 2]!, t1 = index.rec[o + 3]!;
  return tau <= 0 ? t0 : tau >= 1 ? t1 : t0 + (t1 - t0) * tau;
}

/** A candidate at τ of piece p: on a cubic, P(τ) itself; on a stand-in, the curve's point (polished if asked). */
function candidate(index: Index, st: Search, p: number, tau: number, polish: boolean): void {
  const dim = index.dim, q = st.q;
  if (index.cubic) {
    const rec = index.rec, o = p * (5 * dim + 4), b = o + 2 * dim + 4;
    let d2 = 0;
    for (let k = 0; k < dim; k++) {
      const e = rec[o + k]! - q[k]! + tau * (rec[b + k]! + tau * (rec[b + dim + k]! + tau * rec[b + 2 * dim + k]!));
      d2 += e * e;
    }
    offer(st, d2, rec[o + 2 * dim + 1]!, tAt(index, p, tau));
    return;
  }
  // Newton's method on F(t) = (C(t) − q)·C′(t), F′ = |C′|² + (C − q)·C″, kept inside the piece and to steps
  // that bring it nearer.
  const { curve, inv, rec } = index, o = p * (5 * dim + 4) + 2 * dim, segment = rec[o + 1]!, ta = rec[o + 2]!, tb = rec[o + 3]!;
  const e = (x: number) => curve.point(segment, x).map((v, k) => v * inv - q[k]!);
  const norm2 = (v: number[]) => v.reduce((s, x) => s + x * x, 0);
  let x = tAt(index, p, tau), g = e(x), d2 = norm2(g);
  for (let i = 0; polish && i < 8 && x > ta && x < tb; i++) {
    const v = curve.derivative(segment, x).map((c) => c * inv), w = secondDerivative(curve, segment, x, new Array<number>(dim));
    const F = g.reduce((s, c, k) => s + c * v[k]!, 0), dF = norm2(v) + g.reduce((s, c, k) => s + c * w[k]! * inv, 0);
    if (!(dF > 0)) break;
    const next = Math.min(tb, Math.max(ta, x - F / dF)), gn = e(next), nd2 = norm2(gn);
    if (!(nd2 < d2)) break;
    [x, g, d2] = [next, gn, nd2];
  }
  offer(st, d2, segment, x);
}

/** Every interior local minimum of |P(τ) − q|² on a piece, and its ends, offered as candidates. */
function interior(index: Index, st: Search, p: number): void {
  const { dim, rec } = index, o = p * (5 * dim + 4), c = o + 2 * dim + 4, q = st.q;
  let f0 = 0, f1 = 0, f2 = 0, f3 = 0, f4 = 0, f5 = 0;
  for (let k = 0; k < dim; k++) {
    const E = rec[o + k]! - q[k]!, B = rec[c + k]!, C = rec[c + dim + k]!, D = rec[c + 2 * dim + k]!;
    f0 += E * B;
    f1 += 2 * E * C + B * B;
    f2 += 3 * (E * D + B * C);
    f3 += 4 * B * D + 2 * C * C;
    f4 += 5 * C * D;
    f5 += 3 * D * D;
  }
  const f = st.f, b = st.beta;
  f[0] = f0; f[1] = f1; f[2] = f2; f[3] = f3; f[4] = f4; f[5] = f5;
  // An end is a minimum on the piece only if the distance does not fall going inwards: f(0) ≥ 0, f(1) ≤ 0.
  // The start is offered even so: where the whole piece is within the tie (seen from very far), it is the
  // point the tie rule asks for.
  candidate(index, st, p, 0, false);
  if (f0 + f1 + f2 + f3 + f4 + f5 <= 0) candidate(index, st, p, 1, false);
  // Bernstein coefficients of f on [0, 1]: β_i = Σ_{j ≤ i} C(i, j) / C(5, j) · f_j.
  b[0] = f0;
  b[1] = f0 + f1 / 5;
  b[2] = f0 + (2 * f1) / 5 + f2 / 10;
  b[3] = f0 + (3 * f1) / 5 + (3 * f2) / 10 + f3 / 10;
  b[4] = f0 + (4 * f1) / 5 + (6 * f2) / 10 + (4 * f3) / 10 + f4 / 5;
  b[5] = f0 + f1 + f2 + f3 + f4 + f5;
  isolate(index, st, p, b, 0, 1, 0);
}

/** f(x) (or f′(x)) from its power coefficients, by Horner's rule (written out: Newton's method runs on it). */
function horner(f: Float64Array, x: number, slope: boolean): number {
  return slope
    ? (((5 * f[5]! * x + 4 * f[4]!) * x + 3 * f[3]!) * x + 2 * f[2]!) * x + f[1]!
    : ((((f[5]! * x + f[4]!) * x + f[3]!) * x + f[2]!) * x + f[1]!) * x + f[0]!;
}

/**
 * Every interval of [lo, hi] in which the quintic with Bernstein coefficients b turns from − to + once (a
 * minimum of the distance), or a cluster of roots DEPTH halvings did not separate, has its root offered.
 */
function isolate(index: Index, st: Search, p: number, b: number[], lo: number, hi: number, depth: number): void {
  let changes = 0, first = 0, last = 0;
  for (const x of b) {
    const sign = x > 0 ? 1 : x < 0 ? -1 : 0;
    if (sign === 0 || sign === last) continue;
    if (last === 0) first = sign; else changes++;
    last = sign;
  }
  if (changes === 0 || (changes === 1 && first > 0)) return;
  if (changes === 1 || depth >= DEPTH) {
    candidate(index, st, p, root(st.f, lo, hi, st.u), true);
    return;
  }
  // de Casteljau at the middle: the left half's coefficients are the first entry of each row of the
  // triangle, the right half's the last.
  const left: number[] = [], right: number[] = [];
  for (let row = b.slice(); row.length > 0; row = row.slice(1).map((x, i) => 0.5 * (row[i]! + x))) {
    left.push(row[0]!);
    right.unshift(row[row.length - 1]!);
  }
  const mid = 0.5 * (lo + hi);
  isolate(index, st, p, left, lo, mid, depth + 1);
  // A root exactly at the split is in neither half's sign changes.
  if (left[5] === 0) candidate(index, st, p, mid, true);
  isolate(index, st, p, right, mid, hi, depth + 1);
}

/**
 * A root of f in [lo, hi] where it turns from − to +, by Newton's method kept in the bracket, from `guess`
 * when it lies inside. An end where f is 0 (a root there as well, as where a straight piece stops, P′ = 0)
 * or on the wrong side by rounding: the crossing is first bracketed between samples (1/32 apart, and 2⁻⁶⁰ …
 * 2⁻⁶ of the way in from either end).
 */
function root(f: Float64Array, lo: number, hi: number, guess: number): number {
  let flo = horner(f, lo, false), fhi = horner(f, hi, false);
  if (!(flo < 0 && fhi > 0)) {
    // Samples 2⁻⁶⁰ … 2⁻⁶ of the way in from each end as well as 1/32 … 31/32: where f is 0 at an end, the
    // crossing may lie closer to it than 1/32 (a straight segment whose speed falls to 0 at its end, its
    // foot of the perpendicular 1/500 from there, makes a double root at the end and one just before it).
    let x = lo, fx = flo, found = false;
    const w = hi - lo;
    for (let i = -60; i <= 87 && !found; i++) {
      const y = i < -5 ? lo + w * 2 ** i : i < 32 ? (i <= 0 ? NaN : lo + (w * i) / 32) : i < 87 ? hi - w * 2 ** (26 - i) : hi;
      if (!(y > x && y <= hi)) continue;
      const fy = y === hi ? fhi : horner(f, y, false);
      if (fx < 0 && fy > 0) [lo, hi, flo, fhi, found] = [x, y, fx, fy, true];
      [x, fx] = [y, fy];
    }
    if (!found) return flo >= 0 ? lo : hi;
  }
  let x = guess > lo && guess < hi ? guess : lo - (flo * (hi - lo)) / (fhi - flo);
  for (let i = 0; i < 100; i++) {
    const fx = horner(f, x, false);
    if (fx === 0) return x;
    if (fx < 0) lo = x; else hi = x;
    let next = x - fx / horner(f, x, true);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === x || hi - lo <= 4 * Number.EPSILON) return next;
    x = next;
  }
  return x;
}
