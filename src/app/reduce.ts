/**
 * The pure reducer: (store, action) → store. History lives beside the document: every committed change pushes
 * the previous document; a drag is one gesture — begin remembers the start, move recomputes from the start
 * (never from summed deltas), commit makes it one undo step, cancel restores the start.
 */
import {
  type CurveType, type Doc, type Method, type Point, type PresetName, type ProfileKind, type View,
  LIMITS, PRESETS, defaultTangents, evenTimes, fitView, graphKeyframes,
} from './state.js';

export interface Store {
  readonly doc: Doc;
  readonly past: readonly Doc[];
  readonly future: readonly Doc[];
  /** The document when the current drag began, or null when no drag is under way. */
  readonly dragStart: Doc | null;
}

export type Edit =
  | { type: 'moveKeyframe'; index: number; point: Point }
  | { type: 'setKeyframe'; index: number; axis: 0 | 1; value: number }
  | { type: 'addKeyframe'; point: Point; after: number }
  /** Bézier chains: a new on-curve point on `segment` at `t`, then moved to `point` (see splitBezier). */
  | { type: 'splitBezier'; segment: number; t: number; point: Point }
  | { type: 'deleteKeyframe'; index: number }
  | { type: 'setTangent'; index: number; vector: Point }
  | { type: 'curveType'; value: CurveType }
  | { type: 'ends'; value: 'duplicate' | 'reflect' }
  | { type: 'closed'; value: boolean }
  | { type: 'samplesPerSegment'; value: number }
  | { type: 'segmentEnds'; value: boolean }
  | { type: 'method'; value: Method }
  | { type: 'profileKind'; value: ProfileKind }
  | { type: 'ease'; t1: number; t2: number }
  | { type: 'profileHandle'; index: number; point: Point }
  | { type: 'addProfileHandle'; point: Point }
  | { type: 'deleteProfileHandle'; index: number }
  | { type: 'keyframeTime'; index: number; time: number }
  | { type: 'duration'; value: number }
  | { type: 'loop'; value: boolean }
  | { type: 'lookup'; value: number | null }
  | { type: 'view'; value: View }
  | { type: 'preset'; name: PresetName }
  | { type: 'load'; doc: Doc };

export type Action =
  | Edit
  | { type: 'undo' }
  | { type: 'redo' }
  | { type: 'dragBegin' }
  | { type: 'dragMove'; edit: Edit }
  | { type: 'dragCommit' }
  | { type: 'dragCancel' };

/** The most samples per segment a document may ask for: at most LIMITS.rows table rows, segments × (n + 1). */
export function samplesPerSegmentCap(doc: Doc): number {
  return Math.max(1, Math.min(LIMITS.samplesPerSegment, Math.floor(LIMITS.rows / doc.keyframes.length) - 1));
}

export function initialStore(doc: Doc): Store {
  return { doc, past: [], future: [], dragStart: null };
}

const HISTORY = 200;

export function reduce(store: Store, action: Action): Store {
  switch (action.type) {
    case 'undo': {
      if (store.dragStart || store.past.length === 0) return store;
      const doc = store.past[store.past.length - 1]!;
      return { doc, past: store.past.slice(0, -1), future: [store.doc, ...store.future], dragStart: null };
    }
    case 'redo': {
      if (store.dragStart || store.future.length === 0) return store;
      const [doc, ...future] = store.future;
      return { doc: doc!, past: [...store.past, store.doc].slice(-HISTORY), future, dragStart: null };
    }
    case 'dragBegin':
      return store.dragStart ? store : { ...store, dragStart: store.doc };
    case 'dragMove': {
      const start = store.dragStart ?? store.doc;
      const doc = edit(start, action.edit);
      return { ...store, doc, dragStart: start };
    }
    case 'dragCommit': {
      if (!store.dragStart) return store;
      if (store.doc === store.dragStart) return { ...store, dragStart: null };
      return { doc: store.doc, past: [...store.past, store.dragStart].slice(-HISTORY), future: [], dragStart: null };
    }
    case 'dragCancel':
      return store.dragStart ? { ...store, doc: store.dragStart, dragStart: null } : store;
    default: {
      const doc = edit(store.doc, action);
      if (doc === store.doc) return store;
      return { doc, past: [...store.past, store.doc].slice(-HISTORY), future: [], dragStart: null };
    }
  }
}

const clamp = (v: number, lo: number, hi: number) => (v < lo ? lo : v > hi ? hi : v);
const finite = (v: number) => Number.isFinite(v);

/** keyframeTiming needs one time per keyframe (and one more for the return of a loop). */
export function timeCount(doc: Doc): number {
  return doc.keyframes.length + (doc.curve.closed ? 1 : 0);
}

