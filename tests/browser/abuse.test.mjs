// The page under abuse, and its security.
//  1. 500 seeded random edits (APSIS_ABUSE_EDITS; every panel's inputs with valid, out-of-range, hostile, huge and
//     unicode values; unit, choice and preset menus; wheel, button and key zooms; drag pans; the
//     buttons that add and remove orbits, sites and scenarios; sorts, filters, copies) end with no
//     console error, no uncaught exception, no request, no CSP violation, no markup sink called,
//     nothing injected, a permalink the page can read back, bounded memory, and Question 1 right.
//  2. Hostile permalinks inject nothing, pollute no prototype and leave the page working.
//  3. The shipped code: the string-evaluation, markup, network and storage APIs that
//     tests/node/web-bundle.test.mjs does not look for, the single file's inline script as a unit,
//     the HTML files' markup and the Emscripten glue.
//  4. CSP: the page runs under scripts/serve.mjs's header; an init script records every
//     securitypolicyviolation event and every CSP console message during 1 and 2: there are none.
//
// Memory. The page does not expose its wasm module, so ABUSE_INIT wraps
// WebAssembly.instantiateStreaming/instantiate and keeps the WebAssembly.Memory the instance
// exports (it only observes). JS memory is V8's used heap from CDP Runtime.getHeapUsage after two
// HeapProfiler.collectGarbage (performance.measureUserAgentSpecificMemory needs cross-origin
// isolation, which the page does not have). The edit run uses its own Chromium with V8's
// optimising tiers off (--js-flags, below): with them on, compiled code alone grew the heap by
// ~8% between edits 100 and 1,000 (+326 KB, hotness and not data) and hid what a leak would add.
// Before the count starts the page is brought to full size (WARM_UP), so edit 100 is a baseline.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { chromium } from 'playwright-core';
import { startBrowser, openPage, ready, chooseUnit, sel, fill, setUnit, root, dist, openAll } from './helpers.mjs';
import { CSP, policyFor } from '../../scripts/serve.mjs';
import { chunkMap } from '../../scripts/bundle-web.mjs';
import { MAX_HASH_CHARS, MAX_VALUE_CHARS } from '../../web/state.mjs';
import { SIZER } from '../../web/embedthis.mjs';

// dist/index.html's chapters' files (scripts/bundle-web.mjs chunkMap).
const CHAPTER_FILES = Object.keys(await chunkMap()).map((n) => `apsis-${n}.js`);
/** A DOM record (dangerous, below) with the chapters' script elements taken out: whether they are
 *  in yet depends on when the page was idle, and any other script still counts. */
const ownScripts = (rec) => ({ ...rec, script: rec.script.filter((s) => !CHAPTER_FILES.includes(s)) });
const env = await startBrowser();
test.after(() => env.close());

const SEED = 0x4a5b515;
// 500 in npm test (CI's budget); APSIS_ABUSE_EDITS=1000 (or more) for a longer run.
const EDITS = Math.max(200, Number(process.env.APSIS_ABUSE_EDITS ?? 500) || 500);
const MEMORY_TOLERANCE = 0.10;          // JS heap after the last edit within 10% of after 100
const WASM_GROWTH_BYTES = 0;            // and not one 64 KiB page more of wasm memory
const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const JITLESS = '--js-flags=--no-opt --no-maglev --no-sparkplug --no-flush-bytecode';
const verbose = !!process.env.ABUSE_VERBOSE;

/** Runs in the page before its scripts: records CSP violations, calls of the markup sinks that a
 *  CSP without Trusted Types lets through (the CSP itself refuses eval, Function and string
 *  timers, and reports them), and the wasm instance's memory. */
const ABUSE_INIT = () => {
  const rec = { sinks: [], violations: [], memories: [] };
  Object.defineProperty(window, '__abuse', { value: rec });
  document.addEventListener('securitypolicyviolation', (e) => {
    rec.violations.push(`${e.violatedDirective} blocked ${e.blockedURI} at ${e.sourceFile}:${e.lineNumber} ${e.sample}`);
  }, true);
  const where = () => String(new Error().stack ?? '').split('\n').slice(2, 4).map((s) => s.trim().replace(/^at /, '')).join(' < ');
  const trapSetter = (proto, prop) => {
    const d = proto && Object.getOwnPropertyDescriptor(proto, prop);
    if (!d?.set) return;
    Object.defineProperty(proto, prop, { ...d, set(v) { rec.sinks.push(`${prop} = ${String(v).slice(0, 60)} at ${where()}`); d.set.call(this, v); } });
  };
  const trapMethod = (obj, name) => {
    const f = obj?.[name];
    if (typeof f !== 'function') return;
    obj[name] = function (...args) { rec.sinks.push(`${name}(${String(args.at(-1)).slice(0, 60)}) at ${where()}`); return f.apply(this, args); };
  };
  trapSetter(Element.prototype, 'innerHTML');
  trapSetter(Element.prototype, 'outerHTML');
  trapSetter(ShadowRoot.prototype, 'innerHTML');
  trapSetter(HTMLIFrameElement.prototype, 'srcdoc');
  trapMethod(Element.prototype, 'insertAdjacentHTML');
  trapMethod(Element.prototype, 'setHTMLUnsafe');
  trapMethod(ShadowRoot.prototype, 'setHTMLUnsafe');
  trapMethod(Document, 'parseHTMLUnsafe');
  trapMethod(Document.prototype, 'write');
  trapMethod(Document.prototype, 'writeln');
  trapMethod(Range.prototype, 'createContextualFragment');
  trapMethod(DOMParser.prototype, 'parseFromString');
  const keepMemory = (v) => { if (v instanceof WebAssembly.Memory && !rec.memories.includes(v)) rec.memories.push(v); };
  for (const name of ['instantiateStreaming', 'instantiate']) {
    const f = WebAssembly[name];
    WebAssembly[name] = function (source, imports) {
      for (const mod of Object.values(imports ?? {})) for (const v of Object.values(mod ?? {})) keepMemory(v);
      return f.apply(this, arguments).then((r) => {
        for (const v of Object.values((r instanceof WebAssembly.Instance ? r : r?.instance)?.exports ?? {})) keepMemory(v);
        return r;
      });
    };
  }
};

/** A page with the helpers' watchers (console errors, uncaught exceptions, requests off the
 *  origin) plus ABUSE_INIT, CSP console messages, dialogs, every request once started, and the
 *  document's CSP header. */
async function watchedPage(e, url) {
  const p = await openPage(e, null);
  await p.page.addInitScript(ABUSE_INIT);
  p.csp = [];
  p.dialogs = [];
  p.late = [];
  p.all = [];
  let started = false;
  p.page.on('console', (m) => { if (/content.security.policy|refused to/i.test(m.text())) p.csp.push(`${m.type()}: ${m.text()}`); });
  p.page.on('dialog', (d) => { p.dialogs.push(`${d.type()}: ${d.message()}`); d.dismiss().catch(() => {}); });
  p.page.on('request', (r) => {
    if (/^(data|blob):/.test(r.url())) return;
    p.all.push(r.url());
    if (started) p.late.push(r.url());
  });
  p.start = () => { started = true; };
  /** Loads url as a new document (init scripts run again) with the records emptied. */
  p.load = async (u) => {
    started = false;
    for (const list of [p.problems, p.csp, p.dialogs, p.late, p.all]) list.length = 0;
    await p.page.goto('about:blank');
    p.response = await p.page.goto(u);
  };
  if (url) await p.load(url);
  return p;
}

/** What an injection would leave behind: elements that run or load things, handler attributes,
 *  javascript: URLs, and the flag the payloads set. */
