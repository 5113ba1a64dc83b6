// A panel's worked solution (web/form.mjs): the "Show the work" disclosure, built only while it
// is open (it is most of a panel's DOM) or ahead for the first view, each step with its formula,
// substitution and value in the unit chosen for its output, and the "Symbols" table under it.
// Also the assignment view's steps (web/assignview.mjs). Tested in Node (tests/node/web-panelwork.test.mjs).
import { h, replaceKids } from './dom.mjs';
import { formatNumber, iterationCell, prettyUnit } from '../wasm/format.mjs';
import { mathElement, mathWithPieces } from '../wasm/tex.mjs';

/** calc: the calculator (its glossary); spec: the problem; rows: output key → its row (web/form.mjs
 *  createOutputRow: unitSelect, inUnit); result(): the panel's last good result, or null.
 *  Returns { el, render(ahead), forget(), open(), drop() }. */
export function createWork(calc, spec, rows, result) {
  const steps = h('ol', { class: 'steps' });
  const symbols = symbolsBox();
  const el = h('details', { class: 'work', ontoggle: () => render() }, h('summary', { text: 'Show the work' }), steps, symbols.el);
  let workFor = null, workUnits = '';
  /** Empties the worked solution and its symbols; it is built again when next wanted. */
  function forget() { workFor = null; replaceKids(steps); symbols.show(calc, []); }
  function render(ahead = false) {
    const r = result();
    // Rebuilt for a new result or a new unit of an output (each step's value is shown in it).
    const u = [...rows.values()].map((row) => row.unitSelect?.value).join();
    if (!el.open && !ahead) {
      // Work built ahead while closed (the first view's, written into the HTML) goes once it is
      // out of date, and is built again when opened.
      if (workFor && (workFor !== r || workUnits !== u)) forget();
      return;
    }
    if (!r || (workFor === r && workUnits === u)) return;
    workFor = r;
    workUnits = u;
    replaceKids(steps, (r.steps ?? []).map((s) => stepItem(s, spec, rows.get(s.output))));
    symbols.show(calc, r.steps);
  }
  return {
    el, render, forget,
    /** Opens it and builds it now (before printing). */
    open() { el.open = true; symbols.el.open = true; render(); },
    /** Drops work built ahead while closed (exercise mode: the work is shown when asked for). */
    drop() { if (!el.open && workFor) forget(); },
  };
}

/** An iteration's table in a step (core/catalog/problem.hpp, Request::table): the column heads as
 *  formulas, the cells as wasm/format.mjs iterationCell writes them. */
function iterationTable({ columns, rows }) {
  const head = (c) => h('th', { scope: 'col' }, mathElement(document, c) ?? c);
  return h('div', { class: 'substituted iterations' },
    h('table', {},
      h('thead', {}, h('tr', {}, ...columns.map(head))),
      h('tbody', {}, ...rows.map((r) => h('tr', {}, ...r.map((v, j) => h('td', { class: 'num', text: iterationCell(v, j) })))))));
}

// The glossary (calc.glossary()) as a Map from a symbol's TeX to its entry, once per calc.
const glossaries = new WeakMap();
function glossaryOf(calc) {
  let g = glossaries.get(calc);
  if (!g) glossaries.set(calc, (g = new Map((calc?.glossary?.() ?? []).map((e) => [e.tex, e]))));
  return g;
}

/** The "Symbols" disclosure under a worked solution: each symbol its steps use, in the order
 *  they first use it, with the quantity it stands for and its unit (calc.glossary(): one
 *  symbol, one meaning in every panel). show(calc, steps) fills it; it is empty without steps. */
export function symbolsBox() {
  const body = h('tbody');
  const el = h('details', { class: 'symbols' }, h('summary', { text: 'Symbols' }),
    h('table', { class: 'symbols' },
      // The caption stands in for the summary on paper, which prints no summary (web/style.css).
      h('caption', { text: 'Symbols' }),
      h('thead', null, h('tr', null, ...['Symbol', 'Quantity', 'Unit'].map((t) => h('th', { scope: 'col', text: t })))),
      body));
  return {
    el,
    show(calc, steps) {
      const glossary = glossaryOf(calc), seen = [];
      for (const s of steps ?? []) for (const t of s.symbols ?? []) if (!seen.includes(t) && glossary.has(t)) seen.push(t);
      replaceKids(body, seen.map((t) => {
        const g = glossary.get(t);
        return h('tr', { 'data-symbol': t },
          h('th', { scope: 'row' }, mathElement(document, t) ?? h('code', { text: t })),
          h('td', { text: g.quantity }),
          h('td', { text: g.unit ? prettyUnit(g.unit) : 'pure number' }));
      }));
      el.hidden = seen.length === 0;
    },
  };
}

/** A worked step as the page shows it; row (the output's, or null) gives its unit menu. */
export function stepItem(step, spec, row) {
  const out = spec.outputs.find((o) => o.key === step.output);
  // The value in the unit chosen for its output (the substituted numbers stay in the core's).
  const alt = out && step.unit === out.unit ? row?.inUnit(step.value) : null;
  const num = formatNumber(step.value, { digits: out?.digits }), u = step.unit ? ` ${prettyUnit(step.unit)}` : '';
  const math = (src, cls) => {
    if (!src) return null;
    const { math: m, pieces } = mathWithPieces(document, src);
    if (!m) return h('div', { class: cls }, h('code', { text: src }));
    // On a phone the formula shows in pieces that wrap (wasm/tex.mjs; web/style.css); the whole
    // one stays, unseen there, for screen readers.
    return h('div', { class: pieces ? `${cls} chunked` : cls }, m, pieces ? h('span', { class: 'chunks', 'aria-hidden': 'true' }, pieces) : null);
  };
  return h('li', { class: 'step' },
    h('h4', { text: step.title }),
    math(step.formula, 'formula'),
    // An iteration's table, then where it ends. The substitution continues the formula: "= …"
    // unless it states its own left side.
    step.table ? iterationTable(step.table) : null,
    math(step.substituted && !step.substituted.includes('=') ? `= ${step.substituted}` : step.substituted, 'substituted'),
    h('p', { class: 'answer' }, h('span', { class: 'boxed' }, `${step.title.replace(/\s*\(.*\)$/, '')} = `,
      h('strong', { text: alt ? formatNumber(alt.v, { sig: 6 }) : num }), alt ? ` ${alt.label}` : u),
      alt ? ` (${num}${u}, the unit of the numbers above)` : null));
}
