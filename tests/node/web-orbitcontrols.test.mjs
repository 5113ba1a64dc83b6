// The orbit drawing's controls (web/orbitcontrols.mjs) in a DOM (linkedom), over the core: the
// add form converts the radii from the chosen unit to km and names a bad field, the core's error
// for an impossible orbit is shown, the catalogue follows the central body, and each orbit's ν
// field and Remove button report to the drawing.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';

await useDom();
const { readOrbitForm, createOrbitControls, orbitSummary } = await import('../../web/orbitcontrols.mjs');
const calc = await loadCalc();
const lengths = calc.units().length;
const AU = lengths.find((u) => u.id === 'AU').factor;
const app = {
  calc,
  lengthChoices: () => lengths,
  lengthUnit: (b) => lengths.find((u) => u.id === (b === 'sun' ? 'AU' : 'km')),
  catalogueOrbits: (b) => calc.orbits().filter((o) => o.body === b).map((o) => ({ name: o.name, body: o.body, def: { a_km: o.a_km, e: o.e }, nu_deg: 0 })),
  solveOrbit: (o, nu = o.nu_deg) => calc.solve('orbit.shape', { ...o.def, body: o.body, ...(Number.isFinite(nu) ? { nu_deg: nu } : {}) }),
};

test('the add form’s fields: radii converted to km from their unit, ν in degrees, a bad field named', () => {
  const r = readOrbitForm({ name: '  Transfer  ', rp: '1', ra: '1.524', nu: '30', unit: 'AU' }, lengths, 'sun');
  assert.deepEqual(r.orbit, { name: 'Transfer', body: 'sun', def: { rp_km: AU, ra_km: 1.524 * AU }, nu_deg: 30 });
  assert.equal(readOrbitForm({ name: '', rp: '7000', ra: '10000', nu: '0', unit: 'm' }, lengths, 'earth').orbit.def.rp_km, 7);
  assert.equal(readOrbitForm({ name: '', rp: '7000', ra: '10000', nu: '0', unit: 'km' }, lengths, 'earth').orbit.name, 'Orbit');
  assert.match(readOrbitForm({ name: 'x', rp: '7000', ra: 'far', nu: '0', unit: 'km' }, lengths, 'earth').error, /^Apoapsis radius/);
  assert.match(readOrbitForm({ name: 'x', rp: '', ra: '1', nu: '0', unit: 'km' }, lengths, 'earth').error, /^Periapsis radius/);
  assert.equal(readOrbitForm({ name: 'x'.repeat(60), rp: '7000', ra: '8000', nu: '0', unit: 'km' }, lengths, 'earth').orbit.name.length, 40);
});

function rig() {
  let body = 'earth';
  const log = [];
  const c = createOrbitControls(app, {
    body: () => body,
    pick: (b) => { log.push(['pick', b]); body = b; },
    add: (o) => log.push(['add', o]),
    remove: (o) => log.push(['remove', o.name]),
    nu: (o) => log.push(['nu', o.nu_deg]),
  }, document.createElement('div'));
  const q = (sel) => c.el.querySelector(sel);
  // (linkedom's select.value has no setter: the option is chosen by its attribute.)
  const choose = (sel, v) => { for (const o of q(sel).options) o.toggleAttribute('selected', o.value === v); assert.equal(q(sel).value, v); };
  const submit = (form) => form.dispatchEvent(new Event('submit', { cancelable: true }));
  return { c, log, q, submit, choose, setBody: (b) => { body = b; c.setBody(b); } };
}

test('submitting the form adds the solved orbit, or shows why not', () => {
  const { log, q, submit, choose } = rig();
  const form = q('form[aria-label="Add an orbit"]');
  q('[aria-label="Periapsis radius"]').value = '6778000';
  q('[aria-label="Apoapsis radius"]').value = '42164000';
  choose('[aria-label="Unit of the radii"]', 'm');
  submit(form);
  assert.deepEqual(log.at(-1)[1].def, { rp_km: 6778, ra_km: 42164 });
  choose('[aria-label="Unit of the radii"]', 'km');
  // An apoapsis below the periapsis is the core's to refuse; the form shows its message.
  q('[aria-label="Apoapsis radius"]').value = '5000';
  q('[aria-label="Periapsis radius"]').value = '7000';
  submit(form);
  const err = form.querySelector('.error');
  assert.equal(log.length, 1, 'nothing added');
  assert.equal(err.hidden, false);
  assert.equal(err.textContent, app.solveOrbit({ body: 'earth', def: { rp_km: 7000, ra_km: 5000 } }).error.message);
  q('[aria-label="True anomaly, degrees"]').value = 'ninety';
  submit(form);
  assert.match(err.textContent, /^True anomaly/);
});

test('the catalogue and the radios follow the central body; a catalogue orbit is added by name', () => {
  const { c, log, q, submit, choose, setBody } = rig();
  const names = (b) => calc.orbits().filter((o) => o.body === b).map((o) => o.name);
  const options = () => [...q('[aria-label="Catalogue orbit"]').options].map((o) => o.value);
  assert.deepEqual(options(), names('earth'));
  setBody('sun');
  assert.deepEqual(options(), names('sun'));
  assert.equal(q('input[value="sun"]').checked, true);
  assert.equal(q('input[value="earth"]').checked, false);
  choose('[aria-label="Catalogue orbit"]', names('sun')[1]);
  submit(q('form[aria-label="Add a catalogue orbit"]'));
  assert.equal(log.at(-1)[1].name, names('sun')[1]);
  q('input[value="earth"]').dispatchEvent(new Event('change'));
  assert.deepEqual(log.at(-1), ['pick', 'earth']);
  c.items([]);
  assert.match(q('.orbit-list').textContent, /No orbits around this body yet/);
});

test('an orbit’s entry: its solution in the body’s unit, its ν field checked by the core, Remove', () => {
  const { c, log, q } = rig();
  const orbit = { name: 'Question 1 orbit', body: 'earth', def: { rp_km: 7000, ra_km: 10000 }, nu_deg: 90 };
  const res = app.solveOrbit(orbit);
  c.items([c.item(orbit, res, '#1f5fbf')]);
  const li = q('.orbit-list li');
  assert.equal(orbitSummary(app, orbit, res).textContent, `e = ${res.outputs.e.toFixed(4)}, r_p = 7000.00 km, r_a = 10000.0 km, r(ν) = ${res.outputs.r_km.toPrecision(6)} km`);
  assert.match(li.textContent, /^Question 1 orbit e = 0\.1765, r_p = 7000\.00 km/);
  const nu = li.querySelector('input');
  nu.value = '120';
  nu.dispatchEvent(new Event('input'));
  assert.deepEqual(log.at(-1), ['nu', 120]);
  assert.equal(orbit.nu_deg, 120);
  nu.value = 'x';
  nu.dispatchEvent(new Event('input'));
  assert.match(li.querySelector('.error').textContent, /^ν/);
  assert.equal(orbit.nu_deg, 120, 'a bad ν is not taken');
  li.querySelector('button').dispatchEvent(new Event('click'));
  assert.deepEqual(log.at(-1), ['remove', 'Question 1 orbit']);
});
