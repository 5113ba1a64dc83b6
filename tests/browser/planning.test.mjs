// Launch planning (web/planning.mjs, windowplot.mjs, groundtrack.mjs): from the Cape to 51.6°, the
// page shows the two windows with their azimuths (the southbound one outside the Eastern Range's
// 35–120°), the timeline and the ground track are inked, the track starts at the site, the ΔV is
// carried into staging, the windows table copies, bad values draw nothing stale; embeds; a phone.
import test from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, openPage, ready, frames, ink, fill, sel, output, panelError, near, PHONE, openAll } from './helpers.mjs';
import { createApsis } from '../../wasm/apsis.mjs';

const env = await startBrowser();
test.after(() => env.close());
const calc = await createApsis();
const CAPE = calc.sites().find((s) => s.id === 'cape-canaveral');
const WIN = { lat_deg: CAPE.lat_deg, lon_deg: CAPE.lon_deg, inc_deg: 51.6, raan_deg: 200, date: '2025-06-01' };
const alt = (page, plot) => page.locator(`canvas[data-plot="${plot}"]`).evaluate((e) => document.getElementById(e.getAttribute('aria-describedby')).textContent);
const f3 = (v) => v.toFixed(3);

async function planned(page) {
  await page.getByLabel('Launch site for the planning panels').selectOption('cape-canaveral');
  for (const k of ['inc_deg', 'raan_deg', 'date']) await fill(page, 'launch.window', k, String(WIN[k]));
  await frames(page);
}

