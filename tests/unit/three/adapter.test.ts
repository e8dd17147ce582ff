// arcpace/three (issue 19): ArcpaceCurve as a THREE.Curve (its getPointAt and getLength the path's exact ones,
// getUtoTmapping the identity, frames rotation-minimizing), in a TubeGeometry and on a camera rail built by three
// itself; and fromThree, whose curve is three's CatmullRomCurve3 to about 1e-14.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, Curve, PerspectiveCamera, TubeGeometry, Vector3 } from 'three';
import { arcLengthPath, catmullRom, frames } from 'arcpace';
import { ArcpaceCurve, fromThree } from 'arcpace/three';

const keys: [number, number, number][] = [[0, 0, 0], [4, 1, 0], [8, 0, 2], [12, 2, 2], [14, 6, 1]];

describe('ArcpaceCurve', () => {
  it('is a three.js curve whose points at u are the path\'s at s = u, its length the exact one', () => {
    const path = arcLengthPath(catmullRom(keys));
    const rail = new ArcpaceCurve(path);
    expect(rail).toBeInstanceOf(Curve);
    expect(rail.getLength()).toBe(path.length);
    for (const u of [0, 0.1, 0.37, 0.5, 0.99, 1]) {
      const p = path.pointAt(u);
      expect(rail.getPointAt(u).toArray()).toEqual(p);
      expect(rail.getPoint(u).toArray()).toEqual(p);
      expect(rail.getTangentAt(u).toArray()).toEqual(path.tangentAt(u));
      expect(rail.getUtoTmapping(u)).toBe(u);
    }
    expect(rail.getUtoTmapping(0, path.length / 4)).toBeCloseTo(0.25, 15);
    // three's own spacing helpers ride on these: equal arc length between spaced points.
    const pts = rail.getSpacedPoints(20);
    pts.forEach((p, i) => expect(p.toArray()).toEqual(path.pointAt(i / 20)));
    const lengths = rail.getLengths(10);
    expect(lengths).toHaveLength(11);
    expect(lengths[10]).toBe(path.length);
    // A curve is accepted too (its exact path is made), and a 2-D one lies at z = 0.
    const flat = new ArcpaceCurve(catmullRom([[0, 0], [1, 2], [3, 1]]));
    expect(flat.getPointAt(0.5).z).toBe(0);
    expect(flat.clone().getLength()).toBe(flat.getLength());
    expect(() => new ArcpaceCurve(null as never)).toThrow(/^ArcpaceCurve: give an arcpace path/);
  });

  it('builds a TubeGeometry whose rings sit on the path at equal arc length, with rotation-minimizing frames', () => {
    const path = arcLengthPath(catmullRom(keys));
    const rail = new ArcpaceCurve(path);
    const segments = 64, radial = 8, radius = 0.25;
    const tube = new TubeGeometry(rail, segments, radius, radial, false);
    const pos = tube.attributes.position!;
    expect(pos.count).toBe((segments + 1) * (radial + 1));
    const f = frames(path, segments + 1);
    for (let i = 0; i <= segments; i++) {
      // Every vertex of ring i is `radius` from the path's point at s = i / segments, in the plane of its frame.
      const c = new Vector3().fromArray(path.pointAt(i / segments));
      const t = new Vector3().fromArray(f[i]!.tangent);
      for (let j = 0; j <= radial; j++) {
        const v = new Vector3().fromBufferAttribute(pos, i * (radial + 1) + j);
        // (the geometry's positions are float32: 1e-6 of coordinates up to 14)
        expect(Math.abs(v.distanceTo(c) - radius)).toBeLessThan(1e-5);
        expect(Math.abs(v.clone().sub(c).dot(t))).toBeLessThan(1e-5);
      }
    }
    // The frames never spin round the tangent: neighbouring normals stay close (no Frenet flip).
    const fr = rail.computeFrenetFrames(segments, false);
    for (let i = 1; i <= segments; i++) expect(fr.normals[i]!.dot(fr.normals[i - 1]!)).toBeGreaterThan(0.9);
    for (let i = 0; i <= segments; i++) expect(Math.abs(fr.binormals[i]!.length() - 1)).toBeLessThan(1e-9);
  });

  it('drives a camera rail: constant speed along the path, looking ahead along the tangent', () => {
    const rail = new ArcpaceCurve(catmullRom(keys));
    const camera = new PerspectiveCamera();
    const steps = 100, positions: Vector3[] = [];
    for (let i = 0; i <= steps; i++) {
      const u = i / steps;
      rail.getPointAt(u, camera.position);
      camera.lookAt(camera.position.clone().add(rail.getTangentAt(u)));
      camera.updateMatrixWorld();
      // The camera looks along -z of its own frame: that is the tangent.
      const forward = new Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
      expect(forward.dot(rail.getTangentAt(u))).toBeGreaterThan(1 - 1e-9);
      positions.push(camera.position.clone());
    }
    const chords = positions.slice(1).map((p, i) => p.distanceTo(positions[i]!));
    expect(Math.max(...chords) - Math.min(...chords)).toBeLessThan(1e-3 * rail.getLength() / steps);
  });
});

