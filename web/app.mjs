// The page: builds the panels, homework tables and drawings from the core's schema, keeps the
// whole state in the URL hash, and offers the embed, share and print views. start(load) takes a
// function resolving to the Apsis facade (entry.mjs supplies it).
import { h, selectOf, copyText, flash } from './dom.mjs';
import { createPanel } from './form.mjs';
import { parseHash, serializeHash, embedTarget, exerciseWanted } from './state.mjs';
import { repaintAll } from './plot.mjs';
import { watchScrollers } from './scrollhint.mjs';
import { addSlideExamples } from './slides.mjs';
import { PARTS, QUESTIONS, KEYWORDS, chaptersFor, assertPart, assertRegistry } from './parts.mjs';
import { renderContents, bindContents } from './nav.mjs';
import { embedControl } from './embedthis.mjs';
import { addClockTimes } from './clock.mjs';
import { printOnly, handoutDialog, markWholeParts } from './printing.mjs';

const THEMES = [['auto', 'Theme: system'], ['light', 'Theme: light'], ['dark', 'Theme: dark']];

/** Sets <html data-theme> (style.css and plot.mjs read it) and repaints the drawings. The choice
 *  lasts for this visit: the page stores nothing, and a link should not force a theme. */
function setTheme(t) {
  if (t === 'auto') delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = t;
  repaintAll();
}

/** Exercise mode on <html> (style.css; web/head.mjs sets it before the first paint from the same
 *  link) and on <body>, as it was. */
function showExercise(on) {
  document.documentElement.classList.toggle('exercise', on);
  document.body.classList.toggle('exercise', on);
}

// The page's own permalink keys; each part declares its own (parts.mjs stateKeys).
const PAGE_KEYS = new Set(['exercise', 'c', 'embed', 'student', 'at']);
// The parts of the first chapter that index.html holds ahead (scripts/prerender.mjs): what a
// first screen shows, on a desktop too (the first panel is taller than a 1280 × 900 screen).
const FIRST_VIEW = 1;

/** Starts the page. With prerender (scripts/prerender.mjs, in Node) it builds the first view
 *  only and returns: the caller writes that DOM into index.html and apsis.html. */
