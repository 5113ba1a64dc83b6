// The search of the contents (web/nav.mjs search) over the real catalogue, entries made as the
// shell makes them (web/app.mjs: title, id, question label, summary, rule, keywords, labels).
import test from 'node:test';
import assert from 'node:assert/strict';
import { search, searchText } from '../../web/nav.mjs';
import { QUESTIONS, KEYWORDS } from '../../web/parts.mjs';
import { loadCalc, useDom } from './helpers.mjs';

const problems = (await loadCalc()).problems();
const entries = problems.map((p) => ({ key: p.id, chapter: p.topic, title: p.title, question: QUESTIONS[p.id],
  words: [p.summary, p.rule, KEYWORDS[p.id], ...p.inputs.map((i) => i.label), ...p.outputs.map((o) => o.label)] }));

test('each problem is found first by its id, and by its question label', () => {
  for (const e of entries) {
    assert.equal(search(entries, e.key)[0]?.key, e.key, e.key);
    assert.equal(search(entries, e.key.toUpperCase())[0]?.key, e.key, `${e.key}, in capitals`);
    if (e.question) assert.equal(search(entries, e.question)[0]?.key, e.key, e.question);
    assert.ok(search(entries, e.title, 30).some((x) => x.key === e.key), e.title);
  }
});

test('words the issue names find their problems; every word must match; nothing for nothing', () => {
  for (const [q, id] of [['escape', 'orbit.shape'], ['Hohmann', 'transfer.hohmann'], ['sidereal', 'time.gmst'], ['kepler', 'orbit.kepler'], ['Tsiolkovsky', 'rocket.equation']])
    assert.ok(search(entries, q).some((x) => x.key === id), `${q}: ${search(entries, q).map((x) => x.key)}`);
  const both = search(entries, 'transfer bi-elliptic');
  assert.deepEqual(both.map((x) => x.key), ['transfer.bielliptic']);
  assert.deepEqual(search(entries, '   '), []);
  assert.deepEqual(search(entries, 'zzzz-no-such'), []);
  assert.ok(search(entries, 'orbit', 3).length === 3, 'at most max');
  assert.match(searchText(entries[0]), /orbit\.shape/);
});

test('a blur closes the list a moment later, unless the box is back in focus by then', async () => {
  const w = await useDom();
  // The "/" shortcut listens on the window.
  globalThis.addEventListener ??= w.addEventListener.bind(w);
  const { renderContents, bindContents } = await import('../../web/nav.mjs');
  const chapters = [...new Set(entries.map((e) => e.chapter))].map((id) => ({ id, title: id }));
  const nav = renderContents(chapters, entries);
  document.body.append(nav);
  bindContents(nav, entries, () => {});
  const box = nav.querySelector('#search'), list = nav.querySelector('#search-list');
  const type = (text) => { box.value = text; box.dispatchEvent(new Event('input')); };
  const wait = (ms) => new Promise((r) => setTimeout(r, ms));
  type('orbit');
  assert.equal(list.hidden, false);
  // Away and back within the moment (a reader who clicks a panel and returns, or the keyboard):
  // the old blur's close does not fire on the new search.
  box.dispatchEvent(new Event('blur'));
  box.dispatchEvent(new Event('focus'));
  type('orbit');
  await wait(250);
  assert.equal(list.hidden, false, 'a blur before the new focus closed the list');
  box.dispatchEvent(new Event('blur'));
  await wait(250);
  assert.equal(list.hidden, true, 'leaving the box closes the list');
  nav.remove();
});
