// Homework tables: a sortable table with copy-as CSV / Markdown / LaTeX and CSV download, and the
// three tables of the assignment (launch sites, launch scenarios, orbit results). Each cell's
// number comes from calc.solve; the exports carry exactly the text on screen.
import { h, replaceKids, selectOf, download } from './dom.mjs';
import { formatNumber, readNumber, prettyUnit } from '../wasm/format.mjs';
import { toCSV } from './export.mjs';
import { putNumber } from './digits.mjs';
import { copyButtons } from './copybar.mjs';
import { joinFields, splitFields } from './state.mjs';

/** A table of `columns` ({ key, label, unit, numeric, jd, answer }: jd, a column of Julian dates,
 *  keeps its digits ungrouped) with sorting and exports.
 *  setRows(rows): rows are { cells: [text], sort: [value], actions?: Node, error?: text }.
 *  With `cards`, a phone shows each row as a card, one "label value" line a cell, the `answer`
 *  columns first (web/style.css): the table keeps explicit roles, since a browser may drop a
 *  table's semantics once its display changes, and each cell its column's name (data-label). */
export function dataTable({ name, caption, columns, onSort, cards = false }) {
  let rows = [];
  let sort = null;   // { col, dir: 1 | -1 }
  const thead = h('thead');
  const tbody = h('tbody');
  const role = (r) => (cards ? r : null);
  const table = h('table', { class: cards ? 'data cards' : 'data', 'data-table': name, role: role('table') }, h('caption', { text: caption }), thead, tbody);
  if (cards) { thead.setAttribute('role', 'rowgroup'); tbody.setAttribute('role', 'rowgroup'); }
  const headOf = (c) => (c.unit ? `${c.label} (${prettyUnit(c.unit)})` : c.label);
  /** A body cell's card attributes: its column's name, the answer columns marked. */
  const cardCell = (el, i) => {
    if (!cards) return el;
    el.dataset.label = headOf(columns[i]);
    el.setAttribute('role', i === 0 ? 'rowheader' : 'cell');
    if (columns[i].answer) el.classList.add('answer');
    return el;
  };
  const hasActions = () => rows.some((r) => r.actions);

  function header() {
    replaceKids(thead, h('tr', { role: role('row') }, columns.map((c, i) => {
      const dir = sort?.col === i ? (sort.dir > 0 ? 'ascending' : 'descending') : 'none';
      const btn = h('button', { type: 'button', class: 'sort', onclick: () => setSort(i, sort?.col === i ? -sort.dir : 1) },
        c.label, c.unit ? h('span', { class: 'u', text: ` (${prettyUnit(c.unit)})` }) : null, h('span', { class: 'arrow', 'aria-hidden': 'true', text: dir === 'ascending' ? ' ▲' : dir === 'descending' ? ' ▼' : '' }));
      return h('th', { scope: 'col', class: c.numeric ? 'num' : null, 'aria-sort': dir, role: role('columnheader') }, btn);
    }), hasActions() ? h('th', { scope: 'col', class: 'noprint', role: role('columnheader') }, h('span', { class: 'offscreen', text: 'Actions' })) : null));
  }

  function ordered() {
    if (!sort) return rows;
    const { col, dir } = sort;
    return rows.map((r, i) => [r, i]).sort(([a, i], [b, j]) => {
      const x = a.sort?.[col] ?? a.cells[col], y = b.sort?.[col] ?? b.cells[col];
      const c = typeof x === 'number' && typeof y === 'number' ? x - y : String(x).localeCompare(String(y));
      return c * dir || i - j;
    }).map(([r]) => r);
  }

  function body() {
    const actions = hasActions();
    replaceKids(tbody, ordered().map((r) => h('tr', { class: r.selected ? 'selected' : null, 'data-row': r.key ?? null, role: role('row') },
      r.error
        ? [cardCell(h('td', { text: r.cells[0] }), 0), h('td', { class: 'error', colspan: columns.length - 1, text: r.error, role: role('cell') })]
        : r.cells.map((t, i) => cardCell(i > 0 && columns[i].numeric
          ? putNumber(h('td', { class: 'num' }), t, !columns[i].jd)
          : h(i === 0 ? 'th' : 'td', { scope: i === 0 ? 'row' : null, class: columns[i].numeric ? 'num' : null, text: t }), i)),
      actions ? h('td', { class: 'noprint actions', role: role('cell') }, r.actions ?? null) : null)));
  }

  function setSort(col, dir) {
    sort = col == null || !columns[col] ? null : { col, dir: dir < 0 ? -1 : 1 };
    header();
    body();
    onSort?.();
  }

  /** The table as export text: the rows on screen, in screen order (error rows keep their message). */
  function model() {
    return { columns, rows: ordered().map((r) => (r.error ? [r.cells[0], r.error, ...columns.slice(2).map(() => '')] : r.cells)) };
  }

  const exportsBar = h('div', { class: 'toolbar noprint', role: 'toolbar', 'aria-label': `Export ${caption}` },
    copyButtons(model),
    h('button', { type: 'button', class: 'small', 'data-download': 'csv', text: 'Download CSV',
      onclick: () => download(new Blob([toCSV(model())], { type: 'text/csv' }), `${name}.csv`) }));

  header();
  return {
    el: h('div', { class: 'table-wrap' }, h('div', { class: 'scroll' }, table), exportsBar),
    table, model,
    setRows(r) { rows = r; header(); body(); },
    get sort() { return sort; },
    setSort,
  };
}

