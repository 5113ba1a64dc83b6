// propagate.hpp: Stumpff functions, universal-variable propagation, time of flight.
// Oracles: Vallado (2013) Example 2-4; poliastro 0.17.0's farnocchia propagator and a 50-digit
// mpmath universal-variable solution (tests/fixtures/propagate.csv); round trips; and the
// Stumpff functions' closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "angles.hpp"
#include "propagate.hpp"
#include "test_util.hpp"

using namespace apsis;
using apsis_test::Rng;
using apsis_test::Tally;
using Eigen::Vector3d;

namespace {

constexpr double kMu = 398600.4418;

// Perifocal-to-inertial state on the conic (p, e) at true anomaly nu, plane given by i, raan, argp.
void conicState(double p, double e, double i, double raan, double argp, double nu, Vector3d& r, Vector3d& v) {
  const double rn = p / (1 + e * std::cos(nu));
  const Vector3d rp(rn * std::cos(nu), rn * std::sin(nu), 0.0);
  const Vector3d vp(-std::sqrt(kMu / p) * std::sin(nu), std::sqrt(kMu / p) * (e + std::cos(nu)), 0.0);
  const double cO = std::cos(raan), sO = std::sin(raan), ci = std::cos(i), si = std::sin(i), cw = std::cos(argp), sw = std::sin(argp);
  Eigen::Matrix3d R;
  R << cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si,
       sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si,
       sw * si, cw * si, ci;
  r = R * rp;
  v = R * vp;
}

}  // namespace

// ---- Stumpff functions ---------------------------------------------------------------------

TEST(Stumpff, ClosedFormsAndSeriesAgree) {
  EXPECT_EQ(stumpffC(0.0), 0.5);
  EXPECT_EQ(stumpffS(0.0), 1.0 / 6.0);
  // Closed forms where they are well-conditioned (Curtis eq. 3.52).
  for (double z : {2.0, 4.0, 9.0, 30.0, 39.0}) {
    const double s = std::sqrt(z);
    EXPECT_NEAR(stumpffC(z), (1 - std::cos(s)) / z, 1e-15) << z;
    EXPECT_NEAR(stumpffS(z), (s - std::sin(s)) / (s * s * s), 1e-15) << z;
    EXPECT_NEAR(stumpffC(-z), (std::cosh(s) - 1) / z, 1e-14 * stumpffC(-z)) << z;
    EXPECT_NEAR(stumpffS(-z), (std::sinh(s) - s) / (s * s * s), 1e-14 * stumpffS(-z)) << z;
  }
  // Across the series switch at |z| = 1: continuous to rounding.
  for (double z : {1.0, -1.0}) {
    const double below = z * (1 - 1e-15), above = z * (1 + 1e-15);
    EXPECT_NEAR(stumpffS(below), stumpffS(above), 1e-15) << z;
    EXPECT_NEAR(stumpffC(below), stumpffC(above), 1e-15) << z;
  }
  // Near zero: C = 1/2 - z/24 + z^2/720 - z^3/40320, S = 1/6 - z/120 + z^2/5040 - z^3/362880
  // to O(z^4).
  for (double z : {1e-3, -1e-3, 1e-8, -1e-8, 1e-300}) {
    EXPECT_NEAR(stumpffC(z), 0.5 - z / 24 + z * z / 720 - z * z * z / 40320, 2.5e-16) << z;
    EXPECT_NEAR(stumpffS(z), 1.0 / 6 - z / 120 + z * z / 5040 - z * z * z / 362880, 2.5e-16) << z;
  }
  // A large hyperbolic argument overflows to +inf, not NaN.
  EXPECT_TRUE(std::isinf(stumpffC(-1e7)));
  EXPECT_TRUE(std::isinf(stumpffS(-1e7)));
}

// ---- Textbook case -------------------------------------------------------------------------

