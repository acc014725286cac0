// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: EXPAND_GRAPH and its three strategies (Figures 4-7 of the paper).
#include <array>
#include <string>

#include "ompl_manip/planners/GraphLinks.h"
#include "ompl_manip/planners/NodeGeneration.h"
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief One expansion step of the manipulation graph: EXPAND_GRAPH (Figure 4) draws a strategy
        (RANDOM_STRATEGY) until one of EXPAND_IN_GnP (Figure 5), EXPAND_USING_REGRASPING (Figure 6) or
        EXPAND_USING_TRANSFER (Figure 7) expands the graph, at most MAX_NTRY times. */
    class GraphExpansion
    {
    public:
        GraphExpansion(PlannerCore &core, NodeGenerator &nodes, GraphLinker &links)
            : c_(core), nodes_(nodes), links_(links)
        {
        }

        /** \brief EXPAND_GRAPH (Figure 4): up to max_ntry random strategies until one expands the graph. */
        bool expandGraph();

        /** \brief After a stall (expandGraph() failed: max_ntry tries in a row; or max_ntry expansions without the
            number of components going below its least so far): whether the graph can still grow towards the query,
            with \e why set when not. It cannot when no grasp at the start's or at the goal's placement is
            reachable (queryEndReachable()): every route begins and ends with one. Otherwise the stall moves go one
            level up (PlannerCore::stallLevel, at most maxStallLevel), which change what the next tries do:
            NEW_NODE draws half its placements uniformly with random IK seeds (fresh components away from the
            existing ones), the sub-query budgets get at least minWork x 4^level collision checks (up to the
            sub-query limit), the node pairs LINKED_OUT_OF_GnP tried in vain are tried again (with that budget), and
            EXPAND_USING_TRANSFER takes (1 + level) x transfer_candidates candidates per component from
            (1 + level) x transfer_components components, the adaptive strategy weights are off, and the transfer
            sub-queries run stall_transfer_planner (LBKPIECE1 by default) instead of transfer_planner. The moves stay
            on until the number of components goes below its least so far (endStall()). */
        bool escalate(std::string &why);

        /** \brief Whether a CG∩CP node at the placement of the query's start (\e end 0) or goal (1) was made, or can
            be: random grasps (any class) tried by NodeGenerator::nodeAt() seeded by the query configuration, as the
            query's own attachment does, until one works; false after queryEndTries() grasps that all failed (over
            the run). True at once if the query node has an edge. */
        bool queryEndReachable(int end);
        /** \brief The grasps queryEndReachable() tries before it gives up: max_ntry, at least kMinQueryEndTries (a
            small max_ntry, which makes the stall moves start early, must not end a feasible run). */
        unsigned int queryEndTries() const;
        static constexpr unsigned int kMinQueryEndTries = 200;
        /** \brief queryEndReachable() for the start and the goal; \e why names the one that is not. */
        bool queryEndsReachable(std::string &why);
        /** \brief Turns the stall moves off (stall level 0, the budgets' least work back at the parameter's value,
            transfer_planner for the transfers): after progress, and when solve() returns. */
        void endStall();

        /** \brief RANDOM_STRATEGY (section 3): EXPAND_IN_GnP with probability in_gnp_bias * (1 - r) +
            (1 - in_gnp_bias) * r, r = ntry / max_ntry; the rest split by regrasp_ratio between
            EXPAND_USING_REGRASPING and EXPAND_USING_TRANSFER; with adaptive_strategy, unless stalled, each weight is
            multiplied by (successes + 1) / (cost + 2) of its strategy on this graph. Only EXPAND_IN_GnP while the graph
           has fewer than 2 CG∩CP nodes; never it once max_nodes is reached. */
        Strategy randomStrategy(unsigned int ntry);

        /** \brief EXPAND_IN_GnP (Figure 5): NEW_NODE, LINKED_IN_GnP to every component, visibility rule: keep N if
            it links none or several components (then merged). */
        bool expandInGnP();
        /** \brief EXPAND_USING_REGRASPING (Figure 6), with the frontier regrasps of keep_frontier_regrasps. */
        bool expandUsingRegrasping();
        /** \brief EXPAND_USING_TRANSFER (Figure 7): EXISTING_NODE N, LINKED_OUT_OF_GnP to the other components: the
            start's and goal's first, then those whose nearest untried node (object position) is nearest, at most
            transfer_components of them (0: all, as in the paper). */
        bool expandUsingTransfer();

    private:
        /** \brief SAME_PLACEMENT_NODES (Figure 6): N1 is an existing node (probability existing_node_ratio; a share
            frontier_ratio of these draws take instead a frontier state reached from an existing node along CG∩CP,
            NodeGenerator::frontierNode()) or a new node at a new placement; N2 has the same placement and a random
            grasp (any class). \e n1Links: the edges N1 gets when it is added (its CG∩CP path to the node it was
            reached from, or the LINKED_IN_GnP links of a new node); \e n1Index: N1's index if it is in the graph. */
        bool samePlacementNodes(int &n1Index, ManipulationNode &n1, ManipulationNode &n2,
                                std::vector<ManipulationEdge> &n1Links, bool &frontier);
        /** \brief REGRASP_IN_GnP (Figure 6): whether N1 and N2 (same placement) are linked by a CG∩CP path (its
            ambient states from N1 to N2 in \e path, if given). */
        bool regraspInGnP(const ManipulationNode &n1, const ManipulationNode &n2,
                          std::vector<Eigen::VectorXd> *path = nullptr);

        PlannerCore &c_;
        NodeGenerator &nodes_;
        GraphLinker &links_;
        /** \brief The budgets' least work (subquery_min_checks) while the stall level raises it; negative: not
            raised. */
        std::array<double, 3> savedMinWork_{{-1.0, -1.0, -1.0}};

        /** \brief Sets the sub-query budgets' least work for the current stall level (level 0 restores the
            parameter's value), and lets the transfer solver run its stall planner while the level is above 0. */
        void applyStallLevel();
    };
}  // namespace ompl_manip
