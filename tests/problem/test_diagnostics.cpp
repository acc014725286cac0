// SPDX-License-Identifier: BSD-3-Clause
// explainInvalid() names each violated bound and each colliding pair of a state; reachabilityReport() counts IK
// and collision-free samples per grasp class x placement region, reproducibly for a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ompl_manip/problem/Diagnostics.h"
#include "test_util.h"

using namespace ompl_manip;

namespace
{
    ManipulationProblem::Ptr regrasp()
    {
        return loadProblem(ompl_manip_test::resource("problems/regrasp.yaml"));
    }

    bool has(const std::vector<std::string> &lines, const std::string &text)
    {
        return std::any_of(lines.begin(), lines.end(), [&](const std::string &l) { return l == text; });
    }

    Placement placement(int region, double x, double y, double theta)
    {
        Placement p;
        p.region = region;
        p.x = x;
        p.y = y;
        p.theta = theta;
        return p;
    }
}  // namespace

TEST(Diagnostics, ValidStatesHaveNothingToExplain)
{
    const auto pb = regrasp();
    EXPECT_TRUE(explainInvalidEnd(*pb, false).empty());
    EXPECT_TRUE(explainInvalidEnd(*pb, true).empty());
    EXPECT_TRUE(explainInvalid(*pb, pb->start.robot, ObjectPlacementOrGrasp::absent()).empty());
}

TEST(Diagnostics, EveryBoundAndEveryCollidingPairIsNamed)
{
    const auto pb = regrasp();
    // The elbow beyond its limit folds the arm onto its base: the bound, then each pair.
    Eigen::VectorXd q(4);
    q << 0.0, 3.0, 0.05, 0.0;
    const std::vector<std::string> r = explainInvalid(*pb, q, ObjectPlacementOrGrasp::atPlacement(pb->start.object));
    ASSERT_GE(r.size(), 3u);
    EXPECT_EQ(r[0], "joint 'elbow' (q[1]) = 3 is outside its limits [-2.6, 2.6]");
    EXPECT_TRUE(has(r,
                    "collision: link 'base_link' with link 'gripper' (link 'base_link' collision 0 / link "
                    "'gripper' collision 0)"));
    EXPECT_TRUE(has(r,
                    "collision: link 'upper_arm' with link 'quill' (link 'upper_arm' collision 0 / link 'quill' "
                    "collision 0)"));
    // The same pairs as the collision world finds, one sentence each.
    CollisionData data(*pb->collision);
    const auto pairs = pb->collision->collidingPairs(data, q, ObjectState::atRest(pb->objectPose(pb->start.object)));
    EXPECT_EQ(r.size(), 1 + pairs.size());
    // The object at rest where the gripper is: the object's pairs too.
    const Placement under = placement(0, 0.0530023, 0.042336, 3.0);
    bool object = false;
    for (const std::string &l : explainInvalid(*pb, q, ObjectPlacementOrGrasp::atPlacement(under)))
        object = object || l.rfind("collision: object 'bar' with ", 0) == 0;
    EXPECT_TRUE(object);
}

TEST(Diagnostics, PlacementsGraspsAndConfigurationsOutOfRange)
{
    const auto pb = regrasp();
    const Eigen::VectorXd q = pb->start.robot;
    std::vector<std::string> r = explainInvalid(*pb, q, ObjectPlacementOrGrasp::atPlacement(placement(0, 1.5, 0, 0)));
    EXPECT_TRUE(has(r, "placement x = 1.5 is outside region 'table' x interval [-0.9, 1.1]")) << r.front();
    r = explainInvalid(*pb, q, ObjectPlacementOrGrasp::atPlacement(placement(4, 0, 0, 0)));
    EXPECT_EQ(r, (std::vector<std::string>{"placement region index 4 is not in [0, 1)"}));
    Grasp g;
    g.graspClass = 0;
    g.params = Eigen::Vector2d(0.3, 0.0);
    r = explainInvalid(*pb, q, ObjectPlacementOrGrasp::held(g));
    EXPECT_TRUE(has(r, "grasp parameter 'along' of class 'along' = 0.3 is outside its interval [-0.25, 0.25]"));
    g.params = Eigen::Vector3d(0, 0, 0);
    EXPECT_EQ(explainInvalid(*pb, q, ObjectPlacementOrGrasp::held(g)),
              (std::vector<std::string>{"grasp of class 'along' has 3 parameters, the class has 2"}));
    EXPECT_EQ(explainInvalid(*pb, Eigen::VectorXd::Zero(3), ObjectPlacementOrGrasp::absent()),
              (std::vector<std::string>{
                  "the configuration has 3 values, the group has 4 (shoulder, elbow, wrist_slide, wrist)"}));
    Eigen::VectorXd nan = q;
    nan[2] = std::nan("");
    EXPECT_EQ(explainInvalid(*pb, nan, ObjectPlacementOrGrasp::absent()),
              (std::vector<std::string>{"the configuration has a NaN or infinite value"}));
    // A grasp of the object at a placement the gripper is not at.
    g.params = Eigen::Vector2d(0, 0);
    r = explainInvalid(*pb, q, ObjectPlacementOrGrasp::graspAtPlacement(g, pb->start.object));
    ASSERT_FALSE(r.empty());
    EXPECT_EQ(r[0].rfind("the gripper is ", 0), 0u) << r[0];
    EXPECT_NE(r[0].find(" rad away from the grasp's pose of the object at the placement"), std::string::npos);
}

TEST(Diagnostics, ReachabilityIsReproducibleAndShowsAnUnreachableRegion)
{
    const auto pb = loadProblem(ompl_manip_test::resource("problems/infeasible.yaml"));
    ompl::RNG a(5), b(5);
    const std::vector<ReachabilityCell> ra = reachabilityReport(*pb, 12, a), rb = reachabilityReport(*pb, 12, b);
    ASSERT_EQ(ra.size(), pb->grasps.size() * pb->placements.size());
    for (std::size_t i = 0; i < ra.size(); ++i)
    {
        EXPECT_EQ(ra[i].samples, 12u);
        EXPECT_LE(ra[i].collisionFree, ra[i].ikSolved);
        EXPECT_EQ(ra[i].ikSolved, rb[i].ikSolved);
        EXPECT_EQ(ra[i].collisionFree, rb[i].collisionFree);
    }
    // The far table is 2 m away and the arm reaches 0.65 m (infeasible.yaml): no sample is reached there; on the
    // table around the robot some are.
    for (const ReachabilityCell &c : ra)
    {
        if (pb->placements[c.region].name == "far_table")
        {
            EXPECT_EQ(c.ikSolved, 0u);
        }
        else
        {
            EXPECT_GT(c.collisionFree, 0u);
        }
    }
}
