// Each chapter after the first is its own file in dist/index.html (issue 22, item 2): apsis.js
// holds the opening chapter's code, and apsis-launch.js, apsis-transfers.js,
// apsis-interplanetary.js and apsis-assignments.js (web/chunkload.mjs, scripts/bundle-web.mjs
// chunkedSite) are loaded when one of their parts is built; once the opening chapter is built
// and the page is idle, the rest follow, so that Ctrl+P can print every chapter. The single file
// keeps all inline and needs no other file.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startBrowser, openPage, ready, open, openAll, dist, lonelySingleFile } from './helpers.mjs';
import { pathToFileURL } from 'node:url';
import { chunkMap } from '../../scripts/bundle-web.mjs';

const env = await startBrowser();
test.after(() => env.close());
const NAMES = Object.keys(await chunkMap());

/** ms after navigation start that each chapter file was requested (absent: not requested), and the apsis:ready mark. */
const requested = (page) => page.evaluate(() => ({
  ready: performance.getEntriesByName('apsis:ready')[0]?.startTime,
  files: Object.fromEntries(performance.getEntriesByType('resource').map((r) => [r.name.split('/').pop(), r.startTime]).filter(([f]) => /^apsis-[a-z]+\.js$/.test(f) && f !== 'apsis-head.js' && f !== 'apsis-wasm.js')),
}));

test('the chapters after the first are files of their own, none of them fetched before the opening chapter is built', async () => {
  assert.deepEqual(NAMES, ['launch', 'transfers', 'interplanetary', 'assignments']);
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
  for (const [f, t] of Object.entries(r.files)) assert.ok(t > r.ready, `${f} requested at ${t.toFixed(0)} ms, before apsis:ready at ${r.ready.toFixed(0)} ms`);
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
