// SPDX-License-Identifier: BSD-3-Clause
// ompl::tools::Benchmark from outside the tree, as an OMPL user runs it: two ManipulationPlanner configurations on
// one SpaceInformation, OMPL's default Request (100 runs of at most 5 s each, simplify = true), the log written
// with ompl_manip::saveBenchmarkLog. tests/install/run_install_test.sh turns the log into a database with
// ompl_benchmark_statistics and checks it (tests/install/check_benchmark_db.py).
//   benchmark_example PROBLEM.yaml LOG
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <map>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/tools/BenchmarkLog.h"

int main(int argc, char **argv)
{
    if (argc < 3)
        return 2;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    auto problem = ompl_manip::loadProblem(argv[1]);
    ompl_manip::ManipulationSetup setup(problem);
    setup.applyParameters();
    ompl::tools::Benchmark benchmark(setup.simpleSetup(), problem->name);
    const std::map<std::string, std::map<std::string, std::string>> configs = {
        {"Manip-RRTConnect", {{"transit_planner", "RRTConnect"}, {"transfer_planner", "RRTConnect"}}},
        {"Manip-LazyPRM", {{"transit_planner", "LazyPRM"}, {"transfer_planner", "LazyPRM"}}},
    };
    for (const auto &[name, params] : configs)
    {
        auto planner = std::make_shared<ompl_manip::ManipulationPlanner>(setup.spaceInformation(), problem);
        for (const auto &[key, value] : params)
            if (!planner->params().setParam(key, value))
                return 2;
        planner->setName(name);
        benchmark.addPlanner(planner);
    }
    benchmark.setPostRunEvent(&ompl_manip::ManipulationPlanner::postRunEvent);
    benchmark.benchmark(ompl::tools::Benchmark::Request());
    ompl_manip::saveBenchmarkLog(benchmark, argv[2]);
    std::cout << "benchmark log written to " << argv[2] << std::endl;
    return 0;
}
