/**
 * How a document becomes a core curve, written once: the curve type picks the core constructor, a Bézier
 * chain uses its first 3k + 1 (or 3k) control points, and a graph evaluates cos or sin with its derivative.
 */
import { bezier, catmullRom, graph, hermite, polyline, type CubicCurve, type Curve } from 'arcpace';
import { bezierLayout, fitBox, onCurve, type Doc, type Point, type View } from './doc.js';

export interface BuiltCurve {
  curve: Curve;
  /** The keyframes the curve passes through (for Bézier, the on-curve control points). */
  keyframes: Point[];
  /** Said to the user when the document cannot be drawn exactly as it stands. */
  notice: string | null;
  /** How many of the document's keyframes shape the curve (a Bézier chain may leave some unused). */
  used: number;
}

export function buildCurve(doc: Pick<Doc, 'keyframes' | 'tangents' | 'curve'>): BuiltCurve {
  const keys = doc.keyframes;
  const c = doc.curve;
  switch (c.type) {
    case 'catmullRom':
    case 'centripetal':
    case 'chordal': {
      const alpha = c.type === 'catmullRom' ? 0 : c.type === 'centripetal' ? 0.5 : 1;
      return { curve: catmullRom(keys, { alpha, ends: c.ends, closed: c.closed }), keyframes: keys, notice: null, used: keys.length };
    }
    case 'hermite':
      return { curve: hermite(keys, doc.tangents, { closed: c.closed }), keyframes: keys, notice: null, used: keys.length };
    case 'polyline':
      return { curve: polyline(keys, { closed: c.closed }), keyframes: keys, notice: null, used: keys.length };
    case 'graph': {
      const g = c.graph;
      const f = g.fn === 'sin' ? Math.sin : Math.cos;
      const df = g.fn === 'sin' ? Math.cos : (x: number) => -Math.sin(x);
      return { curve: graph(f, g.x0, g.x1, g.segments, { derivative: df }), keyframes: keys, notice: null, used: keys.length };
    }
    case 'bezier': {
      const layout = bezierLayout(keys.length, c.closed);
      if (!layout.valid) {
        return {
          curve: polyline(keys), keyframes: keys, used: keys.length,
          notice: `A Bézier chain needs at least ${layout.minimum} control points; drawing a polyline until there are.`,
        };
      }
      const used = keys.slice(0, layout.used);
      const notice = layout.used < keys.length
        ? `A Bézier chain uses ${c.closed ? '3k' : '3k + 1'} control points: using the first ${layout.used} of ${keys.length}.` : null;
      return { curve: bezier(used, { closed: c.closed }), keyframes: used.filter((_, i) => onCurve(i)), notice, used: layout.used };
    }
  }
}

/**
 * The curve of `doc` made from `before`, the curve of a document of the same shape whose keyframes `moved`
 * (and nothing else: Hermite tangents the same) are now elsewhere: by curve.withKeyframe, O(the segments each
 * one shapes) where buildCurve is O(keyframes), to the same numbers, bit for bit. Null where it cannot (a
 * graph, whose keyframes are not its input, or a moved point the curve does not use).
 */
export function movedCurve(before: BuiltCurve, doc: Pick<Doc, 'keyframes' | 'curve'>, moved: readonly number[]): BuiltCurve | null {
  let curve = before.curve as CubicCurve;
  if (doc.curve.type === 'graph' || typeof curve.withKeyframe !== 'function' || moved.some((i) => i >= before.used)) return null;
  for (const i of moved) curve = curve.withKeyframe(i, doc.keyframes[i]!);
  const keys = doc.keyframes;
  // A valid Bézier chain passes through its on-curve points; any other curve (a Bézier too short: a polyline) through all.
  const chain = doc.curve.type === 'bezier' && bezierLayout(keys.length, doc.curve.closed).valid;
  return { curve, keyframes: chain ? keys.slice(0, before.used).filter((_, i) => onCurve(i)) : keys, notice: before.notice, used: before.used };
}

/**
 * The view that frames the document's curve (and every keyframe, which may lie off it) with a margin: the box
 * of 32 points a segment, every segment end and the keyframes, found without a list of them (an import of
 * 2,000 keyframes made 66,000 pairs for it: 17 ms).
 */
export function fitDocView(doc: Pick<Doc, 'keyframes' | 'tangents' | 'curve'>): View {
  const curve = buildCurve(doc).curve, per = 32;
  const box = { xmin: Infinity, xmax: -Infinity, ymin: Infinity, ymax: -Infinity };
  const add = (x: number, y: number) => {
    box.xmin = Math.min(box.xmin, x); box.xmax = Math.max(box.xmax, x); box.ymin = Math.min(box.ymin, y); box.ymax = Math.max(box.ymax, y);
  };
  const p = [0, 0];
  for (let k = 0; k < curve.segmentCount; k++) {
    for (let j = 0; j <= per; j++) {
      curve.point(k, j / per, p);
      add(p[0]!, p[1]!);
    }
  }
  for (const [x, y] of doc.keyframes) add(x, y);
  return fitBox(box);
}

/** The document with its view fitted to its curve: what a preset, an import and a lesson step open with. */
export function withFittedView(doc: Doc): Doc {
  return { ...doc, view: fitDocView(doc) };
}
