// SPDX-License-Identifier: BSD-3-Clause
// Approach, retreat, lift and set-down (ompl_manip/planners/ApproachMotions.h) on the approach test problems
// (tests/resources/problems/approach_*.yaml, the 6-DOF arm with a parallel-jaw hand of approach_arm.urdf):
// straight Cartesian lines against their closed form, the feasibility of a node between walls and in a shelf,
// planned solutions re-checked by the independent validator, and broken paths it rejects with their messages.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ApproachMotions.h"
#include "ompl_manip/planners/FiniteManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationSetup.h"
#include "ompl_manip/spaces/ManipulationContext.h"
#include "test_util.h"

using namespace ompl_manip;

namespace
{
    ManipulationProblem::Ptr load(const std::string &name)
    {
        return loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
    }

    Grasp grasp(double param)
    {
        Grasp g;
        g.graspClass = 0;
        g.params = Eigen::VectorXd::Constant(1, param);
        return g;
    }

    /** A CG∩CP configuration holding \e g with the object at rest at \e p (IK from the start configuration, then
        restarts), collision-free at rest; false if none is found. */
    bool graspConfiguration(const ManipulationContext &ctx, const Grasp &g, const Placement &p, Eigen::VectorXd &q)
    {
        ompl::RNG rng(7);
        for (int attempt = 0; attempt < 20; ++attempt)
        {
            const Eigen::VectorXd seed =
                attempt == 0 ? Eigen::VectorXd(ctx.problem().start.robot) : ctx.sampleConfiguration(rng);
            if (ctx.ik().solve(ctx.graspTarget(p, g), seed, rng, ctx.data().kinematics, q) && ctx.validAtRest(q, p))
                return true;
        }
        return false;
    }

    std::string joined(const PathValidationReport &r)
    {
        std::string s;
        for (const std::string &e : r.errors)
            s += e + "\n";
        return s;
    }

    /** True if some error of \e r contains every one of \e parts. */
    bool hasError(const PathValidationReport &r, const std::vector<std::string> &parts)
    {
        for (const std::string &e : r.errors)
        {
            bool all = true;
            for (const std::string &p : parts)
                all = all && e.find(p) != std::string::npos;
            if (all)
                return true;
        }
        return false;
    }

    std::size_t indexOfRole(const ManipulationPath &path, PathSegment::Role role)
    {
        for (std::size_t s = 0; s < path.segments.size(); ++s)
            if (path.segments[s].role == role)
                return s;
        return path.segments.size();
    }

    /** Plans \e name with the ManipulationPlanner from seed \e seed (fresh planner, as the CLI). */
    ManipulationPath plan(const std::string &name, std::uint_fast32_t seed, double seconds = 30.0)
    {
        ompl_manip_test::seedOmpl(seed);
        ManipulationSetup setup(load(name));
        EXPECT_EQ(setup.solve(ompl_manip_test::timeLimit(seconds)), ompl::base::PlannerStatus::EXACT_SOLUTION)
            << name << " seed " << seed;
        return setup.manipulationPath();
    }

    /** The path planned for approach_tables with seed 1, planned once for the tests that break it. */
    const ManipulationPath &tablesPath()
    {
        static const ManipulationPath path = plan("approach_tables", 1);
        return path;
    }
}  // namespace

