/**
 * Frames along a path: at count equally spaced s (ends included), the point, the unit tangent and, for a
 * 3-D curve, a normal and binormal that are rotation-minimizing — they turn with the tangent and never spin
 * round it, so they do not flip where the curvature changes sign as Frenet frames do.
 *
 * The normal is carried along by the double-reflection method (Wang, Jüttler, Zheng and Liu, "Computation
 * of Rotation Minimizing Frames", ACM Transactions on Graphics 27(1), 2008): from x_i to x_(i+1), with
 * v1 = x_(i+1) − x_i,  r_L = r_i − (2/v1·v1)(v1·r_i)·v1,  t_L = t_i − (2/v1·v1)(v1·t_i)·v1,
 * v2 = t_(i+1) − t_L,  r_(i+1) = r_L − (2/v2·v2)(v2·r_L)·v2;  binormal s = t × r. Its error is fourth order
 * in the step; the steps are at least 16 a segment (each segment's share of s, cut in 16) and halved until
 * the tangent turns by at most 0.01 rad in one, whatever count is, so the frames hardly depend on how many
 * are asked for (measured on 400 random 3-D Catmull-Rom curves: within 3.1e-8 rad of a rotation-method
 * reference beyond that reference's own error; at 0.02 rad it was 1.0e-7). A turn that
 * halving cannot resolve (a corner, or coincident points) is taken by the smallest rotation. The first
 * normal is `up` made perpendicular to the first tangent, or, without
 * `up` (or when it is parallel to the tangent), the coordinate axis least aligned with the tangent, made
 * perpendicular.
 *
 * On a closed curve the normal carried once round does not come back to where it started (the frame's
 * holonomy); the difference, an angle φ about the tangent, is spread along the curve: the frame at s is
 * turned by −φ·s, so the last frame matches the first.
 *
 * A 2-D curve's frame is its tangent and its left normal (the tangent turned by +90°). Where the curve stands
 * still the tangent is the direction it leaves in (see geometry/curvature.ts); a segment that is a single
 * point keeps the tangent of the curve before it (or after it, at the start).
 */
import type { ArcLengthPath } from '../arclength/path.js';
import { checkCurve } from '../arclength/sampleTable.js';
import { DEFAULTS } from '../defaults.js';
import type { PointLike } from '../types.js';
import { checkFinite, checkInteger, checkList, checkOptions, typeError } from '../validate.js';
import { direction } from './curvature.js';

export interface Frame {
  /** Normalized arc length of the frame. */
  s: number;
  point: number[];
  /** Unit tangent: the direction of travel. */
  tangent: number[];
  /** Unit normal, perpendicular to the tangent: rotation-minimizing in 3-D, the left normal in 2-D. */
  normal: number[];
  /** tangent × normal, for 3-D curves only. */
  binormal?: number[];
}

export interface FramesOptions {
  /** For a 3-D curve: the direction the first normal leans towards (made perpendicular to the tangent). */
  up?: PointLike;
  /**
   * For a 3-D curve: a roll (bank) in radians that turns each frame about its tangent, from the normal towards
   * the binormal: a number, a function of s, or a channel (its valueAt(s)). On a closed curve, a roll whose
   * values at s = 0 and s = 1 differ (other than by whole turns) makes a seam there.
   */
  roll?: number | ((s: number) => number) | { valueAt(s: number): number };
}

/** Steps of the double reflection: at least STEPS a segment, halved until the tangent turns by at most TURN. */
const STEPS = 16;
const TURN = 0.01;
const COS_TURN = Math.cos(TURN);
const MAX_DEPTH = 24;

/**
 * `count` frames at equal arc length (s = i / (count − 1), ends included): the point, the unit tangent and a
 * normal, rotation-minimizing in 3-D (it never spins round the tangent, as a Frenet normal does at an
 * inflection) and the left normal in 2-D; for cameras on rails, tubes and ribbons.
 *
 * @example
 * import { catmullRom, arcLengthPath, frames } from 'arcpace';
 * const path = arcLengthPath(catmullRom([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]]));
 * for (const f of frames(path, 5)) console.log(f.s, f.tangent.map((v) => v.toFixed(2)));
 */
