// SPDX-License-Identifier: BSD-3-Clause
// The paper's problems (Cage, MobM, RoBr) and the UR5 pick-and-place under problems/: each loads, its start and
// goal are valid, it is solvable in principle (grasps reachable with IK and collision-free at the start, goal
// and intermediate placements), and it needs what the paper says (checked by sampling with IK and collisions).
#include <gtest/gtest.h>

#include <cmath>

#include "scenes/scene_probe.h"
#include "test_util.h"

using namespace ompl_manip;

using namespace ompl_manip_test;

// ----------------------------------------------------------------------------------------------------------- Cage

TEST(CageScene, StartAndGoalValid)
{
    SceneProbe probe("cage");
    expectValidStartGoal(probe);
    EXPECT_EQ(probe.group().dimension(), 6u);
    // The arm returns home.
    EXPECT_TRUE(probe.problem->start.robot.isApprox(probe.problem->goal.robot));
}

TEST(CageScene, BarCannotBeLiftedOrTurnedInsideTheCage)
{
    SceneProbe probe("cage");
    const ManipulationProblem &pb = *probe.problem;
    const Eigen::VectorXd home = pb.start.robot;
    const Pose start = pb.objectPose(pb.start.object);
    // Lifted vertically by any height that brings its top to the roof (0.2 m), the bar hits the roof: the
    // vertical lift of the start placement is not collision-free whatever the grasp.
    for (double dz = 0.16; dz <= 0.22; dz += 0.01)
    {
        Pose lifted = start;
        lifted.translation().z() += dz;
        CollisionReport report;
        EXPECT_FALSE(probe.freeAtRestPose(home, lifted, &report)) << "bar lifted by " << dz << " m is free";
    }
    // It cannot be turned about the vertical (to line up with the slot) inside the 0.2 m wide cage.
    for (double dtheta : {-1.5707963, -0.8, -0.35, 0.35, 0.8})
    {
        Placement p = pb.start.object;
        p.theta += dtheta;
        EXPECT_FALSE(probe.freeAtRest(home, p)) << "bar turned by " << dtheta << " rad is free";
    }
    // Every grasp reachable at the start placement goes through the roof slot (y in [0.10, 0.25]): the hand can
    // only push the bar by sliding it in its jaws, a little at a time.
    int reachable = 0;
    Eigen::VectorXd q;
    for (int i = 0; i < 60; ++i)
    {
        const Grasp g = probe.randomGrasp();
        if (!probe.graspAt(pb.start.object, g, home, q))
            continue;
        ++reachable;
        const Pose gripper = start * pb.gripperInObject(g);
        EXPECT_GT(gripper.translation().y(), 0.10);
        EXPECT_LT(gripper.translation().y(), 0.25);
        // ... and lifting it from there collides (the bar with the roof).
        Pose lifted = start;
        lifted.translation().z() += 0.18;
        EXPECT_FALSE(probe.freeAtRestPose(q, lifted));
    }
    EXPECT_GT(reachable, 0) << "no grasp of the bar is reachable through the slot";
}

TEST(CageScene, BarCanBeSlidOutAndCarriedToTheGoal)
{
    SceneProbe probe("cage");
    const ManipulationProblem &pb = *probe.problem;
    // Placements along the way out (the bar slides along -y on the floor out of the open side): the bar is free
    // and some grasp is reachable and collision-free at each; inside the cage only through the slot.
    Eigen::VectorXd q;
    Grasp g;
    for (double y : {0.38, 0.30, 0.22, 0.14, 0.06, -0.02, -0.10, -0.20, -0.32})
    {
        const Placement p = placement(pb.start.object.region, 0.6, y, pb.start.object.theta);
        EXPECT_TRUE(probe.freeAtRestPose(pb.start.robot, pb.objectPose(p))) << "bar at y = " << y << " collides";
        EXPECT_TRUE(probe.someGraspAt(p, 60, q, g)) << "no reachable grasp with the bar at y = " << y;
    }
    EXPECT_TRUE(probe.someGraspAt(pb.goal.object, 30, q, g)) << "goal placement not reachable";
}

// ----------------------------------------------------------------------------------------------------------- MobM

