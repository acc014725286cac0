// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/util/Pose.h"

#include <cmath>
#include <sstream>

namespace ompl_manip
{
    Pose poseFromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
    {
        Pose p = Pose::Identity();
        p.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        p.translation() = xyz;
        return p;
    }

    Pose poseFromXyzQuat(const Eigen::Vector3d &xyz, const Eigen::Quaterniond &q)
    {
        Pose p = Pose::Identity();
        p.linear() = q.normalized().toRotationMatrix();
        p.translation() = xyz;
        return p;
    }

    Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d &R)
    {
        // R = Rz(y) Ry(p) Rx(r)
        const double sp = -R(2, 0);
        double roll, pitch, yaw;
        if (std::abs(sp) >= 1.0 - 1e-12)
        {
            pitch = std::copysign(M_PI / 2.0, sp);
            roll = 0.0;
            yaw = std::atan2(-R(0, 1), R(1, 1));
        }
        else
        {
            pitch = std::asin(sp);
            roll = std::atan2(R(2, 1), R(2, 2));
            yaw = std::atan2(R(1, 0), R(0, 0));
        }
        return {roll, pitch, yaw};
    }

    Eigen::Vector3d logSO3(const Eigen::Matrix3d &R)
    {
        Eigen::AngleAxisd aa(R);
        double angle = aa.angle();
        Eigen::Vector3d axis = aa.axis();
        if (angle > M_PI)
        {
            angle = 2.0 * M_PI - angle;
            axis = -axis;
        }
        return axis * angle;
    }

    Eigen::Matrix3d expSO3(const Eigen::Vector3d &w)
    {
        const double angle = w.norm();
        if (angle < 1e-15)
            return Eigen::Matrix3d::Identity();
        return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
    }

    Eigen::Matrix<double, 6, 1> poseError(const Pose &a, const Pose &b)
    {
        Eigen::Matrix<double, 6, 1> e;
        e.head<3>() = b.translation() - a.translation();
        e.tail<3>() = a.linear() * logSO3(a.linear().transpose() * b.linear());
        return e;
    }

    void poseDistance(const Pose &a, const Pose &b, double &translation, double &angle)
    {
        translation = (b.translation() - a.translation()).norm();
        angle = logSO3(a.linear().transpose() * b.linear()).norm();
    }

    std::string toString(const Pose &p)
    {
        std::ostringstream os;
        const Eigen::Vector3d t = p.translation();
        const Eigen::Vector3d r = rpyFromRotation(p.linear());
        os << "xyz=(" << t.x() << ", " << t.y() << ", " << t.z() << ") rpy=(" << r.x() << ", " << r.y() << ", " << r.z()
           << ")";
        return os.str();
    }
}  // namespace ompl_manip
