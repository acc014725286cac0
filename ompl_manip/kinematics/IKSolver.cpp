// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/kinematics/IKSolver.h"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        enum LimitMode
        {
            Clamp = 0,
            Wrap = 1,
            Free = 2,
            ClampAngle = 3
        };

        /** \brief Seconds on the steady clock. */
        inline double now()
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        }

        inline double wrapAngle(double a)
        {
            if (a >= -M_PI && a <= M_PI)
                return a;
            a = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
            return a;
        }

        /** \brief Damping beyond which an attempt is declared stuck (no step decreases the error); smallest damping. */
        constexpr double maxDamping = 1e8;
        constexpr double minDamping = 1e-12;
        /** \brief Stagnation test: the squared error must drop by stallRatio every stallWindow iterations. */
        constexpr unsigned int stallWindow = 10;
        constexpr double stallRatio = 0.5;
    }  // namespace

    IKSolver::IKSolver(PlanningGroup::ConstPtr group, IKOptions options) : group_(std::move(group)), options_(options)
    {
        if (!group_)
            throw Exception("IKSolver: the planning group is null");
        checkOptions(options_);
        const RobotModel &model = group_->model();
        limitMode_.resize(group_->dimension());
        for (std::size_t i = 0; i < group_->dimension(); ++i)
        {
            if (group_->bounded(i))
            {
                limitMode_[i] = Clamp;
                continue;
            }
            const Variable &var = model.variables()[group_->variables()[i]];
            const Joint::Type type = model.joints()[var.joint].type;
            limitMode_[i] = (type == Joint::Type::Prismatic) ? Free : Wrap;
        }
        for (std::size_t i = 0; i < group_->dimension(); ++i)
        {
            if (limitMode_[i] != Clamp)
                continue;
            const Variable &var = model.variables()[group_->variables()[i]];
            const Joint::Type type = model.joints()[var.joint].type;
            if (type == Joint::Type::Revolute || type == Joint::Type::Continuous)
                limitMode_[i] = ClampAngle;
        }
    }

    void IKSolver::checkOptions(const IKOptions &o)
    {
        std::ostringstream err;
        if (o.maxIterations < 1)
            err << "maxIterations must be >= 1, got " << o.maxIterations << "; ";
        if (!(o.maxTime > 0.0))
            err << "maxTime must be > 0 s, got " << o.maxTime << "; ";
        if (!(o.positionTolerance > 0.0) || !std::isfinite(o.positionTolerance))
            err << "positionTolerance must be finite and > 0 m, got " << o.positionTolerance << "; ";
        if (!(o.orientationTolerance > 0.0) || !std::isfinite(o.orientationTolerance))
            err << "orientationTolerance must be finite and > 0 rad, got " << o.orientationTolerance << "; ";
        if (!(o.damping > 0.0) || !std::isfinite(o.damping))
            err << "damping must be finite and > 0, got " << o.damping << "; ";
        const std::string msg = err.str();
        if (!msg.empty())
            throw Exception("IKOptions: " + msg.substr(0, msg.size() - 2));
    }

    void IKSolver::enforceLimits(Eigen::Ref<Eigen::VectorXd> q) const
    {
        const Eigen::VectorXd &lo = group_->lowerBounds();
        const Eigen::VectorXd &hi = group_->upperBounds();
        for (Eigen::Index i = 0; i < q.size(); ++i)
        {
            switch (limitMode_[i])
            {
                case Clamp:
                    q[i] = std::min(std::max(q[i], lo[i]), hi[i]);
                    break;
                case Wrap:
                    q[i] = wrapAngle(q[i]);
                    break;
                case ClampAngle:
                    // q and q + 2 pi k are the same rotation: use an equivalent angle inside the limits if there is
                    // one, else the limit nearest on the circle.
                    if (q[i] < lo[i] || q[i] > hi[i])
                    {
                        const double twoPi = 2.0 * M_PI;
                        const double shifted = lo[i] + std::fmod(std::fmod(q[i] - lo[i], twoPi) + twoPi, twoPi);
                        if (shifted <= hi[i])
                            q[i] = shifted;
                        else
                            q[i] = (shifted - hi[i] < lo[i] + twoPi - shifted) ? hi[i] : lo[i];
                    }
                    break;
                default:
                    break;
            }
        }
    }

    bool IKSolver::solve(const Pose &target, const Eigen::Ref<const Eigen::VectorXd> &seed, ompl::RNG &rng,
                         KinematicsData &data, Eigen::VectorXd &solution) const
    {
        checkOptions(options_);
        const PlanningGroup &group = *group_;
        const std::size_t n = group.dimension();
        if (static_cast<std::size_t>(seed.size()) != n)
        {
            std::ostringstream os;
            os << "IKSolver::solve: seed has " << seed.size() << " values, the group of robot '" << group.model().name()
               << "' has " << n << " variables";
            throw Exception(os.str());
        }
        if (!seed.allFinite())
            throw Exception("IKSolver::solve: seed has a NaN or infinite value");
        if (!target.matrix().allFinite())
            throw Exception("IKSolver::solve: target pose has a NaN or infinite value");
        if (data.linkPoses.size() != group.model().links().size() ||
            data.jointFrames.size() != group.model().joints().size() ||
            static_cast<std::size_t>(data.q.size()) != group.model().numVariables())
            throw Exception("IKSolver::solve: KinematicsData was not made for robot '" + group.model().name() + "'");

        const double deadline = now() + options_.maxTime;  // +inf stays +inf
        solution = seed;
        enforceLimits(solution);
        if (descend(target, solution, data, deadline))
            return true;
        const Eigen::VectorXd &lo = group.lowerBounds();
        const Eigen::VectorXd &hi = group.upperBounds();
        for (unsigned int r = 0; r < options_.maxRestarts; ++r)
        {
            if (now() > deadline)
                return false;
            for (std::size_t i = 0; i < n; ++i)
                solution[i] = rng.uniformReal(lo[i], hi[i]);
            if (descend(target, solution, data, deadline))
                return true;
        }
        return false;
    }

    bool IKSolver::descend(const Pose &target, Eigen::VectorXd &q, KinematicsData &data, double deadline) const
    {
        const PlanningGroup &group = *group_;
        const Eigen::Index n = static_cast<Eigen::Index>(group.dimension());
        const double posTol2 = options_.positionTolerance * options_.positionTolerance;
        const double oriTol2 = options_.orientationTolerance * options_.orientationTolerance;

        Eigen::MatrixXd J(6, n);
        Eigen::VectorXd dq(n), qNew(n), Jte(n);
        Eigen::Matrix<double, 6, 6> A;
        Eigen::MatrixXd B(n, n);
        Eigen::LLT<Eigen::MatrixXd> lltSmall(n);
        Eigen::Matrix<double, 6, 1> e, eNew;

        forwardKinematics(group, q, data);
        e = poseError(gripperPose(group, data), target);
        double err = e.squaredNorm();
        double lambda = options_.damping;
        bool haveJacobian = false;
        // Stagnation: an attempt that does not halve its squared error in stallWindow iterations is in a local
        // minimum (or crawling along a limit); a restart is cheaper.
        double windowStart = err;
        for (unsigned int it = 0; it < options_.maxIterations; ++it)
        {
            if (e.head<3>().squaredNorm() <= posTol2 && e.tail<3>().squaredNorm() <= oriTol2)
                return true;
            if (it > 0 && it % stallWindow == 0)
            {
                if (err > stallRatio * windowStart)
                    break;
                windowStart = err;
            }
            if (now() > deadline)
                return false;
            if (!haveJacobian)
            {
                gripperJacobian(group, data, J);
                haveJacobian = true;
            }
            // Damped least squares: dq = (J^T J + l I)^-1 J^T e = J^T (J J^T + l I)^-1 e; solve the smaller system.
            // The damped matrix is symmetric positive definite (lambda > 0): Cholesky, LDLT if rounding spoils it.
            if (n >= 6)
            {
                A.noalias() = J * J.transpose();
                A.diagonal().array() += lambda;
                Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(A);
                if (llt.info() == Eigen::Success)
                    dq.noalias() = J.transpose() * llt.solve(e);
                else
                    dq.noalias() = J.transpose() * A.ldlt().solve(e);
            }
            else
            {
                B.noalias() = J.transpose() * J;
                B.diagonal().array() += lambda;
                Jte.noalias() = J.transpose() * e;
                lltSmall.compute(B);
                if (lltSmall.info() == Eigen::Success)
                    dq = lltSmall.solve(Jte);
                else
                    dq = B.ldlt().solve(Jte);
            }
            qNew = q + dq;
            enforceLimits(qNew);
            forwardKinematics(group, qNew, data);
            eNew = poseError(gripperPose(group, data), target);
            const double errNew = eNew.squaredNorm();
            if (errNew < err)
            {
                // Accepted: trust the linear model more.
                q.swap(qNew);
                e = eNew;
                err = errNew;
                lambda = std::max(lambda * 0.1, minDamping);
                haveJacobian = false;
            }
            else
            {
                // Rejected (data now holds qNew; the Jacobian at q is kept): damp more.
                lambda *= 10.0;
                if (lambda > maxDamping)
                    break;
            }
        }
        // Make the data consistent with q and report whether the last accepted point converged.
        forwardKinematics(group, q, data);
        return e.head<3>().squaredNorm() <= posTol2 && e.tail<3>().squaredNorm() <= oriTol2;
    }
}  // namespace ompl_manip
