/**
 * The speed profile s(t), the velocity v(t) below it, and both Watsons' true speed over the loop. They paint
 * what the view model gives them; the plots' axes come from the canvas's size.
 */
import { fmt, plain } from '../derive/format.js';
import { gridLines, plotFrame, type PlotFrame } from '../derive/frame.js';
import type { SpeedSeries } from '../derive/speed.js';
import type { ProfilePlot } from '../derive/viewModel.js';
import { COLORS, surface } from './canvas.js';

/** `seconds`: the x axis is time, 0 to that many seconds, labelled in seconds (else the fraction 0 to 1). */
function axes(ctx: CanvasRenderingContext2D, f: PlotFrame, ticks: { values: number[]; digits: number }, ui: number, seconds?: number): void {
  ctx.strokeStyle = COLORS.grid;
  ctx.fillStyle = COLORS.muted;
  ctx.font = `${11 * ui}px system-ui, sans-serif`;
  ctx.lineWidth = 1;
  for (const v of ticks.values) {
    ctx.beginPath(); ctx.moveTo(f.x(0), f.y(v)); ctx.lineTo(f.x(1), f.y(v)); ctx.stroke();
    ctx.fillText(fmt(v, ticks.digits), 4, f.y(v) + 4 * ui);
  }
  for (let i = 0; i <= 4; i++) {
    const t = i / 4;
    ctx.beginPath(); ctx.moveTo(f.x(t), f.y(f.lo)); ctx.lineTo(f.x(t), f.y(f.hi)); ctx.stroke();
    const label = seconds === undefined ? String(t) : `${plain(t * seconds, 2)}${i === 4 ? ' s' : ''}`;
    // The last label ends at the plot's right edge, inside the canvas.
    const x = i === 4 ? f.x(t) - ctx.measureText(label).width : f.x(t) - 6 * ui;
    ctx.fillText(label, x, f.y(f.lo) + 14 * ui);
  }
}

/**
 * A plot's title, drawn last on a white box so that its lines (and the playhead) pass under it, not through
 * it; and the plot's first thing for a reader.
 */
function title(ctx: CanvasRenderingContext2D, f: PlotFrame, text: string, ui: number): void {
  ctx.font = `${11 * ui}px system-ui, sans-serif`;
  const x = f.x(0) + 4, y = f.pad.t + 10 * ui, w = ctx.measureText(text).width;
  ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
  ctx.fillRect(x - 2, y - 10 * ui, w + 4, 13 * ui);
  ctx.fillStyle = COLORS.ink;
  ctx.fillText(text, x, y);
}

function playhead(ctx: CanvasRenderingContext2D, f: PlotFrame, t: number, ui: number): void {
  ctx.strokeStyle = COLORS.lookup;
  ctx.lineWidth = 2 * ui;
  ctx.beginPath(); ctx.moveTo(f.x(t), f.y(f.lo)); ctx.lineTo(f.x(t), f.y(f.hi)); ctx.stroke();
}

function line(ctx: CanvasRenderingContext2D, f: PlotFrame, values: ArrayLike<number>, color: string, width: number): void {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  const n = values.length - 1;
  for (let i = 0; i <= n; i++) {
    const v = values[i]!;
    const y = f.y(Number.isFinite(v) ? v : 0);
    if (i === 0) ctx.moveTo(f.x(i / n), y); else ctx.lineTo(f.x(i / n), y);
  }
  ctx.stroke();
}

/** s(t) with the uniform diagonal for reference, the keyframes' arc lengths for keyframe timing, and the playhead. */
/** A row of the Sample table marked on a plot (linked highlighting): a dotted line, in ink. */
function rowMark(ctx: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number, ui: number): void {
  ctx.save();
  ctx.strokeStyle = COLORS.ink;
  ctx.lineWidth = 1.5 * ui;
  ctx.setLineDash([2 * ui, 3 * ui]);
  ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
  ctx.restore();
}

/** `hover`: a row of the Sample table marked, at its s and the time the speed-controlled Watson passes it. */
export function drawProfile(canvas: HTMLCanvasElement, plot: ProfilePlot, f: PlotFrame, time: number, ui: number, hover: { t: number; s: number } | null = null): void {
  const { ctx } = surface(canvas);
  const ticks = f.lo < 0 || f.hi > 1 ? { values: [f.lo, 0, 0.5, 1, f.hi], digits: 1 } : { values: [0, 0.5, 1], digits: 1 };
  axes(ctx, f, ticks, ui);
  ctx.strokeStyle = COLORS.axis;
  ctx.setLineDash([4, 4]);
  ctx.beginPath(); ctx.moveTo(f.x(0), f.y(0)); ctx.lineTo(f.x(1), f.y(1)); ctx.stroke();
  ctx.setLineDash([]);
  line(ctx, f, plot.distance, COLORS.wspd, 2.5 * ui);
  // Horizontal guides at each keyframe's arc length (keyframe timing): the traveller must be there at the handle's time.
  ctx.strokeStyle = 'rgba(0,114,178,0.35)';
  ctx.lineWidth = 1;
  for (const y of plot.guides) { ctx.beginPath(); ctx.moveTo(f.x(0), f.y(y)); ctx.lineTo(f.x(1), f.y(y)); ctx.stroke(); }
  playhead(ctx, f, time, ui);
  if (hover) {
    rowMark(ctx, f.x(0), f.y(hover.s), f.x(hover.t), f.y(hover.s), ui);
    rowMark(ctx, f.x(hover.t), f.y(hover.s), f.x(hover.t), f.y(f.lo), ui);
    ctx.fillStyle = COLORS.ink;
    ctx.beginPath(); ctx.arc(f.x(hover.t), f.y(hover.s), 4 * ui, 0, 2 * Math.PI); ctx.fill();
  }
  title(ctx, f, 's(t)  distance', ui);
}

