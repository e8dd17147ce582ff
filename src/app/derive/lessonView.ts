/**
 * What the page shows of a lesson step, as data the views can draw: its title, its controls (how they look;
 * the lesson module knows what they do), its text and what the curve canvas draws.
 */
import type { SampleTable } from 'arcpace';
import type { Block } from './text.js';

/** What the curve canvas draws in a step. */
export interface CurveOverlay {
  /** Draw only the table's first `rows` samples (null: all). */
  rows: number | null;
  /** Join the drawn samples by their chords. */
  chords: boolean;
  watsons: 'both' | 'segment' | 'none';
  lookup: boolean;
  ticks: boolean;
}

export interface ButtonLook { label: string; pressed?: boolean; disabled?: boolean; id?: string }

export type ControlLook =
  /** `prompt`: a question shown before the buttons (the Predict prompt). */
  | { kind: 'buttons'; label: string; buttons: ButtonLook[]; prompt?: string }
  | { kind: 'slider'; id: string; label: string; min: number; max: number; step?: number; value: number };

export interface LessonView {
  step: number;
  count: number;
  title: string;
  /** The views the step needs, for the page's layout ('playback', 'profile', 'table', 'lookup'). */
  show: string;
  /** The figures it shows beside them: any of 'magnifier', 'chart'. */
  figures: string;
  overlay: CurveOverlay;
  controls: ControlLook[];
  blocks: Block[];
  /** The table the Sample table shows instead of the document's. */
  table: SampleTable | null;
  /** Its Normalized column as the lecture prints it (shown instead of the table's own), or null. */
  normalized: readonly number[] | null;
  /** Rows revealed (the row-by-row step), or null for all. */
  rowLimit: number | null;
}
