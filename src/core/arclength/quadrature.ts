/**
 * Arc length of one segment by adaptive Gauss–Kronrod quadrature of the speed |C'(t)|
 * (Guenter & Parent 1990 use adaptive Gaussian quadrature for exactly this; the 7/15-point Gauss–Kronrod
 * pair and its error estimate are QUADPACK's, Piessens et al. 1983).
 *
 * A single fixed rule is not enough: where the speed nearly vanishes (a tight turn of a Catmull-Rom segment
 * on random keyframes), |C'| has a kink-like minimum that a 24-point rule integrates to only ~1e-3 of the
 * segment. The adaptive rule splits such panels until the embedded 7-point estimate agrees with the
 * 15-point one to the tolerance, and panels never straddle a turning point of the speed.
 *
 * Scale: a cubic segment whose velocity coefficients are beyond 2^±450 (coordinates under about 1e-135 or
 * over 1e135) is integrated in units of its own size, its coefficients multiplied by a power of two (exact),
 * so that squared speeds neither underflow nor overflow; lengths are scaled back at the end.
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, MutablePoint } from '../types.js';
import { show } from '../validate.js';
import { CubicCurve, speedTurningPoints } from '../curves/cubicCurve.js';

/** |C'(t)| of one segment. */
export type SpeedFn = (segment: number, t: number) => number;

/** The fastest speed function a curve allows: the cubic's own, or one through derivative() into scratch. */
export function speedOf(curve: Curve): SpeedFn {
  if (curve instanceof CubicCurve) return (segment, t) => curve.speed(segment, t);
  const scratch = new Array<number>(curve.dimension).fill(0);
  return (segment, t) => norm(curve.derivative(segment, t, scratch), curve.dimension);
}

