/**
 * One render of the whole page from the state: the lesson's view, the view model (with the elements' sizes),
 * then every view. Called by the store at most once per animation frame.
 */
import type { DeriveFn } from './derive/derive.js';
import { viewModel, type ViewModel } from './derive/viewModel.js';
import type { LessonView } from './derive/lessonView.js';
import { lessonView } from './lesson/lesson.js';
import type { AppState } from './model/session.js';
import { drawCurve, paint, type Sprites } from './views/curveCanvas.js';
import { renderHandles } from './views/handles.js';
import { renderLesson } from './views/lessonPanel.js';
import {
  renderBar, renderControls, renderPresenter, renderKeyframes, type KeyframeRoots, renderLanes, renderLens, renderLookup, renderMessage, renderPlayback, renderProfileText,
} from './views/panels.js';
import { drawProfile, drawSpeedPlot, drawVelocity } from './views/plots.js';
import { renderTable, type TableRoots } from './views/sampleTable.js';
import { COLORS, measured } from './views/canvas.js';
import { setHidden } from './views/dom.js';
import { uiScale } from './platform/scale.js';
import { drawChart, drawMagnifier, drawUnrolled, fadeCanvas, magnifierScale, pauseChart, renderChart, renderMagnifierCaption, renderUnrolledCaption } from './views/figures.js';

export interface Roots {
  curve: HTMLCanvasElement;
  handles: HTMLElement;
  profile: HTMLCanvasElement;
  profileHandles: HTMLElement;
  velocity: HTMLCanvasElement;
  speedPlot: HTMLCanvasElement;
  magnifier: HTMLCanvasElement;
  chart: HTMLCanvasElement;
  lensChart: HTMLCanvasElement;
  unrolled: HTMLCanvasElement;
  keyframes: KeyframeRoots;
  table: TableRoots;
}

export interface FrameReport { ms: number; rebuilt: string }

export interface Renderer {
  render(state: AppState): void;
  /** The view model of the last render (for the test hook). */
  last(): ViewModel | null;
  frames: FrameReport[];
  /** The curve as a PNG at least 1920 px wide, with a legend, on white. */
  png(): Promise<Blob | null>;
}

/** What each plot canvas was last drawn from (its inputs, then its size), by canvas. */
const drawnFrom = new WeakMap<HTMLCanvasElement, unknown[]>();

/**
 * Whether the canvas must be drawn again: its inputs (compared by identity; the view model's plots are
 * memoized) or its measured size or the screen's pixel ratio changed since it was last drawn. Called just
 * before the drawing, which it records.
 */
function stale(canvas: HTMLCanvasElement, inputs: unknown[]): boolean {
  const size = measured.get(canvas) ?? [canvas.clientWidth, canvas.clientHeight];
  const now = [...inputs, size[0], size[1], window.devicePixelRatio];
  const before = drawnFrom.get(canvas);
  if (before && before.length === now.length && before.every((x, i) => Object.is(x, now[i]))) {
    measured.delete(canvas);
    return false;
  }
  drawnFrom.set(canvas, now);
  return true;
}

