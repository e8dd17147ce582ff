/**
 * The point of a path nearest to a given point q: the global minimum of |C(t) − q| over every segment, by
 * branch and bound.
 *
 * Pieces. Each segment is cut into pieces [t0, t1] of equal h = t1 − t0 (16, a straight one 1; more in a finer index).
 * Reparameterized to τ ∈ [0, 1], a piece of a cubic C(t) = a + b·t + c·t² + d·t³ is
 *   P(τ) = A + B·τ + C·τ² + D·τ³,  A = C(t0), B = h·C′(t0), C = h²·(c + 3d·t0), D = h³·d,
 * and it lies in the convex hull of its Bézier control points b0 = A, b1 = A + B/3, b2 = A + (2B + C)/3,
 * b3 = A + B + C + D (Farin, Curves and Surfaces for CAGD, §4.3): so in their bounding box, and in the
 * capsule round the chord b0 b3 whose radius reaches b1 and b2.
 *
 * Search. A bounding-volume hierarchy over the pieces (build): its leaves in Morton order, so it is made in
 * O(n) by a radix sort, with no copies. A query goes down nearer child first, stacking the other with the
 * distance to its box, and never opens a box farther than the best distance so far; in a leaf, each piece's
 * capsule is measured and offers the piece's point at q's projection on the chord, so the best distance
 * tightens at once. A curve's first index has leaves of 4 pieces whose boxes are their run's hull, and makes
 * a piece only when a query first reaches it: its first query costs less than building the curve's exact
 * path. After an eighth as many queries as it has pieces, a finer index replaces it: a piece a leaf, as
 * many pieces in a segment as keep each no longer than a few times the distance between the curve's strands
 * (up to 32). A partial update (updateArcLengthPath) carries the index to the new curve, refitting the
 * boxes of the changed segments and those above them (carryIndex).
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
 * Everything runs in coordinates divided by a power of two at or above the largest coordinate of the
 * segments' hulls, so no square overflows or underflows. Ties (distances equal to within 16 ulps of the
 * coordinates) go to the smaller s, so the answer does not depend on the tree. A curve's index is built at
 * its first query and kept, in a WeakMap, while the curve lives (curves are values: a moved keyframe makes
 * a new curve).
 */
import { carriers } from '../arclength/carry.js';
import type { ArcLengthPath } from '../arclength/path.js';
import { checkCurve } from '../arclength/sampleTable.js';
import { CubicCurve } from '../curves/cubicCurve.js';
import type { Curve, PointLike } from '../types.js';
import { MAX_COORDINATE, checkBetween, checkFinite, checkList, checkOptions, rangeError, typeError } from '../validate.js';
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
/** Pieces a leaf of a curve's first index holds (a run of one segment's). */
const RUN = 4;
/** Pieces per segment at most, in a finer index (see finer). */
const FINEST = 32;
/** Halvings of a piece before a cluster of roots of f is taken as one. */
const DEPTH = 40;

interface Index {
  /** The curve the pieces are of: a partial update carries the index to its new curve (see carryIndex). */
  curve: Curve;
  readonly dim: number;
  readonly cubic: boolean;
  /** Pieces a leaf holds: RUN in a first index, 1 once it has served enough queries (see closestPoint). */
  readonly run: number;
  queries: number;
  /** 1 / the power of two all coordinates are divided by; the largest |coordinate| of any segment's hull, scaled (see hullOf). */
  readonly inv: number;
  reach: number;
  /** Per segment, the largest |coordinate| of its hull, scaled; and the segment where it is largest. */
  readonly hulls: Float64Array;
  widest: number;
  /**
   * Per slot (a piece, in the order of the tree's leaves), in one run of W = 5·dim + 5 numbers (what the
   * search reads of a piece, together): first what its capsule is measured with, A and the chord B + C + D
   * (2·dim), the radius (measured round that chord), then its segment and parameter range [t0, t1], then
   * B, C, D (3·dim) for its points, and last a stand-in's slack (0 for a cubic). On a cubic chain a leaf's
   * pieces are made when a query first reaches it (filled[slot], cleared by a refit); any other curve's at
   * the build.
   */
  readonly rec: Float64Array;
  readonly filled: Uint8Array;
  /** Per node, its box (2·dim: min corner, then max corner), which holds every piece below it. */
  readonly boxes: Float64Array;
  /** Per node, two integers: an inner node's children (a pair, k and k + 1) and 0; a leaf's first slot and its count. */
  readonly kids: Int32Array;
  /** Per node, its parent (−1 for the root); per slot, its leaf and its piece; per piece, its slot and segment. */
  readonly parent: Int32Array;
  readonly leafOf: Int32Array;
  readonly pieceAt: Int32Array;
  readonly slotOf: Int32Array;
  readonly segOf: Int32Array;
  /** Per segment, its first piece, and the count of pieces last: segmentCount + 1 numbers. */
  readonly starts: Int32Array;
  /** Pieces refitted since the tree was built (carryIndex gives up past half of them: the boxes grow loose). */
  refitted: number;
  /** The search's stack (one entry a level of the tree), its state, and room for one piece's coefficients. */
  readonly stack: Int32Array;
  readonly bounds: Float64Array;
  readonly st: Search;
  readonly scratch: Float64Array;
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
  /** Pieces to open: lower bound, slot, u, for each (it grows to the most a query needed, and stays); a leaf's pieces by capsule distance. */
  open: number[];
  near: Float64Array;
  /**
   * The follower's arc (options.near and within): only points from (aSeg, aT) to (bSeg, bT) count, in
   * the order of segment then t; `wrap` when it runs over the start of a closed curve (then from a to the
   * end, and from the start to b). Off: every point counts.
   */
  windowed: boolean;
  aSeg: number; aT: number; bSeg: number; bT: number; wrap: boolean;
}

