/**
 * The speed profile s(t) with its handles, the velocity v(t) below it, and the measured speed of both Watsons
 * over the loop. Values come from the profile and motions of the core; this file only draws them.
 */
import type { Derived } from '../derive.js';
import { speedSeries } from '../derive.js';
import { COLORS, fmt, niceStep, plotFrame, surface } from './canvas.js';

export type PlotFrame = ReturnType<typeof plotFrame>;

/** Round values from lo to hi, about `target` of them (0 among them when it is in range), and their decimals. */
function niceTicks(lo: number, hi: number, target = 3): { values: number[]; digits: number } {
  const step = niceStep(hi - lo, target);
  const values: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) values.push(Math.abs(v) < 1e-9 * step ? 0 : v);
  return { values, digits: Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) };
}

function axes(ctx: CanvasRenderingContext2D, f: PlotFrame, lo: number, hi: number, yLabel: string, ticks: number[] | { values: number[]; digits: number }): void {
  ctx.strokeStyle = COLORS.grid;
  ctx.fillStyle = COLORS.muted;
  ctx.font = '11px system-ui, sans-serif';
  ctx.lineWidth = 1;
  const list = Array.isArray(ticks) ? ticks : ticks.values;
  for (const v of list) {
    ctx.beginPath(); ctx.moveTo(f.x(0), f.y(v)); ctx.lineTo(f.x(1), f.y(v)); ctx.stroke();
    ctx.fillText(fmt(v, Array.isArray(ticks) ? (v % 1 === 0 ? 0 : 1) : ticks.digits), 4, f.y(v) + 4);
  }
  for (let i = 0; i <= 4; i++) {
    const t = i / 4;
    ctx.beginPath(); ctx.moveTo(f.x(t), f.y(lo)); ctx.lineTo(f.x(t), f.y(hi)); ctx.stroke();
    ctx.fillText(String(t), f.x(t) - 6, f.y(lo) + 14);
  }
  ctx.fillStyle = COLORS.ink;
  ctx.fillText(yLabel, f.x(0) + 4, f.pad.t + 10);
}

function playhead(ctx: CanvasRenderingContext2D, f: PlotFrame, t: number, lo: number, hi: number): void {
  ctx.strokeStyle = COLORS.lookup;
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(f.x(t), f.y(lo)); ctx.lineTo(f.x(t), f.y(hi)); ctx.stroke();
}

export function profileRange(d: Derived): [number, number] {
  let lo = 0, hi = 1;
  for (let i = 0; i <= 200; i++) {
    const s = d.profile.distance(i / 200);
    lo = Math.min(lo, s); hi = Math.max(hi, s);
  }
  return [lo, hi];
}

export function drawProfile(canvas: HTMLCanvasElement, d: Derived, timeFraction: number): PlotFrame {
  const { ctx, width, height } = surface(canvas);
  const [lo, hi] = profileRange(d);
  const f = plotFrame(width, height, lo, hi);
  axes(ctx, f, lo, hi, 's(t)  distance', lo < 0 || hi > 1 ? [lo, 0, 0.5, 1, hi] : [0, 0.5, 1]);
  // The uniform profile for reference.
  ctx.strokeStyle = COLORS.axis;
  ctx.setLineDash([4, 4]);
  ctx.beginPath(); ctx.moveTo(f.x(0), f.y(0)); ctx.lineTo(f.x(1), f.y(1)); ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = COLORS.wspd;
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  const n = Math.max(200, Math.round(f.w));
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    const s = d.profile.distance(t);
    if (i === 0) ctx.moveTo(f.x(t), f.y(s)); else ctx.lineTo(f.x(t), f.y(s));
  }
  ctx.stroke();
  if (d.doc.profile.kind === 'keyframes') {
    // Horizontal guides at each keyframe's arc length: the traveller must be there at the handle's time.
    ctx.strokeStyle = 'rgba(0,114,178,0.35)';
    ctx.lineWidth = 1;
    for (const [, s] of d.timingHandles) { ctx.beginPath(); ctx.moveTo(f.x(0), f.y(s)); ctx.lineTo(f.x(1), f.y(s)); ctx.stroke(); }
  }
  playhead(ctx, f, timeFraction, lo, hi);
  return f;
}

export function drawVelocity(canvas: HTMLCanvasElement, d: Derived, timeFraction: number): void {
  const { ctx, width, height } = surface(canvas);
  const n = Math.max(200, Math.round(width));
  const v = new Float64Array(n + 1);
  let hi = 1.2, lo = 0;
  for (let i = 0; i <= n; i++) {
    v[i] = d.profile.velocity(i / n);
    if (Number.isFinite(v[i])) { hi = Math.max(hi, v[i]! * 1.1); lo = Math.min(lo, v[i]!); }
  }
  const f = plotFrame(width, height, lo, hi, { l: 34, r: 10, t: 8, b: 18 });
  // Labels spaced for the plot's range: a spiky custom profile can reach far above 1.
  axes(ctx, f, lo, hi, 'v(t)  velocity', niceTicks(lo, hi, Math.max(2, Math.floor((height - 26) / 28))));
  ctx.strokeStyle = COLORS.seg0;
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (let i = 0; i <= n; i++) {
    const y = f.y(Number.isFinite(v[i]) ? v[i]! : 0);
    if (i === 0) ctx.moveTo(f.x(i / n), y); else ctx.lineTo(f.x(i / n), y);
  }
  ctx.stroke();
  playhead(ctx, f, timeFraction, lo, hi);
}

export function drawSpeedPlot(canvas: HTMLCanvasElement, d: Derived, timeFraction: number): void {
  const { ctx, width, height } = surface(canvas);
  const a = speedSeries(d.segmentWise), b = speedSeries(d.controlled);
  let hi = 0;
  for (const s of [a, b]) for (const v of s) hi = Math.max(hi, v);
  hi = hi > 0 ? hi * 1.1 : 1;
  const f = plotFrame(width, height, 0, hi, { l: 40, r: 10, t: 8, b: 18 });
  axes(ctx, f, 0, hi, 'speed (units/s) over time', niceTicks(0, hi, Math.max(2, Math.floor((height - 26) / 28))));
  for (const [s, color] of [[a, COLORS.wseg], [b, COLORS.wspd]] as const) {
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let i = 0; i < s.length; i++) {
      const x = f.x(i / (s.length - 1)), y = f.y(s[i]!);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  playhead(ctx, f, timeFraction, 0, hi);
}
