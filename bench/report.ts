/**
 * The benchmark's results as data (BENCHMARKS.json) and as a report (BENCHMARKS.md): the targets of the
 * issue evaluated on ratios taken in the same run, then one table per curve.
 */
import type { Accuracy } from './accuracy.js';
import type { DragFigures, PeerDrag } from './drag.js';
import type { EdgeResult } from './edges.js';
import type { Budget, Library } from './subjects.js';

export interface SubjectResult {
  id: string;
  library: Library;
  setting: string;
  budget: Budget;
  method: string | null;
  ends: string;
  /** Milliseconds per build from keyframes (curve and table), median; and the samples. */
  buildMs: number;
  buildSamples: number[];
  /** arcpace's table alone: its build minus catmullRom's (both medians of the same rounds); null for the peers, whose curve objects cost nothing. */
  tableOnlyMs: number | null;
  /** Millions of pointAt calls per second, median; and the samples (ms per pass of `queries`). */
  queryMps: number;
  querySamples: number[];
  memoryBytes: number;
  accuracy: Accuracy;
}

export interface CurveResult {
  name: string;
  label: string;
  keyframes: number;
  segments: number;
  seed: number | null;
  length: number;
  /** catmullRom alone, per end convention, median ms. */
  catmullRomMs: { reflect: number; duplicate: number };
  subjects: SubjectResult[];
}

export interface Meta {
  date: string;
  machine: string;
  cores: number;
  memoryGB: number;
  os: string;
  node: string;
  v8: string;
  versions: Record<string, string>;
  commit: string;
  /** glibc malloc settings the run used ('system' for the defaults). */
  malloc: string;
  loadAverage: { start: number[]; end: number[] };
  seconds: number;
}

export interface Config {
  rounds: number;
  queries: number;
  accuracyRandomPositions: number;
  playbackSteps: number;
  minBuildMs: number;
  buildCalls: number;
}

export interface Results {
  meta: Meta;
  config: Config;
  curves: CurveResult[];
  drag: { curve: string; arcpace: DragFigures[]; peers: PeerDrag[] };
  edges: EdgeResult[];
  targets: Target[];
}

export interface Target {
  name: string;
  goal: string;
  /** Per curve (or one figure), as shown. */
  figures: { where: string; value: string; ok: boolean }[];
  reached: boolean;
  note: string;
}

// ------------------------------------------------------------------------------------------ formatting

export function sci(x: number, digits = 1): string {
  if (x === 0) return '0';
  if (!Number.isFinite(x)) return String(x);
  const [m, e] = x.toExponential(digits).split('e');
  return `${m}e${Number(e)}`;
}

function sig(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  if (x >= 10 ** digits) return Math.round(x).toLocaleString('en-US');
  return Number(x.toPrecision(digits)).toString();
}

function kb(bytes: number): string {
  return sig(bytes / 1024, 3);
}

function ratio(x: number): string {
  return x >= 10 ? x.toFixed(0) : x >= 1 ? x.toFixed(2) : x.toFixed(3);
}

// ------------------------------------------------------------------------------------------ targets

function find(c: CurveResult, id: string): SubjectResult {
  const s = c.subjects.find((x) => x.id === id);
  if (!s) throw new Error(`no ${id} on ${c.name}`);
  return s;
}