TEST(MobMScene, StartAndGoalValid)
{
    SceneProbe probe("mobm");
    expectValidStartGoal(probe);
    EXPECT_GE(probe.group().dimension(), 9u);
    // Start on one side of the wall (x < 0), goal on the other.
    EXPECT_LT(probe.problem->objectPose(probe.problem->start.object).translation().x(), -0.5);
    EXPECT_GT(probe.problem->objectPose(probe.problem->goal.object).translation().x(), 0.5);
}

TEST(MobMScene, FrameDoesNotFitThroughThePassageButTheRobotDoes)
{
    SceneProbe probe("mobm");
    const ManipulationProblem &pb = *probe.problem;
    // When the frame crosses the wall (x in [-0.05, 0.05]) its centre is on the plane x = 0 and the chord through
    // it, at least its width 1.4 m, lies in the opening; the passage (0.9 x 1.0 m, diagonal 1.35 m) is smaller.
    // Whatever the orientation (and so whatever the grasp and the robot holding it), it collides there.
    int checked = 0;
    for (int i = 0; i < 300; ++i)
    {
        double q[4];
        probe.rng().quaternion(q);  // x, y, z, w
        Pose pose = poseFromXyzQuat(
            Eigen::Vector3d(0.0, probe.rng().uniformReal(-1.9, -1.0), probe.rng().uniformReal(0.0, 1.0)),
            Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
        EXPECT_FALSE(probe.freeAtRestPose(pb.start.robot, pose)) << "frame fits the passage at " << toString(pose);
        ++checked;
    }
    EXPECT_EQ(checked, 300);
    // The robot alone, arm folded as at the start, drives through it.
    Eigen::VectorXd a = pb.start.robot, b = pb.start.robot;
    a[0] = -1.0;
    a[1] = -1.45;
    a[2] = 0.0;
    b[0] = 1.0;
    b[1] = -1.45;
    b[2] = 0.0;
    CollisionData data(*pb.collision);
    EXPECT_TRUE(pb.collision->motionValid(data, a, b, ObjectState::absent(), 0.01));
}

TEST(MobMScene, FrameIsHandedOverThroughTheWindow)
{
    SceneProbe probe("mobm");
    const ManipulationProblem &pb = *probe.problem;
    const int center = regionIndex(pb, "table_center");
    const Placement p = placement(center, 0.0, 0.0, 0.0);
    EXPECT_TRUE(probe.freeAtRestPose(pb.start.robot, pb.objectPose(p)));
    // Reachable and collision-free from the start side (base x < 0) and from the goal side (base x > 0).
    for (double side : {-1.0, 1.0})
    {
        Eigen::VectorXd seed = pb.start.robot, q;
        seed[0] = side * 1.1;
        seed[1] = 0.9;
        seed[2] = side < 0 ? 0.0 : 3.14159;
        bool found = false;
        Grasp g;
        for (int i = 0; i < 40 && !found; ++i)
            found =
                probe.someGraspAt(p, 1, q, g, graspIndex(pb, side < 0 ? "west" : "east"), &seed) && q[0] * side > 0.1;
        EXPECT_TRUE(found) << "central placement not reachable from side " << side;
    }
    Eigen::VectorXd q;
    Grasp g;
    EXPECT_TRUE(probe.someGraspAt(pb.start.object, 40, q, g)) << "start placement not reachable";
    EXPECT_TRUE(probe.someGraspAt(pb.goal.object, 40, q, g, -1, &pb.goal.robot)) << "goal placement not reachable";
}

// ----------------------------------------------------------------------------------------------------------- RoBr

TEST(RoBrScene, StartAndGoalValid)
{
    SceneProbe probe("robr");
    expectValidStartGoal(probe);
    EXPECT_EQ(probe.group().dimension(), 4u);
}

TEST(RoBrScene, LoadCannotBeCarriedUnderTheArch)
{
    SceneProbe probe("robr");
    const ManipulationProblem &pb = *probe.problem;
    // Carrying the load from one end of the line to the other, the hook has to pass x = 0 (the arch): for every
    // hook position with |x| <= 0.18 (lintel half-thickness 0.15 + hoist rod radius 0.04) and every grasp, the
    // loaded crane collides: either the hoist rod hits the lintel, or the load hanging under a raised hook does.
    int robotFree = 0;
    for (int i = 0; i < 400; ++i)
    {
        Eigen::VectorXd q = probe.randomConfiguration();
        q[0] = probe.rng().uniformReal(-0.18, 0.18);
        const Grasp g = probe.randomGrasp();
        CollisionReport report;
        EXPECT_FALSE(probe.freeAttached(q, g, &report)) << "load carried under the arch at hoist " << q[2];
        if (probe.freeAbsent(q))
            ++robotFree;
    }
    // ... while the empty hook, raised, passes over the arch.
    EXPECT_GT(robotFree, 20);
    Eigen::VectorXd a = pb.start.robot, b = pb.goal.robot;
    CollisionData data(*pb.collision);
    EXPECT_TRUE(pb.collision->motionValid(data, a, b, ObjectState::absent(), 0.01));
}

TEST(RoBrScene, LoadIsRegraspedUnderTheArchFromTheOtherSide)
{
    SceneProbe probe("robr");
    const ManipulationProblem &pb = *probe.problem;
    const Placement under = placement(pb.start.object.region, 0.0, 0.0, 0.0);
    EXPECT_TRUE(probe.freeAtRestPose(pb.start.robot, pb.objectPose(under)));
    Eigen::VectorXd q;
    Grasp g;
    ASSERT_TRUE(probe.someGraspAt(under, 10, q, g, graspIndex(pb, "ring_a"), &pb.start.robot));
    EXPECT_LT(q[0], -0.3) << "ring a is reached from the start side";
    ASSERT_TRUE(probe.someGraspAt(under, 10, q, g, graspIndex(pb, "ring_b"), &pb.goal.robot));
    EXPECT_GT(q[0], 0.3) << "ring b is reached from the goal side";
    EXPECT_TRUE(probe.someGraspAt(pb.start.object, 10, q, g, graspIndex(pb, "ring_a"), &pb.start.robot));
    EXPECT_TRUE(probe.someGraspAt(pb.goal.object, 10, q, g, graspIndex(pb, "ring_b"), &pb.goal.robot));
}

// ------------------------------------------------------------------------------------------------------------ UR5

TEST(UR5Scene, StartAndGoalValid)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe("ur5");
    expectValidStartGoal(probe);
    EXPECT_EQ(probe.group().dimension(), 6u);
}

