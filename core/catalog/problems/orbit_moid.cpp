// orbit.moid: the minimum orbit intersection distance of two confocal ellipses (core/astro/moid.hpp),
// each a catalogue orbit (core/astro/ephemeris.hpp) or given by its elements.
#include <cmath>
#include <string>

#include "angles.hpp"
#include "constants.hpp"
#include "moid.hpp"
#include "shared.hpp"
#include "solar.hpp"
#include "time.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
// Orbit k's rows: orbit1, a1_au, a1_km, e1, i1_deg, raan1_deg, argp1_deg.
#define APSIS_ORBIT_INPUTS(X, k, which) \
  X(orbit##k, choice("Orbit " #k " by name", ephemerisChoices).optional().help("a body of the ephemeris catalogue (a planet at the epoch below), or give the elements")) \
  X(a##k##_au, quantity("Semi-major axis a_" #k, "au").range(1e-6, 1e4).group("a" #k).help(which)) \
  X(a##k##_km, length("Semi-major axis a_" #k).range(1.0, kMaxDistanceKm).group("a" #k).help("or give a" #k " in km, instead of au")) \
  X(e##k, scalar("Eccentricity e_" #k).range(0, 1e6).optional().help("below 1")) \
  X(i##k##_deg, angle("Inclination i_" #k).range(0, 180).byDefault(0).help("to the ecliptic; default 0")) \
  X(raan##k##_deg, angle("Ascending node Ω_" #k).range(-kMaxAngleDeg, kMaxAngleDeg).byDefault(0).help("default 0")) \
  X(argp##k##_deg, angle("Argument of perihelion ω_" #k).range(-kMaxAngleDeg, kMaxAngleDeg).byDefault(0).help("default 0"))
#define APSIS_INPUTS(X) \
  APSIS_ORBIT_INPUTS(X, 1, "first orbit's size") \
  APSIS_ORBIT_INPUTS(X, 2, "second orbit's size") \
  X(jd, julianDate("Epoch of both orbits").range(2299160.5, 5373484.5).optional().group("epoch") \
          .help("Julian date (TDB); default: a named comet's or asteroid's epoch, else J2000")) \
  X(utc, text("Epoch as a calendar date").optional().group("epoch").help("ISO 8601 (1968-01-20), taken as TT; instead of jd"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS
#undef APSIS_ORBIT_INPUTS

const OutRow kOut[] = {
    {"moid_km", "MOID d", "km", "length", 0}, {"moid_au", "MOID in au", "au", "none", 7},
    {"nu1_deg", "True anomaly ν_1 of the closest point", "deg", "angle", 4}, {"nu2_deg", "True anomaly ν_2 of the closest point", "deg", "angle", 4},
    {"x1_km", "X_1", "km", "length", 0}, {"y1_km", "Y_1", "km", "length", 0}, {"z1_km", "Z_1", "km", "length", 0},
    {"x2_km", "X_2", "km", "length", 0}, {"y2_km", "Y_2", "km", "length", 0}, {"z2_km", "Z_2", "km", "length", 0},
    {"r1_km", "Radius r_1 at ν_1", "km", "length", 0}, {"r2_km", "Radius r_2 at ν_2", "km", "length", 0},
    {"epoch_jd", "Epoch of both orbits", "d", "none", 1},
};

const OrbitRows kRows[2] = {{in::orbit1, in::a1_au, in::a1_km, in::e1, in::i1_deg, in::raan1_deg, in::argp1_deg},
                            {in::orbit2, in::a2_au, in::a2_km, in::e2, in::i2_deg, in::raan2_deg, in::argp2_deg}};

// The row a kernel error names ("a1", "e2", "i1", ...).
int rowOf(const char* input, const OrbitRead o[2]) {
  const std::string s = input;
  const int k = s.back() == '2' ? 1 : 0;
  const OrbitRows& r = kRows[k];
  if (o[k].body != nullptr) return r.name;
  if (s[0] == 'a' && s.rfind("argp", 0) != 0) return o[k].sizeRow;
  if (s[0] == 'e') return r.e;
  if (s[0] == 'i') return r.i_deg;
  if (s.rfind("raan", 0) == 0) return r.raan_deg;
  return r.argp_deg;
}

// The small body a row names (a comet or an asteroid of the catalogue), or nullptr.
const EphemerisBody* smallBodyNamed(Request& q, int row) {
  if (!q.has(row)) return nullptr;
  const EphemerisBody* b = findEphemerisBody(q.choice(row, ""));
  return b != nullptr && b->kind == EphemerisKind::SmallBody ? b : nullptr;
}

// One epoch for both orbits. A catalogue comet's or asteroid's elements are those of its JPL
// solution's epoch (core/astro/ephemeris.hpp), so a planet beside it takes Standish's elements at
// that epoch too; jd or utc sets another date for the planets; with no small body named, J2000.
// The page's 3D view and orbit table call the problem the same way, so all give one MOID.
void solve(Request& q) {
  if (q.has(in::jd) && q.has(in::utc)) { q.fail(in::utc, "give jd or utc, not both"); return; }
  const EphemerisBody* small[2] = {smallBodyNamed(q, in::orbit1), smallBodyNamed(q, in::orbit2)};
  if (q.failed()) return;
  const EphemerisBody* dated = small[0] != nullptr ? small[0] : small[1];
  double jd = dated != nullptr ? dated->elements.jd : kJ2000Jd;
  const int dateRow = q.has(in::utc) ? in::utc : in::jd;
  if (q.has(in::utc)) {
    const std::string text = q.text(in::utc);
    if (q.failed()) return;
    const ParsedUtc p = parseUtc(text);
    if (!p.ok) { q.fail(in::utc, "utc: " + p.error); return; }
    jd = p.jd.value();
  } else if (q.has(in::jd)) {
    jd = q.number(in::jd);
    if (q.failed()) return;
  }
  OrbitRead o[2];
  for (int k = 0; k < 2; ++k) {
    o[k] = readOrbit(q, kRows[k], jd, dateRow);
    if (q.failed()) return;
  }
  q.out("epoch_jd", jd);
  const bool planetNamed = (o[0].body != nullptr && small[0] == nullptr) || (o[1].body != nullptr && small[1] == nullptr);
  for (const EphemerisBody* b : small)
    if (b != nullptr && planetNamed && b->elements.jd != jd)
      q.warn(say("$'s elements are those of its epoch, JD # ($), and the planets' are of JD # ($): the two orbits are of different dates.",
                 {b->elements.jd, jd}, {std::string(b->label).c_str(), calendarDate(b->elements.jd).c_str(), calendarDate(jd).c_str()}));
  if (small[0] != nullptr && small[1] != nullptr && small[0]->elements.jd != small[1]->elements.jd)
    q.warn(say("$ and $ are each at the epoch of its own solution, JD # and JD #.", {small[0]->elements.jd, small[1]->elements.jd},
               {std::string(small[0]->label).c_str(), std::string(small[1]->label).c_str()}));
  if (dated != nullptr && planetNamed && dated->elements.jd == jd)
    q.warn(say("Both orbits are of JD # ($), the epoch of $'s solution: the planets' elements are Standish's at that date.",
               {jd}, {calendarDate(jd).c_str(), std::string(dated->label).c_str()}));
  // Heliocentric unless body says otherwise (the MOID needs no mu: only the perihelion check
  // uses the body, its radius).
  const Constants c = q.constantsAround("sun");
  if (q.failed()) return;
  const double radius = c.radius;
  for (int k = 0; k < 2; ++k) {
    const double rp = periapsisFromA(o[k].el.a, o[k].el.e);
    if (rp < radius)
      q.warn(say("Orbit # comes within # km of the centre, inside $ (radius # km): the MOID is still computed.",
                 {double(k + 1), rp, radius}, {theBody(c).c_str()}));
  }
  const MoidResult m = moid({o[0].el.a, o[0].el.e, o[0].el.i, o[0].el.raan, o[0].el.argp},
                            {o[1].el.a, o[1].el.e, o[1].el.i, o[1].el.raan, o[1].el.argp});
  if (!m.ok) { q.fail(rowOf(m.input, o), m.message); return; }
  for (int k = 0; k < 2; ++k)
    if (o[k].body != nullptr) {
      const std::string what = std::string(o[k].body->label) + ": " + std::string(o[k].body->citation);
      q.info(k == 0 ? "orbit1" : "orbit2", what.c_str());
    }
  const double nu[2] = {m.nu1, m.nu2};
  const Eigen::Vector3d* pos[2] = {&m.r1, &m.r2};
  static const char* const kKeys[2][3] = {{"x1_km", "y1_km", "z1_km"}, {"x2_km", "y2_km", "z2_km"}};
  q.out("nu1_deg", m.nu1 * kRad);
  q.out("nu2_deg", m.nu2 * kRad);
  for (int k = 0; k < 2; ++k) {
    const EphemerisElements& el = o[k].el;
    const double p = semiLatusRectum(el.a, el.e), r = radiusAt(p, el.e, std::cos(nu[k]));
    q.step(k == 0 ? "Radius of the closest point on orbit 1" : "Radius of the closest point on orbit 2",
           k == 0 ? "r_1 = \\frac{a_1 (1 - e_1^2)}{1 + e_1 \\cos\\nu_1}" : "r_2 = \\frac{a_2 (1 - e_2^2)}{1 + e_2 \\cos\\nu_2}", {el.a, el.e, nu[k] * kRad}, r,
           k == 0 ? "r1_km" : "r2_km");
    positionSteps(q, k + 1, el, nu[k], r, *pos[k], "km", kKeys[k]);
  }
  const Eigen::Vector3d& a = m.r1;
  const Eigen::Vector3d& b = m.r2;
  q.step("Minimum distance between the orbits (MOID)", "d = \\sqrt{(X_1 - X_2)^2 + (Y_1 - Y_2)^2 + (Z_1 - Z_2)^2}",
         {a.x(), b.x(), a.y(), b.y(), a.z(), b.z()}, m.distance, "moid_km");
  q.step("MOID in astronomical units", "d_{au} = \\frac{d}{149597870.7\\ \\mathrm{km}}", {m.distance}, m.distance / kAuKm, "moid_au");
}

}  // namespace

extern const ProblemDef kOrbitMoid = {
    "orbit.moid", "Closest approach of two orbits (MOID)", "orbits",
    "The minimum distance between two orbits around the Sun, wherever the bodies are, and the two closest points.",
    "Each orbit: a name (orbit1, orbit2) or a1_au|a1_km, e1, i1_deg, raan1_deg, argp1_deg; jd|utc dates the planets (default: the epoch of a named comet or asteroid, else J2000).",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // AAE 251 Assignment 3, Question 4 with the comet's real orbit (JPL SBDB, solution JPL#75).
    "orbit1=earth orbit2=halley",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
