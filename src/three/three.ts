/**
 * arcpace for three.js (the package's second entry, `arcpace/three`; three is an optional peer dependency and
 * the main entry never imports it).
 *
 * - ArcpaceCurve: an arcpace path as a THREE.Curve<Vector3>, for TubeGeometry, a camera rail or anything that
 *   takes a curve. Its parameter is arc length already, so getPoint(t) and getPointAt(t) are the same point,
 *   getUtoTmapping is the identity, getLength the path's exact length (three's own is 200 chords), and
 *   computeFrenetFrames gives arcpace's rotation-minimizing frames (no flip where the curvature changes sign).
 *   A 2-D path lies in the plane z = 0.
 * - fromThree: the arcpace curve that is three's CatmullRomCurve3 (or its default for a list of points):
 *   centripetal → alpha 0.5, chordal → 1, catmullrom with tension 0.5 → 0; three's ends are 'reflect'.
 */
import { Curve, Vector3 } from 'three';
import type { CatmullRomCurve3 } from 'three';
import { arcLengthPath, catmullRom, frames } from 'arcpace';
import type { ArcLengthPath, CatmullRomOptions, Curve as ArcCurve, CubicCurve } from 'arcpace';

const isPath = (x: unknown): x is ArcLengthPath =>
  !!x && typeof x === 'object' && typeof (x as ArcLengthPath).pointAt === 'function' && (x as ArcLengthPath).segmentStarts instanceof Float64Array;

/** A point of 2 or 3 coordinates, into a Vector3 (z = 0 in the plane). */
function put(target: Vector3, p: ArrayLike<number>): Vector3 {
  return target.set(p[0]!, p[1]!, p.length > 2 ? p[2]! : 0);
}

/**
 * An arcpace path as a three.js curve, parameterized by arc length: t and u are both the fraction of the
 * length, so getPointAt(u) needs no table and is exact. Pass a path (from arcLengthPath) or a curve, whose
 * exact path is made.
 *
 * @example
 * import { catmullRom } from 'arcpace';
 * import { ArcpaceCurve } from 'arcpace/three';
 * import { TubeGeometry } from 'three';
 * const rail = new ArcpaceCurve(catmullRom([[0, 0, 0], [4, 1, 0], [8, 0, 2], [12, 2, 2]]));
 * const tube = new TubeGeometry(rail, 200, 0.1, 8, false);
 * console.log(rail.getLength().toFixed(4), tube.attributes.position.count);
 */
export class ArcpaceCurve extends Curve<Vector3> {
  /** The arcpace path this curve reads. */
  readonly path: ArcLengthPath;
  readonly #scratch: number[];

  constructor(pathOrCurve: ArcLengthPath | ArcCurve) {
    super();
    if (isPath(pathOrCurve)) this.path = pathOrCurve;
    else if (pathOrCurve && typeof pathOrCurve === 'object' && typeof (pathOrCurve as ArcCurve).point === 'function') this.path = arcLengthPath(pathOrCurve);
    else throw new TypeError(`ArcpaceCurve: give an arcpace path (from arcLengthPath) or curve (from catmullRom, hermite, bezier, svgPath, polyline or graph), got ${pathOrCurve === null ? 'null' : typeof pathOrCurve}`);
    const dim = this.path.curve.dimension;
    if (dim !== 2 && dim !== 3) throw new RangeError(`ArcpaceCurve: a three.js curve is 2-D or 3-D, got a curve of ${dim} coordinates`);
    this.#scratch = new Array<number>(dim).fill(0);
    (this as { type: string }).type = 'ArcpaceCurve';
  }

