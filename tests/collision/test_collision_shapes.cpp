// SPDX-License-Identifier: BSD-3-Clause
// Pairs of shapes: overlapping / separated, closed-form distances, meshes as convex hulls and as BVHs, STL loading.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "collision/collision_test_models.h"
#include "ompl_manip/collision/ConvexHull.h"
#include "ompl_manip/collision/FclTables.h"
#include "ompl_manip/model/MeshLoader.h"

using namespace ompl_manip;
using namespace ompl_manip_collision_test;

namespace
{
    /** \brief The mover carrying \e moving against one scene body \e fixed placed at \e fixedPose. */
    struct PairWorld
    {
        PairWorld(const Shape &moving, const Shape &fixed, const Pose &fixedPose = Pose::Identity(),
                  bool convexHulls = true)
        {
            CollisionOptions options;
            options.robotMeshesAsConvexHulls = convexHulls;
            world = std::make_shared<CollisionWorld>(
                moverGroup(moving), nullptr, sceneOf({{"fixed", geometry(fixed, fixedPose, "fixed")}}), options);
            data = std::make_unique<CollisionData>(*world);
        }
        bool collides(double x, double y, double z, double yaw = 0.0)
        {
            return world->inCollision(*data, Eigen::Vector4d(x, y, z, yaw), ObjectState::absent());
        }
        double clearance(double x, double y, double z, double yaw = 0.0)
        {
            return world->clearance(*data, Eigen::Vector4d(x, y, z, yaw), ObjectState::absent());
        }
        std::shared_ptr<CollisionWorld> world;
        std::unique_ptr<CollisionData> data;
    };
}  // namespace

TEST(CollisionShapes, SphereSphereClosedFormDistance)
{
    PairWorld w(Shape::sphere(0.1), Shape::sphere(0.2), translation(0.5, 0.2, -0.1));
    // Centre distance d along a skew direction; spheres touch at d = 0.3.
    const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, -2).normalized();
    for (double d : {0.05, 0.2, 0.29, 0.31, 0.4, 1.0, 2.5})
    {
        const Eigen::Vector3d c = Eigen::Vector3d(0.5, 0.2, -0.1) + d * dir;
        EXPECT_EQ(w.collides(c.x(), c.y(), c.z()), d < 0.3) << "d = " << d;
        if (d > 0.3)
        {
            EXPECT_NEAR(w.clearance(c.x(), c.y(), c.z()), d - 0.3, 1e-6) << "d = " << d;
        }
        else
        {
            EXPECT_LE(w.clearance(c.x(), c.y(), c.z()), 0.0) << "d = " << d;
        }
    }
}

TEST(CollisionShapes, BoxBoxAxisAligned)
{
    // Moving box 0.2 x 0.4 x 0.6 against a fixed unit cube at the origin.
    PairWorld w(Shape::box({0.2, 0.4, 0.6}), Shape::box({1, 1, 1}));
    // Face separation along x: contact at x = 0.6.
    EXPECT_TRUE(w.collides(0.59, 0, 0));
    EXPECT_FALSE(w.collides(0.61, 0, 0));
    EXPECT_NEAR(w.clearance(0.75, 0, 0), 0.15, 1e-6);
    EXPECT_NEAR(w.clearance(0, -1.0, 0), 0.3, 1e-6);
    EXPECT_NEAR(w.clearance(0, 0, 0.9), 0.1, 1e-6);
    // Edge-to-edge: gaps 0.1 in x and 0.2 in y.
    EXPECT_FALSE(w.collides(0.7, 0.9, 0));
    EXPECT_NEAR(w.clearance(0.7, 0.9, 0), std::hypot(0.1, 0.2), 1e-6);
    // Corner-to-corner: gaps 0.1, 0.2, 0.2.
    EXPECT_NEAR(w.clearance(0.7, 0.9, 1.0), 0.3, 1e-6);
    // Rotated by 90 degrees the x half-extent becomes 0.2: x = 0.65 now overlaps.
    EXPECT_FALSE(w.collides(0.65, 0, 0));
    EXPECT_TRUE(w.collides(0.65, 0, 0, M_PI / 2));
    EXPECT_NEAR(w.clearance(0.8, 0, 0, M_PI / 2), 0.1, 1e-6);
}

