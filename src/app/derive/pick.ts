/**
 * Where on the curve a point of the plane is nearest: its segment, t and normalized arc length s. Used by a
 * click on the curve (to read its arc length) and a double-click (to add a keyframe to the nearest segment).
 */
import type { Derived } from './derive.js';

export interface Nearest { segment: number; t: number; s: number; distance: number; point: [number, number] }

export function nearestOnCurve(d: Derived, x: number, y: number): Nearest {
  // The nearest of the drawn table's samples, then a few golden-section steps of t on either side of it.
  const t = d.pathTable;
  let best = 0, bestD = Infinity;
  for (let r = 0; r < t.rows; r++) {
    const dd = (t.samples[2 * r]! - x) ** 2 + (t.samples[2 * r + 1]! - y) ** 2;
    if (dd < bestD) { bestD = dd; best = r; }
  }
  const segment = t.segment[best]!;
  const n = t.samplesPerSegment || 1;
  const p = [0, 0];
  const dist = (u: number) => { d.curve.point(segment, u, p); return (p[0]! - x) ** 2 + (p[1]! - y) ** 2; };
  let lo = Math.max(0, t.t[best]! - 1 / n), hi = Math.min(1, t.t[best]! + 1 / n);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let i = 0; i < 60; i++) {
    const a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (dist(a) < dist(b)) hi = b; else lo = a;
  }
  const tt = 0.5 * (lo + hi);
  const dd = dist(tt);
  return { segment, t: tt, s: d.path.sAt(segment, tt), distance: Math.sqrt(dd), point: [p[0]!, p[1]!] };
}