function newSearch(dim: number): Search {
  return {
    q: new Float64Array(dim), tie: 0, least: 0, bound: 0, d: 0, segment: -1, t: 0, u: 0, f: new Float64Array(6), beta: [0, 0, 0, 0, 0, 0], open: [],
    near: new Float64Array(3 * RUN), windowed: false, aSeg: 0, aT: 0, bSeg: 0, bT: 0, wrap: false,
  };
}

/** (segment, t) at or after (aSeg, aT) of the arc, and at or before (bSeg, bT). */
const afterA = (st: Search, segment: number, t: number) => segment > st.aSeg || (segment === st.aSeg && t >= st.aT);
const beforeB = (st: Search, segment: number, t: number) => segment < st.bSeg || (segment === st.bSeg && t <= st.bT);
function inWindow(st: Search, segment: number, t: number): boolean {
  return st.wrap ? afterA(st, segment, t) || beforeB(st, segment, t) : afterA(st, segment, t) && beforeB(st, segment, t);
}
/** Whether a piece of `segment` from t0 to t1 has any point on the arc. */
function meetsWindow(st: Search, segment: number, t0: number, t1: number): boolean {
  return st.wrap ? afterA(st, segment, t1) || beforeB(st, segment, t0) : afterA(st, segment, t1) && beforeB(st, segment, t0);
}

/** closestPoint's options: the follower's arc. */
export interface ClosestPointOptions {
  /** Normalized arc length (0 … 1) to search around: the last answer's s, for a point followed frame to frame. */
  near?: number;
  /** How far from `near` to search, in curve units of arc length, either way (with `near`). */
  within?: number;
}

const indexes = new WeakMap<Curve, Index>();
carriers.push(carryIndex);

/**
 * The point of the path nearest to `point` (of the curve's dimension, in curve units): its normalized arc
 * length `s`, segment and t, the point itself and its `distance`. Exact (the roots of the distance's
 * derivative on each candidate piece), with an index built at the first query and refitted after a drag.
 * With `options.near` (an s, such as the last answer's) and `options.within` (curve units of arc length),
 * only the arc within that distance of `near` is searched: a point followed frame to frame stays on its
 * branch where the curve crosses itself.
 *
 * @example
 * import { catmullRom, arcLengthPath, closestPoint } from 'arcpace';
 * const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1], [4, 3]]));
 * const hit = closestPoint(path, [2, 2]);
 * console.log(hit.s.toFixed(4), hit.distance.toFixed(4));
 */
export function closestPoint(path: ArcLengthPath, point: PointLike, options?: ClosestPointOptions): ClosestPoint {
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
  if (!index) indexes.set(curve, (index = build(curve, RUN)));
  // One search state per index, reused (a stand-in's curve runs your code, which might query again: a new one).
  const st = index.cubic ? index.st : newSearch(dim), q = st.q;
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
  st.windowed = false;
  if (options !== undefined) windowOf(fn, path, index, st, options);
  search(index, st);
  st.windowed = false;
  const { segment, t } = st;
  // A first index is quick to build and slower to search: once its queries have cost about what a finer
  // one takes to build, the finer one replaces it.
  if (index.run > 1 && ++index.queries > index.starts[index.starts.length - 1]! / 8) indexes.set(curve, build(curve, 1));
  // Only a custom curve whose points are not finite numbers leaves no candidate.
  if (segment < 0) throw new RangeError(`${fn}: the curve gave no finite point to measure (its point() returned NaN or ±Infinity)`);
  const at = curve.point(segment, t);
  let largest = 0, sum = 0;
  for (let k = 0; k < dim; k++) largest = Math.max(largest, Math.abs(at[k]! - (list[k] as number)));
  // |at − q| scaled by its largest coordinate, so that no square under- or overflows
  for (let k = 0; k < dim && largest > 0; k++) sum += ((at[k]! - (list[k] as number)) / largest) ** 2;
  return { s: path.sAt(segment, t), segment, t, point: at, distance: largest * Math.sqrt(sum) };
}

/**
 * Sets the follower's arc from options.near and options.within (checked), and offers its two ends: the
 * nearest point of an arc is a local minimum of the distance inside it, or one of its ends.
 */
