/**
 * The benchmark's independent high-precision reference, sharing no code with src/core:
 *
 *  - the uniform Catmull-Rom curve evaluated from its blending functions (the matrix form
 *    ½·[1 t t² t³]·M·[p(i−1) p(i) p(i+1) p(i+2)]ᵀ), not from arcpace's power-basis coefficients, with the
 *    end convention of the library being measured: 'reflect' (three.js and curve-interpolator extrapolate
 *    2·p0 − p1 and 2·p(n−1) − p(n−2)) or 'duplicate' (the lecture's, p0 and p(n−1) repeated);
 *  - arc length by adaptive 10-point Gauss–Legendre quadrature (each panel compared with its two halves),
 *    on pieces split at every critical point of the squared speed |C'(t)|², so that the kink-like minimum
 *    of the speed at a tight turn sits at the end of a piece instead of inside one; tolerance 1e-14 of the
 *    segment's length on the coarse estimate, so the accepted (fine) value is well inside 1e-13;
 *  - segment lengths summed with Neumaier's compensated summation;
 *  - the inverse s → (segment, t) by a bracketed Newton iteration on the adaptive integral, to 1e-15 of
 *    the segment's length or until the bracket is down to rounding.
 * Two-dimensional curves only (the benchmark's keyframes are planar). Slow and simple on purpose.
 */

export type Ends = 'reflect' | 'duplicate';

/** 10-point Gauss–Legendre nodes (positive half) and weights on [−1, 1]. */
const GX = [
  0.1488743389816312108848260, 0.4333953941292471907992659, 0.6794095682990244062343274,
  0.8650633666889845107320967, 0.9739065285171717200779640,
];
const GW = [
  0.2955242247147528701738930, 0.2692667193099963550912269, 0.2190863625159820439955349,
  0.1494513491505805931457763, 0.0666713443086881375935688,
];

const REL_TOL = 1e-14;
const UNIFORM_PIECES = 8;
const MAX_DEPTH = 50;

export class ReferenceCurve {
  readonly segments: number;
  readonly ends: Ends;
  /** Total arc length. */
  readonly length: number;
  /** Accumulated length at the start of each segment, and the total: segments + 1 values. */
  readonly cumulative: Float64Array;
  /** Per segment: p(i−1), p(i), p(i+1), p(i+2), x and y: 8 numbers. */
  private readonly ctrl: Float64Array;
  /** Piece breakpoints of every segment (t values), flat; segment k owns pieceStart[k] … pieceStart[k+1]. */
  private readonly bt: Float64Array;
  /** Local arc length of segment k at each of its breakpoints. */
  private readonly bl: Float64Array;
  private readonly pieceStart: Int32Array;
  private readonly segLength: Float64Array;

  constructor(keyframes: readonly (readonly number[])[], ends: Ends) {
    const n = keyframes.length;
    if (n < 2) throw new RangeError('ReferenceCurve: at least 2 keyframes');
    this.ends = ends;
    this.segments = n - 1;
    const key = (j: number, d: number): number => {
      if (j < 0) return ends === 'reflect' ? 2 * keyframes[0]![d]! - keyframes[1]![d]! : keyframes[0]![d]!;
      if (j > n - 1) return ends === 'reflect' ? 2 * keyframes[n - 1]![d]! - keyframes[n - 2]![d]! : keyframes[n - 1]![d]!;
      return keyframes[j]![d]!;
    };
    this.ctrl = new Float64Array(this.segments * 8);
    for (let i = 0; i < this.segments; i++) {
      for (let m = 0; m < 4; m++) {
        this.ctrl[i * 8 + m * 2] = key(i - 1 + m, 0);
        this.ctrl[i * 8 + m * 2 + 1] = key(i - 1 + m, 1);
      }
    }
    const bt: number[] = [];
    const bl: number[] = [];
    this.pieceStart = new Int32Array(this.segments + 1);
    this.segLength = new Float64Array(this.segments);
    for (let k = 0; k < this.segments; k++) {
      this.pieceStart[k] = bt.length;
      const cuts = this.breakpoints(k);
      let rough = 0;
      for (let j = 0; j < 16; j++) rough += this.gauss(k, j / 16, (j + 1) / 16);
      const tol = Math.max(rough, 1e-300) * REL_TOL;
      let local = 0;
      let comp = 0;
      bt.push(cuts[0]!);
      bl.push(0);
      for (let j = 1; j < cuts.length; j++) {
        const a = cuts[j - 1]!, b = cuts[j]!;
        const piece = this.integrate(k, a, b, tol * (b - a));
        const sum = local + piece;
        comp += Math.abs(local) >= Math.abs(piece) ? (local - sum) + piece : (piece - sum) + local;
        local = sum;
        bt.push(b);
        bl.push(local + comp);
      }
      this.segLength[k] = local + comp;
    }
    this.pieceStart[this.segments] = bt.length;
    this.bt = Float64Array.from(bt);
    this.bl = Float64Array.from(bl);
    // Neumaier's compensated running sum of the segment lengths.
    this.cumulative = new Float64Array(this.segments + 1);
    let sum = 0, comp = 0;
    for (let k = 0; k < this.segments; k++) {
      const x = this.segLength[k]!;
      const t = sum + x;
      comp += Math.abs(sum) >= Math.abs(x) ? (sum - t) + x : (x - t) + sum;
      sum = t;
      this.cumulative[k + 1] = sum + comp;
    }
    this.length = this.cumulative[this.segments]!;
  }

