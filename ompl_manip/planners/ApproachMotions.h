// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief How the straight Cartesian motions (approach, retreat, lift, set-down) are followed in joint space. */
    struct CartesianLineOptions
    {
        /** \brief Largest Cartesian step (m) between consecutive waypoints of a line. */
        double step{0.005};
        /** \brief Largest change of any group variable (rad or m) between consecutive waypoints: a larger one is a
            discontinuity (a singularity, a flip of the arm's branch) and ends the line there. */
        double maxJointStep{0.1};
        /** \brief Damped least-squares iterations per waypoint (from the previous waypoint's joints, extrapolated),
            and the damping added to the normal equations. */
        unsigned int iterations{30};
        double damping{1e-6};
        /** \brief Each waypoint's gripper pose meets its point of the line within this (m and rad). */
        double tolerance{1e-8};
    };

    /** \brief Damped least squares (options.iterations, options.damping) from the group configuration \e q (in/out)
        until the gripper is at \e target (world frame) within options.tolerance; no restart, so the solution stays
        on the branch of the arm \e q is on. False when it does not converge or the pose error is not finite. */
    bool moveGripperTo(const ManipulationContext &ctx, const Pose &target, Eigen::VectorXd &q,
                       const CartesianLineOptions &options = CartesianLineOptions());

    /** \brief Moves the gripper straight from group configuration \e q0 along the world unit vector \e direction,
        its orientation fixed, for up to \e distance metres: equal Cartesian steps of at most options.step, each
        waypoint solved by damped least squares from the previous one (so the joints move continuously, each by at
        most options.maxJointStep), within the joint limits, and every motion between waypoints collision-free with
        \e object (solutionMotionValid() at \e resolution). \e waypoints = q0 and the waypoints reached; returns the
        distance reached (m, a multiple of the step; \e distance when the whole line is feasible). */
    double cartesianLine(const ManipulationContext &ctx, const Eigen::VectorXd &q0, const Eigen::Vector3d &direction,
                         double distance, const ObjectState &object, double resolution,
                         std::vector<Eigen::VectorXd> &waypoints,
                         const CartesianLineOptions &options = CartesianLineOptions());

    /** \brief The approach of grasp \e g at placement \e p for the CG∩CP configuration \e q (holding \e g with the
        object at rest at \e p): the line from the pregrasp, the gripper retreated along the class's approach
        direction by the largest distance up to its max that is feasible, to \e q, checked with the fingers open
        (the object at rest at \e p). \e waypoints run from the pregrasp to \e q. False if the class has no approach
        or less than its min is feasible. */
    bool approachFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                          double resolution, std::vector<Eigen::VectorXd> &waypoints);
    /** \brief The retreat after releasing \e g at \e p from \e q (GraspClass::retreatMotion(); object at rest):
        \e waypoints from \e q out to the largest feasible distance up to max. False if the class has no retreat or
        less than its min is feasible. */
    bool retreatFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                         double resolution, std::vector<Eigen::VectorXd> &waypoints);
    /** \brief The lift of the object held at \e g from placement \e p, the robot at \e q: the object moves along the
        region's lift direction (world frame) by exactly its lift distance, checked with the object held;
        \e waypoints from \e q up. The set-down onto \e p is the same line reversed. False if the region has no lift
        or the whole distance is not feasible. */
    bool liftFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                      double resolution, std::vector<Eigen::VectorXd> &waypoints);

    /** \brief Whether the CG∩CP node (\e q holding \e g, object at rest at \e p) has every motion the problem asks
        for there: the approach and the retreat of \e g's class (when it has them; the retreat is checked apart only
        when it is not the approach reversed) and the lift of \e p's region (which is also its set-down), checked at
        \e resolution. True when the problem asks for none (ManipulationProblem::asksForApproachMotions()). */
    bool approachMotionsFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g,
                                 const Placement &p, double resolution);

    /** \brief Adds the motions the problem asks for to a finished solution (after its refinement, regrasp removal
        and shortcuts), \e segments alternating transits and transfers: each transit that ends at a grasp of a
        class with an approach is re-planned (a sub-query of \e transit) to end at the pregrasp and followed by the
        approach segment; each transit that starts at a release of a class with a retreat starts with the retreat
        segment and is re-planned from its end; each transfer that leaves a region with a lift starts with the lift
        and is re-planned (a sub-query of \e transfer) from the lifted configuration, and each transfer that reaches
        such a region ends with the set-down (the placement of the first transfer is the start's, that of the last
        one the goal's). Lines and re-planned segments are checked at the solvers' resolution() and on the
        validator's grid (verifySegment()). The sub-queries are bounded by the solvers' work budgets and \e ptc (if
        not null). Returns true (and \e segments unchanged) when the problem asks for none of these motions. On
        failure returns false, leaves \e segments unchanged and sets \e failed (if not null) to the index of the
        segment whose motions could not be added. */
    bool addApproachMotions(const ManipulationContext &ctx, SubQuerySolver &transit, SubQuerySolver &transfer,
                            std::vector<PathSegment> &segments,
                            const ompl::base::PlannerTerminationCondition *ptc = nullptr,
                            std::size_t *failed = nullptr);

    struct PlannerCore;
    /** \brief Internal to the planners module: ManipulationPlanner's hook at the end of building a solution along
        the route \e edges. addApproachMotions() with the planner's solvers; when it fails (and the planner was not
        interrupted), \e badEdge is the route's edge whose stored motion passes nearest (in joint space) to both
        ends of the failing segment (the edge it came from), so that the route is rejected like one whose refinement
       failed. */
    bool addRouteApproachMotions(PlannerCore &core, const std::vector<int> &edges, std::vector<PathSegment> &segments,
                                 int &badEdge);
}  // namespace ompl_manip