  /** The point at t, the fraction of the arc length (the same as getPointAt). */
  override getPoint(t: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    return put(optionalTarget, this.path.pointAt(t, this.#scratch));
  }

  override getPointAt(u: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    return this.getPoint(u, optionalTarget);
  }

  /** The unit tangent at t (the fraction of the arc length). */
  override getTangent(t: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    return put(optionalTarget, this.path.tangentAt(t, this.#scratch));
  }

  override getTangentAt(u: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    return this.getTangent(u, optionalTarget);
  }

  /** The path's length, exact with the exact method (three's Curve sums 200 chords). */
  override getLength(): number {
    return this.path.length;
  }

  /** Arc length at divisions + 1 equal steps of t: equal steps of the length, by construction. */
  override getLengths(divisions: number = this.arcLengthDivisions): number[] {
    const L = this.path.length, out: number[] = [];
    for (let i = 0; i <= divisions; i++) out.push(i === divisions ? L : (L * i) / divisions);
    return out;
  }

  /** The identity: t is arc length already. With `distance` (curve units), distance / length. */
  override getUtoTmapping(u: number, distance: number | null = null): number {
    if (distance) return this.path.length > 0 ? Math.min(1, Math.max(0, distance / this.path.length)) : 0;
    return u;
  }

  override updateArcLengths(): void {}

  /**
   * segments + 1 frames at equal arc length: arcpace's rotation-minimizing frames (for a closed path spread
   * to meet at the end), as three's TubeGeometry and camera rails take them. A 2-D path's normal is its left
   * normal in z = 0 and its binormal +z.
   */
  override computeFrenetFrames(segments: number, closed = false): { tangents: Vector3[]; normals: Vector3[]; binormals: Vector3[] } {
    void closed; // the path knows whether it is closed
    const list = frames(this.path, Math.max(2, segments + 1));
    const tangents: Vector3[] = [], normals: Vector3[] = [], binormals: Vector3[] = [];
    for (const f of list) {
      const t = put(new Vector3(), f.tangent), n = put(new Vector3(), f.normal);
      tangents.push(t);
      normals.push(n);
      binormals.push(f.binormal ? put(new Vector3(), f.binormal) : new Vector3().crossVectors(t, n));
    }
    return { tangents, normals, binormals };
  }

  override clone(): this {
    return new (this.constructor as new (p: ArcLengthPath) => this)(this.path).copy(this);
  }
}

/** The points of a CatmullRomCurve3 or a list of Vector3 (or {x, y, z}), as arcpace's [x, y, z]. */
function pointsOf(fn: string, list: ArrayLike<unknown>): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < list.length; i++) {
    const p = list[i] as { x?: unknown; y?: unknown; z?: unknown } | null;
    if (!p || typeof p !== 'object' || typeof p.x !== 'number' || typeof p.y !== 'number') {
      throw new TypeError(`${fn}: points[${i}] must be a three.js Vector3 (or { x, y, z }), got ${p === null ? 'null' : typeof p}`);
    }
    out.push([p.x, p.y, typeof p.z === 'number' ? p.z : 0]);
  }
  return out;
}

/**
 * The arcpace curve that matches a three.js CatmullRomCurve3 (its points, closed, curveType and tension), or,
 * for a list of Vector3, three's default for them (open, centripetal). centripetal is alpha 0.5, chordal 1, and
 * catmullrom with tension 0.5 is uniform (alpha 0); another tension has no arcpace equivalent (a RangeError).
 * three's ends are 'reflect'. The two curves agree to about 1e-14 of their size, except next to two points
 * closer than three's safety check for repeated points (a knot interval under 1e-4: 1e-8 apart centripetal,
 * 1e-4 chordal), where three puts other intervals in and arcpace keeps the true ones.
 *
 * @example
 * import { arcLengthPath } from 'arcpace';
 * import { fromThree } from 'arcpace/three';
 * import { CatmullRomCurve3, Vector3 } from 'three';
 * const three = new CatmullRomCurve3([new Vector3(0, 0, 0), new Vector3(1, 2, 0), new Vector3(3, 1, 1)]);
 * const curve = fromThree(three);
 * console.log(arcLengthPath(curve).length.toFixed(6), three.getLength().toFixed(6));
 */
export function fromThree(source: CatmullRomCurve3 | ArrayLike<Vector3 | { x: number; y: number; z?: number }>): CubicCurve {
  const fn = 'fromThree';
  if (source && typeof source === 'object' && 'points' in source && Array.isArray((source as CatmullRomCurve3).points)) {
    const c = source as CatmullRomCurve3;
    const type = c.curveType ?? 'centripetal';
    let alpha: number;
    if (type === 'centripetal') alpha = 0.5;
    else if (type === 'chordal') alpha = 1;
    else if (type === 'catmullrom') {
      if (c.tension !== 0.5) throw new RangeError(`${fn}: a catmullrom curve of tension ${c.tension} has no arcpace equivalent (arcpace's uniform Catmull-Rom is tension 0.5)`);
      alpha = 0;
    } else throw new RangeError(`${fn}: curveType must be 'centripetal', 'chordal' or 'catmullrom', got ${JSON.stringify(type)}`);
    const options: CatmullRomOptions = { alpha, ends: 'reflect', closed: !!c.closed };
    return catmullRom(pointsOf(fn, c.points), options);
  }
  if (!source || typeof source !== 'object' || typeof (source as ArrayLike<unknown>).length !== 'number') {
    throw new TypeError(`${fn}: give a three.js CatmullRomCurve3 or a list of Vector3, got ${source === null ? 'null' : typeof source}`);
  }
  return catmullRom(pointsOf(fn, source as ArrayLike<unknown>), { alpha: 0.5, ends: 'reflect' });
}
