// SPDX-License-Identifier: BSD-3-Clause
// The public problem suite (problems/suite, README there): every problem loads with a valid start and goal; each
// solvable one has a solution (found by the planner, stored in tests/resources/paths/suite) that the independent
// validator accepts; and the structural claims of the README hold: which grasps work where (IK and collisions),
// why a regrasp is needed, which passages are narrow, and, by a closed-form reach bound, why the infeasible
// problem is infeasible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/problem/Diagnostics.h"
#include "scenes/scene_probe.h"
#include "test_util.h"

using namespace ompl_manip;
using namespace ompl_manip_test;
namespace fs = std::filesystem;

namespace
{
    /** The suite's problems (folder name = file stem) and, for the halves of mobile_rack_passage, their folder. */
    const std::vector<std::string> kProblems = {"ur5_shelf",         "ur3_bins",          "iiwa_turnover",
                                                "hpp_wall_window",   "mobile_far_tables", "mobile_rack_passage",
                                                "scara_offset_axis", "ur3_out_of_reach"};
    const std::vector<std::string> kHalves = {"mobile_rack_passage_pull", "mobile_rack_passage_pass"};

    std::string suiteFile(const std::string &name)
    {
        const std::string folder = name.rfind("mobile_rack_passage", 0) == 0 ? "mobile_rack_passage" : name;
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/suite/" + folder + "/" + name + ".yaml";
    }

    bool usesSharedData(const std::string &name)
    {
        return name != "scara_offset_axis";
    }

    /** Skips the test (with a message) when the shared robot data is absent. */
#define SUITE_REQUIRE_DATA(name)              \
    do                                        \
    {                                         \
        if (usesSharedData(name))             \
            OMPL_MANIP_REQUIRE_SHARED_DATA(); \
    } while (0)

    /** A closed-form bound of an arm's reach: the gripper frame is at most \e reach from \e shoulder, the origin of
        the frame of the first chain joint whose name is \e firstJoint (fixed in the world for every configuration
        of the variables from that joint on), for a chain of revolute (and fixed) joints: the sum of the lengths of
        the joint origins after it, plus the gripper offset's (triangle inequality; rotations keep lengths). */
    struct ReachBound
    {
        Eigen::Vector3d shoulder;
        double reach{0.0};
    };

    ReachBound reachBound(const ManipulationProblem &pb, const std::string &firstJoint)
    {
        const PlanningGroup &g = *pb.group;
        const RobotModel &m = g.model();
        std::vector<int> chain;
        for (int l = g.tipLink(); l != g.baseLink(); l = m.joints()[m.links()[l].parentJoint].parentLink)
            chain.push_back(m.links()[l].parentJoint);
        std::reverse(chain.begin(), chain.end());
        const auto first = std::find(chain.begin(), chain.end(), m.jointIndex(firstJoint));
        EXPECT_NE(first, chain.end()) << firstJoint << " is not on the chain";
        ReachBound b;
        for (auto it = first + 1; it != chain.end(); ++it)
        {
            const Joint &j = m.joints()[*it];
            EXPECT_TRUE(j.type == Joint::Type::Revolute || j.type == Joint::Type::Fixed) << j.name;
            b.reach += j.origin.translation().norm();
        }
        b.reach += g.tipOffset().translation().norm();
        KinematicsData kd(m);
        forwardKinematics(g, pb.start.robot, kd);
        b.shoulder = kd.jointFrames[*first].translation();
        return b;
    }

    /** Largest distance of the object's frame from the gripper frame over a grasp class: the base translation plus
        the largest value of each translation parameter. */
    double graspReach(const GraspClass &c)
    {
        double r = c.base.translation().norm();
        for (const GraspParameter &p : c.params)
            if (p.kind == GraspParameter::Kind::Translation)
                r += std::max(std::abs(p.lower), std::abs(p.upper));
        return r;
    }