TEST(Propagate, ValladoExample2_4Kepler) {
  // Vallado (2013) Example 2-4 (Algorithm 8, KEPLER): r0 = 1131.340 I - 2282.343 J + 6672.423 K
  // km, v0 = -5.64305 I + 4.30333 J + 2.42879 K km/s, dt = 40 min gives
  // r = -4219.7527 I + 4363.0292 J - 3958.7666 K km, v = 3.689866 I - 1.916735 J - 6.112511 K km/s.
  std::vector<ChiIterate> log;
  const Propagation p = propagate({1131.340, -2282.343, 6672.423}, {-5.64305, 4.30333, 2.42879}, kMu, 2400.0, &log);
  ASSERT_EQ(p.status, PropagateStatus::ok);
  EXPECT_NEAR(p.r.x(), -4219.7527, 5e-5);
  EXPECT_NEAR(p.r.y(), 4363.0292, 5e-5);
  EXPECT_NEAR(p.r.z(), -3958.7666, 5e-5);
  EXPECT_NEAR(p.v.x(), 3.689866, 5e-7);
  EXPECT_NEAR(p.v.y(), -1.916735, 5e-7);
  EXPECT_NEAR(p.v.z(), -6.112511, 5e-7);
  // The iteration table: the starting value, then each iterate; converged to rounding.
  ASSERT_EQ(log.size(), static_cast<std::size_t>(p.iterations) + 1);
  EXPECT_LE(p.iterations, 6);
  EXPECT_NEAR(log.back().chi, p.chi, 1e-12);
  EXPECT_LE(std::fabs(log.back().residual), 1e-9);
  // f gdot - fdot g = 1 (conservation of angular momentum).
  EXPECT_NEAR(p.f * p.gdot - p.fdot * p.g, 1.0, 1e-12);
}

// ---- The fixture ---------------------------------------------------------------------------

TEST(Propagate, MatchesFarnocchiaAndTheFiftyDigitReference) {
  const apsis_test::Csv c = apsis_test::fixture("propagate.csv");
  ASSERT_GE(c.size(), 1000u);
  Tally mpR, mpV, farn;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vector3d r0(c.num(i, "rx"), c.num(i, "ry"), c.num(i, "rz"));
    const Vector3d v0(c.num(i, "vx"), c.num(i, "vy"), c.num(i, "vz"));
    const double dt = c.num(i, "dt");
    const std::string what = apsis_test::show({{"row", double(i)}, {"e", c.num(i, "e")}, {"dt", dt}});
    const Propagation p = propagate(r0, v0, kMu, dt);
    ASSERT_EQ(p.status, PropagateStatus::ok) << what;
    const Vector3d rm(c.num(i, "rx_mp"), c.num(i, "ry_mp"), c.num(i, "rz_mp"));
    const Vector3d vm(c.num(i, "vx_mp"), c.num(i, "vy_mp"), c.num(i, "vz_mp"));
    const Vector3d rf(c.num(i, "rx_t"), c.num(i, "ry_t"), c.num(i, "rz_t"));
    mpR.check((p.r - rm).norm(), 1e-6, what);
    mpV.check((p.v - vm).norm(), 1e-9, what);
    // farnocchia switches to a near-parabolic series for |e - 1| < 0.01, good there to only
    // ~2e-12 relative far from periapsis (tests/fixtures/README.md): in that band 1e-6 km or
    // 5e-12 |r|, whichever is larger; elsewhere 1e-6 km.
    const bool nearParabolic = std::fabs(c.num(i, "e") - 1.0) < 0.01;
    farn.check((p.r - rf).norm(), nearParabolic ? std::fmax(1e-6, 5e-12 * rf.norm()) : 1e-6, what);
  }
  EXPECT_TALLY(mpR);
  EXPECT_TALLY(mpV);
  EXPECT_TALLY(farn);
}

// ---- Properties ----------------------------------------------------------------------------

