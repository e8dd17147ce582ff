// The reducer, the only code that writes the app's state: every action, the history, the drag gesture (and
// the defect where Delete during a drag edited the wrong keyframe), the lesson keeping the user's work aside,
// and the sentences said about typed values.
import { describe, expect, it } from 'vitest';
import { withFittedView } from '../../../src/app/model/curve.js';
import { LIMITS, type Doc } from '../../../src/app/model/doc.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { initialState, type AppState } from '../../../src/app/model/session.js';
import type { Action } from '../../../src/app/update/actions.js';
import { gridStep } from '../../../src/app/update/edit.js';
import { reduce } from '../../../src/app/update/reduce.js';

const start = (doc: Doc = withFittedView(PRESETS.lecture.make())): AppState => initialState(doc);
const run = (state: AppState, ...actions: Action[]): AppState => actions.reduce(reduce, state);
const key = (s: AppState, i: number) => s.doc.keyframes[i]!;
/** A document without its view: Undo brings content back and keeps the view the user is looking at. */
const content = ({ view: _, ...rest }: Doc) => rest;

describe('edits and history', () => {
  it('an edit is one Undo step; Undo and Redo walk it back and forth; an edit that changes nothing is no step', () => {
    const s0 = start();
    const s1 = run(s0, { type: 'moveKeyframe', index: 2, point: [4, 1.6] });
    expect(key(s1, 2)).toEqual([4, 1.6]);
    expect(s1.past).toHaveLength(1);
    expect(run(s1, { type: 'undo' }).doc.keyframes).toEqual(s0.doc.keyframes);
    expect(run(s1, { type: 'undo' }, { type: 'redo' }).doc.keyframes).toEqual(s1.doc.keyframes);
    expect(run(s1, { type: 'moveKeyframe', index: 2, point: [4, 1.6] })).toBe(s1);
    expect(run(s0, { type: 'undo' })).toBe(s0);
  });

  it('every edit action changes what it names, and nothing else', () => {
    const s = start();
    const cases: [Action, (t: AppState) => unknown, unknown][] = [
      [{ type: 'addKeyframe', point: [2, 2], after: 0 }, (t) => t.doc.keyframes.length, 6],
      [{ type: 'deleteKeyframe', index: 1 }, (t) => t.doc.keyframes.length, 4],
      [{ type: 'curveType', value: 'polyline' }, (t) => t.doc.curve.type, 'polyline'],
      [{ type: 'ends', value: 'reflect' }, (t) => t.doc.curve.ends, 'reflect'],
      [{ type: 'closed', value: true }, (t) => [t.doc.curve.closed, t.doc.profile.times.length], [true, 6]],
      [{ type: 'samplesPerSegment', value: 7.4 }, (t) => t.doc.samplesPerSegment, 7],
      [{ type: 'segmentEnds', value: false }, (t) => t.doc.segmentEnds, false],
      [{ type: 'method', value: 'lerp' }, (t) => t.doc.method, 'lerp'],
      [{ type: 'profileKind', value: 'sineEase' }, (t) => t.doc.profile.kind, 'sineEase'],
      [{ type: 'ease', t1: 0.6, t2: 0.2 }, (t) => [t.doc.profile.t1, t.doc.profile.t2], [0.6, 0.6]],
      [{ type: 'profileHandle', index: 1, point: [0.9, 2] }, (t) => t.doc.profile.handles[1], [0.7, 1.5]],
      [{ type: 'addProfileHandle', point: [0.5, 0.5] }, (t) => t.doc.profile.handles.length, 5],
      [{ type: 'deleteProfileHandle', index: 1 }, (t) => t.doc.profile.handles.length, 3],
      [{ type: 'keyframeTime', index: 2, time: 0.9 }, (t) => t.doc.profile.times[2], 0.75 - 1e-3],
      [{ type: 'duration', value: 1e6 }, (t) => t.doc.duration, LIMITS.duration],
      [{ type: 'loop', value: false }, (t) => t.doc.loop, false],
      [{ type: 'lookup', value: 3 }, (t) => t.doc.lookup, 1],
      [{ type: 'setTangent', index: 0, vector: [1, 2] }, (t) => t.doc.tangents[0], [1, 2]],
      [{ type: 'nudgeKeyframe', index: 1, dx: 1, dy: 0, grid: 0.01 }, (t) => t.doc.keyframes[1], [3.01, 0.85]],
      [{ type: 'preset', name: 'loop' }, (t) => t.doc.title, 'Closed loop'],
      [{ type: 'profile', profile: { ...s.doc.profile, kind: 'custom' } }, (t) => t.doc.profile.kind, 'custom'],
    ];
    for (const [action, read, want] of cases) {
      const t = run(s, action);
      expect(read(t), action.type).toEqual(want);
      expect(t.past, action.type).toHaveLength(1);
      expect(content(run(t, { type: 'undo' }).doc), action.type).toEqual(content(s.doc));
    }
  });

  it('a graph\'s keyframes are on f: they cannot be moved, added or removed', () => {
    const g = run(start(), { type: 'curveType', value: 'graph' });
    expect(g.session.message?.text).toMatch(/your keyframes were replaced: Undo brings them back/);
    for (const a of [{ type: 'moveKeyframe', index: 1, point: [0, 0] }, { type: 'addKeyframe', point: [1, 1], after: 0 }, { type: 'deleteKeyframe', index: 1 }] as Action[]) {
      expect(run(g, a).doc).toBe(g.doc);
    }
  });

  it('adding keyframes lowers samples per segment to the row limit, so the document can be read back', () => {
    let s = run(start(), { type: 'preset', name: 'random' }, { type: 'samplesPerSegment', value: 999 });
    expect(s.doc.samplesPerSegment).toBe(994 + 5);
    s = run(s, { type: 'addKeyframe', point: [1, 1], after: 10 });
    expect(s.doc.samplesPerSegment).toBe(Math.floor(LIMITS.rows / 201) - 1);
  });

  it('a typed number is clamped and said, and text that is not a number is refused and named', () => {
    const s = start();
    const big = run(s, { type: 'field', field: 'samplesPerSegment', text: '100000' });
    expect(big.doc.samplesPerSegment).toBe(4096);
    expect(big.session.message).toMatchObject({ tone: 'ok', text: 'Samples per segment takes a whole number from 1 to 4096: 100000 became 4096.' });
    const junk = run(s, { type: 'field', field: 'duration', text: 'abc' });
    expect(junk.doc).toBe(s.doc);
    expect(junk.session.message).toMatchObject({ tone: 'error', text: 'Duration must be a number; kept 6.' });
    const k = run(s, { type: 'keyframeField', index: 1, axis: 1, text: '1e9' });
    expect(key(k, 1)).toEqual([3, 1e6]);
    expect(k.session.message?.text).toBe('p1 y takes −1000000 to 1000000: 1e9 became 1000000.');
    expect(k.doc.view.ymax).toBeGreaterThan(1e6);
    const e = run(s, { type: 'field', field: 'lensEps', text: '0' });
    expect(e.session.message?.text).toBe('ε must be a positive number; kept 0.001.');
    expect(run(e, { type: 'field', field: 'lensEps', text: '0.01' }).session).toMatchObject({ message: null, lens: { eps: 0.01 } });
  });

  it('an error goes when the document next changes; a dismissed message only goes if it is the one shown', () => {
    const e = run(start(), { type: 'field', field: 'duration', text: '' });
    expect(e.session.message?.tone).toBe('error');
    expect(run(e, { type: 'method', value: 'lerp' }).session.message).toBe(null);
    const id = e.session.message!.id;
    expect(run(e, { type: 'dismissMessage', id: id + 1 }).session.message).not.toBe(null);
    expect(run(e, { type: 'dismissMessage', id }).session.message).toBe(null);
  });

  it('view changes (zoom, pan, fit) are not Undo steps, and Undo keeps the view the user has', () => {
    const s = run(start(), { type: 'moveKeyframe', index: 0, point: [1, 2] });
    const z = run(s, { type: 'zoom', factor: 0.5 }, { type: 'pan', dx: 1, dy: 0 });
    expect(z.past).toHaveLength(1);
    expect(z.doc.view).not.toEqual(s.doc.view);
    const u = run(z, { type: 'undo' });
    expect(key(u, 0)).toEqual([1, 1]);
    expect(u.doc.view).toEqual(z.doc.view);
    const f = run(z, { type: 'fit' });
    expect(f.doc.view.xmax - f.doc.view.xmin).toBeLessThan(z.doc.view.xmax - z.doc.view.xmin + 10);
  });

  it('nudges land on a 0.01 (or 0.1) grid, so a teacher can reach the lecture\'s coordinates', () => {
    expect(gridStep(2.9715, 1, 0.01)).toBe(2.98);
    expect(gridStep(2.9715, -1, 0.01)).toBe(2.97);
    expect(gridStep(3, 1, 0.01)).toBe(3.01);
    expect(gridStep(0.85, -1, 0.1)).toBe(0.8);
    expect(gridStep(1.175, 1, 0.1)).toBe(1.2);
    let v = 2.9715;
    for (let i = 0; i < 3; i++) v = gridStep(v, 1, 0.01);
    expect(v).toBe(3);
  });
});