    /** Smallest distance from \e point to the object's frame over every placement of region \e r: the distance to
        the rectangle (at the clearance height, in the support frame) minus the stable pose's offset. */
    double nearestPlacement(const PlacementRegion &r, const Eigen::Vector3d &point)
    {
        const Eigen::Vector3d p = r.support.inverse() * point;
        const Eigen::Vector3d nearest(std::clamp(p.x(), r.xMin, r.xMax), std::clamp(p.y(), r.yMin, r.yMax),
                                      r.clearance);
        return (p - nearest).norm() - r.stable.translation().norm();
    }

    /** Counts, for each grasp of \e grasps (random in their classes), the collision-free IK solutions at the start
        and at the goal placement. */
    struct StartGoalReach
    {
        int atStart{0}, atGoal{0}, atBoth{0};
    };

    StartGoalReach graspsAtStartAndGoal(SceneProbe &probe, int samples, int attempts)
    {
        const ManipulationProblem &pb = *probe.problem;
        StartGoalReach r;
        Eigen::VectorXd q;
        for (int i = 0; i < samples; ++i)
        {
            const Grasp g = probe.randomGrasp();
            bool s = false, e = false;
            for (int a = 0; a < attempts && !s; ++a)
                s = probe.graspAt(pb.start.object, g, a == 0 ? pb.start.robot : probe.randomConfiguration(), q);
            for (int a = 0; a < attempts && !e; ++a)
                e = probe.graspAt(pb.goal.object, g, a == 0 ? pb.goal.robot : probe.randomConfiguration(), q);
            r.atStart += s ? 1 : 0;
            r.atGoal += e ? 1 : 0;
            r.atBoth += s && e ? 1 : 0;
        }
        return r;
    }

    std::string storedPath(const std::string &name)
    {
        return ompl_manip_test::resource("paths/suite/" + name + ".path.json");
    }
}  // namespace

TEST(Suite, EveryProblemLoadsWithAValidStartAndGoal)
{
    std::vector<std::string> all = kProblems;
    all.insert(all.end(), kHalves.begin(), kHalves.end());
    for (const std::string &name : all)
    {
        SCOPED_TRACE(name);
        SUITE_REQUIRE_DATA(name);
        SceneProbe probe(suiteFile(name));
        EXPECT_EQ(probe.problem->name, name);
        expectValidStartGoal(probe);
        // The authoring check agrees: nothing to explain at either end.
        EXPECT_TRUE(explainInvalidEnd(*probe.problem, false).empty());
        EXPECT_TRUE(explainInvalidEnd(*probe.problem, true).empty());
    }
    EXPECT_GE(kProblems.size(), 8u);
}

TEST(Suite, SomeGraspIsReachableAtEachEndOfEachFeasibleProblem)
{
    // IK + collision-free with the object at rest: at the start and at the goal placement (not necessarily the same
    // grasp: the problems that need a regrasp show below that no grasp works at both).
    for (const std::string &name : kProblems)
    {
        if (name == "ur3_out_of_reach")
            continue;
        SCOPED_TRACE(name);
        SUITE_REQUIRE_DATA(name);
        SceneProbe probe(suiteFile(name));
        const ManipulationProblem &pb = *probe.problem;
        for (const ProblemState *end : {&pb.start, &pb.goal})
        {
            bool found = false;
            Eigen::VectorXd q;
            for (int i = 0; i < 80 && !found; ++i)
            {
                const Grasp g = probe.randomGrasp();
                for (int a = 0; a < 5 && !found; ++a)
                    found = probe.graspAt(end->object, g, a == 0 ? end->robot : probe.randomConfiguration(), q);
            }
            EXPECT_TRUE(found) << (end == &pb.start ? "start" : "goal");
        }
    }
}