TEST(UR5Scene, NoSingleGraspWorksAtStartAndGoal)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe("ur5");
    const ManipulationProblem &pb = *probe.problem;
    // The box stands on one open end at the start and on the other at the goal: grasps on the end resting on
    // the table are blocked by it. For each grasp class: reachable (IK + collision-free) at start? at goal?
    std::vector<int> atStart(pb.grasps.size(), 0), atGoal(pb.grasps.size(), 0);
    Eigen::VectorXd q;
    for (std::size_t c = 0; c < pb.grasps.size(); ++c)
        for (int i = 0; i < 12; ++i)
        {
            const Grasp g = probe.randomGrasp(static_cast<int>(c));
            atStart[c] += probe.graspAt(pb.start.object, g, pb.start.robot, q) ? 1 : 0;
            atGoal[c] += probe.graspAt(pb.goal.object, g, pb.goal.robot, q) ? 1 : 0;
        }
    int startTotal = 0, goalTotal = 0;
    for (std::size_t c = 0; c < pb.grasps.size(); ++c)
    {
        EXPECT_FALSE(atStart[c] > 0 && atGoal[c] > 0) << "grasp class " << pb.grasps[c].name << " works at both";
        startTotal += atStart[c];
        goalTotal += atGoal[c];
    }
    EXPECT_GT(startTotal, 0);
    EXPECT_GT(goalTotal, 0);
    // The reason, independent of IK: with the gripper at the grasp pose of an end resting on the table, the
    // hand alone (robot ignored: object and gripper geometry compared directly) is inside the table. Checked on
    // a grid of the parameter for the classes of the end that rests on the table.
    const Pose startBox = pb.objectPose(pb.start.object), goalBox = pb.objectPose(pb.goal.object);
    for (std::size_t c = 0; c < pb.grasps.size(); ++c)
    {
        const bool endA = pb.grasps[c].name[0] == 'a';
        const Pose &box = endA ? goalBox : startBox;  // end a rests on the table at the goal, end b at the start
        for (double s = -0.02; s <= 0.02 + 1e-9; s += 0.01)
        {
            const Grasp g = grasp(static_cast<int>(c), {s});
            const Pose gripper = box * pb.gripperInObject(g);
            // The palm is 0.0425-0.0475 m behind the gripper frame along its x axis (approach direction).
            const Eigen::Vector3d palm = gripper * Eigen::Vector3d(-0.045, 0, 0);
            EXPECT_LT(palm.z(), 0.296 - 0.0025) << pb.grasps[c].name << " palm not under the table top";
            EXPECT_GT(palm.z(), 0.296 - 0.07) << pb.grasps[c].name << " palm below the table top's thickness";
            EXPECT_LT(std::abs(palm.x() - 0.45), 0.15) << pb.grasps[c].name << " palm off the table (x)";
            EXPECT_LT(std::abs(palm.y()), 0.15) << pb.grasps[c].name << " palm off the table (y)";
        }
    }
}

