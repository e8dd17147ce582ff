/**
 * Everything the views show, computed by the core from the document and memoized by identity. A keyframe
 * drag changes one keyframe, so the path is updated for the segments that keyframe shapes only
 * (curve.segmentsAffectedBy + updateArcLengthPath) instead of being rebuilt.
 */
import {
  arcLengthPath, bezier, buildSampleTable, catmullRom, checkProfile, customProfile, graph, hermite, keyframeTiming,
  motion, parabolicEase, polyline, segmentWiseMotion, sineEase, uniform, updateArcLengthPath,
  type ArcLengthPath, type Curve, type Motion, type ProfileCheck, type SampleTable, type SpeedProfile,
} from 'arcpace';
import { evenTimes, type Doc, type Point } from './state.js';

export interface Geometry {
  curve: Curve;
  path: ArcLengthPath;
  /** The table the Sample table shows: the path's, or the lecture's layout without segment ends. */
  table: SampleTable;
  /** The keyframes the curve passes through (for Bézier, the on-curve control points). */
  keyframes: Point[];
  /** Said to the user when the document cannot be drawn exactly as it stands. */
  notice: string | null;
  /** How the last update was made, for the per-frame report: 'full' or 'partial'. */
  rebuilt: 'full' | 'partial';
}

export interface Derived extends Geometry {
  doc: Doc;
  profile: SpeedProfile;
  check: ProfileCheck;
  profileError: string | null;
  controlled: Motion;
  segmentWise: Motion;
  /** Handles of the keyframe-timing profile: (time, s) per keyframe. */
  timingHandles: Point[];
}

function shapeKey(doc: Doc): string {
  const c = doc.curve;
  return JSON.stringify([c.type, c.ends, c.closed, c.type === 'graph' ? c.graph : 0, doc.samplesPerSegment, doc.method, doc.keyframes.length]);
}

export function buildCurve(doc: Doc): { curve: Curve; keyframes: Point[]; notice: string | null } {
  const keys = doc.keyframes;
  const c = doc.curve;
  switch (c.type) {
    case 'catmullRom':
    case 'centripetal':
    case 'chordal': {
      const alpha = c.type === 'catmullRom' ? 0 : c.type === 'centripetal' ? 0.5 : 1;
      return { curve: catmullRom(keys, { alpha, ends: c.ends, closed: c.closed }), keyframes: keys, notice: null };
    }
    case 'hermite':
      return { curve: hermite(keys, doc.tangents, { closed: c.closed }), keyframes: keys, notice: null };
    case 'polyline':
      return { curve: polyline(keys, { closed: c.closed }), keyframes: keys, notice: null };
    case 'graph': {
      const g = c.graph;
      const f = g.fn === 'sin' ? Math.sin : Math.cos;
      const df = g.fn === 'sin' ? Math.cos : (x: number) => -Math.sin(x);
      return { curve: graph(f, g.x0, g.x1, g.segments, { derivative: df }), keyframes: keys, notice: null };
    }
    case 'bezier': {
      const n = keys.length;
      const use = c.closed ? n - (n % 3) : n - ((n - 1) % 3);
      if (use < (c.closed ? 3 : 4)) {
        return { curve: polyline(keys), keyframes: keys, notice: `A Bézier chain needs at least ${c.closed ? 3 : 4} control points; drawing a polyline until there are.` };
      }
      const notice = use < n ? `A Bézier chain uses ${c.closed ? '3k' : '3k + 1'} control points: using the first ${use} of ${n}.` : null;
      const curve = bezier(keys.slice(0, use), { closed: c.closed });
      const onCurve = keys.slice(0, use).filter((_, i) => i % 3 === 0);
      return { curve, keyframes: onCurve, notice };
    }
  }
}

let lastGeometry: { doc: Doc; key: string; geometry: Geometry } | null = null;

export function geometry(doc: Doc): Geometry {
  if (lastGeometry && lastGeometry.doc === doc) return lastGeometry.geometry;
  const key = shapeKey(doc);
  const built = buildCurve(doc);
  let path: ArcLengthPath | null = null;
  let rebuilt: Geometry['rebuilt'] = 'full';
  const prev = lastGeometry;
  if (prev && prev.key === key && prev.geometry.curve.segmentCount === built.curve.segmentCount) {
    // Control points a Bézier chain leaves unused (past its 3k + 1) shape nothing.
    const used = doc.curve.type === 'bezier' ? built.curve.segmentCount * 3 + (built.curve.closed ? 0 : 1) : doc.keyframes.length;
    const changed = changedKeyframes(prev.doc, doc)?.filter((i) => i < used) ?? null;
    if (changed && changed.length > 0 && changed.length <= 2) {
      let p = prev.geometry.path;
      for (const i of changed) {
        const [first, last] = built.curve.segmentsAffectedBy(i);
        p = updateArcLengthPath(p, built.curve, first, last);
      }
      path = p;
      rebuilt = 'partial';
    } else if (changed && changed.length === 0 && (doc.curve.type !== 'hermite' || doc.tangents === prev.doc.tangents) && doc.segmentEnds === prev.doc.segmentEnds) {
      path = prev.geometry.path;
      rebuilt = prev.geometry.rebuilt;
    }
  }
  path ??= arcLengthPath(built.curve, { method: doc.method, samplesPerSegment: doc.samplesPerSegment });
  const table = doc.segmentEnds
    ? path.table
    : buildSampleTable(built.curve, { samplesPerSegment: doc.samplesPerSegment, segmentEnds: false, lengths: doc.method === 'exact' ? 'exact' : 'chords' });
  const g: Geometry = { curve: built.curve, path, table, keyframes: built.keyframes, notice: built.notice, rebuilt };
  lastGeometry = { doc, key, geometry: g };
  return g;
}

