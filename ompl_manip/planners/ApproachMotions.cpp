// SPDX-License-Identifier: BSD-3-Clause
// Approach, retreat, lift and set-down (docs/architecture.md, "Approach and lift"): straight Cartesian motions
// followed by damped least squares, the feasibility check of a CG∩CP node, and the post-processing of a solution.
#include "ompl_manip/planners/ApproachMotions.h"

#include <ompl/util/Console.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    namespace
    {
        /** The class of \e g and the region of \e p. */
        const GraspClass &classOf(const ManipulationContext &ctx, const Grasp &g)
        {
            return ctx.problem().grasps.at(static_cast<std::size_t>(g.graspClass));
        }
        const PlacementRegion &regionOf(const ManipulationContext &ctx, const Placement &p)
        {
            return ctx.problem().placements.at(static_cast<std::size_t>(p.region));
        }

        /** A gripper line (approach walked backwards from the grasp, or retreat) from \e q along \e line's
            direction times \e sign (gripper frame at the grasp pose), object at rest at \e p: as far as feasible up
            to max, at least min. */
        bool gripperLine(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                         const GripperLine &line, double sign, double resolution,
                         std::vector<Eigen::VectorXd> &waypoints)
        {
            const Eigen::Vector3d u = sign * (ctx.graspTarget(p, g).linear() * line.direction);
            const double reached = cartesianLine(ctx, q, u, line.maxDistance, ctx.atRest(p), resolution, waypoints);
            return reached >= line.minDistance - 1e-12 && waypoints.size() > 1;
        }

        /** Which placement the object rests at before segment \e s (the previous transit's, or the start's) and after
            it (the next transit's, or the goal's); false when the neighbour is a transfer (no placement there). */
        bool placementBefore(const ManipulationProblem &pb, const std::vector<PathSegment> &segs, std::size_t s,
                             Placement &p)
        {
            if (s == 0)
                p = pb.start.object;
            else if (segs[s - 1].kind == PathSegment::Kind::Transit)
                p = segs[s - 1].placement;
            else
                return false;
            return true;
        }
        bool placementAfter(const ManipulationProblem &pb, const std::vector<PathSegment> &segs, std::size_t s,
                            Placement &p)
        {
            if (s + 1 == segs.size())
                p = pb.goal.object;
            else if (segs[s + 1].kind == PathSegment::Kind::Transit)
                p = segs[s + 1].placement;
            else
                return false;
            return true;
        }

        PathSegment withRole(PathSegment s, PathSegment::Role role)
        {
            s.role = role;
            return s;
        }

        /** The waypoints of \e original (a segment from A to B) with its ends replaced by \e a and \e b (near A and
            B): a joined by a straight motion to the first inner waypoint it reaches, the last inner waypoint that
            reaches b joined to b. False when \e original has no inner waypoint or no such pair exists. */
        bool splice(const ManipulationContext &ctx, const PathSegment &original, const Eigen::VectorXd &a,
                    const Eigen::VectorXd &b, double res, std::vector<Eigen::VectorXd> &out)
        {
            const std::vector<Eigen::VectorXd> &W = original.waypoints;
            const ObjectState object = segmentObject(ctx, original);
            for (std::size_t j = 1; j + 1 < W.size(); ++j)
            {
                if (!solutionMotionValid(ctx, a, W[j], object, res))
                    continue;
                for (std::size_t k = W.size() - 2; k >= j; --k)
                    if (solutionMotionValid(ctx, W[k], b, object, res))
                    {
                        out.assign(1, a);
                        out.insert(out.end(), W.begin() + static_cast<long>(j), W.begin() + static_cast<long>(k) + 1);
                        out.push_back(b);
                        return true;
                    }
                return false;
            }
            return false;
        }

        /** The free middle of a segment from \e a to \e b replacing \e original (same mode): the original motion
            spliced to the new ends, else a sub-query of \e solver; then the re-check. */
        bool replan(const ManipulationContext &ctx, SubQuerySolver &solver, const PathSegment &original,
                    const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                    const ompl::base::PlannerTerminationCondition *ptc, PathSegment &out)
        {
            out = original;
            out.role = PathSegment::Role::Free;
            out.waypoints.clear();
            if (!splice(ctx, original, a, b, solver.resolution(), out.waypoints) &&
                !solver.solve(a, b, segmentObject(ctx, original), out.waypoints, ptc))
                return false;
            return verifySegment(ctx, out, solver.resolution());
        }

        /** The segments replacing the transit \e s of \e segs: retreat, free transit, approach (the ones it needs). */
        bool transitMotions(const ManipulationContext &ctx, SubQuerySolver &transit,
                            const std::vector<PathSegment> &segs, std::size_t s,
                            const ompl::base::PlannerTerminationCondition *ptc, std::vector<PathSegment> &out)
        {
            const PathSegment &t = segs[s];
            const double res = transit.resolution();
            const bool afterRelease = s > 0 && segs[s - 1].kind == PathSegment::Kind::Transfer &&
                                      classOf(ctx, segs[s - 1].grasp).retreatMotion().has_value();
            const bool beforeGrasp = s + 1 < segs.size() && segs[s + 1].kind == PathSegment::Kind::Transfer &&
                                     classOf(ctx, segs[s + 1].grasp).approach.has_value();
            if (!afterRelease && !beforeGrasp)
            {
                out.push_back(t);
                return true;
            }
            std::vector<Eigen::VectorXd> retreat{t.waypoints.front()}, approach{t.waypoints.back()};
            if (afterRelease &&
                !retreatFeasible(ctx, t.waypoints.front(), segs[s - 1].grasp, t.placement, res, retreat))
            {
                OMPL_DEBUG("approach motions: no retreat at the start of segment %zu", s);
                return false;
            }
            if (beforeGrasp &&
                !approachFeasible(ctx, t.waypoints.back(), segs[s + 1].grasp, t.placement, res, approach))
            {
                OMPL_DEBUG("approach motions: no approach at the end of segment %zu", s);
                return false;
            }
            PathSegment middle;
            if (!replan(ctx, transit, t, retreat.back(), approach.front(), ptc, middle))
            {
                OMPL_DEBUG("approach motions: the transit of segment %zu cannot be re-planned", s);
                return false;
            }
            if (afterRelease)
                out.push_back(withRole(transitSegment(t.placement, std::move(retreat)), PathSegment::Role::Retreat));
            out.push_back(std::move(middle));
            if (beforeGrasp)
                out.push_back(withRole(transitSegment(t.placement, std::move(approach)), PathSegment::Role::Approach));
            return true;
        }

        /** The segments replacing the transfer \e s of \e segs: lift, free transfer, set-down (the ones it needs). */
        bool transferMotions(const ManipulationContext &ctx, SubQuerySolver &transfer,
                             const std::vector<PathSegment> &segs, std::size_t s,
                             const ompl::base::PlannerTerminationCondition *ptc, std::vector<PathSegment> &out)
        {
            const ManipulationProblem &pb = ctx.problem();
            const PathSegment &t = segs[s];
            const double res = transfer.resolution();
            Placement from, to;
            const bool lift = placementBefore(pb, segs, s, from) && regionOf(ctx, from).hasLift();
            const bool setDown = placementAfter(pb, segs, s, to) && regionOf(ctx, to).hasLift();
            if (!lift && !setDown)
            {
                out.push_back(t);
                return true;
            }
            std::vector<Eigen::VectorXd> up{t.waypoints.front()}, down{t.waypoints.back()};
            if (lift && !liftFeasible(ctx, t.waypoints.front(), t.grasp, from, res, up))
            {
                OMPL_DEBUG("approach motions: no lift at the start of segment %zu", s);
                return false;
            }
            if (setDown && !liftFeasible(ctx, t.waypoints.back(), t.grasp, to, res, down))
            {
                OMPL_DEBUG("approach motions: no set-down at the end of segment %zu", s);
                return false;
            }
            std::reverse(down.begin(), down.end());
            PathSegment middle;
            if (!replan(ctx, transfer, t, up.back(), down.front(), ptc, middle))
            {
                OMPL_DEBUG("approach motions: the transfer of segment %zu cannot be re-planned", s);
                return false;
            }
            if (lift)
                out.push_back(withRole(transferSegment(t.grasp, std::move(up)), PathSegment::Role::Lift));
            out.push_back(std::move(middle));
            if (setDown)
                out.push_back(withRole(transferSegment(t.grasp, std::move(down)), PathSegment::Role::SetDown));
            return true;
        }

        /** Smallest joint-space distance from \e q to the joints of the states stored on route edge \e E. */
        double distanceToEdge(const PlannerCore &c, const ManipulationEdge &E, const Eigen::VectorXd &q)
        {
            const Eigen::Index nq = static_cast<Eigen::Index>(c.ctx->dimension());
            double best = std::numeric_limits<double>::infinity();
            for (const Eigen::VectorXd &x : E.cgcp)
                best = std::min(best, (x.head(nq) - q).norm());
            for (const PathSegment &s : E.segments)
                for (const Eigen::VectorXd &w : s.waypoints)
                    best = std::min(best, (w - q).norm());
            for (int n : {E.a, E.b})
                best = std::min(best, (c.graph.node(n).q - q).norm());
            return best;
        }
    }  // namespace

    bool moveGripperTo(const ManipulationContext &ctx, const Pose &target, Eigen::VectorXd &q,
                       const CartesianLineOptions &options)
    {
        const PlanningGroup &group = ctx.group();
        KinematicsData &kd = ctx.data().kinematics;
        const Eigen::Index n = q.size();
        Eigen::MatrixXd J(6, n);
        for (unsigned int it = 0;; ++it)
        {
            forwardKinematics(group, q, kd);
            const Eigen::Matrix<double, 6, 1> e = poseError(gripperPose(group, kd), target);
            if (!e.allFinite())
                return false;
            if (e.head<3>().norm() <= options.tolerance && e.tail<3>().norm() <= options.tolerance)
                return true;
            if (it >= options.iterations)
                return false;
            gripperJacobian(group, kd, J);
            Eigen::VectorXd dq;
            if (n >= 6)
            {
                Eigen::Matrix<double, 6, 6> A = J * J.transpose();
                A.diagonal().array() += options.damping;
                dq = J.transpose() * A.ldlt().solve(e);
            }
            else
            {
                Eigen::MatrixXd B = J.transpose() * J;
                B.diagonal().array() += options.damping;
                dq = B.ldlt().solve(J.transpose() * e);
            }
            if (!dq.allFinite())
                return false;
            q += dq;
        }
    }

    double cartesianLine(const ManipulationContext &ctx, const Eigen::VectorXd &q0, const Eigen::Vector3d &direction,
                         double distance, const ObjectState &object, double resolution,
                         std::vector<Eigen::VectorXd> &waypoints, const CartesianLineOptions &options)
    {
        waypoints.assign(1, q0);
        if (!(distance > 0.0) || !(options.step > 0.0))
            return 0.0;
        const Pose start = ctx.gripperPose(q0);
        const int steps = std::max(1, static_cast<int>(std::ceil(distance / options.step - 1e-9)));
        const double h = distance / steps;
        Eigen::VectorXd previous = q0;
        for (int k = 1; k <= steps; ++k)
        {
            Pose target = start;
            target.translation() += (k * h) * direction;
            const Eigen::VectorXd &last = waypoints.back();
            // first-order prediction from the last step: fewer iterations, and the same branch of the arm
            Eigen::VectorXd q = k == 1 ? last : Eigen::VectorXd(2.0 * last - previous);
            if (!moveGripperTo(ctx, target, q, options) || (q - last).cwiseAbs().maxCoeff() > options.maxJointStep ||
                !ctx.withinBounds(q) || !solutionMotionValid(ctx, last, q, object, resolution))
                break;
            previous = last;
            waypoints.push_back(q);
        }
        return static_cast<double>(waypoints.size() - 1) * h;
    }

    bool approachFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                          double resolution, std::vector<Eigen::VectorXd> &waypoints)
    {
        const GraspClass &gc = classOf(ctx, g);
        if (!gc.approach)
            return false;
        // walked backwards: from the grasp against the approach direction, then reversed
        if (!gripperLine(ctx, q, g, p, *gc.approach, -1.0, resolution, waypoints))
            return false;
        std::reverse(waypoints.begin(), waypoints.end());
        return true;
    }

    bool retreatFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                         double resolution, std::vector<Eigen::VectorXd> &waypoints)
    {
        const std::optional<GripperLine> retreat = classOf(ctx, g).retreatMotion();
        return retreat && gripperLine(ctx, q, g, p, *retreat, 1.0, resolution, waypoints);
    }

    bool liftFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g, const Placement &p,
                      double resolution, std::vector<Eigen::VectorXd> &waypoints)
    {
        const PlacementRegion &r = regionOf(ctx, p);
        if (!r.hasLift())
            return false;
        const double reached =
            cartesianLine(ctx, q, r.liftDirectionWorld(), r.liftDistance, ctx.attached(g), resolution, waypoints);
        return reached >= r.liftDistance * (1.0 - 1e-12);
    }

    bool approachMotionsFeasible(const ManipulationContext &ctx, const Eigen::VectorXd &q, const Grasp &g,
                                 const Placement &p, double res)
    {
        const GraspClass &gc = classOf(ctx, g);
        std::vector<Eigen::VectorXd> w;
        if (gc.approach && !approachFeasible(ctx, q, g, p, res, w))
            return false;
        // the default retreat is the approach line walked the other way: checked above
        if (gc.retreat && !retreatFeasible(ctx, q, g, p, res, w))
            return false;
        return !regionOf(ctx, p).hasLift() || liftFeasible(ctx, q, g, p, res, w);
    }

    bool addApproachMotions(const ManipulationContext &ctx, SubQuerySolver &transit, SubQuerySolver &transfer,
                            std::vector<PathSegment> &segments, const ompl::base::PlannerTerminationCondition *ptc,
                            std::size_t *failed)
    {
        if (!ctx.problem().asksForApproachMotions())
            return true;
        std::vector<PathSegment> out;
        for (std::size_t s = 0; s < segments.size(); ++s)
        {
            const bool ok = segments[s].kind == PathSegment::Kind::Transit
                                ? transitMotions(ctx, transit, segments, s, ptc, out)
                                : transferMotions(ctx, transfer, segments, s, ptc, out);
            if (!ok)
            {
                if (failed != nullptr)
                    *failed = s;
                return false;
            }
        }
        segments = std::move(out);
        return true;
    }

    bool addRouteApproachMotions(PlannerCore &core, const std::vector<int> &edges, std::vector<PathSegment> &segments,
                                 int &badEdge)
    {
        std::size_t failed = 0;
        if (addApproachMotions(*core.ctx, *core.transit, *core.transfer, segments, core.ptc, &failed))
            return true;
        if (core.stop() || edges.empty())
            return false;
        // the segment came from the edge whose stored motion holds both its ends
        const PathSegment &f = segments[failed];
        double best = std::numeric_limits<double>::infinity();
        for (int e : edges)
        {
            const ManipulationEdge &E = core.graph.edge(e);
            const double d = distanceToEdge(core, E, f.waypoints.front()) + distanceToEdge(core, E, f.waypoints.back());
            if (d < best)
            {
                best = d;
                badEdge = e;
            }
        }
        OMPL_DEBUG("approach motions: segment %zu of the route fails; edge %d is disabled", failed, badEdge);
        return false;
    }
}  // namespace ompl_manip
