// One panel per catalogue problem, built from calc.problems(): inputs with unit choices, an
// output table with copy buttons, the core's warnings and the worked solution. Every number
// shown comes from calc.solve; the page only converts units with calc.units() factors.
import { h, replaceKids, selectOf, lazySelectOf, newId, copyText, flash } from './dom.mjs';
import { formatNumber, fullPrecision, parseNumber, prettyUnit, shorten } from '../wasm/format.mjs';
import { grade, verdictText } from '../wasm/grade.mjs';
import { inWords } from './words.mjs';
import { readInputs, inputPairs } from './panelinputs.mjs';
import { shownValues, yearText, describeConstants } from './panelresults.mjs';
import { copyBar } from './copybar.mjs';
import { createWork } from './panelwork.mjs';
import { mergedPairs } from './pairs.mjs';
import { putNumber } from './digits.mjs';

/** Inputs every problem takes, shown folded under "Constants and overrides". */
export const COMMON_INPUTS = new Set(['constants', 'body', 'mu_km3s2', 'radius_km', 'site_radius_km', 'omega_rads']);
const MAX_TEXT = 100;

/** Unit choices for a dimension, or null when there is nothing to choose. */
export function unitChoices(units, dimension) {
  const list = units[dimension];
  return Array.isArray(list) && list.length > 1 ? list : null;
}

/** Factor from unit `id` to the unit a catalogue key is in (v_ms is in m/s, the speed
 *  dimension's factors are to km/s): value in id × result = value in the key's unit. */
function factorTo(choices, id, keyUnit) {
  const f = (u) => choices.find((c) => c.id === u)?.factor ?? 1;
  return f(id) / f(keyUnit);
}

function coreUnitId(choices, unit) {
  return (choices.find((c) => c.id === unit) ?? choices.find((c) => c.factor === 1) ?? choices[0]).id;
}

function initialText(spec, example) {
  const v = example?.[spec.key];
  return v === undefined ? '' : String(v);
}

/** Creates the panel for `spec`. ctx: { calc, units, onChange(), onUnit(dimension, unit, id), addOrbit?, onSolved?(id, result, inputs),
 *  choiceLabel?(key, choice) }. */
