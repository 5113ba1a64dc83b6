// Shared set-up for the browser tests: builds dist/ when it is missing or older than web/,
// serves it with the page's CSP (scripts/serve.mjs), launches Debian's Chromium through
// playwright-core, and watches each page for console errors, CSP violations and requests that
// leave the origin.
import { chromium } from 'playwright-core';
import { copyFileSync, existsSync, mkdtempSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

export const root = fileURLToPath(new URL('../../', import.meta.url));
export const dist = `${root}dist/`;
export const singleFileUrl = pathToFileURL(`${dist}apsis.html`).href;

/** A temporary folder holding nothing but a copy of dist/apsis.html (as a student downloads it). */
export function lonelySingleFile() {
  const dir = mkdtempSync(join(tmpdir(), 'apsis-single-'));
  copyFileSync(`${dist}apsis.html`, join(dir, 'apsis.html'));
  process.once('exit', () => rmSync(dir, { recursive: true, force: true }));
  return dir;
}

const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];

function newest(dir) {
  let t = 0;
  for (const f of readdirSync(dir, { withFileTypes: true })) {
    const p = `${dir}/${f.name}`;
    t = Math.max(t, f.isDirectory() ? newest(p) : statSync(p).mtimeMs);
  }
  return t;
}

/** dist/ as the tests need it: rebuilt from web/ when stale (npm test has just built it). */
export async function ensureDist() {
  const out = `${dist}apsis.html`;
  const stale = !existsSync(out) || statSync(out).mtimeMs < Math.max(newest(`${root}web`), newest(`${root}wasm`), ...['apsis_split', 'apsis_solar', 'apsis_whole'].map((m) => statSync(`${root}build/wasm/${m}.wasm`).mtimeMs));
  if (stale) {
    const { bundleWeb } = await import('../../scripts/bundle-web.mjs');
    await bundleWeb({ quiet: true });
  }
}

/** { browser, server, url, close } with dist/ served on an ephemeral port; `env` is Chromium's
 *  environment (FONTCONFIG_FILE for a machine without some font). */
export async function startBrowser({ env } = {}) {
  await ensureDist();
  const server = await serve({ port: 0 });
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ARGS, ...(env ? { env: { ...process.env, ...env } } : {}) });
  return {
    browser, server, url: server.url,
    async close() { await browser.close(); await server.close(); },
  };
}

/** Captures navigator.clipboard.writeText and CSP violations in every page of a context. */
const INIT = () => {
  window.__clip = [];
  window.__violations = [];
  Object.defineProperty(navigator, 'clipboard', { value: { writeText: async (t) => { window.__clip.push(String(t)); } }, configurable: true });
  document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective} ${e.blockedURI}`));
};

/** A phone as openPage options: 390 × 844 CSS px at 2×, touch (an iPhone 12–14's screen). */
export const PHONE = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 };

/** A new page in a fresh context with watchers; origin is the only allowed http origin. Other
 *  options (isMobile, hasTouch, colorScheme, …) go to browser.newContext. */
export async function openPage(env, url, { viewport = { width: 1280, height: 900 }, origin = env.url, deviceScaleFactor = 1, ...contextOptions } = {}) {
  const context = await env.browser.newContext({ viewport, deviceScaleFactor, acceptDownloads: true, ...contextOptions });
  await context.addInitScript(INIT);
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (u.startsWith('data:') || u.startsWith('blob:') || (origin && u.startsWith(origin)) || (!origin && u.startsWith('file:'))) return;
    problems.push(`request off the origin: ${u}`);
  });
  if (url) await page.goto(url);
  return { page, context, problems, close: () => context.close() };
}

/** Waits until the page's opening chapter is built (performance mark apsis:ready); the other
 *  chapters are built when opened (open, below). */
export async function ready(page, frame = page) {
  await frame.waitForFunction(() => performance.getEntriesByName('apsis:ready').length > 0, null, { timeout: 20000, polling: 50 });
}

export const sel = (problem, rest = '') => `[data-problem="${problem}"] ${rest}`;

/** Goes to a part (a problem id, plot:orbit, table:sites …) or a chapter (orbits, launch …)
 *  through the page's contents, as a reader does (on a phone through the Contents menu), unless
 *  it is built already; a chapter is waited for until all of it is built. */
export async function open(page, key) {
  const chapter = await page.locator(`section.topic[id="${key}"]`).count();
  const here = chapter ? `section.topic[id="${key}"][data-built]` : `[data-problem="${key}"], [data-part="${key}"]`;
  if (await page.locator(here).count()) return;
  const link = page.locator(`#toc-list a[data-go="${key}"]`);
  if (!(await link.isVisible())) await page.locator('nav.toc .toc-toggle').click();
  await link.click();
  await page.locator(here).first().waitFor({ state: 'attached', timeout: 20000 });
}