/**
 * A document whose keyframes were added or removed, made consistent again: one keyframe time per keyframe,
 * and no more samples per segment than the row limit allows (more keyframes lower that limit; a document
 * over it could not be read back after a reload).
 */
function withTimes(doc: Doc): Doc {
  const need = timeCount(doc);
  const cap = samplesPerSegmentCap(doc);
  const timed = doc.profile.times.length === need ? doc : { ...doc, profile: { ...doc.profile, times: evenTimes(need) } };
  return timed.samplesPerSegment <= cap ? timed : { ...timed, samplesPerSegment: cap };
}

/**
 * De Casteljau's split of the cubic b0 b1 b2 b3 at t: the five points that replace b1 and b2, so that the
 * chain keeps its 3k + 1 structure and its shape, with a new on-curve point m = C(t) in the middle. That
 * point and its two handles then move together to `to` (where the user double-clicked), as dragging an
 * on-curve point does in a drawing program; the rest of the chain, its end included, stays where it was.
 */
function splitBezier(b0: Point, b1: Point, b2: Point, b3: Point, t: number, to: Point): Point[] {
  const lerp = (a: Point, b: Point): Point => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
  const p01 = lerp(b0, b1), p12 = lerp(b1, b2), p23 = lerp(b2, b3);
  const p012 = lerp(p01, p12), p123 = lerp(p12, p23);
  const m = lerp(p012, p123);
  const dx = to[0] - m[0], dy = to[1] - m[1];
  const shift = (p: Point): Point => [p[0] + dx, p[1] + dy];
  return [p01, shift(p012), to, shift(p123), p23];
}

