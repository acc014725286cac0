// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/PlannerUtil.h"

#include <ompl/util/Console.h>

#include "ompl_manip/path/PathValidator.h"

namespace ompl_manip
{
    bool solutionMotionValid(const ManipulationContext &ctx, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                             const ObjectState &object, double resolution)
    {
        const CollisionWorld &cw = ctx.collision();
        const double validatorStep = PathValidatorOptions().resolution;
        return cw.motionValid(ctx.data(), a, b, object, resolution) &&
               (resolution >= validatorStep || cw.motionValid(ctx.data(), a, b, object, validatorStep));
    }

    bool verifySegment(const ManipulationContext &ctx, const PathSegment &s, double resolution)
    {
        const ObjectState object = segmentObject(ctx, s);
        for (std::size_t i = 0; i < s.waypoints.size(); ++i)
        {
            if (!ctx.withinBounds(s.waypoints[i]))
                return false;
            if (i > 0 && !solutionMotionValid(ctx, s.waypoints[i - 1], s.waypoints[i], object, resolution))
                return false;
        }
        return true;
    }

    void shortcutSegment(const ManipulationContext &ctx, SubQuerySolver &transit, SubQuerySolver &transfer,
                         unsigned int steps, ompl::RNG &rng, double coarse, double resolution, PathSegment &s)
    {
        if (steps == 0)
            return;
        std::vector<Eigen::VectorXd> original = s.waypoints;
        SubQuerySolver &solver = s.kind == PathSegment::Kind::Transit ? transit : transfer;
        const ObjectState object = segmentObject(ctx, s);
        solver.shortcut(s.waypoints, object, steps, rng, coarse,
                        [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
                        { return solutionMotionValid(ctx, a, b, object, resolution); });
        if (!verifySegment(ctx, s, resolution))
        {
            OMPL_DEBUG("the shortcut of a segment fails its re-check; the original is kept");
            s.waypoints = std::move(original);
        }
    }
}  // namespace ompl_manip
