// The page: builds the panels, homework tables and drawings from the core's schema, keeps the
// whole state in the URL hash, and offers the embed, share and print views. start(load) takes a
// function resolving to the Apsis facade (entry.mjs supplies it).
import { h } from './dom.mjs';
import { createPanel } from './form.mjs';
import { serializeHash, embedTarget, exerciseWanted } from './state.mjs';
import { readState, pageEntries, hashWriter } from './pagestate.mjs';
import { repaintAll } from './plot.mjs';
import { watchScrollers } from './scrollhint.mjs';
import { addSlideExamples } from './slides.mjs';
import { PARTS, QUESTIONS, KEYWORDS, chaptersFor, assertRegistry } from './parts.mjs';
import { renderContents, bindContents } from './nav.mjs';
import { embedControl } from './embedthis.mjs';
import { addClockTimes } from './clock.mjs';
import { printOnly, handoutDialog, markWholeParts } from './printing.mjs';
import { takeOver } from './takeover.mjs';
import { createBuilder, startAt } from './chapters.mjs';
import { createPageTools } from './pagetools.mjs';
import { createAppContext } from './appcontext.mjs';

/** Exercise mode on <html> (style.css; web/head.mjs sets it before the first paint from the same
 *  link) and on <body>, as it was. */
function showExercise(on) {
  document.documentElement.classList.toggle('exercise', on);
  document.body.classList.toggle('exercise', on);
}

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

