/**
 * An arc-length parameterized path: s ∈ [0, 1] (normalized distance along the curve) → point.
 *
 *   'lerp'   Method 1 of the lecture: chords between table samples.
 *   'spline' Method 2 of the lecture: t′ from the table, then the spline itself.
 *   'exact'  The table holds true arc lengths (adaptive Gauss–Kronrod, Guenter & Parent 1990); t′ is then
 *            refined by Newton's method on L(t) − s·length = 0, whose derivative is the speed |C'(t)|, kept
 *            inside the table's bracket by bisection when a step would leave it (Eberly, "Moving Along a
 *            Curve with Specified Speed", 2008). See pathIndex.ts for the index and the Newton step.
 *
 * A path keeps its own compact index (pathIndex.ts), not the lecture's table: `path.table` is made from the
 * index when read, a new table at every read, so nothing written into it reaches the path.
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, MutablePoint, SegmentParam } from '../types.js';
import { cubicPoint, norm } from '../curves/cubicCurve.js';
import { checkInteger, checkOptions, checkSegment, clampUnit, outFor, rangeError, show, typeError } from '../validate.js';
import { carriers } from './carry.js';
import { checkPoint } from './lookup.js';
import { nonFinite } from './quadrature.js';
import { checkCurve, type SampleTable } from './sampleTable.js';
import {
  buildIndex, HIT, indexBytes, lerpAt, localOf, sOf, segmentBasesOf, segmentStartsOf, tableOf, tAt, updateIndex, type Method, type PathIndex,
} from './pathIndex.js';
import { curvature, tangentAngle } from '../geometry/curvature.js';

export type { Method };

export interface ArcLengthPathOptions {
  /** 'exact' (default), 'spline' (Method 2) or 'lerp' (Method 1). */
  method?: Method;
  /** Rows per segment of the table, default 16. */
  samplesPerSegment?: number;
}

export interface ArcLengthPath {
  readonly curve: Curve;
  readonly method: Method;
  /** Length of the curve: exact for 'exact', the sum of chords for the lecture's methods. */
  readonly length: number;
  /** Rows per segment of the path's table. */
  readonly samplesPerSegment: number;
  /**
   * The lecture's table of the path (with segment ends), made from the path's index when read: a new table
   * at every read, O(rows), so read it once into a local.
   */
  readonly table: SampleTable;
  /**
   * Normalized arc length at the start of each segment (keyframe), and 1 at the end: segmentCount + 1 values.
   * A new array at every read, O(segments); `sAt(k, 0)` is the same number in O(log segments).
   */
  readonly segmentStarts: Float64Array;
  /** The point at normalized arc length s (clamped to [0, 1]). */
  pointAt<O extends MutablePoint = number[]>(s: number, out?: O): O;
  /** Segment and local t at normalized arc length s. */
  paramAt(s: number): SegmentParam;
  /** Unit tangent at s (zero where the curve stands still). */
  tangentAt<O extends MutablePoint = number[]>(s: number, out?: O): O;
  /** Normalized arc length at (segment, t): the forward map, inverse of paramAt. */
  sAt(segment: number, t: number): number;
  /** Curvature κ ≥ 0 at s, in any dimension (Infinity at a cusp; see geometry/curvature.ts). */
  curvatureAt(s: number): number;
  /** Angle in radians of the direction of travel at s, for 2-D curves (a RangeError otherwise). */
  angleAt(s: number): number;
  /**
   * The point `distance` curve units along the path from its start, 0 … length (pointAt takes a fraction of
   * the length instead). A distance past either end by more than 1e-9 of the length is a RangeError, not
   * clamped, so metres passed where a fraction was meant, or the reverse, show at once.
   */
  pointAtDistance<O extends MutablePoint = number[]>(distance: number, out?: O): O;
  /** The unit tangent `distance` curve units from the start (as pointAtDistance). */
  tangentAtDistance<O extends MutablePoint = number[]>(distance: number, out?: O): O;
}


