/**
 * Curves from SVG path data (the `d` attribute), read as SVG 2 specifies it (§9.3, "The grammar for path
 * data"): commands M L H V C S Q T A Z, upper case absolute and lower case relative; numbers such as
 * `-1.5e-3`, `.5` and `1.5.5` (which is 1.5 then .5); commas or white space between numbers, or neither
 * where a sign or a point makes the break clear; a command repeated without its letter (after M, as L);
 * arc flags as the single digits 0 or 1, written together or apart.
 *
 * Every segment becomes a cubic Bézier segment of a `bezier` chain:
 *   lines      b1 = p0 + (p1 − p0)/3, b2 = p0 + 2(p1 − p0)/3: straight, and at constant speed;
 *   quadratics (p0, q, p1) elevated exactly: b1 = p0 + ⅔(q − p0), b2 = p1 + ⅔(q − p1);
 *   S and T    reflect the previous segment's last control point (if it was C/S, or Q/T) through p0;
 *   arcs       converted from endpoint to centre form (SVG 2, Implementation notes §B.2.4, with radii too
 *              small for the endpoints scaled up as §B.2.5 says), then split into pieces of at most 0.19
 *              rad, each drawn on the unit circle as P0, P0 + k·P0′, P3 − k·P3′, P3 with k = 4/3·tan(δ/4)
 *              and mapped onto the ellipse. Such a piece strays from the circle by about 1.81e-5·δ⁶ of
 *              the radius (measured; the approximation is analysed by Goldapp, "Approximation of circular
 *              arcs by cubic polynomials", CAGD 8, 1991): 8.5e-10 at 0.19 rad, so within 1e-9 of the larger
 *              radius. An arc with a zero radius is a line; one whose ends coincide is left out.
 * Z closes the subpath with a straight segment back to its start (none when it is already there) and makes
 * the chain closed.
 *
 * A subpath starts at every moveto, and at any command after a Z; subpaths that draw nothing (a moveto alone)
 * are left out. svgPath wants exactly one; svgPaths returns one curve per subpath. Malformed data is a
 * SyntaxError that gives the character offset; coordinates beyond ±1e150 are a RangeError.
 */
import { MAX_COORDINATE, show, typeError } from '../validate.js';
import { bezier } from './bezier.js';
import type { CubicCurve } from './cubicCurve.js';

/** Arc pieces span at most this angle (radians): 1.81e-5·0.19⁶ = 8.5e-10 of the radius. */
const ARC_PIECE = 0.19;

/** The curve of path data that has one subpath. */
export function svgPath(d: string): CubicCurve {
  const fn = 'svgPath';
  const subpaths = parse(fn, d);
  if (subpaths.length !== 1) {
    throw new RangeError(subpaths.length === 0
      ? `${fn}: the path data draws nothing (no segment after a moveto)`
      : `${fn}: the path data has ${subpaths.length} subpaths (each moveto, and each command after a Z, starts one); svgPaths(d) returns a curve for each`);
  }
  return build(subpaths[0]!);
}

/** One curve per subpath of the path data, in order (none for data that draws nothing). */
export function svgPaths(d: string): CubicCurve[] {
  return parse('svgPaths', d).map(build);
}

interface Subpath {
  /** b0, then b1 b2 b3 of each segment: x, y pairs. */
  points: number[];
  closed: boolean;
}

function build(sub: Subpath): CubicCurve {
  const pts: number[][] = [];
  // A closed chain ends at its first point, which bezier adds itself.
  const n = sub.points.length / 2 - (sub.closed ? 1 : 0);
  for (let i = 0; i < n; i++) pts.push([sub.points[2 * i]!, sub.points[2 * i + 1]!]);
  return bezier(pts, { closed: sub.closed });
}

const COMMANDS = 'MmZzLlHhVvCcSsQqTtAa';
/** Numbers each command takes (per repetition). */
const ARITY: Record<string, number> = { M: 2, Z: 0, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7 };

