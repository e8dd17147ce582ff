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
 * Search. A k-d tree of space lists each piece in every leaf region its capsule reaches (so leaves do not
 * overlap, and a query goes straight down to its own), and is searched nearest region first. A region, a
 * box or a capsule farther than the best distance so far is never opened; each capsule reached offers the
 * piece's point at q's projection on the chord as a candidate, so the best distance tightens at once.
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
 * C and C′ at each piece's ends, their bounds widened by twice the gap measured at a
 * quarter, a half and three quarters of the piece, and each candidate is polished by Newton's method on the
 * curve itself: exact for curves that are smooth on the scale of a piece, but not certified.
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
/** Pieces a leaf of the tree may list before it is split; its deepest level; how much a split must separate. */
const LEAF = 16;
const TREE_DEPTH = 40;
const SEPARATES = 0.85;
/** Halvings of a piece before a cluster of roots of f is taken as one. */
const DEPTH = 40;

interface Index {
  readonly curve: Curve;
  readonly dim: number;
  readonly standIns: boolean;
  /** The power of two all coordinates are divided by, and its inverse. */
  readonly scale: number;
  readonly inv: number;
  /** Largest |coordinate| of any box, in scaled units. */
  readonly reach: number;
  readonly pieces: number;
  /** Per piece: its segment and parameter range. */
  readonly segmentOf: Int32Array;
  readonly t0: Float64Array;
  readonly t1: Float64Array;
  /** Per piece: A, B, C, D (4·dim), scaled. */
  readonly coef: Float64Array;
  /** Per piece: min then max corner (2·dim), scaled. */
  readonly boxes: Float64Array;
  /** Per piece: its chord b3 − b0 (dim), 1 / |b3 − b0|² (0 for a closed chord) and the capsule's radius, scaled. */
  readonly chords: Float64Array;
  /** The tree: per node its region (2·dim), and either a split (axis, value, children) or a leaf's refs[start, end). */
  readonly nodeBox: Float64Array;
  readonly axis: Int32Array;
  readonly split: Float64Array;
  /** Children of a node, −1 for a leaf. */
  readonly left: Int32Array;
  readonly right: Int32Array;
  readonly start: Int32Array;
  readonly end: Int32Array;
  readonly refs: Int32Array;
  /** Per piece, the query that last looked at it (a piece is listed in several leaves), and the query count. */
  readonly seen: Int32Array;
  query: number;
  /** Scratch of the search, lent to one query at a time. */
  scratch: Scratch | null;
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
  const list = checkList(fn, 'point', point, `an array of ${dim} numbers`);
  if (list.length !== dim) throw new RangeError(`${fn}: point has ${list.length} coordinates, expected ${dim} like the curve`);
  for (let k = 0; k < dim; k++) {
    const v = list[k];
    if (!(typeof v === 'number' && Math.abs(v) <= MAX_COORDINATE)) {
      checkBetween(fn, `point[${k}]`, checkFinite(fn, `point[${k}]`, v), -MAX_COORDINATE, MAX_COORDINATE);
    }
  }
  let index = indexes.get(curve);
  if (!index) {
    index = buildIndex(curve);
    indexes.set(curve, index);
  }
  // Lent out: a query made from inside a custom curve's own code gets scratch of its own.
  const sc = index.scratch ?? makeScratch(dim);
  index.scratch = null;
  let qReach = 0;
  for (let k = 0; k < dim; k++) {
    const v = (list[k] as number) * index.inv;
    qReach = Math.max(qReach, Math.abs(v));
    // So far from a curve this small that every point of it ties (the tie is 16 ulps of |q|): clamped so
    // that squares stay finite, which changes no answer.
    sc.q[k] = Math.min(2 ** 500, Math.max(-(2 ** 500), v));
  }
  search(index, sc, qReach);
  const segment = sc.segment, t = sc.t;
  index.scratch = sc;
  // Only a custom curve whose points are not finite numbers leaves no candidate.
  if (segment < 0) throw new RangeError(`${fn}: the curve gave no finite point to measure (its point() returned NaN or ±Infinity)`);
  const at = curve.point(segment, t);
  // |at − q|, scaled by its largest coordinate so that no square under- or overflows.
  let largest = 0, sum = 0;
  for (let k = 0; k < dim; k++) largest = Math.max(largest, Math.abs(at[k]! - (list[k] as number)));
  for (let k = 0; k < dim && largest > 0; k++) {
    const e = (at[k]! - (list[k] as number)) / largest;
    sum += e * e;
  }
  return { s: path.sAt(segment, t), segment, t, point: at, distance: largest * Math.sqrt(sum) };
}

