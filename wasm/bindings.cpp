// embind bindings: only binds. Every function takes and returns plain values; errors travel as
// values inside the wire JSON of the solution, never as exceptions (the module is built with
// -fno-exceptions). Bulk arrays leave as typed-array views that the facade copies at once.
// Built three ways (CMakeLists.txt): whole (apsis_single, for Node and the CLI); with
// APSIS_SOLAR_ELSEWHERE, the page's first module, without the solar kernels and solvers; with
// APSIS_SOLAR_ONLY, its second: the solar-system problems' solves and the solar kernels alone.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>
#include <vector>

#include "catalogue.hpp"
#include "wire.hpp"
#include "launch.hpp"
#include "elements.hpp"
#include "kepler.hpp"
#include "sampling.hpp"
#include "propagate.hpp"
#include "lambert.hpp"
#include "ephemeris.hpp"
#include "angles.hpp"
#include <cmath>
#include "constants.hpp"
#include "groundtrack.hpp"
#include "interplanetary.hpp"

using emscripten::val;

namespace {

// One buffer per result kind; the facade slices the view before the next call.
std::vector<double>& buffer() {
  static std::vector<double> b;
  return b;
}

// A solve, its inputs as arrays (wasm/wire.hpp inputsFromWire: the keys and texts, one kind
// letter per input, the numbers): the solution as wire JSON, its numbers waiting in buffer()
// for solveNumbers() (bufferView). The text stays in wasm memory as UTF-8 bytes for the facade
// to decode with one TextDecoder.decode: embind's std::string result scans every byte in a JS
// loop (for embedded NULs) before decoding, a tenth of a calc.solve (node --cpu-prof).
val solveWire(const std::string& id, const val& strings, const std::string& kinds, const val& numbers) {
  const apsis::WireInputs in = apsis::inputsFromWire(emscripten::vecFromJSArray<std::string>(strings), kinds,
                                                     emscripten::convertJSArrayToNumberVector<double>(numbers));
  buffer().clear();
  static std::string text;
  if (in.ok) {
    text = apsis::solutionToWire(apsis::solve(id, in.inputs), &buffer());
  } else {
    apsis::Solution s;
    s.ok = false;
    s.errorMessage = "the inputs are not readable: " + in.error;
    text = apsis::solutionToWire(s, &buffer());
  }
  return val(emscripten::typed_memory_view(text.size(), reinterpret_cast<const unsigned char*>(text.data())));
}
// Whether this module has the solver of problem id (the page's first module lacks the solar ones).
bool solvesHere(const std::string& id) { return apsis::solvesHere(id); }
// The schema texts in the same wire format (numbers wait in buffer()).
template <std::string (*F)(std::vector<double>*)>
std::string wire() {
  buffer().clear();
  return F(&buffer());
}

// A view of buffer() (the last solve's numbers, or a kernel's result).
val bufferView() { return val(emscripten::typed_memory_view(buffer().size(), buffer().data())); }

val view(std::vector<double> data) {
  buffer() = std::move(data);
  return bufferView();
}

// The batched kernels' inputs and output in storage kept from call to call: a vector sized
// afresh each call zero-fills megabytes that are overwritten at once (and emmalloc frees and
// re-takes them), which under Node cost more than some of the kernels themselves. resize()
// writes nothing when the size is the one of the last call.
const std::vector<double>& input(int slot, const val& a) {
  static std::vector<double> in[3];
  std::vector<double>& v = in[slot];
  const std::size_t l = a["length"].as<std::size_t>();
  v.resize(l);
  val(emscripten::typed_memory_view(l, v.data())).call<void>("set", a);
  return v;
}
double* output(std::size_t n) {
  buffer().resize(n);
  return buffer().data();
}
val sampleOrbit(double p, double e, int n, double rMax) {
  apsis::sampleOrbit(p, e, n, rMax, buffer());
  return bufferView();
}
val inclinationCurve(double lat, int n) { return view(apsis::inclinationCurve(lat, n)); }

std::vector<double> fromJs(const val& a) { return emscripten::convertJSArrayToNumberVector<double>(a); }

val keplerE(const val& M, const val& e) {
  const std::vector<double>& m = input(0, M);
  const std::vector<double>& ecc = input(1, e);
  const std::size_t n = m.size() < ecc.size() ? m.size() : ecc.size();
  apsis::eccentricFromMeanBatch(m.data(), ecc.data(), output(n), n);
  return bufferView();
}
val keplerF(const val& Mh, const val& e) {
  const std::vector<double>& m = input(0, Mh);
  const std::vector<double>& ecc = input(1, e);
  const std::size_t n = m.size() < ecc.size() ? m.size() : ecc.size();
  apsis::hyperbolicFromMeanBatch(m.data(), ecc.data(), output(n), n);
  return bufferView();
}
val rv2coe(const val& states, double mu) {
  const std::vector<double>& s = input(0, states);
  apsis::stateToElementsBatch(s.data(), mu, output(s.size() / 6 * 6), s.size() / 6);
  return bufferView();
}
val coe2rv(const val& elements, double mu) {
  const std::vector<double>& el = input(0, elements);
  apsis::elementsToStateBatch(el.data(), mu, output(el.size() / 6 * 6), el.size() / 6);
  return bufferView();
}
// Batched propagation and Lambert: n rows in, n rows out; a failed row is zeros (core headers).
val propagateStates(const val& states, const val& dts, double mu) {
  const std::vector<double>& s = input(0, states);
  const std::vector<double>& t = input(1, dts);
  const std::size_t n = s.size() / 6 < t.size() ? s.size() / 6 : t.size();
  apsis::propagateBatch(s.data(), t.data(), mu, output(6 * n), n);
  return bufferView();
}
val lambertBatch(const val& r1s, const val& r2s, const val& tofs, double mu, int revs, bool prograde, bool lowPath) {
  const std::vector<double>& a = input(0, r1s);
  const std::vector<double>& b = input(1, r2s);
  const std::vector<double>& t = input(2, tofs);
  std::size_t n = a.size() / 3 < b.size() / 3 ? a.size() / 3 : b.size() / 3;
  if (t.size() < n) n = t.size();
  apsis::lambertBatch(a.data(), b.data(), t.data(), mu, output(6 * n), n, revs < 0 ? 0 : revs, prograde, lowPath);
  return bufferView();
}
#ifndef APSIS_SOLAR_ELSEWHERE
// The porkchop grid (core/astro/interplanetary.hpp): c3, vinf, dv and tof, each dep x arr
// row-major by departure, one after the other in one buffer; "input" names the bad input ("" when ok).
val porkchopGrid(const std::string& from, const std::string& to, const val& depJd, const val& arrJd, double alt1, double alt2) {
  const std::vector<double>& d = input(0, depJd);
  const std::vector<double>& a = input(1, arrJd);
  const std::size_t n = d.size() * a.size();
  double* o = output(4 * n);
  const apsis::PorkchopSpec spec{apsis::findPlanet(from), apsis::findPlanet(to), alt1, alt2};
  const apsis::PorkchopStatus s = apsis::porkchopGrid(spec, d.data(), d.size(), a.data(), a.size(), o, o + n, o + 2 * n, o + 3 * n);
  val r = val::object();
  r.set("input", s.ok ? "" : s.input);
  r.set("message", s.ok ? "" : s.message);
  r.set("outside", s.outsideValidity);
  r.set("data", bufferView());
  return r;
}
#endif
// Ground track (core/astro/groundtrack.hpp): 4 numbers (t s, lat rad, lon rad, r km) per point, then
// the same for the ticks every tickS seconds; "input" names the bad input ("" when ok).
val groundTrack(const val& state, double thetaG0, double omega, double mu, double duration, int n, double tickS) {
  const std::vector<double> s = fromJs(state);
  std::vector<double> out;
  val o = val::object();
  std::string bad = "r";
  if (s.size() == 6) {
    const Eigen::Vector3d r(s[0], s[1], s[2]), v(s[3], s[4], s[5]);
    const apsis::GroundTrack g = apsis::groundTrack(r, v, thetaG0, omega, mu, duration, n);
    bad = apsis::trackStatusInput(g.status);
    std::vector<double> ticks = apsis::trackTickTimes(duration, tickS);
    const apsis::GroundTrack k = ticks.empty() ? apsis::GroundTrack{} : apsis::groundTrackAt(r, v, thetaG0, omega, mu, ticks);
    for (const auto* pts : {&g.points, &k.points})
      for (const apsis::TrackPoint& p : *pts) out.insert(out.end(), {p.tS, p.latRad, p.lonRad, p.rKm});
    o.set("n", static_cast<int>(g.points.size()));
  }
  o.set("input", bad);
  o.set("data", view(std::move(out)));
  return o;
}
// Single-case kernels whose small results cross as value_objects.
apsis::Azimuths launchAzimuths(double latDeg, double incDeg) { return apsis::azimuthsForInclination(latDeg, incDeg); }
apsis::Elements elementsFromState(double rx, double ry, double rz, double vx, double vy, double vz, double mu) {
  return apsis::stateToElements(Eigen::Vector3d(rx, ry, rz), Eigen::Vector3d(vx, vy, vz), mu).el;
}

#ifndef APSIS_SOLAR_ELSEWHERE
// The solar view (web/solar3d.mjs), one call per frame: heliocentric ecliptic J2000 in au, from
// core/astro/ephemeris.hpp. A body or date the core refuses gives NaN (or an empty path).
// n points of the orbit of body id with its elements at jd, at equal steps of eccentric anomaly
// (M = E - e sin E, Curtis 4th ed. eq. 3.14), so a comet's perihelion is not cut short.
val solarOrbit(const std::string& id, double jd, int n) {
  const apsis::EphemerisElementsResult r = apsis::ephemerisElements(id, jd);
  std::vector<double> out;
  for (int k = 0; r.ok && k < n; k++) {
    apsis::EphemerisElements el = r.elements;
    const double E = apsis::kTwoPi * k / n;
    el.M = E - el.e * std::sin(E);
    const apsis::EphemerisState s = apsis::keplerianState(el, el.jd);
    for (int j = 0; j < 3; j++) out.push_back(s.r[j] / apsis::kAuKm);
  }
  return view(std::move(out));
}
// The elements of body id at jd: [a au, e, i, raan, argp, M deg, epoch JD (TDB) of the
// solution], empty for an unknown name.
val solarElements(const std::string& id, double jd) {
  const apsis::EphemerisElementsResult r = apsis::ephemerisElements(id, jd);
  const apsis::EphemerisBody* b = apsis::findEphemerisBody(id);
  if (!r.ok || b == nullptr) return view({});
  const apsis::EphemerisElements& el = r.elements;
  const double d = apsis::kRad;
  return view({el.a / apsis::kAuKm, el.e, el.i * d, el.raan * d, el.argp * d, el.M * d, b->epoch_jd});
}
// The positions of the bodies named in ids (comma-separated) at jd: 3 numbers each.
val solarPositions(const std::string& ids, double jd) {
  std::vector<double> out;
  for (std::size_t b = 0; b <= ids.size();) {
    std::size_t e = ids.find(',', b);
    if (e == std::string::npos) e = ids.size();
    const apsis::EphemerisState s = apsis::heliocentricState(std::string_view(ids).substr(b, e - b), jd);
    for (int j = 0; j < 3; j++) out.push_back(s.ok ? s.r[j] / apsis::kAuKm : NAN);
    b = e + 1;
  }
  return view(std::move(out));
}
// The distance from the Earth(-Moon barycentre) to body id at each of jds, as orbit.ephemeris's
// dist_earth_au.
val earthDistances(const std::string& id, const val& jds) {
  std::vector<double> out = fromJs(jds);
  for (double& t : out) {
    const apsis::EphemerisState s = apsis::heliocentricState(id, t), e = apsis::heliocentricState("earth", t);
    t = s.ok && e.ok ? (s.r - e.r).norm() / apsis::kAuKm : NAN;
  }
  return view(std::move(out));
}
#endif

}  // namespace

