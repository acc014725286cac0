// SPDX-License-Identifier: BSD-3-Clause
// RobotModel::load() options: attached tools, ignored collision geometry, joint limit overrides, SRDF virtual joints
// and SRDF groups (as MoveIt reads them); each option error names the options' file and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
using ompl_manip_test::resource;
namespace fs = std::filesystem;

namespace
{
    const std::string kArm = "urdf/arm_6dof_primitives.urdf";

    /** A temporary file in a directory of this test (removed with the directory at the end of the process). */
    std::string writeTemp(const std::string &name, const std::string &text)
    {
        const fs::path d = fs::temp_directory_path() / ("ompl_manip_options_" + std::to_string(::getpid()));
        fs::create_directories(d);
        const fs::path p = d / name;
        std::ofstream(p) << text;
        return p.string();
    }

    /** The InputError of loading \e urdf with \e options (what() == "" when none). */
    InputError loadError(const std::string &urdf, const RobotModelOptions &options)
    {
        try
        {
            RobotModel::load(resource(urdf), ResourceResolver(), options);
        }
        catch (const InputError &e)
        {
            return e;
        }
        return InputError("", "", "no error");
    }

    AttachedTool boxTool(const std::string &name, const std::string &parent, double z)
    {
        AttachedTool t;
        t.name = name;
        t.parentLink = parent;
        t.origin = poseFromXyzRpy(Eigen::Vector3d(0, 0, z), Eigen::Vector3d::Zero());
        CollisionGeometry g;
        g.shape = Shape::box(Eigen::Vector3d(0.02, 0.08, 0.04));
        g.origin.translation() = Eigen::Vector3d(0, 0, 0.02);
        t.geometry.push_back(g);
        t.key = "robot.tools[0]";
        return t;
    }

    const char *const kMobileSrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <virtual_joint name="base" type="planar" parent_frame="world" child_link="base_link"/>
  <group name="arm"><chain base_link="base_link" tip_link="tool"/></group>
  <group name="wrist"><joint name="joint_4"/><joint name="joint_5"/><link name="link_6"/></group>
  <group name="platform"><joint name="base"/></group>
  <group name="mobile_arm"><group name="platform"/><group name="arm"/></group>
</robot>
)";
}  // namespace

TEST(RobotOptions, GeometryAndUrdfToolsBecomeRobotLinks)
{
    RobotModelOptions o;
    o.tools.push_back(boxTool("cup", "tool", 0.01));
    AttachedTool u;
    u.name = "hook";
    u.parentLink = "link_3";
    u.urdf = resource("urdf/object_two_links.urdf");
    u.origin.translation() = Eigen::Vector3d(0.1, 0, 0);
    o.tools.push_back(u);
    const auto m = RobotModel::load(resource(kArm), ResourceResolver(), o);
    const int cup = m->findLink("cup"), body = m->findLink("body"), handle = m->findLink("handle");
    ASSERT_GE(cup, 0);
    ASSERT_GE(body, 0);
    ASSERT_GE(handle, 0);
    EXPECT_EQ(m->links()[cup].collisions.size(), 1u);
    EXPECT_EQ(m->joints()[m->links()[cup].parentJoint].name, "cup_mount");
    EXPECT_EQ(m->joints()[m->links()[body].parentJoint].name, "hook_mount");
    EXPECT_TRUE(m->isDescendant(cup, m->linkIndex("tool")));
    EXPECT_TRUE(m->isDescendant(handle, m->linkIndex("link_3")));
    EXPECT_EQ(m->numVariables(), 6u);  // the tools add links, not variables

    // Forward kinematics: the cup is 0.01 m along the tool frame's z axis, with the tool's orientation.
    KinematicsData kd(*m);
    Eigen::VectorXd q(6);
    q << 0.3, -0.4, 0.5, 0.2, -0.6, 0.7;
    forwardKinematics(*m, q, Pose::Identity(), kd);
    const Pose tool = kd.linkPoses[m->linkIndex("tool")], cupPose = kd.linkPoses[cup];
    EXPECT_LT((cupPose.translation() - (tool * Eigen::Vector3d(0, 0, 0.01))).norm(), 1e-12);
    EXPECT_LT((cupPose.linear() - tool.linear()).norm(), 1e-12);
    // The cup touches the tool link's neighbour link_6 only through geometry-less 'tool': they are adjacent.
    EXPECT_FALSE(m->selfCollisionEnabled(cup, m->linkIndex("link_6")));
    EXPECT_TRUE(m->selfCollisionEnabled(cup, m->linkIndex("link_2")));

    // Below the tip link, the tool is a gripper link by default.
    const PlanningGroup group(m, "base_link", "tool");
    EXPECT_TRUE(group.isGripperLink(cup));
    EXPECT_FALSE(group.isGripperLink(body));
}

