/**
 * Edits of the document: (doc, edit) → doc, pure. An edit that changes nothing, or is not valid, returns the
 * same document (so it makes no Undo step). Values are kept in range here, once, and an edit of a typed
 * field also returns the sentence that says what was done with what was typed.
 */
import { withFittedView } from '../model/curve.js';
import {
  LIMITS, bezierLayout, defaultTangents, evenTimes, fitView, graphKeyframes, keyLetter, maxSamplesPerSegment, timeCount,
  type Doc, type Point,
} from '../model/doc.js';
import { validateDocument } from '../model/parse.js';
import { PRESETS } from '../model/presets.js';
import type { MessageTone } from '../model/session.js';
import type { Edit, NumberField } from './actions.js';

export interface EditResult {
  doc: Doc;
  message: { text: string; tone: MessageTone } | null;
}

const clamp = (v: number, lo: number, hi: number) => (v < lo ? lo : v > hi ? hi : v);
const finite = (v: number) => Number.isFinite(v);
/** A number as a field shows it: at most 4 decimals (the full value is in the document). */
export const shown = (v: number): string => String(Number(v.toFixed(4)));

/**
 * A document whose keyframes were added or removed, made consistent again: one keyframe time per keyframe,
 * and no more samples per segment than the row limit allows for its keyframes.
 */
function consistent(doc: Doc): Doc {
  const need = timeCount(doc);
  const cap = maxSamplesPerSegment(doc.keyframes.length);
  const timed = doc.profile.times.length === need ? doc : { ...doc, profile: { ...doc.profile, times: evenTimes(need) } };
  return timed.samplesPerSegment <= cap ? timed : { ...timed, samplesPerSegment: cap };
}

/**
 * De Casteljau's split of the cubic b0 b1 b2 b3 at t: the five points that replace b1 and b2, so that the
 * chain keeps its 3k + 1 structure and its shape, with a new on-curve point m = C(t) in the middle. That
 * point and its two handles then move together to `to`, as dragging an on-curve point does in a drawing
 * program; the rest of the chain, its end included, stays where it was.
 */
function splitCubic(b0: Point, b1: Point, b2: Point, b3: Point, t: number, to: Point): Point[] {
  const lerp = (a: Point, b: Point): Point => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
  const p01 = lerp(b0, b1), p12 = lerp(b1, b2), p23 = lerp(b2, b3);
  const p012 = lerp(p01, p12), p123 = lerp(p12, p23);
  const m = lerp(p012, p123);
  const dx = to[0] - m[0], dy = to[1] - m[1];
  const shift = (p: Point): Point => [p[0] + dx, p[1] + dy];
  return [p01, shift(p012), to, shift(p123), p23];
}

/** A point (or tangent) with both coordinates held within the document's coordinate limit. */
const withinLimits = (p: Point): Point => [clamp(p[0], -LIMITS.coordinate, LIMITS.coordinate), clamp(p[1], -LIMITS.coordinate, LIMITS.coordinate)];

/** One step of `grid` from v in direction `dir`, landing on the grid (2.9715 → 2.98 going up by 0.01). */
export function gridStep(v: number, dir: -1 | 1, grid: number): number {
  const cells = v / grid;
  const near = Math.round(cells);
  // A value already on the grid (to rounding) moves one whole cell; one between cells moves to the next line.
  const onGrid = Math.abs(cells - near) < 1e-6;
  const next = onGrid ? near + dir : dir > 0 ? Math.ceil(cells) : Math.floor(cells);
  // toFixed takes at most 100 digits (a grid finer than 1e-100 is no grid a person uses, but must not throw).
  const decimals = Math.min(100, Math.max(0, Math.ceil(-Math.log10(grid))));
  return Number((next * grid).toFixed(decimals));
}

type FieldRule = { label: string; get: (d: Doc) => number; allowed: (d: Doc) => string; set: (d: Doc, v: number) => Doc };

/** A physical setting of the profile: a positive number of units per second (or per second squared). */
const physical = (key: 'speed' | 'maxLateral' | 'maxAccel', label: string, unit: string): FieldRule => ({
  label,
  get: (d) => d.profile[key],
  allowed: () => `${LIMITS.speedMin} to ${LIMITS.speed} ${unit}`,
  set: (d, v) => {
    const c = clamp(v, LIMITS.speedMin, LIMITS.speed);
    return c === d.profile[key] ? d : { ...d, profile: { ...d.profile, [key]: c } };
  },
});