describe('the drag gesture', () => {
  const dragging = () => run(start(), { type: 'dragBegin', target: 'key 2' }, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 2, point: [4, 2] } });

  it('moves from the start state, commits as one Undo step, and Escape restores the start', () => {
    const s = dragging();
    const moved = run(s, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 2, point: [4.5, 2] } });
    expect(key(moved, 2)).toEqual([4.5, 2]);
    expect(moved.past).toHaveLength(0);
    const done = run(moved, { type: 'dragCommit' });
    expect(done.past).toHaveLength(1);
    expect(run(done, { type: 'undo' }).doc.keyframes).toEqual(start().doc.keyframes);
    const cancelled = run(moved, { type: 'dragCancel' });
    expect(cancelled.doc.keyframes).toEqual(start().doc.keyframes);
    expect(cancelled.gesture).toBe(null);
  });

  it('refuses every other edit while it lasts: Delete, arrow nudges, Undo, a preset (the old reducer deleted p2 and let p3 jump)', () => {
    const s = dragging();
    for (const a of [
      { type: 'deleteKeyframe', index: 2 }, { type: 'nudgeKeyframe', index: 2, dx: 1, dy: 0, grid: 0.01 }, { type: 'moveKeyframe', index: 3, point: [0, 0] },
      { type: 'undo' }, { type: 'redo' }, { type: 'preset', name: 'cos' }, { type: 'curveType', value: 'polyline' }, { type: 'zoom', factor: 2 },
    ] as Action[]) expect(run(s, a), a.type).toBe(s);
    // The drag goes on with the keyframe it began with, and Undo after it reaches the state before it.
    const after = run(s, { type: 'deleteKeyframe', index: 2 }, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 2, point: [4, 3] } }, { type: 'dragCommit' });
    expect(after.doc.keyframes).toHaveLength(5);
    expect(key(after, 2)).toEqual([4, 3]);
    expect(key(after, 3)).toEqual([4.6, 1.175]);
    expect(run(after, { type: 'undo' }).doc.keyframes).toEqual(start().doc.keyframes);
  });

  it('a drag that only pans is no Undo step', () => {
    const s = run(start(), { type: 'dragBegin', target: 'pan' }, { type: 'dragMove', edit: { type: 'pan', dx: 1, dy: 1 } }, { type: 'dragCommit' });
    expect(s.past).toHaveLength(0);
    expect(s.doc.view).not.toEqual(start().doc.view);
  });
});