TEST(CartesianLine, FollowsTheStraightLineWithContinuousJoints)
{
    const auto problem = load("approach_tables");
    ManipulationContext ctx(problem);
    const Placement p = problem->start.object;
    Eigen::VectorXd q;
    ASSERT_TRUE(graspConfiguration(ctx, grasp(0.3), p, q));
    const Eigen::Vector3d u = Eigen::Vector3d(1.0, -2.0, 2.0).normalized();
    CartesianLineOptions options;
    std::vector<Eigen::VectorXd> w;
    const double reached = cartesianLine(ctx, q, u, 0.06, ObjectState(), 0.005, w, options);
    ASSERT_DOUBLE_EQ(reached, 0.06);
    ASSERT_EQ(w.size(), 13u);  // 0.06 m in 12 steps of 0.005 m
    const Pose start = ctx.gripperPose(q);
    for (std::size_t i = 0; i < w.size(); ++i)
    {
        const Pose x = ctx.gripperPose(w[i]);
        // closed form: start translated by i * 0.005 m along u, the same rotation
        EXPECT_LT((x.translation() - (start.translation() + 0.005 * static_cast<double>(i) * u)).norm(), 1e-7);
        EXPECT_LT(logSO3(start.linear().transpose() * x.linear()).norm(), 1e-7);
        if (i > 0)
        {
            EXPECT_LE((w[i] - w[i - 1]).cwiseAbs().maxCoeff(), options.maxJointStep);
        }
    }
    // into the table: the line stops at the last collision-free waypoint, 0.042 m down (the fingers' tips are 0.01 m
    // below the gripper frame, which is 0.057 m over the table: they touch it after 0.047 m)
    const double down = cartesianLine(ctx, q, -Eigen::Vector3d::UnitZ(), 0.2, ObjectState(), 0.005, w, options);
    EXPECT_GT(down, 0.03);
    EXPECT_LT(down, 0.05);
}

TEST(ApproachFeasible, BetweenWallsOnlyFromAbove)
{
    const auto problem = load("approach_walls");
    ManipulationContext ctx(problem);
    const Placement p = problem->start.object;
    const GripperLine &approach = *problem->grasps[0].approach;
    Eigen::VectorXd q;
    std::vector<Eigen::VectorXd> w;
    ASSERT_TRUE(graspConfiguration(ctx, grasp(0.0), p, q));
    ASSERT_TRUE(approachFeasible(ctx, q, grasp(0.0), p, ctx.resolution(), w));
    // the pregrasp is straight above the grasp, at the largest distance (max): nothing is in the way
    const Pose pre = ctx.gripperPose(w.front()), at = ctx.gripperPose(w.back());
    EXPECT_LT((pre.translation() - at.translation() - Eigen::Vector3d(0, 0, approach.maxDistance)).norm(), 1e-6);
    EXPECT_TRUE(approachMotionsFeasible(ctx, q, grasp(0.0), p, ctx.resolution()));
    // tilted towards a wall: beyond a small tilt the grasp itself is still collision-free, but its approach runs
    // into the wall before its min (measured: feasible up to 0.25 rad, blocked from 0.26 rad, the grasp collides
    // beyond 0.29 rad)
    double largestFeasible = -1.0, smallestBlocked = 1.0;
    for (double tilt = 0.0; tilt <= 0.7; tilt += 0.01)
    {
        if (!graspConfiguration(ctx, grasp(tilt), p, q))
            continue;
        if (approachFeasible(ctx, q, grasp(tilt), p, ctx.resolution(), w))
        {
            largestFeasible = std::max(largestFeasible, tilt);
            continue;
        }
        smallestBlocked = std::min(smallestBlocked, tilt);
        EXPECT_LT(ctx.gripperPose(w.back()).translation().z() - ctx.gripperPose(q).translation().z(),
                  approach.minDistance);
        EXPECT_FALSE(approachMotionsFeasible(ctx, q, grasp(tilt), p, ctx.resolution()));
    }
    EXPECT_GE(largestFeasible, 0.2);
    EXPECT_LT(smallestBlocked, 0.35) << "no tilted grasp is collision-free with its approach blocked";
    EXPECT_GT(smallestBlocked, largestFeasible);
}