export function frames(path: ArcLengthPath, count: number, options?: FramesOptions): Frame[] {
  const fn = 'frames';
  if (!path || typeof path !== 'object' || typeof path.pointAt !== 'function' || typeof path.paramAt !== 'function') {
    typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  }
  const curve = path.curve;
  checkCurve(fn, curve);
  const dim = curve.dimension;
  if (dim !== 2 && dim !== 3) {
    throw new RangeError(`${fn}: frames are defined for 2-D and 3-D curves, got a curve of dimension ${dim}`);
  }
  checkInteger(fn, 'count', count, 2, DEFAULTS.maxRows);
  const opts = checkOptions(fn, options);
  let up: number[] | null = null;
  if (opts.up !== undefined) {
    if (dim !== 3) throw new RangeError(`${fn}: options.up is for 3-D curves (a 2-D frame's normal is the tangent's left normal)`);
    const list = checkList(fn, 'options.up', opts.up, 'an array of 3 numbers');
    if (list.length !== 3) throw new RangeError(`${fn}: options.up must have 3 coordinates, got ${list.length}`);
    up = [0, 1, 2].map((k) => checkFinite(fn, `options.up[${k}]`, list[k]));
    if (!(Math.max(...up.map(Math.abs)) > 0)) throw new RangeError(`${fn}: options.up must not be the zero vector`);
  }

  let roll: ((s: number) => number) | null = null;
  if (opts.roll !== undefined) {
    if (dim !== 3) throw new RangeError(`${fn}: options.roll is for 3-D curves (a 2-D frame has no axis to roll about but the plane's)`);
    const r = opts.roll as FramesOptions['roll'];
    const read = typeof r === 'number' ? () => checkFinite(fn, 'options.roll', r)
      : typeof r === 'function' ? r
        : r && typeof r === 'object' && typeof r.valueAt === 'function' ? (s: number) => r.valueAt(s)
          : typeError(fn, 'options.roll must be a number, a function of s or a channel', r);
    read(0);
    roll = (s: number) => {
      const a = read(s);
      if (typeof a !== 'number' || !Number.isFinite(a)) throw new RangeError(`${fn}: options.roll at s = ${s} must be a finite number of radians, got ${String(a)}`);
      return a;
    };
  }

  const lerp = path.method === 'lerp';
  const sOf = (i: number) => (i === count - 1 ? 1 : i / (count - 1));
  const x = new Array<number>(dim).fill(0), xNext = new Array<number>(dim).fill(0);
  const t = new Array<number>(dim).fill(0), tNext = new Array<number>(dim).fill(0);
  /** Point and tangent at s; false where the curve has no direction there (a point segment). */
  const at = (s: number, p: number[], tan: number[]): boolean => {
    const param = path.paramAt(s);
    if (lerp) path.pointAt(s, p); else curve.point(param.segment, param.t, p);
    return direction(curve, param.segment, param.t, tan);
  };
  // s = 0. Should the curve have no direction there (its first segment is a point), the first tangent is
  // the first one ahead; a curve that is one point gets the x axis.
  if (!at(0, x, t)) {
    let i = 1;
    while (i < 64 * count && !at(i / (64 * count), xNext, t)) i++;
    if (i >= 64 * count) t[0] = 1;
  }

  const out: Frame[] = [];
  const frame = (s: number, p: number[], tan: number[], r: number[]) => {
    const f: Frame = { s, point: p.slice(), tangent: tan.slice(), normal: r.slice() };
    if (dim === 3) f.binormal = cross(tan, r);
    out.push(f);
  };

  if (dim === 2) {
    for (let i = 0; i < count; i++) {
      // (a point segment keeps the tangent before it)
      if (i > 0 && at(sOf(i), x, tNext)) { t[0] = tNext[0]!; t[1] = tNext[1]!; }
      frame(sOf(i), x, t, [-t[1]!, t[0]!]);
    }
    return out;
  }

  const r = firstNormal(t, up);
  const r0 = r.slice(), t0 = t.slice();
  frame(0, x, t, r);
  // From s = sa (x, t, r) to sb (xb, tb): one reflection if the tangent turns by at most TURN between them,
  // else the two halves in turn (the error of a step grows with its turning, so tight bends get short steps).
  const go = (sa: number, sb: number, xb: number[], tb: number[], depth: number): void => {
    const turns = dot(t, tb) < COS_TURN;
    if (turns && depth < MAX_DEPTH) {
      const sm = 0.5 * (sa + sb), xm = new Array<number>(3), tm = new Array<number>(3);
      if (!at(sm, xm, tm)) for (let k = 0; k < 3; k++) tm[k] = t[k]!;
      go(sa, sm, xm, tm, depth + 1);
      go(sm, sb, xb, tb, depth + 1);
      return;
    }
    // A turn that no halving resolves is a corner (or as good as one): there the rotation-minimizing frame
    // turns by the smallest rotation that takes one tangent to the other.
    if (turns) rotate(r, t, tb);
    else reflect(r, t, x, xb, tb);
    for (let k = 0; k < 3; k++) { x[k] = xb[k]!; t[k] = tb[k]!; }
  };
  const step = (sa: number, sb: number) => {
    if (!(sb > sa)) return;
    if (!at(sb, xNext, tNext)) for (let k = 0; k < 3; k++) tNext[k] = t[k]!;
    go(sa, sb, xNext.slice(), tNext.slice(), 0);
  };
  // The steps: STEPS per segment (by its share of s), and every frame asked for, in order of s.
  const starts = path.segmentStarts;
  let segment = 0, j = 1, from = 0;
  for (let i = 1; i < count; i++) {
    const target = sOf(i);
    for (;;) {
      while (segment < curve.segmentCount && j > STEPS) { segment++; j = 1; }
      if (segment >= curve.segmentCount) break;
      const node = starts[segment]! + ((starts[segment + 1]! - starts[segment]!) * j) / STEPS;
      if (node >= target) break;
      step(from, node);
      from = Math.max(from, node);
      j++;
    }
    step(from, target);
    from = target;
    frame(target, x, t, r);
  }
  if (curve.closed) spreadTwist(out, r0, t0);
  if (roll) {
    // Each frame turned about its tangent by the roll there: n cos a + b sin a, and b again t × n.
    for (const f of out) {
      const a = roll(f.s);
      if (a === 0) continue;
      const c = Math.cos(a), sn = Math.sin(a), b = f.binormal!;
      f.normal = f.normal.map((v, k) => c * v + sn * b[k]!);
      f.binormal = cross(f.tangent, f.normal);
    }
  }
  return out;
}

