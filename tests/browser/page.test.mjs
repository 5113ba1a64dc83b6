// The page over http (dist/index.html under the CSP header) and the single file from file://
// (dist/apsis.html under its own meta CSP): every panel computes its example, the homework's
// Question 1–6 numbers appear when their inputs are entered (values: shared/reference/seed-cases.json),
// and there are no console errors, CSP violations or requests off the origin.
import test from 'node:test';
import assert from 'node:assert/strict';
import { get } from 'node:http';
import { pathToFileURL } from 'node:url';
import { startBrowser, openPage, ready, chooseUnit, fill, setUnit, output, panelError, near, sel, lonelySingleFile, dist, openAll } from './helpers.mjs';

const env = await startBrowser();
test.after(() => env.close());

async function homework(t, page) {
  // Every panel computes its pre-filled example.
  const ids = await page.locator('[data-problem]').evaluateAll((els) => els.map((e) => e.dataset.problem));
  assert.ok(ids.length >= 11, `panels: ${ids}`);
  for (const id of ids) {
    assert.equal(await panelError(page, id), null, `${id} shows an error for its example`);
    const shown = await page.locator(sel(id, '[data-output]')).evaluateAll((els) => els.filter((e) => !e.closest('tr').hidden && Number.isFinite(parseFloat(e.textContent))).length);
    assert.ok(shown > 0, `${id} shows no numbers`);
  }

  // Questions 1 and 2: rp 7000 km, ra 10000 km, ν 90°, the answer key's constants.
  for (const [k, v] of [['rp_km', 7000], ['ra_km', 10000], ['nu_deg', 90], ['constants', 'course']]) await fill(page, 'orbit.shape', k, v);
  near(await output(page, 'orbit.shape', 'e'), 0.1765, 5e-5, 'Q1 e');
  near(await output(page, 'orbit.shape', 'a_km'), 8500, 0.5, 'Q1 a');
  near(await output(page, 'orbit.shape', 'p_km'), 8235.2, 0.5, 'Q1 p');
  near(await output(page, 'orbit.shape', 'alt_km'), 1855, 0.5, 'Q1 altitude');
  near(await output(page, 'orbit.shape', 'v_kms'), 7.064, 0.001, 'Q2 v');
  near(await output(page, 'orbit.shape', 'period_s'), 7799, 1, 'Q2 period');

  // Question 3: two points.
  for (const [k, v] of [['r1_km', 7925], ['nu1_deg', 126], ['r2_km', 7232], ['nu2_deg', 58], ['constants', 'course']]) await fill(page, 'orbit.two_points', k, v);
  near(await output(page, 'orbit.two_points', 'e'), 0.08162, 5e-5, 'Q3 e');
  near(await output(page, 'orbit.two_points', 'a_km'), 7595.4, 0.05, 'Q3 a');
  near(await output(page, 'orbit.two_points', 'alt_p_km'), 595.46, 0.05, 'Q3 perigee altitude');
  near(await output(page, 'orbit.two_points', 'period_s'), 6587.7, 0.1, 'Q3 period');

  // Question 4: Halley, a in AU; the outputs follow the unit chosen for the input.
  await fill(page, 'orbit.shape', 'rp_km', '');
  await fill(page, 'orbit.shape', 'ra_km', '');
  await setUnit(page, 'orbit.shape', 'a_km', 'AU');
  for (const [k, v] of [['a_km', 17.834144], ['e', 0.9671429], ['nu_deg', 0], ['body', 'sun']]) await fill(page, 'orbit.shape', k, v);
  assert.equal(await panelError(page, 'orbit.shape'), null);
  near(await output(page, 'orbit.shape', 'rp_km'), 0.58598, 5e-6, 'Q4 perihelion, AU');
  near(await output(page, 'orbit.shape', 'ra_km'), 35.0823, 5e-4, 'Q4 aphelion, AU');
  near(await output(page, 'orbit.shape', 'energy_km2s2'), -24.87161, 5e-5, 'Q4 energy');
  near(await output(page, 'orbit.shape', 'v_kms'), 54.572, 5e-4, 'Q4 speed');
  await chooseUnit(page.locator(sel('orbit.shape', 'tr:has([data-output="rp_km"]) select')), 'km');
  near(await output(page, 'orbit.shape', 'rp_km'), 87661098.9, 1, 'Q4 perihelion, km');
  await chooseUnit(page.locator(sel('orbit.shape', 'tr:has([data-output="period_s"]) select')), 'yr');
  near(await output(page, 'orbit.shape', 'period_s'), 75.316, 5e-4, 'Q4 period in Julian years');

  // Question 5b: the panel with the homework's radius and rate, and the sites table (course preset).
  for (const [k, v] of [['lat_deg', 28.396837], ['site_radius_km', 6371], ['omega_rads', 7.27e-5]]) await fill(page, 'earth.site_speed', k, v);
  near(await output(page, 'earth.site_speed', 'v_ms'), 407.44, 0.006, 'Q5b Cape Canaveral');
  const speeds = await page.locator('[data-table="launch-sites"] tbody tr').evaluateAll((rows) => rows.slice(0, 5).map((r) => parseFloat(r.cells[4].textContent)));
  assert.deepEqual(speeds, [407.44, 449.93, 461.3, 88.97, 323.97]);

  // Question 5c: the three scenarios, pre-filled.
  const sc = await page.locator('[data-table="launch-scenarios"] tbody tr').evaluateAll((rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
  const col = { vc: 5, dv: 7, dvf: 8 };
  near(parseFloat(sc[0][col.vc]), 7.783, 6e-4, 'Q5c(i) v_circ');
  near(parseFloat(sc[0][col.dv]), 7.7938, 6e-4, 'Q5c(i) ΔV triangle');
  near(parseFloat(sc[0][col.dvf]), 7.783, 6e-4, 'Q5c(i) ΔV shortcut');
  near(parseFloat(sc[1][col.vc]), 7.725, 6e-4, 'Q5c(ii) v_circ');
  near(parseFloat(sc[1][col.dv]), 7.2634, 6e-4, 'Q5c(ii) ΔV');
  near(parseFloat(sc[2][col.vc]), 7.668, 6e-4, 'Q5c(iii) v_circ');
  near(parseFloat(sc[2][col.dvf]), 7.6675, 6e-4, 'Q5c(iii) ΔV shortcut');
  // and the panel
  for (const [k, v] of [['lat_deg', 5.15518], ['alt_km', 300], ['inc_deg', ''], ['az_deg', 90], ['constants', 'course']]) await fill(page, 'launch.delta_v', k, v);
  near(await output(page, 'launch.delta_v', 'dv_kms'), 7.2634, 6e-4, 'Q5c(ii) panel ΔV');

  // Question 6: the two azimuths.
  for (const [k, v] of [['lat_deg', 28.397], ['inc_deg', 51.6], ['constants', 'course']]) await fill(page, 'launch.azimuth', k, v);
  near(await output(page, 'launch.azimuth', 'az_asc_deg'), 44.919, 6e-4, 'Q6 northbound azimuth');
  near(await output(page, 'launch.azimuth', 'az_desc_deg'), 135.081, 6e-4, 'Q6 southbound azimuth');

  // The worked solution renders as MathML.
  const work = page.locator(sel('orbit.two_points', 'details.work'));
  await work.locator(':scope > summary').click();   // its own summary, not its "Symbols" list's
  assert.ok((await work.locator('math').count()) >= 2, 'the work has MathML');
  assert.ok((await work.locator('.boxed').count()) >= 1, 'the work has boxed answers');
}

async function firstResult(page) {
  return page.evaluate(() => performance.getEntriesByName('apsis:first-result')[0]?.startTime);
}

test('dist/index.html over http: the homework numbers, no errors, no violations', async (t) => {
  const p = await openPage(env, env.url);
  await ready(p.page);
  await openAll(p.page);
  t.diagnostic(`navigation → apsis:first-result: ${(await firstResult(p.page)).toFixed(0)} ms (http)`);
  await homework(t, p.page);
  assert.deepEqual(await p.page.evaluate(() => window.__violations), []);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('dist/apsis.html alone in a folder, from file://: the homework numbers, no errors, no violations', async (t) => {
  const p = await openPage(env, pathToFileURL(`${lonelySingleFile()}/apsis.html`).href, { origin: null });
  await ready(p.page);
  await openAll(p.page);
  t.diagnostic(`navigation → apsis:first-result: ${(await firstResult(p.page)).toFixed(0)} ms (file://)`);
  await homework(t, p.page);
  assert.deepEqual(await p.page.evaluate(() => window.__violations), []);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('dist/apsis.html over http runs under the CSP plus its own inline hashes', async () => {
  const p = await openPage(env, `${env.url}apsis.html`);
  await ready(p.page);
  await openAll(p.page);
  near(await output(p.page, 'orbit.shape', 'alt_km'), 1855.3, 0.05, 'Q1 altitude');
  assert.deepEqual(await p.page.evaluate(() => window.__violations), []);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('dist/index.html from file://: classic scripts load, Question 1 computes, no violations', async () => {
  // Chromium refuses module scripts from file:// (opaque origin), so the site's three scripts are
  // classic ones (scripts/bundle-web.mjs); the page must compute, not stay at "Loading…".
  const p = await openPage(env, pathToFileURL(`${dist}index.html`).href, { origin: null });
  await ready(p.page);
  await openAll(p.page);
  assert.equal(await p.page.locator('#status').count(), 0, 'the loading notice is gone');
  // The three of the HTML, and the chapters' files (classic too, added to <head> as their
  // chapters were built).
  const scripts = await p.page.locator('script').evaluateAll((els) => els.map((e) => [e.getAttribute('src'), e.type]));
  // (apsis-solar.js, the solar system's wasm module, comes the same way.)
  const chapter = (src) => /^apsis-(launch|transfers|interplanetary|assignments|solar)\.js$/.test(src);
  assert.deepEqual(scripts.filter(([src]) => !chapter(src)), [['apsis-head.js', ''], ['apsis-wasm.js', ''], ['apsis.js', '']]);
  assert.deepEqual(scripts.filter(([src]) => chapter(src)).map(([src, type]) => `${src} ${type}`).sort(), ['assignments', 'interplanetary', 'launch', 'solar', 'transfers'].map((n) => `apsis-${n}.js `));
  for (const [k, v] of [['rp_km', 7000], ['ra_km', 10000], ['nu_deg', 90], ['constants', 'course']]) await fill(p.page, 'orbit.shape', k, v);
  near(await output(p.page, 'orbit.shape', 'alt_km'), 1855.29, 0.05, 'Q1 altitude (shown as 1855.3)');
  near(await output(p.page, 'orbit.shape', 'e'), 0.1765, 5e-5, 'Q1 e');
  assert.deepEqual(await p.page.evaluate(() => window.__violations), []);
  assert.deepEqual(p.problems, []);
  await p.close();
});

test('the server sends the CSP and the right types', async () => {
  for (const [path, type] of [['', 'text/html'], ['apsis-head.js', 'text/javascript'], ['apsis.js', 'text/javascript'], ['apsis-launch.js', 'text/javascript'], ['apsis-solar.js', 'text/javascript'], ['apsis-wasm.js', 'text/javascript'], ['apsis.css', 'text/css']]) {
    const r = await fetch(env.url + path);
    assert.equal(r.status, 200, path);
    assert.ok(r.headers.get('content-type').startsWith(type), `${path}: ${r.headers.get('content-type')}`);
    assert.match(r.headers.get('content-security-policy'), /^default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; font-src data:$/);
  }
  const raw = (path) => new Promise((ok, fail) => get({ host: '127.0.0.1', port: env.server.port, path }, (r) => { r.resume(); ok(r.statusCode); }).on('error', fail));
  assert.equal(await raw('/..%2fpackage.json'), 403);
  assert.equal(await raw('/missing.txt'), 404);
});