/** Opens every chapter the page has, through its contents. */
export async function openAll(page) {
  for (const id of await page.locator('section.topic').evaluateAll((els) => els.map((e) => e.id))) await open(page, id);
}

/** Types text into a panel input (opening "Constants and overrides" when it is folded). */
export async function fill(page, problem, key, text) {
  await open(page, problem);
  const input = page.locator(sel(problem, `[data-input="${key}"]`));
  if (!(await input.isVisible())) await page.locator(sel(problem, 'details.advanced > summary')).click();
  if ((await input.evaluate((e) => e.tagName)) === 'SELECT') await input.selectOption(String(text));
  else await input.fill(String(text));
}

export async function setUnit(page, problem, key, unit) {
  await open(page, problem);
  await chooseUnit(page.locator(sel(problem, `[data-unit="${key}"]`)), unit);
}

/** Picks a unit in a panel's unit menu as a reader does: the focus on it first (its list is made
 *  when it is first used, web/dom.mjs lazySelectOf), then the choice. */
export async function chooseUnit(menu, unit) {
  await menu.focus();
  await menu.selectOption(unit);
}

/** Question 4's comet in the orbit.shape panel: the homework's a = 17.834144 AU and
 *  e = 0.9671429 about the Sun (the default radii emptied). */
export async function halleyByElements(page) {
  const P = 'orbit.shape';
  await fill(page, P, 'rp_km', '');
  await fill(page, P, 'ra_km', '');
  await setUnit(page, P, 'a_km', 'AU');
  await fill(page, P, 'a_km', '17.834144');
  await fill(page, P, 'e', '0.9671429');
  await fill(page, P, 'body', 'sun');
}

/** The number a panel output shows (NaN when it shows none). */
export async function output(page, problem, key) {
  await open(page, problem);
  return page.locator(sel(problem, `[data-output="${key}"]`)).evaluate((e) => parseFloat(e.textContent));
}

/** The panel's error text, or null when no error is showing. */
export async function panelError(page, problem) {
  await open(page, problem);
  return page.locator(sel(problem, '[data-error]')).evaluate((e) => (e.hidden ? null : e.textContent));
}

export function near(actual, expected, tol, what) {
  if (!(Math.abs(actual - expected) <= tol)) throw new Error(`${what}: ${actual} is not within ${tol} of ${expected}`);
}

/** Pixels of a canvas that are not white, and a cheap fingerprint of its image, once it is on
 *  screen (a drawing off screen does no work: web/plot.mjs) and painted. */
export async function ink(page, plot) {
  const canvas = page.locator(`canvas[data-plot="${plot}"]`);
  await canvas.scrollIntoViewIfNeeded();
  await frames(page);
  await frames(page);
  return canvas.evaluate((c) => {
    const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let n = 0, h = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] < 245 || data[i + 1] < 245 || data[i + 2] < 245) n++;
      h = (h * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) | 0;
    }
    return { n, h, w: c.width, total: c.width * c.height };
  });
}

/** Resolves after two animation frames (a drawing requested now has been painted). */
export const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
