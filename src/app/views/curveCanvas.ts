/**
 * The curve editor's canvas: the grid, the curve in alternating segment colours, the accuracy lens's colours,
 * the ticks at equal arc length, the table's samples and chords, both ghost trails, the lookup and picked
 * points, the handles' guide lines, both Watsons and the keyframe labels. It paints the scene it is given
 * (world coordinates, mapped with the frame); it computes nothing, and keeps only the curve's unmoving
 * segments drawn during a keyframe drag.
 */
import { gridLines, visibleBox, type Frame } from '../derive/frame.js';
import type { CurveScene, Sprite } from '../derive/scene.js';
import { COLORS, surface } from './canvas.js';

export interface Sprites { segment: HTMLImageElement; speed: HTMLImageElement; outline: HTMLImageElement }

export interface CurveDrawing {
  frame: Frame;
  scene: CurveScene;
  sprites: Sprites;
  /** Scale of text, strokes and sprites (presenter mode draws larger). */
  ui: number;
  /** Backing-store resolution multiplier (an export draws at more pixels than the screen). */
  resolution?: number;
  /** Paint the background (an export has no page behind it). */
  background?: string;
}

const SPRITE_W = 30, SPRITE_H = 38;

export function drawCurve(canvas: HTMLCanvasElement, drawing: CurveDrawing): void {
  const { ctx, width, height } = surface(canvas, drawing.resolution ?? 1);
  paint(ctx, width, height, drawing, canvas);
}

/**
 * The curve as drawn during a keyframe drag, on a canvas of its own: every segment but the moving ones, kept
 * for the drag's frames (by on-screen canvas), with what it was drawn for.
 */
const keptCurves = new WeakMap<HTMLCanvasElement, { drag: object; key: string; bitmap: HTMLCanvasElement }>();
/** Below this many segments the whole curve is drawn each frame: cheap, and nothing kept. */
const KEEP_FROM = 64;

/**
 * Strokes the curve's segments (those `only` accepts), in two colours by turns: one path per colour, each
 * point within a pixel of the last one left out (2,000 segments were 2,000 strokes of 9 points, most a pixel
 * long). The transform is written out (x → ox + x·sc, y → oy − y·sc): no pair made per point.
 */
function strokeCurve(ctx: CanvasRenderingContext2D, scene: CurveScene, ox: number, oy: number, sc: number, ui: number, only: ((k: number) => boolean) | null): void {
  const { points, steps, segments } = scene;
  ctx.lineWidth = 3 * ui;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (const parity of [0, 1]) {
    ctx.strokeStyle = parity === 0 ? COLORS.seg0 : COLORS.seg1;
    ctx.beginPath();
    for (let k = parity; k < segments; k += 2) {
      if (only && !only(k)) continue;
      let lx = 0, ly = 0;
      for (let j = 0; j <= steps; j++) {
        const o = 2 * (k * (steps + 1) + j);
        const x = ox + points[o]! * sc, y = oy - points[o + 1]! * sc;
        if (j === 0) ctx.moveTo(x, y);
        else if (j === steps || Math.abs(x - lx) + Math.abs(y - ly) >= 1) ctx.lineTo(x, y);
        else continue;
        lx = x; ly = y;
      }
    }
    ctx.stroke();
  }
}

/** Whether segment k is in one of the ranges (inclusive; first > last wraps round). */
const inRanges = (ranges: readonly [number, number][], k: number) => ranges.some(([f, l]) => (f <= l ? k >= f && k <= l : k >= f || k <= l));

/**
 * Paints the scene into a context whose units are CSS pixels of a width × height surface. With `screen` (the
 * on-screen canvas), a keyframe drag redraws only the segments it moves: the others come from a bitmap made
 * at its first frame (the rasterizing of a 2,000-segment curve took 8 ms of every drag frame).
 */
