// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: the query of ManipulationPlanner (section 3.3 of the paper).
#include "ompl_manip/planners/CGCPRefinement.h"
#include "ompl_manip/planners/GraphLinks.h"
#include "ompl_manip/planners/NodeGeneration.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/RegraspRemoval.h"

namespace ompl_manip
{
    /** \brief The query: start and goal become graph nodes linked by transit paths to nodes at their own placements;
        Dijkstra finds the cheapest route, an edge costing its joint-space length plus regrasp_cost per regrasp it
        makes. A CG∩CP edge's regrasps are known only once it is refined (CGCPRefiner): the first time it is on a
        route it is refined, its regrasp count and length replace the geodesic's (cached with its pieces), and the
        route is searched again, until every CG∩CP edge of the route is refined (lazy, as LazyPRM checks edges).
        The route's transit/transfer edges are
       then re-checked (and repaired) at the fine resolution; unnecessary regrasps are removed (RegraspRemover); each
       segment is shortcut inside its own mode and re-checked on both grids (solutionMotionValid()). An edge that cannot
       be refined or repaired is disabled and the search is repeated. */
    class SolutionBuilder
    {
    public:
        SolutionBuilder(PlannerCore &core, NodeGenerator &nodes, GraphLinker &links)
            : c_(core), nodes_(nodes), links_(links), refiner_(core), remover_(core)
        {
        }

        /** \brief Attaches start and goal if they are not connected yet, then searches routes and builds the first
            one that refines into a valid path (at most 20 routes). */
        bool tryQuery(ManipulationPath &path);
        /** \brief tryQuery() for the anytime improvement: false at once when the cheapest route is the one the last
            solution was built on (its path would be the same). */
        bool tryNewRoute(ManipulationPath &path);
        /** \brief For the anytime improvement: the regrasp removal again on the finished solution \e path (its sampled
            pass draws new grasps each time), the result re-checked and shortcut as in buildSolution(); \e path is
            replaced and true returned only when that removed a regrasp. Not for problems with approach motions
            (their segments do not alternate transit and transfer). */
        bool removeMoreRegrasps(ManipulationPath &path);

    private:
        /** \brief Links the query node \e qn (start or goal) by a transit path to a new node at its own placement
            (random grasp, IK seeded by its configuration); that node joins the graph like any node (linked by
            LINKED_IN_GnP to every component, no visibility rule). At most query_nodes such nodes per query node. */
        bool attachQueryNode(int qn);
        /** \brief Builds the manipulation path along \e edges from node \e from; false (and \e badEdge set) when an
            edge cannot be refined or repaired (\e badEdge stays -1 when the termination condition interrupted). */
        bool buildSolution(int from, const std::vector<int> &edges, ManipulationPath &path, int &badEdge);
        /** \brief The segments of edge \e e traversed from node \e cur: a transit/transfer edge's re-checked and
            repaired at the fine resolution the first time, a CG∩CP edge's refinement (refineEdge()); false if that
            fails. */
        bool edgeSegments(int e, int &cur, std::vector<PathSegment> &segs);
        /** \brief Refines the CG∩CP edge \e e at the fine resolution (once): its pieces become its segments, its
            regrasps and length theirs. False (and the edge disabled) when the refinement fails and the planner was
            not interrupted. */
        bool refineEdge(int e);
        /** \brief refineEdge() for each CG∩CP edge of the route not refined yet; true when the route's cost
            changed (a refined edge regrasps, is longer than its geodesic, or was disabled): search again. */
        bool costRoute(const std::vector<int> &edges);
        /** \brief Re-checks \e s at the current (fine) resolution and on the validator's grid, and repairs each
            motion that fails by a sub-query between its two waypoints (the exploration checked it at a coarser step,
            so a grazing contact may have been stepped over). False if a waypoint is out of bounds or in collision,
            or a repair fails. */
        bool verifyAndRepair(PathSegment &s);
        /** \brief The end of buildSolution(): each segment re-checked on both grids (repaired where it fails) and
            shortcut inside its mode; false when a segment cannot be repaired (its index in \e failed, if given). */
        bool finishSegments(std::vector<PathSegment> &segs, std::size_t *failed = nullptr);

        /** \brief Regrasp removals at the exploration step per solution whose result fails its re-check before
            one at the fine step (buildSolution()). */
        static constexpr unsigned int kRemovalAttempts = 3;

        /** \brief The route of the last solution built (edge indices). */
        std::vector<int> lastRoute_;
        bool skipLastRoute_{false};

        PlannerCore &c_;
        NodeGenerator &nodes_;
        GraphLinker &links_;
        CGCPRefiner refiner_;
        RegraspRemover remover_;
    };
}  // namespace ompl_manip
