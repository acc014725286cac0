// SPDX-License-Identifier: BSD-3-Clause
// One planning run as the command-line tool and the demos do it: options checked before planning, one seeding
// place, the planner parameters, the solve, the outputs (docs/cli.md).
#pragma once
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip
{
    /** \brief Longest time limit of a run (s), about 31.7 years. OMPL's timed termination condition adds the limit
        to the clock in 64-bit nanoseconds: beyond about 9.2e9 s that overflows and the run stops at once. */
    constexpr double MAX_TIME_LIMIT = 1e9;

    /** \brief \e seconds when it is a time limit in (0, MAX_TIME_LIMIT]; otherwise throws InputError(\e source,
        \e key, "expected a time limit in seconds in (0, 1e+09], got VALUE") (NaN, 0, negative, too long). */
    double checkTimeLimit(double seconds, const std::string &source, const std::string &key);

    /** \brief \e text as a time limit: a decimal number (all of \e text) that passes checkTimeLimit(). Throws
        InputError(\e source, \e key, ...) otherwise. */
    double parseTimeLimit(const std::string &text, const std::string &source, const std::string &key);

    /** \brief "name=value" strings (the --param options) as a map name -> value. Throws InputError("command line",
        "--param", ...) for an entry without '=' or without a name, and for a name given twice. */
    std::map<std::string, std::string> parseParameterOverrides(const std::vector<std::string> &nameValues);

    /** \brief What one run of `ompl_manip plan` or of a demo is asked to do. Errors about these name the source
        "command line" and the option (--time, --seed, --param NAME, --out, --html, --graph). */
    struct PlanRunOptions
    {
        /** \brief Time limit (s) from --time; unset: the problem's planner.time_limit. */
        std::optional<double> time;
        /** \brief Seed from --seed (parseSeed: [1, MAX_SEED]); unset: the problem's planner.seed. */
        std::optional<unsigned long> seed;
        /** \brief OMPL planner of the transit and transfer sub-queries (--planner): sets the planner parameters
            transit_planner and transfer_planner unless \e params sets them; "" keeps the defaults. */
        std::string planner;
        /** \brief Planner parameters name -> value (--param), over the problem's planner.params. */
        std::map<std::string, std::string> params;
        /** \brief Path JSON to write after an exact solution (--out); "" writes none. */
        std::string pathFile;
        /** \brief Also write ManipulationPath::timing into the path JSON (PathJsonOptions::timing). */
        bool pathTiming{false};
        /** \brief HTML replay to write after an exact solution (--html); "" writes none. */
        std::string htmlFile;
        /** \brief Title of the replay; "" the problem's name. */
        std::string replayTitle;
        /** \brief Manipulation graph files written after the run, solved or not (--graph): .graphml, .dot, .gv or
            .png (rendered by graphviz `dot`). */
        std::vector<std::string> graphFiles;
    };

    /** \brief One planning run. The constructor checks everything that could otherwise fail only after planning.
        Then solve() and writeOutputs(). */
    class PlanRun
    {
    public:
        /** \brief Checks the time limit (\e options.time, else the problem's planner.time_limit: checkTimeLimit),
            the seed (\e options.seed, else the problem's planner.seed, at most MAX_SEED), the graph extensions
            (and `dot` for a PNG) and that every output file can be written (checkWritable); then seeds OMPL's
            random numbers (setSeed: before the ManipulationSetup creates any generator, so the seed fixes the
            run), builds the ManipulationSetup and applies the planner parameters. Throws InputError naming the
            problem file or "command line" with the key. */
        PlanRun(ManipulationProblem::Ptr problem, PlanRunOptions options);

        /** \brief Solves for at most timeLimit() seconds, or until \e stop says stop (e.g. an interrupt). */
        ompl::base::PlannerStatus solve(
            const ompl::base::PlannerTerminationCondition &stop = ompl::base::plannerNonTerminatingCondition());

        /** \brief The solution as written: the planner's manipulation path, its timing filled from the planner's
            statistics (s: "total", "cgcp", "transit", "transfer") and no wall-clock figure in its info. */
        ManipulationPath path() const;

        /** \brief Writes the outputs for a run that ended with \e status: every graph file, and for an exact
            solution the path JSON and the replay. Returns one line per file written, e.g. "path written to
            FILE". Throws Exception when a file cannot be written after all (disk full, directory removed). */
        std::vector<std::string> writeOutputs(const ompl::base::PlannerStatus &status) const;

        ManipulationSetup &setup()
        {
            return *setup_;
        }
        const ManipulationProblem &problem() const
        {
            return *problem_;
        }
        /** \brief The time limit of solve() (s). */
        double timeLimit() const
        {
            return timeLimit_;
        }
        /** \brief The seed the run was seeded with. */
        unsigned long seed() const
        {
            return seed_;
        }

    private:
        ManipulationProblem::Ptr problem_;
        PlanRunOptions options_;
        double timeLimit_{0.0};
        unsigned long seed_{1};
        std::unique_ptr<ManipulationSetup> setup_;
    };
}  // namespace ompl_manip