const FIELDS: Record<Exclude<NumberField, 'lensEps'>, FieldRule> = {
  speed: physical('speed', 'Speed', 'units per second'),
  maxLateral: physical('maxLateral', 'Max lateral acceleration', 'units per second²'),
  maxAccel: physical('maxAccel', 'Max acceleration', 'units per second²'),
  samplesPerSegment: {
    label: 'Samples per segment',
    get: (d) => d.samplesPerSegment,
    allowed: (d) => `a whole number from 1 to ${maxSamplesPerSegment(d.keyframes.length)}`,
    set: (d, v) => edit(d, { type: 'samplesPerSegment', value: v }).doc,
  },
  duration: {
    label: 'Duration',
    get: (d) => d.duration,
    allowed: () => `${LIMITS.durationMin} to ${LIMITS.duration} seconds`,
    set: (d, v) => edit(d, { type: 'duration', value: v }).doc,
  },
  lookup: {
    label: 'Look up arc length',
    get: (d) => d.lookup ?? NaN,
    allowed: () => 'an s from 0 to 1',
    set: (d, v) => edit(d, { type: 'lookup', value: v }).doc,
  },
};

const same = (doc: Doc): EditResult => ({ doc, message: null });

/**
 * A whole document or profile from outside the edit (an import, another tab's, a lesson's choice): taken as it
 * is when the document rules accept it, repaired into them (and said) where they allow, else refused.
 */
function admitted(doc: Doc, candidate: Doc, what: string): EditResult {
  const r = validateDocument(candidate, { repair: true });
  if (!r.ok) return { doc, message: { text: `${what} was not opened: ${r.error}`, tone: 'error' } };
  return r.note ? { doc: r.doc, message: { text: `${what} was opened, changed to fit the app's rules. ${r.note}`, tone: 'ok' } } : same(candidate);
}

