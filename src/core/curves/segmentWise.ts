/**
 * The lecture's speed-control problem, as a function: u ∈ [0, 1] over the whole curve is split into
 * segment c = floor(u·N) and local t = u·N − c, so every segment takes the same time whatever its length,
 * and the traveller rushes along long segments and crawls along short ones.
 */
import type { Curve, MutablePoint, SegmentParam } from '../types.js';
import { clampUnit, outFor, typeError } from '../validate.js';

/** The segment and local t that segment-wise playback uses at whole-curve parameter u (clamped to [0, 1]). */
export function segmentWiseParam(curve: Curve, u: number): SegmentParam {
  return paramOf('segmentWiseParam', curve, u);
}

/** The point segment-wise playback reaches at u: curve.point(floor(u·N), u·N − floor(u·N)). */
export function segmentWise<O extends MutablePoint = number[]>(curve: Curve, u: number, out?: O): O {
  const { segment, t } = paramOf('segmentWise', curve, u);
  return curve.point(segment, t, outFor('segmentWise', out, curve.dimension));
}

function paramOf(fn: string, curve: Curve, u: number): SegmentParam {
  const c = curve as Curve | null;
  if (!c || typeof c !== 'object' || typeof c.point !== 'function' || !Number.isInteger(c.segmentCount) || c.segmentCount < 1) {
    typeError(fn, 'curve must be a Curve (from catmullRom, hermite, bezier, polyline or graph)', curve);
  }
  const uu = clampUnit(fn, 'u', u);
  const n = curve.segmentCount;
  const x = uu * n;
  const segment = Math.min(n - 1, Math.floor(x));
  return { segment, t: x - segment };
}
