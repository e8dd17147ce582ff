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
import { CubicCurve, norm, speedTurningPoints, versionOf } from '../curves/cubicCurve.js';

/** |C'(t)| of one segment. */
export type SpeedFn = (segment: number, t: number) => number;

/** The fastest speed function a curve allows: the cubic's own, or one through derivative() into scratch. */
export function speedOf(curve: Curve): SpeedFn {
  if (curve instanceof CubicCurve) return (segment, t) => curve.speed(segment, t);
  const scratch = new Array<number>(curve.dimension).fill(0);
  return (segment, t) => norm(curve.derivative(segment, t, scratch), curve.dimension);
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

/**
 * A panel whose 15-point Kronrod value differs from its own 7-point Gauss value by at most this fraction of
 * the value is "smooth": the 7-point rule alone is then accurate to well within the exact method's 1e-13 on
 * every part of it, which is what lets a query integrate a part of a row with 7 nodes instead of 15+.
 */
export const SMOOTH = 1e-14;

let lastError = 0;

/** One 15-point Kronrod panel on [a, b] of f(t); the difference from the embedded Gauss rule is left in lastError. */
function kronrod(f: (t: number) => number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  const f0 = f(c);
  let k = WK0 * f0;
  let g = WG0 * f0;
  for (let j = 0; j < 7; j++) {
    const dx = h * XK[j]!;
    const fsum = f(c - dx) + f(c + dx);
    k += WK[j]! * fsum;
    if (j & 1) g += WG[j >> 1]! * fsum;
  }
  lastError = Math.abs((k - g) * h);
  return k * h;
}

/**
 * Panels one integral may split into. Real segments need a few dozen at most; the budget only bounds the
 * work on pathological input (coordinates near the limits of floating point), where the estimate stalls.
 */
const PANEL_BUDGET = 4096;
let budget = 0;

function adaptive(rule: Lengths, a: number, b: number, whole: number, err: number, tol: number): number {
  budget = PANEL_BUDGET;
  return refine(rule, a, b, whole, err, tol, 0);
}

function refine(rule: Lengths, a: number, b: number, whole: number, err: number, tol: number, depth: number): number {
  // Stop where the estimate is down to rounding (a tolerance below it can never be met) or the panel is tiny.
  // (The rounding is the curve's own where its derivative is an approximation: see Curve.accuracy.)
  if (err <= tol || err <= rule.floor * Math.abs(whole) || depth >= 40 || b - a < 1e-15 || budget <= 0) return whole;
  budget -= 2;
  const m = 0.5 * (a + b);
  const left = rule.panel(a, m);
  const errLeft = lastError;
  const right = rule.panel(m, b);
  const errRight = lastError;
  if (errLeft + errRight <= tol) return left + right;
  return refine(rule, a, m, left, errLeft, tol / 2, depth + 1) + refine(rule, m, b, right, errRight, tol / 2, depth + 1);
}

/** Arc length of a curve's segments between parameters: the speed, and ∫|C'| split at its turning points. */
export interface Integrator {
  /** The function named in an error about a custom curve's non-finite values. */
  name: string;
  /** |C'(t)| on `segment` (call it as a method). */
  speed(segment: number, t: number): number;
  /**
   * The relative tolerance the exact method aims at on this curve: DEFAULTS.tolerance, or the curve's own
   * `accuracy` where its derivative is an approximation coarser than that.
   */
  readonly tolerance: number;
  /** ∫ from a to b (a ≤ b) of |C'(t)| dt on `segment`, to the absolute tolerance `tol`. */
  length(segment: number, a: number, b: number, tol: number): number;
  /** The same over a short step (a Newton correction): the 7-point rule unless a turning point lies inside. */
  step(segment: number, a: number, b: number, tol: number): number;
  /** The 7-point Gauss rule on [a, b], trusted only inside a smooth row. */
  gauss7(segment: number, a: number, b: number): number;
  /**
   * |C'(t)|, leaving v'/v in `bend1` and v''/v in `bend2` (v = |C'|; both scale-free, NaN where unknown):
   * v' = C'·C''/v and v'' = (|C''|² + C'·C''' − v'²)/v.
   */
  speedBends(segment: number, t: number): number;
  /** The same, with only bend1 (v'/v): what the first guess needs at a row's ends. */
  speedBend(segment: number, t: number): number;
  readonly bend1: number;
  readonly bend2: number;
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
}

/**
 * The integrator of a curve: cubic chains get kernels that read a segment's coefficients once per panel,
 * other curves go through their derivative. Made per path or per call (cheap: no per-segment storage), and
 * class instances, so every curve's calls go to the same few methods and optimized code serves them all.
 */
export function integratorFor(curve: Curve, name: string): Integrator {
  return curve instanceof CubicCurve ? new CubicLengths(curve, name) : new GenericLengths(curve, name);
}

/** A curve's declared `accuracy`: absent, or a number from 0 to 1e-3 (a coarser one would not be exact). */
export function accuracyOf(curve: Curve, name: string): number {
  const a = curve.accuracy;
  if (a === undefined) return 0;
  if (typeof a !== 'number' || !(a >= 0 && a <= 1e-3)) throw new RangeError(`${name}: curve.accuracy must be a number from 0 to 0.001, but it is ${show(a as number)}`);
  return a;
}

/** The RangeError for a custom curve's non-finite point or derivative: which method, segment and t. */
export function nonFinite(fn: string, method: string, segment: number, t: number, value: MutablePoint, dim: number): never {
  const shown = Array.from({ length: dim }, (_, k) => show(value[k]));
  throw new RangeError(`${fn}: curve.${method}(${segment}, ${t}) returned [${shown.join(', ')}], which is not a finite point`);
}

/**
 * What both kinds of curve share: a selected segment (select), its speed in its own units (speedIn; one unit
 * is `unit` long), its Kronrod panel and its turning points (breaks, nb).
 */
abstract class Lengths implements Integrator {
  bend1 = NaN;
  bend2 = NaN;
  readonly rowSmooth: boolean[] = [];
  protected seg = -1;
  protected unit = 1;
  protected readonly breaks = new Float64Array(3);
  /** The segment whose turning points `breaks` holds (found only when an integral needs them), and how many. */
  protected breakSeg = -1;
  private nb = 0;
  /** Pieces of a segment's rows between turning points: bounds, first panel and its error, and row. */
  private readonly pieces: number[] = [];
  protected readonly speedIn = (t: number): number => this.scaledSpeed(t);
  readonly tolerance: number;
  /** The relative error of a panel below which refining it gains nothing: rounding, or the curve's accuracy. */
  readonly floor: number;

  constructor(public name: string, accuracy = 0) {
    this.tolerance = Math.max(DEFAULTS.tolerance, accuracy);
    this.floor = Math.max(1e-15, accuracy);
  }

  protected abstract select(segment: number): void;
  /** The turning points of the speed on `segment` into breaks; how many. */
  protected abstract turningPoints(segment: number): number;
  protected abstract scaledSpeed(t: number): number;
  abstract panel(a: number, b: number): number;
  abstract speedBends(segment: number, t: number): number;
  speedBend(segment: number, t: number): number {
    return this.speedBends(segment, t);
  }

  speed(segment: number, t: number): number {
    this.select(segment);
    return this.scaledSpeed(t) * this.unit;
  }

  length(segment: number, a: number, b: number, tol: number): number {
    this.select(segment);
    const nb = this.turns(segment);
    const scaledTol = tol / this.unit;
    let sum = 0;
    let from = a;
    for (let i = 0; i < nb; i++) {
      const x = this.breaks[i]!;
      if (x <= from) continue;
      if (x >= b) break;
      sum += this.plain(from, x, scaledTol);
      from = x;
    }
    return (sum + this.plain(from, b, scaledTol)) * this.unit;
  }

  step(segment: number, a: number, b: number, tol: number): number {
    this.select(segment);
    const nb = this.turns(segment);
    for (let i = 0; i < nb; i++) {
      const x = this.breaks[i]!;
      if (x > a && x < b) return this.length(segment, a, b, tol);
    }
    return this.g7(a, b) * this.unit;
  }

  gauss7(segment: number, a: number, b: number): number {
    this.select(segment);
    return this.g7(a, b) * this.unit;
  }

  segmentRows(segment: number, n: number, out: Float64Array, o: number): void {
    this.select(segment);
    const c = this.turns(segment);
    const breaks = this.breaks;
    const pieces = this.pieces;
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
        const whole = this.panel(from, to);
        pieces[count * 5] = from;
        pieces[count * 5 + 1] = to;
        pieces[count * 5 + 2] = whole;
        pieces[count * 5 + 3] = lastError;
        pieces[count * 5 + 4] = j - 1;
        count++;
        rough += whole;
        ok = ok && lastError <= SMOOTH * whole;
        if (to >= b) break;
        // A turning point inside the row: benign or not.
        this.speedBends(segment, to);
        ok = ok && 9 * h * h * Math.abs(this.bend2) <= 1;
        from = to;
      }
      this.rowSmooth[j - 1] = ok;
    }
    // Then each piece refined to the row's share of the tolerance, and the rows summed in order.
    const unit = this.unit;
    const tol = (Math.max(rough * unit, 1e-300) * this.tolerance) / n / unit;
    let row = -1, sum = 0;
    for (let p = 0; p < count; p++) {
      const j = pieces[p * 5 + 4]!;
      if (j !== row) {
        if (row >= 0) out[o + row] = sum * unit;
        row = j;
        sum = 0;
      }
      const whole = pieces[p * 5 + 2]!, err = pieces[p * 5 + 3]!;
      sum += err <= tol ? whole : adaptive(this, pieces[p * 5]!, pieces[p * 5 + 1]!, whole, err, tol);
    }
    out[o + row] = sum * unit;
  }

  private turns(segment: number): number {
    if (segment !== this.breakSeg) {
      this.breakSeg = segment;
      this.nb = this.turningPoints(segment);
    }
    return this.nb;
  }

  /** The 7-point Gauss rule on [a, b], in the selected segment's units. */
  protected g7(a: number, b: number): number {
    const c = 0.5 * (a + b);
    const h = 0.5 * (b - a);
    let g = WG0 * this.scaledSpeed(c);
    for (let j = 0; j < 3; j++) {
      const dx = h * XK[2 * j + 1]!;
      g += WG[j]! * (this.scaledSpeed(c - dx) + this.scaledSpeed(c + dx));
    }
    return g * h;
  }

  /** One panel, refined until its estimate meets tol (a ≤ b), in the selected segment's units. */
  private plain(a: number, b: number, tol: number): number {
    if (!(b > a)) return 0;
    const whole = this.panel(a, b);
    if (lastError <= tol) return whole;
    return adaptive(this, a, b, whole, lastError, tol);
  }
}

