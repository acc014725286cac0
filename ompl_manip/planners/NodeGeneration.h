// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: how ManipulationPlanner makes CG∩CP nodes.
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief The nodes of the manipulation graph: NEW_NODE of Figure 5 (a random placement and grasp made reachable
        by IK and a projection onto CG∩CP), a node at a given placement and grasp (the virtual nodes of Figure 7 and
        N2 of SAME_PLACEMENT_NODES), a frontier state reached along CG∩CP, and the random choices of existing
        nodes. */
    class NodeGenerator
    {
    public:
        explicit NodeGenerator(PlannerCore &core) : c_(core)
        {
        }

        /** \brief NEW_NODE (Figure 5): random region and placement (unless \e fixedPlacement), random class and grasp
            parameters, IK seeded by \e seed then random configurations, then a CG∩CP projection with the grasp and
            placement fixed; the node must be valid in CG∩CP (bounds, object at rest, no collision). While the
            exploration is stalled (PlannerCore::stallLevel > 0), half the draws skip the near-component placement
            and the nearest-node IK seed. */
        bool newNode(ManipulationNode &out, const Placement *fixedPlacement = nullptr,
                     const Eigen::VectorXd *seed = nullptr);

        /** \brief Node at placement \e p with grasp \e g, IK seeded by \e seed first, then by \e seed2 (if not
            null), then by random configurations. */
        bool nodeAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed, ManipulationNode &out,
                    const Eigen::VectorXd *seed2 = nullptr);

        /** \brief Frontier of a component in CG∩CP: from a random existing node, walks the geodesic towards a random
            ambient point (CGCPSpace::extend) as far as it stays valid; \e n1 is the last state reached (at least one
            geodesic step away) and \e edge the CG∩CP path to it from the node (edge.b = the node). Such a state lies
            where the node's component ends in that direction (e.g. the bar slid as far out of the cage as the jaws
            allow), which is where a regrasp is needed. */
        bool frontierNode(ManipulationNode &n1, ManipulationEdge &edge);

        /** \brief A CG∩CP node drawn uniformly in a component drawn uniformly among those with CG∩CP nodes; -1 if
            none. */
        int nodeOfRandomComponent();
        /** \brief EXISTING_NODE: a random CG∩CP node, -1 if none. */
        int existingNode();

    private:
        /** \brief With probability near_sample_ratio: a node of a random component (nodeOfRandomComponent()), and
            \e p = its placement moved by a Gaussian step (standard deviation near_sample_std in x and y, the same in
            radians for theta) kept inside its region, \e seed = its configuration, so that a small component (e.g.
            around a start placement in a narrow place) gets as many samples as a big one. False when not drawn. */
        bool placementNearComponent(Placement &p, Eigen::VectorXd &seed);
        /** \brief With probability ik_seed_ratio, \e seed = the configuration of the node of the pair (\e g's class,
            \e p's region) nearest to (g, p) in grasp and placement coordinates, so that the IK solution lies on the
            same branch (for a redundant robot: near the same self-motion) as an existing node, where LINKED_IN_GnP's
            geodesics can reach it; random IK seeds give configurations far apart in joint space even for nearly
            equal grasps and placements. False when not drawn or the pair has no node. */
        bool nearestPairSeed(const CGCPSpace &sp, const Grasp &g, const Placement &p, Eigen::VectorXd &seed);
        /** \brief IK of grasp \e g at placement \e p from \e seed, then the CG∩CP projection with both fixed (IK meets
            the pose up to its tolerance; the node must have exactly its placement: start and goal placements stay
            exact) and the node's validity. */
        bool solveNode(const CGCPSpace &sp, const Placement &p, const Grasp &g, const Eigen::VectorXd &seed,
                       ManipulationNode &out);

        PlannerCore &c_;
    };
}  // namespace ompl_manip
