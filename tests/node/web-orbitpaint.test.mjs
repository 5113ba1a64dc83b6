// The orbit drawing's paint (web/orbitpaint.mjs) on a recording context: the conic's path, the
// apsis markers and the position at ν where the view puts them, their labels inside the plot
// box and clear of each other and of the legend, the central body's note when it is too small
// to see. The orbits and their samples are the core's (orbit.shape, calc.sampleOrbit).
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';
import { recordingContext, RecordedPath } from './recorder.mjs';

await useDom();
globalThis.Path2D = RecordedPath;
const { orbitPaths, paintOrbits } = await import('../../web/orbitpaint.mjs');
const { createOrbitView } = await import('../../web/orbitview.mjs');
const calc = await loadCalc();
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const KM = { factor: 1, label: 'km' };

function model(def, body, nu, w = 800, h = 600) {
  const orbit = { name: 'Question 1 orbit', body, def, nu_deg: nu };
  const res = calc.solve('orbit.shape', { ...def, body, nu_deg: nu });
  assert.ok(res.ok, JSON.stringify(res.error));
  const pts = calc.sampleOrbit(res.outputs.p_km, res.outputs.e, 721);
  const V = createOrbitView({ l: 62, r: 10, t: 10, b: 24 });
  V.layout(w, h);
  const data = [{ orbit, res, pts, color: '#1f5fbf', marks: [] }];
  V.ensure([pts], res.constants.radius_km);
  return { V, body, R: res.constants.radius_km, unit: KM, data, paths: orbitPaths(data, V.toScreen) };
}

test('the conic, its apsides and ν are drawn where the view maps them, labelled in the body’s words', () => {
  const m = model({ rp_km: 7000, ra_km: 10000 }, 'earth', 90);
  const o = m.data[0].res.outputs;
  // The path: one point per sample, starting at periapsis (rp, 0).
  const path = m.paths[0].calls;
  assert.equal(path.length, 721);
  const peri = m.V.toScreen(o.rp_km, 0), apo = m.V.toScreen(-o.ra_km, 0);
  near(path[0][1], peri[0], 1e-9, 'path starts at periapsis x');
  near(path[0][2], peri[1], 1e-9, 'y');
  const ctx = recordingContext();
  const boxes = paintOrbits(ctx, 800, 600, m);
  assert.ok(ctx.calls.some((c) => c[0] === 'stroke' && c[1] === m.paths[0]), 'the path is stroked');
  const dots = ctx.calls.filter((c) => c[0] === 'arc' && c[3] === 4);
  assert.equal(dots.length, 2, 'periapsis and apoapsis');
  near(dots[0][1], peri[0], 1e-9, 'periapsis dot x'); near(dots[0][2], peri[1], 1e-9, 'periapsis dot y');
  near(dots[1][1], apo[0], 1e-9, 'apoapsis dot x'); near(dots[1][2], apo[1], 1e-9, 'apoapsis dot y');
  // The ◆ at ν = 90°: r = p (the semi-latus rectum) straight above the focus.
  const nu = m.V.toScreen(0, o.p_km);
  const diamond = ctx.calls.find((c) => c[0] === 'moveTo' && Math.abs(c[1] - nu[0]) < 1e-6 && Math.abs(c[2] - (nu[1] - 6)) < 1e-6);
  assert.ok(diamond, 'the diamond’s top corner 6 px above ν’s point');
  const texts = boxes.map((b) => b[0]);
  assert.deepEqual(texts, ['', '•', '•', '•', 'perigee', 'apogee', 'ν = 90.00°'], 'the legend’s box, the three markers’, then each label placed');
  const { box } = m.V;
  for (const b of boxes.slice(1)) assert.ok(b[1] >= box.x && b[3] <= box.x + box.w && b[2] >= box.y && b[4] <= box.y + box.h, `${b[0]} inside the box`);
  for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) {
    const [, l1, t1, r1, b1] = boxes[i], [, l2, t2, r2, b2] = boxes[j];
    assert.ok(!(l1 < r2 && l2 < r1 && t1 < b2 && t2 < b1), `${boxes[i][0]} and ${boxes[j][0]} overlap`);
  }
  // Each label is next to its marker: perigee's box 7 px right of the periapsis dot.
  near(boxes[4][1], Math.round(peri[0] + 7 - 2), 1, 'perigee beside its dot');
  near(boxes[1][1], Math.round(peri[0] - 5), 1, 'the periapsis marker’s box about its dot');
  assert.ok(!ctx.calls.some((c) => c[0] === 'fillText' && /enlarged/.test(c[1])), 'the Earth is big enough here');
  assert.ok(ctx.calls.some((c) => c[0] === 'fillText' && c[1] === 'Question 1 orbit'), 'the legend');
});

test('around the Sun the apsides are perihelion and aphelion, and a Sun under 3 px is noted as enlarged', () => {
  const au = calc.units().length.find((u) => u.id === 'AU').factor;
  const m = model({ a_km: 17.8 * au, e: 0.967 }, 'sun', 0);
  const boxes = paintOrbits(recordingContext(), 800, 600, m);
  // ν = 0° is at perihelion: one label says both.
  assert.deepEqual(boxes.map((b) => b[0]).filter((t) => /hel/.test(t)), ['perihelion, ν = 0°', 'aphelion']);
  assert.ok(!boxes.some((b) => b[0] === 'ν = 0°'));
  assert.ok(m.R * m.V.view.s < 3);
  const ctx = recordingContext();
  paintOrbits(ctx, 800, 600, m);
  assert.ok(ctx.calls.some((c) => c[0] === 'fillText' && c[1] === 'Sun enlarged to be seen'));
});