/** √(Σ v_k²), in units of the largest |v_k| when the squares would underflow or overflow. */
export function norm(v: ArrayLike<number>, dim: number): number {
  let sum = 0;
  for (let k = 0; k < dim; k++) sum += v[k]! * v[k]!;
  if (sum >= 1e-290 && sum <= 1e290) return Math.sqrt(sum);
  let big = 0;
  for (let k = 0; k < dim; k++) big = Math.max(big, Math.abs(v[k]!));
  if (!(big > 0) || big === Infinity) return big === big ? big : NaN;
  sum = 0;
  for (let k = 0; k < dim; k++) {
    const x = v[k]! / big;
    sum += x * x;
  }
  return Math.sqrt(sum) * big;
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
/** The Gauss 7-point nodes, XK[1], XK[3], XK[5], as constants for the kernels that use only them. */
const G7X1 = 0.949107912342758524526189684047851, G7X2 = 0.741531185599394439863864773280788, G7X3 = 0.405845151377397166906606412076961;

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

/** The 7-point Gauss rule on [a, b] (the Kronrod pair's embedded rule). */
function gauss7(speed: SpeedFn, segment: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let g = WG0 * speed(segment, c);
  for (let j = 0; j < 3; j++) {
    const dx = h * XK[2 * j + 1]!;
    g += WG[j]! * (speed(segment, c - dx) + speed(segment, c + dx));
  }
  return g * h;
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

/**
 * A panel whose 15-point Kronrod value differs from its own 7-point Gauss value by at most this fraction of
 * the value is "smooth": the 7-point rule alone is then accurate to well within the exact method's 1e-13 on
 * every part of it, which is what lets a query integrate a part of a row with 7 nodes instead of 15+.
 */
export const SMOOTH = 1e-14;

/** Arc length of a curve's segments between parameters: the speed, and ∫|C'| split at its turning points. */
export interface Integrator {
  /** The function named in an error about a custom curve's non-finite values. */
  name: string;
  /** |C'(t)| on `segment` (call it as a method). */
  speed(segment: number, t: number): number;
  /** ∫ from a to b (a ≤ b) of |C'(t)| dt on `segment`, to the absolute tolerance `tol`. */
  length(segment: number, a: number, b: number, tol: number): number;
  /**
   * The lengths of segment k's n rows [(j − 1)/n, j/n] (the last ending at exactly 1) into out[o … o + n − 1],
   * each to DEFAULTS.tolerance / n of the segment's length, and whether each row is smooth into `rowSmooth`
   * [0 … n − 1]: one smooth panel (see SMOOTH) between the speed's turning points, and every turning point
   * inside benign (the speed's nearest complex singularity, at distance 1/√|v''/v| from a turning point where
   * v' = 0, lies three rows' widths away or more, so the 7-point rule converges on any part of the row as on
   * a smooth one). The segment's length for the tolerance is the sum of the rows' first panels, which every
   * row computes anyway.
   */
  segmentRows(segment: number, n: number, out: Float64Array, o: number): void;
  readonly rowSmooth: boolean[];
  /** The same over a short step (a Newton correction): five-point Gauss unless a turning point lies inside. */
  step(segment: number, a: number, b: number, tol: number): number;
  /** The 7-point Gauss rule on [a, b], trusted only inside a smooth row. */
  gauss7(segment: number, a: number, b: number): number;
  /** (d|C'|/dt) / |C'| = C'·C'' / |C'|² at t, for Halley's correction (scale-free); NaN where unknown. */
  bend(segment: number, t: number): number;
  /**
   * |C'(t)|, leaving v'/v in `bend1` and v''/v in `bend2` (v = |C'|; both scale-free, NaN where unknown):
   * v' = C'·C''/v and v'' = (|C''|² + C'·C''' − v'²)/v.
   */
  speedBends(segment: number, t: number): number;
  readonly bend1: number;
  readonly bend2: number;
}

/**
 * The integrator of a curve: cubic chains get kernels that read a segment's coefficients once per panel,
 * other curves go through their derivative. Made per path or per call (cheap: no per-segment storage), and
 * class instances, so every curve's calls go to the same few methods and optimized code serves them all.
 */
export function integratorFor(curve: Curve, name: string): Integrator {
  return curve instanceof CubicCurve ? new CubicIntegrator(curve, name) : new GenericIntegrator(curve, name);
}

/** Any curve, through its derivative; a non-finite derivative is an error naming segment and t. */
class GenericIntegrator implements Integrator {
  private readonly fn: SpeedFn;

  constructor(curve: Curve, public name: string) {
    const dim = curve.dimension;
    const scratch = new Array<number>(dim).fill(0);
    this.fn = (segment, t) => {
      const v = norm(curve.derivative(segment, t, scratch), dim);
      if (!(v < Infinity)) nonFinite(this.name, 'derivative', segment, t, scratch, dim);
      return v;
    };
  }
  speed(segment: number, t: number): number {
    return this.fn(segment, t);
  }
  length(segment: number, a: number, b: number, tol: number): number {
    return integrateSpeed(this.fn, segment, a, b, tol);
  }
  step(segment: number, a: number, b: number, tol: number): number {
    return integrateSpeed(this.fn, segment, a, b, tol);
  }
  readonly rowSmooth: boolean[] = [];
  private readonly errors: number[] = [];
  segmentRows(segment: number, n: number, out: Float64Array, o: number): void {
    const errors = this.errors;
    let rough = 0;
    for (let j = 1; j <= n; j++) {
      const a = (j - 1) / n, b = j === n ? 1 : j / n;
      const whole = kronrod(this.fn, segment, a, b);
      out[o + j - 1] = whole;
      errors[j - 1] = lastError;
      rough += whole;
    }
    const tol = (Math.max(rough, 1e-300) * DEFAULTS.tolerance) / n;
    for (let j = 1; j <= n; j++) {
      const whole = out[o + j - 1]!, err = errors[j - 1]!;
      this.rowSmooth[j - 1] = err <= SMOOTH * whole;
      if (err > tol) out[o + j - 1] = adaptive(new SpeedPanels(this.fn), segment, (j - 1) / n, j === n ? 1 : j / n, whole, err, tol);
    }
  }
  gauss7(segment: number, a: number, b: number): number {
    return gauss7(this.fn, segment, a, b);
  }
  bend(): number {
    return NaN;
  }
  readonly bend1 = NaN;
  readonly bend2 = NaN;
  speedBends(segment: number, t: number): number {
    return this.fn(segment, t);
  }
}

/** The RangeError for a custom curve's non-finite point or derivative: which method, segment and t. */
export function nonFinite(fn: string, method: string, segment: number, t: number, value: MutablePoint, dim: number): never {
  const shown = Array.from({ length: dim }, (_, k) => show(value[k]));
  throw new RangeError(`${fn}: curve.${method}(${segment}, ${t}) returned [${shown.join(', ')}], which is not a finite point`);
}

/**
 * A cubic chain. The frame of one segment (its coefficients, or a copy scaled by a power of two when they are
 * extreme) is selected on first use and kept while the calls stay on that segment; so are its turning points.
 * The kernels compute every node's speed with the same operations as CubicCurve.speed, so on ordinary
 * segments the integrals are the same numbers.
 */
class CubicIntegrator implements Integrator, PanelRule {
  bend1 = NaN;
  bend2 = NaN;
  private readonly cf: Float64Array;
  private readonly dim: number;
  /** The selected segment, its coefficients' array and offset, and the length of one scaled unit. */
  private seg = -1;
  private src: Float64Array;
  private off = 0;
  private unit = 1;
  private scratch: Float64Array | null = null;
  /** Turning points of the speed on segment breakSeg (up to 3) and how many. */
  private readonly breaks = new Float64Array(3);
  private breakSeg = -1;
  private nb = 0;

  constructor(private readonly curve: CubicCurve, public name: string) {
    this.cf = curve.coefficients;
    this.src = this.cf;
    this.dim = curve.dimension;
  }

  speed(segment: number, t: number): number {
    this.select(segment);
    return this.speedScaled(t) * this.unit;
  }

  panel(_segment: number, a: number, b: number): number {
    const dim = this.dim;
    return dim === 2 ? kronrod2(this.src, this.off, a, b) : dim === 3 ? kronrod3(this.src, this.off, a, b) : kronrodN(this.src, this.off, dim, a, b);
  }

  length(segment: number, a: number, b: number, tol: number): number {
    this.select(segment);
    const c = this.countOf(segment);
    const unit = this.unit;
    const scaledTol = tol / unit;
    if (c === 0) return this.plain(a, b, scaledTol) * unit;
    const breaks = this.breaks;
    let sum = 0;
    let from = a;
    for (let i = 0; i < c; i++) {
      const x = breaks[i]!;
      if (x <= from) continue;
      if (x >= b) break;
      sum += this.plain(from, x, scaledTol);
      from = x;
    }
    return (sum + this.plain(from, b, scaledTol)) * unit;
  }

  readonly rowSmooth: boolean[] = [];
  /** Pieces of the segment's rows between turning points: bounds, first panel and its error, and row. */
  private pieces: number[] = [];

  segmentRows(segment: number, n: number, out: Float64Array, o: number): void {
    this.select(segment);
    const c = this.countOf(segment);
    const breaks = this.breaks;
    const pieces = this.pieces;
    const smooth = this.rowSmooth;
    let count = 0;
    let rough = 0;
    // First panels of every piece of every row (a row is split at the turning points inside it).
    for (let j = 1; j <= n; j++) {
      const a = (j - 1) / n, b = j === n ? 1 : j / n;
      const h = b - a;
      let ok = true;
      let from = a;
      for (let i = 0; i <= c; i++) {
        const x = i < c ? breaks[i]! : b;
        if (x <= from) continue;
        const to = x < b ? x : b;
        const whole = this.panel(segment, from, to);
        pieces[count * 5] = from;
        pieces[count * 5 + 1] = to;
        pieces[count * 5 + 2] = whole;
        pieces[count * 5 + 3] = lastError;
        pieces[count * 5 + 4] = j - 1;
        count++;
        rough += whole;
        ok = ok && lastError <= SMOOTH * whole;
        if (to >= b) break;
        // A turning point inside the row: benign or not (see segmentRows in Integrator).
        this.speedBends(segment, to);
        ok = ok && 9 * h * h * Math.abs(this.bend2) <= 1;
        from = to;
      }
      smooth[j - 1] = ok;
    }
    // Then each piece refined to the row's share of the tolerance, and the rows summed in order.
    const unit = this.unit;
    const tol = (Math.max(rough * unit, 1e-300) * DEFAULTS.tolerance) / n / unit;
    for (let j = 0; j < n; j++) out[o + j] = 0;
    let row = -1, sum = 0;
    for (let p = 0; p < count; p++) {
      const j = pieces[p * 5 + 4]!;
      if (j !== row) {
        if (row >= 0) out[o + row] = sum * unit;
        row = j;
        sum = 0;
      }
      const whole = pieces[p * 5 + 2]!, err = pieces[p * 5 + 3]!;
      sum += err <= tol ? whole : adaptive(this, segment, pieces[p * 5]!, pieces[p * 5 + 1]!, whole, err, tol);
    }
    if (row >= 0) out[o + row] = sum * unit;
  }

  step(segment: number, a: number, b: number, tol: number): number {
    this.select(segment);
    const c = this.countOf(segment);
    const breaks = this.breaks;
    for (let i = 0; i < c; i++) {
      const x = breaks[i]!;
      if (x > a && x < b) return this.length(segment, a, b, tol);
    }
    const dim = this.dim;
    const g = dim === 2 ? gauss5of2(this.src, this.off, a, b) : dim === 3 ? gauss5of3(this.src, this.off, a, b) : gauss5N(this.src, this.off, dim, a, b);
    return g * this.unit;
  }

  gauss7(segment: number, a: number, b: number): number {
    this.select(segment);
    const dim = this.dim;
    const g = dim === 2 ? gauss7of2(this.src, this.off, a, b) : dim === 3 ? gauss7of3(this.src, this.off, a, b) : gauss7N(this.src, this.off, dim, a, b);
    return g * this.unit;
  }

  bend(segment: number, t: number): number {
    this.select(segment);
    const dim = this.dim;
    const cf = this.src;
    const base = this.off;
    let dot = 0, sum = 0;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      const c = cf[i + 2 * dim]!, d = cf[i + 3 * dim]!;
      const v = cf[i + dim]! + t * (2 * c + 3 * t * d);
      dot += v * (2 * c + 6 * t * d);
      sum += v * v;
    }
    return dot / sum;
  }

  speedBends(segment: number, t: number): number {
    this.select(segment);
    const dim = this.dim;
    const cf = this.src;
    const base = this.off;
    // v''/v = (|C''|²·|C'|² − (C'·C'')² + (C'·C''')·|C'|²) / |C'|⁴, the first two terms as |C' × C''|² (Lagrange's
    // identity), a sum of squares: written as the difference it cancels to noise where the speed is near zero.
    let vv = 0, va = 0, vj = 0, cross = 0;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      const c = cf[i + 2 * dim]!, d = cf[i + 3 * dim]!;
      const v = cf[i + dim]! + t * (2 * c + 3 * t * d);
      const a = 2 * c + 6 * t * d;
      vv += v * v;
      va += v * a;
      vj += v * 6 * d;
      for (let l = 0; l < k; l++) {
        const j = base + l;
        const cl = cf[j + 2 * dim]!, dl = cf[j + 3 * dim]!;
        const w = v * (2 * cl + 6 * t * dl) - (cf[j + dim]! + t * (2 * cl + 3 * t * dl)) * a;
        cross += w * w;
      }
    }
    this.bend1 = va / vv;
    this.bend2 = (cross + vj * vv) / (vv * vv);
    return Math.sqrt(vv) * this.unit;
  }

  /** |C'(t)| of the selected segment, in its scaled units. */
  private speedScaled(t: number): number {
    const dim = this.dim;
    return dim === 2 ? speed2(this.src, this.off, t) : dim === 3 ? speed3(this.src, this.off, t) : speedN(this.src, this.off, dim, t);
  }

  /** One panel, refined until its estimate meets tol (a ≤ b), in the selected segment's units. */
  private plain(a: number, b: number, tol: number): number {
    if (!(b > a)) return 0;
    const whole = this.panel(this.seg, a, b);
    if (lastError <= tol) return whole;
    return adaptive(this, this.seg, a, b, whole, lastError, tol);
  }

  /** Makes `segment` the selected one: its coefficients as they are, or scaled when they are extreme. */
  private select(segment: number): void {
    if (segment === this.seg) return;
    this.seg = segment;
    const dim = this.dim;
    const cf = this.cf;
    const base = segment * 4 * dim;
    let big = 0;
    for (let i = base + dim; i < base + 4 * dim; i++) {
      const v = Math.abs(cf[i]!);
      if (v > big) big = v;
    }
    if (big === 0 || (big > 2 ** -450 && big < 2 ** 450)) {
      this.src = cf;
      this.off = base;
      this.unit = 1;
      return;
    }
    // Coefficients times 2^−e (in two halves, each a representable power of two) are about 1; a length
    // measured in those units is a length times 2^−e.
    const e = Math.floor(Math.log2(big));
    const s1 = 2 ** -Math.trunc(e / 2), s2 = 2 ** (Math.trunc(e / 2) - e);
    const scratch = this.scratch ??= new Float64Array(4 * dim);
    for (let i = 0; i < 4 * dim; i++) scratch[i] = cf[base + i]! * s1 * s2;
    this.src = scratch;
    this.off = 0;
    this.unit = 2 ** e;
  }

  private countOf(segment: number): number {
    if (segment !== this.breakSeg) {
      this.breakSeg = segment;
      this.nb = speedTurningPoints(this.curve, segment, this.breaks);
    }
    return this.nb;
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

/** CubicCurve.speed of a segment of any dimension. */
function speedN(cf: Float64Array, o: number, dim: number, t: number): number {
  let sum = 0;
  for (let k = 0; k < dim; k++) {
    const i = o + k;
    const v = cf[i + dim]! + t * (2 * cf[i + 2 * dim]! + 3 * t * cf[i + 3 * dim]!);
    sum += v * v;
  }
  return Math.sqrt(sum);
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

/** kronrod() for a cubic segment of any dimension. */
function kronrodN(cf: Float64Array, o: number, dim: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  const f0 = speedN(cf, o, dim, c);
  let k = WK0 * f0;
  let g = WG0 * f0;
  for (let j = 0; j < 7; j++) {
    const step = h * XK[j]!;
    const fsum = speedN(cf, o, dim, c - step) + speedN(cf, o, dim, c + step);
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

/** gauss5() for a cubic segment of any dimension. */
function gauss5N(cf: Float64Array, o: number, dim: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let sum = G5W0 * speedN(cf, o, dim, c);
  for (let j = 0; j < 2; j++) {
    const step = h * G5X[j]!;
    sum += G5W[j]! * (speedN(cf, o, dim, c - step) + speedN(cf, o, dim, c + step));
  }
  return sum * h;
}

/** gauss7() for a planar cubic segment, written out: the exact method's query step. */
function gauss7of2(cf: Float64Array, o: number, a: number, b: number): number {
  const bx = cf[o + 2]!, by = cf[o + 3]!;
  const cx = 2 * cf[o + 4]!, cy = 2 * cf[o + 5]!;
  const dx = cf[o + 6]!, dy = cf[o + 7]!;
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  const s1 = h * G7X1, s2 = h * G7X2, s3 = h * G7X3;
  const t0 = c, t1 = c - s1, t2 = c + s1, t3 = c - s2, t4 = c + s2, t5 = c - s3, t6 = c + s3;
  const x0 = bx + t0 * (cx + 3 * t0 * dx), y0 = by + t0 * (cy + 3 * t0 * dy);
  const x1 = bx + t1 * (cx + 3 * t1 * dx), y1 = by + t1 * (cy + 3 * t1 * dy);
  const x2 = bx + t2 * (cx + 3 * t2 * dx), y2 = by + t2 * (cy + 3 * t2 * dy);
  const x3 = bx + t3 * (cx + 3 * t3 * dx), y3 = by + t3 * (cy + 3 * t3 * dy);
  const x4 = bx + t4 * (cx + 3 * t4 * dx), y4 = by + t4 * (cy + 3 * t4 * dy);
  const x5 = bx + t5 * (cx + 3 * t5 * dx), y5 = by + t5 * (cy + 3 * t5 * dy);
  const x6 = bx + t6 * (cx + 3 * t6 * dx), y6 = by + t6 * (cy + 3 * t6 * dy);
  const g = WG0 * Math.sqrt(x0 * x0 + y0 * y0)
    + WG[0]! * (Math.sqrt(x1 * x1 + y1 * y1) + Math.sqrt(x2 * x2 + y2 * y2))
    + WG[1]! * (Math.sqrt(x3 * x3 + y3 * y3) + Math.sqrt(x4 * x4 + y4 * y4))
    + WG[2]! * (Math.sqrt(x5 * x5 + y5 * y5) + Math.sqrt(x6 * x6 + y6 * y6));
  return g * h;
}

/** gauss7() for a spatial cubic segment. */
function gauss7of3(cf: Float64Array, o: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let g = WG0 * speed3(cf, o, c);
  for (let j = 0; j < 3; j++) {
    const step = h * XK[2 * j + 1]!;
    g += WG[j]! * (speed3(cf, o, c - step) + speed3(cf, o, c + step));
  }
  return g * h;
}

/** gauss7() for a cubic segment of any dimension. */
function gauss7N(cf: Float64Array, o: number, dim: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let g = WG0 * speedN(cf, o, dim, c);
  for (let j = 0; j < 3; j++) {
    const step = h * XK[2 * j + 1]!;
    g += WG[j]! * (speedN(cf, o, dim, c - step) + speedN(cf, o, dim, c + step));
  }
  return g * h;
}
