// The solar view's paint (web/solarpaint.mjs) on a recording context, over the core's ephemeris
// (calc.kernels.solarOrbit, solarPositions) and MOID (orbit.moid): each body's dot where the
// camera projects its position, Halley's orbit cut into the parts above and below the ecliptic
// with its two nodes, the Earth's with none, the MOID segment between the core's two points, and
// no positions when the date is bad. The distance chart's minimum is marked where it is.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';
import { recordingContext, RecordedPath } from './recorder.mjs';

await useDom();
globalThis.Path2D = RecordedPath;
const { paintSolar, orbitPaths, paintDistance } = await import('../../web/solarpaint.mjs');
const { createCamera } = await import('../../web/solarcamera.mjs');
const calc = await loadCalc();
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const auKm = calc.units().length.find((u) => u.id === 'AU').factor;
const jd = 2446531.5, n = 256;
const bodies = [['earth', 'Earth', '#1f5fbf', false], ['halley', '1P/Halley', '#7c3aed', true]];
const paths = bodies.map(([id]) => calc.kernels.solarOrbit(id, jd, n));
const pos = calc.kernels.solarPositions(bodies.map((b) => b[0]), jd);
const moid = calc.solve('orbit.moid', { orbit1: 'earth', orbit2: 'halley', jd: calc.kernels.solarElements('halley', jd)[6] });

function paint(extra = {}) {
  const cam = createCamera();
  const P = cam.frame(900, 600);
  const ctx = recordingContext();
  paintSolar(ctx, 900, 600, { P, scale: cam.scale, jd, bodies, paths, n, earth: 0, pos, trails: [pos], moid, auKm, transfer: null, bad: null, ...extra });
  return { ctx, P };
}

test('each body’s dot is where the camera projects the core’s position; the Sun is at the middle', () => {
  const { ctx, P } = paint();
  const arcs = ctx.calls.filter((c) => c[0] === 'arc');
  assert.deepEqual(arcs[0].slice(1, 4), [450, 300, 6], 'the Sun');
  bodies.forEach(([, name, , small], k) => {
    const x = P.sx(pos[3 * k], pos[3 * k + 1]), y = P.sy(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]);
    assert.ok(arcs.some((a) => Math.abs(a[1] - x) < 1e-9 && Math.abs(a[2] - y) < 1e-9 && a[3] === (small ? 3 : 4.5)), `${name}'s dot`);
    assert.ok(ctx.calls.some((c) => c[0] === 'fillText' && c[1] === name), `${name}'s name`);
  });
  assert.ok(ctx.calls.some((c) => c[0] === 'fillText' && /^1986-04-11 · sizes not to scale · /.test(c[1])), 'the date and scale line');
});

test('Halley’s orbit crosses the ecliptic twice: two node triangles, arcs above and below; the Earth’s lies in it', () => {
  const P = createCamera().frame(900, 600);
  const hal = orbitPaths(paths[1], n, P, 900, 600, false);
  assert.equal(hal.nodes.calls.filter((c) => c[0] === 'closePath').length, 2);
  assert.ok(hal.above.calls.length > 0 && hal.below.calls.length > 0);
  // Each node sits on the ecliptic: edge-on, the ecliptic is the canvas's middle line (y 300),
  // and a triangle's base is 2.5 px off it, its apex 5 px the other way.
  const edge = orbitPaths(paths[1], n, createCamera(0.3, Math.PI / 2).frame(900, 600), 900, 600, false);
  const bases = edge.nodes.calls.filter((c) => c[0] === 'moveTo').map((c) => c[2]);
  assert.equal(bases.length, 2);
  for (const y of bases) near(Math.abs(y - 300), 2.5, 1e-6, 'a node on the ecliptic');
  assert.deepEqual(bases.map((y) => Math.sign(y - 300)).sort(), [-1, 1], 'one ascending, one descending');
  const earth = orbitPaths(paths[0], n, P, 900, 600, true);
  assert.equal(earth.nodes.calls.length, 0);
  // Off screen: a canvas 10 px wide keeps only the segments that reach it.
  const tiny = orbitPaths(paths[1], n, P, 10, 10, false);
  assert.ok(tiny.above.calls.length + tiny.below.calls.length < hal.above.calls.length + hal.below.calls.length);
});

test('the MOID segment joins the core’s two closest points; a bad date draws no positions', () => {
  assert.ok(moid.ok, JSON.stringify(moid.error));
  const { ctx, P } = paint();
  const o = moid.outputs;
  const q = [o.x1_km, o.y1_km, o.z1_km].map((v) => v / auKm);
  assert.ok(ctx.calls.some((c) => c[0] === 'moveTo' && Math.abs(c[1] - P.sx(q[0], q[1])) < 1e-9 && Math.abs(c[2] - P.sy(...q)) < 1e-9), 'from Earth’s point');
  assert.ok(ctx.calls.some((c) => c[0] === 'fillText' && c[1] === `MOID ${Number(o.moid_au.toPrecision(4))} au`), 'labelled in au');
  const bad = paint({ bad: 'Date (UTC): not a date' }).ctx;
  assert.equal(bad.calls.filter((c) => c[0] === 'arc').length, 1, 'the Sun only');
  assert.ok(!bad.calls.some((c) => c[0] === 'fillText' && c[1] === 'Earth'));
});

test('the distance chart marks the closest approach at its date and distance, and the view’s date', () => {
  const jds = Float64Array.from({ length: 430 }, (_, k) => 2446247.5 + k);
  const d = calc.kernels.earthDistances('halley', jds);
  let k = 0;
  for (let i = 1; i < d.length; i++) if (d[i] < d[k]) k = i;
  const ca = { jds, d, jd: jds[k], min: d[k] };
  const ctx = recordingContext();
  paintDistance(ctx, 600, 200, ca, jd);
  const box = { x: 52, y: 8, w: 538, h: 160 }, y1 = Math.max(...d) * 1.05;
  const dot = ctx.calls.find((c) => c[0] === 'arc');
  near(dot[1], box.x + ((ca.jd - jds[0]) / (jds[429] - jds[0])) * box.w, 1e-9, 'x of the minimum');
  near(dot[2], box.y + box.h - (ca.min / y1) * box.h, 1e-9, 'y of the minimum');
  assert.ok(ca.min < 0.45 && ca.min > 0.4, `Halley passed 0.42 au from the Earth in April 1986: ${ca.min}`);
  const line = ctx.calls.find((c) => c[0] === 'fillRect' && c[3] === 1);
  near(line[1], box.x + ((jd - jds[0]) / (jds[429] - jds[0])) * box.w, 1e-9, 'the view’s date');
});
