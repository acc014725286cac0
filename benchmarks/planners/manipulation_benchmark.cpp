// SPDX-License-Identifier: BSD-3-Clause
// ompl::tools::Benchmark of the manipulation planner on one problem file, comparing in the same run:
// ManipulationPlanner with RRTConnect and with PRM/LazyPRM sub-planners, the ablations (visibility rule off,
// CG∩CP expansion off) and, when built, the finite grasps/placements baseline for K = 4 and K = 16.
//
//   manipulation_benchmark PROBLEM.yaml [--runs N] [--time S] [--out LOG] [--only NAME,NAME...]
//
// Writes an OMPL benchmark log with ompl_manip::saveBenchmarkLog (the OMPL version filled in and every status
// named, see docs/architecture.md) that `ompl_benchmark_statistics LOG -d DB` turns into a database for Planner
// Arena and benchmarks/scripts/report.py.
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/tools/BenchmarkLog.h"
#include "ompl_manip/util/Exception.h"
#if __has_include("ompl_manip/planners/FiniteManipulationPlanner.h")
#include "ompl_manip/planners/FiniteManipulationPlanner.h"
#define OMPL_MANIP_HAVE_FINITE_BASELINE 1
#endif

int main(int argc, char **argv)
{
    CLI::App app("ompl::tools::Benchmark of ompl_manip's ManipulationPlanner and its baselines");
    std::string problemFile, logFile;
    unsigned int runs = 20;
    double timeLimit = 60.0;
    unsigned long seed = 1;
    std::vector<std::string> only;
    app.add_option("problem", problemFile, "problem file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("--runs", runs, "runs per planner")->capture_default_str();
    app.add_option("--time", timeLimit, "time limit per run, s")->capture_default_str();
    app.add_option("--seed", seed, "OMPL RNG seed")->capture_default_str();
    app.add_option("--out", logFile, "benchmark log (default: <problem name>.log)");
    app.add_option("--only", only, "run only these configurations (names as printed)")->delimiter(',');
    CLI11_PARSE(app, argc, argv);

    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(seed);
        auto problem = ompl_manip::loadProblem(problemFile);
        ompl_manip::ManipulationSetup setup(problem);
        setup.applyParameters();
        auto &ss = setup.simpleSetup();
        if (logFile.empty())
            logFile = problem->name + ".log";

        struct Config
        {
            std::string name;
            std::map<std::string, std::string> params;
            bool finite{false};
            unsigned int k{0};
        };
        std::vector<Config> configs = {
            {"Manip-RRTConnect", {{"transit_planner", "RRTConnect"}, {"transfer_planner", "RRTConnect"}}},
            {"Manip-PRM", {{"transit_planner", "PRM"}, {"transfer_planner", "PRM"}}},
            {"Manip-LazyPRM", {{"transit_planner", "LazyPRM"}, {"transfer_planner", "LazyPRM"}}},
            {"Manip-NoVisibility", {{"use_visibility", "0"}}},
            {"Manip-NoCGCPExpansion", {{"expand_in_cgcp", "0"}}},
            // RRTConnect sub-planners, two racing planners (the "threads" parameter): the machine's two cores
            {"Manip-2threads", {{"threads", "2"}}},
        };
#ifdef OMPL_MANIP_HAVE_FINITE_BASELINE
        configs.push_back({"Finite-K4", {}, true, 4});
        configs.push_back({"Finite-K16", {}, true, 16});
#endif
        ompl::tools::Benchmark b(ss, problem->name);
        b.addExperimentParameter("problem", "STRING", problemFile);
        for (const auto &c : configs)
        {
            if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end())
                continue;
            // a PlannerAllocator of OMPL's: the planner takes its problem from the SpaceInformation (a
            // ManipulationStateSpace of the problem), so the allocator needs nothing else but its configuration
            b.addPlannerAllocator(
                [c, problem](const ompl::base::SpaceInformationPtr &s) -> ompl::base::PlannerPtr
                {
                    std::shared_ptr<ompl_manip::ManipulationPlannerBase> p;
#ifdef OMPL_MANIP_HAVE_FINITE_BASELINE
                    if (c.finite)
                    {
                        auto f = std::make_shared<ompl_manip::FiniteManipulationPlanner>(s);
                        f->setK(static_cast<int>(c.k));
                        p = f;
                    }
#endif
                    if (!p)
                        p = std::make_shared<ompl_manip::ManipulationPlanner>(s);
                    for (const auto &kv : problem->plannerParams)
                        if (p->params().hasParam(kv.first) && !p->params().setParam(kv.first, kv.second))
                            throw ompl_manip::Exception("benchmark configuration " + c.name + ": cannot set " +
                                                        kv.first + " = " + kv.second + " of the problem");
                    for (const auto &kv : c.params)
                        if (!p->params().setParam(kv.first, kv.second))
                            throw ompl_manip::Exception("benchmark configuration " + c.name + ": cannot set " +
                                                        kv.first + " = " + kv.second);
                    p->setName(c.name);
                    return p;
                });
        }
        std::atomic<unsigned int> done{0};
        b.setPreRunEvent(
            [&](const ompl::base::PlannerPtr &p) {
                std::cerr << "[benchmark] " << p->getName() << " run " << (done % runs) + 1 << "/" << runs << std::endl;
            });
        b.setPostRunEvent(
            [&](const ompl::base::PlannerPtr &p, ompl::tools::Benchmark::RunProperties &run)
            {
                // the run's manipulation figures, for both planner classes
                ompl_manip::ManipulationPlannerBase::postRunEvent(p, run);
                ++done;
                std::cerr << "[benchmark] " << p->getName() << " solved=" << run["solved BOOLEAN"]
                          << " time=" << run["time REAL"] << " s" << std::endl;
            });
        // OMPL's default simplify = true: the solution's simplification time and length are recorded as by any
        // Benchmark (the planner's manipulation figures above are of its own path, before that)
        ompl::tools::Benchmark::Request req(timeLimit, 8192.0, runs, 0.5, true, false);
        b.benchmark(req);
        ompl_manip::saveBenchmarkLog(b, logFile);
        std::cout << "wrote " << logFile << std::endl;
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << std::endl;
        return 2;
    }
}
