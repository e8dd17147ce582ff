// svgPath / svgPaths: SVG 2 path data grammar, each command against its definition, arcs within 1e-9.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthPath, svgPath, svgPaths, type Curve } from 'arcpace';

/** The chain's control points (b0, then b1 b2 b3 per segment), read back from the curve. */
function controls(curve: Curve): number[][] {
  // C(t) of a cubic Bézier segment: b1 = C(0) + C′(0)/3, b2 = C(1) − C′(1)/3.
  const out = [curve.point(0, 0)];
  for (let k = 0; k < curve.segmentCount; k++) {
    const p0 = curve.point(k, 0), p1 = curve.point(k, 1), d0 = curve.derivative(k, 0), d1 = curve.derivative(k, 1);
    out.push(p0.map((v, i) => v + d0[i]! / 3), p1.map((v, i) => v - d1[i]! / 3), p1);
  }
  return out;
}
const near = (a: number[][], b: number[][], tol = 1e-12) => {
  expect(a.length).toBe(b.length);
  a.forEach((p, i) => p.forEach((v, k) => expect(Math.abs(v - b[i]![k]!)).toBeLessThanOrEqual(tol * (1 + Math.abs(b[i]![k]!)))));
};

describe('svgPath: commands', () => {
  it('L, H, V: straight segments at constant speed', () => {
    const c = svgPath('M1 2 L4 6 H0 V-1');
    near(controls(c), [[1, 2], [2, 10 / 3], [3, 14 / 3], [4, 6], [8 / 3, 6], [4 / 3, 6], [0, 6], [0, 11 / 3], [0, 4 / 3], [0, -1]]);
    for (let k = 0; k < 3; k++) near([c.derivative(k, 0.2)], [c.derivative(k, 0.9)]);
  });

  it('C and S (S reflects the previous C’s second control point through the current point)', () => {
    near(controls(svgPath('M0 0 C1 2 3 2 4 0 S7 -2 8 0')), [[0, 0], [1, 2], [3, 2], [4, 0], [5, -2], [7, -2], [8, 0]]);
    // S after something that is not C or S: its first control point is the current point.
    near(controls(svgPath('M0 0 L3 0 S5 1 6 0')).slice(3), [[3, 0], [3, 0], [5, 1], [6, 0]]);
  });

  it('Q and T are elevated exactly: the same curve as the quadratic', () => {
    const c = svgPath('M0 0 Q2 4 4 0 T8 0');
    for (const t of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
      const q = (p0: number[], p1: number[], p2: number[]) => p0.map((v, i) => (1 - t) ** 2 * v + 2 * (1 - t) * t * p1[i]! + t * t * p2[i]!);
      near([c.point(0, t)], [q([0, 0], [2, 4], [4, 0])], 1e-15);
      near([c.point(1, t)], [q([4, 0], [6, -4], [8, 0])], 1e-15); // T's control reflects Q's: (6, −4)
    }
  });

  it('relative commands are relative to the current point; m after z to the subpath’s start', () => {
    near(controls(svgPath('m10 20 l3 4 h-3 v-4 c1 1 2 1 3 0 s2 -1 3 0 q1 1 2 0 t2 0')),
      controls(svgPath('M10 20 L13 24 H10 V20 C11 21 12 21 13 20 S15 19 16 20 Q17 21 18 20 T20 20')));
    const [a, b] = svgPaths('M5 5 l1 0 l0 1 z m2 0 l1 1');
    expect(a!.closed).toBe(true);
    near(controls(b!), controls(svgPath('M7 5 L8 6')));
  });

  it('A: the SVG arc, every piece within 1e-9 of the radius, ends exact', { timeout: 60_000 }, () => {
    fc.assert(fc.property(
      fc.double({ min: 0.1, max: 100, noNaN: true }), fc.double({ min: 0.1, max: 100, noNaN: true }),
      fc.double({ min: -360, max: 360, noNaN: true }), fc.boolean(), fc.boolean(),
      fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }),
      (rx, ry, deg, large, sweep, x, y) => {
        fc.pre(Math.hypot(x - 1, y - 2) > 1e-6);
        const c = svgPath(`M1 2 A${rx} ${ry} ${deg} ${+large} ${+sweep} ${x} ${y}`);
        near([c.point(c.segmentCount - 1, 1)], [[x, y]], 0);
        // The ellipse: centre from the chord's midpoint, radii scaled up if too small (SVG 2 §B.2.5).
        const phi = (deg * Math.PI) / 180, cos = Math.cos(phi), sin = Math.sin(phi);
        const hx = (1 - x) / 2, hy = (2 - y) / 2, px = cos * hx + sin * hy, py = -sin * hx + cos * hy;
        const lambda = (px * px) / (rx * rx) + (py * py) / (ry * ry);
        // Radii that barely reach put the centre where rounding moves it by √ε: no test of 1e-9 there.
        fc.pre(Math.abs(lambda - 1) > 1e-6);
        const grow = Math.max(1, Math.sqrt(lambda));
        const Rx = rx * grow, Ry = ry * grow;
        const sq = lambda >= 1 ? 0 : (Rx * Rx * Ry * Ry - Rx * Rx * py * py - Ry * Ry * px * px) / (Rx * Rx * py * py + Ry * Ry * px * px);
        const root = Math.sqrt(sq) * (large === sweep ? -1 : 1);
        const cx = cos * ((root * Rx * py) / Ry) - sin * ((-root * Ry * px) / Rx) + (1 + x) / 2;
        const cy = sin * ((root * Rx * py) / Ry) + cos * ((-root * Ry * px) / Rx) + (2 + y) / 2;
        let turned = 0, worst = 0;
        let before: number | null = null;
        const p = [0, 0];
        for (let k = 0; k < c.segmentCount; k++) for (let i = 0; i <= 64; i++) {
          const [X, Y] = c.point(k, i / 64, p) as [number, number];
          const u = (cos * (X - cx) + sin * (Y - cy)) / Rx, v = (-sin * (X - cx) + cos * (Y - cy)) / Ry;
          worst = Math.max(worst, Math.abs(Math.hypot(u, v) - 1));
          const a = Math.atan2(v, u);
          if (before !== null) turned += Math.atan2(Math.sin(a - before), Math.cos(a - before));
          before = a;
        }
        expect(worst).toBeLessThan(1e-9);
        // sweep 1 turns the positive way (clockwise on screen, y down); large takes the longer way round.
        expect(turned > 0).toBe(sweep);
        if (grow > 1 + 1e-9) expect(Math.abs(Math.abs(turned) - Math.PI)).toBeLessThan(1e-6); // radii grown: half the ellipse
        else if (large) expect(Math.abs(turned)).toBeGreaterThan(Math.PI - 1e-6);
        else expect(Math.abs(turned)).toBeLessThan(Math.PI + 1e-6);
      }), { numRuns: 300 });
    // A half circle of radius 1: length π to the approximation's accuracy.
    expect(Math.abs(arcLengthPath(svgPath('M0 0 A1 1 0 0 1 2 0')).length - Math.PI)).toBeLessThan(1e-8);
    // A radius of 0 is a straight line; coinciding ends draw nothing.
    near(controls(svgPath('M0 0 A0 5 0 0 1 3 0')), controls(svgPath('M0 0 L3 0')));
    expect(svgPaths('M0 0 A1 1 0 0 1 0 0')).toEqual([]);
  });

  it('Z closes with a straight segment, or none when the subpath is already back at its start', () => {
    const square = svgPath('M0 0 H2 V2 H0 Z');
    expect(square.closed).toBe(true);
    expect(square.segmentCount).toBe(4);
    expect(square.point(3, 1)).toEqual([0, 0]);
    const back = svgPath('M0 0 L2 0 L1 1 L0 0 Z');
    expect(back.segmentCount).toBe(3);
    expect(back.closed).toBe(true);
  });
});