test('Cape to 51.6°: two windows, the timeline, the ground track from the site, carry ΔV, the windows table', async () => {
  const p = await openPage(env, env.url);
  const { page, problems } = p;
  await ready(page);
  await openAll(page);
  await planned(page);
  // The page computes with its header's preset, the course's (issue 25).
  const want = calc.solve('launch.window', { ...WIN, constants: 'course' });
  assert.ok(want.ok);
  const o = want.outputs;
  assert.equal(await output(page, 'launch.window', 'n_windows'), 2);
  near(await output(page, 'launch.window', 'az_asc_deg'), o.az_asc_deg, 1e-3, 'northbound azimuth');
  near(await output(page, 'launch.window', 'az_desc_deg'), o.az_desc_deg, 1e-3, 'southbound azimuth');

  // The timeline: inked; its text names both windows, the UTC instants and the azimuths; the
  // southbound ones (ground azimuth > 120°) are outside the Cape's range, the northbound inside.
  const tl = await ink(page, 'window');
  assert.ok(tl.n > tl.total * 0.01, `timeline ink ${tl.n}`);
  const text = await alt(page, 'window');
  const hms = (t) => new Date(Date.parse('2025-06-01T00:00:00Z') + Math.round(t) * 1000).toISOString().slice(11, 19);
  assert.match(text, new RegExp(`[Nn]orthbound 2025-06-01 ${hms(o.t_asc_s)} UTC, azimuth ${o.az_asc_deg.toFixed(2)}°`));
  assert.match(text, new RegExp(`[Ss]outhbound 2025-06-01 ${hms(o.t_desc_s)} UTC, azimuth ${o.az_desc_deg.toFixed(2)}°`));
  assert.ok(o.az_desc_rot_deg > 120 && o.az_asc_rot_deg > 35 && o.az_asc_rot_deg < 120);
  assert.equal((text.match(/southbound[^;]*forbidden/gi) ?? []).length, 4, text);
  assert.equal((text.match(/northbound[^;]*forbidden/gi) ?? []).length, 0);
  // The list is a new sentence: it starts with a capital.
  assert.match(text, /allows azimuths 35\.00° to 120\.00°\. (North|South)bound 2025-06-01 /);

  // Fly the northbound window: the initial conditions take its instant and ground azimuth, and the
  // ground track starts at the Cape; its readout there says t = 0 and the site's coordinates.
  await page.getByRole('button', { name: 'Fly the northbound window' }).click();
  await frames(page);
  assert.equal(await panelError(page, 'launch.initial_conditions'), null);
  near(await output(page, 'launch.initial_conditions', 'inc_deg'), 51.6, 0.3, 'the flown orbit’s inclination');
  near(await output(page, 'launch.initial_conditions', 'raan_deg'), 200, 0.5, 'the flown orbit’s RAAN');
  const gt = await ink(page, 'groundtrack');
  assert.ok(gt.n > gt.total * 0.03, `ground track ink ${gt.n}`);
  const canvas = page.locator('canvas[data-plot="groundtrack"]');
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const bw = Math.min(box.width - 58, (box.height - 44) * 2);
  await page.mouse.move(box.x + 46 + ((CAPE.lon_deg + 180) / 360) * bw, box.y + 8 + ((90 - CAPE.lat_deg) / 180) * (bw / 2));
  const readout = await page.locator('figure.plot-groundtrack .readout').textContent();
  assert.match(readout, /t = 0\.0 min/);
  assert.match(readout, /latitude 28\.40° N/);
  assert.match(readout, /longitude 80\.61° W/);
  assert.match(await alt(page, 'groundtrack'), /2 revolutions .* from Cape Canaveral Space Force Station \(28\.40° N, 80\.61° W\)/);
  // The track is the window just flown: its text names that window's instant, and it heads north;
  // flying the southbound window redraws it from that instant, heading south.
  assert.match(await alt(page, 'groundtrack'), new RegExp(`launched 2025-06-01 ${hms(o.t_asc_s)} UTC \\(the northbound window\\), θ_g = [\\d.]+° at launch, heading north\\.`));
  const north = await page.evaluate(() => document.querySelector('canvas[data-plot="groundtrack"]').toDataURL());
  await page.getByRole('button', { name: 'Fly the southbound window' }).click();
  await frames(page);
  assert.match(await alt(page, 'groundtrack'), new RegExp(`launched 2025-06-01 ${hms(o.t_desc_s)} UTC \\(the southbound window\\), θ_g = [\\d.]+° at launch, heading south\\.`));
  assert.notEqual(await page.evaluate(() => document.querySelector('canvas[data-plot="groundtrack"]').toDataURL()), north, 'the drawing changed');
  await page.getByRole('button', { name: 'Fly the northbound window' }).click();
  await frames(page);
  // Three revolutions draw more.
  await page.getByLabel('Ground track revolutions', { exact: true }).selectOption('3');
  await frames(page);
  const gt3 = await ink(page, 'groundtrack');
  assert.notEqual(gt3.h, gt.h);
  assert.match(await alt(page, 'groundtrack'), /3 revolutions/);

  // Carry ΔV: the total with losses fills staging's dv_kms, and staging computes.
  await fill(page, 'launch.delta_v', 'loss_gravity_kms', '1.5');
  await fill(page, 'launch.delta_v', 'loss_drag_kms', '0.3');
  const total = await page.locator(sel('launch.delta_v', '[data-output="dv_total_kms"]')).getAttribute('data-value');
  await page.getByRole('button', { name: 'Carry ΔV to staging' }).click();
  assert.equal(await page.locator(sel('rocket.staging', '[data-input="dv_kms"]')).inputValue(), total);
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.input), 'dv_kms');
  assert.match(await page.locator(sel('launch.delta_v', '[data-carry-status]')).textContent(), /carried into Rocket staging/);
  const stagingIn = await page.locator(sel('rocket.staging', '[data-input]')).evaluateAll((els) => Object.fromEntries(els.filter((e) => e.tagName === 'INPUT' && e.value !== '' && e.type === 'text').map((e) => [e.dataset.input, +e.value])));
  const stage = calc.solve('rocket.staging', stagingIn);
  assert.ok(stage.ok, JSON.stringify(stage.error));
  near(await output(page, 'rocket.staging', 'm0_kg'), stage.outputs.m0_kg, 1, 'lift-off mass');

  // The windows table: one row, copied as CSV, Markdown and LaTeX with the core's values.
  await page.getByRole('button', { name: 'Add to the windows table' }).click();
  const rows = page.locator('[data-table="windows"] tbody tr');
  assert.equal(await rows.count(), 1);
  const copied = [];
  for (const fmt of ['csv', 'markdown', 'latex']) {
    await page.locator(`[data-table="windows"]`).locator('xpath=ancestor::div[contains(@class,"table-wrap")]').locator(`[data-copy="${fmt}"]`).click();
    copied.push(await page.evaluate(() => window.__clip.at(-1)));
  }
  for (const t of copied) {
    for (const v of [hms(o.t_asc_s), hms(o.t_desc_s), f3(o.az_asc_deg), f3(o.az_asc_rot_deg), f3(o.az_desc_deg), f3(o.az_desc_rot_deg), '2025-06-01', 'Cape Canaveral']) assert.ok(t.includes(v), `${v} in ${t}`);
  }
  assert.match(copied[0], /^Site,Date,/);
  assert.match(copied[1], /^\| Site \| Date \|/);
  assert.match(copied[2], /\\begin\{tabular\}/);
  await rows.first().getByRole('button', { name: /Remove/ }).click();
  assert.equal(await page.locator('[data-table="windows"] tbody tr').count(), 0);

  // Bad values: an inclination below the Cape's latitude is unreachable; the error names it and
  // the timeline draws no window; the table takes no row. A bad speed clears the ground track.
  await fill(page, 'launch.window', 'inc_deg', '20');
  await frames(page);
  assert.match(await panelError(page, 'launch.window'), /nclination/);
  const werr = await page.locator('figure.plot-window [role=alert]').textContent();
  assert.match(werr, /Target inclination|inc_deg|Inclination/);
  assert.match(await alt(page, 'window'), /^No launch windows/);
  assert.ok((await ink(page, 'window')).n < tl.n, 'no window marks left');
  await page.getByRole('button', { name: 'Add to the windows table' }).click();
  assert.equal(await page.locator('[data-table="windows"] tbody tr').count(), 0);
  await fill(page, 'launch.initial_conditions', 'v0_kms', '-1');
  await frames(page);
  assert.match(await page.locator('figure.plot-groundtrack [role=alert]').textContent(), /Earth-relative speed/);
  assert.match(await alt(page, 'groundtrack'), /^No ground track/);
  assert.ok((await ink(page, 'groundtrack')).n < gt.n, 'no track left');
  await page.mouse.move(box.x + 46 + ((CAPE.lon_deg + 180) / 360) * bw, box.y + 8 + ((90 - CAPE.lat_deg) / 180) * (bw / 2) + 1);
  assert.equal(await page.locator('figure.plot-groundtrack .readout').isHidden(), true);
  assert.deepEqual(problems, []);
  await p.close();
});

