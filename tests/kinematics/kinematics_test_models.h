// SPDX-License-Identifier: BSD-3-Clause
// Small robot models built by hand (RobotModel's public constructor) and loaders for the URDF ones, shared by the
// kinematics tests; plus finite-difference helpers.
#pragma once
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Pose.h"
#include "test_util.h"

namespace ompl_manip_test
{
    /** \brief Builds a RobotModel link by link; joints must be added in topological order. */
    class ModelBuilder
    {
    public:
        explicit ModelBuilder(const std::string &rootLink)
        {
            addLink(rootLink);
        }

        int addLink(const std::string &name)
        {
            ompl_manip::Link l;
            l.name = name;
            links_.push_back(l);
            return static_cast<int>(links_.size()) - 1;
        }

        /** \brief Adds link \e child under \e parent through a joint; returns the joint index. Revolute, continuous
            and prismatic joints get a variable unless \e mimicOf names a joint (then they mimic its variable). */
        int addJoint(const std::string &name, ompl_manip::Joint::Type type, const std::string &parent,
                     const std::string &child, const ompl_manip::Pose &origin,
                     const Eigen::Vector3d &axis = Eigen::Vector3d::UnitZ(), double lower = -M_PI, double upper = M_PI,
                     int mimicOfJoint = -1, double multiplier = 1.0, double offset = 0.0)
        {
            const int c = addLink(child);
            const int p = linkIndex(parent);
            ompl_manip::Joint j;
            j.name = name;
            j.urdfName = name;
            j.type = type;
            j.parentLink = p;
            j.childLink = c;
            j.origin = origin;
            j.axis = axis.normalized();
            const int ji = static_cast<int>(joints_.size());
            if (mimicOfJoint >= 0)
            {
                j.mimicVariable = joints_[mimicOfJoint].variable;
                j.mimicMultiplier = multiplier;
                j.mimicOffset = offset;
            }
            else if (type != ompl_manip::Joint::Type::Fixed)
            {
                ompl_manip::Variable v;
                v.name = name;
                v.joint = ji;
                v.bounded = type != ompl_manip::Joint::Type::Continuous;
                v.lower = v.bounded ? lower : -M_PI;
                v.upper = v.bounded ? upper : M_PI;
                j.variable = static_cast<int>(variables_.size());
                variables_.push_back(v);
            }
            links_[c].parentJoint = ji;
            links_[p].childJoints.push_back(ji);
            joints_.push_back(j);
            return ji;
        }

        int linkIndex(const std::string &name) const
        {
            for (std::size_t i = 0; i < links_.size(); ++i)
                if (links_[i].name == name)
                    return static_cast<int>(i);
            return -1;
        }

        ompl_manip::RobotModel::ConstPtr build(const std::string &name) const
        {
            return std::make_shared<const ompl_manip::RobotModel>(name, links_, joints_, variables_);
        }

    private:
        std::vector<ompl_manip::Link> links_;
        std::vector<ompl_manip::Joint> joints_;
        std::vector<ompl_manip::Variable> variables_;
    };

    inline ompl_manip::Pose xyzRpy(double x, double y, double z, double r, double p, double yaw)
    {
        return ompl_manip::poseFromXyzRpy(Eigen::Vector3d(x, y, z), Eigen::Vector3d(r, p, yaw));
    }

    /** \brief A chain with a prismatic joint on a skew axis, a revolute joint, a continuous joint, a revolute joint
        mimicking the first revolute one (multiplier -0.7, offset 0.2), a fixed tool, and a finger branch
        (prismatic, not an ancestor of the tool). Variables: slide, shoulder, spin, finger. */
    inline ompl_manip::RobotModel::ConstPtr handBuiltChain()
    {
        using T = ompl_manip::Joint::Type;
        ModelBuilder b("base");
        b.addJoint("slide", T::Prismatic, "base", "carriage", xyzRpy(0.1, -0.2, 0.3, 0.2, -0.1, 0.4),
                   Eigen::Vector3d(1.0, 1.0, 0.5), -0.5, 0.8);
        const int shoulder =
            b.addJoint("shoulder", T::Revolute, "carriage", "upper", xyzRpy(0.0, 0.05, 0.2, 0.3, 0.0, 0.0),
                       Eigen::Vector3d(0.0, 1.0, 0.0), -2.0, 2.0);
        b.addJoint("spin", T::Continuous, "upper", "fore", xyzRpy(0.4, 0.0, 0.0, 0.0, 0.5, -0.2),
                   Eigen::Vector3d(0.0, 0.6, 0.8));
        b.addJoint("elbow_mimic", T::Revolute, "fore", "wrist", xyzRpy(0.3, 0.02, -0.05, 0.0, 0.0, 0.7),
                   Eigen::Vector3d(1.0, 0.0, 0.0), -3.0, 3.0, shoulder, -0.7, 0.2);
        b.addJoint("tool_fixed", T::Fixed, "wrist", "tool", xyzRpy(0.0, 0.0, 0.12, 0.1, 0.2, 0.3));
        b.addJoint("finger", T::Prismatic, "upper", "finger_link", xyzRpy(0.1, 0.0, 0.0, 0.0, 0.0, 0.0),
                   Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, 0.04);
        return b.build("hand_built_chain");
    }

