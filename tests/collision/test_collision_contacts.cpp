// SPDX-License-Identifier: BSD-3-Clause
// Which contacts are allowed: adjacent links, SRDF-disabled pairs, the grasping gripper, the fixed world.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "collision/collision_test_models.h"

using namespace ompl_manip;
using namespace ompl_manip_collision_test;

namespace
{
    /** \brief base (0.2 cube, static) -> prismatic x -> l1 (0.1 cube) -> prismatic z, 0.5 up -> l2 (0.1 cube)
        -> fixed (0.3, 0, -0.3) -> hand (0.05 cube, the gripper). Configuration (x, z): l1 at (x, 0, 0),
        l2 at (x, 0, 0.5 + z), hand at (x + 0.3, 0, 0.2 + z). */
    std::shared_ptr<RobotModel> twoSlideRobot()
    {
        Builder b("base", {geometry(Shape::box({0.2, 0.2, 0.2}))});
        b.joint("j1", Joint::Type::Prismatic, "base", "l1", Pose::Identity(), Eigen::Vector3d::UnitX(),
                {geometry(Shape::box({0.1, 0.1, 0.1}))}, -1, 1);
        b.joint("j2", Joint::Type::Prismatic, "l1", "l2", translation(0, 0, 0.5), Eigen::Vector3d::UnitZ(),
                {geometry(Shape::box({0.1, 0.1, 0.1}))}, -1, 1);
        b.joint("hand_joint", Joint::Type::Fixed, "l2", "hand", translation(0.3, 0, -0.3), Eigen::Vector3d::UnitZ(),
                {geometry(Shape::box({0.05, 0.05, 0.05}))});
        return b.build("two_slides");
    }

    PlanningGroup::ConstPtr groupOf(const std::shared_ptr<RobotModel> &model)
    {
        return std::make_shared<PlanningGroup>(model, "base", "hand", std::vector<std::string>{}, Eigen::VectorXd(),
                                               Pose::Identity(), Pose::Identity(), std::vector<std::string>{"hand"});
    }

    RigidBodyPtr mug()
    {
        auto body = std::make_shared<RigidBody>();
        body->name = "mug";
        body->geometries.push_back(geometry(Shape::box({0.06, 0.06, 0.06})));
        return body;
    }

    ScenePtr shelfAndPedestal()
    {
        return sceneOf({{"shelf", geometry(Shape::box({0.05, 0.05, 0.05}), translation(0.3, 0, 0.05))},
                        {"pedestal", geometry(Shape::box({0.3, 0.3, 0.04}), translation(0, 0, -0.11))}});
    }

    std::set<std::string> names(const CollisionReport &r)
    {
        return {r.bodyA, r.bodyB};
    }

    struct ContactFixture : public ::testing::Test
    {
        ContactFixture()
            : world(std::make_shared<CollisionWorld>(groupOf(twoSlideRobot()), mug(), shelfAndPedestal())), data(*world)
        {
        }
        bool collides(double x, double z, const ObjectState &o, CollisionReport *r = nullptr)
        {
            return world->inCollision(data, Eigen::Vector2d(x, z), o, r);
        }
        std::shared_ptr<CollisionWorld> world;
        CollisionData data;
    };
}  // namespace

TEST_F(ContactFixture, AdjacentLinksOverlappingAreIgnored)
{
    // At (0, 0) l1 lies inside the base (adjacent through j1) and nothing else touches.
    CollisionReport r;
    EXPECT_FALSE(collides(0, 0, ObjectState::absent(), &r));
    EXPECT_FALSE(r.collision);
    EXPECT_TRUE(r.bodyA.empty() && r.bodyB.empty());
    for (const auto &p : world->checkedPairs(ObjectState::Mode::Absent))
    {
        const std::set<std::string> s{p.first, p.second};
        EXPECT_NE(s, (std::set<std::string>{"link 'base' collision 0", "link 'l1' collision 0"}));
        EXPECT_NE(s, (std::set<std::string>{"link 'l1' collision 0", "link 'l2' collision 0"}));
        EXPECT_NE(s, (std::set<std::string>{"link 'l2' collision 0", "link 'hand' collision 0"}));
    }
}

TEST_F(ContactFixture, NonAdjacentSelfOverlapIsACollisionAndNamesThePair)
{
    // z = -0.4 lowers l2 to z = 0.1, into the base (not adjacent, not disabled).
    CollisionReport r;
    EXPECT_TRUE(collides(0, -0.4, ObjectState::absent(), &r));
    EXPECT_TRUE(r.collision);
    EXPECT_EQ(names(r), (std::set<std::string>{"base", "l2"}));
    EXPECT_EQ((std::set<std::string>{r.geometryA, r.geometryB}),
              (std::set<std::string>{"link 'base' collision 0", "link 'l2' collision 0"}));
    EXPECT_LE(world->clearance(data, Eigen::Vector2d(0, -0.4), ObjectState::absent()), 0.0);
    // Just above the base: free; the nearest pair is l2's bottom (0.5 + z - 0.05) over the base top (0.1), 0.03
    // (l1 is 0.04 above the pedestal, the hand 0.125 beside it).
    EXPECT_FALSE(collides(0, -0.32, ObjectState::absent()));
    EXPECT_NEAR(world->clearance(data, Eigen::Vector2d(0, -0.32), ObjectState::absent()), 0.03, 1e-6);
}

