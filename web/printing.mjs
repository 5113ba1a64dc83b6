// Printing: "Print this question" (one panel), "Print handout" (the questions and chapters the
// reader picks in a dialog) and, for every print, which panels and blocks are kept whole on a
// page. web/style.css (@media print) reads the attributes set here: body[data-print-one] with
// the panel's [data-print-one], body[data-print-pick] with each picked panel's or chapter's
// [data-print-pick], and [data-print-whole] on the parts short enough to keep on one page.
import { h } from './dom.mjs';

// The printed page's height in CSS px inside the print stylesheet's 12 mm margins: Letter's
// (11 in = 1056 px), the shorter of Letter and A4.
const PAGE_H = 966;
// A part is kept whole when it takes at most this much of a page: a longer one kept whole would
// leave the rest of the page before it blank (page 1 held only the header, as the first panel,
// taller than a page, was pushed to page 2).
const WHOLE = 0.6;

/** The height a part takes on paper, in CSS px, from its screen box. Measured on this page's 40
 *  panels and blocks, their printed height (print media at A4's 703 px) is 0.58–0.92 of their
 *  height on a 1280 px screen (a 980 px column) and 0.29–0.66 on a 390 px phone: the work is in
 *  one column on screen and in two on paper, the type 11 pt there. The ratio grows with the
 *  screen's column about linearly; a tenth more keeps the estimate on the safe side (too tall a
 *  guess only lets a part break between its steps). */
function paperHeight(el) {
  const r = el.getBoundingClientRect();
  const ratio = Math.min(0.95, Math.max(0.4, 0.41 + 0.00048 * (r.width - 370)));
  return r.height * ratio * 1.1;
}

/** Marks the panels and blocks under root that fit in about half a page [data-print-whole]: the
 *  print keeps those whole and lets the longer ones break between their steps. It measures the
 *  screen's layout, so it runs before printing (beforeprint), with the worked solutions open. */
export function markWholeParts(root) {
  for (const el of root.querySelectorAll('.panel, .block')) {
    if (paperHeight(el) <= WHOLE * PAGE_H) el.dataset.printWhole = '';
    else delete el.dataset.printWhole;
  }
}

/** Sets `attr` on body and on each element of els until printing ends, then prints. */
function printMarked(attr, els) {
  const key = attr.replace(/-(.)/g, (_, c) => c.toUpperCase()).replace(/^data(.)/, (_, c) => c.toLowerCase());
  for (const el of [document.body, ...els]) el.dataset[key] = '';
  const done = () => {
    for (const el of document.querySelectorAll(`[${attr}]`)) delete el.dataset[key];
    removeEventListener('afterprint', done);
  };
  addEventListener('afterprint', done);
  print();
}

/** Prints one panel: body[data-print-one] (style.css) hides the rest until printing ends. */
export function printOnly(el) {
  printMarked('data-print-one', [el]);
}

/** The "Print handout" dialog: the homework's questions (checked) and the chapters (each whole),
 *  a Print and a Cancel button. questions: [{ key, label }]; chapters: [{ id, title }];
 *  build(keys, chapterIds) builds those parts and resolves to [elements to print]. Returns
 *  { el, open() }: open() shows it as a modal dialog (Escape closes it, the focus stays in it). */
export function handoutDialog({ questions, chapters, build }) {
  const box = (name, value, label, checked) => h('label', { class: 'pick' }, h('input', { type: 'checkbox', name, value, checked }), ` ${label}`);
  const note = h('p', { class: 'error', role: 'alert', hidden: true, text: 'Choose at least one question or chapter.' });
  const form = h('form', { method: 'dialog' },
    h('h2', { id: 'print-pick-title', text: 'Print a handout' }),
    h('p', { text: 'Each question prints with its results and worked solution; a chapter prints whole, with its tables and drawings.' }),
    h('fieldset', null, h('legend', { text: 'Homework questions' }), questions.map((q) => box('question', q.key, q.label, true))),
    h('fieldset', null, h('legend', { text: 'Chapters' }), chapters.map((c) => box('chapter', c.id, c.title, false))),
    note,
    h('div', { class: 'buttons' },
      h('button', { type: 'submit', value: 'print', text: 'Print' }),
      h('button', { type: 'button', text: 'Cancel', onclick: () => el.close() })));
  const el = h('dialog', { class: 'print-pick noprint', 'aria-labelledby': 'print-pick-title' }, form);
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    const picked = (name) => [...form.querySelectorAll(`input[name=${name}]:checked`)].map((i) => i.value);
    const keys = picked('question'), ids = picked('chapter');
    note.hidden = keys.length + ids.length > 0;
    if (!note.hidden) return;
    el.close();
    printMarked('data-print-pick', await build(keys, ids));
  });
  return { el, open() { note.hidden = true; el.showModal(); } };
}