export async function start(load, { prerender = false } = {}) {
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
  if (!prerender) status.remove();
  const page = await buildPage(calc, root, prerender);
  if (prerender) return page;
  watchScrollers(document.getElementById('app'));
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

async function buildPage(rawCalc, live, prerender) {
  const calc = { ...rawCalc, solve: memoSolve(rawCalc) };
  // The first view may be in the HTML already (scripts/prerender.mjs): the page then builds it
  // again off the document, checks it is the same, and puts it in place in one go (takeOver).
  const embedWanted = embedTarget(location.search, location.hash);
  const pre = live.hasAttribute('data-prerendered') && !embedWanted;
  const root = pre ? live.cloneNode(false) : live;
  let hashTimer = 0;
  let written = location.hash.slice(1);
  const problems = calc.problems();
  const units = calc.units();
  const catalogueSites = calc.sites();
  const bodies = new Map(calc.bodies().map((b) => [b.id, b]));
  const byId = new Map(problems.map((p) => [p.id, p]));
  const presetIds = calc.presets().map((p) => p.id);
  const DEFAULT_PRESET = presetIds.includes('course') ? 'course' : presetIds[0];
  const presetLabels = new Map(calc.presets().map((p) => [p.id, p.label || p.id]));
  const chapters = chaptersFor(problems);
  assertRegistry(PARTS, problems.map((p) => p.id), chapters);

  // The permalink, read once: only keys this page knows (see state.mjs for the defences): the
  // page's own, each panel's inputs and output units, and each part's (parts.mjs stateKeys).
  const knownKeys = new Set(PAGE_KEYS);
  for (const p of problems) {
    for (const i of p.inputs) knownKeys.add(`${p.id}:${i.key}`);
    for (const o of p.outputs) knownKeys.add(`${p.id}:o.${o.key}`);
  }
  const state = parseHash(location.hash, (k) => knownKeys.has(k) || PARTS.some((p) => p.stateKeys?.(k)));
  const embed = embedWanted;
  // An assignment to answer (the SCORM package's page in its LMS, or a handout's link: asg and
  // student) takes the page's place; web/assignmode.mjs loads only then.
  if (!embed && (document.getElementById('apsis-assignment') || (state.has('asg') && state.has('student')))) {
    const { startAssignmentMode } = await import('./assignmode.mjs');
    // It fills the page's own <main> (not the copy a first view in the HTML is rebuilt in).
    if (await startAssignmentMode({ calc, units, problems }, live, state)) {
      // Its own view, not the calculator's exercise mode (which web/head.mjs may have set).
      showExercise(false);
      document.querySelector('a.skip')?.remove();
      document.querySelector('header.site .page-tools')?.remove();
      document.querySelector('header.site .tools-toggle')?.remove();
      document.querySelector('header.site #preset-info')?.remove();
      performance.mark('apsis:first-result');
      performance.mark('apsis:ready');
      return { calc, panels: new Map(), app: null, parts: new Map(), writeHash() {}, written: () => location.hash.slice(1) };
    }
  }
  // The SCORM package's page hides the calculator until it knows it is not in an LMS (style.css).
  if (document.getElementById('apsis-assignment')) document.documentElement.dataset.assignmentReady = '';
  let preset = presetIds.includes(state.get('c')) ? state.get('c') : DEFAULT_PRESET;
  let exercise = exerciseWanted(location.search, state);
  showExercise(exercise);
  // The head script hid the full first view for a link with embed= (web/head.mjs): it shows
  // again unless this page is an embed, whose part takes its place below.
  if (!embed) document.documentElement.classList.remove('pre-embed');

  const customSites = [];
  const lengths = units.length ?? [{ id: 'km', label: 'km', factor: 1 }];
  const times = units.time ?? [{ id: 's', label: 's', factor: 1 }];
  const pick = (list, re) => list.find((u) => re.test(u.id) || re.test(u.label)) ?? list.find((u) => u.factor === 1) ?? list[0];

  // The context the parts were written against (orbitplot.mjs, table.mjs, planning.mjs …).
  const app = {
    calc, units,
    preset: () => preset,
    sites: () => [...catalogueSites, ...customSites],
    body: (id) => bodies.get(id),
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
      for (const inst of built.values()) inst.update?.('sites');
      scheduleHash();
    },
    async addOrbit(spec, result, inputs = {}) {
      await page.need('plot:orbit');
      const o = result.outputs;
      const body = result.constants?.body === 'sun' ? 'sun' : 'earth';
      const n = app.orbits.filter((x) => x.name.startsWith(spec.title)).length;
      // The points a problem gives by true anomaly (orbit.two_points' ν₁ and ν₂) are marked.
      const marks = ['nu1_deg', 'nu2_deg'].filter((k) => Number.isFinite(inputs[k])).map((k, i) => ({ name: `point ${i + 1}`, nu_deg: inputs[k] }));
      app.orbits.push({ name: n ? `${spec.title} ${n + 1}` : spec.title, body, def: { p_km: o.p_km, e: o.e }, nu_deg: Number.isFinite(o.nu_deg) ? o.nu_deg : 0, marks });
      app.orbitPlot?.setBody(body);
      app.orbitPlot?.el.scrollIntoView({ behavior: 'smooth', block: 'nearest' });
      scheduleHash();
    },
  };

  const panels = new Map();
  const built = new Map();   // part key → instance, in the order built
  const solvedListeners = [];
  const panelCtx = {
    calc, units, onChange: () => scheduleHash(), addOrbit: app.addOrbit, onUnit: (dim, unit, pid) => panels.get(pid)?.setOutputUnit(dim, unit),
    onSolved: (...a) => { for (const f of solvedListeners) f(...a); },
    // The page's constants preset, every panel's unless its own menu overrides it (form.mjs).
    preset: () => preset,
    presetLabel: (id) => presetLabels.get(id) ?? id,
    // A launch site's menu shows the sites' names (the schema lists their ids).
    choiceLabel: (key, id) => (key === 'site' ? catalogueSites.find((x) => x.id === id)?.name : undefined),
  };
  // What a part's create(page) gets (web/parts.mjs).
  const page = {
    calc, units, app, panels, specs: byId, state,
    spec: (id) => byId.get(id),
    preset: () => preset,
    changed: () => scheduleHash(),
    /** Every panel's solve (or clear) from now on: f(id, result, inputs). */
    onSolved: (f) => solvedListeners.push(f),
    /** A part already built, or null. */
    part: (key) => built.get(key) ?? null,
    /** A part of this chapter that this one needs, built now when it is not yet. */
    need: (key) => built.get(key) ?? (descriptors.has(key) ? buildPart(descriptors.get(key)) : Promise.resolve(null)),
  };
  app.onSolved = page.onSolved;

  /** A panel with the permalink's values for it applied, solved. */
  function panelFor(spec, ctx = panelCtx) {
    const p = createPanel(ctx, spec);
    const q = QUESTIONS[spec.id];
    if (q) {
      p.el.dataset.homework = q;
      p.el.querySelector('h3').prepend(h('span', { class: 'qnum', text: `${q} · ` }));
    }
    addSlideExamples(p);
    if (!embed) {
      p.el.querySelector('h3').after(h('button', { type: 'button', class: 'small noprint print-one', text: 'Print this question', onclick: () => printOnly(p.el) }));
      p.el.querySelector('.panel-tools').after(embedControl([spec.id], `Apsis: ${spec.title}`));
    }
    addClockTimes(p, (f) => solvedListeners.push(f));
    const prefix = `${spec.id}:`;
    for (const [k, v] of state) if (k.startsWith(prefix)) p.applyState(k.slice(prefix.length), v);
    panels.set(spec.id, p);
    p.solve();
    return p;
  }
  /** A panel as a part: the same interface as the drawings and tables. */
  const panelPart = (spec) => ({
    key: spec.id, chapter: spec.topic, title: spec.title, panel: true,
    words: [spec.summary, spec.rule, KEYWORDS[spec.id], ...spec.inputs.map((i) => i.label), ...spec.outputs.map((o) => o.label)],
    create() {
      const p = panelFor(spec);
      return {
        el: p.el, panel: p,
        update(change) { if (change === 'preset') { p.setPreset(preset); p.solve(); } },
        stateEntries: p.stateEntries,
        print: p.openWork,
      };
    },
  });
  // Every part of the page, in page order: per chapter its 'start' parts, its panels, the rest.
  const descriptors = new Map();
  for (const c of chapters) {
    const mine = PARTS.filter((p) => p.chapter === c.id);
    for (const d of [...mine.filter((p) => p.at === 'start'), ...problems.filter((p) => p.topic === c.id).map(panelPart), ...mine.filter((p) => p.at !== 'start')]) descriptors.set(d.key, d);
  }
  /** What ?embed= may name besides a problem: the drawings and tables (plot:…, table:…). */
  const embedNames = () => [...descriptors.values()].filter((x) => !x.panel).flatMap((x) => x.embeds ?? [x.key]);
  const sections = new Map();
  // Each part's place in its section, until it is built.
  const slots = new Map([...descriptors.keys()].map((k) => [k, document.createComment(k)]));

  /** Builds a part (once): creates it, checks its interface, applies the permalink to it and
   *  puts it in its chapter's section (a part that is not a panel in a block with its title). */
  const building = new Map();
  const opened = new Map(), wholes = new Map();   // chapter id → its first part built, all of it built
  let atKey = null;   // the link's place (at=), null at the top of the page
  const firstKey = () => [...descriptors.keys()][0];
  function buildPart(d) {
    if (built.has(d.key)) return Promise.resolve(built.get(d.key));
    if (building.has(d.key)) return building.get(d.key);
    const slot = slots.get(d.key);
    const done = Promise.resolve(d.create(page)).then((inst) => {
      assertPart(d.key, inst);
      inst.applyState?.(state);
      const el = d.panel ? inst.el : h('div', { class: 'block', 'data-part': d.key }, h('h3', { text: d.title }), d.intro ? h('p', { class: 'summary', text: d.intro }) : null, inst.el,
        embed ? null : embedControl(d.embeds ?? [d.key], `Apsis: ${d.title}`));
      if (slot.parentNode) slot.replaceWith(el);
      else sections.get(d.chapter)?.append(el);
      built.set(d.key, inst);
      building.delete(d.key);
      // The trace of what was built (tests/browser/contents.test.mjs; npm run bench).
      performance.mark(`apsis:part:${d.key}`);
      return inst;
    });
    building.set(d.key, done);
    return done;
  }

  if (embed && !embed.includes(':')) {
    document.body.classList.add('embed');
    const spec = byId.get(embed);
    if (spec) root.replaceChildren(panelFor(spec, { ...panelCtx, addOrbit: null }).el);
    else root.replaceChildren(h('p', { class: 'error', role: 'alert', text: `No problem called “${embed.slice(0, 60)}”. Known: ${[...problems.map((p) => p.id), ...embedNames()].join(', ')}.` }));
    document.documentElement.classList.remove('pre-embed');
    performance.mark('apsis:first-result');
    performance.mark('apsis:ready');
  } else {
    const header = document.querySelector('header.site');
    const presetSel = selectOf([...presetLabels], preset, { id: 'preset', 'data-global': 'constants' });
    // Shown while a panel's own menu overrides the page's preset: choosing any preset (the page's
    // own too, which a menu showing it could not fire) then applies it to every panel.
    // (In the menu only then: a menu is as wide as its longest option, hidden or not.)
    const mixed = h('option', { value: '', disabled: true });
    presetSel.addEventListener('change', () => setPreset(presetSel.value));
    const share = h('button', { type: 'button', class: 'small', text: 'Copy link', onclick: async () => { writeHash(); flash(share, (await copyText(location.href)) ? 'Link copied' : 'Copy failed'); } });
    const presetInfo = h('p', { class: 'preset-info', id: 'preset-info' });
    const themeSel = selectOf(THEMES, 'auto', { id: 'theme', 'aria-label': 'Colour theme' });
    themeSel.addEventListener('change', () => setTheme(themeSel.value));
    const exBox = h('input', { type: 'checkbox', id: 'exercise', checked: exercise, onchange: () => setExercise(exBox.checked) });
    const exLink = h('button', { type: 'button', class: 'small', id: 'exercise-link', text: 'Copy exercise link', onclick: async () => { writeHash(); flash(exLink, (await copyText(exerciseLink())) ? 'Link copied' : 'Copy failed'); } });
    const blank = h('button', { type: 'button', class: 'small', id: 'blank', text: 'Blank start', onclick: () => { for (const p of panels.values()) p.clear(); scheduleHash(); } });
    // On a phone the header's controls sit behind this menu button (web/style.css), so the first
    // screen shows the calculator; on a wider screen the button is hidden and they are shown.
    const toggle = h('button', { type: 'button', class: 'small tools-toggle noprint', 'aria-expanded': 'false', 'aria-controls': 'page-tools', text: 'Settings',
      onclick: () => { const open = header.classList.toggle('tools-open'); toggle.setAttribute('aria-expanded', String(open)); } });
    const tools = h('div', { class: 'page-tools noprint', id: 'page-tools' }, h('label', { for: 'preset', text: 'Constants ' }), presetSel,
      share, h('button', { type: 'button', class: 'small', 'aria-haspopup': 'dialog', text: 'Print handout', onclick: () => handout().open() }), themeSel,
      h('span', { class: 'ex-toggle' }, exBox, h('label', { for: 'exercise', text: ' Exercise mode' })), exLink, blank);
    // The skip link moves focus without touching the hash (a changed hash reloads the page state).
    root.tabIndex = -1;
    const skip = h('a', { class: 'skip', href: '#app', text: 'Skip to the calculator', onclick: (e) => { e.preventDefault(); root.focus(); root.scrollIntoView(); } });
    if (!pre) { header.append(toggle, tools, presetInfo); document.body.prepend(skip); }
    const describePreset = () => { presetInfo.textContent = calc.presets().find((p) => p.id === preset)?.description ?? ''; };
    describePreset();
    app.setPresetSelect = (v) => {
      const own = [...panels.values()].filter((p) => p.preset !== null && p.preset !== v).length;
      mixed.textContent = `Mixed: ${own} panel${own === 1 ? ' has its' : 's have their'} own`;
      if (own && !mixed.parentNode) presetSel.append(mixed);
      if (!own) mixed.remove();
      // By the options' selected (the prerender's DOM, scripts/prerender.mjs, has no value setter).
      [...presetSel.options].find((o) => o.value === (own ? '' : v)).selected = true;
      describePreset();
    };
    solvedListeners.push(() => app.setPresetSelect(preset));

    // The contents (nav.mjs) and one section per chapter, its parts' places kept by comments
    // until they are built.
    const contents = [...descriptors.values()].map((d) => ({ key: d.key, chapter: d.chapter, title: d.title, question: QUESTIONS[d.key], words: d.words ?? [d.intro] }));
    const nav = renderContents(chapters, contents);
    const holder = h('div', { class: 'chapters' });
    for (const c of chapters) {
      const s = h('section', { class: 'topic', id: c.id, 'aria-labelledby': `h-${c.id}` }, h('h2', { id: `h-${c.id}`, text: c.title }));
      sections.set(c.id, s);
      for (const d of descriptors.values()) if (d.chapter === c.id) s.append(slots.get(d.key));
      holder.append(s);
    }
    root.append(nav, holder);
    bindContents(nav, contents, (key) => go(key));

    if (embed) {
      // ?embed=plot:orbit, table:sites …: only that part (and the parts it needs) is built, and
      // only its element stays on screen.
      document.body.classList.add('embed');
      const d = [...descriptors.values()].find((x) => !x.panel && (x.embeds ?? [x.key]).includes(embed));
      const inst = d && await buildPart(d);
      const target = inst && (inst.embeds?.get(embed) ?? inst.el);
      root.replaceChildren(target ?? h('p', { class: 'error', role: 'alert', text: `No drawing or table called “${embed.slice(0, 60)}”. Known: ${[...embedNames(), ...problems.map((p) => p.id)].join(', ')}.` }));
      document.documentElement.classList.remove('pre-embed');
      if (target) repaintAll();
      performance.mark('apsis:first-result');
    } else {
      // The first view: the first chapter's first parts (what index.html holds ahead, built
      // here for the prerender and for the takeover of that HTML).
      if (prerender || pre) {
        // Its panels' worked solutions too, closed: the HTML has the work as well as the results.
        const firstView = [...descriptors.values()].filter((x) => x.chapter === chapters[0].id).slice(0, FIRST_VIEW);
        for (const d of firstView) (await buildPart(d)).panel?.buildWork();
        if (prerender) return { header: [toggle, tools, presetInfo], skip, main: root };
        takeOver([[document.querySelector('a.skip'), skip], [header.querySelector('.tools-toggle'), toggle], [header.querySelector('.page-tools'), tools], [header.querySelector('#preset-info'), presetInfo], [live, root]]);
        // In exercise mode the work is the student's to ask for: the HTML's goes (web/head.mjs
        // kept it hidden until now).
        if (exercise) for (const d of firstView) (await buildPart(d)).panel?.dropWork();
      }
      // The chapter of the link's place (at=, or an old #chapter / #p-problem anchor), else the
      // first: its first part goes on screen at once, the rest of it task by task.
      const at = startAt();
      const chapter = chapterOf(at) ?? chapters[0].id;
      await openChapter(chapter, at !== chapter ? at : null, () => performance.mark('apsis:first-result'));
      await wholes.get(chapter);
      if (at && at !== firstKey()) { atKey = at; placeOf(at)?.scrollIntoView({ block: 'start' }); }
      // Any other chapter is built when it comes near the screen, or is navigated to.
      const near = new IntersectionObserver((list) => {
        for (const e of list) if (e.isIntersecting) { near.unobserve(e.target); openChapter(e.target.id); }
      }, { rootMargin: '0px 0px 400px 0px' });
      for (const [id, s] of sections) if (!opened.has(id)) near.observe(s);
    }
    // Ctrl+P, the browser's menu or window.print() prints every chapter, not only those built so
    // far: the parts not built yet are built here. Their code is in the bundle and buildAll waits
    // no task between them, so all of it settles in this event's microtasks, before the browser
    // lays the page out for print (tests/browser/print.test.mjs prints a PDF to check it).
    // "Print this question" prints its panel alone: nothing else is built for it.
    // A handout of picked parts (printing.mjs) prints what was built for it. Either way the parts
    // short enough are then marked to be kept whole on a page (printing.mjs markWholeParts).
    addEventListener('beforeprint', () => {
      const some = document.querySelectorAll('[data-print-one]:not(body), [data-print-pick]:not(body)');
      const printed = (inst) => !some.length || [...some].some((el) => el.contains(inst.el));
      for (const inst of built.values()) if (printed(inst)) inst.print?.();
      if (some.length) { markWholeParts(document); return; }
      const before = new Set(built.keys());
      buildAll().then(() => { for (const [k, inst] of built) if (!before.has(k)) inst.print?.(); markWholeParts(document); });
    });
    performance.mark('apsis:ready');
  }
  if (embed) postHeight();

  /** Puts the first view built here in place of the one the HTML holds ([old, new] pairs), in
   *  one task, so nothing moves: <html data-takeover> says "same" when every pair was equal
   *  (tests/browser/prerender.test.mjs), else which one was not. What a reader typed into the
   *  HTML's fields before the script ran is carried over, and the focus stays where it was. */
  function takeOver(pairs) {
    // The HTML parser joins adjacent text nodes ("Hohmann transfer", " "): so does normalize().
    for (const [, b] of pairs) b.normalize();
    const differ = pairs.filter(([a, b]) => !a || !a.isEqualNode(b)).map(([a, b]) => `${(a ?? b).id || (a ?? b).className || (a ?? b).tagName} (${a ? firstDifference(a, b) : 'missing'})`);
    document.documentElement.dataset.takeover = differ.length ? `differs: ${differ.join(', ')}` : 'same';
    const typed = [];
    for (const el of live.querySelectorAll('[data-problem] [data-input]')) {
      const moved = el.type === 'checkbox' ? el.checked !== el.defaultChecked : el.tagName === 'SELECT' ? [...el.options].some((o) => o.selected !== o.defaultSelected) : el.value !== el.defaultValue;
      if (moved) typed.push([el.closest('[data-problem]').dataset.problem, el.dataset.input, el.type === 'checkbox' ? String(el.checked) : el.value]);
    }
    const focused = document.activeElement?.id;
    for (const [a, b] of pairs) if (a) a.replaceWith(b); else if (b.classList.contains('skip')) document.body.prepend(b);
    if (focused) document.getElementById(focused)?.focus({ preventScroll: true });
    const touched = new Set();
    for (const [pid, key, v] of typed) { panels.get(pid)?.fields.get(key)?.set(v); touched.add(pid); }
    for (const pid of touched) panels.get(pid)?.solve();
  }

  /** The place a link names: at=<part or chapter>, or an old anchor (#launch, #p-orbit.kepler). */
  function startAt() {
    const at = state.get('at');
    if (at && (descriptors.has(at) || sections.has(at))) return at;
    let old = '';
    try { old = decodeURIComponent(location.hash.slice(1)); } catch { /* a malformed %-escape names no anchor */ }
    if (sections.has(old)) return old;
    if (old.startsWith('p-') && descriptors.has(old.slice(2))) return old.slice(2);
    return null;
  }
  function chapterOf(key) {
    if (!key) return null;
    return sections.has(key) ? key : descriptors.get(key)?.chapter ?? null;
  }
  /** The element a key names: a part's (its block or panel), or a chapter's section. */
  function placeOf(key) {
    if (sections.has(key)) return sections.get(key);
    const inst = built.get(key);
    return inst ? (descriptors.get(key).panel ? inst.el : inst.el.closest('.block') ?? inst.el) : null;
  }

  /** Builds a chapter (once): `first` (a part of it, or its first part) now, the rest one part
   *  per task so the page stays responsive; firstDone() runs once that first part is on screen.
   *  Resolves when the first part is built; the section gets data-built when all are. */
  function openChapter(id, first = null, firstDone = null) {
    if (opened.has(id)) return opened.get(id);
    const mine = [...descriptors.values()].filter((d) => d.chapter === id);
    // The part navigated to first, else the chapter's first panel (a reader opening "Launch"
    // meets a panel first), else its first part.
    const head = (first && descriptors.get(first)) || mine.find((d) => d.panel) || mine[0];
    const section = sections.get(id);
    let whole;
    const ready = (head ? buildPart(head) : Promise.resolve()).then(() => {
      firstDone?.();
      performance.mark(`apsis:chapter:${id}`);
      whole = (async () => {
        for (const d of mine) {
          await nextTask();
          await buildPart(d);
        }
        section.dataset.built = '';
      })();
    });
    opened.set(id, ready);
    wholes.set(id, ready.then(() => whole));
    return ready;
  }

  /** The "Print handout" dialog (printing.mjs), made when first opened: the homework's questions
   *  and the chapters; what is picked is built, then printed. */
  let handoutBox = null;
  function handout() {
    if (handoutBox) return handoutBox;
    handoutBox = handoutDialog({
      questions: Object.keys(QUESTIONS).filter((k) => descriptors.has(k)).map((k) => ({ key: k, label: `${QUESTIONS[k]} · ${descriptors.get(k).title}` })),
      chapters: chapters.map((c) => ({ id: c.id, title: c.title })),
      async build(keys, ids) {
        for (const d of descriptors.values()) if (ids.includes(d.chapter) || keys.includes(d.key)) await buildPart(d);
        return [...ids.map((id) => sections.get(id)), ...keys.map((k) => placeOf(k))];
      },
    });
    document.body.append(handoutBox.el);
    return handoutBox;
  }

  /** Every chapter, every part (before printing the handout). */
  async function buildAll() {
    // Without waiting a task between parts: the print dialog waits for this, the reader asked.
    for (const d of descriptors.values()) await buildPart(d);
    for (const s of sections.values()) s.dataset.built = '';
  }

  /** Navigation (the contents, the search): the part's chapter is built (that part first), the
   *  page scrolls to it and the place is kept in the link (at=). */
  async function go(key) {
    const chapter = chapterOf(key);
    if (!chapter) return;
    await openChapter(chapter, sections.has(key) ? null : key);
    if (!sections.has(key)) await buildPart(descriptors.get(key));
    const el = placeOf(key);
    el.scrollIntoView({ block: 'start' });
    const heading = el.querySelector('h2, h3') ?? el;
    heading.tabIndex = -1;
    heading.focus({ preventScroll: true });
    atKey = key === firstKey() ? null : key;
    scheduleHash();
    // The parts before it are built in the next tasks: it is scrolled to again once they are,
    // unless the reader has scrolled meanwhile.
    const top = el.getBoundingClientRect().top, y = scrollY;
    wholes.get(chapter).then(() => { if (scrollY === y && Math.abs(el.getBoundingClientRect().top - top) > 1) el.scrollIntoView({ block: 'start' }); });
  }


  function setExercise(on) {
    exercise = on;
    showExercise(on);
    scheduleHash();
  }
  /** This page's link with ?exercise: an instructor prepares the inputs, a student opens it. */
  function exerciseLink() {
    const u = new URL(location.href);
    u.search = '?exercise';
    u.hash = serializeHash(entries().filter(([k]) => k !== 'exercise'));
    return u.href;
  }

  /** The page-wide preset: every part follows it (panels set theirs and solve; tables and
   *  drawings recompute). */
  function setPreset(v) {
    if (!presetIds.includes(v)) { app.setPresetSelect?.(preset); return; }
    preset = v;
    for (const inst of built.values()) inst.update?.('preset');
    app.setPresetSelect?.(v);
    scheduleHash();
  }

  // Permalink: every part writes only what differs from the page as it first opens.
  function entries() {
    const out = embed ? [['embed', embed]] : [];
    if (exercise && !exerciseWanted(location.search, new Map())) out.push(['exercise', '1']);
    if (preset !== DEFAULT_PRESET) out.push(['c', preset]);
    if (atKey) out.push(['at', atKey]);
    // A part not built yet keeps what the link said for it (nothing is lost by not opening it).
    for (const d of descriptors.values()) {
      const inst = built.get(d.key);
      if (inst) out.push(...(inst.stateEntries?.() ?? []));
      else for (const [k, v] of state) if (d.panel ? k.startsWith(`${d.key}:`) : d.stateKeys?.(k)) out.push([k, v]);
    }
    return out;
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

  return { calc, panels, app, parts: built, writeHash, written: () => written };
}

/** Where two trees first differ, as a path of tag names, for <html data-takeover>. */
function firstDifference(a, b, path = '') {
  const here = `${path}/${a.nodeName.toLowerCase()}${a.id ? `#${a.id}` : ''}`;
  if (a.nodeType !== b.nodeType || a.nodeName !== b.nodeName) return `${here}: ${a.nodeName} vs ${b.nodeName}`;
  if (a.nodeType !== 1) return a.isEqualNode(b) ? null : `${here}: “${String(a.nodeValue).slice(0, 40)}” vs “${String(b.nodeValue).slice(0, 40)}”`;
  const names = new Set([...a.getAttributeNames(), ...b.getAttributeNames()]);
  for (const n of names) if (a.getAttribute(n) !== b.getAttribute(n)) return `${here}[${n}]: ${a.getAttribute(n)} vs ${b.getAttribute(n)}`;
  if (a.childNodes.length !== b.childNodes.length) return `${here}: ${a.childNodes.length} vs ${b.childNodes.length} children`;
  for (let i = 0; i < a.childNodes.length; i++) {
    const d = firstDifference(a.childNodes[i], b.childNodes[i], here);
    if (d) return d;
  }
  return null;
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