function parse(fn: string, d: unknown): Subpath[] {
  if (typeof d !== 'string') typeError(fn, 'd must be a string of SVG path data', d);
  const data = d;
  const n = data.length;
  let i = 0;
  const fail = (what: string, at: number): never => {
    const got = at < n ? show(data[at]) : 'the end';
    throw new SyntaxError(`${fn}: ${what} at offset ${at}, got ${got}`);
  };
  const isWsp = (c: number) => c === 32 || c === 9 || c === 10 || c === 13 || c === 12;
  const isDigit = (c: number) => c >= 48 && c <= 57;
  const skipWsp = () => { while (i < n && isWsp(data.charCodeAt(i))) i++; };
  /** Skips white space and at most one comma; true if there was a comma (a number must follow it). */
  const skipCommaWsp = (): boolean => {
    skipWsp();
    if (i < n && data[i] === ',') {
      i++;
      skipWsp();
      return true;
    }
    return false;
  };
  const startsNumber = (at: number) => {
    if (at >= n) return false;
    const c = data.charCodeAt(at);
    return isDigit(c) || c === 43 || c === 45 || c === 46; // digit + - .
  };
  const number = (): number => {
    const start = i;
    if (i < n && (data[i] === '+' || data[i] === '-')) i++;
    let digits = 0;
    while (i < n && isDigit(data.charCodeAt(i))) { i++; digits++; }
    if (i < n && data[i] === '.') {
      i++;
      while (i < n && isDigit(data.charCodeAt(i))) { i++; digits++; }
    }
    if (digits === 0) fail('expected a number', start);
    if (i < n && (data[i] === 'e' || data[i] === 'E')) {
      i++;
      if (i < n && (data[i] === '+' || data[i] === '-')) i++;
      if (!(i < n && isDigit(data.charCodeAt(i)))) fail('expected the digits of an exponent', i);
      while (i < n && isDigit(data.charCodeAt(i))) i++;
    }
    const v = Number(data.slice(start, i));
    if (!(Math.abs(v) <= MAX_COORDINATE)) {
      throw new RangeError(`${fn}: the number at offset ${start} (${data.slice(start, i)}) is beyond ±1e150, the largest coordinate accepted`);
    }
    return v;
  };
  const flag = (): number => {
    const c = data[i];
    if (c !== '0' && c !== '1') fail('expected an arc flag, 0 or 1', i);
    i++;
    return c === '1' ? 1 : 0;
  };

  const subpaths: Subpath[] = [];
  let sub: Subpath | null = null;
  let x = 0, y = 0, startX = 0, startY = 0;
  /** The last control point of the previous segment, for S (after C/S) and T (after Q/T). */
  let lastCubic: [number, number] | null = null, lastQuad: [number, number] | null = null;
  let at = 0; // offset of the command being carried out, for range errors
  const check = (v: number) => {
    if (!(Math.abs(v) <= MAX_COORDINATE)) throw new RangeError(`${fn}: the command at offset ${at} reaches ${v}, beyond ±1e150`);
    return v;
  };
  const begin = () => {
    if (!sub) sub = { points: [x, y], closed: false };
    return sub;
  };
  const cubic = (x1: number, y1: number, x2: number, y2: number, x3: number, y3: number) => {
    begin().points.push(check(x1), check(y1), check(x2), check(y2), check(x3), check(y3));
    x = x3;
    y = y3;
  };
  const line = (x1: number, y1: number) => {
    cubic(x + (x1 - x) / 3, y + (y1 - y) / 3, x + (2 * (x1 - x)) / 3, y + (2 * (y1 - y)) / 3, x1, y1);
  };
  const finish = () => {
    if (sub && sub.points.length > 2) subpaths.push(sub);
    sub = null;
  };

  skipWsp();
  if (i >= n) return subpaths;
  if (data[i] !== 'M' && data[i] !== 'm') fail('path data must begin with a moveto (M or m)', i);
  let command = '';
  while (true) {
    skipWsp();
    if (i >= n) break;
    const c = data[i]!;
    if (COMMANDS.includes(c)) {
      command = c;
      at = i;
      i++;
      skipWsp();
    } else if (startsNumber(i) && command !== '' && command !== 'Z' && command !== 'z') {
      // The same command again without its letter; after a moveto, a lineto.
      at = i;
      if (command === 'M') command = 'L';
      else if (command === 'm') command = 'l';
    } else {
      fail(command === 'Z' || command === 'z' ? 'expected a command after Z' : 'expected a command', i);
    }
    const upper = command.toUpperCase();
    const relative = command !== upper;
    const arity = ARITY[upper]!;
    const args: number[] = [];
    for (let a = 0; a < arity; a++) {
      if (upper === 'A' && (a === 3 || a === 4)) args.push(flag());
      else args.push(number());
      // A comma after the last number must lead to the command's next repetition.
      if (skipCommaWsp() && a === arity - 1 && !startsNumber(i)) fail('expected a number after the comma', i);
    }
    const ox = relative ? x : 0, oy = relative ? y : 0;
    let nextCubic: [number, number] | null = null, nextQuad: [number, number] | null = null;
    switch (upper) {
      case 'M': {
        finish();
        x = check(args[0]! + ox);
        y = check(args[1]! + oy);
        startX = x;
        startY = y;
        break;
      }
      case 'Z': {
        // (sub is set by the closures above, which TypeScript's narrowing does not follow)
        const open = sub as Subpath | null;
        if (open) {
          if (x !== startX || y !== startY) line(startX, startY);
          open.closed = true;
          finish();
        }
        x = startX;
        y = startY;
        break;
      }
      case 'L': line(args[0]! + ox, args[1]! + oy); break;
      case 'H': line(args[0]! + ox, y); break;
      case 'V': line(x, args[0]! + oy); break;
      case 'C': {
        const [x1, y1, x2, y2, x3, y3] = args as [number, number, number, number, number, number];
        nextCubic = [x2 + ox, y2 + oy];
        cubic(x1 + ox, y1 + oy, x2 + ox, y2 + oy, x3 + ox, y3 + oy);
        break;
      }
      case 'S': {
        const [x2, y2, x3, y3] = args as [number, number, number, number];
        const [x1, y1] = lastCubic ? [2 * x - lastCubic[0], 2 * y - lastCubic[1]] : [x, y];
        nextCubic = [x2 + ox, y2 + oy];
        cubic(x1, y1, x2 + ox, y2 + oy, x3 + ox, y3 + oy);
        break;
      }
      case 'Q':
      case 'T': {
        let qx: number, qy: number;
        if (upper === 'Q') {
          qx = args[0]! + ox;
          qy = args[1]! + oy;
        } else {
          [qx, qy] = lastQuad ? [2 * x - lastQuad[0], 2 * y - lastQuad[1]] : [x, y];
        }
        const ex = args[arity - 2]! + ox, ey = args[arity - 1]! + oy;
        nextQuad = [qx, qy];
        cubic(x + (2 / 3) * (qx - x), y + (2 / 3) * (qy - y), ex + (2 / 3) * (qx - ex), ey + (2 / 3) * (qy - ey), ex, ey);
        break;
      }
      case 'A': {
        const [rx, ry, angle, large, sweep] = args as [number, number, number, number, number];
        arc(x, y, rx, ry, angle, large, sweep, args[5]! + ox, args[6]! + oy, cubic, line);
        break;
      }
    }
    lastCubic = nextCubic;
    lastQuad = nextQuad;
  }
  finish();
  return subpaths;
}