TEST(CollisionShapes, SphereBox)
{
    PairWorld w(Shape::sphere(0.1), Shape::box({0.4, 0.4, 0.4}), translation(1, 0, 0));
    // Face region: box face at x = 0.8.
    EXPECT_TRUE(w.collides(0.71, 0, 0));
    EXPECT_FALSE(w.collides(0.69, 0, 0));
    EXPECT_NEAR(w.clearance(0.5, 0.05, -0.1), 0.2, 1e-6);
    // Corner region: nearest point is the corner (0.8, 0.2, 0.2).
    const Eigen::Vector3d c(0.6, 0.4, 0.4);
    EXPECT_NEAR(w.clearance(c.x(), c.y(), c.z()), (c - Eigen::Vector3d(0.8, 0.2, 0.2)).norm() - 0.1, 1e-6);
    // Inside the box.
    EXPECT_TRUE(w.collides(1, 0, 0));
}

TEST(CollisionShapes, CylinderBox)
{
    // Cylinder radius 0.1, length 0.5 along z, against a box whose face is at x = 0.3.
    PairWorld w(Shape::cylinder(0.1, 0.5), Shape::box({0.2, 1, 1}), translation(0.4, 0, 0));
    EXPECT_TRUE(w.collides(0.21, 0, 0));
    EXPECT_FALSE(w.collides(0.19, 0, 0));
    EXPECT_NEAR(w.clearance(0.1, 0, 0), 0.1, 1e-4);
    // Above the box (box top at z = 0.5, cylinder bottom at z - 0.25).
    EXPECT_FALSE(w.collides(0.4, 0, 0.76));
    EXPECT_TRUE(w.collides(0.4, 0, 0.74));
    EXPECT_NEAR(w.clearance(0.4, 0, 0.85), 0.1, 1e-4);
}

// The oriented-box rejection in front of FCL (every pair but spheres and box-box) never changes an answer: random
// poses of rotated shapes around a rotated fixed body, compared with fcl::collide on the same shapes and poses.
TEST(CollisionShapes, OrientedBoxRejectionAgreesWithFcl)
{
    const std::vector<std::pair<Shape, Shape>> cases = {{Shape::cylinder(0.05, 0.4), Shape::box({0.6, 0.04, 0.04})},
                                                        {Shape::box({0.07, 0.07, 0.4}), Shape::cylinder(0.03, 0.5)},
                                                        {Shape::cylinder(0.04, 0.3), Shape::cylinder(0.02, 0.6)},
                                                        {Shape::box({0.3, 0.05, 0.02}), Shape::box({0.5, 0.03, 0.03})},
                                                        {Shape::box({0.4, 0.02, 0.02}), Shape::cylinder(0.02, 0.6)}};
    ompl::RNG rng(23);
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
        Pose fixedPose = Pose::Identity();
        fixedPose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        fixedPose.translation() = Eigen::Vector3d(0.1, -0.05, 0.2);
        PairWorld w(cases[c].first, cases[c].second, fixedPose);
        auto fclShape = [](const Shape &shape) -> std::shared_ptr<fcl::CollisionGeometryd>
        {
            if (shape.type == Shape::Type::Box)
                return std::make_shared<fcl::Boxd>(shape.size);
            return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
        };
        const auto moving = fclShape(cases[c].first), fixed = fclShape(cases[c].second);
        int hits = 0;
        for (int k = 0; k < 3000; ++k)
        {
            const Eigen::Vector3d t =
                fixedPose.translation() + Eigen::Vector3d(rng.uniformReal(-0.25, 0.25), rng.uniformReal(-0.25, 0.25),
                                                          rng.uniformReal(-0.25, 0.25));
            const double yaw = rng.uniformReal(-M_PI, M_PI);
            Pose mover = translation(t.x(), t.y(), t.z());
            mover.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            fcl::CollisionObjectd a(moving, mover);
            fcl::CollisionObjectd b(fixed, fixedPose);
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(&a, &b, request, result);
            const bool expected = result.isCollision();
            hits += expected ? 1 : 0;
            ASSERT_EQ(w.collides(t.x(), t.y(), t.z(), yaw), expected) << "case " << c << " sample " << k;
        }
        EXPECT_GT(hits, 60) << "case " << c << ": too few colliding samples to test anything";
        EXPECT_LT(hits, 2900) << "case " << c;
    }
}