function windowOf(fn: string, path: ArcLengthPath, index: Index, st: Search, options: ClosestPointOptions): void {
  const opts = checkOptions(fn, options) as ClosestPointOptions;
  if (opts.near === undefined && opts.within === undefined) return;
  if (opts.near === undefined || opts.within === undefined) {
    throw new TypeError(`${fn}: options.near and options.within go together (the s to search around, and how far from it in curve units); got only options.${opts.near === undefined ? 'within' : 'near'}`);
  }
  const near = checkBetween(fn, 'options.near', checkFinite(fn, 'options.near', opts.near), 0, 1);
  const within = checkFinite(fn, 'options.within', opts.within);
  if (within < 0) rangeError(fn, 'options.within must be 0 or more (curve units of arc length)', within);
  const L = path.length, closed = path.curve.closed;
  const span = L > 0 ? within / L : 1;
  if (closed ? 2 * span >= 1 : near - span <= 0 && near + span >= 1) return;
  let a = near - span, b = near + span;
  if (closed) {
    a -= Math.floor(a);
    b -= Math.floor(b);
  } else {
    a = Math.max(0, a);
    b = Math.min(1, b);
  }
  const pa = path.paramAt(a), pb = path.paramAt(b);
  st.windowed = true;
  st.aSeg = pa.segment; st.aT = pa.t; st.bSeg = pb.segment; st.bT = pb.t;
  st.wrap = closed && (pa.segment > pb.segment || (pa.segment === pb.segment && pa.t > pb.t));
  const curve = index.curve, q = st.q, dim = index.dim;
  for (const end of [pa, pb]) {
    const p = curve.point(end.segment, end.t);
    let d2 = 0;
    for (let k = 0; k < dim; k++) d2 += (p[k]! * index.inv - q[k]!) ** 2;
    if (Number.isFinite(d2)) offer(st, d2, end.segment, end.t);
  }
}

// ——— pieces and the tree ———

/** Numbers a slot of Index.rec holds. */
const width = (dim: number) => 5 * dim + 5;

/**
 * The pieces of a segment: one for a straight segment of a cubic chain (its capsule has no radius), else
 * PIECES; and, in scratch[4·dim + 1], the largest |coordinate| of the segment's hull (of a cubic, its
 * control points', which hold it; of any other curve, its pieces' stand-ins' widened by their slack).
 */
function piecesOf(curve: Curve, cubic: CubicCurve | null, segment: number, scratch: Float64Array): number {
  const dim = curve.dimension;
  let largest = 0;
  if (!cubic) {
    for (let j = 0; j < PIECES; j++) {
      const slack = piece(curve, null, segment, j / PIECES, j === PIECES - 1 ? 1 : (j + 1) / PIECES, scratch, 0);
      largest = Math.max(largest, hullLargest(scratch, 0, dim, slack));
    }
    scratch[4 * dim + 1] = largest;
    return PIECES;
  }
  piece(curve, cubic, segment, 0, 1, scratch, 0);
  scratch[4 * dim + 1] = hullLargest(scratch, 0, dim, 0);
  return capsule(scratch, 0, dim, scratch, 4 * dim) <= 1e-12 * Math.sqrt(scratch[4 * dim]!) ? 1 : PIECES;
}

/**
 * A finer index's pieces: each segment cut into about as many as it takes for a piece to be no longer than
 * four times the distance the curve's strands are apart (its box's volume over its length: area / length in
 * the plane; measured best on random curves of 100 to 10,000 keyframes), so that a piece's box holds few
 * other strands — from the pieces piecesOf gives (16, or 1 where straight) up to
 * FINEST. The length of a segment is its control polygon's, which is at least its arc length. Rewrites starts.
 */
function finer(curve: Curve, cubic: CubicCurve | null, starts: Int32Array, scratch: Float64Array): void {
  const dim = curve.dimension, segments = curve.segmentCount, lengths = new Float64Array(segments);
  const lo = new Float64Array(dim).fill(Infinity), hi = new Float64Array(dim).fill(-Infinity);
  let total = 0;
  for (let k = 0; k < segments; k++) {
    piece(curve, cubic, k, 0, 1, scratch, 0);
    let length = 0;
    for (let i = 0; i < 3; i++) {
      let d2 = 0;
      for (let d = 0; d < dim; d++) {
        const A = scratch[d]!, B = scratch[dim + d]!, C = scratch[2 * dim + d]!, D = scratch[3 * dim + d]!;
        const b = [A, A + B / 3, A + (2 * B + C) / 3, A + B + C + D];
        d2 += (b[i + 1]! - b[i]!) ** 2;
        if (i === 0) for (const x of b) [lo[d], hi[d]] = [Math.min(lo[d]!, x), Math.max(hi[d]!, x)];
      }
      length += Math.sqrt(d2);
    }
    lengths[k] = length;
    total += length;
  }
  // (axes along which the curve spreads: a flat curve in 3-D is a plane curve)
  let volume = 1, axes = 0;
  for (let d = 0; d < dim; d++) if (hi[d]! - lo[d]! > 0) [volume, axes] = [volume * (hi[d]! - lo[d]!), axes + 1];
  const apart = axes >= 2 && total > 0 ? (volume / total) ** (1 / (axes - 1)) : Infinity;
  const counts = new Int32Array(segments);
  for (let k = 0; k < segments; k++) counts[k] = Math.min(FINEST, Math.max(starts[k + 1]! - starts[k]!, Math.ceil(lengths[k]! / (4 * apart)) || 0));
  for (let k = 0; k < segments; k++) starts[k + 1] = starts[k]! + counts[k]!;
}

