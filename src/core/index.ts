/**
 * arcpace — arc-length reparameterization and speed control on curves.
 * The public API: explicit named re-exports, nothing else.
 */
export type { Curve, MutablePoint, PointLike, SampleRow, SegmentParam, SpeedProfile } from './types.js';
export { DEFAULTS } from './defaults.js';

export { catmullRom, type CatmullRomOptions } from './curves/catmullRom.js';
export { hermite, type HermiteOptions } from './curves/hermite.js';
export { bezier, type BezierOptions } from './curves/bezier.js';
export { polyline, type PolylineOptions } from './curves/polyline.js';
export { graph, type GraphCurve, type GraphOptions } from './curves/graph.js';
export { svgPath, svgPaths } from './curves/svgPath.js';
export { segmentWise, segmentWiseParam } from './curves/segmentWise.js';
export type { CubicCurve } from './curves/cubicCurve.js';

export { buildSampleTable, rebuildSegments, sampleTableFromRows, tableRow, type SampleTable, type SampleTableOptions } from './arclength/sampleTable.js';
export { locate, pointAtLerp, paramAt, pointAtSpline, type Location } from './arclength/lookup.js';
export { arcLengthPath, updateArcLengthPath, type ArcLengthPath, type ArcLengthPathOptions, type Method } from './arclength/path.js';
export { arcLengthBetween } from './arclength/measure.js';
export { closestPoint, type ClosestPoint, type ClosestPointOptions } from './geometry/closestPoint.js';
export { frames, type Frame, type FramesOptions } from './geometry/frames.js';
export { offset, offsetCusps, type OffsetCurve } from './geometry/offset.js';
export { channel, type Channel, type ChannelKey, type ChannelOptions } from './channel.js';
export { bounds, type Bounds } from './geometry/bounds.js';
export { deserialize, serialize, type SerializedCurve, type SerializedPath } from './serialize.js';
export { spacedPoints } from './geometry/spacedPoints.js';

export { uniform, type UniformProfile } from './profiles/uniform.js';
export { parabolicEase, type ParabolicEase } from './profiles/parabolicEase.js';
export { sineEase, type SineEase } from './profiles/sineEase.js';
export { customProfile, type CustomProfile, type ProfileHandle } from './profiles/customProfile.js';
export { keyframeTiming, type KeyframeTiming } from './profiles/keyframeTiming.js';
export { distanceProfile, type DistanceHandle, type DistanceProfile } from './profiles/distanceProfile.js';
export { checkProfile, type ProfileCheck } from './profiles/checkProfile.js';

export { curvatureLimited, updateCurvatureLimited, type CurvatureLimitedOptions, type CurvatureLimitedPlan } from './plans/curvatureLimited.js';
export { motion, segmentWiseMotion, type Loop, type Motion, type MotionOptions, type SegmentWiseMotionOptions, type TimedProfile } from './motion.js';
export type { Crossing, Marker } from './crossings.js';
