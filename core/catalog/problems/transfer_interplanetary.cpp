// transfer.interplanetary: the Hohmann transfer from one planet to another between circular
// coplanar orbits of Standish's Table 1 radii, the departure hyperbola from a parking orbit and,
// with alt2_km, the capture burn at the target (core/astro/interplanetary.hpp; Curtis 2014
// sec. 8.2-8.7: eqs. 8.2-8.4 for the excess speeds, 8.10 the synodic period, 8.13 the phase angle).
#include <cmath>
#include <string>

#include "angles.hpp"
#include "hyperbola_steps.hpp"
#include "shared.hpp"
#include "solar.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
#define APSIS_INPUTS(X) \
  X(from, choice("Departure planet", APSIS_PLANETS_EARTH_FIRST).byDefault().help("the planet whose orbit the transfer leaves")) \
  X(to, choice("Target planet", APSIS_PLANETS).help("the planet whose orbit the transfer reaches")) \
  X(alt1_km, length("Parking orbit altitude h_1").range(0, kMaxDistanceKm).byDefault(300).help("circular, at the departure planet")) \
  X(alt2_km, length("Capture periapsis altitude h_2").range(0, kMaxDistanceKm).optional().help("at the target; without it, no capture burn")) \
  X(e2, scalar("Capture orbit eccentricity e_cap").range(0, 1e6).byDefault(0).help("0 for a circular orbit; below 1"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"r1_km", "Departure orbit radius r_1", "km", "length", 0}, {"r2_km", "Target orbit radius r_2", "km", "length", 0},
    {"vinf_dep_kms", "Excess speed at departure v_∞,1", "km/s", "speed", 4}, {"vinf_arr_kms", "Excess speed at arrival v_∞,2", "km/s", "speed", 4},
    {"c3_km2s2", "Characteristic energy C3", "km^2/s^2", "none", 4}, {"dv_dep_kms", "Departure burn Δv_1", "km/s", "speed", 4},
    {"beta_dep_deg", "Departure hyperbola β_dep", "deg", "angle", 4}, {"dv_arr_kms", "Capture burn Δv_2", "km/s", "speed", 4},
    {"dv_kms", "Total Δv", "km/s", "speed", 4}, {"tof_days", "Transfer time", "d", "none", 2},
    {"phase_deg", "Phase angle (target's lead)", "deg", "angle", 3}, {"synodic_days", "Synodic period", "d", "none", 2},
};

constexpr double kDay = 86400.0;

