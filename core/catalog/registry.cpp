// The registry: one line per problem. A problem is defined in its own file under
// core/catalog/problems/ (rows, example, solver, errata) as one ProblemDef; adding a problem is that
// file and one line here. tests/core/test_layout.cpp checks that every problem id is defined in
// exactly one file of core/catalog/problems/ and appears in no other core file.
#include "registry.hpp"

// X(symbol) for each problem, in catalogue order; S(symbol) for a problem of the solar system,
// whose solver the page's first wasm module leaves to its second (core/catalog/problem.hpp
// APSIS_SOLAR_SOLVER; CMakeLists.txt): that second module, built with APSIS_SOLAR_ONLY, lists
// the S problems alone. Every other build lists both, in this order.
#define APSIS_PROBLEMS(X, S)      \
  X(kOrbitShape)             \
  X(kOrbitTwoPoints)         \
  X(kOrbitFromState)         \
  X(kOrbitToState)           \
  X(kOrbitKepler)            \
  X(kEarthSiteSpeed)         \
  X(kLaunchInclination)      \
  X(kLaunchAzimuth)          \
  X(kLaunchDeltaV)           \
  X(kLaunchInitialConditions)\
  X(kTimeGmst)               \
  X(kTransferHohmann)        \
  X(kTransferBielliptic)     \
  X(kManeuverPlaneChange)    \
  X(kOrbitPropagate)         \
  X(kOrbitTimeOfFlight)      \
  X(kOrbitLambert)           \
  S(kOrbitMoid)              \
  S(kOrbitEphemeris)         \
  X(kLaunchWindow)           \
  X(kOrbitJ2)                \
  X(kRocketEquation)         \
  X(kRocketStaging)          \
  S(kTransferDeparture)      \
  S(kTransferCapture)        \
  S(kManeuverFlyby)          \
  S(kTransferInterplanetary) \
  S(kTransferPorkchop)       \
  /* one line a problem, each ending in a backslash, so that a new line touches no other */

namespace apsis {

#define APSIS_DECLARE(sym) extern const ProblemDef sym;
APSIS_PROBLEMS(APSIS_DECLARE, APSIS_DECLARE)
#undef APSIS_DECLARE

namespace {
#define APSIS_ENTRY(sym) &sym,
#define APSIS_NONE(sym)
#ifdef APSIS_SOLAR_ONLY
const ProblemDef* const kRegistry[] = {APSIS_PROBLEMS(APSIS_NONE, APSIS_ENTRY)};
#else
const ProblemDef* const kRegistry[] = {APSIS_PROBLEMS(APSIS_ENTRY, APSIS_ENTRY)};
#endif
#undef APSIS_NONE
#undef APSIS_ENTRY
}  // namespace

const ProblemDef* const* registryBegin() { return kRegistry; }
std::size_t registrySize() { return sizeof(kRegistry) / sizeof(kRegistry[0]); }

}  // namespace apsis
