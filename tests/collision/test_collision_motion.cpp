// SPDX-License-Identifier: BSD-3-Clause
// motionValid: discretisation, thin obstacles, attached objects following the gripper.
#include <gtest/gtest.h>

#include <set>

#include "collision/collision_test_models.h"

using namespace ompl_manip;
using namespace ompl_manip_collision_test;

namespace
{
    Eigen::Vector4d at(double x, double y = 0, double z = 0)
    {
        return Eigen::Vector4d(x, y, z, 0);
    }
}  // namespace

TEST(CollisionMotion, ThinWallBetweenFreeStates)
{
    // A 2 mm wall at x = 0.5 and a sphere of radius 1 cm moving along x.
    CollisionWorld world(moverGroup(Shape::sphere(0.01)), nullptr,
                         sceneOf({{"wall", geometry(Shape::box({0.002, 1, 1}), translation(0.5, 0, 0))}}));
    CollisionData data(world);
    EXPECT_FALSE(world.inCollision(data, at(0), ObjectState::absent()));
    EXPECT_FALSE(world.inCollision(data, at(0.9), ObjectState::absent()));
    CollisionReport r;
    EXPECT_FALSE(world.motionValid(data, at(0), at(0.9), ObjectState::absent(), 0.001, &r));
    EXPECT_TRUE(r.collision);
    EXPECT_EQ(r.bodyB, "wall");
    EXPECT_FALSE(world.motionValid(data, at(0.9), at(0), ObjectState::absent(), 0.005));
    // At a resolution of 0.3 only x = 0, 0.3, 0.6, 0.9 are checked: the wall is missed (discrete check).
    EXPECT_TRUE(world.motionValid(data, at(0), at(0.9), ObjectState::absent(), 0.3, &r));
    EXPECT_FALSE(r.collision);
    // A motion that stays on one side is valid; one that starts in collision is not.
    EXPECT_TRUE(world.motionValid(data, at(0), at(0.45, 0.3, -0.2), ObjectState::absent(), 0.001));
    EXPECT_FALSE(world.motionValid(data, at(0.5), at(0.2), ObjectState::absent(), 0.001));
    EXPECT_FALSE(world.motionValid(data, at(0.2), at(0.5), ObjectState::absent(), 0.001));
    // Zero-length motion: the single state.
    EXPECT_TRUE(world.motionValid(data, at(0.2), at(0.2), ObjectState::absent(), 0.001));
}

TEST(CollisionMotion, EveryIntermediateStateIsChecked)
{
    // From x = 0 to 1 at resolution 0.01: states x = i / 100. A 1 mm wall centred on x = k / 100 with a 1 mm
    // sphere touches state k only; each k must be found.
    for (int k = 1; k < 100; ++k)
    {
        const double x = k / 100.0;
        CollisionWorld world(moverGroup(Shape::sphere(0.001)), nullptr,
                             sceneOf({{"wall", geometry(Shape::box({0.001, 1, 1}), translation(x, 0, 0))}}));
        CollisionData data(world);
        ASSERT_TRUE(world.inCollision(data, at(x), ObjectState::absent()));
        ASSERT_FALSE(world.inCollision(data, at(x - 0.01), ObjectState::absent()));
        ASSERT_FALSE(world.inCollision(data, at(x + 0.01), ObjectState::absent()));
        EXPECT_FALSE(world.motionValid(data, at(0), at(1), ObjectState::absent(), 0.01)) << "k = " << k;
        // 1 / 0.0101 rounds up to 100 steps as well.
        EXPECT_FALSE(world.motionValid(data, at(0), at(1), ObjectState::absent(), 0.0101)) << "k = " << k;
    }
}

TEST(CollisionMotion, AttachedObjectFollowsTheGripper)
{
    // The wall spans z in [0.2, 0.4] only: the mover (at z = 0) passes under it, an object held 0.3 above does not.
    auto object = std::make_shared<RigidBody>();
    object->name = "plate";
    object->geometries.push_back(geometry(Shape::box({0.05, 0.05, 0.05})));
    CollisionWorld world(moverGroup(Shape::sphere(0.01)), object,
                         sceneOf({{"wall", geometry(Shape::box({0.002, 1, 0.2}), translation(0.5, 0, 0.3))}}));
    CollisionData data(world);
    const ObjectState held = ObjectState::attached(translation(0, 0, 0.3));
    EXPECT_TRUE(world.motionValid(data, at(0), at(1), ObjectState::absent(), 0.005));
    CollisionReport r;
    EXPECT_FALSE(world.motionValid(data, at(0), at(1), held, 0.005, &r));
    EXPECT_EQ((std::set<std::string>{r.bodyA, r.bodyB}), (std::set<std::string>{"plate", "wall"}));
    // Object pose follows the configuration.
    const Pose p = world.objectPose(data, Eigen::Vector4d(0.2, 0.1, 0, M_PI / 2), held);
    EXPECT_TRUE(p.translation().isApprox(Eigen::Vector3d(0.2, 0.1, 0.3)));
    EXPECT_TRUE(p.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
    // An object left at rest above the path (clear of the wall) does not block the mover at z = 0.
    EXPECT_TRUE(world.motionValid(data, at(0), at(1), ObjectState::atRest(translation(0.8, 0, 0.3)), 0.005));
    // ... but one resting on the path does.
    EXPECT_FALSE(world.motionValid(data, at(0), at(1), ObjectState::atRest(translation(0.8, 0, 0)), 0.005, &r));
    EXPECT_EQ((std::set<std::string>{r.bodyA, r.bodyB}), (std::set<std::string>{"plate", "mover"}));
}

TEST(CollisionMotion, ArmSweepsThroughAThinPlate)
{
    // Arm stretched horizontally along x at z = 0.3 (j2 = pi/2), swept by j1 from -0.5 to 0.5 rad through a 2 mm
    // plate in the plane y = 0 (x in [0.3, 0.6], z in [0.2, 0.4]).
    auto group = sixDofArm();
    CollisionWorld world(group, nullptr,
                         sceneOf({{"plate", geometry(Shape::box({0.3, 0.002, 0.2}), translation(0.45, 0, 0.3))}}));
    CollisionData data(world);
    Eigen::VectorXd a(6), b(6);
    a << -0.5, M_PI / 2, 0, 0, 0, 0;
    b << 0.5, M_PI / 2, 0, 0, 0, 0;
    ASSERT_FALSE(world.inCollision(data, a, ObjectState::absent()));
    ASSERT_FALSE(world.inCollision(data, b, ObjectState::absent()));
    CollisionReport r;
    EXPECT_FALSE(world.motionValid(data, a, b, ObjectState::absent(), 0.01, &r));
    EXPECT_EQ(r.bodyB, "plate");
    // Swept above the plate (j2 = 0.6 lifts the arm over it): valid.
    a[1] = b[1] = 0.6;
    ASSERT_FALSE(world.inCollision(data, a, ObjectState::absent()));
    EXPECT_TRUE(world.motionValid(data, a, b, ObjectState::absent(), 0.01));
}
