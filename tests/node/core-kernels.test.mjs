// The single-case kernels whose results cross the boundary as embind value_objects.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createApsis } from '../../wasm/apsis.mjs';

const calc = await createApsis();

test('azimuths: Question 6, Cape Canaveral to the ISS (51.6 deg) gives 44.919 and 135.081 deg', () => {
  const a = calc.kernels.azimuths(28.397, 51.6);
  assert.deepEqual(Object.keys(a).sort(), ['ascending', 'descending']);
  assert.ok(Math.abs(a.ascending - 44.919) < 0.0006, String(a.ascending));
  assert.ok(Math.abs(a.descending - 135.081) < 0.0006, String(a.descending));
});

test('velocityTriangle: Question 5c(ii), Kourou due east to 300 km (course constants)', () => {
  const vCirc = Math.sqrt(398600 / (6380 + 300));
  const vSite = 7.27e-5 * 6371 * Math.cos((5.15518 * Math.PI) / 180);
  const t = calc.kernels.velocityTriangle(vCirc, vSite, 90);
  assert.ok(Math.abs(t.dv - 7.2634) < 0.0006);
  assert.ok(Math.abs(t.dvFixed - 7.2634) < 0.0006);
  assert.equal(t.azGround, 90);
  assert.equal(t.dvNorth, 0);  // cos 90 deg is exactly 0 in the core's degree trigonometry
});

test('elements: Curtis Example 4.3 state gives e = 0.1712 and i = 153.2 deg', () => {
  const el = calc.kernels.elements([-6045, -3490, 2500], [-3.457, 6.618, 2.533], 398600);
  assert.ok(Math.abs(el.e - 0.1712) < 5e-5);
  assert.ok(Math.abs((el.i * 180) / Math.PI - 153.2) < 0.05);
  assert.ok(Math.abs((el.raan * 180) / Math.PI - 255.3) < 0.05);
  assert.ok(Math.abs(el.p - (58310 ** 2) / 398600) < 2);
});

test('propagate (batched): Vallado Example 2-4 and its way back; a row at the centre (r = 0) is zeros', () => {
  const s0 = [1131.34, -2282.343, 6672.423, -5.64305, 4.30333, 2.42879];
  const out = calc.kernels.propagate(new Float64Array([...s0, 0, 0, 0, 1, 0, 0]), new Float64Array([2400, 60]));
  assert.ok(out instanceof Float64Array);
  assert.equal(out.length, 12);
  // Vallado (2013) Example 2-4: r = (-4219.7527, 4363.0292, -3958.7666) km, v = (3.689866, -1.916735, -6.112511) km/s.
  const want = [-4219.7527, 4363.0292, -3958.7666, 3.689866, -1.916735, -6.112511];
  want.forEach((w, k) => assert.ok(Math.abs(out[k] - w) <= (k < 3 ? 5e-5 : 5e-7), `component ${k}: ${out[k]}`));
  assert.deepEqual([...out.slice(6)], [0, 0, 0, 0, 0, 0]);
  const back = calc.kernels.propagate(out.slice(0, 6), new Float64Array([-2400]));
  s0.forEach((w, k) => assert.ok(Math.abs(back[k] - w) <= 1e-7 * Math.max(1, Math.abs(w)), `back ${k}: ${back[k]}`));
});

test('lambert (batched): Curtis Example 5.2, and the same case retrograde; a collinear row is zeros', () => {
  const r1 = [5000, 10000, 2100], r2 = [-14600, 2500, 7000];
  const out = calc.kernels.lambert(new Float64Array([...r1, ...r1]), new Float64Array([...r2, -10000, -20000, -4200]),
    new Float64Array([3600, 3600]), 398600);
  assert.equal(out.length, 12);
  // Curtis (2014) Example 5.2: v1 = (-5.9925, 1.9254, 3.2456), v2 = (-3.3125, -4.1966, -0.38529) km/s.
  const want = [-5.9925, 1.9254, 3.2456, -3.3125, -4.1966, -0.38529];
  want.forEach((w, k) => assert.ok(Math.abs(out[k] - w) <= 5e-5, `component ${k}: ${out[k]}`));
  assert.deepEqual([...out.slice(6)], [0, 0, 0, 0, 0, 0]);
  // The batch agrees with orbit.lambert row for row, retrograde included.
  const retro = calc.kernels.lambert(new Float64Array(r1), new Float64Array(r2), new Float64Array([3600]), 398600, { prograde: false });
  const s = calc.solve('orbit.lambert', { r1x_km: 5000, r1y_km: 10000, r1z_km: 2100, r2x_km: -14600, r2y_km: 2500, r2z_km: 7000,
    tof_s: 3600, mu_km3s2: 398600, prograde: false });
  assert.equal(s.ok, true);
  assert.equal(retro[0], s.outputs.v1x_kms);
  assert.equal(retro[5], s.outputs.v2z_kms);
});

