// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/PlannerUtil.h"

#include <ompl/util/Console.h>

#include <cmath>

#include "ompl_manip/path/PathValidator.h"

namespace ompl_manip
{
    namespace
    {
        /** \brief How a sub-query from \e a to \e b runs a planner: \e offset, whole turns on continuous revolute
            joints subtracted from both ends, puts them inside the sub-query planner's sampling bounds (those of
            \e ctx: a continuous joint is sampled in [-pi, pi], while its value on a path may be anywhere); where no
            whole turn does (the ends within a turn of each other but on either side of a bound), the joint gets a
            sampling window of one turn centred between the ends (\e windows: index, centre; SamplingWindowScope).
            False if neither exists (an unbounded variable of another kind out of its range, or ends more than a
            turn apart). The planner's start and goal must lie in its bounds: OMPL planners reject them otherwise
            ("Motion planning start tree could not be initialized!"), although a continuous joint's value is valid at
            any angle. */
        bool subQueryOffset(const ManipulationContext &ctx, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                            Eigen::VectorXd &offset, std::vector<std::pair<unsigned int, double>> &windows)
        {
            const double turn = 2.0 * M_PI;
            offset = Eigen::VectorXd::Zero(a.size());
            windows.clear();
            const auto inside = [&ctx](Eigen::Index i, double v) { return v >= ctx.lower()[i] && v <= ctx.upper()[i]; };
            for (Eigen::Index i = 0; i < a.size(); ++i)
            {
                if (inside(i, a[i]) && inside(i, b[i]))
                    continue;
                const bool revolute = !ctx.group().bounded(static_cast<std::size_t>(i)) &&
                                      std::abs(ctx.upper()[i] - ctx.lower()[i] - turn) < 1e-9;
                if (!revolute || !std::isfinite(a[i]) || !std::isfinite(b[i]))
                    return false;
                bool found = false;
                for (const double v : {a[i], b[i]})
                {
                    const double o = turn * std::round((v - 0.5 * (ctx.lower()[i] + ctx.upper()[i])) / turn);
                    if (inside(i, a[i] - o) && inside(i, b[i] - o))
                    {
                        offset[i] = o;
                        found = true;
                        break;
                    }
                }
                if (found)
                    continue;
                if (std::abs(a[i] - b[i]) > turn)
                    return false;
                windows.emplace_back(static_cast<unsigned int>(i), 0.5 * (a[i] + b[i]));
            }
            return true;
        }
    }  // namespace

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

    void dropTinyMotions(const ManipulationContext &ctx, PathSegment &s, double resolution)
    {
        const ObjectState object = segmentObject(ctx, s);
        std::vector<Eigen::VectorXd> &w = s.waypoints;
        // an inner waypoint within kTinyMotion of a neighbour goes when its neighbours' straight motion is valid
        for (std::size_t i = 1; i + 1 < w.size();)
        {
            const bool tiny = (w[i] - w[i - 1]).norm() < kTinyMotion || (w[i + 1] - w[i]).norm() < kTinyMotion;
            if (tiny && solutionMotionValid(ctx, w[i - 1], w[i + 1], object, resolution))
                w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
            else
                ++i;
        }
    }

    void shortcutSegment(const ManipulationContext &ctx, SubQuerySolver &transit, SubQuerySolver &transfer,
                         unsigned int steps, ompl::RNG &rng, double coarse, double resolution, PathSegment &s)
    {
        if (steps == 0)
            return;
        std::vector<Eigen::VectorXd> original = s.waypoints;
        SubQuerySolver &solver = s.kind == PathSegment::Kind::Transit ? transit : transfer;
        const ObjectState object = segmentObject(ctx, s);
        // candidates at the coarse step only, then the result once at the fine step: a fine check costs as much as
        // its motion is long, and most accepted shortcuts are cut again by later ones. Only when the result fails
        // (a shortcut grazing an obstacle between the coarse step's points) are the shortcuts drawn again, each
        // accepted one confirmed at the fine step
        solver.shortcut(s.waypoints, object, steps, rng, coarse);
        if (verifySegment(ctx, s, resolution))
            return;
        s.waypoints = original;
        solver.shortcut(s.waypoints, object, steps, rng, coarse,
                        [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
                        { return solutionMotionValid(ctx, a, b, object, resolution); });
        if (!verifySegment(ctx, s, resolution))
        {
            OMPL_DEBUG("the shortcut of a segment fails its re-check; the original is kept");
            s.waypoints = std::move(original);
        }
    }

    bool solveSubQuery(const ManipulationContext &ctx, SubQuerySolver &solver, const Eigen::VectorXd &a,
                       const Eigen::VectorXd &b, const ObjectState &object, std::vector<Eigen::VectorXd> &path,
                       const ompl::base::PlannerTerminationCondition *ptc)
    {
        Eigen::VectorXd offset;
        std::vector<std::pair<unsigned int, double>> windows;
        if (!subQueryOffset(ctx, a, b, offset, windows))
            // no planner can start there: the straight motion is all that can be tried
            return solver.straightLine(a, b, object, path);
        const SamplingWindowScope window(solver, windows);
        if (offset.isZero())
            return solver.solve(a, b, object, path, ptc);
        if (!solver.solve(a - offset, b - offset, object, path, ptc))
            return false;
        for (Eigen::VectorXd &q : path)
            q += offset;
        path.front() = a;
        path.back() = b;
        return true;
    }
}  // namespace ompl_manip