describe('fromThree', () => {
  const vec = fc.tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }));
  /** The largest distance between three's getPoint(t) and the arcpace curve at the same t, over 41 t. */
  const gap = (three: CatmullRomCurve3, n: number, curve: ReturnType<typeof fromThree>) => {
    let worst = 0;
    for (let i = 0; i <= 40; i++) {
      const t = i / 40, at = Math.min(n - 1, Math.floor(t * n)), local = t * n - at;
      const a = three.getPoint(t).toArray(), b = curve.point(at, local);
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
    }
    return worst;
  };
  it('gives three\'s CatmullRomCurve3 (centripetal, chordal, catmullrom at tension 0.5; open and closed) to rounding', () => {
    for (const type of ['centripetal', 'chordal', 'catmullrom'] as const) {
      const three = new CatmullRomCurve3(keys.map(([x, y, z]) => new Vector3(x, y, z)), false, type, 0.5);
      // Coordinates up to 14: 1e-13 of them (the issue measured 1.7e-14 on its path).
      expect(gap(three, keys.length - 1, fromThree(three)), type).toBeLessThanOrEqual(14e-13);
    }
    fc.assert(fc.property(fc.array(vec, { minLength: 3, maxLength: 8 }), fc.constantFrom('centripetal' as const, 'chordal' as const, 'catmullrom' as const), fc.boolean(), (pts, type, closed) => {
      // three swaps in other knot intervals where neighbours are closer than its safety check allows (an
      // interval under 1e-4: 1e-8 apart for centripetal, 1e-4 for chordal); arcpace keeps the true ones.
      const near = pts.some((p, i) => i > 0 && Math.hypot(p[0] - pts[i - 1]![0], p[1] - pts[i - 1]![1], p[2] - pts[i - 1]![2]) < 1e-3);
      fc.pre(!near && (!closed || Math.hypot(pts[0]![0] - pts[pts.length - 1]![0], pts[0]![1] - pts[pts.length - 1]![1], pts[0]![2] - pts[pts.length - 1]![2]) >= 1e-3));
      const three = new CatmullRomCurve3(pts.map(([x, y, z]) => new Vector3(x, y, z)), closed, type, 0.5);
      const curve = fromThree(three);
      expect(curve.segmentCount).toBe(closed ? pts.length : pts.length - 1);
      // Random points can sit nearly on top of each other, where both sums lose digits: 1e-9 of the size.
      expect(gap(three, curve.segmentCount, curve)).toBeLessThanOrEqual(1e-9 * 10);
    }), { numRuns: 200 });
  });

  it('takes a list of Vector3 with three\'s defaults, and refuses what has no equivalent', () => {
    const pts = [new Vector3(0, 0, 0), new Vector3(1, 2, 0), new Vector3(3, 1, 1)];
    const a = fromThree(pts), b = catmullRom([[0, 0, 0], [1, 2, 0], [3, 1, 1]], { alpha: 0.5, ends: 'reflect' });
    expect(Array.from(a.coefficients)).toEqual(Array.from(b.coefficients));
    expect(() => fromThree(new CatmullRomCurve3(pts, false, 'catmullrom', 0.3))).toThrow(/^fromThree: a catmullrom curve of tension 0.3 has no arcpace equivalent/);
    expect(() => fromThree([{ x: 1 }] as never)).toThrow(/^fromThree: points\[0\] must be a three.js Vector3/);
  });
});

describe('Vector3 given to the core', () => {
  it('is refused with a message that names it and the two ways in', () => {
    expect(() => catmullRom([new Vector3(0, 0, 0), new Vector3(1, 1, 0)] as never)).toThrow(/^catmullRom: points\[0\] is an object with x and y \(a three.js Vector3\?\); points are arrays: pass v.toArray\(\), or use fromThree from 'arcpace\/three'/);
  });
});