const fmt = (v, digits) => formatNumber(v, { digits });

/** Question 5a/b: every catalogue site with its Earth-rotation speed (earth.site_speed per site),
 *  sortable, filterable, and custom sites. app: { calc, preset(), sites(), customSites, changed(), sitesChanged() } */
export function createSitesTable(app) {
  const columns = [
    { key: 'name', label: 'Launch site' }, { key: 'location', label: 'Location' },
    { key: 'lat', label: 'Latitude', unit: 'deg', numeric: true }, { key: 'lon', label: 'Longitude', unit: 'deg', numeric: true },
    { key: 'v', label: 'v_rot', unit: 'm/s', numeric: true },
  ];
  const table = dataTable({ name: 'launch-sites', caption: 'Launch sites and the speed of Earth’s rotation there', columns, onSort: app.changed });
  const filter = h('input', { type: 'search', 'aria-label': 'Filter launch sites', placeholder: 'Filter by name or country', maxlength: 60 });
  filter.addEventListener('input', () => { update(); app.changed(); });
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  const f = {
    name: h('input', { type: 'text', 'aria-label': 'Site name', placeholder: 'Site name', maxlength: 40, required: true }),
    location: h('input', { type: 'text', 'aria-label': 'Location', placeholder: 'Location', maxlength: 40 }),
    lat: h('input', { type: 'text', class: 'short', 'aria-label': 'Latitude, degrees north', placeholder: 'lat °' }),
    lon: h('input', { type: 'text', class: 'short', 'aria-label': 'Longitude, degrees east', placeholder: 'lon °' }),
  };
  const form = h('form', { class: 'add-site noprint', 'aria-label': 'Add a launch site', onsubmit: (e) => { e.preventDefault(); add(); } },
    h('span', { text: 'Add a site: ' }), f.name, f.location, f.lat, f.lon, h('button', { type: 'submit', class: 'small', text: 'Add site' }), err);

  function add() {
    const fail = (m) => { err.textContent = m; err.hidden = false; };
    const name = f.name.value.trim();
    if (!name) return fail('Site name is required.');
    const lat = readNumber(f.lat.value, 'Latitude'), lon = readNumber(f.lon.value, 'Longitude');
    if (lat.error || lon.error) return fail(lat.error ?? lon.error);
    if (Math.abs(lon.value) > 360) return fail('Longitude must be between −360° and 360°.');
    const r = app.calc.solve('earth.site_speed', { lat_deg: lat.value, constants: app.preset() });
    if (!r.ok) return fail(r.error.message);
    err.hidden = true;
    // Ids stay unique after removals (scenarios refer to sites by id).
    const n = Math.max(0, ...app.customSites.map((x) => Number(x.id.slice(7)))) + 1;
    app.customSites.push({ id: `custom-${n}`, name, location: f.location.value.trim() || '—', lat_deg: lat.value, lon_deg: lon.value, custom: true });
    f.name.value = f.location.value = f.lat.value = f.lon.value = '';
    app.sitesChanged();
  }

  function update() {
    const q = filter.value.trim().toLowerCase();
    const rows = [];
    for (const s of app.sites()) {
      if (q && !`${s.name} ${s.location} ${s.country ?? ''}`.toLowerCase().includes(q)) continue;
      const r = app.calc.solve('earth.site_speed', { lat_deg: s.lat_deg, constants: app.preset() });
      const cells = [s.name, s.location, fmt(s.lat_deg, 6), fmt(s.lon_deg, 6), r.ok ? fmt(r.outputs.v_ms, 2) : ''];
      rows.push({
        key: s.id, cells, sort: [s.name, s.location, s.lat_deg, s.lon_deg, r.ok ? r.outputs.v_ms : NaN], error: r.ok ? null : r.error.message,
        actions: s.custom ? h('button', { type: 'button', class: 'small', text: 'Remove', 'aria-label': `Remove ${s.name}`,
          onclick: () => { app.customSites.splice(app.customSites.indexOf(s), 1); app.sitesChanged(); } }) : null,
      });
    }
    table.setRows(rows);
  }

  return {
    el: h('div', { class: 'homework-table' }, h('div', { class: 'table-tools noprint' }, filter), table.el, form),
    table, update,
    /** Permalink entries that differ from the opening page. */
    stateEntries() {
      const out = app.customSites.map((s, i) => [`site${i + 1}`, joinFields([s.id, s.name, s.location, s.lat_deg, s.lon_deg])]);
      if (out.length) out.push(['sites', String(out.length)]);
      if (filter.value) out.push(['filter', filter.value]);
      if (table.sort) out.push(['sort', `${table.sort.col}~${table.sort.dir}`]);
      return out;
    },
    applyState(map) {
      if (map.has('filter')) filter.value = map.get('filter').slice(0, 60);
      const n = Math.min(20, Number(map.get('sites')) || 0);
      if (map.has('sites')) {
        app.customSites.length = 0;
        for (let i = 1; i <= n; i++) {
          const [id, name, location, lat, lon] = splitFields(map.get(`site${i}`) ?? '', 5);
          const ok = /^custom-\d{1,3}$/.test(id) && !app.customSites.some((x) => x.id === id) && name && lat !== '' && lon !== '' && Number.isFinite(+lat) && Number.isFinite(+lon);
          if (ok) app.customSites.push({ id, name: name.slice(0, 40), location: (location || '—').slice(0, 40), lat_deg: +lat, lon_deg: +lon, custom: true });
        }
      }
      const [col, dir] = (map.get('sort') ?? 'x').split('~').map(Number);
      if (Number.isInteger(col) && col >= 0 && col < columns.length) table.setSort(col, dir);
    },
  };
}

