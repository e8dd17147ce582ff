/**
 * Small typed arrays from a shared slab. A typed array of more than 64 bytes gets an ArrayBuffer of its own
 * in V8, about 1 µs each (an off-heap backing store, and pressure on the collector): most of what a
 * 4-segment curve costs to build. Views into one 128 kB ArrayBuffer cost about 20 ns. Only for arrays that
 * never leave the core (a path's index, a constructor's scratch), since a view keeps its whole slab alive
 * and transferring one would detach the others.
 */
const SLAB = 1 << 17;
/** Requests above this many bytes get a buffer of their own. */
const SMALL = 1 << 14;
let slab = new ArrayBuffer(0);
let used = 0;

/** An 8-byte aligned region of `bytes` bytes: its buffer, with its offset left in `slabOffset`. */
export let slabOffset = 0;
export function region(bytes: number): ArrayBuffer {
  const size = Math.ceil(bytes / 8) * 8;
  if (size > SMALL) {
    slabOffset = 0;
    return new ArrayBuffer(size);
  }
  if (used + size > slab.byteLength) {
    slab = new ArrayBuffer(SLAB);
    used = 0;
  }
  slabOffset = used;
  used += size;
  return slab;
}

/** A Float64Array of n zeros (from the slab when small). */
export function float64s(n: number): Float64Array {
  const buffer = region(n * 8);
  return new Float64Array(buffer, slabOffset, n);
}
