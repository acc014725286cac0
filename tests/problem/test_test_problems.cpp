// SPDX-License-Identifier: BSD-3-Clause
// The planner test problems (tests/resources/problems/) are what they claim:
//  - start and goal are collision-free and satisfy their placements;
//  - pick_place: one grasp works (IK, collision-free) at both the start and the goal placement;
//  - regrasp: NO grasp of the class has IK solutions at both the start and the goal placement (fine grid, IK with
//    restarts, plus the reach bound of the arm checked by sampling FK), while a put-down-and-regrasp route exists;
//  - infeasible: no grasp reaches any placement of the goal region.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "test_util.h"

using namespace ompl_manip;

namespace
{
    /** Reach of test_scara_4dof: the gripper frame is at most upper_arm + forearm = 0.65 m from the shoulder axis. */
    constexpr double kMaxReach = 0.65;

    ManipulationProblem::Ptr load(const std::string &name)
    {
        return loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
    }

    Grasp grasp(double along, double yaw)
    {
        Grasp g;
        g.graspClass = 0;
        g.params = Eigen::Vector2d(along, yaw);
        return g;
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

    /** World pose of the gripper frame when holding the object at \e p with grasp \e g. */
    Pose gripperTarget(const ManipulationProblem &pb, const Placement &p, const Grasp &g)
    {
        return pb.objectPose(p) * pb.gripperInObject(g);
    }

    /** IK with several restarts; verifies a returned solution by forward kinematics and the limits. */
    bool solveIK(const ManipulationProblem &pb, const Pose &target, Eigen::VectorXd &q, unsigned int restarts = 12)
    {
        IKOptions opt;
        opt.maxRestarts = restarts;
        opt.maxIterations = 100;
        opt.maxTime = 0.05;
        IKSolver ik(pb.group, opt);
        ompl::RNG rng(1234);
        KinematicsData data(*pb.robot);
        const Eigen::VectorXd seed = (pb.group->lowerBounds() + pb.group->upperBounds()) / 2.0;
        if (!ik.solve(target, seed, rng, data, q))
            return false;
        forwardKinematics(*pb.group, q, data);
        double dt, da;
        poseDistance(gripperPose(*pb.group, data), target, dt, da);
        EXPECT_LT(dt, 1e-5) << "IK returned a wrong solution";
        EXPECT_LT(da, 1e-4) << "IK returned a wrong solution";
        for (Eigen::Index i = 0; i < q.size(); ++i)
        {
            EXPECT_GE(q[i], pb.group->lowerBounds()[i] - 1e-9);
            EXPECT_LE(q[i], pb.group->upperBounds()[i] + 1e-9);
        }
        return true;
    }

    double distanceFromShoulderAxis(const Pose &target)
    {
        return std::hypot(target.translation().x(), target.translation().y());
    }

    /** Start and goal: inside their regions and limits, collision-free with the object at rest. */
    void expectValidStartAndGoal(const ManipulationProblem &pb)
    {
        CollisionData data(*pb.collision);
        for (const ProblemState *s : {&pb.start, &pb.goal})
        {
            const PlacementRegion &r = pb.placements[static_cast<std::size_t>(s->object.region)];
            EXPECT_TRUE(r.contains(s->object.x, s->object.y, s->object.theta));
            EXPECT_NO_THROW(pb.group->checkConfiguration(s->robot, "state"));
            CollisionReport report;
            EXPECT_FALSE(
                pb.collision->inCollision(data, s->robot, ObjectState::atRest(pb.objectPose(s->object)), &report))
                << pb.name << ": " << report.bodyA << " touches " << report.bodyB;
            // The object rests `clearance` above its support: the region's pose round-trips through project().
            double x, y, t;
            EXPECT_TRUE(r.project(pb.objectPose(s->object), x, y, t));
        }
    }

    /** A grasp \e g at placement \e p is usable: IK exists, and that configuration is collision-free both with the
        object at rest (fingers around it, not touching) and with the object attached. */
    bool usableGrasp(const ManipulationProblem &pb, const Placement &p, const Grasp &g, Eigen::VectorXd &q)
    {
        if (!solveIK(pb, gripperTarget(pb, p, g), q))
            return false;
        CollisionData data(*pb.collision);
        CollisionReport report;
        const bool restHit = pb.collision->inCollision(data, q, ObjectState::atRest(pb.objectPose(p)), &report);
        EXPECT_FALSE(restHit) << report.bodyA << " touches " << report.bodyB;
        const Pose gripper_T_object = pb.gripperInObject(g).inverse();
        const bool attachedHit = pb.collision->inCollision(data, q, ObjectState::attached(gripper_T_object), &report);
        EXPECT_FALSE(attachedHit) << report.bodyA << " touches " << report.bodyB;
        // With the object attached its pose follows the gripper: it is exactly where it rests.
        const Pose carried = pb.collision->objectPose(data, q, ObjectState::attached(gripper_T_object));
        double dt, da;
        poseDistance(carried, pb.objectPose(p), dt, da);
        EXPECT_LT(dt, 1e-5);
        EXPECT_LT(da, 1e-4);
        return !restHit && !attachedHit;
    }
}  // namespace

TEST(TestProblems, StartsAndGoalsAreValid)
{
    for (const char *name : {"pick_place", "regrasp", "infeasible"})
    {
        SCOPED_TRACE(name);
        const auto pb = load(name);
        expectValidStartAndGoal(*pb);
    }
}

TEST(TestProblems, ArmReachIsBoundedAsDesigned)
{
    // The argument of regrasp.yaml and infeasible.yaml rests on the reach bound: check it by sampling FK.
    const auto pb = load("pick_place");
    ompl::RNG rng(99);
    KinematicsData data(*pb->robot);
    double maxReach = 0.0, minReach = 1e9;
    Eigen::VectorXd q(4);
    for (int i = 0; i < 20000; ++i)
    {
        for (Eigen::Index k = 0; k < 4; ++k)
            q[k] = rng.uniformReal(pb->group->lowerBounds()[k], pb->group->upperBounds()[k]);
        forwardKinematics(*pb->group, q, data);
        const double r = distanceFromShoulderAxis(gripperPose(*pb->group, data));
        maxReach = std::max(maxReach, r);
        minReach = std::min(minReach, r);
    }
    EXPECT_LE(maxReach, kMaxReach + 1e-12);
    EXPECT_GT(maxReach, kMaxReach - 0.01);  // the bound is tight
    EXPECT_GT(minReach, 0.17);              // elbow limit 2.6 rad: r >= 0.18 m
}

TEST(TestProblems, PickPlaceNeedsNoRegrasp)
{
    const auto pb = load("pick_place");
    const Grasp centre = grasp(0.0, 0.0);
    Eigen::VectorXd qs, qg;
    EXPECT_TRUE(usableGrasp(*pb, pb->start.object, centre, qs));
    EXPECT_TRUE(usableGrasp(*pb, pb->goal.object, centre, qg));

    // Negative controls: the collision world does see the table and the resting bar near a grasp.
    CollisionData data(*pb->collision);
    const ObjectState atStart = ObjectState::atRest(pb->objectPose(pb->start.object));
    Eigen::VectorXd lower = qs;
    lower[2] += 0.03;  // wrist_slide 3 cm further down: fingertips (1.2 cm above the table) go into it
    EXPECT_TRUE(pb->collision->inCollision(data, lower, ObjectState::absent()));
    Eigen::VectorXd turned;
    ASSERT_TRUE(solveIK(
        *pb,
        pb->objectPose(pb->start.object) * poseFromXyzRpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, M_PI / 2)),
        turned));  // a hand turned 90 degrees (outside the class): fingers on the bar
    EXPECT_TRUE(pb->collision->inCollision(data, turned, atStart));
    EXPECT_FALSE(pb->collision->inCollision(data, turned, ObjectState::absent()));
}