/** `up` (or the axis least aligned with t) made perpendicular to t and of unit length. */
function firstNormal(t: number[], up: number[] | null): number[] {
  if (up) {
    const n = perpendicular(up, t);
    if (n) return n;
  }
  let axis = 0;
  for (let k = 1; k < 3; k++) if (Math.abs(t[k]!) < Math.abs(t[axis]!)) axis = k;
  return perpendicular([0, 1, 2].map((k) => (k === axis ? 1 : 0)), t)!;
}

/** v − (v·t)·t, of unit length; null when v is (nearly) parallel to t. */
function perpendicular(v: number[], t: number[]): number[] | null {
  const scale = Math.max(...v.map(Math.abs));
  const u = v.map((c) => c / scale);
  const along = dot(u, t);
  const n = u.map((c, k) => c - along * t[k]!);
  const len = Math.hypot(...n);
  return len > 1e-9 * Math.hypot(...u) ? n.map((c) => c / len) : null;
}

/**
 * One double-reflection step (see the header): r, the normal at x with tangent t, becomes the normal at
 * xNext with tangent tNext, in place. Kept of unit length and perpendicular to tNext against rounding.
 */
function reflect(r: number[], t: number[], x: number[], xNext: number[], tNext: number[]): void {
  // A reflection does not depend on the length of its vector: each is scaled to a largest coordinate of 1
  // first, so that v·v neither underflows on a tiny curve nor overflows on a huge one.
  const v1 = scaled([xNext[0]! - x[0]!, xNext[1]! - x[1]!, xNext[2]! - x[2]!]);
  // Coincident points, or a step within the rounding of the coordinates (whose direction is noise): a
  // corner in no distance, taken by the smallest rotation (a reflection by noise would mirror the frame).
  const size = Math.max(...x.map(Math.abs), ...xNext.map(Math.abs));
  if (!v1 || Math.max(...[0, 1, 2].map((k) => Math.abs(xNext[k]! - x[k]!))) <= 1e-12 * size) {
    rotate(r, t, tNext);
    return;
  }
  const rL = r.slice(), tL = t.slice();
  const c1 = dot(v1, v1), a1 = (2 / c1) * dot(v1, r), b1 = (2 / c1) * dot(v1, t);
  for (let k = 0; k < 3; k++) { rL[k] = r[k]! - a1 * v1[k]!; tL[k] = t[k]! - b1 * v1[k]!; }
  const v2 = scaled([tNext[0]! - tL[0]!, tNext[1]! - tL[1]!, tNext[2]! - tL[2]!]);
  const a = v2 ? (2 / dot(v2, v2)) * dot(v2, rL) : 0;
  for (let k = 0; k < 3; k++) r[k] = rL[k]! - (v2 ? a * v2[k]! : 0);
  const fixed = perpendicular(r, tNext);
  if (fixed) for (let k = 0; k < 3; k++) r[k] = fixed[k]!;
}

