// The page: builds the panels, homework tables and drawings from the core's schema, keeps the
// whole state in the URL hash, and offers the embed, share and print views. start(load) takes a
// function resolving to the Apsis facade (entry.mjs supplies it).
import { h, selectOf, copyText, flash } from './dom.mjs';
import { createPanel } from './form.mjs';
import { parseHash, serializeHash, embedTarget, splitFields, joinFields } from './state.mjs';
import { createSitesTable, createScenarioTable, createOrbitTables } from './table.mjs';
import { createOrbitPlot } from './orbitplot.mjs';
import { createTrianglePlot } from './triangle.mjs';
import { createInclinationPlot } from './inclination.mjs';
import { createSolarView } from './solar3d.mjs';
import { repaintAll } from './plot.mjs';
import { watchScrollers } from './scrollhint.mjs';
import { addSlideExamples } from './slides.mjs';
import { createTransferPlot } from './transferplot.mjs';
import { createTransferTable } from './transfertable.mjs';
import { createPlanning } from './planning.mjs';

const TOPICS = [['orbits', 'Orbits'], ['launch', 'Launch to LEO'], ['time', 'Time'], ['transfers', 'Transfers']];
const LIST_KEY = /^(site|sc|orb)([1-9]|1\d|20)$/;
const THEMES = [['auto', 'Theme: system'], ['light', 'Theme: light'], ['dark', 'Theme: dark']];

/** Sets <html data-theme> (style.css and plot.mjs read it) and repaints the drawings. The choice
 *  lasts for this visit: the page stores nothing, and a link should not force a theme. */
function setTheme(t) {
  if (t === 'auto') delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = t;
  repaintAll();
}

// The homework question each panel serves (AAE 251 homework, ../seeds' second document; its
// Questions 1–6), shown as the panel's number; a panel serving none has no number.
const QUESTIONS = {
  'orbit.shape': 'Questions 1–2', 'orbit.two_points': 'Question 3', 'orbit.kepler': 'Question 4',
  'earth.site_speed': 'Question 5a/b', 'launch.delta_v': 'Question 5c', 'launch.azimuth': 'Question 6',
};

/** Exercise mode: ?exercise (or exercise=1 in the hash) hides the results until answered. */
function exerciseWanted(search, state) {
  return /(^\?|&)exercise(=|&|$)/.test(search) || state.get('exercise') === '1';
}

const PAGE_KEYS = new Set(['exercise', 'c', 'embed', 'sites', 'filter', 'sort', 'scn', 'tri', 'orbn', 'obody', 'oview', 'isite', 'iinc']);

export async function start(load) {
  const root = document.getElementById('app');
  const status = document.getElementById('status');
  let calc;
  try {
    calc = await load();
    performance.mark('apsis:calc');
  } catch (e) {
    status.textContent = `The calculator could not start: ${String(e?.message ?? e).slice(0, 200)}`;
    status.classList.add('error');
    throw e;
  }
  status.remove();
  watchScrollers(root);
  const page = await buildPage(calc, root);
  // A pasted link (a hash this page did not write) reproduces exactly from a fresh start.
  addEventListener('hashchange', () => { if (location.hash.slice(1) !== page.written()) location.reload(); });
  return page;
}

/** calc.solve with a small memo: the tables, drawings and panels ask for the same solutions
 *  (and a solution is a pure function of its inputs), so each is computed once. The memo is
 *  bounded (64 entries, enough for a table of every site under two presets, keys under 2,000 characters: pasted junk is not kept), so the page's
 *  memory stays flat however long it is used. */
function memoSolve(calc, size = 64) {
  const memo = new Map();
  return (id, inputs) => {
    const key = `${id}\u0000${JSON.stringify(inputs)}`;
    if (key.length > 2000) return calc.solve(id, inputs);
    let r = memo.get(key);
    if (r) return r;
    r = calc.solve(id, inputs);
    if (memo.size >= size) memo.delete(memo.keys().next().value);
    memo.set(key, r);
    return r;
  };
}

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