  /** Length of segment k. */
  segmentLength(k: number): number {
    return this.segLength[k]!;
  }

  /** The curve's point on segment k at local t, from the blending functions. */
  point(k: number, t: number, out: number[] = [0, 0]): number[] {
    const c = this.ctrl, o = k * 8;
    const t2 = t * t, t3 = t2 * t;
    const b0 = 0.5 * (-t + 2 * t2 - t3);
    const b1 = 0.5 * (2 - 5 * t2 + 3 * t3);
    const b2 = 0.5 * (t + 4 * t2 - 3 * t3);
    const b3 = 0.5 * (-t2 + t3);
    out[0] = b0 * c[o]! + b1 * c[o + 2]! + b2 * c[o + 4]! + b3 * c[o + 6]!;
    out[1] = b0 * c[o + 1]! + b1 * c[o + 3]! + b2 * c[o + 5]! + b3 * c[o + 7]!;
    return out;
  }

  /** |C'(t)| on segment k, from the derivatives of the blending functions. */
  speed(k: number, t: number): number {
    const c = this.ctrl, o = k * 8;
    const t2 = t * t;
    const d0 = 0.5 * (-1 + 4 * t - 3 * t2);
    const d1 = 0.5 * (-10 * t + 9 * t2);
    const d2 = 0.5 * (1 + 8 * t - 9 * t2);
    const d3 = 0.5 * (-2 * t + 3 * t2);
    const x = d0 * c[o]! + d1 * c[o + 2]! + d2 * c[o + 4]! + d3 * c[o + 6]!;
    const y = d0 * c[o + 1]! + d1 * c[o + 3]! + d2 * c[o + 5]! + d3 * c[o + 7]!;
    return Math.sqrt(x * x + y * y);
  }

  /** d/dt |C'(t)|² / 2 = C'(t)·C''(t). */
  private halfSquaredSpeedSlope(k: number, t: number): number {
    const c = this.ctrl, o = k * 8;
    const t2 = t * t;
    const d0 = 0.5 * (-1 + 4 * t - 3 * t2), e0 = 0.5 * (4 - 6 * t);
    const d1 = 0.5 * (-10 * t + 9 * t2), e1 = 0.5 * (-10 + 18 * t);
    const d2 = 0.5 * (1 + 8 * t - 9 * t2), e2 = 0.5 * (8 - 18 * t);
    const d3 = 0.5 * (-2 * t + 3 * t2), e3 = 0.5 * (-2 + 6 * t);
    let dot = 0;
    for (let d = 0; d < 2; d++) {
      const v = d0 * c[o + d]! + d1 * c[o + 2 + d]! + d2 * c[o + 4 + d]! + d3 * c[o + 6 + d]!;
      const a = e0 * c[o + d]! + e1 * c[o + 2 + d]! + e2 * c[o + 4 + d]! + e3 * c[o + 6 + d]!;
      dot += v * a;
    }
    return dot;
  }

