// transfer.porkchop: the porkchop grid of Lambert arcs between two planets over windows of
// departure and arrival dates, its least C3 and least total Δv, each refined below the grid's
// spacing inside the window, and the worked Lambert solution of the least-C3 transfer
// (core/astro/interplanetary.hpp; Curtis 2014 sec. 8.10-8.11, Algorithm 8.2; Izzo 2015).
#include <cmath>
#include <string>
#include <vector>

#include "angles.hpp"
#include "hyperbola_steps.hpp"
#include "shared.hpp"
#include "solar.hpp"
#include "time.hpp"

namespace apsis {
namespace {

// The inputs, one row each (core/catalog/rows.hpp): kIn, and the enum in:: in the same order.
#define APSIS_INPUTS(X) \
  X(from, choice("Departure planet", APSIS_PLANETS_EARTH_FIRST).byDefault().help("where the transfer starts")) \
  X(to, choice("Target planet", APSIS_PLANETS).help("where it arrives")) \
  X(dep_start, text("Departure window opens").group("dep_start").help("YYYY-MM-DD (00:00 UTC, taken as TDB)")) \
  X(dep_start_jd, julianDate("Departure window opens (JD)").range(2299160.5, 5373484.5).group("dep_start").help("a Julian date (TDB), instead of the calendar date")) \
  X(dep_end, text("Departure window closes").group("dep_end").help("YYYY-MM-DD (00:00 UTC, taken as TDB)")) \
  X(dep_end_jd, julianDate("Departure window closes (JD)").range(2299160.5, 5373484.5).group("dep_end").help("a Julian date (TDB), instead of the calendar date")) \
  X(arr_start, text("Arrival window opens").group("arr_start").help("YYYY-MM-DD (00:00 UTC, taken as TDB)")) \
  X(arr_start_jd, julianDate("Arrival window opens (JD)").range(2299160.5, 5373484.5).group("arr_start").help("a Julian date (TDB), instead of the calendar date")) \
  X(arr_end, text("Arrival window closes").group("arr_end").help("YYYY-MM-DD (00:00 UTC, taken as TDB)")) \
  X(arr_end_jd, julianDate("Arrival window closes (JD)").range(2299160.5, 5373484.5).group("arr_end").help("a Julian date (TDB), instead of the calendar date")) \
  X(steps, scalar("Grid nodes per axis").range(2, 400).byDefault(60).help("a whole number from 2 to 400")) \
  X(alt1_km, length("Parking orbit altitude h_1").range(0, kMaxDistanceKm).byDefault(300).help("circular, at the departure planet")) \
  X(alt2_km, length("Capture orbit altitude h_2").range(0, kMaxDistanceKm).optional().help("circular, at the target; without it Δv is the departure burn alone"))
APSIS_INPUT_ROWS(APSIS_INPUTS)
#undef APSIS_INPUTS

const OutRow kOut[] = {
    {"c3_min_km2s2", "Least C3", "km^2/s^2", "none", 4}, {"c3_dep_jd", "Departure, least C3", "d", "none", 4},
    {"c3_arr_jd", "Arrival, least C3", "d", "none", 4}, {"c3_tof_days", "Time of flight, least C3", "d", "none", 2},
    {"c3_vinf_arr_kms", "Arrival v_∞, least C3", "km/s", "speed", 4}, {"c3_dv_kms", "Total Δv, least C3", "km/s", "speed", 4},
    {"dv_min_kms", "Least total Δv", "km/s", "speed", 4}, {"dv_dep_jd", "Departure, least Δv", "d", "none", 4},
    {"dv_arr_jd", "Arrival, least Δv", "d", "none", 4}, {"dv_tof_days", "Time of flight, least Δv", "d", "none", 2},
    {"dv_c3_km2s2", "C3, least Δv", "km^2/s^2", "none", 4}, {"dv_vinf_arr_kms", "Arrival v_∞, least Δv", "km/s", "speed", 4},
    {"c3_grid_km2s2", "Least C3 on the grid", "km^2/s^2", "none", 4}, {"dv_grid_kms", "Least Δv on the grid", "km/s", "speed", 4},
    {"dep_step_days", "Departure grid spacing", "d", "none", 4}, {"arr_step_days", "Arrival grid spacing", "d", "none", 4},
};

struct Window {
  double start, end;  // JD TDB
  int startRow, endRow;
};

// The best node of a grid (the least finite value), or -1.
long bestNode(const std::vector<double>& v) {
  long best = -1;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::isfinite(v[k]) && (best < 0 || v[k] < v[static_cast<std::size_t>(best)])) best = static_cast<long>(k);
  return best;
}

// The refinement's iterations as a table: k, the value (the iterate column, shown to 10 digits)
// and the dates' offsets from the grid's node, in days. Four short columns: the table fits a
// phone's width.
void refineTable(Request& q, const RefinedMinimum& m, const char* valueHead) {
  std::vector<double> cells;
  for (std::size_t k = 0; k < m.log.size(); ++k)
    cells.insert(cells.end(), {double(k), m.log[k].value, m.log[k].dep - m.log[0].dep, m.log[k].arr - m.log[0].arr});
  q.table({"k", valueHead, "\\text{dep.}", "\\text{arr.}"}, std::move(cells));
}

void solve(Request& q) {
  const Planet* p1 = readPlanet(q, in::from, "earth");
  const Planet* p2 = readPlanet(q, in::to, "");
  if (q.failed()) return;
  if (refuseBodyOverrides(q)) return;
  if (p1 == p2) { q.fail(in::to, say("the departure and target planets are both $: there is nothing to transfer", {}, {p1->body->name.data()})); return; }
  Window dep{readDate(q, in::dep_start, in::dep_start_jd, "the departure window's first date"),
             readDate(q, in::dep_end, in::dep_end_jd, "the departure window's last date"), givenRow(q, in::dep_start, in::dep_start_jd),
             givenRow(q, in::dep_end, in::dep_end_jd)};
  Window arr{readDate(q, in::arr_start, in::arr_start_jd, "the arrival window's first date"),
             readDate(q, in::arr_end, in::arr_end_jd, "the arrival window's last date"), givenRow(q, in::arr_start, in::arr_start_jd),
             givenRow(q, in::arr_end, in::arr_end_jd)};
  const double stepsIn = q.numberOr(in::steps, 60.0);
  const double alt1 = q.numberOr(in::alt1_km, 300.0);
  const bool captured = q.has(in::alt2_km);
  const double alt2 = captured ? q.number(in::alt2_km) : NAN;
  if (q.failed()) return;
  if (stepsIn != std::floor(stepsIn)) { q.fail(in::steps, say("steps is a number of grid nodes: a whole number from 2 to 400, not #", {stepsIn})); return; }
  const std::string dep0 = calendarDate(dep.start), dep1 = calendarDate(dep.end), arr0 = calendarDate(arr.start), arr1 = calendarDate(arr.end);
  if (dep.end < dep.start) {
    q.fail(dep.endRow, say("the departure window closes (JD #, $) before it opens (JD #, $)", {dep.end, dep.start}, {dep1.c_str(), dep0.c_str()}));
    return;
  }
  if (arr.end < arr.start) {
    q.fail(arr.endRow, say("the arrival window closes (JD #, $) before it opens (JD #, $)", {arr.end, arr.start}, {arr1.c_str(), arr0.c_str()}));
    return;
  }
  if (!(arr.end > dep.start)) {
    q.fail(arr.endRow, say("every arrival (the last on JD #, $) comes before every departure (the first on JD #, $): no transfer "
                           "arrives before it leaves; move the arrival window later",
                           {arr.end, dep.start}, {arr1.c_str(), dep0.c_str()}));
    return;
  }
  // Each window's ends: the ephemeris must place the planet there (its elements are linear in
  // time, so the dates between are placed too).
  const struct { double jd; int row; const Planet* p; } ends[] = {
      {dep.start, dep.startRow, p1}, {dep.end, dep.endRow, p1}, {arr.start, arr.startRow, p2}, {arr.end, arr.endRow, p2}};
  bool outside = false;
  for (const auto& e : ends) {
    const EphemerisElementsResult r = ephemerisElements(e.p->id, e.jd);
    if (!r.ok) { q.fail(e.row, r.message); return; }
    outside = outside || r.outsideValidity;
  }
  if (outside) q.warn("Standish's Table 1 is valid 1800–2050: the planets' positions outside it are extrapolated and grow less accurate.");
  const int n = static_cast<int>(stepsIn);
  const double hd = (dep.end - dep.start) / (n - 1), ha = (arr.end - arr.start) / (n - 1);
  std::vector<double> depJd(static_cast<std::size_t>(n)), arrJd(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    depJd[static_cast<std::size_t>(k)] = k == n - 1 ? dep.end : dep.start + k * hd;
    arrJd[static_cast<std::size_t>(k)] = k == n - 1 ? arr.end : arr.start + k * ha;
  }
  const PorkchopSpec spec{p1, p2, alt1, alt2};
  const std::size_t cells = depJd.size() * arrJd.size();
  std::vector<double> c3(cells), dv(cells);
  const PorkchopStatus st = porkchopGrid(spec, depJd.data(), depJd.size(), arrJd.data(), arrJd.size(), c3.data(), nullptr, dv.data(), nullptr);
  if (!st.ok) { q.fail(in::to, st.message ? st.message : "no grid for these planets and dates"); return; }
  const long bc = bestNode(c3), bd = bestNode(dv);
  if (bc < 0 || bd < 0) { q.fail(arr.endRow, "no cell of the grid has a transfer: widen the windows or move the arrivals later"); return; }
  const std::string n1(p1->body->name), n2(p2->body->name);

  // The grid.
  q.step("Departure grid spacing", "\\Delta t_d = \\frac{t_{d,end} - t_{d,start}}{N_{grid} - 1}", {dep.end, dep.start, double(n)}, hd, "dep_step_days");
  q.step("Arrival grid spacing", "\\Delta t_a = \\frac{t_{a,end} - t_{a,start}}{N_{grid} - 1}", {arr.end, arr.start, double(n)}, ha, "arr_step_days");
  const PorkchopWindow w{dep.start, dep.end, arr.start, arr.end};
  const std::size_t ic = static_cast<std::size_t>(bc) / arrJd.size(), jc = static_cast<std::size_t>(bc) % arrJd.size();
  q.stepValue("Least C3 on the grid (its best node)", "C_{3,grid} = C_3(t_d, t_a),\\; \\text{the least over the nodes}", c3[static_cast<std::size_t>(bc)],
              "c3_grid_km2s2");
  const RefinedMinimum mc = refineMinimum(spec, PorkchopObjective::C3, depJd[ic], arrJd[jc], w, hd, ha);
  if (!mc.cell.ok) { q.fail(arr.endRow, "the least-C3 transfer could not be refined"); return; }
  q.stepValue("Least C3, refined below the grid spacing (Newton's method in a trust region from the best node, inside the windows; dates in days from the node)",
              "C_{3,min} = C_3(t_d, t_a),\\; \\text{Newton steps on the quadratic of the neighbouring cells}", mc.value);
  refineTable(q, mc, "C_3");

  // The least-C3 transfer, worked: the planets' states, the Lambert arc, C3, v_inf and the burns.
  std::vector<LambertIterate> log;
  const PorkchopCell cell = porkchopCell(spec, mc.cell.dep, mc.cell.arr, &log);
  const LambertSolution& L = cell.lambert;
  q.out("c3_dep_jd", cell.dep);
  q.out("c3_arr_jd", cell.arr);
  q.step("Time of flight of the least-C3 transfer", "t_f = t_a - t_d", {cell.arr, cell.dep}, cell.arr - cell.dep, "c3_tof_days");
  const Eigen::Vector3d &r1 = cell.r1, &r2 = cell.r2, &V1 = cell.vp1, &V2 = cell.vp2, &v1 = L.v1, &v2 = L.v2;
  const double r1n = r1.norm(), r2n = r2.norm();
  q.step((n1 + "'s distance from the Sun at departure (Standish Table 1)").c_str(), "r_1 = |\\mathbf{r}_1|", {r1.x(), r1.y(), r1.z()}, r1n);
  q.step((n1 + "'s heliocentric speed at departure").c_str(), "V_1 = |\\mathbf{V}_1|", {V1.x(), V1.y(), V1.z()}, V1.norm());
  q.step((n2 + "'s distance from the Sun at arrival").c_str(), "r_2 = |\\mathbf{r}_2|", {r2.x(), r2.y(), r2.z()}, r2n);
  q.step((n2 + "'s heliocentric speed at arrival").c_str(), "V_2 = |\\mathbf{V}_2|", {V2.x(), V2.y(), V2.z()}, V2.norm());
  const std::initializer_list<double> angle = {r1.x(), r1.y(), r1.z(), r2.x(), r2.y(), r2.z(), r1n, r2n};
  if (L.dnu <= kPi)
    q.step("Transfer angle (prograde)", "\\Delta\\nu = \\cos^{-1}\\frac{\\mathbf{r}_1 \\cdot \\mathbf{r}_2}{r_1 r_2}", angle, L.dnu * kRad);
  else
    q.step("Transfer angle (prograde, the long way round)", "\\Delta\\nu = 360^\\circ - \\cos^{-1}\\frac{\\mathbf{r}_1 \\cdot \\mathbf{r}_2}{r_1 r_2}", angle,
           L.dnu * kRad);
  std::vector<double> xs;
  for (std::size_t k = 0; k < log.size(); ++k) xs.insert(xs.end(), {double(k), log[k].x, log[k].residual});
  q.stepValue("Lambert's problem: Izzo's x by Householder's iteration (Izzo 2015, as orbit.lambert)", "[x] \\Phi = \\tau(x) - \\tau = 0", L.x);
  q.table({"k", "x_k", "\\Phi(x_k)"}, std::move(xs));
  q.step("Departure velocity on the arc", "v_1 = |\\mathbf{v}_1|", {v1.x(), v1.y(), v1.z()}, v1.norm());
  q.step("Characteristic energy C3 (the excess speed squared)", "C_3 = |\\mathbf{v}_1 - \\mathbf{V}_1|^2", {v1.x(), v1.y(), v1.z(), V1.x(), V1.y(), V1.z()},
         cell.c3, "c3_min_km2s2");
  q.step("Excess speed at departure", "v_{\\infty,1} = \\sqrt{C_3}", {cell.c3}, cell.vinf1);
  q.step("Arrival velocity on the arc", "v_2 = |\\mathbf{v}_2|", {v2.x(), v2.y(), v2.z()}, v2.norm());
  q.step("Excess speed at arrival", "v_{\\infty,2} = |\\mathbf{v}_2 - \\mathbf{V}_2|", {v2.x(), v2.y(), v2.z(), V2.x(), V2.y(), V2.z()}, cell.vinf2,
         "c3_vinf_arr_kms");
  const Departure dp = departure(p1->body->radius + alt1, cell.vinf1, p1->body->mu);
  q.step(("Parking orbit radius at " + n1).c_str(), "r_{p,dep} = R_{dep} + h_1", {p1->body->radius, alt1}, dp.hyp.rp);
  departureSteps(q, Leg::OfTransfer, dp, p1->body->mu, nullptr, nullptr, nullptr);
  if (captured) {
    const Capture cp = capture(cell.vinf2, p2->body->radius + alt2, 0.0, p2->body->mu);
    q.step(("Capture orbit radius at " + n2).c_str(), "r_{p,arr} = R_{arr} + h_2", {p2->body->radius, alt2}, cp.hyp.rp);
    captureSteps(q, Leg::OfTransfer, cp, 0.0, p2->body->mu, nullptr, nullptr, nullptr);
    q.step("Total Δv of the least-C3 transfer", "\\Delta v = \\Delta v_1 + \\Delta v_2", {cell.dvDep, cell.dvArr}, cell.dv, "c3_dv_kms");
  } else {
    q.out("c3_dv_kms", cell.dv);
  }

  // The least total delta-v: the same search on the other surface (its transfer's dates as outputs).
  const std::size_t id = static_cast<std::size_t>(bd) / arrJd.size(), jd = static_cast<std::size_t>(bd) % arrJd.size();
  q.stepValue("Least total Δv on the grid (its best node)", "\\Delta v_{grid} = \\Delta v(t_d, t_a),\\; \\text{the least over the nodes}",
              dv[static_cast<std::size_t>(bd)], "dv_grid_kms");
  const RefinedMinimum md = refineMinimum(spec, PorkchopObjective::DeltaV, depJd[id], arrJd[jd], w, hd, ha);
  if (!md.cell.ok) { q.fail(arr.endRow, "the least-Δv transfer could not be refined"); return; }
  q.stepValue("Least total Δv, refined below the grid spacing (as the least C3; dates in days from the node)",
              "\\Delta v_{min} = \\Delta v(t_d, t_a),\\; \\text{Newton steps on the quadratic of the neighbouring cells}", md.value, "dv_min_kms");
  refineTable(q, md, "\\Delta v");
  q.out("dv_dep_jd", md.cell.dep);
  q.out("dv_arr_jd", md.cell.arr);
  q.out("dv_tof_days", md.cell.arr - md.cell.dep);
  q.out("dv_c3_km2s2", md.cell.c3);
  q.out("dv_vinf_arr_kms", md.cell.vinf2);
  q.info("c3_dep_date", calendarDate(cell.dep).c_str());
  q.info("c3_arr_date", calendarDate(cell.arr).c_str());
  q.info("dv_dep_date", calendarDate(md.cell.dep).c_str());
  q.info("dv_arr_date", calendarDate(md.cell.arr).c_str());
}

}  // namespace

