/**
 * Timing helpers: every figure is the median of repeated samples, taken in rounds that interleave the
 * subjects (round r starts at subject r mod count), after a warm-up. A full garbage collection runs before
 * each phase (and its warm-up), not before every sample: right after a forced collection V8 has shrunk its
 * heap, and the next large typed arrays pay for growing it again (measured: a 170 000-row table build
 * went from 6.5 ms to 39 ms when every sample followed a collection).
 */
import v8 from 'node:v8';
import vm from 'node:vm';

/** A full collection: global.gc when node runs with --expose-gc, else the same function enabled here. */
export const collect: () => void = (() => {
  const exposed = (globalThis as { gc?: () => void }).gc;
  if (exposed) return exposed;
  v8.setFlagsFromString('--expose-gc');
  const gc = vm.runInNewContext('gc') as (() => void) | undefined;
  return typeof gc === 'function' ? gc : () => {};
})();

export function median(values: readonly number[]): number {
  const v = [...values].sort((a, b) => a - b);
  const m = v.length >> 1;
  return v.length % 2 ? v[m]! : 0.5 * (v[m - 1]! + v[m]!);
}

/**
 * Milliseconds per call of fn, repeating it until at least minMs have passed and it ran at least minCalls
 * times. With warm, one untimed call comes first, so the allocator and the collector are in this function's
 * steady state, not in whatever the previous subject left behind.
 */
export function timePerCall(fn: () => void, minMs: number, minCalls = 1, warm = false): number {
  if (warm) fn();
  let count = 0;
  const start = performance.now();
  let now = start;
  do {
    fn();
    count++;
    now = performance.now();
  } while (now - start < minMs || count < minCalls);
  return (now - start) / count;
}

/**
 * Runs `rounds` rounds over the tasks, each round in a rotated order; returns each task's samples.
 * A task returns one sample (any unit).
 */
export function interleaved(tasks: readonly (() => number)[], rounds: number): number[][] {
  const samples = tasks.map(() => [] as number[]);
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < tasks.length; j++) {
      const i = (j + r) % tasks.length;
      samples[i]!.push(tasks[i]!());
    }
  }
  return samples;
}

/** Keeps checksums alive so no loop is optimized away. */
export let sink = 0;
export function consume(x: number): void {
  sink += x === x ? 1 : 0;
}