  /** 0, 1, every j/8, and every sign change of C'·C'' in (0, 1), bisected to rounding. */
  private breakpoints(k: number): number[] {
    const cuts = new Set<number>();
    for (let j = 0; j <= UNIFORM_PIECES; j++) cuts.add(j / UNIFORM_PIECES);
    const N = 256;
    let ta = 0, fa = this.halfSquaredSpeedSlope(k, 0);
    for (let j = 1; j <= N; j++) {
      const tb = j / N, fb = this.halfSquaredSpeedSlope(k, tb);
      if (fa === 0 && ta > 0) cuts.add(ta);
      else if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
        let lo = ta, hi = tb, flo = fa;
        for (let it = 0; it < 80 && hi - lo > 1e-17; it++) {
          const m = 0.5 * (lo + hi);
          const fm = this.halfSquaredSpeedSlope(k, m);
          if (fm === 0) { lo = hi = m; break; }
          if ((fm < 0) === (flo < 0)) { lo = m; flo = fm; } else hi = m;
        }
        const root = 0.5 * (lo + hi);
        if (root > 0 && root < 1) cuts.add(root);
      }
      ta = tb; fa = fb;
    }
    return Array.from(cuts).sort((a, b) => a - b);
  }

  private gauss(k: number, a: number, b: number): number {
    const c = 0.5 * (a + b), h = 0.5 * (b - a);
    let sum = 0;
    for (let j = 0; j < 5; j++) {
      const dx = h * GX[j]!;
      sum += GW[j]! * (this.speed(k, c - dx) + this.speed(k, c + dx));
    }
    return sum * h;
  }

  /** ∫ from a to b of the speed on segment k, to an absolute tolerance tol (a ≤ b). */
  integrate(k: number, a: number, b: number, tol: number): number {
    if (!(b > a)) return 0;
    return this.adapt(k, a, b, this.gauss(k, a, b), tol, 0);
  }

  private adapt(k: number, a: number, b: number, whole: number, tol: number, depth: number): number {
    const m = 0.5 * (a + b);
    const left = this.gauss(k, a, m), right = this.gauss(k, m, b);
    const both = left + right;
    const diff = Math.abs(both - whole);
    if (diff <= tol || diff <= 4e-16 * Math.abs(both) || depth >= MAX_DEPTH || !(m > a && m < b)) return both;
    return this.adapt(k, a, m, left, tol / 2, depth + 1) + this.adapt(k, m, b, right, tol / 2, depth + 1);
  }

  /** Index j (into bt/bl) of the piece of segment k holding local t. */
  private pieceOfT(k: number, t: number): number {
    let lo = this.pieceStart[k]!, hi = this.pieceStart[k + 1]! - 2;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.bt[mid]! <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  /** Arc length from the start of segment k to local t. */
  localLength(k: number, t: number): number {
    if (t <= 0) return 0;
    if (t >= 1) return this.segLength[k]!;
    const j = this.pieceOfT(k, t);
    const tol = this.segLength[k]! * REL_TOL * (t - this.bt[j]!);
    return this.bl[j]! + this.integrate(k, this.bt[j]!, t, tol);
  }

  /** Arc length from the start of the curve to (segment k, t). */
  sAt(k: number, t: number): number {
    return this.cumulative[k]! + this.localLength(k, t);
  }

  /** (segment, t) at arc length S from the start (clamped to [0, length]). */
  paramAtLength(S: number): { segment: number; t: number } {
    const n = this.segments;
    if (!(S > 0)) return { segment: 0, t: 0 };
    if (S >= this.length) return { segment: n - 1, t: 1 };
    let lo = 0, hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.cumulative[mid]! <= S) lo = mid; else hi = mid - 1;
    }
    const k = lo;
    const segLen = this.segLength[k]!;
    const r = Math.min(Math.max(S - this.cumulative[k]!, 0), segLen);
    // The piece of segment k holding local length r.
    let a = this.pieceStart[k]!, b = this.pieceStart[k + 1]! - 2;
    while (a < b) {
      const mid = (a + b + 1) >> 1;
      if (this.bl[mid]! <= r) a = mid; else b = mid - 1;
    }
    const j = a;
    const ta = this.bt[j]!, tb = this.bt[j + 1]!;
    const target = r - this.bl[j]!;
    const span = this.bl[j + 1]! - this.bl[j]!;
    if (!(span > 0) || target <= 0) return { segment: k, t: ta };
    if (target >= span) return { segment: k, t: tb };
    const tol = segLen * REL_TOL;
    let lo2 = ta, hi2 = tb;
    let x = ta + (tb - ta) * (target / span);
    for (let it = 0; it < 200; it++) {
      const f = this.integrate(k, ta, x, tol * 1e-2) - target;
      if (Math.abs(f) <= segLen * 1e-15) break;
      if (f > 0) hi2 = x; else lo2 = x;
      const v = this.speed(k, x);
      let next = v > 0 ? x - f / v : NaN;
      if (!(next > lo2 && next < hi2)) next = 0.5 * (lo2 + hi2);
      if (next === x || !(hi2 - lo2 > 1e-16)) break;
      x = next;
    }
    return { segment: k, t: x };
  }

  /** The point at normalized arc length s ∈ [0, 1]. */
  pointAtS(s: number, out: number[] = [0, 0]): number[] {
    const p = this.paramAtLength(s * this.length);
    return this.point(p.segment, p.t, out);
  }
}
