// SPDX-License-Identifier: BSD-3-Clause
// OMPL's path tools on the planner's solutions: how long each takes and what it does to the path.
//
//   path_tools_benchmark PROBLEM.yaml [PROBLEM.yaml ...] [--runs N] [--time S] [--seed N]
//
// For each problem, plans N solutions (one planner, cleared between runs, OMPL's RNG seeded once), then applies to a
// copy of each solution: SimpleSetup::simplifySolution() (what ompl::tools::Benchmark runs with its default
// Request: PathSimplifier::simplifyMax), simplifySolution(1.0), each PathSimplifier method on its own, and
// PathGeometric::interpolate(). Prints, per problem, a markdown table: median and maximum time of the tool, median
// state count before and after, median relative length change, and how many results were still manipulation
// solutions (PathGeometric::check(), then converted back with toManipulationPath and accepted by validatePath);
// each result that is not one is reported on stderr with the reason.
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace
{
    using Tool = std::function<void(og::SimpleSetup &, og::PathGeometric &)>;

    /** Runs simplifySolution through the SimpleSetup, on \e path installed as its solution. */
    Tool throughSimpleSetup(double seconds)
    {
        return [seconds](og::SimpleSetup &ss, og::PathGeometric &path)
        {
            const auto pdef = ss.getProblemDefinition();
            pdef->clearSolutionPaths();
            pdef->addSolutionPath(std::make_shared<og::PathGeometric>(path));
            ss.simplifySolution(seconds);
            path = ss.getSolutionPath();
        };
    }

    const std::vector<std::pair<std::string, Tool>> &tools()
    {
        static const std::vector<std::pair<std::string, Tool>> list = {
            {"SimpleSetup::simplifySolution()", throughSimpleSetup(0.0)},
            {"SimpleSetup::simplifySolution(1.0)", throughSimpleSetup(1.0)},
            {"reduceVertices", [](og::SimpleSetup &ss, og::PathGeometric &p)
             { og::PathSimplifier(ss.getSpaceInformation()).reduceVertices(p); }},
            {"shortcutPath", [](og::SimpleSetup &ss, og::PathGeometric &p)
             { og::PathSimplifier(ss.getSpaceInformation()).shortcutPath(p); }},
            {"collapseCloseVertices", [](og::SimpleSetup &ss, og::PathGeometric &p)
             { og::PathSimplifier(ss.getSpaceInformation()).collapseCloseVertices(p); }},
            {"smoothBSpline", [](og::SimpleSetup &ss, og::PathGeometric &p)
             { og::PathSimplifier(ss.getSpaceInformation()).smoothBSpline(p); }},
            {"findBetterGoal",
             [](og::SimpleSetup &ss, og::PathGeometric &p)
             {
                 og::PathSimplifier(ss.getSpaceInformation(), ss.getProblemDefinition()->getGoal())
                     .findBetterGoal(p, ob::plannerNonTerminatingCondition());
             }},
            {"perturbPath", [](og::SimpleSetup &ss, og::PathGeometric &p)
             { og::PathSimplifier(ss.getSpaceInformation()).perturbPath(p, 0.1); }},
            {"PathGeometric::interpolate()", [](og::SimpleSetup &, og::PathGeometric &p) { p.interpolate(); }},
        };
        return list;
    }

    struct Figures
    {
        std::vector<double> seconds, statesBefore, statesAfter, lengthChange;
        unsigned int valid{0};
    };

    double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    std::string num(double v, int precision = 3)
    {
        std::ostringstream s;
        s << std::setprecision(precision) << v;
        return s.str();
    }

    /** Why \e path is not a manipulation solution (PathGeometric::check(), then toManipulationPath and
        validatePath), or "" if it is one. */
    std::string whyNotASolution(const ompl_manip::ManipulationProblem &problem, const ob::SpaceInformationPtr &si,
                                const og::PathGeometric &path)
    {
        if (!path.check())
        {
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                if (!si->isValid(path.getState(i)))
                    return "PathGeometric::check(): state " + std::to_string(i) + " of " +
                           std::to_string(path.getStateCount()) + " is invalid";
                if (i > 0 && !si->checkMotion(path.getState(i - 1), path.getState(i)))
                {
                    using Motion = ompl_manip::ManipulationStateSpace::Motion;
                    const Motion m = si->getStateSpace()->as<ompl_manip::ManipulationStateSpace>()->classify(
                        path.getState(i - 1), path.getState(i));
                    return "PathGeometric::check(): the motion from state " + std::to_string(i - 1) + " to " +
                           std::to_string(i) + " of " + std::to_string(path.getStateCount()) + " (" +
                           (m == Motion::Transit    ? "transit"
                            : m == Motion::Transfer ? "transfer"
                                                    : "neither mode") +
                           ") is invalid";
                }
            }
            return "PathGeometric::check() failed";
        }
        try
        {
            const ompl_manip::PathValidationReport report =
                ompl_manip::validatePath(problem, ompl_manip::toManipulationPath(si, path));
            return report.valid ? "" : "validatePath: " + report.errors.front();
        }
        catch (const ompl_manip::Exception &e)
        {
            return e.what();
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app("OMPL's path tools on ompl_manip's solutions: time and effect of each");
    std::vector<std::string> problemFiles;
    unsigned int runs = 10;
    double timeLimit = 30.0;
    unsigned long seed = 1;
    app.add_option("problems", problemFiles, "problem files (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("--runs", runs, "solutions per problem")->capture_default_str();
    app.add_option("--time", timeLimit, "time limit per solve, s")->capture_default_str();
    app.add_option("--seed", seed, "OMPL RNG seed")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(seed);
        for (const std::string &file : problemFiles)
        {
            auto problem = ompl_manip::loadProblem(file);
            ompl_manip::ManipulationSetup setup(problem);
            setup.applyParameters();
            og::SimpleSetup &ss = setup.simpleSetup();
            const ob::SpaceInformationPtr &si = setup.spaceInformation();
            std::vector<Figures> figures(tools().size());
            unsigned int solved = 0;
            for (unsigned int r = 0; r < runs; ++r)
            {
                setup.planner()->clear();
                ss.getProblemDefinition()->clearSolutionPaths();
                if (ss.solve(timeLimit) != ob::PlannerStatus::EXACT_SOLUTION)
                    continue;
                ++solved;
                const og::PathGeometric planned = ss.getSolutionPath();
                for (std::size_t t = 0; t < tools().size(); ++t)
                {
                    og::PathGeometric path = planned;
                    const ompl::time::point start = ompl::time::now();
                    tools()[t].second(ss, path);
                    Figures &f = figures[t];
                    f.seconds.push_back(ompl::time::seconds(ompl::time::now() - start));
                    f.statesBefore.push_back(static_cast<double>(planned.getStateCount()));
                    f.statesAfter.push_back(static_cast<double>(path.getStateCount()));
                    f.lengthChange.push_back(100.0 * (path.length() / planned.length() - 1.0));
                    const std::string why = whyNotASolution(*problem, si, path);
                    if (why.empty())
                        ++f.valid;
                    else
                        std::cerr << problem->name << " run " << r + 1 << ", " << tools()[t].first << ": " << why
                                  << std::endl;
                }
            }
            std::cout << "\n" << problem->name << " (" << file << "): " << solved << "/" << runs << " solved\n\n";
            std::cout << "| tool | median time | max time | states before -> after (median) | length change "
                         "(median) | manipulation solutions |\n| --- | --- | --- | --- | --- | --- |\n";
            for (std::size_t t = 0; t < tools().size(); ++t)
            {
                const Figures &f = figures[t];
                const double maxTime = f.seconds.empty() ? 0.0 : *std::max_element(f.seconds.begin(), f.seconds.end());
                std::cout << "| " << tools()[t].first << " | " << num(median(f.seconds) * 1e3) << " ms | "
                          << num(maxTime * 1e3) << " ms | " << num(median(f.statesBefore)) << " -> "
                          << num(median(f.statesAfter)) << " | " << num(median(f.lengthChange), 2) << " % | " << f.valid
                          << "/" << solved << " |\n";
            }
        }
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << std::endl;
        return 2;
    }
}