TEST(TestProblems, RegraspIsRequired)
{
    const auto pb = load("regrasp");
    ASSERT_EQ(pb->grasps.size(), 1u);
    const GraspClass &gc = pb->grasps[0];
    ASSERT_EQ(gc.dimension(), 2u);

    // 1) Fine grid over the whole grasp class: no grasp has IK at both placements.
    int startOk = 0, goalOk = 0, both = 0, grid = 0;
    double bestWorse = 1e9;  // min over the grid of the larger of the two required reaches
    const int na = 51, ny = 5;
    for (int i = 0; i < na; ++i)
        for (int j = 0; j < ny; ++j)
        {
            const double a = gc.params[0].lower + (gc.params[0].upper - gc.params[0].lower) * i / (na - 1);
            const double y = gc.params[1].lower + (gc.params[1].upper - gc.params[1].lower) * j / (ny - 1);
            const Grasp g = grasp(a, y);
            const Pose ts = gripperTarget(*pb, pb->start.object, g);
            const Pose tg = gripperTarget(*pb, pb->goal.object, g);
            bestWorse = std::min(bestWorse, std::max(distanceFromShoulderAxis(ts), distanceFromShoulderAxis(tg)));
            Eigen::VectorXd q;
            // IK with restarts on a coarser sub-grid (every other slide value), the reach bound on all of it.
            bool s = false, t = false;
            if (i % 2 == 0)
            {
                s = solveIK(*pb, ts, q);
                t = solveIK(*pb, tg, q);
                ++grid;
                // The IK solver is trusted for "no": it must say yes wherever the target is clearly within reach.
                if (distanceFromShoulderAxis(ts) < kMaxReach - 0.01)
                {
                    EXPECT_TRUE(s) << "IK missed a reachable start grasp along = " << a;
                }
                if (distanceFromShoulderAxis(tg) < kMaxReach - 0.01)
                {
                    EXPECT_TRUE(t) << "IK missed a reachable goal grasp along = " << a;
                }
            }
            startOk += s ? 1 : 0;
            goalOk += t ? 1 : 0;
            both += (s && t) ? 1 : 0;
        }
    EXPECT_EQ(both, 0) << "some grasp works at both the start and the goal placement";
    // Positive controls: IK does find solutions, at each end separately.
    EXPECT_GT(startOk, 0);
    EXPECT_GT(goalOk, 0);
    EXPECT_GT(grid, 100);
    // Reach argument, independent of the IK solver: every grasp needs more than the arm's reach at one end.
    EXPECT_GT(bestWorse, kMaxReach + 0.05);

    // 2) But a route with one regrasp exists: grasp a at the start, put down at p_mid, regrasp b, goal.
    const Placement mid = placement(0, 0.35, 0.25, 0.0);
    Eigen::VectorXd q;
    EXPECT_TRUE(usableGrasp(*pb, pb->start.object, grasp(-0.2, 0.0), q));
    EXPECT_TRUE(usableGrasp(*pb, mid, grasp(-0.2, 0.0), q));
    EXPECT_TRUE(usableGrasp(*pb, mid, grasp(0.2, 0.0), q));
    EXPECT_TRUE(usableGrasp(*pb, pb->goal.object, grasp(0.2, 0.0), q));
    CollisionData data(*pb->collision);
    EXPECT_FALSE(pb->collision->inCollision(data, pb->start.robot, ObjectState::atRest(pb->objectPose(mid))));
}

