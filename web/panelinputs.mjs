// A panel's inputs taken together (web/form.mjs; each field is form.mjs' createField): reading
// them all for the core, and the pairs that give one value two ways (a radius or an altitude),
// where typing into one clears the other. Tested in Node (tests/node/web-panelinputs.test.mjs).
import { h } from './dom.mjs';
import { mid } from './words.mjs';
import { inputPairsOf } from './pairs.mjs';

/** Every field's value for the core, in its unit: { inputs } (the fields not given left out),
 *  or { error: { input, message } } for the first field that cannot be read. */
export function readInputs(fields) {
  const inputs = {};
  for (const [key, f] of fields) {
    const r = f.read();
    if (r.error) return { error: { input: key, message: r.error } };
    if (r.value !== undefined) inputs[key] = r.value;
  }
  return { inputs };
}

/** Inputs that are two ways of giving one value (a group of two in the schema, such as r1_km
 *  and alt1_km): key → the other key. */
function pairsOf(spec) {
  const out = new Map();
  for (const [a, b] of inputPairsOf(spec)) { out.set(a.key, b.key); out.set(b.key, a.key); }
  return out;
}

/** The pairs of spec's inputs among `fields`: { note (the line that says what was cleared),
 *  typed(key) (after an input: clears key's partner, or brings back what was cleared when key is
 *  emptied again, so nothing is lost by a slip), hide() }. */
export function inputPairs(spec, fields) {
  const pairs = pairsOf(spec);
  const note = h('p', { class: 'pair-note', role: 'status', hidden: true });
  const cleared = new Map();
  function clearPartner(key) {
    const otherKey = pairs.get(key);
    const other = fields.get(otherKey);
    const mine = fields.get(key);
    if (!other || !mine) return;
    if (mine.text().trim() === '') {
      if (cleared.has(otherKey) && other.text().trim() === '') other.set(cleared.get(otherKey));
      cleared.delete(otherKey);
      note.hidden = true;
      return;
    }
    if (other.text().trim() === '') return;
    cleared.set(otherKey, other.text());
    other.set('');
    note.textContent = `${other.spec.label || other.spec.key} was cleared: it and ${mid(mine.spec.label || mine.spec.key)} give the same thing, so the one you typed counts.`;
    note.hidden = false;
  }
  return {
    note,
    typed(key) {
      if (pairs.has(key)) clearPartner(key);
      else note.hidden = true;
    },
    hide() { note.hidden = true; },
  };
}