/** The largest |coordinate| of the control points of the coefficients at c (A, B, C, D), widened by slack. */
function hullLargest(c: Float64Array, o: number, dim: number, slack: number): number {
  let largest = 0;
  for (let k = 0; k < dim; k++) {
    const A = c[o + k]!, B = c[o + dim + k]!, C = c[o + 2 * dim + k]!, D = c[o + 3 * dim + k]!;
    largest = Math.max(largest, Math.abs(A) + slack, Math.abs(A + B / 3) + slack, Math.abs(A + (2 * B + C) / 3) + slack, Math.abs(A + B + C + D) + slack);
  }
  return largest;
}

/** Piece [t0, t1] of a segment into rec at o, in the curve's own coordinates (scaleSlot divides them). */
function fill(curve: Curve, cubic: CubicCurve | null, segment: number, t0: number, t1: number, rec: Float64Array, o: number, scratch: Float64Array): void {
  const dim = curve.dimension, slack = piece(curve, cubic, segment, t0, t1, scratch, 0);
  for (let k = 0; k < dim; k++) {
    const B = scratch[dim + k]!, C = scratch[2 * dim + k]!, D = scratch[3 * dim + k]!;
    rec[o + k] = scratch[k]!;
    rec[o + dim + k] = B + C + D;
    rec[o + 2 * dim + 4 + k] = B;
    rec[o + 3 * dim + 4 + k] = C;
    rec[o + 4 * dim + 4 + k] = D;
  }
  rec[o + 2 * dim] = capsule(scratch, 0, dim, scratch, 4 * dim) + slack;
  rec[o + 2 * dim + 1] = segment;
  rec[o + 2 * dim + 2] = t0;
  rec[o + 2 * dim + 3] = t1;
  rec[o + 5 * dim + 4] = slack;
}

/** The slot's coordinates (all but its segment and t range) times inv, a power of two: exact. */
function scaleSlot(rec: Float64Array, o: number, dim: number, inv: number): void {
  for (let j = o; j <= o + 2 * dim; j++) rec[j]! *= inv;
  for (let j = o + 2 * dim + 4; j < o + 5 * dim + 5; j++) rec[j]! *= inv;
}

/** The power of two the coordinates are divided by, for a largest |coordinate| (no lower than 2⁻¹⁰⁰⁰, whose inverse is finite). */
const scaleFor = (largest: number) => (largest > 0 ? 2 ** Math.max(-1000, Math.ceil(Math.log2(largest))) : 1);

/** The piece at `slot`: its segment, its place j in it and the segment's count m. */
function placeOf(index: Index, slot: number): [segment: number, j: number, m: number] {
  const p = index.pieceAt[slot]!, k = index.segOf[p]!, first = index.starts[k]!;
  return [k, p - first, index.starts[k + 1]! - first];
}

/**
 * A leaf's box (scaled) into boxes at o: on a cubic chain its run's control points' (which hold those of
 * its pieces: de Casteljau's subdivision stays inside the hull), widened by 2⁻⁵⁰ of each coordinate so that
 * no rounding puts a piece outside it; on any other curve its pieces' (made first), widened by their slack.
 */
function leafBox(index: Index, curve: Curve, node: number, out: Float64Array, o: number): void {
  const { dim, kids, inv, scratch, rec } = index, first = kids[2 * node]!, count = kids[2 * node + 1]!;
  for (let d = 0; d < dim; d++) {
    out[o + d] = Infinity;
    out[o + dim + d] = -Infinity;
  }
  const hull = (c: Float64Array, r: number, B0: number, slack: number, widen: number) => {
    for (let d = 0; d < dim; d++) {
      const A = c[r + d]!, B = c[r + B0 + d]!, C = c[r + B0 + dim + d]!, D = c[r + B0 + 2 * dim + d]!;
      const b1 = A + B / 3, b2 = A + (2 * B + C) / 3, b3 = A + B + C + D;
      const lo = Math.min(A, b1, b2, b3) - slack, hi = Math.max(A, b1, b2, b3) + slack;
      out[o + d] = Math.min(out[o + d]!, lo - widen * Math.abs(lo));
      out[o + dim + d] = Math.max(out[o + dim + d]!, hi + widen * Math.abs(hi));
    }
  };
  if (index.cubic) {
    const [k, j, m] = placeOf(index, first);
    piece(curve, curve as CubicCurve, k, j / m, j + count === m ? 1 : (j + count) / m, scratch, 0);
    for (let i = 0; i < 4 * dim; i++) scratch[i]! *= inv;
    hull(scratch, 0, dim, 0, 2 ** -50);
    return;
  }
  const W = width(dim);
  for (let slot = first; slot < first + count; slot++) {
    if (!index.filled[slot]) fillSlot(index, curve, slot);
    hull(rec, slot * W, 2 * dim + 4, rec[slot * W + 5 * dim + 4]!, 0);
  }
}

