// SPDX-License-Identifier: BSD-3-Clause
// Shared code of the demos (header only: every demos/*.cpp is built as its own program).
// A demo loads one problem of problems/, plans it with a fixed seed through ManipulationSetup, prints the row of
// the paper's Figure 10 (Sahbani, Cortes, Simeon, IROS 2002) and writes the path JSON, an HTML replay and a
// picture of the manipulation graph.
#pragma once
#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "ompl_manip/io/GraphExport.h"
#include "ompl_manip/io/PlanRun.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Seed.h"
#include "ompl_manip/util/TextFile.h"

namespace ompl_manip
{
    namespace demo
    {
        /** \brief Command line of a demo. */
        struct DemoOptions
        {
            /** \brief Problem file; default problems/NAME/NAME.yaml of the source tree. */
            std::string problem;
            /** \brief Directory the outputs are written to (created if missing). */
            std::string outDir{"."};
            /** \brief Time limit (s); "": the problem's planner.time_limit. */
            std::string time;
            /** \brief Seed in [1, MAX_SEED]; "": the problem's planner.seed. */
            std::string seed;
            /** \brief Planner parameters NAME=VALUE overriding the problem's planner.params. */
            std::vector<std::string> params;
            bool quiet{false};
        };

        /** \brief The problem file shipped with the sources for \e name. */
        inline std::string defaultProblem(const std::string &name)
        {
            return std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/" + name + "/" + name + ".yaml";
        }

        /** \brief Prints the Figure 10 columns of one run, one "key: value" per line, then one table row. */
        inline void printFigure10Row(const ManipulationProblem &problem, const ompl::base::PlannerStatus &status,
                                     const ManipulationStatistics &st)
        {
            std::printf("\nFigure 10 row (Sahbani et al. 2002), problem '%s', status %s\n", problem.name.c_str(),
                        ompl_manip::statusString(status).c_str());
            std::printf("  %-26s %9.3f s\n", "total time", st.timeTotal);
            std::printf("  %-26s %9.3f s\n", "computing CG∩CP", st.timeCGCP);
            std::printf("  %-26s %9.3f s  (transit %.3f s + transfer %.3f s)\n", "transit and transfer",
                        st.timeTransit + st.timeTransfer, st.timeTransit, st.timeTransfer);
            std::printf("  %-26s %9u\n", "nodes", st.nodes);
            std::printf("  %-26s %9u\n", "components", st.components);
            std::printf("  %-26s %9u\n", "manipulation paths", st.manipulationPaths);
            std::printf("  %-26s %9u\n", "regrasps (solution)", st.regrasps);
            std::printf("  %-26s %9u\n", "path segments", st.pathSegments);
            std::printf(
                "\n| problem | total (s) | CG∩CP (s) | transit+transfer (s) | nodes | manip. paths | regrasps |\n");
            std::printf("| %s | %.2f | %.2f | %.2f | %u | %u | %u |\n", problem.name.c_str(), st.timeTotal, st.timeCGCP,
                        st.timeTransit + st.timeTransfer, st.nodes, st.manipulationPaths, st.regrasps);
        }

        inline void printProblem(const ManipulationProblem &problem)
        {
            std::printf("problem '%s' (%s)\n", problem.name.c_str(), problem.sourceFile.c_str());
            std::printf("  robot '%s': %zu planning variables;", problem.robot->name().c_str(),
                        problem.group->dimension());
            std::printf(" object '%s'; %zu static bodies\n", problem.object->name.c_str(),
                        problem.scene->bodies.size());
            std::printf("  %zu grasp classes:", problem.grasps.size());
            for (const GraspClass &g : problem.grasps)
                std::printf(" %s(%zu)", g.name.c_str(), g.dimension());
            std::printf("; %zu placement regions:", problem.placements.size());
            for (const PlacementRegion &r : problem.placements)
                std::printf(" %s", r.name.c_str());
            std::printf("\n  time limit %.1f s, seed %lu\n", problem.timeLimit, problem.seed);
        }

