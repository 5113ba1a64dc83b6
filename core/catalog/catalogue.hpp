// The problem catalogue: solve(id, inputs) and the schema the page and CLI build from.
//
// This is the public contract of DESIGN.md ("The problem catalogue"): problem ids, input and
// output keys (with their unit in the name), and the solution shape. Each problem is one file
// under core/catalog/problems/, listed in core/catalog/registry.cpp. Nothing here throws, and no output is
// ever NaN or infinite.
#pragma once

#include <string_view>
#include <vector>

#include "types.hpp"

namespace apsis {

Solution solve(std::string_view problemId, const Inputs& inputs);

// Whether this build has problemId's solver (false for an unknown id, and for a solar-system
// problem in a build with APSIS_SOLAR_ELSEWHERE: core/catalog/problem.hpp).
bool solvesHere(std::string_view problemId);

const std::vector<ProblemSpec>& problems();
const ProblemSpec* findProblem(std::string_view id);

}  // namespace apsis
