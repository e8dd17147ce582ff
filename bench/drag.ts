/**
 * The cost of one keyframe drag: keyframe k moves, the curve is rebuilt with catmullRom, and the arc-length
 * table is either updated in the segments the keyframe shapes (curve.segmentsAffectedBy →
 * updateArcLengthPath) or rebuilt whole (arcLengthPath). Each timed call alternates between two positions
 * of the keyframe, so every update does real work. three.js and curve-interpolator have no partial update:
 * their figure is the full rebuild after the move, for reference.
 */
import { CatmullRomCurve3, Vector3 } from 'three';
import { CurveInterpolator } from 'curve-interpolator';
import { arcLengthPath, catmullRom, updateArcLengthPath, type ArcLengthPath, type Method } from 'arcpace';
import type { Point2 } from './curves.js';
import type { Ends } from './reference.js';
import { consume, interleaved, median, timePerCall } from './timing.js';

export interface DragFigures {
  method: Method;
  ends: Ends;
  keyIndex: number;
  segments: [number, number];
  /** Milliseconds, medians. */
  fullRebuild: number;
  partialUpdate: number;
  /** Including the catmullRom call that both need. */
  fullWithCurve: number;
  partialWithCurve: number;
  /** partialUpdate / fullRebuild, and the same with the curve included. */
  ratio: number;
  ratioWithCurve: number;
  /** Largest |updated − rebuilt| over the arc-length column, relative to the length. */
  agreement: number;
}

export interface PeerDrag {
  library: string;
  setting: string;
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
  const fullOnly = () => {
    flip ^= 1;
    consume(arcLengthPath(curves[flip]!, options).length);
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
  // Warm up, then interleave.
  for (const f of [partialOnly, fullOnly, partialCurve, fullCurve]) timePerCall(f, 20);
  const samples = interleaved([partialOnly, fullOnly, partialCurve, fullCurve].map((f) => () => timePerCall(f, minMs, 3, true)), rounds);
  const [p, f, pc, fc] = samples.map(median) as [number, number, number, number];

  // The updated table must be the rebuilt one.
  path = updateArcLengthPath(arcLengthPath(curves[0]!, options), curves[1]!, first, last);
  const rebuilt = arcLengthPath(curves[1]!, options);
  let worst = 0;
  for (let r = 0; r < rebuilt.table.rows; r++) {
    worst = Math.max(worst, Math.abs(path.table.arcLength[r]! - rebuilt.table.arcLength[r]!));
  }
  return {
    method, ends, keyIndex: k, segments: [first, last],
    fullRebuild: f, partialUpdate: p, fullWithCurve: fc, partialWithCurve: pc,
    ratio: p / f, ratioWithCurve: pc / fc,
    agreement: worst / rebuilt.length,
  };
}

/** three.js and curve-interpolator after the same move: a full rebuild is all they offer. */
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
  const variants = [moved(keyframes, k, 0, 0), moved(keyframes, k, 37, -23)];
  const interp = new CurveInterpolator(variants[0]!, { tension: 0, alpha: 0 });
  const mapper = interp._curveMapper as unknown as { arcLengths: number[]; getSamples: (i: number) => unknown };
  const interpDrag = () => {
    flip ^= 1;
    interp.points = variants[flip]!;
    void mapper.arcLengths;
    for (let i = 0; i < segments; i++) mapper.getSamples(i);
  };
  for (const f of [threeDrag, interpDrag]) timePerCall(f, 20);
  const samples = interleaved([threeDrag, interpDrag].map((f) => () => timePerCall(f, minMs, 3, true)), rounds);
  return [
    { library: 'three.js', setting: '16 chords per segment, updateArcLengths()', fullRebuild: median(samples[0]!) },
    { library: 'curve-interpolator', setting: 'defaults, points replaced, tables rebuilt', fullRebuild: median(samples[1]!) },
  ];
}
