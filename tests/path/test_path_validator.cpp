// SPDX-License-Identifier: BSD-3-Clause
// The independent path validator on hand-made paths (closed-form gantry configurations, tests/path/gantry_paths.h):
// valid paths pass; each corruption is rejected with its own message naming segment and waypoint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/util/Exception.h"
#include "path/gantry_paths.h"

using namespace ompl_manip;

namespace
{
    class PathValidatorTest : public ::testing::Test
    {
    protected:
        static void SetUpTestSuite()
        {
            problem_ = loadProblem(gantry::problemFile());
        }
        static void TearDownTestSuite()
        {
            problem_.reset();
        }

        static PathValidationReport validate(const ManipulationPath &path,
                                             const PathValidatorOptions &options = PathValidatorOptions())
        {
            return validatePath(*problem_, path, options);
        }

        static std::string all(const PathValidationReport &r)
        {
            std::string s;
            for (const auto &e : r.errors)
                s += e + "\n";
            return s;
        }

        /** Number of errors containing every one of \e parts. */
        static int count(const PathValidationReport &r, const std::vector<std::string> &parts)
        {
            int n = 0;
            for (const auto &e : r.errors)
            {
                bool ok = true;
                for (const auto &p : parts)
                    ok = ok && e.find(p) != std::string::npos;
                n += ok ? 1 : 0;
            }
            return n;
        }

        static ManipulationProblem::Ptr problem_;
    };
    ManipulationProblem::Ptr PathValidatorTest::problem_;
}  // namespace

TEST_F(PathValidatorTest, ClosedFormGraspConfigurationsHoldTheObject)
{
    // Independent re-check of the fixture's closed form with forward kinematics: gripper = objectPose * grasp.
    KinematicsData data(*problem_->robot);
    for (const auto &p : {gantry::startPlacement(), gantry::goalPlacement(), gantry::placement(0.1, 0.4, -0.5)})
        for (const auto &g : {gantry::grasp(0.03, 0.1), gantry::grasp(-0.04, -0.15)})
        {
            forwardKinematics(*problem_->group, gantry::holding(p, g), data);
            double dt = 0, da = 0;
            poseDistance(gripperPose(*problem_->group, data), problem_->objectPose(p) * problem_->gripperInObject(g),
                         dt, da);
            EXPECT_LT(dt, 1e-12);
            EXPECT_LT(da, 1e-12);
        }
}

TEST_F(PathValidatorTest, ValidPickPlacePasses)
{
    const ManipulationPath path = gantry::pickPlace();
    const PathValidationReport r = validate(path);
    EXPECT_TRUE(r.valid) << all(r);
    EXPECT_TRUE(r.errors.empty()) << all(r);
    EXPECT_EQ(path.numRegrasps(), 0u);
    EXPECT_EQ(path.numTransfers(), 1u);
}

TEST_F(PathValidatorTest, ValidPathWithRegraspPasses)
{
    const ManipulationPath path = gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5));
    const PathValidationReport r = validate(path);
    EXPECT_TRUE(r.valid) << all(r);
    EXPECT_EQ(path.numRegrasps(), 1u);
    EXPECT_EQ(path.numTransfers(), 2u);
}

TEST_F(PathValidatorTest, EmptyPathIsRejected)
{
    const PathValidationReport r = validate(ManipulationPath());
    EXPECT_FALSE(r.valid);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "the path has no segment");
}

TEST_F(PathValidatorTest, ObjectMovedDuringTransitIsRejected)
{
    // The first transit is split in two, the second half with the bar 5 cm further: it teleports.
    ManipulationPath path = gantry::pickPlace();
    const auto &w = path.segments[0].waypoints;
    gantry::Placement moved = gantry::startPlacement();
    moved.x += 0.05;
    path.segments.insert(path.segments.begin() + 1, gantry::transit(moved, {w[1], w[2]}));
    path.segments[0].waypoints.pop_back();
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[0] (transit) -> segments[1] (transit)", "the object moves while nobody holds it",
                        "differs by 0.05 m"}),
              1)
        << all(r);
    // ... and the gripper then does not hold the bar where it (now) lies.
    EXPECT_EQ(count(r, {"segments[1] (transit) -> segments[2] (transfer) (grasp)", "does not hold the object"}), 1)
        << all(r);
}

TEST_F(PathValidatorTest, GraspChangedDuringTransferIsRejected)
{
    // The transfer is split in two, the second half with another grasp but the same robot motion.
    ManipulationPath path = gantry::pickPlace();
    auto &w = path.segments[1].waypoints;
    path.segments.insert(path.segments.begin() + 2, gantry::transfer(gantry::grasp(0.0, 0.1), {w[2], w[3]}));
    w.pop_back();
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[1] (transfer) -> segments[2] (transfer)", "the grasp changes without a release",
                        "differs by 0.03 m"}),
              1)
        << all(r);
}

