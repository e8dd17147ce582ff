/**
 * The app's state: the document with its history, and the session around it — what the user is doing
 * that is not part of the document (playback, selection, the lens, the lesson step, messages). Written only
 * by the reducer (update/reduce.ts); everything the views show is derived from it.
 */
import type { Doc } from './doc.js';

export type MessageTone = 'error' | 'ok' | 'info';

export interface Message {
  /** Increases with every message, so a timer that would hide an older one leaves a newer one alone. */
  id: number;
  text: string;
  /** error: stays until dismissed or the document changes; ok: a confirmation that fades; info: stays. */
  tone: MessageTone;
  /** An action the message offers, as a button. */
  offer?: 'exportJson' | 'takeOtherTab' | 'undo' | 'downloadRecord';
}

/** A drag under way: the document when it began (Escape and Undo return there) and what is dragged. */
export interface Gesture {
  start: Doc;
  /** 'key 3', 'tangent 2', 'profile 1', 'pan': names the dragged thing, for the views to mark it. */
  target: string;
}

/** The user's own document and its history, kept aside while a lesson step shows its own. */
export interface Kept { doc: Doc; past: readonly Doc[]; future: readonly Doc[] }

export interface LessonState {
  /** 1-based step number. */
  step: number;
  /** Rows revealed so far (the row-by-row step). */
  rows: number;
  saved: Kept;
  /** The step's "Predict" prompt: the choice made (null: none yet) and whether the answer is shown. */
  predict?: { choice: number | null; shown: boolean };
  /** The lookup's steps the Unrolled curve shows (0: none; 1 the rows, 2 the inverse lerp, then 3 Method 1's lerp or 4 Method 2's evaluation at t′). */
  reveal?: number;
}

/** What this tab knows about where its work is kept. */
export interface Persistence {
  /** The last save failed: the reason, said to the user until a save succeeds. */
  saveError: string | null;
  /** Another tab saved work of its own that differs from this tab's: offered, never applied by itself. */
  otherTab: Doc | null;
  /**
   * This tab's stored record as it was before it was set aside (unreadable) or repaired: the message offers it
   * as a file, so nothing the user saved is lost even where the app could not open it as it was.
   */
  record: { name: string; text: string } | null;
}

export interface Session {
  /** Playback time in seconds, 0 … duration. */
  time: number;
  playing: boolean;
  /** The keyframe selected (focused) in the editor. */
  selected: number | null;
  lens: { on: boolean; eps: number };
  message: Message | null;
  /** The id the next message gets. */
  seq: number;
  persistence: Persistence;
  presenter: boolean;
  /** The point picked on the curve (click or Enter): its normalized arc length. */
  picked: { s: number } | null;
  /**
   * The Sample table's rows under the pointer or focus (row … to; to is row when left out), marked in the
   * table and on the curve (linked highlighting), and who asked (the curve: then the table scrolls to them).
   */
  hover: { row: number; to?: number; from: 'table' | 'curve' | 'lookup' } | null;
  /** A lane pair drawn beside the curve: its half-width in curve units (offsets ±width), or null for none. */
  lanes: number | null;
}

export interface AppState {
  doc: Doc;
  /** Earlier documents, oldest first (Undo takes the last). */
  past: readonly Doc[];
  future: readonly Doc[];
  gesture: Gesture | null;
  session: Session;
  lesson: LessonState | null;
}

export const HISTORY = 200;

export function initialSession(): Session {
  return {
    time: 0,
    playing: false,
    selected: null,
    lens: { on: false, eps: 1e-3 },
    message: null,
    seq: 1,
    persistence: { saveError: null, otherTab: null, record: null },
    presenter: false,
    picked: null,
    hover: null,
    lanes: null,
  };
}

export function initialState(doc: Doc, past: readonly Doc[] = []): AppState {
  return { doc, past, future: [], gesture: null, session: initialSession(), lesson: null };
}
