// SPDX-License-Identifier: BSD-3-Clause
// PlanningGroup: chains, extra joints, fixed values, gripper links, full/group conversions and the messages of
// checkConfiguration and of bad group definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
using ompl_manip_test::resource;
using ompl_manip_test::sharedData;

namespace
{
    RobotModel::ConstPtr pr2()
    {
        return RobotModel::loadUrdfFile(resource("urdf/pr2_like.urdf"));
    }

    /** \brief what() of the Exception thrown by f, or "" when none. */
    template <typename F>
    std::string messageOf(F &&f)
    {
        try
        {
            f();
        }
        catch (const Exception &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(PlanningGroup, OneArmOfATwoArmRobotOtherArmFixed)
{
    auto m = pr2();
    Eigen::VectorXd fixed = Eigen::VectorXd::Zero(8);
    fixed << 0.2, 0.1, -0.5, 3.0, 0.02, -1.0, -1.5, 0.7;
    PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {}, fixed);
    ASSERT_EQ(g.dimension(), 3u);
    EXPECT_EQ(g.variableNames(),
              (std::vector<std::string>{"l_shoulder_pan_joint", "l_elbow_joint", "l_wrist_roll_joint"}));
    EXPECT_EQ(g.variables(), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(g.lowerBounds()[0], -0.7);
    EXPECT_EQ(g.upperBounds()[0], 2.2);
    EXPECT_TRUE(g.bounded(0));
    EXPECT_TRUE(g.bounded(1));
    EXPECT_FALSE(g.bounded(2));
    EXPECT_EQ(g.baseLink(), m->linkIndex("torso_link"));
    EXPECT_EQ(g.tipLink(), m->linkIndex("l_gripper_palm_link"));

    Eigen::VectorXd full;
    g.toFull(Eigen::Vector3d(1.0, -1.0, 0.5), full);
    Eigen::VectorXd expected = fixed;
    expected[1] = 1.0;
    expected[2] = -1.0;
    expected[3] = 0.5;
    EXPECT_EQ(full, expected);
    EXPECT_EQ(g.fromFull(full), Eigen::Vector3d(1.0, -1.0, 0.5));
    EXPECT_EQ(g.fixedConfiguration(), fixed);
    EXPECT_THROW(g.toFull(Eigen::Vector2d(1, 2), full), Exception);
    EXPECT_THROW(g.fromFull(Eigen::Vector3d(1, 2, 3)), Exception);

    // Default gripper links: the tip and everything below it.
    std::vector<int> gl = g.gripperLinks();
    std::sort(gl.begin(), gl.end());
    EXPECT_EQ(gl, (std::vector<int>{m->linkIndex("l_gripper_palm_link"), m->linkIndex("l_gripper_l_finger_link"),
                                    m->linkIndex("l_gripper_r_finger_link")}));
    EXPECT_TRUE(g.isGripperLink(m->linkIndex("l_gripper_r_finger_link")));
    EXPECT_FALSE(g.isGripperLink(m->linkIndex("l_forearm_link")));
    EXPECT_FALSE(g.isGripperLink(m->linkIndex("r_gripper_palm_link")));
    EXPECT_FALSE(g.isGripperLink(-1));
    EXPECT_FALSE(g.isGripperLink(100));
}

TEST(PlanningGroup, ExtraJointsComeFirstAndDefaultsFillTheRest)
{
    auto m = pr2();
    const Pose root(Eigen::Translation3d(1, 2, 0));
    const Pose offset(Eigen::Translation3d(0.1, 0, 0));
    PlanningGroup g(m, "torso_link", "r_gripper_palm_link", {"torso_lift_joint"}, {}, root, offset,
                    {"r_gripper_palm_link", "r_forearm_link"});
    EXPECT_EQ(g.variableNames(), (std::vector<std::string>{"torso_lift_joint", "r_shoulder_pan_joint", "r_elbow_joint",
                                                           "r_wrist_roll_joint"}));
    EXPECT_EQ(g.fixedConfiguration(), m->defaultConfiguration());
    EXPECT_TRUE(g.rootPose().isApprox(root));
    EXPECT_TRUE(g.tipOffset().isApprox(offset));
    EXPECT_EQ(g.gripperLinks(),
              (std::vector<int>{m->linkIndex("r_gripper_palm_link"), m->linkIndex("r_forearm_link")}));
    EXPECT_TRUE(g.isGripperLink(m->linkIndex("r_forearm_link")));

    // Whole-body chain from the root covers the prismatic torso too
    PlanningGroup body(m, "base_link", "l_gripper_l_finger_link");
    EXPECT_EQ(body.variableNames(),
              (std::vector<std::string>{"torso_lift_joint", "l_shoulder_pan_joint", "l_elbow_joint",
                                        "l_wrist_roll_joint", "l_gripper_l_finger_joint"}));
}

TEST(PlanningGroup, PlanarBaseAsExtraJoint)
{
    auto m = RobotModel::loadUrdfFile(resource("urdf/mobile_planar.urdf"));
    PlanningGroup g(m, "base", "arm", {"base_joint"});
    EXPECT_EQ(g.variableNames(),
              (std::vector<std::string>{"base_joint/x", "base_joint/y", "base_joint/theta", "arm_joint"}));
    EXPECT_FALSE(g.bounded(0));
    EXPECT_FALSE(g.bounded(2));
    EXPECT_TRUE(g.bounded(3));
    // same variables through the chain from the world
    PlanningGroup h(m, "world", "arm");
    EXPECT_EQ(h.variables(), g.variables());
    // an elementary part can be named alone
    PlanningGroup k(m, "base", "arm", {"base_joint/theta"});
    EXPECT_EQ(k.variableNames(), (std::vector<std::string>{"base_joint/theta", "arm_joint"}));
    // the same variable twice is a mistake
    EXPECT_EQ(messageOf([&] { PlanningGroup bad(m, "world", "arm", {"base_joint"}); }),
              "robot 'mobile_planar': joint 'base_joint/x' appears twice in the planning group (chain from 'world' to "
              "'arm')");
}

TEST(PlanningGroup, CheckConfigurationMessages)
{
    auto m = pr2();
    PlanningGroup g(m, "torso_link", "l_gripper_palm_link");
    EXPECT_NO_THROW(g.checkConfiguration(Eigen::Vector3d(0, -1, 100.0), "start.robot"));  // wrist is continuous
    EXPECT_NO_THROW(g.checkConfiguration(Eigen::Vector3d(2.2 + 1e-10, -2.1, 0), "start.robot"));
    EXPECT_EQ(messageOf([&] { g.checkConfiguration(Eigen::Vector2d(0, 0), "start.robot"); }),
              "start.robot has 2 values, group of robot 'pr2_like' has 3 (l_shoulder_pan_joint, l_elbow_joint, "
              "l_wrist_roll_joint)");
    EXPECT_EQ(messageOf([&] { g.checkConfiguration(Eigen::Vector3d(0, 0.5, 0), "goal.robot"); }),
              "goal.robot[1] (l_elbow_joint) = 0.5 is outside [-2.1, 0]");
    EXPECT_EQ(messageOf([&] { g.checkConfiguration(Eigen::Vector3d(2.3, 0, 0), "goal.robot", 0.2); }), "");
    EXPECT_EQ(
        messageOf(
            [&]
            { g.checkConfiguration(Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0), "start.robot"); }),
        "start.robot[1] (l_elbow_joint) is NaN");
    EXPECT_EQ(
        messageOf(
            [&]
            { g.checkConfiguration(Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity()), "start.robot"); }),
        "start.robot[2] (l_wrist_roll_joint) = inf is not finite");
}

TEST(PlanningGroup, Ur5MessagesAsDocumented)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    ResourceResolver resolver;
    resolver.addPackage("example-robot-data", sharedData() + "/robots/ur5");
    auto m =
        RobotModel::loadUrdfFile(sharedData() + "/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf", resolver);
    PlanningGroup g(m, "base_link", "tool0");
    ASSERT_EQ(g.dimension(), 6u);
    EXPECT_EQ(g.gripperLinks(), std::vector<int>{m->linkIndex("tool0")});
    Eigen::VectorXd q5 = Eigen::VectorXd::Zero(5);
    EXPECT_EQ(messageOf([&] { g.checkConfiguration(q5, "start.robot"); }),
              "start.robot has 5 values, group of robot 'ur5' has 6 (shoulder_pan_joint, shoulder_lift_joint, "
              "elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint)");
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    q[2] = 4.1;
    EXPECT_EQ(messageOf([&] { g.checkConfiguration(q, "start.robot"); }),
              "start.robot[2] (elbow_joint) = 4.1 is outside [-3.14159, 3.14159]");
}

