// Each chapter after the first is its own file in dist/index.html (issue 22, item 2): apsis.js
// holds the opening chapter's code, and apsis-launch.js, apsis-transfers.js,
// apsis-interplanetary.js and apsis-assignments.js (web/chunkload.mjs, scripts/bundle-web.mjs
// chunkedSite) are loaded when one of their parts is built; once the opening chapter is built
// and the page is idle, the rest follow, so that Ctrl+P can print every chapter. The single file
// keeps all inline and needs no other file.
// The solar system's wasm (build/wasm/apsis_solar: the solvers of orbit.moid, orbit.ephemeris and
// the Interplanetary chapter's problems, and the solar kernels) is a file of the same kind,
// apsis-solar.js, fetched when a part that needs it is built (issue 22, point 4).
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startBrowser, openPage, ready, open, openAll, dist, lonelySingleFile, output } from './helpers.mjs';
import { pathToFileURL } from 'node:url';
import { chunkMap } from '../../scripts/bundle-web.mjs';

const env = await startBrowser();
test.after(() => env.close());
const NAMES = Object.keys(await chunkMap());

/** ms after navigation start that each chapter file was requested (absent: not requested), and the apsis:ready mark. */
const requested = (page) => page.evaluate(() => ({
  ready: performance.getEntriesByName('apsis:ready')[0]?.startTime,
  first: performance.getEntriesByName('apsis:first-result')[0]?.startTime,
  moid: performance.getEntriesByName('apsis:part:orbit.moid')[0]?.startTime,
  files: Object.fromEntries(performance.getEntriesByType('resource').map((r) => [r.name.split('/').pop(), r.startTime]).filter(([f]) => /^apsis-[a-z]+\.js$/.test(f) && f !== 'apsis-head.js' && f !== 'apsis-wasm.js')),
}));

test('the chapters after the first are files of their own, none of them fetched before the opening chapter is built', async () => {
  assert.deepEqual(NAMES, ['launch', 'transfers', 'interplanetary', 'assignments', 'solar']);
  // apsis.js has none of their code: a chapter module's own text is only in its chapter's file.
  const site = readFileSync(`${dist}apsis.js`, 'utf8');
  for (const [name, text] of [['interplanetary', 'Porkchop plot: the chosen quantity over departure and arrival dates'], ['assignments', 'Student to preview']]) {
    assert.equal(site.includes(text), false, `apsis.js holds "${text}"`);
    assert.equal(readFileSync(`${dist}apsis-${name}.js`, 'utf8').includes(text), true, `apsis-${name}.js lacks "${text}"`);
  }
  const { page, problems } = await openPage(env, env.url);
  await ready(page);
  // The opening chapter (Orbits) is built and no chapter file was asked for until then.
  const r = await requested(page);
  // The Orbits chapter's orbit.moid and orbit.ephemeris panels and its 3D solar view need the
  // solar module: its file comes after the first view's results, before those parts.
  assert.ok(r.files['apsis-solar.js'] > r.first, `apsis-solar.js requested at ${r.files['apsis-solar.js']} ms, before the first result at ${r.first} ms`);
  assert.ok(r.files['apsis-solar.js'] < r.moid, 'apsis-solar.js came before the orbit.moid panel');
  for (const [f, t] of Object.entries(r.files)) if (f !== 'apsis-solar.js') assert.ok(t > r.ready, `${f} requested at ${t.toFixed(0)} ms, before apsis:ready at ${r.ready.toFixed(0)} ms`);
  const moid = await output(page, 'orbit.moid', 'moid_au');
  assert.ok(moid > 0.01 && moid < 0.1, `orbit.moid's MOID ${moid} au (Earth and Halley: about 0.064)`);
  // Opening a chapter builds it from its file; after the idle moment all four are there.
  await open(page, 'interplanetary');
  assert.equal(await page.locator('canvas[data-plot="porkchop"]').count(), 1);
  await page.waitForFunction((n) => Object.keys(globalThis.apsisChunks ?? {}).length === n, NAMES.length);
  assert.deepEqual(Object.keys((await requested(page)).files).sort(), NAMES.map((n) => `apsis-${n}.js`).sort());
  assert.deepEqual(problems, []);
});