TEST_F(PathValidatorTest, CollidingWaypointIsRejected)
{
    // The way home goes down into the pillar (centre (0.5, -0.5), top at z = 0.4).
    ManipulationPath path = gantry::pickPlace();
    auto &w = path.segments[2].waypoints;
    w.insert(w.end() - 1, gantry::q(0.5, -0.5, 0.3, 0.0));
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[2] motion waypoints[1] -> waypoints[2]: collision", "pillar"}), 1) << all(r);
    EXPECT_EQ(count(r, {"segments[2] motion waypoints[2] -> waypoints[3]: collision", "pillar"}), 1) << all(r);
    EXPECT_EQ(r.errors.size(), 2u) << all(r);
}

TEST_F(PathValidatorTest, CollisionBetweenWaypointsIsFoundAtTheResolution)
{
    // Both ends of waypoints[2] -> waypoints[3] are clear of the pillar; the 0.3 m straight motion crosses it.
    ManipulationPath path = gantry::pickPlace();
    const Eigen::VectorXd b = path.segments[2].waypoints[0];
    path.segments[2].waypoints = {b,
                                  gantry::lifted(b),
                                  gantry::q(0.35, -0.5, 0.3, 0.0),
                                  gantry::q(0.65, -0.5, 0.3, 0.0),
                                  gantry::q(0.65, -0.5, 0.5, 0.0),
                                  gantry::q(0.0, 0.0, 0.5, 0.0),
                                  gantry::home()};
    const PathValidationReport fine = validate(path);
    EXPECT_FALSE(fine.valid);
    ASSERT_EQ(fine.errors.size(), 1u) << all(fine);
    EXPECT_EQ(count(fine, {"segments[2] motion waypoints[2] -> waypoints[3]: collision", "pillar", "object at rest"}),
              1)
        << all(fine);
    // At a resolution coarser than the motion only its ends are checked: nothing is seen (that is what the
    // resolution means, so the default must be fine).
    PathValidatorOptions coarse;
    coarse.resolution = 0.5;
    EXPECT_TRUE(validate(path, coarse).valid);
}

TEST_F(PathValidatorTest, GapBetweenSegmentsIsRejected)
{
    ManipulationPath path = gantry::pickPlace();
    path.segments[1].waypoints[0][0] += 0.01;
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"gap between segments[0] and segments[1]", "segments[0].waypoints[2]",
                        "segments[1].waypoints[0]", "differ by 0.01 at joint 'x'"}),
              1)
        << all(r);
}

TEST_F(PathValidatorTest, WrongStartIsRejected)
{
    ManipulationPath path = gantry::pickPlace();
    path.segments[0].waypoints[0][1] = 0.2;
    PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[0].waypoints[0]: the robot is not at start.robot", "joint 'y' = 0.2, expected 0"}), 1)
        << all(r);
    EXPECT_EQ(r.errors.size(), 1u) << all(r);

    // The object at another place than problem.start.object (the path is otherwise consistent).
    gantry::Placement elsewhere = gantry::placement(-0.3, -0.1, 0.0);
    const gantry::Grasp g = gantry::grasp(0.03, 0.1);
    path = gantry::pickPlace(g);
    path.segments[0].placement = elsewhere;
    path.segments[0].waypoints = {gantry::home(), gantry::lifted(gantry::holding(elsewhere, g)),
                                  gantry::holding(elsewhere, g)};
    path.segments[1].waypoints[0] = gantry::holding(elsewhere, g);
    path.segments[1].waypoints[1] = gantry::lifted(gantry::holding(elsewhere, g));
    r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[0].waypoints[0]: the object is not at start.object", "differs by 0.1 m"}), 1)
        << all(r);
    EXPECT_EQ(r.errors.size(), 1u) << all(r);
}

TEST_F(PathValidatorTest, WrongGoalIsRejected)
{
    ManipulationPath path = gantry::pickPlace();
    path.segments[2].waypoints.back()[3] = 0.5;
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[2].waypoints[2]: the robot is not at goal.robot", "joint 'yaw' = 0.5"}), 1) << all(r);
    EXPECT_EQ(r.errors.size(), 1u) << all(r);

    // Ending with the bar still in the gripper above the table: the object is not at the goal placement.
    ManipulationPath carried = gantry::pickPlace();
    carried.segments.pop_back();
    auto &w = carried.segments[1].waypoints;
    w.push_back(gantry::lifted(w.back()));
    w.push_back(gantry::home());
    const PathValidationReport r2 = validate(carried);
    EXPECT_EQ(count(r2, {"segments[1].waypoints[5]: the object is not at goal.object"}), 1) << all(r2);
}