// wasm/bindings.cpp keeps the batched kernels' input and output storage from call to call, and
// the facade writes into a caller's `out` array: neither may leak one call's numbers into another.
test('batched kernels: `out` is written and returned; sizes that shrink and grow give fresh results', () => {
  const M = new Float64Array([0.1, 1, 2, 3, 4, 5, 6]), e = new Float64Array([0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99]);
  const r1 = new Float64Array([5000, 10000, 2100, 7000, 0, 0, 7000, 100, 0]);
  const r2 = new Float64Array([-14600, 2500, 7000, 0, 9000, 500, -3000, 9000, 500]);
  const tof = new Float64Array([3600, 3000, 5000]);
  const cases = {
    keplerE: (out) => calc.kernels.keplerE(M, e, out),
    keplerF: (out) => calc.kernels.keplerF(M, e.map((x) => 1.1 + 3 * x), out),
    coe2rv: (out) => calc.kernels.coe2rv(new Float64Array([7000, 0.1, 0.5, 1, 2, 3, 9000, 0.3, 1, 2, 3, 4]), 398600, out),
    rv2coe: (out) => calc.kernels.rv2coe(new Float64Array([7000, 0, 0, 0, 7.5, 1, 0, 8000, 100, -7, 0, 2]), 398600, out),
    propagate: (out) => calc.kernels.propagate(new Float64Array([7000, 0, 0, 0, 7.5, 1, 0, 8000, 100, -7, 0, 2]), new Float64Array([600, -900]), 398600, out),
    lambert: (out) => calc.kernels.lambert(r1, r2, tof, 398600, { out }),
  };
  for (const [name, run] of Object.entries(cases)) {
    const fresh = run();
    assert.ok(fresh.every(Number.isFinite) && fresh.some((x) => x !== 0), name);
    const out = new Float64Array(fresh.length).fill(NaN);
    assert.equal(run(out), out, `${name}: the same array back`);
    assert.deepEqual([...out], [...fresh], name);
    const wrong = new Float64Array(fresh.length + 1);
    const other = run(wrong);
    assert.notEqual(other, wrong, `${name}: an out of another length is not used`);
    assert.deepEqual([...other], [...fresh], name);
  }
  // Shrink, then grow back: the kept storage holds the longer call's tail in between.
  const one = calc.kernels.lambert(r1.subarray(0, 3), r2.subarray(0, 3), tof.subarray(0, 1), 398600);
  const all = calc.kernels.lambert(r1, r2, tof, 398600);
  assert.equal(one.length, 6);
  assert.deepEqual([...all.subarray(0, 6)], [...one]);
  const E2 = calc.kernels.keplerE(M.subarray(0, 2), e.subarray(0, 2));
  const E7 = calc.kernels.keplerE(M, e);
  assert.equal(E2.length, 2);
  assert.deepEqual([...E7.subarray(0, 2)], [...E2]);
  // Each row is the same alone as in the batch.
  for (let k = 0; k < 7; k++) assert.equal(calc.kernels.keplerE(M.subarray(k, k + 1), e.subarray(k, k + 1))[0], E7[k]);
  // The points of a sampled orbit into a kept array, and a shorter sampling after a longer one.
  const pts = calc.sampleOrbit(7000, 0.2, 50);
  const kept = new Float64Array(100);
  assert.equal(calc.sampleOrbit(7000, 0.2, 50, 0, kept), kept);
  assert.deepEqual([...kept], [...pts]);
  assert.deepEqual([...calc.sampleOrbit(7000, 0.2, 10)], [...calc.sampleOrbit(7000, 0.2, 10)]);
  assert.equal(calc.sampleOrbit(7000, 0.2, 10).length, 20);
  assert.equal(calc.sampleOrbit(-1, 0.2, 10).length, 0);
});
