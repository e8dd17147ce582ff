/**
 * A rotation-minimizing frame by another method than the library's, for tests: the rotation method
 * (Bloomenthal, "Calculation of Reference Frames Along a Space Curve", Graphics Gems 1990) — at each of many
 * small steps the normal is turned by the smallest rotation that takes one tangent to the next. Tangents
 * come from curve.derivative at paramAt of equally spaced s.
 */
import type { ArcLengthPath } from 'arcpace';

const cross = (a: number[], b: number[]) => [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
const dot = (a: number[], b: number[]) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
const unit = (a: number[]) => { const n = Math.hypot(...a); return a.map((v) => v / n); };

/** Normals at s = i / (count − 1), from the first normal n0 (perpendicular to the first tangent), by `steps` steps. */
export function referenceNormals(path: ArcLengthPath, count: number, n0: number[], steps: number): number[][] {
  const tangent = (s: number) => { const p = path.paramAt(s); return unit(path.curve.derivative(p.segment, p.t)); };
  let t = tangent(0), n = n0.slice();
  const out = [n.slice()];
  const per = steps / (count - 1);
  for (let j = 1; j <= steps; j++) {
    const next = tangent(j / steps);
    const axis = cross(t, next), sin = Math.hypot(...axis), cos = dot(t, next);
    if (sin > 0) {
      const u = axis.map((v) => v / sin), angle = Math.atan2(sin, cos);
      const uxn = cross(u, n), un = dot(u, n);
      n = n.map((v, k) => v * Math.cos(angle) + uxn[k]! * Math.sin(angle) + u[k]! * un * (1 - Math.cos(angle)));
    }
    n = unit(n.map((v, k) => v - dot(n, next) * next[k]!));
    t = next;
    if (j % per === 0) out.push(n.slice());
  }
  return out;
}