/** Applies one edit; returns the same document when nothing changes or the edit is not valid. */
export function edit(doc: Doc, e: Edit): Doc {
  switch (e.type) {
    case 'moveKeyframe': {
      if (doc.curve.type === 'graph' || !doc.keyframes[e.index] || !e.point.every(finite)) return doc;
      const p: Point = [clamp(e.point[0], -LIMITS.coordinate, LIMITS.coordinate), clamp(e.point[1], -LIMITS.coordinate, LIMITS.coordinate)];
      const old = doc.keyframes[e.index]!;
      if (old[0] === p[0] && old[1] === p[1]) return doc;
      const keyframes = doc.keyframes.slice();
      keyframes[e.index] = p;
      return { ...doc, keyframes };
    }
    case 'setKeyframe': {
      const old = doc.keyframes[e.index];
      if (!old || !finite(e.value)) return doc;
      const p: Point = [old[0], old[1]];
      p[e.axis] = e.value;
      const moved = edit(doc, { type: 'moveKeyframe', index: e.index, point: p });
      // A typed keyframe outside the view widens the view to show every keyframe (in the same step of Undo).
      const k = moved.keyframes[e.index]!, v = moved.view;
      const inside = k[0] >= v.xmin && k[0] <= v.xmax && k[1] >= v.ymin && k[1] <= v.ymax;
      return inside ? moved : { ...moved, view: fitView(moved.keyframes) };
    }
    case 'addKeyframe': {
      if (doc.curve.type === 'graph' || doc.keyframes.length >= LIMITS.keyframes || !e.point.every(finite)) return doc;
      const at = clamp(Math.round(e.after) + 1, 0, doc.keyframes.length);
      const keyframes = [...doc.keyframes.slice(0, at), e.point, ...doc.keyframes.slice(at)];
      const around = defaultTangents(keyframes)[at]!;
      const tangents = [...doc.tangents.slice(0, at), around, ...doc.tangents.slice(at)];
      return withTimes({ ...doc, keyframes, tangents });
    }
    case 'splitBezier': {
      const keys = doc.keyframes, n = keys.length, closed = doc.curve.closed;
      const segments = closed ? Math.floor(n / 3) : Math.floor((n - 1) / 3);
      if (doc.curve.type !== 'bezier' || segments < 1 || n + 3 > LIMITS.keyframes || !Number.isInteger(e.segment)
        || e.segment < 0 || e.segment >= segments || !(e.t > 0 && e.t < 1) || !e.point.every(finite)) return doc;
      const i = 3 * e.segment;
      const inserted = splitBezier(keys[i]!, keys[i + 1]!, keys[i + 2]!, keys[(i + 3) % (closed ? 3 * segments : n)]!, e.t, e.point);
      const keyframes = [...keys.slice(0, i + 1), ...inserted, ...keys.slice(i + 3)];
      const tangents = [...doc.tangents.slice(0, i + 1), ...defaultTangents(keyframes).slice(i + 1, i + 6), ...doc.tangents.slice(i + 3)];
      return withTimes({ ...doc, keyframes, tangents });
    }
    case 'deleteKeyframe': {
      if (doc.curve.type === 'graph' || doc.keyframes.length <= 2 || !doc.keyframes[e.index]) return doc;
      const keyframes = doc.keyframes.filter((_, i) => i !== e.index);
      const tangents = doc.tangents.filter((_, i) => i !== e.index);
      return withTimes({ ...doc, keyframes, tangents });
    }
    case 'setTangent': {
      if (!doc.tangents[e.index] || !e.vector.every(finite)) return doc;
      const tangents = doc.tangents.slice();
      tangents[e.index] = e.vector;
      return { ...doc, tangents };
    }
    case 'curveType': {
      if (doc.curve.type === e.value) return doc;
      let next: Doc = { ...doc, curve: { ...doc.curve, type: e.value } };
      if (e.value === 'graph') {
        const keyframes = graphKeyframes(next);
        next = { ...next, keyframes, tangents: defaultTangents(keyframes), curve: { ...next.curve, closed: false } };
      }
      return withTimes(next);
    }
    case 'ends':
      return doc.curve.ends === e.value ? doc : { ...doc, curve: { ...doc.curve, ends: e.value } };
    case 'closed':
      if (doc.curve.closed === e.value || doc.curve.type === 'graph') return doc;
      return withTimes({ ...doc, curve: { ...doc.curve, closed: e.value } });
    case 'samplesPerSegment': {
      const v = clamp(Math.round(e.value), 1, samplesPerSegmentCap(doc));
      return !finite(e.value) || v === doc.samplesPerSegment ? doc : { ...doc, samplesPerSegment: v };
    }
    case 'segmentEnds':
      return doc.segmentEnds === e.value ? doc : { ...doc, segmentEnds: e.value };
    case 'method':
      return doc.method === e.value ? doc : { ...doc, method: e.value };
    case 'profileKind':
      return doc.profile.kind === e.value ? doc : withTimes({ ...doc, profile: { ...doc.profile, kind: e.value } });
    case 'ease': {
      if (!finite(e.t1) || !finite(e.t2)) return doc;
      const t1 = clamp(e.t1, 0, 1), t2 = clamp(e.t2, t1, 1);
      return t1 === doc.profile.t1 && t2 === doc.profile.t2 ? doc : { ...doc, profile: { ...doc.profile, t1, t2 } };
    }
    case 'profileHandle': {
      const hs = doc.profile.handles;
      if (!hs[e.index] || !e.point.every(finite)) return doc;
      // Handles keep their time order: a dragged handle stops at its neighbours.
      const lo = e.index > 0 ? hs[e.index - 1]![0] : 0, hi = e.index < hs.length - 1 ? hs[e.index + 1]![0] : 1;
      const handles = hs.slice();
      handles[e.index] = [clamp(e.point[0], lo, hi), clamp(e.point[1], -0.5, 1.5)];
      return { ...doc, profile: { ...doc.profile, handles } };
    }
    case 'addProfileHandle': {
      const hs = doc.profile.handles;
      if (hs.length >= LIMITS.handles || !e.point.every(finite)) return doc;
      const t = clamp(e.point[0], 0, 1);
      const at = hs.findIndex((h) => h[0] > t);
      const i = at < 0 ? hs.length : at;
      const handles = [...hs.slice(0, i), [t, clamp(e.point[1], -0.5, 1.5)] as Point, ...hs.slice(i)];
      return { ...doc, profile: { ...doc.profile, handles } };
    }
    case 'deleteProfileHandle': {
      const hs = doc.profile.handles;
      if (hs.length <= 2 || !hs[e.index]) return doc;
      return { ...doc, profile: { ...doc.profile, handles: hs.filter((_, i) => i !== e.index) } };
    }
    case 'keyframeTime': {
      const ts = doc.profile.times;
      if (e.index <= 0 || e.index >= ts.length - 1 || !finite(e.time)) return doc;
      // Inner times stay strictly between their neighbours (keyframeTiming needs increasing times).
      const gap = 1e-3;
      const times = ts.slice();
      times[e.index] = clamp(e.time, ts[e.index - 1]! + gap, ts[e.index + 1]! - gap);
      return { ...doc, profile: { ...doc.profile, times } };
    }
    case 'duration': {
      if (!finite(e.value)) return doc;
      const v = clamp(e.value, LIMITS.durationMin, LIMITS.duration);
      return v === doc.duration ? doc : { ...doc, duration: v };
    }
    case 'loop':
      return doc.loop === e.value ? doc : { ...doc, loop: e.value };
    case 'lookup': {
      const v = e.value === null ? null : finite(e.value) ? clamp(e.value, 0, 1) : doc.lookup;
      return v === doc.lookup ? doc : { ...doc, lookup: v };
    }
    case 'view':
      return { ...doc, view: e.value };
    case 'preset':
      return PRESETS[e.name].make();
    case 'load':
      return e.doc;
  }
}
