// transfer.departure: the burn from a circular parking orbit onto the departure hyperbola of a
// given excess speed (core/astro/interplanetary.hpp; Curtis 2014 sec. 8.6, eqs. 8.38-8.43).
#include <cmath>
#include <string>

#include "angles.hpp"
#include "conic.hpp"
#include "hyperbola_steps.hpp"
#include "radius_input.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
#define APSIS_INPUTS(X) \
  X(alt_km, length("Parking orbit altitude h_p").range(0, kMaxDistanceKm).group("orbit").help("circular, above the surface")) \
  X(r_km, length("Parking orbit radius r_p").range(kMinSizeKm, kMaxDistanceKm).group("orbit").help("circular, from the planet's centre: instead of the altitude")) \
  X(vinf_kms, speed("Hyperbolic excess speed v_∞").range(1e-6, 1e3).group("excess").help("the speed left far from the planet")) \
  X(c3_km2s2, quantity("Characteristic energy C3", "km^2/s^2").range(1e-12, 1e6).group("excess").help("v_∞²: instead of v_∞"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"r_km", "Parking orbit radius r_p", "km", "length", 3}, {"vc_kms", "Parking orbit speed v_park", "km/s", "speed", 4},
    {"vp_kms", "Speed at periapsis v_p,dep", "km/s", "speed", 4}, {"dv_kms", "Departure burn Δv", "km/s", "speed", 4},
    {"e", "Eccentricity e", "", "none", 6}, {"a_km", "Semi-major axis a", "km", "length", 3},
    {"beta_deg", "Periapsis to asymptote β", "deg", "angle", 4}, {"c3_km2s2", "Characteristic energy C3", "km^2/s^2", "none", 4},
    {"vinf_kms", "Hyperbolic excess speed v_∞", "km/s", "speed", 4}, {"b_km", "Aiming radius Δ", "km", "length", 3},
    {"p_km", "Semi-latus rectum p", "km", "length", 3},
};

void solve(Request& q) {
  const Constants c = q.constants();
  if (q.failed()) return;
  const bool hasV = q.has(in::vinf_kms), hasC3 = q.has(in::c3_km2s2);
  if (hasV == hasC3) {
    q.fail(hasV ? in::c3_km2s2 : in::vinf_kms, hasV ? "give the excess speed vinf_kms or C3 (c3_km2s2), not both"
                                                    : "give the hyperbolic excess speed vinf_kms, or C3 as c3_km2s2");
    return;
  }
  const double vinf = hasV ? q.number(in::vinf_kms) : std::sqrt(q.number(in::c3_km2s2));
  if (q.failed()) return;
  const double rp = radiusOrAltitude(q, in::r_km, in::alt_km, c, "The parking orbit's radius", "r_km", "r_p = R + h_p");
  if (q.failed()) return;
  const Departure d = departure(rp, vinf, c.mu);
  if (d.error.status != TransferStatus::ok) {
    q.fail(hasV ? in::vinf_kms : in::c3_km2s2, d.error.message ? d.error.message : "these inputs give no departure hyperbola");
    return;
  }
  if (hasC3) {
    const double c3 = q.number(in::c3_km2s2);
    q.out("c3_km2s2", c3);
    q.step("Hyperbolic excess speed from C3", "v_\\infty = \\sqrt{C_3}", {c3}, vinf, "vinf_kms");
  } else {
    q.out("vinf_kms", vinf);
    q.step("Characteristic energy C3", "C_3 = v_\\infty^2", {vinf}, vinf * vinf, "c3_km2s2");
  }
  departureSteps(q, Leg::Alone, d, c.mu, "vc_kms", "vp_kms", "dv_kms");
  q.step("Eccentricity of the hyperbola", "e = 1 + \\frac{r_p v_\\infty^2}{\\mu}", {rp, vinf, c.mu}, d.hyp.e, "e");
  q.step("Semi-major axis (negative for a hyperbola)", "a = -\\frac{\\mu}{v_\\infty^2}", {c.mu, vinf}, d.hyp.a, "a_km");
  q.step("Angle β from the apse line to the asymptote", "\\beta = \\cos^{-1}\\frac{1}{e}", {d.hyp.e}, d.hyp.beta * kRad, "beta_deg");
  q.out("b_km", d.hyp.b);
  q.out("p_km", semiLatusRectum(d.hyp.a, d.hyp.e));
}

}  // namespace

extern const ProblemDef kTransferDeparture = {
    "transfer.departure", "Departure hyperbola from a parking orbit", "interplanetary",
    "The burn that puts a spacecraft in a circular parking orbit onto the hyperbola that leaves the planet with a given excess "
    "speed v∞ (or C3 = v∞²): vis-viva at periapsis, the burn, and where the burn is made (β from the asymptote).",
    "Give alt_km or r_km (the circular parking orbit) and vinf_kms or c3_km2s2; body names the planet (default the Earth). "
    "The burn is made at the hyperbola's periapsis, tangent to the parking orbit, β before the outgoing asymptote's direction "
    "(Curtis, sec. 8.6).",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Curtis (2014) Example 8.3: to Mars from a 300 km orbit (v_inf 2.943 km/s; the example's mu 398600 and R 6378 km).
    "alt_km=300 vinf_kms=2.943 mu_km3s2=398600 radius_km=6378",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
