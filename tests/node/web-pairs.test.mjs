// web/pairs.mjs against the catalogue the build wrote (dist/apsis-schema.json, the core's own
// calc.problems() and calc.units()): which two-key quantities the page shows as one field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { mergedPairs } from '../../web/pairs.mjs';

const schema = JSON.parse(readFileSync(new URL('../../dist/apsis-schema.json', import.meta.url), 'utf8'));
const spec = (id) => schema.problems.find((p) => p.id === id);

test('orbit.moid shows a_1 and a_2 once each: the km field, whose length menu has AU', () => {
  const m = mergedPairs(spec('orbit.moid'), schema.units);
  assert.deepEqual(Object.fromEntries(m), { a1_au: { into: 'a1_km', unit: 'AU' }, a2_au: { into: 'a2_km', unit: 'AU' } });
  assert.ok(schema.units.length.some((u) => u.id === 'AU' && u.factor === 149597870.7));
});

test('orbit.ephemeris merges a_au into a_km; pairs of two quantities (r1_km|alt1_km) stay two fields', () => {
  assert.deepEqual(Object.fromEntries(mergedPairs(spec('orbit.ephemeris'), schema.units)), { a_au: { into: 'a_km', unit: 'AU' } });
  for (const id of ['transfer.hohmann', 'orbit.shape', 'orbit.kepler', 'rocket.equation', 'transfer.porkchop', 'time.gmst'])
    assert.equal(mergedPairs(spec(id), schema.units).size, 0, id);
});

test('every merge in the catalogue maps a unit-less key into a key with a menu holding its unit', () => {
  for (const p of schema.problems) {
    for (const [hidden, { into, unit }] of mergedPairs(p, schema.units)) {
      const a = p.inputs.find((i) => i.key === hidden), b = p.inputs.find((i) => i.key === into);
      assert.equal(a.label, b.label, `${p.id} ${hidden}`);
      assert.ok(schema.units[b.dimension].some((u) => u.id === unit && u.id.toLowerCase() === a.unit.toLowerCase()), `${p.id} ${hidden}`);
    }
  }
});
