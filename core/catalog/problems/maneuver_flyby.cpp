// maneuver.flyby: the hyperbola of a planetary flyby (gravity assist) with a given closest
// approach: its eccentricity, turn angle, aiming radius and the change of the excess velocity
// (core/astro/interplanetary.hpp; Curtis 2014 sec. 8.8, eqs. 8.38, 8.54-8.57).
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
  X(vinf_kms, speed("Hyperbolic excess speed v_∞").range(1e-6, 1e3).help("relative to the planet, far from it")) \
  X(altp_km, length("Closest approach altitude h_p").range(0, kMaxDistanceKm).group("periapsis").help("above the surface")) \
  X(rp_km, length("Closest approach radius r_p").range(kMinSizeKm, kMaxDistanceKm).group("periapsis").help("from the planet's centre: instead of the altitude"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"rp_km", "Closest approach radius r_p", "km", "length", 3}, {"e", "Eccentricity e", "", "none", 6},
    {"a_km", "Semi-major axis a", "km", "length", 3}, {"delta_deg", "Turn angle δ", "deg", "angle", 4},
    {"beta_deg", "Periapsis to asymptote β", "deg", "angle", 4}, {"vp_kms", "Speed at closest approach v_p", "km/s", "speed", 4},
    {"b_km", "Aiming radius Δ", "km", "length", 3}, {"dv_kms", "Change of the excess velocity Δv", "km/s", "speed", 4},
    {"p_km", "Semi-latus rectum p", "km", "length", 3},
};

void solve(Request& q) {
  const double vinf = q.number(in::vinf_kms);
  const Constants c = q.constants();
  if (q.failed()) return;
  const double rp = radiusOrAltitude(q, in::rp_km, in::altp_km, c, "The closest approach radius", "rp_km", "r_p = R + h_p");
  if (q.failed()) return;
  const Flyby f = flyby(vinf, rp, c.mu);
  if (f.error.status != TransferStatus::ok) {
    q.fail(in::vinf_kms, f.error.message ? f.error.message : "these inputs give no flyby");
    return;
  }
  q.step("Eccentricity of the hyperbola", "e = 1 + \\frac{r_p v_\\infty^2}{\\mu}", {rp, vinf, c.mu}, f.hyp.e, "e");
  q.step("Semi-major axis (negative for a hyperbola)", "a = -\\frac{\\mu}{v_\\infty^2}", {c.mu, vinf}, f.hyp.a, "a_km");
  q.out("p_km", semiLatusRectum(f.hyp.a, f.hyp.e));
  q.step("Turn angle (Curtis eq. 8.54)", "\\delta = 2 \\sin^{-1}\\frac{1}{e}", {f.hyp.e}, f.hyp.delta * kRad, "delta_deg");
  q.step("Angle β from the apse line to each asymptote", "\\beta = \\cos^{-1}\\frac{1}{e}", {f.hyp.e}, f.hyp.beta * kRad, "beta_deg");
  q.step("Aiming radius (Curtis eq. 8.57)", "\\Delta = r_p \\sqrt{1 + \\frac{2\\mu}{r_p v_\\infty^2}}", {rp, c.mu, vinf}, f.hyp.b, "b_km");
  q.step("Speed at closest approach (vis-viva)", "v_p = \\sqrt{v_\\infty^2 + \\frac{2\\mu}{r_p}}", {vinf, c.mu, rp}, f.hyp.vp, "vp_kms");
  q.step("Change of the excess velocity (its size stays v_∞)", "\\Delta v = 2 v_\\infty \\sin\\frac{\\delta}{2}", {vinf, f.hyp.delta * kRad}, f.dv,
         "dv_kms");
}

}  // namespace

extern const ProblemDef kManeuverFlyby = {
    "maneuver.flyby", "Planetary flyby (gravity assist)", "interplanetary",
    "The hyperbola of a flyby with a given closest approach: its eccentricity, the turn angle δ of the excess velocity, the "
    "aiming radius Δ, and how much the flyby changes the spacecraft's velocity.",
    "Give vinf_kms and altp_km or rp_km; body names the planet. The excess speed keeps its size and turns by δ; Δv is the size "
    "of that change, which the planet's motion turns into a change of heliocentric speed (Curtis, sec. 8.8).",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Curtis (2014) Example 8.6: the Venus flyby at 300 km altitude (v_inf from its pre-flyby ellipse, the contract's constants).
    "body=venus vinf_kms=3.7346 altp_km=300",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
