/**
 * The lane pair beside the curve (issue 20): the 2-D curve's offsets at ±width (the core's offset), as points
 * to draw and with their own arc lengths, and where they fold (offsetCusps). Memoized by curve and width.
 */
import { arcLengthPath, offset, offsetCusps, type Curve } from 'arcpace';

export interface Lanes {
  width: number;
  /** Points of the left (+width) and right (−width) lanes, x0 y0 x1 y1 … */
  left: Float64Array;
  right: Float64Array;
  /** Their own arc lengths, and how many cusps each has; null while a drag of a long curve lasts. */
  lengths: { left: number; right: number; leftFolds: number; rightFolds: number } | null;
}

/** Most points a lane is drawn with. */
const MAX_POINTS = 8000;
const memo = new WeakMap<Curve, Map<string, Lanes>>();

/** The lanes of a 2-D curve, or null for any other dimension. `measure`: with their lengths and folds. */
export function lanesOf(curve: Curve, width: number, measure: boolean): Lanes | null {
  if (curve.dimension !== 2) return null;
  let byWidth = memo.get(curve);
  if (!byWidth) memo.set(curve, (byWidth = new Map()));
  const key = `${width}|${measure}`;
  const known = byWidth.get(key) ?? (measure ? undefined : byWidth.get(`${width}|true`));
  if (known) return known;
  const n = curve.segmentCount, steps = Math.max(2, Math.min(16, Math.floor(MAX_POINTS / n)));
  const sides = [offset(curve, width), offset(curve, -width)];
  const [left, right] = sides.map((c) => {
    const pts = new Float64Array(2 * (n * steps + 1));
    const p = [0, 0];
    for (let k = 0; k < n; k++) {
      for (let i = 0; i < steps; i++) { c.point(k, i / steps, p); pts[2 * (k * steps + i)] = p[0]!; pts[2 * (k * steps + i) + 1] = p[1]!; }
    }
    c.point(n - 1, 1, p);
    pts[2 * n * steps] = p[0]!; pts[2 * n * steps + 1] = p[1]!;
    return pts;
  }) as [Float64Array, Float64Array];
  const lengths = measure ? {
    left: arcLengthPath(sides[0]!).length, right: arcLengthPath(sides[1]!).length,
    leftFolds: offsetCusps(curve, width).length, rightFolds: offsetCusps(curve, -width).length,
  } : null;
  const lanes: Lanes = { width, left, right, lengths };
  if (byWidth.size > 8) byWidth.clear();
  byWidth.set(key, lanes);
  return lanes;
}

/** A half-width to start with: a fortieth of the curve's length, to one significant digit. */
export function defaultLaneWidth(length: number): number {
  const w = length / 40;
  if (!(w > 0) || !Number.isFinite(w)) return 0.1;
  const e = 10 ** Math.floor(Math.log10(w));
  return Math.round(w / e) * e;
}