export function paint(ctx: CanvasRenderingContext2D, width: number, height: number, { frame, scene, sprites, ui, background }: CurveDrawing, screen?: HTMLCanvasElement): void {
  if (background) { ctx.fillStyle = background; ctx.fillRect(0, 0, width, height); }
  drawGrid(ctx, frame, width, height, ui);
  const S = (x: number, y: number) => frame.toScreen(x, y);

  // The curve, its segments in two colours by turns.
  const [ox, oy] = frame.toScreen(0, 0), sc = frame.scale;
  const moving = screen && scene.moving && scene.segments >= KEEP_FROM ? scene.moving : null;
  if (screen && !moving) keptCurves.delete(screen);
  if (screen && moving) {
    const { width: bw, height: bh } = ctx.canvas;
    const key = `${ox}|${oy}|${sc}|${ui}|${bw}|${bh}|${scene.steps}|${scene.segments}|${moving.ranges.join(';')}`;
    let kept = keptCurves.get(screen);
    if (!kept || kept.drag !== moving.drag || kept.key !== key) {
      const bitmap = kept?.bitmap ?? document.createElement('canvas');
      bitmap.width = bw;
      bitmap.height = bh;
      const b = bitmap.getContext('2d')!;
      b.setTransform(ctx.getTransform());
      strokeCurve(b, scene, ox, oy, sc, ui, (k) => !inRanges(moving.ranges, k));
      kept = { drag: moving.drag, key, bitmap };
      keptCurves.set(screen, kept);
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(kept.bitmap, 0, 0);
    ctx.restore();
    strokeCurve(ctx, scene, ox, oy, sc, ui, (k) => inRanges(moving.ranges, k));
  } else strokeCurve(ctx, scene, ox, oy, sc, ui, null);

  for (const overlay of [scene.limits, scene.lens]) {
    if (!overlay) continue;
    const { points: lp, colors } = overlay;
    ctx.lineWidth = 6 * ui;
    // Consecutive pieces of one colour are one path.
    for (let i = 0; i < colors.length;) {
      ctx.strokeStyle = colors[i]!;
      ctx.beginPath();
      ctx.moveTo(ox + lp[2 * i]! * sc, oy - lp[2 * i + 1]! * sc);
      let j = i;
      do { j++; ctx.lineTo(ox + lp[2 * j]! * sc, oy - lp[2 * j + 1]! * sc); } while (j < colors.length && colors[j] === colors[i]);
      ctx.stroke();
      i = j;
    }
  }

  if (scene.lanes) {
    // The lane pair: dashed, in the segments' first colour, a fainter right lane.
    ctx.save();
    ctx.lineWidth = 1.5 * ui;
    ctx.setLineDash([7 * ui, 4 * ui]);
    for (const [pts, alpha] of [[scene.lanes.left, 0.9], [scene.lanes.right, 0.55]] as const) {
      ctx.strokeStyle = `rgba(0, 114, 178, ${alpha})`;
      ctx.beginPath();
      for (let i = 0; i < pts.length; i += 2) {
        const x = ox + pts[i]! * sc, y = oy - pts[i + 1]! * sc;
        if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
      ctx.stroke();
    }
    ctx.restore();
  }

  // Ticks at equal arc length, across the curve.
  ctx.strokeStyle = '#3a4350';
  ctx.lineWidth = 1.5 * ui;
  for (const t of scene.ticks) {
    const [x, y] = S(t.x, t.y);
    // The normal in screen space: y flips.
    const nx = t.nx, ny = -t.ny;
    const len = (t.major ? 9 : 5) * ui;
    ctx.beginPath();
    ctx.moveTo(x - nx * len, y - ny * len);
    ctx.lineTo(x + nx * len, y + ny * len);
    ctx.stroke();
  }

  // The table's samples, their chords, and the newest sample ringed.
  const { samples, rows, stride } = scene;
  if (scene.chords) {
    ctx.strokeStyle = COLORS.lookup;
    ctx.lineWidth = 2 * ui;
    ctx.beginPath();
    for (let r = 0; r < rows; r++) {
      const [x, y] = S(samples[2 * r]!, samples[2 * r + 1]!);
      if (r === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  if (scene.ring !== null) {
    const [x, y] = S(samples[2 * scene.ring]!, samples[2 * scene.ring + 1]!);
    ctx.strokeStyle = COLORS.lookup;
    ctx.lineWidth = 2.5 * ui;
    ctx.beginPath(); ctx.arc(x, y, 8 * ui, 0, Math.PI * 2); ctx.stroke();
  }
  if (scene.hover !== null) {
    // The hovered rows' samples: rings in ink and their row numbers, on a halo (linked with the Sample table);
    // two rows (a chord, a lookup step) are joined by their chord.
    const rowsMarked = scene.hoverTo === null ? [scene.hover] : [scene.hover, scene.hoverTo];
    const at = rowsMarked.map((r) => S(samples[2 * r]!, samples[2 * r + 1]!));
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 2 * ui;
    if (at.length === 2) { ctx.beginPath(); ctx.moveTo(at[0]![0], at[0]![1]); ctx.lineTo(at[1]![0], at[1]![1]); ctx.stroke(); }
    for (const [x, y] of at) { ctx.beginPath(); ctx.arc(x, y, 6 * ui, 0, Math.PI * 2); ctx.stroke(); }
    ctx.font = `600 ${12 * ui}px system-ui, sans-serif`;
    ctx.fillStyle = COLORS.ink;
    haloText(ctx, rowsMarked.map((r, i): [string, number, number] => [`row ${r}`, at[i]![0] + 8 * ui, at[i]![1] + (i === 0 ? 20 : -10) * ui]), ui);
  }
  if (scene.showDots) {
    // One path for all the dots: a fill per dot costs more than the rest of the frame on large tables.
    const radius = scene.dotRadius * ui;
    ctx.fillStyle = COLORS.ink;
    ctx.beginPath();
    for (let r = 0; r < rows; r += stride) {
      const x = ox + samples[2 * r]! * sc, y = oy - samples[2 * r + 1]! * sc;
      ctx.moveTo(x + radius, y);
      ctx.arc(x, y, radius, 0, Math.PI * 2);
    }
    ctx.fill();
  }

  // Ghost trails: where each Watson is at equal time steps. Uneven spacing is the speed-control problem.
  for (const [marks, color, square] of [[scene.trails.segment, COLORS.wseg, true], [scene.trails.speed, COLORS.wspd, false]] as const) {
    for (const m of marks) {
      const [x, y] = S(m.x, m.y);
      ctx.globalAlpha = m.past ? 0.85 : 0.25;
      ctx.strokeStyle = color;
      ctx.fillStyle = '#ffffff';
      ctx.lineWidth = 2 * ui;
      ctx.beginPath();
      const r = 5 * ui;
      if (square) ctx.rect(x - r, y - 13 * ui, 2 * r, 2 * r);
      else ctx.arc(x, y + 8 * ui, r, 0, Math.PI * 2);
      ctx.fill();
      ctx.stroke();
    }
  }
  ctx.globalAlpha = 1;

  // The handles' guide lines: Hermite tangents, a Bézier chain's control polygon.
  if (scene.guides.length) {
    ctx.save();
    ctx.strokeStyle = COLORS.muted;
    ctx.lineWidth = 1 * ui;
    ctx.setLineDash([4 * ui, 3 * ui]);
    ctx.beginPath();
    for (const [x0, y0, x1, y1] of scene.guides) {
      const [a, b] = S(x0, y0), [c, d] = S(x1, y1);
      ctx.moveTo(a, b); ctx.lineTo(c, d);
    }
    ctx.stroke();
    ctx.restore();
  }

  const diamond = (p: [number, number] | null, fill: string) => {
    if (!p) return;
    const [x, y] = S(p[0], p[1]);
    const r = 8 * ui;
    ctx.fillStyle = fill;
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 1.5 * ui;
    ctx.beginPath();
    ctx.moveTo(x, y - r); ctx.lineTo(x + r, y); ctx.lineTo(x, y + r); ctx.lineTo(x - r, y); ctx.closePath();
    ctx.fill();
    ctx.stroke();
  };
  diamond(scene.lookup, COLORS.lookup);
  if (scene.picked) {
    const [x, y] = S(scene.picked[0], scene.picked[1]);
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 2 * ui;
    ctx.beginPath(); ctx.arc(x, y, 11 * ui, 0, Math.PI * 2); ctx.stroke();
  }

  // The two Watsons, feet on the curve, facing where they go. Where they stand in the same place the
  // segment-wise one is drawn as an outline over the other, so neither hides the other.
  const [seg, spd] = [scene.sprites.find((s) => s.kind === 'segment'), scene.sprites.find((s) => s.kind === 'speed')];
  const close = seg && spd && overlap(frame, seg, spd, ui);
  if (spd) drawSprite(ctx, frame, spd, sprites.speed, ui);
  // The outline is drawn a little larger, so that it frames the other Watson rather than merging with him.
  if (seg) drawSprite(ctx, frame, seg, close ? sprites.outline : sprites.segment, close ? ui * 1.15 : ui);

  // Keyframe labels last, with a halo: no Watson or trail ever covers one.
  ctx.font = `600 ${13 * ui}px system-ui, sans-serif`;
  ctx.lineJoin = 'round';
  for (const label of scene.labels) {
    const [x, y] = S(label.x, label.y);
    const w = ctx.measureText(label.text).width;
    // Near the right edge the label goes to the point's left, so it is not cut off.
    const lx = x + 9 * ui + w > width - 2 ? x - 9 * ui - w : x + 9 * ui;
    ctx.strokeStyle = 'rgba(255,255,255,0.9)';
    ctx.lineWidth = 4 * ui;
    ctx.strokeText(label.text, lx, y - 9 * ui);
    ctx.fillStyle = label.muted ? COLORS.muted : COLORS.ink;
    ctx.fillText(label.text, lx, y - 9 * ui);
  }
}

function overlap(frame: Frame, a: Sprite, b: Sprite, ui: number): boolean {
  const [ax, ay] = frame.toScreen(a.x, a.y), [bx, by] = frame.toScreen(b.x, b.y);
  return Math.hypot(ax - bx, ay - by) < SPRITE_W * ui;
}

function drawSprite(ctx: CanvasRenderingContext2D, frame: Frame, s: Sprite, img: HTMLImageElement, ui: number): void {
  if (!img.complete || img.naturalWidth === 0) return;
  const [x, y] = frame.toScreen(s.x, s.y);
  const w = SPRITE_W * ui, h = SPRITE_H * ui;
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(s.rotation);
  if (s.mirrored) ctx.scale(-1, 1);
  // Feet (the bottom centre of the sprite) on the curve.
  ctx.drawImage(img, -w / 2, -h + 2 * ui, w, h);
  ctx.restore();
}

function drawGrid(ctx: CanvasRenderingContext2D, frame: Frame, width: number, height: number, ui: number): void {
  const box = visibleBox(frame);
  const target = Math.max(4, Math.round(Math.max(width, height) / (80 * ui)));
  const span = Math.max(box.xmax - box.xmin, box.ymax - box.ymin);
  // One step for both axes (equal scale), from the larger side.
  const xs = gridLines(box.xmin, box.xmin + span, target);
  const step = xs.step;
  const vx = gridLines(box.xmin, box.xmax, (box.xmax - box.xmin) / step);
  const vy = gridLines(box.ymin, box.ymax, (box.ymax - box.ymin) / step);
  ctx.lineWidth = 1;
  ctx.font = `${11 * ui}px system-ui, sans-serif`;
  ctx.fillStyle = COLORS.muted;
  const label = (v: number) => v.toFixed(xs.digits);
  // Lines first, then every label over them on a white halo, so no grid line crosses a number.
  const labels: [string, number, number][] = [];
  const bottom = height - 4, lineHeight = 13 * ui;
  for (const x of vx.values) {
    const [sx] = frame.toScreen(x, 0);
    ctx.strokeStyle = x === 0 ? COLORS.axis : COLORS.grid;
    ctx.beginPath(); ctx.moveTo(sx, 0); ctx.lineTo(sx, height); ctx.stroke();
    // A label that would run past the right edge ends at it instead (the last one, "6.0", was cut).
    const text = label(x), w = ctx.measureText(text).width;
    labels.push([text, Math.min(sx + 2, width - w - 2), bottom]);
  }
  for (const y of vy.values) {
    const [, sy] = frame.toScreen(0, y);
    ctx.strokeStyle = y === 0 ? COLORS.axis : COLORS.grid;
    ctx.beginPath(); ctx.moveTo(0, sy); ctx.lineTo(width, sy); ctx.stroke();
    // Not in the strip of the x labels, where two numbers would print over each other in the corner.
    if (sy - 2 < bottom - lineHeight) labels.push([label(y), 2, sy - 2]);
  }
  haloText(ctx, labels, ui);
}

/** Texts at [text, x, y] in the current font and fill, each on a white halo. */
function haloText(ctx: CanvasRenderingContext2D, texts: readonly [string, number, number][], ui: number): void {
  const fill = ctx.fillStyle;
  ctx.save();
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
  ctx.lineWidth = 3 * ui;
  ctx.lineJoin = 'round';
  for (const [text, x, y] of texts) ctx.strokeText(text, x, y);
  ctx.restore();
  ctx.fillStyle = fill;
  for (const [text, x, y] of texts) ctx.fillText(text, x, y);
}