/** Any curve, through its derivative; a non-finite derivative is an error naming segment and t. */
class GenericLengths extends Lengths {
  private readonly scratch: number[];

  constructor(private readonly curve: Curve, name: string) {
    super(name, accuracyOf(curve, name));
    this.scratch = new Array<number>(curve.dimension).fill(0);
  }
  protected select(segment: number): void {
    this.seg = segment;
  }
  protected turningPoints(): number {
    return 0;
  }
  protected scaledSpeed(t: number): number {
    const { curve, scratch, seg } = this;
    const v = norm(curve.derivative(seg, t, scratch), curve.dimension);
    if (!(v < Infinity)) nonFinite(this.name, 'derivative', seg, t, scratch, curve.dimension);
    return v;
  }
  panel(a: number, b: number): number {
    return kronrod(this.speedIn, a, b);
  }
  speedBends(segment: number, t: number): number {
    this.bend1 = this.bend2 = NaN;
    return this.speed(segment, t);
  }
}

/**
 * A cubic chain. The frame of one segment (its coefficients, or a copy scaled by a power of two when they are
 * extreme) is selected on first use and kept while the calls stay on that segment; so are its turning points.
 * The kernels compute every node's speed with the same operations as CubicCurve.speed, so on ordinary
 * segments the integrals are the same numbers.
 */
