// The reducer's invariant, driven as a fuzzer would drive the UI: random sequences of well-typed actions (every
// action type, the view's, drags begun, moved, committed and cancelled, lesson steps, undo and redo) from
// several starting documents, and after each action: the document passes the document rules (the gate a
// reload, a link and an import pass through), it reads back from its JSON as the same document, and undo
// then redo returns it. A failure prints fast-check's seed and its shrunk sequence of actions.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { withFittedView } from '../../../src/app/model/curve.js';
import { CURVE_TYPES, ENDS, LIMITS, METHODS, PROFILE_KINDS, evenTimes, type Doc, type Point } from '../../../src/app/model/doc.js';
import { parseDocument, serialize, validateDocument } from '../../../src/app/model/parse.js';
import { PRESETS, PRESET_NAMES } from '../../../src/app/model/presets.js';
import { initialState, type AppState } from '../../../src/app/model/session.js';
import { STEPS } from '../../../src/app/lesson/steps.js';
import type { Action, Edit, NumberField, ViewAction } from '../../../src/app/update/actions.js';
import { actionError } from '../../../src/app/update/check.js';
import { reduce } from '../../../src/app/update/reduce.js';

/** A smooth random walk of `n` keyframes with the keyframe-timing profile (the 2,000-keyframe import). */
function walk(n: number, seed: number): Doc {
  let x = seed;
  const rnd = () => ((x = (x * 1103515245 + 12345) % 2147483648) / 2147483648);
  const keys: Point[] = [];
  let p: Point = [0, 0], a = 0;
  for (let i = 0; i < n; i++) { a += rnd() - 0.5; p = [p[0] + Math.cos(a), p[1] + Math.sin(a)]; keys.push(p); }
  const d = PRESETS.random.make();
  return withFittedView({
    ...d, title: `Walk of ${n}`, keyframes: keys, tangents: keys.map(() => [1, 0] as Point), samplesPerSegment: 16,
    profile: { ...d.profile, kind: 'keyframeTiming', times: evenTimes(n) },
  });
}

const STARTS: [string, () => Doc][] = [
  ...PRESET_NAMES.map((name): [string, () => Doc] => [name, () => withFittedView(PRESETS[name].make())]),
  ['a Bézier chain', () => withFittedView({ ...PRESETS.lecture.make(), curve: { ...PRESETS.lecture.make().curve, type: 'bezier' } })],
  ['2,000 keyframes, keyframe timing', () => walk(LIMITS.keyframes, 7)],
];

// Numbers as the UI and the fuzzer send them: ordinary, at the limits, past them, and not numbers at all.
const num = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
  { weight: 2, arbitrary: fc.double({ min: -0.2, max: 1.2, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, 1, -1, 1e6, -1e6, 4e6, -4e6, 4.1e6, 1e300, -1e300, 5e-324, Infinity, -Infinity, NaN) },
  { weight: 1, arbitrary: fc.double({ min: -5e6, max: 5e6, noNaN: true }) },
);
const point = fc.tuple(num, num) as fc.Arbitrary<Point>;
// Indices near the start and near the end of a 2,000-keyframe document, and out of range.
const index = fc.oneof(fc.integer({ min: -2, max: 8 }), fc.integer({ min: 1990, max: 2003 }), fc.constant(0.5));
const text = fc.oneof(num.map(String), fc.constantFrom('', ' ', 'abc', '1e9', '-0', '0x10', '2.5', '4096', '1e-400'));
const unit = fc.constantFrom(-1, 0, 1) as fc.Arbitrary<-1 | 0 | 1>;
const FIELDS: NumberField[] = ['samplesPerSegment', 'duration', 'lookup', 'lensEps', 'speed', 'maxLateral', 'maxAccel'];