/** Indices of keyframes (or tangents) that differ between two documents of the same shape, or null. */
function changedKeyframes(a: Doc, b: Doc): number[] | null {
  if (a.keyframes.length !== b.keyframes.length || a.tangents.length !== b.tangents.length) return null;
  const out: number[] = [];
  for (let i = 0; i < a.keyframes.length; i++) {
    const p = a.keyframes[i]!, q = b.keyframes[i]!;
    const m = a.tangents[i]!, n = b.tangents[i]!;
    if (p[0] !== q[0] || p[1] !== q[1] || (a.curve.type === 'hermite' && (m[0] !== n[0] || m[1] !== n[1]))) {
      out.push(i);
      if (out.length > 2) return null;
    }
  }
  return out;
}

export function buildProfile(doc: Doc, path: ArcLengthPath): { profile: SpeedProfile; error: string | null; timingHandles: Point[] } {
  const p = doc.profile;
  const count = path.segmentStarts.length;
  const times = p.times.length === count ? p.times : evenTimes(count);
  const timingHandles = times.map((t, k) => [t, path.segmentStarts[k]!] as Point);
  try {
    switch (p.kind) {
      case 'uniform': return { profile: uniform(), error: null, timingHandles };
      case 'parabolic': return { profile: parabolicEase(p.t1, p.t2), error: null, timingHandles };
      case 'sine': return { profile: sineEase(p.t1, p.t2), error: null, timingHandles };
      case 'custom': return { profile: customProfile(p.handles.map(([t, s]) => ({ t, s }))), error: null, timingHandles };
      case 'keyframes': return { profile: keyframeTiming(path, times), error: null, timingHandles };
    }
  } catch (e) {
    return { profile: uniform(), error: `${(e as Error).message} — playing the uniform profile instead.`, timingHandles };
  }
}

let lastDerived: Derived | null = null;

export function derive(doc: Doc): Derived {
  if (lastDerived && lastDerived.doc === doc) return lastDerived;
  const g = geometry(doc);
  // Only keyframe timing depends on the path; the other profiles (and their guideline check) survive a drag.
  const reuseProfile = lastDerived && lastDerived.doc.profile === doc.profile
    && (doc.profile.kind !== 'keyframes' || lastDerived.path === g.path);
  const built = reuseProfile
    ? { profile: lastDerived!.profile, error: lastDerived!.profileError, timingHandles: lastDerived!.timingHandles }
    : buildProfile(doc, g.path);
  const check = reuseProfile ? lastDerived!.check : checkProfile(built.profile, { samples: 512 });
  const d: Derived = {
    ...g,
    doc,
    profile: built.profile,
    check,
    profileError: built.error,
    timingHandles: built.timingHandles,
    controlled: motion({ path: g.path, profile: built.profile, duration: doc.duration, loop: doc.loop }),
    segmentWise: segmentWiseMotion({ path: g.path, duration: doc.duration, loop: doc.loop }),
  };
  lastDerived = d;
  return d;
}

/** A frame's motion at 60 frames per second: the speed a viewer sees, measured, not computed from the profile. */
export const FRAME = 1 / 60;

export function measuredSpeed(m: Motion, time: number): number {
  const t = Math.max(FRAME, time);
  const a = m.pointAt(t - FRAME), b = m.pointAt(t);
  return Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!) / FRAME;
}

const speedCache = new WeakMap<Motion, Float64Array>();

/** Measured speed at `count` equal steps over the duration (for the Speed over time plot). */
export function speedSeries(m: Motion, count = 240): Float64Array {
  const known = speedCache.get(m);
  if (known) return known;
  const out = new Float64Array(count + 1);
  const dt = m.duration / count;
  let prev = m.pointAt(0);
  for (let i = 1; i <= count; i++) {
    const p = m.pointAt(Math.min(i * dt, m.duration * (1 - 1e-9)));
    out[i] = Math.hypot(p[0]! - prev[0]!, p[1]! - prev[1]!) / dt;
    prev = p;
  }
  out[0] = out[1]!;
  speedCache.set(m, out);
  return out;
}