/** An inner node's box: its children's together. */
function union(boxes: Float64Array, node: number, a: number, dim: number): void {
  const o = node * 2 * dim, x = a * 2 * dim, y = x + 2 * dim;
  for (let d = 0; d < dim; d++) {
    boxes[o + d] = Math.min(boxes[x + d]!, boxes[y + d]!);
    boxes[o + dim + d] = Math.max(boxes[x + dim + d]!, boxes[y + dim + d]!);
  }
}

/** A slot's piece (scaled), into its record. */
function fillSlot(index: Index, curve: Curve, slot: number): void {
  const [k, j, m] = placeOf(index, slot), W = width(index.dim);
  // (a stand-in's curve runs your code, which might query again: its own scratch then)
  const scratch = index.cubic ? index.scratch : new Float64Array(index.scratch.length);
  fill(curve, index.cubic ? (curve as CubicCurve) : null, k, j / m, j === m - 1 ? 1 : (j + 1) / m, index.rec, slot * W, scratch);
  scaleSlot(index.rec, slot * W, index.dim, index.inv);
  index.filled[slot] = 1;
}

/**
 * The index: a bounding-volume hierarchy whose leaves are runs of `run` pieces of one segment (fewer at a
 * segment's end; one for a straight segment), in Morton order (mortonOrder), each run of leaves cut where
 * the highest bit their codes differ in turns to 1: the cells of a quadtree (octree) over the leaves'
 * middles, so the build is O(n) (a radix sort) and the tree follows the curve at every scale. A piece's
 * slot is its place in that order, so a node's pieces lie together in memory. On a cubic chain a leaf's box
 * is its run's hull, and its pieces are made when a query first reaches it; the pieces of any other curve
 * are made here (their boxes come from them).
 */
function build(curve: Curve, run: number): Index {
  const dim = curve.dimension, cubic = curve instanceof CubicCurve ? curve : null, segments = curve.segmentCount;
  const scratch = new Float64Array(4 * dim + 2), hulls = new Float64Array(segments);
  const starts = new Int32Array(segments + 1), groups = new Int32Array(segments + 1);
  let largest = 0, widest = 0;
  for (let k = 0; k < segments; k++) {
    starts[k + 1] = starts[k]! + piecesOf(curve, cubic, k, scratch);
    hulls[k] = scratch[4 * dim + 1]!;
    if (hulls[k]! > largest) [largest, widest] = [hulls[k]!, k];
  }
  if (run === 1) finer(curve, cubic, starts, scratch);
  for (let k = 0; k < segments; k++) groups[k + 1] = groups[k]! + Math.ceil((starts[k + 1]! - starts[k]!) / run);
  // Divided by a power of two at or above the largest coordinate: exact, and every square stays in range.
  const inv = 1 / scaleFor(largest);
  for (let k = 0; k < segments; k++) hulls[k]! *= inv;
  const n = starts[segments]!, leaves = groups[segments]!, nodes = 2 * leaves - 1, W = width(dim), box2 = 2 * dim;
  const segOf = new Int32Array(n), pieceAt = new Int32Array(n), kids = new Int32Array(2 * nodes);
  for (let k = 0; k < segments; k++) segOf.fill(k, starts[k]!, starts[k + 1]!);
  const index: Index = {
    curve, dim, cubic: !!cubic, run, queries: 0, inv, reach: largest * inv, hulls, widest, rec: new Float64Array(n * W),
    filled: new Uint8Array(n), boxes: new Float64Array(nodes * box2), kids, parent: new Int32Array(nodes), leafOf: new Int32Array(n),
    pieceAt, slotOf: new Int32Array(n), segOf, starts, refitted: 0, stack: new Int32Array(0), bounds: new Float64Array(0),
    st: newSearch(dim), scratch,
  };
  // Each leaf's box and its middle, the key it is sorted by, made in the order of the segments at nodes
  // 0 … leaves − 1 (their pieces in slots numbered the same way for now).
  const runBoxes = new Float64Array(leaves * box2), key = new Float64Array(leaves * dim), first = new Int32Array(leaves);
  for (let k = 0, g = 0; k < segments; k++) {
    const m = starts[k + 1]! - starts[k]!;
    for (let j = 0; j < m; j += run, g++) {
      first[g] = starts[k]! + j;
      kids[2 * g] = starts[k]! + j;
      kids[2 * g + 1] = Math.min(run, m - j);
      for (let i = 0; i < Math.min(run, m - j); i++) pieceAt[starts[k]! + j + i] = starts[k]! + j + i;
      leafBox(index, curve, g, runBoxes, g * box2);
      for (let d = 0; d < dim; d++) key[g * dim + d] = 0.5 * (runBoxes[g * box2 + d]! + runBoxes[g * box2 + dim + d]!);
    }
  }
  const made = cubic ? null : index.rec.slice();
  const order = new Int32Array(leaves), codes = mortonOrder(key, dim, leaves, order);
  const { boxes, parent, leafOf, slotOf, filled, rec } = index;
  parent[0] = -1;
  // Runs of leaves to cut, depth first (node, first, end, level: four numbers each), the left half first,
  // so that leaves come in the order of their slots.
  let todo = new Int32Array(256), top = 0, next = 1, depth = 0, slot = 0;
  todo[top++] = 0; todo[top++] = 0; todo[top++] = leaves; todo[top++] = 0;
  while (top > 0) {
    const level = todo[--top]!, hi = todo[--top]!, lo = todo[--top]!, node = todo[--top]!;
    if (level > depth) depth = level;
    if (hi - lo === 1) {
      const g = order[lo]!, count = Math.min(run, starts[segOf[first[g]!]! + 1]! - first[g]!);
      kids[2 * node] = slot;
      kids[2 * node + 1] = count;
      for (let d = 0; d < box2; d++) boxes[node * box2 + d] = runBoxes[g * box2 + d]!;
      for (let i = 0; i < count; i++, slot++) {
        const p = first[g]! + i;
        pieceAt[slot] = p;
        slotOf[p] = slot;
        leafOf[slot] = node;
        if (made) {
          for (let w = 0; w < W; w++) rec[slot * W + w] = made[p * W + w]!;
          filled[slot] = 1;
        }
      }
      continue;
    }
    // Cut where the highest bit in which the run's codes differ turns to 1 (they are sorted, so it turns
    // once), or at the middle where they are all the same.
    const c0 = codes[lo]!, c1 = codes[hi - 1]!;
    let cut = (lo + hi) >> 1;
    if (c0 !== c1) {
      const bit = 1 << (31 - Math.clz32(c0 ^ c1));
      let x = lo, y = hi - 1;
      while (y - x > 1) {
        const h = (x + y) >> 1;
        if (codes[h]! & bit) y = h; else x = h;
      }
      cut = y;
    }
    const a = next;
    next += 2;
    kids[2 * node] = a;
    kids[2 * node + 1] = 0;
    parent[a] = parent[a + 1] = node;
    if (top + 8 > todo.length) {
      const grown = new Int32Array(2 * todo.length);
      grown.set(todo);
      todo = grown;
    }
    todo[top++] = a + 1; todo[top++] = cut; todo[top++] = hi; todo[top++] = level + 1;
    todo[top++] = a; todo[top++] = lo; todo[top++] = cut; todo[top++] = level + 1;
  }
  // Inner boxes: children come after their parents, so from the last node back.
  for (let node = nodes - 1; node >= 0; node--) if (kids[2 * node + 1] === 0) union(boxes, node, kids[2 * node]!, dim);
  (index as { stack: Int32Array }).stack = new Int32Array(depth + 2);
  (index as { bounds: Float64Array }).bounds = new Float64Array(depth + 2);
  return index;
}