TEST(Propagate, ForwardThenBackReturnsTheStart) {
  Rng rng(701);
  Tally back;
  for (int k = 0; k < 3000; ++k) {
    const int kind = k % 3;
    const double rp = rng.uniform(6600, 50000);
    const double e = kind == 0 ? rng.uniform(0, 0.95) : (kind == 1 ? rng.uniform(1.05, 5) : rng.uniform(0.999, 1.001));
    const double p = rp * (1 + e);
    const double nuMax = e < 1 ? kPi : 0.9 * std::acos(-1 / e);
    const double nu = rng.uniform(-nuMax, nuMax) * (e < 1 ? 1.0 : 1.0);
    Vector3d r0, v0;
    conicState(p, e, rng.uniform(0, kPi), rng.uniform(0, kTwoPi), rng.uniform(0, kTwoPi), nu, r0, v0);
    const double scale = kTwoPi * std::sqrt(rp * rp * rp / kMu);
    const double dt = rng.sign() * scale * rng.logUniform(-3, 1.5);
    const std::string what = apsis_test::show({{"e", e}, {"rp", rp}, {"nu", nu}, {"dt", dt}});
    const Propagation a = propagate(r0, v0, kMu, dt);
    ASSERT_EQ(a.status, PropagateStatus::ok) << what;
    const Propagation b = propagate(a.r, a.v, kMu, -dt);
    ASSERT_EQ(b.status, PropagateStatus::ok) << what;
    // Going back from far out on a hyperbola amplifies rounding: 1e-12 of the distance reached.
    back.check((b.r - r0).norm(), 1e-6 + 1e-12 * a.r.norm(), what);
    EXPECT_NEAR(a.f * a.gdot - a.fdot * a.g, 1.0, 1e-9) << what;
  }
  EXPECT_TALLY(back);
}

TEST(Propagate, WholePeriodsAreRemovedForEllipses) {
  // 1000 revolutions plus a bit lands where the bit alone does; chi counts the revolutions.
  Vector3d r0, v0;
  conicState(12000.0, 0.3, 0.5, 1.0, 2.0, 0.7, r0, v0);
  const double a = 12000.0 / (1 - 0.09);
  const double T = kTwoPi * std::sqrt(a * a * a / kMu);
  const Propagation small = propagate(r0, v0, kMu, 1234.5);
  const Propagation many = propagate(r0, v0, kMu, 1000 * T + 1234.5);
  ASSERT_EQ(many.status, PropagateStatus::ok);
  EXPECT_LT((many.r - small.r).norm(), 1e-6 * 1000);  // the period itself is known to ~1e-16 relative
  EXPECT_EQ(many.revolutions, 1000.0);
  EXPECT_NEAR(many.chi, small.chi + 1000 * kTwoPi * std::sqrt(a), 1e-6 * many.chi);
  EXPECT_LE(many.iterations, 8);
}

TEST(Propagate, ZeroTimeAndRadialAndParabolicStates) {
  const Propagation zero = propagate({7000, 0, 0}, {0, 7.5, 1}, kMu, 0.0);
  ASSERT_EQ(zero.status, PropagateStatus::ok);
  EXPECT_EQ(zero.r, Vector3d(7000, 0, 0));
  EXPECT_EQ(zero.chi, 0.0);
  // Exactly parabolic: v = sqrt(2 mu / r) at periapsis; alpha = 0 and Barker's equation holds.
  const double rp = 7000.0, vp = std::sqrt(2 * kMu / rp);
  const Propagation par = propagate({rp, 0, 0}, {0, vp, 0}, kMu, 5000.0);
  ASSERT_EQ(par.status, PropagateStatus::ok);
  const double nu = std::atan2(par.r.y(), par.r.x());
  const double p = 2 * rp;
  const double D = std::tan(nu / 2);
  EXPECT_NEAR(std::sqrt(p * p * p / kMu) * (D / 2 + D * D * D / 6), 5000.0, 1e-8);
  // A radial (rectilinear) ellipse falling inward: still a finite answer before impact.
  const Propagation radial = propagate({10000, 0, 0}, {-1.0, 0, 0}, kMu, 100.0);
  ASSERT_EQ(radial.status, PropagateStatus::ok);
  EXPECT_LT(radial.r.x(), 10000.0 - 100.0);
}

