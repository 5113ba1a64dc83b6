// The catalogue's schema and solve(): the registry's problems (core/catalog/registry.cpp) turned into
// ProblemSpecs once, and each request handed to its problem's solver.
//
// The schema is data: constant tables of C strings and numbers in each problem file, turned
// into ProblemSpec once. (Building it with code, one std::string per field, cost ~20 KB of wasm.)
#include "catalogue.hpp"

#include <cmath>

#include "decimal.hpp"
#include "problem.hpp"
#include "registry.hpp"

namespace apsis {
namespace {

// The rows of the common inputs (core/catalog/problem.hpp), in Common order.
namespace common_rows {
using namespace rows;
constexpr InRow kCommon[] = {APSIS_COMMON_INPUTS(APSIS_INPUT_ROW_)};
}  // namespace common_rows
using common_rows::kCommon;

// A fixed choice list, "optimal|equal".
std::vector<std::string> splitChoices(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t at = 0, bar; at <= list.size(); at = bar + 1) {
    bar = list.find('|', at);
    if (bar == std::string::npos) bar = list.size();
    out.push_back(list.substr(at, bar - at));
  }
  return out;
}

InputSpec toSpec(const InRow& r) {
  InputSpec s;
  s.key = r.key;
  s.label = r.label;
  s.unit = r.unit;
  s.dimension = r.dimension;
  s.help = r.help;
  s.kind = r.kind;
  s.optional = r.flags.has(InFlag::Optional) || r.group != nullptr;
  s.hasDefault = r.flags.has(InFlag::Default);
  s.defNumber = r.def;
  s.hasMin = r.flags.has(InFlag::Min);
  s.hasMax = r.flags.has(InFlag::Max);
  s.min = r.min;
  s.max = r.max;
  if (r.group != nullptr) s.group = r.group;
  if (r.kind == InputKind::Choice) {
    s.choices = r.choicesFrom != nullptr ? r.choicesFrom() : splitChoices(r.choices != nullptr ? r.choices : "");
    if (s.hasDefault && !s.choices.empty()) s.defText = s.choices.front();
  }
  return s;
}

// The example's "key=value" words: a number, true or false, or else text.
Inputs parseExample(const char* text) {
  Inputs out;
  const std::string all = text;
  std::size_t at = 0;
  while (at < all.size()) {
    std::size_t end = all.find(' ', at);
    if (end == std::string::npos) end = all.size();
    const std::string word = all.substr(at, end - at);
    at = end + 1;
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    double x = 0.0;
    if (value == "true" || value == "false") out.emplace_back(key, InputValue::boolean(value == "true"));
    else if (readDecimal(value, x)) out.emplace_back(key, InputValue::num(x));
    else out.emplace_back(key, InputValue::str(value));
  }
  return out;
}

ProblemSpec specOf(const ProblemDef& d) {
  ProblemSpec p;
  p.id = d.id;
  p.title = d.title;
  p.topic = d.topic;
  p.summary = d.summary;
  p.rule = d.rule;
  for (int i = 0; i < d.nInputs; ++i) p.inputs.push_back(toSpec(d.inputs[i]));
  for (const InRow& c : kCommon) p.inputs.push_back(toSpec(c));
  for (int i = 0; i < d.nOutputs; ++i) {
    const OutRow& o = d.outputs[i];
    p.outputs.push_back({o.key, o.label, o.unit, o.dimension, o.digits});
  }
  p.example = parseExample(d.example);
  return p;
}

const std::vector<ProblemSpec>& specs() {
  static const std::vector<ProblemSpec> all = [] {
    std::vector<ProblemSpec> v;
    for (std::size_t k = 0; k < registrySize(); ++k) v.push_back(specOf(*registryBegin()[k]));
    return v;
  }();
  return all;
}

bool matches(const Erratum& e, const Inputs& inputs) {
  for (int k = 0; k < e.nInputs; ++k) {
    const ErratumMatch& m = e.inputs[k];
    const InputValue* v = nullptr;
    for (const auto& kv : inputs)
      if (kv.first == m.key) v = &kv.second;
    if (v == nullptr) return false;
    if (m.text != nullptr) {
      if (v->kind != ValueKind::Text || v->text != m.text) return false;
    } else if (v->kind != ValueKind::Number || std::fabs(v->number - m.number) > 1e-9 * std::fmax(1.0, std::fabs(m.number))) {
      return false;
    }
  }
  return true;
}

// Known slips in the source documents' printed answers (each problem's errata): when a solve
// reproduces a seed example whose key printed a number the correct computation does not give,
// a warning says so, with both numbers. The computed outputs are never changed.
void addErrataWarnings(const ProblemDef& d, const Inputs& inputs, Solution& sol) {
  if (!sol.ok) return;
  for (int k = 0; k < d.nErrata; ++k) {
    const Erratum& e = d.errata[k];
    if (!matches(e, inputs)) continue;
    const double* value = sol.output(e.output);
    if (value == nullptr || std::fabs(*value - e.printed) <= e.tolerance) continue;
    std::string text = e.explanation;
    const std::string shown = plainNumber(std::round(*value * 10000.0) / 10000.0, 8);
    const std::size_t at = text.find("{value}");
    if (at != std::string::npos) text.replace(at, 7, shown);
    sol.warnings.push_back(text);
  }
}

Solution solveOnce(const ProblemDef& d, const ProblemSpec& spec, const Inputs& inputs, bool& overflowed) {
  Request q(d, spec, inputs);
  if (!q.failed()) d.solver(q);
  overflowed = q.overflowed();
  return q.finish();
}

// An output overflowed: name the given number without which it does not, that is, the one whose
// replacement by a moderate value (1 in its unit, moved into its row's range) lets the solve
// finish without overflow, trying the most extreme numbers (largest |log10 |x||) first. When no
// single input cures it, the most extreme is named. Only the error path pays for the re-solves.
void blameOverflow(const ProblemDef& d, const ProblemSpec& spec, const Inputs& inputs, Solution& sol) {
  // extremeness[k] of input k: |log10 |x||, or -1 for an input that is no finite nonzero number.
  std::vector<double> extremeness(inputs.size(), -1.0);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const InputValue& v = inputs[k].second;
    if (v.kind == ValueKind::Number && std::isfinite(v.number) && v.number != 0.0) extremeness[k] = std::fabs(std::log10(std::fabs(v.number)));
  }
  auto rowOf = [&](std::size_t k) -> const InputSpec* {
    for (const InputSpec& row : spec.inputs)
      if (row.key == inputs[k].first) return &row;
    return nullptr;
  };
  // The candidates from the most extreme down (input order among equals), a handful of inputs.
  std::size_t culprit = inputs.size(), tried = 0;
  Inputs tamed = inputs;
  for (;; ++tried) {
    std::size_t next = inputs.size();
    for (std::size_t k = 0; k < inputs.size(); ++k)
      if (extremeness[k] >= 0.0 && (next == inputs.size() || extremeness[k] > extremeness[next])) next = k;
    if (next == inputs.size()) break;
    if (tried == 0) culprit = next;  // the most extreme, if no single input cures the overflow
    const InputSpec* row = rowOf(next);  // every key has a row: Request refused the others
    extremeness[next] = -1.0;
    double moderate = 1.0;
    if (row->hasMin && moderate < row->min) moderate = row->min;
    if (row->hasMax && moderate > row->max) moderate = row->max;
    tamed[next].second = InputValue::num(moderate);
    bool overflowed = false;
    (void)solveOnce(d, spec, tamed, overflowed);
    tamed[next].second = inputs[next].second;
    if (!overflowed) { culprit = next; break; }
  }
  if (culprit == inputs.size()) return;  // no number given: Request::out named the first input
  const InputSpec& row = *rowOf(culprit);
  sol.errorInput = row.key;
  sol.errorMessage += "; " + (row.label.empty() ? row.key : row.label + " (" + row.key + ")") + " = " +
                      plainNumber(inputs[culprit].second.number) + (row.unit.empty() ? "" : " " + row.unit) +
                      " is too extreme for it: give a less extreme value";
}

}  // namespace

