/**
 * Import JSON, the exports, Copy link and the message's offers: the buttons that move a document in or out
 * of the app. A refused import changes nothing and says why in a teacher's words.
 */
import { cssAnimation, documentJson, fileName, tableCsv } from '../derive/exports.js';
import { withFittedView } from '../model/curve.js';
import { MAX_DOCUMENT_CHARS, parseDocument } from '../model/parse.js';
import { shareLink } from '../platform/address.js';
import { download } from '../platform/download.js';
import { byId, type AppContext } from './context.js';

export interface PngExport {
  /** Renders the curve canvas with its legend into a PNG, at least 1920 px wide. */
  (): Promise<Blob | null>;
}

export function mountFiles(ctx: AppContext, png: PngExport): void {
  const { store } = ctx;
  const say = (text: string, tone: 'error' | 'ok' = 'ok') => store.dispatch({ type: 'message', text, tone });
  const doc = () => store.getState().doc;

  const exportJson = () => download(fileName(doc(), 'json'), documentJson(doc()), 'application/json');
  byId('export-json').addEventListener('click', exportJson);
  // At the table's 4 decimals; Shift+click for every digit.
  byId('export-csv').addEventListener('click', (e) => download(fileName(doc(), 'csv'), tableCsv(ctx.derive(doc()).table, e.shiftKey), 'text/csv'));
  byId('export-css').addEventListener('click', () => download(fileName(doc(), 'css'), cssAnimation(ctx.derive(doc())), 'text/css'));
  byId('export-png').addEventListener('click', () => {
    void png().then((blob) => (blob ? download(fileName(doc(), 'png'), blob) : say('The canvas could not be turned into a PNG.', 'error')));
  });

  const input = byId<HTMLInputElement>('import-json');
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    const refuse = (why: string) => say(`Import refused: ${why} Your document is unchanged.`, 'error');
    if (file.size > MAX_DOCUMENT_CHARS) { refuse(`${file.name} is ${Math.round(file.size / 1000)} kB, more than the ${MAX_DOCUMENT_CHARS / 1000} kB a document may be.`); return; }
    file.text().then((text) => {
      const parsed = parseDocument(text);
      if (!parsed.ok) { refuse(parsed.error); return; }
      store.dispatch({
        type: 'load', doc: withFittedView(parsed.doc),
        message: `Imported ${file.name} (Undo brings back what you had).${parsed.note ? ` ${parsed.note}` : ''}`,
      });
    }, () => refuse('the file could not be read.'));
  });

  byId('copy-link').addEventListener('click', () => {
    const s = store.getState();
    const step = s.lesson?.step ?? null;
    void shareLink(s.doc, step).then(({ url }) => {
      if (!url) {
        say(`This document is too large for a link (${s.doc.keyframes.length} keyframes): share it with Export JSON instead.`, 'error');
        return;
      }
      const copied = step ? `Link copied: it opens step ${step} of the lesson.` : 'Link copied: it opens this exact document.';
      const clip = navigator.clipboard;
      if (!clip) { say(`Copy this link: ${url}`); return; }
      clip.writeText(url).then(() => say(copied), () => say(`Copy this link: ${url}`));
    });
  });

  byId('message-offer').addEventListener('click', (e) => {
    const offer = (e.currentTarget as HTMLElement).dataset.offer;
    if (offer === 'exportJson') exportJson();
    else if (offer === 'takeOtherTab') store.dispatch({ type: 'takeOtherTab' });
    else if (offer === 'undo') store.dispatch({ type: 'undo' });
    else if (offer === 'downloadRecord') {
      // The stored record as it was (unreadable, damaged, or before its repair), byte for byte.
      const record = store.getState().session.persistence.record;
      if (record) download(record.name, record.text, 'text/plain');
    }
  });
  byId('save-error-export').addEventListener('click', exportJson);
}
