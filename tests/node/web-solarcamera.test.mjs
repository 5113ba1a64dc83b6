// The solar view's camera (web/solarcamera.mjs): known points of the ecliptic frame land where an
// orthographic view from the pole (pitch 0, looking down the z axis) and edge-on (pitch π/2)
// puts them, a yaw turns the x axis, the first frame's scale, the clamps, and the date's advance.
// The last test projects the core's Earth position (calc.kernels.solarPositions) and checks the
// view keeps its distance from the Sun seen from the pole.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createCamera, advance } from '../../web/solarcamera.mjs';
import { loadCalc } from './helpers.mjs';

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const at = (P, x, y, z) => [P.sx(x, y), P.sy(x, y, z)];
const same = (a, b, what) => { near(a[0], b[0], 1e-9, `${what} x`); near(a[1], b[1], 1e-9, `${what} y`); };

test('pitch 0 looks down the z axis: x right, y up, z unseen; the Sun at the canvas’s middle', () => {
  const cam = createCamera(0, 0);
  const P = cam.frame(800, 500);
  const s = cam.scale;
  assert.deepEqual([P.cx, P.cy], [400, 250]);
  same(at(P, 0, 0, 0), [400, 250], 'Sun');
  same(at(P, 1, 0, 0), [400 + s, 250], '+x');
  same(at(P, 0, 1, 0), [400, 250 - s], '+y (screen y grows down)');
  same(at(P, 0, 0, 1), [400, 250], 'z along the line of sight');
  same(at(P, 1, 1, 5), [400 + s, 250 - s], 'any z');
});

test('edge-on (pitch π/2): z is up and y along the line of sight; yaw π/2 turns +x onto the screen’s up', () => {
  const cam = createCamera(0, Math.PI / 2);
  const P = cam.frame(800, 500), s = cam.scale;
  same(at(P, 0, 0, 1), [400, 250 - s], '+z');
  same(at(P, 0, 1, 0), [400, 250], '+y');
  same(at(P, 1, 0, 0), [400 + s, 250], '+x');
  cam.turn(Math.PI / 2, 0);
  const Q = cam.frame(800, 500);
  same(at(Q, 1, 0, 0), [400, 250 - s], '+x turned a quarter');
  same(at(Q, 0, 1, 0), [400 - s, 250], '+y turned a quarter');
});

test('the first frame puts Jupiter’s orbit across the width, at least 70 px per au; zoom and tilt are clamped', () => {
  const cam = createCamera();
  cam.frame(1100, 900);
  near(cam.scale, 1100 / 2 / 5.5, 1e-12, 'wide: 5.5 au to each side');
  const narrow = createCamera();
  narrow.frame(360, 400);
  assert.equal(narrow.scale, 70);
  cam.frame(300, 300);
  near(cam.scale, 100, 1e-12, 'sized once, not every frame');
  cam.zoom(1e6);
  assert.equal(cam.scale, 2000);
  cam.zoom(1e-9);
  assert.equal(cam.scale, 2);
  cam.turn(1, -1);
  assert.equal(cam.pitch, 0);
  cam.turn(1, 7);
  assert.equal(cam.pitch, Math.PI);
  assert.equal(cam.yaw, 1);
});

test('seen from the pole, the Earth is its ecliptic distance from the Sun (the core’s position), at any yaw', async () => {
  const calc = await loadCalc();
  const [x, y, z] = calc.kernels.solarPositions(['earth'], 2446531.5);
  for (const yaw of [0, 0.7, -2]) {
    const cam = createCamera(yaw, 0);
    const P = cam.frame(800, 600);
    const [sx, sy] = at(P, x, y, z);
    near(Math.hypot(sx - 400, sy - 300) / cam.scale, Math.hypot(x, y), 1e-9, `yaw ${yaw}`);
  }
});

test('playing advances the date by speed × time, at most 100 ms a frame, and stops at the end', () => {
  assert.deepEqual(advance(2446531.5, 30, 50, 2470171.5), { jd: 2446531.5 + 1.5, ended: false });
  assert.deepEqual(advance(2446531.5, 30, 5000, 2470171.5), { jd: 2446531.5 + 3, ended: false });
  assert.deepEqual(advance(2470171, 365, 100, 2470171.5), { jd: 2470171.5, ended: true });
});