TEST(Suite, StoredSolutionsAreAcceptedByTheValidator)
{
    // Solutions the planner found (seed 1, or 2 for hpp_wall_window), kept as files: the problems are solvable.
    struct Expect
    {
        std::string name;
        unsigned int minRegrasps;
    };
    const std::vector<Expect> expected = {{"ur5_shelf", 0},
                                          {"ur3_bins", 0},
                                          {"iiwa_turnover", 1},
                                          {"hpp_wall_window", 0},
                                          {"mobile_far_tables", 0},
                                          {"mobile_rack_passage", 0},
                                          {"scara_offset_axis", 1},
                                          {"mobile_rack_passage_pull", 0},
                                          {"mobile_rack_passage_pass", 0}};
    for (const Expect &e : expected)
    {
        SCOPED_TRACE(e.name);
        SUITE_REQUIRE_DATA(e.name);
        const ManipulationProblem::Ptr pb = loadProblem(suiteFile(e.name));
        const ManipulationPath path = readPathJson(*pb, storedPath(e.name));
        const PathValidationReport report = validatePath(*pb, path);
        EXPECT_TRUE(report.valid) << errors(report);
        EXPECT_GE(path.numRegrasps(), e.minRegrasps);
    }
}

// ------------------------------------------------------------------------------------------------------- ur5_shelf

TEST(SuiteUr5Shelf, OnlySideGraspsFitInTheShelf)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe(suiteFile("ur5_shelf"));
    const ManipulationProblem &pb = *probe.problem;
    const int shelf = regionIndex(pb, "shelf"), top = graspIndex(pb, "top"), side = graspIndex(pb, "side");
    // Top grasps in the shelf: whatever IK finds collides (the wrist does not fit between the box and the board
    // above it), over random placements of the region and several IK starts each.
    Eigen::VectorXd q;
    Grasp g;
    int sideFree = 0;
    for (int i = 0; i < 20; ++i)
    {
        const PlacementRegion &r = pb.placements[shelf];
        const Placement p =
            placement(shelf, probe.rng().uniformReal(r.xMin, r.xMax), probe.rng().uniformReal(r.yMin, r.yMax),
                      probe.rng().uniformReal(r.thetaMin, r.thetaMax));
        for (int a = 0; a < 4; ++a)
        {
            EXPECT_FALSE(probe.graspAt(p, probe.randomGrasp(top), probe.randomConfiguration(), q))
                << "a top grasp fits in the shelf";
        }
        sideFree += probe.someGraspAt(p, 4, q, g, side, nullptr) ? 1 : 0;
    }
    EXPECT_GT(sideFree, 0) << "no side grasp fits in the shelf";
    // Both kinds work on the table at the start.
    EXPECT_TRUE(probe.someGraspAt(pb.start.object, 20, q, g, top));
    EXPECT_TRUE(probe.someGraspAt(pb.start.object, 20, q, g, side));
}

// ------------------------------------------------------------------------------------------------------- ur3_bins

TEST(SuiteUr3Bins, OneGraspWorksAtTheStartAndTheGoal)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe(suiteFile("ur3_bins"));
    const StartGoalReach r = graspsAtStartAndGoal(probe, 20, 3);
    EXPECT_GT(r.atBoth, 0);
    // The bins' walls are higher than the cube: it cannot slide out, it is lifted over them.
    const ManipulationProblem &pb = *probe.problem;
    Placement out = pb.start.object;
    const PlacementRegion &region = pb.placements[out.region];
    Pose slid = pb.objectPose(out);
    slid.translation().x() += region.xMax - out.x + 0.04;  // against the wall on +x
    EXPECT_FALSE(probe.freeAtRestPose(pb.start.robot, slid));
}

// ---------------------------------------------------------------------------------------------------- iiwa_turnover

