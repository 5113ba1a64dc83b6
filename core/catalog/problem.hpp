// What one problem file defines, and the typed view of inputs its solver reads.
//
// A problem is one file under core/catalog/problems/: its input and output rows, its example, its
// solver and (where a source document misprinted an answer) its errata, gathered in one
// ProblemDef that core/catalog/registry.cpp lists. The solver reads its inputs by row index (an enum in
// the problem's file that follows the rows' order), resolved once when the request is made, so
// no key is looked up by string inside a solver. Internal to core/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bodies.hpp"
#include "constants.hpp"
#include "earth.hpp"
#include "rows.hpp"
#include "steps.hpp"
#include "template.hpp"
#include "types.hpp"

namespace apsis {

// ---- Rows --------------------------------------------------------------------------------
// InRow, OutRow and their builders: core/catalog/rows.hpp.

// A misprint in a source document's answer: when a solve has these inputs, a warning says what
// the key printed and why the computed value differs. The outputs are never changed.
struct ErratumMatch {
  const char* key;
  double number;
  const char* text;       // a text input's exact value, or nullptr for a number
};
struct Erratum {
  const ErratumMatch* inputs;
  int nInputs;
  const char* output;     // the output the key misprints
  double printed;         // what the key prints
  double tolerance;       // difference below which the key is right after all
  const char* explanation;  // {value} is replaced by the computed value
};

// The constants a problem uses beyond μ and the radius altitudes are measured from.
enum Need : unsigned { kNeedMuAndRadius = 0, kNeedSiteRadius = 1, kNeedRotation = 2 };

class Request;

struct ProblemDef {
  const char* id;
  const char* title;
  const char* topic;      // "orbits" | "launch" | "time" | "transfers" | ...
  const char* summary;
  const char* rule;
  const InRow* inputs;
  int nInputs;
  const OutRow* outputs;
  int nOutputs;
  const char* example;    // inputs as "key=value" words: numbers, true/false, or text
  void (*solver)(Request&);
  unsigned needs;         // Need flags
  const Erratum* errata;
  int nErrata;
};

// The solver of a solar-system problem (orbit.moid, orbit.ephemeris and the interplanetary
// chapter's): the page's first wasm module is built with APSIS_SOLAR_ELSEWHERE, so it lists these
// problems (their rows, labels and help for the schema) without their code, which is in a second
// module loaded when a part that needs it is built (CMakeLists.txt, wasm/facade.mjs).
#ifdef APSIS_SOLAR_ELSEWHERE
#define APSIS_SOLAR_SOLVER(fn) nullptr
#else
#define APSIS_SOLAR_SOLVER(fn) fn
#endif

#define APSIS_ROWS(a) a, static_cast<int>(sizeof(a) / sizeof((a)[0]))
#define APSIS_NO_ERRATA nullptr, 0

// ---- Constants ---------------------------------------------------------------------------

// The constants of one solve.
struct Constants {
  const PresetConstants* preset = nullptr;
  const BodyData* body = nullptr;  // the central body
  bool earth = true;          // the central body is the Earth (the presets' figure applies)
  double mu = 0.0;            // km^3/s^2
  double radius = 0.0;        // km, altitudes are measured from it
  double siteRadius = 0.0;    // km, the radius of the site for its rotation speed (0: none)
  double omega = 0.0;         // rad/s
  Ellipsoid ellipsoid{};
  bool siteOnEllipsoid = false;  // site radius from the ellipsoid at latitude
  std::string radiusNote;     // whose radius: "the Earth's", "radius_km given"
  bool muWithoutRadius = false;  // mu_km3s2 was given but radius_km was not: the body's radius stays
};

// What a solve asks of the constants: the preset, the body, the overrides given (each with its
// value) and the problem's declared needs. resolveConstants is a pure function of it.
struct ConstantsChoice {
  const PresetConstants* preset = nullptr;
  const BodyData* body = nullptr;
  const double* mu = nullptr;          // overrides: nullptr when not given
  const double* radius = nullptr;
  const double* siteRadius = nullptr;
  const double* omega = nullptr;
  unsigned needs = kNeedMuAndRadius;
  const double* latitudeGcDeg = nullptr;  // the site's geocentric latitude, when the problem has a site
};
struct ResolvedConstants {
  Constants constants;
  ConstantsUsed used;
};
ResolvedConstants resolveConstants(const ConstantsChoice& choice);

// ---- The typed view of one request ---------------------------------------------------------

// The choices of the common rows constants and body, in their tables' order: the presets
// (core/catalog/constants.hpp) and the bodies (core/astro/bodies.hpp).
std::vector<std::string> presetChoices();
std::vector<std::string> bodyChoices();

// The optional inputs every problem takes (DESIGN.md), after the problem's own rows; their
// indices are Request::common(Common::body) and the like.
#define APSIS_COMMON_INPUTS(X) \
  X(constants, choice("Constants preset", presetChoices).byDefault().group("common").help("precise (IAU/IERS, WGS-84), course (the homework answer key) or slides (the launch lecture)")) \
  X(body, choice("Central body", bodyChoices).byDefault().group("common").help("the Earth (default), the Sun, the Moon, a planet or Pluto: sets μ, the radius and the rotation rate")) \
  X(mu_km3s2, quantity("Gravitational parameter μ", "km^3/s^2", "mu").range(1e-6, 1e13).optional().group("common").help("overrides the central body's μ; its radius stays, unless radius_km is given too")) \
  X(radius_km, length("Body radius for altitudes").range(kMinSizeKm, 1e7).optional().group("common").help("overrides the radius that altitudes are measured from")) \
  X(site_radius_km, length("Site radius for rotation speed").range(kMinSizeKm, 1e5).optional().group("common").help("overrides the radius used for a launch site's rotation speed")) \
  X(omega_rads, quantity("Rotation rate ω", "rad/s", "rate").range(-1e-2, 1e-2).optional().group("common").help("overrides the central body's rotation rate"))
enum class Common : int { APSIS_COMMON_INPUTS(APSIS_INPUT_ENUMERATOR_) };

class Request {
 public:
  Request(const ProblemDef& def, const ProblemSpec& spec, const Inputs& inputs);

