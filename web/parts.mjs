// The page's parts and chapters: one list that the shell (app.mjs) walks to build the page, write
// and read the permalink, fan out a change of constants or of the site list, print and embed.
// web/README.md ("Adding a chapter or a part") says how to add one.
//
// A chapter is { id, title }: its parts are the panels of the problems whose topic is its id (in
// the schema's order), with the parts registered below for it before ('start') or after them.
//
// A part is registered as a descriptor:
//   key        unique; also what ?embed=<key> shows, unless the instance says otherwise
//   chapter    the chapter it sits in
//   title, intro   the heading and summary line of its block (a panel has its own)
//   at         'start' or 'end' (default): before or after the chapter's panels
//   stateKeys  (key) => true for each permalink key it reads and writes
//   embeds     the embed keys its instance shows, when not just its key
//   solar      true when it needs the solar-system module (wasm/facade.mjs loadSolar: the solar
//              kernels, or solves of orbit.moid, orbit.ephemeris or the interplanetary problems),
//              which the shell loads before create(); a panel's need is asked of the facade
//   create(page)   → its instance (or a promise of it); page: the shell's context (app.mjs)
// and create() returns an instance:
//   el              its element (put in its block)
//   update(change)  the page changed: 'preset' (the constants) or 'sites' (the site list)
//   stateEntries()  [[key, value]] that differ from the opening page, for the permalink
//   applyState(map) reads its keys from the permalink's Map (once, right after create)
//   embeds          Map of embed key → element for ?embed= (default: its key → el)
//   print()         before printing: paint its canvases, open its worked solutions
// Every member but el may be left out; assertPart checks the rest are what they say.

import { chunk } from './chunks.mjs';

/** The chapters, in the homework's order; a topic of the schema that is not here still gets one,
 *  titled by its id (chaptersFor). */
export const CHAPTERS = [
  { id: 'orbits', title: 'Orbits' },
  { id: 'launch', title: 'Launch to LEO' },
  { id: 'time', title: 'Time' },
  { id: 'transfers', title: 'Transfers' },
  { id: 'interplanetary', title: 'Interplanetary' },
  { id: 'assignments', title: 'Assignments' },
];

/** The chapters a list of problems needs: CHAPTERS first, then any other topic, in schema order. */
export function chaptersFor(problems) {
  const topics = [...new Set(problems.map((p) => p.topic))];
  const extra = topics.filter((t) => !CHAPTERS.some((c) => c.id === t)).map((t) => ({ id: t, title: t.charAt(0).toUpperCase() + t.slice(1) }));
  return [...CHAPTERS, ...extra].filter((c) => topics.includes(c.id) || PARTS.some((p) => p.chapter === c.id));
}

// The homework question each panel serves (AAE 251 homework, ../seeds' second document; its
// Questions 1–6), shown as the panel's number and in the contents; a panel serving none has none.
export const QUESTIONS = {
  'orbit.shape': 'Questions 1–2', 'orbit.two_points': 'Question 3', 'orbit.kepler': 'Question 4',
  'earth.site_speed': 'Question 5a/b', 'launch.delta_v': 'Question 5c', 'launch.azimuth': 'Question 6',
};

// Words a reader may search for that a problem's name and labels do not say (web/nav.mjs).
export const KEYWORDS = {
  'orbit.shape': 'ellipse parabola hyperbola escape energy vis-viva period perigee apogee',
  'orbit.kepler': 'mean anomaly eccentric anomaly time since periapsis Halley',
  'orbit.propagate': 'universal variable Lagrange f g',
  'orbit.lambert': 'boundary value time of flight intercept',
  'transfer.hohmann': 'phase angle rendezvous synodic',
  'time.gmst': 'GMST Greenwich sidereal',
  'rocket.equation': 'Tsiolkovsky specific impulse mass ratio',
  'launch.azimuth': 'ISS',
};

const LIST = (prefix) => new RegExp(`^${prefix}([1-9]|1\\d|20)$`);
const keysOf = (...tests) => (k) => tests.some((t) => (typeof t === 'string' ? t === k : t.test(k)));

