/** Canvas plumbing shared by the drawings: crisp on high-DPI screens, and the app's colours. */

export interface Surface {
  ctx: CanvasRenderingContext2D;
  width: number;
  height: number;
}

/** Sizes the backing store to the element's CSS size × devicePixelRatio and returns a context in CSS pixels. */
export function surface(canvas: HTMLCanvasElement, scale = 1): Surface {
  const dpr = Math.max(1, Math.min(3, window.devicePixelRatio || 1)) * scale;
  const width = Math.max(1, canvas.clientWidth);
  const height = Math.max(1, canvas.clientHeight);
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