/** Applies one edit; returns the same document when nothing changes or the edit is not valid. */
export function edit(doc: Doc, e: Edit): EditResult {
  switch (e.type) {
    case 'moveKeyframe': {
      if (doc.curve.type === 'graph' || !doc.keyframes[e.index] || !e.point.every(finite)) return same(doc);
      const p = withinLimits(e.point);
      const old = doc.keyframes[e.index]!;
      if (old[0] === p[0] && old[1] === p[1]) return same(doc);
      const keyframes = doc.keyframes.slice();
      keyframes[e.index] = p;
      return same({ ...doc, keyframes });
    }
    case 'nudgeKeyframe': {
      const old = doc.keyframes[e.index];
      if (!old || !(e.grid > 0)) return same(doc);
      const to: Point = [e.dx ? gridStep(old[0], e.dx, e.grid) : old[0], e.dy ? gridStep(old[1], e.dy, e.grid) : old[1]];
      return edit(doc, { type: 'moveKeyframe', index: e.index, point: to });
    }
    case 'keyframeField': {
      const old = doc.keyframes[e.index];
      if (!old) return same(doc);
      const label = `${keyLetter(doc.curve.type)}${e.index} ${e.axis === 0 ? 'x' : 'y'}`;
      const typed = e.text.trim();
      const value = Number(typed);
      if (typed === '' || !finite(value)) return { doc, message: { text: `${label} must be a number; kept ${shown(old[e.axis])}.`, tone: 'error' } };
      if (doc.curve.type === 'graph') return { doc, message: { text: 'A graph y = f(x) puts its keyframes on f: they cannot be typed.', tone: 'error' } };
      const p: Point = [old[0], old[1]];
      p[e.axis] = value;
      const moved = edit(doc, { type: 'moveKeyframe', index: e.index, point: p }).doc;
      const k = moved.keyframes[e.index]!, v = moved.view;
      // A typed keyframe outside the view widens the view to show every keyframe (in the same Undo step).
      const inside = k[0] >= v.xmin && k[0] <= v.xmax && k[1] >= v.ymin && k[1] <= v.ymax;
      const next = inside ? moved : { ...moved, view: fitView(moved.keyframes) };
      const now = k[e.axis];
      return {
        doc: next,
        message: now !== value ? { text: `${label} takes −${LIMITS.coordinate} to ${LIMITS.coordinate}: ${typed} became ${shown(now)}.`, tone: 'ok' } : null,
      };
    }
    case 'addKeyframe': {
      if (doc.curve.type === 'graph' || doc.keyframes.length >= LIMITS.keyframes || !e.point.every(finite)) return same(doc);
      const at = clamp(Math.round(e.after) + 1, 0, doc.keyframes.length);
      // Held within the coordinate limit like a moved keyframe (a zoomed-out view reaches past it).
      const keyframes = [...doc.keyframes.slice(0, at), withinLimits(e.point), ...doc.keyframes.slice(at)];
      const tangents = [...doc.tangents.slice(0, at), defaultTangents(keyframes)[at]!, ...doc.tangents.slice(at)];
      return same(consistent({ ...doc, keyframes, tangents }));
    }
    case 'splitBezier': {
      const keys = doc.keyframes, closed = doc.curve.closed;
      const layout = bezierLayout(keys.length, closed);
      if (doc.curve.type !== 'bezier' || !layout.valid || keys.length + 3 > LIMITS.keyframes || !Number.isInteger(e.segment)
        || e.segment < 0 || e.segment >= layout.segments || !(e.t > 0 && e.t < 1) || !e.point.every(finite)) return same(doc);
      const i = 3 * e.segment;
      const inserted = splitCubic(keys[i]!, keys[i + 1]!, keys[i + 2]!, keys[(i + 3) % (closed ? layout.used : keys.length)]!, e.t, withinLimits(e.point)).map(withinLimits);
      const keyframes = [...keys.slice(0, i + 1), ...inserted, ...keys.slice(i + 3)];
      const tangents = [...doc.tangents.slice(0, i + 1), ...defaultTangents(keyframes).slice(i + 1, i + 6), ...doc.tangents.slice(i + 3)];
      return same(consistent({ ...doc, keyframes, tangents }));
    }
    case 'deleteKeyframe': {
      if (doc.curve.type === 'graph' || doc.keyframes.length <= 2 || !doc.keyframes[e.index]) return same(doc);
      const keyframes = doc.keyframes.filter((_, i) => i !== e.index);
      const tangents = doc.tangents.filter((_, i) => i !== e.index);
      return same(consistent({ ...doc, keyframes, tangents }));
    }
    case 'setTangent': {
      if (!doc.tangents[e.index] || !e.vector.every(finite)) return same(doc);
      const v = withinLimits(e.vector);
      const old = doc.tangents[e.index]!;
      if (old[0] === v[0] && old[1] === v[1]) return same(doc);
      const tangents = doc.tangents.slice();
      tangents[e.index] = v;
      return same({ ...doc, tangents });
    }
    case 'curveType': {
      if (doc.curve.type === e.value) return same(doc);
      let next: Doc = { ...doc, curve: { ...doc.curve, type: e.value } };
      if (e.value === 'graph') {
        const keyframes = graphKeyframes(next.curve.graph);
        next = withFittedView({ ...next, keyframes, tangents: defaultTangents(keyframes), curve: { ...next.curve, closed: false } });
        return {
          doc: consistent(next),
          message: { text: 'A graph y = f(x) puts its keyframes on f, so your keyframes were replaced: Undo brings them back.', tone: 'ok' },
        };
      }
      return same(consistent(next));
    }
    case 'ends':
      return same(doc.curve.ends === e.value ? doc : { ...doc, curve: { ...doc.curve, ends: e.value } });
    case 'closed':
      if (doc.curve.closed === e.value || doc.curve.type === 'graph') return same(doc);
      return same(consistent({ ...doc, curve: { ...doc.curve, closed: e.value } }));
    case 'samplesPerSegment': {
      if (!finite(e.value)) return same(doc);
      const v = clamp(Math.round(e.value), 1, maxSamplesPerSegment(doc.keyframes.length));
      return same(v === doc.samplesPerSegment ? doc : { ...doc, samplesPerSegment: v });
    }
    case 'segmentEnds':
      return same(doc.segmentEnds === e.value ? doc : { ...doc, segmentEnds: e.value });
    case 'method':
      return same(doc.method === e.value ? doc : { ...doc, method: e.value });
    case 'profileKind': {
      if (doc.profile.kind === e.value) return same(doc);
      const next = consistent({ ...doc, profile: { ...doc.profile, kind: e.value } });
      // Slow in bends plans on exact arc lengths and curvature: the method goes to Exact with it.
      if (e.value === 'curvatureLimited' && doc.method !== 'exact') {
        return { doc: { ...next, method: 'exact' }, message: { text: 'Slow in bends plans on exact arc lengths, so the method is now Exact (Undo brings back what you had).', tone: 'ok' } };
      }
      return same(next);
    }
    case 'profile':
      return JSON.stringify(doc.profile) === JSON.stringify(e.profile) ? same(doc) : admitted(doc, consistent({ ...doc, profile: e.profile }), 'The profile');
    case 'ease': {
      if (!finite(e.t1) || !finite(e.t2)) return same(doc);
      const t1 = clamp(e.t1, 0, 1), t2 = clamp(e.t2, t1, 1);
      return same(t1 === doc.profile.t1 && t2 === doc.profile.t2 ? doc : { ...doc, profile: { ...doc.profile, t1, t2 } });
    }
    case 'profileHandle': {
      const hs = doc.profile.handles;
      if (!hs[e.index] || !e.point.every(finite)) return same(doc);
      // Handles keep their time order: a dragged handle stops at its neighbours.
      const lo = e.index > 0 ? hs[e.index - 1]![0] : 0, hi = e.index < hs.length - 1 ? hs[e.index + 1]![0] : 1;
      const next: Point = [clamp(e.point[0], lo, hi), clamp(e.point[1], -0.5, 1.5)];
      if (next[0] === hs[e.index]![0] && next[1] === hs[e.index]![1]) return same(doc);
      const handles = hs.slice();
      handles[e.index] = next;
      return same({ ...doc, profile: { ...doc.profile, handles } });
    }
    case 'addProfileHandle': {
      const hs = doc.profile.handles;
      if (hs.length >= LIMITS.handles || !e.point.every(finite)) return same(doc);
      const t = clamp(e.point[0], 0, 1);
      const at = hs.findIndex((h) => h[0] > t);
      const i = at < 0 ? hs.length : at;
      const handles = [...hs.slice(0, i), [t, clamp(e.point[1], -0.5, 1.5)] as Point, ...hs.slice(i)];
      return same({ ...doc, profile: { ...doc.profile, handles } });
    }
    case 'deleteProfileHandle': {
      const hs = doc.profile.handles;
      if (hs.length <= 2 || !hs[e.index]) return same(doc);
      return same({ ...doc, profile: { ...doc.profile, handles: hs.filter((_, i) => i !== e.index) } });
    }
    case 'keyframeTime': {
      const ts = doc.profile.times;
      if (e.index <= 0 || e.index >= ts.length - 1 || !finite(e.time)) return same(doc);
      // Inner times stay strictly between their neighbours (keyframeTiming needs increasing times): 1e-3
      // from each, or a quarter of the space between them where that is less (2,000 keyframes space their
      // times 5e-4 apart, and a fixed 1e-3 pushed a time past its neighbour and past 1).
      const lo = ts[e.index - 1]!, hi = ts[e.index + 1]!;
      if (!(hi > lo)) return same(doc);
      const gap = Math.min(1e-3, (hi - lo) / 4);
      const time = clamp(e.time, lo + gap, hi - gap);
      if (time === ts[e.index]) return same(doc);
      const times = ts.slice();
      times[e.index] = time;
      return same({ ...doc, profile: { ...doc.profile, times } });
    }
    case 'duration': {
      if (!finite(e.value)) return same(doc);
      const v = clamp(e.value, LIMITS.durationMin, LIMITS.duration);
      return same(v === doc.duration ? doc : { ...doc, duration: v });
    }
    case 'loop':
      return same(doc.loop === e.value ? doc : { ...doc, loop: e.value });
    case 'lookup': {
      const v = e.value === null ? null : finite(e.value) ? clamp(e.value, 0, 1) : doc.lookup;
      return same(v === doc.lookup ? doc : { ...doc, lookup: v });
    }
    case 'field': {
      if (e.field === 'lensEps') return same(doc);
      const rule = FIELDS[e.field];
      const typed = e.text.trim();
      const v = Number(typed);
      const before = rule.get(doc);
      if (typed === '' || !finite(v)) {
        return { doc, message: { text: `${rule.label} must be a number; kept ${Number.isNaN(before) ? 'following Watson' : shown(before)}.`, tone: 'error' } };
      }
      const next = rule.set(doc, v);
      const now = rule.get(next);
      return { doc: next, message: now !== v ? { text: `${rule.label} takes ${rule.allowed(doc)}: ${typed} became ${shown(now)}.`, tone: 'ok' } : null };
    }
    case 'preset': {
      const preset = PRESETS[e.name];
      return { doc: withFittedView(preset.make()), message: { text: `Loaded the preset "${preset.label}". Undo brings back what you had.`, tone: 'ok' } };
    }
    case 'load': {
      const r = admitted(doc, e.doc, 'The document');
      return r.doc === doc || r.message ? r : { doc: r.doc, message: e.message ? { text: e.message, tone: 'ok' } : null };
    }
  }
}