/** r, perpendicular to t, turned by the smallest rotation that takes t to tNext (Rodrigues), in place. */
function rotate(r: number[], t: number[], tNext: number[]): void {
  const axis = cross(t, tNext);
  const sin = Math.hypot(...axis), cos = dot(t, tNext);
  if (sin > 0) {
    const u = axis.map((c) => c / sin), turn = Math.atan2(sin, cos);
    const uxr = cross(u, r), ur = dot(u, r), c = Math.cos(turn), s = Math.sin(turn);
    for (let k = 0; k < 3; k++) r[k] = r[k]! * c + uxr[k]! * s + u[k]! * ur * (1 - c);
  }
  // (sin = 0 with cos < 0 is straight back, a cusp: every axis perpendicular to t is as small a turn, and
  // r is left as it is.)
  const fixed = perpendicular(r, tNext);
  if (fixed) for (let k = 0; k < 3; k++) r[k] = fixed[k]!;
}

/**
 * On a closed curve: the angle φ from the first normal to the last one (carried to the first tangent by
 * the smallest rotation, should the curve have a corner where it closes), measured about the first tangent;
 * each frame is then turned about its own tangent by −φ·s.
 */
function spreadTwist(out: Frame[], r0: number[], t0: number[]): void {
  const last = out[out.length - 1]!;
  const carried = last.normal.slice();
  rotate(carried, last.tangent, t0);
  const phi = Math.atan2(dot(t0, cross(r0, carried)), dot(r0, carried));
  for (const f of out) {
    const theta = -phi * f.s;
    const c = Math.cos(theta), s = Math.sin(theta);
    const txr = cross(f.tangent, f.normal);
    f.normal = f.normal.map((v, k) => v * c + txr[k]! * s);
    f.binormal = cross(f.tangent, f.normal);
  }
}

/** v divided by its largest |coordinate|; null for the zero vector. */
function scaled(v: number[]): number[] | null {
  const m = Math.max(Math.abs(v[0]!), Math.abs(v[1]!), Math.abs(v[2]!));
  return m > 0 ? v.map((c) => c / m) : null;
}

function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let sum = 0;
  for (let k = 0; k < a.length; k++) sum += a[k]! * b[k]!;
  return sum;
}

function cross(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}