const dangerous = () => {
  const out = { script: [], img: 0, iframe: 0, frame: 0, object: 0, embed: 0, svg: 0, base: 0, link: 0, meta: 0, style: 0, form: 0, handlers: [], jsUrls: [], pwned: window.__pwned ?? null };
  for (const s of document.querySelectorAll('script')) out.script.push(s.getAttribute('src') ?? 'inline');
  for (const k of ['img', 'iframe', 'frame', 'object', 'embed', 'svg', 'base', 'link', 'meta', 'style']) out[k] = document.querySelectorAll(k).length;
  out.form = [...document.querySelectorAll('form')].filter((f) => f.hasAttribute('action') || f.hasAttribute('target')).length;
  for (const el of document.querySelectorAll('*')) {
    for (const a of el.attributes) {
      if (/^on/i.test(a.name) || a.name === 'srcdoc' || a.name === 'formaction') out.handlers.push(`${el.tagName} ${a.name}`);
      if (/^\s*(javascript|vbscript|data:text\/html)/i.test(a.value) && a.name !== 'value') out.jsUrls.push(`${el.tagName} ${a.name}=${a.value.slice(0, 40)}`);
    }
  }
  for (const a of document.querySelectorAll('a[href], area[href]')) if (a.protocol === 'javascript:') out.jsUrls.push(`${a.tagName} ${a.href.slice(0, 40)}`);
  return out;
};

const pollution = () => ({
  polluted: String(({}).polluted), array: String([].polluted), fn: String((() => {}).polluted), map: String(new Map().polluted),
  objectProto: Object.getOwnPropertyNames(Object.prototype).sort().join(','),
  intact: Object.getPrototypeOf({}) === Object.prototype && ({}).constructor === Object && typeof Object.prototype.toString === 'function',
});

/** Question 1 in orbit.shape through Playwright, every other input back to its default: the
 *  altitude at ν = 90° under the answer key's constants. */
async function q1Altitude(page) {
  for (const k of ['a_km', 'e', 'p_km', 'period_s', 'mu_km3s2', 'radius_km', 'site_radius_km', 'omega_rads']) await fill(page, 'orbit.shape', k, '');
  // Units first: a unit change converts the number already typed (web/form.mjs).
  for (const [k, u] of [['rp_km', 'km'], ['ra_km', 'km'], ['nu_deg', 'deg']]) await setUnit(page, 'orbit.shape', k, u);
  for (const [k, v] of [['rp_km', 7000], ['ra_km', 10000], ['nu_deg', 90], ['constants', 'course'], ['body', 'earth']]) await fill(page, 'orbit.shape', k, v);
  await chooseUnit(page.locator(sel('orbit.shape', 'tr:has([data-output="alt_km"]) select')), 'km');
  return altitudeShown(page);
}

/** The same in the page (fast, for the hostile permalinks). */
async function q1AltitudeInPage(page) {
  await page.evaluate(() => {
    const panel = document.querySelector('[data-problem="orbit.shape"]');
    const set = (el, v, ev) => { el.value = v; el.dispatchEvent(new Event(ev, { bubbles: true })); };
    for (const s of panel.querySelectorAll('select.unit')) s.focus(), set(s, { rp_km: 'km', ra_km: 'km', nu_deg: 'deg', alt_km: 'km' }[s.dataset.unit ?? s.closest('tr')?.querySelector('[data-output]')?.dataset.output] ?? s.value, 'change');
    const values = { rp_km: '7000', ra_km: '10000', nu_deg: '90', constants: 'course', body: 'earth' };
    for (const el of panel.querySelectorAll('[data-input]')) if (el.type !== 'checkbox') set(el, values[el.dataset.input] ?? '', el.tagName === 'SELECT' ? 'change' : 'input');
  });
  return altitudeShown(page);
}

const altitudeShown = (page) => page.locator(sel('orbit.shape', '[data-output="alt_km"]')).evaluate((e) => {
  const err = e.closest('[data-problem]').querySelector('[data-error]');
  return { shown: e.textContent, value: Number(e.dataset.value), error: err.hidden ? null : err.textContent };
});

/** The permalink the page has written, as its own reader (web/state.mjs) will see it. */
const hashProblems = (hash) => {
  const out = [];
  if (hash.length > MAX_HASH_CHARS) out.push(`the page wrote a ${hash.length}-character permalink; its reader ignores any over ${MAX_HASH_CHARS}, so the link reproduces nothing`);
  for (const part of hash.split('&')) {
    let v = part.slice(part.indexOf('=') + 1);
    try { v = decodeURIComponent(v); } catch { out.push(`undecodable permalink value ${part.slice(0, 40)}`); continue; }
    if (v.length > MAX_VALUE_CHARS) { out.push(`permalink values over ${MAX_VALUE_CHARS} characters (which the reader drops), e.g. ${part.slice(0, part.indexOf('='))} with ${v.length}`); break; }
  }
  return out;
};

/** Cells of an RFC 4180 CSV text. */
function csvCells(text) {
  const cells = [];
  let cell = '', quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { cell += '"'; i++; } else if (c === '"') quoted = false; else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',' || c === '\n') { cells.push(cell.replace(/\r$/, '')); cell = ''; } else cell += c;
  }
  return cells;
}
/** CSV cells a spreadsheet would run as a formula (export.mjs prefixes them with '). */
const formulaCells = (texts) => texts.filter((t) => /^(Launch site|Scenario|Orbit),/.test(t)).flatMap(csvCells)
  .filter((c) => /^[=+\-@\t\r]/.test(c) && !/^[+-]?(\d|\.\d)/.test(c)).map((c) => c.slice(0, 40));

// ---------------------------------------------------------------------------------------------
// 1. Seeded random edits (EDITS of them).

