/**
 * Text with numbers in it, as data: what the lesson and the captions say. A number is tagged with a key
 * (rendered as <output data-k="key">, which tests and the curious can read); a view renders it as text only,
 * never as HTML.
 */

/** A piece of text, or a number tagged with a key. */
export type Part = string | { k: string; v: string };

export type Block =
  | { p: Part[] }
  | { head: string[]; rows: Part[][]; caption?: string; highlight?: number }
  | { note: Part[] }
  /** A formula set on its own lines; `current` marks the line that applies now. */
  | { lines: Part[][]; current?: number; caption?: string };

export const K = (k: string, v: string): Part => ({ k, v });

/** The plain text of some parts (what a screen reader or a test reads). */
export const plainText = (parts: Part[]): string => parts.map((p) => (typeof p === 'string' ? p : p.v)).join('');