export function drawVelocity(canvas: HTMLCanvasElement, plot: ProfilePlot, time: number, ui: number): void {
  const { ctx, width, height } = surface(canvas);
  const { velocity: v, lo, hi } = plot;
  const f = plotFrame(width, height, lo, hi, { l: 34 * ui, r: 10, t: 8, b: 18 * ui });
  // Labels spaced for the plot's range: a spiky custom profile can reach far above 1.
  axes(ctx, f, gridLines(lo, hi, Math.max(1, Math.floor((height - 26) / (28 * ui)))), ui);
  line(ctx, f, v, COLORS.seg0, 2 * ui);
  playhead(ctx, f, time, ui);
  title(ctx, f, 'v(t)  velocity', ui);
}

/** `show`: which Watsons' lines to draw (and scale the axis for). */
/** `hover`: a row of the Sample table marked at the times (0 … 1 of the playback) each Watson passes it. */
export function drawSpeedPlot(canvas: HTMLCanvasElement, series: SpeedSeries, time: number, ui: number, show = { segment: true, speed: true }, seconds?: number,
  hover: { segment: number; speed: number | null } | null = null, ticks: readonly { x: number; label: string }[] = []): void {
  const { ctx, width, height } = surface(canvas);
  let hi = 0;
  const drawn = [show.segment ? series.segmentWise : [], show.speed ? series.controlled : [], show.speed ? series.limit ?? [] : []];
  for (const s of drawn) for (const v of s) if (Number.isFinite(v)) hi = Math.max(hi, v);
  hi = hi > 0 ? hi * 1.1 : 1;
  const f = plotFrame(width, height, 0, hi, { l: 40 * ui, r: 10, t: 8, b: 18 * ui });
  axes(ctx, f, gridLines(0, hi, Math.max(2, Math.floor((height - 26) / (28 * ui)))), ui, seconds);
  if (show.segment) line(ctx, f, series.segmentWise, COLORS.wseg, 2 * ui);
  if (series.limit && show.speed) {
    // The speed limit where the speed-controlled Watson is, dashed: his speed stays under it.
    ctx.save();
    ctx.setLineDash([6 * ui, 4 * ui]);
    line(ctx, f, series.limit, COLORS.ink, 1.5 * ui);
    ctx.restore();
  }
  if (show.speed) line(ctx, f, series.controlled, COLORS.wspd, 2 * ui);
  if (show.speed && ticks.length) {
    // When the speed-controlled Watson passes each keyframe: a tick down from the top, named, in his colour.
    ctx.strokeStyle = COLORS.wspd;
    ctx.fillStyle = COLORS.wspd;
    ctx.lineWidth = 1.5 * ui;
    ctx.font = `600 ${10 * ui}px system-ui, sans-serif`;
    const room = ticks.length > 1 ? Math.min(...ticks.slice(1).map((t, i) => f.x(t.x) - f.x(ticks[i]!.x))) : Infinity;
    for (const t of ticks) {
      const x = f.x(t.x);
      ctx.beginPath(); ctx.moveTo(x, f.y(f.hi)); ctx.lineTo(x, f.y(f.hi) + 7 * ui); ctx.stroke();
      if (room >= 18 * ui) ctx.fillText(t.label, x + 2 * ui, f.y(f.hi) + 16 * ui);
    }
  }
  playhead(ctx, f, time, ui);
  if (hover) {
    const marks = [...(show.segment ? [[hover.segment, COLORS.wseg] as const] : []), ...(show.speed && hover.speed !== null ? [[hover.speed, COLORS.wspd] as const] : [])];
    for (const [t, color] of marks) {
      rowMark(ctx, f.x(t), f.y(f.lo), f.x(t), f.y(f.hi), ui);
      ctx.fillStyle = color;
      ctx.beginPath(); ctx.arc(f.x(t), f.y(f.lo), 4 * ui, 0, 2 * Math.PI); ctx.fill();
    }
  }
  title(ctx, f, 'true speed (units/s) over time', ui);
}
