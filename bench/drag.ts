/**
 * The cost of one keyframe drag. Keyframe k moves; the new curve is updateArcLengthPath'd in the segments the
 * keyframe shapes (curve.segmentsAffectedBy), against the full rebuild a library without partial updates
 * does: catmullRom and arcLengthPath from the keyframes, a new curve every time (nothing cached from the last
 * one). Each timed call alternates between two positions of the keyframe, so every call does real work.
 *
 *   partialUpdate      updateArcLengthPath(path, newCurve, first, last), the curve already built
 *   partialWithCurve   the same with catmullRom(keyframes) first: the whole drag step, whose catmullRom is O(N)
 *   fullWithCurve      arcLengthPath(catmullRom(keyframes)): the realistic full rebuild
 *   fullRebuild        arcLengthPath(newCurve) on a prebuilt curve, for reference
 * The target ratio is partialUpdate / fullWithCurve. three.js and curve-interpolator have no partial update:
 * their figure is the full rebuild after the move, for reference.
 */
import { CatmullRomCurve3, Vector3 } from 'three';
import { CurveInterpolator } from 'curve-interpolator';
import { arcLengthPath, catmullRom, updateArcLengthPath, type ArcLengthPath, type Method } from 'arcpace';
import type { Point2 } from './curves.js';
import type { Ends } from './reference.js';
import { collect, consume, interleaved, median, timePerCall } from './timing.js';

export interface DragFigures {
  method: Method;
  ends: Ends;
  keyframes: number;
  keyIndex: number;
  segments: [number, number];
  /** Milliseconds, medians of the rounds. */
  partialUpdate: number;
  partialWithCurve: number;
  fullWithCurve: number;
  fullRebuild: number;
  /** partialUpdate / fullWithCurve: the target's figure. */
  ratio: number;
  /** partialWithCurve / fullWithCurve: the whole drag step. */
  ratioWithCurve: number;
  /** Whether the updated path's table is the rebuilt one, bit for bit; else the largest difference / length. */
  agreement: number;
}

export interface PeerDrag {
  library: string;
  setting: string;
  keyframes: number;
  fullRebuild: number;
}

function moved(keyframes: readonly Point2[], k: number, dx: number, dy: number): number[][] {
  return keyframes.map(([x, y], i) => (i === k ? [x + dx, y + dy] : [x, y]));
}

export function measureDrag(keyframes: readonly Point2[], k: number, method: Method, ends: Ends, rounds: number, minMs: number): DragFigures {
  const variants = [moved(keyframes, k, 0, 0), moved(keyframes, k, 37, -23)];
  const curves = variants.map((p) => catmullRom(p, { ends }));
  const options = { method, samplesPerSegment: 16 };
  const [first, last] = curves[1]!.segmentsAffectedBy(k);
  let path: ArcLengthPath = arcLengthPath(curves[0]!, options);
  let flip = 0;

  const partialOnly = () => {
    flip ^= 1;
    path = updateArcLengthPath(path, curves[flip]!, first, last);
  };
  const partialCurve = () => {
    flip ^= 1;
    const curve = catmullRom(variants[flip]!, { ends });
    const [a, b] = curve.segmentsAffectedBy(k);
    path = updateArcLengthPath(path, curve, a, b);
  };
  const fullCurve = () => {
    flip ^= 1;
    consume(arcLengthPath(catmullRom(variants[flip]!, { ends }), options).length);
  };
  const fullOnly = () => {
    flip ^= 1;
    consume(arcLengthPath(curves[flip]!, options).length);
  };
  // The partial updates and the full rebuilds in rounds of their own, each after a full collection: a
  // 100 000-keyframe rebuild leaves tens of MB of garbage, and the collections it calls for would otherwise
  // land on the updates timed next to it, which a drag in an app (no rebuilds) does not pay.
  const timeAll = (tasks: (() => void)[]) => {
    collect();
    // Warm-up long enough for the optimizing compiler to have compiled an update's whole path.
    for (const f of tasks) timePerCall(f, 150);
    return interleaved(tasks.map((f) => () => timePerCall(f, minMs, 3, true)), rounds).map(median);
  };
  const [p, pc] = timeAll([partialOnly, partialCurve]) as [number, number];
  const [fc, f] = timeAll([fullCurve, fullOnly]) as [number, number];

  // The updated path's table must be the rebuilt one (each table made once: path.table is O(rows) per read).
  const updated = updateArcLengthPath(arcLengthPath(curves[0]!, options), curves[1]!, first, last).table;
  const rebuilt = arcLengthPath(curves[1]!, options);
  const fresh = rebuilt.table;
  let worst = 0;
  for (let r = 0; r < fresh.rows; r++) worst = Math.max(worst, Math.abs(updated.arcLength[r]! - fresh.arcLength[r]!));
  return {
    method, ends, keyframes: keyframes.length, keyIndex: k, segments: [first, last],
    partialUpdate: p, partialWithCurve: pc, fullWithCurve: fc, fullRebuild: f,
    ratio: p / fc, ratioWithCurve: pc / fc,
    agreement: worst / rebuilt.length,
  };
}

/** three.js (and, up to 10 000 keyframes, curve-interpolator) after the same move: a full rebuild is all they offer. */
export function measurePeerDrag(keyframes: readonly Point2[], k: number, rounds: number, minMs: number): PeerDrag[] {
  const segments = keyframes.length - 1;
  const vectors = keyframes.map(([x, y]) => new Vector3(x, y, 0));
  const three = new CatmullRomCurve3(vectors, false, 'catmullrom', 0.5);
  three.arcLengthDivisions = 16 * segments;
  three.getLengths();
  const base = vectors[k]!.clone();
  let flip = 0;
  const threeDrag = () => {
    flip ^= 1;
    vectors[k]!.set(base.x + 37 * flip, base.y - 23 * flip, 0);
    three.updateArcLengths();
  };
  const tasks = [threeDrag];
  const withInterp = keyframes.length <= 10_000;
  if (withInterp) {
    const variants = [moved(keyframes, k, 0, 0), moved(keyframes, k, 37, -23)];
    const interp = new CurveInterpolator(variants[0]!, { tension: 0, alpha: 0 });
    const mapper = interp._curveMapper as unknown as { arcLengths: number[]; getSamples: (i: number) => unknown };
    tasks.push(() => {
      flip ^= 1;
      interp.points = variants[flip]!;
      void mapper.arcLengths;
      for (let i = 0; i < segments; i++) mapper.getSamples(i);
    });
  }
  collect();
  for (const f of tasks) timePerCall(f, 20);
  const samples = interleaved(tasks.map((f) => () => timePerCall(f, minMs, 3, true)), rounds);
  const out: PeerDrag[] = [{ library: 'three.js', setting: '16 chords per segment, updateArcLengths()', keyframes: keyframes.length, fullRebuild: median(samples[0]!) }];
  if (withInterp) out.push({ library: 'curve-interpolator', setting: 'defaults, points replaced, tables rebuilt', keyframes: keyframes.length, fullRebuild: median(samples[1]!) });
  return out;
}
