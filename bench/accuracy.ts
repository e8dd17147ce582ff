/**
 * The benchmark's correctness part, measured against the independent reference (bench/reference.ts):
 *
 *   position error  |library.pointAt(u) − C(the parameter where the true arc length is u·L)|, over the given
 *                   positions; maximum and RMS, relative to the true length L and to the mean segment L/n;
 *   length error    (the library's reported length − L) / L;
 *   uniformity      over `steps` equal time steps u_k = k/steps, the true arc length S_k where the library
 *                   evaluates the curve; the maximum of |ΔS_k − mean ΔS| / mean ΔS, and the number of
 *                   steps with ΔS_k < 0 (the object stepping backwards);
 *   dense sweep     the same count of backward steps over a much finer sweep (denseSteps), read from the
 *                   parameters alone: the true arc length only decreases where (segment, t) does;
 *   curve check     the largest distance between the library's own curve and the reference curve at the
 *                   same (segment, t), relative to L: ≈ 1e-16 when the reference is the curve it draws.
 * No timings here: the vitest check runs this part alone.
 */
import { randomPositions, type BenchCurve } from './curves.js';
import { ReferenceCurve, type Ends } from './reference.js';
import type { Built, Subject } from './subjects.js';

export interface Accuracy {
  /** True length, from the reference. */
  length: number;
  segments: number;
  lengthError: number;
  maxError: number;
  rmsError: number;
  /** maxError and rmsError relative to L and to the mean segment length L / n. */
  maxRelLength: number;
  rmsRelLength: number;
  maxRelSegment: number;
  rmsRelSegment: number;
  /** max |ΔS − mean| / mean over the playback steps. */
  uniformity: number;
  backwardSteps: number;
  /** Backward steps over a finer sweep of `denseSteps` equal steps (from the parameters alone). */
  denseSteps: number;
  denseBackward: number;
  curveCheck: number;
  samples: number;
}

/** The reference curve and its points at the accuracy positions, shared by every subject of one curve. */
export interface ReferenceSet {
  readonly ref: ReferenceCurve;
  readonly positions: Float64Array;
  /** 2 numbers per position. */
  readonly points: Float64Array;
}

/** Accuracy positions: `random` seeded uniform values, the playback grid k/steps, and the two ends. */
export function accuracyPositions(random: number, steps: number, seed = 0xacc): Float64Array {
  const r = randomPositions(random, seed);
  const out = new Float64Array(random + steps + 1);
  out.set(r);
  for (let k = 0; k <= steps; k++) out[random + k] = k / steps;
  return out;
}

export function referenceSet(curve: BenchCurve, ends: Ends, positions: Float64Array): ReferenceSet {
  const ref = new ReferenceCurve(curve.keyframes, ends);
  const points = new Float64Array(positions.length * 2);
  const p = [0, 0];
  for (let i = 0; i < positions.length; i++) {
    ref.pointAtS(positions[i]!, p);
    points[2 * i] = p[0]!;
    points[2 * i + 1] = p[1]!;
  }
  return { ref, positions, points };
}

/** Steps of a sweep u_k = k/steps at which (segment, t) goes backwards. */
export function backwardInSweep(built: Built, steps: number): number {
  let backward = 0;
  let prev = built.param(0);
  for (let k = 1; k <= steps; k++) {
    const q = built.param(k / steps);
    if (q.segment < prev.segment || (q.segment === prev.segment && q.t < prev.t)) backward++;
    prev = q;
  }
  return backward;
}

export function measureAccuracy(built: Built, set: ReferenceSet, steps: number, denseSteps = 0): Accuracy {
  const { ref, positions, points } = set;
  const L = ref.length;
  const n = ref.segments;
  const p = [0, 0];
  let max = 0, sum2 = 0;
  for (let i = 0; i < positions.length; i++) {
    built.pointAt(positions[i]!, p);
    const dx = p[0]! - points[2 * i]!, dy = p[1]! - points[2 * i + 1]!;
    const e = Math.sqrt(dx * dx + dy * dy);
    if (!(e <= max)) max = e; // NaN propagates as the maximum
    sum2 += e * e;
  }
  const rms = Math.sqrt(sum2 / positions.length);

  const S = new Float64Array(steps + 1);
  for (let k = 0; k <= steps; k++) {
    const q = built.param(k / steps);
    S[k] = ref.sAt(q.segment, q.t);
  }
  const mean = (S[steps]! - S[0]!) / steps;
  let worst = 0, backward = 0;
  for (let k = 0; k < steps; k++) {
    const d = S[k + 1]! - S[k]!;
    if (d < 0) backward++;
    const dev = Math.abs(d - mean) / mean;
    if (!(dev <= worst)) worst = dev;
  }

  let check = 0;
  const q = [0, 0];
  const checks = Math.min(2000, 20 * n);
  for (let i = 0; i < checks; i++) {
    const segment = Math.min(n - 1, Math.floor((i * n) / checks));
    const t = ((i * 0.6180339887498949) % 1);
    built.curveAt(segment, t, p);
    ref.point(segment, t, q);
    const e = Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!);
    if (!(e <= check)) check = e;
  }

  const seg = L / n;
  return {
    length: L,
    segments: n,
    lengthError: (built.length - L) / L,
    maxError: max,
    rmsError: rms,
    maxRelLength: max / L,
    rmsRelLength: rms / L,
    maxRelSegment: max / seg,
    rmsRelSegment: rms / seg,
    uniformity: worst,
    backwardSteps: backward,
    denseSteps,
    denseBackward: denseSteps > 0 ? backwardInSweep(built, denseSteps) : 0,
    curveCheck: check / L,
    samples: positions.length,
  };
}

/** Builds every subject on one curve and measures it; one reference per end convention. */
export function correctness(curve: BenchCurve, list: Subject[], random: number, steps: number, denseSteps = 0): Map<string, Accuracy> {
  const positions = accuracyPositions(random, steps);
  const sets = new Map<Ends, ReferenceSet>();
  const out = new Map<string, Accuracy>();
  for (const subject of list) {
    let set = sets.get(subject.ends);
    if (!set) {
      set = referenceSet(curve, subject.ends, positions);
      sets.set(subject.ends, set);
    }
    const built = subject.prepare(curve.keyframes)();
    out.set(subject.id, measureAccuracy(built, set, steps, denseSteps));
  }
  return out;
}