EMSCRIPTEN_BINDINGS(apsis) {
  emscripten::function("solveWire", &solveWire);
  emscripten::function("solveNumbers", &bufferView);
  emscripten::function("solvesHere", &solvesHere);
#ifndef APSIS_SOLAR_ONLY
  emscripten::value_object<apsis::Azimuths>("Azimuths")
      .field("ascending", &apsis::Azimuths::ascending)
      .field("descending", &apsis::Azimuths::descending);
  emscripten::value_object<apsis::VelocityTriangle>("VelocityTriangle")
      .field("dv", &apsis::VelocityTriangle::dv)
      .field("dvFixed", &apsis::VelocityTriangle::dvFixed)
      .field("azGround", &apsis::VelocityTriangle::azGround)
      .field("dvEast", &apsis::VelocityTriangle::dvEast)
      .field("dvNorth", &apsis::VelocityTriangle::dvNorth);
  emscripten::value_object<apsis::Elements>("Elements")
      .field("p", &apsis::Elements::p)
      .field("e", &apsis::Elements::e)
      .field("i", &apsis::Elements::i)
      .field("raan", &apsis::Elements::raan)
      .field("argp", &apsis::Elements::argp)
      .field("nu", &apsis::Elements::nu);
  emscripten::function("launchAzimuths", &launchAzimuths);
  emscripten::function("velocityTriangle", &apsis::velocityTriangle);
  emscripten::function("elementsFromState", &elementsFromState);
  emscripten::function("problemsJson", &wire<apsis::problemsToJson>);
  emscripten::function("sitesJson", &wire<apsis::sitesToJson>);
  emscripten::function("orbitsJson", &wire<apsis::orbitsToJson>);
  emscripten::function("presetsJson", &wire<apsis::presetsToJson>);
  emscripten::function("bodiesJson", &wire<apsis::bodiesToJson>);
  emscripten::function("unitsJson", &wire<apsis::unitsToJson>);
  emscripten::function("glossaryJson", &wire<apsis::glossaryToJson>);
  emscripten::function("sampleOrbit", &sampleOrbit);
  emscripten::function("inclinationCurve", &inclinationCurve);
  emscripten::function("keplerE", &keplerE);
  emscripten::function("keplerF", &keplerF);
  emscripten::function("rv2coe", &rv2coe);
  emscripten::function("coe2rv", &coe2rv);
  emscripten::function("propagateStates", &propagateStates);
  emscripten::function("lambertBatch", &lambertBatch);
  emscripten::function("groundTrack", &groundTrack);
#else
  // The second module's schema text, to check that it lists its problems as the first does.
  emscripten::function("problemsJson", &wire<apsis::problemsToJson>);
#endif
#ifndef APSIS_SOLAR_ELSEWHERE
  emscripten::function("solarOrbit", &solarOrbit);
  emscripten::function("solarPositions", &solarPositions);
  emscripten::function("solarElements", &solarElements);
  emscripten::function("earthDistances", &earthDistances);
  emscripten::function("porkchopGrid", &porkchopGrid);
#endif
}
