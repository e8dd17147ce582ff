/**
 * The curve editor: the curve in alternating segment colours, the table's samples, ticks at equal arc length,
 * both Watsons with their ghost trails, the lookup point, and the keyframe handles (focusable DOM buttons over
 * the canvas). Drawing only: every number comes from the core, through Derived.
 */
import type { SampleTable } from 'arcpace';
import type { Derived } from '../derive.js';
import type { CurveOverlay } from '../lesson.js';
import { COLORS, fitFrame, niceStep, surface, type Frame } from './canvas.js';

const sprites = {
  segment: loadSprite('/watson-segment.svg'),
  speed: loadSprite('/watson-speed.svg'),
};

function loadSprite(src: string): HTMLImageElement {
  const img = new Image();
  img.src = src;
  return img;
}

export interface CurveScene {
  derived: Derived;
  time: number;
  lookupS: number;
  selected: number | null;
  /** What a lesson step draws (default: everything). */
  overlay?: CurveOverlay | null;
  /** The accuracy lens: the curve painted by position error, as 'rgb()' colours between equal-s points. */
  lens?: { points: Float64Array; colors: string[] } | null;
  /** The table whose samples are drawn (default: the document's). */
  table?: SampleTable | null;
}

export const TRAIL_STEPS = 24;

export function drawCurve(canvas: HTMLCanvasElement, scene: CurveScene, onSpriteLoad: () => void): Frame {
  const { ctx, width, height } = surface(canvas);
  const { derived: d, time } = scene;
  const ov: CurveOverlay = scene.overlay ?? { rows: null, chords: false, watsons: 'both', lookup: true, ticks: true };
  const frame = fitFrame(d.doc.view, width, height);
  drawGrid(ctx, frame, width, height);

  // The curve, segment by segment, from the table's samples (dense enough at any n: 24 steps per segment
  // at least, from the curve itself).
  const curve = d.curve;
  const steps = Math.max(8, Math.min(48, Math.round(4000 / curve.segmentCount)));
  const p = [0, 0];
  ctx.lineWidth = 3;
  ctx.lineCap = 'round';
  for (let k = 0; k < curve.segmentCount; k++) {
    ctx.strokeStyle = k % 2 === 0 ? COLORS.seg0 : COLORS.seg1;
    ctx.beginPath();
    for (let j = 0; j <= steps; j++) {
      curve.point(k, j / steps, p);
      const [x, y] = frame.toScreen(p[0]!, p[1]!);
      if (j === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }

  // The accuracy lens: the curve repainted by the chosen method's position error.
  if (scene.lens) {
    const { points, colors } = scene.lens;
    ctx.lineWidth = 6;
    for (let i = 0; i < colors.length; i++) {
      const [x0, y0] = frame.toScreen(points[2 * i]!, points[2 * i + 1]!);
      const [x1, y1] = frame.toScreen(points[2 * i + 2]!, points[2 * i + 3]!);
      ctx.strokeStyle = colors[i]!;
      ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
    }
  }

  // Ticks at equal arc length: 40 along the whole curve, across the curve's direction.
  const tan = [0, 0];
  ctx.strokeStyle = '#3a4350';
  ctx.lineWidth = 1.5;
  const ticks = ov.ticks ? 40 : -1;
  for (let i = 0; i <= ticks; i++) {
    d.path.pointAt(i / ticks, p);
    d.path.tangentAt(i / ticks, tan);
    const [x, y] = frame.toScreen(p[0]!, p[1]!);
    const nx = -tan[1]!, ny = -tan[0]!;
    const len = i % 10 === 0 ? 9 : 5;
    ctx.beginPath();
    ctx.moveTo(x - nx * len, y - ny * len);
    ctx.lineTo(x + nx * len, y + ny * len);
    ctx.stroke();
  }

  // The table's samples as dots (at most a few thousand are drawn; the table keeps them all).
  const table = scene.table ?? d.table;
  const rows = ov.rows === null ? table.rows : Math.min(table.rows, ov.rows);
  const stride = Math.max(1, Math.ceil(rows / 3000));
  if (ov.chords && rows > 1) {
    // The chords between neighbouring samples: what the summed arc length measures.
    ctx.strokeStyle = COLORS.lookup;
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let r = 0; r < rows; r++) {
      const [x, y] = frame.toScreen(table.samples[2 * r]!, table.samples[2 * r + 1]!);
      if (r === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  ctx.fillStyle = COLORS.ink;
  if (ov.rows !== null && rows > 0) {
    // The newest sample, ringed.
    const r = rows - 1;
    const [x, y] = frame.toScreen(table.samples[2 * r]!, table.samples[2 * r + 1]!);
    ctx.strokeStyle = COLORS.lookup;
    ctx.lineWidth = 2.5;
    ctx.beginPath(); ctx.arc(x, y, 8, 0, Math.PI * 2); ctx.stroke();
  }
  // One path for all the dots: a fill per dot costs more than the rest of the frame on large tables. The
  // dots shrink as they crowd (256 samples per segment would otherwise paint the curve black) and are left
  // out below 3 px apart, where they could not be told apart anyway (except where a lesson step is about
  // the samples themselves).
  const spacing = (Math.max(table.totalLength, d.path.length) * frame.scale * stride) / Math.max(1, rows);
  const radius = Math.max(0.8, Math.min(2.3, spacing * 0.18));
  if (spacing >= 3 || ov.rows !== null || ov.chords) {
    ctx.beginPath();
    for (let r = 0; r < rows; r += stride) {
      const [x, y] = frame.toScreen(table.samples[2 * r]!, table.samples[2 * r + 1]!);
      ctx.moveTo(x + radius, y);
      ctx.arc(x, y, radius, 0, Math.PI * 2);
    }
    ctx.fill();
  }

  // Ghost trails: where each Watson is at equal time steps. Uneven spacing is the speed-control problem.
  const duration = d.doc.duration;
  const movers = ov.watsons === 'none' ? [] : ov.watsons === 'segment' ? [d.segmentWise] : [d.segmentWise, d.controlled];
  for (const [m, color, square] of [[d.segmentWise, COLORS.wseg, true], [d.controlled, COLORS.wspd, false]] as const) {
    if (!movers.includes(m)) continue;
    for (let i = 0; i <= TRAIL_STEPS; i++) {
      const tt = Math.min((i / TRAIL_STEPS) * duration, duration * (1 - 1e-9));
      m.pointAt(tt, p);
      const [x, y] = frame.toScreen(p[0]!, p[1]!);
      ctx.globalAlpha = tt <= time + 1e-9 ? 0.85 : 0.25;
      ctx.strokeStyle = color;
      ctx.fillStyle = '#ffffff';
      ctx.lineWidth = 2;
      ctx.beginPath();
      if (square) ctx.rect(x - 5, y - 13, 10, 10);
      else ctx.arc(x, y + 8, 5, 0, Math.PI * 2);
      ctx.fill();
      ctx.stroke();
    }
  }
  ctx.globalAlpha = 1;

  // The lookup point.
  d.path.pointAt(scene.lookupS, p);
  if (ov.lookup) {
    const [x, y] = frame.toScreen(p[0]!, p[1]!);
    ctx.fillStyle = COLORS.lookup;
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x, y - 8); ctx.lineTo(x + 8, y); ctx.lineTo(x, y + 8); ctx.lineTo(x - 8, y); ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }

  // Hermite: each tangent handle (at p + m/3, a DOM button) joined to its keyframe.
  if (d.doc.curve.type === 'hermite') {
    ctx.save();
    ctx.strokeStyle = COLORS.muted;
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    d.doc.keyframes.forEach((k, i) => {
      const m = d.doc.tangents[i];
      if (!m) return;
      const [x0, y0] = frame.toScreen(k[0], k[1]), [x1, y1] = frame.toScreen(k[0] + m[0] / 3, k[1] + m[1] / 3);
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
    });
    ctx.stroke();
    ctx.restore();
  }

  // Keyframe labels (the handles themselves are DOM buttons).
  ctx.font = '600 13px system-ui, sans-serif';
  ctx.fillStyle = COLORS.ink;
  const labelEvery = (n: number) => (n > 40 ? 10 * Math.ceil(n / 400) : 1);
  // A Bézier chain of too few points is drawn as a polyline (see derive): then it has no control polygon.
  const chain = d.doc.curve.type === 'bezier' && d.doc.keyframes.length >= (d.doc.curve.closed ? 3 : 4);
  if (chain) {
    // Every control point, and the control polygon: each on-curve point b(3k) joined to the two points that
    // pull the curve out of it and into the next, b(3k+1) and b(3k+2). Points the chain does not use are grey.
    const all = d.doc.keyframes;
    const used = Math.min(all.length, (d.keyframes.length - 1) * 3 + (d.doc.curve.closed ? 3 : 1));
    const pairs = d.doc.curve.closed ? used : used - 1;
    ctx.save();
    ctx.strokeStyle = COLORS.muted;
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    for (let i = 0; i < pairs && all.length <= 400; i++) {
      if (i % 3 === 1) continue; // b(3k+1) to b(3k+2) is not a handle
      const a = all[i]!, b = all[(i + 1) % used]!;
      const [x0, y0] = frame.toScreen(a[0], a[1]), [x1, y1] = frame.toScreen(b[0], b[1]);
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
    }
    ctx.stroke();
    ctx.restore();
    const every = labelEvery(all.length);
    all.forEach((k, i) => {
      if (i % every !== 0 && i < used) return;
      const [x, y] = frame.toScreen(k[0], k[1]);
      ctx.fillStyle = i < used ? COLORS.ink : COLORS.muted;
      const text = i < used ? `b${i}` : `b${i} (unused)`;
      // Near the right edge the label goes to the point's left, so it is not cut off.
      const w = ctx.measureText(text).width;
      ctx.fillText(text, x + 9 + w > width - 2 ? x - 9 - w : x + 9, y - 9);
    });
    ctx.fillStyle = COLORS.ink;
  } else {
    const every = labelEvery(d.keyframes.length);
    const name = d.doc.curve.type === 'bezier' ? 'b' : 'p';
    d.keyframes.forEach((k, i) => {
      if (i % every !== 0) return;
      const [x, y] = frame.toScreen(k[0], k[1]);
      ctx.fillText(`${name}${i}`, x + 9, y - 9);
    });
  }

  // The two Watsons, feet on the curve.
  const t = Math.min(time, duration * (1 - 1e-9));
  for (const [m, img] of [[d.segmentWise, sprites.segment], [d.controlled, sprites.speed]] as const) {
    if (!movers.includes(m)) continue;
    m.pointAt(t, p);
    const [x, y] = frame.toScreen(p[0]!, p[1]!);
    if (img.complete && img.naturalWidth > 0) ctx.drawImage(img, x - 19, y - 46, 38, 48);
    else img.addEventListener('load', onSpriteLoad, { once: true });
  }
  return frame;
}

function drawGrid(ctx: CanvasRenderingContext2D, frame: Frame, width: number, height: number): void {
  const [x0, y1] = frame.toWorld(0, 0);
  const [x1, y0] = frame.toWorld(width, height);
  const step = niceStep(Math.max(x1 - x0, y1 - y0), 10);
  ctx.lineWidth = 1;
  ctx.font = '11px system-ui, sans-serif';
  ctx.fillStyle = COLORS.muted;
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [sx] = frame.toScreen(x, 0);
    ctx.strokeStyle = Math.abs(x) < step / 2 ? COLORS.axis : COLORS.grid;
    ctx.beginPath(); ctx.moveTo(sx, 0); ctx.lineTo(sx, height); ctx.stroke();
    ctx.fillText(label(x, step), sx + 2, height - 4);
  }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, sy] = frame.toScreen(0, y);
    ctx.strokeStyle = Math.abs(y) < step / 2 ? COLORS.axis : COLORS.grid;
    ctx.beginPath(); ctx.moveTo(0, sy); ctx.lineTo(width, sy); ctx.stroke();
    ctx.fillText(label(y, step), 2, sy - 2);
  }
}

function label(v: number, step: number): string {
  const digits = Math.max(0, -Math.floor(Math.log10(step)));
  return (Math.abs(v) < step / 2 ? 0 : v).toFixed(digits);
}