describe('the session', () => {
  it('plays, wraps round a loop, stops at the end without one, and seeks', () => {
    let s = run(start(), { type: 'togglePlay' });
    expect(s.session.playing).toBe(true);
    s = run(s, ...Array.from({ length: 30 }, () => ({ type: 'tick', dt: 0.25 }) as Action));
    expect(s.session.time).toBeCloseTo(7.5 - 6, 9);
    const once = run(start(), { type: 'loop', value: false }, { type: 'play' }, ...Array.from({ length: 30 }, () => ({ type: 'tick', dt: 0.25 }) as Action));
    expect(once.session).toMatchObject({ time: 6, playing: false });
    expect(run(once, { type: 'play' }).session.time).toBe(0);
    expect(run(s, { type: 'seek', time: 99 }).session).toMatchObject({ time: 6, playing: false });
    expect(run(start(), { type: 'tick', dt: 1 }).session.time).toBe(0);
    // A shorter duration than the time reached: playing again starts from the beginning.
    expect(run(start(), { type: 'seek', time: 5 }, { type: 'duration', value: 2 }, { type: 'play' }).session.time).toBe(0);
  });

  it('a pick puts its s into the lookup, as an Undo step', () => {
    const s = run(start(), { type: 'pick', s: 0.4 });
    expect(s.doc.lookup).toBe(0.4);
    expect(s.session.picked).toEqual({ s: 0.4 });
    expect(s.past).toHaveLength(1);
  });

  it('a failed save is said until a save succeeds; another tab\'s work is offered, never applied by itself', () => {
    const f = run(start(), { type: 'saveFailed', error: 'full' });
    expect(f.session.persistence.saveError).toBe('full');
    const ok = run(f, { type: 'saved' });
    expect(ok.session.persistence.saveError).toBe(null);
    expect(ok.session.message?.text).toMatch(/saved in this browser again/);
    const other = withFittedView(PRESETS.cos.make());
    const o = run(start(), { type: 'otherTabSaved', doc: other });
    expect(o.doc).toEqual(start().doc);
    expect(o.session.message).toMatchObject({ tone: 'info', offer: 'takeOtherTab' });
    const taken = run(o, { type: 'takeOtherTab' });
    expect(taken.doc).toBe(other);
    expect(content(run(taken, { type: 'undo' }).doc)).toEqual(content(start().doc));
  });
});

