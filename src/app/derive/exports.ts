/**
 * The files the app exports, as strings: the document (JSON), the sample table (CSV), and the speed-controlled
 * motion as CSS a web developer can paste: the profile's s(time) sampled into a CSS
 * linear() easing that drives offset-distance along an offset-path of the curve, and, for any browser, the same
 * motion as @keyframes of translate positions (path.pointAt at the profile's s for each time step).
 */
import type { Derived } from './derive.js';
import { editedPreset } from '../model/presets.js';
import { plain } from './format.js';

const n = (v: number, digits = 5) => {
  const r = Number(v.toFixed(digits));
  return Object.is(r, -0) ? '0' : String(r);
};

/** CSS linear() stops for s(time) at `steps` equal time steps: "linear(0, 0.0123 1%, …, 1 100%)". */
export function linearEasing(distance: (t: number) => number, steps = 100): string {
  const stops: string[] = [];
  for (let i = 0; i <= steps; i++) {
    const t = i / steps;
    stops.push(`${n(distance(t))} ${n(100 * t, 3)}%`);
  }
  return `linear(${stops.join(', ')})`;
}

export interface CssExport {
  css: string;
  easing: string;
  width: number;
  height: number;
}

export function cssExport(d: Derived, steps = 100, width = 800): CssExport {
  const { doc, path, profile } = d;
  const v = doc.view;
  const scale = width / (v.xmax - v.xmin);
  const height = Math.round((v.ymax - v.ymin) * scale);
  const px = (p: number[]) => `${n((p[0]! - v.xmin) * scale, 2)} ${n((v.ymax - p[1]!) * scale, 2)}`;
  // The path as a polyline through points at equal arc length, so offset-distance % is s.
  const count = Math.max(64, Math.min(2000, d.curve.segmentCount * 24));
  const p = [0, 0];
  const pts: string[] = [];
  for (let i = 0; i <= count; i++) pts.push(px(path.pointAt(i / count, p)));
  const easing = linearEasing((t) => profile.distance(t), steps);
  const frames: string[] = [];
  for (let i = 0; i <= steps; i++) {
    const at = path.pointAt(Math.max(0, Math.min(1, profile.distance(i / steps))), p);
    const [x, y] = px(at).split(' ');
    frames.push(`  ${n((100 * i) / steps, 3)}% { translate: ${x}px ${y}px; }`);
  }
  const iterations = doc.loop ? 'infinite' : '1';
  // Neither a */ (which would end the comment) nor a </ (which would end a <style> the CSS is pasted into).
  const title = doc.title.replace(/\*\//g, '* /').replace(/<\//g, '< /');
  const css = `/* arcpace: "${title}", the speed-controlled motion as CSS (${path.method} method, ${doc.profile.kind} profile, ${n(d.duration, 3)} s).
   Curve units to pixels: x' = (x - ${n(v.xmin)}) * ${n(scale)}, y' = (${n(v.ymax)} - y) * ${n(scale)}; the stage is ${width} x ${height} px.
   .arcpace-along moves along the curve with offset-path, its easing the profile s(time) as a linear() function;
   .arcpace-translate is the same motion as @keyframes of translate positions, with linear timing. */
.arcpace-stage {
  position: relative;
  width: ${width}px;
  height: ${height}px;
}
.arcpace-along {
  position: absolute;
  left: 0;
  top: 0;
  offset-path: path("M ${pts.join(' L ')}");
  offset-rotate: 0deg;
  animation-name: arcpace-along;
  animation-duration: ${n(d.duration, 3)}s;
  animation-timing-function: ${easing};
  animation-iteration-count: ${iterations};
  animation-fill-mode: both;
}
@keyframes arcpace-along {
  from { offset-distance: 0%; }
  to { offset-distance: 100%; }
}
.arcpace-translate {
  position: absolute;
  left: 0;
  top: 0;
  animation-name: arcpace-translate;
  animation-duration: ${n(d.duration, 3)}s;
  animation-timing-function: linear;
  animation-iteration-count: ${iterations};
  animation-fill-mode: both;
}
@keyframes arcpace-translate {
${frames.join('\n')}
}
`;
  return { css, easing, width, height };
}

export function cssAnimation(d: Derived): string {
  return cssExport(d).css;
}

/** The document as the JSON file Export JSON saves (and Import JSON reads). */
export function documentJson(doc: Derived['doc']): string {
  return JSON.stringify(doc, null, 2);
}

/**
 * The table the Sample table shows, as CSV: one line per row, the sample's coordinates as x, y. Numbers at
 * the table's own 4 decimals (t = 0.9, not 0.8999999999999999), or with every digit when `full` (Shift+click).
 */
export function tableCsv(table: Derived['table'], full = false): string {
  const lines = ['row,segment,t,arcLength,normalized,x,y'];
  const dim = table.dimension;
  const num = full ? (v: number) => String(v) : (v: number) => plain(v, 4);
  for (let r = 0; r < table.rows; r++) {
    lines.push([String(r), String(table.segment[r]), ...[table.t[r]!, table.arcLength[r]!, table.normalized[r]!, table.samples[dim * r]!, table.samples[dim * r + 1]!].map(num)].join(','));
  }
  return `${lines.join('\n')}\n`;
}

const METHOD_NAMES = { lerp: 'method-1-lerp', spline: 'method-2-spline', exact: 'exact' } as const;

/**
 * A file name that says what the document is now: its title ("edited" after it, once a preset's keyframes or
 * curve have changed), curve type, method and samples per segment,
 * e.g. arcpace-lecture-example-catmullrom-method-2-spline-4-per-segment.png.
 */
export function fileName(doc: Derived['doc'], ext: string): string {
  const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');
  const parts = [slug(doc.title) || 'document', ...(editedPreset(doc) ? ['edited'] : []), slug(doc.curve.type), METHOD_NAMES[doc.method], `${doc.samplesPerSegment}-per-segment`];
  return `arcpace-${parts.join('-')}.${ext}`;
}
