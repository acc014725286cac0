// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/kinematics/Kinematics.h"

#include <cassert>
#include <cmath>
#include <cstdlib>
#include <string>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        /** \brief Value of joint \e joint for full configuration \e q (mimic joints from their source, 0 for fixed). */
        inline double jointValue(const Joint &joint, const Eigen::VectorXd &q)
        {
            if (joint.mimicVariable >= 0)
                return joint.mimicMultiplier * q[joint.mimicVariable] + joint.mimicOffset;
            if (joint.variable >= 0)
                return q[joint.variable];
            return 0.0;
        }

        /** \brief Forward kinematics on data.q (already the full configuration). */
        void forwardKinematicsOnData(const RobotModel &model, const Pose &rootPose, KinematicsData &data)
        {
            const std::vector<Joint> &joints = model.joints();
            assert(data.linkPoses.size() == model.links().size());
            assert(data.jointFrames.size() == joints.size());
            assert(data.axisCode.size() == joints.size() && data.originWithoutRotation.size() == joints.size());
            data.linkPoses[0] = rootPose;
            for (std::size_t j = 0; j < joints.size(); ++j)
            {
                const Joint &joint = joints[j];
                Pose &frame = data.jointFrames[j];
                const Pose &parent = data.linkPoses[joint.parentLink];
                if (data.originWithoutRotation[j] != 0)
                    frame.linear() = parent.linear();
                else
                    frame.linear().noalias() = parent.linear() * joint.origin.linear();
                frame.translation().noalias() = parent.linear() * joint.origin.translation();
                frame.translation() += parent.translation();
                frame.makeAffine();

                const double value = jointValue(joint, data.q);
                data.jointValues[j] = value;
                Pose &child = data.linkPoses[joint.childLink];
                switch (joint.type)
                {
                    case Joint::Type::Revolute:
                    case Joint::Type::Continuous:
                        if (const int code = data.axisCode[j]; code != 0)
                        {
                            // rotation by +-value about coordinate axis k: column k stays, the other two turn
                            const int k = std::abs(code) - 1, i1 = (k + 1) % 3, i2 = (k + 2) % 3;
                            const double angle = code > 0 ? value : -value;
                            const double c = std::cos(angle), s = std::sin(angle);
                            const auto &F = frame.linear();
                            child.linear().col(k) = F.col(k);
                            child.linear().col(i1) = c * F.col(i1) + s * F.col(i2);
                            child.linear().col(i2) = c * F.col(i2) - s * F.col(i1);
                        }
                        else
                            child.linear().noalias() =
                                frame.linear() * Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
                        child.translation() = frame.translation();
                        break;
                    case Joint::Type::Prismatic:
                        child.linear() = frame.linear();
                        child.translation().noalias() = frame.linear() * (value * joint.axis);
                        child.translation() += frame.translation();
                        break;
                    case Joint::Type::Fixed:
                    default:
                        child.linear() = frame.linear();
                        child.translation() = frame.translation();
                        break;
                }
                child.makeAffine();
            }
        }

        /** \brief Column of group variable \e variable (full index), or -1 when it is not a group variable. */
        inline int groupColumn(const PlanningGroup &group, int variable)
        {
            const std::vector<int> &vars = group.variables();
            for (std::size_t i = 0; i < vars.size(); ++i)
                if (vars[i] == variable)
                    return static_cast<int>(i);
            return -1;
        }
    }  // namespace

    KinematicsData::KinematicsData(const RobotModel &model)
        : q(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.numVariables())))
        , linkPoses(model.links().size(), Pose::Identity())
        , jointFrames(model.joints().size(), Pose::Identity())
        , jointValues(model.joints().size(), 0.0)
        , scratch(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.numVariables())))
    {
        for (const Joint &j : model.joints())
        {
            signed char code = 0;
            for (int k = 0; k < 3; ++k)
                if (j.axis == Eigen::Vector3d::Unit(k))
                    code = static_cast<signed char>(k + 1);
                else if (j.axis == -Eigen::Vector3d::Unit(k))
                    code = static_cast<signed char>(-(k + 1));
            axisCode.push_back(code);
            originWithoutRotation.push_back(j.origin.linear() == Eigen::Matrix3d::Identity() ? 1 : 0);
        }
    }

    void forwardKinematics(const RobotModel &model, const Eigen::Ref<const Eigen::VectorXd> &q, const Pose &rootPose,
                           KinematicsData &data)
    {
        assert(static_cast<std::size_t>(q.size()) == model.numVariables());
        assert(data.q.size() == q.size());
        if (data.q.data() != q.data())
            data.q = q;
        forwardKinematicsOnData(model, rootPose, data);
    }

    void forwardKinematics(const PlanningGroup &group, const Eigen::Ref<const Eigen::VectorXd> &q, KinematicsData &data)
    {
        assert(static_cast<std::size_t>(q.size()) == group.dimension());
        const std::vector<int> &vars = group.variables();
        const Eigen::VectorXd &fixed = group.fixedConfiguration();
        if (fixed.size() == data.q.size())
        {
            data.q = fixed;
            for (std::size_t i = 0; i < vars.size(); ++i)
                data.q[vars[i]] = q[static_cast<Eigen::Index>(i)];
        }
        else
            group.toFull(q, data.q);
        forwardKinematicsOnData(group.model(), group.rootPose(), data);
    }

    Pose gripperPose(const PlanningGroup &group, const KinematicsData &data)
    {
        return data.linkPoses[group.tipLink()] * group.tipOffset();
    }

    void frameJacobian(const PlanningGroup &group, const KinematicsData &data, int link, const Pose &offset,
                       Eigen::Ref<Eigen::MatrixXd> J)
    {
        const RobotModel &model = group.model();
        assert(link >= 0 && static_cast<std::size_t>(link) < model.links().size());
        assert(J.rows() == 6 && static_cast<std::size_t>(J.cols()) == group.dimension());
        J.setZero();
        const Eigen::Vector3d p = data.linkPoses[link] * offset.translation();
        const std::vector<Joint> &joints = model.joints();
        const std::vector<Link> &links = model.links();
        // Walk up from the link to the root: exactly the joints that move it.
        for (int j = links[link].parentJoint; j >= 0; j = links[joints[j].parentLink].parentJoint)
        {
            const Joint &joint = joints[j];
            if (joint.type == Joint::Type::Fixed)
                continue;
            int variable = joint.variable;
            double multiplier = 1.0;
            if (joint.mimicVariable >= 0)
            {
                variable = joint.mimicVariable;
                multiplier = joint.mimicMultiplier;
            }
            if (variable < 0)
                continue;
            const int col = groupColumn(group, variable);
            if (col < 0)
                continue;
            const Pose &frame = data.jointFrames[j];
            const Eigen::Vector3d axis = frame.linear() * joint.axis;
            if (joint.type == Joint::Type::Prismatic)
            {
                J.block<3, 1>(0, col) += multiplier * axis;
            }
            else
            {
                J.block<3, 1>(0, col) += multiplier * axis.cross(p - frame.translation());
                J.block<3, 1>(3, col) += multiplier * axis;
            }
        }
    }

    void gripperJacobian(const PlanningGroup &group, const KinematicsData &data, Eigen::Ref<Eigen::MatrixXd> J)
    {
        frameJacobian(group, data, group.tipLink(), group.tipOffset(), J);
    }
}  // namespace ompl_manip