TEST_F(PathValidatorTest, GraspOutsideItsClassIsRejected)
{
    // slide = 0.1 is outside [-0.06, 0.06]; the configurations are consistent with it, so that is the only error.
    const ManipulationPath path = gantry::pickPlace(gantry::grasp(0.1, 0.1));
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    ASSERT_EQ(r.errors.size(), 1u) << all(r);
    EXPECT_EQ(count(r, {"segments[1].grasp: class 'top'", "is outside its class: slide = 0.1 not in [-0.06, 0.06]"}), 1)
        << all(r);
}

TEST_F(PathValidatorTest, PlacementOutsideItsRegionIsRejected)
{
    // The bar is put down at x = 0.7 (region: x in [-0.6, 0.6]) and regrasped there: the only error.
    const ManipulationPath path = gantry::withRegrasp(gantry::placement(0.7, 0.3, 0.0));
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    ASSERT_EQ(r.errors.size(), 1u) << all(r);
    EXPECT_EQ(count(r, {"segments[2].placement: region 'table' (x, y, theta) = (0.7, 0.3, 0) is outside its region",
                        "x in [-0.6, 0.6]"}),
              1)
        << all(r);
}

TEST_F(PathValidatorTest, GripperNotAtTheGraspIsRejected)
{
    // The transfer claims grasp slide = 0 but the robot configurations are those of slide = 0.03.
    ManipulationPath path = gantry::pickPlace(gantry::grasp(0.03, 0.1));
    path.segments[1].grasp = gantry::grasp(0.0, 0.1);
    const PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[0] (transit) -> segments[1] (transfer) (grasp): at segments[1].waypoints[0]",
                        "does not hold the object where it lies", "differs by 0.03 m"}),
              1)
        << all(r);
    EXPECT_EQ(count(r, {"segments[1] (transfer) -> segments[2] (transit) (release)"}), 1) << all(r);
}

TEST_F(PathValidatorTest, JointLimitsAndBadValuesAreRejected)
{
    ManipulationPath path = gantry::pickPlace();
    path.segments[2].waypoints[1][2] = 0.65;  // z in [0, 0.6]
    PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[2].waypoints[1]: joint 'z' = 0.65 outside its limits [0, 0.6]"}), 1) << all(r);

    path = gantry::pickPlace();
    path.segments[1].waypoints[1][0] = std::numeric_limits<double>::quiet_NaN();
    r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[1].waypoints[1]: values", "are not finite"}), 1) << all(r);

    path = gantry::pickPlace();
    path.segments[0].waypoints[1] = Eigen::Vector3d(0, 0, 0.3);
    r = validate(path);
    EXPECT_EQ(count(r, {"segments[0].waypoints[1]: 3 joint values, the group has 4"}), 1) << all(r);

    path = gantry::pickPlace();
    path.segments[1].grasp.graspClass = 3;
    path.segments[2].placement.region = -1;
    r = validate(path);
    EXPECT_EQ(count(r, {"segments[1].grasp: class index 3 does not exist"}), 1) << all(r);
    EXPECT_EQ(count(r, {"segments[2].placement: region index -1 does not exist"}), 1) << all(r);
}

TEST_F(PathValidatorTest, MotionTooLongToCheckIsReportedNotChecked)
{
    // A waypoint at 1e10 m (outside the limits, reported) must not make the validator sample 2e12 states.
    ManipulationPath path = gantry::pickPlace();
    path.segments[0].waypoints[1][1] = 1e10;
    PathValidationReport r = validate(path);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(count(r, {"segments[0].waypoints[1]: joint 'y' = 1e+10 outside its limits"}), 1) << all(r);
    EXPECT_EQ(count(r, {"segments[0] motion waypoints[0] -> waypoints[1]: 1e+10 long, more than 1000000 states at "
                        "resolution 0.005: not checked for collisions"}),
              1)
        << all(r);
    EXPECT_EQ(count(r, {"segments[0] motion waypoints[1] -> waypoints[2]", "not checked"}), 1) << all(r);
    // The same cap at a finer resolution: a valid path's 0.3 m motions are 3e6 states at 1e-7.
    PathValidatorOptions fine;
    fine.resolution = 1e-7;
    r = validate(gantry::pickPlace(), fine);
    EXPECT_FALSE(r.valid);
    EXPECT_GT(count(r, {"states at resolution 1e-07: not checked for collisions"}), 0) << all(r);
}

TEST_F(PathValidatorTest, BadOptionsThrow)
{
    PathValidatorOptions o;
    o.resolution = 0.0;
    EXPECT_THROW(validate(gantry::pickPlace(), o), Exception);
    ManipulationProblem unfinalized;
    EXPECT_THROW(validatePath(unfinalized, gantry::pickPlace()), Exception);
}