TEST(CollisionShapes, CylinderSphere)
{
    PairWorld w(Shape::cylinder(0.1, 0.5), Shape::sphere(0.05), translation(0, 0, 0));
    EXPECT_TRUE(w.collides(0.14, 0, 0));
    EXPECT_FALSE(w.collides(0.16, 0, 0));
    EXPECT_NEAR(w.clearance(0, 0.3, 0.1), 0.15, 1e-4);
}

class MeshBothWays : public ::testing::TestWithParam<bool>
{
};

TEST_P(MeshBothWays, MeshBox)
{
    const bool hulls = GetParam();
    // A 0.2 cube mesh on the robot against a box whose face is at x = 0.5.
    PairWorld w(Shape::fromMesh(boxMesh({0.2, 0.2, 0.2})), Shape::box({0.4, 0.4, 0.4}), translation(0.7, 0, 0), hulls);
    EXPECT_TRUE(w.collides(0.41, 0, 0));
    EXPECT_FALSE(w.collides(0.39, 0, 0));
    EXPECT_NEAR(w.clearance(0.2, 0, 0), 0.2, 1e-6);
    EXPECT_NEAR(w.clearance(0.3, 0.4, 0), std::hypot(0.1, 0.1), 1e-6);
}

TEST_P(MeshBothWays, MeshMesh)
{
    const bool hulls = GetParam();
    // Robot cube mesh (hull or BVH) against a scene cube mesh (always a BVH), scene cube 0.4 at x = 0.7.
    PairWorld w(Shape::fromMesh(boxMesh({0.2, 0.2, 0.2})), Shape::fromMesh(boxMesh({0.4, 0.4, 0.4})),
                translation(0.7, 0, 0), hulls);
    EXPECT_TRUE(w.collides(0.41, 0, 0));
    EXPECT_FALSE(w.collides(0.39, 0, 0));
    EXPECT_TRUE(w.collides(0.45, 0.25, 0.25));
    EXPECT_FALSE(w.collides(0.45, 0.31, 0.0));
    EXPECT_NEAR(w.clearance(0.2, 0, 0), 0.2, 1e-6);
    EXPECT_NEAR(w.clearance(0.3, 0, 0.5), std::hypot(0.1, 0.2), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(HullAndBvh, MeshBothWays, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool> &info) { return info.param ? "ConvexHull" : "Bvh"; });

TEST(CollisionShapes, ConvexHullFillsConcavityBvhDoesNot)
{
    // A small box inside the cup's opening touches no triangle of the cup, but lies inside its hull.
    const Shape cup = Shape::fromMesh(cupMesh());
    const Shape small = Shape::box({0.1, 0.1, 0.1});
    PairWorld hull(cup, small, translation(0.5, 0, 0.15), true);
    PairWorld bvh(cup, small, translation(0.5, 0, 0.15), false);
    EXPECT_TRUE(hull.collides(0.5, 0, 0));
    EXPECT_FALSE(bvh.collides(0.5, 0, 0));
    // Touching a wall collides both ways.
    EXPECT_TRUE(hull.collides(0.5 - 0.09, 0, 0));
    EXPECT_TRUE(bvh.collides(0.5 - 0.09, 0, 0));
    // Hull vertices: the 8 outer corners of the cup only.
    TriangleMesh h;
    ASSERT_TRUE(computeConvexHull(cupMesh()->vertices, h));
    EXPECT_EQ(h.vertices.size(), 8u);
    EXPECT_EQ(h.triangles.size(), 12u);
}

TEST(CollisionShapes, GripperMeshesStayExact)
{
    // An object at rest inside the cup: the cup as the gripper keeps its exact (BVH) shape, open towards the
    // object; as an ordinary link it becomes its hull and the object collides.
    auto object = std::make_shared<RigidBody>();
    object->name = "cube";
    object->geometries.push_back(geometry(Shape::box({0.1, 0.1, 0.1})));
    const ObjectState inside = ObjectState::atRest(translation(0.5, 0, 0.15));
    const Eigen::Vector4d q(0.5, 0, 0, 0);
    for (bool gripper : {true, false})
    {
        CollisionWorld world(moverGroup(Shape::fromMesh(cupMesh()), gripper), object, nullptr);
        CollisionData data(world);
        CollisionReport r;
        EXPECT_EQ(world.inCollision(data, q, inside, &r), !gripper) << (gripper ? "gripper" : "link");
        // Touching a wall collides either way.
        EXPECT_TRUE(world.inCollision(data, q, ObjectState::atRest(translation(0.59, 0, 0.15))));
    }
}

TEST(CollisionShapes, ConvexHullOrientationAndDegenerateInput)
{
    // Random points in a ball: every hull triangle is counter-clockwise seen from outside (normal points away
    // from the centroid), and every point lies inside every face plane.
    std::vector<Eigen::Vector3d> pts;
    std::uint32_t seed = 12345;
    auto uniform = [&seed]()
    {
        seed = seed * 1664525u + 1013904223u;
        return (seed >> 8) / double(1 << 24) * 2.0 - 1.0;
    };
    while (pts.size() < 200)
    {
        Eigen::Vector3d p(uniform(), uniform(), uniform());
        if (p.norm() < 1.0)
            pts.push_back(p);
    }
    TriangleMesh h;
    ASSERT_TRUE(computeConvexHull(pts, h));
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto &v : h.vertices)
        centroid += v;
    centroid /= double(h.vertices.size());
    // Closed surface: V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(static_cast<long>(h.vertices.size()) - static_cast<long>(3 * h.triangles.size() / 2) +
                  static_cast<long>(h.triangles.size()),
              2);
    for (const auto &t : h.triangles)
    {
        const Eigen::Vector3d &a = h.vertices[t[0]], &b = h.vertices[t[1]], &c = h.vertices[t[2]];
        const Eigen::Vector3d n = (b - a).cross(c - a);
        EXPECT_GT(n.dot(a - centroid), 0.0);
        for (const auto &p : pts)
            EXPECT_LE(n.normalized().dot(p - a), 1e-9);
    }
    // Flat input has no hull.
    std::string why;
    TriangleMesh flat;
    EXPECT_FALSE(computeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}}, flat, &why));
    EXPECT_NE(why.find("qhull failed"), std::string::npos) << why;
    EXPECT_TRUE(flat.vertices.empty());
    EXPECT_FALSE(computeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, flat, &why));
    EXPECT_EQ(why, "a convex hull needs at least 4 points, got 3");
}

