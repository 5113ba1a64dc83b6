// wasm/apsis.d.ts against what the module really returns: every field, dimension, kind, topic and
// flag that calc.problems(), calc.units() and calc.solve() use appears in the types, and every
// field the types require is there. The hand-written declarations cannot drift from the schema.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { root, loadCalc } from './helpers.mjs';

const dts = readFileSync(join(root, 'wasm/apsis.d.ts'), 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, '');

/** Fields of `export interface name { … }`: { field: { optional, type } } (top level only). */
function fields(name) {
  const start = dts.indexOf(`export interface ${name} {`);
  assert.ok(start >= 0, `apsis.d.ts declares ${name}`);
  let depth = 0, body = '';
  for (let k = dts.indexOf('{', start); k < dts.length; k++) {
    const ch = dts[k];
    if (ch === '{') { depth++; if (depth === 1) continue; }
    if (ch === '}' && --depth === 0) break;
    body += depth === 1 ? ch : ch === '\n' ? '\n' : '';
  }
  const out = {};
  for (const m of body.matchAll(/(\w+)(\?)?\s*:\s*([^;\n]+)/g)) out[m[1]] = { optional: !!m[2], type: m[3].trim() };
  return out;
}
/** The string literals of a union type text: "'a' | 'b'" → ['a', 'b']. */
const literals = (type) => [...type.matchAll(/'([^']*)'/g)].map((m) => m[1]);
const alias = (name) => literals(dts.match(new RegExp(`export type ${name} =([^;]+);`))?.[1] ?? '');

const calc = await loadCalc();
const problems = calc.problems();

function checkObject(obj, spec, where) {
  for (const key of Object.keys(obj)) assert.ok(key in spec, `${where}: field ${key} is not in apsis.d.ts`);
  for (const [key, f] of Object.entries(spec)) if (!f.optional) assert.ok(key in obj, `${where}: required field ${key} missing`);
}

test('every field of calc.problems() is declared, and every required one is present', () => {
  const P = fields('ProblemSpec'), I = fields('InputSpec'), O = fields('OutputSpec');
  for (const p of problems) {
    checkObject(p, P, p.id);
    for (const i of p.inputs) checkObject(i, I, `${p.id} input ${i.key}`);
    for (const o of p.outputs) checkObject(o, O, `${p.id} output ${o.key}`);
  }
});

test('every dimension, kind and topic the schema uses is one the types name', () => {
  const dims = alias('Dimension');
  assert.ok(dims.length > 0, 'apsis.d.ts has a Dimension union');
  assert.equal(fields('InputSpec').dimension.type, 'Dimension');
  assert.equal(fields('OutputSpec').dimension.type, 'Dimension');
  const kinds = literals(fields('InputSpec').kind.type), topics = literals(fields('ProblemSpec').topic.type);
  for (const p of problems) {
    assert.ok(topics.includes(p.topic), `${p.id}: topic ${p.topic} not in ProblemSpec.topic`);
    for (const x of [...p.inputs, ...p.outputs]) assert.ok(dims.includes(x.dimension), `${p.id}: ${x.key} dimension ${x.dimension} not in Dimension`);
    for (const i of p.inputs) assert.ok(kinds.includes(i.kind), `${p.id}: ${i.key} kind ${i.kind} not in InputSpec.kind`);
  }
  for (const d of Object.keys(calc.units())) assert.ok(dims.includes(d), `units() dimension ${d} not in Dimension`);
});

test('the flags and the types of the values match their declarations', () => {
  const I = fields('InputSpec');
  for (const p of problems) {
    for (const i of p.inputs) {
      for (const [k, v] of Object.entries(i)) {
        const t = I[k].type;
        const ok = t.includes(typeof v) || (Array.isArray(v) && t.endsWith('[]')) || (typeof v === 'string' && literals(t).includes(v)) || t === 'Dimension';
        assert.ok(ok, `${p.id} input ${i.key}.${k} = ${JSON.stringify(v)} is not ${t}`);
      }
    }
  }
});

test('solve() results and steps have the declared fields', () => {
  const S = fields('SolveOk'), St = fields('Step'), E = fields('SolveError'), C = fields('ConstantsUsed');
  for (const p of problems) {
    const r = calc.solve(p.id, p.example);
    assert.equal(r.ok, true, p.id);
    checkObject(r, S, `${p.id} result`);
    checkObject(r.constants, C, `${p.id} constants`);
    for (const s of r.steps) {
      checkObject(s, St, `${p.id} step ${s.title}`);
      if (!s.table) continue;
      checkObject(s.table, fields('StepTable'), `${p.id} step ${s.title} table`);
      assert.ok(s.table.rows.length > 0 && s.table.rows.every((row) => row.length === s.table.columns.length && row.every(Number.isFinite)), `${p.id} step ${s.title}: a row of ${s.table.columns.length} numbers per iterate`);
    }
    const bad = calc.solve(p.id, { ...p.example, [p.inputs[0].key]: NaN });
    assert.equal(bad.ok, false, `${p.id} with NaN`);
    checkObject(bad, E, `${p.id} error`);
  }
});
