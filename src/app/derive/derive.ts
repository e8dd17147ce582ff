/**
 * Everything the core computes from the document, memoized by identity: the curve, the path, the table the
 * Sample table shows, the profile and both motions. A keyframe drag changes one keyframe, so the path is
 * updated for the segments that keyframe shapes only (curve.segmentsAffectedBy + updateArcLengthPath)
 * instead of being rebuilt.
 */
import {
  arcLengthPath, buildSampleTable, checkProfile, curvatureLimited, updateCurvatureLimited, customProfile, keyframeTiming, motion, parabolicEase,
  rebuildSegments, segmentWiseMotion, sineEase, uniform, updateArcLengthPath,
  type ArcLengthPath, type Curve, type CurvatureLimitedPlan, type Motion, type ProfileCheck, type SampleTable, type SpeedProfile,
} from 'arcpace';
import { buildCurve, movedCurve } from '../model/curve.js';
import { segmentSpeeds } from './segmentSpeeds.js';
import { evenTimes, type Doc, type Point } from '../model/doc.js';

export interface Geometry {
  curve: Curve;
  path: ArcLengthPath;
  /**
   * The path's own table (with segment ends), made when first asked for and kept (the core makes a new copy
   * at every read of path.table): after a drag, from the last one's table where that was made, its changed
   * segments filled again. A drag on the exact method never needs it.
   */
  pathTable: () => SampleTable;
  /** Normalized arc length of each keyframe, read once. */
  segmentStarts: Float64Array;
  /** The table the Sample table shows: the path's, or the lecture's layout without segment ends. */
  table: SampleTable;
  /** The keyframes the curve passes through (for Bézier, the on-curve control points). */
  keyframes: Point[];
  /** How many of the document's keyframes shape the curve. */
  used: number;
  notice: string | null;
  /** How the path was made for this document: from scratch, or by updating the segments that changed. */
  rebuilt: 'full' | 'partial' | 'reused';
  /** Each segment's least and greatest |C′| (segmentSpeeds.ts), kept through drags like the path. */
  speeds: { low: Float64Array; high: Float64Array };
}

export interface Derived extends Geometry {
  doc: Doc;
  profile: SpeedProfile;
  /** Seconds of one playback: the Duration field's, or what the speed and the curve make it (constant speed, slow in bends). */
  duration: number;
  /** The slow-in-bends plan, when that is the profile. */
  plan: CurvatureLimitedPlan | null;
  check: ProfileCheck;
  profileError: string | null;
  controlled: Motion;
  segmentWise: Motion;
  /** Handles of the keyframe-timing profile: (time, s) per keyframe. */
  timingHandles: Point[];
}

/** The parts of a document the geometry depends on; the same objects mean the same geometry. */
const geometryInputs = (d: Doc) => [d.keyframes, d.curve.type === 'hermite' ? d.tangents : null, d.curve, d.samplesPerSegment, d.method, d.segmentEnds] as const;
const sameInputs = (a: Doc, b: Doc) => geometryInputs(a).every((x, i) => x === geometryInputs(b)[i]);

function shapeKey(doc: Doc): string {
  const c = doc.curve;
  return JSON.stringify([c.type, c.ends, c.closed, c.type === 'graph' ? c.graph : 0, doc.samplesPerSegment, doc.method, doc.segmentEnds, doc.keyframes.length]);
}

/** Indices of the keyframes (or Hermite tangents) that differ between two documents of the same shape, or null if more than two. */
function changedKeyframes(a: Doc, b: Doc): number[] | null {
  if (a.keyframes.length !== b.keyframes.length || a.tangents.length !== b.tangents.length) return null;
  const hermite = b.curve.type === 'hermite';
  const out: number[] = [];
  for (let i = 0; i < a.keyframes.length; i++) {
    const p = a.keyframes[i]!, q = b.keyframes[i]!;
    const m = a.tangents[i]!, n = b.tangents[i]!;
    if (p[0] !== q[0] || p[1] !== q[1] || (hermite && (m[0] !== n[0] || m[1] !== n[1]))) {
      out.push(i);
      if (out.length > 2) return null;
    }
  }
  return out;
}

/** The table the Sample table shows: the path's with segment ends, else the lecture's layout, from the last one after a drag. */
function displayTable(doc: Doc, curve: Curve, pathTable: () => SampleTable, prev: Geometry | null, ranges: [number, number][] | null): SampleTable {
  if (doc.segmentEnds) return pathTable();
  const lengths = doc.method === 'exact' ? 'exact' : 'chords';
  if (prev && ranges && !prev.table.segmentEnds) {
    let t = prev.table;
    for (const [first, last] of ranges) t = rebuildSegments(t, curve, first, last);
    return t;
  }
  return buildSampleTable(curve, { samplesPerSegment: doc.samplesPerSegment, segmentEnds: false, lengths });
}