/**
 * A curve reparameterized by arc length: `path.pointAt(s)` for s from 0 (the start) to 1 (the end) at equal
 * distances along it, `path.length` in curve units. The default method, 'exact', integrates the speed
 * (adaptive Gauss–Kronrod) and inverts it by Newton's method, to about 1e-13 of each segment's length; 'lerp'
 * and 'spline' are the lecture's Method 1 and Method 2 on a table of `samplesPerSegment` rows a segment.
 *
 * @example
 * import { catmullRom, arcLengthPath } from 'arcpace';
 * const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1], [4, 3]]));
 * const p = path.pointAt(0.5); // halfway along, by distance
 * console.log(path.length.toFixed(3), p.map((v) => v.toFixed(3)));
 */
export function arcLengthPath(curve: Curve, options?: ArcLengthPathOptions): ArcLengthPath {
  const fn = 'arcLengthPath';
  checkCurve(fn, curve);
  const opts = checkOptions(fn, options);
  const method = (opts.method ?? DEFAULTS.method) as Method;
  if (method !== 'lerp' && method !== 'spline' && method !== 'exact') {
    throw new RangeError(`${fn}: options.method must be 'lerp', 'spline' or 'exact', got ${show(method)}`);
  }
  const samplesPerSegment = opts.samplesPerSegment === undefined ? DEFAULTS.samplesPerSegment
    : checkInteger(fn, 'options.samplesPerSegment', opts.samplesPerSegment, 1, DEFAULTS.maxSamplesPerSegment);
  const rows = curve.segmentCount * (samplesPerSegment + 1);
  if (rows > DEFAULTS.maxRows) {
    throw new RangeError(`${fn}: ${curve.segmentCount} segments × ${samplesPerSegment} samples per segment make ${rows} rows, more than the ${DEFAULTS.maxRows} a table may hold`);
  }
  return makePath(buildIndex(fn, curve, method, samplesPerSegment));
}

/**
 * The same path for a curve whose segments first … last changed (a dragged keyframe: curve.segmentsAffectedBy),
 * resampling only those, in O(changed segments + log segments). first > last wraps round a closed curve. The
 * path given stays as it was.
 */
export function updateArcLengthPath(path: ArcLengthPath, curve: Curve, first: number, last: number): ArcLengthPath {
  const fn = 'updateArcLengthPath';
  // Only a path made here (a copy of its fields, { ...path }, is not one).
  if (!(path instanceof Path)) typeError(fn, 'path must be an ArcLengthPath (from arcLengthPath)', path);
  const ix = indexOf(path);
  checkCurve(fn, curve);
  if (curve.segmentCount !== ix.count || curve.dimension !== ix.dim) {
    throw new RangeError(`${fn}: the curve has ${curve.segmentCount} segments of dimension ${curve.dimension}, the path ${ix.count} of dimension ${ix.dim}`);
  }
  checkInteger(fn, 'first', first, 0, ix.count - 1);
  checkInteger(fn, 'last', last, 0, ix.count - 1);
  const next = makePath(updateIndex(fn, ix, curve, first, last));
  for (const carry of carriers) carry(path.curve, curve, first, last);
  return next;
}


/** Reads a path's private index: set by Path's static block, the only reader outside the class. */
let indexOf: (path: Path) => PathIndex;

function makePath(ix: PathIndex): ArcLengthPath {
  return Object.freeze(new Path(ix));
}

/**
 * A class, not an object literal: a literal with getters costs about 3 µs per path in V8 (its accessors
 * are made per object), a class's getters live on its prototype. The methods are the instance's own
 * closures, so they can be passed around unbound as before.
 */
class Path implements ArcLengthPath {
  readonly curve: Curve;
  readonly method: Method;
  readonly length: number;
  readonly samplesPerSegment: number;
  readonly pointAt: ArcLengthPath['pointAt'];
  readonly paramAt: ArcLengthPath['paramAt'];
  readonly tangentAt: ArcLengthPath['tangentAt'];
  readonly sAt: ArcLengthPath['sAt'];
  readonly curvatureAt: ArcLengthPath['curvatureAt'];
  readonly angleAt: ArcLengthPath['angleAt'];
  readonly pointAtDistance: ArcLengthPath['pointAtDistance'];
  readonly tangentAtDistance: ArcLengthPath['tangentAtDistance'];
  readonly #ix: PathIndex;