// ——— pieces ———

function buildIndex(curve: Curve): Index {
  const dim = curve.dimension;
  const cubic = curve instanceof CubicCurve ? curve : null;
  const scratch = { p: new Array<number>(dim).fill(0), m0: new Array<number>(dim).fill(0), m1: new Array<number>(dim).fill(0) };
  // A straight segment (its one piece's capsule has no width) is one piece; any other, PIECES.
  const whole = new Float64Array(4 * dim), measure = new Float64Array(2);
  const count = new Int32Array(curve.segmentCount);
  let pieces = 0;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    let m = PIECES;
    if (cubic) {
      piece(curve, cubic, segment, 0, 1, whole, 0, scratch);
      capsuleOf(whole, 0, dim, measure);
      if (measure[1]! <= 1e-12 * Math.sqrt(measure[0]!)) m = 1;
    }
    count[segment] = m;
    pieces += m;
  }
  const segmentOf = new Int32Array(pieces), t0s = new Float64Array(pieces), t1s = new Float64Array(pieces);
  const coef = new Float64Array(pieces * 4 * dim);
  const boxes = new Float64Array(pieces * 2 * dim);
  const chords = new Float64Array(pieces * (dim + 2));
  let largest = 0;
  for (let segment = 0, i = 0; segment < curve.segmentCount; segment++) {
    const m = count[segment]!;
    for (let j = 0; j < m; j++, i++) {
      const t0 = j / m, t1 = j === m - 1 ? 1 : (j + 1) / m;
      segmentOf[i] = segment;
      t0s[i] = t0;
      t1s[i] = t1;
      const c = i * 4 * dim, o = i * 2 * dim, h = i * (dim + 2);
      const slack = piece(curve, cubic, segment, t0, t1, coef, c, scratch);
      for (let k = 0; k < dim; k++) {
        const A = coef[c + k]!, B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!, D = coef[c + 3 * dim + k]!;
        const b1 = A + B / 3, b2 = A + (2 * B + C) / 3, b3 = A + B + C + D;
        const lo = Math.min(Math.min(A, b1), Math.min(b2, b3)) - slack, hi = Math.max(Math.max(A, b1), Math.max(b2, b3)) + slack;
        boxes[o + k] = lo;
        boxes[o + dim + k] = hi;
        largest = Math.max(largest, Math.abs(lo), Math.abs(hi));
        chords[h + k] = b3 - A;
      }
      capsuleOf(coef, c, dim, measure);
      chords[h + dim] = measure[0]! > 0 ? 1 / measure[0]! : 0;
      chords[h + dim + 1] = measure[1]! + slack;
    }
  }
  // Divided by a power of two at or above the largest coordinate: exact, and every square stays in range
  // (no further down than 2⁻¹⁰⁰⁰, whose inverse is still finite).
  const scale = largest > 0 ? 2 ** Math.max(-1000, Math.ceil(Math.log2(largest))) : 1;
  const inv = 1 / scale;
  for (let j = 0; j < boxes.length; j++) boxes[j] = boxes[j]! * inv;
  for (let j = 0; j < coef.length; j++) coef[j] = coef[j]! * inv;
  for (let i = 0; i < pieces; i++) {
    const h = i * (dim + 2);
    for (let k = 0; k < dim; k++) chords[h + k] = chords[h + k]! * inv;
    chords[h + dim] = chords[h + dim]! * scale * scale;
    chords[h + dim + 1] = chords[h + dim + 1]! * inv;
  }
  return {
    curve, dim, standIns: !cubic, scale, inv, reach: largest * inv, pieces, segmentOf, t0: t0s, t1: t1s,
    coef, boxes, chords, ...buildTree(boxes, coef, chords, pieces, dim),
    seen: new Int32Array(pieces), query: 0, scratch: null,
  };
}

/**
 * A, B, C, D of the piece [t0, t1] of a segment (see the header), into out at o: from a cubic's own
 * coefficients, or for any other curve its cubic Hermite stand-in. Returns the stand-in's slack (twice its
 * largest gap from the curve at τ = ¼, ½, ¾), 0 for a cubic.
 */