class CubicLengths extends Lengths {
  private readonly cf: Float64Array;
  private readonly dim: number;
  /** The selected segment's coefficients' array and offset. */
  private src: Float64Array;
  private off = 0;
  private scratch: Float64Array | null = null;
  private version = -1;

  constructor(private readonly curve: CubicCurve, name: string) {
    super(name);
    this.cf = curve.coefficients;
    this.src = this.cf;
    this.dim = curve.dimension;
  }

  panel(a: number, b: number): number {
    const dim = this.dim;
    return dim === 2 ? kronrod2(this.src, this.off, a, b) : dim === 3 ? kronrod3(this.src, this.off, a, b) : kronrod(this.speedIn, a, b);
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

  override speedBend(segment: number, t: number): number {
    this.select(segment);
    const dim = this.dim, cf = this.src, base = this.off;
    let vv = 0, va = 0;
    for (let k = 0; k < dim; k++) {
      const i = base + k;
      const c = cf[i + 2 * dim]!, d = cf[i + 3 * dim]!;
      const v = cf[i + dim]! + t * (2 * c + 3 * t * d);
      vv += v * v;
      va += v * (2 * c + 6 * t * d);
    }
    this.bend1 = va / vv;
    return Math.sqrt(vv) * this.unit;
  }

  protected override g7(a: number, b: number): number {
    return this.dim === 2 ? gauss7of2(this.src, this.off, a, b) : super.g7(a, b);
  }

  /** |C'(t)| of the selected segment, in its scaled units (CubicCurve.speed's operations). */
  protected scaledSpeed(t: number): number {
    const dim = this.dim, cf = this.src, o = this.off;
    if (dim === 2) return speed2(cf, o, t);
    let sum = 0;
    for (let k = 0; k < dim; k++) {
      const i = o + k;
      const v = cf[i + dim]! + t * (2 * cf[i + 2 * dim]! + 3 * t * cf[i + 3 * dim]!);
      sum += v * v;
    }
    return Math.sqrt(sum);
  }

  protected turningPoints(segment: number): number {
    return speedTurningPoints(this.curve, segment, this.breaks);
  }

  /**
   * Makes `segment` the selected one: its coefficients as they are, or scaled when they are extreme. Where
   * the chain's array has changed hands since (withKeyframe's versions share one), nothing kept is trusted.
   */
  protected select(segment: number): void {
    const version = versionOf(this.curve);
    if (version !== this.version) {
      this.version = version;
      this.seg = this.breakSeg = -1;
    }
    if (segment === this.seg) return;
    this.seg = segment;
    const dim = this.dim;
    const cf = this.cf;
    const base = segment * 4 * dim;
    let big = 0;
    for (let i = base + dim; i < base + 4 * dim; i++) big = Math.max(big, Math.abs(cf[i]!));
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
}

/*
 * Kernels for cubic segments in power basis, coefficients [a, b, c, d] × dimension from offset o, written out
 * for planar and spatial curves (the build's hot loop): the speed at a node is CubicCurve.speed's,
 * v = b + t·(2c + 3t·d) per coordinate, sqrt of the sum of squares in coordinate order.
 */

/** CubicCurve.speed of a planar segment. */
function speed2(cf: Float64Array, o: number, t: number): number {
  const vx = cf[o + 2]! + t * (2 * cf[o + 4]! + 3 * t * cf[o + 6]!);
  const vy = cf[o + 3]! + t * (2 * cf[o + 5]! + 3 * t * cf[o + 7]!);
  return Math.sqrt(vx * vx + vy * vy);
}

/** The 7-point Gauss rule for a planar cubic segment: the exact method's query step. */
function gauss7of2(cf: Float64Array, o: number, a: number, b: number): number {
  const c = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let g = WG0 * speed2(cf, o, c);
  for (let j = 0; j < 3; j++) {
    const dx = h * XK[2 * j + 1]!;
    g += WG[j]! * (speed2(cf, o, c - dx) + speed2(cf, o, c + dx));
  }
  return g * h;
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