TEST(Propagate, ReportsTheStartingValueItTook) {
  // Vallado (2013) Algorithm 8 by conic, as the worked solution names it (ChiStart): the first
  // iterate is that formula's value.
  const Vector3d r(7000, 0, 0);
  std::vector<ChiIterate> log;
  const double v = std::sqrt(kMu / 7000.0);
  const Propagation ell = propagate(r, {0, v, 0}, kMu, 600.0, &log);  // circular
  EXPECT_EQ(ell.start, ChiStart::elliptic);
  EXPECT_NEAR(log.front().chi, std::sqrt(kMu) * 600.0 * ell.alpha, 1e-9);
  log.clear();
  const Propagation hyp = propagate(r, {0, 2 * v, 0}, kMu, 3000.0, &log);  // e = 3, at periapsis
  EXPECT_EQ(hyp.start, ChiStart::hyperbolic);
  const double a = 1.0 / hyp.alpha;
  EXPECT_NEAR(log.front().chi, std::sqrt(-a) * std::log(-2 * kMu * hyp.alpha * 3000.0 / (std::sqrt(-kMu * a) * (1 - hyp.alpha * 7000.0))), 1e-9);
  // Ten minutes on the same hyperbola: the log form (11.7 km^0.5) falls short of the bracket the
  // search finds (F < 0 up to 23.5), so the iteration starts from the bracket's middle.
  EXPECT_EQ(propagate(r, {0, 2 * v, 0}, kMu, 600.0).start, ChiStart::bracketMiddle);
  log.clear();
  const Propagation par = propagate(r, {0, std::sqrt(2 * kMu / 7000.0), 0}, kMu, 600.0, &log);  // alpha = 0
  EXPECT_EQ(par.start, ChiStart::firstOrder);
  EXPECT_NEAR(log.front().chi, std::sqrt(kMu) * 600.0 / 7000.0, 1e-9);
  EXPECT_EQ(propagate(r, {0, v, 0}, kMu, 0.0).start, ChiStart::firstOrder);
}

TEST(Propagate, BatchEqualsSingleCalls) {
  Rng rng(702);
  const std::size_t n = 50;
  std::vector<double> states(6 * n), dts(n), out(6 * n);
  std::vector<int> status(n);
  for (std::size_t k = 0; k < n; ++k) {
    Vector3d r, v;
    conicState(rng.uniform(7000, 30000), rng.uniform(0, 2), rng.uniform(0, 3), 0.3, 0.4, rng.uniform(-1, 1), r, v);
    for (int j = 0; j < 3; ++j) { states[6 * k + j] = r[j]; states[6 * k + 3 + j] = v[j]; }
    dts[k] = rng.uniform(-20000, 20000);
  }
  states[6 * 7] = NAN;  // one bad row
  EXPECT_EQ(propagateBatch(states.data(), dts.data(), kMu, out.data(), n, status.data()), 1u);
  EXPECT_EQ(status[7], static_cast<int>(PropagateStatus::badInput));
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 7) { for (int j = 0; j < 6; ++j) EXPECT_EQ(out[6 * k + j], 0.0); continue; }
    const double* s = &states[6 * k];
    const Propagation p = propagate({s[0], s[1], s[2]}, {s[3], s[4], s[5]}, kMu, dts[k]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(out[6 * k + j], p.r[j]);
      EXPECT_EQ(out[6 * k + 3 + j], p.v[j]);
    }
  }
}

TEST(Propagate, BadInputsAndOverflowAreStatuses) {
  const Vector3d r(7000, 0, 0), v(0, 7.5, 0);
  EXPECT_STREQ(propagate(r, v, 0.0, 10).input, "mu");
  EXPECT_STREQ(propagate(r, v, NAN, 10).input, "mu");
  EXPECT_STREQ(propagate(Vector3d(NAN, 0, 0), v, kMu, 10).input, "r0");
  EXPECT_STREQ(propagate(Vector3d::Zero(), v, kMu, 10).input, "r0");
  EXPECT_STREQ(propagate(r, Vector3d(0, INFINITY, 0), kMu, 10).input, "v0");
  EXPECT_STREQ(propagate(r, v, kMu, NAN).input, "dt");
  EXPECT_EQ(propagate(r, v, kMu, NAN).status, PropagateStatus::badInput);
  // A hyperbola run until its distance (~v dt = 2e309 km) leaves the double range: a status,
  // no NaN, no hang.
  const Propagation far = propagate(r, Vector3d(0, 2000, 0), kMu, 1e306);
  EXPECT_EQ(far.status, PropagateStatus::overflow);
  EXPECT_STREQ(far.input, "dt");
  EXPECT_TRUE(far.r.allFinite());
  // A huge but representable time: fine.
  const Propagation ok = propagate(r, Vector3d(0, 20, 0), kMu, 1e12);
  EXPECT_EQ(ok.status, PropagateStatus::ok);
  EXPECT_TRUE(ok.r.allFinite() && ok.v.allFinite());
}

// ---- Time of flight ------------------------------------------------------------------------

