// The path's own index against the lecture's table: what a path answers is what the table methods answer on
// a table of the same settings (spline and lerp to 1e-14 of the length), `path.table` is that table, a drag
// gives the path a full rebuild would (to the last bit) while the old path stays as it was, and nothing a
// caller writes into a returned table or segmentStarts reaches the path.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcLengthPath, bezier, buildSampleTable, catmullRom, hermite, keyframeTiming, locate, pointAtLerp, pointAtSpline,
  polyline, rebuildSegments, sampleTableFromRows, updateArcLengthPath, type ArcLengthPath, type Curve, type SampleTable,
} from 'arcpace';
import { randomKeyframes } from '../../reference.js';
// Internal: the index itself, to build it with a narrow root (several branch levels) on a curve of test size.
import { buildIndex, HIT, lerpAt, segmentStartsOf, sOf, tableOf, tAt, updateIndex, type PathIndex } from '../../../src/core/arclength/pathIndex.js';

const METHODS = ['lerp', 'spline', 'exact'] as const;
const grid = (count: number) => Array.from({ length: count + 1 }, (_, i) => i / count);

function columns(t: SampleTable) {
  return { segment: Array.from(t.segment), t: Array.from(t.t), arcLength: Array.from(t.arcLength), normalized: Array.from(t.normalized), samples: Array.from(t.samples), buckets: Array.from(t.buckets) };
}

/** The first column entry where two tables differ (bit for bit), or null: quicker than a deep equal of 50 000 rows. */
function firstDifference(a: SampleTable, b: SampleTable): string | null {
  for (const key of ['rows', 'dimension', 'segmentCount', 'samplesPerSegment', 'segmentEnds', 'lengths'] as const) {
    if (a[key] !== b[key]) return `${key}: ${a[key]} vs ${b[key]}`;
  }
  for (const key of ['segment', 't', 'arcLength', 'normalized', 'samples', 'buckets'] as const) {
    const x = a[key], y = b[key];
    if (x.length !== y.length) return `${key}.length: ${x.length} vs ${y.length}`;
    for (let i = 0; i < x.length; i++) if (!Object.is(x[i], y[i])) return `${key}[${i}]: ${x[i]} vs ${y[i]}`;
  }
  return null;
}

/** Every observable answer of a path, at a fixed set of s. */
function snapshot(path: ArcLengthPath) {
  const s = grid(300);
  return {
    length: path.length,
    points: s.map((x) => path.pointAt(x)),
    params: s.map((x) => path.paramAt(x)),
    tangents: s.map((x) => path.tangentAt(x)),
    sAt: s.map((x) => path.sAt(Math.min(path.curve.segmentCount - 1, Math.floor(x * path.curve.segmentCount)), x)),
    starts: Array.from(path.segmentStarts),
    table: columns(path.table),
  };
}

const curves: [string, Curve][] = [
  ['lecture', catmullRom([[1, 1], [3, 0.85], [4, 1.25], [4.6, 1.175], [5.6, 1.3]])],
  ['coincident keyframes', catmullRom([[0, 0], [1, 1], [1, 1], [1, 1], [3, 0], [3, 0]])],
  ['3000 random keyframes (a root of many leaves)', catmullRom(randomKeyframes(3000, 11))],
  ['closed 3-D', catmullRom([[0, 0, 0], [1, 0, 1], [1, 1, 2], [0, 1, 1]], { closed: true, alpha: 0.5 })],
  ['standing still', polyline([[2, 3], [2, 3], [2, 3]])],
];

