/**
 * Arc length of one segment by adaptive Gauss–Kronrod quadrature of the speed |C'(t)|
 * (Guenter & Parent 1990 use adaptive Gaussian quadrature for exactly this; the 7/15-point Gauss–Kronrod
 * pair and its error estimate are QUADPACK's, Piessens et al. 1983).
 *
 * A single fixed rule is not enough: where the speed nearly vanishes (a tight turn of a Catmull-Rom segment
 * on random keyframes), |C'| has a kink-like minimum that a 24-point rule integrates to only ~1e-3 of the
 * segment. The adaptive rule splits such panels until the embedded 7-point estimate agrees with the
 * 15-point one to the tolerance.
 */
import type { Curve } from '../types.js';
import { CubicCurve, speedTurningPoints } from '../curves/cubicCurve.js';

/** |C'(t)| of one segment. */
export type SpeedFn = (segment: number, t: number) => number;

/** The fastest speed function a curve allows: the cubic's own, or one through derivative() into scratch. */
export function speedOf(curve: Curve): SpeedFn {
  if (curve instanceof CubicCurve) return (segment, t) => curve.speed(segment, t);
  const scratch = new Array<number>(curve.dimension).fill(0);
  return (segment, t) => {
    curve.derivative(segment, t, scratch);
    let sum = 0;
    for (let k = 0; k < scratch.length; k++) sum += scratch[k]! * scratch[k]!;
    return Math.sqrt(sum);
  };
}

const XK = [
  0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
  0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
  0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
  0.207784955007898467600689403773245,
];
const WK = [
  0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
  0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
  0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
  0.204432940075298892414161999234649,
];
const WK0 = 0.209482141084727828012999174891714;
/** Gauss 7-point weights, at the Kronrod nodes XK[1], XK[3], XK[5] and 0. */
const WG = [0.129484966168869693270611432679082, 0.279705391489276667901467771423780, 0.381830050505118944950369775488975];
const WG0 = 0.417959183673469387755102040816327;

let lastError = 0;

/** One 15-point Kronrod panel on [a, b]; the difference from the embedded Gauss rule is left in lastError. */
function kronrod(speed: SpeedFn, segment: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  const f0 = speed(segment, c);
  let k = WK0 * f0;
  let g = WG0 * f0;
  for (let j = 0; j < 7; j++) {
    const dx = h * XK[j]!;
    const fsum = speed(segment, c - dx) + speed(segment, c + dx);
    k += WK[j]! * fsum;
    if (j & 1) g += WG[j >> 1]! * fsum;
  }
  lastError = Math.abs((k - g) * h);
  return k * h;
}

/**
 * ∫ from a to b of |C'(t)| dt on one segment, to an absolute tolerance `tol` (a ≤ b).
 * Panels narrower than 1e-15, or whose error estimate is down to rounding, are accepted as they are, so the
 * recursion always ends.
 */
export function integrateSpeed(speed: SpeedFn, segment: number, a: number, b: number, tol: number): number {
  if (!(b > a)) return 0;
  const whole = kronrod(speed, segment, a, b);
  if (lastError <= tol) return whole;
  return adaptive((k, x, y) => kronrod(speed, k, x, y), segment, a, b, whole, lastError, tol);
}

/** One Kronrod panel on [a, b] of some speed; leaves |K15 − G7|·h in lastError. */
type Panel = (segment: number, a: number, b: number) => number;

/** The same integral with a given panel rule (a ≤ b). */
function integratePanels(panel: Panel, segment: number, a: number, b: number, tol: number): number {
  if (!(b > a)) return 0;
  const whole = panel(segment, a, b);
  if (lastError <= tol) return whole;
  return adaptive(panel, segment, a, b, whole, lastError, tol);
}

/**
 * Panels one integral may split into. Real segments need a few dozen at most; the budget only bounds the
 * work on pathological input (coordinates near the limits of floating point), where the estimate stalls.
 */
const PANEL_BUDGET = 4096;
let budget = 0;

function adaptive(panel: Panel, segment: number, a: number, b: number, whole: number, err: number, tol: number): number {
  budget = PANEL_BUDGET;
  return refine(panel, segment, a, b, whole, err, tol, 0);
}