export function createPanel(ctx, spec) {
  const id = spec.id;
  const fields = new Map();
  const errorEl = h('p', { class: 'error', 'data-error': '', role: 'alert', hidden: true });
  const main = h('div', { class: 'fields' });
  const advanced = h('div', { class: 'fields' });
  const advancedBox = h('details', { class: 'advanced' }, h('summary', { text: 'Constants and overrides' }), advanced);

  const merged = mergedPairs(spec, ctx.units);
  for (const ins of spec.inputs) {
    if (merged.has(ins.key)) continue;
    // A field that also takes a merged key's unit says what the quantity is (that key's help).
    const alias = [...merged].find(([, m]) => m.into === ins.key);
    const shownSpec = alias ? { ...ins, help: spec.inputs.find((i) => i.key === alias[0]).help } : ins;
    const field = createField(ctx, id, shownSpec, spec.example, (help) => inWords(help, spec, false, false));
    fields.set(ins.key, field);
    (COMMON_INPUTS.has(ins.key) ? advanced : main).appendChild(field.row);
    if (COMMON_INPUTS.has(ins.key) && ins.key !== 'constants' && ins.key !== 'body' && field.text() !== '') advancedBox.open = true;
  }
  for (const [key, { into, unit }] of merged) {
    const shown = fields.get(into);
    const example = spec.example?.[key];
    if (example !== undefined && shown.text() === '') { shown.set(String(example), unit); shown.initialState = shown.state(); }
    fields.set(key, aliasField(shown, unit, spec.inputs.find((i) => i.key === key)));
  }

  // The page's constants preset (ctx.preset()) is every panel's: it takes it when built and when
  // the page's changes (setPreset); the panel's own menu overrides it, and the panel says so.
  const constantsField = fields.get('constants');
  if (constantsField && ctx.preset) { constantsField.set(ctx.preset(), null); constantsField.initialState = constantsField.state(); }
  const presetOf = (key, f) => (key === 'constants' && ctx.preset ? ctx.preset() : f.initialState);

  const outputRows = new Map();
  const tbody = h('tbody', { role: 'rowgroup' });
  // The copy bar (web/copybar.mjs): the rows on screen, once the inputs have no error.
  const copy = copyBar(spec.title, () => [...outputRows.values()].filter((r) => !r.tr.hidden).map((r) => r.exportRow()), () => lastOk && !lastError);
  for (const out of spec.outputs) {
    const row = createOutputRow(ctx, out, () => render(), copy.full);
    outputRows.set(out.key, row);
    tbody.appendChild(row.tr);
  }
  const titleId = newId('title', id);
  const warnings = h('ul', { class: 'warnings', 'aria-live': 'polite' });
  const used = h('p', { class: 'used' });
  // The worked solution (web/panelwork.mjs).
  const work = createWork(ctx.calc, spec, outputRows, () => lastOk);
  const yearNote = h('p', { class: 'year-note', hidden: true });
  const staleNote = h('span', { class: 'stale-note', hidden: true, text: ' — out of date until the inputs are fixed' });
  // Explicit table roles: a phone lays the rows out as grids (web/style.css), and a browser may
  // then drop a table's implicit semantics (Safari does).
  const head = (text, cls, kid) => h('th', { scope: 'col', role: 'columnheader', class: cls, text }, kid);
  const results = h('div', { class: 'results' },
    h('table', { class: 'outputs', role: 'table' }, h('caption', null, 'Results', staleNote),
      h('thead', { role: 'rowgroup' }, h('tr', { role: 'row' }, head('Quantity'), head('Value', 'num'), head('Unit'),
        head(undefined, 'noprint', h('span', { class: 'offscreen', text: 'Copy' })), head('Your answer', 'ex-only'))),
      tbody),
    h('p', { class: 'ex-only ex-note', text: `Exercise: the results are hidden. Type your answer beside a quantity, in the unit shown: it is right within ${(ctx.tolerance ?? 0.005) * 100}% of the computed value. “Show the work” reveals the solution.` }),
    h('p', { class: 'ex-only' }, h('button', { type: 'button', class: 'small', 'data-check': '', text: 'Check my answers', onclick: () => { for (const row of outputRows.values()) row.check(true); } })),
    copy.el, yearNote, warnings, used, work.el);

  const plotButton = ctx.addOrbit && spec.outputs.some((o) => o.key === 'p_km') && spec.outputs.some((o) => o.key === 'e')
    ? h('button', { type: 'button', class: 'small noprint', text: 'Draw this orbit', onclick: () => lastOk && ctx.addOrbit(spec, lastOk, collect().inputs ?? {}) })
    : null;

  // data-question: the question a gradable container holds (here the problem; an assignment's
  // question id in web/assignview.mjs), for tests and LMS wrappers.
  const el = h('section', { class: 'panel', 'data-problem': id, 'data-question': id, id: 'p-' + id, 'aria-labelledby': titleId },
    h('h3', { id: titleId }, spec.title, ' ', h('code', { class: 'pid', text: id })),
    spec.summary ? h('p', { class: 'summary', text: spec.summary }) : null,
    spec.rule ? h('p', { class: 'rule', text: inWords(spec.rule, spec, true) }) : null,
    h('div', { class: 'panel-body' },
      h('form', { class: 'inputs', novalidate: true, 'aria-label': `${spec.title} inputs`, onsubmit: (e) => e.preventDefault() },
        main, advancedBox, errorEl, plotButton,
        h('div', { class: 'panel-tools noprint' },
          h('button', { type: 'button', class: 'small', 'data-reset': '', text: 'Reset to the example', onclick: () => { api.reset(); ctx.onChange?.(); } }),
          h('button', { type: 'button', class: 'small', 'data-clear': '', text: 'Clear', onclick: () => { api.clear(); ctx.onChange?.(); } }))),
      results));

  let lastOk = null;
  let lastError = null;
  let lastReport = null;   // [result, inputs] of the last solve, as onSolved was told

  const collect = () => readInputs(fields);

  function showError(error) {
    lastError = error;
    for (const f of fields.values()) f.setInvalid(false, null);
    if (!error) {
      errorEl.hidden = true;
      errorEl.textContent = '';
      results.classList.remove('stale');
      for (const row of outputRows.values()) row.setStale(false);
      staleNote.hidden = true;
      return;
    }
    const f = fields.get(error.input);
    errorEl.textContent = inWords(error.message || 'These inputs cannot be solved.', spec);
    errorEl.hidden = false;
    results.classList.toggle('stale', true);
    for (const row of outputRows.values()) row.setStale(true);
    staleNote.hidden = false;
    if (f) {
      f.row.after(errorEl);
      f.setInvalid(true, errorEl.id || (errorEl.id = newId('err', id)));
      if (advanced.contains(f.row)) advancedBox.open = true;
    } else {
      main.parentNode.insertBefore(errorEl, advancedBox.nextSibling);
    }
  }

  /** Solves with the current inputs and shows the result (or the error, keeping the last result). */
  function solve() {
    const c = collect();
    let result;
    if (c.error) result = { ok: false, error: c.error };
    else {
      try {
        result = ctx.calc.solve(id, c.inputs);
      } catch (e) {
        result = { ok: false, error: { input: null, message: `The calculator failed: ${shorten(e?.message ?? e, 80)}` } };
      }
    }
    if (result.ok) {
      lastOk = result;
      showError(null);
      render();
    } else {
      showError(result.error);
    }
    lastReport = [result, c.inputs];
    ctx.onSolved?.(id, result, c.inputs);
    return result;
  }

  function render() {
    if (!lastOk) return;
    for (const [key, v] of shownValues(spec.outputs, lastOk.outputs)) outputRows.get(key).show(v);
    // Which year a value in years means: the Julian year of the units list (365.25 d).
    const yr = ctx.units.time?.find((u) => u.id === 'yr');
    const inYears = yr && [...outputRows.values()].some((r) => !r.tr.hidden && r.unitSelect?.value === 'yr');
    yearNote.hidden = !inYears;
    if (inYears) yearNote.textContent = yearText(yr);
    replaceKids(warnings, (lastOk.warnings ?? []).map((w) => h('li', { text: w })));
    used.textContent = describeConstants(lastOk.constants, ctx.preset?.(), ctx.presetLabel);
    work.render();
  }

  // Typing into one of a pair (radius or altitude of a point) clears the other, and says so
  // (web/panelinputs.mjs).
  const pairs = inputPairs(spec, fields);
  main.after(pairs.note);
  function onInput(target) {
    const key = target?.dataset?.input;
    if (key) pairs.typed(key);
    solve();
    ctx.onChange?.();
  }
  el.addEventListener('input', (e) => { if (e.target.closest('.inputs')) onInput(e.target); });
  el.addEventListener('change', (e) => { if (e.target.matches('select, input[type=checkbox]') && e.target.closest('.inputs')) onInput(e.target); });

  const api = {
    id, spec, el, fields,
    solve,
    /** Sets inputs { key: text } (the rest keep theirs) and solves: a prepared example. */
    load(values) {
      for (const [key, v] of Object.entries(values)) fields.get(key)?.restore(String(v));
      pairs.hide();
      solve();
      ctx.onChange?.();
    },
    /** Puts `text` after an output's label (another source's name for it). */
    aliasOutput(key, text) {
      const th = outputRows.get(key)?.tr.querySelector('th');
      if (th) th.append(h('span', { class: 'alias', text: ` (${text})` }));
    },
    /** Back to the catalogue's example (the numbers the panel opened with). */
    reset() {
      for (const [key, f] of fields) f.restore(presetOf(key, f));
      pairs.hide();
      solve();
    },
    /** A blank start: every input of the problem (not the constants) empty, no results shown. */
    clear() {
      for (const [key, f] of fields) if (!COMMON_INPUTS.has(key) && f.spec.kind !== 'choice' && f.spec.kind !== 'bool') f.set('');
      pairs.hide();
      lastOk = null;
      work.forget();
      work.el.open = false;
      for (const row of outputRows.values()) row.show(undefined);
      replaceKids(warnings);
      used.textContent = '';
      showError(null);
      lastReport = [null, undefined];
      ctx.onSolved?.(id, null);
    },
    /** Opens the worked solution and builds it now (before printing). */
    openWork: work.open,
    /** Builds the worked solution now, closed (the first view in the HTML holds it: readers
     *  without the script, and search engines, get the work too). */
    buildWork() { work.render(true); },
    /** Drops work built ahead while closed (exercise mode: the work is shown when asked for). */
    dropWork: work.drop,
    get result() { return lastOk; },
    /** [result, inputs] of the last solve (result null after a clear), as onSolved was told. */
    get solved() { return lastReport; },
    get error() { return lastError; },
    /** Sets the constants preset (from the page-wide selector). */
    setPreset(preset) {
      constantsField?.set(preset, null);
    },
    /** The preset this panel's own menu has chosen (null: it has no constants). */
    get preset() { return constantsField?.text() ?? null; },
    /** [key, value] pairs that differ from the example, for the permalink. */
    stateEntries() {
      const out = [];
      for (const [key, f] of fields) {
        const s = f.state();
        if (s !== presetOf(key, f)) out.push([`${id}:${key}`, s]);
      }
      for (const [key, row] of outputRows) if (row.unitChanged()) out.push([`${id}:o.${key}`, row.unitSelect.value]);
      return out;
    },
    /** Applies a permalink value: input `key` ("text" or "text~unit") or output unit "o.key". */
    applyState(key, value) {
      if (key.startsWith('o.')) outputRows.get(key.slice(2))?.setUnit(value);
      else fields.get(key)?.restore(value);
    },
    /** Shows every output of `dimension` in unitId (follows a unit picked for an input). */
    setOutputUnit(dimension, unitId) {
      for (const out of spec.outputs) if (out.dimension === dimension) outputRows.get(out.key).setUnit(unitId);
      render();
    },
    /** Permalink keys this panel reads. */
    stateKeys() {
      return [...[...fields.keys()].map((k) => `${id}:${k}`), ...spec.outputs.map((o) => `${id}:o.${o.key}`)];
    },
  };
  return api;
}