TEST(SuiteIiwaTurnover, TheToolIsARobotLinkAndNoGraspWorksAtBothEnds)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe(suiteFile("iiwa_turnover"));
    const ManipulationProblem &pb = *probe.problem;
    const int gripper = pb.robot->linkIndex("gripper");
    EXPECT_EQ(pb.robot->links()[gripper].collisions.size(), 3u);
    EXPECT_TRUE(pb.robot->isDescendant(gripper, pb.robot->linkIndex("lbr_iiwa_link_7")));
    EXPECT_TRUE(pb.group->isGripperLink(gripper));
    EXPECT_EQ(pb.group->dimension(), 7u);
    // The end resting on the table cannot be grasped: end a works only at the start, end b only at the goal.
    const StartGoalReach r = graspsAtStartAndGoal(probe, 24, 3);
    EXPECT_GT(r.atStart, 0);
    EXPECT_GT(r.atGoal, 0);
    EXPECT_EQ(r.atBoth, 0);
    // Independently of IK: a grasp of the end on the table approaches upwards, from under the table: the palm
    // (0.07 m behind the gripper frame along the approach) is under the table top (z = 0).
    for (const char *name : {"end_a", "end_b"})
    {
        const bool a = std::string(name) == "end_a";
        const Pose object = pb.objectPose(a ? pb.goal.object : pb.start.object);
        const Pose gripperFrame = object * pb.gripperInObject(grasp(graspIndex(pb, name), {0.0}));
        EXPECT_GT(gripperFrame.linear()(2, 2), 0.99) << name;
        EXPECT_LT((gripperFrame * Eigen::Vector3d(0, 0, -0.07)).z(), 0.0) << name;
    }
    // On the pedestal both ends are free.
    Eigen::VectorXd q;
    Grasp g;
    const Placement lying = placement(regionIndex(pb, "pedestal"), 0.0, 0.0, 0.0);
    EXPECT_TRUE(probe.someGraspAt(lying, 20, q, g, graspIndex(pb, "end_a")));
    EXPECT_TRUE(probe.someGraspAt(lying, 20, q, g, graspIndex(pb, "end_b")));
}

// -------------------------------------------------------------------------------------------------- hpp_wall_window

TEST(SuiteHppWallWindow, TheBoxGoesThroughTheWindowOnly)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe(suiteFile("hpp_wall_window"));
    const ManipulationProblem &pb = *probe.problem;
    // The box, lying as at the goal, collides with the wall everywhere in the wall's plane (x = 0.27) except in the
    // window (y in [-0.2, 0.2], z in [0.375, 0.575]).
    int inWindow = 0, freeInWindow = 0;
    const Pose goal = pb.objectPose(pb.goal.object);
    for (int i = 0; i < 300; ++i)
    {
        Pose p = goal;
        p.translation() = Eigen::Vector3d(0.27, probe.rng().uniformReal(-0.6, 0.6), probe.rng().uniformReal(0.1, 0.9));
        const bool window = std::abs(p.translation().y()) < 0.2 - 0.045 && p.translation().z() > 0.375 + 0.045 &&
                            p.translation().z() < 0.575 - 0.045;
        const bool wall = std::abs(p.translation().y()) > 0.2 + 0.045 || p.translation().z() < 0.375 - 0.045 ||
                          p.translation().z() > 0.575 + 0.045;
        const bool free = probe.freeAtRestPose(pb.start.robot, p);
        if (wall)
        {
            EXPECT_FALSE(free) << toString(p);
        }
        if (window)
        {
            ++inWindow;
            freeInWindow += free ? 1 : 0;
        }
    }
    EXPECT_GT(inWindow, 0);
    EXPECT_EQ(freeInWindow, inWindow);
    // Its end b faces the robot at both tables: one grasp of it works at the start and the goal.
    EXPECT_GT(graspsAtStartAndGoal(probe, 10, 4).atBoth, 0);
}

// ------------------------------------------------------------------------------------------- the mobile manipulator

