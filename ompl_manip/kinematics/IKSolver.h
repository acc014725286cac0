// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <memory>
#include <ompl/util/RandomNumbers.h>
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
        Works for any number of group variables (4-DOF gantry, 6/7-DOF arms, redundant mobile manipulators).
        Const and thread-safe: each thread passes its own KinematicsData and RNG. */
    class IKSolver
    {
    public:
        using ConstPtr = std::shared_ptr<const IKSolver>;

        explicit IKSolver(PlanningGroup::ConstPtr group, IKOptions options = IKOptions());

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
    };
}  // namespace ompl_manip
