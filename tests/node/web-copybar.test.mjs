// A panel's copy bar (web/copybar.mjs) in a DOM (linkedom) with a clipboard that keeps what it is
// given: each button puts the rows on screen as CSV, Markdown or LaTeX (web/export.mjs), says so
// on the button, and refuses while the inputs have an error; the full-precision box is read.
import test from 'node:test';
import assert from 'node:assert/strict';
import { useDom } from './helpers.mjs';

await useDom();
const { copyBar, copyButtons } = await import('../../web/copybar.mjs');
const { toCSV, toMarkdown, toLatex } = await import('../../web/export.mjs');
let clip = null;
Object.defineProperty(globalThis, 'navigator', { configurable: true, value: { clipboard: { writeText: async (t) => { clip = t; } } } });

const rows = [['Eccentricity e', '0.1765', ''], ['Period T', '8802.42', 's']];
const model = { columns: [{ label: 'Quantity' }, { label: 'Value', numeric: true }, { label: 'Unit' }], rows };
const click = async (b) => { b.dispatchEvent(new Event('click')); await new Promise((r) => setTimeout(r, 0)); };

test('each format’s button copies the rows as that table, and says Copied', async () => {
  let ready = true;
  const bar = copyBar('Orbit shape', () => rows, () => ready);
  assert.equal(bar.el.getAttribute('aria-label'), 'Copy the results of Orbit shape');
  for (const [fmt, fn] of [['csv', toCSV], ['markdown', toMarkdown], ['latex', toLatex]]) {
    const b = bar.el.querySelector(`[data-copy="${fmt}"]`);
    clip = null;
    await click(b);
    assert.equal(clip, fn(model), fmt);
    assert.equal(b.textContent, 'Copied');
  }
  assert.match(clip, /Eccentricity e/);
  ready = false;
  clip = null;
  const csv = bar.el.querySelector('[data-copy="csv"]');
  await click(csv);
  assert.equal(clip, null, 'nothing copied');
  assert.equal(csv.textContent, 'Fix the inputs first');
});

test('the full-precision box is what full() reads', () => {
  const bar = copyBar('x', () => [], () => true);
  const box = bar.el.querySelector('[data-full-precision]');
  assert.ok(!bar.full(), 'unticked');
  box.checked = true;
  assert.equal(bar.full(), true);
});

test('the homework tables’ buttons (no ready test) copy their model as it is when clicked', async () => {
  let model = { columns: [{ label: 'Site' }, { label: 'Latitude', numeric: true }], rows: [['Kourou', '5.2']] };
  const [csv, md, tex] = copyButtons(() => model);
  assert.deepEqual([csv, md, tex].map((b) => b.dataset.copy), ['csv', 'markdown', 'latex']);
  model = { ...model, rows: [...model.rows, ['Baikonur', '45.9']] };
  await click(md);
  assert.equal(clip, toMarkdown(model));
  assert.match(clip, /Baikonur/);
});
