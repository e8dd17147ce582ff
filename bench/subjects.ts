/**
 * The libraries under test, each behind the same small interface, configured like with like: uniform
 * Catmull-Rom everywhere (three.js: curveType 'catmullrom', tension 0.5; curve-interpolator: tension 0,
 * alpha 0; arcpace: alpha 0), with the ends each library actually uses (three.js and curve-interpolator
 * reflect: their first segment uses 2·p0 − p1). arcpace is measured with ends: 'reflect' next to its peers,
 * and once more at its own defaults (the lecture's duplicated ends).
 *
 * Every query loop is written out inside its own adapter so that each library's call site stays
 * monomorphic and no library pays for another's.
 */
import { CatmullRomCurve3, Vector3 } from 'three';
import { CurveInterpolator } from 'curve-interpolator';
import { arcLengthPath, catmullRom, type ArcLengthPath, type Method } from 'arcpace';
// Internal, not in the package's API: the payload bytes of a path's own index.
import { pathBytes } from '../src/core/arclength/path.js';
import type { Point2 } from './curves.js';
import type { Ends } from './reference.js';

export type Library = 'three.js' | 'curve-interpolator' | 'arcpace';
export type Budget = 'default' | 16 | 64;

export interface Param {
  segment: number;
  t: number;
}

/** A library's table, built for one curve and ready to query. */
export interface Built {
  /** The total length the library reports. */
  readonly length: number;
  /** The point at normalized distance u, as the library returns it. */
  pointAt(u: number, out: number[]): number[];
  /** Where on the curve the library evaluates for u (segment and local t). */
  param(u: number): Param;
  /** The library's own curve at (segment, t), to check that the reference is the curve it draws. */
  curveAt(segment: number, t: number, out: number[]): number[];
  /** Bytes of what the library keeps to answer queries (payload: 8 bytes a number, byteLength for typed arrays). */
  memoryBytes(): number;
  /** pointAt over every u, into one reused output; returns a checksum so the work cannot be optimized away. */
  queryLoop(us: Float64Array): number;
}

export interface Subject {
  /** Stable key, e.g. "three.js/16". */
  readonly id: string;
  readonly library: Library;
  readonly budget: Budget;
  readonly method: Method | null;
  readonly ends: Ends;
  /** What the row is, for the table. */
  readonly setting: string;
  /** Converts keyframes to the library's input (outside the timed build), returns the builder. */
  prepare(keyframes: readonly Point2[]): () => Built;
}

// ---------------------------------------------------------------------------------------------- three.js

function threeSubject(budget: Budget): Subject {
  return {
    id: `three.js/${budget}`,
    library: 'three.js',
    budget,
    method: null,
    ends: 'reflect',
    setting: budget === 'default' ? 'default: 200 chords for the whole curve' : `${budget} chords per segment`,
    prepare(keyframes) {
      const vectors = keyframes.map(([x, y]) => new Vector3(x, y, 0));
      return () => buildThree(vectors, budget);
    },
  };
}

function buildThree(vectors: Vector3[], budget: Budget): Built {
  const curve = new CatmullRomCurve3(vectors, false, 'catmullrom', 0.5);
  const segments = vectors.length - 1;
  if (budget !== 'default') curve.arcLengthDivisions = budget * segments;
  const lengths = curve.getLengths();
  const l = vectors.length;
  const v = new Vector3();
  const toParam = (T: number): Param => {
    // three.js's own indexing in CatmullRomCurve3.getPoint.
    const p = (l - 1) * T;
    let i = Math.floor(p);
    let w = p - i;
    if (w === 0 && i === l - 1) { i = l - 2; w = 1; }
    return { segment: i, t: w };
  };
  return {
    length: lengths[lengths.length - 1]!,
    pointAt(u, out) {
      curve.getPointAt(u, v);
      out[0] = v.x; out[1] = v.y;
      return out;
    },
    // A distance of 0 is falsy there: the mapping uses u, as getPointAt does.
    param: (u) => toParam(curve.getUtoTmapping(u, 0)),
    curveAt(segment, t, out) {
      curve.getPoint((segment + t) / (l - 1), v);
      out[0] = v.x; out[1] = v.y;
      return out;
    },
    memoryBytes: () => curve.getLengths().length * 8,
    queryLoop(us) {
      const target = new Vector3();
      let acc = 0;
      for (let i = 0; i < us.length; i++) {
        curve.getPointAt(us[i]!, target);
        acc += target.x + target.y;
      }
      return acc;
    },
  };
}

// ------------------------------------------------------------------------------------ curve-interpolator

/** The parts of curve-interpolator's internals the benchmark reads (table size, forcing its lazy tables). */
interface MapperInternals {
  arcLengths: number[];
  getSamples?: (idx: number) => [number[], number[], number[], number[]];
  _cache: { samples?: Map<number, number[][]> | null };
}

