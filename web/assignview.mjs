// One student's variant of an assignment on the page, as gradable exercises: each question's
// container carries data-question="<question id>", each answer box data-answer="<output key>",
// each question's check button data-check, and each verdict data-verdict="<output key>". A check
// converts the answer from the unit chosen in its menu, grades it within the question's
// tolerance (wasm/assign.mjs grade) and says by how much it is off.
//   mode 'exercise'  a handout's link: check as often as you like, the work opens any time
//   mode 'scorm'     in an LMS: a check is final for its question, then its work opens;
//                    onScore(score 0–100, complete, answers) after each check
//   mode 'preview'   the instructor's: the key values and the work, no answer boxes
import { fillText, solveVariant } from '../wasm/assign.mjs';
import { grade, toleranceFor, verdictText } from '../wasm/grade.mjs';
import { formatNumber, parseNumber, prettyUnit } from '../wasm/format.mjs';
import { h, newId, selectOf } from './dom.mjs';
import { unitChoices } from './form.mjs';
import { stepItem, symbolsBox } from './panelwork.mjs';

const unitLabel = (u) => (u === 'deg' ? '°' : prettyUnit(u));

/** Factor to the output's own unit: value in unit `id` × factor = value in the output's unit. */
function factor(choices, id, unit) {
  const f = (u) => choices.find((c) => c.id === u)?.factor ?? 1;
  return f(id) / f(unit);
}

/** A question of the variant: its element and its grading. */
function questionBlock(ctx, q, spec, variant, mode, changed) {
  const { inputs, result } = variant;
  const rows = q.ask.map((key) => {
    const out = spec.outputs.find((o) => o.key === key);
    const value = result.outputs[key];
    const choices = unitChoices(ctx.units, out.dimension);
    const coreId = choices ? (choices.find((c) => c.id === out.unit) ?? choices.find((c) => c.factor === 1) ?? choices[0]).id : null;
    const id = newId('asg', `${q.id}-${key}`);
    const label = h('label', { for: id, text: out.label || key });
    const unit = choices
      ? selectOf(choices.map((c) => [c.id, c.label]), coreId, { class: 'unit', 'aria-label': `Unit of ${out.label || key}` })
      : h('span', { class: 'unit', text: unitLabel(out.unit) });
    const verdict = h('span', { class: 'verdict', 'data-verdict': key, role: 'status' });
    let box = null, graded = null;
    if (mode === 'preview') {
      const d = (x) => `${formatNumber(x, { digits: out.digits })}${out.unit ? (out.unit === 'deg' ? '°' : ` ${prettyUnit(out.unit)}`) : ''}`;
      verdict.textContent = `${d(value)}, accepted within ± ${formatNumber(toleranceFor(q.tolerance, value), { sig: 3, trim: true })}${out.unit && out.unit !== 'deg' ? ` ${prettyUnit(out.unit)}` : out.unit === 'deg' ? '°' : ''}`;
      return { tr: h('tr', {}, h('th', { scope: 'row', text: out.label || key }), h('td', { colspan: 3 }, verdict)), check: () => null, state: () => null, restore() {}, lock() {} };
    }
    box = h('input', { type: 'text', id, class: 'answer', 'data-answer': key, autocomplete: 'off', spellcheck: 'false', maxlength: 64, inputmode: 'decimal' });
    const check = () => {
      const p = parseNumber(box.value);
      const u = choices ? unit.value : coreId;
      const f = choices ? factor(choices, u, coreId) : 1;
      const shown = u === 'deg' || out.unit === 'deg' && !choices ? '°' : choices ? choices.find((c) => c.id === u).label : unitLabel(out.unit);
      const d = (x) => `${formatNumber(x / f, { sig: 3, trim: true })}${shown ? (shown === '°' ? '°' : ` ${shown}`) : ''}`;
      if (p.empty) { verdict.textContent = 'No answer yet.'; verdict.className = 'verdict'; graded = null; return null; }
      if (!('value' in p)) { verdict.textContent = `Your answer ${p.error}.`; verdict.className = 'verdict wrong'; graded = { right: false }; return graded; }
      graded = grade(p.value * f, value, q.tolerance);
      verdict.textContent = verdictText(graded, value, d);
      verdict.className = `verdict ${graded.right ? 'right' : 'wrong'}`;
      return graded;
    };
    return {
      tr: h('tr', {}, h('th', { scope: 'row' }, label), h('td', {}, box), h('td', {}, unit), h('td', {}, verdict)),
      check,
      graded: () => graded,
      state: () => [box.value, choices ? unit.value : ''],
      restore([text, u]) { box.value = String(text ?? '').slice(0, 64); if (choices && choices.some((c) => c.id === u)) unit.value = u; },
      lock() { box.readOnly = true; if (choices) unit.disabled = true; },
    };
  });
  const symbols = symbolsBox();
  symbols.show(ctx.calc, result.steps);
  const work = h('details', { class: 'work' }, h('summary', { text: 'Show the work' }), h('ol', { class: 'steps' }, result.steps.map((s) => stepItem(s, spec, null))),
    symbols.el);
  if (mode === 'preview') work.open = true;
  if (mode === 'scorm') work.hidden = true;
  let done = false;
  const checkButton = mode === 'preview' ? null : h('button', {
    type: 'button', class: 'check', 'data-check': '', text: mode === 'scorm' ? 'Check (final)' : 'Check',
    onclick: () => { checkAll(); changed(); },
  });
  function checkAll() {
    rows.forEach((r) => r.check());
    if (mode === 'scorm' && rows.every((r) => r.graded())) {
      done = true;
      rows.forEach((r) => r.lock());
      checkButton.disabled = true;
      work.hidden = false;
    }
  }
  const given = Object.entries(inputs).map(([key, v]) => {
    const ins = spec.inputs.find((i) => i.key === key);
    return h('li', {}, `${ins?.label ?? key}: `, h('strong', { text: typeof v === 'number' ? `${v}${ins?.unit ? (ins.unit === 'deg' ? '°' : ` ${prettyUnit(ins.unit)}`) : ''}` : String(v) }));
  });
  const el = h('article', { class: 'panel question', 'data-question': q.id },
    h('h3', {}, `Question ${q.id} `, h('span', { class: 'muted', text: `— ${spec.title}` })),
    h('p', { class: 'text', text: fillText(q.text || spec.summary || spec.title, inputs) }),
    h('ul', { class: 'given' }, given),
    h('table', { class: 'asked' }, h('tbody', {}, rows.map((r) => r.tr))),
    checkButton ? h('p', {}, checkButton) : null,
    work);
  return {
    el,
    rows,
    get done() { return done; },
    state: () => Object.fromEntries(q.ask.map((k, i) => [k, rows[i].state()])),
    restore(saved) {
      if (!saved) return;
      q.ask.forEach((k, i) => { if (saved[k]) rows[i].restore(saved[k]); });
      checkAll();
    },
  };
}

