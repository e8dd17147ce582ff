/**
 * The shape of every action, checked before the reducer applies it. The app's own inputs only make
 * well-typed actions; this is for the ones that come through the test door (window.__arcpace.dispatch), a
 * console or a future plug-in: an action whose fields are of the wrong kind is refused, with the field and
 * the value named, instead of throwing inside the reducer or writing a wrong kind into the document.
 * Values of the right kind but out of range are the reducer's business (it clamps them and says so).
 */
import { CURVE_TYPES, ENDS, METHODS, PROFILE_KINDS } from '../model/doc.js';
import { validateDocument } from '../model/parse.js';
import { PRESET_NAMES } from '../model/presets.js';
import type { Action } from './actions.js';

/** A field's check: null when the value is of the right kind, else what it should have been. */
type Check = (v: unknown) => string | null;

const isObj = (v: unknown): v is Record<string, unknown> => !!v && typeof v === 'object' && !Array.isArray(v);
/** Numbers may be any double (NaN and ±Infinity included): the reducer refuses or clamps those itself. */
const number: Check = (v) => (typeof v === 'number' ? null : 'a number');
const integer: Check = (v) => (typeof v === 'number' && Number.isInteger(v) ? null : 'an integer');
const boolean: Check = (v) => (typeof v === 'boolean' ? null : 'true or false');
const string: Check = (v) => (typeof v === 'string' ? null : 'a text');
const point: Check = (v) => (Array.isArray(v) && v.length === 2 && typeof v[0] === 'number' && typeof v[1] === 'number' ? null : 'a pair of numbers [x, y]');
const oneOf = (values: readonly unknown[]): Check => (v) => (values.includes(v) ? null : `one of ${values.map((x) => JSON.stringify(x)).join(', ')}`);
const optional = (check: Check): Check => (v) => (v === undefined ? null : check(v));
const orNull = (check: Check): Check => (v) => (v === null ? null : check(v));
const document: Check = (v) => {
  const r = validateDocument(v);
  return r.ok ? null : `a document the rules accept (${r.error})`;
};
const view: Check = (v) => (isObj(v) && ['xmin', 'xmax', 'ymin', 'ymax'].every((k) => typeof v[k] === 'number') ? null : 'a view {xmin, xmax, ymin, ymax} of numbers');
const profile: Check = (v) => {
  if (!isObj(v)) return 'a profile object';
  const fields: Record<string, Check> = {
    kind: oneOf(PROFILE_KINDS), t1: number, t2: number, speed: number, maxLateral: number, maxAccel: number,
    handles: (h) => (Array.isArray(h) && h.every((p) => point(p) === null) ? null : 'a list of [x, y] pairs'),
    times: (t) => (Array.isArray(t) && t.every((x) => typeof x === 'number') ? null : 'a list of numbers'),
  };
  for (const [k, check] of Object.entries(fields)) {
    const e = check(v[k]);
    if (e) return `a profile whose ${k} is ${e}`;
  }
  return null;
};

const unit = oneOf([-1, 0, 1]);
const FIELDS = ['samplesPerSegment', 'duration', 'lookup', 'lensEps', 'speed', 'maxLateral', 'maxAccel'] as const;