TEST(TimeOfFlight, AgreesWithPropagationOnEveryConic) {
  Rng rng(703);
  Tally t;
  for (int k = 0; k < 1500; ++k) {
    const int kind = k % 3;
    const double rp = rng.uniform(6600, 40000);
    const double e = kind == 0 ? rng.uniform(0, 0.97) : (kind == 1 ? rng.uniform(1.01, 4) : 1.0);
    const double p = rp * (1 + e);
    const double lim = e < 1 ? kPi : (e == 1 ? 2.6 : 0.95 * std::acos(-1 / e));
    double nu1 = rng.uniform(-lim, lim), nu2 = rng.uniform(-lim, lim);
    if (e >= 1 && nu2 < nu1) std::swap(nu1, nu2);
    const int revs = e < 1 ? rng.integer(0, 2) : 0;
    const TimeOfFlight tf = timeOfFlight(p, e, kMu, nu1, nu2, revs);
    const std::string what = apsis_test::show({{"e", e}, {"p", p}, {"nu1", nu1}, {"nu2", nu2}, {"revs", double(revs)}});
    ASSERT_EQ(tf.status, TimeOfFlightStatus::ok) << what;
    if (e < 1) {
      EXPECT_GE(tf.t1, 0.0) << what;
      EXPECT_LT(tf.t1, tf.period) << what;
      EXPECT_GE(tf.tof, revs * tf.period) << what;
      EXPECT_LT(tf.tof, (revs + 1) * tf.period) << what;
    } else {
      EXPECT_EQ(tf.t1 < 0, nu1 < 0) << what;
      EXPECT_GT(tf.tof, 0.0) << what;
    }
    // Fly it: from the state at nu1 for tof, the true anomaly is nu2.
    Vector3d r1, v1, r2, v2;
    conicState(p, e, 0.4, 0.0, 0.0, nu1, r1, v1);
    conicState(p, e, 0.4, 0.0, 0.0, nu2, r2, v2);
    const Propagation pr = propagate(r1, v1, kMu, tf.tof);
    ASSERT_EQ(pr.status, PropagateStatus::ok) << what;
    t.check((pr.r - r2).norm(), 1e-6 + 1e-12 * r2.norm() * (1 + revs), what);
    // And from periapsis for t1 lands on nu1.
    Vector3d rp0, vp0;
    conicState(p, e, 0.4, 0.0, 0.0, 0.0, rp0, vp0);
    t.check((propagate(rp0, vp0, kMu, tf.t1).r - r1).norm(), 1e-6 + 1e-12 * r1.norm(), what + " t1");
  }
  EXPECT_TALLY(t);
}

TEST(TimeOfFlight, BadInputsNameTheirArgument) {
  EXPECT_STREQ(timeOfFlight(10000, 1.5, kMu, 0.5, 0.2).input, "nu2");   // backwards on a hyperbola
  EXPECT_STREQ(timeOfFlight(10000, 1.5, kMu, 0.2, 0.5, 1).input, "revs");
  EXPECT_STREQ(timeOfFlight(10000, 1.5, kMu, 2.5, 2.6).input, "nu1");  // beyond acos(-1/1.5) = 131.8 deg
  EXPECT_STREQ(timeOfFlight(10000, 1.0, kMu, 0.0, kPi).input, "nu2");
  EXPECT_STREQ(timeOfFlight(-1, 0.5, kMu, 0.0, 1.0).input, "p");
  EXPECT_STREQ(timeOfFlight(10000, -0.1, kMu, 0.0, 1.0).input, "e");
  EXPECT_STREQ(timeOfFlight(10000, 0.5, 0.0, 0.0, 1.0).input, "mu");
  EXPECT_STREQ(timeOfFlight(10000, 0.5, kMu, NAN, 1.0).input, "nu1");
  EXPECT_STREQ(timeOfFlight(10000, 0.5, kMu, 0.0, 1.0, -1).input, "revs");
  // An ellipse flies forward through periapsis: nu2 < nu1 is fine there.
  const TimeOfFlight el = timeOfFlight(10000, 0.5, kMu, 1.0, 0.5);
  EXPECT_EQ(el.status, TimeOfFlightStatus::ok);
  EXPECT_GT(el.tof, 0.5 * el.period);
  EXPECT_EQ(timeOfFlight(10000, 0.5, kMu, 1.0, 1.0).tof, 0.0);
}
