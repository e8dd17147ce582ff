// What the app computes from the document: memoized by identity, a keyframe drag updating only the segments
// it touched (and agreeing with a full rebuild), each Watson's true speed, and the scene the canvas paints.
import { describe, expect, it } from 'vitest';
import { arcLengthBetween, arcLengthPath, catmullRom, type CubicCurve } from 'arcpace';
import { createDerive } from '../../../src/app/derive/derive.js';
import { fmt, sci } from '../../../src/app/derive/format.js';
import { curveFrame } from '../../../src/app/derive/frame.js';
import { curveScene, spriteTurn } from '../../../src/app/derive/scene.js';
import { controlledSpeed, positionRate, segmentWiseSpeed, speedSeries } from '../../../src/app/derive/speed.js';
import { viewModel } from '../../../src/app/derive/viewModel.js';
import { buildCurve, movedCurve, withFittedView } from '../../../src/app/model/curve.js';
import type { Doc } from '../../../src/app/model/doc.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { initialState } from '../../../src/app/model/session.js';

const lecture = (change: Partial<Doc> = {}): Doc => ({ ...withFittedView(PRESETS.lecture.make()), ...change });
const spread = (v: ArrayLike<number>) => {
  const a = Array.from(v);
  return (Math.max(...a) - Math.min(...a)) / (a.reduce((x, y) => x + y, 0) / a.length);
};