export function evaluateTargets(curves: CurveResult[], drag: DragFigures[]): Target[] {
  const targets: Target[] = [];
  const per = (fn: (c: CurveResult) => { value: string; ok: boolean }) => curves.map((c) => ({ where: c.name, ...fn(c) }));

  const tableFigures = per((c) => {
    const r = find(c, 'arcpace/spline/16/reflect').tableOnlyMs! / find(c, 'three.js/16').buildMs;
    return { value: `${ratio(r)}×`, ok: r <= 0.3 };
  });
  targets.push({
    name: 'Method 2, 16 per segment: table build (the build minus catmullRom) against three.js at 16 chords per segment',
    goal: '≤ 0.3×',
    figures: tableFigures,
    reached: tableFigures.every((f) => f.ok),
    note: "three.js's constructor only stores the points, so its build is its table",
  });
  const buildFigures = per((c) => {
    const r = find(c, 'arcpace/spline/16/reflect').buildMs / find(c, 'three.js/16').buildMs;
    return { value: `${ratio(r)}×`, ok: r <= 0.3 };
  });
  targets.push({
    name: 'The same from keyframes (catmullRom + arcLengthPath against new CatmullRomCurve3 + getLengths)',
    goal: '≤ 0.3×',
    figures: buildFigures,
    reached: buildFigures.every((f) => f.ok),
    note: '',
  });
  const queryFigures = per((c) => {
    const r = find(c, 'arcpace/spline/16/reflect').queryMps / find(c, 'three.js/16').queryMps;
    return { value: `${ratio(r)}×`, ok: r >= 2 };
  });
  targets.push({
    name: 'Method 2, 16 per segment: pointAt throughput against three.js at 16',
    goal: '≥ 2×',
    figures: queryFigures,
    reached: queryFigures.every((f) => f.ok),
    note: '',
  });
  const exactIds = ['arcpace/exact/16/reflect', 'arcpace/exact/64/reflect', 'arcpace/exact/16/duplicate'];
  const errFigures = per((c) => {
    const worst = Math.max(...exactIds.map((id) => find(c, id).accuracy.maxRelLength));
    return { value: sci(worst), ok: worst <= 1e-10 };
  });
  targets.push({
    name: 'Exact method: maximum position error / length (worst of its three rows)',
    goal: '≤ 1e-10',
    figures: errFigures,
    reached: errFigures.every((f) => f.ok),
    note: '',
  });
  const backFigures = per((c) => {
    const n = exactIds.reduce((sum, id) => sum + find(c, id).accuracy.backwardSteps + find(c, id).accuracy.denseBackward, 0);
    return { value: String(n), ok: n === 0 };
  });
  targets.push({
    name: 'Exact method: backward steps (1000-step playback and the dense sweep)',
    goal: '0',
    figures: backFigures,
    reached: backFigures.every((f) => f.ok),
    note: '',
  });
  const exactQuery = per((c) => {
    const r = find(c, 'arcpace/exact/16/reflect').queryMps / find(c, 'three.js/16').queryMps;
    return { value: `${ratio(r)}×`, ok: r >= 1 };
  });
  targets.push({
    name: 'Exact method, 16 per segment: pointAt throughput against three.js at 16',
    goal: '≥ 1×',
    figures: exactQuery,
    reached: exactQuery.every((f) => f.ok),
    note: '',
  });
  const uniform = per((c) => {
    const u = find(c, 'arcpace/exact/16/duplicate').accuracy.uniformity;
    return { value: sci(u), ok: u <= 1e-3 };
  });
  targets.push({
    name: "Speed uniformity at arcpace's defaults",
    goal: '≤ 1e-3',
    figures: uniform,
    reached: uniform.every((f) => f.ok),
    note: '',
  });
  const d = drag.find((x) => x.method === 'exact');
  if (d) {
    targets.push({
      name: 'One keyframe drag on C, exact (the default): partial update against a full rebuild',
      goal: '≤ 1/50 (0.02)',
      figures: [
        { where: 'table', value: `1/${(1 / d.ratio).toFixed(0)}`, ok: d.ratio <= 0.02 },
        { where: 'with catmullRom', value: `1/${(1 / d.ratioWithCurve).toFixed(0)}`, ok: d.ratioWithCurve <= 0.02 },
      ],
      reached: d.ratio <= 0.02,
      note: 'the target is read on the table figure; the curve-inclusive figure is shown for the whole drag',
    });
  }
  return targets;
}

// ------------------------------------------------------------------------------------------ notes

/** The reasons behind missed targets, with this run's figures. */
function missNotes(r: Results): string[] {
  const notes: string[] = [];
  const byName = (prefix: string) => r.targets.find((t) => t.name.startsWith(prefix));
  const table = byName('Method 2, 16 per segment: table build');
  if (table && !table.reached) {
    const missed = table.figures.filter((f) => !f.ok).map((f) => f.where).join(', ');
    const rows = r.curves.map((c) => `${c.name} ${(c.segments * 17).toLocaleString('en-US')}`).join(', ');
    notes.push(`Method 2 build (${missed}): per row, arcpace's chord table is cheaper than three.js's chords, but every table has a fixed cost (allocating its six typed-array columns and the curve's coefficient arrays, validating the options) that three.js does not pay, and on small curves that cost is most of the build (rows: ${rows}). The fill loop already evaluates cubic segments without re-checking each (segment, t); one ArrayBuffer for all columns is the likely next fix (src/core/arclength/sampleTable.ts).`);
  }
  const exactQuery = byName('Exact method, 16 per segment: pointAt');
  if (exactQuery && !exactQuery.reached) {
    const missed = exactQuery.figures.filter((f) => !f.ok).map((f) => f.where).join(', ');
    notes.push(`Exact-method queries (${missed}): a certified answer costs about 23 square roots per query (one 15-point Gauss–Kronrod panel that integrates the row to 1e-13 with its error estimate, one Halley step checked by 5-point Gauss, three speeds), against one polynomial evaluation after a binary search for three.js. The exact method's cost does not grow with the curve (the bucket index finds the row in O(1)), three.js's binary search does, so the exact method overtakes three.js at 16 chords per segment as curves grow.`);
  }
  const drag = byName('One keyframe drag');
  const exactDrag = r.drag.arcpace.find((d) => d.method === 'exact');
  const splineDrag = r.drag.arcpace.find((d) => d.method === 'spline');
  if (drag && !drag.reached && exactDrag && splineDrag) {
    notes.push(`Keyframe drag: the partial update rebuilds only segments ${exactDrag.segments[0]}–${exactDrag.segments[1]}, but then copies, renormalizes and re-indexes the whole table (rebuildSegments in src/core/arclength/sampleTable.ts), work proportional to all ${r.curves.find((c) => c.name === r.drag.curve)?.segments.toLocaleString('en-US')} segments. The Method 2 table's update, which does no quadrature at all, costs ${sig(splineDrag.partialUpdate)} ms against the exact table's ${sig(exactDrag.partialUpdate)} ms: the update's time is that bookkeeping, not the four segments. Keeping arc lengths local to each segment with a per-segment prefix (and the bucket index per segment) would make an update proportional to the segments it touches.`);
  }
  const build = byName('The same from keyframes');
  if (build && !build.reached && table?.reached) {
    notes.push('Built from keyframes, the comparison includes catmullRom, which computes every segment\'s coefficients once (three.js computes them again at every getPoint).');
  }
  return notes;
}

