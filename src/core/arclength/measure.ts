/**
 * The exact arc length of a curve between two parameters (segment, t), by the same adaptive quadrature the
 * exact method uses — for readouts, tests and error measurements.
 */
import type { Curve, SegmentParam } from '../types.js';
import { checkBetween, checkSegment, typeError } from '../validate.js';
import { integratorFor } from './quadrature.js';
import { checkCurve, segmentTolerance } from './sampleTable.js';

/**
 * The exact arc length of `curve` between two places given as { segment, t } (from the start and to the end
 * when left out), in curve units.
 */
export function arcLengthBetween(curve: Curve, from?: SegmentParam, to?: SegmentParam): number {
  const fn = 'arcLengthBetween';
  checkCurve(fn, curve);
  const a = param(fn, 'from', curve, from ?? { segment: 0, t: 0 });
  const b = param(fn, 'to', curve, to ?? { segment: curve.segmentCount - 1, t: 1 });
  if (a.segment > b.segment || (a.segment === b.segment && a.t > b.t)) return -arcLengthBetween(curve, to, from);
  const lengths = integratorFor(curve, fn);
  let total = 0;
  for (let k = a.segment; k <= b.segment; k++) {
    total += lengths.length(k, k === a.segment ? a.t : 0, k === b.segment ? b.t : 1, segmentTolerance(lengths, k));
  }
  return total;
}

function param(fn: string, name: string, curve: Curve, p: SegmentParam): SegmentParam {
  if (!p || typeof p !== 'object') typeError(fn, `${name} must be { segment, t }`, p);
  checkSegment(fn, `${name}.segment`, p.segment, curve.segmentCount);
  return { segment: p.segment, t: checkBetween(fn, `${name}.t`, p.t, 0, 1) };
}
