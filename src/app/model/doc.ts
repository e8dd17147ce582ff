/**
 * The app's one document: everything the user made (keyframes, curve options, profile, settings), as a plain
 * JSON-able object, and every rule about it, written once. Derived data (curve, tables, plots) is computed
 * from it by the core and never stored in it.
 */

/** The curve families the editor offers, in the order of the Curve type list. */
export const CURVE_TYPES = ['catmullRom', 'centripetal', 'chordal', 'hermite', 'bezier', 'polyline', 'graph'] as const;
export type CurveType = (typeof CURVE_TYPES)[number];

/** Speed profiles, named as the core names them. */
export const PROFILE_KINDS = ['uniform', 'parabolicEase', 'sineEase', 'custom', 'keyframeTiming', 'constantSpeed', 'curvatureLimited'] as const;
export type ProfileKind = (typeof PROFILE_KINDS)[number];
/** Names an earlier version of the app saved, read as today's. */
export const OLD_PROFILE_KINDS: Readonly<Record<string, ProfileKind>> = { parabolic: 'parabolicEase', sine: 'sineEase', keyframes: 'keyframeTiming' };

export const METHODS = ['lerp', 'spline', 'exact'] as const;
export type Method = (typeof METHODS)[number];

export const ENDS = ['duplicate', 'reflect'] as const;
export type Ends = (typeof ENDS)[number];

export const GRAPH_FNS = ['cos', 'sin'] as const;
export type GraphFn = (typeof GRAPH_FNS)[number];

export type Point = [number, number];

export interface View { xmin: number; xmax: number; ymin: number; ymax: number }

export interface Doc {
  version: 1;
  title: string;
  keyframes: Point[];
  /** Hermite tangents, one per keyframe (used only by the Hermite curve type). */
  tangents: Point[];
  curve: { type: CurveType; ends: Ends; closed: boolean; graph: { fn: GraphFn; x0: number; x1: number; segments: number } };
  samplesPerSegment: number;
  segmentEnds: boolean;
  method: Method;
  profile: {
    kind: ProfileKind; t1: number; t2: number; handles: Point[]; times: number[];
    /** Constant speed and Slow in bends: the (top) speed, in curve units per second. */
    speed: number;
    /** Slow in bends: the largest lateral acceleration v²κ, and the largest speeding up or slowing down, units/s². */
    maxLateral: number;
    maxAccel: number;
  };
  /** Seconds for the whole curve. */
  duration: number;
  loop: boolean;
  /** The s typed into "Look up arc length", or null to follow the speed-controlled Watson. */
  lookup: number | null;
  /** The part of the plane the curve editor shows (equal scale in x and y). */
  view: View;
}

export const LIMITS = {
  keyframes: 2000,
  coordinate: 1e6,
  samplesPerSegment: 4096,
  handles: 64,
  title: 120,
  durationMin: 0.5,
  duration: 600,
  /** Rows of a path table, segments × (samples per segment + 1). */
  rows: 200_000,
  graphSegments: 512,
  graphX: 1000,
  /** Speeds and accelerations of the physical profiles, in curve units per second (squared). */
  speedMin: 1e-3,
  speed: 1e6,
} as const;

/** The physical profiles' settings a new document (or an older one, without them) gets. */
export const PHYSICAL_DEFAULTS = { speed: 1.2, maxLateral: 0.5, maxAccel: 1 } as const;

/** Profiles whose duration comes from the curve and a speed, not from the Duration field. */
export const timedByCurve = (kind: ProfileKind): boolean => kind === 'constantSpeed' || kind === 'curvatureLimited';

/**
 * The most samples per segment a document of `keyframeCount` keyframes may use: its path table, at most
 * `keyframeCount` segments × (n + 1) rows, stays within LIMITS.rows. The one formula both the parser and
 * the editor use.
 */
export function maxSamplesPerSegment(keyframeCount: number): number {
  return Math.max(1, Math.min(LIMITS.samplesPerSegment, Math.floor(LIMITS.rows / Math.max(1, keyframeCount)) - 1));
}

/** keyframeTiming needs one time per keyframe, and one more for the return of a loop. */
export function timeCount(doc: Pick<Doc, 'keyframes' | 'curve'>): number {
  return doc.keyframes.length + (doc.curve.closed ? 1 : 0);
}

/**
 * How a Bézier chain uses `count` control points: an open chain of k segments takes 3k + 1 of them, a closed
 * one 3k; any beyond are unused. b(3i) lie on the curve, b(3i+1) and b(3i+2) are the handles between.
 */
export interface BezierLayout {
  /** Control points the chain uses (the first `used`). */
  used: number;
  segments: number;
  /** At least one segment can be made. */
  valid: boolean;
  /** The fewest control points a chain needs. */
  minimum: number;
}

export function bezierLayout(count: number, closed: boolean): BezierLayout {
  const minimum = closed ? 3 : 4;
  const used = closed ? count - (count % 3) : count - ((count - 1) % 3);
  const valid = used >= minimum;
  return { used: valid ? used : count, segments: valid ? (closed ? used / 3 : (used - 1) / 3) : 0, valid, minimum };
}

/** Whether control point i of a Bézier chain lies on the curve (b0, b3, b6, …). */
export const onCurve = (i: number): boolean => i % 3 === 0;

/** The letter a keyframe is named with on the canvas and in the Keyframes table: b for Bézier control points. */
export const keyLetter = (type: CurveType): 'b' | 'p' => (type === 'bezier' ? 'b' : 'p');

export function evenTimes(count: number): number[] {
  return Array.from({ length: count }, (_, i) => (count > 1 ? i / (count - 1) : 0));
}

