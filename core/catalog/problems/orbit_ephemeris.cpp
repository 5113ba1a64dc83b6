// orbit.ephemeris: where a catalogue body (core/astro/ephemeris.hpp) or an orbit given by its elements
// is at an instant, by two-body motion: mean anomaly, Kepler's equation, the ecliptic position,
// the speed, the distance to the Earth and the next perihelion.
#include <cmath>
#include <string>

#include "angles.hpp"
#include "constants.hpp"
#include "kepler.hpp"
#include "time.hpp"
#include "shared.hpp"
#include "solar.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
#define APSIS_INPUTS(X) \
  X(orbit, choice("Body by name", ephemerisChoices).optional().help("planets by Standish's Table 1, small bodies from their JPL solution; or give the elements")) \
  X(a_au, quantity("Semi-major axis a", "au").range(1e-6, 1e4).group("a").help("the orbit's size")) \
  X(a_km, length("Semi-major axis a").range(1.0, kMaxDistanceKm).group("a").help("or give a in km, instead of au")) \
  X(e, scalar("Eccentricity e").range(0, 1e6).optional().help("below 1")) \
  X(i_deg, angle("Inclination i").range(0, 180).byDefault(0).help("to the ecliptic; default 0")) \
  X(raan_deg, angle("Ascending node Ω").range(-kMaxAngleDeg, kMaxAngleDeg).byDefault(0).help("default 0")) \
  X(argp_deg, angle("Argument of perihelion ω").range(-kMaxAngleDeg, kMaxAngleDeg).byDefault(0).help("default 0")) \
  X(tp_jd, julianDate("Time of perihelion").range(0, 1e7).group("phase").help("Julian date (TDB)")) \
  X(M0_deg, angle("Mean anomaly M_0 at epoch_jd").range(-kMaxAngleDeg, kMaxAngleDeg).group("phase").help("instead of tp_jd")) \
  X(epoch_jd, julianDate("Epoch of M0").range(0, 1e7).optional().help("Julian date (TDB)")) \
  X(utc, text("Instant").group("instant").help("ISO 8601, taken as TT: 1986-04-11")) \
  X(jd, julianDate("Julian date (TDB)").range(2299160.5, 5373484.5).group("instant").help("instead of the instant"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"x_au", "X (ecliptic J2000)", "au", "none", 6}, {"y_au", "Y (ecliptic J2000)", "au", "none", 6},
    {"z_au", "Z (ecliptic J2000)", "au", "none", 6}, {"r_au", "Distance from the Sun r", "au", "none", 6},
    {"M_deg", "Mean anomaly M", "deg", "angle", 4}, {"E_deg", "Eccentric anomaly E", "deg", "angle", 4},
    {"nu_deg", "True anomaly ν", "deg", "angle", 4}, {"v_kms", "Speed v", "km/s", "speed", 4},
    {"dist_earth_au", "Distance from the Earth", "au", "none", 6}, {"tp_next_jd", "Next perihelion", "d", "none", 3},
    {"jd", "Julian date (TDB)", "d", "none", 5}, {"n_rads", "Mean motion n", "rad/s", "rate", 12},
};

constexpr double kDay = 86400.0;

