/**
 * Shared types of the arcpace core.
 *
 * Names follow one convention throughout: `t` is the local parameter of one segment (0..1), `u` the
 * whole-curve parameter that plays every segment for the same time, `s` the normalized arc length (0..1),
 * and `time` the normalized time of a speed profile (0..1) unless a function says seconds.
 */

/** A point given to the library: any array-like of numbers, all of one dimension for the whole curve. */
export type PointLike = ArrayLike<number>;

/** Something a point can be written into: a plain array or a typed array. */
export interface MutablePoint {
  [index: number]: number;
  readonly length: number;
}

/** A piecewise curve: `segmentCount` segments, each parameterized by a local t in [0, 1]. */
export interface Curve {
  /** Number of coordinates of every point. */
  readonly dimension: number;
  /** Number of segments; segment i runs from keyframe i to keyframe i + 1 (wrapping when closed). */
  readonly segmentCount: number;
  /** True when the last segment returns to the first keyframe. */
  readonly closed: boolean;
  /** The point of `segment` at local parameter `t`; written into `out` when given. */
  point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O;
  /** dC/dt of `segment` at `t` (the velocity with respect to the local parameter). */
  derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O;
  /**
   * d²C/dt² of `segment` at `t`, for curves that know it (optional: curvature and frames otherwise take a
   * fourth-order finite difference of `derivative`). Cubic chains need none: theirs comes from their
   * coefficients.
   */
  secondDerivative?<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O;
  /**
   * The relative accuracy of `derivative` when it is itself an approximation (a finite difference, a fit), as
   * a fraction of the speed: the exact method then aims at this fraction of each segment's length (when it is
   * coarser than DEFAULTS.tolerance) instead of refining, at every row and every query, towards digits the
   * derivative does not have. Absent or 0: the derivative is exact to rounding. `graph` without
   * `{ derivative }` sets it (1e-11).
   */
  readonly accuracy?: number;
  /**
   * The segments whose shape depends on keyframe (input point) `index`, as an inclusive range
   * `[first, last]`. Used to rebuild only what a drag touched.
   */
  segmentsAffectedBy(index: number): [first: number, last: number];
}

/** A speed profile maps normalized time to normalized distance: s = distance(time). */
export interface SpeedProfile {
  /** Normalized distance travelled at normalized `time`. */
  distance(time: number): number;
  /** d(distance)/d(time) at normalized `time`; 1 means the average speed. */
  velocity(time: number): number;
}

/** Row of a sample table: the lecture's columns. */
export interface SampleRow {
  segment: number;
  t: number;
  arcLength: number;
  sample: PointLike;
}

/** Segment index and local parameter. */
export interface SegmentParam {
  segment: number;
  t: number;
}
