// The Transfers section: the six transfer and trajectory panels compute textbook values, the
// transfer drawing (canvas[data-plot="transfer"]) draws each of its four kinds around the body
// the panel chose, reads out under the pointer and adds its orbits to the orbit drawing; the
// transfers table copies its rows and keeps them in the link; bad values draw and add nothing;
// the embeds and the phone work.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, frames, ink, fill, output, panelError, near, sel, PHONE, openAll } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

const showKind = async (page, id) => { await page.locator('figure.plot-transfer select').selectOption(id); await frames(page); };
const alt = (page) => page.locator('#alt-transfer').textContent();
const orbitCount = (page) => page.locator('figure.plot-orbit ul.orbit-list li').count();
const rowCount = (page) => page.locator('table[data-table="transfers"] tbody tr').count();
const clip = (page) => page.evaluate(() => window.__clip.at(-1));
const addRow = (page, id) => page.locator(sel(id, 'button:text("Add to the transfers table")')).click();

/** The first readout the drawing shows along its horizontal mid-line (synthetic pointer moves). */
// The textbook examples (Vallado's, Curtis's) use the precise constants (R = 6378.137 km,
// μ = 398600.4418 km³/s²); the page opens on the course's, which every panel follows.
const PRECISE = `${env.url}#c=precise`;

const hoverMidline = (page) => page.locator('canvas[data-plot="transfer"]').evaluate((c) => {
  const r = c.getBoundingClientRect();
  for (let x = 70; x < r.width - 10; x += 3) {
    c.dispatchEvent(new PointerEvent('pointermove', { clientX: r.left + x, clientY: r.top + 10 + (r.height - 34) / 2, bubbles: true }));
    const o = c.parentNode.querySelector('.readout');
    if (!o.hidden) return o.innerText;
  }
  return null;
});