// say: the help text as the page speaks it (inWords: labels for the keys the CLI's help names).
export function createField(ctx, problemId, ins, example, say) {
  const inputId = newId('in', `${problemId}-${ins.key}`);
  const label = h('label', { for: inputId, text: ins.label || ins.key });
  const init = initialText(ins, example);
  let input;
  let unitSelect = null;
  let choices = null;
  if (ins.kind === 'choice') {
    // A choice reads as its name where the page knows one (a launch site's, ctx.choiceLabel).
    const opts = (ins.choices ?? []).map((c) => [c, ctx.choiceLabel?.(ins.key, c) ?? c]);
    if (ins.optional && ins.default === undefined) opts.unshift(['', '—']);
    input = selectOf(opts, init || String(ins.default ?? ''), { id: inputId, 'data-input': ins.key });
  } else if (ins.kind === 'bool') {
    input = h('input', { type: 'checkbox', id: inputId, 'data-input': ins.key, checked: init ? init === 'true' : ins.default === true });
  } else {
    input = h('input', {
      type: 'text', id: inputId, 'data-input': ins.key, value: init, autocomplete: 'off', spellcheck: 'false',
      // iOS's decimal keypad has no minus sign: offer it only where the value cannot be negative.
      inputmode: ins.kind === 'number' && ins.min >= 0 ? 'decimal' : null, maxlength: 400,
      placeholder: ins.default !== undefined ? `default ${ins.default}` : ins.optional ? 'optional' : 'required',
    });
    choices = ins.kind === 'number' ? unitChoices(ctx.units, ins.dimension) : null;
    if (choices) {
      unitSelect = lazySelectOf(choices.map((c) => [c.id, c.label]), coreUnitId(choices, ins.unit),
        { 'aria-label': `Unit of ${ins.label || ins.key}`, 'data-unit': ins.key, class: 'unit' });
      // A new unit converts the number typed (7100 km → 7100000 m), so the quantity stays the same.
      let shownUnit = unitSelect.value;
      unitSelect.addEventListener('change', () => {
        const p = parseNumber(input.value);
        if (!p.empty && !p.error) input.value = convertedText(p.value * factorTo(choices, shownUnit, unitSelect.value));
        shownUnit = unitSelect.value;
        ctx.onUnit?.(ins.dimension, unitSelect.value, problemId);
      });
      unitSelect.syncUnit = () => { shownUnit = unitSelect.value; };
    }
  }
  // A field without a unit (a date, a body menu) has no unit element, and its box takes the
  // unit's column too (class "wide", web/style.css).
  const unit = prettyUnit(ins.unit);
  // A calendar date (YYYY-MM-DD) also has the browser's date picker, on a line under its box: it
  // writes the box (which stays text, so any typed value gets the core's error, not a blank).
  const picker = ins.kind === 'text' && /YYYY-MM-DD/.test(ins.help ?? '')
    ? h('input', { type: 'date', class: 'date-pick', 'aria-label': `Pick ${ins.label || ins.key}`, value: /^\d{4}-\d{2}-\d{2}$/.test(init) ? init : null })
    : null;
  if (picker) {
    picker.addEventListener('change', () => { if (picker.value) { input.value = picker.value; input.dispatchEvent(new Event('input', { bubbles: true })); } });
    input.addEventListener('input', () => { if (/^\d{4}-\d{2}-\d{2}$/.test(input.value.trim())) picker.value = input.value.trim(); });
  }
  const unitText = choices ? unitSelect : unit ? h('span', { class: 'unit', text: unit }) : null;
  if (!unitText && ins.kind !== 'bool') input.classList.add('wide');
  const row = h('div', { class: 'field' + (ins.kind === 'bool' ? ' bool' : '') }, label, input, unitText, picker,
    ins.help ? h('small', { class: 'help', text: say(ins.help) }) : null);
  if (ins.help) {
    const helpId = newId('help', `${problemId}-${ins.key}`);
    row.lastChild.id = helpId;
    input.setAttribute('aria-describedby', helpId);
  }

  const coreUnit = unitSelect?.value;
  const factor = () => (choices ? factorTo(choices, unitSelect.value, coreUnit) : 1);
  const text = () => (ins.kind === 'bool' ? (input.checked ? 'true' : 'false') : input.value);
  const name = ins.label || ins.key;

  const field = {
    spec: ins, row, input,
    text,
    /** { value } for the core (converted to its unit), {} when not given, or { error }. */
    read() {
      if (ins.kind === 'bool') return { value: input.checked };
      const raw = input.value;
      // A choice left at its default is not sent: the core's default is the problem's own (the
      // Sun for orbit.ephemeris and orbit.moid, whatever the schema's common row says).
      if (ins.kind === 'choice') return raw === '' || (ins.key === 'body' && raw === String(ins.default ?? '')) ? {} : { value: raw };
      if (ins.kind === 'number') {
        const p = parseNumber(raw);
        if (p.empty) return ins.optional ? {} : { error: `${name} is required.` };
        if (p.error) return { error: `${name} ${p.error}.` };
        return { value: p.value * factor() };
      }
      const t = raw.trim();
      if (t === '') return ins.optional ? {} : { error: `${name} is required.` };
      if (t.length > MAX_TEXT) return { error: `${name} is too long.` };
      return { value: t };
    },
    set(value, unit) {
      if (ins.kind === 'bool') input.checked = value === true || value === 'true' || value === '1';
      // A choice by its options' selected: the prerender's DOM (scripts/prerender.mjs) has no value setter.
      else if (ins.kind === 'choice') { const o = [...input.options].find((x) => x.value === value); if (o) o.selected = true; }
      else input.value = String(value).slice(0, 400);
      if (picker) picker.value = /^\d{4}-\d{2}-\d{2}$/.test(input.value) ? input.value : '';
      if (unitSelect && unit && choices.some((c) => c.id === unit)) { unitSelect.choose(unit); unitSelect.syncUnit(); }
    },
    /** Permalink text: the value, and "~unit" when it is not the core unit. */
    state() {
      const t = text();
      return unitSelect && unitSelect.value !== coreUnit ? `${t}~${unitSelect.value}` : t;
    },
    restore(value) {
      const cut = unitSelect ? value.lastIndexOf('~') : -1;
      if (cut >= 0) field.set(value.slice(0, cut), value.slice(cut + 1));
      else field.set(value, coreUnit);
    },
    setInvalid(bad, errId) {
      if (bad) { input.setAttribute('aria-invalid', 'true'); input.setAttribute('aria-errormessage', errId); }
      else { input.removeAttribute('aria-invalid'); input.removeAttribute('aria-errormessage'); }
    },
    setUnit(unitId) {
      if (unitSelect && choices.some((c) => c.id === unitId)) { unitSelect.choose(unitId); unitSelect.syncUnit(); }
    },
  };
  field.initialState = field.state();
  return field;
}

