// The README's promise at every public boundary (issue 11, defects 5 and 6): a wrong kind of value is a
// TypeError, a wrong value a RangeError, each naming the function and the argument; a custom Curve that
// returns a non-finite value is a named error that names the segment and t, never NaN lengths.
import { describe, expect, it } from 'vitest';
import {
  arcLengthPath, bezier, buildSampleTable, catmullRom, graph, hermite, locate, paramAt, pointAtLerp, pointAtSpline,
  polyline, rebuildSegments, sampleTableFromRows, segmentWise, segmentWiseParam, tableRow, type Curve, type MutablePoint,
} from 'arcpace';

const keys = [[0, 0], [1, 1], [2, 0], [3, 1]];
const families: [string, Curve][] = [
  ['catmullRom', catmullRom(keys)],
  ['hermite', hermite(keys, keys.map(() => [1, 0]))],
  ['bezier', bezier(keys)],
  ['polyline', polyline(keys)],
  ['graph', graph(Math.cos, 0, 3, 3)],
];

describe('curve.point and curve.derivative take t as a number (defect 5)', () => {
  const wrong: [string, unknown][] = [['"abc"', 'abc'], ['null', null], ['undefined', undefined], ['{}', {}], ['true', true], ['"0.5"', '0.5']];
  for (const [name, curve] of families) {
    it(`${name}: every wrong kind of t is a TypeError naming t`, () => {
      for (const [, t] of wrong) {
        expect(() => curve.point(0, t as number), String(t)).toThrow(TypeError);
        expect(() => curve.point(0, t as number), String(t)).toThrow(/point: t must be a number/);
        expect(() => curve.derivative(0, t as number), String(t)).toThrow(TypeError);
        expect(() => curve.derivative(0, t as number), String(t)).toThrow(/derivative: t must be a number/);
      }
      // A number is still clamped, NaN is still a RangeError, and a wrong kind of segment is a TypeError.
      expect(curve.point(0, -1)).toEqual(curve.point(0, 0));
      expect(() => curve.point(0, NaN)).toThrow(RangeError);
      expect(() => curve.point('0' as never, 0.5)).toThrow(TypeError);
      expect(() => curve.point(9, 0.5)).toThrow(RangeError);
    });
  }
});

/** A hand-written curve, a straight line per segment, that returns NaN (or Infinity) on part of one segment. */
function broken(bad: number, from: number, to: number, value = NaN): Curve {
  const inside = (segment: number, t: number) => segment === 1 && t > from && t < to;
  return {
    dimension: 2,
    segmentCount: 3,
    closed: false,
    point<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      o[0] = segment + t;
      o[1] = inside(segment, t) ? value : bad * 0;
      return o;
    },
    derivative<O extends MutablePoint = number[]>(segment: number, t: number, out?: O): O {
      const o = (out ?? [0, 0]) as O;
      o[0] = 1;
      o[1] = inside(segment, t) ? value : 0;
      return o;
    },
    segmentsAffectedBy: (i: number) => [Math.max(0, i - 1), Math.min(2, i)],
  };
}

describe('a custom Curve that returns a non-finite value is a named error (defect 5)', () => {
  it('at build time, by every method, naming the segment and t', () => {
    for (const value of [NaN, Infinity]) {
      for (const method of ['lerp', 'spline', 'exact'] as const) {
        const build = () => arcLengthPath(broken(0, 0.2, 0.8, value), { method, samplesPerSegment: 4 });
        expect(build, `${method} ${value}`).toThrow(RangeError);
        expect(build, `${method} ${value}`).toThrow(/arcLengthPath: curve\.(point|derivative)\(1, 0\.\d+\) returned .*(NaN|Infinity)/);
      }
      expect(() => buildSampleTable(broken(0, 0.2, 0.8, value))).toThrow(/buildSampleTable: curve\.point\(1, 0\.\d+\) returned/);
    }
  });
  it('at query time, where the build did not sample it, instead of a NaN point', () => {
    // Only t in (0.505, 0.51) of segment 1 is bad: between the samples of a 2-per-segment table, and
    // between the quadrature nodes the exact build evaluates (0.5021 and 0.5127 on the row [0.5, 1]).
    const curve = broken(0, 0.505, 0.51);
    for (const method of ['spline', 'exact'] as const) {
      const path = arcLengthPath(curve, { method, samplesPerSegment: 2 });
      let failed: unknown = null;
      for (let i = 0; i <= 3000 && !failed; i++) {
        try {
          const p = path.pointAt(i / 3000);
          expect(p.every(Number.isFinite), `${method} at ${i / 3000}`).toBe(true);
        } catch (e) {
          failed = e;
        }
      }
      expect(failed, method).toBeInstanceOf(RangeError);
      expect(String(failed), method).toMatch(/^RangeError: pointAt: curve\.(point|derivative)\(1, 0\.50\d*\) returned \[1(\.50\d*)?, NaN\]/);
    }
  });
});