TEST(PlanningGroup, BadDefinitionsAreRejectedWithNames)
{
    auto m = pr2();
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "torso_link", "l_hand"); }).substr(0, 58),
              "robot 'pr2_like' has no link 'l_hand' (links: base_link, t");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "l_shoulder_link", "r_forearm_link"); }),
              "robot 'pr2_like': base link 'l_shoulder_link' is not an ancestor of tip link 'r_forearm_link'");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "l_forearm_link", "torso_link"); }),
              "robot 'pr2_like': base link 'l_forearm_link' is not an ancestor of tip link 'torso_link'");
    EXPECT_EQ(
        messageOf([&] { PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {"l_wrist_pitch"}); }).substr(0, 60),
        "robot 'pr2_like' has no joint 'l_wrist_pitch' (joints: torso");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {"l_mount_joint"}); }),
              "robot 'pr2_like': extra joint 'l_mount_joint' has no variable (it is fixed or a mimic joint)");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "l_mount", "l_mount"); }),
              "robot 'pr2_like': planning group from 'l_mount' to 'l_mount' has no variable");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {}, Eigen::VectorXd::Zero(3)); }),
              "fixed configuration has 3 values, robot 'pr2_like' has 8 (torso_lift_joint, l_shoulder_pan_joint, "
              "l_elbow_joint, l_wrist_roll_joint, l_gripper_l_finger_joint, r_shoulder_pan_joint, r_elbow_joint, "
              "r_wrist_roll_joint)");
    Eigen::VectorXd fixed = Eigen::VectorXd::Zero(8);
    fixed[5] = 1.0;  // r_shoulder_pan_joint upper is 0.7
    EXPECT_EQ(messageOf([&] { PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {}, fixed); }),
              "fixed configuration[5] (r_shoulder_pan_joint) = 1 is outside [-2.2, 0.7]");
    fixed[5] = 0.0;
    fixed[1] = 5.0;  // a group variable: its fixed value does not matter
    EXPECT_NO_THROW(PlanningGroup(m, "torso_link", "l_gripper_palm_link", {}, fixed));
    EXPECT_EQ(messageOf(
                  [&] {
                      PlanningGroup g(m, "torso_link", "l_gripper_palm_link", {}, {}, Pose::Identity(),
                                      Pose::Identity(), {"nope"});
                  })
                  .substr(0, 37),
              "robot 'pr2_like' has no link 'nope' (");
    EXPECT_EQ(messageOf([&] { PlanningGroup g(nullptr, "a", "b"); }), "PlanningGroup: no robot model");
}
