// The drawings' context (web/appcontext.mjs) over the core: a central body's length and time
// units (AU and days around the Sun, km and s around the Earth), the catalogue's orbits, an orbit
// solved under the page's preset of the moment, a panel's orbit sent to the drawing (named,
// numbered, its given points marked), and the site list's change told to every part.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createAppContext } from '../../web/appcontext.mjs';
import { loadCalc } from './helpers.mjs';

const calc = await loadCalc();
const units = calc.units();
const specs = new Map(calc.problems().map((p) => [p.id, p]));

function rig() {
  const log = [];
  let preset = 'course';
  const parts = [{ update: (c) => log.push(['update', c]) }, {}];
  const app = createAppContext(calc, units, specs, {
    preset: () => preset, changed: () => log.push(['changed']), need: async (k) => log.push(['need', k]), parts: () => parts.values(),
  });
  return { app, log, setPreset: (p) => { preset = p; } };
}

test('units of a central body, the catalogue’s orbits and sites, a body’s constants', () => {
  const { app } = rig();
  assert.equal(app.lengthUnit('sun').id, 'AU');
  assert.equal(app.lengthUnit('earth').id, 'km');
  assert.equal(app.timeUnit('earth').id, 's');
  assert.match(app.timeUnit('sun').id, /^(d|day|days)$/);
  assert.equal(app.timeUnit('sun').factor, 86400);
  assert.deepEqual(app.catalogueOrbits('sun').map((o) => o.name), calc.orbits().filter((o) => o.body === 'sun').map((o) => o.name));
  assert.equal(app.body('earth').radius_km, calc.bodies().find((b) => b.id === 'earth').radius_km);
  const n = app.sites().length;
  assert.equal(n, calc.sites().length);
  app.customSites.push({ id: 'mine', name: 'Mine', lat_deg: 10, lon_deg: 20 });
  assert.equal(app.sites().length, n + 1);
  assert.equal(app.outputDigits('orbit.shape', 'e'), specs.get('orbit.shape').outputs.find((o) => o.key === 'e').digits);
});

test('an orbit is solved under the page’s preset of the moment, at its ν or another', () => {
  const { app, setPreset } = rig();
  const o = { name: 'Q1', body: 'earth', def: { rp_km: 7000, ra_km: 10000 }, nu_deg: 90 };
  const a = app.solveOrbit(o);
  assert.equal(a.constants.preset, 'course');
  assert.equal(a.outputs.r_km, calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000, nu_deg: 90, constants: 'course' }).outputs.r_km);
  assert.equal(app.solveOrbit(o, 0).outputs.r_km, 7000, 'at periapsis');
  setPreset('precise');
  assert.equal(app.solveOrbit(o).constants.preset, 'precise');
  assert.equal(app.solveOrbit({ ...o, nu_deg: undefined }).outputs.r_km, undefined, 'no ν, no position');
});

test('a panel’s orbit goes to the drawing: the drawing built first, named, numbered, its points marked', async () => {
  const { app, log } = rig();
  const spec = specs.get('orbit.two_points');
  const inputs = { ...spec.example };
  const result = calc.solve(spec.id, inputs);
  assert.ok(result.ok, JSON.stringify(result.error));
  await app.addOrbit(spec, result, inputs);
  await app.addOrbit(spec, result, inputs);
  assert.deepEqual(log, [['need', 'plot:orbit'], ['changed'], ['need', 'plot:orbit'], ['changed']]);
  assert.deepEqual(app.orbits.map((o) => o.name), [spec.title, `${spec.title} 2`]);
  const [o] = app.orbits;
  assert.deepEqual(o.def, { p_km: result.outputs.p_km, e: result.outputs.e });
  assert.deepEqual(o.marks, [{ name: 'point 1', nu_deg: inputs.nu1_deg }, { name: 'point 2', nu_deg: inputs.nu2_deg }]);
  // The orbit drawn is the panel's: at point 1's ν the drawing's solve gives the r₁ typed, and r₂ at ν₂.
  assert.ok(Math.abs(app.solveOrbit(o, inputs.nu1_deg).outputs.r_km - inputs.r1_km) < 1e-6 * inputs.r1_km);
  assert.ok(Math.abs(app.solveOrbit(o, inputs.nu2_deg).outputs.r_km - inputs.r2_km) < 1e-6 * inputs.r2_km);
  app.sitesChanged();
  assert.deepEqual(log.slice(-2), [['update', 'sites'], ['changed']]);
});