describe('svgPath: the grammar', () => {
  it('reads numbers as SVG 2 does', () => {
    near(controls(svgPath('M1.5.5.5-1e-3')), controls(svgPath('M1.5 0.5 L0.5 -0.001')));
    near(controls(svgPath('M-1-2+3.25E+1,.5')), controls(svgPath('M -1 -2 L 32.5 0.5')));
    near(controls(svgPath('M0,0L1,1,2,2')), controls(svgPath('M0 0 L1 1 L2 2')));
    near(controls(svgPath('  \t\nM 0 0 \r\n L 1 1  ')), controls(svgPath('M0 0 L1 1')));
    // Arc flags may be written together: 0 1 then 10 and 10.
    near(controls(svgPath('M0 0a5 5 0 0110 10')), controls(svgPath('M0 0 a 5 5 0 0 1 10 10')));
  });

  it('repeats a command without its letter; after M, as L (m, as l)', () => {
    near(controls(svgPath('M0 0 1 1 2 0')), controls(svgPath('M0 0 L1 1 L2 0')));
    near(controls(svgPath('m1 1 1 1 1 -1')), controls(svgPath('M1 1 L2 2 L3 1')));
    near(controls(svgPath('M0 0 C1 1 2 1 3 0 4 -1 5 -1 6 0')), controls(svgPath('M0 0 C1 1 2 1 3 0 C4 -1 5 -1 6 0')));
  });

  it('names the character offset of malformed data', () => {
    const cases: [string, string][] = [
      ['L0 0', 'svgPath: path data must begin with a moveto (M or m) at offset 0, got "L"'],
      ['M0 0 L1', 'svgPath: expected a number at offset 7, got the end'],
      ['M0 0 L1 1,', 'svgPath: expected a number after the comma at offset 10, got the end'],
      ['M0 0 X1 1', 'svgPath: expected a command at offset 5, got "X"'],
      ['M0 0 L1 x', 'svgPath: expected a number at offset 8, got "x"'],
      ['M,0 0', 'svgPath: expected a number at offset 1, got ","'],
      ['M0 0 L1e 0', 'svgPath: expected the digits of an exponent at offset 8, got " "'],
      ['M0 0 L. 0', 'svgPath: expected a number at offset 6, got "."'],
      ['M0 0 A1 1 0 2 1 2 0', 'svgPath: expected an arc flag, 0 or 1 at offset 12, got "2"'],
      ['M0 0 Z 1 1', 'svgPath: expected a command after Z at offset 7, got "1"'],
    ];
    for (const [d, message] of cases) expect(() => svgPath(d), d).toThrow(new SyntaxError(message));
    expect(() => svgPaths('M0 0 L1')).toThrow(new SyntaxError('svgPaths: expected a number at offset 7, got the end'));
  });

  it('one subpath for svgPath, any number for svgPaths; a moveto alone draws nothing', () => {
    expect(() => svgPath('M0 0 L1 1 M5 5 L6 6')).toThrow(new RangeError('svgPath: the path data has 2 subpaths (each moveto, and each command after a Z, starts one); svgPaths(d) returns a curve for each'));
    expect(() => svgPath('M0 0')).toThrow(new RangeError('svgPath: the path data draws nothing (no segment after a moveto)'));
    expect(() => svgPath('')).toThrow(RangeError);
    expect(svgPaths('')).toEqual([]);
    const parts = svgPaths('M0 0 L1 1 M3 3 M5 5 L6 6 Z L7 7');
    expect(parts.map((c) => [c.segmentCount, c.closed])).toEqual([[1, false], [2, true], [1, false]]);
    expect(parts[2]!.point(0, 0)).toEqual([5, 5]); // after Z, from the closed subpath's start
    near(controls(svgPath('M9 9 M0 0 L1 1')), controls(svgPath('M0 0 L1 1')));
  });

  it('refuses what is not a string, and coordinates beyond ±1e150', () => {
    expect(() => svgPath(42 as never)).toThrow(new TypeError('svgPath: d must be a string of SVG path data, got 42'));
    expect(() => svgPath('M0 0 L1e200 0')).toThrow(new RangeError('svgPath: the number at offset 6 (1e200) is beyond ±1e150, the largest coordinate accepted'));
    // (its first control point, a third of the way, is already out of range)
    expect(() => svgPath('M0 0 l1e150 0 l1e150 0')).toThrow(/svgPath: the command at offset 14 reaches 1\.33+2e\+150, beyond ±1e150/);
  });

  it('parses random well-formed data, relative or absolute, to the same chain with no gaps', () => {
    const cmd = fc.oneof(
      fc.tuple(fc.constant('L'), fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 2, maxLength: 2 })),
      fc.tuple(fc.constant('C'), fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 6, maxLength: 6 })),
      fc.tuple(fc.constant('Q'), fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 4, maxLength: 4 })),
      fc.tuple(fc.constant('H'), fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 1, maxLength: 1 })),
      fc.tuple(fc.constant('V'), fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 1, maxLength: 1 })),
    );
    fc.assert(fc.property(fc.array(cmd, { minLength: 1, maxLength: 8 }), (cmds) => {
      let x = 3, y = 4;
      let abs = `M${x} ${y}`, rel = `m${x} ${y}`;
      for (const [c, a] of cmds) {
        abs += ` ${c}${a.join(' ')}`;
        const r = c === 'H' ? [a[0]! - x] : c === 'V' ? [a[0]! - y] : a.map((v, i) => v - (i % 2 === 0 ? x : y));
        rel += ` ${c.toLowerCase()}${r.join(',')}`;
        if (c === 'H') x = a[0]!; else if (c === 'V') y = a[0]!; else { x = a[a.length - 2]!; y = a[a.length - 1]!; }
      }
      const A = svgPath(abs), R = svgPath(rel);
      expect(A.segmentCount).toBe(cmds.length);
      near(controls(R), controls(A));
      for (let k = 1; k < A.segmentCount; k++) expect(A.point(k, 0)).toEqual(A.point(k - 1, 1));
    }), { numRuns: 200 });
  });
});