void solve(Request& q) {
  // The instant.
  const bool hasUtc = q.has(in::utc), hasJd = q.has(in::jd);
  if (hasUtc == hasJd) {
    q.fail(hasUtc ? in::jd : in::utc, hasUtc ? "give utc or jd, not both" : "give the instant: utc (ISO 8601, such as 1986-04-11) or jd");
    return;
  }
  double t = 0;
  if (hasUtc) {
    const std::string text = q.text(in::utc);
    if (q.failed()) return;
    const ParsedUtc p = parseUtc(text);
    if (!p.ok) { q.fail(in::utc, "utc: " + p.error); return; }
    t = p.jd.value();
    q.warn("utc is taken as TT (TDB): the ≈ 69 s between them is far below a two-body model's own error.");
  } else {
    t = q.number(in::jd);
  }
  if (q.failed()) return;
  const int instantRow = hasUtc ? in::utc : in::jd;
  for (int k : {in::tp_jd, in::M0_deg, in::epoch_jd})
    if (q.has(k)) (void)q.number(k);
  if (q.failed()) return;
  const OrbitRead o = readOrbit(q, {in::orbit, in::a_au, in::a_km, in::e, in::i_deg, in::raan_deg, in::argp_deg}, t, instantRow);
  if (q.failed()) return;
  const bool named = o.body != nullptr;
  const bool hasTp = q.has(in::tp_jd), hasM0 = q.has(in::M0_deg), hasEpoch = q.has(in::epoch_jd);
  if (named && (hasTp || hasM0 || hasEpoch)) {
    q.fail(in::orbit, say("orbit names a catalogue body, whose epoch and mean anomaly come from the catalogue: leave out $ or orbit",
                          {}, {hasTp ? "tp_jd" : hasM0 ? "M0_deg" : "epoch_jd"}));
    return;
  }
  // The body is the Sun; mu only for elements of one's own.
  const bool bodyGiven = q.has(q.common(Common::body));
  const Constants c = q.constantsAround("sun");
  if (q.failed()) return;
  if (bodyGiven && c.body->id != "sun") {
    q.fail(q.common(Common::body), "orbit.ephemeris is about orbits around the Sun (heliocentric ecliptic J2000): leave body out or give sun");
    return;
  }
  EphemerisElements el0{};  // at its epoch
  EphemerisState s;
  if (named) {
    el0 = o.body->elements;
    s = heliocentricState(o.body->id, t);
  } else {
    if (hasTp && hasM0) { q.fail(in::M0_deg, "give tp_jd (the time of perihelion) or M0_deg with epoch_jd, not both"); return; }
    if (!hasTp && !hasM0) { q.fail(hasEpoch ? in::M0_deg : in::tp_jd, "give the time of perihelion tp_jd, or the mean anomaly M0_deg at epoch_jd"); return; }
    if (hasTp && hasEpoch) { q.fail(in::epoch_jd, "epoch_jd dates M0_deg: with tp_jd (where M = 0) leave it out"); return; }
    if (hasM0 && !hasEpoch) { q.fail(in::epoch_jd, "M0_deg needs its date: give epoch_jd (a Julian date)"); return; }
    el0 = o.el;
    if (hasTp) { el0.jd = q.number(in::tp_jd); el0.M = 0.0; }
    else { el0.M = wrap360(q.number(in::M0_deg)) * kDeg; el0.jd = q.number(in::epoch_jd); }
    if (q.failed()) return;
    const double mu = c.mu;
    el0.n = meanMotion(el0.a, mu);
    if (!(el0.n > 0) || !std::isfinite(el0.n)) { q.fail(o.sizeRow, "the orbit is too large or too small for a mean motion: check the semi-major axis"); return; }
    q.step("Mean motion", "n = \\sqrt{\\frac{\\mu}{a^3}}", {mu, el0.a}, el0.n, "n_rads");
    s = keplerianState(el0, t);
  }
  if (!s.ok) {
    const std::string bad = s.input != nullptr ? s.input : "";
    const int row = bad == "e" ? in::e : bad == "i" ? in::i_deg : bad == "jd" ? instantRow
                  : bad == "epoch_jd" ? (hasTp ? in::tp_jd : in::epoch_jd) : named ? in::orbit : o.sizeRow;
    q.fail(row, s.message != nullptr ? s.message : "these elements give no position");
    return;
  }
  // The elements at t (a planet's change with the date; a small body's stay those of its epoch).
  const EphemerisElements el = named && o.body->kind == EphemerisKind::Planet ? o.el : el0;
  q.out("jd", t);
  if (named) q.out("n_rads", el0.n);
  q.step("Mean anomaly", "M = M_0 + n (JD - JD_0)\\perday\\todeg", {el0.M * kRad, el0.n, t, el0.jd}, s.M * kRad, "M_deg");
  q.step("Eccentric anomaly (Kepler's equation)", "[E] M = E - e \\sin E", {s.M * kRad, el.e}, s.E * kRad, "E_deg");
  q.step("True anomaly", "[\\nu] \\tan\\frac{\\nu}{2} = \\sqrt{\\frac{1 + e}{1 - e}} \\tan\\frac{E}{2}", {el.e, s.E * kRad}, s.nu * kRad, "nu_deg");
  const double aAu = el.a / kAuKm, r = radiusFromEccentric(aAu, el.e, std::cos(s.E));
  q.step("Distance from the Sun (in au)", "r = a (1 - e \\cos E)", {aAu, el.e, s.E * kRad}, r, "r_au", "au");
  static const char* const kKeys[3] = {"x_au", "y_au", "z_au"};
  const Eigen::Vector3d pos = s.r / kAuKm;
  positionSteps(q, 0, el, s.nu, r, pos, "au", kKeys);
  const double mu = el0.n * el0.n * el.a * el.a * el.a;  // the two-body mu of the motion (Kepler's third law)
  q.step("Speed (vis-viva, r and a in km)", "v = \\sqrt{\\mu \\left(\\frac{2}{r} - \\frac{1}{a}\\right)}", {mu, r * kAuKm, el.a}, s.v.norm(), "v_kms");
  const EphemerisState earth = heliocentricState("earth", t);
  if (earth.ok) {
    const Eigen::Vector3d E = earth.r / kAuKm;
    q.step("Distance from the Earth", "d_E = \\sqrt{(X - X_E)^2 + (Y - Y_E)^2 + (Z - Z_E)^2}", {pos.x(), E.x(), pos.y(), E.y(), pos.z(), E.z()},
           (pos - E).norm(), "dist_earth_au");
  }
  if (s.M == 0.0)
    q.step("Next perihelion (the body is at perihelion)", "JD_p = JD", {t}, s.tpNextJd, "tp_next_jd");
  else
    q.step("Next perihelion", "JD_p = JD + \\frac{360^\\circ - M}{n}\\torad\\todays", {t, s.M * kRad, el0.n}, s.tpNextJd, "tp_next_jd");
  // What the model leaves out.
  if (!(t >= kTable1FirstJd && t < kTable1EndJd) && !(named && o.body->kind == EphemerisKind::Planet))
    q.warn(say("The Earth's position (for dist_earth_au) comes from Standish's Table 1, valid 1800–2050: JD # is outside it.", {t}));
  if (named && o.body->kind == EphemerisKind::SmallBody) {
    if (std::string(o.body->label).find("P/") != std::string::npos) {
      // Halley's first two-body perihelion after 2060-01-01 (JD 2473459.5): the 2061 return.
      const EphemerisBody* h = findEphemerisBody("halley");
      const std::string model = calendarDate(nextPeriapsisJd(h->elements, 2473459.5));
      q.warn("Two-body propagation drifts from JPL's prediction over decades: for Halley's 2061 return, JPL predicts perihelion on "
             "2061-07-28; this model gives " + model + ".");
    } else if (s.outsideValidity) {
      q.warn("The instant is more than one revolution from the orbit solution's epoch: the planets' pull, left out here, grows with time.");
    }
  }
}

}  // namespace

extern const ProblemDef kOrbitEphemeris = {
    "orbit.ephemeris", "Position of a planet or comet at a date", "orbits",
    "Where a body is on its orbit around the Sun at an instant, by two-body motion, its distance from the Earth and its next "
    "perihelion.",
    "Give orbit (a name) or a_au|a_km, e, i_deg, raan_deg, argp_deg with tp_jd or M0_deg and epoch_jd; and utc or jd.",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Halley's comet near its closest approach to the Earth in 1986.
    "orbit=halley utc=1986-04-11",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
