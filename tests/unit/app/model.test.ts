// The document's rules and its one gate (parse.ts): validation with sentences a teacher can act on, the
// limits (the row limit for every document, with the editor's own formula), view boxes too small to draw,
// old documents, and the share link's compact, compressed form.
import { describe, expect, it } from 'vitest';
import { buildSampleTable } from 'arcpace';
import { buildCurve, withFittedView } from '../../../src/app/model/curve.js';
import {
  LIMITS, bezierLayout, fitView, maxSamplesPerSegment, minViewSpan, panView, sanitizeView, timeCount, zoomView, type Doc,
} from '../../../src/app/model/doc.js';
import {
  compact, decodeFromUrl, encodeForUrl, expand, parseDocument, serialize, validateDocument,
} from '../../../src/app/model/parse.js';
import { PRESETS, PRESET_NAMES, editedPreset, presetOf } from '../../../src/app/model/presets.js';
import { cssAnimation, fileName } from '../../../src/app/derive/exports.js';
import { createDerive } from '../../../src/app/derive/derive.js';
import { gridLines } from '../../../src/app/derive/frame.js';
import { URL_DOC_LIMIT } from '../../../src/app/platform/address.js';

const lecture = (): Doc => withFittedView(PRESETS.lecture.make());
const parse = (doc: unknown) => parseDocument(JSON.stringify(doc));
const error = (doc: unknown) => {
  const p = parse(doc);
  if (p.ok) throw new Error('expected the document to be refused');
  return p.error;
};