/** The fields of each action type (an action may carry others: they are ignored, as the reducer ignores them). */
const SHAPES: { readonly [K in Action['type']]: Readonly<Record<string, Check>> } = {
  moveKeyframe: { index: integer, point },
  keyframeField: { index: integer, axis: oneOf([0, 1]), text: string },
  nudgeKeyframe: { index: integer, dx: unit, dy: unit, grid: number },
  addKeyframe: { point, after: integer },
  splitBezier: { segment: integer, t: number, point },
  deleteKeyframe: { index: integer },
  setTangent: { index: integer, vector: point },
  curveType: { value: oneOf(CURVE_TYPES) },
  ends: { value: oneOf(ENDS) },
  closed: { value: boolean },
  samplesPerSegment: { value: number },
  segmentEnds: { value: boolean },
  method: { value: oneOf(METHODS) },
  profileKind: { value: oneOf(PROFILE_KINDS) },
  ease: { t1: number, t2: number },
  profileHandle: { index: integer, point },
  addProfileHandle: { point },
  deleteProfileHandle: { index: integer },
  keyframeTime: { index: integer, time: number },
  duration: { value: number },
  loop: { value: boolean },
  lookup: { value: orNull(number) },
  field: { field: oneOf(FIELDS), text: string },
  profile: { profile },
  preset: { name: oneOf(PRESET_NAMES) },
  load: { doc: document, message: optional(string) },
  view: { value: view },
  zoom: { factor: number, cx: optional(number), cy: optional(number) },
  pan: { dx: number, dy: number },
  fit: {},
  dragBegin: { target: string },
  // The edit inside is checked field by field too (shapeError): here only that it is one a drag may make.
  dragMove: { edit: (v) => (isObj(v) && typeof v.type === 'string' && DRAGGABLE.has(v.type) ? null : `an edit or a view change (one of ${[...DRAGGABLE].join(', ')})`) },
  dragCommit: {},
  dragCancel: {},
  tick: { dt: number, duration: optional(number) },
  seek: { time: number, duration: optional(number) },
  play: { duration: optional(number) },
  pause: {},
  togglePlay: { duration: optional(number) },
  restart: {},
  select: { index: orNull(number) },
  lens: { on: boolean },
  lanes: { width: orNull(number) },
  message: { text: string, tone: oneOf(['error', 'ok', 'info']), offer: optional(oneOf(['exportJson', 'takeOtherTab', 'undo', 'downloadRecord'])) },
  dismissMessage: { id: optional(number) },
  saveFailed: { error: string },
  saved: {},
  otherTabSaved: { doc: document },
  takeOtherTab: {},
  presenter: { on: boolean },
  pick: { s: number },
  hoverRow: { row: orNull(integer), to: optional(integer), from: optional(oneOf(['table', 'curve', 'lookup'])) },
  openStep: { step: integer, doc: document },
  closeLesson: {},
  lessonRows: { rows: number },
  lessonPredict: { choice: orNull(integer), shown: boolean, time: optional(number) },
  lessonReveal: { stage: integer },
  undo: {},
  redo: {},
};

/** What a drag's move may carry: the document's edits (the type Edit) and the view's changes (not history, playback or the lesson). */
const DRAGGABLE: ReadonlySet<string> = new Set(Object.keys(SHAPES).filter((t) => !['dragBegin', 'dragMove', 'dragCommit', 'dragCancel', 'tick', 'seek', 'play',
  'pause', 'togglePlay', 'restart', 'select', 'lens', 'lanes', 'message', 'dismissMessage', 'saveFailed', 'saved', 'otherTabSaved', 'takeOtherTab', 'presenter',
  'pick', 'hoverRow', 'openStep', 'closeLesson', 'lessonRows', 'lessonPredict', 'lessonReveal', 'undo', 'redo'].includes(t)));

function shapeError(a: Record<string, unknown>, whose = 'its'): string | null {
  const shape = SHAPES[a.type as Action['type']];
  for (const [field, check] of Object.entries(shape)) {
    const e = check(a[field]);
    if (e) return `${whose} ${field} is ${describe(a[field])}, not ${e}`;
  }
  return a.type === 'dragMove' ? shapeError(a.edit as Record<string, unknown>, `its edit "${String((a.edit as Record<string, unknown>).type)}" has a`) : null;
}

function describe(v: unknown): string {
  if (v === undefined) return 'missing';
  if (typeof v === 'number') return String(v);
  try {
    const text = JSON.stringify(v);
    return text.length > 60 ? `${text.slice(0, 57)}...` : text;
  } catch {
    return typeof v;
  }
}

/**
 * Null for an action of a known type whose fields are of the right kinds; else a sentence that names the
 * action, the field and the value ("The action "moveKeyframe": its point is "abc", not a pair of numbers").
 */
export function actionError(action: unknown): string | null {
  if (!isObj(action)) return `An action must be an object with a type, not ${describe(action)}.`;
  const type = action.type;
  if (typeof type !== 'string' || !Object.hasOwn(SHAPES, type)) return `There is no action of type ${describe(type)}.`;
  const e = shapeError(action);
  return e ? `The action "${type}": ${e}.` : null;
}