TEST(RobotOptions, ToolErrorsNameTheKey)
{
    RobotModelOptions o;
    o.sourceFile = "problem.yaml";
    o.tools.push_back(boxTool("cup", "flange", 0.0));
    InputError e = loadError(kArm, o);
    EXPECT_EQ(e.file(), "problem.yaml");
    EXPECT_EQ(e.key(), "robot.tools[0].parent");
    EXPECT_EQ(e.message().rfind("robot 'arm_6dof_primitives' has no link 'flange' (links: base_link, link_1, ", 0), 0u)
        << e.what();
    o.tools[0] = boxTool("link_2", "tool", 0.0);
    e = loadError(kArm, o);
    EXPECT_EQ(e.key(), "robot.tools[0]");
    EXPECT_EQ(e.message(), "tool link 'link_2' has the name of a link of robot 'arm_6dof_primitives'");
    o.tools[0] = boxTool("cup", "tool", 0.0);
    o.tools[0].geometry.clear();
    EXPECT_EQ(loadError(kArm, o).message(), "tool 'cup' has no geometry and no URDF");
    o.tools[0] = boxTool("cup", "tool", 0.0);
    o.tools[0].urdf = resource("bad/object_cycle.urdf");
    o.tools[0].geometry.clear();
    e = loadError(kArm, o);
    EXPECT_EQ(e.file(), resource("bad/object_cycle.urdf"));
    EXPECT_NE(e.message().find("cycle"), std::string::npos) << e.what();
}

TEST(RobotOptions, IgnoredCollisionGeometryIsDropped)
{
    const auto plain = RobotModel::loadUrdfFile(resource(kArm));
    const int l3 = plain->linkIndex("link_3");
    ASSERT_FALSE(plain->links()[l3].collisions.empty());
    EXPECT_TRUE(plain->selfCollisionEnabled(plain->linkIndex("link_2"), plain->linkIndex("link_4")));
    RobotModelOptions o;
    o.ignoredCollisionLinks.emplace_back("link_3", "robot.ignore_collisions[0]");
    const auto m = RobotModel::load(resource(kArm), ResourceResolver(), o);
    EXPECT_TRUE(m->links()[l3].collisions.empty());
    // link_2 and link_4 are now adjacent through link_3, which has no geometry (MoveIt's rule).
    EXPECT_FALSE(m->selfCollisionEnabled(m->linkIndex("link_2"), m->linkIndex("link_4")));
    o.sourceFile = "p.yaml";
    o.ignoredCollisionLinks.emplace_back("safety_zone", "robot.ignore_collisions[1]");
    const InputError e = loadError(kArm, o);
    EXPECT_EQ(e.key(), "robot.ignore_collisions[1]");
    EXPECT_EQ(e.message().rfind("robot 'arm_6dof_primitives' has no link 'safety_zone' (links: ", 0), 0u);
}

TEST(RobotOptions, JointLimitsOverrideTheUrdf)
{
    RobotModelOptions o;
    o.jointLimits.push_back({"joint_2", -0.5, 1.5, "robot.joint_limits.joint_2"});
    o.jointLimits.push_back({"base_joint/x", -3.0, 3.0, "robot.joint_limits.base_joint/x"});
    o.jointLimits.push_back({"base_joint/theta", -6.0, 6.0, "k"});
    const auto arm = RobotModel::load(resource(kArm), ResourceResolver(), {{}, {}, {}, {o.jointLimits[0]}, ""});
    const Variable &v = arm->variables()[arm->joints()[arm->jointIndex("joint_2")].variable];
    EXPECT_EQ(v.lower, -0.5);
    EXPECT_EQ(v.upper, 1.5);
    EXPECT_TRUE(v.bounded);
    o.jointLimits.erase(o.jointLimits.begin());
    const auto mobile = RobotModel::load(resource("urdf/mobile_planar.urdf"), ResourceResolver(), o);
    for (const Variable &var : mobile->variables())
    {
        if (var.name == "base_joint/x" || var.name == "base_joint/theta")
        {
            EXPECT_TRUE(var.bounded) << var.name;
            EXPECT_EQ(var.upper, var.name == "base_joint/x" ? 3.0 : 6.0);
        }
        else if (var.name == "base_joint/y")
        {
            EXPECT_FALSE(var.bounded);
        }
    }

    o.sourceFile = "p.yaml";
    o.jointLimits = {{"base_joint", -1, 1, "robot.joint_limits.base_joint"}};
    InputError e = loadError("urdf/mobile_planar.urdf", o);
    EXPECT_EQ(e.key(), "robot.joint_limits.base_joint");
    EXPECT_EQ(e.message(),
              "joint 'base_joint' has several degrees of freedom (base_joint/x, base_joint/y, "
              "base_joint/theta): give the limits of each by name");
    o.jointLimits = {{"tool_joint", -1, 1, "robot.joint_limits.tool_joint"}};
    EXPECT_EQ(loadError(kArm, o).message(), "joint 'tool_joint' has no degree of freedom of its own (fixed or mimic)");
    o.jointLimits = {{"elbow", -1, 1, "robot.joint_limits.elbow"}};
    EXPECT_EQ(loadError(kArm, o).message().rfind("robot 'arm_6dof_primitives' has no joint 'elbow' (joints with a "
                                                 "degree of freedom: joint_1, joint_2, ",
                                                 0),
              0u);
    o.jointLimits = {{"joint_1", 1, -1, "robot.joint_limits.joint_1"}};
    EXPECT_EQ(loadError(kArm, o).message(), "expected finite [lower, upper] with lower <= upper, got [1, -1]");
}

