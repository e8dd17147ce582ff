/**
 * Where on the curve a point of the plane is nearest: its segment, t and normalized arc length s. Used by a
 * click on the curve (to read its arc length) and a double-click (to add a keyframe to the nearest segment).
 * The core's closestPoint gives the global nearest point (ties to the smaller s), exact for the curve's cubics.
 */
import { closestPoint } from 'arcpace';
import type { Derived } from './derive.js';

export interface Nearest { segment: number; t: number; s: number; distance: number; point: [number, number] }

export function nearestOnCurve(d: Derived, x: number, y: number): Nearest {
  const near = closestPoint(d.path, [x, y]);
  return { segment: near.segment, t: near.t, s: near.s, distance: near.distance, point: [near.point[0]!, near.point[1]!] };
}
