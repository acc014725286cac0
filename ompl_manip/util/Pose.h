// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Geometry>
#include <string>

namespace ompl_manip
{
    /** \brief A rigid transform. By convention a variable named a_T_b (or a doc saying "pose of b in a")
        maps coordinates in frame b to frame a. */
    using Pose = Eigen::Isometry3d;

    /** \brief Pose from a translation and URDF roll-pitch-yaw (fixed axes X, then Y, then Z; R = Rz(yaw) Ry(pitch)
     * Rx(roll)). */
    Pose poseFromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy);

    /** \brief Pose from a translation and a unit quaternion (w, x, y, z); the quaternion is normalised. */
    Pose poseFromXyzQuat(const Eigen::Vector3d &xyz, const Eigen::Quaterniond &q);

    /** \brief URDF roll-pitch-yaw of a rotation (inverse of poseFromXyzRpy's rotation). */
    Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d &R);

    /** \brief Logarithm of a rotation: axis * angle, angle in [0, pi]. */
    Eigen::Vector3d logSO3(const Eigen::Matrix3d &R);

    /** \brief Exponential of an axis * angle vector. */
    Eigen::Matrix3d expSO3(const Eigen::Vector3d &w);

    /** \brief Error between two poses as a 6-vector (translation of b minus translation of a, in world frame;
        then log(R_a^T R_b) expressed in world frame: R_a * log(R_a^T R_b)). Zero iff the poses are equal. */
    Eigen::Matrix<double, 6, 1> poseError(const Pose &a, const Pose &b);

    /** \brief Translation distance and rotation angle (rad) between two poses. */
    void poseDistance(const Pose &a, const Pose &b, double &translation, double &angle);

    /** \brief Human readable "xyz=(..) rpy=(..)". */
    std::string toString(const Pose &p);
}  // namespace ompl_manip
