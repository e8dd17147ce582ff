/** Canvas plumbing shared by the drawings: crisp on high-DPI screens, and the app's colours. */

export interface Surface {
  ctx: CanvasRenderingContext2D;
  width: number;
  height: number;
}

/** Sizes the backing store to the element's CSS size × devicePixelRatio and returns a context in CSS pixels. */
/**
 * Canvas sizes measured at the start of a frame, before it writes to the page: reading clientWidth after the
 * writes would make the browser lay the whole page out again, once for each canvas (with 2,000 keyframes in
 * the table and as handles, several ms each). Used once, by the next surface() of that canvas.
 */
export const measured = new WeakMap<HTMLCanvasElement, [width: number, height: number]>();

export function surface(canvas: HTMLCanvasElement, scale = 1): Surface {
  const dpr = Math.max(1, Math.min(3, window.devicePixelRatio || 1)) * scale;
  const size = measured.get(canvas);
  measured.delete(canvas);
  const width = Math.max(1, size ? size[0] : canvas.clientWidth);
  const height = Math.max(1, size ? size[1] : canvas.clientHeight);
  const w = Math.round(width * dpr), h = Math.round(height * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const ctx = canvas.getContext('2d')!;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return { ctx, width, height };
}

/** Okabe–Ito colours (colour-blind safe), as the page's stylesheet names them. */
export const COLORS = {
  seg0: '#0072b2', seg1: '#cc79a7', wseg: '#d55e00', wspd: '#009e73', ink: '#1d232b', muted: '#5b6572', grid: '#e6eaee', axis: '#b9c2cc', lookup: '#e69f00',
};
