// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: the links of ManipulationPlanner's graph, inside and outside CG∩CP.
#include <map>
#include <utility>
#include <vector>

#include "ompl_manip/planners/NodeGeneration.h"
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief LINKED_IN_GnP (Figure 5: CG∩CP paths between nodes of one (class, region) pair) and LINKED_OUT_OF_GnP
        (Figure 7: transit and transfer paths, through the virtual nodes N_v1 = (p_N, g_Nij) and N_v2 = (p_Nij, g_N)),
        with the exploration's transits evaluated lazily (lazy_transits). */
    class GraphLinker
    {
    public:
        GraphLinker(PlannerCore &core, NodeGenerator &nodes) : c_(core), nodes_(nodes)
        {
        }

        /** \brief LINKED_IN_GnP: tries CG∩CP paths from node \e n to the nodes of the same (G_i, P_j) in the component
            \e comp (nearest first, at most link_candidates; \e nodeIndex, n's own index if it is in the graph, is
            skipped); on success returns the edge (edge.b set). */
        bool linkedInGnP(const ManipulationNode &n, int comp, ManipulationEdge &edge, int nodeIndex = -1);
        /** \brief LINKED_IN_GnP of \e n to every component of the graph except \e skip: the edges found. False if
            interrupted by the termination condition. */
        bool linksToComponents(const ManipulationNode &n, std::vector<ManipulationEdge> &links,
                               const std::set<int> &skip = {});

        /** \brief LINKED_OUT_OF_GnP: tries the nodes \e cands (of one component) until one is linked to node \e n by
            transfer/transit paths (linkedOutOfGnPPair()); the edge, if any. A pair that failed once is not tried
            again on this graph. */
        bool linkedOutOfGnP(int n, const std::vector<int> &cands, ManipulationEdge &edge);
        /** \brief Transfer/transit paths between nodes \e n and \e m: through Nv1 = (p_n, g_m) (transit n -> Nv1,
            transfer Nv1 -> m) or Nv2 = (p_m, g_n) (transfer n -> Nv2, transit Nv2 -> m); a transit only for the same
            placement, a transfer only for the same grasp. \e lazySegment: the index in \e segs of a transit not
            planned yet (-1: none). */
        bool linkedOutOfGnPPair(const ManipulationNode &n, const ManipulationNode &m, std::vector<PathSegment> &segs,
                                int &lazySegment);
        /** \brief Candidates of LINKED_OUT_OF_GnP from node \e n into every other component (by representative, for
            those that have any): its CG∩CP nodes not yet tried with \e n, nearest object position first, at most \e k
            per component. One pass over the graph's nodes. */
        std::map<int, std::vector<int>> transferTargets(int n, std::size_t k) const;
        /** \brief Distance between the object's positions at the placements of nodes \e a and \e b (m). */
        double objectDistance(int a, int b) const;

        /** \brief The transit of an exploration edge from \e a to \e b at \e p (both valid at rest): the straight
            line if it is collision-free; else with lazy_transits a segment of the two ends only, planned when its
            edge is first on a route (\e lazy set: most exploration transits are feasible but never on the
            solution's route), else a transit sub-query now. False if the sub-query fails. */
        bool explorationTransit(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                                PathSegment &segment, bool &lazy);
        /** \brief Plans the lazy transit of edge \e E (explorationTransit()) at the exploration step; false if it
            fails. */
        bool planLazySegment(ManipulationEdge &E);

    private:
        /** \brief Tries the CG∩CP paths from \e xn (the packed state of a node of pair \e sp) to the candidates
            \e cands (distance, node), nearest first, at most link_candidates; on success returns the edge. */
        bool linkToNearest(const CGCPSpace &sp, const Eigen::VectorXd &xn, std::vector<std::pair<double, int>> cands,
                           ManipulationEdge &edge);

        PlannerCore &c_;
        NodeGenerator &nodes_;
    };
}  // namespace ompl_manip