const viewAction: fc.Arbitrary<ViewAction> = fc.oneof(
  fc.record({ type: fc.constant('zoom' as const), factor: fc.oneof(fc.constantFrom(0.8, 1.25, 0.5, 2, 1e-9, 1e9, 0, -1), num), cx: num, cy: num }),
  fc.record({ type: fc.constant('zoom' as const), factor: fc.constantFrom(0.8, 1.25) }),
  fc.record({ type: fc.constant('pan' as const), dx: num, dy: num }),
  fc.record({ type: fc.constant('view' as const), value: fc.record({ xmin: num, xmax: num, ymin: num, ymax: num }) }),
  fc.constant({ type: 'fit' as const }),
);

const profileOf = (p: Doc['profile']) => fc.record({
  t1: num, t2: num, speed: num, maxLateral: num, maxAccel: num, kind: fc.constantFrom(...PROFILE_KINDS),
}).map((r) => ({ ...p, ...r }));

const edit: fc.Arbitrary<Edit> = fc.oneof(
  fc.record({ type: fc.constant('moveKeyframe' as const), index, point }),
  fc.record({ type: fc.constant('keyframeField' as const), index, axis: fc.constantFrom(0 as const, 1 as const), text }),
  fc.record({ type: fc.constant('nudgeKeyframe' as const), index, dx: unit, dy: unit, grid: fc.constantFrom(0.01, 0.1, 1e-300) }),
  fc.record({ type: fc.constant('addKeyframe' as const), point, after: index }),
  fc.record({ type: fc.constant('splitBezier' as const), segment: index, t: num, point }),
  fc.record({ type: fc.constant('deleteKeyframe' as const), index }),
  fc.record({ type: fc.constant('setTangent' as const), index, vector: point }),
  fc.record({ type: fc.constant('curveType' as const), value: fc.constantFrom(...CURVE_TYPES) }),
  fc.record({ type: fc.constant('ends' as const), value: fc.constantFrom(...ENDS) }),
  fc.record({ type: fc.constant('closed' as const), value: fc.boolean() }),
  fc.record({ type: fc.constant('samplesPerSegment' as const), value: fc.oneof(num, fc.integer({ min: 1, max: 5000 })) }),
  fc.record({ type: fc.constant('segmentEnds' as const), value: fc.boolean() }),
  fc.record({ type: fc.constant('method' as const), value: fc.constantFrom(...METHODS) }),
  fc.record({ type: fc.constant('profileKind' as const), value: fc.constantFrom(...PROFILE_KINDS) }),
  fc.record({ type: fc.constant('ease' as const), t1: num, t2: num }),
  fc.record({ type: fc.constant('profileHandle' as const), index, point }),
  fc.record({ type: fc.constant('addProfileHandle' as const), point }),
  fc.record({ type: fc.constant('deleteProfileHandle' as const), index }),
  // Keyframe times as the profile handles' arrow keys and drags send them: near the old time, and anywhere.
  fc.record({ type: fc.constant('keyframeTime' as const), index, time: fc.oneof(num, fc.double({ min: 0.99, max: 1.01, noNaN: true })) }),
  fc.record({ type: fc.constant('duration' as const), value: num }),
  fc.record({ type: fc.constant('loop' as const), value: fc.boolean() }),
  fc.record({ type: fc.constant('lookup' as const), value: fc.option(num) }),
  fc.record({ type: fc.constant('field' as const), field: fc.constantFrom(...FIELDS), text }),
  fc.constant('profile' as const).chain(() => profileOf(PRESETS.lecture.make().profile)).map((profile) => ({ type: 'profile' as const, profile })),
  fc.record({ type: fc.constant('preset' as const), name: fc.constantFrom(...PRESET_NAMES) }),
  fc.constantFrom(...STARTS.slice(0, 6)).map(([, make]) => ({ type: 'load' as const, doc: make() })),
);

/** A keyframe-timing nudge as the profile handle's ArrowLeft sends it: one step before the time it has. */
const nudgeTime = (state: AppState, i: number, dir: -1 | 1): Action => {
  const ts = state.doc.profile.times;
  return { type: 'keyframeTime', index: i, time: (ts[i] ?? 0) + dir * 1e-3 };
};

