/** How numbers are written on screen: fixed decimals, no "-0", points as (x, y). */

export function fmt(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return String(v);
  // A scale far below any screen's (a curve 1e-200 long): toFixed takes at most 100 digits.
  if (digits > 20) return v === 0 ? '0' : v.toExponential(3);
  const s = v.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

export function fmtPoint(p: ArrayLike<number>, digits = 4): string {
  return `(${fmt(p[0]!, digits)}, ${fmt(p[1]!, digits)})`;
}

/** Scientific notation with two decimals, for errors: 1.98e-13; an error of exactly zero is "0", not "0.00e+0". */
export const sci = (v: number): string => (v === 0 ? '0' : v.toExponential(2));

/** A plain number without trailing zeros, at most `digits` decimals: 0.1875, 3, 1.25. */
export const plain = (v: number, digits = 4): string => {
  const r = Number(v.toFixed(digits));
  return String(Object.is(r, -0) ? 0 : r);
};

/** "1 segment", "4 segments". */
export const count = (n: number, word: string): string => `${n} ${word}${n === 1 ? '' : 's'}`;
