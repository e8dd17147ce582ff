/**
 * Every change the app can make, as data: edits of the document (each one Undo step), changes of the view
 * (not Undo steps), history, gestures, the session (playback, selection, messages, persistence) and the
 * lesson. Inputs turn DOM events into these; only the reducer applies them.
 */
import type { CurveType, Doc, Ends, Method, Point, ProfileKind, View } from '../model/doc.js';
import type { PresetName } from '../model/presets.js';
import type { MessageTone, Message } from '../model/session.js';

/** Numbers typed into a field: the reducer parses, clamps and says what it did. */
export type NumberField = 'samplesPerSegment' | 'duration' | 'lookup' | 'lensEps' | 'speed' | 'maxLateral' | 'maxAccel';

export type Edit =
  | { type: 'moveKeyframe'; index: number; point: Point }
  /** A Keyframes field: typed text for one coordinate. */
  | { type: 'keyframeField'; index: number; axis: 0 | 1; text: string }
  /** An arrow key with a modifier: one step of the grid (0.01, or 0.1), landing on the grid. */
  | { type: 'nudgeKeyframe'; index: number; dx: -1 | 0 | 1; dy: -1 | 0 | 1; grid: number }
  | { type: 'addKeyframe'; point: Point; after: number }
  /** Bézier chains: a new on-curve point on `segment` at `t`, moved to `point` (de Casteljau). */
  | { type: 'splitBezier'; segment: number; t: number; point: Point }
  | { type: 'deleteKeyframe'; index: number }
  | { type: 'setTangent'; index: number; vector: Point }
  | { type: 'curveType'; value: CurveType }
  | { type: 'ends'; value: Ends }
  | { type: 'closed'; value: boolean }
  | { type: 'samplesPerSegment'; value: number }
  | { type: 'segmentEnds'; value: boolean }
  | { type: 'method'; value: Method }
  | { type: 'profileKind'; value: ProfileKind }
  | { type: 'ease'; t1: number; t2: number }
  | { type: 'profileHandle'; index: number; point: Point }
  | { type: 'addProfileHandle'; point: Point }
  | { type: 'deleteProfileHandle'; index: number }
  | { type: 'keyframeTime'; index: number; time: number }
  | { type: 'duration'; value: number }
  | { type: 'loop'; value: boolean }
  | { type: 'lookup'; value: number | null }
  | { type: 'field'; field: NumberField; text: string }
  | { type: 'profile'; profile: Doc['profile'] }
  | { type: 'preset'; name: PresetName }
  /** A whole document from outside: an import, another tab's work, a lesson's "try this". */
  | { type: 'load'; doc: Doc; message?: string };

export type ViewAction =
  | { type: 'view'; value: View }
  /** factor < 1 zooms in, about (cx, cy) in world units (the view's centre when left out). */
  | { type: 'zoom'; factor: number; cx?: number; cy?: number }
  | { type: 'pan'; dx: number; dy: number }
  | { type: 'fit' };

export type GestureAction =
  | { type: 'dragBegin'; target: string }
  /** The edit from the gesture's start state (never summed deltas). */
  | { type: 'dragMove'; edit: Edit | ViewAction }
  | { type: 'dragCommit' }
  | { type: 'dragCancel' };

export type SessionAction =
  /**
   * Playback time passes (or is set). `duration` is the playback's length when the profile, not the
   * Duration field, decides it (constant speed, slow in bends): derived data the reducer cannot compute.
   */
  | { type: 'tick'; dt: number; duration?: number }
  | { type: 'seek'; time: number; duration?: number }
  | { type: 'play'; duration?: number }
  | { type: 'pause' }
  | { type: 'togglePlay'; duration?: number }
  | { type: 'restart' }
  | { type: 'select'; index: number | null }
  | { type: 'lens'; on: boolean }
  /** The lane pair beside the curve: its half-width (> 0), or null to take it away. */
  | { type: 'lanes'; width: number | null }
  | { type: 'message'; text: string; tone: MessageTone; offer?: Message['offer'] }
  /** Hides the message (only message `id`, when given: a timer must not hide a newer one). */
  | { type: 'dismissMessage'; id?: number }
  | { type: 'saveFailed'; error: string }
  | { type: 'saved' }
  | { type: 'otherTabSaved'; doc: Doc }
  | { type: 'takeOtherTab' }
  | { type: 'presenter'; on: boolean }
  /** A point picked on the curve (click, tap, or Enter on a keyframe): its s goes to the lookup. */
  | { type: 'pick'; s: number }
  /** A Sample table row under the pointer or focus, from the table or from its sample on the curve (null: none). */
  /** Linked highlighting: a row (or the rows row … to: a chord, a lookup step) marked everywhere it shows. */
  | { type: 'hoverRow'; row: number | null; to?: number; from?: 'table' | 'curve' | 'lookup' };

export type LessonAction =
  | { type: 'openStep'; step: number; doc: Doc }
  | { type: 'closeLesson' }
  | { type: 'lessonRows'; rows: number }
  /** The Predict prompt: a choice, or the answer shown (with the playhead put at the asked time, paused). */
  | { type: 'lessonPredict'; choice: number | null; shown: boolean; time?: number }
  /** The Unrolled curve: which of the lookup's steps to show on it (0 none; 1 rows, 2 inverse lerp, 3 lerp, 4 evaluate at t′). */
  | { type: 'lessonReveal'; stage: number };

export type Action = Edit | ViewAction | GestureAction | SessionAction | LessonAction | { type: 'undo' } | { type: 'redo' };

/** The actions that edit the document or its history: refused while a drag is under way. */
export const EDIT_TYPES: ReadonlySet<Action['type']> = new Set<Action['type']>([
  'moveKeyframe', 'keyframeField', 'nudgeKeyframe', 'addKeyframe', 'splitBezier', 'deleteKeyframe', 'setTangent', 'curveType', 'ends',
  'closed', 'samplesPerSegment', 'segmentEnds', 'method', 'profileKind', 'ease', 'profileHandle', 'addProfileHandle',
  'deleteProfileHandle', 'keyframeTime', 'duration', 'loop', 'lookup', 'field', 'profile', 'preset', 'load', 'undo', 'redo',
  'openStep', 'closeLesson', 'takeOtherTab', 'pick', 'view', 'zoom', 'pan', 'fit',
]);
