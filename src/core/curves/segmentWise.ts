/**
 * The lecture's speed-control problem, as a function: u ∈ [0, 1] over the whole curve is split into
 * segment c = floor(u·N) and local t = u·N − c, so every segment takes the same time whatever its length,
 * and the traveller rushes along long segments and crawls along short ones.
 */
import type { Curve, MutablePoint, SegmentParam } from '../types.js';
import { clampUnit } from '../validate.js';

/** The segment and local t that segment-wise playback uses at whole-curve parameter u (clamped to [0, 1]). */
export function segmentWiseParam(curve: Curve, u: number): SegmentParam {
  const uu = clampUnit('segmentWiseParam', 'u', u);
  const n = curve.segmentCount;
  const x = uu * n;
  const segment = Math.min(n - 1, Math.floor(x));
  return { segment, t: x - segment };
}

/** The point segment-wise playback reaches at u: curve.point(floor(u·N), u·N − floor(u·N)). */
export function segmentWise<O extends MutablePoint = number[]>(curve: Curve, u: number, out?: O): O {
  const { segment, t } = segmentWiseParam(curve, u);
  return curve.point(segment, t, out);
}
