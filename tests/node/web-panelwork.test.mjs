// A panel's worked solution (web/panelwork.mjs) in a DOM (linkedom), over the core's solution of
// Question 1 (orbit.shape, rp 7000 km, ra 10000 km): built only while open or when asked ahead,
// one item per step with its formula as MathML and its value, in the unit chosen for its output
// (and the core's beside it); work built ahead goes once the result it showed is out of date;
// the Symbols table lists each symbol once, in the order the steps first use it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';

await useDom();
const { createOutputRow } = await import('../../web/form.mjs');
const { createWork } = await import('../../web/panelwork.mjs');
const calc = await loadCalc();
const units = calc.units();
const spec = calc.problems().find((p) => p.id === 'orbit.shape');
const solve = () => calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000, nu_deg: 90 });

function rig() {
  const rows = new Map(spec.outputs.map((o) => [o.key, createOutputRow({ calc, units }, o, () => {})]));
  let result = solve();
  const work = createWork(calc, spec, rows, () => result);
  return { work, rows, set: (r) => { result = r; } };
}
const items = (work) => [...work.el.querySelectorAll('li.step')];

test('closed, nothing is built; opened, one item per step, formula in MathML, value and unit', () => {
  const { work } = rig();
  const r = solve();
  work.render();
  assert.equal(items(work).length, 0, 'closed: not built');
  work.open();
  const li = items(work);
  assert.equal(li.length, r.steps.length);
  assert.equal(li[0].querySelector('h4').textContent, 'Semi-major axis');
  assert.ok(li[0].querySelector('.formula math'), 'the formula is MathML');
  assert.equal(li[0].querySelector('.answer').textContent, 'Semi-major axis = 8500.000 km');
  // Symbols: each once, in the order the steps first use them; a, r_a, r_p first (step 1).
  const symbols = [...work.el.querySelectorAll('tr[data-symbol]')].map((tr) => tr.dataset.symbol);
  assert.deepEqual(symbols.slice(0, 3), ['a', 'r_a', 'r_p']);
  assert.equal(new Set(symbols).size, symbols.length);
  const glossary = new Set(calc.glossary().map((g) => g.tex));
  const used = [...new Set(r.steps.flatMap((s) => s.symbols ?? []))].filter((t) => glossary.has(t));
  assert.deepEqual(symbols, used);
});

test('a unit chosen for an output shows in its step, the core’s unit beside it', () => {
  const { work, rows } = rig();
  work.open();
  rows.get('a_km').setUnit('m');
  work.render();
  const a = items(work)[0].querySelector('.answer').textContent;
  assert.equal(a, 'Semi-major axis = 8500000 m (8500.000 km, the unit of the numbers above)');
});

test('work built ahead while closed stays for its result and goes when the result changes; drop() forgets it', () => {
  const { work, set } = rig();
  work.render(true);
  assert.equal(items(work).length, 14, 'built ahead, closed');
  work.render();
  assert.equal(items(work).length, 14, 'still its result');
  set(calc.solve('orbit.shape', { rp_km: 7000, ra_km: 12000, nu_deg: 90 }));
  work.render();
  assert.equal(items(work).length, 0, 'out of date: gone');
  work.render(true);
  assert.equal(items(work).length, 14);
  work.drop();
  assert.equal(items(work).length, 0);
  assert.equal(work.el.querySelectorAll('tr[data-symbol]').length, 0, 'the symbols too');
  set(null);
  work.open();
  assert.equal(items(work).length, 0, 'no result, no work');
});
