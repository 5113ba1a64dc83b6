// transfer.capture: the burn at periapsis of the approach hyperbola into an orbit around the
// arrival planet, and the periapsis that needs the least burn for the orbit's eccentricity
// (core/astro/interplanetary.hpp; Curtis 2014 sec. 8.7, eqs. 8.57-8.70).
#include <cmath>
#include <string>

#include "angles.hpp"
#include "conic.hpp"
#include "hyperbola_steps.hpp"
#include "radius_input.hpp"
#include "shared.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
#define APSIS_INPUTS(X) \
  X(vinf_kms, speed("Hyperbolic excess speed v_∞").range(1e-6, 1e3).help("the arrival speed relative to the planet, far from it")) \
  X(altp_km, length("Periapsis altitude h_p").range(0, kMaxDistanceKm).group("periapsis").help("of the approach hyperbola and the capture orbit")) \
  X(rp_km, length("Periapsis radius r_p").range(kMinSizeKm, kMaxDistanceKm).group("periapsis").help("from the planet's centre: instead of the altitude")) \
  X(e, scalar("Capture orbit eccentricity e_cap").range(0, 1e6).byDefault(0).help("0 for a circular orbit; below 1"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"rp_km", "Periapsis radius r_p", "km", "length", 3}, {"vp_hyp_kms", "Hyperbola's speed at periapsis", "km/s", "speed", 4},
    {"vp_orbit_kms", "Capture orbit's speed at periapsis", "km/s", "speed", 4}, {"dv_kms", "Capture burn Δv", "km/s", "speed", 4},
    {"e_hyp", "Hyperbola's eccentricity", "", "none", 6}, {"beta_deg", "Periapsis to asymptote β", "deg", "angle", 4},
    {"b_km", "Aiming radius Δ", "km", "length", 3}, {"a_km", "Capture orbit's semi-major axis a", "km", "length", 3},
    {"period_s", "Capture orbit's period T", "s", "time", 1}, {"rp_opt_km", "Periapsis of least Δv", "km", "length", 3},
    {"dv_opt_kms", "Least Δv for this eccentricity", "km/s", "speed", 4}, {"b_opt_km", "Aiming radius for the least Δv", "km", "length", 3},
    {"a_hyp_km", "Hyperbola's semi-major axis", "km", "length", 3}, {"p_hyp_km", "Hyperbola's semi-latus rectum", "km", "length", 3},
};

void solve(Request& q) {
  const double vinf = q.number(in::vinf_kms);
  const double e = q.numberOr(in::e, 0.0);
  const Constants c = q.constants();
  if (q.failed()) return;
  if (e >= 1.0) {
    q.fail(in::e, say("e = # is not a closed orbit: a capture orbit must be an ellipse, its eccentricity at least 0 and below 1", {e}));
    return;
  }
  const double rp = radiusOrAltitude(q, in::rp_km, in::altp_km, c, "The periapsis radius", "rp_km", "r_p = R + h_p");
  if (q.failed()) return;
  const Capture cap = capture(vinf, rp, e, c.mu);
  if (cap.error.status != TransferStatus::ok) {
    q.fail(in::vinf_kms, cap.error.message ? cap.error.message : "these inputs give no capture");
    return;
  }
  captureSteps(q, Leg::Alone, cap, e, c.mu, "vp_hyp_kms", "vp_orbit_kms", "dv_kms");
  q.step("Eccentricity of the approach hyperbola", "e_{hyp} = 1 + \\frac{r_p v_\\infty^2}{\\mu}", {rp, vinf, c.mu}, cap.hyp.e, "e_hyp");
  q.step("Angle β from the apse line to the asymptote", "\\beta = \\cos^{-1}\\frac{1}{e_{hyp}}", {cap.hyp.e}, cap.hyp.beta * kRad, "beta_deg");
  q.step("Aiming radius (Curtis eq. 8.57)", "\\Delta = r_p \\sqrt{1 + \\frac{2\\mu}{r_p v_\\infty^2}}", {rp, c.mu, vinf}, cap.hyp.b, "b_km");
  q.step("Capture orbit's semi-major axis", "a = \\frac{r_p}{1 - e_{cap}}", {rp, e}, cap.a, "a_km");
  q.step("Capture orbit's period", "T = 2\\pi \\sqrt{\\frac{a^3}{\\mu}}", {cap.a, c.mu}, cap.period, "period_s");
  q.step("Periapsis of least Δv for this e (Curtis eq. 8.67)", "r_{p,opt} = \\frac{2\\mu}{v_\\infty^2} \\frac{1 - e_{cap}}{1 + e_{cap}}", {c.mu, vinf, e},
         cap.rpOpt, "rp_opt_km");
  q.step("Least Δv for this e (Curtis eq. 8.70)", "\\Delta v_{opt} = v_\\infty \\sqrt{\\frac{1 - e_{cap}}{2}}", {vinf, e}, cap.dvOpt, "dv_opt_kms");
  q.out("b_opt_km", cap.bOpt);
  q.out("a_hyp_km", cap.hyp.a);
  q.out("p_hyp_km", semiLatusRectum(cap.hyp.a, cap.hyp.e));
  if (cap.rpOpt < c.radius)
    q.warn(say("The periapsis of least Δv, # km from the centre, is inside $ (radius # km): above the surface the burn is least at "
               "the lowest periapsis that clears it.",
               {cap.rpOpt, c.radius}, {theBody(c).c_str()}));
}

}  // namespace

extern const ProblemDef kTransferCapture = {
    "transfer.capture", "Capture into orbit at the arrival planet", "interplanetary",
    "The burn at periapsis of the approach hyperbola that leaves a spacecraft in an orbit of eccentricity e around the arrival "
    "planet, the aiming radius, and the periapsis that needs the least burn for that e.",
    "Give vinf_kms, altp_km or rp_km, and e (default 0, a circular orbit); body names the planet. The capture orbit has its "
    "periapsis where the hyperbola has its own, and the burn is made there (Curtis, sec. 8.7).",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Curtis (2014) Example 8.4's arrival at Mars (v_inf 2.648 km/s) into an orbit of e 0.4.
    "body=mars vinf_kms=2.648 altp_km=2000 e=0.4",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