        /** \brief Runs the demo of problem \e name. Returns the process exit code: 0 solved and the path passes the
            independent validator, 1 not solved or invalid path, 2 bad input or setup error. */
        inline int runDemo(const std::string &name, int argc, char **argv)
        {
            DemoOptions o;
            o.problem = defaultProblem(name);
            CLI::App app{"Plans the '" + name +
                         "' manipulation problem with a fixed seed and prints the paper's "
                         "Figure 10 figures; writes NAME_path.json, NAME_replay.html and NAME_graph.{dot,png}."};
            app.add_option("problem", o.problem, "problem file (default: " + o.problem + ")");
            app.add_option("--out-dir,-o", o.outDir, "directory for the outputs (default: .)");
            app.add_option("--time,-t", o.time, "time limit in seconds (default: the problem's planner.time_limit)");
            app.add_option("--seed,-s", o.seed, "random seed in [1, 4294967295] (default: the problem's planner.seed)");
            app.add_option("--param,-p", o.params, "planner parameter NAME=VALUE (repeatable)");
            app.add_flag("--quiet,-q", o.quiet, "only warnings and errors from OMPL");
            try
            {
                app.parse(argc, argv);
            }
            catch (const CLI::ParseError &e)
            {
                return app.exit(e);
            }
            ompl::msg::setLogLevel(o.quiet ? ompl::msg::LOG_WARN : ompl::msg::LOG_INFO);

            try
            {
                PlanRunOptions ro;
                if (!o.time.empty())
                    ro.time = parseTimeLimit(o.time, "command line", "--time");
                if (!o.seed.empty())
                    ro.seed = parseSeed(o.seed, "command line", "--seed");
                ro.params = parseParameterOverrides(o.params);
                std::filesystem::create_directories(o.outDir);
                const std::string base = (std::filesystem::path(o.outDir) / name).string();
                checkWritable(base + "_path.json", "command line", "--out-dir");
                ro.pathFile = base + "_path.json";
                ro.htmlFile = base + "_replay.html";
                ro.graphFiles.push_back(base + "_graph.dot");
                if (!findDotProgram().empty())
                    ro.graphFiles.push_back(base + "_graph.png");
                ManipulationProblem::Ptr problem = loadProblem(o.problem);
                ro.replayTitle = problem->name + " (seed " + std::to_string(ro.seed ? *ro.seed : problem->seed) + ")";
                PlanRun run(problem, ro);
                printProblem(*problem);

                const ompl::base::PlannerStatus status = run.solve();
                const ManipulationStatistics st = run.setup().planner()->statistics();
                printFigure10Row(*problem, status, st);
                for (const std::string &line : run.writeOutputs(status))
                    std::printf("%s\n", line.c_str());
                if (ro.graphFiles.size() == 1)
                    std::printf("graphviz 'dot' not found: no %s_graph.png\n", base.c_str());
                if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
                {
                    std::printf("no solution (status %s after %.1f s of at most %.1f s)\n",
                                ompl_manip::statusString(status).c_str(), st.timeTotal, run.timeLimit());
                    return 1;
                }
                const ManipulationPath path = run.path();
                std::printf("solution: %zu segments, %u transfers, %u regrasps, joint-space length %.3f\n",
                            path.segments.size(), path.numTransfers(), path.numRegrasps(), path.length());
                const PathValidationReport report = validatePath(*problem, path);
                if (!report.valid)
                {
                    std::printf("the independent validator REJECTS the path:\n");
                    for (const std::string &e : report.errors)
                        std::printf("  %s\n", e.c_str());
                    return 1;
                }
                std::printf("the independent validator accepts the path\n");
                return 0;
            }
            catch (const InputError &e)
            {
                std::cerr << "input error: " << e.what() << std::endl;
                return 2;
            }
            catch (const std::exception &e)
            {
                std::cerr << "error: " << e.what() << std::endl;
                return 2;
            }
        }
    }  // namespace demo
}  // namespace ompl_manip