describe('the lesson', () => {
  const step = (n: number) => ({ type: 'openStep', step: n, doc: withFittedView(PRESETS.cos.make()) }) as Action;

  it('keeps the user\'s own document and history aside, untouched, and gives them back', () => {
    const mine = run(start(), { type: 'method', value: 'lerp' });
    const inLesson = run(mine, step(1), { type: 'samplesPerSegment', value: 9 }, step(2));
    expect(inLesson.lesson?.step).toBe(2);
    expect(inLesson.doc.curve.type).toBe('graph');
    const back = run(inLesson, { type: 'closeLesson' });
    expect(back.doc).toBe(mine.doc);
    expect(back.past).toBe(mine.past);
    expect(run(back, { type: 'undo' }).doc.method).toBe('spline');
  });

  it('a preset chosen in a lesson leaves it and becomes the user\'s document (an Undo step of it)', () => {
    const s = run(start(), step(3), { type: 'preset', name: 'loop' });
    expect(s.lesson).toBe(null);
    expect(s.doc.title).toBe('Closed loop');
    expect(content(run(s, { type: 'undo' }).doc)).toEqual(content(start().doc));
  });

  it('reveals rows one at a time', () => {
    const s = run(start(), step(3), { type: 'lessonRows', rows: 4 });
    expect(s.lesson?.rows).toBe(4);
    expect(run(s, { type: 'lessonRows', rows: -3 }).lesson?.rows).toBe(1);
  });
});

describe('the physical profiles', () => {
  it('Slow in bends takes the exact method with it, and says so; its fields are clamped and said', () => {
    const s = run(start(), { type: 'profileKind', value: 'curvatureLimited' });
    expect(s.doc.method).toBe('exact');
    expect(s.session.message?.text).toMatch(/^Slow in bends plans on exact arc lengths/);
    expect(run(s, { type: 'undo' }).doc.method).toBe('spline');
    const f = run(s, { type: 'field', field: 'maxLateral', text: '0' });
    expect(f.doc.profile.maxLateral).toBe(1e-3);
    expect(f.session.message?.text).toBe('Max lateral acceleration takes 0.001 to 1000000 units per second²: 0 became 0.001.');
    expect(run(s, { type: 'field', field: 'speed', text: 'fast' }).session.message?.text).toBe('Speed must be a number; kept 1.2.');
  });

  it("the playback wraps at the duration the action brings (the curve's length ÷ speed), not the Duration field's", () => {
    const s = run(start(), { type: 'profileKind', value: 'constantSpeed' }, { type: 'play', duration: 20 });
    const t = run(s, ...Array.from({ length: 40 }, () => ({ type: 'tick', dt: 0.25, duration: 20 }) as Action));
    expect(t.session.time).toBeCloseTo(10, 9);
    expect(run(s, { type: 'seek', time: 15, duration: 20 }).session.time).toBe(15);
    expect(run(s, { type: 'seek', time: 15 }).session.time).toBe(6);
  });
});

describe('a keyframe added where the view reaches past the coordinate limit', () => {
  it('is held within the limit, like a moved one, so the document can be saved and read back', () => {
    const s = run(start(), { type: 'addKeyframe', point: [-5132275.13, -3661375.66], after: 0 });
    expect(s.doc.keyframes[1]).toEqual([-LIMITS.coordinate, -LIMITS.coordinate]);
    const b = run(start(), { type: 'curveType', value: 'bezier' });
    expect(b.doc.curve.type).toBe('bezier');
    const split = run(b, { type: 'splitBezier', segment: 0, t: 0.5, point: [1e300, 1e300] });
    expect(split.doc.keyframes.length).toBe(b.doc.keyframes.length + 3);
    for (const k of split.doc.keyframes) for (const x of k) expect(Math.abs(x)).toBeLessThanOrEqual(LIMITS.coordinate);
  });
});