TEST(UR5Scene, BoxCanBeRegraspedLyingOnItsSide)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe("ur5");
    const ManipulationProblem &pb = *probe.problem;
    const int side = regionIndex(pb, "table_side");
    const Placement p = placement(side, 0.0, 0.0, 0.0);
    Eigen::VectorXd q;
    Grasp g;
    EXPECT_TRUE(probe.someGraspAt(p, 20, q, g, graspIndex(pb, "a_px"))) << "end a not reachable on the side";
    EXPECT_TRUE(probe.someGraspAt(p, 20, q, g, graspIndex(pb, "b_px"))) << "end b not reachable on the side";
}

TEST(RoBrScene, HandMadeSolutionIsValid)
{
    // Set down under the arch, raise the empty hook over the lintel, regrasp by ring b: the validator accepts it.
    SceneProbe probe("robr");
    const ManipulationProblem &pb = *probe.problem;
    const int a = graspIndex(pb, "ring_a"), b = graspIndex(pb, "ring_b");
    const Placement under = placement(pb.start.object.region, 0.0, 0.0, 0.0);
    const double low = 0.252 + 0.365 + 0.10 - 3.0;  // hook on a ring of the load at rest: -2.283
    PathBuilder pbld(probe);
    Eigen::Vector4d q(pb.start.robot);
    pbld.jointTo(Eigen::Vector4d(-2.95, 0, -1.0, 0));
    pbld.jointTo(Eigen::Vector4d(-2.95, 0, low, 0));
    pbld.beginTransfer(grasp(a, {0.0}));
    pbld.jointTo(Eigen::Vector4d(-2.95, 0, low + 0.05, 0));
    pbld.jointTo(Eigen::Vector4d(-0.45, 0, low + 0.05, 0));
    pbld.jointTo(Eigen::Vector4d(-0.45, 0, low, 0));
    pbld.beginTransit(under);
    pbld.jointTo(Eigen::Vector4d(-0.45, 0, -1.0, 0));
    pbld.jointTo(Eigen::Vector4d(0.45, 0, -1.0, 0));
    pbld.jointTo(Eigen::Vector4d(0.45, 0, low, 0));
    pbld.beginTransfer(grasp(b, {0.0}));
    pbld.jointTo(Eigen::Vector4d(0.45, 0, low + 0.05, 0));
    pbld.jointTo(Eigen::Vector4d(2.95, 0, low + 0.05, 0));
    pbld.jointTo(Eigen::Vector4d(2.95, 0, low, 0));
    pbld.beginTransit(pb.goal.object);
    pbld.jointTo(Eigen::Vector4d(2.95, 0, -1.0, 0));
    const PathValidationReport report = pbld.finish();
    EXPECT_TRUE(report.valid) << errors(report);
    EXPECT_EQ(pbld.path.numRegrasps(), 1u);
}