/**
 * The leaves in Morton order (Morton 1966; Karras, "Maximizing parallelism in the construction of BVHs",
 * 2012): each middle's coordinates, on the three axes where the middles spread widest (all of them in one,
 * two or three dimensions), placed on a grid of 2^b steps across that spread (b = 30 / axes), and their bits
 * interleaved into one 30-bit code; order is sorted by code (a radix sort: three passes of ten bits). The
 * leaves of a run whose codes share their first bits lie in one cell of the grid's quadtree (octree), so
 * the tree's cuts follow it. Returns the codes, in sorted order.
 */
function mortonOrder(key: Float64Array, dim: number, count: number, order: Int32Array): Uint32Array {
  const lo = new Float64Array(dim).fill(Infinity), hi = new Float64Array(dim).fill(-Infinity);
  for (let g = 0; g < count; g++) {
    for (let d = 0; d < dim; d++) {
      const v = key[g * dim + d]!;
      if (v < lo[d]!) lo[d] = v;
      if (v > hi[d]!) hi[d] = v;
    }
  }
  const axes = Array.from({ length: dim }, (_, d) => d).sort((a, b) => (hi[b]! - lo[b]!) - (hi[a]! - lo[a]!) || a - b).slice(0, 3);
  const bits = Math.floor(30 / axes.length), steps = 2 ** bits - 1;
  let codes = new Uint32Array(count), spare = new Uint32Array(count), from: Int32Array = order, to: Int32Array = new Int32Array(count);
  for (let g = 0; g < count; g++) {
    let code = 0;
    for (let a = 0; a < axes.length; a++) {
      const d = axes[a]!, w = hi[d]! - lo[d]!, v = key[g * dim + d]!;
      // (a stand-in's middle may not be finite: it goes to step 0)
      const x = w > 0 && v >= lo[d]! ? Math.min(steps, Math.floor(((v - lo[d]!) / w) * steps)) : 0;
      code |= spread(x, axes.length) << (axes.length - 1 - a);
    }
    codes[g] = code >>> 0;
    from[g] = g;
  }
  const counts = new Int32Array(1024);
  for (let shift = 0; shift < 30; shift += 10) {
    counts.fill(0);
    for (let i = 0; i < count; i++) counts[(codes[i]! >>> shift) & 1023]!++;
    for (let i = 0, sum = 0; i < 1024; i++) {
      const c = counts[i]!;
      counts[i] = sum;
      sum += c;
    }
    for (let i = 0; i < count; i++) {
      const at = counts[(codes[i]! >>> shift) & 1023]!++;
      spare[at] = codes[i]!;
      to[at] = from[i]!;
    }
    [codes, spare] = [spare, codes];
    [from, to] = [to, from];
  }
  // (three passes: the sorted order ended in the other array)
  if (from !== order) order.set(from);
  return codes;
}