describe('derive', () => {
  it('gives the same result for the same document, and keeps the geometry when only the view changes', () => {
    const derive = createDerive();
    const doc = lecture();
    const a = derive(doc);
    expect(derive(doc)).toBe(a);
    const panned = { ...doc, view: { ...doc.view, xmin: doc.view.xmin - 1 } };
    const b = derive(panned);
    expect(b).not.toBe(a);
    expect(b.path).toBe(a.path);
    expect(b.controlled).toBe(a.controlled);
  });

  it('a keyframe drag updates the segments it shapes, and agrees with a full rebuild', () => {
    for (const method of ['lerp', 'spline', 'exact'] as const) {
      const derive = createDerive();
      const doc = withFittedView({ ...PRESETS.random.make(), method });
      derive(doc);
      const keyframes = doc.keyframes.slice();
      keyframes[100] = [keyframes[100]![0] + 3, keyframes[100]![1] - 2];
      const dragged = { ...doc, keyframes };
      const d = derive(dragged);
      expect(d.rebuilt, method).toBe('partial');
      const full = arcLengthPath(catmullRom(keyframes), { method, samplesPerSegment: doc.samplesPerSegment });
      expect(Math.abs(d.path.length - full.length) / full.length, method).toBeLessThan(1e-12);
      for (const s of [0.1, 0.37, 0.5, 0.99]) {
        const p = d.path.pointAt(s), q = full.pointAt(s);
        expect(Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!) / full.length, `${method} at ${s}`).toBeLessThan(1e-12);
      }
    }
  });

  it("a drag's tables (the path's and the one shown, with and without segment ends) are a fresh derive's, bit for bit", () => {
    for (const method of ['lerp', 'spline', 'exact'] as const) for (const segmentEnds of [false, true]) {
      const derive = createDerive();
      const doc = withFittedView({ ...PRESETS.random.make(), method, segmentEnds });
      derive(doc);
      let keyframes = doc.keyframes;
      let d = derive(doc);
      // Three drag steps: one keyframe, the same again, then two at once (the first and the last segments).
      for (const moved of [[40], [40], [0, keyframes.length - 1]]) {
        keyframes = keyframes.map((p, i) => (moved.includes(i) ? [p[0] + 0.75, p[1] - 0.5] as const : p)) as Doc['keyframes'];
        d = derive({ ...doc, keyframes });
        expect(d.rebuilt, method).toBe('partial');
        // (read at each step, as the lerp and spline speed readouts do: the next step's is made from it)
        d.pathTable();
      }
      const fresh = createDerive()({ ...doc, keyframes });
      expect(fresh.rebuilt).toBe('full');
      for (const [which, a, b] of [["path's", d.pathTable(), fresh.pathTable()], ["shown", d.table, fresh.table]] as const) {
        const label = `${method}, segment ends ${segmentEnds}, ${which} table`;
        expect(a.rows, label).toBe(b.rows);
        expect(Array.from(a.arcLength), label).toEqual(Array.from(b.arcLength));
        expect(Array.from(a.normalized), label).toEqual(Array.from(b.normalized));
        expect(Array.from(a.t), label).toEqual(Array.from(b.t));
        expect(Array.from(a.samples), label).toEqual(Array.from(b.samples));
        expect(Array.from(a.segment), label).toEqual(Array.from(b.segment));
      }
    }
  });

  it("a drag's slow-in-bends plan is updated from the last one, and is a fresh derive's plan (to 1e-12)", () => {
    const derive = createDerive();
    const base = withFittedView({ ...PRESETS.random.make(), method: 'exact' as const });
    const doc: Doc = { ...base, profile: { ...base.profile, kind: 'curvatureLimited', speed: 20, maxLateral: 5, maxAccel: 4 } };
    const first = derive(doc);
    expect(first.plan).not.toBe(null);
    let keyframes = doc.keyframes;
    let d = first;
    for (const step of [1, 2, 3]) {
      keyframes = keyframes.map((p, i) => (i === 30 ? [p[0] + 0.5 * step, p[1] - 0.25] as const : p)) as Doc['keyframes'];
      d = derive({ ...doc, keyframes });
      expect(d.rebuilt).toBe('partial');
    }
    const fresh = createDerive()({ ...doc, keyframes });
    expect(Math.abs(d.plan!.duration - fresh.plan!.duration) / fresh.plan!.duration).toBeLessThanOrEqual(1e-12);
    expect(d.duration).toBe(d.plan!.duration);
    for (let i = 0; i <= 100; i++) {
      const at = (i / 100) * d.path.length;
      expect(Math.abs(d.plan!.speedAt(at) - fresh.plan!.speedAt(at))).toBeLessThanOrEqual(1e-12 * 20);
    }
    // (and the plan moved: the edit is in it)
    expect(d.plan!.duration).not.toBe(first.plan!.duration);
    // Switched to a table method: the notice names curvatureLimited, as a fresh load of that document says.
    const lerp = derive({ ...doc, keyframes, method: 'lerp' });
    expect(lerp.profileError).toMatch(/^curvatureLimited: the path's method is "lerp"/);
  });

  it('a drag makes the new curve from the last one (withKeyframe), bit for bit the curve built from all the keyframes', () => {
    const base = withFittedView(PRESETS.random.make());
    const types = ['catmullRom', 'centripetal', 'chordal', 'hermite', 'polyline', 'bezier'] as const;
    for (const type of types) for (const closed of [false, true]) {
      const derive = createDerive();
      const doc: Doc = { ...base, curve: { ...base.curve, type, closed } };
      const before = derive(doc);
      // One keyframe moved, then two more (a drag's moves, and a nudge of two at once).
      let keyframes = doc.keyframes.slice();
      keyframes[10] = [keyframes[10]![0] + 1.5, keyframes[10]![1] - 0.5];
      let d = derive({ ...doc, keyframes });
      keyframes = keyframes.slice();
      keyframes[0] = [keyframes[0]![0] - 1, keyframes[0]![1]];
      keyframes[99] = [keyframes[99]![0], keyframes[99]![1] + 2];
      const last = { ...doc, keyframes };
      d = derive(last);
      const fresh = buildCurve(last);
      const label = `${type}${closed ? ', closed' : ''}`;
      expect(Array.from((d.curve as CubicCurve).coefficients), label).toEqual(Array.from((fresh.curve as CubicCurve).coefficients));
      expect(d.keyframes, label).toEqual(fresh.keyframes);
      expect(d.rebuilt, label).toBe('partial');
      // The curve before the drag is as it was (the versions share one array).
      expect(Array.from((before.curve as CubicCurve).coefficients), label).toEqual(Array.from((buildCurve(doc).curve as CubicCurve).coefficients));
      expect(movedCurve(buildCurve(doc), last, [0, 10, 99]), label).not.toBe(null);
    }
  });

  it('a drag of a Bézier control point the chain does not use rebuilds nothing', () => {
    const derive = createDerive();
    const doc = lecture({ curve: { ...lecture().curve, type: 'bezier' } });
    const a = derive(doc);
    const keyframes = doc.keyframes.slice();
    keyframes[4] = [9, 9];
    const b = derive({ ...doc, keyframes });
    expect(b.rebuilt).toBe('reused');
    expect(b.path).toBe(a.path);
  });
});

