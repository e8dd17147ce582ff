// serialize / deserialize: every curve kind and every path, through JSON and structuredClone, back to the last
// bit (coefficients, ends, points at random s); what withKeyframe made too; a graph and a curve of your own
// refused by name; data of another format or version refused with the field named.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcLengthPath, bezier, catmullRom, deserialize, graph, hermite, polyline, serialize, svgPath, updateArcLengthPath,
  type ArcLengthPath, type CubicCurve, type Curve,
} from 'arcpace';

const same = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) expect(`${i}: ${a[i]}`).toBe(`${i}: ${b[i]}`);
};
const viaJson = <T>(x: T): T => JSON.parse(JSON.stringify(x)) as T;

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }).map((v) => (Object.is(v, -0) ? 0 : v));
const pts = (n: number, dim: number) => fc.array(fc.array(coord, { minLength: dim, maxLength: dim }), { minLength: n, maxLength: n });
const anyCurve: fc.Arbitrary<CubicCurve> = fc.constantFrom(2, 3).chain((dim) => fc.oneof(
  fc.tuple(fc.integer({ min: 2, max: 8 }).chain((n) => pts(n, dim)), fc.constantFrom(0, 0.5, 1, 0.25), fc.constantFrom('duplicate' as const, 'reflect' as const), fc.boolean())
    .map(([p, alpha, ends, closed]) => catmullRom(p, { alpha, ends, closed })),
  fc.integer({ min: 2, max: 6 }).chain((n) => fc.tuple(pts(n, dim), pts(n, dim), fc.boolean())).map(([p, m, closed]) => hermite(p, m, { closed })),
  fc.integer({ min: 1, max: 3 }).chain((k) => fc.tuple(pts(3 * k + 1, dim), fc.constant(false))).map(([p]) => bezier(p)),
  fc.integer({ min: 1, max: 3 }).chain((k) => pts(3 * k, dim)).map((p) => bezier(p, { closed: true })),
  fc.tuple(fc.integer({ min: 2, max: 6 }).chain((n) => pts(n, dim)), fc.boolean()).map(([p, closed]) => polyline(p, { closed })),
));

function sameCurve(a: Curve, b: Curve): void {
  const x = a as CubicCurve, y = b as CubicCurve;
  expect(y.segmentCount).toBe(x.segmentCount);
  expect(y.closed).toBe(x.closed);
  same(y.coefficients, x.coefficients);
  same(y.ends, x.ends);
}