function piece(
  curve: Curve, cubic: CubicCurve | null, segment: number, t0: number, t1: number, out: Float64Array, o: number,
  scratch: { p: number[]; m0: number[]; m1: number[] },
): number {
  const dim = curve.dimension;
  const h = t1 - t0;
  if (cubic) {
    const c = cubic.coefficients;
    const base = segment * 4 * dim;
    for (let k = 0; k < dim; k++) {
      const a = c[base + k]!, b = c[base + dim + k]!, cc = c[base + 2 * dim + k]!, d = c[base + 3 * dim + k]!;
      out[o + k] = a + t0 * (b + t0 * (cc + t0 * d));
      out[o + dim + k] = h * (b + t0 * (2 * cc + 3 * t0 * d));
      out[o + 2 * dim + k] = h * h * (cc + 3 * d * t0);
      out[o + 3 * dim + k] = h * h * h * d;
    }
    return 0;
  }
  const { p, m0, m1 } = scratch;
  curve.derivative(segment, t0, m0);
  curve.derivative(segment, t1, m1);
  curve.point(segment, t1, p);
  for (let k = 0; k < dim; k++) out[o + 3 * dim + k] = p[k]!; // C(t1), for a moment
  curve.point(segment, t0, p);
  for (let k = 0; k < dim; k++) {
    const v0 = h * m0[k]!, v1 = h * m1[k]!, p0 = p[k]!, p1 = out[o + 3 * dim + k]!;
    out[o + k] = p0;
    out[o + dim + k] = v0;
    out[o + 2 * dim + k] = 3 * (p1 - p0) - 2 * v0 - v1;
    out[o + 3 * dim + k] = 2 * (p0 - p1) + v0 + v1;
  }
  let gap = 0;
  for (const tau of [0.25, 0.5, 0.75]) {
    curve.point(segment, t0 + tau * h, p);
    for (let k = 0; k < dim; k++) {
      const s = out[o + k]! + tau * (out[o + dim + k]! + tau * (out[o + 2 * dim + k]! + tau * out[o + 3 * dim + k]!));
      gap = Math.max(gap, Math.abs(p[k]! - s));
    }
  }
  return 2 * gap;
}

/**
 * Into out: |b3 − b0|² of the piece at c, and the radius of the capsule round its chord b0 b3 that holds b1
 * and b2 (the farther of the two from the chord, as a segment).
 */
function capsuleOf(coef: Float64Array, c: number, dim: number, out: Float64Array): void {
  let chord2 = 0;
  for (let k = 0; k < dim; k++) {
    const e = coef[c + dim + k]! + coef[c + 2 * dim + k]! + coef[c + 3 * dim + k]!;
    chord2 += e * e;
  }
  let r2 = 0;
  for (let third = 1; third <= 2; third++) {
    // b1 − b0 = B/3, b2 − b0 = (2B + C)/3.
    let along = 0;
    for (let k = 0; k < dim; k++) {
      const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!;
      along += (third === 1 ? B / 3 : (2 * B + C) / 3) * (B + C + coef[c + 3 * dim + k]!);
    }
    const u = chord2 > 0 ? Math.min(1, Math.max(0, along / chord2)) : 0;
    let d2 = 0;
    for (let k = 0; k < dim; k++) {
      const B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!;
      const e = (third === 1 ? B / 3 : (2 * B + C) / 3) - u * (B + C + coef[c + 3 * dim + k]!);
      d2 += e * e;
    }
    r2 = Math.max(r2, d2);
  }
  out[0] = chord2;
  out[1] = Math.sqrt(r2);
}

// ——— the tree ———

/**
 * A k-d tree of space. A region listing more than LEAF pieces is halved across its longest axis that
 * separates them, and each half lists the pieces that reach it: those whose box lies on its side, and of
 * those whose box straddles the cut, the ones whose capsule reaches it (the chord, clipped to the half
 * widened by the capsule's radius). Each half is shrunk to the boxes it lists. Built level by level, each
 * level's lists end to end in one array.
 */
