// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Interface sketch agreed between modules; the planner module owns and completes this header.
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <memory>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/ManipulationGraph.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief Figures of one solve() (the columns of the paper's Figure 10). Times in seconds. */
    struct ManipulationStatistics
    {
        unsigned int nodes{0};
        unsigned int components{0};
        unsigned int manipulationPaths{0};
        unsigned int regrasps{0};
        double timeTotal{0.0};
        double timeCGCP{0.0};
        double timeTransit{0.0};
        double timeTransfer{0.0};
        /** \brief Segments of the manipulation path of the last solution (0 if none). */
        unsigned int pathSegments{0};
    };

    /** \brief Readable name of a planner status. OMPL 1.5.2's PlannerStatus::asString() has no entry for ABORT
        (it prints "Unknown status"); ManipulationPlanner returns ABORT when MAX_NTRY expansion tries failed in a
        row, which this names "Aborted (graph exhausted)". */
    std::string statusString(const ompl::base::PlannerStatus &status);

    /** \brief Sahbani, Cortes, Simeon, "A probabilistic algorithm for manipulation planning under continuous grasps
        and placements", IROS 2002: a manipulation graph of CG∩CP nodes grown by EXPAND_GRAPH, queried for a path
        between the start and goal of a ManipulationProblem. A drop-in ompl::base::Planner on the SpaceInformation
        of a ManipulationSetup (robot joints + object pose).

        solve(ptc) alternates EXPAND_GRAPH (Figure 4) with the query (start and goal linked by transit paths to
        nodes at their own placements; shortest route by Dijkstra; CG∩CP edges refined into transfer/transit
        pieces; each segment shortcut inside its mode). The graph is kept between solve() calls until clear().
        Statuses: INVALID_START / INVALID_GOAL (not a valid CS state at rest at a placement),
        UNRECOGNIZED_GOAL_TYPE (goal is not an ompl::base::GoalState), TIMEOUT (ptc became true),
        ABORT (MAX_NTRY expansion tries failed in a row: the graph is exhausted), EXACT_SOLUTION.
        Parameters (params()): max_ntry, max_nodes, in_gnp_bias, regrasp_ratio, existing_node_ratio, ik_retries,
        subquery_time, simplify_time, transit_planner, transfer_planner (+ "transit_planner." / "transfer_planner."
        parameters of the selected planners), resolution (the solution's collision-checking step, rad/m),
        explore_resolution (the exploration's), geodesic_step, use_visibility, expand_in_cgcp, remove_regrasps,
        link_candidates, transfer_candidates, transfer_components, query_nodes, regrasp_cost, adaptive_strategy,
        ik_seed_ratio, near_sample_ratio, near_sample_std, frontier_ratio, keep_frontier_regrasps, axis_walk_ratio,
        subquery_budget_factor, subquery_min_time, subquery_full_ratio, subquery_full_share, lazy_transits,
        removal_queries, threads (`ompl_manip params PROBLEM.yaml` lists them with their values and ranges). What
        each of the additions to the paper does: docs/architecture.md, "The planner loop".

        threads (default 1): with N > 1, solve() races this planner against N - 1 others on their own threads, each
        with its own ManipulationSetup (context, graph, RNG) of the same problem, these parameters and this
        problem definition's start and goal; the first exact solution stops the others, and its path, statistics
        and graph become this planner's (the next solve() continues from that graph). Which racer wins depends on
        timing, so a seed no longer fixes the run: the default keeps one thread. */
    class ManipulationPlanner : public ompl::base::Planner
    {
    public:
        /** \brief \e si must be built on a ManipulationStateSpace (see ManipulationSetup or
            createManipulationSpaceInformation()) for \e problem; throws Exception otherwise. */
        ManipulationPlanner(const ompl::base::SpaceInformationPtr &si, ManipulationProblem::ConstPtr problem);
        ~ManipulationPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The manipulation path of the last solution (empty if none). */
        const ManipulationPath &manipulationPath() const;
        /** \brief Figures of the last solve(). */
        ManipulationStatistics statistics() const;
        /** \brief The manipulation graph built so far. */
        const ManipulationGraph &graph() const;
        const ManipulationContext::ConstPtr &context() const;

        /** \brief For ompl::tools::Benchmark::setPostRunEvent: fills "nodes INTEGER", "components INTEGER",
            "manipulation paths INTEGER", "regrasps INTEGER", "time cgcp REAL", "time transit REAL",
            "time transfer REAL", "path segments INTEGER" from the planner's statistics() (no-op for other
            planners). */
        static void postRunEvent(const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run);

    private:
        /** \brief solve() on this planner's own graph, on the calling thread. */
        ompl::base::PlannerStatus solveHere(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief solve() with threads > 1: races this planner against threads - 1 others (see "threads"). */
        ompl::base::PlannerStatus solveRace(const ompl::base::PlannerTerminationCondition &ptc);

        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /** \brief SimpleSetup for a ManipulationProblem: builds the top-level space (group joints + object pose), its
        mode-aware validity checker and motion validator, start and goal states, and a ManipulationPlanner. */
    class ManipulationSetup
    {
    public:
        /** \brief \e problem must be finalized. Builds the space, start/goal states and the planner. */
        explicit ManipulationSetup(ManipulationProblem::ConstPtr problem);

        ompl::geometric::SimpleSetup &simpleSetup();
        const ompl::base::SpaceInformationPtr &spaceInformation() const;
        std::shared_ptr<ManipulationPlanner> planner() const;
        /** \brief Applies problem->plannerParams and \e overrides (name -> value) to the planner's params();
            throws InputError naming the unknown parameter or bad value: for a problem parameter the problem file and
            key planner.params.NAME; for an override the same, unless \e overridesSource is given (e.g. "command
            line"): then that source and the key "--param NAME". */
        void applyParameters(const std::map<std::string, std::string> &overrides = {},
                             const std::string &overridesSource = "");
        /** \brief Seeds OMPL's RNG (ompl::RNG::setSeed) then solves for at most \e seconds. */
        ompl::base::PlannerStatus solve(double seconds);
        /** \brief Seeds OMPL's RNG (ompl::RNG::setSeed) then solves until \e ptc says stop. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief The manipulation path of the last solution. */
        const ManipulationPath &manipulationPath() const;
        const ManipulationProblem::ConstPtr &problem() const
        {
            return problem_;
        }
        const ManipulationContext::ConstPtr &context() const
        {
            return context_;
        }

    private:
        ManipulationProblem::ConstPtr problem_;
        ManipulationContext::ConstPtr context_;
        std::shared_ptr<ompl::geometric::SimpleSetup> ss_;
        std::shared_ptr<ManipulationPlanner> planner_;
    };
}  // namespace ompl_manip