TEST(TestProblems, InfeasibleGoalIsOutOfReach)
{
    const auto pb = load("infeasible");
    const PlacementRegion &far = pb->placements[static_cast<std::size_t>(pb->goal.object.region)];
    EXPECT_EQ(far.name, "far_table");
    const GraspClass &gc = pb->grasps[0];
    double closest = 1e9;
    int ikFound = 0;
    for (double x : {far.xMin, 0.5 * (far.xMin + far.xMax), far.xMax})
        for (double y : {far.yMin, 0.5 * (far.yMin + far.yMax), far.yMax})
            for (int k = 0; k < 8; ++k)
            {
                const double theta = far.thetaMin + (far.thetaMax - far.thetaMin) * k / 8.0;
                for (double a : {gc.params[0].lower, 0.0, gc.params[0].upper})
                {
                    const Pose t = gripperTarget(*pb, placement(pb->goal.object.region, x, y, theta), grasp(a, 0.0));
                    closest = std::min(closest, distanceFromShoulderAxis(t));
                }
            }
    // A few IK attempts at the nearest corner, whatever the slide: none can succeed.
    for (double a : {gc.params[0].lower, gc.params[0].upper})
    {
        Eigen::VectorXd q;
        ikFound +=
            solveIK(*pb, gripperTarget(*pb, placement(pb->goal.object.region, far.xMin, far.yMin, M_PI), grasp(a, 0)),
                    q, 4)
                ? 1
                : 0;
    }
    EXPECT_EQ(ikFound, 0);
    // Closed-form lower bound of the comment in infeasible.yaml (1.61 m) versus the 0.65 m reach.
    EXPECT_GT(closest, 2.0 - 0.1 * std::sqrt(2.0) - 0.25 - 1e-9);
    EXPECT_GT(closest, 2.0 * kMaxReach);
    // The start is the feasible one of pick_place: its centre grasp is usable.
    Eigen::VectorXd q;
    EXPECT_TRUE(usableGrasp(*pb, pb->start.object, grasp(0.0, 0.0), q));
}