TEST(CollisionShapes, FlatRobotMeshFallsBackToBvh)
{
    // A single square (two triangles, no volume) still collides through its BVH when hulls are requested.
    auto square = std::make_shared<TriangleMesh>();
    square->vertices = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
    square->triangles = {{0, 1, 2}, {0, 2, 3}};
    PairWorld w(Shape::fromMesh(square), Shape::box({0.1, 0.1, 0.1}), translation(0, 0, 0.3), true);
    EXPECT_TRUE(w.collides(0, 0, 0.26));
    EXPECT_FALSE(w.collides(0, 0, 0.24));
    EXPECT_NEAR(w.clearance(0, 0, 0.1), 0.15, 1e-6);
}

namespace
{
    /** \brief Writes a binary STL of a 0.2 cube centred at the origin whose 80-byte header starts with "solid". */
    void writeBinaryStlStartingWithSolid(const std::string &path)
    {
        const TriangleMeshPtr cube = boxMesh({0.2, 0.2, 0.2});
        std::ofstream out(path, std::ios::binary);
        char header[80] = {};
        const std::string text = "solid cube written as BINARY stl by test_collision_shapes";
        std::copy(text.begin(), text.end(), header);
        out.write(header, 80);
        const std::uint32_t n = static_cast<std::uint32_t>(cube->triangles.size());
        out.write(reinterpret_cast<const char *>(&n), 4);
        for (const auto &t : cube->triangles)
        {
            const Eigen::Vector3d &a = cube->vertices[t[0]], &b = cube->vertices[t[1]], &c = cube->vertices[t[2]];
            const Eigen::Vector3f normal = (b - a).cross(c - a).normalized().cast<float>();
            out.write(reinterpret_cast<const char *>(normal.data()), 12);
            for (const Eigen::Vector3d *v : {&a, &b, &c})
            {
                const Eigen::Vector3f f = v->cast<float>();
                out.write(reinterpret_cast<const char *>(f.data()), 12);
            }
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char *>(&attributes), 2);
        }
    }
}  // namespace

