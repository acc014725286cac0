// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/problem/Diagnostics.h"

#include <cmath>
#include <limits>
#include <map>

#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/util/Format.h"

namespace ompl_manip
{
    namespace
    {
        std::string num(double v)
        {
            return formatNumber(v, 6);
        }

        std::string interval(double lo, double hi)
        {
            return "[" + num(lo) + ", " + num(hi) + "]";
        }

        /** Bounds of the group variables (the joint limits the planner's spaces use). */
        void explainBounds(const PlanningGroup &group, const Eigen::VectorXd &q, std::vector<std::string> &out)
        {
            const std::vector<std::string> names = group.variableNames();
            for (std::size_t i = 0; i < group.dimension(); ++i)
            {
                const auto ii = static_cast<Eigen::Index>(i);
                if (group.bounded(i) &&
                    (q[ii] < group.lowerBounds()[ii] - 1e-9 || q[ii] > group.upperBounds()[ii] + 1e-9))
                    out.push_back("joint '" + names[i] + "' (q[" + std::to_string(i) + "]) = " + num(q[ii]) +
                                  " is outside its limits " +
                                  interval(group.lowerBounds()[ii], group.upperBounds()[ii]));
            }
        }

        /** False (with a reason) when the placement's region does not exist; reasons for values outside it. */
        bool explainPlacement(const ManipulationProblem &pb, const Placement &p, std::vector<std::string> &out)
        {
            if (p.region < 0 || p.region >= static_cast<int>(pb.placements.size()))
            {
                out.push_back("placement region index " + std::to_string(p.region) + " is not in [0, " +
                              std::to_string(pb.placements.size()) + ")");
                return false;
            }
            const PlacementRegion &r = pb.placements[static_cast<std::size_t>(p.region)];
            const double v[3] = {p.x, p.y, p.theta}, lo[3] = {r.xMin, r.yMin, r.thetaMin},
                         hi[3] = {r.xMax, r.yMax, r.thetaMax};
            const char *names[3] = {"x", "y", "theta"};
            for (int k = 0; k < 3; ++k)
                if (!(v[k] >= lo[k] - 1e-9 && v[k] <= hi[k] + 1e-9))
                    out.push_back("placement " + std::string(names[k]) + " = " + num(v[k]) + " is outside region '" +
                                  r.name + "' " + names[k] + " interval " + interval(lo[k], hi[k]));
            return true;
        }

        bool explainGrasp(const ManipulationProblem &pb, const Grasp &g, std::vector<std::string> &out)
        {
            if (g.graspClass < 0 || g.graspClass >= static_cast<int>(pb.grasps.size()))
            {
                out.push_back("grasp class index " + std::to_string(g.graspClass) + " is not in [0, " +
                              std::to_string(pb.grasps.size()) + ")");
                return false;
            }
            const GraspClass &c = pb.grasps[static_cast<std::size_t>(g.graspClass)];
            if (static_cast<std::size_t>(g.params.size()) != c.dimension())
            {
                out.push_back("grasp of class '" + c.name + "' has " + std::to_string(g.params.size()) +
                              " parameters, the class has " + std::to_string(c.dimension()));
                return false;
            }
            for (std::size_t k = 0; k < c.dimension(); ++k)
            {
                const double v = g.params[static_cast<Eigen::Index>(k)];
                const GraspParameter &p = c.params[k];
                if (!(v >= p.lower - 1e-9 && v <= p.upper + 1e-9))
                    out.push_back("grasp parameter '" + p.name + "' of class '" + c.name + "' = " + num(v) +
                                  " is outside its interval " + interval(p.lower, p.upper));
            }
            return true;
        }

        /** Uniform in the group's bounds (the sampling range for unbounded variables). */
        Eigen::VectorXd randomConfiguration(const PlanningGroup &group, ompl::RNG &rng)
        {
            Eigen::VectorXd q(static_cast<Eigen::Index>(group.dimension()));
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = rng.uniformReal(group.lowerBounds()[i], group.upperBounds()[i]);
            return q;
        }

        std::string describe(const CollisionReport &r)
        {
            return "collision: " + r.kindA + " '" + r.bodyA + "' with " + r.kindB + " '" + r.bodyB + "' (" +
                   r.geometryA + " / " + r.geometryB + ")";
        }
    }  // namespace