async function buildPage(rawCalc, root) {
  const calc = { ...rawCalc, solve: memoSolve(rawCalc) };
  let hashTimer = 0;
  let written = location.hash.slice(1);
  const problems = calc.problems();
  const units = calc.units();
  const catalogueSites = calc.sites();
  const byId = new Map(problems.map((p) => [p.id, p]));
  const presetIds = calc.presets().map((p) => p.id);
  const DEFAULT_PRESET = presetIds.includes('course') ? 'course' : presetIds[0];

  // The permalink, read once: only keys this page knows (see state.mjs for the defences).
  const knownKeys = new Set(PAGE_KEYS);
  for (const p of problems) {
    for (const i of p.inputs) knownKeys.add(`${p.id}:${i.key}`);
    for (const o of p.outputs) knownKeys.add(`${p.id}:o.${o.key}`);
  }
  for (let i = 1; i <= 20; i++) knownKeys.add(`tr${i}`).add('trn');   // the transfers table's rows
  const state = parseHash(location.hash, (k) => knownKeys.has(k) || LIST_KEY.test(k));
  const embed = embedTarget(location.search, location.hash);
  let preset = presetIds.includes(state.get('c')) ? state.get('c') : DEFAULT_PRESET;
  let exercise = exerciseWanted(location.search, state);
  document.body.classList.toggle('exercise', exercise);

  const customSites = [];
  const lengths = units.length ?? [{ id: 'km', label: 'km', factor: 1 }];
  const times = units.time ?? [{ id: 's', label: 's', factor: 1 }];
  const pick = (list, re) => list.find((u) => re.test(u.id) || re.test(u.label)) ?? list.find((u) => u.factor === 1) ?? list[0];

  const app = {
    calc, units,
    preset: () => preset,
    sites: () => [...catalogueSites, ...customSites],
    customSites,
    orbits: [],
    lengthChoices: () => lengths,
    lengthUnit: (body) => pick(lengths, body === 'sun' ? /^au$/i : /^km$/i),
    timeUnit: (body) => pick(times, body === 'sun' ? /^(d|day|days)$/i : /^s$/i),
    outputDigits: (pid, key) => byId.get(pid)?.outputs.find((o) => o.key === key)?.digits,
    catalogueOrbits: (body) => calc.orbits().filter((o) => o.body === body).map((o) => ({ name: o.name, body: o.body, def: { a_km: o.a_km, e: o.e }, nu_deg: 0 })),
    solveOrbit(o, nu = o.nu_deg) {
      const inputs = { ...o.def, body: o.body, constants: preset };
      if (Number.isFinite(nu)) inputs.nu_deg = nu;
      return calc.solve('orbit.shape', inputs);
    },
    changed: () => scheduleHash(),
    sitesChanged() {
      sitesTable?.update();
      scenarioTable?.update();
      incPlot?.update();
      scheduleHash();
    },
    addOrbit(spec, result, inputs = {}) {
      const o = result.outputs;
      const body = result.constants?.body === 'sun' ? 'sun' : 'earth';
      const n = app.orbits.filter((x) => x.name.startsWith(spec.title)).length;
      // The points a problem gives by true anomaly (orbit.two_points' ν₁ and ν₂) are marked.
      const marks = ['nu1_deg', 'nu2_deg'].filter((k) => Number.isFinite(inputs[k])).map((k, i) => ({ name: `point ${i + 1}`, nu_deg: inputs[k] }));
      app.orbits.push({ name: n ? `${spec.title} ${n + 1}` : spec.title, body, def: { p_km: o.p_km, e: o.e }, nu_deg: Number.isFinite(o.nu_deg) ? o.nu_deg : 0, marks });
      orbitPlot.setBody(body);
      orbitPlot.el.scrollIntoView({ behavior: 'smooth', block: 'nearest' });
      scheduleHash();
    },
  };

  const panels = new Map();
  const transferPlot = createTransferPlot({ calc, spec: (id) => byId.get(id), addOrbits: (...a) => orbitPlot?.addOrbits(...a) ?? 'The orbit drawing is not on this page.' });
  let transferTable = null;
  const panelCtx = { calc, units, onChange: () => scheduleHash(), addOrbit: app.addOrbit, onUnit: (dim, unit, pid) => panels.get(pid)?.setOutputUnit(dim, unit) };
  let sitesTable = null, scenarioTable = null, incPlot = null, orbitPlot = null, orbitTables = null, triangle = null;
  // Every panel's solve (or clear) reaches the drawings that follow panels (app.onSolved(f)).
  const solvedListeners = [transferPlot.solved];
  panelCtx.onSolved = (...a) => { for (const f of solvedListeners) f(...a); };
  app.onSolved = (f) => solvedListeners.push(f);

  /** A panel with the permalink's values for it applied, solved. */
  function panelFor(spec, ctx = panelCtx) {
    const p = createPanel(ctx, spec);
    const q = QUESTIONS[spec.id];
    if (q) {
      p.el.dataset.question = q;
      p.el.querySelector('h3').prepend(h('span', { class: 'qnum', text: `${q} · ` }));
    }
    addSlideExamples(p);
    if (!embed) p.el.querySelector('h3').after(h('button', { type: 'button', class: 'small noprint print-one', text: 'Print this question', onclick: () => printOnly(p.el) }));
    const prefix = `${spec.id}:`;
    for (const [k, v] of state) if (k.startsWith(prefix)) p.applyState(k.slice(prefix.length), v);
    panels.set(spec.id, p);
    p.solve();
    return p;
  }

  if (embed && !embed.includes(':')) {
    document.body.classList.add('embed');
    const spec = byId.get(embed);
    if (spec) root.append(panelFor(spec, { ...panelCtx, addOrbit: null }).el);
    else root.append(h('p', { class: 'error', role: 'alert', text: `No problem called “${embed.slice(0, 60)}”. Known: ${problems.map((p) => p.id).join(', ')}.` }));
    performance.mark('apsis:first-result');
    performance.mark('apsis:ready');
  } else {
    const header = document.querySelector('header.site');
    const presetSel = selectOf(calc.presets().map((p) => [p.id, p.label || p.id]), preset, { id: 'preset', 'data-global': 'constants' });
    presetSel.addEventListener('change', () => setPreset(presetSel.value));
    const share = h('button', { type: 'button', class: 'small', text: 'Copy link', onclick: async () => { writeHash(); flash(share, (await copyText(location.href)) ? 'Link copied' : 'Copy failed'); } });
    const presetInfo = h('p', { class: 'preset-info', id: 'preset-info' });
    const themeSel = selectOf(THEMES, 'auto', { id: 'theme', 'aria-label': 'Colour theme' });
    themeSel.addEventListener('change', () => setTheme(themeSel.value));
    const exBox = h('input', { type: 'checkbox', id: 'exercise', checked: exercise, onchange: () => setExercise(exBox.checked) });
    const exLink = h('button', { type: 'button', class: 'small', id: 'exercise-link', text: 'Copy exercise link', onclick: async () => { writeHash(); flash(exLink, (await copyText(exerciseLink())) ? 'Link copied' : 'Copy failed'); } });
    const blank = h('button', { type: 'button', class: 'small', id: 'blank', text: 'Blank start', onclick: () => { for (const p of panels.values()) p.clear(); scheduleHash(); } });
    header.append(h('div', { class: 'page-tools noprint' }, h('label', { for: 'preset', text: 'Constants ' }), presetSel,
      share, h('button', { type: 'button', class: 'small', text: 'Print handout', onclick: () => print() }), themeSel,
      h('span', { class: 'ex-toggle' }, exBox, h('label', { for: 'exercise', text: ' Exercise mode' })), exLink, blank), presetInfo);
    // The skip link moves focus without touching the hash (a changed hash reloads the page state).
    root.tabIndex = -1;
    document.body.prepend(h('a', { class: 'skip', href: '#app', text: 'Skip to the calculator', onclick: (e) => { e.preventDefault(); root.focus(); root.scrollIntoView(); } }));
    const describePreset = () => { presetInfo.textContent = calc.presets().find((p) => p.id === preset)?.description ?? ''; };
    describePreset();

    const sections = new Map();
    const nav = h('nav', { class: 'toc noprint', 'aria-label': 'Sections' });
    // The homework's order first; a topic the page does not know yet still gets its section.
    const topics = [...TOPICS, ...[...new Set(problems.map((p) => p.topic))].filter((t) => !TOPICS.some(([k]) => k === t)).map((t) => [t, t.charAt(0).toUpperCase() + t.slice(1)])];  // a topic the page does not know is titled by its id
    for (const [topic, title] of topics) {
      if (!problems.some((p) => p.topic === topic)) continue;
      const s = h('section', { class: 'topic', id: topic, 'aria-labelledby': `h-${topic}` }, h('h2', { id: `h-${topic}`, text: title }));
      sections.set(topic, s);
      nav.append(h('a', { href: `#${topic}`, text: title, onclick: (e) => { e.preventDefault(); s.scrollIntoView(); } }));
    }
    root.append(nav, ...sections.values());
    let first = null;
    const addPanels = (topic) => {
      for (const spec of problems.filter((p) => p.topic === topic && p !== first)) sections.get(topic).append(panelFor(spec).el);
    };
    const block = (topic, title, intro, ...kids) => sections.get(topic)?.append(h('div', { class: 'block' }, h('h3', { text: title }), intro ? h('p', { class: 'summary', text: intro }) : null, ...kids));

    // The first panel goes on screen before the rest is built (each solve costs a millisecond or two).
    first = problems.find((p) => p.topic === 'orbits') ?? problems[0];
    sections.get(first.topic).append(panelFor(first).el);
    performance.mark('apsis:first-result');
    await nextTask();
    addPanels('orbits');

    app.orbits.push(...defaultOrbits(app));
    applyOrbitState(state);
    const defaultOrbitState = serializeHash(orbitEntries(defaultOrbits(app)));
    orbitTables = createOrbitTables(app);
    app.onOrbits = orbitTables.update;
    orbitPlot = createOrbitPlot(app);
    app.orbitsDefault = () => serializeHash(orbitEntries(app.orbits)) === defaultOrbitState;
    block('orbits', 'Orbit drawing', 'Question 1’s orbit around the Earth; the Sun preset draws Earth’s orbit with Halley’s comet (Question 4).', orbitPlot.el);
    block('orbits', 'Orbit results', 'Questions 1–4: the quantities of every orbit in the drawing.', orbitTables.el);
    orbitPlot.applyState(state);
    orbitPlot.refresh();
    const solar = createSolarView({ calc, units, planar: orbitPlot });
    block('orbits', 'Question 4 in 3D: could Halley pass close to the Earth?', 'The homework’s planar pair ignores the tilt between the orbits; the real elements do not.', solar.el);
    orbitTables.el.append(solar.table().el);

    sitesTable = createSitesTable(app);
    block('launch', 'Launch sites', 'Question 5a/b: latitude, longitude and the eastward speed of Earth’s surface (ω r cos λ) under the chosen constants.', sitesTable.el);
    sitesTable.applyState(state);
    sitesTable.update();
    triangle = createTrianglePlot();
    scenarioTable = createScenarioTable(app, triangle);
    block('launch', 'Launch scenarios', 'Question 5c: the launch ΔV from the velocity triangle, and the fixed-earth shortcut the answer key uses.', scenarioTable.el, triangle.el);
    scenarioTable.applyState(state);
    incPlot = createInclinationPlot(app);
    block('launch', 'Inclination and azimuth', 'Question 6: the inclinations a site reaches, and the two azimuths of a target inclination.', incPlot.el);
    incPlot.applyState(state);
    for (const [topic] of topics) if (topic !== 'orbits') addPanels(topic);
    transferTable = createTransferTable({ calc, problems: byId, changed: () => scheduleHash() });
    block('transfers', 'Transfer drawing', 'The transfer or arc of the panel last computed.', transferPlot.el);
    block('transfers', 'Transfers table', null, transferTable.el);
    transferTable.applyState(state);
    for (const id of ['transfer.hohmann', 'transfer.bielliptic']) {
      const msg = h('span', { class: 'error', role: 'alert' });
      panels.get(id)?.el.querySelector('.panel-tools').append(h('button', { type: 'button', class: 'small', text: 'Add to the transfers table',
        onclick: (e) => { msg.textContent = transferTable.add(id, transferPlot.inputsOf(id)); if (!msg.textContent) flash(e.currentTarget, 'Added'); } }), msg);
    }
    transferPlot.start();
    const planning = createPlanning(app, panels);
    if (planning) block('launch', 'Launch planning', 'When the site passes under the orbit plane (launch.window), where the launched orbit goes over the Earth (launch.initial_conditions), and a table of windows.', ...planning.kids);
    addEventListener('beforeprint', () => {
      for (const p of panels.values()) p.openWork();
      for (const p of [orbitPlot, triangle, incPlot, transferPlot]) p.plot.flush();
    });
    app.setPresetSelect = (v) => { presetSel.value = v; describePreset(); };
    // ?embed=plot:orbit, table:sites …: the whole page is built (the parts share their state),
    // then only that drawing or table stays on screen. A drawing added later registers here.
    app.embeddable = new Map([['plot:orbit', orbitPlot.el], ['plot:triangle', triangle.el], ['plot:inclination', incPlot.el],
      ['table:sites', sitesTable.el], ['table:scenarios', scenarioTable.el], ['table:orbits', orbitTables.el]]);
    app.embeddable.set('plot:transfer', transferPlot.el).set('table:transfers', transferTable.el);
    app.embeddable.set('plot:solar', solar.view);
    for (const [k, el] of planning?.embeds ?? []) app.embeddable.set(k, el);
    if (embed) {
      document.body.classList.add('embed');
      const target = app.embeddable.get(embed);
      root.replaceChildren(target ?? h('p', { class: 'error', role: 'alert', text: `No drawing or table called “${embed.slice(0, 60)}”. Known: ${[...app.embeddable.keys()].join(', ')}.` }));
      if (target) repaintAll();
    }
    performance.mark('apsis:ready');
  }
  if (embed) postHeight();

  function setExercise(on) {
    exercise = on;
    document.body.classList.toggle('exercise', on);
    scheduleHash();
  }
  /** This page's link with ?exercise: an instructor prepares the inputs, a student opens it. */
  function exerciseLink() {
    const u = new URL(location.href);
    u.search = '?exercise';
    u.hash = serializeHash(entries().filter(([k]) => k !== 'exercise'));
    return u.href;
  }

  /** The page-wide preset: sets every panel's and recomputes the tables and drawings. */
  function setPreset(v) {
    if (!presetIds.includes(v)) return;
    preset = v;
    app.setPresetSelect?.(v);
    for (const p of panels.values()) { p.setPreset(v); p.solve(); }
    orbitPlot?.refresh();
    sitesTable?.update();
    scenarioTable?.update();
    incPlot?.update();
    scheduleHash();
  }

  // Permalink: every part writes only what differs from the page as it first opens.
  function entries() {
    const out = embed ? [['embed', embed]] : [];
    if (exercise && !exerciseWanted(location.search, new Map())) out.push(['exercise', '1']);
    if (preset !== DEFAULT_PRESET) out.push(['c', preset]);
    for (const p of panels.values()) out.push(...p.stateEntries());
    if (embed) return out;
    out.push(...sitesTable.stateEntries(), ...scenarioTable.stateEntries());
    out.push(...transferTable.stateEntries());
    if (!app.orbitsDefault()) out.push(...orbitEntries(app.orbits));
    out.push(...orbitPlot.stateEntries(), ...incPlot.stateEntries());
    return out;
  }

  function orbitEntries(list) {
    const out = list.map((o, i) => [`orb${i + 1}`, joinFields([o.name, o.body, Object.entries(o.def).map(([k, v]) => `${k}:${v}`).join(','), o.nu_deg])]);
    out.push(['orbn', String(list.length)]);
    return out;
  }
  function applyOrbitState(map) {
    if (!map.has('orbn')) return;
    const n = Math.min(20, Number(map.get('orbn')) || 0);
    const shapeKeys = new Set(byId.get('orbit.shape')?.inputs.map((i) => i.key) ?? []);
    const list = [];
    for (let i = 1; i <= n; i++) {
      const [name, body, def, nu] = splitFields(map.get(`orb${i}`) ?? '', 4);
      if (!name || (body !== 'earth' && body !== 'sun')) continue;
      const d = {};
      for (const kv of (def ?? '').split(',').slice(0, 3)) {
        const [k, v] = kv.split(':');
        if (shapeKeys.has(k) && v !== '' && Number.isFinite(+v)) d[k] = +v;
      }
      if (Object.keys(d).length === 2) list.push({ name: name.slice(0, 40), body, def: d, nu_deg: Number.isFinite(+nu) && nu !== '' ? +nu : 0 });
    }
    app.orbits.splice(0, app.orbits.length, ...list);
  }

  function scheduleHash() {
    clearTimeout(hashTimer);
    hashTimer = setTimeout(writeHash, 120);
  }
  function writeHash() {
    clearTimeout(hashTimer);
    const s = serializeHash(entries());
    written = s;
    if (s === location.hash.slice(1)) return;
    try {
      history.replaceState(null, '', s ? `#${s}` : location.pathname + location.search);
    } catch { /* a sandboxed frame may refuse: the state just stays unwritten */ }
  }

  return { calc, panels, app, writeHash, written: () => written };
}

/** An embedded page tells its parent its height ({ apsis: 'height', height, embed }), whenever it
 *  changes, so the course page can size the iframe (web/README.md has the listener). */
function postHeight() {
  if (parent === window) return;
  let last = 0;
  const send = () => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    parent.postMessage({ apsis: 'height', height, embed: embedTarget(location.search, location.hash) }, '*');
  };
  new ResizeObserver(send).observe(document.documentElement);
  send();
}

/** Prints one panel: body[data-print-one] (style.css) hides the rest until printing ends. */
function printOnly(el) {
  el.dataset.printOne = '';
  document.body.dataset.printOne = '';
  const done = () => { delete el.dataset.printOne; delete document.body.dataset.printOne; removeEventListener('afterprint', done); };
  addEventListener('afterprint', done);
  print();
}

/** Question 1's orbit around the Earth and the catalogue's heliocentric ones (Earth, Halley). */
function defaultOrbits(app) {
  return [
    { name: 'Question 1 orbit', body: 'earth', def: { rp_km: 7000, ra_km: 10000 }, nu_deg: 90 },
    ...app.catalogueOrbits('sun'),
  ];
}
