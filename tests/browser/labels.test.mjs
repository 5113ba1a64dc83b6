// Every drawing's text reads: at 1280 and 390 px wide, light and dark, no two texts a canvas
// paints overlap (by more than a pixel) and every one lies inside its canvas. The boxes are the
// ones each paint records (web/plot.mjs text(): the ink's extent from ctx.measureText, tick
// labels and axis titles included) in the canvas's labelBoxes. Each chapter is opened and each
// drawing scrolled into view, so that it paints; then the orbit drawing's Sun preset (Earth and
// Halley, Question 4's planar view) is checked too.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, openAll, frames, PHONE } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

// The drawings the page has (web/parts.mjs): each must have painted some text.
const DRAWINGS = ['orbit', 'solar', 'solar-distance', 'triangle', 'inclination', 'window', 'groundtrack', 'transfer', 'porkchop', 'hyperbola'];

/** The recorded text boxes of one canvas after it has painted on screen, with its CSS size. */
async function boxesOf(page, canvas) {
  await canvas.scrollIntoViewIfNeeded();
  await frames(page);
  await frames(page);
  return canvas.evaluate((c) => {
    const [r, g, b] = c.getContext('2d').getImageData(0, 0, 1, 1).data;   // the corner: the theme's background
    return { kind: c.dataset.plot, w: c.clientWidth, h: c.clientHeight, boxes: c.labelBoxes ?? null, dark: r + g + b < 200 };
  });
}

/** The problems of one painted drawing: texts that overlap another or leave the canvas. */
function faults({ kind, w, h, boxes }, where) {
  const out = [];
  const r = (b) => `"${b.text}" [${[b.x, b.y, b.w, b.h].map((v) => v.toFixed(1)).join(', ')}]`;
  boxes.forEach((b, i) => {
    if (b.x < -1 || b.y < -1 || b.x + b.w > w + 1 || b.y + b.h > h + 1) out.push(`${where} ${kind}: ${r(b)} leaves the ${w} × ${h} canvas`);
    for (let j = 0; j < i; j++) {
      const a = boxes[j];
      if (b.x + 1 < a.x + a.w && a.x + 1 < b.x + b.w && b.y + 1 < a.y + a.h && a.y + 1 < b.y + b.h) out.push(`${where} ${kind}: ${r(b)} overlaps ${r(a)}`);
    }
  });
  return out;
}

// One page per width; the theme switched by colour-scheme emulation (the drawings repaint on
// the change, web/plot.mjs).
const VIEWS = [['1280', { viewport: { width: 1280, height: 800 } }], ['390', PHONE]];

test('no drawing’s texts overlap or leave the canvas, at 1280 and 390 px, light and dark', async () => {
  const found = [];
  for (const [width, opts] of VIEWS) {
    const p = await openPage(env, env.url, { ...opts, colorScheme: 'light' });
    const { page } = p;
    await ready(page);
    await openAll(page);
    for (const scheme of ['light', 'dark']) {
      const where = `${width} ${scheme}`;
      await page.emulateMedia({ colorScheme: scheme });
      assert.equal(await page.evaluate(() => matchMedia('(prefers-color-scheme: dark)').matches), scheme === 'dark');
      const seen = new Map();
      for (const canvas of await page.locator('canvas[data-plot]').all()) {
        if (!(await canvas.isVisible())) continue;
        const d = await boxesOf(page, canvas);
        assert.equal(d.dark, scheme === 'dark', `${where}: ${d.kind} painted in the other theme`);
        seen.set(d.kind, d);
        found.push(...faults(d, where));
      }
      for (const kind of DRAWINGS) {
        assert.ok(seen.get(kind)?.boxes?.length > 0, `${where}: ${kind} painted no text (${seen.get(kind)?.boxes?.length})`);
      }
      // The transfer view draws the phase angle at departure (transfer.hohmann's phase_deg).
      const phase = seen.get('transfer').boxes.map((b) => b.text).find((t) => t.startsWith('θ_ph'));
      assert.match(phase ?? '', /^θ_ph = -?[\d.]+°$/, `${where}: transfer texts ${seen.get('transfer').boxes.map((b) => b.text)}`);
      // Question 4 in 3D: the Earth's and Halley's names and the MOID with its value are all written.
      const solar = seen.get('solar').boxes.map((b) => b.text);
      for (const want of [/^Earth$/, /^1P\/Halley$/, /^MOID 0\.07\d+ au$/]) assert.ok(solar.some((t) => want.test(t)), `${where}: solar texts ${solar}`);
    }
    // Question 4's planar view: the Earth's and Halley's orbits about the Sun, dark then light.
    await page.getByRole('button', { name: /Earth’s orbit and Halley’s comet/ }).click();
    for (const scheme of ['dark', 'light']) {
      await page.emulateMedia({ colorScheme: scheme });
      const sun = await boxesOf(page, page.locator('canvas[data-plot="orbit"]'));
      assert.ok(sun.boxes.some((b) => b.text.startsWith('perihelion')), `${width} ${scheme}: Sun preset texts ${sun.boxes.map((b) => b.text)}`);
      found.push(...faults(sun, `${width} ${scheme} (Sun preset)`));
    }
    assert.deepEqual(p.problems, []);
    await p.close();
  }
  assert.deepEqual(found, []);
});
