// web/words.mjs: the core's rule lines and messages as the page says them, over the whole
// catalogue the build wrote (dist/apsis-schema.json, the core's calc.problems()).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { inWords } from '../../web/words.mjs';

const { problems } = JSON.parse(readFileSync(new URL('../../dist/apsis-schema.json', import.meta.url), 'utf8'));
const spec = (id) => problems.find((p) => p.id === id);

test('one quantity in two units reads once: a1_au|a1_km is "semi-major axis a_1"', () => {
  const moid = inWords(spec('orbit.moid').rule, spec('orbit.moid'), true);
  assert.match(moid, /or semi-major axis a_1, eccentricity e_1,/);
  assert.doesNotMatch(moid, /a_1 or semi-major/);
  assert.match(inWords(spec('transfer.hohmann').rule, spec('transfer.hohmann'), true), /initial orbit radius r_1 or initial orbit altitude h_1/);
});

test('no rule line of the catalogue says a thing twice or keeps a key', () => {
  for (const p of problems) {
    if (!p.rule) continue;
    const s = inWords(p.rule, p, true);
    assert.doesNotMatch(s, /\b([\w ₀-₉]+?) or \1\b(?! by)/u, `${p.id}: ${s}`);
    for (const i of p.inputs) if (i.key.includes('_')) assert.ok(!new RegExp(`\\b${i.key}\\b`).test(s), `${p.id} says ${i.key}: ${s}`);
  }
});

test('a message names inputs by label: "(key)" dropped, a bare key said as its label', () => {
  const s = spec('orbit.shape');
  assert.equal(inWords('needs exactly two of rp_km, ra_km', s), 'Needs exactly two of periapsis radius r_p, apoapsis radius r_a');
  assert.equal(inWords('Periapsis radius r_p (rp_km) must be positive', s), 'Periapsis radius r_p must be positive');
});