test('a link to a later chapter fetches that chapter\'s file first, and builds it', async () => {
  const { page, problems } = await openPage(env, `${env.url}#at=tool:assign`);
  await ready(page);
  const r = await requested(page);
  assert.ok(r.files['apsis-assignments.js'] < r.ready, 'the assignments file came before the chapter was ready');
  assert.equal(await page.locator('#asg-count').count(), 1, 'the assignment builder is built');
  assert.deepEqual(problems, []);
});

test('index.html from file:// loads the chapters\' files too; the single file needs none', async () => {
  const site = await openPage(env, pathToFileURL(`${dist}index.html`).href, { origin: null });
  await ready(site.page);
  await open(site.page, 'interplanetary');
  assert.equal(await site.page.locator('canvas[data-plot="porkchop"]').count(), 1);
  assert.ok((await site.page.locator('script[src="apsis-interplanetary.js"]').count()) === 1);
  assert.deepEqual(site.problems, []);
  await site.close();

  const single = await openPage(env, pathToFileURL(`${lonelySingleFile()}/apsis.html`).href, { origin: null });
  await ready(single.page);
  await openAll(single.page);
  assert.equal(await single.page.locator('canvas[data-plot="porkchop"]').count(), 1);
  assert.equal(await single.page.locator('#asg-count').count(), 1);
  assert.equal(await single.page.locator('script[src]').count(), 0, 'the single file adds no script file');
  assert.deepEqual(single.problems, []);
  await single.close();
});

test('the solar system\'s wasm is a file of its own, fetched only for a part that needs it', async () => {
  // apsis-wasm.js (the first module) has no solar kernel's code: the page has no porkchopGrid
  // until apsis-solar.js has loaded; the latter is a module of its own (its own glue and bytes).
  const first = readFileSync(`${dist}apsis-wasm.js`), solar = readFileSync(`${dist}apsis-solar.js`);
  assert.ok(solar.length > 100000 && first.length > 100000, `apsis-wasm.js ${first.length} B, apsis-solar.js ${solar.length} B`);
  // A link to the Launch chapter builds no solar part: the file waits for the page to be ready
  // and idle (then it comes, so that Ctrl+P can build every part at once).
  const { page, problems } = await openPage(env, `${env.url}#at=launch`);
  await ready(page);
  const r = await requested(page);
  assert.equal(r.moid, undefined, 'orbit.moid was not built');
  assert.ok(!('apsis-solar.js' in r.files) || r.files['apsis-solar.js'] > r.ready, 'apsis-solar.js came before apsis:ready');
  // An embed of a drawing that needs none never fetches it; an embed of a solar problem does,
  // and solves.
  const plain = await openPage(env, `${env.url}?embed=plot:orbit`);
  await plain.page.waitForFunction(() => performance.getEntriesByName('apsis:first-result').length > 0);
  await plain.page.waitForTimeout(1500);
  assert.equal('apsis-solar.js' in (await requested(plain.page)).files, false, 'the orbit drawing\'s embed fetched apsis-solar.js');
  const pork = await openPage(env, `${env.url}?embed=transfer.interplanetary`);
  await pork.page.waitForFunction(() => performance.getEntriesByName('apsis:first-result').length > 0);
  assert.ok('apsis-solar.js' in (await requested(pork.page)).files);
  const dv = await output(pork.page, 'transfer.interplanetary', 'dv_kms');
  assert.ok(Number.isFinite(dv) && dv > 0, `transfer.interplanetary's Δv ${dv}`);
  // If the file is missing, the parts that need it say so in their place; the rest works.
  const broken = await openPage(env, null);
  await broken.page.route('**/apsis-solar.js', (route) => route.abort());
  await broken.page.goto(`${env.url}#at=interplanetary`);
  await ready(broken.page);
  const texts = await broken.page.locator('section#interplanetary p.error[role="alert"]').allTextContents();
  assert.ok(texts.some((t) => /apsis-solar\.js did not load/.test(t)), `the errors: ${texts.join(' | ')}`);
  // The chapter's other panels did not wait for it in vain: the porkchop's place holds the error.
  assert.equal(await broken.page.locator('canvas[data-plot="porkchop"]').count(), 0);
  assert.deepEqual(problems, []);
  assert.deepEqual(plain.problems, []);
  assert.deepEqual(pork.problems, []);
  await Promise.all([plain.close?.(), pork.close?.(), broken.close?.()]);
});
