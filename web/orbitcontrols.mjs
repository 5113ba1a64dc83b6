// The orbit drawing's controls (web/orbitplot.mjs): the central body, the toolbar, the list of
// orbits (each with its ν and a Remove button) and the forms that add an orbit by its radii or
// from the catalogue. Tested in Node (tests/node/web-orbitcontrols.test.mjs).
import { h, replaceKids, selectOf, newId } from './dom.mjs';
import { formatNumber, readNumber } from '../wasm/format.mjs';

/** The add form's fields as an orbit around `body`: the radii in the unit `unit` (an id of
 *  `choices`, [{ id, factor (km per unit) }]) converted to km, ν in degrees, the name trimmed to
 *  40 characters. { orbit } or { error } naming the field. */
export function readOrbitForm({ name, rp, ra, nu, unit }, choices, body) {
  const vals = [[rp, 'Periapsis radius'], [ra, 'Apoapsis radius'], [nu, 'True anomaly']].map(([v, field]) => readNumber(v, field));
  const bad = vals.find((v) => v.error);
  if (bad) return { error: bad.error };
  const factor = choices.find((c) => c.id === unit)?.factor ?? 1;
  return { orbit: { name: name.trim().slice(0, 40) || 'Orbit', body, def: { rp_km: vals[0].value * factor, ra_km: vals[1].value * factor }, nu_deg: vals[2].value } };
}

/** An orbit's solution in words, in the body's length unit (app.lengthUnit). */
export function orbitSummary(app, orbit, res) {
  if (!res.ok) return h('span', { class: 'error', text: res.error.message });
  const u = app.lengthUnit(orbit.body);
  const o = res.outputs;
  const L = (v) => `${formatNumber(v / u.factor, { sig: 6 })} ${u.label}`;
  return h('span', { class: 'muted', text: `e = ${formatNumber(o.e, { digits: 4 })}, r_p = ${L(o.rp_km)}` + (Number.isFinite(o.ra_km) && o.ra_km > 0 ? `, r_a = ${L(o.ra_km)}` : '') + (Number.isFinite(o.r_km) ? `, r(ν) = ${L(o.r_km)}` : '') });
}

/** app: as createOrbitPlot's. on: { body() (the current one), pick(b) (the reader chose body b),
 *  add(orbit) (a solved orbit to add), remove(orbit), nu(orbit) (its ν changed, orbit.nu_deg
 *  set) }; toolbar: the drawing's toolbar element. Returns { el, setBody(b), item(orbit, res,
 *  color), items(list) }. */
export function createOrbitControls(app, on, toolbar) {
  const bodyName = newId('body');
  const bodyRadios = ['earth', 'sun'].map((b) => {
    const input = h('input', { type: 'radio', name: bodyName, value: b, checked: b === on.body(), onchange: () => on.pick(b) });
    return h('label', { class: 'radio' }, input, b === 'earth' ? ' Earth' : ' Sun');
  });
  const list = h('ul', { class: 'orbit-list' });
  const addError = h('p', { class: 'error', role: 'alert', hidden: true });
  const nameIn = h('input', { type: 'text', 'aria-label': 'Orbit name', placeholder: 'name', maxlength: 40, value: 'My orbit' });
  const rpIn = h('input', { type: 'text', inputmode: 'decimal', 'aria-label': 'Periapsis radius', placeholder: 'r_p', value: '6778' });
  const raIn = h('input', { type: 'text', inputmode: 'decimal', 'aria-label': 'Apoapsis radius', placeholder: 'r_a', value: '42164' });
  const nuIn = h('input', { type: 'text', 'aria-label': 'True anomaly, degrees', placeholder: 'ν°', value: '0' });
  const unitSel = selectOf(app.lengthChoices().map((c) => [c.id, c.label]), 'km', { 'aria-label': 'Unit of the radii' });
  const addForm = h('form', { class: 'add-orbit noprint', 'aria-label': 'Add an orbit', onsubmit: (e) => { e.preventDefault(); addOrbit(); } },
    h('span', { text: 'Add an orbit: ' }), nameIn, ' r_p ', rpIn, ' r_a ', raIn, unitSel, ' ν ', nuIn, '° ',
    h('button', { type: 'submit', class: 'small', text: 'Add' }), addError);
  const showAddError = (msg) => {
    addError.textContent = msg;
    addError.hidden = false;
  };
  function addOrbit() {
    const { orbit, error } = readOrbitForm({ name: nameIn.value, rp: rpIn.value, ra: raIn.value, nu: nuIn.value, unit: unitSel.value }, app.lengthChoices(), on.body());
    if (error) return showAddError(error);
    const r = app.solveOrbit(orbit);
    if (!r.ok) return showAddError(r.error.message);
    addError.hidden = true;
    on.add(orbit);
  }
  // The catalogue's orbits around the current body (ISS, GTO, GEO, Molniya; Earth, Halley).
  const catalogueSel = h('select', { 'aria-label': 'Catalogue orbit' });
  const catalogueForm = h('form', { class: 'add-orbit noprint', 'aria-label': 'Add a catalogue orbit', onsubmit: (e) => {
    e.preventDefault();
    const o = app.catalogueOrbits(on.body()).find((x) => x.name === catalogueSel.value);
    if (o) on.add(o);
  } }, h('span', { text: 'Add from the catalogue: ' }), catalogueSel, h('button', { type: 'submit', class: 'small', text: 'Add' }));
  function fillCatalogue() {
    const names = app.catalogueOrbits(on.body()).map((o) => o.name);
    catalogueSel.replaceChildren(...names.map((n) => h('option', { value: n, text: n })));
    catalogueForm.hidden = names.length === 0;
  }
  const el = h('div', { class: 'plot-controls' },
    h('fieldset', { class: 'bodies' }, h('legend', { text: 'Central body' }), bodyRadios),
    toolbar, list, addForm, catalogueForm);
  fillCatalogue();

  return {
    el,
    /** The radios and the catalogue follow the current body. */
    setBody(b) {
      for (const r of bodyRadios) r.firstChild.checked = r.firstChild.value === b;
      fillCatalogue();
    },
    /** The list's entry of one orbit: its swatch, name, solution, ν field and Remove button. */
    item(orbit, res, color) {
      const nu = h('input', { type: 'text', class: 'short', value: String(orbit.nu_deg ?? 0), 'aria-label': `True anomaly of ${orbit.name}, degrees` });
      const err = h('span', { class: 'error', role: 'alert' });
      nu.addEventListener('input', () => {
        const p = readNumber(nu.value, 'ν');
        if (p.error) { err.textContent = p.error; return; }
        const r = app.solveOrbit({ ...orbit, nu_deg: p.value });
        if (!r.ok) { err.textContent = r.error.message; return; }
        err.textContent = '';
        orbit.nu_deg = p.value;
        on.nu(orbit);
      });
      const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
      swatch.style.background = color;
      return h('li', null, swatch, h('strong', { text: orbit.name }), ' ', orbitSummary(app, orbit, res), ' ν ', nu, '° ',
        h('button', { type: 'button', class: 'small noprint', text: 'Remove', 'aria-label': `Remove ${orbit.name}`, onclick: () => on.remove(orbit) }), err);
    },
    items(items) {
      replaceKids(list, items.length ? items : h('li', { class: 'muted', text: 'No orbits around this body yet: add one below.' }));
    },
  };
}