function interpolatorSubject(budget: Budget): Subject {
  return {
    id: `curve-interpolator/${budget}`,
    library: 'curve-interpolator',
    budget,
    method: null,
    ends: 'reflect',
    setting: budget === 'default'
      ? 'default: 24-point Gauss–Legendre, 21-sample cubic inverse per segment'
      : `24-point Gauss–Legendre, ${budget + 1}-sample cubic inverse per segment`,
    prepare(keyframes) {
      const points = keyframes.map(([x, y]) => [x, y]);
      return () => buildInterpolator(points, budget);
    },
  };
}

function buildInterpolator(points: number[][], budget: Budget): Built {
  const options = budget === 'default'
    ? { tension: 0, alpha: 0 }
    : { tension: 0, alpha: 0, numericalInverseSamples: budget + 1 };
  const interp = new CurveInterpolator(points, options);
  const mapper = interp._curveMapper as unknown as MapperInternals;
  const segments = points.length - 1;
  // Its tables are lazy (the segment lengths on first use, each segment's inverse samples on the first query
  // inside it): build them all here, so that the build time is the table's and queries do not pay for it.
  void mapper.arcLengths;
  if (mapper.getSamples) for (let i = 0; i < segments; i++) mapper.getSamples(i);
  const target: [number, number] = [0, 0];
  const toParam = (T: number): Param => {
    // curve-interpolator's own indexing (getPointAtTime → getSegmentIndexAndT).
    const c = Math.min(1, Math.max(0, T));
    if (c === 1) return { segment: segments - 1, t: 1 };
    const p = segments * c;
    const i = Math.floor(p);
    return { segment: i, t: p - i };
  };
  return {
    length: interp.length,
    pointAt(u, out) {
      interp.getPointAt(u, target);
      out[0] = target[0]!; out[1] = target[1]!;
      return out;
    },
    param: (u) => toParam(interp.getTimeFromPosition(u)),
    curveAt(segment, t, out) {
      interp.getPointAtTime((segment + t) / segments, target);
      out[0] = target[0]!; out[1] = target[1]!;
      return out;
    },
    memoryBytes() {
      let numbers = mapper.arcLengths.length;
      const samples = mapper._cache.samples;
      if (samples) for (const arrays of samples.values()) for (const a of arrays) numbers += a.length;
      return numbers * 8;
    },
    queryLoop(us) {
      const out: [number, number] = [0, 0];
      let acc = 0;
      for (let i = 0; i < us.length; i++) {
        interp.getPointAt(us[i]!, out);
        acc += out[0]! + out[1]!;
      }
      return acc;
    },
  };
}

// ---------------------------------------------------------------------------------------------- arcpace

function arcpaceSubject(method: Method, budget: 16 | 64, ends: Ends): Subject {
  const isDefault = budget === 16 && method === 'exact' && ends === 'duplicate';
  return {
    id: `arcpace/${method}/${budget}/${ends}`,
    library: 'arcpace',
    budget,
    method,
    ends,
    setting: isDefault ? `defaults: exact, 16 per segment, duplicated ends (the lecture's)`
      : `${method}, ${budget} per segment, ends: '${ends}'`,
    prepare(keyframes) {
      const points = keyframes.map(([x, y]) => [x, y]);
      return () => buildArcpace(points, method, budget, ends);
    },
  };
}

export function arcpaceBuilt(path: ArcLengthPath): Built {
  const curve = path.curve;
  return {
    length: path.length,
    pointAt: (u, out) => path.pointAt(u, out),
    param: (u) => path.paramAt(u),
    curveAt: (segment, tt, out) => curve.point(segment, tt, out),
    // The path's own index (segment-local lengths, prefix sums, and the samples for 'lerp'), not path.table,
    // which is made only when read.
    memoryBytes: () => pathBytes(path),
    queryLoop(us) {
      const out = [0, 0];
      let acc = 0;
      for (let i = 0; i < us.length; i++) {
        path.pointAt(us[i]!, out);
        acc += out[0]! + out[1]!;
      }
      return acc;
    },
  };
}

function buildArcpace(points: number[][], method: Method, budget: number, ends: Ends): Built {
  const curve = catmullRom(points, { ends });
  return arcpaceBuilt(arcLengthPath(curve, { method, samplesPerSegment: budget }));
}

// ---------------------------------------------------------------------------------------------- the list

export function subjects(): Subject[] {
  const list: Subject[] = [];
  for (const b of ['default', 16, 64] as const) list.push(threeSubject(b));
  for (const b of ['default', 16, 64] as const) list.push(interpolatorSubject(b));
  for (const b of [16, 64] as const) {
    for (const m of ['lerp', 'spline', 'exact'] as const) list.push(arcpaceSubject(m, b, 'reflect'));
  }
  list.push(arcpaceSubject('exact', 16, 'duplicate'));
  return list;
}