function refine(panel: Panel, segment: number, a: number, b: number, whole: number, err: number, tol: number, depth: number): number {
  // Stop where the estimate is down to rounding (a tolerance below it can never be met) or the panel is tiny.
  if (err <= tol || err <= 1e-15 * Math.abs(whole) || depth >= 40 || b - a < 1e-15 || budget <= 0) return whole;
  budget -= 2;
  const m = 0.5 * (a + b);
  const left = panel(segment, a, m);
  const errLeft = lastError;
  const right = panel(segment, m, b);
  const errRight = lastError;
  if (errLeft + errRight <= tol) return left + right;
  return refine(panel, segment, a, m, left, errLeft, tol / 2, depth + 1) + refine(panel, segment, m, b, right, errRight, tol / 2, depth + 1);
}

/**
 * ∫ from a to b of |C'(t)| dt with panels split at the given breakpoints (ascending t, `count` of them),
 * the speed's turning points, so no panel straddles a kink.
 */
export function integrateSpeedSplit(speed: SpeedFn, segment: number, a: number, b: number, tol: number, breaks: Float64Array, offset: number, count: number): number {
  return splitAt((k, x, y, e) => integrateSpeed(speed, k, x, y, e), segment, a, b, tol, breaks, offset, count);
}

type LengthFn = (segment: number, a: number, b: number, tol: number) => number;

function splitAt(length: LengthFn, segment: number, a: number, b: number, tol: number, breaks: Float64Array, offset: number, count: number): number {
  let sum = 0;
  let from = a;
  for (let i = 0; i < count; i++) {
    const x = breaks[offset + i]!;
    if (x <= from) continue;
    if (x >= b) break;
    sum += length(segment, from, x, tol);
    from = x;
  }
  return sum + length(segment, from, b, tol);
}

const G5X = [0.906179845938663992797626878299392, 0.538469310105683091036314420700208];
const G5W = [0.236926885056189087514264040719917, 0.478628670499366468041981970449161];
const G5W0 = 0.568888888888888888888888888888889;

/** Five-point Gauss–Legendre on [a, b]: exact to ~((b − a)/h)^10 on the short steps of a Newton iteration. */
export function gauss5(speed: SpeedFn, segment: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let sum = G5W0 * speed(segment, c);
  for (let j = 0; j < 2; j++) {
    const dx = h * G5X[j]!;
    sum += G5W[j]! * (speed(segment, c - dx) + speed(segment, c + dx));
  }
  return sum * h;
}

/** Arc length of a curve's segments between parameters: the speed, and ∫|C'| split at its turning points. */
export interface Integrator {
  readonly speed: SpeedFn;
  /** ∫ from a to b (a ≤ b) of |C'(t)| dt on `segment`, to the absolute tolerance `tol`. */
  length(segment: number, a: number, b: number, tol: number): number;
  /** The same over a short step (a Newton correction): five-point Gauss unless a turning point lies inside. */
  step(segment: number, a: number, b: number, tol: number): number;
  /** C'·C'' at t, which is |C'|·d|C'|/dt, for Halley's correction; NaN where unknown. */
  speedDot(segment: number, t: number): number;
}

const integrators = new WeakMap<Curve, Integrator>();

/**
 * The integrator of a curve, made once per curve; turning points are found per segment on first use (and
 * their store allocated then, so a table of chords never pays for it). Planar and spatial cubics get the
 * kernels below, which read a segment's coefficients once per panel instead of once per node; they compute
 * every node's speed with the same operations as CubicCurve.speed, so the integrals are the same numbers.
 */