/** A catalogue key the page shows through another key's field (web/pairs.mjs): what is given
 *  for it (an example, a permalink, an assignment's variant) goes into that field in `unit`; it
 *  reads as not given, since the shown field sends the value. */
function aliasField(shown, unit, spec) {
  const put = (value) => { if (String(value).trim() !== '') shown.set(String(value), unit); };
  return {
    spec, row: shown.row, input: shown.input, initialState: '',
    text: () => '', read: () => ({}), state: () => '',
    set: put, restore: put,
    setInvalid: (bad, errId) => shown.setInvalid(bad, errId),
    setUnit() {},
  };
}

/** A converted number as an input's text: 12 significant digits drop the binary noise of the
 *  factor (7100 × 1000 stays 7100000, 1 AU in km stays 149597870.7). */
const convertedText = (x) => formatNumber(x, { sig: 12, shortest: true });

/** One output's row; full() says whether copying gives every digit rather than those shown. */
export function createOutputRow(ctx, out, rerender, full = () => false) {
  const choices = unitChoices(ctx.units, out.dimension);
  const coreUnit = choices ? coreUnitId(choices, out.unit) : null;
  const cell = h('td', { class: 'num', role: 'cell', 'data-output': out.key });
  let value;
  const unitCell = choices
    ? lazySelectOf(choices.map((c) => [c.id, c.label]), coreUnit, { 'aria-label': `Unit of ${out.label}`, class: 'unit', onchange: () => { rerender(); ctx.onChange?.(); } })
    : h('span', { text: prettyUnit(out.unit) });
  let stale = false;
  const copyTitle = 'Copy the value as shown (tick “full precision” for every digit)';
  const copied = () => (full() ? fullPrecision(value) : cell.textContent);
  const copy = h('button', {
    type: 'button', class: 'copy', 'aria-label': `Copy ${out.label}`, title: copyTitle, text: 'Copy',
    onclick: async () => { if (value !== undefined && !stale) flash(copy, (await copyText(copied())) ? 'Copied' : 'Copy failed'); },
  });
  // Exercise mode (style.css shows this column and hides the value): the student's answer is
  // right within the panel's tolerance of the value in the unit shown.
  const answer = h('input', { type: 'text', class: 'answer', 'data-answer': out.key, 'aria-label': `Your answer: ${out.label || out.key}`, autocomplete: 'off', spellcheck: 'false', maxlength: 64 });
  const verdict = h('span', { class: 'verdict', 'data-verdict': out.key });
  // Checked as it is typed, and by the panel's Check button (`all`: an empty box says so too).
  const check = (all = false) => {
    const p = parseNumber(answer.value);
    if (p.empty || value === undefined) { verdict.textContent = all && value !== undefined ? 'No answer yet.' : ''; verdict.className = 'verdict'; return; }
    if (!('value' in p)) { verdict.textContent = `Not a number: your answer ${p.error}.`; verdict.className = 'verdict wrong'; return; }
    const unit = choices ? choices.find((c) => c.id === unitCell.value)?.label ?? '' : prettyUnit(out.unit);
    const d = (x) => `${formatNumber(x, { sig: 3, trim: true })}${unit ? (unit === '°' || unit === 'deg' ? '°' : ` ${unit}`) : ''}`;
    const tol = ctx.tolerance ?? 0.005;
    const g = grade(p.value, value, value === 0 ? { abs: tol } : { rel: tol });
    verdict.textContent = verdictText(g, value, d);
    verdict.className = `verdict ${g.right ? 'right' : 'wrong'}`;
  };
  answer.addEventListener('input', () => check());
  const tr = h('tr', { role: 'row' }, h('th', { scope: 'row', role: 'rowheader', text: out.label || out.key }), cell,
    h('td', { class: 'u', role: 'cell' }, unitCell), h('td', { class: 'noprint', role: 'cell' }, copy), h('td', { class: 'ex-only', role: 'cell' }, answer, ' ', verdict));
  return {
    check,
    tr,
    unitSelect: choices ? unitCell : null,
    unitChanged: () => !!choices && unitCell.value !== coreUnit,
    /** Out of date (the inputs have an error): the value cannot be copied until they are fixed. */
    setStale(on) {
      stale = on;
      copy.disabled = on;
      copy.title = on ? 'Out of date: fix the inputs to copy' : copyTitle;
    },
    setUnit(unitId) { if (choices?.some((c) => c.id === unitId)) unitCell.choose(unitId); },
    /** [quantity, value, unit] as copied: the value as shown, or at full precision. */
    exportRow: () => [out.label || out.key, copied(), choices ? choices.find((c) => c.id === unitCell.value)?.label ?? '' : prettyUnit(out.unit)],
    /** `v` (core unit) in the unit chosen for this output, or null while that is the core's. */
    inUnit(v) {
      const unit = choices ? unitCell.value : coreUnit;
      return unit === coreUnit ? null : { v: v / factorTo(choices, unit, coreUnit), label: choices.find((c) => c.id === unit).label };
    },
    /** Shows the core value `v` (core unit) in the chosen unit; hides the row when it is absent. */
    show(v) {
      tr.hidden = typeof v !== 'number';
      if (tr.hidden) { value = undefined; cell.textContent = '—'; cell.removeAttribute('data-value'); return; }
      const unit = choices ? unitCell.value : coreUnit;
      value = unit === coreUnit ? v : v / factorTo(choices, unit, coreUnit);
      // A Julian date stays one run of digits, as almanacs print it.
      putNumber(cell, formatNumber(value, unit === coreUnit ? { digits: out.digits } : { sig: 6 }), !/jd$/.test(out.key));
      cell.dataset.value = fullPrecision(value);
      check();
    },
  };
}
