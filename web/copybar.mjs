// A panel's copy bar (web/form.mjs): its results as one table in CSV, Markdown or LaTeX
// (web/export.mjs) on the clipboard, the rows on screen, as shown or at full precision; the
// same buttons under the homework tables (web/table.mjs).
// Tested in Node (tests/node/web-copybar.test.mjs).
import { h, copyText, flash } from './dom.mjs';
import { toCSV, toMarkdown, toLatex } from './export.mjs';

/** The Copy CSV, Copy Markdown and Copy LaTeX buttons of a table: model() its export model
 *  (web/export.mjs); ready() false while there is nothing to copy (the button says so). Also the
 *  homework tables' (web/table.mjs). */
export function copyButtons(model, ready = () => true) {
  return [['CSV', toCSV], ['Markdown', toMarkdown], ['LaTeX', toLatex]].map(([fmt, fn]) => {
    const b = h('button', { type: 'button', class: 'small', 'data-copy': fmt.toLowerCase(), text: `Copy ${fmt}`,
      onclick: async () => flash(b, !ready() ? 'Fix the inputs first' : (await copyText(fn(model()))) ? 'Copied' : 'Copy failed') });
    return b;
  });
}

/** title: the problem's; rows(): [[quantity, value, unit], …] as copied; ready(): false while
 *  the inputs have an error (nothing to copy). Returns { el, full() } (full: the box is ticked). */
export function copyBar(title, rows, ready) {
  // Copying gives what the table shows (1855.29), or every digit when this box is ticked.
  const fullBox = h('input', { type: 'checkbox', 'data-full-precision': '', 'aria-label': 'Copy at full precision' });
  const model = () => ({ columns: [{ label: 'Quantity' }, { label: 'Value', numeric: true }, { label: 'Unit' }], rows: rows() });
  const el = h('div', { class: 'toolbar noprint copy-results', role: 'toolbar', 'aria-label': `Copy the results of ${title}` },
    copyButtons(model, ready), h('label', { class: 'full-precision' }, fullBox, ' full precision'));
  return { el, full: () => fullBox.checked };
}