describe('true speed', () => {
  it('the exact method\'s Watson keeps one speed, length / duration, to 1e-9', () => {
    const d = createDerive()(lecture({ method: 'exact' }));
    const series = speedSeries(d, 600).controlled;
    const want = d.path.length / d.doc.duration;
    for (const v of series) expect(Math.abs(v - want) / want).toBeLessThan(1e-9);
  });

  it('Method 2 at the lecture\'s 4 samples per segment ripples by more than 10 %; Method 1 keeps its speed along its chords', () => {
    const spline = createDerive()(lecture({ method: 'spline', samplesPerSegment: 4 }));
    expect(spread(speedSeries(spline, 600).controlled)).toBeGreaterThan(0.1);
    const lerp = createDerive()(lecture({ method: 'lerp', samplesPerSegment: 4 }));
    // Along the chords Method 1 is exactly even (it cuts the corners instead: a position error, not a speed one).
    expect(spread(speedSeries(lerp, 600).controlled)).toBeLessThan(1e-9);
    expect(controlledSpeed(lerp, 1)).toBeCloseTo(lerp.path.length / 6, 12);
  });

  it('is the arc length truly covered per second, checked against arcLengthBetween over a short step', () => {
    for (const method of ['spline', 'exact'] as const) {
      const d = createDerive()(lecture({ method, samplesPerSegment: 4 }));
      for (const time of [0.7, 2.2, 4.9]) {
        const h = 1e-4;
        const a = d.controlled.paramAt(time - h), b = d.controlled.paramAt(time + h);
        const covered = arcLengthBetween(d.curve, a, b);
        expect(controlledSpeed(d, time), `${method} at ${time}`).toBeCloseTo(covered / (2 * h), 3);
      }
      const w = d.segmentWise;
      const a = w.paramAt(1.1), b = w.paramAt(1.1 + 2e-4);
      expect(segmentWiseSpeed(d, 1.1)).toBeCloseTo(arcLengthBetween(d.curve, a, b) / 2e-4, 3);
    }
  });

  it('the spline method\'s rate of distance per s is the chain rule of the lerped t′', () => {
    const d = createDerive()(lecture({ method: 'spline', samplesPerSegment: 4 }));
    const s = 0.7, h = 1e-7;
    const p = d.path.pointAt(s - h), q = d.path.pointAt(s + h);
    expect(positionRate(d, s)).toBeCloseTo(Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!) / (2 * h), 5);
  });
});

describe('the scene', () => {
  it('turns a right-facing sprite to face where Watson goes, mirrored rather than upside down when going left', () => {
    expect(spriteTurn(0)).toEqual({ rotation: -0, mirrored: false });
    expect(spriteTurn(Math.PI / 4).rotation).toBeCloseTo(-Math.PI / 4, 12);
    const left = spriteTurn(Math.PI);
    expect(left.mirrored).toBe(true);
    expect(Math.abs(left.rotation)).toBeCloseTo(0, 12);
    const upLeft = spriteTurn((3 * Math.PI) / 4);
    expect(upLeft).toMatchObject({ mirrored: true });
    expect(upLeft.rotation).toBeCloseTo(Math.PI / 4, 12);
  });

  it('places each Watson on the curve, heading along its tangent', () => {
    const d = createDerive()(lecture({ method: 'exact' }));
    const frame = curveFrame(d.doc.view, 800, 500);
    const scene = curveScene({ d, frame, time: 2, lookupS: 0.7, pickedS: null, overlay: null, lens: null, table: null });
    const spd = scene.sprites.find((s) => s.kind === 'speed')!;
    const at = d.controlled.paramAt(2);
    const v = d.curve.derivative(at.segment, at.t);
    expect(spd.angle).toBeCloseTo(Math.atan2(v[1]!, v[0]!), 12);
    const p = d.controlled.pointAt(2);
    expect([spd.x, spd.y]).toEqual(p);
  });

  it('the stats line counts the rows of the table the Sample table shows', () => {
    for (const segmentEnds of [true, false]) {
      const state = initialState(lecture({ segmentEnds }));
      const d = createDerive()(state.doc);
      const vm = viewModel(state, d, null, { curve: { width: 800, height: 500 }, profile: { width: 400, height: 200 } });
      expect(vm.table.countText).toBe(`${d.table.rows} rows`);
      expect(vm.controls.stats).toContain(`${d.table.rows} rows`);
    }
  });
});

describe('numbers on screen', () => {
  it('writes an error of exactly zero as 0, and others in two-decimal scientific notation', () => {
    expect(sci(0)).toBe('0');
    expect(sci(1.984e-13)).toBe('1.98e-13');
    expect(sci(-3e-5)).toBe('-3.00e-5');
    expect(fmt(-1e-9, 4)).toBe('0.0000');
  });
});

describe('a profile whose duration cannot be played', () => {
  it('constant speed on a curve so short that length ÷ speed is 0 plays over the Duration field, and says why', () => {
    const doc = lecture({ keyframes: [[0, 0], [1e-320, 0]], curve: { ...lecture().curve, type: 'polyline' } });
    doc.profile = { ...doc.profile, kind: 'constantSpeed', speed: 1e6 };
    const d = createDerive()(doc);
    expect(d.path.length).toBeGreaterThan(0);
    expect(d.duration).toBe(doc.duration);
    expect(d.profileError).toMatch(/cannot be played — playing over the Duration field's 6 s instead/);
    expect(Number.isFinite(d.controlled.pointAt(0.5)[0]!)).toBe(true);
  });

  it('numbers at scales no screen shows are written in exponent form, not thrown out by toFixed', () => {
    expect(fmt(1.5e-200, 201)).toBe('1.500e-200');
    expect(fmt(0, 150)).toBe('0');
    expect(fmt(2.5, 4)).toBe('2.5000');
  });
});