std::vector<std::string> presetChoices() {
  std::vector<std::string> out;
  for (const PresetConstants& p : allPresets()) out.emplace_back(p.id);
  return out;
}

std::vector<std::string> bodyChoices() {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < bodyCount(); ++k) out.emplace_back(bodiesBegin()[k].id);
  return out;
}

const double* Solution::output(std::string_view key) const {
  for (const auto& kv : outputs)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

const std::vector<ProblemSpec>& problems() { return specs(); }

const ProblemSpec* findProblem(std::string_view id) {
  for (const auto& p : specs())
    if (p.id == id) return &p;
  return nullptr;
}

Solution solveDefinition(const ProblemDef& d, const ProblemSpec& spec, const Inputs& inputs) {
  bool overflowed = false;
  Solution sol = solveOnce(d, spec, inputs, overflowed);
  if (overflowed) blameOverflow(d, spec, inputs, sol);
  addErrataWarnings(d, inputs, sol);
  return sol;
}

Solution solveDefinition(const ProblemDef& def, const Inputs& inputs) { return solveDefinition(def, specOf(def), inputs); }

bool solvesHere(std::string_view problemId) {
  for (std::size_t k = 0; k < registrySize(); ++k)
    if (problemId == registryBegin()[k]->id) return registryBegin()[k]->solver != nullptr;
  return false;
}

Solution solve(std::string_view problemId, const Inputs& inputs) {
  const std::vector<ProblemSpec>& all = specs();
  Solution s;
  s.ok = false;
  s.errorHasInput = false;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (all[k].id != problemId) continue;
    if (registryBegin()[k]->solver != nullptr) return solveDefinition(*registryBegin()[k], all[k], inputs);
    // The page's main module lists the solar system's problems without their solvers, which are
    // in the second module (APSIS_SOLAR_SOLVER in core/catalog/problem.hpp; wasm/facade.mjs).
    s.errorMessage = all[k].id + " is solved by the solar-system module, which is not loaded yet";
    return s;
  }
  std::string list;
  for (const auto& p : all) list += (list.empty() ? "" : ", ") + p.id;
  s.errorMessage = "unknown problem \"" + std::string(problemId.substr(0, 60)) + "\"; the problems are " + list;
  return s;
}

}  // namespace apsis
