// A panel's results as shown (web/panelresults.mjs), over the core's solutions: rounding noise
// shows as 0, a twin output (one label, one value) shows once, the "Constants:" line names the
// preset, the body and each constant, marks a typed override and says when the panel's own
// preset is not the page's; the year note's figures.
import test from 'node:test';
import assert from 'node:assert/strict';
import { shownValues, yearText, describeConstants } from '../../web/panelresults.mjs';
import { loadCalc } from './helpers.mjs';

const calc = await loadCalc();
const spec = (id) => calc.problems().find((p) => p.id === id);

test('a twin output shows once: launch.initial_conditions’ two inclinations under one label', () => {
  const s = spec('launch.initial_conditions');
  const r = calc.solve(s.id, s.example);
  assert.ok(r.ok);
  const twins = s.outputs.filter((o) => o.label === 'Inclination i');
  assert.equal(twins.length, 2);
  const shown = new Map(shownValues(s.outputs, r.outputs));
  assert.equal(shown.get(twins[0].key), r.outputs[twins[0].key]);
  assert.equal(shown.get(twins[1].key), undefined, 'the second is hidden');
  // Every other output shows its value as the core gave it, but rounding noise: this example's
  // core result has one (a value of 9.09e-13 beside thousands in its dimension), shown as 0.
  const noise = [];
  for (const o of s.outputs) {
    const v = r.outputs[o.key];
    if (twins.includes(o) || typeof v !== 'number') continue;
    const top = Math.max(...s.outputs.filter((x) => x.dimension === o.dimension).map((x) => Math.abs(r.outputs[x.key] ?? 0)));
    if (o.dimension !== 'none' && Math.abs(v) < 1e-9 * top) { noise.push(o.key); assert.equal(shown.get(o.key), 0, o.key); } else assert.equal(shown.get(o.key), v, o.key);
  }
  assert.ok(noise.length >= 1, 'the example has its noise');
});

test('a value nine orders below the largest of its dimension shows as 0; a pure number is never rounded away', () => {
  const outs = [{ key: 'r_km', dimension: 'length', label: 'r' }, { key: 'alt_km', dimension: 'length', label: 'h' }, { key: 'e', dimension: 'none', label: 'e' }, { key: 'x', dimension: 'none', label: 'x' }];
  assert.deepEqual(shownValues(outs, { r_km: 6373, alt_km: 9.09e-13, e: 1e-15, x: 5 }), [['r_km', 6373], ['alt_km', 0], ['e', 1e-15], ['x', 5]]);
  assert.deepEqual(shownValues(outs, { r_km: 6373, alt_km: 1e-3 }), [['r_km', 6373], ['alt_km', 1e-3], ['e', undefined], ['x', undefined]], 'absent outputs hide');
});

test('the constants line: the preset and body, each constant to ten digits, a typed one marked, a panel’s own preset', () => {
  const r = calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000, constants: 'course' });
  const c = r.constants;
  const line = describeConstants(c, 'course');
  assert.equal(line, `Constants: course preset, ${c.body}: μ = ${c.mu_km3s2} km³/s², R = ${c.radius_km} km.`);
  const own = calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000, constants: 'precise', mu_km3s2: 398600 });
  const text = describeConstants(own.constants, 'course', (id) => `“${id}”`);
  assert.match(text, /^Constants: precise preset, earth: μ = 398600 km³\/s² \(typed here\), R = 6378\.137 km\./);
  assert.match(text, /This panel's own choice overrides the page's “course”\.$/);
  assert.equal(describeConstants(null, 'course'), '');
});

test('the year note: the Julian year of the core’s units, 0.068% longer than 365 days', () => {
  const yr = calc.units().time.find((u) => u.id === 'yr');
  assert.equal(yr.factor, 365.25 * 86400);
  assert.match(yearText(yr), /^A year here is the Julian year: 365\.25 days of 86400 s\. A year of 365 days gives values 0\.068% larger/);
});
