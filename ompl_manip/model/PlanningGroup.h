// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/model/RobotModel.h"

namespace ompl_manip
{
    /** \brief The part of a robot that plans: the joints on the path from \e baseLink to \e tipLink (plus extra
        joints, e.g. a mobile base's), with every other variable held at a fixed value; the robot's root placed
        at \e rootPose in the world; a gripper frame rigidly attached to \e tipLink at \e tipOffset.
        Immutable, shared between threads. */
    class PlanningGroup
    {
    public:
        using ConstPtr = std::shared_ptr<const PlanningGroup>;

        /** \brief \e extraJoints are URDF joint names added before the chain (planar/floating expand to their parts).
            \e fixedConfiguration: full configuration for the non-group variables (empty: model default).
            \e gripperLinks: links treated as the gripper (allowed to touch a grasped object); empty: \e tipLink
            and every link below it. Throws Exception naming the robot and the missing link/joint, or when
            \e baseLink is not an ancestor of \e tipLink, or when the group has no variable. */
        PlanningGroup(RobotModel::ConstPtr model, const std::string &baseLink, const std::string &tipLink,
                      const std::vector<std::string> &extraJoints = {}, Eigen::VectorXd fixedConfiguration = {},
                      const Pose &rootPose = Pose::Identity(), const Pose &tipOffset = Pose::Identity(),
                      const std::vector<std::string> &gripperLinks = {});

        /** \brief The chain and extra joints that make a PlanningGroup of an SRDF group's variables. */
        struct Chain
        {
            std::string baseLink, tipLink;
            /** \brief Elementary joint names, in the model's joint order. */
            std::vector<std::string> extraJoints;
        };
        /** \brief The planning group of SRDF group \e group (RobotModel::srdfGroupJoints(), as MoveIt reads it):
            its tip is \e tipLink, or when empty the tip link of the group's last <chain> (or of a subgroup's); the
            chain runs up from the tip through the group's joints (and joints without a variable) to the first joint
            with a variable outside the group, or to the root; every other variable of the group is an extra joint.
            So a group made of a planar virtual joint and an arm chain plans x, y, theta, then the arm. Throws
            Exception for an unknown group or a group without a chain when \e tipLink is empty. */
        static Chain srdfGroupChain(const RobotModel &model, const std::string &group, const std::string &tipLink = "");

        const RobotModel &model() const
        {
            return *model_;
        }
        const RobotModel::ConstPtr &modelPtr() const
        {
            return model_;
        }
        /** \brief Number of group variables. */
        std::size_t dimension() const
        {
            return variables_.size();
        }
        /** \brief Indices (into the full configuration) of the group variables, extra joints first, then the chain
            from base to tip. */
        const std::vector<int> &variables() const
        {
            return variables_;
        }
        std::vector<std::string> variableNames() const;
        const Eigen::VectorXd &lowerBounds() const
        {
            return lower_;
        }
        const Eigen::VectorXd &upperBounds() const
        {
            return upper_;
        }
        /** \brief Whether group variable i is bounded (false for continuous joints). */
        bool bounded(std::size_t i) const
        {
            return bounded_[i];
        }

        /** \brief Full configuration for the given group configuration (others at their fixed values). */
        void toFull(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::VectorXd &full) const;
        /** \brief Group part of a full configuration. */
        Eigen::VectorXd fromFull(const Eigen::VectorXd &full) const;
        const Eigen::VectorXd &fixedConfiguration() const
        {
            return fixed_;
        }

        int baseLink() const
        {
            return baseLink_;
        }
        int tipLink() const
        {
            return tipLink_;
        }
        /** \brief Pose of the gripper frame in the tip link frame. */
        const Pose &tipOffset() const
        {
            return tipOffset_;
        }
        /** \brief Pose of the robot's root link (link 0) in the world frame. */
        const Pose &rootPose() const
        {
            return rootPose_;
        }
        /** \brief Links allowed to touch an attached (grasped) object. */
        const std::vector<int> &gripperLinks() const
        {
            return gripperLinks_;
        }
        bool isGripperLink(int link) const;

        /** \brief Throws Exception if \e q has the wrong size, a NaN/inf, or a bounded value outside its limits
            (by more than \e tolerance); \e what names the configuration in the message ("start.robot"). */
        void checkConfiguration(const Eigen::VectorXd &q, const std::string &what, double tolerance = 1e-9) const;

    private:
        void addVariables(const std::vector<std::string> &extraJoints);
        void setFixedConfiguration(Eigen::VectorXd fixedConfiguration);
        void setGripperLinks(const std::vector<std::string> &gripperLinks);

        RobotModel::ConstPtr model_;
        std::vector<int> variables_;
        Eigen::VectorXd lower_, upper_;
        std::vector<bool> bounded_;
        Eigen::VectorXd fixed_;
        int baseLink_{0}, tipLink_{0};
        Pose rootPose_{Pose::Identity()};
        Pose tipOffset_{Pose::Identity()};
        std::vector<int> gripperLinks_;
        std::vector<bool> isGripper_;
    };
}  // namespace ompl_manip