function buildTree(boxes: Float64Array, coef: Float64Array, chords: Float64Array, pieces: number, dim: number) {
  const box = 2 * dim;
  // Plain arrays while the tree grows (push is cheap), typed at the end.
  const nodeBox: number[] = [], axis: number[] = [], split: number[] = [];
  const left: number[] = [], right: number[] = [], start: number[] = [], end: number[] = [], refs: number[] = [];
  let nodes = 0;
  const grow = (a: Int32Array, n: number): Int32Array<ArrayBuffer> => {
    const b = new Int32Array(n);
    b.set(a);
    return b;
  };
  /** Does piece p's capsule reach the box lo…hi (lo[k] at lo + k, hi[k] at hi + k of `at`)? */
  const reaches = (p: number, at: Float64Array, lo: number, hi: number): boolean => {
    const c = p * 4 * dim, h = p * (dim + 2), radius = chords[h + dim + 1]!;
    let t0 = 0, t1 = 1;
    for (let k = 0; k < dim; k++) {
      const min = at[lo + k]! - radius, max = at[hi + k]! + radius;
      const from = coef[c + k]!, d = chords[h + k]!;
      if (d === 0) {
        if (from < min || from > max) return false;
        continue;
      }
      let ta = (min - from) / d, tb = (max - from) / d;
      if (ta > tb) { const x = ta; ta = tb; tb = x; }
      if (ta > t0) t0 = ta;
      if (tb < t1) t1 = tb;
      if (t0 > t1) return false;
    }
    return true;
  };
  /** A new node listing pool[from, to), its region the boxes it lists (shrunk within `within` when given). */
  const region = new Float64Array(box);
  const add = (pool: Int32Array, from: number, to: number, within: Float64Array | null): number => {
    const node = nodes++;
    for (let k = 0; k < dim; k++) { region[k] = Infinity; region[dim + k] = -Infinity; }
    for (let j = from; j < to; j++) {
      const b = pool[j]! * box;
      for (let k = 0; k < dim; k++) {
        if (boxes[b + k]! < region[k]!) region[k] = boxes[b + k]!;
        if (boxes[b + dim + k]! > region[dim + k]!) region[dim + k] = boxes[b + dim + k]!;
      }
    }
    if (within) {
      for (let k = 0; k < dim; k++) {
        region[k] = Math.max(region[k]!, within[k]!);
        region[dim + k] = Math.min(region[dim + k]!, within[dim + k]!);
      }
    }
    for (let k = 0; k < box; k++) nodeBox.push(region[k]!);
    axis.push(0); split.push(0); left.push(-1); right.push(-1);
    start.push(from); // where its list is in this level's pool, until it is split or becomes a leaf
    end.push(to);
    return node;
  };
  let pool = new Int32Array(pieces), poolUsed = pieces;
  for (let i = 0; i < pieces; i++) pool[i] = i;
  add(pool, 0, pieces, null);
  let level = [0];
  const half = new Float64Array(2 * box); // the lower half's region, then the upper's
  let above = new Int32Array(pieces);
  // A safety net: a level may list at most this many pieces in all (each piece is listed in every region
  // it reaches); past it, every region becomes a leaf.
  const budget = 32 * pieces + 64;
  for (let depth = 0; level.length > 0; depth++) {
    let next = new Int32Array(2 * poolUsed + 16);
    let used = 0;
    const nextLevel: number[] = [];
    for (const node of level) {
      const from = start[node]!, to = end[node]!, count = to - from;
      let done = false;
      if (count > LEAF && depth < TREE_DEPTH && used <= budget) {
        const o = node * box;
        // Axes from the longest; the first whose halving separates the pieces is cut.
        let tried = 0;
        for (let attempt = 0; attempt < dim && !done; attempt++) {
          let a = -1;
          for (let k = 0; k < dim; k++) {
            if (tried & (1 << k)) continue;
            if (a < 0 || nodeBox[o + dim + k]! - nodeBox[o + k]! > nodeBox[o + dim + a]! - nodeBox[o + a]!) a = k;
          }
          tried |= 1 << a;
          const lo = nodeBox[o + a]!, hi = nodeBox[o + dim + a]!;
          const at = 0.5 * (lo + hi);
          if (!(at > lo && at < hi)) continue;
          for (let k = 0; k < box; k++) half[k] = half[box + k] = nodeBox[o + k]!;
          half[dim + a] = at;
          half[box + a] = at;
          if (used + 2 * count > next.length) next = grow(next, 2 * (used + 2 * count));
          if (above.length < count) above = new Int32Array(count);
          let nb = 0, na = 0;
          for (let j = from; j < to; j++) {
            const p = pool[j]!;
            if (boxes[p * box + dim + a]! < at) next[used + nb++] = p;
            else if (boxes[p * box + a]! > at) above[na++] = p;
            else {
              if (reaches(p, half, 0, dim)) next[used + nb++] = p;
              if (reaches(p, half, box, box + dim)) above[na++] = p;
            }
          }
          // A split must separate: line-like pieces crossing a region drop to about 3/4 per halving, while
          // capsules that cover the whole region do not drop at all, and copying them on would be waste.
          if (Math.max(nb, na) > SEPARATES * count) continue;
          next.set(above.subarray(0, na), used + nb);
          axis[node] = a;
          split[node] = at;
          const l = add(next, used, used + nb, half.subarray(0, box));
          const r = add(next, used + nb, used + nb + na, half.subarray(box));
          left[node] = l;
          right[node] = r;
          nextLevel.push(l, r);
          used += nb + na;
          done = true;
        }
      }
      if (!done) {
        start[node] = refs.length;
        for (let j = from; j < to; j++) refs.push(pool[j]!);
        end[node] = refs.length;
      }
    }
    pool = next;
    poolUsed = used;
    level = nextLevel;
  }
  return {
    nodeBox: Float64Array.from(nodeBox), axis: Int32Array.from(axis), split: Float64Array.from(split),
    left: Int32Array.from(left), right: Int32Array.from(right), start: Int32Array.from(start), end: Int32Array.from(end),
    refs: Int32Array.from(refs),
  };
}