TEST(LiftFeasible, ShortLiftInTheShelf)
{
    auto problem = load("approach_shelf");
    const Placement p = problem->goal.object;
    ASSERT_EQ(problem->placements[static_cast<std::size_t>(p.region)].name, "shelf");
    Eigen::VectorXd q;
    std::vector<Eigen::VectorXd> w;
    {
        ManipulationContext ctx(problem);
        ASSERT_TRUE(graspConfiguration(ctx, grasp(0.2), p, q));
        ASSERT_TRUE(liftFeasible(ctx, q, grasp(0.2), p, ctx.resolution(), w));
        // the object moves straight up by the region's 0.02 m
        KinematicsData &kd = ctx.data().kinematics;
        forwardKinematics(*problem->group, w.back(), kd);
        const Pose object = gripperPose(*problem->group, kd) * problem->gripperInObject(grasp(0.2)).inverse();
        EXPECT_LT((object.translation() - problem->objectPose(p).translation() - Eigen::Vector3d(0, 0, 0.02)).norm(),
                  1e-6);
    }
    // 0.04 m would push the box into the board above (0.03 m over it)
    auto longer = std::make_shared<ManipulationProblem>(*problem);
    longer->placements[static_cast<std::size_t>(p.region)].liftDistance = 0.04;
    longer->finalize();
    ManipulationContext ctx(longer);
    EXPECT_FALSE(liftFeasible(ctx, q, grasp(0.2), p, ctx.resolution(), w));
    EXPECT_FALSE(approachMotionsFeasible(ctx, q, grasp(0.2), p, ctx.resolution()));
}