export function integratorFor(curve: Curve): Integrator {
  const known = integrators.get(curve);
  if (known) return known;
  let speed = speedOf(curve);
  let made: Integrator;
  if (curve instanceof CubicCurve) {
    const n = curve.segmentCount;
    const dim = curve.dimension;
    const cf = curve.coefficients;
    if (dim === 2) speed = (k, t) => speed2(cf, k * 8, t);
    else if (dim === 3) speed = (k, t) => speed3(cf, k * 12, t);
    const panel: Panel = dim === 2 ? (k, a, b) => kronrod2(cf, k * 8, a, b)
      : dim === 3 ? (k, a, b) => kronrod3(cf, k * 12, a, b)
        : (k, a, b) => kronrod(speed, k, a, b);
    const short: Panel = dim === 2 ? (k, a, b) => gauss5of2(cf, k * 8, a, b)
      : dim === 3 ? (k, a, b) => gauss5of3(cf, k * 12, a, b)
        : (k, a, b) => gauss5(speed, k, a, b);
    // Allocated on first use: a table of chords never integrates.
    let breaks: Float64Array | undefined;
    let counts: Int8Array | undefined;
    const countOf = (segment: number): number => {
      if (!counts || !breaks) {
        breaks = new Float64Array(n * 3);
        counts = new Int8Array(n).fill(-1);
      }
      let c = counts[segment]!;
      if (c < 0) {
        c = speedTurningPoints(curve, segment, breaks.subarray(segment * 3, segment * 3 + 3));
        counts[segment] = c;
      }
      return c;
    };
    const plain: LengthFn = (segment, a, b, tol) => integratePanels(panel, segment, a, b, tol);
    const length = (segment: number, a: number, b: number, tol: number): number => {
      const c = countOf(segment);
      return c === 0 ? plain(segment, a, b, tol) : splitAt(plain, segment, a, b, tol, breaks!, segment * 3, c);
    };
    made = {
      speed,
      length,
      step(segment, a, b, tol) {
        const c = countOf(segment);
        for (let i = 0; i < c; i++) {
          const x = breaks![segment * 3 + i]!;
          if (x > a && x < b) return length(segment, a, b, tol);
        }
        return short(segment, a, b);
      },
      speedDot(segment, t) {
        const base = segment * 4 * dim;
        let dot = 0;
        for (let k = 0; k < dim; k++) {
          const i = base + k;
          const c = cf[i + 2 * dim]!, d = cf[i + 3 * dim]!;
          dot += (cf[i + dim]! + t * (2 * c + 3 * t * d)) * (2 * c + 6 * t * d);
        }
        return dot;
      },
    };
  } else {
    made = {
      speed,
      length: (segment, a, b, tol) => integrateSpeed(speed, segment, a, b, tol),
      step: (segment, a, b, tol) => integrateSpeed(speed, segment, a, b, tol),
      speedDot: () => NaN,
    };
  }
  integrators.set(curve, made);
  return made;
}

/*
 * Kernels for cubic segments in power basis, coefficients [a, b, c, d] × dimension from offset o. The speed
 * at a node is CubicCurve.speed's: v = b + t·(2c + 3t·d) per coordinate, sqrt of the sum of squares in
 * coordinate order.
 */

/** CubicCurve.speed of a planar segment. */
function speed2(cf: Float64Array, o: number, t: number): number {
  const vx = cf[o + 2]! + t * (2 * cf[o + 4]! + 3 * t * cf[o + 6]!);
  const vy = cf[o + 3]! + t * (2 * cf[o + 5]! + 3 * t * cf[o + 7]!);
  return Math.sqrt(vx * vx + vy * vy);
}

/** CubicCurve.speed of a spatial segment. */
function speed3(cf: Float64Array, o: number, t: number): number {
  const vx = cf[o + 3]! + t * (2 * cf[o + 6]! + 3 * t * cf[o + 9]!);
  const vy = cf[o + 4]! + t * (2 * cf[o + 7]! + 3 * t * cf[o + 10]!);
  const vz = cf[o + 5]! + t * (2 * cf[o + 8]! + 3 * t * cf[o + 11]!);
  return Math.sqrt(vx * vx + vy * vy + vz * vz);
}

/** kronrod() for a planar cubic segment. */
function kronrod2(cf: Float64Array, o: number, a: number, b: number): number {
  const bx = cf[o + 2]!, by = cf[o + 3]!;
  const cx = 2 * cf[o + 4]!, cy = 2 * cf[o + 5]!;
  const dx = cf[o + 6]!, dy = cf[o + 7]!;
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let vx = bx + c * (cx + 3 * c * dx), vy = by + c * (cy + 3 * c * dy);
  const f0 = Math.sqrt(vx * vx + vy * vy);
  let k = WK0 * f0;
  let g = WG0 * f0;
  for (let j = 0; j < 7; j++) {
    const step = h * XK[j]!;
    const t1 = c - step, t2 = c + step;
    vx = bx + t1 * (cx + 3 * t1 * dx);
    vy = by + t1 * (cy + 3 * t1 * dy);
    const wx = bx + t2 * (cx + 3 * t2 * dx), wy = by + t2 * (cy + 3 * t2 * dy);
    const fsum = Math.sqrt(vx * vx + vy * vy) + Math.sqrt(wx * wx + wy * wy);
    k += WK[j]! * fsum;
    if (j & 1) g += WG[j >> 1]! * fsum;
  }
  lastError = Math.abs((k - g) * h);
  return k * h;
}