/** x's bits spread apart, with n − 1 zeros between them (n = 1, 2 or 3). */
function spread(x: number, n: number): number {
  if (n === 1) return x;
  if (n === 2) {
    x = (x | (x << 8)) & 0x00ff00ff;
    x = (x | (x << 4)) & 0x0f0f0f0f;
    x = (x | (x << 2)) & 0x33333333;
    return (x | (x << 1)) & 0x55555555;
  }
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  return (x | (x << 2)) & 0x09249249;
}

/**
 * A partial update's new curve (segments first … last changed, first > last wrapping round a closed
 * curve) takes over the old curve's index, refitted: the changed leaves' boxes made anew (and their pieces,
 * on a cubic chain at the next query that reaches them), and the boxes above them, in O(changed pieces ×
 * depth). The old curve then has none (a query on it builds its own again). Each segment keeps its count of
 * pieces. Nothing is carried to another dimension, count or kind of curve, nor where the largest coordinate
 * crosses a power of two (the scale changes), nor past half the pieces refitted since the build (the tree's
 * shape is the old curve's: its boxes grow loose).
 */
function carryIndex(from: Curve, to: Curve, first: number, last: number): void {
  const index = indexes.get(from);
  // (the same curve again: a second range of one edit, refitted in place)
  if (!index || (from !== to && indexes.has(to))) return;
  indexes.delete(from);
  const segments = from.segmentCount, cubic = to instanceof CubicCurve ? to : null;
  if (to.dimension !== index.dim || to.segmentCount !== segments || !!cubic !== index.cubic || to.closed !== from.closed) return;
  const changed = first <= last ? last - first + 1 : segments - first + last + 1;
  const { dim, starts, slotOf, leafOf, parent, kids, boxes, scratch, inv, hulls } = index;
  const hull = new Float64Array(changed);
  let pieces = 0, reach = 0;
  for (let i = 0; i < changed; i++) {
    const k = (first + i) % segments;
    // (the segment keeps its pieces: any number of them is right, if not as quick where it is too few)
    piecesOf(to, cubic, k, scratch);
    hull[i] = scratch[4 * dim + 1]! * inv;
    pieces += starts[k + 1]! - starts[k]!;
  }
  if ((index.refitted += pieces) > starts[segments]! / 2) return;
  for (let i = 0; i < changed; i++) hulls[(first + i) % segments] = hull[i]!;
  // The largest hull: a changed segment's, or, where the widest one shrank, found again among all.
  let widest = index.widest;
  for (let i = 0; i < changed; i++) if (hull[i]! >= hulls[widest]!) widest = (first + i) % segments;
  if (hulls[widest]! < index.reach) for (let k = 0; k < segments; k++) if (hulls[k]! > hulls[widest]!) widest = k;
  reach = hulls[widest]!;
  if (scaleFor(reach / inv) !== 1 / inv) return;
  // Every changed piece is marked first: a stand-in's leaf box is made from its pieces, all of them new.
  for (let i = 0; i < changed; i++) {
    const k = (first + i) % segments;
    for (let p = starts[k]!; p < starts[k + 1]!; p++) index.filled[slotOf[p]!] = 0;
  }
  for (let i = 0; i < changed; i++) {
    const k = (first + i) % segments;
    for (let p = starts[k]!; p < starts[k + 1]!; p++) {
      const slot = slotOf[p]!, leaf = leafOf[slot]!;
      // (a leaf's pieces are one run of the segment: its box once, at its first)
      if (p > starts[k]! && leafOf[slotOf[p - 1]!] === leaf) continue;
      leafBox(index, to, leaf, boxes, leaf * 2 * dim);
      for (let node = parent[leaf]!; node >= 0; node = parent[node]!) union(boxes, node, kids[2 * node]!, dim);
    }
  }
  index.reach = reach;
  index.widest = widest;
  index.curve = to;
  indexes.set(to, index);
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
  // b1 − b0 = B/3, b2 − b0 = (2B + C)/3, b3 − b0 = B + C + D
  let chord2 = 0, along1 = 0, along2 = 0;
  for (let k = 0; k < dim; k++) {
    const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!, v3 = B + C + coef[c + 3 * dim + k]!;
    chord2 += v3 * v3;
    along1 += (B / 3) * v3;
    along2 += ((2 * B + C) / 3) * v3;
  }
  const u1 = chord2 > 0 ? Math.min(1, Math.max(0, along1 / chord2)) : 0, u2 = chord2 > 0 ? Math.min(1, Math.max(0, along2 / chord2)) : 0;
  let d1 = 0, d2 = 0;
  for (let k = 0; k < dim; k++) {
    const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!, v3 = B + C + coef[c + 3 * dim + k]!;
    const e1 = B / 3 - u1 * v3, e2 = (2 * B + C) / 3 - u2 * v3;
    d1 += e1 * e1;
    d2 += e2 * e2;
  }
  out[o] = chord2;
  return Math.sqrt(Math.max(d1, d2));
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
 * Depth first, the nearer child first and the other stacked with its box's distance (a lower bound for all
 * it holds), so that the best distance is small before any other box is measured; a box farther than the
 * best distance so far is never opened. In a leaf, every piece has its capsule measured (which offers a
 * point of the piece near q); the pieces still within reach are then opened, nearest capsule first, while
 * they stay within it.
 */