TEST(AddApproachMotions, NoOpWhenTheProblemAsksForNone)
{
    const auto problem = load("pick_place");
    ASSERT_FALSE(problem->asksForApproachMotions());
    ompl_manip_test::seedOmpl(1);
    ManipulationSetup setup(problem);
    ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(10.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(setup.manipulationPath().numApproachMotions(), 0u);
    std::vector<PathSegment> segs = setup.manipulationPath().segments;
    SubQuerySolver transit(setup.context()), transfer(setup.context());
    EXPECT_TRUE(addApproachMotions(*setup.context(), transit, transfer, segs));
    EXPECT_EQ(segs.size(), setup.manipulationPath().segments.size());
}

class PlannedApproach : public ::testing::TestWithParam<std::string>
{
};

TEST_P(PlannedApproach, SolutionsHaveTheirMotionsAndValidate)
{
    const std::string name = GetParam();
    const auto problem = load(name);
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        const ManipulationPath path = plan(name, seed);
        ASSERT_FALSE(path.segments.empty());
        const PathValidationReport report = validatePath(*problem, path);
        EXPECT_TRUE(report.valid) << name << " seed " << seed << ":\n" << joined(report);
        // one pick and place at least: an approach, a lift, a set-down and a retreat
        EXPECT_GE(path.numApproachMotions(), 4u) << name << " seed " << seed;
        // between the walls only a nearly upright grasp has its approach (BetweenWallsOnlyFromAbove: tilts up to
        // 0.25 rad): the grasp that takes the box there
        const std::size_t first = indexOfRole(path, PathSegment::Role::Lift);
        if (name == "approach_walls" && first < path.segments.size())
        {
            EXPECT_LE(std::abs(path.segments[first].grasp.params[0]), 0.26) << "seed " << seed;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(ApproachProblems, PlannedApproach,
                         ::testing::Values("approach_walls", "approach_shelf", "approach_tables"));

TEST(PlannedApproach, FinitePlannerToo)
{
    ompl_manip_test::seedOmpl(1);
    ManipulationSetup setup(load("approach_tables"));
    auto planner = std::make_shared<FiniteManipulationPlanner>(setup.spaceInformation(), setup.problem());
    ASSERT_TRUE(planner->params().setParam("k", "4"));
    setup.simpleSetup().setPlanner(planner);
    ASSERT_EQ(setup.simpleSetup().solve(ompl_manip_test::timeLimit(30.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const ManipulationPath &path = planner->manipulationPath();
    const PathValidationReport report = validatePath(*setup.problem(), path);
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_GE(path.numApproachMotions(), 4u);
    EXPECT_EQ(planner->statistics().approachMotions, path.numApproachMotions());
    ompl::tools::Benchmark::RunProperties run;
    ManipulationPlannerBase::postRunEvent(planner, run);
    EXPECT_EQ(run.at("approach motions INTEGER"), std::to_string(path.numApproachMotions()));
}

TEST(ValidatorRejects, ASkippedApproach)
{
    const auto problem = load("approach_tables");
    ManipulationPath path = tablesPath();
    const std::size_t a = indexOfRole(path, PathSegment::Role::Approach);
    ASSERT_LT(a + 1, path.segments.size());
    path.segments[a].role = PathSegment::Role::Free;
    const PathValidationReport report = validatePath(*problem, path);
    EXPECT_FALSE(report.valid);
    EXPECT_TRUE(hasError(report, {"segments[" + std::to_string(a) + "] (transit, free) ends at the grasp of segments[" +
                                  std::to_string(a + 1) + "] without an approach: class 'top' asks for one"}))
        << joined(report);
}

TEST(ValidatorRejects, AMissingLiftAndAnApproachInTheWrongPlace)
{
    const auto problem = load("approach_tables");
    ManipulationPath path = tablesPath();
    const std::size_t l = indexOfRole(path, PathSegment::Role::Lift);
    ASSERT_LT(l, path.segments.size());
    path.segments[l].role = PathSegment::Role::Free;
    ASSERT_EQ(path.segments[0].role, PathSegment::Role::Free);
    ASSERT_EQ(path.segments[1].role, PathSegment::Role::Approach);
    path.segments[0].role = PathSegment::Role::Approach;  // followed by the approach, a transit: no grasp there
    const PathValidationReport report = validatePath(*problem, path);
    EXPECT_TRUE(hasError(report, {"segments[" + std::to_string(l) + "] (transfer, free) leaves region 'table_a' " +
                                  "without a lift: the region asks for 0.04 m along (0, 0, 1) in the world"}))
        << joined(report);
    EXPECT_TRUE(hasError(report, {"segments[0] (approach): not followed by a transfer"})) << joined(report);
}

TEST(ValidatorRejects, AnApproachThatLeavesItsLine)
{
    const auto problem = load("approach_tables");
    ManipulationPath path = tablesPath();
    const std::size_t a = indexOfRole(path, PathSegment::Role::Approach);
    ASSERT_LT(a, path.segments.size());
    std::vector<Eigen::VectorXd> &w = path.segments[a].waypoints;
    ASSERT_GE(w.size(), 3u);
    const std::size_t mid = w.size() / 2;
    w[mid][0] += 0.02;  // the base joint: the gripper swings about 0.01 m sideways there
    const PathValidationReport report = validatePath(*problem, path);
    EXPECT_TRUE(hasError(
        report, {"segments[" + std::to_string(a) + "] (approach): the gripper leaves the approach " + "of class 'top'",
                 "m from the line through", "(tolerance 0.001 m)"}))
        << joined(report);
    // with a looser tolerance that bend is accepted
    PathValidatorOptions loose;
    loose.lineTolerance = 0.05;
    EXPECT_FALSE(hasError(validatePath(*problem, path, loose), {"leaves the approach"}));
}

TEST(ValidatorRejects, ALiftThatIsTooLong)
{
    const auto problem = load("approach_shelf");
    ManipulationPath path = plan("approach_shelf", 1);
    ASSERT_TRUE(validatePath(*problem, path).valid);
    // the set-down into the shelf, replaced by one from 0.04 m above (the region's lift is 0.02 m): reached by a
    // longer line from the placement (no object checked) and a free motion back down to where the set-down began
    const std::size_t d = indexOfRole(path, PathSegment::Role::SetDown);
    ASSERT_LT(d, path.segments.size());
    ASSERT_GE(d, 1u);
    ManipulationContext ctx(problem);
    PathSegment &setDown = path.segments[d];
    std::vector<Eigen::VectorXd> up;
    ASSERT_DOUBLE_EQ(
        cartesianLine(ctx, setDown.waypoints.back(), Eigen::Vector3d::UnitZ(), 0.04, ObjectState(), 0.005, up), 0.04);
    std::vector<Eigen::VectorXd> &before = path.segments[d - 1].waypoints;
    before.push_back(up.back());
    setDown.waypoints.assign(up.rbegin(), up.rend());
    const PathValidationReport report = validatePath(*problem, path);
    EXPECT_TRUE(hasError(report, {"segments[" + std::to_string(d) + "] (set-down): the object moves 0.0",
                                  "m along the lift of region 'shelf', expected 0.02 m"}))
        << joined(report);
    // and it does not fit: the box hits the board above
    EXPECT_TRUE(hasError(report, {"segments[" + std::to_string(d) + "]", "collision between", "shelf"}))
        << joined(report);
}