/**
 * The elliptical arc from (x1, y1) to (x2, y2) (SVG's endpoint form) as cubic pieces, passed to `cubic`
 * (its start is the current point); a straight segment when a radius is 0, nothing when the ends coincide.
 */
function arc(
  x1: number, y1: number, rxIn: number, ryIn: number, degrees: number, large: number, sweep: number, x2: number, y2: number,
  cubic: (x1: number, y1: number, x2: number, y2: number, x3: number, y3: number) => void, line: (x: number, y: number) => void,
): void {
  if (x1 === x2 && y1 === y2) return;
  let rx = Math.abs(rxIn), ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0) {
    line(x2, y2);
    return;
  }
  const phi = ((degrees % 360) * Math.PI) / 180;
  const cos = Math.cos(phi), sin = Math.sin(phi);
  // §B.2.4 step 1: the midpoint of the chord, in the ellipse's own axes.
  const hx = (x1 - x2) / 2, hy = (y1 - y2) / 2;
  const px = cos * hx + sin * hy, py = -sin * hx + cos * hy;
  // §B.2.5: radii too small to reach are scaled up until they just do.
  const lambda = (px * px) / (rx * rx) + (py * py) / (ry * ry);
  if (lambda > 1) {
    const grow = Math.sqrt(lambda);
    rx *= grow;
    ry *= grow;
  }
  // Step 2: the centre, in those axes (exactly the chord's midpoint when the radii were grown to reach).
  const num = rx * rx * ry * ry - rx * rx * py * py - ry * ry * px * px;
  const den = rx * rx * py * py + ry * ry * px * px;
  const root = lambda >= 1 ? 0 : Math.sqrt(Math.max(0, num / den)) * (large === sweep ? -1 : 1);
  const cpx = (root * rx * py) / ry, cpy = (-root * ry * px) / rx;
  // Step 3: the centre in the page's axes; step 4: the start angle and the sweep.
  const cx = cos * cpx - sin * cpy + (x1 + x2) / 2, cy = sin * cpx + cos * cpy + (y1 + y2) / 2;
  const ux = (px - cpx) / rx, uy = (py - cpy) / ry, vx = (-px - cpx) / rx, vy = (-py - cpy) / ry;
  const theta = Math.atan2(uy, ux);
  let delta = Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (sweep === 0 && delta > 0) delta -= 2 * Math.PI;
  else if (sweep === 1 && delta < 0) delta += 2 * Math.PI;
  const pieces = Math.max(1, Math.ceil(Math.abs(delta) / ARC_PIECE));
  const step = delta / pieces, k = (4 / 3) * Math.tan(step / 4);
  // A point of the unit circle, (u, v), mapped onto the ellipse.
  const mapX = (u: number, v: number) => cx + rx * cos * u - ry * sin * v;
  const mapY = (u: number, v: number) => cy + rx * sin * u + ry * cos * v;
  for (let j = 0; j < pieces; j++) {
    const a0 = theta + j * step, a1 = theta + (j + 1) * step;
    const c0 = Math.cos(a0), s0 = Math.sin(a0), c1 = Math.cos(a1), s1 = Math.sin(a1);
    const last = j === pieces - 1;
    cubic(
      mapX(c0 - k * s0, s0 + k * c0), mapY(c0 - k * s0, s0 + k * c0),
      mapX(c1 + k * s1, s1 - k * c1), mapY(c1 + k * s1, s1 - k * c1),
      // The last piece ends exactly at the arc's given end.
      last ? x2 : mapX(c1, s1), last ? y2 : mapY(c1, s1),
    );
  }
}
