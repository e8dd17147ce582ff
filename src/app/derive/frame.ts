/**
 * Screen coordinates, computed from the state and an element's size (never from the last paint): the curve
 * editor's equal-scale transform of the document's view, and the plots' axes.
 */
import type { View } from '../model/doc.js';

export interface Frame {
  toScreen(x: number, y: number): [number, number];
  toWorld(px: number, py: number): [number, number];
  /** Screen pixels per world unit. */
  scale: number;
  width: number;
  height: number;
}

/** The padding, in CSS pixels, between the view box and the canvas edge. */
export const CURVE_PAD = 24;

/** Equal-scale transform that fits the view box in a width × height surface, y pointing up. */
export function curveFrame(view: View, width: number, height: number, pad = CURVE_PAD): Frame {
  const w = view.xmax - view.xmin, h = view.ymax - view.ymin;
  const scale = Math.max(1e-300, Math.min((width - 2 * pad) / w, (height - 2 * pad) / h));
  const ox = (width - w * scale) / 2 - view.xmin * scale;
  const oy = (height + h * scale) / 2 + view.ymin * scale;
  return {
    scale, width, height,
    toScreen: (x, y) => [ox + x * scale, oy - y * scale],
    toWorld: (px, py) => [(px - ox) / scale, (oy - py) / scale],
  };
}

/** The world rectangle a frame shows (wider or taller than the view box, to fill the surface). */
export function visibleBox(f: Frame): View {
  const [xmin, ymax] = f.toWorld(0, 0), [xmax, ymin] = f.toWorld(f.width, f.height);
  return { xmin, xmax, ymin, ymax };
}

export interface PlotPad { l: number; r: number; t: number; b: number }

export interface PlotFrame {
  x(t: number): number;
  y(v: number): number;
  t(px: number): number;
  v(py: number): number;
  pad: PlotPad;
  w: number;
  h: number;
  lo: number;
  hi: number;
}

/** Axes-style transform of [0, 1] × [lo, hi] into a plot area. */
export function plotFrame(width: number, height: number, lo: number, hi: number, pad: PlotPad = { l: 34, r: 10, t: 10, b: 20 }): PlotFrame {
  const w = Math.max(1, width - pad.l - pad.r), h = Math.max(1, height - pad.t - pad.b);
  const span = hi - lo || 1;
  return {
    x: (t) => pad.l + t * w,
    y: (v) => pad.t + (1 - (v - lo) / span) * h,
    t: (px) => (px - pad.l) / w,
    v: (py) => lo + (1 - (py - pad.t) / h) * span,
    pad, w, h, lo, hi,
  };
}

/** A round step (1, 2 or 5 × 10^k) that splits `span` into about `target` parts. */
export function niceStep(span: number, target: number): number {
  const raw = span / Math.max(1, target);
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/** Grid lines over [lo, hi] at a round step, at most `max` of them, counted before any is made. */
export function gridLines(lo: number, hi: number, target: number, max = 200): { values: number[]; step: number; digits: number } {
  const step = niceStep(hi - lo, target);
  const first = Math.ceil(lo / step);
  const count = Math.floor(hi / step) - first + 1;
  const values: number[] = [];
  // A bound fixed before the loop starts: a step below the coordinates' resolution cannot make it run on.
  if (Number.isFinite(count) && count > 0 && count <= max) {
    for (let i = 0; i < count; i++) {
      const v = (first + i) * step;
      values.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    }
  }
  return { values, step, digits: Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) };
}