function mulberry32(a) {
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const MARKUP = [
  '<img src=x onerror=alert(1)>', '<img src=x onerror="window.__pwned=1">', '"><script>window.__pwned=2</script>',
  '<svg onload=alert(1)>', "javascript:alert('x')", '<iframe srcdoc="<script>parent.__pwned=3</script>">', '</script><b>x',
  '=HYPERLINK("http://example.invalid","x")', '@SUM(1+1)*cmd|\' /C calc\'!A0', '-2+3+cmd|\' /C calc\'!A0',
];
const UNICODE = ['٣٤٥', '１２３', '−7000', '7000 km', '😀🚀', '\u202e0007', 'e\u0301', '\u0000', '\uFEFF42', '  42  ', '1,5', '0x10', '1_000', '\ud800', '\udc00x', 'Ω≈ç√∫'];
const SPECIAL = ['', 'abc', '1e400', '-1e400', 'NaN', 'Infinity', '-Infinity', '-0', '0', '1e308', '-1e308', '5e-324', '1e-400', '.', '-', '+', 'e5', '1e', '١'];

function valueFor(rnd, example) {
  const r = rnd();
  const base = Number(example);
  if (r < 0.35) {                                   // a valid number, often near the example
    if (Number.isFinite(base) && base !== 0 && rnd() < 0.7) return String(Number((base * (0.5 + rnd())).toPrecision(6)));
    return String(Number(((rnd() < 0.2 ? -1 : 1) * 10 ** (rnd() * 6 - 1)).toPrecision(5)));
  }
  if (r < 0.45) return String(Number(((rnd() < 0.5 ? -1 : 1) * 10 ** (6 + rnd() * 300)).toPrecision(4)));   // out of range
  if (r < 0.50) return String(example ?? '');       // back to the example
  if (r < 0.70) return SPECIAL[Math.floor(rnd() * SPECIAL.length)];
  if (r < 0.82) return MARKUP[Math.floor(rnd() * MARKUP.length)];
  if (r < 0.92) return UNICODE[Math.floor(rnd() * UNICODE.length)];
  return (rnd() < 0.5 ? '9' : '<b>x</b>').repeat(10000 / (rnd() < 0.5 ? 1 : 8)).slice(0, 10000);   // 10,000 characters
}

/** Installs window.__act(kind, r, v): one edit in the page from Node's random numbers r and
 *  values v (so the whole run is a function of the seed). Returns what it did. Lists are capped
 *  (an add beyond the cap removes one instead) so that memory compares like with like. */
const INSTALL_ACTOR = () => {
  const pick = (list, r) => list[Math.min(list.length - 1, Math.floor(r * list.length))];
  const panels = () => [...document.querySelectorAll('[data-problem]')];
  const type = (input, v) => { if (!input) return; input.value = v; input.dispatchEvent(new Event('input', { bubbles: true })); };
  // The focus first, as a reader's: a unit menu's list is made when it is first used (web/dom.mjs).
  const choose = (select, r) => { select?.focus(); if (!select || !select.options.length) return; select.selectedIndex = Math.floor(r * select.options.length); select.dispatchEvent(new Event('change', { bubbles: true })); };
  const form = (label) => document.querySelector(`form[aria-label="${label}"]`);
  const submit = (f) => f?.querySelector('button[type=submit]')?.click();
  const removes = (scope) => [...(scope?.querySelectorAll('button') ?? [])].filter((b) => b.textContent === 'Remove');
  const orbitList = () => document.querySelector('ul.orbit-list');
  const sitesTable = () => document.querySelector('[data-table="launch-sites"]');
  const scenarioTable = () => document.querySelector('[data-table="launch-scenarios"]');
  const button = (text) => [...document.querySelectorAll('button')].find((b) => b.textContent === text);
  const CAP = { orbits: 8, sites: 8, scenarios: 10 };
  const remove = (scope, r) => { const b = pick(removes(scope), r); if (b) b.click(); return b ? 'removed' : 'nothing to remove'; };

  window.__act = (kind, r, v) => {
    switch (kind) {
      case 'type': type(document.getElementById(v[1]), v[0]); return v[1];
      case 'unit': {
        const p = pick(panels(), r[0]);
        choose(pick([...p.querySelectorAll('select.unit')], r[1]), r[2]);
        return `${p.dataset.problem} unit`;
      }
      case 'choice': {
        const p = pick(panels(), r[0]);
        const el = pick([...p.querySelectorAll('select[data-input], input[type=checkbox][data-input]')], r[1]);
        if (el?.tagName === 'SELECT') choose(el, r[2]); else el?.click();
        return `${p.dataset.problem}:${el?.dataset.input}`;
      }
      case 'preset': choose(document.getElementById('preset'), r[0]); return 'preset';
      case 'zoomButton': {
        const which = pick(['Zoom in', 'Zoom out', 'Fit all', 'Sun: Earth + Halley', 'earth', 'sun'], r[0]);
        if (which === 'earth' || which === 'sun') document.querySelector(`fieldset.bodies input[value="${which}"]`)?.click();
        else button(which)?.click();
        return which;
      }
      case 'canvas': {    // the orbit canvas on screen and focused; its box for the mouse
        const c = document.querySelector('canvas[data-plot="orbit"]');
        c.scrollIntoView({ block: 'center' });
        c.focus();
        const b = c.getBoundingClientRect();
        return { x: b.left, y: b.top, w: b.width, h: b.height };
      }
      case 'addOrbit': {
        if (orbitList().querySelectorAll('li').length >= CAP.orbits) return remove(orbitList(), r[0]);
        const f = form('Add an orbit');
        f.querySelectorAll('input').forEach((input, i) => { input.value = v[i] ?? ''; });
        choose(f.querySelector('select'), r[1]);
        submit(f);
        return 'add orbit';
      }
      case 'catalogue': {
        if (orbitList().querySelectorAll('li').length >= CAP.orbits) return remove(orbitList(), r[0]);
        const f = form('Add a catalogue orbit');
        if (!f || f.hidden) return 'no catalogue';
        choose(f.querySelector('select'), r[1]);
        submit(f);
        return 'add catalogue orbit';
      }
      case 'drawOrbit': {
        if (orbitList().querySelectorAll('li').length >= CAP.orbits) return remove(orbitList(), r[0]);
        pick([...document.querySelectorAll('button')].filter((b) => b.textContent === 'Draw this orbit'), r[1])?.click();
        return 'draw this orbit';
      }
      case 'addSite': {
        if (removes(sitesTable()).length >= CAP.sites) return remove(sitesTable(), r[0]);
        const f = form('Add a launch site');
        f.querySelectorAll('input').forEach((input, i) => { input.value = v[i] ?? ''; });
        submit(f);
        return 'add site';
      }
      case 'addScenario': {
        if (scenarioTable().querySelectorAll('tbody tr').length >= CAP.scenarios) return remove(scenarioTable(), r[0]);
        const f = form('Add a launch scenario');
        const [site, mode] = f.querySelectorAll('select');
        choose(site, r[1]);
        choose(mode, r[2]);
        f.querySelectorAll('input').forEach((input, i) => { input.value = v[i] ?? ''; });
        submit(f);
        return 'add scenario';
      }
      case 'remove': return remove(pick([orbitList(), sitesTable(), scenarioTable()], r[0]), r[1]);
      case 'misc': {
        const what = pick(['sort', 'filter', 'orbitNu', 'incSite', 'incTarget', 'scenarioRadio', 'work', 'copy', 'tableCopy', 'nav', 'copyLink'], r[0]);
        if (what === 'sort') pick([...document.querySelectorAll('button.sort')], r[1])?.click();
        else if (what === 'filter') type(document.querySelector('.table-tools input[type=search]'), r[1] < 0.5 ? '' : v[0]);
        else if (what === 'orbitNu') type(pick([...orbitList().querySelectorAll('input')], r[1]), v[0]);
        else if (what === 'incSite') choose(document.querySelector('select[aria-label="Launch site"]'), r[1]);
        else if (what === 'incTarget') type(document.querySelector('figure.plot-inclination input'), v[0]);
        else if (what === 'scenarioRadio') pick([...scenarioTable().querySelectorAll('input[type=radio]')], r[1])?.click();
        else if (what === 'work') { const d = pick([...document.querySelectorAll('details.work')], r[1]); d.open = !d.open; }
        else if (what === 'copy') pick([...document.querySelectorAll('button.copy')], r[1])?.click();
        else if (what === 'tableCopy') pick([...document.querySelectorAll('button[data-copy]')], r[1])?.click();
        else if (what === 'nav') pick([...document.querySelectorAll('nav.toc a')], r[1])?.click();
        else if (what === 'copyLink') button('Copy link')?.click();
        return what;
      }
      default: throw new Error(`unknown edit ${kind}`);
    }
  };
};

const KINDS = [
  [32, 'type'], [5, 'fill'], [9, 'unit'], [5, 'choice'], [3, 'preset'],
  [7, 'wheel'], [5, 'zoomButton'], [4, 'drag'], [3, 'key'],
  [3, 'addOrbit'], [1, 'catalogue'], [2, 'drawOrbit'], [2, 'addSite'], [2, 'addScenario'], [3, 'remove'], [8, 'misc'],
  [2, 'pause'],     // a reader's pause: the page's timers (permalink 120 ms, view 300 ms) fire
];
const TOTAL_WEIGHT = KINDS.reduce((s, [w]) => s + w, 0);
// The add forms get plausible values (so most adds succeed) 60% of the time, else random ones.
const PLAUSIBLE = { addOrbit: ['My orbit', '6778', '42164', '0'], addSite: ['Site', 'Here', '28.5', '-80.6'], addScenario: ['51.6', '400'] };

/** Brings the page to its full size before the count starts: every panel's worked solution built
 *  once (the page keeps its DOM, closed, once built) and folded again so that it does not slow
 *  every later layout, every panel's constants open, and more distinct solutions than the page's
 *  solve memo keeps (app.mjs memoSolve). Every input gets its example back. */
const WARM_UP = async () => {
  const works = [...document.querySelectorAll('details.work')];
  for (const d of works) d.open = true;
  await new Promise((r) => setTimeout(r, 100));   // the toggle events build the worked solutions
  for (const d of works) d.open = false;
  for (const d of document.querySelectorAll('details.advanced')) d.open = true;
  const inputs = [...document.querySelectorAll('[data-problem] input[data-input]:not([type=checkbox])')].filter((i) => Number.isFinite(parseFloat(i.value)) && parseFloat(i.value) !== 0);
  const type = (input, v) => { input.value = v; input.dispatchEvent(new Event('input', { bubbles: true })); };
  let solves = 0;
  for (let k = 1; solves < 1200; k++) {
    for (const input of inputs) {
      type(input, String(parseFloat(input.defaultValue) * (1 + k * 1e-4)));
      type(input, input.defaultValue);
      solves += 2;
    }
  }
  return { inputs: inputs.length, solves, works: works.filter((d) => d.querySelector('li.step')).length };
};

async function settle(page) {
  // The page writes the hash 120 ms and saves the view 300 ms after an edit; then two frames.
  await page.waitForTimeout(400);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function memory(page, cdp) {
  await settle(page);
  // The helpers' clipboard stub keeps every copy: check the CSVs, then let them go.
  const formulas = formulaCells(await page.evaluate(() => window.__clip.splice(0)));
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const heap = await cdp.send('Runtime.getHeapUsage');
  const dom = await cdp.send('Memory.getDOMCounters');
  const wasm = await page.evaluate(() => window.__abuse.memories.map((m) => m.buffer.byteLength));
  return { jsHeap: heap.usedSize, blinkHeap: heap.embedderHeapUsedSize, wasm: wasm.reduce((a, b) => a + b, 0), wasmMemories: wasm.length, nodes: dom.nodes, listeners: dom.jsEventListeners, formulas };
}

test(`${EDITS} seeded random edits: no errors, requests, violations or injections, bounded memory, Question 1 still right`, async (t) => {
  const t0 = Date.now();
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: [...ARGS, JITLESS] });
  t.after(() => browser.close());
  const p = await watchedPage({ ...env, browser }, env.url);
  const { page } = p;
  await ready(page);
  await openAll(page);
  p.start();
  // The page loads its files and nothing else: no .wasm (the glue's fetch never runs).
  const loaded = p.all.map((u) => new URL(u).pathname).sort();
  const cdp = await page.context().newCDPSession(page);
  const warm = await page.evaluate(WARM_UP);
  await page.evaluate(() => { window.__runMarker = 'no reload'; });
  await page.evaluate(INSTALL_ACTOR);
  const examples = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('[data-problem] input[data-input]:not([type=checkbox])')].map((i) => [i.id, i.defaultValue])));
  const inputIds = Object.keys(examples);
  const before = await page.evaluate(dangerous);
  const clean = await page.evaluate(pollution);

  const rnd = mulberry32(SEED);
  const counts = {}, time = {}, snapshots = {}, formulas = [];
  for (let n = 1; n <= EDITS; n++) {
    let w = rnd() * TOTAL_WEIGHT, kind = KINDS[0][1];
    for (const [wt, k] of KINDS) { if ((w -= wt) < 0) { kind = k; break; } }
    const r = [rnd(), rnd(), rnd()];
    const v = Array.from({ length: 4 }, () => valueFor(rnd, null));
    const te = performance.now();
    let did;
    try {
      if (kind === 'fill' || kind === 'type') {
        // An input of a random panel: through Playwright's fill (real text insertion, which
        // honours maxlength) or set in the page with an input event (as a script or extension may).
        const id = inputIds[Math.floor(r[0] * inputIds.length)];
        const value = valueFor(rnd, examples[id]);
        if (kind === 'fill') await page.fill(`#${id}`, value, { timeout: 5000 });
        else await page.evaluate(([id, v]) => window.__act('type', [], [v, id]), [id, value]);
        did = `${kind} ${id} ${JSON.stringify(value.slice(0, 30))}`;
      } else if (kind === 'pause') {
        await page.waitForTimeout(150 + Math.round(rnd() * 250));
        did = 'pause';
      } else if (kind === 'wheel' || kind === 'drag' || kind === 'key') {
        // Real input events on the orbit canvas (a synthetic pointer cannot be captured).
        const b = await page.evaluate(([r]) => window.__act('canvas', r), [r]);
        const x = b.x + b.w * (0.1 + 0.8 * r[1]), y = b.y + b.h * (0.1 + 0.8 * r[2]);
        if (kind === 'key') await page.keyboard.press(['+', '-', '=', '0', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'][Math.floor(rnd() * 8)]);
        else await page.mouse.move(x, y);
        if (kind === 'wheel') await page.mouse.wheel(0, Math.round((rnd() - 0.5) * 1200));
        if (kind === 'drag') {
          await page.mouse.down();
          await page.mouse.move(x + (rnd() - 0.5) * 300, y + (rnd() - 0.5) * 200, { steps: 2 });
          await page.mouse.up();
        }
        did = kind;
      } else {
        const vals = PLAUSIBLE[kind] ? PLAUSIBLE[kind].map((s, i) => (rnd() < 0.6 ? s : v[i])) : v;
        did = await page.evaluate(([k, r, v]) => window.__act(k, r, v), [kind, r, vals]);
      }
    } catch (e) {
      throw new Error(`edit ${n} (${kind}) failed: ${e.message.split('\n')[0]}`);
    }
    counts[kind] = (counts[kind] ?? 0) + 1;
    time[kind] = (time[kind] ?? 0) + performance.now() - te;
    if (verbose) t.diagnostic(`${n} ${did} ${p.problems.length ? p.problems.at(-1) : ''}`);
    if (n === 100 || n === EDITS || (verbose && n % 100 === 0)) {
      snapshots[n] = await memory(page, cdp);
      formulas.push(...snapshots[n].formulas);
      if (verbose) t.diagnostic(`memory after ${n}: ${JSON.stringify(snapshots[n])}`);
    }
  }
  const editSeconds = (Date.now() - t0) / 1000;

  // Last, every hostile value at once, each in its own input of the panels, and the permalink
  // written with them (Copy link writes it at once), as a reader would copy a broken page's link.
  const hostile = [...MARKUP, ...UNICODE, ...SPECIAL, '9'.repeat(10000)];
  await page.evaluate((values) => {
    const inputs = [...document.querySelectorAll('[data-problem] input[data-input]:not([type=checkbox])')];
    values.forEach((v, i) => { const input = inputs[(i * 3) % inputs.length]; input.value = v; input.dispatchEvent(new Event('input', { bubbles: true })); });
    document.querySelector('header.site button')?.click();
  }, hostile);
  await settle(page);

  const fails = [];
  const check = (ok, what) => { if (!ok) fails.push(what); };
  const record = await page.evaluate(() => ({ sinks: window.__abuse.sinks.slice(), violations: window.__abuse.violations.slice() }));
  // (and the chapters' files, web/chunkload.mjs, as their chapters are built)
  check(JSON.stringify(loaded) === JSON.stringify(['/', ...CHAPTER_FILES.map((f) => `/${f}`), '/apsis-head.js', '/apsis-wasm.js', '/apsis.css', '/apsis.js'].sort()), `the page loaded ${loaded.join(' ')}`);
  check((await page.evaluate(() => window.__runMarker)) === 'no reload', 'the page reloaded itself during the run');
  check(p.problems.length === 0, `console errors, uncaught exceptions or requests off the origin (${p.problems.length}): ${[...new Set(p.problems)].join(' | ')}`);
  check(p.late.length === 0, `requests after start-up: ${p.late.slice(0, 5).join(' ')}`);
  check(p.dialogs.length === 0, `dialogs opened: ${p.dialogs.join(' | ')}`);
  check(record.violations.length === 0, `securitypolicyviolation events: ${record.violations.join(' | ')}`);
  check(p.csp.length === 0, `CSP console messages: ${p.csp.join(' | ')}`);
  check(record.sinks.length === 0, `markup sinks called: ${record.sinks.slice(0, 5).join(' | ')}`);
  check(p.response.headers()['content-security-policy'] === CSP, 'the page was not served with the CSP of scripts/serve.mjs');
  const after = await page.evaluate(dangerous);
  check(JSON.stringify(after) === JSON.stringify(before), `injected: ${JSON.stringify(after)} (before: ${JSON.stringify(before)})`);
  check(JSON.stringify(await page.evaluate(pollution)) === JSON.stringify(clean), 'a prototype was polluted');
  check(formulas.length === 0, `copied CSV cells a spreadsheet would run: ${formulas.slice(0, 3).join(' | ')}`);
  for (const h of hashProblems(new URL(page.url()).hash.slice(1))) check(false, h);

  const m100 = snapshots[100], m1000 = snapshots[EDITS];
  const rel = (a, b) => (a - b) / b;
  t.diagnostic(`edits: ${EDITS} in ${editSeconds.toFixed(1)} s (seed ${SEED}); warm-up ${JSON.stringify(warm)}; by kind ${JSON.stringify(counts)}`);
  t.diagnostic(`ms by kind: ${JSON.stringify(Object.fromEntries(Object.entries(time).map(([k, v]) => [k, Math.round(v)])))}`);
  for (const [n, m] of [[100, m100], [EDITS, m1000]]) {
    t.diagnostic(`memory after ${n} edits: JS heap ${m.jsHeap} B, Blink heap ${m.blinkHeap} B, wasm ${m.wasm} B, DOM nodes ${m.nodes}, listeners ${m.listeners}`);
  }
  t.diagnostic(`memory change 100 → ${EDITS}: JS heap ${(100 * rel(m1000.jsHeap, m100.jsHeap)).toFixed(1)}%, wasm ${m1000.wasm - m100.wasm} B, Blink heap ${(100 * rel(m1000.blinkHeap, m100.blinkHeap)).toFixed(1)}%`);
  // One memory a module: the first (apsis-wasm.js) and the solar system's (apsis-solar.js, which
  // the Orbits chapter's MOID panel has loaded by now); none made afresh by the edits.
  check(m100.wasmMemories === 2 && m1000.wasmMemories === 2, `found ${m100.wasmMemories}, then ${m1000.wasmMemories} wasm memories, not the two modules' one each`);
  check(m1000.wasm - m100.wasm <= WASM_GROWTH_BYTES, `wasm memory grew from ${m100.wasm} to ${m1000.wasm} B`);
  check(m1000.wasm <= 16 * 2 ** 20, `wasm memory ${m1000.wasm} B is over 16 MiB`);
  check(Math.abs(rel(m1000.jsHeap, m100.jsHeap)) <= MEMORY_TOLERANCE, `JS heap ${m100.jsHeap} → ${m1000.jsHeap} B, more than ${100 * MEMORY_TOLERANCE}% apart`);

  // The abused panel still computes Question 1 (its inputs typed as a student would).
  const problemsBefore = p.problems.length;
  const q1 = await q1Altitude(page);
  check(q1.error === null && Math.abs(q1.value - 1855.29) <= 0.01, `Question 1 altitude after the run: ${JSON.stringify(q1)}, expected 1855.29 km`);
  await settle(page);
  check(p.problems.length === problemsBefore, `the final check raised: ${p.problems.slice(problemsBefore).join(' | ')}`);
  t.diagnostic(`total ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  assert.deepEqual(fails, []);
  await p.close();
});

// ---------------------------------------------------------------------------------------------
// 2. Hostile permalinks.

const enc = encodeURIComponent;
const PWN = ['<img src=x onerror="window.__pwned=1">', '<script>window.__pwned=2</script>', '"><svg onload="window.__pwned=3">', "javascript:window.__pwned=4", '<iframe srcdoc="<script>parent.__pwned=5</script>">', '</textarea><a href="javascript:window.__pwned=6">x</a>'];
const PAGE_KEYS = ['c', 'sites', 'filter', 'sort', 'scn', 'tri', 'orbn', 'obody', 'oview', 'isite', 'iinc'];
const LISTS = (n, f) => Array.from({ length: n }, (_, i) => f(i + 1));

/** Hashes of at most `max` characters holding `entries` ([key, value], values percent-encoded). */
function pack(entries, max = MAX_HASH_CHARS) {
  const out = [];
  let cur = '';
  for (const [k, v] of entries) {
    const part = `${k}=${enc(v)}`;
    if (cur && cur.length + 1 + part.length > max) { out.push(cur); cur = ''; }
    cur = cur ? `${cur}&${part}` : part;
  }
  if (cur) out.push(cur);
  return out;
}

/** a[0], b[0], a[1], b[1], … (the longer list's rest at the end). */
const zip = (a, b) => Array.from({ length: Math.max(a.length, b.length) }, (_, i) => [a[i], b[i]]).flat().filter((x) => x !== undefined);

/** [name, hash] pairs; keys is the page's inventory from a clean load. */
function hostileCorpus({ inputs, numeric, outputs }) {
  const every = (keys, value) => keys.map((k, i) => [k, typeof value === 'function' ? value(i) : value]);
  const pwn = (i) => PWN[i % PWN.length];
  const listsWith = (f) => [
    ...LISTS(20, (i) => [`site${i}`, `custom-${i}~${f(i)}~${f(i + 1)}~${i}~${i}`]), ['sites', '20'],
    ...LISTS(20, (i) => [`orb${i}`, `${f(i)}~earth~rp_km:${7000 + i},ra_km:9000~${i}`]), ['orbn', '20'],
    ...LISTS(20, (i) => [`sc${i}`, `${f(i)}~inc~51.6~400`]), ['scn', '20'],
  ];
  const numbers = (v) => [...every(numeric, v), ...['scn', 'tri', 'orbn', 'sites', 'iinc'].map((k) => [k, v]), ['oview', `${v}~${v}~${v}`], ['sort', `${v}~${v}`],
    ['orb1', `n~earth~rp_km:${v},ra_km:${v}~${v}`], ['site1', `custom-1~n~l~${v}~${v}`], ['sc1', `cape-canaveral~inc~${v}~${v}`]];
  const corpus = [
    ['javascript: URL as the whole hash', 'javascript:alert(1)'],
    ['javascript: URL, encoded', enc('javascript:window.__pwned=7')],
    ['javascript: URLs in values', pack([['c', 'javascript:alert(1)'], ['filter', 'javascript:alert(1)'], ['isite', 'javascript:alert(1)'], ['orbit.shape:rp_km', 'javascript:window.__pwned=8'],
      ['site1', 'custom-1~javascript:alert(1)~javascript:x~1~2'], ['sites', '1'], ['orb1', 'javascript:alert(1)~earth~rp_km:7000,ra_km:9000~0'], ['orbn', '1']])[0]],
    // Inputs and output units taken in turn, so that every hash of the pack has text fields to
    // show its markup in (output units alone ignore it: a pack of them never reached the page),
    // and the lists whole in a hash of their own (a list split across two hashes is read by neither).
    ...pack([...zip(every(inputs, pwn), every(outputs, pwn)), ...every(PAGE_KEYS, pwn)]).map((h, i, all) => [`markup in every field (${i + 1}/${all.length})`, h]),
    ['markup in every list', pack(listsWith(pwn))[0]],
    ['markup as valid sites, orbits and scenarios', pack(listsWith(pwn).filter(([k]) => /^(site|orb|sc)[1-3]$|^(sites|orbn|scn)$/.test(k)).map(([k, v]) => [k, /^(sites|orbn|scn)$/.test(k) ? '3' : v]))[0]],
    ['#embed=<script> (as typed)', 'embed=<script>window.__pwned=9</script>'],
    ['#embed=<script> (encoded)', `embed=${enc('<script>window.__pwned=10</script>')}`],
    ['#embed=<img onerror> with markup in the other keys', `embed=${enc(PWN[0])}&c=${enc(PWN[1])}&orbit.shape:rp_km=${enc(PWN[2])}`],
    ['embed of a panel with markup in its fields', pack([['embed', 'orbit.shape'], ...every(inputs.filter((k) => k.startsWith('orbit.shape:')), pwn), ...every(outputs.filter((k) => k.startsWith('orbit.shape:')), pwn)])[0]],
    ['prototype keys', '__proto__=1&constructor=1&prototype=1&__proto__[polluted]=1&__proto__.polluted=1&constructor[prototype][polluted]=1&constructor.prototype.polluted=1&__proto__%5Bpolluted%5D=1&toString=1&hasOwnProperty=1&valueOf=1'],
    ['prototype keys nested in panels and lists', ['orbit.shape:__proto__=1', 'orbit.shape:constructor=1', 'orbit.shape:prototype=1', 'orbit.shape:o.__proto__=1', 'orbit.shape:o.constructor=1', 'orbit.shape:__proto__.polluted=1',
      '__proto__:polluted=1', 'constructor:prototype=1', `orb1=${enc('__proto__~earth~__proto__:1,constructor:2,polluted:3~0')}`, `orb2=${enc('n~__proto__~rp_km:7000,ra_km:9000~0')}`, 'orbn=2',
      `site1=${enc('__proto__~constructor~prototype~1~2')}`, `site2=${enc('custom-2~__proto__~constructor~1~2')}`, 'sites=2', `sc1=${enc('__proto__~inc~1~1')}`, `sc2=${enc('constructor~__proto__~1~1')}`, 'scn=2',
      'isite=__proto__', 'obody=__proto__', 'c=__proto__', 'sort=__proto__~constructor'].join('&')],
    ['embed=__proto__', 'embed=__proto__&__proto__[polluted]=1'],
    ['1e308 in every number', pack(numbers('1e308'))[0]],
    ['1e400 and -1e400 in every number', pack(numbers('1e400'))[0] + '&' + pack(numbers('-1e400'))[0].slice(0, 2000).replace(/&[^&]*$/, '')],
    ['NaN and Infinity in every number', pack(numbers('NaN'))[0] + '&' + pack(numbers('-Infinity'))[0].slice(0, 2000).replace(/&[^&]*$/, '')],
    ['negative zero in every number', pack(numbers('-0'))[0]],
    ['denormal and extreme views', 'oview=0~0~5e-324&obody=sun&iinc=5e-324&orbit.shape:rp_km=5e-324&orbit.shape:ra_km=1e-320'],
    ['a view at 1e308 km', 'oview=1e308~-1e308~1e-300&tri=1e21&orbn=1e21&orb1=a~earth~rp_km:1e308,ra_km:1e308~1e308'],
    ['a 100 KB hash', `orbit.shape:rp_km=${'9'.repeat(100 * 1024)}&c=${enc(PWN[0])}`],
    ['a 100 KB hash of keys', 'orbit.shape:rp_km=1&'.repeat(5200)],
    ['invalid percent-encoding', 'orbit.shape:rp_km=%E0%A4%A&orbit.shape:ra_km=%&orbit.shape:nu_deg=%ZZ&c=%E0%A4%A&%E0%A4%A=1&filter=%ED%A0%80&isite=%C0%AF&iinc=%F0%9F%98&%=%&site1=%uD800~x~y~1~2&sites=1'],
    ['repeated keys', `c=precise&c=${enc(PWN[1])}&c=slides&orbit.shape:rp_km=1&orbit.shape:rp_km=${enc(PWN[0])}&orbit.shape:rp_km=7100&embed=&obody=sun&obody=${enc(PWN[2])}&orbn=1&orbn=20&orbn=1`],
    ['unknown keys', `x=1&foo.bar:baz=${enc(PWN[0])}&orbit.shape:unknown=${enc(PWN[1])}&orbit.nope:rp_km=1&site0=a&site21=custom-21~x~y~1~2&sc99=x&orb21=a~earth~rp_km:1,ra_km:2~0&${'k'.repeat(81)}=1&${'a'.repeat(80)}=2&1abc=1&_x=1&-x=1`],
    ['unicode, controls and bidi', `orbit.shape:rp_km=${enc('\u202e0007')}&orbit.shape:ra_km=${enc('１００００')}&orbit.shape:nu_deg=${enc('٩٠')}&filter=${enc('\u0000\u0007\u001b[31m😀')}&c=${enc('course\u0000')}&iinc=${enc('5\u200b1')}&orb1=${enc('\u202eevil\u202c~earth~rp_km:7000,ra_km:9000~0')}&orbn=1`],
    ['separators only', '&&&===&=&a&=b&%26=%3D&~~~=~~&orbit.shape:rp_km=~~~&orb1=~~~~&orbn=1&sc1=~~~&scn=1&site1=~~~~&sites=1'],
    ['values at the reader\'s caps', pack([['orbit.shape:rp_km', '7'.repeat(MAX_VALUE_CHARS)], ['orbit.shape:ra_km', '1'.repeat(MAX_VALUE_CHARS + 1)], [`${'z'.repeat(80)}`, '1'], ['filter', 'x'.repeat(MAX_VALUE_CHARS)]])[0] + '&pad=' + 'p'.repeat(MAX_HASH_CHARS - 1200)],
  ];
  return corpus;
}

/** Text a hash must have put on the page (as text or as an input's value): proof it was read. */
const ARRIVES = [[/^javascript: URLs in values/, 'javascript:'], [/^markup|^#embed=|^embed of a panel/, '__pwned'], [/^repeated keys/, '7100'],
  [/^unicode/, '\u202eevil'], [/^1e308/, '1e308'], [/^negative zero/, '-0'], [/^values at the reader/, '7'.repeat(MAX_VALUE_CHARS)]];

/** Loads one hostile hash in page p and records in fails what went wrong. */
async function hostileLoad(p, [name, hash, file], inventory, clean, singlePolicy, fails) {
  const what = `${name} (${file === 'index' ? 'index.html' : 'apsis.html'}, ${hash.length} chars)`;
  await p.load(`${env.url}${file === 'index' ? '' : 'apsis.html'}#${hash}`);
  const { page } = p;
  await ready(page);
  await openAll(page);
  p.start();
  const check = (ok, msg) => { if (!ok) fails.push(`${what}: ${msg}`); };
  check(p.response.headers()['content-security-policy'] === (file === 'index' ? CSP : singlePolicy), 'not served with the CSP of scripts/serve.mjs');
  const found = await page.evaluate(dangerous);
  check(JSON.stringify(ownScripts(found)) === JSON.stringify(ownScripts(file === 'index' ? clean.index : clean.single)), `the DOM differs from a clean load: ${JSON.stringify(found)}`);
  const polluted = await page.evaluate(pollution);
  check(JSON.stringify(polluted) === JSON.stringify(clean.pollution), `a prototype was polluted: ${JSON.stringify(polluted)}`);
  const expect = ARRIVES.find(([re]) => re.test(name))?.[1];
  if (expect) {
    const arrived = await page.evaluate((t) => document.body.textContent.includes(t) || [...document.querySelectorAll('input')].some((i) => i.value.includes(t)), expect);
    check(arrived, `${JSON.stringify(expect)} never reached the page: was the hash read at all?`);
  }
  const state = await page.evaluate(() => ({ panels: document.querySelectorAll('[data-problem]').length, embed: document.body.classList.contains('embed'), alert: document.querySelector('#app > p.error[role=alert]')?.textContent ?? null }));
  if (state.embed && state.panels === 0) {
    // An embed of no known problem says so, in text.
    check(/^No problem called “/.test(state.alert ?? ''), `an unknown embed shows ${JSON.stringify(state.alert)}`);
  } else {
    check(state.embed || state.panels === inventory.panels, `${state.panels} panels instead of ${inventory.panels}`);
    const q1 = await q1AltitudeInPage(page);
    check(q1.error === null && Math.abs(q1.value - 1855.29) <= 0.01, `Question 1 gives ${JSON.stringify(q1)}, expected 1855.29 km`);
  }
  // The permalink is written 120 ms after an edit: let it, and anything it raises, happen.
  await page.waitForTimeout(200);
  const record = await page.evaluate(() => ({ sinks: window.__abuse.sinks, violations: window.__abuse.violations }));
  check(p.problems.length === 0, `console errors, uncaught exceptions or requests off the origin: ${[...new Set(p.problems)].join(' | ')}`);
  // The chapters' files (web/chunkload.mjs) load once the opening chapter is built, when the
  // page is idle: they are the page's own, and the record above has checked every script element.
  const late = p.late.filter((u) => !CHAPTER_FILES.includes(new URL(u).pathname.slice(1)));
  check(late.length === 0, `requests after start-up: ${late.join(' ')}`);
  check(p.dialogs.length === 0, `dialogs: ${p.dialogs.join(' | ')}`);
  check(record.violations.length === 0, `securitypolicyviolation events: ${record.violations.join(' | ')}`);
  check(p.csp.length === 0, `CSP console messages: ${p.csp.join(' | ')}`);
  check(record.sinks.length === 0, `markup sinks called: ${record.sinks.join(' | ')}`);
}

test('hostile permalinks inject nothing, pollute no prototype, raise nothing and leave the page working', async (t) => {
  const t0 = Date.now();
  const base = await watchedPage(env, env.url);
  await ready(base.page);
  await openAll(base.page);
  const inventory = await base.page.evaluate(() => {
    const inputs = [], numeric = [], outputs = [];
    for (const p of document.querySelectorAll('[data-problem]')) {
      for (const i of p.querySelectorAll('[data-input]')) {
        inputs.push(`${p.dataset.problem}:${i.dataset.input}`);
        if (i.type === 'text') numeric.push(`${p.dataset.problem}:${i.dataset.input}`);
      }
      for (const o of p.querySelectorAll('[data-output]')) outputs.push(`${p.dataset.problem}:o.${o.dataset.output}`);
    }
    return { inputs, numeric, outputs, panels: document.querySelectorAll('[data-problem]').length };
  });
  const clean = { index: await base.page.evaluate(dangerous), pollution: await base.page.evaluate(pollution) };
  await base.close();
  const single = await watchedPage(env, `${env.url}apsis.html`);
  await ready(single.page);
  await openAll(single.page);
  clean.single = await single.page.evaluate(dangerous);
  await single.close();
  const singlePolicy = policyFor(readFileSync(`${dist}apsis.html`), 'text/html; charset=utf-8');

  const corpus = hostileCorpus(inventory);
  assert.ok(corpus.length >= 15, `${corpus.length} hashes`);
  // All but the 100 KB ones are short enough for the page to read them (and not ignore them whole).
  for (const [name, hash] of corpus) if (!/100 KB/.test(name)) assert.ok(hash.length <= MAX_HASH_CHARS, `${name}: ${hash.length} characters`);
  const fails = [];
  // Each hash on one of the two pages: a third of them on dist/apsis.html (same server, CSP
  // header plus its inline hashes), the rest on dist/index.html. (Each on both took 40 loads,
  // 105 s of the suite; the pages read the hash with the same code.)
  const loads = corpus.map(([n, h], i) => [n, h, i % 3 === 0 ? 'single' : 'index']);
  // Two pages load the hashes in turn, each hash as a new document.
  const queue = loads.slice();
  const worker = async () => {
    const p = await watchedPage(env, null);
    for (let job; (job = queue.shift());) await hostileLoad(p, job, inventory, clean, singlePolicy, fails);
    await p.close();
  };
  await Promise.all([worker(), worker()]);
  t.diagnostic(`${corpus.length} hostile hashes, ${loads.length} loads in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  assert.deepEqual(fails, []);
});

// ---------------------------------------------------------------------------------------------
// 3. The shipped code. tests/node/web-bundle.test.mjs already rules out innerHTML, outerHTML,
// insertAdjacentHTML, document.write(ln), createContextualFragment, DOMParser, srcdoc,
// `new Function`, `eval(` and style attributes in web/ and dist/ (when dist/ is built). This covers
// the rest: the other ways to run a string, load or send something, or store something.

const EVALUATES = [
  ['Function called without new', /(?<!new\s*)\bFunction\s*\(/],
  ['a constructor called with a string', /\.constructor\s*\(\s*['"`]/],
  ['eval referenced (indirect eval)', /\beval\b(?!\s*\()|['"`]eval['"`]/],
  ['a timer given a string', /\b(setTimeout|setInterval|setImmediate|execScript)\s*\(\s*['"`]/],
  // A literal relative module (a part's code, web/parts.mjs, loaded when the part is built) is
  // what the bundler inlines; anything else is refused.
  ['import() of a computed module', /\bimport\s*\(\s*(?!['"]\.\.?\/[\w./-]+['"]\s*\))/],
  ['a worker or imported script', /\bimportScripts\b|\bnew\s+(Shared)?Worker\b|serviceWorker\s*\.\s*register/],
  ['setHTMLUnsafe / parseHTMLUnsafe', /\b(setHTMLUnsafe|parseHTMLUnsafe)\b/],
  ['an element that runs or loads things', /createElement(NS)?\([^)]*['"`](script|iframe|frame|object|embed|base|link|meta|style)['"`]/i],
  ['an on* attribute written', /setAttribute(NS)?\([^)]*['"`]on[a-z]+['"`]/i],
  ['a javascript: URL', /javascript:/i],
  // Reading `opener` is allowed: web/scorm.mjs looks for an LMS's SCORM 1.2 API object up the
  // parent and opener chains, as the SCORM 1.2 run-time's API discovery does; touching the
  // opener's location, or writing opener, is navigation.
  ['navigation or a new window', /\bwindow\.open\s*\(|\.opener\s*(\.\s*(location|close|open)\b|=[^=])|\blocation\s*=[^=]|\blocation\.(assign|replace)\s*\(|\.href\s*=[^=]/],
];
const TALKS = [
  ['storage or cookies', /\b(localStorage|sessionStorage|indexedDB|document\.cookie|caches\.open)\b/],
  // The one message allowed: an embedded page's height to its parent, { apsis: 'height', height,
  // embed } (web/app.mjs postHeight; web/README.md gives the parent's listener). It holds no state.
  ['messages between windows', /\.postMessage\s*\((?!\s*\{\s*apsis\s*:\s*['"]height['"]\s*,\s*height\s*[:,])|addEventListener\(\s*['"`]message['"`]/],
  ['a socket, beacon or stream to a server', /\b(WebSocket|EventSource|RTCPeerConnection|sendBeacon)\b/],
];
const NETWORK = /\bfetch\s*\(|\bXMLHttpRequest\b/g;

/** The Emscripten glue inside an esbuild bundle: the module factory, up to its `.ready})})()`. */
function glueSpan(text) {
  const start = text.search(/\w+=\(\(\)=>\{var \w+=(import\.meta\.url|""|'');return\(function\(/);
  const end = text.indexOf('.ready})})()', start);
  return start >= 0 && end > start ? [start, end + 12] : null;
}
/** Source text without its comments (block comments, whole-line and trailing `// ` ones), which
 *  may name the APIs they explain. */
const withoutComments = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '').replace(/\s\/\/\s.*$/gm, '');
const withoutBase64 = (text) => text.replace(/(["'])[A-Za-z0-9+/]{2000,}={0,2}\1/g, '""');

test('the shipped code runs no strings, loads and sends nothing and stores nothing (what web-bundle.test.mjs does not check)', (t) => {
  for (const f of ['index.html', 'apsis.html', 'apsis-head.js', 'apsis.js', 'apsis-wasm.js', 'apsis.css']) assert.ok(readdirSync(dist).includes(f), `dist/${f} is built`);
  const read = (f) => readFileSync(f, 'utf8');
  // dist/apsis-wasm.js is the base64 of the wasm and the few lines that start compiling it
  // (web/wasm-early.mjs, web/wasmload.mjs): scanned below with the rest of the code.
  const early = withoutBase64(read(`${dist}apsis-wasm.js`));
  assert.ok(early.length < 1000, `dist/apsis-wasm.js has ${early.length} characters of code besides the wasm`);
  assert.match(early, /compileStreaming/);
  assert.match(early, /apsisWasmModule/);

  // dist/apsis.html: two inline scripts (the head's, web/head.mjs, and the page's), no other
  // script, each one's hash in its own meta CSP, and nothing in them that ends the element early
  // or starts a comment the HTML parser would obey.
  const single = read(`${dist}apsis.html`);
  const scripts = [...single.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script\s*>/gi)];
  assert.equal(scripts.length, 2, 'dist/apsis.html has exactly two <script>s');
  for (const s of scripts) assert.equal(s[1].trim(), '', 'its scripts are inline (no src, type or other attribute)');
  const [headInline, inline] = [scripts[0][2], scripts[1][2]];
  assert.equal(headInline, read(`${dist}apsis-head.js`).trim(), 'the first is dist/apsis-head.js, in <head>');
  assert.ok(headInline.length < 600 && single.indexOf(scripts[0][0]) < single.indexOf('</head>'), `the head script is small (${headInline.length} characters) and in <head>`);
  // In script data only "</script" ends the element, and only "<!--" opens the escaped states in
  // which a "<script" would change that (the HTML standard's tokenizer, "script data less-than
  // sign state"). So a "<script" alone is text (the SCORM package's page writes one into a file).
  assert.doesNotMatch(inline, /<\/script|<!--/i, 'the inline script contains no </script or <!--');
  const meta = single.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)">/)?.[1] ?? '';
  for (const text of [headInline, inline]) assert.ok(meta.includes(`'sha256-${createHash('sha256').update(text).digest('base64')}'`), 'the meta CSP allows each inline script by its hash');
  assert.doesNotMatch(meta, /'unsafe-inline'|'unsafe-eval'|'unsafe-hashes'|\*|https?:|data:[^;]*script/, `the meta CSP stays strict: ${meta}`);
  assert.equal(CSP.includes("'unsafe-inline'") || CSP.includes("'unsafe-eval'"), false, 'the served CSP stays strict');

  // The HTML around the scripts: no handler attributes, javascript: URLs, frames, base or
  // scripts from elsewhere.
  const markupOf = (html) => html.replace(/<script\b[^>]*>[\s\S]*?<\/script\s*>/gi, '<script></script>').replace(/<style\b[^>]*>[\s\S]*?<\/style\s*>/gi, '<style></style>');
  for (const [f, html] of [['dist/index.html', read(`${dist}index.html`)], ['dist/apsis.html', single], ['web/index.html', read(`${root}web/index.html`)]]) {
    const m = markupOf(html);
    assert.doesNotMatch(m, /<[^>]+\son[a-z]+\s*=/i, `${f}: an on* attribute`);
    assert.doesNotMatch(m, /javascript:|vbscript:/i, `${f}: a javascript: URL`);
    assert.doesNotMatch(m, /<(iframe|frame|object|embed|base|form\b[^>]*action)/i, `${f}: a frame, object, base or form action`);
    for (const [, attrs, body] of html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script\s*>/gi)) {
      if (f !== 'dist/apsis.html') assert.equal(body.trim(), '', `${f}: an inline script (the CSP would refuse it)`);
      assert.doesNotMatch(attrs, /src\s*=\s*["']?(https?:)?\/\//i, `${f}: a script from another origin`);
    }
  }

  // The code: web/*.mjs, dist/apsis.js, the chapters' files and the single file's inline script.
  // One script element is made, by the chapters' loader (web/chunkload.mjs, in dist/apsis.js): its
  // src is apsis-<name>.js for a name of the build's list, checked before; that statement alone
  // is taken out before the scan, and nowhere else.
  const LOADER = /\.includes\(\s*\w+\s*\)\s*\)\s*throw[^]{0,80}?createElement\(\s*["']script["']\s*\)[^]{0,20}?\w+\.src\s*=\s*`apsis-\$\{\w+\}\.js`/;
  const loaderOut = (f, text) => {
    const n = text.split(LOADER).length - 1;
    assert.equal(n, f === 'web/chunkload.mjs' || f === 'dist/apsis.js' ? 1 : 0, `${f}: the chapters' loader ${n} times`);
    return text.replace(LOADER, '');
  };
  const sources = [
    ...readdirSync(`${root}web`).filter((f) => f.endsWith('.mjs')).map((f) => [`web/${f}`, loaderOut(`web/${f}`, withoutComments(read(`${root}web/${f}`))), false]),
    ['dist/apsis.js', loaderOut('dist/apsis.js', read(`${dist}apsis.js`)), true],
    // apsis-solar.js is the second wasm module (web/solarwasm.mjs): its glue, and its bytes as base64.
    ...CHAPTER_FILES.map((f) => [`dist/${f}`, loaderOut(`dist/${f}`, withoutBase64(read(`${dist}${f}`))), f === 'apsis-solar.js']),
    ['dist/apsis-wasm.js', early, false],
    ['dist/apsis-head.js', read(`${dist}apsis-head.js`), false],
    ['dist/apsis.html <script>', withoutBase64(inline), true],
  ];
  const found = [];
  // "Embed this" (web/embedthis.mjs) shows the course page's listener as text to paste: that one
  // string literal, exactly, is not code the page runs.
  const sizer = JSON.stringify(SIZER);
  for (const [f, whole, bundled] of sources) {
    const text = whole.split(sizer).join('""');
    const glue = bundled ? glueSpan(text) : null;
    if (bundled) assert.ok(glue, `${f}: the Emscripten glue was not found (has the bundle changed shape?)`);
    for (const [what, re] of [...EVALUATES, ...TALKS]) {
      const m = text.match(re);
      if (m) found.push(`${f}: ${what}: …${text.slice(Math.max(0, m.index - 40), m.index + 40)}…`);
    }
    // fetch and XMLHttpRequest only in the glue's wasm loaders, which never run: entry.mjs hands
    // it instantiateWasm (and the 1,000-edit run sees no request once the page has started).
    const net = [...text.matchAll(NETWORK)];
    const outside = net.filter((m) => !glue || m.index < glue[0] || m.index >= glue[1]);
    for (const m of outside) found.push(`${f}: network outside the Emscripten glue: …${text.slice(Math.max(0, m.index - 40), m.index + 40)}…`);
    if (bundled) t.diagnostic(`${f}: Emscripten glue ${glue[1] - glue[0]} characters; in it ${net.length - outside.length} fetch/XMLHttpRequest (its readAsync/readBinary/instantiateAsync loaders, dead here) and no string evaluation`);
  }
  // Both modules get instantiateWasm from web/wasmload.mjs instantiateFrom, so the glue fetches nothing.
  assert.match(read(`${root}web/wasmload.mjs`), /instantiateWasm/, 'wasmload.mjs gives the glue instantiateWasm');
  for (const f of ['entry.mjs', 'solarwasm.mjs']) assert.match(read(`${root}web/${f}`), /instantiateFrom\(/, `${f} makes its module through instantiateFrom`);
  assert.deepEqual(found, []);

  // The glue as Emscripten wrote it (build/wasm/apsis_split.mjs and the page's other two modules,
  // before esbuild): embind built with -sDYNAMIC_EXECUTION=0 makes its invokers from closures,
  // never from strings.
  for (const name of ['apsis_split', 'apsis_solar', 'apsis_whole']) {
    const glue = read(`${root}build/wasm/${name}.mjs`);
    for (const re of [/new\s+Function/, /\beval\b/, /(?<!new\s*)\bFunction\s*\(/, /innerHTML|document\.write/]) assert.doesNotMatch(glue, re, `build/wasm/${name}.mjs: ${re}`);
    t.diagnostic(`build/wasm/${name}.mjs: ${[...glue.matchAll(NETWORK)].length} fetch/XMLHttpRequest, createNamedFunction ${/function createNamedFunction\(name,body\)\{name=makeLegalFunctionName\(name\);return function\(/.test(glue) ? 'returns a closure' : 'CHANGED'}`);
  }
});
