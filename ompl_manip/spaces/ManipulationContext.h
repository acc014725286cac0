// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <memory>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/PerThread.h"

namespace ompl_manip
{
    /** \brief Tolerances shared by the mode-aware spaces, checkers and the planner. */
    struct ModeTolerances
    {
        /** \brief Two object poses (or two gripper-to-object poses) closer than this are "the same" (m and rad): the
            path validator's pose tolerance. A state at a grasp or release has the object where the placement puts it
            and where the gripper holds it only up to the CG∩CP projection's residual (1e-6 in the gripper frame),
            which the grasp's lever arm amplifies at the object's origin (MobM: 0.68 m; 1e-6 here rejected such
            transitions once in a while). */
        double sameObject{1e-5};
        /** \brief A world pose is a placement of a region if it projects onto it within this (m and rad). */
        double placement{1e-6};
        /** \brief A gripper-to-object pose belongs to a grasp class if the grasp fit leaves less than this (m, rad). */
        double grasp{1e-5};
    };

    /** \brief What every mode-aware component needs: the finalized problem, its collision world, one CollisionData
        per thread, the IK solver and the joint-space collision-checking resolution of the SpaceInformation's motion
        validator. Immutable once shared (setResolution() is for its owner, before the SpaceInformation is used): the
        planners check at their own steps (SubQuerySolver::setResolution()) and never change it. Thread-safe. */
    class ManipulationContext
    {
    public:
        using Ptr = std::shared_ptr<ManipulationContext>;
        using ConstPtr = std::shared_ptr<const ManipulationContext>;

        /** \brief \e problem must be finalized (problem->collision set); throws Exception otherwise. */
        explicit ManipulationContext(ManipulationProblem::ConstPtr problem);

        const ManipulationProblem &problem() const
        {
            return *problem_;
        }
        const ManipulationProblem::ConstPtr &problemPtr() const
        {
            return problem_;
        }
        const CollisionWorld &collision() const
        {
            return *problem_->collision;
        }
        const PlanningGroup &group() const
        {
            return *problem_->group;
        }
        std::size_t dimension() const
        {
            return problem_->group->dimension();
        }
        const IKSolver &ik() const
        {
            return *ik_;
        }
        /** \brief This thread's collision/kinematics scratch. */
        CollisionData &data() const
        {
            return data_.get();
        }
        /** \brief Maximum joint-space step (Euclidean, rad/m) between collision-checked states of a motion of the
            SpaceInformation's motion validator (ManipulationMotionValidator: OMPL's checkMotion(),
           PathGeometric::check(), PathSimplifier); default 0.001, the planners' default "resolution", a fifth of the
           independent validator's step. */
        double resolution() const
        {
            return resolution_;
        }
        /** \brief Sets resolution(); throws Exception unless \e r is finite and > 0. */
        void setResolution(double r);
        const ModeTolerances &tolerances() const
        {
            return tol_;
        }

        /** \brief Lower/upper sampling bounds of the group variables (continuous joints: [-pi, pi]). */
        const Eigen::VectorXd &lower() const
        {
            return lower_;
        }
        const Eigen::VectorXd &upper() const
        {
            return upper_;
        }
        /** \brief True if every bounded group variable of \e q is within its limits. */
        bool withinBounds(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** \brief World pose of the gripper frame at group configuration \e q (uses this thread's data). */
        Pose gripperPose(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** \brief If \e worldPose is a pose of some placement region (inside its rectangle and theta interval),
            writes it to \e out and returns true. */
        bool findPlacement(const Pose &worldPose, Placement &out) const;
        /** \brief If \e object_T_gripper is (up to tolerances().grasp) a pose of some grasp class with parameters
            inside their intervals, writes it to \e out and returns true. Solves for the parameters by Gauss-Newton
            from several seeds. */
        bool findGrasp(const Pose &object_T_gripper, Grasp &out) const;

        /** \brief Uniform random placement (region chosen uniformly, then x, y, theta). */
        Placement samplePlacement(ompl::RNG &rng) const;
        /** \brief Uniform random placement of region \e region. */
        Placement samplePlacement(ompl::RNG &rng, int region) const;
        /** \brief Uniform random grasp (class chosen uniformly, then parameters). */
        Grasp sampleGrasp(ompl::RNG &rng) const;
        /** \brief Uniform random grasp of class \e cls. */
        Grasp sampleGrasp(ompl::RNG &rng, int cls) const;
        /** \brief Uniform random group configuration within the sampling bounds. */
        Eigen::VectorXd sampleConfiguration(ompl::RNG &rng) const;

        /** \brief World pose of the gripper for grasping the object at \e p with \e g. */
        Pose graspTarget(const Placement &p, const Grasp &g) const;

        /** \brief Collision-free (and within bounds) with the object at rest at \e p. */
        bool validAtRest(const Eigen::Ref<const Eigen::VectorXd> &q, const Placement &p) const;
        /** \brief Collision-free (and within bounds) with the object held at \e g. */
        bool validAttached(const Eigen::Ref<const Eigen::VectorXd> &q, const Grasp &g) const;

        /** \brief ObjectState of the object at rest at \e p / attached at \e g. */
        ObjectState atRest(const Placement &p) const;
        ObjectState attached(const Grasp &g) const;

    private:
        ManipulationProblem::ConstPtr problem_;
        std::shared_ptr<const IKSolver> ik_;
        PerThread<CollisionData> data_;
        double resolution_{0.001};
        ModeTolerances tol_;
        Eigen::VectorXd lower_, upper_;
    };

    /** \brief Translation and angle between two poses both below \e tol. */
    bool samePose(const Pose &a, const Pose &b, double tol);
}  // namespace ompl_manip
