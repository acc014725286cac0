// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/ManipulationContext.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "ompl_manip/spaces/GraspSpace.h"
#include "ompl_manip/spaces/PlacementSpace.h"
#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    bool samePose(const Pose &a, const Pose &b, double tol)
    {
        if ((a.translation() - b.translation()).squaredNorm() > tol * tol)
            return false;
        // angle of R_a^T R_b from its trace (cheap), robust for small angles via the Frobenius distance
        const double frob = (a.linear() - b.linear()).norm();  // = 2*sqrt(2)*sin(angle/2)
        return frob <= tol * std::sqrt(2.0);
    }

    ManipulationContext::ManipulationContext(ManipulationProblem::ConstPtr problem)
        : problem_(std::move(problem)), data_([this] { return std::make_unique<CollisionData>(*problem_->collision); })
    {
        if (!problem_)
            throw Exception("ManipulationContext: null problem");
        if (!problem_->collision || !problem_->group)
            throw Exception("ManipulationContext: problem '" + problem_->name +
                            "' is not finalized (call ManipulationProblem::finalize())");
        if (problem_->placements.empty())
            throw Exception("ManipulationContext: problem '" + problem_->name + "' has no placement region");
        if (problem_->grasps.empty())
            throw Exception("ManipulationContext: problem '" + problem_->name + "' has no grasp class");
        IKOptions opt;
        opt.maxRestarts = 3;
        // bounded by iterations and restarts only: no wall-clock limit inside planning (a seed fixes the run)
        opt.maxTime = std::numeric_limits<double>::infinity();
        opt.positionTolerance = 1e-7;
        opt.orientationTolerance = 1e-7;
        ik_ = std::make_shared<IKSolver>(problem_->group, opt);
        const PlanningGroup &g = *problem_->group;
        const std::size_t n = g.dimension();
        lower_.resize(n);
        upper_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            lower_[i] = g.lowerBounds()[i];
            upper_[i] = g.upperBounds()[i];
            if (!g.bounded(i) || !std::isfinite(lower_[i]) || !std::isfinite(upper_[i]) || lower_[i] >= upper_[i])
            {
                if (!g.bounded(i))
                {
                    lower_[i] = std::isfinite(lower_[i]) ? lower_[i] : -M_PI;
                    upper_[i] = std::isfinite(upper_[i]) && upper_[i] > lower_[i] ? upper_[i] : lower_[i] + 2 * M_PI;
                }
            }
        }
    }

    void ManipulationContext::setResolution(double r)
    {
        if (!(r > 0.0) || !std::isfinite(r))
            throw Exception("ManipulationContext: resolution must be a positive number (rad/m), got " +
                            std::to_string(r));
        resolution_ = r;
    }

    bool ManipulationContext::withinBounds(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        const PlanningGroup &g = *problem_->group;
        if (static_cast<std::size_t>(q.size()) != g.dimension())
            return false;
        for (std::size_t i = 0; i < g.dimension(); ++i)
        {
            if (!std::isfinite(q[i]))
                return false;
            if (g.bounded(i) && (q[i] < g.lowerBounds()[i] - 1e-12 || q[i] > g.upperBounds()[i] + 1e-12))
                return false;
        }
        return true;
    }

    Pose ManipulationContext::gripperPose(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        KinematicsData &kd = data().kinematics;
        forwardKinematics(*problem_->group, q, kd);
        return ompl_manip::gripperPose(*problem_->group, kd);
    }

    bool ManipulationContext::findPlacement(const Pose &worldPose, Placement &out) const
    {
        for (std::size_t j = 0; j < problem_->placements.size(); ++j)
        {
            const PlacementRegion &r = problem_->placements[j];
            double x, y, th;
            if (r.project(worldPose, x, y, th, tol_.placement) && r.contains(x, y, th, 1e-9))
            {
                out.region = static_cast<int>(j);
                out.x = x;
                out.y = y;
                out.theta = th;
                return true;
            }
        }
        return false;
    }

    bool ManipulationContext::findGrasp(const Pose &object_T_gripper, Grasp &out) const
    {
        for (std::size_t i = 0; i < problem_->grasps.size(); ++i)
        {
            const GraspClass &gc = problem_->grasps[i];
            const int k = static_cast<int>(gc.dimension());
            Eigen::VectorXd lo(k), hi(k);
            for (int d = 0; d < k; ++d)
            {
                lo[d] = gc.params[d].lower;
                hi[d] = gc.params[d].upper;
            }
            const int seeds = k == 0 ? 1 : 5;
            for (int s = 0; s < seeds; ++s)
            {
                const double frac = seeds == 1 ? 0.5 : s / double(seeds - 1);
                // order: middle first, then the ends and quarters
                const double order[5] = {0.5, 0.0, 1.0, 0.25, 0.75};
                Eigen::VectorXd q = lo + (hi - lo) * (seeds == 1 ? frac : order[s]);
                bool ok = false;
                for (int it = 0; it < 30; ++it)
                {
                    const Pose cur = gc.gripperInObject(q);
                    const Eigen::Matrix<double, 6, 1> e = poseError(cur, object_T_gripper);
                    double t, a;
                    poseDistance(cur, object_T_gripper, t, a);
                    if (t < tol_.grasp && a < tol_.grasp)
                    {
                        ok = true;
                        break;
                    }
                    if (k == 0)
                        break;
                    const Eigen::MatrixXd J = gc.jacobian(q);
                    const Eigen::VectorXd dq = J.completeOrthogonalDecomposition().solve(e);
                    if (!dq.allFinite())
                        break;
                    q += dq;
                    q = q.cwiseMax(lo).cwiseMin(hi);
                    if (dq.norm() < 1e-14)
                        break;
                }
                if (ok && gc.contains(q, 1e-9))
                {
                    out.graspClass = static_cast<int>(i);
                    out.params = q;
                    return true;
                }
            }
        }
        return false;
    }

    Placement ManipulationContext::samplePlacement(ompl::RNG &rng) const
    {
        return samplePlacement(rng, rng.uniformInt(0, static_cast<int>(problem_->placements.size()) - 1));
    }

    Placement ManipulationContext::samplePlacement(ompl::RNG &rng, int region) const
    {
        return samplePlacementOfRegion(problem_->placements.at(region), region, rng);
    }

    Grasp ManipulationContext::sampleGrasp(ompl::RNG &rng) const
    {
        return sampleGrasp(rng, rng.uniformInt(0, static_cast<int>(problem_->grasps.size()) - 1));
    }

    Grasp ManipulationContext::sampleGrasp(ompl::RNG &rng, int cls) const
    {
        return sampleGraspOfClass(problem_->grasps.at(cls), cls, rng);
    }

    Eigen::VectorXd ManipulationContext::sampleConfiguration(ompl::RNG &rng) const
    {
        Eigen::VectorXd q(lower_.size());
        for (int i = 0; i < q.size(); ++i)
            q[i] = lower_[i] < upper_[i] ? rng.uniformReal(lower_[i], upper_[i]) : lower_[i];
        return q;
    }

    Pose ManipulationContext::graspTarget(const Placement &p, const Grasp &g) const
    {
        return problem_->objectPose(p) * problem_->gripperInObject(g);
    }

    ObjectState ManipulationContext::atRest(const Placement &p) const
    {
        return ObjectState::atRest(problem_->objectPose(p));
    }

    ObjectState ManipulationContext::attached(const Grasp &g) const
    {
        return ObjectState::attached(problem_->gripperInObject(g).inverse());
    }

    bool ManipulationContext::validAtRest(const Eigen::Ref<const Eigen::VectorXd> &q, const Placement &p) const
    {
        return withinBounds(q) && !collision().inCollision(data(), q, atRest(p));
    }

    bool ManipulationContext::validAttached(const Eigen::Ref<const Eigen::VectorXd> &q, const Grasp &g) const
    {
        return withinBounds(q) && !collision().inCollision(data(), q, attached(g));
    }
}  // namespace ompl_manip