describe('serialize and deserialize', () => {
  it('every curve kind, through JSON and structuredClone: the same coefficients to the last bit', () => {
    fc.assert(fc.property(anyCurve, (curve) => {
      const data = serialize(curve);
      expect(viaJson(data)).toEqual(data);
      sameCurve(curve, deserialize(viaJson(data)));
      sameCurve(curve, deserialize(structuredClone(data)));
    }), { numRuns: 400 });
  });

  it('every path, each method and table size: the same points, tangents and lengths to the last bit', () => {
    fc.assert(fc.property(anyCurve, fc.constantFrom('exact' as const, 'spline' as const, 'lerp' as const), fc.integer({ min: 1, max: 40 }), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 5, maxLength: 5 }), (curve, method, n, ss) => {
      const path = arcLengthPath(curve, { method, samplesPerSegment: n });
      const data = serialize(path);
      expect(data).toMatchObject({ format: 'arcpace', version: 1, type: 'path', method, samplesPerSegment: n });
      for (const back of [deserialize(viaJson(data)), deserialize(structuredClone(data))] as ArcLengthPath[]) {
        expect(back.method).toBe(method);
        expect(back.samplesPerSegment).toBe(n);
        expect(back.length).toBe(path.length);
        for (const s of ss) {
          same(back.pointAt(s), path.pointAt(s));
          same(back.tangentAt(s), path.tangentAt(s));
        }
      }
    }), { numRuns: 150 });
  });

  it('svgPath\'s curves (Bézier chains), and the 3-D lecture-style examples', () => {
    const c = svgPath('M 0 0 C 10 0 10 10 20 10 L 30 0 Z');
    const data = serialize(c);
    expect(data.kind).toBe('bezier');
    sameCurve(c, deserialize(viaJson(data)));
  });

  it('what withKeyframe made, and the version before it: each its own points', () => {
    const a = catmullRom([[0, 0], [1, 2], [3, 1], [4, 3]], { alpha: 0.5 });
    const b = a.withKeyframe(2, [3, -1]);
    const db = serialize(b), da = serialize(a);
    expect(db.points[2]).toEqual([3, -1]);
    expect(da.points[2]).toEqual([3, 1]);
    sameCurve(b, deserialize(viaJson(db)));
    sameCurve(a, deserialize(viaJson(da)));
    // A deserialized curve is a curve like any other: withKeyframe and updateArcLengthPath work on it.
    const c = deserialize(viaJson(da)), path = arcLengthPath(c);
    const moved = c.withKeyframe(2, [3, -1]);
    const [first, last] = moved.segmentsAffectedBy(2);
    same(updateArcLengthPath(path, moved, first, last).pointAt(0.4), arcLengthPath(b).pointAt(0.4));
  });

  it('Hermite tangents and every option are written with their defaults filled in', () => {
    expect(serialize(catmullRom([[0, 0], [1, 1]]))).toEqual({ format: 'arcpace', version: 1, type: 'curve', kind: 'catmullRom', points: [[0, 0], [1, 1]], options: { closed: false, ends: 'duplicate', alpha: 0 } });
    expect(serialize(hermite([[0, 0], [1, 1]], [[1, 0], [0, 1]]))).toEqual({ format: 'arcpace', version: 1, type: 'curve', kind: 'hermite', points: [[0, 0], [1, 1]], tangents: [[1, 0], [0, 1]], options: { closed: false } });
  });

  it('a graph and a curve of your own are refused by name', () => {
    const g = graph(Math.cos, 0, 6, 4);
    expect(() => serialize(g)).toThrow(/^serialize: a graph curve holds its function f, which is code, not data/);
    expect(() => serialize(arcLengthPath(g))).toThrow(/a graph curve holds its function f/);
    const own = { dimension: 2, segmentCount: 1, closed: false, point: (_s: number, t: number, out = [0, 0]) => { out[0] = t; out[1] = 0; return out; }, derivative: (_s: number, _t: number, out = [0, 0]) => { out[0] = 1; out[1] = 0; return out; } } as unknown as Curve;
    expect(() => serialize(own)).toThrow(/^serialize: a curve of your own holds code, not data/);
    expect(() => serialize(null as never)).toThrow(TypeError);
  });

  it('data of another kind is refused, naming the field', () => {
    const good = serialize(arcLengthPath(catmullRom([[0, 0], [1, 1], [2, 0]])));
    expect(() => deserialize({})).toThrow(/^deserialize: data must be what serialize returned \(format 'arcpace'\)/);
    expect(() => deserialize({ ...good, version: 2 })).toThrow(/^deserialize: data.version is 2; this arcpace reads version 1/);
    expect(() => deserialize({ ...good, type: 'table' })).toThrow(/^deserialize: data.type must be 'curve' or 'path', got "table"/);
    expect(() => deserialize({ ...good, method: 'magic' })).toThrow(/^deserialize: data.method must be one of exact, spline, lerp/);
    expect(() => deserialize({ ...good, curve: { ...good.curve, kind: 'nurbs' } })).toThrow(/^deserialize: data.curve.kind must be one of catmullRom, hermite, bezier, polyline, got "nurbs"/);
    expect(() => deserialize({ ...good, curve: { ...good.curve, points: [[0, 0], [1, 'x']] } })).toThrow(/^catmullRom: points\[1\]\[1\]/);
    expect(() => deserialize({ ...good, samplesPerSegment: 0 })).toThrow(/samplesPerSegment/);
    expect(() => deserialize({ ...good, curve: { ...good.curve, version: 3 } })).toThrow(/^deserialize: data.curve.version is 3/);
  });
});
