// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"

namespace ompl_manip
{
    /** \brief Tolerances and resolution of the independent path validator. */
    struct PathValidatorOptions
    {
        /** \brief Maximum joint-space step (Euclidean, rad/m) between collision-checked states. */
        double resolution{0.005};
        /** \brief Tolerance on joint values for continuity and start/goal (rad/m). */
        double jointTolerance{1e-6};
        /** \brief Tolerance on object poses (m and rad). */
        double poseTolerance{1e-5};
        /** \brief Approach, retreat, lift and set-down segments: largest distance (m) of the gripper (approach,
            retreat) or the object (lift, set-down) from its straight line and largest turn (rad) of its orientation,
            at every waypoint and at steps of \e resolution between them; also the tolerance (m) on their lengths. */
        double lineTolerance{1e-3};
    };

    /** \brief What the validator found: ok, or the list of problems, each naming the segment and waypoint. */
    struct PathValidationReport
    {
        bool valid{true};
        std::vector<std::string> errors;
    };

    /** \brief Re-checks a manipulation path against its problem from first principles, with no code of the planner:
        non-empty; waypoint sizes, finite values, joint limits; continuity between and inside segments; the path
        starts at problem.start and ends at problem.goal (robot and object); transit segments keep the object at
        their placement, which lies inside its region; consecutive segments hand over the object consistently
        (the object pose at a transit/transfer boundary matches); transfer segments keep their grasp inside its
        class; every state collision-free at \e options.resolution with the object at rest (transit) or attached
        (transfer); when the problem asks for them (GraspClass::approach / retreat, PlacementRegion::liftDistance),
        every grasp preceded by an approach segment, every release followed by a retreat, every transfer that leaves
        (reaches) a region with a lift starting (ending) with a lift (set-down), each such segment a straight line
        of its direction and length (PathSegment::Role). Does not stop at the first error. */
    PathValidationReport validatePath(const ManipulationProblem &problem, const ManipulationPath &path,
                                      const PathValidatorOptions &options = PathValidatorOptions());
}  // namespace ompl_manip
