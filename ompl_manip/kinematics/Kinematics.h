// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"

namespace ompl_manip
{
    /** \brief Per-thread buffers of the kinematics algorithms (Pinocchio's Data). */
    struct KinematicsData
    {
        explicit KinematicsData(const RobotModel &model);
        /** \brief Full configuration of the last forwardKinematics call. */
        Eigen::VectorXd q;
        /** \brief World pose of each link after forwardKinematics. */
        std::vector<Pose> linkPoses;
        /** \brief World pose of each joint frame (parent link pose * origin, before the joint's motion). */
        std::vector<Pose> jointFrames;
        /** \brief Joint values (mimic joints included) of the last call, per joint (0 for fixed). */
        std::vector<double> jointValues;
        /** \brief Scratch for callers (e.g. group configuration -> full). */
        Eigen::VectorXd scratch;
        /** \brief Per joint, precomputed from the model: its axis as +-(k + 1) when it is the coordinate axis k (0: any
            other axis), and whether its origin has no rotation (the usual URDF joint), so that forward kinematics
            rotates two columns instead of multiplying 3x3 matrices. */
        std::vector<signed char> axisCode;
        std::vector<char> originWithoutRotation;
    };

    /** \brief World poses of all links for full configuration \e q, root link at \e rootPose. Asserts sizes. */
    void forwardKinematics(const RobotModel &model, const Eigen::Ref<const Eigen::VectorXd> &q, const Pose &rootPose,
                           KinematicsData &data);

    /** \brief Forward kinematics for a group configuration (non-group variables fixed, root at the group's root pose).
     */
    void forwardKinematics(const PlanningGroup &group, const Eigen::Ref<const Eigen::VectorXd> &q,
                           KinematicsData &data);

    /** \brief World pose of the group's gripper frame; requires forwardKinematics first. */
    Pose gripperPose(const PlanningGroup &group, const KinematicsData &data);

    /** \brief Geometric Jacobian (6 x group.dimension()) of the frame attached to \e link at \e offset, with
        respect to the group variables: rows 0-2 linear velocity of the frame origin, rows 3-5 angular velocity,
        both in world coordinates. Mimic joints driven by group variables contribute through the chain rule.
        Requires forwardKinematics first. */
    void frameJacobian(const PlanningGroup &group, const KinematicsData &data, int link, const Pose &offset,
                       Eigen::Ref<Eigen::MatrixXd> J);

    /** \brief frameJacobian of the gripper frame. */
    void gripperJacobian(const PlanningGroup &group, const KinematicsData &data, Eigen::Ref<Eigen::MatrixXd> J);
}  // namespace ompl_manip