/** Question 5c: launch scenarios (site, target orbit) with the velocity triangle and the shortcut
 *  from launch.delta_v; the selected row drives the triangle drawing. */
export function createScenarioTable(app, triangle) {
  const columns = [
    { key: 'n', label: 'Scenario' }, { key: 'site', label: 'Site' }, { key: 'target', label: 'Target orbit' },
    { key: 'az', label: 'Az inertial', unit: 'deg', numeric: true }, { key: 'azg', label: 'Az ground', unit: 'deg', numeric: true },
    { key: 'vc', label: 'v_circ', unit: 'km/s', numeric: true }, { key: 'vs', label: 'v_site', unit: 'km/s', numeric: true },
    { key: 'dv', label: 'ΔV triangle', unit: 'km/s', numeric: true, answer: true }, { key: 'dvf', label: 'ΔV shortcut', unit: 'km/s', numeric: true, answer: true },
  ];
  // On a phone a card per scenario, its ΔV answers first: as a table it showed 4 of its columns.
  const table = dataTable({ name: 'launch-scenarios', caption: 'Launch scenarios: velocity triangle and fixed-earth shortcut', columns, onSort: app.changed, cards: true });
  const digits = (k, d) => app.outputDigits('launch.delta_v', k) ?? d;
  let scenarios = [];
  let selected = 0;
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  const siteSel = h('select', { 'aria-label': 'Scenario site' });
  const modeSel = selectOf([['inc', 'inclination'], ['east', 'due east']], 'inc', { 'aria-label': 'Target kind' });
  const incIn = h('input', { type: 'text', inputmode: 'decimal', class: 'short', value: '51.6', 'aria-label': 'Target inclination, degrees' });
  const altIn = h('input', { type: 'text', inputmode: 'decimal', class: 'short', value: '400', 'aria-label': 'Target altitude, km' });
  modeSel.addEventListener('change', () => { incIn.disabled = modeSel.value === 'east'; });
  const form = h('form', { class: 'add-scenario noprint', 'aria-label': 'Add a launch scenario', onsubmit: (e) => { e.preventDefault(); add(); } },
    h('span', { text: 'Add a scenario: ' }), siteSel, modeSel, ' i ', incIn, '° alt ', altIn, ' km ', h('button', { type: 'submit', class: 'small', text: 'Add scenario' }), err);

  /** The three scenarios of Question 5c. */
  function defaults() {
    const find = (re) => app.sites().find((s) => re.test(s.id) || re.test(s.name))?.id;
    return [
      { site: find(/canaveral/i), mode: 'inc', inc: 90, alt: 200 },
      { site: find(/kourou/i), mode: 'east', inc: null, alt: 300 },
      { site: find(/svalbard/i), mode: 'inc', inc: 90, alt: 400 },
    ].filter((s) => s.site);
  }
  scenarios = defaults();

  function add() {
    const alt = readNumber(altIn.value, 'Altitude'), inc = readNumber(incIn.value, 'Inclination');
    const fail = (m) => { err.textContent = m; err.hidden = false; };
    if (alt.error) return fail(alt.error);
    if (modeSel.value === 'inc' && inc.error) return fail(inc.error);
    const s = { site: siteSel.value, mode: modeSel.value, inc: modeSel.value === 'inc' ? inc.value : null, alt: alt.value };
    const r = solve(s);
    if (!r.ok) return fail(r.error.message);
    err.hidden = true;
    scenarios.push(s);
    selected = scenarios.length - 1;
    update();
    app.changed();
  }

  function solve(s) {
    const site = app.sites().find((x) => x.id === s.site);
    if (!site) return { ok: false, error: { message: 'Unknown site.' } };
    const inputs = { lat_deg: site.lat_deg, alt_km: s.alt, constants: app.preset() };
    if (s.mode === 'east') inputs.az_deg = 90;
    else inputs.inc_deg = s.inc;
    const r = app.calc.solve('launch.delta_v', inputs);
    if (!r.ok) return r;
    // The inertial azimuth is the core's az_deg output, given az_deg or inc_deg.
    return { ok: true, site, az: r.outputs.az_deg, outputs: r.outputs, warnings: r.warnings ?? [] };
  }

  function update() {
    const sites = app.sites();
    siteSel.replaceChildren(...sites.map((s) => h('option', { value: s.id, text: s.name })));
    const rows = [];
    let sel = null;
    scenarios.forEach((s, i) => {
      const r = solve(s);
      const siteName = r.site?.name ?? sites.find((x) => x.id === s.site)?.name ?? s.site;
      const target = `${s.mode === 'east' ? 'due east' : `i = ${s.inc}°`}, ${s.alt} km`;
      const radio = h('input', { type: 'radio', name: 'scenario', checked: i === selected, 'aria-label': `Draw scenario ${i + 1}`,
        onchange: () => { selected = i; update(); app.changed(); } });
      const remove = h('button', { type: 'button', class: 'small', text: 'Remove', 'aria-label': `Remove scenario ${i + 1}`,
        onclick: () => { scenarios.splice(i, 1); selected = Math.min(selected, scenarios.length - 1); update(); app.changed(); } });
      const actions = h('span', null, h('label', { class: 'radio' }, radio, ' draw'), ' ', remove);
      if (!r.ok) { rows.push({ key: String(i), cells: [String(i + 1), siteName, target], error: r.error.message, actions }); return; }
      const o = r.outputs;
      const row = {
        key: String(i), selected: i === selected, actions,
        cells: [String(i + 1), siteName, target, fmt(r.az, digits('az_deg', 3)), fmt(o.az_ground_deg, digits('az_ground_deg', 3)),
          fmt(o.v_circ_kms, digits('v_circ_kms', 4)), fmt(o.v_site_kms, digits('v_site_kms', 4)), fmt(o.dv_kms, digits('dv_kms', 4)), fmt(o.dv_fixed_kms, digits('dv_fixed_kms', 4))],
        sort: [i, siteName, target, r.az, o.az_ground_deg, o.v_circ_kms, o.v_site_kms, o.dv_kms, o.dv_fixed_kms],
      };
      rows.push(row);
      if (i === selected) sel = { title: `Scenario ${i + 1}: ${siteName}, ${target}`, az: r.az, azGround: o.az_ground_deg, vCirc: o.v_circ_kms, vSite: o.v_site_kms, dv: o.dv_kms, dvFixed: o.dv_fixed_kms, warnings: r.warnings };
    });
    table.setRows(rows);
    triangle.show(sel);
  }

  return {
    el: h('div', { class: 'homework-table' }, table.el, form),
    table, update,
    /** Permalink entries that differ from the opening page (Question 5c's three, the first drawn). */
    stateEntries() {
      const list = (l) => l.map((s, i) => [`sc${i + 1}`, joinFields([s.site, s.mode, s.inc ?? '', s.alt])]);
      const out = list(scenarios);
      if (JSON.stringify(out) === JSON.stringify(list(defaults()))) out.length = 0;
      else out.push(['scn', String(scenarios.length)]);
      if (selected !== 0) out.push(['tri', String(selected)]);
      return out;
    },
    applyState(map) {
      if (map.has('scn')) {
        const n = Math.min(20, Number(map.get('scn')) || 0);
        scenarios = [];
        for (let i = 1; i <= n; i++) {
          const [site, mode, inc, alt] = splitFields(map.get(`sc${i}`) ?? '', 4);
          if (!site || (mode !== 'inc' && mode !== 'east') || alt === '' || !Number.isFinite(+alt)) continue;
          if (mode === 'inc' && (inc === '' || !Number.isFinite(+inc))) continue;
          scenarios.push({ site, mode, inc: mode === 'inc' ? +inc : null, alt: +alt });
        }
      }
      const t = Number(map.get('tri'));
      if (Number.isInteger(t) && t >= 0) selected = Math.min(t, Math.max(0, scenarios.length - 1));
      update();
    },
  };
}