test('the site menu names the site the launch-window panel stands on, whoever set it', async () => {
  const p = await openPage(env, env.url);
  const { page, problems } = p;
  await ready(page);
  await openAll(page);
  const menu = page.getByLabel('Launch site for the planning panels');
  const shown = async () => { await frames(page); return menu.inputValue(); };
  const lat = () => page.locator(sel('launch.window', '[data-input="lat_deg"]')).inputValue();
  const lon = () => page.locator(sel('launch.window', '[data-input="lon_deg"]')).inputValue();
  // On load the panel stands at 28.5°, -80.6°, 0.10° (11 km) from the Cape's reference point:
  // no site's coordinates, so the menu names none (it named the Cape: issue 25).
  const nearest = (la, lo) => calc.sites().map((s) => ({ id: s.id, d: Math.hypot(s.lat_deg - la, s.lon_deg - lo) })).sort((a, b) => a.d - b.d)[0];
  const off = nearest(Number(await lat()), Number(await lon()));
  assert.ok(off.id === 'cape-canaveral' && off.d > 0.05, JSON.stringify(off));
  assert.equal(await shown(), '');
  // The menu's pick moves the panel, and stays shown; of two sites 0.21° apart, each is itself.
  for (const id of ['ksc-lc39a', 'cape-canaveral', 'baikonur']) {
    await menu.selectOption(id);
    assert.equal(await shown(), id);
    near(Number(await lat()), calc.sites().find((s) => s.id === id).lat_deg, 1e-9, `${id} latitude`);
  }
  // Coordinates typed into the panel: the placeholder away from every site, the site on one.
  await fill(page, 'launch.window', 'lat_deg', '10');
  assert.equal(await shown(), '');
  const kourou = calc.sites().find((s) => s.id === 'kourou');
  await fill(page, 'launch.window', 'lat_deg', String(kourou.lat_deg));
  await fill(page, 'launch.window', 'lon_deg', String(kourou.lon_deg));
  assert.equal(await shown(), 'kourou');
  // On a desktop the menu shows the chosen site's whole name (web/style.css: as wide as the
  // chosen entry; it was cut at 16em).
  await menu.selectOption('ksc-lc39a');
  const fit = await menu.evaluate((m) => {
    const c = document.createElement('canvas').getContext('2d');
    const cs = getComputedStyle(m);
    c.font = `${cs.fontSize} ${cs.fontFamily}`;
    return { name: m.selectedOptions[0].textContent, need: c.measureText(m.selectedOptions[0].textContent).width, have: m.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 16 };
  });
  assert.ok(fit.have >= fit.need, `"${fit.name}" needs ${fit.need} px, the menu has ${fit.have}`);
  assert.deepEqual(problems, []);
  await p.close();
});

test('?embed=plot:groundtrack, plot:window and table:windows show that part alone', async () => {
  for (const [name, q] of [['plot:groundtrack', 'canvas[data-plot="groundtrack"]'], ['plot:window', 'canvas[data-plot="window"]'], ['table:windows', '[data-table="windows"]']]) {
    const p = await openPage(env, `${env.url}?embed=${name}`);
    await ready(p.page);
    await openAll(p.page);
    await frames(p.page);
    assert.equal(await p.page.locator(q).count(), 1, name);
    assert.equal(await p.page.locator('section.panel').count(), 0, `${name} alone`);
    if (name.startsWith('plot:')) {
      const c = await ink(p.page, name.slice(5));
      assert.ok(c.n > c.total * 0.01, `${name} inked`);
    }
    assert.deepEqual(p.problems, []);
    await p.close();
  }
});

