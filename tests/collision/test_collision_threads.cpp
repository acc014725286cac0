// SPDX-License-Identifier: BSD-3-Clause
// One shared CollisionWorld, one CollisionData per thread: results agree exactly with a single thread.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <thread>

#include "collision/collision_test_models.h"
#include "ompl_manip/util/PerThread.h"

using namespace ompl_manip;
using namespace ompl_manip_collision_test;

namespace
{
    struct Outcome
    {
        bool collision{false};
        std::string a, b;
        double clearance{0.0};
        bool operator==(const Outcome &o) const
        {
            return collision == o.collision && a == o.a && b == o.b && clearance == o.clearance;
        }
    };

    Outcome evaluate(const CollisionWorld &world, CollisionData &data, const Eigen::VectorXd &q, const ObjectState &o,
                     bool withClearance)
    {
        Outcome out;
        CollisionReport r;
        out.collision = world.inCollision(data, q, o, &r);
        out.a = r.geometryA;
        out.b = r.geometryB;
        if (withClearance)
            out.clearance = world.clearance(data, q, o);
        return out;
    }
}  // namespace

TEST(CollisionThreads, FourThreadsAgreeWithOneThread)
{
    auto group = sixDofArm();
    auto object = std::make_shared<RigidBody>();
    object->name = "bar";
    object->geometries.push_back(geometry(Shape::box({0.03, 0.03, 0.25})));
    object->geometries.push_back(geometry(Shape::sphere(0.04), translation(0, 0, 0.15)));
    const auto world = std::make_shared<const CollisionWorld>(group, object, twelveBoxes());

    ompl::RNG rng(20021002);
    const std::size_t n = 600;
    std::vector<Eigen::VectorXd> qs(n);
    std::vector<ObjectState> objects(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        qs[i].resize(6);
        for (int k = 0; k < 6; ++k)
            qs[i][k] = rng.uniformReal(group->lowerBounds()[k], group->upperBounds()[k]);
        switch (i % 3)
        {
            case 0:
                objects[i] = ObjectState::absent();
                break;
            case 1:
                objects[i] = ObjectState::attached(translation(0, 0, 0.2));
                break;
            default:
                objects[i] = ObjectState::atRest(
                    translation(rng.uniformReal(-0.6, 0.6), rng.uniformReal(-0.6, 0.6), rng.uniformReal(0.0, 0.8)));
        }
    }

    std::vector<Outcome> reference(n);
    {
        CollisionData data(*world);
        for (std::size_t i = 0; i < n; ++i)
            reference[i] = evaluate(*world, data, qs[i], objects[i], i % 4 == 0);
    }
    std::size_t colliding = 0;
    for (const auto &o : reference)
        colliding += o.collision ? 1 : 0;
    // The set mixes free and colliding states (otherwise the comparison would prove little).
    EXPECT_GT(colliding, n / 10);
    EXPECT_LT(colliding, n - n / 10);

    // 4 threads, each with its own CollisionData (through PerThread), each walking the list from its own offset.
    PerThread<CollisionData> perThread([&world]() { return std::make_unique<CollisionData>(*world); });
    std::vector<std::vector<Outcome>> results(4, std::vector<Outcome>(n));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]()
            {
                CollisionData &data = perThread.get();
                for (std::size_t j = 0; j < n; ++j)
                {
                    const std::size_t i = (j + t * n / 4) % n;
                    results[t][i] = evaluate(*world, data, qs[i], objects[i], i % 4 == 0);
                }
            });
    for (auto &th : threads)
        th.join();
    for (std::size_t t = 0; t < 4; ++t)
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(results[t][i] == reference[i])
                << "thread " << t << " state " << i << ": " << results[t][i].collision << " " << results[t][i].a << "/"
                << results[t][i].b << " clearance " << results[t][i].clearance << " vs " << reference[i].collision
                << " " << reference[i].a << "/" << reference[i].b << " clearance " << reference[i].clearance;
}

TEST(CollisionThreads, ClearanceIsPositiveExactlyWhenFree)
{
    auto group = sixDofArm();
    CollisionWorld world(group, nullptr, twelveBoxes());
    CollisionData data(world);
    ompl::RNG rng(7);
    Eigen::VectorXd q(6);
    for (int i = 0; i < 200; ++i)
    {
        for (int k = 0; k < 6; ++k)
            q[k] = rng.uniformReal(group->lowerBounds()[k], group->upperBounds()[k]);
        const bool hit = world.inCollision(data, q, ObjectState::absent());
        const double c = world.clearance(data, q, ObjectState::absent());
        if (hit)
        {
            EXPECT_LE(c, 0.0);
        }
        else
        {
            EXPECT_GT(c, 0.0);
        }
    }
}