// ——— the search ———

interface Scratch {
  q: Float64Array;
  /** Nodes to visit, and their regions' distances² when pushed (the tree is at most TREE_DEPTH deep). */
  stack: Int32Array;
  stackBound: Float64Array;
  /** Pieces whose capsule is near enough to open, their capsule distances², and q's projection on the chord. */
  open: Int32Array;
  openBound: Float64Array;
  openU: Float64Array;
  opened: number;
  /** The projection u of the last capsule measured, and of the piece being opened (Newton's first guess). */
  u: number;
  /** Candidates offered: squared distance, segment, t. */
  count: number;
  d: Float64Array;
  segmentOf: Int32Array;
  tOf: Float64Array;
  /** Smallest distance² found, the tie, and the bound (√best + tie)² beyond which anything is pruned. */
  best: number;
  tie: number;
  bound: number;
  /** The quintic's power coefficients, then per halving level its two halves and a working row (18). */
  f: Float64Array;
  beta: Float64Array;
  /** A stand-in's polish: point, C′ and C″ on the curve. */
  p: number[];
  v: number[];
  a: number[];
  /** The answer. */
  segment: number;
  t: number;
}

function makeScratch(dim: number): Scratch {
  const n = 64;
  return {
    q: new Float64Array(dim), stack: new Int32Array(2 * TREE_DEPTH + 4), stackBound: new Float64Array(2 * TREE_DEPTH + 4),
    open: new Int32Array(n), openBound: new Float64Array(n), openU: new Float64Array(n), opened: 0, u: 0,
    count: 0, d: new Float64Array(n), segmentOf: new Int32Array(n), tOf: new Float64Array(n),
    best: Infinity, tie: 0, bound: Infinity, f: new Float64Array(6), beta: new Float64Array(6 + 18 * (DEPTH + 1)),
    p: new Array<number>(dim).fill(0), v: new Array<number>(dim).fill(0), a: new Array<number>(dim).fill(0),
    segment: 0, t: 0,
  };
}

/**
 * Down the tree, q's own side first: every piece listed in a region within reach has its box, then its
 * capsule measured (which offers a point of the piece near q); those within reach are kept. Then the kept
 * pieces are opened, nearest capsule first, while they stay within the bound.
 */
