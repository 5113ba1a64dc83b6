// The takeover of the first view the HTML holds (web/takeover.mjs) in a DOM (linkedom): equal
// trees are "same", a difference is named by its path (an attribute, a text, a missing node),
// the new nodes take the old ones' places, and what a reader typed into the old fields before
// the script ran goes into the new panel, which solves again.
import test from 'node:test';
import assert from 'node:assert/strict';
import { useDom } from './helpers.mjs';

await useDom();
const { takeOver, firstDifference } = await import('../../web/takeover.mjs');

const html = (s) => { const t = document.createElement('div'); t.innerHTML = s; return t.firstElementChild; };
const PANEL = '<main id="app"><section data-problem="orbit.shape"><input data-input="rp_km" value="7000"><input data-input="ra_km" value="10000"></section></main>';

test('where two trees first differ, as a path', () => {
  assert.equal(firstDifference(html(PANEL), html(PANEL)), null);
  assert.equal(firstDifference(html('<p id="a"><b>x</b></p>'), html('<p id="a"><b>y</b></p>')), '/p#a/b/#text: “x” vs “y”');
  assert.equal(firstDifference(html('<p><i class="u"></i></p>'), html('<p><i class="v"></i></p>')), '/p/i[class]: u vs v');
  assert.equal(firstDifference(html('<p><i></i></p>'), html('<p><i></i><i></i></p>')), '/p: 1 vs 2 children');
  assert.equal(firstDifference(html('<p><i></i></p>'), html('<p><b></b></p>')), '/p/i: I vs B');
});

test('the new view takes the old one’s place; <html data-takeover> says same, or what differs', () => {
  document.body.replaceChildren(html(PANEL));
  const live = document.getElementById('app');
  const mine = html(PANEL);
  takeOver(live, new Map(), [[live, mine]]);
  assert.equal(document.documentElement.dataset.takeover, 'same');
  assert.equal(document.body.firstChild, mine);
  const other = html(PANEL.replace('10000', '12000'));
  takeOver(mine, new Map(), [[mine, other]]);
  assert.match(document.documentElement.dataset.takeover, /^differs: app \(\/main#app\/section\/input\[value\]: 10000 vs 12000\)$/);
  assert.equal(document.body.firstChild, other);
});

test('what the reader typed before the takeover goes into the new panel, which solves again', () => {
  document.body.replaceChildren(html(PANEL));
  const live = document.getElementById('app');
  // linkedom keeps no default apart from the value: each field's is the HTML's, as a browser's.
  for (const i of live.querySelectorAll('input')) Object.defineProperty(i, 'defaultValue', { value: i.getAttribute('value') });
  live.querySelector('[data-input="ra_km"]').value = '12000';   // typed
  const set = [], solved = [];
  const fields = new Map([['rp_km', { set: (v) => set.push(['rp_km', v]) }], ['ra_km', { set: (v) => set.push(['ra_km', v]) }]]);
  const panels = new Map([['orbit.shape', { fields, solve: () => solved.push('orbit.shape') }]]);
  takeOver(live, panels, [[live, html(PANEL)]]);
  assert.deepEqual(set, [['ra_km', '12000']]);
  assert.deepEqual(solved, ['orbit.shape']);
});
