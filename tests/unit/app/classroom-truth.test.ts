// What the classroom says is true for the curve and profile on screen (issue 18's first two items): the sine
// ease's sentence about its acceleration, computed from the profile, and a profile that goes back, whose
// Watson walks backwards at the speed its slope says, said as such, with a warning that names the whole way
// back.
import { describe, expect, it } from 'vitest';
import { checkProfile, customProfile, parabolicEase, sineEase } from 'arcpace';
import { createDerive } from '../../../src/app/derive/derive.js';
import { controlledBackward, controlledSpeed, plannedSpeed } from '../../../src/app/derive/speed.js';
import { viewModel } from '../../../src/app/derive/viewModel.js';
import { sineSentence } from '../../../src/app/lesson/steps.js';
import { withFittedView } from '../../../src/app/model/curve.js';
import { PRESETS } from '../../../src/app/model/presets.js';
import { initialState } from '../../../src/app/model/session.js';

describe('the sine ease\'s sentence', () => {
  it('says the acceleration jumps at the ends (it did say they start and end smoothly), with the profile\'s numbers', () => {
    const text = sineSentence(0.3, 0.7);
    expect(text).not.toMatch(/starts and ends smoothly/);
    // v = vMax·sin(πt / 2t1): at t = 0 its slope is vMax·π / (2·t1), not 0.
    const sine = sineEase(0.3, 0.7), vMax = sine.velocity(0.5);
    const a0 = (vMax * Math.PI) / (2 * 0.3);
    expect(a0).toBeGreaterThan(1);
    expect(text).toContain(`jumps from 0 to ${a0.toFixed(2)} at the start`);
    expect(text).toContain(`from −${a0.toFixed(2)} to 0 at the end`);
    // The parabolic ease with the same t1 and t2 accelerates at vMax / t1, less than the sine's start.
    const flat = parabolicEase(0.3, 0.7).velocity(0.5) / 0.3;
    expect(text).toContain(`steady ${flat.toFixed(2)}`);
    expect(flat).toBeLessThan(a0);
    expect(text).toMatch(/smoothly where the ramps meet the cruise \(at t1 and t2\)/);
  });

  it('says what happens without ramps or without a cruise', () => {
    expect(sineSentence(0, 1)).toMatch(/it is the uniform profile/);
    expect(sineSentence(0.5, 0.5)).toMatch(/where the two ramps meet \(there is no cruise\)/);
    expect(sineSentence(0, 0.6)).toMatch(/infinite at the start/);
  });
});

describe('a profile that goes back', () => {
  const handles: [number, number][] = [[0, 0], [0.4, 0.6], [0.6, 0.3], [1, 1]];

  it('walks Watson backwards at the speed the profile plans, and says he goes backward', () => {
    const base = withFittedView(PRESETS.lectureExact.make());
    const doc = { ...base, profile: { ...base.profile, kind: 'custom' as const, handles } };
    const d = createDerive()(doc);
    const time = 2.8; // of 6 s: τ ≈ 0.467, between the handles at 0.4 and 0.6, where s falls
    expect(controlledBackward(d, time)).toBe(true);
    expect(plannedSpeed(d, time)).toBeLessThan(0);
    // The true speed is the planned one's size (exact method: |dP/ds| = L), where it read 0.
    expect(controlledSpeed(d, time)).toBeCloseTo(Math.abs(plannedSpeed(d, time)), 9);
    const vm = viewModel({ ...initialState(doc), session: { ...initialState(doc).session, time } }, d, null, { curve: { width: 800, height: 500 }, profile: { width: 400, height: 200 } });
    expect(vm.readouts.spd.backward).toBe(true);
    expect(vm.readouts.spd.speed).toBe(vm.readouts.spd.planned);
    expect(Number(vm.readouts.spd.speed)).toBeGreaterThan(0.5);
    expect(controlledBackward(d, 1)).toBe(false);
  });

  it('the warning names the whole way back, from 0.6 to 0.3, not one step of it', () => {
    const check = checkProfile(customProfile(handles));
    expect(check.monotonic).toBe(false);
    expect(check.problems[0]).toMatch(/goes back from 0\.6 to 0\.3 between time 0\.4 and 0\.6/);
  });
});

describe('a point picked on the curve', () => {
  it('its note goes with Undo, which takes the lookup back, and comes back with Redo (issue 18, item 10)', async () => {
    const { reduce } = await import('../../../src/app/update/reduce.js');
    const doc = withFittedView(PRESETS.lectureExact.make());
    const d = createDerive();
    const sizes = { curve: { width: 800, height: 500 }, profile: { width: 400, height: 200 } };
    const picked = reduce(initialState(doc), { type: 'pick', s: 0.6564 });
    expect(viewModel(picked, d(picked.doc), null, sizes).lookup.picked).toMatch(/s = 0\.6564/);
    const undone = reduce(picked, { type: 'undo' });
    expect(undone.doc.lookup).toBe(doc.lookup);
    expect(viewModel(undone, d(undone.doc), null, sizes).lookup.picked).toBe(null);
    const redone = reduce(undone, { type: 'redo' });
    expect(viewModel(redone, d(redone.doc), null, sizes).lookup.picked).toMatch(/s = 0\.6564/);
  });
});