describe('tables and curves given to the lookups are checked (defect 6)', () => {
  const curve = catmullRom(keys);
  const table = buildSampleTable(curve);
  const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
    ['locate(null)', () => locate(null as never, 0.5), TypeError, /locate: table must be a SampleTable/],
    ['locate({})', () => locate({} as never, 0.5), TypeError, /locate: table must be a SampleTable/],
    ['tableRow({})', () => tableRow({} as never, 0), TypeError, /tableRow: table must be a SampleTable/],
    ['tableRow(null)', () => tableRow(null as never, 0), TypeError, /tableRow: table must be a SampleTable/],
    ['tableRow row "1"', () => tableRow(table, '1' as never), TypeError, /tableRow: row must be an integer/],
    ['rebuildSegments(null)', () => rebuildSegments(null as never, curve, 0, 0), TypeError, /rebuildSegments: table must be a SampleTable/],
    ['rebuildSegments first "0"', () => rebuildSegments(table, curve, '0' as never, 0), TypeError, /rebuildSegments: first must be an integer/],
    ['pointAtLerp(undefined)', () => pointAtLerp(undefined as never, 0.5), TypeError, /pointAtLerp: table must be a SampleTable/],
    ['paramAt(5)', () => paramAt(5 as never, 0.5), TypeError, /paramAt: table must be a SampleTable/],
    ['pointAtSpline(curve, null)', () => pointAtSpline(curve, null as never, 0.5), TypeError, /pointAtSpline: table must be a SampleTable/],
    ['pointAtSpline(null, table)', () => pointAtSpline(null as never, table, 0.5), TypeError, /pointAtSpline: curve must be a Curve/],
    ['pointAtSpline({point}, table)', () => pointAtSpline({ point: () => [0, 0] } as never, table, 0.5), TypeError, /pointAtSpline: curve must be a Curve/],
    ['segmentWise({})', () => segmentWise({} as never, 0.5), TypeError, /segmentWise: curve must be a Curve/],
    ['segmentWiseParam(null)', () => segmentWiseParam(null as never, 0.5), TypeError, /segmentWiseParam: curve must be a Curve/],
    ["sAt('0', 0)", () => arcLengthPath(curve).sAt('0' as never, 0), TypeError, /sAt: segment must be an integer/],
    ['sAt(0, "0.5")', () => arcLengthPath(curve).sAt(0, '0.5' as never), TypeError, /sAt: t must be a number/],
    ['sAt(7, 0)', () => arcLengthPath(curve).sAt(7, 0), RangeError, /sAt: segment must be an integer from 0 to 2, got 7/],
    ["segmentsAffectedBy('1')", () => curve.segmentsAffectedBy('1' as never), TypeError, /catmullRom.segmentsAffectedBy: index must be an integer/],
    ['segmentsAffectedBy(1.5)', () => curve.segmentsAffectedBy(1.5), RangeError, /index must be an integer from 0 to 3, got 1.5/],
    ['a made-up table', () => locate({ ...table }, 0.5), TypeError, /locate: table must be a SampleTable/],
  ];
  it.each(cases)('%s', (_name, call, type, message) => {
    expect(call).toThrow(type);
    expect(call).toThrow(message);
  });
  it('the right kind still works, for tables of every origin', () => {
    const given = sampleTableFromRows([{ segment: 0, t: 0, arcLength: 0, sample: [0, 0] }, { segment: 0, t: 1, arcLength: 1, sample: [1, 0] }]);
    expect(pointAtLerp(given, 0.25)).toEqual([0.25, 0]);
    const path = arcLengthPath(curve, { method: 'spline' });
    expect(locate(path.table, 0.5)).toEqual(locate(table, 0.5));
    expect(tableRow(rebuildSegments(table, curve, 0, 1), 3)).toEqual(tableRow(table, 3));
  });
});

describe('an out of the wrong kind or length is an error, not a dropped coordinate (defect 6)', () => {
  const curve = catmullRom(keys);
  const table = buildSampleTable(curve);
  const writers: [string, (out: MutablePoint) => unknown][] = [
    ['curve.point', (out) => curve.point(1, 0.5, out)],
    ['curve.derivative', (out) => curve.derivative(1, 0.5, out)],
    ['pointAtLerp', (out) => pointAtLerp(table, 0.5, out)],
    ['pointAtSpline', (out) => pointAtSpline(curve, table, 0.5, out)],
    ['segmentWise', (out) => segmentWise(curve, 0.5, out)],
    ...(['lerp', 'spline', 'exact'] as const).flatMap((method): [string, (out: MutablePoint) => unknown][] => {
      const path = arcLengthPath(curve, { method });
      return [[`${method} pointAt`, (out) => path.pointAt(0.5, out)], [`${method} tangentAt`, (out) => path.tangentAt(0.5, out)]];
    }),
  ];
  it.each(writers)('%s', (name, write) => {
    for (const short of [new Float64Array(1), [0], new Float32Array(0)]) {
      expect(() => write(short as MutablePoint)).toThrow(RangeError);
      expect(() => write(short as MutablePoint)).toThrow(/out must have at least 2 entries/);
    }
    for (const wrong of ['ab', 5, {}]) {
      expect(() => write(wrong as never)).toThrow(TypeError);
      expect(() => write(wrong as never)).toThrow(/out must be an array/);
    }
    // Long enough: written in place and returned; a longer out keeps its extra entries.
    const out = new Float64Array(3).fill(7);
    expect(write(out)).toBe(out);
    expect(out[2]).toBe(7);
    expect(Array.from(out.subarray(0, 2)).every(Number.isFinite)).toBe(true);
    expect(name).toBeTruthy();
  });
});
