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
  return adaptive(new SpeedPanels(speed), segment, a, b, whole, lastError, tol);
}

/**
 * A panel rule: one Kronrod panel on [a, b] of some speed, leaving |K15 − G7|·h in lastError. An object with
 * a method, not a closure, so that the driver's call site sees one target per kind of rule, whatever the curve.
 */
interface PanelRule {
  panel(segment: number, a: number, b: number): number;
}

/** kronrod() of a speed function. */
class SpeedPanels implements PanelRule {
  constructor(private readonly speed: SpeedFn) {}
  panel(segment: number, a: number, b: number): number {
    return kronrod(this.speed, segment, a, b);
  }
}

/**
 * Panels one integral may split into. Real segments need a few dozen at most; the budget only bounds the
 * work on pathological input (coordinates near the limits of floating point), where the estimate stalls.
 */
const PANEL_BUDGET = 4096;
let budget = 0;

function adaptive(rule: PanelRule, segment: number, a: number, b: number, whole: number, err: number, tol: number): number {
  budget = PANEL_BUDGET;
  return refine(rule, segment, a, b, whole, err, tol, 0);
}

function refine(rule: PanelRule, segment: number, a: number, b: number, whole: number, err: number, tol: number, depth: number): number {
  // Stop where the estimate is down to rounding (a tolerance below it can never be met) or the panel is tiny.
  if (err <= tol || err <= 1e-15 * Math.abs(whole) || depth >= 40 || b - a < 1e-15 || budget <= 0) return whole;
  budget -= 2;
  const m = 0.5 * (a + b);
  const left = rule.panel(segment, a, m);
  const errLeft = lastError;
  const right = rule.panel(segment, m, b);
  const errRight = lastError;
  if (errLeft + errRight <= tol) return left + right;
  return refine(rule, segment, a, m, left, errLeft, tol / 2, depth + 1) + refine(rule, segment, m, b, right, errRight, tol / 2, depth + 1);
}

/**
 * ∫ from a to b of |C'(t)| dt with panels split at the given breakpoints (ascending t, `count` of them),
 * the speed's turning points, so no panel straddles a kink.
 */
export function integrateSpeedSplit(speed: SpeedFn, segment: number, a: number, b: number, tol: number, breaks: Float64Array, offset: number, count: number): number {
  let sum = 0;
  let from = a;
  for (let i = 0; i < count; i++) {
    const x = breaks[offset + i]!;
    if (x <= from) continue;
    if (x >= b) break;
    sum += integrateSpeed(speed, segment, from, x, tol);
    from = x;
  }
  return sum + integrateSpeed(speed, segment, from, b, tol);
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
  /** |C'(t)| on `segment` (call it as a method). */
  speed(segment: number, t: number): number;
  /** ∫ from a to b (a ≤ b) of |C'(t)| dt on `segment`, to the absolute tolerance `tol`. */
  length(segment: number, a: number, b: number, tol: number): number;
  /** The same over a short step (a Newton correction): five-point Gauss unless a turning point lies inside. */
  step(segment: number, a: number, b: number, tol: number): number;
  /** C'·C'' at t, which is |C'|·d|C'|/dt, for Halley's correction; NaN where unknown. */
  speedDot(segment: number, t: number): number;
}

const integrators = new WeakMap<Curve, Integrator>();

/**
 * The integrator of a curve, made once per curve. Integrators are class instances, so every curve's calls
 * go to the same few methods and optimized code does not have to be thrown away when another curve comes
 * along (per-curve closures made V8 deoptimize at every switch).
 */
export function integratorFor(curve: Curve): Integrator {
  const known = integrators.get(curve);
  if (known) return known;
  const made: Integrator = curve instanceof CubicCurve ? new CubicIntegrator(curve) : new GenericIntegrator(speedOf(curve));
  integrators.set(curve, made);
  return made;
}

