/**
 * Brute-force references for the geometry tests, sharing no code with src/core/geometry: dense sampling of
 * curve.point, then golden-section refinement around every sampled local minimum.
 */
import type { Curve } from 'arcpace';

export interface Nearest { segment: number; t: number; distance: number }

/** The nearest point of `curve` to q from `samples` samples per segment, each local minimum refined. */
export function bruteNearest(curve: Curve, q: readonly number[], samples: number): Nearest {
  // Math.hypot: squares of subnormal differences would underflow to 0.
  const dist = (segment: number, t: number) => {
    const p = curve.point(segment, t);
    return Math.hypot(...p.map((v, k) => v - q[k]!));
  };
  let best: Nearest = { segment: 0, t: 0, distance: Infinity };
  const d = new Float64Array(samples + 1);
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    for (let i = 0; i <= samples; i++) d[i] = dist(segment, i / samples);
    for (let i = 0; i <= samples; i++) {
      const before = i > 0 ? d[i - 1]! : Infinity, after = i < samples ? d[i + 1]! : Infinity;
      if (!(d[i]! <= before && d[i]! <= after)) continue;
      // Golden section on the two intervals around sample i.
      let a = Math.max(0, (i - 1) / samples), b = Math.min(1, (i + 1) / samples);
      const g = (Math.sqrt(5) - 1) / 2;
      let x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = dist(segment, x1), f2 = dist(segment, x2);
      for (let it = 0; it < 80; it++) {
        if (f1 <= f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = dist(segment, x1); }
        else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = dist(segment, x2); }
      }
      for (const t of [i / samples, x1, x2]) {
        const dt = dist(segment, t);
        if (dt < best.distance) best = { segment, t, distance: dt };
      }
    }
  }
  return best;
}

const GL10 = [[0.1488743389816312, 0.2955242247147529], [0.4333953941292472, 0.2692667193099963], [0.6794095682990244, 0.2190863625159820],
  [0.8650633666889845, 0.1494513491505806], [0.9739065285171717, 0.0666713443086881]].flatMap(([x, w]) => [[-x!, w!], [x!, w!]]);

/**
 * Arc length of segment from a to b: split at every local minimum of the speed (found among 512 samples and
 * refined by golden section: where the curve nearly stops, |C′| has a kink that fools any error estimate),
 * then adaptive Gauss–Legendre on each piece, a panel kept when its 10-point value agrees with its two
 * halves' to 1e-14 of the whole (or the rounding of the speeds), on at most `budget` panels; NaN if the
 * budget runs out (the caller skips the case).
 */
export function bruteLength(curve: Curve, segment: number, a: number, b: number, budget = 20000): number {
  if (!(b > a)) return 0;
  const v = new Array<number>(curve.dimension).fill(0);
  const speed = (t: number) => Math.hypot(...curve.derivative(segment, t, v));
  const gl = (x0: number, x1: number) => {
    const c = 0.5 * (x0 + x1), h = 0.5 * (x1 - x0);
    let sum = 0;
    for (const [x, w] of GL10) sum += w! * speed(c + h * x!);
    return sum * h;
  };
  const N = 512, g = (Math.sqrt(5) - 1) / 2;
  const sp = Array.from({ length: N + 1 }, (_, i) => speed(a + ((b - a) * i) / N));
  const cuts = [a];
  for (let i = 0; i <= N; i++) {
    if (!(sp[i]! <= (i > 0 ? sp[i - 1]! : Infinity) && sp[i]! <= (i < N ? sp[i + 1]! : Infinity))) continue;
    let lo = a + ((b - a) * Math.max(0, i - 1)) / N, hi = a + ((b - a) * Math.min(N, i + 1)) / N;
    for (let it = 0; it < 80; it++) {
      const x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
      if (speed(x1) <= speed(x2)) hi = x2; else lo = x1;
    }
    const m = 0.5 * (lo + hi);
    if (m > cuts[cuts.length - 1]! && m < b) cuts.push(m); // (a minimum at an end is no cut)
  }
  cuts.push(b);
  const top = Math.max(...sp);
  let whole = 0;
  for (let i = 1; i < cuts.length; i++) whole += gl(cuts[i - 1]!, cuts[i]!);
  const floor = Math.max(1e-14 * Math.abs(whole), 64 * Number.EPSILON * top * (b - a), 1e-300);
  let panels = 0, total = 0;
  const stack: [number, number, number, number][] = [];
  for (let i = 1; i < cuts.length; i++) stack.push([cuts[i - 1]!, cuts[i]!, floor * (cuts[i]! - cuts[i - 1]!) / (b - a), gl(cuts[i - 1]!, cuts[i]!)]);
  while (stack.length > 0) {
    const [x0, x1, tol, value] = stack.pop()!;
    if (++panels > budget) return NaN;
    const m = 0.5 * (x0 + x1), left = gl(x0, m), right = gl(m, x1);
    if (Math.abs(left + right - value) <= tol || x1 - x0 < 1e-15) { total += left + right; continue; }
    stack.push([x0, m, tol / 2, left], [m, x1, tol / 2, right]);
  }
  return total;
}