function search(index: Index, sc: Scratch, qReach: number): void {
  const { dim, boxes, nodeBox, refs, left, right, seen } = index;
  const q = sc.q;
  sc.tie = 16 * Number.EPSILON * Math.max(index.reach, qReach);
  sc.best = Infinity;
  sc.bound = Infinity;
  sc.count = 0;
  sc.opened = 0;
  const stack = sc.stack, stackBound = sc.stackBound, query = ++index.query;
  let top = 0;
  stack[top] = 0;
  stackBound[top++] = boxDistance(nodeBox, 0, dim, q);
  while (top > 0) {
    --top;
    // The bound may have tightened since this region was pushed.
    if (stackBound[top]! > sc.bound) continue;
    const node = stack[top]!;
    const l = left[node]!;
    if (l < 0) {
      for (let j = index.start[node]!; j < index.end[node]!; j++) {
        const piece = refs[j]!;
        if (seen[piece] === query) continue;
        seen[piece] = query;
        if (boxDistance(boxes, piece, dim, q) > sc.bound) continue;
        const lb = capsule(index, sc, piece);
        if (lb > sc.bound) continue;
        if (sc.opened === sc.open.length) {
          const open = new Int32Array(2 * sc.opened), bound = new Float64Array(2 * sc.opened), u = new Float64Array(2 * sc.opened);
          open.set(sc.open);
          bound.set(sc.openBound);
          u.set(sc.openU);
          sc.open = open;
          sc.openBound = bound;
          sc.openU = u;
        }
        sc.open[sc.opened] = piece;
        sc.openU[sc.opened] = sc.u;
        sc.openBound[sc.opened++] = lb;
      }
      continue;
    }
    const r = right[node]!;
    const nearL = q[index.axis[node]!]! <= index.split[node]!;
    const far = nearL ? r : l, near = nearL ? l : r;
    const df = boxDistance(nodeBox, far, dim, q), dn = boxDistance(nodeBox, near, dim, q);
    if (df <= sc.bound) { stack[top] = far; stackBound[top++] = df; }
    if (dn <= sc.bound) { stack[top] = near; stackBound[top++] = dn; }
  }
  // Open the kept pieces, nearest capsule first (insertion sort: there are few).
  const open = sc.open, lbs = sc.openBound, us = sc.openU;
  for (let i = 1; i < sc.opened; i++) {
    const piece = open[i]!, lb = lbs[i]!, u = us[i]!;
    let j = i - 1;
    for (; j >= 0 && lbs[j]! > lb; j--) {
      open[j + 1] = open[j]!;
      lbs[j + 1] = lbs[j]!;
      us[j + 1] = us[j]!;
    }
    open[j + 1] = piece;
    lbs[j + 1] = lb;
    us[j + 1] = u;
  }
  for (let i = 0; i < sc.opened && lbs[i]! <= sc.bound; i++) {
    sc.u = us[i]!;
    interior(index, sc, open[i]!);
  }
  // The earliest candidate within the tie of the best.
  const limit = sc.bound;
  let segment = -1, t = 0;
  for (let i = 0; i < sc.count; i++) {
    if (!(sc.d[i]! <= limit)) continue;
    const si = sc.segmentOf[i]!, ti = sc.tOf[i]!;
    if (segment < 0 || si < segment || (si === segment && ti < t)) {
      segment = si;
      t = ti;
    }
  }
  sc.segment = segment;
  sc.t = t;
}

/** Squared distance from q to box b (min corner then max corner, 2·dim values each) of `boxes`. */
function boxDistance(boxes: Float64Array, b: number, dim: number, q: Float64Array): number {
  const o = b * 2 * dim;
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    const v = q[k]!;
    const lo = boxes[o + k]!, hi = boxes[o + dim + k]!;
    const e = v < lo ? lo - v : v > hi ? v - hi : 0;
    sum += e * e;
  }
  return sum;
}

/** Records a candidate at squared distance d2 and tightens the bound. */
function offer(sc: Scratch, d2: number, segment: number, t: number): void {
  if (d2 < sc.best) {
    sc.best = d2;
    const reach = Math.sqrt(d2) + sc.tie;
    sc.bound = reach * reach;
  }
  if (d2 > sc.bound) return;
  if (sc.count === sc.d.length) {
    const n = 2 * sc.count;
    const d = new Float64Array(n), sg = new Int32Array(n), tt = new Float64Array(n);
    d.set(sc.d);
    sg.set(sc.segmentOf);
    tt.set(sc.tOf);
    sc.d = d;
    sc.segmentOf = sg;
    sc.tOf = tt;
  }
  sc.d[sc.count] = d2;
  sc.segmentOf[sc.count] = segment;
  sc.tOf[sc.count++] = t;
}

/** The segment's t at τ of a piece (its ends exactly). */
function tAt(index: Index, piece: number, tau: number): number {
  const t0 = index.t0[piece]!, t1 = index.t1[piece]!;
  return tau <= 0 ? t0 : tau >= 1 ? t1 : t0 + (t1 - t0) * tau;
}

/**
 * A piece's lower bound, (distance from q to its chord − the capsule's radius)² (0 inside); and, as an upper
 * bound, the piece's point at q's projection u on the chord is offered as a candidate.
 */