/** Any curve, through its derivative. */
class GenericIntegrator implements Integrator {
  constructor(private readonly fn: SpeedFn) {}
  speed(segment: number, t: number): number {
    return this.fn(segment, t);
  }
  length(segment: number, a: number, b: number, tol: number): number {
    return integrateSpeed(this.fn, segment, a, b, tol);
  }
  step(segment: number, a: number, b: number, tol: number): number {
    return integrateSpeed(this.fn, segment, a, b, tol);
  }
  speedDot(): number {
    return NaN;
  }
}

/**
 * A cubic chain: turning points found per segment on first use (their store allocated then, so a table of
 * chords never pays for it), and for planar and spatial cubics the kernels below, which read a segment's
 * coefficients once per panel instead of once per node; they compute every node's speed with the same
 * operations as CubicCurve.speed, so the integrals are the same numbers.
 */
class CubicIntegrator implements Integrator, PanelRule {
  private readonly cf: Float64Array;
  private readonly dim: number;
  private readonly fn: SpeedFn;
  private breaks: Float64Array | undefined;
  private counts: Int8Array | undefined;

  constructor(private readonly curve: CubicCurve) {
    this.cf = curve.coefficients;
    this.dim = curve.dimension;
    this.fn = speedOf(curve);
  }

  speed(segment: number, t: number): number {
    const dim = this.dim;
    return dim === 2 ? speed2(this.cf, segment * 8, t) : dim === 3 ? speed3(this.cf, segment * 12, t) : this.fn(segment, t);
  }

  panel(segment: number, a: number, b: number): number {
    const dim = this.dim;
    return dim === 2 ? kronrod2(this.cf, segment * 8, a, b) : dim === 3 ? kronrod3(this.cf, segment * 12, a, b) : kronrod(this.fn, segment, a, b);
  }

  length(segment: number, a: number, b: number, tol: number): number {
    const c = this.countOf(segment);
    if (c === 0) return this.plain(segment, a, b, tol);
    const breaks = this.breaks!;
    let sum = 0;
    let from = a;
    for (let i = 0; i < c; i++) {
      const x = breaks[segment * 3 + i]!;
      if (x <= from) continue;
      if (x >= b) break;
      sum += this.plain(segment, from, x, tol);
      from = x;
    }
    return sum + this.plain(segment, from, b, tol);
  }

  step(segment: number, a: number, b: number, tol: number): number {
    const c = this.countOf(segment);
    const breaks = this.breaks!;
    for (let i = 0; i < c; i++) {
      const x = breaks[segment * 3 + i]!;
      if (x > a && x < b) return this.length(segment, a, b, tol);
    }
    const dim = this.dim;
    return dim === 2 ? gauss5of2(this.cf, segment * 8, a, b) : dim === 3 ? gauss5of3(this.cf, segment * 12, a, b) : gauss5(this.fn, segment, a, b);
  }

  speedDot(segment: number, t: number): number {
    const dim = this.dim;
    const cf = this.cf;
    const base = segment * 4 * dim;
    let dot = 0;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      const c = cf[i + 2 * dim]!, d = cf[i + 3 * dim]!;
      dot += (cf[i + dim]! + t * (2 * c + 3 * t * d)) * (2 * c + 6 * t * d);
    }
    return dot;
  }

  /** One panel, refined until its estimate meets tol (a ≤ b). */
  private plain(segment: number, a: number, b: number, tol: number): number {
    if (!(b > a)) return 0;
    const whole = this.panel(segment, a, b);
    if (lastError <= tol) return whole;
    return adaptive(this, segment, a, b, whole, lastError, tol);
  }

  private countOf(segment: number): number {
    if (!this.counts || !this.breaks) {
      this.breaks = new Float64Array(this.curve.segmentCount * 3);
      this.counts = new Int8Array(this.curve.segmentCount).fill(-1);
    }
    let c = this.counts[segment]!;
    if (c < 0) {
      c = speedTurningPoints(this.curve, segment, this.breaks.subarray(segment * 3, segment * 3 + 3));
      this.counts[segment] = c;
    }
    return c;
  }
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
