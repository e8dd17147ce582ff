/**
 * The benchmark's curves, seeded and reproducible:
 *   A  the lecture's five keyframes;
 *   B  100 random keyframes in a 1000 × 1000 box;  C  1000;  D  10 000;  E  100 000 (keyframe drags only).
 * The generator is mulberry32 (Tommy Ettinger's), written here so the keyframes depend on nothing else.
 */

export type Point2 = [number, number];

export interface BenchCurve {
  readonly name: 'A' | 'B' | 'C' | 'D' | 'E';
  readonly label: string;
  readonly keyframes: readonly Point2[];
  /** Seed of the random keyframes (none for A). */
  readonly seed: number | null;
}

export const LECTURE_KEYFRAMES: readonly Point2[] = [[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]];

export const SEEDS = { B: 0xb100, C: 0xc1000, D: 0xd10000, E: 0xe100000 } as const;

/** mulberry32: 32-bit state, uniform doubles in [0, 1). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function randomKeyframes(count: number, seed: number, size = 1000): Point2[] {
  const next = mulberry32(seed);
  const out: Point2[] = [];
  for (let i = 0; i < count; i++) out.push([next() * size, next() * size]);
  return out;
}

export function curveA(): BenchCurve {
  return { name: 'A', label: "A: the lecture's 5 keyframes", keyframes: LECTURE_KEYFRAMES, seed: null };
}

export function curveRandom(name: 'B' | 'C' | 'D' | 'E'): BenchCurve {
  const count = name === 'B' ? 100 : name === 'C' ? 1000 : name === 'D' ? 10000 : 100000;
  const seed = SEEDS[name];
  return { name, label: `${name}: ${count} random keyframes`, keyframes: randomKeyframes(count, seed), seed };
}

export function benchCurves(): BenchCurve[] {
  return [curveA(), curveRandom('B'), curveRandom('C'), curveRandom('D')];
}

/** n values uniform in [0, 1), seeded: the query positions. */
export function randomPositions(n: number, seed: number): Float64Array {
  const next = mulberry32(seed);
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = next();
  return out;
}
