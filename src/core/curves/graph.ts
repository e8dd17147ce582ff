/**
 * The graph of a function, y = f(x) for x from x0 to x1, as a curve of `segments` equal steps in x:
 * the lecture's first example, f(x) = cos(x). Segment i covers x(i) … x(i+1) with x = x0 + (i + t)·Δx.
 * C(t) = (x, f(x)), C'(t) = (Δx, f'(x)·Δx) and C''(t) = (0, f''(x)·Δx²). f' is the given derivative, or else
 * a fourth-order difference of f (error about h⁴·f⁽⁵⁾/30), central where x ± 2h lies in [x0, x1] and
 * one-sided near the ends, so f is never asked for a value outside [x0, x1] and functions undefined beyond
 * it (x^1.5 below 0, log at 0) work; h starts at 1e-3·Δx and is halved until two estimates agree to 1e-10.
 * Over a range too narrow for that (below about 5e-5·|x|), f' is the derivative of the quartic through f at
 * five points spread over the range instead. f'' is a difference of the same kind, of f' or of f.
 *
 * Values are checked as they are computed: f(x) must be a finite number within ±1e150 (the coordinates every
 * curve accepts: their squares must not overflow), and so must f'(x)·Δx; anything else is a RangeError that
 * names x.
 */
import { MAX_COORDINATE, checkBetween, checkFinite, checkInteger, checkOptions, checkSegment, rangeError, typeError } from '../validate.js';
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
  checkBetween(fn, 'x0', checkFinite(fn, 'x0', x0), -MAX_COORDINATE, MAX_COORDINATE);
  checkBetween(fn, 'x1', checkFinite(fn, 'x1', x1), -MAX_COORDINATE, MAX_COORDINATE);
  if (!(x1 > x0)) rangeError(fn, `x1 must be greater than x0 (${x0})`, x1);
  checkInteger(fn, 'segments', segments, 1, 1 << 20);
  const df = checkOptions(fn, options).derivative as GraphOptions['derivative'];
  if (df !== undefined && typeof df !== 'function') typeError(fn, 'options.derivative must be a function of x', df);
  const dx = (x1 - x0) / segments;
  if (!Number.isFinite(dx) || !(dx > 0)) rangeError(fn, `x1 − x0 must be a finite, positive width (x0 ${x0})`, x1);
  // The finite difference's step: 1e-3 of a segment, but never below the rounding of x itself.
  const step = (x: number) => Math.max(1e-3 * dx, 6e-6 * Math.max(1, Math.abs(x)));
  /** g(x), which must be finite and within ±limit (g is f, or f′ scaled by Δx). */
  const checked = (name: string, g: (x: number) => number, x: number, scale: number, what: string): number => {
    const y = g(x) * scale;
    if (Number.isFinite(y) && Math.abs(y) <= MAX_COORDINATE) return y;
    if (!Number.isFinite(y)) rangeError(fn, `${name}(${x})${what} must be a finite number`, y);
    return rangeError(fn, `${name}(${x})${what} must be from ${-MAX_COORDINATE} to ${MAX_COORDINATE}`, y);
  };
  const value = (x: number) => checked('f', f, x, 1, '');
  // Every keyframe is evaluated once, so a function that fails anywhere fails now, not later.
  for (let i = 0; i <= segments; i++) value(i === segments ? x1 : x0 + i * dx);
  // Steps of the differences: at most an eighth of [x0, x1], so that a one-sided stencil fits inside it.
  const width = x1 - x0;
  // Without f′: the difference at step h, then at h/2, h/4, … until two agree to 1e-10 (of 1 + |f′|, as the
  // speed needs), or h reaches the rounding of x. A smooth f agrees at once; near a steep end (log near 0),
  // where one step of 1e-3 of a segment sees f′ change many times over, the step shrinks to fit.
  // A range too narrow for a difference step clear of the rounding of x (width/8 below 6e-6·|x|): f′ comes
  // from the quartic through f at five points spread over the range, differentiated in the range's own
  // coordinate u ∈ [0, 1] (x itself is rounded to steps that are a visible part of such a range): smooth,
  // its error (about ε·|f| / width) the same everywhere, where differences at each x would be noise that
  // the quadrature could not integrate.
  const narrow = !df && width / 8 < 6e-6 * Math.max(1, Math.abs(x0), Math.abs(x1));
  // Its forward differences Δᵏf₀ are taken once (neighbours' differences, exact where they are close), and
  // p′ by Newton's forward-difference form in s = 4u: well conditioned, so smooth in u to the last digit.
  const diff = narrow ? [0, 1, 2, 3, 4].map((i) => value(i === 4 ? x1 : x0 + (i * width) / 4)) : [];
  for (let k = 1; k < diff.length; k++) for (let i = diff.length - 1; i >= k; i--) diff[i] = diff[i]! - diff[i - 1]!;
  /** dy/du of that quartic at u: 4·Σ_k Δᵏf₀ · d/ds C(s, k). */
  const quartic = (u: number) => {
    const s = 4 * u;
    return 4 * (diff[1]! + (diff[2]! * (2 * s - 1)) / 2 + (diff[3]! * (3 * s * s - 6 * s + 2)) / 6 + (diff[4]! * (((4 * s - 18) * s + 22) * s - 6)) / 24);
  };
  const raw = df
    ? (x: number) => df(x)
    : (x: number) => {
        let h = Math.min(step(x), width / 8);
        const floor = 1e-7 * Math.max(Math.abs(x), dx);
        let d = stencil(value, x, h, x0, x1, FIRST) / h;
        for (let i = 0; i < 40 && h > floor; i++) {
          h /= 2;
          const next = stencil(value, x, h, x0, x1, FIRST) / h;
          const agree = Math.abs(next - d) <= 1e-10 * (1 + Math.abs(next));
          d = next;
          if (agree) break;
        }
        return d;
      };
  /** f′(x)·Δx, the curve's dC_y/dt. */
  const velocity = (x: number) => checked(df ? 'derivative' : "f'", raw, x, dx, ` × Δx (${dx})`);
  const slope = (x: number) => velocity(x) / dx;
  // f″ for curvature: by the same kind of difference, of the given derivative or else of f itself (with a
  // wider step, as a second difference loses twice the digits), never outside [x0, x1].
  const bend = (x: number): number => {
    const h = Math.min(df ? step(x) : Math.max(5e-3 * dx, 1e-4 * Math.max(1, Math.abs(x))), width / 8);
    return df ? stencil(slope, x, h, x0, x1, FIRST) / h : stencil(value, x, h, x0, x1, SECOND) / (h * h);
  };
  const xAt = (method: string, segment: number, t: number): number => {
    const tt = segmentParam(fn, method, segments, segment, t);
    // (never past x1 by rounding)
    return segment + 1 === segments && tt === 1 ? x1 : Math.min(x1, x0 + (segment + tt) * dx);
  };
  return {
    dimension: 2,
    segmentCount: segments,
    closed: false,
    point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      const x = xAt('point', segment, t);
      o[0] = x;
      o[1] = value(x);
      return o;
    },
    derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      o[0] = dx;
      const x = xAt('derivative', segment, t);
      o[1] = narrow ? checked("f'", () => quartic((segment + Math.min(1, Math.max(0, t))) / segments), x, 1 / segments, ` × Δx (${dx})`) : velocity(x);
      return o;
    },
    secondDerivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      o[0] = 0;
      o[1] = bend(xAt('secondDerivative', segment, t)) * dx * dx;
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
