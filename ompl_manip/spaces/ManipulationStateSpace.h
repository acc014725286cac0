// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>
#include <memory>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief The composite space CS = C_rob x C_obj of the paper: component 0 "joints" (RealVectorStateSpace over
        the group variables, bounds from the PlanningGroup), component 1 "object" (SE3StateSpace, world pose of the
        object; bounds enclose every placement region and the robot's reach).
        interpolate() is mode-aware: object pose equal at both ends -> transit (joints interpolate, object fixed);
        else gripper^-1 * object equal at both ends -> transfer (joints interpolate, object = FK * grasp);
        else the joints interpolate and the object pose is NaN: no manipulation state lies between states of two
        modes, and no validity or motion check accepts one (so a tool that blends states on either side of a
        grasp, as smoothBSpline does, cannot move the grasp). "Equal" is within
        ModeTolerances::sameObject, and, unless the poses are bit-equal, the gripper poses computed from either
        end must also agree within half of it (what the independent validator compares at a grasp or release).
        distance() follows the modes too: between the two ends of a transit or a transfer it is the Euclidean
        distance of the joints (rad/m), so interpolate() moves along its geodesic (distance(a, interpolate(a, b, t))
        = t * distance(a, b)) and a path's length() is the length of the robot's joint path; between other states
        it adds the SE3 distance of the object poses (m + rad). That is not a metric (the triangle inequality fails
        across a grasp), so isMetricSpace() is false, as for OMPL's constrained spaces: PathSimplifier::simplify()
        then only removes vertices (reduceVertices, collapseCloseVertices), a process that ends, instead of looping
        on smoothBSpline's subdivisions of a path with many modes. shortcutPath, smoothBSpline and findBetterGoal
        called directly still keep every motion a valid transit or transfer and never lengthen the path. */
    class ManipulationStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /** \brief Mode of a motion between two states. */
        enum class Motion
        {
            Transit,
            Transfer,
            Other
        };

        explicit ManipulationStateSpace(ManipulationContext::ConstPtr context);

        const ManipulationContext &context() const
        {
            return *context_;
        }
        const ManipulationContext::ConstPtr &contextPtr() const
        {
            return context_;
        }

        /** \brief Group configuration of \e state. */
        void getJoints(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> q) const;
        Eigen::VectorXd joints(const ompl::base::State *state) const;
        void setJoints(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &q) const;
        /** \brief World pose of the object in \e state. */
        Pose objectPose(const ompl::base::State *state) const;
        void setObjectPose(ompl::base::State *state, const Pose &pose) const;
        /** \brief Fills \e state with joints \e q and the object at rest at \e p. */
        void setAtRest(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &q, const Placement &p) const;
        /** \brief Fills \e state with joints \e q and the object held at \e g (object = FK(q) * inverse(g)). */
        void setAttached(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &q, const Grasp &g) const;

        /** \brief Classifies the motion from \e a to \e b (see class comment); for Transfer also returns the
            gripper-to-object pose of \e a in \e gripper_T_object if not null. */
        Motion classify(const ompl::base::State *a, const ompl::base::State *b, Pose *gripper_T_object = nullptr) const;

        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        /** \brief Joint-space distance (rad/m) for a transit or transfer, plus the object's SE3 distance (m + rad)
            otherwise (see the class comment). */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief false: distance() is mode-aware, not a metric (see the class comment). */
        bool isMetricSpace() const override
        {
            return false;
        }

    private:
        ManipulationContext::ConstPtr context_;
    };

    /** \brief Validity of a CS state: joints within bounds and either the object rests at a valid placement of some
        region and nothing collides (ObjectState::AtRest), or the object is held at a valid grasp of some class
        and nothing collides (ObjectState::Attached). Thread-safe. */
    class ManipulationValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        ManipulationValidityChecker(const ompl::base::SpaceInformationPtr &si, ManipulationContext::ConstPtr context);
        bool isValid(const ompl::base::State *state) const override;

    private:
        ManipulationContext::ConstPtr context_;
        const ManipulationStateSpace *space_;
    };

    /** \brief A motion is valid if it is a transit (object static at a valid placement, robot path collision-free
        with the object at rest) or a transfer (constant valid grasp, collision-free with the object attached),
        checked along the straight joint-space motion at ManipulationContext::resolution(). Anything else is
        invalid. Thread-safe. */
    class ManipulationMotionValidator : public ompl::base::MotionValidator
    {
    public:
        ManipulationMotionValidator(const ompl::base::SpaceInformationPtr &si, ManipulationContext::ConstPtr context);
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        /** \brief Object state for the motion, false if the motion is neither a valid transit nor transfer. */
        bool motionObject(const ompl::base::State *s1, const ompl::base::State *s2, ObjectState &object) const;
        ManipulationContext::ConstPtr context_;
        const ManipulationStateSpace *space_;
    };

    /** \brief SpaceInformation on a ManipulationStateSpace with the mode-aware checker and motion validator set up. */
    ompl::base::SpaceInformationPtr createManipulationSpaceInformation(const ManipulationContext::ConstPtr &context);

    /** \brief The states of \e path on the top-level space of \e si (a ManipulationStateSpace): one state per
        waypoint, the waypoint shared by two segments once; a state where the object rests (in a transit, or at a
        transfer's end next to a transit) takes the at-rest representation at that transit's placement, the others
        the attached one at the transfer's grasp. */
    std::shared_ptr<ompl::geometric::PathGeometric> toPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                                    const ManipulationPath &path);

    /** \brief The inverse of toPathGeometric(), for a path on the top-level space of \e si (e.g. after OMPL's
        PathSimplifier): each motion between consecutive states becomes part of a transit (object static at a
        placement: PathSegment::placement) or a transfer (object held at a constant grasp: PathSegment::grasp),
        consecutive motions of one mode form one segment, and a motion that is both (the object does not move
        and the gripper holds it) continues the current segment. The result can be re-checked by validatePath().
        An empty path gives an empty ManipulationPath; throws Exception naming the two states if a motion is
        neither a transit nor a transfer, or if the path has a single state. */
    ManipulationPath toManipulationPath(const ompl::base::SpaceInformationPtr &si,
                                        const ompl::geometric::PathGeometric &path);
}  // namespace ompl_manip