/** Questions 1–4: the orbit quantities of every orbit in the drawing's list, one table per central
 *  body (Earth in km and s; heliocentric in AU and days, as the assignment asks). */
export function createOrbitTables(app) {
  // Altitudes above the Sun and the semi-latus rectum are not the assignment's heliocentric
  // quantities; the Earth table keeps them (Questions 1 and 3).
  const COLUMNS = [
    ['rp', 'r_p', 'L', (o) => o.rp_km], ['ra', 'r_a', 'L', (o) => o.ra_km], ['a', 'a', 'L', (o) => o.a_km], ['e', 'e', '', (o) => o.e],
    ['p', 'p', 'L', (o) => o.p_km, 'earth'], ['altp', 'alt_p', 'L', (o) => o.alt_p_km, 'earth'],
    ['nu', 'ν', 'deg', (o, orbit) => orbit.nu_deg], ['r', 'r(ν)', 'L', (o) => o.r_km],
    ['alt', 'alt(ν)', 'L', (o) => o.alt_km, 'earth'], ['v', 'v(ν)', 'km/s', (o) => o.v_kms],
    ['en', 'ε', 'km^2/s^2', (o) => o.energy_km2s2], ['h', 'h', 'km^2/s', (o) => o.h_km2s], ['T', 'T', 'T', (o) => o.period_s],
  ];
  const make = (body) => {
    const L = app.lengthUnit(body), T = app.timeUnit(body);
    const cols = COLUMNS.filter((c) => !c[4] || c[4] === body);
    const columns = [{ key: 'name', label: 'Orbit' }, ...cols.map(([key, label, unit]) => ({ key, label, unit: unit === 'L' ? L.label : unit === 'T' ? T.label : unit, numeric: true }))];
    const t = dataTable({ name: `orbits-${body}`, caption: body === 'sun' ? 'Heliocentric orbits' : 'Earth orbits', columns, onSort: app.changed });
    return { body, L, T, t, cols };
  };
  const tables = [make('earth'), make('sun')];
  const d = (k, dd) => app.outputDigits('orbit.shape', k) ?? dd;
  const DIGITS = { rp: 'rp_km', ra: 'ra_km', a: 'a_km', e: 'e', p: 'p_km', altp: 'alt_p_km', r: 'r_km', alt: 'alt_km', v: 'v_kms', en: 'energy_km2s2', T: 'period_s' };
  function update() {
    for (const { body, L, T, t, cols } of tables) {
      const rows = [];
      for (const orbit of app.orbits) {
        if (orbit.body !== body) continue;
        const r = app.solveOrbit(orbit);
        if (!r.ok) { rows.push({ cells: [orbit.name], error: r.error.message }); continue; }
        const cells = [orbit.name], sort = [orbit.name];
        for (const [key, , unit, get] of cols) {
          const v = get(r.outputs, orbit);
          const f = unit === 'L' ? L.factor : unit === 'T' ? T.factor : 1;
          sort.push(v);
          if (!Number.isFinite(v)) cells.push('—');
          else if (key === 'h') cells.push(formatNumber(v, { sig: 8 }));
          else if (key === 'nu') cells.push(fmt(v, 2));
          else cells.push(f === 1 ? fmt(v, d(DIGITS[key], 4)) : formatNumber(v / f, { sig: 6 }));
        }
        rows.push({ cells, sort });
      }
      t.setRows(rows);
      t.el.hidden = rows.length === 0;
    }
  }
  return { el: h('div', { class: 'homework-table' }, tables.map((x) => x.t.el)), update, tables };
}