export function createRenderer(roots: Roots, derive: DeriveFn, sprites: Sprites, getState: () => AppState, afterRender: () => void): Renderer {
  const frames: FrameReport[] = [];
  const memo: { vm: ViewModel | null; highlight: number; doc: unknown } = { vm: null, highlight: -2, doc: null };

  const build = (state: AppState, size: (lesson: LessonView | null) => { width: number; height: number }) => {
    const d = derive(state.doc);
    const lesson = lessonView(state, d);
    return viewModel(state, d, lesson, {
      curve: size(lesson),
      profile: { width: roots.profile.clientWidth, height: roots.profile.clientHeight },
    });
  };

  const render = (state: AppState) => {
    const started = performance.now();
    // The lesson panel changes the page's layout: it is laid out first, and the canvases measured after.
    const vm = build(state, (lesson) => {
      renderPresenter(state.session.presenter);
      renderLesson(lesson);
      showFigures(state, lesson);
      return { width: roots.curve.clientWidth, height: roots.curve.clientHeight };
    });
    // Strokes, marks and text on the canvases scale with the page's text (presenter mode, large screens).
    const ui = uiScale();
    // Every size this frame reads, read now, before it writes (see canvas.ts's `measured`).
    const figureCanvases = [roots.magnifier, roots.chart, roots.lensChart, roots.unrolled];
    for (const c of [roots.curve, roots.profile, roots.velocity, roots.speedPlot, ...figureCanvases]) measured.set(c, [c.clientWidth, c.clientHeight]);
    const figureSizes = figureCanvases.map((c) => measured.get(c)!);
    const box = { height: roots.table.scroller.clientHeight, top: roots.table.scroller.scrollTop };
    // (one row's height, from a row nobody is typing in: a focused field's row can be half a pixel taller)
    const sample = Array.from(roots.keyframes.body.rows).reverse().find((tr) => !tr.dataset.spacer && !tr.contains(document.activeElement));
    const keyBox = { height: roots.keyframes.scroller.clientHeight, top: roots.keyframes.scroller.scrollTop, row: sample?.getBoundingClientRect().height ?? 0 };
    renderBar(vm);
    renderMessage(vm);
    renderControls(vm);
    renderLens(vm);
    renderLanes(vm);
    drawCurve(roots.curve, { frame: vm.frame, scene: vm.scene, sprites, ui });
    renderHandles(roots.handles, vm.handles, vm.dense);
    // A plot whose inputs are the last frame's is left as it is (a drag on the uniform profile changes the
    // curve, not its profile plots): each canvas drawn is also a bitmap the browser copies to the screen.
    const p = vm.profile, sp = vm.speedPlot;
    if (stale(roots.profile, [p.plot, p.frame, p.playhead, ui, p.hover?.t, p.hover?.s])) drawProfile(roots.profile, p.plot, p.frame, p.playhead, ui, p.hover);
    renderHandles(roots.profileHandles, p.handles, false);
    if (stale(roots.velocity, [p.plot, p.playhead, ui])) drawVelocity(roots.velocity, p.plot, p.playhead, ui);
    if (stale(roots.speedPlot, [sp.series, sp.playhead, ui, sp.show.segment, sp.show.speed, sp.seconds, sp.hover?.segment, sp.hover?.speed, sp.ticks])) {
      drawSpeedPlot(roots.speedPlot, sp.series, sp.playhead, ui, sp.show, sp.seconds, sp.hover, sp.ticks);
    }
    renderProfileText(vm);
    renderLookup(vm);
    renderFigures(vm, figureSizes, ui);
    // The table scrolls to its highlighted rows when they change (not at every frame of playback).
    const moved = vm.table.highlight !== memo.highlight || state.doc !== memo.doc;
    renderTable(roots.table, vm.table, moved, box);
    memo.highlight = vm.table.highlight;
    memo.doc = state.doc;
    renderKeyframes(roots.keyframes, vm.keyframes, keyBox);
    renderPlayback(vm);
    memo.vm = vm;
    afterRender();
    frames.push({ ms: performance.now() - started, rebuilt: vm.derived.rebuilt });
    if (frames.length > 600) frames.shift();
  };

  const png = async (): Promise<Blob | null> => {
    const s = getState();
    const width = Math.max(1920, roots.curve.clientWidth);
    const aspect = roots.curve.clientHeight / Math.max(1, roots.curve.clientWidth);
    const height = Math.round(width * Math.min(0.75, Math.max(0.4, aspect)));
    const vm = build(s, () => ({ width, height }));
    const canvas = document.createElement('canvas');
    canvas.width = width;
    const ctx = canvas.getContext('2d')!;
    const legend = drawLegend(ctx, 0, height, width, vm, false);
    canvas.height = height + legend;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    paint(ctx, width, height, { frame: vm.frame, scene: vm.scene, sprites, ui: 2, background: '#ffffff' });
    // The keyframes (on screen they are the buttons over the canvas).
    const r = vm.doc.keyframes.length > 40 ? 7 : 13;
    ctx.lineWidth = 3;
    ctx.strokeStyle = COLORS.ink;
    ctx.fillStyle = '#ffffff';
    for (const h of vm.handles) {
      ctx.beginPath();
      ctx.arc(h.x, h.y, h.kind === 'tangent' ? r * 0.7 : r, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    drawLegend(ctx, 0, height, width, vm);
    return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
  };

  /**
   * Which figures the page shows (and the lens panel that holds one), set with the lesson's layout, before the
   * canvases are measured: a figure shown this frame is drawn at its size this frame.
   */
  const showFigures = (state: AppState, lesson: LessonView | null) => {
    const show = lesson ? lesson.figures : 'magnifier';
    if (document.body.dataset.figures !== show) document.body.dataset.figures = show;
    // The Magnifier sits beside the Lookup panel's controls, or with the lesson's figures.
    const magnifier = document.getElementById('magnifier-figure')!;
    const host = document.getElementById(lesson ? 'figures' : 'lookup-figure')!;
    if (magnifier.parentElement !== host) host.prepend(magnifier);
    setHidden(document.getElementById('magnifier-figure')!, !show.includes('magnifier'));
    setHidden(document.getElementById('chart-figure')!, !show.includes('chart'));
    setHidden(document.getElementById('unrolled-figure')!, !show.includes('unrolled'));
    const lens = state.session.lens.on && !lesson;
    setHidden(document.getElementById('lens-panel')!, !lens);
    setHidden(document.getElementById('lens-chart-figure')!, !lens);
  };

  /** The Magnifier and the two error charts (the lesson's and the lens's): drawn when shown and stale. */
  const renderFigures = (vm: ViewModel, sizes: [number, number][], ui: number) => {
    const f = vm.figures;
    if (f.magnifier) {
      const m = f.magnifier.m;
      const [w, h] = sizes[0]!;
      // Paused (a drag): the last picture, faded once, in the canvas itself (an opacity on the element made
      // it a layer of its own, composited every frame: 2.4 ms a frame of a drag on 200 keyframes).
      if (m ? stale(roots.magnifier, [m, ui]) : stale(roots.magnifier, ['paused', ui])) {
        if (m) drawMagnifier(roots.magnifier, m, ui); else fadeCanvas(roots.magnifier);
      }
      renderMagnifierCaption(document.getElementById('magnifier-caption')!, m, m && f.curveScale > 0 ? magnifierScale(m, w, h, ui) / f.curveScale : 0, !vm.lesson);
    }
    if (f.unrolled) {
      if (stale(roots.unrolled, [f.unrolled.total, f.unrolled.lookup.s, f.unrolled.lookup.i, f.unrolled.normalized, f.unrolled.watson, f.reveal, ui])) drawUnrolled(roots.unrolled, f.unrolled, f.reveal, ui);
      renderUnrolledCaption(document.getElementById('unrolled-caption')!, f.unrolled, f.reveal);
    }
    const charts = [['', f.chart, roots.chart, sizes[1]!, f.show.includes('chart')], ['lens-', f.lensChart, roots.lensChart, sizes[2]!, vm.lens !== null]] as const;
    for (const [prefix, chart, canvas, size, shown] of charts) {
      if (shown && f.chartPaused) {
        // During a drag: the last picture, faded, and a line that says the chart follows when the drag ends.
        pauseChart(prefix);
        if (stale(canvas, ['paused', ui])) fadeCanvas(canvas);
        continue;
      }
      renderChart(prefix, chart, f.n, ui, size[0]);
      if (chart && stale(canvas, [chart, f.n, ui])) drawChart(canvas, chart, f.n, ui);
    }
  };

  return { render, last: () => memo.vm, frames, png };
}

/**
 * The legend under an exported PNG: what each colour and mark means, and what the document is. Its entries
 * wrap onto as many lines as the width needs, and so does the document's title and figures (a long title
 * was cut off at the right edge: "Lect…"). With `draw` false it only measures: returns the height it takes.
 */
function drawLegend(ctx: CanvasRenderingContext2D, x: number, y: number, width: number, vm: ViewModel, draw = true): number {
  const PAD = 24, ROW = 40, LINE = 30;
  ctx.font = '600 24px system-ui, sans-serif';
  type Entry = { mark: (cx: number, mid: number) => void; text: string; width: number };
  const bar = (color: string) => (cx: number, mid: number) => { ctx.fillStyle = color; ctx.fillRect(cx, mid - 4, 30, 8); };
  const entries: Entry[] = [];
  const add = (mark: Entry['mark'], text: string) => entries.push({ mark, text, width: 40 + ctx.measureText(text).width });
  add((cx, mid) => { ctx.fillStyle = COLORS.seg0; ctx.fillRect(cx, mid - 4, 14, 8); ctx.fillStyle = COLORS.seg1; ctx.fillRect(cx + 16, mid - 4, 14, 8); }, 'segments');
  if (vm.legend.ticks) add((cx, mid) => { ctx.fillStyle = '#3a4350'; ctx.fillRect(cx + 13, mid - 12, 4, 24); }, 'equal arc length');
  if (vm.legend.segment) add(bar(COLORS.wseg), 'segment-wise Watson (□ every 1/24 of the time)');
  if (vm.legend.speed) add(bar(COLORS.wspd), 'speed-controlled Watson (○ every 1/24)');
  // Entries in rows, each row as wide as fits.
  const rows: Entry[][] = [[]];
  let used = 0;
  for (const e of entries) {
    if (used > 0 && used + e.width > width - 2 * PAD) { rows.push([]); used = 0; }
    rows[rows.length - 1]!.push(e);
    used += e.width + 36;
  }
  // The document's title and figures, wrapped at spaces (a word longer than the line is broken where it must be).
  ctx.font = '20px system-ui, sans-serif';
  const about: string[] = [];
  let line = '';
  for (const word of `${vm.bar.title} · ${vm.controls.stats}`.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (line && ctx.measureText(next).width > width - 2 * PAD) { about.push(line); line = word; } else line = next;
    while (ctx.measureText(line).width > width - 2 * PAD && line.length > 1) {
      let cut = line.length - 1;
      while (cut > 1 && ctx.measureText(line.slice(0, cut)).width > width - 2 * PAD) cut--;
      about.push(line.slice(0, cut));
      line = line.slice(cut);
    }
  }
  if (line) about.push(line);
  const height = PAD / 2 + rows.length * ROW + about.length * LINE + PAD / 2;
  if (!draw) return height;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(x, y, width, height);
  ctx.strokeStyle = '#d7dce2';
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(x, y + 1); ctx.lineTo(x + width, y + 1); ctx.stroke();
  ctx.textBaseline = 'middle';
  ctx.font = '600 24px system-ui, sans-serif';
  rows.forEach((row, i) => {
    const mid = y + PAD / 2 + i * ROW + ROW / 2;
    let cx = x + PAD;
    for (const e of row) {
      e.mark(cx, mid);
      ctx.fillStyle = COLORS.ink;
      ctx.fillText(e.text, cx + 40, mid);
      cx += e.width + 36;
    }
  });
  ctx.fillStyle = COLORS.muted;
  ctx.font = '20px system-ui, sans-serif';
  about.forEach((text, i) => ctx.fillText(text, x + PAD, y + PAD / 2 + rows.length * ROW + i * LINE + LINE / 2));
  return height;
}
