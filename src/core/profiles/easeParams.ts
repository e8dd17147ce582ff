/** The shared rule of the two eases' parameters: 0 ≤ t1 ≤ t2 ≤ 1, both finite. */
import { checkFinite, rangeError, show } from '../validate.js';

export function checkEasePair(fn: string, t1: number, t2: number): void {
  checkFinite(fn, 't1', t1);
  checkFinite(fn, 't2', t2);
  if (t1 < 0 || t1 > 1) rangeError(fn, 't1 (end of the ease-in) must be from 0 to 1', t1);
  if (t2 < 0 || t2 > 1) rangeError(fn, 't2 (start of the ease-out) must be from 0 to 1', t2);
  if (t1 > t2) throw new RangeError(`${fn}: t1 (${show(t1)}) must not be greater than t2 (${show(t2)})`);
}