    std::vector<std::string> explainInvalid(const ManipulationProblem &pb, const Eigen::VectorXd &q,
                                            const ObjectPlacementOrGrasp &object)
    {
        std::vector<std::string> out;
        const PlanningGroup &group = *pb.group;
        if (static_cast<std::size_t>(q.size()) != group.dimension())
        {
            out.push_back("the configuration has " + std::to_string(q.size()) + " values, the group has " +
                          std::to_string(group.dimension()) + " (" + joinNames(group.variableNames()) + ")");
            return out;
        }
        if (!q.allFinite())
        {
            out.push_back("the configuration has a NaN or infinite value");
            return out;
        }
        explainBounds(group, q, out);
        const bool placementKnown = object.hasPlacement && explainPlacement(pb, object.placement, out);
        const bool graspKnown = object.hasGrasp && explainGrasp(pb, object.grasp, out);
        if ((object.hasPlacement && !placementKnown) || (object.hasGrasp && !graspKnown))
            return out;

        CollisionData data(*pb.collision);
        ObjectState state = ObjectState::absent();
        if (placementKnown)
            state = ObjectState::atRest(pb.objectPose(object.placement));
        else if (graspKnown)
            state = ObjectState::attached(pb.gripperInObject(object.grasp).inverse());
        if (placementKnown && graspKnown)
        {
            forwardKinematics(group, q, data.kinematics);
            double dt = 0.0, da = 0.0;
            poseDistance(gripperPose(group, data.kinematics),
                         pb.objectPose(object.placement) * pb.gripperInObject(object.grasp), dt, da);
            if (dt > 1e-5 || da > 1e-5)
                out.push_back("the gripper is " + num(dt) + " m and " + num(da) +
                              " rad away from the grasp's pose of the object at the placement");
        }
        for (const CollisionReport &r : pb.collision->collidingPairs(data, q, state))
            out.push_back(describe(r));
        return out;
    }

    std::vector<std::string> explainInvalidEnd(const ManipulationProblem &problem, bool goal)
    {
        const ProblemState &s = goal ? problem.goal : problem.start;
        return explainInvalid(problem, s.robot, ObjectPlacementOrGrasp::atPlacement(s.object));
    }

    std::vector<ReachabilityCell> reachabilityReport(const ManipulationProblem &pb, unsigned int samples,
                                                     ompl::RNG &rng)
    {
        IKOptions options;
        options.maxTime = std::numeric_limits<double>::infinity();  // bounded by iterations and restarts only
        const IKSolver ik(pb.group, options);
        CollisionData data(*pb.collision);
        std::vector<ReachabilityCell> cells;
        Eigen::VectorXd q;
        for (std::size_t c = 0; c < pb.grasps.size(); ++c)
            for (std::size_t r = 0; r < pb.placements.size(); ++r)
            {
                ReachabilityCell cell;
                std::map<std::string, unsigned int> blocking;
                cell.graspClass = static_cast<int>(c);
                cell.region = static_cast<int>(r);
                cell.samples = samples;
                const GraspClass &gc = pb.grasps[c];
                const PlacementRegion &region = pb.placements[r];
                for (unsigned int s = 0; s < samples; ++s)
                {
                    Grasp g;
                    g.graspClass = static_cast<int>(c);
                    g.params.resize(static_cast<Eigen::Index>(gc.dimension()));
                    for (std::size_t k = 0; k < gc.dimension(); ++k)
                        g.params[static_cast<Eigen::Index>(k)] =
                            rng.uniformReal(gc.params[k].lower, gc.params[k].upper);
                    Placement p;
                    p.region = static_cast<int>(r);
                    p.x = rng.uniformReal(region.xMin, region.xMax);
                    p.y = rng.uniformReal(region.yMin, region.yMax);
                    p.theta = rng.uniformReal(region.thetaMin, region.thetaMax);
                    const Pose object = pb.objectPose(p);
                    const Pose target = object * pb.gripperInObject(g);
                    bool solved = false, free = false;
                    CollisionReport report;
                    for (unsigned int a = 0; a < kReachabilityAttempts && !free; ++a)
                    {
                        if (!ik.solve(target, a == 0 ? pb.start.robot : randomConfiguration(*pb.group, rng), rng,
                                      data.kinematics, q))
                            continue;
                        solved = true;
                        free = !pb.collision->inCollision(data, q, ObjectState::atRest(object), &report);
                    }
                    cell.ikSolved += solved ? 1 : 0;
                    cell.collisionFree += free ? 1 : 0;
                    if (solved && !free)
                        ++blocking[report.kindA + " '" + report.bodyA + "' / " + report.kindB + " '" + report.bodyB +
                                   "'"];
                }
                for (const auto &[pair, count] : blocking)
                    if (count > cell.mostBlockingCount)
                    {
                        cell.mostBlockingPair = pair;
                        cell.mostBlockingCount = count;
                    }
                cells.push_back(cell);
            }
        return cells;
    }
}  // namespace ompl_manip
