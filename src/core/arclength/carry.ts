/**
 * What keeps state per curve (closestPoint's index) hears here of each partial update (updateArcLengthPath),
 * to carry its state to the new curve for the changed segments only. A module registers when it is loaded,
 * so a bundle without closestPoint has none, and closestPoint alone does not bring in the path's code.
 */
import type { Curve } from '../types.js';

export type Carry = (from: Curve, to: Curve, first: number, last: number) => void;

export const carriers: Carry[] = [];