TEST(RobotOptions, SrdfPlanarVirtualJointMountsTheRobotOnAMobileBase)
{
    RobotModelOptions o;
    o.srdfFiles.push_back(writeTemp("mobile.srdf", kMobileSrdf));
    const auto m = RobotModel::load(resource(kArm), ResourceResolver(), o);
    EXPECT_EQ(m->links()[0].name, "world");
    ASSERT_EQ(m->numVariables(), 9u);
    EXPECT_EQ(m->variables()[0].name, "base/x");
    EXPECT_EQ(m->variables()[1].name, "base/y");
    EXPECT_EQ(m->variables()[2].name, "base/theta");
    EXPECT_FALSE(m->variables()[2].bounded);
    // Forward kinematics: base_link at (x, y) turned by theta about the world's z axis.
    KinematicsData kd(*m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(9);
    q.head<3>() << 1.5, -2.0, 0.7;
    forwardKinematics(*m, q, Pose::Identity(), kd);
    const Pose base = kd.linkPoses[m->linkIndex("base_link")];
    EXPECT_LT((base.translation() - Eigen::Vector3d(1.5, -2.0, 0.0)).norm(), 1e-12);
    EXPECT_LT((base.linear() - Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-12);

    const std::string bad = writeTemp("bad_child.srdf",
                                      "<robot name=\"arm\">\n<virtual_joint name=\"v\" "
                                      "type=\"planar\" parent_frame=\"world\" child_link=\"link_1\"/>\n"
                                      "</robot>\n");
    o.srdfFiles = {bad};
    InputError e = loadError(kArm, o);
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "virtual_joint 'v' child_link");
    EXPECT_EQ(e.message(), "expected the root link 'base_link' of robot 'arm_6dof_primitives', got 'link_1'");
    o.srdfFiles = {writeTemp("bad_type.srdf",
                             "<robot name=\"arm\"><virtual_joint name=\"v\" type=\"spherical\" "
                             "parent_frame=\"world\" child_link=\"base_link\"/></robot>")};
    EXPECT_EQ(loadError(kArm, o).message(), "expected fixed, planar or floating, got 'spherical'");
    o.srdfFiles = {writeTemp("bad_parent.srdf",
                             "<robot name=\"arm\"><virtual_joint name=\"v\" type=\"floating\" "
                             "parent_frame=\"link_2\" child_link=\"base_link\"/></robot>")};
    EXPECT_EQ(loadError(kArm, o).key(), "virtual_joint 'v' parent_frame");
    o.srdfFiles = {writeTemp("no_attr.srdf",
                             "<robot name=\"arm\"><virtual_joint name=\"v\" type=\"floating\" "
                             "child_link=\"base_link\"/></robot>")};
    EXPECT_EQ(loadError(kArm, o).key(), "virtual_joint 'v' parent_frame");
}

TEST(RobotOptions, SrdfGroupsAreReadAsMoveItReadsThem)
{
    RobotModelOptions o;
    o.srdfFiles.push_back(writeTemp("groups.srdf", kMobileSrdf));
    const auto m = RobotModel::load(resource(kArm), ResourceResolver(), o);
    auto names = [&](const std::vector<int> &joints)
    {
        std::vector<std::string> r;
        for (int j : joints)
            r.push_back(m->joints()[j].name);
        return r;
    };
    // A chain: the joints from its base link down to its tip (the fixed tool joint included).
    EXPECT_EQ(names(m->srdfGroupJoints("arm")), (std::vector<std::string>{"joint_1", "joint_2", "joint_3", "joint_4",
                                                                          "joint_5", "joint_6", "tool_joint"}));
    // Joints by name, and a link by its parent joint.
    EXPECT_EQ(names(m->srdfGroupJoints("wrist")), (std::vector<std::string>{"joint_4", "joint_5", "joint_6"}));
    // A multi-DOF (virtual) joint brings all its parts; a group of groups, the union.
    EXPECT_EQ(names(m->srdfGroupJoints("platform")), (std::vector<std::string>{"base/x", "base/y", "base/theta"}));
    EXPECT_EQ(m->srdfGroupJoints("mobile_arm").size(), 10u);
    EXPECT_THROW(m->srdfGroupJoints("legs"), Exception);

    // The planning group of the mobile arm: x, y, theta, then the arm, from the world to the tool.
    const PlanningGroup::Chain c = PlanningGroup::srdfGroupChain(*m, "mobile_arm");
    EXPECT_EQ(c.baseLink, "world");
    EXPECT_EQ(c.tipLink, "tool");
    EXPECT_TRUE(c.extraJoints.empty());
    const PlanningGroup g(m, c.baseLink, c.tipLink, c.extraJoints);
    EXPECT_EQ(g.variableNames(), (std::vector<std::string>{"base/x", "base/y", "base/theta", "joint_1", "joint_2",
                                                           "joint_3", "joint_4", "joint_5", "joint_6"}));
    // The arm alone: its chain stops at the first joint outside the group.
    EXPECT_EQ(PlanningGroup::srdfGroupChain(*m, "arm").baseLink, "base_link");
    // A group without a chain needs its tip; its other variables are extra joints.
    EXPECT_THROW(PlanningGroup::srdfGroupChain(*m, "platform"), Exception);
    const PlanningGroup::Chain w = PlanningGroup::srdfGroupChain(*m, "wrist", "link_6");
    EXPECT_EQ(w.baseLink, "link_3");
    EXPECT_TRUE(w.extraJoints.empty());
    const PlanningGroup::Chain p = PlanningGroup::srdfGroupChain(*m, "platform", "tool");
    EXPECT_EQ(p.baseLink, "link_6");
    EXPECT_EQ(p.extraJoints, (std::vector<std::string>{"base/x", "base/y", "base/theta"}));
}

TEST(RobotOptions, BadSrdfGroupsNameFileElementAndLine)
{
    RobotModelOptions o;
    auto error = [&](const std::string &name, const std::string &groups)
    {
        o.srdfFiles = {writeTemp(name, "<robot name=\"arm\">\n" + groups + "\n</robot>\n")};
        return loadError(kArm, o);
    };
    InputError e = error("g1.srdf", "<group name=\"arm\"><chain base_link=\"base_link\" tip_link=\"hand\"/></group>");
    EXPECT_EQ(e.file(), o.srdfFiles[0]);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "group 'arm' <chain> tip_link");
    EXPECT_EQ(e.message().rfind("unknown link 'hand' (robot 'arm_6dof_primitives' has: ", 0), 0u) << e.what();
    e = error("g2.srdf", "<group name=\"arm\"><chain base_link=\"link_3\" tip_link=\"link_1\"/></group>");
    EXPECT_EQ(e.message(), "base link 'link_3' is not an ancestor of tip link 'link_1'");
    e = error("g3.srdf", "<group name=\"a\"><group name=\"b\"/></group><group name=\"b\"><group name=\"a\"/></group>");
    EXPECT_EQ(e.key(), "group 'a' <group>");
    EXPECT_EQ(e.message(), "groups include each other in a cycle: a, b, a");
    e = error("g4.srdf", "<group name=\"a\"><group name=\"ghost\"/></group>");
    EXPECT_EQ(e.message(), "unknown group 'ghost' (groups: a)");
    e = error("g5.srdf", "<group name=\"a\"><joint name=\"knee\"/></group>");
    EXPECT_EQ(e.key(), "group 'a' <joint>");
    e = error("g6.srdf", "<group name=\"a\"><joint name=\"joint_1\"/></group>\n<group name=\"a\"/>");
    EXPECT_EQ(e.message(), "duplicate group name (first at line 2)");
    EXPECT_EQ(e.line(), 3);
    e = error("g7.srdf", "<group name=\"a\"><end_effector name=\"x\"/></group>");
    EXPECT_EQ(e.key(), "group 'a' <end_effector>");
}