describe('a path answers what the lecture\'s table methods answer', () => {
  it.each(curves)('%s: path.table is buildSampleTable with segment ends, column for column', { timeout: 60_000 }, (_name, curve) => {
    for (const method of METHODS) {
      for (const n of [1, 4, 16]) {
        const path = arcLengthPath(curve, { method, samplesPerSegment: n });
        const table = buildSampleTable(curve, { samplesPerSegment: n, lengths: method === 'exact' ? 'exact' : 'chords' });
        expect(firstDifference(path.table, table), `${method} ${n}`).toBe(null);
        expect(path.table.totalLength, `${method} ${n}`).toBeCloseTo(table.totalLength, 9);
        expect(path.samplesPerSegment).toBe(n);
      }
    }
  });
  it.each(curves)('%s: spline and lerp points equal pointAtSpline and pointAtLerp on that table, to 1e-14 of the length', (_name, curve) => {
    for (const method of ['lerp', 'spline'] as const) {
      const path = arcLengthPath(curve, { method, samplesPerSegment: 8 });
      const table = buildSampleTable(curve, { samplesPerSegment: 8 });
      const scale = Math.max(path.length, 1e-300);
      for (const s of [...grid(997), 1 + 2 ** -52, -1, 0.5 - 2 ** -54]) {
        const want = method === 'lerp' ? pointAtLerp(table, s) : pointAtSpline(curve, table, s);
        const got = path.pointAt(s);
        const d = Math.hypot(...got.map((v, k) => v - want[k]!));
        expect(d / scale, `${method} s = ${s}`).toBeLessThanOrEqual(1e-14);
      }
    }
  });
  it('segmentStarts are sAt at each keyframe, and pointAt there is the keyframe', () => {
    const curve = catmullRom(randomKeyframes(500, 5));
    for (const method of METHODS) {
      const path = arcLengthPath(curve, { method });
      const starts = path.segmentStarts;
      expect(starts.length).toBe(curve.segmentCount + 1);
      expect(starts[0]).toBe(0);
      expect(starts[curve.segmentCount]).toBe(1);
      for (let k = 0; k < curve.segmentCount; k++) {
        expect(starts[k]).toBe(path.sAt(k, 0));
        const at = path.pointAt(starts[k]!), key = curve.point(k, 0);
        expect(Math.hypot(at[0]! - key[0]!, at[1]! - key[1]!) / path.length).toBeLessThan(1e-14);
      }
    }
  });
});

describe('the exact method inverts its own arc length on degenerate curves', () => {
  it('1-D curves, near-cusps and coincident keyframes (fast-check): |sAt(paramAt(s)) − s| ≤ 1e-12', () => {
    // Coordinates from a few values, so that keyframes coincide, line up and turn back on themselves.
    const value = fc.constantFrom(0, 0, 1, -1, 1e-7, -3e-9, 0.5);
    const point = fc.tuple(value, value);
    fc.assert(fc.property(fc.array(point, { minLength: 2, maxLength: 7 }), fc.integer({ min: 1, max: 5 }), fc.boolean(), (points, n, closed) => {
      const path = arcLengthPath(catmullRom(points.map(([x, y]) => [x, y]), { closed }), { samplesPerSegment: n });
      fc.pre(path.length > 0);
      for (const s of grid(200)) {
        const p = path.paramAt(s);
        expect(Math.abs(path.sAt(p.segment, p.t) - s), `s = ${s}`).toBeLessThan(1e-12);
      }
    }), { numRuns: 300 });
  });
});

