// The page's wasm in two modules (issue 22, point 4: the solar system's kernels load only when a
// part that needs them is built): build/wasm/apsis_split lists every problem but has no solver
// for the solar system's (orbit.moid, orbit.ephemeris, the Interplanetary chapter's) and no solar
// kernels; build/wasm/apsis_solar has those alone (CMakeLists.txt; core/catalog/problem.hpp
// APSIS_SOLAR_SOLVER; wasm/facade.mjs loadSolar). Checked here against the whole module
// (apsis_single, what the CLI and the other tests use): the same catalogue, and the same answers
// for every problem's example and for the solar kernels.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadCalc, root } from './helpers.mjs';
import { createApsisFrom } from '../../wasm/facade.mjs';
import firstFactory from '../../build/wasm/apsis_split.mjs';
import solarFactory from '../../build/wasm/apsis_solar.mjs';

const bytes = (name) => readFileSync(join(root, 'build/wasm', `${name}.wasm`));
const firstBytes = bytes('apsis_split'), solarBytes = bytes('apsis_solar');
let loads = 0;
const pageCalc = (solar = () => { loads++; return solarFactory({ wasmBinary: solarBytes }); }) =>
  createApsisFrom(firstFactory, { wasmBinary: firstBytes }, null, { solar });
const whole = await loadCalc();
const SOLAR = ['orbit.moid', 'orbit.ephemeris', 'transfer.departure', 'transfer.capture', 'maneuver.flyby', 'transfer.interplanetary', 'transfer.porkchop'];

test('the first module lists every problem, and lacks exactly the solar system\'s solvers', async () => {
  const calc = await pageCalc();
  assert.deepEqual(calc.problems(), whole.problems());
  const waiting = calc.problems().map((p) => p.id).filter((id) => calc.needsSolar(id));
  assert.deepEqual(waiting.sort(), [...SOLAR].sort());
  // Every Interplanetary problem is among them.
  for (const p of whole.problems().filter((x) => x.topic === 'interplanetary')) assert.ok(waiting.includes(p.id), p.id);
  assert.equal(calc.needsSolar(), true, 'the solar kernels wait too');
  assert.equal(whole.needsSolar('orbit.moid'), false, 'the whole module needs nothing more');
  assert.equal(whole.needsSolar(), false);
  // Before the second module is in: a solve says so, a kernel says what to call.
  const r = calc.solve('orbit.moid', whole.problems().find((p) => p.id === 'orbit.moid').example);
  assert.equal(r.ok, false);
  assert.match(r.error.message, /orbit\.moid is solved by the solar-system module, which is not loaded yet/);
  assert.throws(() => calc.kernels.solarOrbit('earth', 2451545, 8), /solarOrbit is in the solar-system module.*loadSolar/);
  assert.throws(() => calc.kernels.porkchop({ to: 'mars', dep_jd: [2460000], arr_jd: [2460200] }), /porkchopGrid is in the solar-system module/);
  // The first module's own problems solve without it.
  assert.equal(calc.solve('orbit.shape', whole.problems()[0].example).ok, true);
});

test('with the second module loaded, every problem\'s example solves as the whole module solves it', async () => {
  loads = 0;
  const calc = await pageCalc();
  await Promise.all([calc.loadSolar(), calc.loadSolar()]);
  await calc.loadSolar();
  assert.equal(loads, 1, 'the second module is made once');
  assert.equal(calc.needsSolar('transfer.porkchop'), false);
  assert.equal(calc.needsSolar(), false);
  for (const p of whole.problems()) {
    const a = calc.solve(p.id, p.example), b = whole.solve(p.id, p.example);
    assert.equal(a.ok, true, `${p.id}: ${a.error?.message}`);
    assert.deepEqual(a, b, `${p.id} differs between the page's modules and the whole one`);
  }
  // A bad input is refused the same way by either.
  assert.deepEqual(calc.solve('transfer.capture', { body: 'mars', vinf_kms: -1 }), whole.solve('transfer.capture', { body: 'mars', vinf_kms: -1 }));
  // The solar kernels: the same numbers.
  const jd = 2446470.5;
  assert.deepEqual(calc.kernels.solarOrbit('halley', jd, 64), whole.kernels.solarOrbit('halley', jd, 64));
  assert.deepEqual(calc.kernels.solarPositions(['earth', 'mars', 'halley'], jd), whole.kernels.solarPositions(['earth', 'mars', 'halley'], jd));
  assert.deepEqual(calc.kernels.solarElements('halley', jd), whole.kernels.solarElements('halley', jd));
  assert.deepEqual(calc.kernels.earthDistances('halley', [jd, jd + 30]), whole.kernels.earthDistances('halley', [jd, jd + 30]));
  const grid = { from: 'earth', to: 'mars', dep_jd: [2460570, 2460590, 2460610], arr_jd: [2460780, 2460800], alt1_km: 300 };
  const g = calc.kernels.porkchop(grid);
  assert.equal(g.ok, true);
  assert.deepEqual(g, whole.kernels.porkchop(grid));
  assert.ok(g.c3.every((c) => c > 5 && c < 100), `C3 ${[...g.c3]}`);
  // The first module's kernels still answer.
  assert.deepEqual(calc.kernels.keplerE([1, 2], [0.5, 0.9]), whole.kernels.keplerE([1, 2], [0.5, 0.9]));
});

test('the second module lists the solar system\'s problems as the first lists them', async () => {
  const m = await solarFactory({ wasmBinary: solarBytes });
  const calc = await createApsisFrom(async () => m, {});
  // Its own catalogue (the same wire as the first's) holds those seven alone, the same rows.
  const own = calc.problems();
  assert.deepEqual(own.map((p) => p.id).sort(), [...SOLAR].sort());
  for (const p of own) assert.deepEqual(p, whole.problems().find((x) => x.id === p.id), p.id);
  for (const id of SOLAR) assert.equal(m.solvesHere(id), true, id);
  assert.equal(m.solvesHere('orbit.shape'), false);
});

test('a second module that fails to load is reported, and asked for again next time', async () => {
  let tries = 0;
  const calc = await pageCalc(() => { tries++; return Promise.reject(new Error('apsis-solar.js did not load')); });
  await assert.rejects(calc.loadSolar(), /apsis-solar\.js did not load/);
  await assert.rejects(calc.loadSolar(), /apsis-solar\.js did not load/);
  assert.equal(tries, 2);
  assert.equal(calc.needsSolar('orbit.ephemeris'), true);
  const none = await createApsisFrom(firstFactory, { wasmBinary: firstBytes });
  await assert.rejects(none.loadSolar(), /no solar-system module to load/);
});