/**
 * The view of one student's variant. ctx: { calc, units, problems } (the page's); assignment
 * checked by checkAssignment. Throws AssignmentError (naming the question) when a variant
 * cannot be drawn.
 * @returns {{ el, score(): number, complete(): boolean, answers(), restore(answers) }}
 */
export function assignmentView(ctx, assignment, student, { mode = 'exercise', onScore = null } = {}) {
  const specs = new Map(ctx.problems.map((p) => [p.id, p]));
  const blocks = [];
  const changed = () => onScore?.(view.score(), view.complete(), view.answers());
  for (const q of assignment.questions) {
    const variant = solveVariant(ctx.calc, assignment, q, student.id);
    blocks.push(questionBlock(ctx, q, specs.get(q.problem), variant, mode, changed));
  }
  const who = student.name ? `${student.name} (id ${student.id})` : `id ${student.id}`;
  const note = {
    exercise: 'Your own numbers: type each answer in the unit its menu shows, then Check. “Show the work” reveals the solution.',
    scorm: `Your own numbers: type each answer in the unit its menu shows, then Check. A check is final for its question and shows its work. Your score goes to your course (${assignment.passing_score}% passes).`,
    preview: 'The key: this student’s numbers, the accepted answers and the worked solutions.',
  }[mode];
  const el = h('section', { class: 'assignment-view', 'data-student': student.id },
    h('h2', { text: assignment.title }),
    h('p', { class: 'who' }, 'Student: ', h('strong', { text: who })),
    h('p', { class: 'note', text: note }),
    blocks.map((b) => b.el));
  const view = {
    el,
    blocks,
    /** Percent of the asked values answered right (0–100). */
    score() {
      const all = blocks.flatMap((b) => b.rows);
      return all.length ? (100 * all.filter((r) => r.graded?.()?.right).length) / all.length : 0;
    },
    /** Every asked value checked (in an LMS, every question's check made). */
    complete() {
      return mode === 'scorm' ? blocks.every((b) => b.done) : blocks.every((b) => b.rows.every((r) => r.graded?.()));
    },
    answers: () => Object.fromEntries(assignment.questions.map((q, i) => [q.id, blocks[i].state()])),
    restore(saved) {
      if (saved && typeof saved === 'object') assignment.questions.forEach((q, i) => blocks[i].restore(saved[q.id]));
    },
  };
  return view;
}