test('the six transfer and trajectory panels compute the textbook values', async () => {
  const p = await openPage(env, PRECISE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  // Vallado (2013), Example 6-1: LEO (191.344 km) to GEO, ΔV 2.457 + 1.478 = 3.935 km/s, 5.26 h.
  near(await output(page, 'transfer.hohmann', 'dv_kms'), 3.9352, 2e-4, 'Hohmann ΔV');
  near(await output(page, 'transfer.hohmann', 'dv1_kms'), 2.457, 1e-3, 'Hohmann ΔV1');
  near(await output(page, 'transfer.hohmann', 'tof_s'), 18924.2, 1, 'Hohmann transfer time');
  // Curtis (2014), Example 6.3: 7000 → 105 000 km via 210 000 km, 4.0285 km/s bi-elliptic. The Hohmann
  // figure beside it, 4.0463 km/s, is the closed form v_circ and vis-viva give (2.7868 + 1.2595).
  near(await output(page, 'transfer.bielliptic', 'dv_kms'), 4.0285, 2e-4, 'bi-elliptic ΔV');
  near(await output(page, 'transfer.bielliptic', 'dv_hohmann_kms'), 4.0463, 2e-4, 'its Hohmann ΔV');
  // A 28.5° plane change in GEO: 2 v sin(Δi/2) with v = 3.0747 km/s.
  near(await output(page, 'maneuver.plane_change', 'dv_kms'), 2 * 3.07466 * Math.sin((14.25 * Math.PI) / 180), 2e-4, 'plane change ΔV');
  // Vallado (2013), Example 2-4: 40 min later r = (−4219.7527, 4363.0292, −3958.7666) km.
  near(await output(page, 'orbit.propagate', 'rx_t_km'), -4219.7527, 1e-3, 'propagated x');
  near(await output(page, 'orbit.propagate', 'rz_t_km'), -3958.7666, 1e-3, 'propagated z');
  // The time of flight is the difference of the two times since periapsis.
  const [t1, t2, tof] = await Promise.all(['t1_s', 't2_s', 'tof_s'].map((k) => output(page, 'orbit.time_of_flight', k)));
  near(tof, t2 - t1, 0.05, 'tof = t2 − t1');
  assert.ok(tof > 7000 && tof < 7500, `time of flight ${tof} s`);
  // Curtis (2014), Example 5.2: v1 = (−5.9925, 1.9254, 3.2456) km/s, v2 = (−3.3125, −4.1966, −0.38529) km/s.
  near(await output(page, 'orbit.lambert', 'v1x_kms'), -5.9925, 2e-4, 'Lambert v1x');
  near(await output(page, 'orbit.lambert', 'v2y_kms'), -4.1966, 2e-4, 'Lambert v2y');
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('the transfer drawing draws all four kinds, follows the panel computed, draws Mars and reads out', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  await page.locator('canvas[data-plot="transfer"]').scrollIntoViewIfNeeded();
  await frames(page);
  const seen = new Map();
  for (const id of ['transfer.hohmann', 'transfer.bielliptic', 'orbit.lambert', 'orbit.propagate']) {
    await showKind(page, id);
    const c = await ink(page, 'transfer');
    assert.ok(c.n > 0.02 * c.total, `${id}: ${c.n} of ${c.total} pixels inked`);
    assert.ok(![...seen.values()].includes(c.h), `${id} draws what another kind drew`);
    seen.set(id, c.h);
  }
  assert.match(await alt(page), /r\(t₀\) = 7142\.\d+ km to r\(t₀\+Δt\) = 7246\.\d+ km in 2400/);
  await showKind(page, 'transfer.hohmann');
  assert.match(await alt(page), /ΔV₁ = 2\.457 km\/s, ΔV₂ = 1\.478 km\/s; total ΔV = 3\.935 km\/s/);
  // Computing a panel shows it: the Lambert panel with another time of flight.
  await fill(page, 'orbit.lambert', 'tof_s', '4000');
  await frames(page);
  assert.equal(await page.locator('figure.plot-transfer select').inputValue(), 'orbit.lambert');
  assert.match(await alt(page), /in 4000\.00 s/);
  assert.notEqual((await ink(page, 'transfer')).h, seen.get('orbit.lambert'), 'the arc follows the new time of flight');
  // A Hohmann transfer around Mars draws Mars (its radius, 3396.19 km) and the panel's radii.
  await fill(page, 'transfer.hohmann', 'body', 'mars');
  await frames(page);
  assert.equal(await page.locator('figure.plot-transfer select').inputValue(), 'transfer.hohmann');
  assert.match(await alt(page), /around Mars \(radius 3396\.2 km\): circular orbits r₁ = 3587\.53 km/);
  assert.notEqual((await ink(page, 'transfer')).h, seen.get('transfer.hohmann'), 'Mars draws another picture');
  // The readout on the orbit under the pointer: radius, angle and speed with units.
  const text = await hoverMidline(page);
  assert.match(text ?? '', /(Orbit [12]|Transfer)\nθ = [\d.]+°\nr = [\d.]+ km\nv = [\d.]+ km\/s/);
  // Mars is not the orbit drawing's: the button says so and adds nothing.
  const before = await orbitCount(page);
  await page.getByRole('button', { name: 'Show in the orbit drawing' }).click();
  assert.match(await page.locator('figure.plot-transfer p.error').textContent(), /has no mars/);
  assert.equal(await orbitCount(page), before);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('"Show in the orbit drawing" adds the transfer’s orbits to the orbit plot and scrolls to it', async () => {
  const p = await openPage(env, PRECISE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  const orbitBefore = await ink(page, 'orbit');
  const n = await orbitCount(page);
  await page.locator('canvas[data-plot="transfer"]').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: 'Show in the orbit drawing' }).click();
  assert.equal(await orbitCount(page), n + 3, 'two circles and the transfer');
  // The smooth scroll takes its time (longer on a loaded machine): wait up to 10 s for it.
  let box = null;
  for (const t0 = Date.now(); Date.now() - t0 < 10000; await page.waitForTimeout(100)) {
    box = await page.locator('canvas[data-plot="orbit"]').boundingBox();
    if (box.y < 900 && box.y + box.height > 0) break;
  }
  assert.ok(box.y < 900 && box.y + box.height > 0, `orbit drawing at y = ${box.y}`);
  await frames(page);
  assert.notEqual((await ink(page, 'orbit')).h, orbitBefore.h, 'the orbit drawing changed');
  const table = await page.locator('table[data-table="orbits-earth"]').innerText();
  assert.match(table, /Hohmann transfer: Transfer\t6569\.4/);
  // Twice: the second set is numbered, and the Lambert orbit goes in too.
  await page.getByRole('button', { name: 'Show in the orbit drawing' }).click();
  await showKind(page, 'orbit.lambert');
  await page.getByRole('button', { name: 'Show in the orbit drawing' }).click();
  const names = await page.locator('figure.plot-orbit ul.orbit-list li strong').allTextContents();
  assert.ok(names.includes('Hohmann transfer 2: Orbit 1') && names.includes('Lambert arc: orbit'), names.join(', '));
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('the transfers table adds, copies, removes and keeps its rows in the link', async () => {
  const p = await openPage(env, PRECISE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  assert.equal(await rowCount(page), 0);
  await addRow(page, 'transfer.hohmann');
  await addRow(page, 'transfer.bielliptic');
  assert.equal(await rowCount(page), 2);
  const wrap = page.locator('.table-wrap:has(table[data-table="transfers"])');
  await wrap.locator('[data-copy="csv"]').click();
  const csv = await clip(page);
  assert.match(csv, /^Transfer,Body,r1 \(km\),r2 \(km\),ΔV1 \(km\/s\),ΔV2 \(km\/s\),ΔV3 \(km\/s\),ΔV total \(km\/s\),TOF \(s\),Phase angle \(°|deg\)/);
  assert.match(csv, /1\. Hohmann,Earth,6569\.4811,42159\.486,2\.4570,1\.4782,—,3\.9352,18924\.168,100\.92/);
  assert.match(csv, /2\. Bi-elliptic,Earth,7000,105000,2\.9521,0\.77496,0\.30142,4\.0285,488868\.09,—/);
  await wrap.locator('[data-copy="markdown"]').click();
  assert.match(await clip(page), /\| 1\. Hohmann \| Earth \| 6569\.4811 \| 42159\.486 \| 2\.4570 \| 1\.4782 \| — \| 3\.9352 \|/);
  await wrap.locator('[data-copy="latex"]').click();
  const tex = await clip(page);
  assert.match(tex, /^[\x20-\x7e\n]*$/, 'pdflatex reads printable ASCII');
  assert.match(tex, /\$\\Delta\$V total/);
  assert.match(tex, /1\. Hohmann & Earth & 6569\.4811 & 42159\.486 & 2\.4570 & 1\.4782 & --- & 3\.9352/);
  // The link keeps both rows; a fresh page from it shows them.
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await clip(page);
  assert.match(link, /trn=2/);
  const q = await openPage(env, link);
  await ready(q.page);
  await openAll(q.page);
  assert.equal(await q.page.locator('table[data-table="transfers"]').innerText(), await page.locator('table[data-table="transfers"]').innerText());
  await q.close();
  // Removing the first leaves the bi-elliptic one, renumbered.
  await page.getByRole('button', { name: 'Remove transfer 1' }).click();
  assert.equal(await rowCount(page), 1);
  assert.match(await page.locator('table[data-table="transfers"] tbody').innerText(), /^1\. Bi-elliptic/);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('bad values name their field and the drawing and the table take nothing from them', async () => {
  const p = await openPage(env, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  await page.locator('canvas[data-plot="transfer"]').scrollIntoViewIfNeeded();
  await frames(page);
  const good = await ink(page, 'transfer');
  const nodes = () => page.locator('figure.plot-transfer *, .homework-table:has([data-table="transfers"]) *').count();
  const count = await nodes();
  // r2 = r1: the error names the second orbit's altitude.
  await fill(page, 'transfer.hohmann', 'alt2_km', '191.34411');
  assert.match(await panelError(page, 'transfer.hohmann'), /same radius/);
  assert.equal(await page.locator(sel('transfer.hohmann', '[data-input="alt2_km"]')).getAttribute('aria-invalid'), 'true');
  await frames(page);
  assert.match(await alt(page), /^Hohmann transfer: .*same radius/);
  const bad = await ink(page, 'transfer');
  assert.ok(bad.n < good.n / 4, `the drawing still shows ${bad.n} inked pixels (${good.n} before)`);
  await addRow(page, 'transfer.hohmann');
  assert.equal(await rowCount(page), 0, 'a bad transfer went into the table');
  assert.match(await page.locator(sel('transfer.hohmann', '.panel-tools .error')).textContent(), /Fix the panel/);
  const orbits = await orbitCount(page);
  await page.getByRole('button', { name: 'Show in the orbit drawing' }).click();
  assert.equal(await orbitCount(page), orbits, 'a bad transfer went into the orbit drawing');
  // A negative time of flight: the Lambert panel names tof_s and its arc is not drawn.
  await fill(page, 'orbit.lambert', 'tof_s', '-5');
  assert.match(await panelError(page, 'orbit.lambert'), /[Tt]ime of flight.*-5 s/);
  assert.equal(await page.locator(sel('orbit.lambert', '[data-input="tof_s"]')).getAttribute('aria-invalid'), 'true');
  await frames(page);
  assert.match(await alt(page), /^Lambert arc: .*-5 s/);
  assert.ok((await ink(page, 'transfer')).n < good.n / 4, 'the stale arc is still drawn');
  // Markup typed in is text: nothing new in the drawing or the table.
  await fill(page, 'transfer.hohmann', 'alt2_km', '<img src=x onerror="window.__pwned=1">');
  await frames(page);
  assert.equal(await nodes(), count);
  assert.equal(await page.evaluate(() => window.__pwned), undefined);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('?embed=plot:transfer and ?embed=table:transfers show the drawing and the table alone', async () => {
  for (const [what, el] of [['plot:transfer', 'canvas[data-plot="transfer"]'], ['table:transfers', 'table[data-table="transfers"]']]) {
    const p = await openPage(env, `${env.url}?embed=${what}`);
    const { page } = p;
    await ready(page);
    await openAll(page);
    assert.ok(await page.locator(el).isVisible(), `${what} shows ${el}`);
    assert.equal(await page.locator('[data-problem]').count(), 0, 'panels left in the embed');
    if (what.startsWith('plot')) { await frames(page); assert.ok((await ink(page, 'transfer')).n > 5000, 'the embedded drawing is inked'); }
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('dark mode and the phone: a dark drawing, no sideways overflow, one finger scrolls the page', async () => {
  const d = await openPage(env, env.url, { colorScheme: 'dark' });
  await ready(d.page);
  await openAll(d.page);
  await d.page.locator('canvas[data-plot="transfer"]').scrollIntoViewIfNeeded();
  await frames(d.page);
  const corner = await d.page.locator('canvas[data-plot="transfer"]').evaluate((c) => [...c.getContext('2d').getImageData(4, 4, 1, 1).data]);
  assert.ok(corner[0] < 60 && corner[1] < 60, `the dark drawing's background is ${corner}`);
  await d.close();

  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  assert.ok((await page.evaluate(() => document.documentElement.scrollWidth)) <= 390, 'the page overflows sideways');
  const canvas = page.locator('canvas[data-plot="transfer"]');
  await canvas.evaluate((c) => window.scrollTo(0, c.getBoundingClientRect().top + scrollY - 150));
  const box = await canvas.boundingBox();
  const y0 = await page.evaluate(() => scrollY);
  const x = box.x + box.width / 2, top = box.y + 10, bottom = Math.min(box.y + box.height - 10, 830);
  assert.ok(bottom - top > 150, `${bottom - top} px of canvas to drag over`);
  const cdp = await p.context.newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: top, id: 1 }] });
  for (let k = 1; k <= 12; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: top + ((bottom - top) * k) / 12, id: 1 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(300);
  const moved = y0 - (await page.evaluate(() => scrollY));
  assert.ok(moved > 100, `a drag over the transfer drawing scrolled the page ${moved} px`);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('the first orbit shows against the Earth it hugs: its line and the disc contrast 3:1, light and dark', async () => {
  // The default Hohmann transfer starts 300 km up, 2 px outside the disc at this size. The disc
  // (its centre and radius in the canvas's data-body) is drawn neutral; orbit 1 is drawn in
  // COLORS[0] (web/plot.mjs, with its dark-theme tone). WCAG 2.2 1.4.11 asks 3:1 of graphics.
  const lum = ([r, g, b]) => {
    const c = (v) => ((v /= 255) <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
    return 0.2126 * c(r) + 0.7152 * c(g) + 0.0722 * c(b);
  };
  for (const [scheme, line] of [['light', [0x1f, 0x5f, 0xbf]], ['dark', [0x79, 0xb0, 0xff]]]) {
    const p = await openPage(env, env.url, { colorScheme: scheme });
    await ready(p.page);
    await openAll(p.page);
    await p.page.locator('canvas[data-plot="transfer"]').scrollIntoViewIfNeeded();
    await frames(p.page);
    // The disc's colour halfway from its centre down (the phase angle's lines and arc lie above).
    const disc = await p.page.locator('canvas[data-plot="transfer"]').evaluate((c) => {
      const [x, y, r] = c.dataset.body.split(',').map(Number), k = c.width / c.clientWidth;
      const px = c.getContext('2d').getImageData(Math.round(x * k), Math.round((y + r / 2) * k), 1, 1).data;
      return [px[0], px[1], px[2], Math.PI * (r * k) ** 2];
    });
    assert.ok(disc[3] > 2000, `${scheme}: the disc covers ${disc[3]} pixels`);
    const [hi, lo] = [lum(disc), lum(line)].sort((a, b) => b - a);
    const ratio = (hi + 0.05) / (lo + 0.05);
    assert.ok(ratio >= 3, `${scheme}: orbit 1 against the disc (${disc.slice(0, 3)}) is ${ratio.toFixed(2)}:1`);
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('the work shows Lambert\'s and the propagation\'s iterations as a table, the core\'s rows', async () => {
  const { createApsis } = await import('../../wasm/apsis.mjs');
  const calc = await createApsis();
  const p = await openPage(env, PRECISE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  for (const id of ['orbit.lambert', 'orbit.propagate']) {
    const want = calc.solve(id, calc.problems().find((q) => q.id === id).example).steps.find((s) => s.table).table;
    await page.locator(sel(id, 'details > summary:has-text("Show the work")')).first().click();
    const got = await page.locator(sel(id, '.iterations table')).evaluate((t) => ({
      heads: [...t.tHead.rows[0].cells].map((c) => c.textContent.replace(/\s+/g, '')),
      rows: [...t.tBodies[0].rows].map((r) => [...r.cells].map((c) => Number(c.textContent))),
    }));
    assert.equal(got.heads[0], 'k', `${id} heads ${got.heads}`);
    assert.equal(got.heads.length, 3);
    assert.equal(got.rows.length, want.rows.length, `${id}: ${got.rows.length} rows shown, the core gives ${want.rows.length}`);
    got.rows.forEach((r, k) => {
      assert.equal(r[0], k);
      near(r[1], want.rows[k][1], 1e-9 * Math.abs(want.rows[k][1]), `${id} iterate ${k}`);
      near(r[2], want.rows[k][2], 1e-3 * Math.abs(want.rows[k][2]) + 1e-300, `${id} residual ${k}`);
    });
    assert.equal(got.rows.at(-1)[2], 0, `${id}: the last residual`);
  }
  assert.deepEqual(p.problems, []);
  await p.close();
});