/** The parts other than the panels (one per problem, app.mjs), in page order within a chapter. */
export const PARTS = [
  {
    key: 'plot:orbit', chapter: 'orbits', title: 'Orbit drawing',
    intro: 'Question 1’s orbit around the Earth; the Sun preset draws Earth’s orbit with Halley’s comet (Question 4).',
    stateKeys: keysOf('obody', 'oview', 'orbn', LIST('orb')),
    create: async (page) => (await import('./orbitpart.mjs')).orbitDrawingPart(page),
  },
  {
    key: 'table:orbits', chapter: 'orbits', title: 'Orbit results', intro: 'Questions 1–4: the quantities of every orbit in the drawing.',
    create: async (page) => {
      const { createOrbitTables } = await import('./table.mjs');
      const t = createOrbitTables(page.app);
      page.app.onOrbits = t.update;
      t.update();
      // The drawing's refresh (on a new orbit, ν or preset) updates it through app.onOrbits.
      return { el: t.el };
    },
  },
  {
    key: 'plot:solar', chapter: 'orbits', solar: true, embeds: ['plot:solar'], title: 'Question 4 in 3D: could Halley pass close to the Earth?',
    intro: 'The homework’s planar pair ignores the tilt between the orbits; the real elements do not.',
    create: async (page) => {
      const { createSolarView } = await import('./solar3d.mjs');
      const solar = createSolarView({ calc: page.calc, units: page.units, planar: (await page.need('plot:orbit')).plot });
      (await page.need('table:orbits')).el.append(solar.table().el);
      return { el: solar.el, embeds: new Map([['plot:solar', solar.view]]), showTransfer: solar.showTransfer, print() { solar.plot.flush(); solar.chart.flush(); } };
    },
  },
  {
    key: 'table:sites', chapter: 'launch', at: 'start', title: 'Launch sites',
    intro: 'Question 5a/b: latitude, longitude and the eastward speed of Earth’s surface (ω r cos λ) under the chosen constants.',
    stateKeys: keysOf('sites', 'filter', 'sort', LIST('site')),
    create: async (page) => {
      const { createSitesTable } = await import('./table.mjs');
      const t = createSitesTable(page.app);
      return { el: t.el, update: t.update, stateEntries: t.stateEntries, applyState(map) { t.applyState(map); t.update(); } };
    },
  },
  {
    key: 'table:scenarios', chapter: 'launch', at: 'start', embeds: ['table:scenarios', 'plot:triangle'], title: 'Launch scenarios',
    intro: 'Question 5c: the launch ΔV from the velocity triangle, and the fixed-earth shortcut the answer key uses.',
    stateKeys: keysOf('scn', 'tri', LIST('sc')),
    create: async (page) => {
      const [{ createScenarioTable }, { createTrianglePlot }] = await Promise.all([import('./table.mjs'), chunk('launch', () => import('./triangle.mjs'))]);
      const triangle = createTrianglePlot();
      const t = createScenarioTable(page.app, triangle);
      const el = document.createElement('div');
      el.append(t.el, triangle.el);
      return {
        el, update: t.update, stateEntries: t.stateEntries, applyState: t.applyState,
        embeds: new Map([['table:scenarios', t.el], ['plot:triangle', triangle.el]]),
        print: () => triangle.plot.flush(),
      };
    },
  },
  {
    key: 'plot:inclination', chapter: 'launch', at: 'start', title: 'Inclination and azimuth',
    intro: 'Question 6: the inclinations a site reaches, and the two azimuths of a target inclination.',
    stateKeys: keysOf('isite', 'iinc'),
    create: async (page) => {
      const { createInclinationPlot } = await chunk('launch', () => import('./inclination.mjs'));
      const p = createInclinationPlot(page.app);
      return { el: p.el, update: p.update, stateEntries: p.stateEntries, applyState: p.applyState, print: () => p.plot.flush() };
    },
  },
  {
    key: 'planning', chapter: 'launch', title: 'Launch planning', embeds: ['plot:groundtrack', 'plot:window', 'table:windows'],
    intro: 'When the site passes under the orbit plane (launch.window), where the launched orbit goes over the Earth (launch.initial_conditions), and a table of windows.',
    create: async (page) => {
      const { createPlanning } = await chunk('launch', () => import('./planning.mjs'));
      for (const id of ['launch.window', 'launch.initial_conditions', 'launch.delta_v', 'rocket.staging']) await page.need(id);
      const p = createPlanning(page.app, page.panels);
      if (!p) return { el: document.createElement('div') };
      const el = document.createElement('div');
      el.append(...p.kids);
      return { el, embeds: new Map(p.embeds), update: (c) => { if (c === 'sites') p.sitesChanged(); }, print() { p.track.plot.flush(); p.timeline.plot.flush(); } };
    },
  },
  {
    key: 'plot:transfer', chapter: 'transfers', title: 'Transfer drawing', intro: 'The transfer or arc of the panel last computed.',
    create: async (page) => {
      const { createTransferPlot, KINDS } = await chunk('transfers', () => import('./transferplot.mjs'));
      // The panels it draws (an embed of the drawing alone builds them too, unseen).
      for (const [id] of KINDS) await page.need(id);
      const p = createTransferPlot({
        calc: page.calc, spec: (id) => page.spec(id),
        addOrbits: async (...a) => (await page.need('plot:orbit'))?.addOrbits(...a) ?? 'The orbit drawing is not on this page.',
      });
      for (const [id, panel] of page.panels) if (panel.solved) p.solved(id, ...panel.solved);
      page.onSolved(p.solved);
      p.start();
      return { el: p.el, print: () => p.plot.flush(), inputsOf: p.inputsOf };
    },
  },
  {
    key: 'table:transfers', chapter: 'transfers', title: 'Transfers table',
    stateKeys: keysOf(/^tr([1-9]|1\d|20|n)$/),
    create: async (page) => {
      const [{ createTransferTable }, { h, flash }] = await Promise.all([chunk('transfers', () => import('./transfertable.mjs')), import('./dom.mjs')]);
      const t = createTransferTable({ calc: page.calc, problems: page.specs, changed: page.changed });
      const plot = await page.need('plot:transfer');
      for (const id of ['transfer.hohmann', 'transfer.bielliptic']) await page.need(id);
      for (const id of ['transfer.hohmann', 'transfer.bielliptic']) {
        const msg = h('span', { class: 'error', role: 'alert' });
        page.panels.get(id)?.el.querySelector('.panel-tools').append(h('button', { type: 'button', class: 'small', text: 'Add to the transfers table',
          onclick: (e) => { msg.textContent = t.add(id, plot.inputsOf(id)); if (!msg.textContent) flash(e.currentTarget, 'Added'); } }), msg);
      }
      return { el: t.el, stateEntries: t.stateEntries, applyState: t.applyState };
    },
  },
  {
    key: 'plot:porkchop', chapter: 'interplanetary', solar: true, title: 'Porkchop plot',
    intro: 'Every transfer between two planets over windows of departure and arrival dates (transfer.porkchop): click a cell for its arc in the solar view (Orbits) and its departure hyperbola below.',
    stateKeys: (k) => /^pk(from|to|d0|d1|a0|a1|n|z)$/.test(k),
    create: async (page) => {
      const { createPorkchop } = await chunk('interplanetary', () => import('./porkchop.mjs'));
      return createPorkchop(page, async (t) => {
        const [solar, hyp] = await Promise.all([page.need('plot:solar'), page.need('plot:hyperbola')]);
        solar.showTransfer?.(t);
        hyp.show('transfer.departure', page.calc.solve('transfer.departure', { body: t.from, alt_km: t.alt1, c3_km2s2: t.c3 }));
      });
    },
  },
  {
    key: 'plot:hyperbola', chapter: 'interplanetary', solar: true, title: 'Departure, capture and flyby hyperbola',
    intro: 'The hyperbola of the departure, capture or flyby panel last computed, or of the porkchop cell picked.',
    create: async (page) => {
      const { createHyperbolaPlot } = await chunk('interplanetary', () => import('./hyperbola.mjs'));
      const p = createHyperbolaPlot(page.calc);
      for (const [id, panel] of page.panels) if (panel.solved) p.solved(id, ...panel.solved);
      page.onSolved(p.solved);
      return { el: p.el, show: p.show, print: () => p.plot.flush() };
    },
  },
  {
    key: 'tool:assign', chapter: 'assignments', solar: true, title: 'Assignments for a class',
    intro: 'For instructors: every student their own numbers, with the key, handouts, quiz banks and a SCORM package.',
    stateKeys: keysOf('asg'),
    create: async (page) => (await chunk('assignments', () => import('./assignpart.mjs'))).assignmentsPart(page),
  },
];