TEST(CollisionShapes, BinaryStlStartingWithSolidLoadsAndCollides)
{
    const std::string path =
        (std::filesystem::temp_directory_path() / ("ompl_manip_solid_binary_" + std::to_string(::getpid()) + ".stl"))
            .string();
    writeBinaryStlStartingWithSolid(path);
    TriangleMeshPtr mesh = loadMesh(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->triangles.size(), 12u);
    for (bool hulls : {true, false})
    {
        PairWorld w(Shape::fromMesh(mesh), Shape::box({0.4, 0.4, 0.4}), translation(0.7, 0, 0), hulls);
        EXPECT_TRUE(w.collides(0.41, 0, 0)) << (hulls ? "hull" : "bvh");
        EXPECT_FALSE(w.collides(0.39, 0, 0)) << (hulls ? "hull" : "bvh");
        EXPECT_NEAR(w.clearance(0.2, 0, 0), 0.2, 1e-5) << (hulls ? "hull" : "bvh");
    }
}

TEST(CollisionShapes, BadShapesAreRejected)
{
    auto make = [](const Shape &s) { return CollisionWorld(moverGroup(s), nullptr, nullptr); };
    try
    {
        make(Shape::box({0.1, 0.0, 0.1}));
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(), "mover: box size must be positive and finite, got 0");
    }
    EXPECT_THROW(make(Shape::sphere(-1.0)), Exception);
    EXPECT_THROW(make(Shape::cylinder(0.1, std::nan(""))), Exception);
    auto empty = std::make_shared<TriangleMesh>();
    EXPECT_THROW(make(Shape::fromMesh(empty)), Exception);
    auto bad = std::make_shared<TriangleMesh>(*boxMesh({0.1, 0.1, 0.1}));
    bad->triangles.push_back({0, 1, 8});
    try
    {
        make(Shape::fromMesh(bad));
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("triangle index outside [0, 8)"), std::string::npos) << e.what();
    }
}

TEST(CollisionShapes, FclSupportTableMatchesFcl)
{
    using namespace fcl_tables;
    // Every pair CollisionWorld can build is supported for collision and distance.
    const fcl::NODE_TYPE used[] = {fcl::GEOM_BOX, fcl::GEOM_SPHERE, fcl::GEOM_CYLINDER, fcl::GEOM_CONVEX,
                                   fcl::BV_OBBRSS};
    for (fcl::NODE_TYPE a : used)
        for (fcl::NODE_TYPE b : used)
        {
            // fcl::collide puts the BVH first against a shape.
            const bool swap = b == fcl::BV_OBBRSS && a != fcl::BV_OBBRSS;
            EXPECT_NE(collideFunction(swap ? b : a, swap ? a : b), nullptr)
                << nodeTypeName(a) << " " << nodeTypeName(b);
            EXPECT_NE(distanceFunction(swap ? b : a, swap ? a : b), nullptr)
                << nodeTypeName(a) << " " << nodeTypeName(b);
        }
    // Pairs FCL 0.7 does not support are reported as such (never as "no collision").
    EXPECT_EQ(collideFunction(fcl::GEOM_TRIANGLE, fcl::GEOM_BOX), nullptr);
    EXPECT_EQ(collideFunction(fcl::BV_AABB, fcl::BV_OBBRSS), nullptr);
    // OBB trees collide but FCL 0.7 computes no distance between them.
    EXPECT_NE(collideFunction(fcl::BV_OBB, fcl::BV_OBB), nullptr);
    EXPECT_EQ(distanceFunction(fcl::BV_OBB, fcl::BV_OBB), nullptr);
    EXPECT_EQ(collideFunction(static_cast<fcl::NODE_TYPE>(-1), fcl::GEOM_BOX), nullptr);
    EXPECT_STREQ(nodeTypeName(fcl::GEOM_CONVEX), "convex hull");
}
