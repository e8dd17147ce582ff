/**
 * Curves and paths as plain data: for a save file, a Web Worker (postMessage, structuredClone) or a network.
 * serialize writes what the curve was built from (its builder, points, tangents and options, defaults filled
 * in) and, for a path, its method and samples per segment; deserialize calls the same builder again, so the
 * curve it returns has the same coefficients to the last bit (and withKeyframe, segmentsAffectedBy and
 * updateArcLengthPath work on it as on the first). Indices and tables are not written: they are rebuilt,
 * exactly as they were made. The data is versioned (`format: 'arcpace', version: 1`).
 *
 * A graph curve holds a function and a curve of your own holds code: neither is data, and both are refused by
 * name. (A −0 coordinate comes back as 0 through JSON, which writes them alike.)
 */
import type { ArcLengthPath, Method } from './arclength/path.js';
import { arcLengthPath } from './arclength/path.js';
import { bezier } from './curves/bezier.js';
import { catmullRom } from './curves/catmullRom.js';
import { CubicCurve, recipeOf } from './curves/cubicCurve.js';
import { hermite } from './curves/hermite.js';
import { polyline } from './curves/polyline.js';
import type { Curve } from './types.js';
import { show, typeError } from './validate.js';

/** A curve as data. `points` are the builder's points (for a Bézier chain its control points). */
export interface SerializedCurve {
  format: 'arcpace';
  version: 1;
  type: 'curve';
  kind: 'catmullRom' | 'hermite' | 'bezier' | 'polyline';
  points: number[][];
  /** The Hermite tangents, one per point. */
  tangents?: number[][];
  /** The builder's options, with its defaults filled in (catmullRom: closed, ends, alpha; the others: closed). */
  options: { closed: boolean; ends?: 'duplicate' | 'reflect'; alpha?: number };
}

/** A path as data: its curve, its method and its table's rows per segment. */
export interface SerializedPath {
  format: 'arcpace';
  version: 1;
  type: 'path';
  method: Method;
  samplesPerSegment: number;
  curve: SerializedCurve;
}

const KINDS = ['catmullRom', 'hermite', 'bezier', 'polyline'] as const;
const METHODS = ['exact', 'spline', 'lerp'] as const;

const isPath = (x: unknown): x is ArcLengthPath =>
  !!x && typeof x === 'object' && typeof (x as ArcLengthPath).pointAt === 'function' && (x as ArcLengthPath).segmentStarts instanceof Float64Array;

/** Points of `dim` coordinates, flat, as a list of lists. */
function rows(flat: ArrayLike<number>, count: number, dim: number): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < count; i++) {
    const p: number[] = [];
    for (let k = 0; k < dim; k++) p.push(flat[i * dim + k]!);
    out.push(p);
  }
  return out;
}

function curveData(fn: string, curve: Curve): SerializedCurve {
  if (!(curve instanceof CubicCurve)) {
    const graph = curve && typeof curve === 'object' && typeof (curve as { x?: unknown }).x === 'function';
    typeError(fn, graph
      ? 'a graph curve holds its function f, which is code, not data: keep how you made it (f, x0, x1, segments) and call graph again'
      : 'a curve of your own holds code, not data: serialize the keyframes you built it from instead; serialize takes the curves of catmullRom, hermite, bezier, svgPath and polyline, and their paths', curve);
  }
  const { kind, dimension, points, recipe } = recipeOf(curve);
  if (!(KINDS as readonly string[]).includes(kind) || !recipe) typeError(fn, `a curve made by ${show(kind)} is not one serialize knows`, curve);
  const count = points.length / dimension;
  const data: SerializedCurve = {
    format: 'arcpace', version: 1, type: 'curve', kind: kind as SerializedCurve['kind'], points: rows(points, count, dimension),
    options: { ...(recipe.options as SerializedCurve['options']) },
  };
  if (recipe.tangents) data.tangents = rows(recipe.tangents, count, dimension);
  return data;
}