describe('returned tables and segmentStarts cannot be changed from outside', () => {
  it('writing into path.table changes neither the path nor the next path.table', () => {
    for (const method of METHODS) {
      const path = arcLengthPath(catmullRom(randomKeyframes(20, 3)), { method, samplesPerSegment: 4 });
      const before = snapshot(path);
      const table = path.table;
      // Make the lookup of s = 0.3 land elsewhere: the row above it now reads just past 0.3.
      const { index } = locate(table, 0.3);
      table.normalized[index + 1] = 0.3 + 1e-9;
      table.normalized.fill(0.5, 0, index);
      table.arcLength.fill(0);
      table.samples.fill(7);
      table.buckets.fill(0);
      expect(snapshot(path), method).toEqual(before);
    }
  });
  it('writing into path.segmentStarts changes neither the next read nor keyframe timing', () => {
    const path = arcLengthPath(catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]));
    const starts = Array.from(path.segmentStarts);
    const timing = keyframeTiming(path, [0, 0.3, 0.6, 1]).distance(0.3);
    path.segmentStarts[1] = 0.99;
    path.segmentStarts.fill(0);
    expect(Array.from(path.segmentStarts)).toEqual(starts);
    expect(keyframeTiming(path, [0, 0.3, 0.6, 1]).distance(0.3)).toBe(timing);
    expect(path.segmentStarts).not.toBe(path.segmentStarts);
  });
  it('tables are frozen: no field can be replaced', () => {
    const curve = catmullRom([[0, 0], [1, 2], [3, 1]]);
    const tables = [
      buildSampleTable(curve), buildSampleTable(curve, { segmentEnds: false, lengths: 'exact' }), arcLengthPath(curve).table,
      rebuildSegments(buildSampleTable(curve), curve, 0, 0),
      sampleTableFromRows([{ segment: 0, t: 0, arcLength: 0, sample: [0] }, { segment: 0, t: 1, arcLength: 1, sample: [1] }]),
    ];
    for (const table of tables) {
      expect(Object.isFrozen(table)).toBe(true);
      expect(() => { (table as { rows: number }).rows = 99; }).toThrow(TypeError);
      expect(() => { (table as { normalized: Float64Array }).normalized = new Float64Array(3); }).toThrow(TypeError);
    }
    const path = arcLengthPath(curve);
    expect(() => { (path as { length: number }).length = 1; }).toThrow(TypeError);
  });
});