test('phone: no sideways overflow, and one finger scrolls the page over both new drawings', async () => {
  const p = await openPage(env, env.url, PHONE);
  const { page } = p;
  await ready(page);
  await openAll(page);
  await planned(page);
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= 390), 'no horizontal overflow');
  const cdp = await p.context.newCDPSession(page);
  for (const plot of ['window', 'groundtrack']) {
    const canvas = page.locator(`canvas[data-plot="${plot}"]`);
    await canvas.evaluate((c) => window.scrollTo(0, c.getBoundingClientRect().top + scrollY - 150));
    const box = await canvas.boundingBox();
    const y0 = await page.evaluate(() => scrollY);
    const x = box.x + box.width / 2, top = box.y + 5, bottom = box.y + box.height - 5;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: top, id: 1 }] });
    for (let k = 1; k <= 12; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: top + ((bottom - top) * k) / 12, id: 1 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await page.waitForTimeout(300);
    const moved = y0 - (await page.evaluate(() => scrollY));
    assert.ok(moved > 0.6 * (bottom - top), `a drag of ${bottom - top} px over the ${plot} drawing scrolled the page ${moved} px`);
  }
  for (const el of await page.locator('.block:has(canvas[data-plot="groundtrack"]) :is(button, select)').all()) {
    const b = await el.boundingBox();
    if (b) assert.ok(b.width >= 24 && b.height >= 24, `target ${b.width}×${b.height}`);
  }
  await p.close();
});

test('the window panel: clock times in UTC or the reader\'s zone, its own site menu and a date picker; the ground track names a site only on its coordinates', async () => {
  const p = await openPage(env, env.url, { timezoneId: 'America/New_York' });
  const { page, problems } = p;
  await ready(page);
  await openAll(page);
  await planned(page);
  const P = 'launch.window', o = calc.solve(P, { ...WIN, site: 'cape-canaveral', constants: 'course' }).outputs;
  // The planning menu put the Cape in the panel's own menu, which says which azimuth it allows.
  assert.equal(await page.locator(sel(P, '[data-input="site"]')).inputValue(), 'cape-canaveral');
  assert.match(await page.locator(sel(P, 'ul.warnings')).textContent(), /allows launch azimuths from 35° to 120° over the ground: the northbound azimuth/);
  near(await output(page, P, 'az_allowed_deg'), o.az_asc_deg, 1e-3, 'the allowed azimuth');
  // Each instant with its clock time: UTC, then New York's (EDT in June, 4 h behind).
  const at = (t, shift = 0) => new Date(Date.parse('2025-06-01T00:00:00Z') + (Math.round(t) + shift) * 1000).toISOString();
  const clock = (k) => page.locator(sel(P, `[data-clock="${k}"]`)).textContent();
  assert.equal(await clock('t_asc_s'), ` · ${at(o.t_asc_s).slice(11, 19)} UTC`);
  assert.equal(await clock('t_desc1_s'), ` · ${at(o.t_desc1_s).slice(0, 10)} ${at(o.t_desc1_s).slice(11, 19)} UTC`);
  await page.locator(sel(P, 'select[data-zone]')).selectOption('local');
  const ny = at(o.t_asc_s, -4 * 3600);
  assert.equal(await clock('t_asc_s'), ` · ${ny.slice(0, 10) === '2025-06-01' ? '' : `${ny.slice(0, 10)} `}${ny.slice(11, 19)} EDT`);
  // The date picker writes the date box, and the panel solves for the new day.
  await page.locator(sel(P, 'input[type="date"]')).fill('2025-06-02');
  assert.equal(await page.locator(sel(P, '[data-input="date"]')).inputValue(), '2025-06-02');
  near(await output(page, P, 't_asc_s'), calc.solve(P, { ...WIN, date: '2025-06-02' }).outputs.t_asc_s, 0.01, 'the next day’s window');
  // 0.10° from the Cape is not the Cape: the ground track says "launch site", not its name.
  await page.getByRole('button', { name: 'Fly the northbound window' }).click();
  assert.match(await alt(page, 'groundtrack'), /from Cape Canaveral Space Force Station/);
  await fill(page, 'launch.initial_conditions', 'lat_deg', '28.5');
  await frames(page);
  assert.match(await alt(page, 'groundtrack'), /from launch site \(28\.50° N/);
  assert.deepEqual(problems, []);
  await p.close();
});
