/**
 * Offset curves (lanes, rails, roads): a 2-D curve moved a signed distance d along its left normal,
 *
 *   P(t) = C(t) + d·n(t),   n = (−T_y, T_x),   P′(t) = C′(t)·(1 − d·κ(t)),   κ = (x′y″ − y′x″) / |C′|³
 *
 * (κ signed: > 0 where the curve turns left). P is a Curve whose point and derivative are exact to rounding,
 * so arcLengthPath measures the offset's own length (∫ |C′|·|1 − dκ| dt), and closestPoint, frames and motion
 * work on it unchanged. Where 1 − dκ ≤ 0 the offset folds: it stops at a cusp and runs backwards until the
 * next one (a swallowtail). offsetCusps says where.
 */
import { checkCurve } from '../arclength/sampleTable.js';
import { arcLengthPath } from '../arclength/path.js';
import { MAX_COORDINATE, checkBetween, checkFinite, checkSegment, outFor, rangeError } from '../validate.js';
import type { Curve, MutablePoint } from '../types.js';
import { direction, secondDerivative } from './curvature.js';

export interface OffsetCurve extends Curve {
  /** The curve it is the offset of, and the signed distance (> 0: to the left of travel). */
  readonly base: Curve;
  readonly distance: number;
}

function checkPlane(fn: string, curve: unknown): Curve {
  checkCurve(fn, curve);
  if (curve.dimension !== 2) rangeError(fn, 'curve must be 2-D (an offset is along the normal of a plane curve)', curve.dimension);
  return curve;
}

/** 1 − d·κ at (segment, t), κ signed; written with |C′|, so that a stop (C′ = 0) gives −Infinity·d's sign, not NaN. */
function stretch(curve: Curve, d: number, segment: number, t: number, v: number[], a: number[]): number {
  curve.derivative(segment, t, v);
  secondDerivative(curve, segment, t, a);
  const speed = Math.hypot(v[0]!, v[1]!);
  const cross = v[0]! * a[1]! - v[1]! * a[0]!;
  if (speed === 0) return cross === 0 || d === 0 ? 1 : -Infinity;
  return 1 - (d * cross) / (speed * speed * speed);
}

/**
 * The curve at signed distance `distance` from a 2-D curve, along its left normal (to the left of the direction
 * of travel for distance > 0, to the right for < 0). Its point is C + d·n and its derivative C′·(1 − dκ), both
 * exact; where 1 − dκ ≤ 0 it folds (see offsetCusps).
 * @example
 * import { catmullRom, arcLengthPath, offset } from 'arcpace';
 * const road = catmullRom([[0, 0], [10, 0], [20, 5]]);
 * const lane = arcLengthPath(offset(road, 1.5)); // the left lane, with its own arc length
 * console.log(lane.length.toFixed(3), arcLengthPath(road).length.toFixed(3));
 */
export function offset(curve: Curve, distance: number): OffsetCurve {
  const fn = 'offset';
  const base = checkPlane(fn, curve);
  const d = checkBetween(fn, 'distance', checkFinite(fn, 'distance', distance), -MAX_COORDINATE, MAX_COORDINATE);
  const v = [0, 0], a = [0, 0], dir = [0, 0];
  const out: OffsetCurve = {
    base, distance: d, dimension: 2, segmentCount: base.segmentCount, closed: base.closed,
    ...(base.accuracy ? { accuracy: base.accuracy } : {}),
    point<O extends MutablePoint = number[]>(segment: number, t: number, into?: O): O {
      checkSegment('offset.point', 'segment', segment, base.segmentCount);
      const o = outFor('offset.point', into, 2);
      base.point(segment, t, o);
      // The direction of travel, also where the curve stands still (its limit there): see curvature.ts.
      direction(base, segment, t, dir);
      o[0] = o[0]! - d * dir[1]!;
      o[1] = o[1]! + d * dir[0]!;
      return o;
    },
    derivative<O extends MutablePoint = number[]>(segment: number, t: number, into?: O): O {
      checkSegment('offset.derivative', 'segment', segment, base.segmentCount);
      const o = outFor('offset.derivative', into, 2);
      const k = stretch(base, d, segment, t, v, a);
      if (Number.isFinite(k)) { o[0] = v[0]! * k; o[1] = v[1]! * k; return o; }
      // A stop of the base curve at a cusp (C′ = 0, C″ ∦ C‴): P′ is the limit of C′(1 − dκ) there, −d·C″ ∧ … ;
      // taken a hair inside the segment, where C′ ≠ 0.
      const h = t < 0.5 ? t + 1e-9 : t - 1e-9;
      const k2 = stretch(base, d, segment, h, v, a);
      o[0] = v[0]! * k2; o[1] = v[1]! * k2;
      return o;
    },
    segmentsAffectedBy: (index: number) => base.segmentsAffectedBy(index),
  };
  return out;
}

/**
 * Where the offset of a 2-D curve at `distance` folds: the normalized arc lengths s of the curve (its own,
 * not the offset's) at which 1 − dκ changes sign, in order. Between two of them the offset runs backwards, a
 * loop or swallowtail between two cusps; none means the offset never folds (to a scan of 256 steps a
 * segment, each crossing then found by bisection to 1e-12 in t).
 */
export function offsetCusps(curve: Curve, distance: number): number[] {
  const fn = 'offsetCusps';
  const base = checkPlane(fn, curve);
  const d = checkBetween(fn, 'distance', checkFinite(fn, 'distance', distance), -MAX_COORDINATE, MAX_COORDINATE);
  if (d === 0) return [];
  const v = [0, 0], a = [0, 0];
  const g = (segment: number, t: number) => stretch(base, d, segment, t, v, a);
  const STEPS = 256;
  const found: [number, number][] = [];
  for (let c = 0; c < base.segmentCount; c++) {
    let t0 = 0, g0 = g(c, 0);
    for (let i = 1; i <= STEPS; i++) {
      const t1 = i / STEPS, g1 = g(c, t1);
      if ((g0 > 0) !== (g1 > 0)) {
        let lo = t0, hi = t1;
        for (let k = 0; k < 60 && hi - lo > 1e-12; k++) {
          const mid = (lo + hi) / 2;
          if ((g(c, mid) > 0) === (g0 > 0)) lo = mid; else hi = mid;
        }
        found.push([c, (lo + hi) / 2]);
      }
      t0 = t1; g0 = g1;
    }
    // A curvature that jumps at a keyframe (a C¹ chain) can fold the offset there, between two segments.
    const next = c + 1 < base.segmentCount ? c + 1 : base.closed ? 0 : -1;
    if (next >= 0 && (g0 > 0) !== (g(next, 0) > 0)) found.push([c, 1]);
  }
  if (found.length === 0) return [];
  const path = arcLengthPath(base);
  return found.map(([c, t]) => path.sAt(c, t));
}
