/**
 * Every default of the library, in one place. Functions read these; the README documents them once.
 */
export const DEFAULTS = Object.freeze({
  /** Rows per segment of a sample table (the lecture uses 4 on its slides; 16 is a good default). */
  samplesPerSegment: 16,
  /** Store each segment's t = 1 row, the duplicate the lecture adds for Method 2. */
  segmentEnds: true,
  /** Catmull-Rom knot exponent: 0 uniform (the lecture), 0.5 centripetal, 1 chordal. */
  alpha: 0,
  /** How the first and last Catmull-Rom segments get their missing neighbour. */
  ends: 'duplicate' as 'duplicate' | 'reflect',
  /** Method of arcLengthPath: 'exact' (quadrature + Newton), or the lecture's 'lerp' / 'spline'. */
  method: 'exact' as 'lerp' | 'spline' | 'exact',
  /** Relative tolerance of the exact method's quadrature and inverse, as a fraction of a segment's length. */
  tolerance: 1e-13,
  /** Samples checkProfile takes of a profile. */
  profileChecks: 2048,
  /** Largest samples per segment accepted. */
  maxSamplesPerSegment: 65536,
  /** Largest table accepted, in rows. */
  maxRows: 1 << 24,
});
