// The page's permalink (web/pagestate.mjs) over the real registry (web/parts.mjs) and catalogue:
// a link is read to the keys the page knows, the entries the page writes round-trip through the
// hash (state.mjs) to the same Map, a part not built yet keeps the link's entries, and the writer
// puts them in the location with history.replaceState, 120 ms after the last change.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readState, pageEntries, hashWriter, PAGE_KEYS } from '../../web/pagestate.mjs';
import { serializeHash } from '../../web/state.mjs';
import { PARTS } from '../../web/parts.mjs';
import { loadCalc } from './helpers.mjs';

const calc = await loadCalc();
const problems = calc.problems();

test('a link is read to the page’s keys, each problem’s inputs and output units, and the parts’ keys', () => {
  const m = readState('#c=precise&orbit.shape:rp_km=7000~m&orbit.shape:o.a_km=AU&obody=sun&orb1=x&nosuch=1&orbit.shape:nosuch=2&at=plot:orbit', problems, PARTS);
  assert.deepEqual([...m], [['c', 'precise'], ['orbit.shape:rp_km', '7000~m'], ['orbit.shape:o.a_km', 'AU'], ['obody', 'sun'], ['orb1', 'x'], ['at', 'plot:orbit']]);
  assert.deepEqual([...PAGE_KEYS].sort(), ['at', 'c', 'embed', 'exercise', 'student']);
});

test('the entries: the page’s own, a built part’s, and what the link said for a part not built yet, in page order', () => {
  const descriptors = new Map([
    ['orbit.shape', { key: 'orbit.shape', panel: true }],
    ['plot:orbit', PARTS.find((p) => p.key === 'plot:orbit')],
    ['orbit.kepler', { key: 'orbit.kepler', panel: true }],
  ]);
  const state = readState('#orbit.shape:rp_km=1&obody=sun&oview=1~2~3&orbit.kepler:M_deg=30&orbit.kepler:o.E_deg=rad', problems, PARTS);
  const built = new Map([['orbit.shape', { stateEntries: () => [['orbit.shape:rp_km', '7100']] }]]);
  const out = pageEntries({ embed: null, exercise: true, preset: 'precise', at: 'orbit.kepler' }, descriptors, built, state);
  assert.deepEqual(out, [['exercise', '1'], ['c', 'precise'], ['at', 'orbit.kepler'], ['orbit.shape:rp_km', '7100'],
    ['obody', 'sun'], ['oview', '1~2~3'], ['orbit.kepler:M_deg', '30'], ['orbit.kepler:o.E_deg', 'rad']]);
  // The hash written reads back as the same entries.
  assert.deepEqual([...readState(`#${serializeHash(out)}`, problems, PARTS)], out);
  assert.deepEqual(pageEntries({ embed: 'plot:orbit', exercise: false, preset: false, at: null }, new Map(), new Map(), state), [['embed', 'plot:orbit']]);
});

test('the writer puts the entries in the hash 120 ms after the last change, and not when they are already there', async () => {
  const calls = [];
  globalThis.location = { hash: '#c=precise', pathname: '/apsis.html', search: '' };
  globalThis.history = { replaceState: (s, t, url) => { calls.push(url); globalThis.location.hash = url.startsWith('#') ? url : ''; } };
  let entries = [['c', 'precise']];
  const w = hashWriter(() => entries);
  assert.equal(w.written(), 'c=precise', 'the link it opened with');
  w.write();
  assert.deepEqual(calls, [], 'the same hash: not written again');
  entries = [['c', 'precise'], ['orbit.shape:rp_km', '7000 km']];
  w.schedule();
  w.schedule();
  assert.deepEqual(calls, []);
  await new Promise((r) => setTimeout(r, 150));
  assert.deepEqual(calls, ['#c=precise&orbit.shape:rp_km=7000%20km'], 'once, after the last change');
  assert.equal(w.written(), 'c=precise&orbit.shape:rp_km=7000%20km');
  entries = [];
  w.write();
  assert.deepEqual(calls.at(-1), '/apsis.html', 'no entries: no hash');
  delete globalThis.location;
  delete globalThis.history;
});
