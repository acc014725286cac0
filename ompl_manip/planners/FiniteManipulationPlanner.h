// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <memory>

#include "ompl_manip/planners/ManipulationPlannerBase.h"

namespace ompl_manip
{
    /** \brief The classical baseline that Sahbani, Cortes, Simeon (IROS 2002) improve on: manipulation planning with
        \e finite sets of grasps and placements sampled up front, then a transit/transfer graph search.

        Sampling (once per graph, with the planner's own ompl::RNG): K grasps per grasp class
        (ManipulationContext::sampleGrasp(rng, class)) and K placements per placement region
        (ManipulationContext::samplePlacement(rng, region)), plus the start and the goal placements (one if they are
        the same).

        Nodes: the start and the goal (object at rest, robot not grasping), and one grasping node per (grasp,
        placement) combination that has a valid CG∩CP configuration: IK of the gripper at graspTarget(p, g) (seeded
        by the start configuration, then by random configurations, at most ik_retries tries), refined by a Newton
        projection with the grasp and placement fixed (CGCPConstraint::projectJoints, so that the node has exactly
        its placement and grasp), valid with the object at rest (validAtRest) and with the object held
        (validAttached). Node generation polls the termination condition and resumes on the next solve().

        Edges (implicit, undirected): a transit between any two nodes of the same placement (a regrasp between two
        grasping nodes; the start/goal to the grasping nodes at their placement; the start to the goal if they
        share their placement), and a transfer between two grasping nodes of the same grasp at different
        placements. Edge validity is decided lazily by SubQuerySolver (straight joint-space line, then the
        transit_planner / transfer_planner within subquery_checks collision checks), one solver for transits and one for
       transfers; both outcomes are cached (an edge interrupted by the termination condition stays unknown).

        Search (as LazyPRM): Dijkstra from the start to the goal on an optimistic cost (joint-space distance between
        the end configurations, or the length of the found path once an edge is valid, + regrasp_cost per transit
        between two grasping nodes), skipping invalid edges; the route's unknown edges are evaluated in order until
        one fails (a failure marks the edge invalid, a success replaces its cost by the path's length) and the
        search is repeated. When the search returns a route whose edges are all known valid, the solution is built:
        consecutive edges of the same mode (same placement / same grasp) are merged into one PathSegment, each
        segment is re-checked at the planner's resolution (0.001) and shortcut in its own mode
       (SubQuerySolver::simplify, re-checked again; a failing shortcut keeps the original waypoints, a failing original
       rejects the route and invalidates its edges).

        Statuses: INVALID_START / INVALID_GOAL (not a valid CS state at rest at a placement), UNRECOGNIZED_GOAL_TYPE
        (goal not an ompl::base::GoalState), TIMEOUT (ptc became true), ABORT (every node generated and no route of
        edges that are not invalid is left: the finite graph is exhausted), EXACT_SOLUTION, CRASH (an exception
        inside solve(), see ManipulationPlannerBase::solve()).
        solve() twice continues with the same samples, nodes and edge cache; clear() forgets everything (and
        recreates the RNG); changing k also discards the graph.

        Parameters (params()): k (in [1, 64], default 4) and those of ManipulationPlannerBase (subquery_checks,
        shortcut_steps, ik_retries, regrasp_cost, transit_planner, transfer_planner and their planners' parameters).
        Statistics (statistics()): nodes, components, manipulationPaths (valid edges), regrasps, timeCGCP (sampling
        + IK/node generation), timeTransit, timeTransfer (edge evaluations and simplification), timeTotal,
        pathSegments; times in seconds, cumulated since clear() except timeTotal. Progress properties: "nodes INTEGER",
       "components INTEGER" (connected components of the graph of valid edges, start and goal included), "manipulation
       paths INTEGER" (valid edges found). */
    class FiniteManipulationPlanner : public ManipulationPlannerBase
    {
    public:
        /** \brief The requirements of ManipulationPlanner's constructor (\e si on a ManipulationStateSpace for
            \e problem, null: the space's); `std::make_shared<FiniteManipulationPlanner>(si)` is a PlannerAllocator. */
        explicit FiniteManipulationPlanner(const ompl::base::SpaceInformationPtr &si,
                                           ManipulationProblem::ConstPtr problem = nullptr);
        ~FiniteManipulationPlanner() override;

        /** \brief "k": the grasps sampled per grasp class and the placements per placement region, in [1, 64];
            a new value discards the graph. Throws Exception naming the value and the range where setParam("k")
            returns false. */
        void setK(int k);
        int getK() const;

        void clear() override;
        void setup() override;
        /** \brief Start, goal and grasping nodes (states at rest, tag: component of the valid-edge graph) and the
            valid edges (ManipulationGraphEdge of kind Transit or Transfer, cost: joint-space length). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Number of sampled grasps (K per class) and placements (K per region + start/goal) of the graph
            (0 before the first solve()). */
        std::size_t numSampledGrasps() const;
        std::size_t numSampledPlacements() const;

    private:
        /** \brief Samples the graph for the query (once per query), generates its nodes and searches routes. */
        ompl::base::PlannerStatus solveChecked(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief The lazy search (see the class comment) until a route's solution is built (true), the finite graph
            is exhausted (\e status ABORT) or \e ptc is true. */
        bool searchRoutes(const ompl::base::PlannerTerminationCondition &ptc, ManipulationPath &path,
                          ompl::base::PlannerStatus &status);

        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_manip