void solve(Request& q) {
  const Planet* p1 = readPlanet(q, in::from, "earth");
  const Planet* p2 = readPlanet(q, in::to, "");
  const double alt1 = q.numberOr(in::alt1_km, 300.0);
  const bool captured = q.has(in::alt2_km);
  const double alt2 = captured ? q.number(in::alt2_km) : NAN;
  const double e2 = q.numberOr(in::e2, 0.0);
  if (q.failed()) return;
  if (refuseBodyOverrides(q)) return;
  if (p1 == p2) { q.fail(in::to, say("the departure and target planets are both $: there is nothing to transfer", {}, {p1->body->name.data()})); return; }
  if (e2 >= 1.0) { q.fail(in::e2, say("e2 = # is not a closed orbit: a capture orbit must be an ellipse, its eccentricity below 1", {e2})); return; }
  if (q.has(in::e2) && !captured) { q.fail(in::e2, "e2 is the capture orbit's eccentricity: give its periapsis altitude alt2_km too"); return; }
  const InterplanetaryHohmann t = interplanetaryHohmann(*p1, *p2, alt1, alt2, e2);
  if (t.error.status != TransferStatus::ok) {
    q.fail(in::to, t.error.message ? t.error.message : "no transfer between these planets");
    return;
  }
  const double mu = kMuSunEphemeris, R1 = t.r1, R2 = t.r2;
  const std::string n1(p1->body->name), n2(p2->body->name);
  const HohmannTransfer& h = t.helio;
  q.step(("Orbit radius of " + n1 + " (Table 1's a at J2000)").c_str(), "r_1 = a_1", {R1}, R1, "r1_km");
  q.step(("Orbit radius of " + n2 + " (Table 1's a at J2000)").c_str(), "r_2 = a_2", {R2}, R2, "r2_km");
  q.step(("Orbital speed of " + n1).c_str(), "v_{c1} = \\sqrt{\\frac{\\mu_{sun}}{r_1}}", {mu, R1}, h.v1);
  // Outward the transfer leaves at its perihelion and arrives at its aphelion; inward the other
  // way round. The speed at r_1 is vis-viva's with a_t = (r_1 + r_2)/2; at r_2, h = r v.
  const bool up = R2 > R1;
  const double vDep = up ? h.vpT : h.vaT, vArr = up ? h.vaT : h.vpT;
  if (up) {
    q.step("Transfer orbit's speed at departure (its perihelion)", "v_{p,t} = \\sqrt{\\frac{2\\mu_{sun} r_2}{r_1 (r_1 + r_2)}}", {mu, R2, R1}, vDep);
    q.step("Excess speed at departure (Curtis eq. 8.2)", "v_{\\infty,1} = |v_{p,t} - v_{c1}|", {vDep, h.v1}, h.dv1, "vinf_dep_kms");
  } else {
    q.step("Transfer orbit's speed at departure (its aphelion)", "v_{a,t} = \\sqrt{\\frac{2\\mu_{sun} r_2}{r_1 (r_1 + r_2)}}", {mu, R2, R1}, vDep);
    q.step("Excess speed at departure (Curtis eq. 8.2)", "v_{\\infty,1} = |v_{a,t} - v_{c1}|", {vDep, h.v1}, h.dv1, "vinf_dep_kms");
  }
  q.step(("Orbital speed of " + n2).c_str(), "v_{c2} = \\sqrt{\\frac{\\mu_{sun}}{r_2}}", {mu, R2}, h.v2);
  if (up) {
    q.step("Transfer orbit's speed at arrival (its aphelion)", "v_{a,t} = v_{p,t} \\frac{r_1}{r_2}", {vDep, R1, R2}, vArr);
    q.step("Excess speed at arrival", "v_{\\infty,2} = |v_{c2} - v_{a,t}|", {h.v2, vArr}, h.dv2, "vinf_arr_kms");
  } else {
    q.step("Transfer orbit's speed at arrival (its perihelion)", "v_{p,t} = v_{a,t} \\frac{r_1}{r_2}", {vDep, R1, R2}, vArr);
    q.step("Excess speed at arrival", "v_{\\infty,2} = |v_{c2} - v_{p,t}|", {h.v2, vArr}, h.dv2, "vinf_arr_kms");
  }
  q.step("Characteristic energy C3", "C_3 = v_{\\infty,1}^2", {h.dv1}, h.dv1 * h.dv1, "c3_km2s2");
  // The departure leg, around the departure planet.
  const double mu1 = p1->body->mu, mu2 = p2->body->mu;
  q.step(("Parking orbit radius at " + n1).c_str(), "r_{p,dep} = R_{dep} + h_1", {p1->body->radius, alt1}, t.dep.hyp.rp);
  departureSteps(q, Leg::OfTransfer, t.dep, mu1, nullptr, nullptr, "dv_dep_kms");
  q.step("Eccentricity of the departure hyperbola", "e_{dep} = 1 + \\frac{r_{p,dep} v_{\\infty,1}^2}{\\mu_{dep}}", {t.dep.hyp.rp, h.dv1, mu1}, t.dep.hyp.e);
  q.step("Angle β of the departure hyperbola, from the apse line to the asymptote", "\\beta_{dep} = \\cos^{-1}\\frac{1}{e_{dep}}", {t.dep.hyp.e},
         t.dep.hyp.beta * kRad, "beta_dep_deg");
  if (captured) {
    q.step(("Capture periapsis radius at " + n2).c_str(), "r_{p,arr} = R_{arr} + h_2", {p2->body->radius, alt2}, t.cap.hyp.rp);
    captureSteps(q, Leg::OfTransfer, t.cap, e2, mu2, nullptr, nullptr, "dv_arr_kms");
    q.step("Total Δv", "\\Delta v = \\Delta v_1 + \\Delta v_2", {t.dep.dv, t.cap.dv}, t.dv, "dv_kms");
  } else {
    q.out("dv_arr_kms", 0.0);
    q.step("Total Δv (no capture burn)", "\\Delta v = \\Delta v_1", {t.dep.dv}, t.dv, "dv_kms");
  }
  // Timing.
  q.step("Transfer semi-major axis", "a_t = \\frac{r_1 + r_2}{2}", {R1, R2}, h.aT);
  q.step("Transfer time (half the transfer orbit)", "t_{12} = \\pi \\sqrt{\\frac{a_t^3}{\\mu_{sun}}}", {h.aT, mu}, h.tof);
  q.step("Transfer time in days", "t_f = t_{12}\\todays", {h.tof}, h.tof / kDay, "tof_days");
  const double nTo = meanMotion(R2, mu), nFrom = meanMotion(R1, mu);
  q.step(("Mean motion of " + n2).c_str(), "n_2 = \\sqrt{\\frac{\\mu_{sun}}{r_2^3}}", {mu, R2}, nTo);
  q.step(("Phase angle: " + n2 + "'s lead at departure (Curtis eq. 8.13)").c_str(), "\\theta_{ph} = 180^\\circ - n_2 t_{12}\\todeg", {nTo, h.tof},
         h.phase * kRad, "phase_deg");
  q.step(("Mean motion of " + n1).c_str(), "n_1 = \\sqrt{\\frac{\\mu_{sun}}{r_1^3}}", {mu, R1}, nFrom);
  q.step("Synodic period (between departure chances, Curtis eq. 8.10)", "T_{syn} = \\frac{2\\pi}{|n_1 - n_2|}", {nFrom, nTo}, h.synodic);
  q.step("Synodic period in days", "T_{syn,d} = T_{syn}\\todays", {h.synodic}, h.synodic / kDay, "synodic_days");
  if (p1->id == "pluto" || p2->id == "pluto")
    q.warn("Pluto's orbit (e = 0.25, i = 17°) is far from the circular coplanar orbit of a Hohmann transfer: this is a rough estimate.");
}

}  // namespace

extern const ProblemDef kTransferInterplanetary = {
    "transfer.interplanetary", "Hohmann transfer between planets", "interplanetary",
    "The Hohmann transfer from one planet's orbit to another's (circular and coplanar, of Table 1's radii): the excess speeds at "
    "both planets, C3, the departure burn from a parking orbit, the capture burn at the target, the transfer time, the phase "
    "angle and the synodic period.",
    "Give to (and from, default the Earth); alt1_km is the circular parking orbit (default 300 km); alt2_km and e2 ask for a "
    "capture burn into an orbit of that periapsis altitude and eccentricity. The phase angle is the target's lead over the "
    "departure planet at departure, in [−180°, 180°) (Curtis eq. 8.13).",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Curtis (2014) Examples 8.3 and 8.4: Earth to Mars from a 300 km orbit, captured at 300 km.
    "to=mars alt1_km=300 alt2_km=300",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
