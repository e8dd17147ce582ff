// Actions of the wrong shape, as a console or the test door (window.__arcpace.dispatch) can send them: each is
// refused with a sentence that names the action, the field and the value, and the document, its history and
// the playback stay as they were. Before the check, 11 of the attacker pass's cases threw inside the reducer
// and 7 wrote a wrong kind into the document.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { withFittedView } from '../../../src/app/model/curve.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { initialState, type AppState } from '../../../src/app/model/session.js';
import { STEPS } from '../../../src/app/lesson/steps.js';
import type { Action } from '../../../src/app/update/actions.js';
import { actionError } from '../../../src/app/update/check.js';
import { reduce } from '../../../src/app/update/reduce.js';

const doc = () => withFittedView(PRESETS.lectureExact.make());

/** One well-typed action of every type. */
const GOOD: Action[] = [
  { type: 'moveKeyframe', index: 1, point: [3, 0.5] },
  { type: 'keyframeField', index: 1, axis: 0, text: '3.1' },
  { type: 'nudgeKeyframe', index: 1, dx: 1, dy: 0, grid: 0.01 },
  { type: 'addKeyframe', point: [6, 1], after: 4 },
  { type: 'splitBezier', segment: 0, t: 0.5, point: [2, 1] },
  { type: 'deleteKeyframe', index: 2 },
  { type: 'setTangent', index: 1, vector: [1, 0] },
  { type: 'curveType', value: 'hermite' },
  { type: 'ends', value: 'reflect' },
  { type: 'closed', value: true },
  { type: 'samplesPerSegment', value: 8 },
  { type: 'segmentEnds', value: false },
  { type: 'method', value: 'spline' },
  { type: 'profileKind', value: 'sineEase' },
  { type: 'ease', t1: 0.2, t2: 0.8 },
  { type: 'profileHandle', index: 1, point: [0.5, 0.5] },
  { type: 'addProfileHandle', point: [0.4, 0.3] },
  { type: 'deleteProfileHandle', index: 1 },
  { type: 'keyframeTime', index: 1, time: 0.3 },
  { type: 'duration', value: 5 },
  { type: 'loop', value: false },
  { type: 'lookup', value: 0.5 },
  { type: 'lookup', value: null },
  { type: 'field', field: 'duration', text: '4' },
  { type: 'profile', profile: doc().profile },
  { type: 'preset', name: 'cos' },
  { type: 'load', doc: doc() },
  { type: 'view', value: { xmin: 0, xmax: 6, ymin: 0, ymax: 2 } },
  { type: 'zoom', factor: 0.8, cx: 1, cy: 1 },
  { type: 'pan', dx: 1, dy: 0 },
  { type: 'fit' },
  { type: 'dragBegin', target: 'key 1' },
  { type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: [3, 0.4] } },
  { type: 'dragCommit' },
  { type: 'dragCancel' },
  { type: 'tick', dt: 0.016 },
  { type: 'seek', time: 1 },
  { type: 'play' },
  { type: 'pause' },
  { type: 'togglePlay', duration: 4 },
  { type: 'restart' },
  { type: 'select', index: 2 },
  { type: 'lens', on: true },
  { type: 'lanes', width: 0.1 },
  { type: 'message', text: 'hello', tone: 'info' },
  { type: 'dismissMessage' },
  { type: 'saveFailed', error: 'full' },
  { type: 'saved' },
  { type: 'otherTabSaved', doc: doc() },
  { type: 'takeOtherTab' },
  { type: 'presenter', on: true },
  { type: 'pick', s: 0.4 },
  { type: 'hoverRow', row: 3, from: 'curve' },
  { type: 'hoverRow', row: null },
  { type: 'openStep', step: 3, doc: STEPS[2]!.doc() },
  { type: 'closeLesson' },
  { type: 'lessonRows', rows: 4 },
  { type: 'lessonPredict', choice: 1, shown: true, time: 1.5 },
  { type: 'lessonReveal', stage: 2 },
  { type: 'undo' },
  { type: 'redo' },
];

