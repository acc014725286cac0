// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <memory>

#include "ompl_manip/planners/ManipulationGraph.h"
#include "ompl_manip/planners/ManipulationPlannerBase.h"

namespace ompl_manip
{
    enum class ExplorationEnd;  // PlannerCore.h (internal to the planners module)

    /** \brief Sahbani, Cortes, Simeon, "A probabilistic algorithm for manipulation planning under continuous grasps
        and placements", IROS 2002: a manipulation graph of CG∩CP nodes grown by EXPAND_GRAPH, queried for a path
        between the start and goal of a ManipulationProblem. A drop-in ompl::base::Planner on the SpaceInformation
        of a ManipulationSetup (robot joints + object pose).

        solve(ptc) alternates EXPAND_GRAPH (Figure 4) with the query (start and goal linked by transit paths to
        nodes at their own placements; shortest route by Dijkstra; CG∩CP edges refined into transfer/transit
        pieces; each segment shortcut inside its mode). The graph is kept between solve() calls until clear().
        Statuses: INVALID_START / INVALID_GOAL (not a valid CS state at rest at a placement),
        UNRECOGNIZED_GOAL_TYPE (goal is not an ompl::base::GoalState), TIMEOUT (ptc became true),
        ABORT (the start or the goal has no reachable grasp, found at a stall of the exploration: "no expansion in
        MAX_NTRY tries"; or the opt-in max_nodes cap: "node cap reached"; the path info's "exploration end" says
        which), EXACT_SOLUTION, CRASH (an
        exception inside solve(), see ManipulationPlannerBase::solve()).
        Parameters (params(); `ompl_manip params PROBLEM.yaml` lists them with their values and the ranges they
        accept, setParam() returns false outside them): those of
        ManipulationPlannerBase and max_ntry, max_nodes, in_gnp_bias, regrasp_ratio, existing_node_ratio,
        resolution (the solution's collision-checking step, rad/m), explore_resolution (the exploration's),
        geodesic_step, use_visibility, expand_in_cgcp, remove_regrasps, link_candidates, transfer_candidates,
        transfer_components, query_nodes, adaptive_strategy, ik_seed_ratio, near_sample_ratio, near_sample_std,
        frontier_ratio, keep_frontier_regrasps, axis_walk_ratio, subquery_budget_factor, subquery_min_checks,
        subquery_full_ratio, subquery_full_share, lazy_transits, removal_queries, threads, optimize,
        stall_transfer_planner, query_transit_planner. What each of the additions to the paper does:
        docs/architecture.md ("The planner loop", "Exploration", "Stalls and how a run ends", "Query transits",
        "Budgets in work counts").

        optimize (default 0; on as well when the problem definition has an ompl::base::OptimizationObjective): after
        the first solution, solve() keeps improving it until the termination condition (improveSolution()): fewer
        regrasps first, then a shorter joint-space length; progress properties "best regrasps", "best length",
        "improvements". It runs on the calling thread (threads then races for nothing). Without it the first
        solution is returned.

        threads (default 1): with N > 1, solve() races this planner against N - 1 others on their own threads, each
        with its own ManipulationSetup (context, graph, RNG) of the same problem, these parameters and this
        problem definition's start and goal, each seeded from this planner's RNG. The winner is the racer whose exact
        solution took the least work (collision checks), not the first in time: a racer stops once its work exceeds
        the best solution's, and the winner's path, statistics and graph become this planner's (the next solve()
        continues from that graph). So a seed fixes the run with threads > 1 as well (sub-planners that keep an RNG
        of their own, e.g. RRT or KPIECE1, draw its seed from OMPL's global sequence in thread order: with them only
        threads = 1 is reproducible; docs/architecture.md, "Determinism"). */
    class ManipulationPlanner : public ManipulationPlannerBase
    {
    public:
        /** \brief \e si must be built on a ManipulationStateSpace (see ManipulationSetup or
            createManipulationSpaceInformation()) for \e problem (null: the space's problem, so that
            `std::make_shared<ManipulationPlanner>(si)` is an ompl::base::PlannerAllocator); throws Exception
            otherwise. */
        explicit ManipulationPlanner(const ompl::base::SpaceInformationPtr &si,
                                     ManipulationProblem::ConstPtr problem = nullptr);
        ~ManipulationPlanner() override;

