// The "Launch planning" part of the Launch section: a site picker for the planning panels, the
// launch-window timeline (windowplot.mjs) from launch.window, the ground track (groundtrack.mjs)
// of the orbit launch.initial_conditions gives, a table of windows, and the ΔV carried from
// launch.delta_v to rocket.staging. Every number comes from those panels' solutions.
import { h, flash } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { dataTable } from './table.mjs';
import { createGroundTrack } from './groundtrack.mjs';
import { createWindowPlot, utcText } from './windowplot.mjs';
import { wrapDegrees } from './angle.mjs';

const f = (v) => formatNumber(v, { digits: 3 });

/** app: the page's (calc, sites(), sitesChanged()); panels: Map of problem id → panel. */
export function createPlanning(app, panels) {
  const win = panels.get('launch.window'), ic = panels.get('launch.initial_conditions');
  const dvp = panels.get('launch.delta_v'), st = panels.get('rocket.staging');
  if (!win || !ic) return null;
  const num = (p, k) => p.fields.get(k)?.read().value;
  // The site at (lat, lon): within 0.01° in latitude and longitude (about a kilometre, the
  // tolerance core/catalog/problems/shared.cpp readSite allows beside a named site), the closest
  // one when several are. Coordinates near a site but not its own name none (a drawing said
  // "Cape Canaveral" for 28.5° N, 80.6° W, 11 km off).
  const nearest = (lat, lon) => {
    let best = null, bestD = Infinity;
    for (const s of app.sites()) {
      const dLat = Math.abs(s.lat_deg - lat), dLon = Math.abs(wrapDegrees(s.lon_deg - lon, -180));
      const d = Math.hypot(dLat, dLon);
      if (dLat <= 0.01 && dLon <= 0.01 && d < bestD) { best = s; bestD = d; }
    }
    return best;
  };
  const failed = (p) => p.error && { error: `${p.spec.title}: ${p.spec.inputs.find((i) => i.key === p.error.input)?.label ?? p.error.input ?? 'inputs'}: ${p.error.message}` };

  // The instant the initial conditions launch at (their utc box: a flown window writes it), and
  // which window that is when it is the window panel's own instant.
  const launchedAt = () => {
    const utc = ic.fields.get('utc')?.text().trim();
    if (!utc) return null;
    const o = !win.error && win.result?.outputs, date = win.fields.get('date').text().trim();
    const same = (k) => Number.isFinite(o?.[k]) && Date.parse(utcText(date, o[k]).replace(' ', 'T').replace(' UTC', 'Z')) === Date.parse(utc);
    return { utc: utc.replace('T', ' ').replace(/Z$/, ' UTC'), window: same('t_asc_s') ? 'northbound' : same('t_desc_s') ? 'southbound' : null };
  };
  const track = createGroundTrack(app, () => failed(ic) || (ic.result && (() => {
    const r = ic.result, o = r.outputs;
    if (!(o.period_s > 0)) return { error: 'the launched orbit is open (e ≥ 1): it has no revolutions to draw' };
    return { state: [o.x_km, o.y_km, o.z_km, o.vx_kms, o.vy_kms, o.vz_kms], thetaG: o.theta_g_deg, mu: r.constants.mu_km3s2, omega: r.constants.omega_rads,
      period: o.period_s, site: nearest(num(ic, 'lat_deg'), num(ic, 'lon_deg'))?.name, launched: launchedAt() };
  })()));
  const winSite = () => nearest(num(win, 'lat_deg'), num(win, 'lon_deg'));
  const timeline = createWindowPlot(() => failed(win) || (win.result && { date: win.fields.get('date').text().trim(), site: winSite(), outputs: win.result.outputs }));

  // The site picker sets latitude and longitude in the planning panels.
  const siteSel = h('select', { 'aria-label': 'Launch site for the planning panels' });
  // The menu names the site the launch-window panel stands on, whoever set its coordinates (a
  // preset, a permalink, typing, a flown window), and offers the placeholder elsewhere.
  const showSite = () => { siteSel.value = winSite()?.id ?? ''; };
  const fillSites = () => {
    siteSel.replaceChildren(h('option', { value: '', text: '— pick a site —' }), ...app.sites().map((s) => h('option', { value: s.id, text: s.name })));
    showSite();
  };
  fillSites();
  siteSel.addEventListener('change', () => {
    const s = app.sites().find((x) => x.id === siteSel.value);
    if (!s) return;
    // The window panel's own site menu names it too (a catalogue site: it says which azimuths the
    // range allows); a site added on the page has coordinates only.
    const catalogued = [...(win.fields.get('site')?.input.options ?? [])].some((o) => o.value === s.id);
    win.load({ site: catalogued ? s.id : '', lat_deg: s.lat_deg, lon_deg: s.lon_deg });
    ic.load({ lat_deg: s.lat_deg, lon_deg: s.lon_deg });
    dvp?.load({ lat_deg: s.lat_deg });
    update();
  });

  // Fly a window: the initial conditions take its ground azimuth and UTC instant (θ_g from GMST).
  const status = h('p', { class: 'status', role: 'status' });
  const fly = (dir) => {
    const o = !win.error && win.result?.outputs, t = o?.[`t_${dir}_s`];
    if (!Number.isFinite(t)) { status.textContent = `No ${dir === 'asc' ? 'northbound' : 'southbound'} window to fly: see the launch-window panel.`; return; }
    const iso = utcText(win.fields.get('date').text().trim(), t).replace(' ', 'T').replace(' UTC', 'Z');
    ic.load({ lat_deg: num(win, 'lat_deg'), lon_deg: num(win, 'lon_deg'), az_deg: o[`az_${dir}_rot_deg`], theta_g_deg: '', utc: iso });
    dvp?.load({ lat_deg: num(win, 'lat_deg'), inc_deg: num(win, 'inc_deg'), descending: String(dir === 'desc') });
    status.textContent = `Initial conditions set to the ${dir === 'asc' ? 'northbound' : 'southbound'} window: ${iso}, ground azimuth ${f(o[`az_${dir}_rot_deg`])}°.`;
    update();
  };

  // The windows table: rows copied from the launch-window panel's solution when added.
  const columns = [{ key: 'site', label: 'Site' }, { key: 'date', label: 'Date' }, { key: 'tn', label: 'Northbound (UTC)' }, { key: 'ts', label: 'Southbound (UTC)' },
    ...['Az north, inertial', 'Az north, rotating Earth', 'Az south, inertial', 'Az south, rotating Earth'].map((label, i) => ({ key: `a${i}`, label, unit: 'deg', numeric: true }))];
  const table = dataTable({ name: 'windows', caption: 'Launch windows', columns });
  const rows = [];
  const showRows = () => table.setRows(rows.map((r, i) => ({ ...r, key: String(i), actions: h('button', { type: 'button', class: 'small', text: 'Remove', 'aria-label': `Remove window row ${i + 1}`, onclick: () => { rows.splice(i, 1); showRows(); } }) })));
  const addBtn = h('button', { type: 'button', class: 'small', 'data-add-window': '', text: 'Add to the windows table', onclick: () => {
    if (win.error || !win.result) return flash(addBtn, 'Fix the inputs first');
    const o = win.result.outputs, date = win.fields.get('date').text().trim(), s = winSite();
    const t = (k) => (Number.isFinite(o[k]) ? utcText(date, o[k]).slice(11) : '—');
    const az = [o.az_asc_deg, o.az_asc_rot_deg, o.az_desc_deg, o.az_desc_rot_deg];
    rows.push({ cells: [s?.name ?? `${f(num(win, 'lat_deg'))}°, ${f(num(win, 'lon_deg'))}°`, date, t('t_asc_s'), t('t_desc_s'), ...az.map((v) => (Number.isFinite(v) ? f(v) : '—'))], sort: [null, date, o.t_asc_s, o.t_desc_s, ...az] });
    showRows();
    flash(addBtn, 'Added');
  } });
  win.el.querySelector('.panel-tools')?.prepend(addBtn);

  // Carry ΔV: the total with losses when given (dv_total_kms), else the velocity-triangle ΔV.
  if (dvp && st) {
    const note = h('p', { class: 'status', role: 'status', 'data-carry-status': '' });
    const carry = h('button', { type: 'button', class: 'small', 'data-carry-dv': '', text: 'Carry ΔV to staging', onclick: () => {
      const o = !dvp.error && dvp.result?.outputs;
      if (!o) { note.textContent = 'Fix the ΔV inputs first: nothing was carried.'; return; }
      const total = Number.isFinite(o.dv_total_kms), v = total ? o.dv_total_kms : o.dv_kms;
      st.load({ dv_kms: String(v) });
      st.el.scrollIntoView({ block: 'start' });
      st.fields.get('dv_kms')?.input.focus({ preventScroll: true });
      note.textContent = `ΔV = ${f(v)} km/s (${total ? 'with the gravity and drag losses' : 'no losses given: the velocity-triangle ΔV'}) carried into Rocket staging${st.error ? `, which reports: ${st.error.message}` : ''}.`;
    } });
    dvp.el.querySelector('.panel-tools')?.append(carry);
    dvp.el.querySelector('.panel-tools')?.after(note);
  }

  // Redraw after a solve of the panels drawn, or a change of the sites (a panel keeps its last
  // solution by identity), once per task however many panels solved (a preset change solves all).
  let seen = [];
  function update() {
    const now = [win.result, win.error, ic.result, ic.error, app.sites().length];
    if (now.every((x, i) => x === seen[i])) return;
    seen = now;
    showSite();
    track.update();
    timeline.update();
  }
  let timer = 0;
  function changed() { clearTimeout(timer); timer = setTimeout(update, 0); }
  app.onSolved?.(changed);
  addEventListener('beforeprint', () => { track.plot.flush(); timeline.plot.flush(); });
  update();

  const flyBar = h('div', { class: 'toolbar noprint', role: 'toolbar', 'aria-label': 'Fly a window' },
    h('button', { type: 'button', class: 'small', text: 'Fly the northbound window', onclick: () => fly('asc') }),
    h('button', { type: 'button', class: 'small', text: 'Fly the southbound window', onclick: () => fly('desc') }));
  const tableEl = h('div', { class: 'homework-table' }, table.el);
  showRows();
  return {
    kids: [h('div', { class: 'plot-controls' }, h('label', null, 'Site ', siteSel), flyBar), status, timeline.el, track.el, tableEl],
    embeds: [['plot:groundtrack', track.el], ['plot:window', timeline.el], ['table:windows', tableEl]],
    track, timeline, update,
    /** The site list changed (a custom site added or removed): the picker and drawings follow. */
    sitesChanged() { fillSites(); changed(); },
  };
}