/**
 * A curve or a path as plain, versioned data that JSON.stringify and structuredClone keep whole; deserialize
 * makes it again, to the last bit. Curves of catmullRom, hermite, bezier, svgPath and polyline (withKeyframe's
 * too) and their paths; a graph or a curve of your own is a TypeError that says why.
 *
 * @example
 * import { catmullRom, arcLengthPath, serialize, deserialize } from 'arcpace';
 * const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1]], { alpha: 0.5 }), { method: 'spline' });
 * const back = deserialize(JSON.parse(JSON.stringify(serialize(path))));
 * console.log(back.method, back.pointAt(0.3)[0] === path.pointAt(0.3)[0]); // spline true
 */
export function serialize(path: ArcLengthPath): SerializedPath;
export function serialize(curve: Curve): SerializedCurve;
export function serialize(curveOrPath: Curve | ArcLengthPath): SerializedCurve | SerializedPath;
export function serialize(curveOrPath: Curve | ArcLengthPath): SerializedCurve | SerializedPath {
  const fn = 'serialize';
  if (!curveOrPath || typeof curveOrPath !== 'object') typeError(fn, 'give a curve (from catmullRom, hermite, bezier, svgPath or polyline) or a path (from arcLengthPath)', curveOrPath);
  if (isPath(curveOrPath)) {
    return { format: 'arcpace', version: 1, type: 'path', method: curveOrPath.method, samplesPerSegment: curveOrPath.samplesPerSegment, curve: curveData(fn, curveOrPath.curve) };
  }
  return curveData(fn, curveOrPath as Curve);
}

const isObj = (v: unknown): v is Record<string, unknown> => !!v && typeof v === 'object' && !Array.isArray(v);

function curveFrom(fn: string, d: unknown, where: string): CubicCurve {
  if (!isObj(d) || d.type !== 'curve') typeError(fn, `${where} must be a serialized curve (type 'curve')`, d);
  if (!(KINDS as readonly unknown[]).includes(d.kind)) typeError(fn, `${where}.kind must be one of ${KINDS.join(', ')}`, d.kind);
  if (!isObj(d.options)) typeError(fn, `${where}.options must be an object`, d.options);
  const points = d.points as ArrayLike<number[]>, o = d.options;
  // The builders check the points and options themselves, and name what is wrong.
  switch (d.kind) {
    case 'catmullRom': return catmullRom(points, { closed: o.closed as boolean, ends: o.ends as 'duplicate' | 'reflect', alpha: o.alpha as number });
    case 'hermite': return hermite(points, d.tangents as ArrayLike<number[]>, { closed: o.closed as boolean });
    case 'bezier': return bezier(points, { closed: o.closed as boolean });
    default: return polyline(points, { closed: o.closed as boolean });
  }
}

/**
 * The curve or path that `data` (from serialize, through JSON or structuredClone) describes, built again by the
 * same builder and options. Data of another format or a later version is a TypeError or RangeError that names
 * the field.
 */
export function deserialize(data: SerializedPath): ArcLengthPath;
export function deserialize(data: SerializedCurve): CubicCurve;
export function deserialize(data: unknown): CubicCurve | ArcLengthPath;
export function deserialize(data: unknown): CubicCurve | ArcLengthPath {
  const fn = 'deserialize';
  if (!isObj(data) || data.format !== 'arcpace') typeError(fn, "data must be what serialize returned (format 'arcpace')", data);
  if (data.version !== 1) throw new RangeError(`${fn}: data.version is ${show(data.version)}; this arcpace reads version 1 (data from a later arcpace needs that version)`);
  if (data.type === 'curve') return curveFrom(fn, data, 'data');
  if (data.type !== 'path') typeError(fn, "data.type must be 'curve' or 'path'", data.type);
  if (!(METHODS as readonly unknown[]).includes(data.method)) typeError(fn, `data.method must be one of ${METHODS.join(', ')}`, data.method);
  if (!isObj(data.curve) || data.curve.format !== 'arcpace') typeError(fn, 'data.curve must be a serialized curve', data.curve);
  if (data.curve.version !== 1) throw new RangeError(`${fn}: data.curve.version is ${show(data.curve.version)}; this arcpace reads version 1`);
  return arcLengthPath(curveFrom(fn, data.curve, 'data.curve'), { method: data.method as Method, samplesPerSegment: data.samplesPerSegment as number });
}
