// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip
{
    /** \brief Where the object is in a state that explainInvalid() checks: absent, at rest at a placement, held by a
        grasp, or both (the robot at a grasp of the object resting at a placement, as a node of CG∩CP: the fingers
        are open around it, so it is checked at rest against every link). */
    struct ObjectPlacementOrGrasp
    {
        bool hasPlacement{false};
        Placement placement;
        bool hasGrasp{false};
        Grasp grasp;

        static ObjectPlacementOrGrasp absent()
        {
            return {};
        }
        static ObjectPlacementOrGrasp atPlacement(const Placement &p)
        {
            ObjectPlacementOrGrasp o;
            o.hasPlacement = true;
            o.placement = p;
            return o;
        }
        static ObjectPlacementOrGrasp held(const Grasp &g)
        {
            ObjectPlacementOrGrasp o;
            o.hasGrasp = true;
            o.grasp = g;
            return o;
        }
        static ObjectPlacementOrGrasp graspAtPlacement(const Grasp &g, const Placement &p)
        {
            ObjectPlacementOrGrasp o = atPlacement(p);
            o.hasGrasp = true;
            o.grasp = g;
            return o;
        }
    };

    /** \brief Why the robot at group configuration \e q with the object in \e object is not a valid state of
        \e problem: one sentence per reason, empty when the state is valid. Reasons, in this order: a configuration
        of the wrong size or with a NaN (then nothing else is checked); each group variable outside its limits
        ("joint 'elbow' (q[1]) = 3 is outside its limits [-2.6, 2.6]"); a placement outside its region or a grasp
        outside its class (unknown index, wrong size, a parameter outside its interval); for a grasp at a placement,
        a gripper pose that is not that grasp of the object there (distance and angle); then every colliding
        geometry pair ("collision: link 'forearm_link' with scene body 'table' (link 'forearm_link' collision 0 /
        scene[0] 'table' shape 0)"). Joint-limit and collision tolerances are those of the planner's validity
        checks (1e-9, exact collision). Thread-safe; allocates its own collision buffers. */
    std::vector<std::string> explainInvalid(const ManipulationProblem &problem, const Eigen::VectorXd &q,
                                            const ObjectPlacementOrGrasp &object);

    /** \brief explainInvalid() of the problem's start (\e goal false) or goal state. */
    std::vector<std::string> explainInvalidEnd(const ManipulationProblem &problem, bool goal);

    /** \brief Reachability of one grasp class in one placement region (reachabilityReport()). */
    struct ReachabilityCell
    {
        int graspClass{-1};
        int region{-1};
        unsigned int samples{0};
        /** \brief Samples whose gripper pose IK reached (within the IK tolerances) in some attempt. */
        unsigned int ikSolved{0};
        /** \brief Samples with an IK solution that is collision-free with the object at rest there. */
        unsigned int collisionFree{0};
        /** \brief Over the samples reached by IK but never collision-free: the pair of bodies most often found
            colliding first ("link 'wrist_2_link' / scene body 'wall'"), and how many samples it blocked. */
        std::string mostBlockingPair;
        unsigned int mostBlockingCount{0};
    };

    /** \brief IK attempts per sample of reachabilityReport(). */
    constexpr unsigned int kReachabilityAttempts = 5;

    /** \brief For each grasp class x placement region, \e samples grasps and placements drawn uniformly (through
        \e rng, OMPL's RNG) in the class's parameter intervals and the region's (x, y, theta) box. Each sample's
        gripper pose (placement * grasp) is solved by IK (IKOptions defaults, with their random restarts, without a
        time budget: the counts depend on the seed only) up to kReachabilityAttempts times, from the start
        configuration then from uniform random ones, until a solution is collision-free with the object at rest
        there. Row-major: grasp class first. */
    std::vector<ReachabilityCell> reachabilityReport(const ManipulationProblem &problem, unsigned int samples,
                                                     ompl::RNG &rng);
}  // namespace ompl_manip