function capsule(index: Index, sc: Scratch, piece: number): number {
  const { dim, coef, chords } = index;
  const q = sc.q, c = piece * 4 * dim, h = piece * (dim + 2);
  let along = 0;
  for (let k = 0; k < dim; k++) along += (q[k]! - coef[c + k]!) * chords[h + k]!;
  const u = Math.min(1, Math.max(0, along * chords[h + dim]!));
  sc.u = u;
  let d2 = 0, e2 = 0;
  for (let k = 0; k < dim; k++) {
    const A = coef[c + k]!;
    const e = q[k]! - A - u * chords[h + k]!;
    d2 += e * e;
    const p = A + u * (coef[c + dim + k]! + u * (coef[c + 2 * dim + k]! + u * coef[c + 3 * dim + k]!));
    e2 += (p - q[k]!) * (p - q[k]!);
  }
  if (index.standIns) polish(index, sc, piece, tAt(index, piece, u), false);
  else offer(sc, e2, index.segmentOf[piece]!, tAt(index, piece, u));
  const gap = Math.sqrt(d2) - chords[h + dim + 1]!;
  return gap > 0 ? gap * gap : 0;
}

/** Every interior local minimum of |P(τ) − q|² on a piece, and its ends, offered as candidates. */
function interior(index: Index, sc: Scratch, piece: number): void {
  const { dim, coef } = index;
  const q = sc.q, c = piece * 4 * dim;
  let f0 = 0, f1 = 0, f2 = 0, f3 = 0, f4 = 0, f5 = 0, e0 = 0, e1 = 0;
  for (let k = 0; k < dim; k++) {
    const E = coef[c + k]! - q[k]!, B = coef[c + dim + k]!, C = coef[c + 2 * dim + k]!, D = coef[c + 3 * dim + k]!;
    f0 += E * B;
    f1 += 2 * E * C + B * B;
    f2 += 3 * (E * D + B * C);
    f3 += 4 * B * D + 2 * C * C;
    f4 += 5 * C * D;
    f5 += 3 * D * D;
    const end = E + B + C + D;
    e0 += E * E;
    e1 += end * end;
  }
  if (index.standIns) {
    polish(index, sc, piece, tAt(index, piece, 0), false);
    polish(index, sc, piece, tAt(index, piece, 1), false);
  } else {
    const segment = index.segmentOf[piece]!;
    offer(sc, e0, segment, tAt(index, piece, 0));
    offer(sc, e1, segment, tAt(index, piece, 1));
  }
  const f = sc.f, beta = sc.beta;
  f[0] = f0; f[1] = f1; f[2] = f2; f[3] = f3; f[4] = f4; f[5] = f5;
  // Bernstein coefficients of f on [0, 1]: β_i = Σ_{j ≤ i} C(i, j) / C(5, j) · f_j.
  beta[0] = f0;
  beta[1] = f0 + f1 / 5;
  beta[2] = f0 + (2 * f1) / 5 + f2 / 10;
  beta[3] = f0 + (3 * f1) / 5 + (3 * f2) / 10 + f3 / 10;
  beta[4] = f0 + (4 * f1) / 5 + (6 * f2) / 10 + (4 * f3) / 10 + f4 / 5;
  beta[5] = f0 + f1 + f2 + f3 + f4 + f5;
  isolate(index, sc, piece, 0, 0, 1, 0);
}

/**
 * Every interval of [lo, hi] in which the quintic with Bernstein coefficients sc.beta[at … at + 5] turns
 * from negative to positive once (a minimum of the distance), or a cluster of roots that DEPTH halvings did
 * not separate, has its root found and offered.
 */
function isolate(index: Index, sc: Scratch, piece: number, at: number, lo: number, hi: number, depth: number): void {
  const beta = sc.beta;
  let changes = 0, first = 0, sign = 0;
  for (let i = at; i < at + 6; i++) {
    const b = beta[i]!;
    const s = b > 0 ? 1 : b < 0 ? -1 : 0;
    if (s === 0 || s === sign) continue;
    if (sign !== 0) changes++;
    else first = s;
    sign = s;
  }
  if (changes === 0 || (changes === 1 && first > 0)) return;
  if (changes === 1 || depth >= DEPTH) {
    minimum(index, sc, piece, lo, hi);
    return;
  }
  // de Casteljau at the middle: the left half's coefficients are the first entry of each row of the
  // triangle, the right half's the last. Level `depth` keeps its halves and its working row in 18 slots.
  const l = 6 + 18 * depth, r = l + 6, w = l + 12;
  for (let j = 0; j < 6; j++) beta[w + j] = beta[at + j]!;
  for (let row = 0; row < 6; row++) {
    beta[l + row] = beta[w]!;
    beta[r + 5 - row] = beta[w + 5 - row]!;
    for (let j = 0; j < 5 - row; j++) beta[w + j] = 0.5 * (beta[w + j]! + beta[w + j + 1]!);
  }
  const mid = 0.5 * (lo + hi);
  isolate(index, sc, piece, l, lo, mid, depth + 1);
  // A root exactly at the split is in neither half's sign changes.
  if (beta[l + 5] === 0) minimum(index, sc, piece, mid, mid);
  isolate(index, sc, piece, r, mid, hi, depth + 1);
}