// ------------------------------------------------------------------------------------------ markdown

function curveTable(c: CurveResult): string {
  const head = '| Library | Setting | Build (ms) | Table only (ms) | pointAt (M/s) | Table (KB) | Length error | Max error / L | RMS error / L | Max error / segment | RMS error / segment | Uniformity | Backward steps (1000 / dense) |';
  const rule = '|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|';
  const rows = c.subjects.map((s) => {
    const a = s.accuracy;
    const lerpNote = s.method === 'lerp' ? '¹' : '';
    return `| ${s.library} | ${s.setting} | ${sig(s.buildMs)} | ${s.tableOnlyMs === null ? '—' : sig(s.tableOnlyMs)} | ${sig(s.queryMps)} | ${kb(s.memoryBytes)} | ${sci(a.lengthError)} | ${sci(a.maxRelLength)} | ${sci(a.rmsRelLength)} | ${sci(a.maxRelSegment)} | ${sci(a.rmsRelSegment)} | ${sci(a.uniformity)}${lerpNote} | ${a.backwardSteps} / ${a.denseBackward} |`;
  });
  return [head, rule, ...rows].join('\n');
}

export function renderMarkdown(r: Results): string {
  const m = r.meta;
  const out: string[] = [];
  out.push('# Benchmarks: arcpace, three.js and curve-interpolator');
  out.push('');
  out.push(`Output of \`npm run bench\` (bench/run.ts), ${m.date}, in ${m.seconds.toFixed(0)} s.`);
  out.push('');
  out.push(`- Machine: ${m.machine}, ${m.cores} cores, ${m.memoryGB} GB, ${m.os}; load average ${m.loadAverage.start.map((x) => x.toFixed(2)).join(' ')} at the start, ${m.loadAverage.end.map((x) => x.toFixed(2)).join(' ')} at the end.`);
  out.push(`- Node ${m.node} (V8 ${m.v8}); ${Object.entries(m.versions).map(([k, v]) => `${k} ${v}`).join(', ')}; commit ${m.commit}.`);
  out.push(`- Memory: ${m.malloc === 'system' ? "glibc malloc's defaults" : `glibc malloc keeps freed blocks (${m.malloc}), so that the several-MB typed arrays of large tables are reused instead of mapped fresh from the host at every build (on this microVM a fresh page is a fault to the host; with the defaults the same build took 7 or 30 ms depending on what the previous library had freed). \`BENCH_MALLOC=system npm run bench\` measures with the defaults`}.`);
  out.push(`- One Node process; every library warmed up, then ${r.config.rounds} interleaved rounds (each round in a rotated order); every figure is the median of the rounds. Build: from keyframes to a queryable table (table only: arcpace's build minus catmullRom's, timed in the same rounds), at least ${r.config.buildCalls} builds over at least ${r.config.minBuildMs} ms per sample (a full garbage collection before each phase, none between samples). pointAt: ${r.config.queries.toLocaleString('en-US')} seeded random s per sample, one reused output point.`);
  out.push(`- Accuracy against an independent reference (bench/reference.ts: the uniform Catmull-Rom polynomial from its blending functions, adaptive 10-point Gauss–Legendre split at the speed's turning points to 1e-14 of each segment, compensated sums, Newton inverse), over ${r.config.accuracyRandomPositions.toLocaleString('en-US')} seeded random s plus the ${r.config.playbackSteps + 1} playback positions. Uniformity: over ${r.config.playbackSteps} equal time steps, max |ΔS − mean| / mean of the true arc length travelled per step; backward steps counted there and over a dense sweep (100 steps per segment, at least 100 000).`);
  out.push("- Like with like: uniform Catmull-Rom everywhere (three.js `'catmullrom'`, tension 0.5; curve-interpolator tension 0, alpha 0). Both peers reflect their ends (2·p0 − p1), so arcpace runs with `ends: 'reflect'` next to them; its last row is its own defaults (exact, 16 per segment, the lecture's duplicated ends), measured against a reference with duplicated ends.");
  out.push('- Table memory is the payload: typed arrays by byteLength (arcpace: segment, t, arcLength, normalized, samples, buckets), plain arrays at 8 bytes a number (three.js: its cached lengths; curve-interpolator: segment lengths and its per-segment inverse samples, slopes and coefficients).');
  out.push('');
  out.push('## Targets');
  out.push('');
  out.push(`| Target | Goal | ${r.curves.map((c) => c.name).join(' | ')} | Status |`);
  out.push(`|---|---|${r.curves.map(() => '--:').join('|')}|---|`);
  for (const t of r.targets) {
    if (t.figures.length === r.curves.length) {
      out.push(`| ${t.name} | ${t.goal} | ${t.figures.map((f) => (f.ok ? f.value : `**${f.value}**`)).join(' | ')} | ${t.reached ? 'reached' : '**not reached**'} |`);
    } else {
      const cells = r.curves.map((c) => (c.name === r.drag.curve ? t.figures.map((f) => `${f.where}: ${f.ok ? f.value : `**${f.value}**`}`).join('; ') : ''));
      out.push(`| ${t.name} | ${t.goal} | ${cells.join(' | ')} | ${t.reached ? 'reached' : '**not reached**'} |`);
    }
  }
  out.push('');
  out.push('Figures in bold miss their goal. Ratios compare figures of the same run.');
  out.push('');
  const notes = missNotes(r);
  if (notes.length > 0) {
    out.push('Where a target is missed, why:');
    out.push('');
    for (const n of notes) out.push(`- ${n}`);
    out.push('');
  }
  for (const c of r.curves) {
    out.push(`## Curve ${c.label}`);
    out.push('');
    out.push(`${c.segments.toLocaleString('en-US')} segments, true length ${sig(c.length, 10)}${c.seed === null ? '' : `, seed 0x${c.seed.toString(16)}`}; catmullRom alone ${sig(c.catmullRomMs.reflect)} ms (reflected ends), ${sig(c.catmullRomMs.duplicate)} ms (duplicated).`);
    out.push('');
    out.push(curveTable(c));
    out.push('');
  }
  out.push('¹ lerp draws the chords between samples; its uniformity is that of the curve parameter its chords stand for (the same t′ as spline).');
  out.push('');
  out.push(`## One keyframe drag on curve ${r.drag.curve}`);
  out.push('');
  out.push('| Library | Setting | Partial update (ms) | Full rebuild (ms) | Ratio | With catmullRom: partial / full (ms) | Ratio | Updated = rebuilt |');
  out.push('|---|---|--:|--:|--:|--:|--:|--:|');
  for (const d of r.drag.arcpace) {
    out.push(`| arcpace | ${d.method}, 16 per segment, ends '${d.ends}'; keyframe ${d.keyIndex} → segments ${d.segments[0]}–${d.segments[1]} | ${sig(d.partialUpdate)} | ${sig(d.fullRebuild)} | 1/${(1 / d.ratio).toFixed(0)} | ${sig(d.partialWithCurve)} / ${sig(d.fullWithCurve)} | 1/${(1 / d.ratioWithCurve).toFixed(0)} | ${d.agreement === 0 ? 'exactly' : `to ${sci(d.agreement)} of L`} |`);
  }
  for (const p of r.drag.peers) {
    out.push(`| ${p.library} | ${p.setting} | — | ${sig(p.fullRebuild)} | — | — | — | — |`);
  }
  out.push('');
  out.push('## Inputs at and just past the ends (curve A, each library at its defaults)');
  out.push('');
  const inputs = r.edges[0]?.results.map((x) => x.input) ?? [];
  out.push(`| Library | ${inputs.map((i) => `u = ${i}`).join(' | ')} |`);
  out.push(`|---|${inputs.map(() => '---').join('|')}|`);
  for (const e of r.edges) out.push(`| ${e.subject} | ${e.results.map((x) => x.outcome).join(' | ')} |`);
  out.push('');
  out.push('Raw figures, with every sample: BENCHMARKS.json.');
  out.push('');
  return out.join('\n');
}
