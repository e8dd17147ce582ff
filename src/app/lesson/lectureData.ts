/**
 * The lecture's printed worked example, as data (the tests load it from here too): its 17-row sample
 * table for 4 samples per segment and its printed normalized column. These are the lecture's own estimates,
 * not Catmull-Rom values; the lesson shows them beside the real table the core builds.
 */
export interface PrintedRow { segment: number; t: number; arcLength: number; sample: number[] }

export const LECTURE_ROWS: readonly PrintedRow[] = [
  { segment: 0, t: 0.0, arcLength: 0.0, sample: [1.0, 1.0] },
  { segment: 0, t: 0.25, arcLength: 0.5, sample: [1.5, 1.0] },
  { segment: 0, t: 0.5, arcLength: 1.0025, sample: [2.0, 0.95] },
  { segment: 0, t: 0.75, arcLength: 1.505, sample: [2.5, 0.9] },
  { segment: 1, t: 0.0, arcLength: 2.0075, sample: [3.0, 0.85] },
  { segment: 1, t: 0.25, arcLength: 2.2625, sample: [3.25, 0.9] },
  { segment: 1, t: 0.5, arcLength: 2.5318, sample: [3.5, 1.0] },
  { segment: 1, t: 0.75, arcLength: 2.8233, sample: [3.75, 1.15] },
  { segment: 2, t: 0.0, arcLength: 3.0926, sample: [4.0, 1.25] },
  { segment: 2, t: 0.25, arcLength: 3.2426, sample: [4.15, 1.25] },
  { segment: 2, t: 0.5, arcLength: 3.3947, sample: [4.3, 1.225] },
  { segment: 2, t: 0.75, arcLength: 3.5467, sample: [4.45, 1.2] },
  { segment: 3, t: 0.0, arcLength: 3.6988, sample: [4.6, 1.175] },
  { segment: 3, t: 0.25, arcLength: 3.9488, sample: [4.85, 1.175] },
  { segment: 3, t: 0.5, arcLength: 4.1991, sample: [5.1, 1.1875] },
  { segment: 3, t: 0.75, arcLength: 4.4494, sample: [5.35, 1.2] },
  { segment: 3, t: 1.0, arcLength: 4.7187, sample: [5.6, 1.3] },
];

/** The lecture's normalized column, as printed (four decimals). */
export const LECTURE_NORMALIZED: readonly number[] = [0, 0.1059, 0.2124, 0.3189, 0.4254, 0.4795, 0.5365, 0.5983, 0.6554,
  0.6872, 0.7194, 0.7516, 0.7839, 0.8368, 0.8899, 0.9429, 1.0];

/** The 20-row table with segment ends for Method 2: each t = 1 row repeats the next segment's first sample; arc lengths are the printed normalized values. */
export const LECTURE_ROWS_WITH_ENDS: readonly PrintedRow[] = (() => {
  const out: PrintedRow[] = [];
  LECTURE_ROWS.forEach((row, i) => {
    if (i > 0 && row.segment !== LECTURE_ROWS[i - 1]!.segment) {
      out.push({ segment: LECTURE_ROWS[i - 1]!.segment, t: 1, arcLength: LECTURE_NORMALIZED[i]!, sample: row.sample });
    }
    out.push({ ...row, arcLength: LECTURE_NORMALIZED[i]! });
  });
  return out;
})();

/** For each row of the table with segment ends, the lecture's number of its sample (s0 … s16): an end row repeats the next segment's first. */
export const LECTURE_SAMPLE_WITH_ENDS: readonly number[] = (() => {
  const out: number[] = [];
  LECTURE_ROWS.forEach((row, i) => {
    if (i > 0 && row.segment !== LECTURE_ROWS[i - 1]!.segment) out.push(i);
    out.push(i);
  });
  return out;
})();