  bool failed() const { return failed_; }
  // True when the error is an output that overflowed (out() of a non-finite value): the
  // catalogue then finds the input to blame (core/catalog/catalogue.cpp).
  bool overflowed() const { return overflowed_; }
  // True when input i (a row index of the problem) was given, with any value, null included.
  bool has(int i) const { return slot_[static_cast<std::size_t>(i)] != nullptr; }
  // A required number, checked against its row's range; on failure records the error and
  // returns 0 (callers check failed() before using it).
  double number(int i);
  // An optional number: the row's default (or fallback) when absent.
  double numberOr(int i, double fallback);
  bool flag(int i, bool fallback);
  std::string choice(int i, std::string_view fallback);
  std::string text(int i);

  const char* key(int i) const { return spec_.inputs[static_cast<std::size_t>(i)].key.c_str(); }
  // The input for messages: its label, then its key in parentheses ("Latitude λ (lat_deg)").
  std::string name(int i) const;

  // Records an error naming input i (the first error wins).
  void fail(int i, std::string message);
  void failGeneral(std::string message);

  // The constants of this solve, from the preset, body and overrides and the problem's needs;
  // atLatitude places the ellipsoid radius for a problem with a site.
  Constants constants();
  Constants constantsAtLatitude(double latGcDeg);
  // The same about a problem's own central body when the input body is not given ("sun" for the
  // heliocentric problems), so that the constants a result reports are those it used.
  Constants constantsAround(const char* defaultBody);

  // Building the solution.
  void out(const char* key, double value);
  // A worked step from its template (core/catalog/template.hpp; core/catalog/problems/README.md, "Writing a
  // step"): the formula, and the substitution with `slots` in its symbols' places, in the order
  // the substitution first names them. The unit is the glossary's for the step's symbol, or `unit`.
  void step(const char* title, const char* tmpl, std::initializer_list<double> slots, double value,
            const char* output = nullptr, const char* unit = nullptr);
  // The same with the slots' numbers in a vector (a sum's terms, one group a stage).
  void step(const char* title, const char* tmpl, const std::vector<double>& slots, double value, const char* output = nullptr,
            const char* unit = nullptr);
  // A step whose substitution is its value alone (core/catalog/template.hpp, writeStepValue).
  void stepValue(const char* title, const char* tmpl, double value, const char* output = nullptr, const char* unit = nullptr);
  // A table for the last step (an iteration: one row per iterate), cells row by row.
  void table(std::initializer_list<const char*> columns, std::vector<double> cells);
  void warn(std::string text) { sol_.warnings.push_back(std::move(text)); }
  void info(const char* key, const char* value) { sol_.info.emplace_back(key, value); }
  Solution finish();

  // An output already set, or nullptr.
  const double* output(std::string_view key) const { return sol_.output(key); }
  // The row index of a common input.
  int common(Common c) const { return nOwn_ + static_cast<int>(c); }

 private:
  Constants resolve(const double* latGcDeg, const char* defaultBody = "earth");
  void stepFrom(const char* title, StepText&& t, double value, const char* output, const char* unit);
  const ProblemDef& def_;
  const ProblemSpec& spec_;
  const Inputs& inputs_;
  std::vector<const InputValue*> slot_;  // per spec input: the value given, or nullptr
  int nOwn_ = 0;
  Solution sol_;
  bool failed_ = false;
  bool overflowed_ = false;
};

}  // namespace apsis