TEST(CageScene, HandMadeSolutionIsValid)
{
    // Five pushes through the slot (the bar sliding 0.08 m in the jaws each time), a regrasp of the end that came
    // out, a pull out of the cage, the carry to the goal and the return home: the validator accepts it.
    SceneProbe probe("cage");
    const ManipulationProblem &pb = *probe.problem;
    const double theta = pb.start.object.theta;
    const Eigen::Vector3d up(0, 0, 1);
    PathBuilder b(probe);
    double c = pb.start.object.y;
    Grasp g = grasp(0, {0.215 - c, 0.0});
    Placement p = pb.start.object;
    Eigen::VectorXd seed(6);
    seed << 0.33, 1.0, 1.6, 0.0, 0.5, 1.5;
    ASSERT_TRUE(b.jointToPose(b.graspPose(p, g, 0.33 * up), seed)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g), 30)) << b.failure;
    for (int k = 0; k < 5; ++k)
    {
        b.beginTransfer(g);
        ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.01 * up), 3)) << b.failure;
        c -= 0.08;
        p = placement(p.region, 0.6, c, theta);
        ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.01 * up), 10)) << b.failure;
        ASSERT_TRUE(b.lineTo(b.graspPose(p, g), 3)) << b.failure;
        b.beginTransit(p);
        if (k < 4)
        {
            g = grasp(0, {0.215 - c, 0.0});
            ASSERT_TRUE(b.lineTo(b.graspPose(p, g), 10)) << b.failure;  // fingers slide open along the bar
        }
    }
    // Out of the slot, over the roof, down in front of the cage onto the end that came out.
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.33 * up), 30)) << b.failure;
    g = grasp(0, {-0.2 - c, 0.0});
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.33 * up), 30)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g), 30)) << b.failure;
    b.beginTransfer(g);
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.01 * up), 3)) << b.failure;
    p = placement(p.region, 0.6, -0.40, theta);  // fully out: the bar's back end at y = -0.10
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.01 * up), 30)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.45 * up), 30)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, g, 0.45 * up), 60)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, g), 30)) << b.failure;
    b.beginTransit(pb.goal.object);
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, g, 0.3 * up), 20)) << b.failure;
    const PathValidationReport report = b.finish();
    EXPECT_TRUE(report.valid) << errors(report);
    EXPECT_EQ(b.path.numRegrasps(), 5u);
}

TEST(CageScene, LiftingTheGraspedBarThroughTheRoofIsRejected)
{
    // The same start as the hand-made solution, but the bar is lifted straight up from the slot: the validator
    // reports the bar hitting the cage's roof.
    SceneProbe probe("cage");
    const ManipulationProblem &pb = *probe.problem;
    const Eigen::Vector3d up(0, 0, 1);
    PathBuilder b(probe);
    const Placement p = pb.start.object;
    const Grasp g = grasp(0, {0.215 - p.y, 0.0});
    Eigen::VectorXd seed(6);
    seed << 0.33, 1.0, 1.6, 0.0, 0.5, 1.5;
    ASSERT_TRUE(b.jointToPose(b.graspPose(p, g, 0.33 * up), seed)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g), 30)) << b.failure;
    b.beginTransfer(g);
    ASSERT_TRUE(b.lineTo(b.graspPose(p, g, 0.25 * up), 25)) << b.failure;
    const PathValidationReport report = validatePath(pb, b.path);
    EXPECT_FALSE(report.valid);
    bool roof = false;
    for (const std::string &e : report.errors)
        roof = roof || (e.find("collision") != std::string::npos && e.find("'bar'") != std::string::npos &&
                        e.find("'cage'") != std::string::npos);
    EXPECT_TRUE(roof) << errors(report);
}

TEST(UR5Scene, HandMadeSolutionIsValid)
{
    // Pick at end a, lay the box on its side, regrasp at end b from the other side, stand it on end a.
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    SceneProbe probe("ur5");
    const ManipulationProblem &pb = *probe.problem;
    const Eigen::Vector3d up(0, 0, 1), y(0, 1, 0);
    const Placement side = placement(regionIndex(pb, "table_side"), 0.0, 0.0, 0.0);
    // Lying, the fingers are 0.02 m above the middle of the wall (grasp parameter) so that the wrist (radius about
    // 0.045 m behind the gripper) clears the table while backing off horizontally.
    const Grasp ga = grasp(graspIndex(pb, "a_nx"), {0.02}), gb = grasp(graspIndex(pb, "b_px"), {0.02});
    PathBuilder b(probe);
    ASSERT_TRUE(b.jointToPose(b.graspPose(pb.start.object, ga, 0.1 * up), pb.start.robot)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.start.object, ga), 20)) << b.failure;
    b.beginTransfer(ga);
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.start.object, ga, 0.12 * up), 12)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(side, ga, 0.12 * up), 40)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(side, ga), 15)) << b.failure;
    b.beginTransit(side);
    // End a faces -y when lying: back off along -y, go over the box to the +y side, approach end b along -y.
    ASSERT_TRUE(b.lineTo(b.graspPose(side, ga, -0.1 * y), 10)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(side, ga, -0.1 * y + 0.15 * up), 15)) << b.failure;
    const Pose over = b.graspPose(pb.start.object, ga, 0.2 * up);  // hand pointing down above the table
    ASSERT_TRUE(b.jointToPose(over, b.q())) << b.failure;
    ASSERT_TRUE(b.jointToPose(b.graspPose(side, gb, 0.1 * y + 0.15 * up), b.q())) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(side, gb, 0.1 * y), 15)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(side, gb), 10)) << b.failure;
    b.beginTransfer(gb);
    ASSERT_TRUE(b.lineTo(b.graspPose(side, gb, 0.12 * up), 12)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, gb, 0.12 * up), 80, 0.6)) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, gb), 15)) << b.failure;
    b.beginTransit(pb.goal.object);
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, gb, 0.1 * up), 10)) << b.failure;
    const PathValidationReport report = b.finish();
    EXPECT_TRUE(report.valid) << errors(report);
    EXPECT_EQ(b.path.numRegrasps(), 1u);
}

