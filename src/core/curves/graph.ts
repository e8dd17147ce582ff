/**
 * The graph of a function, y = f(x) for x from x0 to x1, as a curve of `segments` equal steps in x:
 * the lecture's first example, f(x) = cos(x). Segment i covers x(i) … x(i+1) with x = x0 + (i + t)·Δx.
 * C(t) = (x, f(x)) and C'(t) = (Δx, f'(x)·Δx). f' is the given derivative, or else a fourth-order central
 * difference (error about h⁴·f⁽⁵⁾/30 with h = 1e-3·Δx, or the rounding of x where that is larger).
 */
import { checkFinite, checkInteger, checkOptions, checkSegment, rangeError, typeError } from '../validate.js';
import { segmentParam } from './cubicCurve.js';
import type { Curve, MutablePoint } from '../types.js';

export interface GraphOptions {
  /** f'(x), when known; otherwise a finite difference is used. */
  derivative?: (x: number) => number;
}

export interface GraphCurve extends Curve {
  /** The x of keyframe (segment start) i, for i = 0 … segmentCount. */
  x(index: number): number;
}

export function graph(f: (x: number) => number, x0: number, x1: number, segments: number, options?: GraphOptions): GraphCurve {
  const fn = 'graph';
  if (typeof f !== 'function') typeError(fn, 'f must be a function of x', f);
  checkFinite(fn, 'x0', x0);
  checkFinite(fn, 'x1', x1);
  if (!(x1 > x0)) rangeError(fn, `x1 must be greater than x0 (${x0})`, x1);
  checkInteger(fn, 'segments', segments, 1, 1 << 20);
  const df = checkOptions(fn, options).derivative as GraphOptions['derivative'];
  if (df !== undefined && typeof df !== 'function') typeError(fn, 'options.derivative must be a function of x', df);
  const dx = (x1 - x0) / segments;
  if (!Number.isFinite(dx) || !(dx > 0)) rangeError(fn, `x1 − x0 must be a finite, positive width (x0 ${x0})`, x1);
  // The finite difference's step: 1e-3 of a segment, but never below the rounding of x itself.
  const step = (x: number) => Math.max(1e-3 * dx, 6e-6 * Math.max(1, Math.abs(x)));
  /** g(x), which must be finite (g is f or its derivative). */
  const finite = (name: string, g: (x: number) => number, x: number): number => {
    const y = g(x);
    if (!Number.isFinite(y)) rangeError(fn, `${name}(${x}) must be a finite number`, y);
    return y;
  };
  const value = (x: number) => finite('f', f, x);
  // Every keyframe is evaluated once, so a function that fails anywhere fails now, not later.
  for (let i = 0; i <= segments; i++) value(x0 + i * dx);
  const slope = df
    ? (x: number) => finite('derivative', df, x)
    : (x: number) => {
        const h = step(x);
        return (value(x - 2 * h) - 8 * value(x - h) + 8 * value(x + h) - value(x + 2 * h)) / (12 * h);
      };
  const xAt = (segment: number, t: number): number => {
    const tt = segmentParam(fn, 'point', segments, segment, t);
    return segment + 1 === segments && tt === 1 ? x1 : x0 + (segment + tt) * dx;
  };
  return {
    dimension: 2,
    segmentCount: segments,
    closed: false,
    point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      const x = xAt(segment, t);
      o[0] = x;
      o[1] = value(x);
      return o;
    },
    derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      const x = xAt(segment, t);
      o[0] = dx;
      o[1] = slope(x) * dx;
      return o;
    },
    segmentsAffectedBy(index: number): [number, number] {
      checkSegment('graph.segmentsAffectedBy', 'index', index, segments + 1);
      return [Math.max(0, index - 1), Math.min(segments - 1, index)];
    },
    x(index: number): number {
      return index >= segments ? x1 : x0 + index * dx;
    },
  };
}