describe('a keyframe drag', () => {
  /** Keyframes with keyframe k moved by (dx, dy). */
  const moved = (keys: number[][], k: number, dx: number, dy: number) => keys.map((p, i) => (i === k ? [p[0]! + dx, p[1]! + dy] : p));

  it("rebuildSegments gives the table a fresh build gives, bit for bit, and so does it on a path's table", () => {
    const keys = randomKeyframes(60, 0x7ab1e);
    for (const closed of [false, true]) {
      const make = (k: number[][]) => catmullRom(k as [number, number][], { closed });
      let curve = make(keys);
      const tables = [
        ...[false, true].flatMap((segmentEnds) => (['chords', 'exact'] as const).map((lengths) => buildSampleTable(curve, { samplesPerSegment: 5, segmentEnds, lengths }))),
        arcLengthPath(curve, { method: 'exact', samplesPerSegment: 5 }).table,
      ];
      let k: number[][] = keys;
      // Three moves in a row (the middle, the first keyframe: on a closed curve its range wraps, the last).
      for (const at of [30, 0, keys.length - 1]) {
        k = moved(k, at, 0.37, -0.21);
        const next = make(k);
        const [first, last] = next.segmentsAffectedBy(at);
        for (let i = 0; i < tables.length; i++) tables[i] = rebuildSegments(tables[i]!, next, first, last);
        curve = next;
      }
      for (const t of tables) {
        const fresh = buildSampleTable(curve, { samplesPerSegment: 5, segmentEnds: t.segmentEnds, lengths: t.lengths as 'chords' | 'exact' });
        expect(firstDifference(t, fresh), `closed ${closed}, ${t.lengths}, segment ends ${t.segmentEnds}`).toBe(null);
      }
    }
  });

  // Heavy (15 curves of 400 keyframes, each snapshot 300 queries and a table): a longer timeout on a busy machine.
  it('gives exactly the path a full rebuild gives, and leaves the old path as it was', { timeout: 60_000 }, () => {
    const builders: [string, (k: number[][]) => Curve][] = [
      ['catmullRom', (k) => catmullRom(k)],
      ['closed centripetal', (k) => catmullRom(k, { alpha: 0.5, closed: true })],
      ['polyline', (k) => polyline(k)],
      ['hermite', (k) => hermite(k, k.map(() => [10, 5]))],
      ['bezier', (k) => bezier(k.slice(0, 400))],
    ];
    const keys: number[][] = randomKeyframes(401, 9);
    for (const [name, build] of builders) {
      for (const method of METHODS) {
        const old = arcLengthPath(build(keys), { method });
        const before = snapshot(old);
        let path = old;
        // Drag keyframe 200 through a few positions, then keyframe 0 and 399 (a closed curve wraps).
        let current = keys;
        for (const [k, dx, dy] of [[200, 31, -12], [200, 40, 3], [0, -5, 9], [399, 2, 2], [200, -1, 0]] as const) {
          current = moved(current, k, dx, dy);
          const curve = build(current);
          const [first, last] = curve.segmentsAffectedBy(k);
          path = updateArcLengthPath(path, curve, first, last);
          const fresh = arcLengthPath(curve, { method });
          expect(path.length, `${name} ${method} key ${k}`).toBe(fresh.length);
          for (const s of [0, 0.1234, 0.5, 0.5001, 0.77, 1]) expect(path.pointAt(s), `${name} ${method} s ${s}`).toEqual(fresh.pointAt(s));
        }
        expect(snapshot(path)).toEqual(snapshot(arcLengthPath(build(current), { method })));
        expect(snapshot(old), `${name} ${method}: the old path`).toEqual(before);
      }
    }
  });

  it('random drags on random curves agree with full rebuilds (fast-check)', { timeout: 60_000 }, () => {
    const point = fc.tuple(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true }));
    fc.assert(fc.property(
      fc.array(point, { minLength: 2, maxLength: 120 }), fc.array(fc.tuple(fc.nat(), point), { minLength: 1, maxLength: 6 }),
      fc.constantFrom(...METHODS), fc.boolean(), fc.integer({ min: 1, max: 5 }),
      (points, drags, method, closed, n) => {
        let keys = points.map(([x, y]) => [x, y]);
        let path = arcLengthPath(catmullRom(keys, { closed }), { method, samplesPerSegment: n });
        for (const [i, [x, y]] of drags) {
          const k = i % keys.length;
          keys = keys.map((p, j) => (j === k ? [x, y] : p));
          const curve = catmullRom(keys, { closed });
          path = updateArcLengthPath(path, curve, ...curve.segmentsAffectedBy(k));
        }
        const fresh = arcLengthPath(catmullRom(keys, { closed }), { method, samplesPerSegment: n });
        expect(path.length).toBe(fresh.length);
        for (const s of grid(50)) expect(path.pointAt(s)).toEqual(fresh.pointAt(s));
        expect(Array.from(path.segmentStarts)).toEqual(Array.from(fresh.segmentStarts));
      },
    ), { numRuns: 80 });
  });

  it('refuses a curve of another shape, a wrong range, or something that is not a path', () => {
    const path = arcLengthPath(catmullRom([[0, 0], [1, 1], [2, 0]]));
    expect(() => updateArcLengthPath(path, catmullRom([[0, 0], [1, 1], [2, 0], [3, 3]]), 0, 1)).toThrow(/updateArcLengthPath: the curve has 3 segments of dimension 2, the path 2 of dimension 2/);
    expect(() => updateArcLengthPath(path, catmullRom([[0, 0], [1, 1], [2, 0]]), 0, 2)).toThrow(/last must be an integer from 0 to 1, got 2/);
    expect(() => updateArcLengthPath(path, catmullRom([[0, 0], [1, 1], [2, 0]]), '0' as never, 1)).toThrow(TypeError);
    expect(() => updateArcLengthPath({ ...path }, catmullRom([[0, 0], [1, 1], [2, 0]]), 0, 1)).toThrow(/path must be an ArcLengthPath/);
  });
});