/** The path tables made so far, by the function that made them (so the next drag step can start from one). */
const madeTables = new WeakMap<() => SampleTable, SampleTable>();

/**
 * The path's table, made once when first asked for: from `from` (the last geometry's, if it was made) with
 * the changed segments filled again, bit for bit the path's own (`path.table`), else read from the path.
 */
function lazyPathTable(path: ArcLengthPath, from: { table: SampleTable; curve: Curve; ranges: [number, number][] } | null): () => SampleTable {
  const get = (): SampleTable => {
    let t = madeTables.get(get);
    if (t) return t;
    if (from) {
      t = from.table;
      for (const [first, last] of from.ranges) t = rebuildSegments(t, from.curve, first, last);
    } else t = path.table;
    madeTables.set(get, t);
    from = null;
    return t;
  };
  return get;
}

function makeGeometry(doc: Doc, prev: { doc: Doc; geometry: Geometry } | null): Geometry {
  // A drag moves one keyframe (two at most): the new curve from the last one by withKeyframe, not from all of them.
  const same = !!prev && shapeKey(prev.doc) === shapeKey(doc);
  const moved = same ? changedKeyframes(prev!.doc, doc) : null;
  // (a Hermite tangent that changed is not a moved keyframe: withKeyframe moves points only)
  const points = moved && moved.length > 0 && (doc.curve.type !== 'hermite' || prev!.doc.tangents === doc.tangents);
  const built = (points ? movedCurve(prev!.geometry, doc, moved) : null) ?? buildCurve(doc);
  if (prev && same && prev.geometry.curve.segmentCount === built.curve.segmentCount) {
    const changed = moved?.filter((i) => i < built.used) ?? null;
    if (changed && changed.length === 0) {
      // Only unused control points (or nothing the curve depends on) moved.
      return { ...prev.geometry, curve: built.curve, keyframes: built.keyframes, notice: built.notice, rebuilt: 'reused' };
    }
    if (changed) {
      const ranges = changed.map((i) => built.curve.segmentsAffectedBy(i));
      let path = prev.geometry.path;
      for (const [first, last] of ranges) path = updateArcLengthPath(path, built.curve, first, last);
      // (path.table would sample every row of the curve anew: 4 ms a drag frame at 2,000 keyframes)
      const made = madeTables.get(prev.geometry.pathTable);
      const pathTable = lazyPathTable(path, made ? { table: made, curve: built.curve, ranges } : null);
      const table = displayTable(doc, built.curve, pathTable, prev.geometry, ranges);
      const speeds = { low: prev.geometry.speeds.low.slice(), high: prev.geometry.speeds.high.slice() };
      for (const [first, last] of ranges) segmentSpeeds(built.curve, speeds, first, last);
      return { curve: built.curve, path, pathTable, segmentStarts: path.segmentStarts, table, keyframes: built.keyframes, used: built.used, notice: built.notice, rebuilt: 'partial', speeds };
    }
  }
  const path = arcLengthPath(built.curve, { method: doc.method, samplesPerSegment: doc.samplesPerSegment });
  const pathTable = lazyPathTable(path, null);
  const table = displayTable(doc, built.curve, pathTable, null, null);
  return { curve: built.curve, path, pathTable, segmentStarts: path.segmentStarts, table, keyframes: built.keyframes, used: built.used, notice: built.notice, rebuilt: 'full', speeds: segmentSpeeds(built.curve) };
}

export interface BuiltProfile {
  profile: SpeedProfile;
  error: string | null;
  timingHandles: Point[];
  duration: number;
  plan: CurvatureLimitedPlan | null;
}

/** A duration the motion can play: finite and above 0 (length ÷ speed can round to 0, a plan can take forever). */
const playable = (seconds: number): boolean => Number.isFinite(seconds) && seconds > 0;

/**
 * The profile of `doc` on `path`. `lastPlan`: the slow-in-bends plan of the document before, if it had the
 * same limits: the new plan reuses the pieces of every segment a drag left as it was (the same plan, to
 * 1e-12, at a fraction of the cost).
 */
