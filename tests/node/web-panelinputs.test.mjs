// A panel's inputs (web/panelinputs.mjs over web/form.mjs' fields) in a DOM (linkedom), over the
// core's schema and units: reading them converts every number to the core's unit (the unit menu
// says which the reader typed in), leaves out what is not given, and names the first field that
// cannot be read; the core then solves what was read. Typing into one of a pair clears the other
// and brings it back when emptied.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';

await useDom();
const { createField } = await import('../../web/form.mjs');
const { readInputs, inputPairs } = await import('../../web/panelinputs.mjs');
const calc = await loadCalc();
const units = calc.units();
const spec = (id) => calc.problems().find((p) => p.id === id);

function fieldsOf(s) {
  return new Map(s.inputs.map((ins) => [ins.key, createField({ calc, units }, s.id, ins, s.example, (t) => t)]));
}

test('the collector converts each number from the unit chosen to the core’s, and the core solves it', () => {
  const s = spec('orbit.shape');
  const fields = fieldsOf(s);
  assert.deepEqual(readInputs(fields).inputs, { rp_km: 7000, ra_km: 10000, nu_deg: 90, constants: 'course' }, 'the example as it opens');
  fields.get('rp_km').set('7000000', 'm');
  const AU = units.length.find((u) => u.id === 'AU').factor;
  fields.get('ra_km').set('0.001', 'AU');
  const { inputs } = readInputs(fields);
  assert.equal(inputs.rp_km, 7000);
  assert.equal(inputs.ra_km, 0.001 * AU);
  const r = calc.solve('orbit.shape', inputs);
  assert.ok(r.ok);
  assert.equal(r.outputs.rp_km, 7000);
  // The permalink's text keeps the unit typed in.
  assert.equal(fields.get('rp_km').state(), '7000000~m');
});

test('the collector names the first field it cannot read, with the field’s label', () => {
  const s = spec('orbit.shape');
  const fields = fieldsOf(s);
  fields.get('ra_km').set('ten thousand');
  const { error } = readInputs(fields);
  assert.equal(error.input, 'ra_km');
  assert.match(error.message, /^Apoapsis radius r_a /);
  fields.get('rp_km').set('');
  fields.get('ra_km').set('10000');
  fields.get('e').set('0.1');
  assert.deepEqual(Object.keys(readInputs(fields).inputs).sort(), ['constants', 'e', 'nu_deg', 'ra_km'], 'an optional field left empty is not sent');
  // A required field: orbit.two_points needs its two anomalies.
  const t = fieldsOf(spec('orbit.two_points'));
  const required = spec('orbit.two_points').inputs.find((i) => !i.optional && i.kind === 'number');
  t.get(required.key).set('');
  assert.deepEqual(readInputs(t).error, { input: required.key, message: `${required.label} is required.` });
});

test('typing into one of a pair clears the other and says so; emptying it brings the other back', () => {
  const s = spec('transfer.hohmann');
  const fields = fieldsOf(s);
  const pairs = inputPairs(s, fields);
  const r1 = fields.get('r1_km'), alt1 = fields.get('alt1_km');
  r1.set('7000');
  alt1.set('');
  alt1.set('400');
  pairs.typed('alt1_km');
  assert.equal(r1.text(), '', 'the radius is cleared');
  assert.equal(pairs.note.hidden, false);
  assert.match(pairs.note.textContent, /^Initial orbit radius r_1 was cleared: it and initial orbit altitude h_1 give the same thing/);
  alt1.set('');
  pairs.typed('alt1_km');
  assert.equal(r1.text(), '7000', 'the radius comes back');
  assert.equal(pairs.note.hidden, true);
  const alt2 = fields.get('alt2_km').text();
  assert.notEqual(alt2, '');
  assert.equal(fields.get('r2_km').text(), '');
  pairs.typed('r2_km');
  assert.equal(fields.get('alt2_km').text(), alt2, 'r2 emptied with nothing cleared before: the altitude stays');
});