function search(index: Index, st: Search): void {
  const { dim, kids, boxes } = index, q = st.q;
  // (a stand-in's curve runs your code, which might query again: its own stack then)
  const stack = index.cubic ? index.stack : index.stack.slice(), bounds = index.cubic ? index.bounds : index.bounds.slice();
  let top = 0, node = 0, lb = boxDistance(boxes, 0, dim, q), m = 0;
  for (;;) {
    if (lb <= st.bound) {
      const a = kids[2 * node]!, count = kids[2 * node + 1]!;
      if (count === 0) {
        let da = 0, db = 0;
        if (dim === 2) {
          // (written out for the plane, the common case: a seventh faster)
          const x = q[0]!, y = q[1]!, o = 4 * a;
          const ex = x < boxes[o]! ? boxes[o]! - x : x > boxes[o + 2]! ? x - boxes[o + 2]! : 0;
          const ey = y < boxes[o + 1]! ? boxes[o + 1]! - y : y > boxes[o + 3]! ? y - boxes[o + 3]! : 0;
          const fx = x < boxes[o + 4]! ? boxes[o + 4]! - x : x > boxes[o + 6]! ? x - boxes[o + 6]! : 0;
          const fy = y < boxes[o + 5]! ? boxes[o + 5]! - y : y > boxes[o + 7]! ? y - boxes[o + 7]! : 0;
          da = ex * ex + ey * ey;
          db = fx * fx + fy * fy;
        } else {
          da = boxDistance(boxes, a * 2 * dim, dim, q);
          db = boxDistance(boxes, (a + 1) * 2 * dim, dim, q);
        }
        stack[top] = da <= db ? a + 1 : a;
        bounds[top++] = da <= db ? db : da;
        node = da <= db ? a : a + 1;
        lb = da <= db ? da : db;
        continue;
      }
      m = leaf(index, st, node, m);
    }
    if (top === 0) break;
    node = stack[--top]!;
    lb = bounds[top]!;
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

/** A leaf's pieces (made first if they are not yet): measured, and those within reach added to st.open after its first m; returns its new length. */
function leaf(index: Index, st: Search, node: number, m: number): number {
  const first = index.kids[2 * node]!, count = index.kids[2 * node + 1]!;
  for (let slot = first; slot < first + count; slot++) if (!index.filled[slot]) fillSlot(index, index.curve, slot);
  const { dim, rec } = index, q = st.q, near = st.near, open = st.open, W = width(dim);
  // The leaf's capsules within reach, nearest first (an insertion sort of at most RUN), so that the first
  // point offered is near the best and the bound is tight for the rest. A capsule's bound is (distance from
  // q to its chord − its radius)², 0 inside; u is q's projection on the chord.
  let listed = 0;
  for (let p = first; p < first + count; p++) {
    const o = p * W;
    if (st.windowed && !meetsWindow(st, rec[o + 2 * dim + 1]!, rec[o + 2 * dim + 2]!, rec[o + 2 * dim + 3]!)) continue;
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
    let i = listed;
    for (; i > 0 && near[i - 3]! > lb; i -= 3) {
      near[i] = near[i - 3]!;
      near[i + 1] = near[i - 2]!;
      near[i + 2] = near[i - 1]!;
    }
    near[i] = lb;
    near[i + 1] = p;
    near[i + 2] = u;
    listed += 3;
  }
  // Each offers its point at u (which may tighten the bound, never below its own), and is to be opened.
  for (let i = 0; i < listed && near[i]! <= st.bound; i += 3) {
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
  if (st.windowed && !inWindow(st, segment, t)) return;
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
  const o = p * width(index.dim) + 2 * index.dim, t0 = index.rec[o + 2]!, t1 = index.rec[o + 3]!;
  return tau <= 0 ? t0 : tau >= 1 ? t1 : t0 + (t1 - t0) * tau;
}

/** A candidate at τ of piece p: on a cubic, P(τ) itself; on a stand-in, the curve's point (polished if asked). */
function candidate(index: Index, st: Search, p: number, tau: number, polish: boolean): void {
  const dim = index.dim, q = st.q;
  if (index.cubic) {
    const rec = index.rec, o = p * width(dim), b = o + 2 * dim + 4;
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
  const { curve, inv, rec } = index, o = p * width(dim) + 2 * dim, segment = rec[o + 1]!, ta = rec[o + 2]!, tb = rec[o + 3]!;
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
  const { dim, rec } = index, o = p * width(dim), c = o + 2 * dim + 4, q = st.q;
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
