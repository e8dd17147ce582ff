/**
 * Text with numbers in it, as data: what the lesson and the captions say. A number is tagged with a key
 * (rendered as <output data-k="key">, which tests and the curious can read); a view renders it as text only,
 * never as HTML.
 */

/**
 * A number the reader can scrub: drawn as a slider in the text (role "slider", arrow keys and drag). `id`
 * names it for the lesson step, which says what a new value does (an Action); `min`, `max` and `step` are
 * its range and its keyboard step.
 */
export interface Scrub { id: string; label: string; min: number; max: number; step: number; value: number }

/** A piece of text, a number tagged with a key, or a tagged number the reader can scrub. */
export type Part = string | { k: string; v: string; scrub?: Scrub };

export type Block =
  | { p: Part[] }
  | { head: string[]; rows: Part[][]; caption?: string; highlight?: number }
  | { note: Part[] }
  /** A formula set on its own lines; `current` marks the line that applies now. */
  | { lines: Part[][]; current?: number; caption?: string };

export const K = (k: string, v: string): Part => ({ k, v });
/** A tagged number that is also a slider in the text. */
export const S = (k: string, v: string, scrub: Scrub): Part => ({ k, v, scrub });

/** The plain text of some parts (what a screen reader or a test reads). */
export const plainText = (parts: Part[]): string => parts.map((p) => (typeof p === 'string' ? p : p.v)).join('');