    /** \brief Resolver mapping the UR5's package 'example-robot-data'. */
    inline ompl_manip::ResourceResolver sharedResolver()
    {
        ompl_manip::ResourceResolver r;
        r.addPackage("example-robot-data", sharedData() + "/robots/ur5");
        return r;
    }

    inline std::string ur5Urdf()
    {
        return sharedData() + "/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf";
    }

    inline std::string iiwaUrdf()
    {
        return sharedData() + "/robots/kuka_iiwa_pybullet/data/kuka_iiwa/model.urdf";
    }

    inline ompl_manip::PlanningGroup::ConstPtr ur5Group()
    {
        auto model = ompl_manip::RobotModel::loadUrdfFile(ur5Urdf(), sharedResolver());
        return std::make_shared<const ompl_manip::PlanningGroup>(model, "base_link", "tool0");
    }

    inline ompl_manip::PlanningGroup::ConstPtr iiwaGroup()
    {
        auto model = ompl_manip::RobotModel::loadUrdfFile(iiwaUrdf());
        return std::make_shared<const ompl_manip::PlanningGroup>(
            model, "lbr_iiwa_link_0", "lbr_iiwa_link_7", std::vector<std::string>{}, Eigen::VectorXd(),
            ompl_manip::Pose::Identity(), xyzRpy(0.0, 0.0, 0.1, 0.0, 0.0, 0.0));
    }

    /** \brief tests/resources/urdf/mobile_arm_9dof.urdf, group world -> tool (9 variables). */
    inline ompl_manip::PlanningGroup::ConstPtr mobileArmGroup()
    {
        auto model = ompl_manip::RobotModel::loadUrdfFile(resource("urdf/mobile_arm_9dof.urdf"));
        return std::make_shared<const ompl_manip::PlanningGroup>(model, "world", "tool");
    }

    /** \brief tests/resources/urdf/gantry_4dof.urdf, group frame -> tool (4 variables). */
    inline ompl_manip::PlanningGroup::ConstPtr gantryGroup()
    {
        auto model = ompl_manip::RobotModel::loadUrdfFile(resource("urdf/gantry_4dof.urdf"));
        return std::make_shared<const ompl_manip::PlanningGroup>(model, "frame", "tool");
    }

    /** \brief tests/resources/urdf/arm_6dof_primitives.urdf, group base_link -> tool (6 variables). */
    inline ompl_manip::PlanningGroup::ConstPtr primitiveArmGroup()
    {
        auto model = ompl_manip::RobotModel::loadUrdfFile(resource("urdf/arm_6dof_primitives.urdf"));
        return std::make_shared<const ompl_manip::PlanningGroup>(model, "base_link", "tool");
    }

    /** \brief Uniform group configuration inside the bounds. */
    inline Eigen::VectorXd randomConfiguration(const ompl_manip::PlanningGroup &group, ompl::RNG &rng)
    {
        Eigen::VectorXd q(group.dimension());
        for (std::size_t i = 0; i < group.dimension(); ++i)
            q[i] = rng.uniformReal(group.lowerBounds()[i], group.upperBounds()[i]);
        return q;
    }

    /** \brief Central finite-difference Jacobian of the frame at \e offset on \e link: linear velocity of its origin
        and world angular velocity log(R(q+h) R(q-h)^T) / 2h. */
    inline Eigen::MatrixXd numericalJacobian(const ompl_manip::PlanningGroup &group, const Eigen::VectorXd &q, int link,
                                             const ompl_manip::Pose &offset, double h = 1e-6)
    {
        ompl_manip::KinematicsData data(group.model());
        Eigen::MatrixXd J(6, group.dimension());
        for (std::size_t i = 0; i < group.dimension(); ++i)
        {
            Eigen::VectorXd qp = q, qm = q;
            qp[i] += h;
            qm[i] -= h;
            ompl_manip::forwardKinematics(group, qp, data);
            const ompl_manip::Pose Tp = data.linkPoses[link] * offset;
            ompl_manip::forwardKinematics(group, qm, data);
            const ompl_manip::Pose Tm = data.linkPoses[link] * offset;
            J.block<3, 1>(0, i) = (Tp.translation() - Tm.translation()) / (2.0 * h);
            J.block<3, 1>(3, i) = ompl_manip::logSO3(Tp.linear() * Tm.linear().transpose()) / (2.0 * h);
        }
        return J;
    }
}  // namespace ompl_manip_test
