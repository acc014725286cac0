// SPDX-License-Identifier: BSD-3-Clause
// The UR5 (collision meshes) in the HPP UR benchmark scene: convex hulls against triangle BVHs.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/model/BodyLoader.h"
#include "ompl_manip/model/RobotModel.h"
#include "test_util.h"

using namespace ompl_manip;

namespace
{
    struct Ur5Scene
    {
        Ur5Scene()
        {
            const std::string robots = ompl_manip_test::sharedData() + "/robots";
            ResourceResolver resolver;
            resolver.addPackage("example-robot-data", robots + "/ur5");
            const std::string ur = robots + "/ur5/robots/ur_description";
            auto model =
                RobotModel::loadUrdfFile(ur + "/urdf/ur5_gripper.urdf", resolver, ur + "/srdf/ur5_gripper.srdf");
            group = std::make_shared<PlanningGroup>(model, "base_link", "tool0");
            auto s = std::make_shared<Scene>();
            for (const char *name : {"ground", "table", "wall", "obstacles", "obstacle_sphere"})
            {
                SceneBody b;
                b.body = loadRigidBodyUrdf(robots + "/hpp_ur_benchmark_scene/urdf/ur_benchmark/" + name + ".urdf");
                s->bodies.push_back(b);
            }
            scene = s;
        }
        PlanningGroup::ConstPtr group;
        ScenePtr scene;
    };
}  // namespace

TEST(CollisionUr5, ConvexHullsAreConservativeAgainstMeshes)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    Ur5Scene ur5;
    CollisionOptions hullOptions, bvhOptions;
    hullOptions.robotMeshesAsConvexHulls = true;
    bvhOptions.robotMeshesAsConvexHulls = false;
    CollisionWorld hulls(ur5.group, nullptr, ur5.scene, hullOptions);
    CollisionWorld meshes(ur5.group, nullptr, ur5.scene, bvhOptions);
    CollisionData hullData(hulls), meshData(meshes);
    EXPECT_EQ(hulls.numPairs(ObjectState::Mode::Absent), meshes.numPairs(ObjectState::Mode::Absent));

    ompl::RNG rng(5);
    Eigen::VectorXd q(6);
    int hullOnly = 0, both = 0, neither = 0;
    for (int i = 0; i < 150; ++i)
    {
        for (int k = 0; k < 6; ++k)
            q[k] = rng.uniformReal(-M_PI, M_PI);
        const bool h = hulls.inCollision(hullData, q, ObjectState::absent());
        const bool m = meshes.inCollision(meshData, q, ObjectState::absent());
        // A mesh lies inside its hull: whatever the meshes hit, the hulls hit.
        if (m)
        {
            EXPECT_TRUE(h) << "state " << i;
        }
        both += (h && m) ? 1 : 0;
        hullOnly += (h && !m) ? 1 : 0;
        if (!h && !m)
        {
            ++neither;
            if (i % 3 == 0)
            {
                const double ch = hulls.clearance(hullData, q, ObjectState::absent());
                const double cm = meshes.clearance(meshData, q, ObjectState::absent());
                EXPECT_GT(ch, 0.0);
                EXPECT_LE(ch, cm + 1e-6) << "state " << i;
            }
        }
    }
    EXPECT_GT(both, 0);
    EXPECT_GT(neither, 0);
    RecordProperty("hull_only", hullOnly);
}

TEST(CollisionUr5, HomePoseIsFreeAndFoldedArmSelfCollides)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    Ur5Scene ur5;
    CollisionWorld world(ur5.group, nullptr, ur5.scene);
    CollisionData data(world);
    Eigen::VectorXd q(6);
    // Upright, wrist bent: clear of the wall (x = 0.27), the cylinders and the spheres.
    q << 0, -M_PI / 2, 0, -M_PI / 2, 0, 0;
    CollisionReport r;
    EXPECT_FALSE(world.inCollision(data, q, ObjectState::absent(), &r)) << r.geometryA << " / " << r.geometryB;
    EXPECT_GT(world.clearance(data, q, ObjectState::absent()), 0.0);
    // Elbow folded fully back: the forearm's wrist end swings into the shoulder/base region.
    q << 0, -M_PI / 2, 3.1, 0, 0, 0;
    EXPECT_TRUE(world.inCollision(data, q, ObjectState::absent(), &r));
    EXPECT_TRUE(r.collision);
}