extern const ProblemDef kTransferPorkchop = {
    "transfer.porkchop", "Porkchop plot: launch windows between planets", "interplanetary",
    "C3 at departure, the arrival excess speed and the total Δv of every transfer between two planets over windows of departure "
    "and arrival dates (prograde Lambert arcs), with the least C3 and the least Δv refined between the grid's nodes.",
    "Give to (and from, default the Earth), the departure window dep_start … dep_end and the arrival window arr_start … arr_end "
    "as YYYY-MM-DD (00:00 UTC, taken as TDB) or Julian dates (…_jd); steps nodes per axis (default 60). Each cell is the "
    "prograde zero-revolution Lambert arc between the planets' positions (Standish's Table 1 at the dates); C3 = |v₁ − V₁|². "
    "Δv is the burn from a circular parking orbit at alt1_km plus, with alt2_km, the burn into a circular orbit at the target "
    "(Curtis, sec. 8.10). Each least value starts from the grid's best node and moves by Newton steps in a trust region of one "
    "grid spacing, never leaving the windows.",
    APSIS_ROWS(kIn), APSIS_ROWS(kOut),
    // Mars 2005: the Mars Reconnaissance Orbiter's window (it left on 2005-08-12 and arrived on 2006-03-10).
    "to=mars dep_start=2005-06-20 dep_end=2005-11-07 arr_start=2005-12-01 arr_end=2006-12-31 alt1_km=300 alt2_km=400",
    APSIS_SOLAR_SOLVER(solve), kNeedMuAndRadius, APSIS_NO_ERRATA};

}  // namespace apsis
