/**
 * The address bar: the ?doc= share link (read at start, kept up to date after edits) and the #lesson/N step.
 */
import { encodeForUrl } from '../model/parse.js';
import type { Doc } from '../model/doc.js';

/** The longest ?doc= value put in an address: servers commonly refuse requests over 8 kB. */
export const URL_DOC_LIMIT = 6000;

export const docParam = (): string | null => new URLSearchParams(location.search).get('doc');

/**
 * Whether this page was reloaded (its address is then one the app put there). Back/Forward is not: that
 * address is another document's, and it opens as a link, like any other.
 */
export function reloaded(): boolean {
  const nav = performance.getEntriesByType?.('navigation')[0] as PerformanceNavigationTiming | undefined;
  return nav?.type === 'reload';
}

/**
 * The address with `encoded` as its ?doc= (or without one when the document is too large for an address),
 * replacing the current entry. Returns the value put there, or null.
 */
export function showDocInAddress(encoded: string): string | null {
  const url = new URL(location.href);
  const fits = encoded.length <= URL_DOC_LIMIT;
  if (fits) url.searchParams.set('doc', encoded); else url.searchParams.delete('doc');
  if (url.href !== location.href) history.replaceState(history.state, '', url);
  return fits ? encoded : null;
}

/** A link that opens `doc` (null when it is too large for an address), or, in a lesson, the step. */
export async function shareLink(doc: Doc, step: number | null): Promise<{ url: string | null; length: number }> {
  const url = new URL(location.href);
  if (step !== null) {
    url.search = '';
    url.hash = `lesson/${step}`;
    return { url: url.toString(), length: 0 };
  }
  const encoded = await encodeForUrl(doc);
  if (encoded.length > URL_DOC_LIMIT) return { url: null, length: encoded.length };
  url.searchParams.set('doc', encoded);
  url.hash = '';
  return { url: url.toString(), length: encoded.length };
}

/** Goes to a lesson step by its address, so the browser's Back goes back a step. */
export function goToStep(n: number): void {
  const hash = `#lesson/${n}`;
  if (location.hash !== hash) location.hash = hash;
  else window.dispatchEvent(new HashChangeEvent('hashchange'));
}

/** Leaves the lesson's address (a new history entry without the hash). */
export function leaveLessonAddress(): void {
  if (location.hash) history.pushState(null, '', `${location.pathname}${location.search}`);
}

/** Names the step in the address without a new history entry (#lesson/12 becomes #lesson/10). */
export function nameStep(n: number): void {
  if (location.hash !== `#lesson/${n}`) history.replaceState(history.state, '', `#lesson/${n}`);
}