type Step = Action | ((s: AppState) => Action);
const action: fc.Arbitrary<Step> = fc.oneof(
  { weight: 12, arbitrary: edit },
  { weight: 4, arbitrary: viewAction },
  { weight: 3, arbitrary: fc.constantFrom({ type: 'undo' as const }, { type: 'redo' as const }) },
  { weight: 2, arbitrary: fc.record({ type: fc.constant('dragBegin' as const), target: fc.constantFrom('key 1', 'pan', 'profile 1') }) },
  { weight: 4, arbitrary: fc.oneof(edit, viewAction).map((e) => ({ type: 'dragMove' as const, edit: e })) },
  { weight: 2, arbitrary: fc.constantFrom({ type: 'dragCommit' as const }, { type: 'dragCancel' as const }) },
  { weight: 2, arbitrary: fc.tuple(index, fc.constantFrom(-1 as const, 1 as const)).map(([i, dir]) => (s: AppState) => nudgeTime(s, Math.abs(Math.round(i)) % Math.max(1, s.doc.profile.times.length), dir)) },
  {
    weight: 2,
    arbitrary: fc.oneof(
      fc.integer({ min: 1, max: STEPS.length }).map((step) => ({ type: 'openStep' as const, step, doc: STEPS[step - 1]!.doc() })),
      fc.constant({ type: 'closeLesson' as const }),
      fc.record({ type: fc.constant('lessonRows' as const), rows: num }),
    ),
  },
  {
    weight: 2,
    arbitrary: fc.oneof(
      fc.record({ type: fc.constant('tick' as const), dt: num }),
      fc.record({ type: fc.constant('seek' as const), time: num }),
      fc.constantFrom({ type: 'play' as const }, { type: 'pause' as const }, { type: 'togglePlay' as const }, { type: 'restart' as const }),
      fc.record({ type: fc.constant('select' as const), index: fc.option(index) }),
      fc.record({ type: fc.constant('pick' as const), s: num }),
      fc.constantFrom(...STARTS.slice(0, 3)).map(([, make]) => ({ type: 'otherTabSaved' as const, doc: make() })),
      fc.constant({ type: 'takeOtherTab' as const }),
      fc.record({ type: fc.constant('presenter' as const), on: fc.boolean() }),
    ),
  },
);

/** A document without its view: Undo and Redo bring content back and keep the view the user is looking at. */
const content = ({ view: _, ...rest }: Doc) => rest;

function check(state: AppState, label: string): void {
  const v = validateDocument(state.doc);
  expect(v.ok ? null : v.error, `${label}: the document rules`).toBe(null);
  if (v.ok) expect(v.note, `${label}: no repair needed`).toBe(null);
  // Compared as JSON, the document's own form: −0 and 0 are one number there.
  const back = parseDocument(serialize(state.doc));
  expect(back.ok && serialize(back.doc), `${label}: serialize → parse`).toBe(serialize(state.doc));
}

/** Undo n times, then redo n times: the same document's content (n capped by what history holds). */
function roundTrip(state: AppState, n: number, label: string): void {
  if (state.gesture) return;
  let s = state;
  for (let i = 0; i < n; i++) s = reduce(s, { type: 'undo' });
  for (let i = 0; i < n; i++) s = reduce(s, { type: 'redo' });
  expect(content(s.doc), `${label}: undo ${n} then redo ${n}`).toEqual(content(state.doc));
}

