// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_manip/kinematics/Kinematics.h"

namespace ompl_manip
{
    /** \brief Tunables of the IK solver. */
    struct IKOptions
    {
        /** \brief Iterations per attempt (an attempt starts from the seed or from a random restart). */
        unsigned int maxIterations{150};
        /** \brief Random restarts after the seeded attempt fails. */
        unsigned int maxRestarts{30};
        /** \brief Wall-clock budget per solve() call, seconds. */
        double maxTime{0.02};
        /** \brief Position tolerance, metres. */
        double positionTolerance{1e-6};
        /** \brief Orientation tolerance, radians. */
        double orientationTolerance{1e-5};
        /** \brief Initial damping of the Levenberg-Marquardt step. */
        double damping{1e-3};
    };

    /** \brief Inverse kinematics of a group's gripper frame: damped least squares / Levenberg-Marquardt with joint
        limits, a seed, random restarts (uniform in the bounds, through OMPL's RNG) and bounds on iterations and time.
        Each iteration solves (J J^T + l I) y = e, dq = J^T y (or the n x n normal equations when n < 6) for the 6-D
        pose error e = poseError(current, target), projects q + dq into the limits (enforceLimits()) and accepts the
        step only if |e| decreases (then l /= 10, else l *= 10). An attempt is abandoned when its squared error does
        not halve within 10 iterations, when l exceeds 1e8, or after maxIterations. With a fixed RNG seed and a
        maxTime that is not reached, results are reproducible.
        Works for any number of group variables (4-DOF gantry, 6/7-DOF arms, redundant mobile manipulators).
        Const and thread-safe: each thread passes its own KinematicsData and RNG. */
    class IKSolver
    {
    public:
        using ConstPtr = std::shared_ptr<const IKSolver>;

        /** \brief Throws Exception when \e group is null or \e options are invalid (see checkOptions()). */
        explicit IKSolver(PlanningGroup::ConstPtr group, IKOptions options = IKOptions());

        /** \brief Throws Exception unless maxIterations >= 1, maxTime > 0 (may be infinite), both tolerances > 0 and
            damping > 0, all finite except maxTime. solve() calls it too (setOptions() does not check). */
        static void checkOptions(const IKOptions &options);

        /** \brief Brings a group configuration into the solver's domain in place (the projection applied after each
            step): a bounded revolute angle outside its limits is replaced by an equivalent angle (+- 2 pi k, same
            rotation) inside them when there is one, else by the limit nearest on the circle; bounded translations
            are clamped; unbounded angles (continuous joints) are wrapped into [-pi, pi]; unbounded translations are
            kept. */
        void enforceLimits(Eigen::Ref<Eigen::VectorXd> q) const;

        /** \brief Finds q within limits with gripperPose(q) == \e target (world frame) up to the tolerances.
            Starts from \e seed (group configuration; clamped into bounds), then random restarts.
            Returns false when no solution was found within the budget; \e solution is then unspecified. */
        bool solve(const Pose &target, const Eigen::Ref<const Eigen::VectorXd> &seed, ompl::RNG &rng,
                   KinematicsData &data, Eigen::VectorXd &solution) const;

        const IKOptions &options() const
        {
            return options_;
        }
        void setOptions(const IKOptions &options)
        {
            options_ = options;
        }
        const PlanningGroup &group() const
        {
            return *group_;
        }

    private:
        /** \brief One Levenberg-Marquardt descent from q (in/out); true on convergence. */
        bool descend(const Pose &target, Eigen::VectorXd &q, KinematicsData &data, double deadline) const;

        PlanningGroup::ConstPtr group_;
        IKOptions options_;
        /** \brief Per group variable: 0 clamp into [lower, upper], 1 wrap into [-pi, pi], 2 leave free. */
        std::vector<int> limitMode_;
    };
}  // namespace ompl_manip
