// The drawings' pointer input (web/pointer.mjs) wired to the orbit drawing's view
// (web/orbitview.mjs), as web/orbitplot.mjs wires them: a drag pans by the pointer's move, the
// wheel and a pinch zoom about the cursor (the world point under it stays under it), one finger
// on a touch screen is the page's, keys act only while the view is ready. The view is fitted to
// Question 1's orbit from the core (calc.sampleOrbit, rp 7000 km, ra 10000 km).
import test from 'node:test';
import assert from 'node:assert/strict';
import { pointerInput, wheelFactor } from '../../web/pointer.mjs';
import { createOrbitView } from '../../web/orbitview.mjs';
import { loadCalc } from './helpers.mjs';

const calc = await loadCalc();
const shape = calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000 }).outputs;
const pts = calc.sampleOrbit(shape.p_km, shape.e, 721);
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

/** A canvas stand-in (an EventTarget), its view and a log of what the handler did. */
function rig() {
  const el = new EventTarget();
  el.setPointerCapture = () => {};
  const V = createOrbitView({ l: 62, r: 10, t: 10, b: 24 });
  V.layout(800, 600);
  V.ensure([pts], 6378.137);
  const log = [];
  let ready = true;
  pointerInput(el, {
    drag: (dx, dy) => { log.push(['drag', dx, dy]); V.pan(dx, dy); },
    zoom: (f, px, py) => { log.push(['zoom', f, px, py]); V.zoom(f, px, py); },
    hover: (px, py) => log.push(['hover', px, py]),
    leave: () => log.push(['leave']),
    keys: { ArrowLeft: () => log.push(['left']) },
    ready: () => ready,
  });
  const fire = (type, props) => {
    const e = Object.assign(new Event(type, { cancelable: true }), props);
    el.dispatchEvent(e);
    return e;
  };
  return { el, V, log, fire, setReady: (r) => { ready = r; } };
}

test('a mouse drag of (dx, dy) pans the drawing by that many px: the point grabbed stays under the pointer', () => {
  const { V, log, fire } = rig();
  const grabbed = V.toWorld(300, 200);
  fire('pointermove', { pointerId: 1, pointerType: 'mouse', offsetX: 300, offsetY: 200 });
  assert.deepEqual(log, [['hover', 300, 200]], 'no button down: a hover');
  fire('pointerdown', { pointerId: 1, pointerType: 'mouse', offsetX: 300, offsetY: 200 });
  fire('pointermove', { pointerId: 1, pointerType: 'mouse', offsetX: 320, offsetY: 190 });
  fire('pointermove', { pointerId: 1, pointerType: 'mouse', offsetX: 345, offsetY: 170 });
  assert.deepEqual(log.slice(1), [['drag', 20, -10], ['drag', 25, -20]]);
  const [sx, sy] = V.toScreen(...grabbed);
  near(sx, 345, 1e-9, 'x');
  near(sy, 170, 1e-9, 'y');
  fire('pointerup', { pointerId: 1 });
  fire('pointermove', { pointerId: 1, pointerType: 'mouse', offsetX: 400, offsetY: 170 });
  assert.deepEqual(log.at(-1), ['hover', 400, 170], 'released: a hover again');
  fire('pointerleave', {});
  assert.deepEqual(log.at(-1), ['leave']);
});

test('one finger is the page’s scroll; two fingers pan by their midpoint and zoom by their spread about it', () => {
  const { V, log, fire } = rig();
  const before = { ...V.view };
  fire('pointerdown', { pointerId: 7, pointerType: 'touch', offsetX: 200, offsetY: 300 });
  fire('pointermove', { pointerId: 7, pointerType: 'touch', offsetX: 260, offsetY: 340 });
  assert.deepEqual(log, [], 'one finger: nothing');
  assert.deepEqual(V.view, before);
  // A second finger 100 px to the right; then it moves to 200 px: the midpoint moves 50 px
  // right (260+360)/2 → (260+460)/2, the spread doubles.
  fire('pointerdown', { pointerId: 8, pointerType: 'touch', offsetX: 360, offsetY: 340 });
  const under = V.toWorld(310, 340);
  fire('pointermove', { pointerId: 8, pointerType: 'touch', offsetX: 460, offsetY: 340 });
  assert.deepEqual(log, [['drag', 50, 0], ['zoom', 2, 360, 340]]);
  near(V.view.s, 2 * before.s, 1e-15, 'scale doubled');
  const [sx, sy] = V.toScreen(...under);
  near(sx, 360, 1e-9, 'the point under the fingers follows their midpoint, x');
  near(sy, 340, 1e-9, 'y');
  // One finger lifted: the other is the page's again.
  fire('pointerup', { pointerId: 8 });
  fire('pointermove', { pointerId: 7, pointerType: 'touch', offsetX: 300, offsetY: 340 });
  assert.equal(log.length, 2);
});

test('the wheel zooms about the cursor (the point under it stays fixed) and keeps the page from scrolling', () => {
  const { V, log, fire } = rig();
  const s0 = V.view.s;
  const under = V.toWorld(250, 180);
  const e = fire('wheel', { deltaY: -100, deltaMode: 0, offsetX: 250, offsetY: 180 });
  assert.equal(e.defaultPrevented, true);
  near(log[0][1], Math.exp(0.15), 1e-15, 'pixels: exp(−Δy·0.0015)');
  near(V.view.s, s0 * Math.exp(0.15), 1e-15, 'scale');
  const [sx, sy] = V.toScreen(...under);
  near(sx, 250, 1e-9, 'x under the cursor');
  near(sy, 180, 1e-9, 'y under the cursor');
  near(wheelFactor({ deltaY: 3, deltaMode: 1 }), Math.exp(-0.15), 1e-15, 'three lines out');
});

test('a key acts only while the view is ready, and then keeps its default from the page', () => {
  const { log, fire, setReady } = rig();
  setReady(false);
  assert.equal(fire('keydown', { key: 'ArrowLeft' }).defaultPrevented, false);
  assert.deepEqual(log, []);
  setReady(true);
  assert.equal(fire('keydown', { key: 'ArrowLeft' }).defaultPrevented, true);
  assert.equal(fire('keydown', { key: 'q' }).defaultPrevented, false, 'a key it has no use for');
  assert.deepEqual(log, [['left']]);
});