describe('the reducer never makes a document the app would refuse to reopen', () => {
  // At least 10,000 actions in all (counted, and checked by the last test): sequences of 1 to 80 actions,
  // 12 of them from the 2,000-keyframe document, the rest spread over the cheap starts.
  let actions = 0;
  for (const [name, make] of STARTS) {
    const big = name.startsWith('2,000');
    it(`from ${name}: validation, serialize → parse and undo/redo after every action`, { timeout: 120_000 }, () => {
      const start = make();
      fc.assert(fc.property(fc.array(action, { minLength: 1, maxLength: 80, size: 'max' }), fc.nat(8), (steps, n) => {
        let s = initialState(start);
        steps.forEach((step, i) => {
          const a = typeof step === 'function' ? step(s) : step;
          // Every well-typed action passes the shape check (an index of 0.5 is a number but not an index: refused).
          const wrong = actionError(a);
          if (wrong !== null && !/ is 0\.5, not an integer/.test(wrong)) expect(wrong).toBe(null);
          s = reduce(s, a);
          actions++;
          const label = `action ${i} (${a.type})`;
          check(s, label);
          if (s.lesson) check({ ...s, doc: s.lesson.saved.doc }, `${label}, the user's own document during the lesson`);
          if (!big || i % 10 === 9) roundTrip(s, Math.min(n, s.past.length), label);
        });
        roundTrip(s, s.past.length, 'at the end');
      }), { numRuns: big ? 12 : 50 });
    });
  }
  it('ran at least 10,000 actions', () => {
    expect(actions).toBeGreaterThanOrEqual(10_000);
  });
});

describe('the two repros of the defect', () => {
  it('a far zoom out, then zooming in about the canvas corner, keeps the view within the rules', () => {
    let s = initialState(withFittedView(PRESETS.lectureExact.make()));
    s = reduce(s, { type: 'keyframeField', index: 1, axis: 1, text: '0.5' });
    for (let i = 0; i < 75; i++) s = reduce(s, { type: 'zoom', factor: 1.25 });
    // The wheel zooms about the pointer, here the bottom-left corner of a 900 × 500 canvas, beyond the range.
    for (let i = 0; i < 40; i++) {
      const v = s.doc.view, w = v.xmax - v.xmin, h = v.ymax - v.ymin, scale = Math.min(852 / w, 452 / h);
      const cx = v.xmin + w / 2 - 450 / scale, cy = v.ymin + h / 2 - 250 / scale;
      s = reduce(s, { type: 'zoom', factor: Math.exp(-0.2), cx, cy });
      check(s, `wheel notch ${i + 1}`);
    }
    expect(s.doc.keyframes[1]).toEqual([3, 0.5]);
  });

  it('nudging the last keyframe times of 2,000 keyframes keeps every time within 0 to 1 and in order', () => {
    let s = initialState(walk(LIMITS.keyframes, 3));
    for (const i of [1997, 1998, 1998, 1, 1]) s = reduce(s, nudgeTime(s, i, i === 1 ? 1 : -1));
    for (const i of [1998, 1998]) s = reduce(s, nudgeTime(s, i, 1));
    const ts = s.doc.profile.times;
    check(s, 'after the nudges');
    expect(ts.every((t, i) => i === 0 || t > ts[i - 1]!)).toBe(true);
    expect(ts.at(-1)).toBe(1);
    expect(ts[1998]).toBeLessThan(1);
  });
});

describe('the check itself', () => {
  it('a document outside the rules made by the reducer throws in tests, naming the action and the rule', () => {
    // Another tab's document is taken as it is (it was read through the rules, and the action's shape check
    // refuses one that is not); one put in the state past both shows the check.
    const bad: Doc = { ...withFittedView(PRESETS.lecture.make()), duration: 1e9 };
    const start = initialState(withFittedView(PRESETS.lecture.make()));
    expect(reduce(start, { type: 'otherTabSaved', doc: bad }).session.persistence.otherTab).toBe(null);
    const s = { ...start, session: { ...start.session, persistence: { ...start.session.persistence, otherTab: bad } } };
    expect(() => reduce(s, { type: 'takeOtherTab' })).toThrow(/takeOtherTab.*The duration must be from 0.5 to 600/);
  });
});