/** The minimum of the distance in [lo, hi] of a piece (f turns from − to + there), offered. */
function minimum(index: Index, sc: Scratch, piece: number, lo: number, hi: number): void {
  const tau = root(sc.f, lo, hi, sc.u);
  if (index.standIns) {
    polish(index, sc, piece, tAt(index, piece, tau), true);
    return;
  }
  const { dim, coef } = index;
  const q = sc.q, c = piece * 4 * dim;
  let d2 = 0;
  for (let k = 0; k < dim; k++) {
    const e = coef[c + k]! - q[k]! + tau * (coef[c + dim + k]! + tau * (coef[c + 2 * dim + k]! + tau * coef[c + 3 * dim + k]!));
    d2 += e * e;
  }
  offer(sc, d2, index.segmentOf[piece]!, tAt(index, piece, tau));
}

/**
 * A root of the quintic f (power coefficients) in [lo, hi], by Newton's method kept in the bracket, from
 * `guess` when it lies inside (q's projection on the chord, close to the root on a flat piece).
 */
function root(f: Float64Array, lo: number, hi: number, guess: number): number {
  const f0 = f[0]!, f1 = f[1]!, f2 = f[2]!, f3 = f[3]!, f4 = f[4]!, f5 = f[5]!;
  const value = (x: number) => f0 + x * (f1 + x * (f2 + x * (f3 + x * (f4 + x * f5))));
  let flo = value(lo), fhi = value(hi);
  if (!(flo < 0 && fhi > 0)) {
    // An end where f is 0 (a root there as well, such as where a straight piece stops: f = (P − q)·P′ with
    // P′ = 0) or that rounding put on the wrong side: bracket the crossing from − to + between samples.
    let a = lo, fa = flo, found = false;
    for (let i = 1; i <= 32 && !found; i++) {
      const x = lo + ((hi - lo) * i) / 32, fx = value(x);
      if (fa < 0 && fx > 0) { lo = a; hi = x; flo = fa; fhi = fx; found = true; }
      a = x;
      fa = fx;
    }
    if (!found) return flo >= 0 ? lo : hi;
  }
  let x = guess > lo && guess < hi ? guess : lo - (flo * (hi - lo)) / (fhi - flo);
  for (let i = 0; i < 100; i++) {
    const fx = value(x);
    if (fx === 0) return x;
    if (fx < 0) lo = x; else hi = x;
    const slope = f1 + x * (2 * f2 + x * (3 * f3 + x * (4 * f4 + x * 5 * f5)));
    let next = x - fx / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === x || hi - lo <= 4 * Number.EPSILON) return next;
    x = next;
  }
  return x;
}

/**
 * For a curve searched through stand-ins: the candidate at t, on the curve itself; with `iterate`, first
 * moved by Newton's method on F(t) = (C(t) − q)·C′(t), F′ = |C′|² + (C − q)·C″, inside the piece and only
 * by steps that bring it nearer.
 */
function polish(index: Index, sc: Scratch, piece: number, t: number, iterate: boolean): void {
  const { curve, dim, inv } = index;
  const { p, v, a, q } = sc;
  const segment = index.segmentOf[piece]!, ta = index.t0[piece]!, tb = index.t1[piece]!;
  const distance2 = (x: number) => {
    curve.point(segment, x, p);
    let sum = 0;
    for (let k = 0; k < dim; k++) {
      const e = p[k]! * inv - q[k]!;
      sum += e * e;
    }
    return sum;
  };
  let x = t, d2 = distance2(t);
  for (let i = 0; iterate && i < 8 && x > ta && x < tb; i++) {
    curve.derivative(segment, x, v);
    secondDerivative(curve, segment, x, a);
    let F = 0, dF = 0;
    for (let k = 0; k < dim; k++) {
      const e = p[k]! * inv - q[k]!, vk = v[k]! * inv;
      F += e * vk;
      dF += vk * vk + e * a[k]! * inv;
    }
    if (!(dF > 0)) break;
    const next = Math.min(tb, Math.max(ta, x - F / dF));
    const nd2 = distance2(next);
    if (!(nd2 < d2)) break;
    x = next;
    d2 = nd2;
  }
  offer(sc, d2, segment, x);
}
