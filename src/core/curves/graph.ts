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
  // f″ for curvature: by the same kind of difference, of the given derivative or else of f itself (with a
  // wider step, as a second difference loses twice the digits), never outside [x0, x1].
  const width = x1 - x0;
  const bend = (x: number): number => {
    const h = Math.min(df ? step(x) : Math.max(5e-3 * dx, 1e-4 * Math.max(1, Math.abs(x))), width / 8);
    return df ? stencil(slope, x, h, x0, x1, FIRST) / h : stencil(value, x, h, x0, x1, SECOND) / (h * h);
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
    secondDerivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      o[0] = 0;
      o[1] = bend(xAt(segment, t)) * dx * dx;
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

/** A difference stencil: [offset in steps, weight] pairs over 12, central and one-sided (forward). */
interface Stencil { central: readonly (readonly [number, number])[]; forward: readonly (readonly [number, number])[] }

/** Fourth-order first derivative (times h). */
const FIRST: Stencil = {
  central: [[-2, 1], [-1, -8], [1, 8], [2, -1]],
  forward: [[0, -25], [1, 48], [2, -36], [3, 16], [4, -3]],
};
/** Fourth-order second derivative (times h²). */
const SECOND: Stencil = {
  central: [[-2, -1], [-1, 16], [0, -30], [1, 16], [2, -1]],
  forward: [[0, 45], [1, -154], [2, 214], [3, -156], [4, 61], [5, -10]],
};

/**
 * Σ w·g(x + k·h) / 12 over the stencil: central where x ± 2h lies in [x0, x1], else forward from x0's side
 * or backward (k and, for odd derivatives, w negated) from x1's. With h ≤ (x1 − x0)/8 every point is inside.
 */
function stencil(g: (x: number) => number, x: number, h: number, x0: number, x1: number, s: Stencil): number {
  const central = x - 2 * h >= x0 && x + 2 * h <= x1;
  const sign = central || x - 2 * h < x0 ? 1 : -1;
  // The forward stencil's weights change sign with h for a first derivative, not for a second.
  const odd = s === FIRST ? sign : 1;
  let sum = 0;
  for (const [k, w] of central ? s.central : s.forward) sum += odd * w * g(x + sign * k * h);
  return sum / 12;
}