const MEMBERS = { update: 'function', stateEntries: 'function', applyState: 'function', print: 'function' };

/** Throws unless `inst` has the part interface: an element, and each other member it has of the
 *  right kind. The shell checks every part it builds. */
export function assertPart(key, inst) {
  const fail = (what) => { throw new TypeError(`part ${key}: ${what}`); };
  if (!inst || typeof inst !== 'object') fail('create() gave no instance');
  if (!inst.el || typeof inst.el.nodeType !== 'number') fail('no element (el)');
  for (const [m, type] of Object.entries(MEMBERS)) if (m in inst && typeof inst[m] !== type) fail(`${m} is not a ${type}`);
  if ('embeds' in inst && !(inst.embeds instanceof Map)) fail('embeds is not a Map');
  return inst;
}

/** Throws unless the descriptors are a registry the shell can walk: unique keys that are not
 *  problem ids, known chapters, a create function, a state-key test. */
export function assertRegistry(parts, problemIds, chapters) {
  const seen = new Set(problemIds);
  for (const p of parts) {
    const fail = (what) => { throw new TypeError(`part ${p.key ?? '?'}: ${what}`); };
    if (typeof p.key !== 'string' || !/^[a-z][\w.:-]*$/.test(p.key)) fail('key must be a word such as plot:orbit');
    if (seen.has(p.key)) fail('key used twice');
    seen.add(p.key);
    if (!chapters.some((c) => c.id === p.chapter)) fail(`unknown chapter ${p.chapter}`);
    if (typeof p.create !== 'function') fail('create is not a function');
    if (p.stateKeys !== undefined && typeof p.stateKeys !== 'function') fail('stateKeys is not a function');
    if (p.at !== undefined && p.at !== 'start' && p.at !== 'end') fail('at must be start or end');
    if (p.solar !== undefined && typeof p.solar !== 'boolean') fail('solar must be true or false');
    if (p.embeds !== undefined && !(Array.isArray(p.embeds) && p.embeds.every((k) => typeof k === 'string'))) fail('embeds must be a list of keys');
    if (typeof p.title !== 'string' || !p.title) fail('no title');
  }
  return true;
}