async function buildPage(rawCalc, live, prerender) {
  const calc = { ...rawCalc, solve: memoSolve(rawCalc) };
  // The first view may be in the HTML already (scripts/prerender.mjs): the page then builds it
  // again off the document, checks it is the same, and puts it in place in one go (takeOver).
  const embedWanted = embedTarget(location.search, location.hash);
  const pre = live.hasAttribute('data-prerendered') && !embedWanted;
  const root = pre ? live.cloneNode(false) : live;
  const problems = calc.problems();
  const units = calc.units();
  const catalogueSites = calc.sites();
  const byId = new Map(problems.map((p) => [p.id, p]));
  const presetIds = calc.presets().map((p) => p.id);
  const DEFAULT_PRESET = presetIds.includes('course') ? 'course' : presetIds[0];
  const presetLabels = new Map(calc.presets().map((p) => [p.id, p.label || p.id]));
  const chapters = chaptersFor(problems);
  assertRegistry(PARTS, problems.map((p) => p.id), chapters);

  // The permalink, read once (web/pagestate.mjs), and written back a moment after each change.
  const state = readState(location.hash, problems, PARTS);
  const hash = hashWriter(entries);
  const embed = embedWanted;
  // An assignment to answer (the SCORM package's page in its LMS, or a handout's link: asg and
  // student) takes the page's place; web/assignmode.mjs loads only then.
  if (!embed && (document.getElementById('apsis-assignment') || (state.has('asg') && state.has('student')))) {
    // Its questions may be the solar system's (wasm/facade.mjs loadSolar); if that module cannot
    // load, those questions say so (the core's message) and the others work.
    const [{ startAssignmentMode }] = await Promise.all([import('./assignmode.mjs'), calc.loadSolar?.().catch(() => {})]);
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

  // The context the parts were written against (web/appcontext.mjs).
  const app = createAppContext(calc, units, byId, { preset: () => preset, changed: () => hash.schedule(), need: (k) => page.need(k), parts: () => built.values() });

  const panels = new Map();
  const built = new Map();   // part key → instance, in the order built
  const solvedListeners = [];
  const panelCtx = {
    calc, units, onChange: () => hash.schedule(), addOrbit: app.addOrbit, onUnit: (dim, unit, pid) => panels.get(pid)?.setOutputUnit(dim, unit),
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
    changed: () => hash.schedule(),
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
  // Building the parts, a chapter when it is opened (web/chapters.mjs).
  const { slots, buildPart, openChapter, buildAll, chapterOf, placeOf, opened, wholes } = createBuilder(descriptors, sections, built, page, state, embed);
  let atKey = null;   // the link's place (at=), null at the top of the page
  const firstKey = () => [...descriptors.keys()][0];


  if (embed && !embed.includes(':')) {
    document.body.classList.add('embed');
    const spec = byId.get(embed);
    if (spec && calc.needsSolar?.(spec.id)) await calc.loadSolar().catch(() => {});   // else the core says it is not loaded
    if (spec) root.replaceChildren(panelFor(spec, { ...panelCtx, addOrbit: null }).el);
    else root.replaceChildren(h('p', { class: 'error', role: 'alert', text: `No problem called “${embed.slice(0, 60)}”. Known: ${[...problems.map((p) => p.id), ...embedNames()].join(', ')}.` }));
    document.documentElement.classList.remove('pre-embed');
    performance.mark('apsis:first-result');
    performance.mark('apsis:ready');
  } else {
    const header = document.querySelector('header.site');
    // The header's controls (web/pagetools.mjs).
    const { toggle, tools, info: presetInfo, show } = createPageTools(header, calc.presets(), preset, exercise, {
      preset: setPreset, exercise: setExercise,
      link: () => { hash.write(); return location.href; },
      exerciseLink: () => { hash.write(); return exerciseLink(); },
      blank: () => { for (const p of panels.values()) p.clear(); hash.schedule(); },
      handout: () => handout().open(),
    });
    // The skip link moves focus without touching the hash (a changed hash reloads the page state).
    root.tabIndex = -1;
    const skip = h('a', { class: 'skip', href: '#app', text: 'Skip to the calculator', onclick: (e) => { e.preventDefault(); root.focus(); root.scrollIntoView(); } });
    if (!pre) { header.append(toggle, tools, presetInfo); document.body.prepend(skip); }
    app.setPresetSelect = (v) => show(v, [...panels.values()].filter((p) => p.preset !== null && p.preset !== v).length);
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
        takeOver(live, panels, [[document.querySelector('a.skip'), skip], [header.querySelector('.tools-toggle'), toggle], [header.querySelector('.page-tools'), tools], [header.querySelector('#preset-info'), presetInfo], [live, root]]);
        // In exercise mode the work is the student's to ask for: the HTML's goes (web/head.mjs
        // kept it hidden until now).
        if (exercise) for (const d of firstView) (await buildPart(d)).panel?.dropWork();
      }
      // The chapter of the link's place (at=, or an old #chapter / #p-problem anchor), else the
      // first: its first part goes on screen at once, the rest of it task by task.
      const at = startAt(state, location.hash, descriptors, sections);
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
    // The solar-system module too (the chapters' files are fetched likewise, web/chunkload.mjs),
    // so that a print can build its parts at once; an opening chapter of Orbits has loaded it.
    // Not for an embed, which builds only its part.
    if (!embed) (globalThis.requestIdleCallback ?? setTimeout)(() => calc.loadSolar?.().catch(() => {}), { timeout: 2000 });
    performance.mark('apsis:ready');
  }
  if (embed) postHeight();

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
    hash.schedule();
    // The parts before it are built in the next tasks: it is scrolled to again once they are,
    // unless the reader has scrolled meanwhile.
    const top = el.getBoundingClientRect().top, y = scrollY;
    wholes.get(chapter).then(() => { if (scrollY === y && Math.abs(el.getBoundingClientRect().top - top) > 1) el.scrollIntoView({ block: 'start' }); });
  }


  function setExercise(on) {
    exercise = on;
    showExercise(on);
    hash.schedule();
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
    hash.schedule();
  }

  // Permalink: every part writes only what differs from the page as it first opens.
  function entries() {
    return pageEntries({ embed, exercise: exercise && !exerciseWanted(location.search, new Map()), preset: preset !== DEFAULT_PRESET && preset, at: atKey }, descriptors, built, state);
  }

  return { calc, panels, app, parts: built, writeHash: hash.write, written: hash.written };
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
