// SPDX-License-Identifier: BSD-3-Clause
// RobotModel loading: the shared UR5 and KUKA iiwa, joint expansion (planar, floating, mimic, prismatic,
// continuous), a PR2-like two-arm robot, adjacency and SRDF pairs, and the parts constructor's checks.
#include <gtest/gtest.h>

#include <cmath>

#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
using ompl_manip_test::resource;
using ompl_manip_test::sharedData;

namespace
{
    int countEnabledPairs(const RobotModel &m)
    {
        int n = 0;
        for (std::size_t a = 0; a < m.links().size(); ++a)
            for (std::size_t b = a + 1; b < m.links().size(); ++b)
                n += m.selfCollisionEnabled(static_cast<int>(a), static_cast<int>(b)) ? 1 : 0;
        return n;
    }

    /** \brief Independent re-check of the documented joint order and tree consistency. */
    void expectConsistentTree(const RobotModel &m)
    {
        ASSERT_FALSE(m.links().empty());
        EXPECT_EQ(m.links()[0].parentJoint, -1);
        for (std::size_t j = 0; j < m.joints().size(); ++j)
        {
            const Joint &joint = m.joints()[j];
            EXPECT_LT(m.links()[joint.parentLink].parentJoint, static_cast<int>(j)) << joint.name;
            EXPECT_EQ(m.links()[joint.childLink].parentJoint, static_cast<int>(j)) << joint.name;
            if (joint.type != Joint::Type::Fixed)
            {
                EXPECT_NEAR(joint.axis.norm(), 1.0, 1e-12) << joint.name;
            }
        }
        for (std::size_t v = 0; v < m.variables().size(); ++v)
            EXPECT_EQ(m.joints()[m.variables()[v].joint].variable, static_cast<int>(v));
    }

    std::string ur5Dir()
    {
        return sharedData() + "/robots/ur5";
    }
}  // namespace

TEST(RobotModel, LoadsUr5WithSrdf)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    ResourceResolver resolver;
    resolver.addPackage("example-robot-data", ur5Dir());
    const std::string dir = ur5Dir() + "/robots/ur_description";
    auto m = RobotModel::loadUrdfFile(dir + "/urdf/ur5_gripper.urdf", resolver, dir + "/srdf/ur5_gripper.srdf");
    EXPECT_EQ(m->name(), "ur5");
    EXPECT_EQ(m->links().size(), 11u);
    EXPECT_EQ(m->joints().size(), 10u);
    ASSERT_EQ(m->numVariables(), 6u);
    EXPECT_EQ(m->links()[0].name, "world");
    const std::vector<std::string> names{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                         "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    for (std::size_t i = 0; i < 6; ++i)
    {
        EXPECT_EQ(m->variables()[i].name, names[i]);
        EXPECT_TRUE(m->variables()[i].bounded);
        EXPECT_DOUBLE_EQ(m->variables()[i].lower, -3.14159265);
        EXPECT_DOUBLE_EQ(m->variables()[i].upper, 3.14159265);
        EXPECT_EQ(m->joints()[m->variables()[i].joint].type, Joint::Type::Revolute);
    }
    expectConsistentTree(*m);

    // Seven STL collision meshes, loaded with triangles, indices valid.
    int meshes = 0;
    for (const auto &link : m->links())
        for (const auto &g : link.collisions)
            if (g.shape.type == Shape::Type::Mesh)
            {
                ++meshes;
                ASSERT_TRUE(g.shape.mesh);
                EXPECT_GT(g.shape.mesh->triangles.size(), 100u) << link.name;
                for (const auto &t : g.shape.mesh->triangles)
                    for (int k = 0; k < 3; ++k)
                        ASSERT_LT(t[k], static_cast<int>(g.shape.mesh->vertices.size()));
                EXPECT_NE(g.shape.mesh->source.find("/collision/"), std::string::npos);
            }
    EXPECT_EQ(meshes, 7);
    EXPECT_EQ(m->links()[m->linkIndex("tool0")].collisions.size(), 3u);

    // 17 SRDF pairs; the 9 links with geometry give 36 pairs, all 8 adjacent pairs are among the SRDF ones.
    EXPECT_EQ(m->disabledPairs().size(), 17u);
    EXPECT_EQ(countEnabledPairs(*m), 36 - 17);
    EXPECT_FALSE(m->selfCollisionEnabled(m->linkIndex("ee_link"), m->linkIndex("tool0")));
    EXPECT_TRUE(m->selfCollisionEnabled(m->linkIndex("base_link"), m->linkIndex("forearm_link")));
    EXPECT_TRUE(m->selfCollisionEnabled(m->linkIndex("forearm_link"), m->linkIndex("tool0")));

    // Without the SRDF only the adjacent pairs are skipped.
    auto bare = RobotModel::loadUrdfFile(dir + "/urdf/ur5_gripper.urdf", resolver);
    EXPECT_TRUE(bare->disabledPairs().empty());
    EXPECT_EQ(countEnabledPairs(*bare), 36 - 8);
    EXPECT_FALSE(bare->selfCollisionEnabled(bare->linkIndex("wrist_3_link"), bare->linkIndex("tool0")));
    EXPECT_TRUE(bare->selfCollisionEnabled(bare->linkIndex("wrist_1_link"), bare->linkIndex("wrist_3_link")));
}