/** kronrod() for a spatial cubic segment. */
function kronrod3(cf: Float64Array, o: number, a: number, b: number): number {
  const bx = cf[o + 3]!, by = cf[o + 4]!, bz = cf[o + 5]!;
  const cx = 2 * cf[o + 6]!, cy = 2 * cf[o + 7]!, cz = 2 * cf[o + 8]!;
  const dx = cf[o + 9]!, dy = cf[o + 10]!, dz = cf[o + 11]!;
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let vx = bx + c * (cx + 3 * c * dx), vy = by + c * (cy + 3 * c * dy), vz = bz + c * (cz + 3 * c * dz);
  const f0 = Math.sqrt(vx * vx + vy * vy + vz * vz);
  let k = WK0 * f0;
  let g = WG0 * f0;
  for (let j = 0; j < 7; j++) {
    const step = h * XK[j]!;
    const t1 = c - step, t2 = c + step;
    vx = bx + t1 * (cx + 3 * t1 * dx);
    vy = by + t1 * (cy + 3 * t1 * dy);
    vz = bz + t1 * (cz + 3 * t1 * dz);
    const wx = bx + t2 * (cx + 3 * t2 * dx), wy = by + t2 * (cy + 3 * t2 * dy), wz = bz + t2 * (cz + 3 * t2 * dz);
    const fsum = Math.sqrt(vx * vx + vy * vy + vz * vz) + Math.sqrt(wx * wx + wy * wy + wz * wz);
    k += WK[j]! * fsum;
    if (j & 1) g += WG[j >> 1]! * fsum;
  }
  lastError = Math.abs((k - g) * h);
  return k * h;
}

/** gauss5() for a planar cubic segment. */
function gauss5of2(cf: Float64Array, o: number, a: number, b: number): number {
  const bx = cf[o + 2]!, by = cf[o + 3]!;
  const cx = 2 * cf[o + 4]!, cy = 2 * cf[o + 5]!;
  const dx = cf[o + 6]!, dy = cf[o + 7]!;
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let vx = bx + c * (cx + 3 * c * dx), vy = by + c * (cy + 3 * c * dy);
  let sum = G5W0 * Math.sqrt(vx * vx + vy * vy);
  for (let j = 0; j < 2; j++) {
    const step = h * G5X[j]!;
    const t1 = c - step, t2 = c + step;
    vx = bx + t1 * (cx + 3 * t1 * dx);
    vy = by + t1 * (cy + 3 * t1 * dy);
    const wx = bx + t2 * (cx + 3 * t2 * dx), wy = by + t2 * (cy + 3 * t2 * dy);
    sum += G5W[j]! * (Math.sqrt(vx * vx + vy * vy) + Math.sqrt(wx * wx + wy * wy));
  }
  return sum * h;
}

/** gauss5() for a spatial cubic segment. */
function gauss5of3(cf: Float64Array, o: number, a: number, b: number): number {
  const bx = cf[o + 3]!, by = cf[o + 4]!, bz = cf[o + 5]!;
  const cx = 2 * cf[o + 6]!, cy = 2 * cf[o + 7]!, cz = 2 * cf[o + 8]!;
  const dx = cf[o + 9]!, dy = cf[o + 10]!, dz = cf[o + 11]!;
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let vx = bx + c * (cx + 3 * c * dx), vy = by + c * (cy + 3 * c * dy), vz = bz + c * (cz + 3 * c * dz);
  let sum = G5W0 * Math.sqrt(vx * vx + vy * vy + vz * vz);
  for (let j = 0; j < 2; j++) {
    const step = h * G5X[j]!;
    const t1 = c - step, t2 = c + step;
    vx = bx + t1 * (cx + 3 * t1 * dx);
    vy = by + t1 * (cy + 3 * t1 * dy);
    vz = bz + t1 * (cz + 3 * t1 * dz);
    const wx = bx + t2 * (cx + 3 * t2 * dx), wy = by + t2 * (cy + 3 * t2 * dy), wz = bz + t2 * (cz + 3 * t2 * dz);
    sum += G5W[j]! * (Math.sqrt(vx * vx + vy * vy + vz * vz) + Math.sqrt(wx * wx + wy * wy + wz * wz));
  }
  return sum * h;
}
