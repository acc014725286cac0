// SPDX-License-Identifier: BSD-3-Clause
// The README's API example, built against the installed package by tests/install/run_install_test.sh.
#include <ompl/util/RandomNumbers.h>

#include <iostream>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    ompl::RNG::setSeed(1);                                       // before anything creates an RNG: reproducible
    auto problem = ompl_manip::loadProblem(argv[1]);             // YAML (docs/problem-format.md); throws InputError
    ompl_manip::ManipulationSetup setup(problem);                // SimpleSetup on (group joints + object pose)
    setup.applyParameters({{"transit_planner", "RRTConnect"}});  // any ManipulationPlanner::params() entry
    ompl::base::PlannerStatus status = setup.solve(10.0);
    std::cout << "status: " << status.asString() << std::endl;
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return 1;
    const ompl_manip::ManipulationPath &path = setup.manipulationPath();  // transit/transfer segments
    const ompl_manip::ManipulationStatistics stats = setup.planner()->statistics();
    std::cout << path.segments.size() << " segments, " << path.numRegrasps() << " regrasps, " << stats.nodes << " nodes"
              << std::endl;
    ompl_manip::writePathJson(*problem, path, "solution.path.json");
    // The PathGeometric on the top-level space, for OMPL's own tools:
    std::cout << "geometric path states: " << setup.simpleSetup().getSolutionPath().getStateCount() << std::endl;
    // Independent re-check (no planner code involved):
    const ompl_manip::PathValidationReport report = ompl_manip::validatePath(*problem, path);
    std::cout << (report.valid ? "validated" : "INVALID") << std::endl;
    return report.valid ? 0 : 3;
}