  constructor(ix: PathIndex) {
    const { curve, dim, method } = ix;
    this.#ix = ix;
    this.curve = curve;
    this.method = method;
    this.length = ix.total;
    this.samplesPerSegment = ix.n;
    this.pointAt = <O extends MutablePoint = number[]>(s: number, out?: O): O => {
      const o = outFor('pointAt', out, dim);
      if (method === 'lerp') return lerpAt(ix, clampUnit('pointAt', 's', s), o) as O;
      const t = paramT(ix, 'pointAt', s);
      return evaluate(ix, 'pointAt', HIT.segment, t, o) as O;
    };
    this.paramAt = (s: number): SegmentParam => {
      const t = paramT(ix, 'paramAt', s);
      return { segment: HIT.segment, t };
    };
    this.tangentAt = <O extends MutablePoint = number[]>(s: number, out?: O): O => {
      const o = outFor('tangentAt', out, dim);
      const t = paramT(ix, 'tangentAt', s);
      const segment = HIT.segment;
      curve.derivative(segment, t, o);
      const len = norm(o, dim);
      if (!(len < Infinity)) nonFinite('tangentAt', 'derivative', segment, t, o, dim);
      for (let d = 0; d < dim; d++) o[d] = len > 0 ? o[d]! / len : 0;
      return o;
    };
    this.sAt = (segment: number, t: number): number => {
      checkSegment('sAt', 'segment', segment, ix.count);
      const tt = clampUnit('sAt', 't', t);
      if (ix.lengths) ix.lengths.name = 'sAt';
      return sOf(ix, segment, tt);
    };
    this.curvatureAt = (s: number): number => {
      const t = paramT(ix, 'curvatureAt', s);
      return curvature(curve, HIT.segment, t);
    };
    this.angleAt = (s: number): number => {
      const t = paramT(ix, 'angleAt', s);
      return tangentAngle('angleAt', curve, HIT.segment, t);
    };
    const length = this.length;
    this.pointAtDistance = <O extends MutablePoint = number[]>(distance: number, out?: O): O => this.pointAt(fractionOf('pointAtDistance', distance, length), out);
    this.tangentAtDistance = <O extends MutablePoint = number[]>(distance: number, out?: O): O => this.tangentAt(fractionOf('tangentAtDistance', distance, length), out);
  }

  get table(): SampleTable {
    return tableOf(this.#ix);
  }

  get segmentStarts(): Float64Array {
    return segmentStartsOf(this.#ix);
  }

  static {
    // The only reader of a path's index from outside the class; not reachable from a path itself.
    indexOf = (path) => path.#ix;
  }
}

/** The fraction of the length at `distance` curve units, checked: within 1e-9 of the length past an end is the end. */
function fractionOf(fn: string, distance: number, length: number): number {
  if (typeof distance !== 'number') typeError(fn, 'distance must be a number of curve units', distance);
  const slack = 1e-9 * length;
  if (!(distance >= -slack && distance <= length + slack)) {
    rangeError(fn, `distance must be from 0 to the path's length, ${show(length)} curve units (pointAt takes a fraction of the length, 0 to 1)`, distance);
  }
  return length > 0 ? Math.min(1, Math.max(0, distance / length)) : 0;
}

/** t at s (checked for `fn`), with the segment in HIT.segment; a custom curve's errors name `fn`. */
function paramT(ix: PathIndex, fn: string, s: number): number {
  if (ix.lengths) ix.lengths.name = fn;
  return tAt(ix, clampUnit(fn, 's', s));
}

/** The point at (segment, t) into o: the cubic's own, or a custom curve's, checked for being finite. */
function evaluate(ix: PathIndex, fn: string, segment: number, t: number, o: MutablePoint): MutablePoint {
  if (ix.cubic) return cubicPoint(ix.cubic, segment, t, o);
  ix.curve.point(segment, t, o);
  checkPoint(fn, o, ix.dim, segment, t);
  return o;
}

/**
 * Internal (for plans, not exported by the package): a segment's arc length from its start to t, in curve
 * units, the same number in every path holding that segment (see localOf); and every segment's start, in
 * curve units, with the total last.
 */
export function localLength(path: ArcLengthPath, segment: number, t: number): number {
  return localOf(indexOf(path as Path), segment, t);
}
export function segmentBases(path: ArcLengthPath): Float64Array {
  return segmentBasesOf(indexOf(path as Path));
}

/** Payload bytes of a path's index (internal: for the benchmark, not exported by the package). */
export function pathBytes(path: ArcLengthPath): number {
  return indexBytes(indexOf(path as Path));
}