TEST(RobotModel, LoadsKukaIiwaWithRelativeMeshes)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    auto m = RobotModel::loadUrdfFile(sharedData() + "/robots/kuka_iiwa_pybullet/data/kuka_iiwa/model.urdf");
    EXPECT_EQ(m->name(), "lbr_iiwa");
    EXPECT_EQ(m->links().size(), 8u);
    EXPECT_EQ(m->joints().size(), 7u);
    ASSERT_EQ(m->numVariables(), 7u);
    EXPECT_DOUBLE_EQ(m->variables()[0].upper, 2.96705972839);
    EXPECT_DOUBLE_EQ(m->variables()[1].lower, -2.09439510239);
    EXPECT_DOUBLE_EQ(m->variables()[6].upper, 3.05432619099);
    expectConsistentTree(*m);
    for (std::size_t l = 0; l < 8; ++l)
    {
        const Link &link = m->links()[l];
        ASSERT_EQ(link.collisions.size(), 1u) << link.name;
        const auto &mesh = link.collisions[0].shape.mesh;
        ASSERT_TRUE(mesh);
        EXPECT_GT(mesh->triangles.size(), 500u);
        EXPECT_NE(mesh->source.find("meshes/link_" + std::to_string(l) + ".stl"), std::string::npos) << mesh->source;
    }
    EXPECT_EQ(countEnabledPairs(*m), 28 - 7);
}