describe('the document gate', () => {
  it('reads back every preset exactly', () => {
    for (const name of PRESET_NAMES) {
      const doc = withFittedView(PRESETS[name].make());
      const p = parseDocument(serialize(doc));
      expect(p.ok, name).toBe(true);
      if (p.ok) expect(p.doc).toEqual(doc);
    }
  });

  it('speaks to a teacher, not a developer', () => {
    expect(error({ version: 1 })).toBe('This file is not an arcpace document: it has no curve.');
    expect(error([1, 2])).toBe('This file is not an arcpace document: it holds a list of 2 items, not a document.');
    expect(error({ title: 'x' })).toBe('This file is not an arcpace document: it has no version number.');
    expect(error({ ...lecture(), version: 2 })).toMatch(/this app reads version 1/);
    expect(parseDocument('{ oops')).toMatchObject({ ok: false, error: expect.stringMatching(/^This file is not an arcpace document: it is not valid JSON/) });
    const bad = lecture() as unknown as { keyframes: unknown[] };
    bad.keyframes[3] = [4.6, 'abc'];
    expect(error(bad)).toBe('The y of keyframe p3 must be a number, but the document has the text "abc".');
    expect(error({ ...lecture(), curve: { ...lecture().curve, type: '<b>bold</b>' } })).toMatch(/^The curve type the text "<b>bold<\/b>" is not one arcpace knows/);
    expect(error({ ...lecture(), keyframes: 'abc' })).toBe('The keyframes must be a list of [x, y] points, but the document has the text "abc".');
  });

  it('checks the row limit for every document, with the formula the editor uses', () => {
    // 2,000 keyframes × 256 samples is 511,745 rows: refused (it used to load, and each drag frame took ~325 ms).
    const keys = Array.from({ length: 2000 }, (_, i) => [i, Math.sin(i)]);
    const big = { ...lecture(), keyframes: keys, tangents: keys.map(() => [0, 0]), samplesPerSegment: 256, profile: { ...lecture().profile, times: [] } };
    expect(error(big)).toMatch(/asks for 256 samples per segment with 2000 keyframes.*use at most 99/);
    expect(maxSamplesPerSegment(2000)).toBe(99);
    expect(parse({ ...big, samplesPerSegment: 99 }).ok).toBe(true);
    expect(error({ ...big, samplesPerSegment: 100 })).toMatch(/use at most 99/);
    // The formula keeps the path table within the limit for any keyframe count.
    for (const n of [2, 5, 201, 1000, 2000]) {
      const spp = maxSamplesPerSegment(n);
      expect(n * (spp + 1)).toBeLessThanOrEqual(LIMITS.rows);
      expect(spp === LIMITS.samplesPerSegment || n * (spp + 2) > LIMITS.rows).toBe(true);
    }
  });

  it('widens a view box too small to draw (it used to hang the page), and says so', () => {
    const tiny = { ...lecture(), view: { xmin: 1, xmax: 1.0000000000000002, ymin: 0, ymax: 1 } };
    const p = parse(tiny);
    expect(p.ok).toBe(true);
    if (!p.ok) return;
    expect(p.doc.view.xmax - p.doc.view.xmin).toBeGreaterThanOrEqual(minViewSpan(p.doc.view));
    expect(p.note).toMatch(/too small to draw/);
    // A view box that is fine is kept as it is, with no note.
    const fine = parse(lecture());
    expect(fine.ok && fine.note).toBe(null);
  });

  it('bounds every grid loop before it starts, whatever the span', () => {
    for (const [lo, hi] of [[1, 1 + 2 ** -52], [0, 1e-300], [1e6, 1e6 + 1e-9], [-1e300, 1e300], [0, 1]]) {
      const g = gridLines(lo!, hi!, 10);
      expect(g.values.length).toBeLessThanOrEqual(200);
      for (const v of g.values) expect(Number.isFinite(v)).toBe(true);
    }
    expect(gridLines(0, 1, 10).values).toEqual([0, 0.1, 0.2, 0.30000000000000004, 0.4, 0.5, 0.6000000000000001, 0.7000000000000001, 0.8, 0.9, 1]);
  });

  it('reads documents saved by the app before the profiles took the core\'s names', () => {
    const old = { ...lecture(), profile: { ...lecture().profile, kind: 'parabolic' } };
    const p = parse(old);
    expect(p.ok && p.doc.profile.kind).toBe('parabolicEase');
    for (const [was, is] of [['sine', 'sineEase'], ['keyframes', 'keyframeTiming']]) {
      const q = parse({ ...lecture(), profile: { ...lecture().profile, kind: was } });
      expect(q.ok && q.doc.profile.kind).toBe(is);
    }
  });

  it('never inserts a document\'s text as anything but text: a title is a string of limited length', () => {
    expect(error({ ...lecture(), title: 'x'.repeat(LIMITS.title + 1) })).toMatch(/at most 120 characters/);
    expect(validateDocument({ ...lecture(), title: '<img src=x onerror=alert(1)>' })).toMatchObject({ ok: true });
  });

  it('counts a title\'s characters as a person does (an emoji is one), and cuts a long one between characters (issue 24)', () => {
    const emoji = '\u{1F600}';
    expect(validateDocument({ ...lecture(), title: emoji.repeat(LIMITS.title) })).toMatchObject({ ok: true });
    expect(error({ ...lecture(), title: emoji.repeat(LIMITS.title + 1) })).toMatch(/at most 120 characters/);
    const repaired = validateDocument({ ...lecture(), title: 'a' + emoji.repeat(LIMITS.title) }, { repair: true });
    expect(repaired.ok).toBe(true);
    const title = repaired.ok ? repaired.doc.title : '';
    expect([...title].length).toBe(LIMITS.title);
    // No half of a surrogate pair is left at the cut.
    expect(title).toBe('a' + emoji.repeat(LIMITS.title - 1));
  });

  it('keeps a title from ending the CSS export\'s comment or the <style> it is pasted into (issue 24)', () => {
    const css = cssAnimation(createDerive()({ ...lecture(), title: 'a */ b </style><script>alert(1)</script>' }));
    const comment = css.slice(0, css.indexOf('*/') + 2);
    expect(comment).toContain('a * / b < /style>');
    expect(css).not.toMatch(/<\//);
    expect(css.indexOf('*/')).toBeGreaterThan(css.indexOf('b < /style>'));
  });
});

describe('share links', () => {
  it('round-trip every preset through the compact, compressed form', async () => {
    for (const name of PRESET_NAMES) {
      const doc = withFittedView(PRESETS[name].make());
      const encoded = await encodeForUrl(doc);
      expect(encoded.startsWith('z.')).toBe(true);
      const back = await decodeFromUrl(encoded);
      expect(back.ok && back.doc).toEqual(doc);
    }
  });

  it('leave out what can be derived: a preset\'s keyframes, default tangents and times', () => {
    const doc = withFittedView(PRESETS.random.make());
    const c = compact(doc);
    expect(c.keyframes).toEqual({ preset: 'random' });
    expect(c.tangents).toBeUndefined();
    expect((c.profile as Record<string, unknown>).times).toBeUndefined();
    expect(validateDocument(expand(c))).toMatchObject({ ok: true, doc });
    // Moved keyframes are carried in full.
    const moved = { ...doc, keyframes: doc.keyframes.map((k, i) => (i === 7 ? [k[0] + 0.123456789, k[1]] as [number, number] : k)) };
    expect(Array.isArray(compact(moved).keyframes)).toBe(true);
  });

  it('hold the 200-keyframe preset, edited, in an address (it used to be left out at 6,000 characters)', async () => {
    const doc = withFittedView(PRESETS.random.make());
    const dragged = { ...doc, keyframes: doc.keyframes.map((k, i) => (i % 2 ? [k[0] + 0.1234567891234, k[1] - 0.987654321] as [number, number] : k)) };
    const encoded = await encodeForUrl(dragged);
    expect(encoded.length).toBeLessThanOrEqual(URL_DOC_LIMIT);
    const back = await decodeFromUrl(encoded);
    expect(back.ok && back.doc.keyframes).toEqual(dragged.keyframes);
  });

  it('still open the old, uncompressed links', async () => {
    const doc = lecture();
    const old = btoa(JSON.stringify(doc)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
    const p = await decodeFromUrl(old);
    expect(p.ok && p.doc).toEqual(doc);
  });

  it('refuse a damaged link with a sentence, never an exception', async () => {
    for (const bad of ['z.!!!', 'z.AAAA', 'eyJ2ZXJz', '', 'z.']) {
      const p = await decodeFromUrl(bad);
      expect(p.ok).toBe(false);
      if (!p.ok) expect(p.error).toMatch(/link does not hold a readable document|not an arcpace document/);
    }
  });
});

describe('the document\'s rules', () => {
  it('a Bézier chain uses 3k + 1 (open) or 3k (closed) control points', () => {
    expect(bezierLayout(5, false)).toEqual({ used: 4, segments: 1, valid: true, minimum: 4 });
    expect(bezierLayout(7, false)).toEqual({ used: 7, segments: 2, valid: true, minimum: 4 });
    expect(bezierLayout(7, true)).toEqual({ used: 6, segments: 2, valid: true, minimum: 3 });
    expect(bezierLayout(3, false)).toMatchObject({ valid: false, segments: 0 });
    const built = buildCurve({ ...lecture(), curve: { ...lecture().curve, type: 'bezier' } });
    expect(built.used).toBe(4);
    expect(built.notice).toMatch(/using the first 4 of 5/);
  });

  it('keyframe timing needs one time per keyframe, and one more on a loop', () => {
    expect(timeCount(lecture())).toBe(5);
    expect(timeCount({ ...lecture(), curve: { ...lecture().curve, closed: true } })).toBe(6);
  });

  it('a fitted view frames the whole curve, which may overshoot its keyframes', () => {
    const doc = lecture();
    const table = buildSampleTable(buildCurve(doc).curve, { samplesPerSegment: 64 });
    for (let r = 0; r < table.rows; r++) {
      const x = table.samples[2 * r]!, y = table.samples[2 * r + 1]!;
      expect(x).toBeGreaterThan(doc.view.xmin);
      expect(x).toBeLessThan(doc.view.xmax);
      expect(y).toBeGreaterThan(doc.view.ymin);
      expect(y).toBeLessThan(doc.view.ymax);
    }
    // And tightly: the curve's extent fills at least 80 % of the view's width.
    expect(4.6 / (doc.view.xmax - doc.view.xmin)).toBeGreaterThan(0.8);
  });

  it('zoom, pan and sanitize keep a drawable view within the limits', () => {
    const v = fitView([[0, 0], [1, 1]]);
    const z = zoomView(v, 0.5, 0, 0);
    expect(z.xmax - z.xmin).toBeCloseTo((v.xmax - v.xmin) / 2, 12);
    expect(z.xmin).toBeCloseTo(v.xmin / 2, 12);
    let tiny = v;
    for (let i = 0; i < 200; i++) tiny = zoomView(tiny, 0.1);
    expect(tiny.xmax - tiny.xmin).toBeGreaterThanOrEqual(1e-6 * 0.999);
    let huge = v;
    for (let i = 0; i < 200; i++) huge = zoomView(huge, 10);
    expect(huge.xmax).toBeLessThanOrEqual(4 * LIMITS.coordinate);
    expect(panView(v, 1e12, 0).xmax).toBeLessThanOrEqual(4 * LIMITS.coordinate);
    // Widened to the least span and a hair more (1e-6 of it), so rounding cannot leave it short.
    expect(sanitizeView({ xmin: 3, xmax: 3, ymin: 0, ymax: 1 }).xmax - 3).toBeCloseTo(5e-7, 10);
    // A zoom about a point past the range (the pointer over the margin of a view at its edge) stays in it: this
    // collapsed the view onto the edge and then widened it past -4e6, which a reload refused.
    const edge = { xmin: -4e6, xmax: 4e6, ymin: -4e6, ymax: 4e6 };
    const z2 = zoomView(edge, 0.5, -4.3e6, -4.2e6);
    expect(z2).toEqual({ xmin: -4e6, xmax: 0, ymin: -4e6, ymax: 0 });
    // A box past an edge is moved back inside, keeping its size.
    expect(sanitizeView({ xmin: -4.1e6, xmax: -4.1e6 + 10, ymin: 0, ymax: 1 })).toEqual({ xmin: -4e6, xmax: -4e6 + 10, ymin: 0, ymax: 1 });
  });

  it('knows which preset a document still is, until its curve or table is edited', () => {
    expect(presetOf(lecture())).toBe('lecture');
    expect(editedPreset(lecture())).toBe(false);
    expect(presetOf({ ...lecture(), title: 'Mine' })).toBe(null);
    expect(editedPreset({ ...lecture(), title: 'Mine' })).toBe(false);
    // The view, the playback and the lookup are not the curve: the preset still shows.
    expect(presetOf({ ...lecture(), duration: 9, lookup: 0.2, view: { xmin: 0, xmax: 9, ymin: 0, ymax: 3 } })).toBe('lecture');
    expect(presetOf(PRESETS.lectureExact.make())).toBe('lectureExact');
    // A keyframe moved, or another method: no longer the preset, and the name says "edited".
    const moved = { ...lecture(), keyframes: lecture().keyframes.map((p, i) => (i === 2 ? [p[0]!, p[1]! + 0.1] : p)) as Doc['keyframes'] };
    expect(presetOf(moved)).toBe(null);
    expect(editedPreset(moved)).toBe(true);
    expect(fileName(moved, 'png')).toBe('arcpace-lecture-example-edited-catmullrom-method-2-spline-4-per-segment.png');
    expect(fileName(lecture(), 'png')).toBe('arcpace-lecture-example-catmullrom-method-2-spline-4-per-segment.png');
    // Another method (as "Slow in bends" chooses) leaves the Preset list, but is not an edit of the curve.
    expect(presetOf({ ...lecture(), method: 'exact' })).toBe(null);
    expect(editedPreset({ ...lecture(), method: 'exact' })).toBe(false);
  });
});

describe('documents from before the physical profiles', () => {
  it('read with the default speed and limits', () => {
    const doc = withFittedView(PRESETS.lecture.make());
    const { speed: _, maxLateral: __, maxAccel: ___, ...old } = doc.profile;
    const p = parse({ ...doc, profile: old });
    expect(p.ok && p.doc.profile).toMatchObject({ speed: 1.2, maxLateral: 0.5, maxAccel: 1 });
    expect(error({ ...doc, profile: { ...doc.profile, speed: -1 } })).toMatch(/^The speed \(units per second\) must be from 0.001/);
  });
});

describe('a link that unpacks to far more than a document', () => {
  it('is refused once it passes the limit, with a message that says so', async () => {
    // 20 MB of spaces deflate to about 20 kB.
    const big = new Uint8Array(20_000_000).fill(32);
    const packed = new Uint8Array(await new Response(new Blob([big]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer());
    expect(packed.length).toBeLessThan(100_000);
    const r = await decodeFromUrl(`z.${Buffer.from(packed).toString('base64url')}`);
    expect(r).toMatchObject({ ok: false, error: expect.stringMatching(/larger than arcpace opens \(over 2,000,000 characters once unpacked\)/) });
  });
});