export function buildProfile(doc: Doc, path: ArcLengthPath, segmentStarts: Float64Array, lastPlan: CurvatureLimitedPlan | null = null): BuiltProfile {
  const p = doc.profile;
  const count = segmentStarts.length;
  const times = p.times.length === count ? p.times : evenTimes(count);
  const timingHandles = times.map((t, k) => [t, segmentStarts[k]!] as Point);
  const plain = (profile: SpeedProfile): BuiltProfile => ({ profile, error: null, timingHandles, duration: doc.duration, plan: null });
  try {
    switch (p.kind) {
      case 'uniform': return plain(uniform());
      case 'parabolicEase': return plain(parabolicEase(p.t1, p.t2));
      case 'sineEase': return plain(sineEase(p.t1, p.t2));
      case 'custom': return plain(customProfile(p.handles.map(([t, s]) => ({ t, s }))));
      case 'keyframeTiming': return plain(keyframeTiming(path, times));
      // Constant speed in units per second: the uniform profile, over length ÷ speed seconds.
      case 'constantSpeed': {
        const seconds = path.length / p.speed;
        if (!(path.length > 0)) return plain(uniform());
        return playable(seconds) ? { ...plain(uniform()), duration: seconds }
          : { ...plain(uniform()), error: `At ${p.speed} units/s this curve (length ${path.length.toPrecision(3)}) takes ${seconds} s, which cannot be played — playing over the Duration field's ${doc.duration} s instead.` };
      }
      case 'curvatureLimited': {
        const limits = { maxSpeed: p.speed, maxLateralAcceleration: p.maxLateral, maxAcceleration: p.maxAccel };
        const L = lastPlan?.limits;
        // (on a path of another method the fresh plan's own error names the function the notice means)
        const same = !!L && path.method === 'exact' && L.maxSpeed === limits.maxSpeed && L.maxLateralAcceleration === limits.maxLateralAcceleration && L.maxAcceleration === limits.maxAcceleration
          && L.maxDeceleration === limits.maxAcceleration && L.startSpeed === 0 && L.endSpeed === 0;
        const plan = same ? updateCurvatureLimited(lastPlan!, path) : curvatureLimited(path, limits);
        if (plan.duration === 0) return { profile: plan, error: null, timingHandles, duration: doc.duration, plan };
        return playable(plan.duration) ? { profile: plan, error: null, timingHandles, duration: plan.duration, plan }
          : { ...plain(uniform()), error: `The slow-in-bends plan takes ${plan.duration} s on this curve, which cannot be played — playing the uniform profile over the Duration field's ${doc.duration} s instead.` };
      }
    }
  } catch (e) {
    return { ...plain(uniform()), error: `${(e as Error).message} — playing the uniform profile instead.` };
  }
}

export type DeriveFn = (doc: Doc) => Derived;

/**
 * A memoized derive: the same document gives the same Derived; a document that differs from the last one
 * only in a keyframe or two updates the path instead of rebuilding it. Each app (and each test) makes its own.
 */
export function createDerive(): DeriveFn {
  let lastGeometry: { doc: Doc; geometry: Geometry } | null = null;
  let last: Derived | null = null;
  return (doc: Doc): Derived => {
    if (last && last.doc === doc) return last;
    const geometry = lastGeometry && sameInputs(lastGeometry.doc, doc) ? lastGeometry.geometry : makeGeometry(doc, lastGeometry);
    lastGeometry = { doc, geometry };
    const prev = last;
    // Only keyframe timing depends on the path; the other profiles (and their guideline check) survive a drag.
    const pathBound = doc.profile.kind === 'keyframeTiming' || doc.profile.kind === 'constantSpeed' || doc.profile.kind === 'curvatureLimited';
    const reuseProfile = prev && prev.doc.profile === doc.profile && prev.doc.duration === doc.duration && (!pathBound || prev.path === geometry.path);
    const built: BuiltProfile = reuseProfile
      ? { profile: prev.profile, error: prev.profileError, timingHandles: prev.timingHandles, duration: prev.duration, plan: prev.plan }
      : buildProfile(doc, geometry.path, geometry.segmentStarts, prev?.plan ?? null);
    const check = reuseProfile ? prev.check : checkProfile(built.profile, { samples: 512 });
    const sameMotion = reuseProfile && prev.path === geometry.path && prev.duration === built.duration && prev.doc.loop === doc.loop;
    const d: Derived = {
      ...geometry,
      doc,
      profile: built.profile,
      duration: built.duration,
      plan: built.plan,
      check,
      profileError: built.error,
      timingHandles: built.timingHandles,
      controlled: sameMotion ? prev.controlled : motion({ path: geometry.path, profile: built.profile, duration: built.duration, loop: doc.loop }),
      segmentWise: sameMotion ? prev.segmentWise : segmentWiseMotion({ path: geometry.path, duration: built.duration, loop: doc.loop }),
    };
    last = d;
    return d;
  };
}