        /** \brief Typed setters and getters of the main parameters (those of ManipulationPlannerBase too). Each
            setter checks its value as setParam() does, but throws Exception naming the parameter, the value and its
            range where setParam() returns false. */
        /** \brief "max_ntry": MAX_NTRY, the expansion tries that may fail in a row (or pass without fewer
            components) before the exploration counts as stalled and changes what it tries, in [1, 1e9]. */
        void setMaxNtry(unsigned int tries);
        unsigned int getMaxNtry() const;
        /** \brief "max_nodes": the most nodes of the manipulation graph, in [3, 1e9]. */
        void setMaxNodes(unsigned int nodes);
        unsigned int getMaxNodes() const;
        /** \brief "in_gnp_bias": the probability of the expansion strategy that grows a new placement, in [0, 1]. */
        void setInGnPBias(double bias);
        double getInGnPBias() const;
        /** \brief "resolution": the collision-checking step of the solution (rad, m), in [0.001, 1]. */
        void setResolution(double step);
        double getResolution() const;
        /** \brief "explore_resolution": the collision-checking step of the exploration (rad, m), in [0.001, 1]. */
        void setExploreResolution(double step);
        double getExploreResolution() const;
        /** \brief "remove_regrasps": whether the solution's unneeded regrasps are removed. */
        void setRemoveRegrasps(bool remove);
        bool getRemoveRegrasps() const;
        /** \brief "threads": planners raced by solve() (see the class comment), in [1, 64]. */
        void setThreads(unsigned int threads);
        unsigned int getThreads() const;
        /** \brief "stall_transfer_planner": the planner of the transfer sub-queries while the exploration is stalled
            (GraphExpansion::escalate(); LBKPIECE1 by default, "none": transfer_planner then too), by name (one of
            geometricPlannerNames()); its parameters become "stall_transfer_planner.NAME". */
        void setStallTransferPlanner(const std::string &name);
        const std::string &getStallTransferPlanner() const;
        /** \brief "query_transit_planner": the second planner of the transits that attach the start or the goal to
            a new node (SolutionBuilder::attachQueryNode()): after a failure of transit_planner there, the one of
            the two with the higher success rate from that query node runs (LBKPIECE1 by default, "none":
            transit_planner always), by name (one of geometricPlannerNames()); its parameters become
            "query_transit_planner.NAME". */
        void setQueryTransitPlanner(const std::string &name);
        const std::string &getQueryTransitPlanner() const;

        void clear() override;
        void setup() override;
        /** \brief The graph's nodes (states at rest; tag: component) and edges (ManipulationGraphEdge). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The manipulation graph built so far. */
        const ManipulationGraph &graph() const;

    private:
        /** \brief solveRace() with threads > 1 (and no anytime improvement), else solveHere(). */
        ompl::base::PlannerStatus solveChecked(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief solve() on this planner's own graph, on the calling thread. */
        ompl::base::PlannerStatus solveHere(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief solve() with threads > 1: races this planner against threads - 1 others (see "threads"). */
        ompl::base::PlannerStatus solveRace(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief Adopts the graph, path and figures of racer \e winner (solveRace()). */
        void adoptRacer(const ManipulationPlanner &winner, const ompl::time::point &t0);
        /** \brief The racers of solveRace(): as many as threads - 1, with this planner's parameters and query. */
        void prepareRacers();
        /** \brief Adds the start and goal of \e query to the graph unless they are its query nodes already. */
        void addQueryNodes(const Query &query);
        /** \brief After max_ntry failed expansion tries (\e stalled says which kind): false when the run ends (node
            cap, or no stall move left: \e end says which), else the stall moves of the next level are on. */
        bool stallMove(const char *stalled, ExplorationEnd &end);

        void declareExplorationParams();
        void declareRoutingParams();
        void declareBudgetParams();
        /** \brief The parameter optimize and the best-cost progress properties (AnytimeImprovement.cpp). */
        void declareImprovement();
        /** \brief Whether solve() keeps improving after the first solution: optimize, or an optimization objective
            on the problem definition. */
        bool optimizing() const;
        /** \brief The anytime improvement: from the solution \e best, grows the graph and builds the cheapest new
            route's solution, keeping it when it regrasps less (or as often, and is shorter), until \e ptc, the
            graph cannot grow, or the objective (if any) is satisfied by a solution without regrasps. */
        void improveSolution(const ompl::base::PlannerTerminationCondition &ptc, ManipulationPath &best);

        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_manip

// ManipulationSetup (SimpleSetup + this planner for a problem) is what most programs use with the planner.
#include "ompl_manip/planners/ManipulationSetup.h"
