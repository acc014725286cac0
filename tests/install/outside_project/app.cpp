// SPDX-License-Identifier: BSD-3-Clause
// A project outside the ompl_manip tree, built against the installed package: find_package(ompl_manip).
#include <iostream>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"

int main()
{
    // A one-link robot with one revolute joint, built in code; forward kinematics of its tip.
    std::vector<ompl_manip::Link> links(2);
    links[0].name = "base";
    links[0].childJoints = {0};
    links[1].name = "arm";
    links[1].parentJoint = 0;
    ompl_manip::Joint j;
    j.name = j.urdfName = "j1";
    j.type = ompl_manip::Joint::Type::Revolute;
    j.parentLink = 0;
    j.childLink = 1;
    j.origin.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
    j.variable = 0;
    ompl_manip::Variable v;
    v.name = "j1";
    v.joint = 0;
    v.lower = -3.0;
    v.upper = 3.0;
    ompl_manip::RobotModel model("outside", links, {j}, {v});
    ompl_manip::KinematicsData data(model);
    Eigen::VectorXd q(1);
    q << 0.5;
    ompl_manip::forwardKinematics(model, q, ompl_manip::Pose::Identity(), data);
    const Eigen::Vector3d p = data.linkPoses[1].translation();
    std::cout << "link 'arm' at " << p.transpose() << std::endl;
    // Error path through the installed library: an unknown link is reported by name.
    try
    {
        model.linkIndex("nope");
        return 1;
    }
    catch (const ompl_manip::Exception &e)
    {
        std::cout << "error as expected: " << e.what() << std::endl;
    }
    return (p - Eigen::Vector3d(1.0, 0.0, 0.0)).norm() < 1e-12 ? 0 : 1;
}