describe('an index with several branch levels', () => {
  // The default root takes up to 2048 children, so a curve of test size has one branch level; a root of at
  // most 3 children makes the same curve's index 2 or 3 levels deep (branches of 32), with every level's
  // bucket index and prefix sums in use.
  const WIDE = undefined, NARROW = 3;
  const answers = (ix: PathIndex) => {
    const out: number[] = [];
    const o = new Array<number>(ix.dim).fill(0);
    for (const s of [...grid(3001), 1e-300, 1 - 2 ** -53, 0.5 - 2 ** -54]) {
      out.push(tAt(ix, s), HIT.segment);
      if (ix.method === 'lerp') { lerpAt(ix, s, o); out.push(...o); }
    }
    for (let k = 0; k < ix.count; k += 37) out.push(sOf(ix, k, 0), sOf(ix, k, 0.3), sOf(ix, k, 1));
    out.push(...segmentStartsOf(ix), ix.total);
    return out;
  };
  /** The points at the same s, by tAt on the curve (and by lerpAt for 'lerp'). */
  const points = (ix: PathIndex) => {
    const out: number[] = [];
    const o = new Array<number>(ix.dim).fill(0);
    for (const s of grid(3001)) {
      const t = tAt(ix, s);
      ix.curve.point(HIT.segment, t, o);
      out.push(...o);
      if (ix.method === 'lerp') { lerpAt(ix, s, o); out.push(...o); }
    }
    return out;
  };
  const curves: [string, (keys: number[][]) => Curve][] = [
    ['open', (k) => catmullRom(k)],
    ['closed centripetal', (k) => catmullRom(k, { closed: true, alpha: 0.5 })],
  ];
  it.each(curves)('%s: answers as the one-level index does (to 1e-13 of the length), and a drag gives the rebuilt index (bit for bit)', { timeout: 60_000 }, (_name, build) => {
    let keys: number[][] = randomKeyframes(3000, 11);
    // Coincident keyframes: segments of no length inside a leaf and across leaf boundaries.
    for (const k of [100, 101, 102, 255, 256, 257]) keys[k] = keys[99]!;
    for (const method of METHODS) {
      for (const n of [3, 16]) {
        let curve = build(keys);
        const wide = buildIndex('test', curve, method, n, WIDE);
        let ix = buildIndex('test', curve, method, n, NARROW);
        expect(wide.depth, `${method} ${n}`).toBe(1);
        expect(ix.depth, `${method} ${n}`).toBeGreaterThanOrEqual(2);
        // Its sums are grouped otherwise (leaves, then branches of them), so its answers are the same to rounding.
        const near = (x: number[], y: number[], what: string) => {
          expect(x.length, what).toBe(y.length);
          let worst = 0;
          for (let i = 0; i < x.length; i++) worst = Math.max(worst, Math.abs(x[i]! - y[i]!));
          expect(worst / wide.total, what).toBeLessThan(1e-13);
        };
        near(points(ix), points(wide), `${method} ${n}: points`);
        near(Array.from(segmentStartsOf(ix)), Array.from(segmentStartsOf(wide)), `${method} ${n}: segment starts`);
        near(Array.from(tableOf(ix).arcLength), Array.from(tableOf(wide).arcLength), `${method} ${n}: table`);
        const old = ix, before = answers(old);
        // Drags in the middle, at the start and at the end (which wraps round the closed curve).
        for (const [k, dx, dy] of [[1500, 31, -12], [0, -5, 9], [2999, 2, 2], [1024, -40, 7]] as const) {
          keys = keys.map((p, i) => (i === k ? [p[0]! + dx, p[1]! + dy] : p));
          curve = build(keys);
          const [first, last] = curve.segmentsAffectedBy(k);
          ix = updateIndex('test', ix, curve, first, last);
          const fresh = buildIndex('test', curve, method, n, NARROW);
          expect(ix.total, `${method} ${n} key ${k}`).toBe(fresh.total);
          expect(answers(ix), `${method} ${n} key ${k}`).toEqual(answers(fresh));
        }
        expect(answers(old), `${method} ${n}: the old index`).toEqual(before);
      }
    }
  });
});
