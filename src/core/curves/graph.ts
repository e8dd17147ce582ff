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

/**
 * The graph y = f(x) for x from `x0` to `x1`, as a curve of `segments` equal steps in x (the lecture's first
 * example is `graph(Math.cos, 0, 2 * Math.PI, 4)`). Give `options.derivative` (f′) when you know it;
 * otherwise a checked finite difference is used.
 */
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
  // The difference's first step: 1e-3 of a segment, or of the scale of x where that is larger, so that its
  // rounding (about 1.5·ε·|f| / h) stays near 1e-13 of f′ on short segments too (at 1e-5, on 200 segments
  // of [0, 2], it was 1e-10: more than the accuracy the curve declares). Halving from it finds a steep f.
  const firstStep = (x: number) => Math.max(1e-3 * dx, 1e-3 * Math.max(1, Math.abs(x)));
  /** The difference at x, its step halved from `start` until two estimates agree (the step it settled on in `settled`). */
  let settled = 0;
  const adaptiveDifference = (x: number, start = Math.min(firstStep(x), width / 8)): number => {
    let h = start;
    const floor = 1e-7 * Math.max(Math.abs(x), dx);
    let d = stencil(value, x, h, x0, x1, FIRST) / h;
    for (let i = 0; i < 40 && h > floor; i++) {
      h /= 2;
      const next = stencil(value, x, h, x0, x1, FIRST) / h;
      const agree = Math.abs(next - d) <= 1e-10 * (1 + Math.abs(next));
      d = next;
      if (agree) break;
    }
    settled = h;
    return d;
  };
  // Per segment, found on its first use: the one step that serves all of it, or 0 where none does. Halving
  // from one start at the segment's ends, middle and quarters, the finest step any of them settled on serves
  // the whole segment when they settled within a factor 8 of each other; the difference at that step is then
  // fitted once by its Chebyshev interpolant of degree FIT (values at FIT + 1 Chebyshev–Lobatto points, checked: its last coefficients have decayed to
  // rounding and it matches the difference between the points), whose value is then f′: a polynomial, so the
  // speed is smooth and the quadrature needs few panels (a step that changed from x to x made the speed jump
  // by up to 1e-10 of itself, each jump a cascade of panels), and no call of f per derivative. Where no step
  // serves a segment (a steep end: x^1.5 or log near 0) the step adapts at every x as before; where the fit
  // fails its check, the segment's one step is used at every x.
  const segmentStep = df ? null : new Float64Array(segments).fill(-1);
  /** Each segment's fit (FIT + 1 coefficients), made on first use; null where its check failed. */
  const fits: (Float64Array | null)[] = [];
  const stepOf = (segment: number): number => {
    let h = segmentStep![segment]!;
    if (h >= 0) return h;
    const a = x0 + segment * dx, b = Math.min(x1, x0 + (segment + 1) * dx);
    const start = Math.min(firstStep(Math.max(Math.abs(a), Math.abs(b))), width / 8);
    let lo = Infinity, hi = 0;
    for (let j = 0; j <= 4; j++) {
      adaptiveDifference(j === 4 ? b : a + (j / 4) * (b - a), start);
      lo = Math.min(lo, settled);
      hi = Math.max(hi, settled);
    }
    h = hi <= 8 * lo ? lo : 0;
    segmentStep![segment] = h;
    fits[segment] = h > 0 ? fitSegment(segment, h) : null;
    return h;
  };
  /** The segment's Chebyshev coefficients of the difference at step h, or null when they fail the check. */
  const fitSegment = (segment: number, h: number): Float64Array | null => {
    const a = x0 + segment * dx, b = segment + 1 === segments ? x1 : Math.min(x1, x0 + (segment + 1) * dx);
    const mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const values = new Float64Array(FIT + 1);
    let big = 0;
    for (let j = 0; j <= FIT; j++) {
      const x = j === 0 ? b : j === FIT ? a : mid + half * COS[j]!;
      values[j] = stencil(value, x, h, x0, x1, FIRST) / h;
      big = Math.max(big, Math.abs(values[j]!));
    }
    const c = new Float64Array(FIT + 1);
    for (let k = 0; k <= FIT; k++) {
      let sum = 0;
      for (let j = 0; j <= FIT; j++) sum += (j === 0 || j === FIT ? 0.5 : 1) * values[j]! * COS[(j * k) % (2 * FIT)]!;
      c[k] = ((k === 0 || k === FIT ? 1 : 2) * sum) / FIT;
    }
    if (Math.abs(c[FIT - 1]!) + Math.abs(c[FIT]!) > 1e-12 * (1 + big)) return null;
    for (const u of [-0.8317, -0.1733, 0.4619, 0.9541]) {
      const d = stencil(value, mid + half * u, h, x0, x1, FIRST) / h;
      if (Math.abs(chebyshev(c, u) - d) > 1e-11 * (1 + Math.abs(d))) return null;
    }
    return c;
  };
  const raw = df
    ? (x: number) => df(x)
    : (x: number, segment: number) => {
        const h = stepOf(segment);
        const fit = fits[segment];
        if (fit) {
          const a = x0 + segment * dx, b = segment + 1 === segments ? x1 : Math.min(x1, x0 + (segment + 1) * dx);
          return chebyshev(fit, Math.max(-1, Math.min(1, (2 * x - a - b) / (b - a))));
        }
        return h > 0 ? stencil(value, x, h, x0, x1, FIRST) / h : adaptiveDifference(x);
      };
  /** f′(x)·Δx, the curve's dC_y/dt, on `segment`. */
  const velocity = (x: number, segment: number) => {
    const y = raw(x, Math.min(segments - 1, segment)) * dx;
    return Number.isFinite(y) && Math.abs(y) <= MAX_COORDINATE ? y : checked(df ? 'derivative' : "f'", () => y / dx, x, dx, ` × Δx (${dx})`);
  };
  const segmentOf = (x: number) => Math.max(0, Math.min(segments - 1, Math.floor((x - x0) / dx)));
  const slope = (x: number) => velocity(x, segmentOf(x)) / dx;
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
    // Without f′ the speed is a difference, good to about 1e-11 of itself: the exact method aims there.
    ...(df ? {} : { accuracy: DIFFERENCE_ACCURACY }),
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
      o[1] = narrow ? checked("f'", () => quartic((segment + Math.min(1, Math.max(0, t))) / segments), x, 1 / segments, ` × Δx (${dx})`) : velocity(x, segment);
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

/** Degree of the Chebyshev fit of f′ on a segment (graph without its derivative). */
const FIT = 24;
/** cos(πm/FIT) for m = 0 … 2·FIT − 1: the Lobatto points (m ≤ FIT) and the cosines of the transform. */
const COS = Float64Array.from({ length: 2 * FIT }, (_, m) => Math.cos((Math.PI * m) / FIT));

/** Σ c_k T_k(u) over the FIT + 1 coefficients c, by Clenshaw's recurrence. */
function chebyshev(c: Float64Array, u: number): number {
  let b1 = 0, b2 = 0;
  const u2 = 2 * u;
  for (let k = FIT; k >= 1; k--) {
    const b0 = c[k]! + u2 * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  return c[0]! + u * b1 - b2;
}

/** How close the finite difference of f comes to f′, as a fraction of the speed (Curve.accuracy). */
export const DIFFERENCE_ACCURACY = 1e-11;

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
