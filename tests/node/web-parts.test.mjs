// The page's parts registry (web/parts.mjs) against the real catalogue: every registered part has
// the descriptor the shell walks (key, chapter, title, create, state keys), every problem has a
// chapter, no two parts claim a permalink key, and assertPart refuses an instance without the
// interface. The angle wrap (web/angle.mjs) the drawings share.
import test from 'node:test';
import assert from 'node:assert/strict';
import { PARTS, CHAPTERS, QUESTIONS, chaptersFor, assertPart, assertRegistry } from '../../web/parts.mjs';
import { wrapDegrees, polarDegrees } from '../../web/angle.mjs';
import { loadCalc } from './helpers.mjs';

const calc = await loadCalc();
const problems = calc.problems();
const ids = problems.map((p) => p.id);

test('the registry is one the shell can walk, over the catalogue’s problems', () => {
  const chapters = chaptersFor(problems);
  assert.equal(assertRegistry(PARTS, ids, chapters), true);
  // Every problem sits in a chapter, and every chapter of CHAPTERS with content is listed once.
  for (const p of problems) assert.ok(chapters.some((c) => c.id === p.topic), `${p.id}: no chapter for ${p.topic}`);
  assert.equal(new Set(chapters.map((c) => c.id)).size, chapters.length);
  for (const c of CHAPTERS) assert.ok(chapters.some((x) => x.id === c.id), c.id);
  for (const q of Object.keys(QUESTIONS)) assert.ok(ids.includes(q), `question label for unknown problem ${q}`);
  // Every embed key of today's README is a registered part or one its instance lists.
  for (const k of ['plot:orbit', 'plot:solar', 'plot:inclination', 'plot:transfer', 'table:sites', 'table:scenarios', 'table:orbits', 'table:transfers'])
    assert.ok(PARTS.some((p) => p.key === k), k);
});

test('the registry refuses what the shell could not walk', () => {
  const chapters = chaptersFor(problems);
  const ok = PARTS[0];
  assert.throws(() => assertRegistry([ok, { ...ok }], ids, chapters), /used twice/);
  assert.throws(() => assertRegistry([{ ...ok, key: 'orbit.shape' }], ids, chapters), /used twice/);
  assert.throws(() => assertRegistry([{ ...ok, chapter: 'nowhere' }], ids, chapters), /unknown chapter/);
  assert.throws(() => assertRegistry([{ ...ok, create: null }], ids, chapters), /create/);
  assert.throws(() => assertRegistry([{ ...ok, stateKeys: ['obody'] }], ids, chapters), /stateKeys/);
  assert.throws(() => assertRegistry([{ ...ok, at: 'middle' }], ids, chapters), /at must be/);
  assert.throws(() => assertRegistry([{ ...ok, solar: 'yes' }], ids, chapters), /solar must be/);
  // The parts that need the solar-system module say so (web/chapters.mjs loads it first).
  assert.deepEqual(PARTS.filter((p) => p.solar).map((p) => p.key), ['plot:solar', 'plot:porkchop', 'plot:hyperbola', 'tool:assign']);
  assert.throws(() => assertRegistry([{ ...ok, key: 'Plot Orbit' }], ids, chapters), /key/);
});

test('no two parts claim one permalink key, and none claims a panel’s or the page’s', () => {
  const samples = ['obody', 'oview', 'orbn', 'orb1', 'orb20', 'sites', 'site3', 'filter', 'sort', 'scn', 'sc2', 'tri', 'isite', 'iinc', 'trn', 'tr1', 'tr20'];
  for (const k of samples) {
    const owners = PARTS.filter((p) => p.stateKeys?.(k)).map((p) => p.key);
    assert.equal(owners.length, 1, `${k}: ${owners}`);
  }
  for (const k of ['orb21', 'site0', 'tr21', 'c', 'exercise', 'embed', 'orbit.shape:rp_km', 'orbit.shape:o.e'])
    assert.deepEqual(PARTS.filter((p) => p.stateKeys?.(k)).map((p) => p.key), [], k);
});

test('assertPart: an element, and each member it has of its kind', () => {
  const el = { nodeType: 1 };
  assert.equal(assertPart('x', { el }).el, el);
  assert.ok(assertPart('x', { el, update() {}, stateEntries: () => [], applyState() {}, print() {}, embeds: new Map([['x', el]]) }));
  assert.throws(() => assertPart('x', null), /no instance/);
  assert.throws(() => assertPart('x', {}), /no element/);
  assert.throws(() => assertPart('x', { el, update: 1 }), /update is not a function/);
  assert.throws(() => assertPart('x', { el, stateEntries: [] }), /stateEntries/);
  assert.throws(() => assertPart('x', { el, embeds: {} }), /embeds is not a Map/);
});

test('wrapDegrees and polarDegrees', () => {
  assert.equal(wrapDegrees(-90), 270);
  assert.equal(wrapDegrees(720.5), 0.5);
  assert.equal(wrapDegrees(360), 0);
  assert.equal(wrapDegrees(270, -180), -90);
  assert.equal(wrapDegrees(-180, -180), -180);
  assert.equal(wrapDegrees(180, -180), -180);
  assert.equal(wrapDegrees(-541, -180), 179);
  assert.equal(polarDegrees(0, -1), 270);
  assert.equal(polarDegrees(-1, 0), 180);
  assert.ok(Math.abs(polarDegrees(1, 1) - 45) < 1e-12);
});