TEST(SuiteMobile, TheUr5OnAPlanarBaseFromTheProjectsSrdf)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const ManipulationProblem::Ptr pb = loadProblem(suiteFile("mobile_far_tables"));
    const PlanningGroup &g = *pb->group;
    EXPECT_EQ(g.variableNames(),
              (std::vector<std::string>{"base/x", "base/y", "base/theta", "shoulder_pan_joint", "shoulder_lift_joint",
                                        "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}));
    EXPECT_EQ(pb->robot->links()[0].name, "odom");
    EXPECT_EQ(pb->robot->sourceFile(), sharedData() + "/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf");
    // joint_limits bound the planar joint.
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_TRUE(g.bounded(i)) << i;
    EXPECT_EQ(g.upperBounds()[0], 2.5);
    // The cart moves with the base: at base (1, 2, pi/2) its centre is 0.15 m behind base_link, at (1, 1.85).
    KinematicsData kd(g.model());
    Eigen::VectorXd q = pb->start.robot;
    q.head<3>() << 1.0, 2.0, M_PI / 2;
    forwardKinematics(g, q, kd);
    const Pose cart = kd.linkPoses[pb->robot->linkIndex("cart")];
    const Eigen::Vector3d centre = cart * Eigen::Vector3d(-0.15, 0, -0.22);
    EXPECT_LT((centre - Eigen::Vector3d(1.0, 1.85, 0.23)).norm(), 1e-9);
    // The tables are farther apart than the arm reaches from any one base position: the base must drive.
    const ReachBound arm = reachBound(*pb, "shoulder_pan_joint");
    const double grasp = graspReach(pb->grasps[0]);
    const Eigen::Vector3d a = pb->objectPose(pb->start.object).translation();
    const Eigen::Vector3d b = pb->objectPose(pb->goal.object).translation();
    forwardKinematics(g, pb->start.robot, kd);  // the configuration reachBound() used
    const double shoulderRadius = (arm.shoulder - kd.jointFrames[pb->robot->jointIndex("base/theta")].translation())
                                      .head<2>()
                                      .norm();  // the shoulder's distance from the base's vertical axis
    EXPECT_GT((a - b).norm(), 2 * (arm.reach + grasp + shoulderRadius));
}

TEST(SuiteMobileRackPassage, TheBarOnlySlidesOutOfTheRackAndGoesThroughTheDoorLengthwise)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe(suiteFile("mobile_rack_passage"));
    const ManipulationProblem &pb = *probe.problem;
    const Pose start = pb.objectPose(pb.start.object);
    // In the tunnel the bar can neither be lifted (the roof) nor turned (its sides) ...
    for (double dz : {0.02, 0.03, 0.05})  // 0.018 m between the bar (at rest) and the roof
    {
        Pose p = start;
        p.translation().z() += dz;
        EXPECT_FALSE(probe.freeAtRestPose(pb.start.robot, p)) << "lifted by " << dz;
    }
    for (double yaw : {-0.2, -0.05, 0.05, 0.2})
    {
        Pose p = start;
        p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * p.linear();
        EXPECT_FALSE(probe.freeAtRestPose(pb.start.robot, p)) << "turned by " << yaw;
    }
    // ... so its region only slides it along the tunnel.
    const PlacementRegion &rack = pb.placements[regionIndex(pb, "rack")];
    EXPECT_EQ(rack.yMin, rack.yMax);
    EXPECT_EQ(rack.thetaMin, rack.thetaMax);
    // Along the wall (heading within 0.05 rad of the wall's direction y), the 1 m bar centred anywhere in the
    // door (wall plane x = 0.5, door y in [-0.45, 0.45]) hits the wall: it must point through the door.
    int across = 0;
    for (int i = 0; i < 300; ++i)
    {
        const double yaw = M_PI / 2 + probe.rng().uniformReal(-0.05, 0.05) + (probe.rng().uniformBool() ? 0 : M_PI);
        Pose p = Pose::Identity();
        p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        p.translation() = Eigen::Vector3d(0.5, probe.rng().uniformReal(-0.45, 0.45), probe.rng().uniformReal(0.1, 1.9));
        EXPECT_FALSE(probe.freeAtRestPose(pb.goal.robot, p)) << toString(p);
        ++across;
    }
    EXPECT_EQ(across, 300);
    Pose through = Pose::Identity();
    through.translation() = Eigen::Vector3d(0.5, 0.0, 1.0);
    EXPECT_TRUE(probe.freeAtRestPose(pb.goal.robot, through));
    // The cart (0.5 m wide) fits the door.
    Eigen::VectorXd atDoor = pb.goal.robot;
    atDoor[0] = 0.5;
    EXPECT_TRUE(probe.freeAbsent(atDoor));
}

// ---------------------------------------------------------------------------------------------- scara_offset_axis

TEST(SuiteScaraOffsetAxis, TheGraspTurnsAboutAnAxisOffTheToolFrameAndNeedsARegrasp)
{
    SceneProbe probe(suiteFile("scara_offset_axis"));
    const ManipulationProblem &pb = *probe.problem;
    // Every grasp puts the tool frame 0.12 m from the cylinder's axis, its x axis pointing at the axis.
    for (int i = 0; i < 50; ++i)
    {
        const Grasp g = probe.randomGrasp();
        const Pose t = pb.gripperInObject(g);
        EXPECT_NEAR(t.translation().head<2>().norm(), 0.12, 1e-12);
        const Eigen::Vector3d towardsAxis = -t.translation();
        EXPECT_NEAR(towardsAxis.head<2>().normalized().dot((t.linear().col(0)).head<2>()), 1.0, 1e-12);
    }
    // The wall at the start and the board at the goal leave no grasp that works at both (theta = 0 at both).
    const StartGoalReach r = graspsAtStartAndGoal(probe, 40, 3);
    EXPECT_GT(r.atStart, 0);
    EXPECT_GT(r.atGoal, 0);
    EXPECT_EQ(r.atBoth, 0);
    // The safety-zone volume is ignored; without that, the start configuration is in collision with it.
    EXPECT_TRUE(pb.robot->links()[pb.robot->linkIndex("safety_zone")].collisions.empty());
    std::ifstream in(suiteFile("scara_offset_axis"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string urdf = fs::path(suiteFile("scara_offset_axis")).parent_path() / "scara_side_hand.urdf";
    const std::string urdfKey = "urdf: scara_side_hand.urdf", ignoreKey = "  ignore_collisions: [safety_zone]\n";
    text.replace(text.find(urdfKey), urdfKey.size(), "urdf: " + urdf);
    text.replace(text.find(ignoreKey), ignoreKey.size(), "");
    const fs::path tmp = fs::temp_directory_path() / "ompl_manip_suite_scara_no_ignore.yaml";
    std::ofstream(tmp) << text;
    const ManipulationProblem::Ptr raw = loadProblem(tmp.string());
    fs::remove(tmp);
    bool zone = false;
    for (const std::string &reason : explainInvalidEnd(*raw, false))
        zone = zone || reason.find("'safety_zone'") != std::string::npos;
    EXPECT_TRUE(zone);
}

// ----------------------------------------------------------------------------------------------- ur3_out_of_reach

TEST(SuiteUr3OutOfReach, TheGoalIsBeyondTheArmsReach)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const ManipulationProblem::Ptr pb = loadProblem(suiteFile("ur3_out_of_reach"));
    const ReachBound arm = reachBound(*pb, "shoulder_pan_joint");
    EXPECT_NEAR(arm.reach, 0.9014, 5e-4);  // the README's figure
    const double grasp = graspReach(pb->grasps[0]);
    const double nearest = nearestPlacement(pb->placements[pb->goal.object.region], arm.shoulder);
    // Every placement of the goal region is farther than any gripper frame can hold the cube: no configuration
    // grasps the cube there, so no path ends there.
    EXPECT_GT(nearest, arm.reach + grasp + 0.05);
    // The bound is a bound: sampled configurations never exceed it.
    SceneProbe probe(suiteFile("ur3_out_of_reach"));
    KinematicsData kd(pb->group->model());
    double farthest = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
        forwardKinematics(*pb->group, probe.randomConfiguration(), kd);
        farthest = std::max(farthest, (gripperPose(*pb->group, kd).translation() - arm.shoulder).norm());
    }
    EXPECT_LE(farthest, arm.reach + 1e-9);
    EXPECT_GT(farthest, 0.5 * arm.reach);
    // The start is reachable: only the goal is out of reach.
    Eigen::VectorXd q;
    Grasp g;
    EXPECT_TRUE(probe.someGraspAt(pb->start.object, 10, q, g));
}

// The approach variants (problems/suite/README.md, "Approach motions"): each NAME_approach.yaml is NAME.yaml with
// approach motions on every grasp class and, where its header says so, a lift on every region; nothing else differs
// (the same grasps, regions, start and goal), so their measurements compare the same problem with and without them.
TEST(ApproachVariants, DifferFromTheirProblemOnlyByTheirApproachMotions)
{
    struct Variant
    {
        std::string folder, name;
        /** The regions without a lift (every other region has one), or "*" when none has. */
        std::vector<std::string> unlifted;
        bool sharedData;
    };
    const std::string root = std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/";
    const std::vector<Variant> variants = {{"cage", "cage", {"*"}, false},
                                           {"mobm", "mobm", {"*"}, false},
                                           {"robr", "robr", {"*"}, false},
                                           {"ur5", "ur5", {}, true},
                                           {"suite/ur3_bins", "ur3_bins", {}, true},
                                           {"suite/ur5_shelf", "ur5_shelf", {}, true},
                                           {"suite/mobile_far_tables", "mobile_far_tables", {}, true},
                                           {"suite/iiwa_turnover", "iiwa_turnover", {}, true},
                                           {"suite/scara_offset_axis", "scara_offset_axis", {}, false},
                                           {"suite/mobile_rack_passage", "mobile_rack_passage", {"rack"}, true}};
    for (const Variant &v : variants)
    {
        SCOPED_TRACE(v.name);
        if (v.sharedData && !haveSharedData())
        {
            std::cout << "[ skipped  ] " << v.name << ": shared robot data not found at " << sharedData() << "\n";
            continue;
        }
        const ManipulationProblem::Ptr base = loadProblem(root + v.folder + "/" + v.name + ".yaml");
        const ManipulationProblem::Ptr with = loadProblem(root + v.folder + "/" + v.name + "_approach.yaml");
        EXPECT_EQ(with->name, v.name + "_approach");
        EXPECT_FALSE(base->asksForApproachMotions());
        EXPECT_TRUE(with->asksForApproachMotions());
        ASSERT_EQ(with->grasps.size(), base->grasps.size());
        for (std::size_t i = 0; i < base->grasps.size(); ++i)
        {
            EXPECT_EQ(with->grasps[i].name, base->grasps[i].name);
            EXPECT_TRUE(with->grasps[i].base.isApprox(base->grasps[i].base, 1e-12));
            EXPECT_EQ(with->grasps[i].params.size(), base->grasps[i].params.size());
            EXPECT_TRUE(with->grasps[i].approach.has_value()) << with->grasps[i].name;
        }
        ASSERT_EQ(with->placements.size(), base->placements.size());
        for (std::size_t i = 0; i < base->placements.size(); ++i)
        {
            const PlacementRegion &a = base->placements[i], &b = with->placements[i];
            EXPECT_EQ(b.name, a.name);
            EXPECT_TRUE(b.support.isApprox(a.support, 1e-12));
            EXPECT_EQ(b.xMin, a.xMin);
            EXPECT_EQ(b.xMax, a.xMax);
            EXPECT_EQ(b.thetaMin, a.thetaMin);
            EXPECT_EQ(b.thetaMax, a.thetaMax);
            const bool unlifted = v.unlifted == std::vector<std::string>{"*"} ||
                                  std::find(v.unlifted.begin(), v.unlifted.end(), b.name) != v.unlifted.end();
            EXPECT_EQ(b.hasLift(), !unlifted) << b.name;
        }
        EXPECT_EQ(with->start.robot, base->start.robot);
        EXPECT_EQ(with->goal.robot, base->goal.robot);
        EXPECT_EQ(with->start.object.region, base->start.object.region);
        EXPECT_EQ(with->goal.object.region, base->goal.object.region);
        EXPECT_EQ(with->robot->numVariables(), base->robot->numVariables());
    }
}
