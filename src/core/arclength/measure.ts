/**
 * The exact arc length of a curve between two parameters (segment, t), by the same adaptive quadrature the
 * exact method uses — for readouts, tests and error measurements.
 */
import { DEFAULTS } from '../defaults.js';
import type { Curve, SegmentParam } from '../types.js';
import { checkFinite, show } from '../validate.js';
import { integratorFor } from './quadrature.js';
import { checkCurve } from './sampleTable.js';

export function arcLengthBetween(curve: Curve, from: SegmentParam = { segment: 0, t: 0 }, to: SegmentParam = { segment: curve.segmentCount - 1, t: 1 }): number {
  const fn = 'arcLengthBetween';
  checkCurve(fn, curve);
  const a = param(fn, 'from', curve, from);
  const b = param(fn, 'to', curve, to);
  if (a.segment > b.segment || (a.segment === b.segment && a.t > b.t)) return -arcLengthBetween(curve, to, from);
  const lengths = integratorFor(curve);
  let total = 0;
  for (let k = a.segment; k <= b.segment; k++) {
    const t0 = k === a.segment ? a.t : 0;
    const t1 = k === b.segment ? b.t : 1;
    const rough = lengths.length(k, 0, 1, Infinity);
    total += lengths.length(k, t0, t1, Math.max(rough, 1e-300) * DEFAULTS.tolerance);
  }
  return total;
}

function param(fn: string, name: string, curve: Curve, p: SegmentParam): SegmentParam {
  if (!p || typeof p !== 'object') throw new TypeError(`${fn}: ${name} must be { segment, t }, got ${show(p)}`);
  if (!Number.isInteger(p.segment) || p.segment < 0 || p.segment >= curve.segmentCount) {
    throw new RangeError(`${fn}: ${name}.segment must be an integer from 0 to ${curve.segmentCount - 1}, got ${show(p.segment)}`);
  }
  const t = checkFinite(fn, `${name}.t`, p.t);
  if (t < 0 || t > 1) throw new RangeError(`${fn}: ${name}.t must be from 0 to 1, got ${show(t)}`);
  return { segment: p.segment, t };
}