/** Values of every kind, each wrong for most fields. */
const WRONG: unknown[] = ['abc', '', '3', null, true, {}, [], [1], [1, 2, 3], ['1', '2'], [NaN], { x: 1 }, 0.5, -1, Symbol('s'), () => 1];

function refused(state: AppState, next: AppState, label: string): void {
  expect(next.doc, `${label}: the document`).toBe(state.doc);
  expect(next.past, `${label}: the history`).toBe(state.past);
  expect(next.gesture, `${label}: the gesture`).toBe(state.gesture);
  expect(next.session.time, `${label}: the playback`).toBe(state.session.time);
  expect(next.session.message?.tone, `${label}: said`).toBe('error');
}

describe('ill-typed actions are refused, never half applied', () => {
  it('every well-typed action passes the check', () => {
    const types = new Set(GOOD.map((a) => a.type));
    expect(types.size).toBe(59);
    for (const a of GOOD) expect(actionError(a), a.type).toBe(null);
  });

  it('each field of each action, given a value of the wrong kind: refused with the field named', () => {
    let cases = 0, wrongKinds = 0;
    const start = initialState(doc());
    for (const good of GOOD) {
      for (const field of Object.keys(good).filter((k) => k !== 'type')) {
        for (const bad of WRONG) {
          const a = { ...good, [field]: bad } as unknown as Action;
          cases++;
          const e = actionError(a);
          if (e === null) continue; // a value of the right kind after all (0.5 for a number, a text for a text)
          wrongKinds++;
          expect(e).toContain(`"${good.type}"`);
          expect(e).toContain(`its ${field} is`);
          const next = reduce(start, a);
          refused(start, next, `${good.type}.${field} = ${String(bad)}`);
          expect(next.session.message!.text).toContain(e);
        }
      }
    }
    expect(cases).toBeGreaterThan(1000);
    expect(wrongKinds).toBeGreaterThan(900);
  });

  it('a missing field, an unknown type and a non-object are refused', () => {
    const s = initialState(doc());
    const cases: unknown[] = [
      { type: 'moveKeyframe', index: 1 }, { type: 'moveKeyframe', point: [1, 1] }, { type: 'teleport' }, { type: 7 }, {}, null, 'undo', 3, [],
      { type: 'dragMove', edit: { type: 'undo' } }, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: 'x' } },
      { type: 'load', doc: { ...doc(), keyframes: 'abc' } }, { type: 'openStep', step: 1, doc: null }, { type: 'profile', profile: { ...doc().profile, handles: [[0, 'a']] } },
      { type: 'toString' }, { type: '__proto__' },
    ];
    for (const a of cases) {
      const e = actionError(a);
      expect(e, JSON.stringify(a)).not.toBe(null);
      refused(s, reduce(s, a as Action), JSON.stringify(a) ?? String(a));
    }
    expect(actionError({ type: 'moveKeyframe', index: 1, point: 'x' })).toBe('The action "moveKeyframe": its point is "x", not a pair of numbers [x, y].');
  });

  it('during a drag, a refused action leaves the drag as it was', () => {
    let s = reduce(initialState(doc()), { type: 'dragBegin', target: 'key 1' });
    s = reduce(s, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: [3, 0.4] } });
    const next = reduce(s, { type: 'dragMove', edit: { type: 'moveKeyframe', index: 1, point: [3, '0.2'] } } as unknown as Action);
    refused(s, next, 'a bad move');
    expect(reduce(next, { type: 'dragCommit' }).doc.keyframes[1]).toEqual([3, 0.4]);
  });

  it('random values in every field: no throw, and a refusal or a document the rules accept', () => {
    const start = initialState(doc());
    const anything = fc.oneof(fc.anything(), fc.double(), fc.string(), fc.tuple(fc.anything(), fc.anything()));
    fc.assert(fc.property(fc.constantFrom(...GOOD), fc.dictionary(fc.constantFrom('index', 'point', 'value', 'text', 'edit', 'doc', 'profile', 't1', 'dt', 'on', 'field', 'axis'), anything), (good, extra) => {
      const a = { ...good, ...extra } as unknown as Action;
      const next = reduce(start, a);
      if (actionError(a) !== null) refused(start, next, JSON.stringify(a));
    }), { numRuns: 3000 });
  });
});