TEST(CollisionContacts, SrdfDisabledPairsAreIgnored)
{
    // At (-0.3, -0.15) only the hand touches the base.
    const Eigen::Vector2d q(-0.3, -0.15);
    auto enabled = twoSlideRobot();
    CollisionWorld w1(groupOf(enabled), nullptr, nullptr);
    CollisionData d1(w1);
    CollisionReport r;
    EXPECT_TRUE(w1.inCollision(d1, q, ObjectState::absent(), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"base", "hand"}));

    auto disabled = twoSlideRobot();
    disabled->disableCollision(disabled->linkIndex("base"), disabled->linkIndex("hand"));
    CollisionWorld w2(groupOf(disabled), nullptr, nullptr);
    CollisionData d2(w2);
    EXPECT_FALSE(w2.inCollision(d2, q, ObjectState::absent()));
    EXPECT_EQ(w2.numPairs(ObjectState::Mode::Absent) + 1, w1.numPairs(ObjectState::Mode::Absent));
    // Other pairs are still checked.
    EXPECT_TRUE(w2.inCollision(d2, Eigen::Vector2d(0, -0.4), ObjectState::absent()));
}

TEST_F(ContactFixture, AttachedObjectMayTouchTheGripperOnly)
{
    // Grasp at the hand's centre: the mug overlaps the hand, which is allowed while attached.
    const ObjectState held = ObjectState::attached(Pose::Identity());
    CollisionReport r;
    EXPECT_FALSE(collides(0, 0, held, &r));
    EXPECT_FALSE(r.collision);
    const Pose pose = world->objectPose(data, Eigen::Vector2d(0, 0), held);
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.2)));

    // The same contact with the mug at rest there is a collision with the hand.
    EXPECT_TRUE(collides(0, 0, ObjectState::atRest(pose), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "hand"}));

    // Attached but reaching into l2 (a non-gripper link): collision.
    EXPECT_TRUE(collides(0, 0, ObjectState::attached(translation(-0.3, 0, 0.3)), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "l2"}));

    // Attached 0.1 below the hand, the mug hits the shelf while the hand does not.
    EXPECT_TRUE(collides(0, 0, ObjectState::attached(translation(0, 0, -0.1)), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "shelf"}));
    EXPECT_FALSE(collides(0, 0, ObjectState::absent()));
    // The object follows the gripper: 0.2 further along x it clears the shelf.
    EXPECT_FALSE(collides(0.2, 0, ObjectState::attached(translation(0, 0, -0.1))));
}

TEST_F(ContactFixture, ObjectAtRestIsCheckedAgainstSceneAndEveryLink)
{
    // Resting 1 mm above the shelf: free. Shelf top at z = 0.075, mug half height 0.03.
    EXPECT_FALSE(collides(0.5, 0, ObjectState::atRest(translation(0.3, 0, 0.106))));
    CollisionReport r;
    EXPECT_TRUE(collides(0.5, 0, ObjectState::atRest(translation(0.3, 0, 0.1)), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "shelf"}));
    // Against the static base link (at rest, every link counts).
    EXPECT_TRUE(collides(0.5, 0, ObjectState::atRest(translation(0.12, 0, 0)), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "base"}));
    // Against the pedestal.
    EXPECT_TRUE(collides(0.5, 0, ObjectState::atRest(translation(0.15, 0.15, -0.07)), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"mug", "pedestal"}));
}

TEST_F(ContactFixture, FixedWorldPairsAreNotChecked)
{
    // The pedestal overlaps the base (both fixed): not a collision, not even a checked pair.
    EXPECT_FALSE(collides(0, 0, ObjectState::absent()));
    for (const auto &p : world->checkedPairs(ObjectState::Mode::Absent))
        EXPECT_FALSE(
            (p.first == "link 'base' collision 0" || p.second == "link 'base' collision 0") &&
            (p.first == "scene body 'pedestal' collision 0" || p.second == "scene body 'pedestal' collision 0"))
            << p.first << " / " << p.second;
    // Moving links are checked against the scene: l1 at x = 0.3 spans z [-0.05, 0.05], the shelf z [0.025, 0.075].
    CollisionReport r;
    EXPECT_TRUE(collides(0.3, 0.2, ObjectState::absent(), &r));
    EXPECT_EQ(names(r), (std::set<std::string>{"l1", "shelf"}));
}

TEST_F(ContactFixture, PairCountsPerMode)
{
    // Moving geometries l1, l2, hand vs 2 scene bodies, plus self pairs base-l2, base-hand, l1-hand.
    EXPECT_EQ(world->numPairs(ObjectState::Mode::Absent), 3u * 2u + 3u);
    // + mug vs 2 scene bodies and 4 links.
    EXPECT_EQ(world->numPairs(ObjectState::Mode::AtRest), 9u + 2u + 4u);
    // + mug vs 2 scene bodies and 3 non-gripper links.
    EXPECT_EQ(world->numPairs(ObjectState::Mode::Attached), 9u + 2u + 3u);
}