TEST(RobotModel, PlanarJointExpandsIntoThreeElementaryJoints)
{
    auto m = RobotModel::loadUrdfFile(resource("urdf/mobile_planar.urdf"));
    ASSERT_EQ(m->numVariables(), 4u);
    expectConsistentTree(*m);
    const std::vector<std::string> names{"base_joint/x", "base_joint/y", "base_joint/theta", "arm_joint"};
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(m->variables()[i].name, names[i]);
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_FALSE(m->variables()[i].bounded);
        EXPECT_EQ(m->variables()[i].lower, -10.0);
        EXPECT_EQ(m->variables()[i].upper, 10.0);
    }
    EXPECT_FALSE(m->variables()[2].bounded);
    EXPECT_DOUBLE_EQ(m->variables()[2].lower, -M_PI);
    EXPECT_DOUBLE_EQ(m->variables()[2].upper, M_PI);
    EXPECT_TRUE(m->variables()[3].bounded);

    const std::vector<int> parts = m->jointsOfUrdfJoint("base_joint");
    ASSERT_EQ(parts.size(), 3u);
    const Joint &jx = m->joints()[parts[0]], &jy = m->joints()[parts[1]], &jt = m->joints()[parts[2]];
    EXPECT_EQ(m->findJoint("base_joint"), parts[0]);
    EXPECT_EQ(jx.type, Joint::Type::Prismatic);
    EXPECT_EQ(jy.type, Joint::Type::Prismatic);
    EXPECT_EQ(jt.type, Joint::Type::Continuous);
    EXPECT_TRUE(jx.axis.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(jy.axis.isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_TRUE(jt.axis.isApprox(Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(jx.origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
    EXPECT_TRUE(jy.origin.isApprox(Pose::Identity()));
    EXPECT_TRUE(jt.origin.isApprox(Pose::Identity()));
    EXPECT_EQ(jx.urdfName, "base_joint");
    EXPECT_EQ(m->links()[jx.childLink].name, "base_joint/x");
    EXPECT_TRUE(m->links()[jx.childLink].isVirtual);
    EXPECT_TRUE(m->links()[jy.childLink].isVirtual);
    EXPECT_EQ(m->links()[jt.childLink].name, "base");
    EXPECT_FALSE(m->links()[jt.childLink].isVirtual);
    // base and arm are adjacent; world and the virtual links have no geometry
    EXPECT_EQ(countEnabledPairs(*m), 0);
}

TEST(RobotModel, PlanarJointWithAnotherNormalUsesAnInPlaneBasis)
{
    const std::string xml = R"(<robot name="wall_crawler"><link name="w"/>
      <joint name="p" type="planar"><parent link="w"/><child link="b"/><axis xyz="2 0 0"/></joint>
      <link name="b"><collision><geometry><sphere radius="0.1"/></geometry></collision></link></robot>)";
    auto m = RobotModel::loadUrdfString(xml, "wall.urdf", "");
    const auto parts = m->jointsOfUrdfJoint("p");
    ASSERT_EQ(parts.size(), 3u);
    const Eigen::Vector3d u = m->joints()[parts[0]].axis, v = m->joints()[parts[1]].axis,
                          n = m->joints()[parts[2]].axis;
    EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(u.dot(n), 0.0, 1e-12);
    EXPECT_NEAR(v.dot(n), 0.0, 1e-12);
    EXPECT_NEAR(u.dot(v), 0.0, 1e-12);
    EXPECT_TRUE(u.cross(v).isApprox(n));
}

TEST(RobotModel, FloatingJointExpandsIntoSixElementaryJoints)
{
    auto m = RobotModel::loadUrdfFile(resource("urdf/floating_body.urdf"));
    ASSERT_EQ(m->numVariables(), 6u);
    expectConsistentTree(*m);
    const char *suffix[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
    const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                     Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
    for (int i = 0; i < 6; ++i)
    {
        const Variable &v = m->variables()[i];
        EXPECT_EQ(v.name, std::string("free/") + suffix[i]);
        EXPECT_FALSE(v.bounded);
        EXPECT_DOUBLE_EQ(v.upper, i < 3 ? 10.0 : M_PI);
        const Joint &j = m->joints()[v.joint];
        EXPECT_EQ(j.urdfName, "free");
        EXPECT_EQ(j.type, i < 3 ? Joint::Type::Prismatic : Joint::Type::Continuous);
        EXPECT_TRUE(j.axis.isApprox(axes[i])) << j.name;
        EXPECT_TRUE(j.origin.isApprox(i == 0 ? Pose(Eigen::Translation3d(1, 2, 3)) : Pose::Identity())) << j.name;
    }
    EXPECT_EQ(m->links().size(), 7u);  // world, 5 virtual, body
    EXPECT_EQ(m->links()[m->joints()[m->variables()[5].joint].childLink].name, "body");
}

TEST(RobotModel, Pr2LikeTwoArmsContinuousPrismaticAndMimic)
{
    auto m =
        RobotModel::loadUrdfFile(resource("urdf/pr2_like.urdf"), ResourceResolver(), resource("urdf/pr2_like.srdf"));
    EXPECT_EQ(m->links().size(), 12u);
    EXPECT_EQ(m->joints().size(), 11u);
    expectConsistentTree(*m);
    const std::vector<std::string> names{"torso_lift_joint",   "l_shoulder_pan_joint",     "l_elbow_joint",
                                         "l_wrist_roll_joint", "l_gripper_l_finger_joint", "r_shoulder_pan_joint",
                                         "r_elbow_joint",      "r_wrist_roll_joint"};
    ASSERT_EQ(m->numVariables(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(m->variables()[i].name, names[i]);

    const Joint &torso = m->joints()[m->jointIndex("torso_lift_joint")];
    EXPECT_EQ(torso.type, Joint::Type::Prismatic);
    EXPECT_TRUE(torso.axis.isApprox(Eigen::Vector3d::UnitZ()));
    EXPECT_EQ(m->variables()[0].lower, 0.0);
    EXPECT_EQ(m->variables()[0].upper, 0.3);
    EXPECT_TRUE(m->variables()[0].bounded);

    const Joint &wrist = m->joints()[m->jointIndex("l_wrist_roll_joint")];
    EXPECT_EQ(wrist.type, Joint::Type::Continuous);
    EXPECT_FALSE(m->variables()[wrist.variable].bounded);
    EXPECT_DOUBLE_EQ(m->variables()[wrist.variable].lower, -M_PI);

    const Joint &mimic = m->joints()[m->jointIndex("l_gripper_r_finger_joint")];
    EXPECT_EQ(mimic.variable, -1);
    EXPECT_EQ(mimic.mimicVariable, 4);
    EXPECT_EQ(mimic.mimicMultiplier, -1.0);
    EXPECT_EQ(mimic.mimicOffset, 0.0);
    EXPECT_EQ(mimic.type, Joint::Type::Prismatic);

    // Arms hang from geometry-less mounts: torso and shoulders are adjacent through them; the two shoulders are not.
    const int torsoL = m->linkIndex("torso_link");
    EXPECT_FALSE(m->selfCollisionEnabled(torsoL, m->linkIndex("l_shoulder_link")));
    EXPECT_FALSE(m->selfCollisionEnabled(torsoL, m->linkIndex("r_shoulder_link")));
    EXPECT_TRUE(m->selfCollisionEnabled(m->linkIndex("l_shoulder_link"), m->linkIndex("r_shoulder_link")));
    EXPECT_FALSE(m->selfCollisionEnabled(torsoL, m->linkIndex("l_mount")));  // no geometry
    // SRDF pairs (either order in the file)
    EXPECT_EQ(m->disabledPairs().size(), 2u);
    EXPECT_FALSE(m->selfCollisionEnabled(m->linkIndex("l_shoulder_link"), m->linkIndex("base_link")));
    EXPECT_FALSE(m->selfCollisionEnabled(m->linkIndex("base_link"), m->linkIndex("r_shoulder_link")));
    EXPECT_TRUE(m->selfCollisionEnabled(m->linkIndex("base_link"), m->linkIndex("l_forearm_link")));
    // fingers are siblings below the palm, both adjacent to the palm, not to each other
    EXPECT_FALSE(m->selfCollisionEnabled(m->linkIndex("l_gripper_palm_link"), m->linkIndex("l_gripper_l_finger_link")));
    EXPECT_TRUE(
        m->selfCollisionEnabled(m->linkIndex("l_gripper_l_finger_link"), m->linkIndex("l_gripper_r_finger_link")));

    EXPECT_TRUE(m->isDescendant(m->linkIndex("l_gripper_r_finger_link"), torsoL));
    EXPECT_TRUE(m->isDescendant(torsoL, torsoL));
    EXPECT_FALSE(m->isDescendant(m->linkIndex("l_forearm_link"), m->linkIndex("r_mount")));
    EXPECT_FALSE(m->isDescendant(torsoL, m->linkIndex("l_forearm_link")));

    // Collision geometry of the forearm: a box with its origin
    const Link &forearm = m->links()[m->linkIndex("l_forearm_link")];
    ASSERT_EQ(forearm.collisions.size(), 1u);
    EXPECT_EQ(forearm.collisions[0].shape.type, Shape::Type::Box);
    EXPECT_TRUE(forearm.collisions[0].shape.size.isApprox(Eigen::Vector3d(0.3, 0.08, 0.08)));
    EXPECT_TRUE(forearm.collisions[0].origin.translation().isApprox(Eigen::Vector3d(0.15, 0, 0)));
    EXPECT_EQ(forearm.collisions[0].label, "link 'l_forearm_link' collision 0");
    const Link &shoulder = m->links()[m->linkIndex("l_shoulder_link")];
    EXPECT_EQ(shoulder.collisions[0].shape.type, Shape::Type::Cylinder);
    EXPECT_DOUBLE_EQ(shoulder.collisions[0].shape.radius, 0.08);
    EXPECT_DOUBLE_EQ(shoulder.collisions[0].shape.length, 0.2);
}

TEST(RobotModel, ChainedMimicJointsCompose)
{
    const std::string xml = R"(<robot name="m"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
      <joint name="j3" type="revolute"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/>
        <limit lower="-9" upper="9" effort="1" velocity="1"/><mimic joint="j2" multiplier="2" offset="0.1"/></joint>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
        <limit lower="-9" upper="9" effort="1" velocity="1"/><mimic joint="j1" multiplier="3" offset="0.5"/></joint>
      </robot>)";
    auto m = RobotModel::loadUrdfString(xml, "mimic.urdf", "");
    ASSERT_EQ(m->numVariables(), 1u);
    expectConsistentTree(*m);
    EXPECT_EQ(m->joints()[0].name, "j1");  // topological order, whatever the document order
    const Joint &j2 = m->joints()[m->jointIndex("j2")];
    const Joint &j3 = m->joints()[m->jointIndex("j3")];
    EXPECT_EQ(j2.mimicVariable, 0);
    EXPECT_DOUBLE_EQ(j2.mimicMultiplier, 3.0);
    EXPECT_DOUBLE_EQ(j2.mimicOffset, 0.5);
    // j3 = 2 * (3 q + 0.5) + 0.1 = 6 q + 1.1
    EXPECT_EQ(j3.mimicVariable, 0);
    EXPECT_DOUBLE_EQ(j3.mimicMultiplier, 6.0);
    EXPECT_DOUBLE_EQ(j3.mimicOffset, 1.1);
}

TEST(RobotModel, DefaultConfigurationIsZeroClampedIntoBounds)
{
    const std::string xml = R"(<robot name="d"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j1" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
        <limit lower="0.5" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
        <limit lower="-2" upper="-1" effort="1" velocity="1"/></joint></robot>)";
    auto m = RobotModel::loadUrdfString(xml, "d.urdf", "");
    const Eigen::VectorXd q = m->defaultConfiguration();
    ASSERT_EQ(q.size(), 2);
    EXPECT_EQ(q[0], 0.5);
    EXPECT_EQ(q[1], -1.0);
    // normalised axis
    EXPECT_TRUE(m->joints()[0].axis.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(RobotModel, NamedLookupsListWhatExists)
{
    auto m = RobotModel::loadUrdfFile(resource("urdf/mobile_planar.urdf"));
    EXPECT_EQ(m->findLink("nope"), -1);
    EXPECT_EQ(m->findJoint("nope"), -1);
    try
    {
        m->linkIndex("nope");
        FAIL() << "no exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(),
                     "robot 'mobile_planar' has no link 'nope' (links: world, base_joint/x, base_joint/y, base, arm)");
    }
    try
    {
        m->jointIndex("nope");
        FAIL() << "no exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(),
                     "robot 'mobile_planar' has no joint 'nope' (joints: base_joint/x, base_joint/y, "
                     "base_joint/theta, arm_joint)");
    }
    EXPECT_TRUE(m->jointsOfUrdfJoint("nope").empty());
}

TEST(RobotModel, PartsConstructorValidates)
{
    auto make = [](const Eigen::Vector3d &axis, double lower, double upper)
    {
        std::vector<Link> links(2);
        links[0].name = "a";
        links[0].childJoints = {0};
        links[1].name = "b";
        links[1].parentJoint = 0;
        links[1].collisions.push_back({Shape::sphere(0.1), Pose::Identity(), "s"});
        std::vector<Joint> joints(1);
        joints[0].name = joints[0].urdfName = "j";
        joints[0].type = Joint::Type::Revolute;
        joints[0].parentLink = 0;
        joints[0].childLink = 1;
        joints[0].axis = axis;
        joints[0].variable = 0;
        std::vector<Variable> vars{{"j", 0, lower, upper, true}};
        return RobotModel("parts", links, joints, vars);
    };
    EXPECT_NO_THROW(make(Eigen::Vector3d::UnitZ(), -1, 1));
    try
    {
        make(Eigen::Vector3d(0, 0, 2), -1, 1);
        FAIL() << "no exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(), "robot 'parts': joint 'j' has a non-unit axis");
    }
    try
    {
        make(Eigen::Vector3d::UnitZ(), 1, -1);
        FAIL() << "no exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(), "robot 'parts': variable 'j' has lower bound 1 > upper bound -1");
    }
    RobotModel ok = make(Eigen::Vector3d::UnitZ(), -1, 1);
    EXPECT_THROW(ok.disableCollision(0, 0), Exception);
    EXPECT_THROW(ok.selfCollisionEnabled(0, 5), Exception);
    ok.disableCollision(1, 0);
    EXPECT_EQ(ok.disabledPairs().count({0, 1}), 1u);
}