TEST(MobMScene, HandMadeSolutionIsValid)
{
    // Push the frame (held by its south bar) from table a through the window onto the central table, drive through
    // the passage, regrasp the south bar from the other side and push the frame on to table b.
    SceneProbe probe("mobm");
    const ManipulationProblem &pb = *probe.problem;
    const double half = 1.5707963267949;
    const Eigen::Vector3d up(0, 0, 1);
    const int south = graspIndex(pb, "south");
    const Placement center = placement(regionIndex(pb, "table_center"), 0.0, 0.0, 0.0);
    Eigen::VectorXd fold = pb.start.robot;  // base x, y, yaw + folded arm
    auto at = [&](double x, double y, double yaw)
    {
        Eigen::VectorXd q = fold;
        q[0] = x;
        q[1] = y;
        q[2] = yaw;
        return q;
    };
    // IK seeds that keep the base away from the wall and the table legs when the frame is on the central table.
    auto reach = [&](double x, double y)
    {
        Eigen::VectorXd q = at(x, y, 1.2);
        q.tail(6) << -0.8, 0.5, 1.2, 0.0, 1.4, 0.0;
        return q;
    };
    auto push = [](const Eigen::VectorXd &q, double dx)
    {
        Eigen::VectorXd r = q;
        r[0] += dx;
        return r;
    };
    PathBuilder b(probe);
    Grasp g = grasp(south, {-0.6});
    ASSERT_TRUE(b.jointToPose(b.graspPose(pb.start.object, g, 0.1 * up), reach(-3.25, -0.2))) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.start.object, g), 5)) << b.failure;
    b.beginTransfer(g);
    b.jointTo(push(b.q(), 2.3));  // the base drives 2.3 m along x; the frame slides flat through the window
    b.beginTransit(center);
    ASSERT_TRUE(b.lineTo(b.graspPose(center, g, 0.18 * up), 10)) << b.failure;
    b.jointTo(push(b.q(), 0.0) - Eigen::VectorXd::Unit(9, 1) * 0.4);  // back off south, then fold
    b.jointTo(at(b.q()[0], b.q()[1], b.q()[2]));
    b.jointTo(at(-0.9, -0.6, 0.0));
    b.jointTo(at(-0.9, -1.45, 0.0));
    b.jointTo(at(0.9, -1.45, 0.0));  // through the passage
    b.jointTo(at(0.55, -0.6, half));
    g = grasp(south, {0.6});
    ASSERT_TRUE(b.jointToPose(b.graspPose(center, g, 0.1 * up), reach(0.6, -0.5))) << b.failure;
    ASSERT_TRUE(b.lineTo(b.graspPose(center, g), 5)) << b.failure;
    b.beginTransfer(g);
    b.jointTo(push(b.q(), 2.3));
    b.beginTransit(pb.goal.object);
    ASSERT_TRUE(b.lineTo(b.graspPose(pb.goal.object, g, 0.18 * up), 10)) << b.failure;
    b.jointTo(push(b.q(), 0.0) - Eigen::VectorXd::Unit(9, 1) * 0.4);
    b.jointTo(at(b.q()[0], b.q()[1], b.q()[2]));
    const PathValidationReport report = b.finish();
    EXPECT_TRUE(report.valid) << errors(report);
    EXPECT_EQ(b.path.numRegrasps(), 1u);
}