TEST_F(ContactFixture, BadCallsThrow)
{
    try
    {
        world->inCollision(data, Eigen::Vector3d(0, 0, 0), ObjectState::absent());
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(),
                     "collision check: configuration has 3 values, the group of robot 'two_slides' has 2 "
                     "variables");
    }
    EXPECT_THROW(world->inCollision(data, Eigen::Vector2d(0, std::nan("")), ObjectState::absent()), Exception);
    EXPECT_THROW(world->objectPose(data, Eigen::Vector2d(0, 0), ObjectState::absent()), Exception);
    EXPECT_THROW(world->motionValid(data, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0), ObjectState::absent(), 0.0),
                 Exception);
    CollisionWorld other(groupOf(twoSlideRobot()), nullptr, nullptr);
    CollisionData otherData(other);
    try
    {
        world->inCollision(otherData, Eigen::Vector2d(0, 0), ObjectState::absent());
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(), "CollisionData was made for another CollisionWorld");
    }
    EXPECT_THROW(other.inCollision(otherData, Eigen::Vector2d(0, 0), ObjectState::attached(Pose::Identity())),
                 Exception);
    EXPECT_THROW(CollisionWorld(nullptr, nullptr, nullptr), Exception);
}

TEST_F(ContactFixture, CollidingPairsListsEveryPairNotOnlyTheFirst)
{
    // z = -0.4 lowers l2 into the base; the mug at rest at (0, 0, 0.1) touches both: every pair is listed, each with
    // the kind of its sides.
    const ObjectState mugInBase = ObjectState::atRest(translation(0, 0, 0.1));
    const std::vector<CollisionReport> all = world->collidingPairs(data, Eigen::Vector2d(0, -0.4), mugInBase);
    std::set<std::set<std::string>> pairs;
    for (const CollisionReport &r : all)
    {
        EXPECT_TRUE(r.collision);
        pairs.insert(names(r));
        for (const auto &[body, kind] : {std::make_pair(r.bodyA, r.kindA), std::make_pair(r.bodyB, r.kindB)})
            EXPECT_EQ(kind, body == "mug" ? "object" : (body == "shelf" || body == "pedestal" ? "scene body" : "link"));
    }
    EXPECT_EQ(pairs, (std::set<std::set<std::string>>{{"base", "l2"}, {"mug", "base"}, {"mug", "l2"}}));
    // The first of them is the one inCollision() reports; a free state has none.
    CollisionReport first;
    ASSERT_TRUE(world->inCollision(data, Eigen::Vector2d(0, -0.4), mugInBase, &first));
    EXPECT_EQ(names(first), names(all.front()));
    EXPECT_TRUE(world->collidingPairs(data, Eigen::Vector2d(0, 0), ObjectState::absent()).empty());
}

TEST_F(ContactFixture, SegmentsTouchSceneBodies)
{
    // The shelf is the 0.05 cube at (0.3, 0, 0.05); the pedestal spans x, y in [-0.15, 0.15], z in [-0.13, -0.09].
    EXPECT_EQ(world->sceneBodiesOnSegment({0.3, 0, 0.2}, {0.3, 0, 0.074}), (std::vector<std::string>{"shelf"}));
    EXPECT_TRUE(world->sceneBodiesOnSegment({0.3, 0, 0.2}, {0.3, 0, 0.076}).empty());
    EXPECT_EQ(world->sceneBodiesOnSegment({0.1, 0, 0.2}, {0.1, 0, -0.1}), (std::vector<std::string>{"pedestal"}));
    EXPECT_EQ(world->sceneBodiesOnSegment({0.3, 0, 0.05}, {0.1, 0, -0.1}),
              (std::vector<std::string>{"shelf", "pedestal"}));  // in scene order, each once
    // A segment inside a solid box touches it; a point-like one too.
    EXPECT_EQ(world->sceneBodiesOnSegment({0, 0, -0.1}, {0, 0, -0.1}), (std::vector<std::string>{"pedestal"}));
    // Meshes are their triangles: a segment through the cup's floor touches it, one in its empty inside does not.
    const auto cup = std::make_shared<CollisionWorld>(
        groupOf(twoSlideRobot()), mug(),
        sceneOf({{"cup", geometry(Shape::fromMesh(cupMesh()), translation(2, 0, 0))}}));
    EXPECT_EQ(cup->sceneBodiesOnSegment({2, 0, 0.05}, {2, 0, -0.01}), (std::vector<std::string>{"cup"}));
    EXPECT_TRUE(cup->sceneBodiesOnSegment({2, 0, 0.1}, {2, 0, 0.2}).empty());
    EXPECT_THROW(cup->sceneBodiesOnSegment({2, 0, NAN}, {2, 0, 0.2}), Exception);
}