/** Catmull-Rom-like tangents, a sensible start for Hermite handles. */
export function defaultTangents(points: readonly Point[]): Point[] {
  return points.map((_, i) => {
    const a = points[Math.max(0, i - 1)]!, b = points[Math.min(points.length - 1, i + 1)]!;
    return [(b[0] - a[0]) / 2, (b[1] - a[1]) / 2];
  });
}

/** The keyframes of a graph curve: (x_i, f(x_i)) at its segment boundaries. */
export function graphKeyframes(g: Doc['curve']['graph']): Point[] {
  const f = g.fn === 'sin' ? Math.sin : Math.cos;
  return Array.from({ length: g.segments + 1 }, (_, i) => {
    const x = g.x0 + ((g.x1 - g.x0) * i) / g.segments;
    return [x, f(x)] as Point;
  });
}

/**
 * The smallest width or height a view may have: far above the rounding of its coordinates (so the grid's
 * steps always advance), and never below 1e-6. A view is widened to it around its centre.
 */
export function minViewSpan(view: View): number {
  const size = Math.max(Math.abs(view.xmin), Math.abs(view.xmax), Math.abs(view.ymin), Math.abs(view.ymax));
  return Math.max(1e-6, 1e-9 * size);
}

/** How far the view's edges may reach: four times the coordinate limit, so a view can show every keyframe with room around. */
export const VIEW_LIMIT = 4 * LIMITS.coordinate;

/**
 * The view the document rules accept, from any four finite numbers: each side at least minViewSpan (widened
 * about its centre), at most the whole range, and every edge within ±VIEW_LIMIT (a box past an edge is moved
 * back inside, keeping its size). Every view the app makes (a zoom, a pan, a typed or fitted view) ends here,
 * so none can leave the range the parser reads back.
 */
export function sanitizeView(view: View): View {
  const lim = VIEW_LIMIT;
  const inside = (lo: number, hi: number, min: number): [number, number] => {
    if (hi - lo >= min && lo >= -lim && hi <= lim) return [lo, hi];
    const c0 = Number.isFinite(lo + hi) ? 0.5 * (lo + hi) : 0;
    let span = Number.isFinite(hi - lo) ? hi - lo : 2 * lim;
    // Widened a little past the least span, so that rounding of the edges cannot leave it a hair short.
    span = Math.min(2 * lim, span >= min ? span : min * (1 + 1e-6));
    const c = Math.min(lim - span / 2, Math.max(-lim + span / 2, c0));
    const a = Math.max(-lim, c - span / 2), b = Math.min(lim, c + span / 2);
    return [a, b > a ? b : Math.min(lim, a + min)];
  };
  // The least span is set by the size of the box once it is in range (its rounding near ±VIEW_LIMIT).
  const min = minViewSpan({
    xmin: Math.max(-lim, Math.min(lim, view.xmin)), xmax: Math.max(-lim, Math.min(lim, view.xmax)),
    ymin: Math.max(-lim, Math.min(lim, view.ymin)), ymax: Math.max(-lim, Math.min(lim, view.ymax)),
  });
  const [xmin, xmax] = inside(view.xmin, view.xmax, min);
  const [ymin, ymax] = inside(view.ymin, view.ymax, min);
  return { xmin, xmax, ymin, ymax };
}

/**
 * A view that shows the given points (or a curve's bounding box) with a margin: `margin` of each side,
 * at least 4 % of the larger side, so a straight horizontal curve still gets some height.
 */
export function fitView(points: readonly (readonly [number, number])[], margin = 0.08): View {
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  for (const [x, y] of points) {
    xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y);
  }
  return fitBox({ xmin, xmax, ymin, ymax }, margin);
}

/** fitView of a box (the points' extremes): infinite extremes (no points) give the unit view. */
export function fitBox({ xmin, xmax, ymin, ymax }: View, margin = 0.08): View {
  if (!Number.isFinite(xmin)) return { xmin: 0, xmax: 1, ymin: 0, ymax: 1 };
  const w = xmax - xmin, h = ymax - ymin;
  const size = Math.max(w, h, 1e-6);
  const mx = Math.max(w * margin, size * 0.04), my = Math.max(h * margin, size * 0.04);
  return sanitizeView({ xmin: xmin - mx, xmax: xmax + mx, ymin: ymin - my, ymax: ymax + my });
}

/**
 * The view scaled by `factor` (< 1 zooms in) about the point (cx, cy), kept within the view's range. A point
 * outside the range (the pointer over the margin of a view at its edge) zooms about the nearest point inside.
 */
export function zoomView(view: View, factor: number, cx = 0.5 * (view.xmin + view.xmax), cy = 0.5 * (view.ymin + view.ymax)): View {
  const lim = VIEW_LIMIT;
  const scale = (lo: number, hi: number, c: number): [number, number] => {
    const at = Math.max(-lim, Math.min(lim, Number.isFinite(c) ? c : 0.5 * (lo + hi)));
    return [at + (lo - at) * factor, at + (hi - at) * factor];
  };
  const [xmin, xmax] = scale(view.xmin, view.xmax, cx);
  const [ymin, ymax] = scale(view.ymin, view.ymax, cy);
  return sanitizeView({ xmin, xmax, ymin, ymax });
}

/** The view moved by (dx, dy) world units, stopping at the edge of the view's range. */
export function panView(view: View, dx: number, dy: number): View {
  const lim = VIEW_LIMIT;
  const mx = Math.max(-lim - view.xmin, Math.min(lim - view.xmax, dx));
  const my = Math.max(-lim - view.ymin, Math.min(lim - view.ymax, dy));
  return sanitizeView({ xmin: view.xmin + mx, xmax: view.xmax + mx, ymin: view.ymin + my, ymax: view.ymax + my });
}
