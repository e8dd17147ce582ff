/** Canvas plumbing shared by the plots: crisp on high-DPI screens, and a world ↔ screen transform. */

export interface Surface {
  ctx: CanvasRenderingContext2D;
  width: number;
  height: number;
}

/** Sizes the backing store to the element's CSS size × devicePixelRatio and returns a context in CSS pixels. */
export function surface(canvas: HTMLCanvasElement): Surface {
  const dpr = Math.max(1, Math.min(3, window.devicePixelRatio || 1));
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

export interface Frame {
  toScreen(x: number, y: number): [number, number];
  toWorld(px: number, py: number): [number, number];
  /** Screen pixels per world unit. */
  scale: number;
}

/** Equal-scale transform that fits the view box in the surface, y pointing up. */
export function fitFrame(view: { xmin: number; xmax: number; ymin: number; ymax: number }, width: number, height: number, pad = 24): Frame {
  const w = view.xmax - view.xmin, h = view.ymax - view.ymin;
  const scale = Math.min((width - 2 * pad) / w, (height - 2 * pad) / h);
  const ox = (width - w * scale) / 2 - view.xmin * scale;
  const oy = (height + h * scale) / 2 + view.ymin * scale;
  return {
    scale,
    toScreen: (x, y) => [ox + x * scale, oy - y * scale],
    toWorld: (px, py) => [(px - ox) / scale, (oy - py) / scale],
  };
}

/** Axes-style transform of [0, 1] × [lo, hi] into a plot area. */
export function plotFrame(width: number, height: number, lo: number, hi: number, pad = { l: 34, r: 10, t: 10, b: 20 }) {
  const w = width - pad.l - pad.r, h = height - pad.t - pad.b;
  return {
    x: (t: number) => pad.l + t * w,
    y: (v: number) => pad.t + (1 - (v - lo) / (hi - lo)) * h,
    t: (px: number) => (px - pad.l) / w,
    v: (py: number) => lo + (1 - (py - pad.t) / h) * (hi - lo),
    pad, w, h,
  };
}

export function niceStep(span: number, target: number): number {
  const raw = span / Math.max(1, target);
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

export const COLORS = {
  seg0: '#0072b2', seg1: '#cc79a7', wseg: '#d55e00', wspd: '#009e73', ink: '#1d232b', muted: '#5b6572', grid: '#e6eaee', axis: '#b9c2cc', lookup: '#e69f00',
};

export function fmt(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return String(v);
  const s = v.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

export function fmtPoint(p: ArrayLike<number>, digits = 4): string {
  return `(${fmt(p[0]!, digits)}, ${fmt(p[1]!, digits)})`;
}
