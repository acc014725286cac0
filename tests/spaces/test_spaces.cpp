// SPDX-License-Identifier: BSD-3-Clause
// The top-level mode-aware space, its checkers, and the CG∩CP constraint spaces, on the pick_place test problem;
// OMPL's path tools (PathSimplifier, SimpleSetup::simplifySolution, PathGeometric::interpolate) on planned paths of
// the pick_place and regrasp test problems.
#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/CGCPSpace.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_manip;

namespace
{
    ManipulationContext::ConstPtr context(const std::string &name = "pick_place")
    {
        static std::map<std::string, ManipulationContext::ConstPtr> cache;
        auto &c = cache[name];
        if (!c)
            c = std::make_shared<ManipulationContext>(
                loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml")));
        return c;
    }

    Eigen::VectorXd randomAmbient(ompl::RNG &rng, const ManipulationContext &c, const CGCPSpace &sp)
    {
        Placement p = c.samplePlacement(rng, sp.region());
        Grasp g = c.sampleGrasp(rng, sp.graspClass());
        return sp.pack(c.sampleConfiguration(rng), g, p);
    }

    /** A valid CG∩CP configuration found by IK (random placements, grasps and seeds). */
    bool sampleNode(ompl::RNG &rng, const ManipulationContext &c, const CGCPSpace &sp, Eigen::VectorXd &x)
    {
        for (int attempt = 0; attempt < 200; ++attempt)
        {
            const Placement p = c.samplePlacement(rng, sp.region());
            const Grasp g = c.sampleGrasp(rng, sp.graspClass());
            Eigen::VectorXd q;
            if (!c.ik().solve(c.graspTarget(p, g), c.sampleConfiguration(rng), rng, c.data().kinematics, q))
                continue;
            x = sp.pack(q, g, p);
            if (sp.constraint()->projectJoints(x) && sp.isValid(x))
                return true;
        }
        return false;
    }
}  // namespace

TEST(InverseRightJacobianSO3, MatchesFiniteDifferencesOfLog)
{
    ompl::RNG rng(3);
    for (int k = 0; k < 20; ++k)
    {
        const Eigen::Vector3d phi(rng.uniformReal(-1.5, 1.5), rng.uniformReal(-1.5, 1.5), rng.uniformReal(-1.5, 1.5));
        const Eigen::Matrix3d R = expSO3(phi);
        const Eigen::Matrix3d Jinv = inverseRightJacobianSO3(logSO3(R));
        const double h = 1e-6;
        for (int c = 0; c < 3; ++c)
        {
            const Eigen::Vector3d d = Eigen::Vector3d::Unit(c) * h;
            const Eigen::Vector3d fd = (logSO3(R * expSO3(d)) - logSO3(R * expSO3(-d))) / (2 * h);
            EXPECT_LT((fd - Jinv.col(c)).norm(), 1e-6) << "phi " << phi.transpose() << " column " << c;
        }
    }
    // near the identity it tends to I + 0.5 [phi]x
    EXPECT_LT((inverseRightJacobianSO3(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// The projections' Newton step against the SVD's minimal-norm least-squares solution (the closed form J^+ f): wide
// and square full-rank matrices (arms with joints, grasp and placement free), tall ones (joints only, a 4-DOF robot),
// vanishing rows (a gantry's roll and pitch errors) and an ill-conditioned one (the SVD fallback).
TEST(MinimumNormStep, EqualsThePseudoInverseSolution)
{
    ompl::RNG rng(19);
    auto random = [&](int rows, int cols)
    {
        Eigen::MatrixXd m(rows, cols);
        for (int i = 0; i < rows; ++i)
            for (int j = 0; j < cols; ++j)
                m(i, j) = rng.uniformReal(-1.0, 1.0);
        return m;
    };
    auto reference = [](const Eigen::MatrixXd &J, const Eigen::VectorXd &f)
    {
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
        svd.setThreshold(1e-9);
        return Eigen::VectorXd(svd.solve(f));
    };
    for (int cols : {4, 6, 7, 10, 12})
        for (int k = 0; k < 20; ++k)
        {
            Eigen::MatrixXd J = random(6, cols);
            if (k % 4 == 1)  // roll and pitch rows vanish identically
                J.row(3).setZero(), J.row(4).setZero();
            if (k % 4 == 2)  // nearly dependent rows: condition number ~1e7
                J.row(5) = J.row(0) + 1e-7 * J.row(5);
            const Eigen::VectorXd f = random(6, 1);
            const Eigen::VectorXd dx = minimumNormStep(J, f), ref = reference(J, f);
            ASSERT_EQ(dx.size(), cols);
            EXPECT_LT((dx - ref).norm(), 1e-6 * (1.0 + ref.norm())) << "6x" << cols << " case " << k;
        }
    // a zero matrix gives a zero step, not NaN
    EXPECT_EQ(minimumNormStep(Eigen::MatrixXd::Zero(6, 8), Eigen::VectorXd::Ones(6)), Eigen::VectorXd::Zero(8));
}

TEST(CGCPConstraint, JacobianMatchesCentralDifferences)
{
    auto c = context();
    CGCPSpace sp(c, 0, 0);
    const auto &con = *sp.constraint();
    ASSERT_EQ(con.getAmbientDimension(), c->dimension() + c->problem().grasps[0].dimension() + 3);
    ASSERT_EQ(con.getCoDimension(), 6u);
    ompl::RNG rng(7);
    const unsigned int n = con.getAmbientDimension();
    for (int k = 0; k < 25; ++k)
    {
        const Eigen::VectorXd x = randomAmbient(rng, *c, sp);  // off the manifold in general
        Eigen::MatrixXd J(6, n), fd(6, n);
        con.jacobian(x, J);
        Eigen::VectorXd fp(6), fm(6);
        const double h = 1e-6;
        for (unsigned int d = 0; d < n; ++d)
        {
            Eigen::VectorXd xp = x, xm = x;
            xp[d] += h;
            xm[d] -= h;
            con.function(xp, fp);
            con.function(xm, fm);
            fd.col(d) = (fp - fm) / (2 * h);
        }
        EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6) << "at x = " << x.transpose() << "\nJ =\n"
                                                        << J << "\nfd =\n"
                                                        << fd;
    }
}

// pick_place: a 6-DOF arm; validator_gantry: a 4-DOF gantry whose roll and pitch errors vanish identically (the
// rank-deficient Newton step).
TEST(CGCPSpace, ProjectionLandsOnTheManifold)
{
    for (const char *name : {"pick_place", "validator_gantry"})
    {
        SCOPED_TRACE(name);
        auto c = context(name);
        CGCPSpace sp(c, 0, 0);
        ompl::RNG rng(11);
        int landed = 0;
        for (int k = 0; k < 10; ++k)
        {
            Eigen::VectorXd x;
            ASSERT_TRUE(sampleNode(rng, *c, sp, x));
            // perturb every coordinate, then project back with all coordinates free
            for (int d = 0; d < x.size(); ++d)
                x[d] += rng.uniformReal(-0.03, 0.03);
            if (!sp.project(x))
                continue;
            ++landed;
            Eigen::VectorXd q;
            Grasp g;
            Placement p;
            sp.unpack(x, q, g, p);
            // independent check by forward kinematics: gripper pose = object pose * grasp, within the constraint's
            // tolerance (1e-6), ten times finer than the path validator's pose tolerance (1e-5)
            const double tol = sp.constraint()->getTolerance();
            EXPECT_LE(tol, 0.1 * PathValidatorOptions().poseTolerance);
            double t, a;
            poseDistance(c->gripperPose(q), c->graspTarget(p, g), t, a);
            EXPECT_LE(t, tol);
            EXPECT_LE(a, tol);
            EXPECT_LE(sp.constraint()->distance(x), tol);
        }
        EXPECT_GE(landed, 8);
    }
}

TEST(CGCPSpace, GeodesicStatesAreValidAndOnTheManifold)
{
    auto c = context();
    CGCPSpace sp(c, 0, 0);
    sp.setDelta(0.05);
    ompl::RNG rng(5);
    Eigen::VectorXd a;
    ASSERT_TRUE(sampleNode(rng, *c, sp, a));
    // b: the same node moved along the manifold (placement shifted, then projected with the joints free)
    Eigen::VectorXd b = a;
    b[b.size() - 3] += 0.04;
    b[b.size() - 1] += 0.1;
    ASSERT_TRUE(sp.constraint()->projectJoints(b));
    ASSERT_TRUE(sp.isValid(b));
    std::vector<Eigen::VectorXd> path;
    ASSERT_TRUE(sp.connect(a, b, &path));
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), a);
    EXPECT_EQ(path.back(), b);
    for (const Eigen::VectorXd &x : path)
    {
        EXPECT_TRUE(sp.isValid(x));
        EXPECT_LT(sp.constraint()->distance(x), 1e-6);
    }
    for (std::size_t i = 1; i < path.size(); ++i)
        EXPECT_LT((path[i] - path[i - 1]).norm(), 0.05 * 2.0 + 1e-9);
}

// extend() walks towards an unreachable target and stops where the manifold walk stops: every state valid, on the
// manifold, a geodesic step apart, starting at a; towards a reachable one it reports reaching it.
TEST(CGCPSpace, ExtendStopsAtTheFirstInvalidStepAndReportsReaching)
{
    auto c = context();
    CGCPSpace sp(c, 0, 0);
    sp.setDelta(0.05);
    ompl::RNG rng(7);
    Eigen::VectorXd a;
    ASSERT_TRUE(sampleNode(rng, *c, sp, a));
    Eigen::VectorXd b = a;
    b[b.size() - 3] += 0.04;
    ASSERT_TRUE(sp.constraint()->projectJoints(b));
    ASSERT_TRUE(sp.isValid(b));
    std::vector<Eigen::VectorXd> path;
    EXPECT_TRUE(sp.extend(a, b, path));
    ASSERT_GE(path.size(), 1u);
    EXPECT_EQ(path.front(), a);
    EXPECT_LE((path.back() - b).norm(), 2.0 * 0.05);
    // a target far outside the placement region: the walk must stop at the region's border, valid
    Eigen::VectorXd far = a;
    far[far.size() - 3] += 100.0;
    EXPECT_FALSE(sp.extend(a, far, path));
    ASSERT_GE(path.size(), 1u);
    EXPECT_EQ(path.front(), a);
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        EXPECT_TRUE(sp.isValid(path[i])) << i;
        EXPECT_LT(sp.constraint()->distance(path[i]), 1e-6) << i;
        if (i > 0)
        {
            EXPECT_LT((path[i] - path[i - 1]).norm(), 2.0 * 0.05 + 1e-9) << i;
        }
    }
    // sampleAmbient stays inside the ambient bounds
    for (int k = 0; k < 50; ++k)
        EXPECT_TRUE(sp.withinBounds(sp.sampleAmbient(rng)));
}

class ModeTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ctx = context();
        si = createManipulationSpaceInformation(ctx);
        space = si->getStateSpace()->as<ManipulationStateSpace>();
        sp = std::make_unique<CGCPSpace>(ctx, 0, 0);
        ompl::RNG rng(13);
        Eigen::VectorXd x;
        ASSERT_TRUE(sampleNode(rng, *ctx, *sp, x));
        sp->unpack(x, qGrasp, grasp, placement);
    }
    ManipulationContext::ConstPtr ctx;
    ob::SpaceInformationPtr si;
    const ManipulationStateSpace *space{nullptr};
    std::unique_ptr<CGCPSpace> sp;
    Eigen::VectorXd qGrasp;
    Grasp grasp;
    Placement placement;
};

TEST_F(ModeTest, TransitKeepsTheObject)
{
    ob::ScopedState<> a(si), b(si), m(si);
    const ManipulationProblem &pb = ctx->problem();
    space->setAtRest(a.get(), pb.start.robot, pb.start.object);
    space->setAtRest(b.get(), pb.goal.robot, pb.start.object);
    EXPECT_EQ(space->classify(a.get(), b.get()), ManipulationStateSpace::Motion::Transit);
    space->interpolate(a.get(), b.get(), 0.3, m.get());
    double t, ang;
    poseDistance(space->objectPose(m.get()), pb.objectPose(pb.start.object), t, ang);
    EXPECT_LT(t, 1e-12);
    EXPECT_LT(ang, 1e-7);
    const Eigen::VectorXd expected = pb.start.robot + 0.3 * (pb.goal.robot - pb.start.robot);
    EXPECT_LT((space->joints(m.get()) - expected).norm(), 1e-12);
    EXPECT_TRUE(si->isValid(a.get()));
}

TEST_F(ModeTest, TransferKeepsTheGrasp)
{
    ob::ScopedState<> a(si), b(si), m(si);
    Eigen::VectorXd q2 = qGrasp;
    q2[0] += 0.2;  // shoulder turns: the held object follows
    q2[2] -= 0.02;
    space->setAttached(a.get(), qGrasp, grasp);
    space->setAttached(b.get(), q2, grasp);
    EXPECT_EQ(space->classify(a.get(), b.get()), ManipulationStateSpace::Motion::Transfer);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    const Eigen::VectorXd qm = space->joints(m.get());
    EXPECT_LT((qm - 0.5 * (qGrasp + q2)).norm(), 1e-12);
    // independent: object = FK(q) * inverse(gripperInObject(g))
    const Pose expected = ctx->gripperPose(qm) * ctx->problem().gripperInObject(grasp).inverse();
    double t, ang;
    poseDistance(space->objectPose(m.get()), expected, t, ang);
    EXPECT_LT(t, 1e-9);
    EXPECT_LT(ang, 1e-7);
    // the held state is valid (attached at a grasp of the class), and the motion too
    EXPECT_TRUE(si->isValid(a.get()));
    EXPECT_TRUE(si->isValid(b.get()));
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

// At a grasp or release the object pose from the placement and the one from the gripper differ by the CG∩CP
// projection's residual (up to 1e-6 in the gripper frame) times the grasp's lever arm: such a pair is still one
// mode (a transit here), while a real jump (MixedMotionIsRejected) is not.
TEST_F(ModeTest, ProjectionResidualAtAGraspIsTheSameObject)
{
    ob::ScopedState<> a(si), b(si);
    space->setAtRest(a.get(), qGrasp, placement);
    space->setAtRest(b.get(), qGrasp, placement);
    Pose off = space->objectPose(a.get());
    off.translation() += Eigen::Vector3d(2e-6, -1e-6, 1e-6);  // 1e-6 residual on a 1.5 m lever
    space->setObjectPose(b.get(), off);
    EXPECT_EQ(space->classify(a.get(), b.get()), ManipulationStateSpace::Motion::Transit);
    EXPECT_GE(ctx->tolerances().sameObject, sp->constraint()->getTolerance() * 5.0);
}

TEST_F(ModeTest, MixedMotionIsRejected)
{
    ob::ScopedState<> a(si), b(si);
    Placement p2 = placement;
    p2.x += 0.1;
    // object jumps from one placement to another while the robot moves: neither transit nor transfer
    space->setAtRest(a.get(), qGrasp, placement);
    space->setAtRest(b.get(), ctx->problem().start.robot, p2);
    EXPECT_EQ(space->classify(a.get(), b.get()), ManipulationStateSpace::Motion::Other);
    EXPECT_TRUE(si->isValid(a.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    std::pair<ob::State *, double> last(si->allocState(), -1.0);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
    EXPECT_EQ(last.second, 0.0);
    si->freeState(last.first);
}

TEST_F(ModeTest, FloatingObjectIsInvalid)
{
    ob::ScopedState<> a(si);
    space->setAtRest(a.get(), ctx->problem().start.robot, ctx->problem().start.object);
    Pose lifted = space->objectPose(a.get());
    lifted.translation().z() += 0.2;  // neither resting on a region nor held by the gripper
    space->setObjectPose(a.get(), lifted);
    EXPECT_FALSE(si->isValid(a.get()));
    // a robot configuration outside its limits is invalid
    ob::ScopedState<> b(si);
    Eigen::VectorXd q = ctx->problem().start.robot;
    q[2] = 0.5;  // wrist_slide limit is 0.30
    space->setAtRest(b.get(), q, ctx->problem().start.object);
    EXPECT_FALSE(si->isValid(b.get()));
}

TEST_F(ModeTest, TransitCollisionFoundByMotionValidator)
{
    ob::ScopedState<> a(si), b(si);
    const ManipulationProblem &pb = ctx->problem();
    Eigen::VectorXd low = pb.start.robot;
    low[2] = 0.30;  // gripper through the table
    space->setAtRest(a.get(), pb.start.robot, pb.start.object);
    space->setAtRest(b.get(), low, pb.start.object);
    std::pair<ob::State *, double> last(si->allocState(), -1.0);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(last.second, 1.0);
    EXPECT_TRUE(si->isValid(last.first));
    si->freeState(last.first);
}

// A pair whose object poses (or grasps) agree within tolerances().sameObject is one mode only if the gripper poses
// computed from either end agree within half of it: what the independent validator compares at a grasp or a
// release. Otherwise a held state whose object was carried less than the tolerance passed for a transit from the
// placement (and a state whose gripper moved away from the grasp for a transfer), a mode change in mid-motion
// that OMPL's smoothing found.
TEST_F(ModeTest, ACarryShorterThanTheToleranceIsNoTransit)
{
    const double tol = ctx->tolerances().sameObject;
    const ManipulationProblem &pb = ctx->problem();
    ob::ScopedState<> rest(si), grasped(si), lifted(si), above(si), carried(si);
    space->setAtRest(rest.get(), pb.start.robot, placement);  // the gripper away from the object
    space->setAtRest(grasped.get(), qGrasp, placement);       // the gripper at the grasp
    Eigen::VectorXd q = qGrasp;
    q[2] += 0.75 * tol;  // wrist_slide: gripper and object 0.75 * tol higher
    space->setAttached(lifted.get(), q, grasp);
    ASSERT_TRUE(samePose(space->objectPose(rest.get()), space->objectPose(lifted.get()), tol));
    EXPECT_EQ(space->classify(rest.get(), lifted.get()), ManipulationStateSpace::Motion::Other);
    EXPECT_FALSE(si->checkMotion(rest.get(), lifted.get()));
    EXPECT_EQ(space->classify(grasped.get(), lifted.get()), ManipulationStateSpace::Motion::Transfer);
    EXPECT_TRUE(si->checkMotion(grasped.get(), lifted.get()));

    // the gripper 0.75 * tol above the grasp, the object at rest, vs the object carried away at the grasp
    space->setAtRest(above.get(), q, placement);
    Eigen::VectorXd q3 = qGrasp;
    q3[0] += 0.2;
    space->setAttached(carried.get(), q3, grasp);
    const Pose gAbove = ctx->gripperPose(q).inverse() * space->objectPose(above.get());
    const Pose gCarried = ctx->gripperPose(q3).inverse() * space->objectPose(carried.get());
    ASSERT_TRUE(samePose(gAbove, gCarried, tol));
    EXPECT_EQ(space->classify(above.get(), carried.get()), ManipulationStateSpace::Motion::Other);
    EXPECT_FALSE(si->checkMotion(above.get(), carried.get()));
    EXPECT_EQ(space->classify(grasped.get(), carried.get()), ManipulationStateSpace::Motion::Transfer);
}

// A NaN in the joints or in the object pose makes a state invalid and a motion to it invalid: no exception out of
// the checkers OMPL's planners and path tools call.
TEST_F(ModeTest, NonFiniteStatesAreInvalid)
{
    const ManipulationProblem &pb = ctx->problem();
    ob::ScopedState<> good(si), badJoints(si), badObject(si);
    space->setAtRest(good.get(), pb.start.robot, pb.start.object);
    ASSERT_TRUE(si->isValid(good.get()));
    Eigen::VectorXd q = pb.start.robot;
    q[1] = std::numeric_limits<double>::quiet_NaN();
    space->setAtRest(badJoints.get(), q, pb.start.object);
    space->setAtRest(badObject.get(), pb.start.robot, pb.start.object);
    badObject->as<ob::CompoundState>()->as<ob::SE3StateSpace::StateType>(1)->setX(
        std::numeric_limits<double>::quiet_NaN());
    for (const ob::State *bad : {badJoints.get(), badObject.get()})
    {
        EXPECT_NO_THROW(EXPECT_FALSE(si->isValid(bad)));
        EXPECT_NO_THROW(EXPECT_FALSE(si->checkMotion(good.get(), bad)));
        EXPECT_NO_THROW(EXPECT_FALSE(si->checkMotion(bad, good.get())));
        std::pair<ob::State *, double> last(si->allocState(), -1.0);
        EXPECT_NO_THROW(EXPECT_FALSE(si->checkMotion(good.get(), bad, last)));
        si->freeState(last.first);
    }
}

// distance() is the joints' Euclidean distance along a transit or a transfer (interpolate()'s geodesic: the held
// object's pose is not counted twice), and adds the object's SE3 distance for any other pair; not a metric, so
// the space says so.
TEST_F(ModeTest, DistanceIsTheJointDistanceInsideAMode)
{
    EXPECT_FALSE(space->isMetricSpace());
    ob::ScopedState<> a(si), b(si), m(si), c(si);
    const ManipulationProblem &pb = ctx->problem();
    space->setAtRest(a.get(), pb.start.robot, pb.start.object);
    space->setAtRest(b.get(), pb.goal.robot, pb.start.object);
    EXPECT_NEAR(si->distance(a.get(), b.get()), (pb.goal.robot - pb.start.robot).norm(), 1e-12);

    Eigen::VectorXd q2 = qGrasp;
    q2[0] += 0.3;
    q2[2] -= 0.02;
    space->setAttached(a.get(), qGrasp, grasp);
    space->setAttached(b.get(), q2, grasp);
    ASSERT_EQ(space->classify(a.get(), b.get()), ManipulationStateSpace::Motion::Transfer);
    const double d = si->distance(a.get(), b.get());
    EXPECT_NEAR(d, (q2 - qGrasp).norm(), 1e-12);
    for (double t : {0.25, 0.5, 0.9})
    {
        space->interpolate(a.get(), b.get(), t, m.get());
        EXPECT_NEAR(si->distance(a.get(), m.get()), t * d, 1e-9) << t;
        EXPECT_NEAR(si->distance(m.get(), b.get()), (1.0 - t) * d, 1e-9) << t;
    }
    EXPECT_EQ(si->distance(b.get(), a.get()), d);
    EXPECT_EQ(si->distance(a.get(), a.get()), 0.0);

    // the object at rest at the grasp's placement with the robot at its start (not holding it), vs held after the
    // robot moved: neither mode
    space->setAtRest(c.get(), pb.start.robot, placement);
    ASSERT_EQ(space->classify(c.get(), b.get()), ManipulationStateSpace::Motion::Other);
    double dt, dr;
    poseDistance(space->objectPose(c.get()), space->objectPose(b.get()), dt, dr);
    const double object = si->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspace(1)->distance(
        c->as<ob::CompoundState>()->components[1], b->as<ob::CompoundState>()->components[1]);
    EXPECT_GT(object, dt);
    EXPECT_NEAR(si->distance(c.get(), b.get()), (q2 - pb.start.robot).norm() + object, 1e-12);
}

namespace
{
    /** A planned solution of tests/resources/problems/<name>.yaml (its own seed), planned once per test program. */
    struct Planned
    {
        std::unique_ptr<ManipulationSetup> setup;
        std::unique_ptr<og::PathGeometric> path;
    };

    Planned &planned(const std::string &name)
    {
        static std::map<std::string, Planned> cache;
        Planned &p = cache[name];
        if (!p.setup)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl_manip_test::seedOmpl(1);  // the same planned path in every run of the test program
            p.setup = std::make_unique<ManipulationSetup>(
                loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml")));
            p.setup->applyParameters();
            if (p.setup->solve(ompl_manip_test::timeLimit(10.0)) == ob::PlannerStatus::EXACT_SOLUTION)
                p.path = std::make_unique<og::PathGeometric>(p.setup->simpleSetup().getSolutionPath());
        }
        return p;
    }

    /** Transfers separated by a transit, as ManipulationPath::numRegrasps() counts them. */
    unsigned int regrasps(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        return toManipulationPath(si, path).numRegrasps();
    }

    /** A path on the top-level space is a manipulation solution: OMPL's check() (validity checker and the
        mode-aware motion validator), every motion a transit or a transfer, and, converted back to a
        ManipulationPath, accepted by the independent validator (start and goal, continuity, placements, grasps,
        collisions). */
    void expectManipulationSolution(const ManipulationSetup &setup, const og::PathGeometric &path)
    {
        const ob::SpaceInformationPtr &si = setup.spaceInformation();
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        ASSERT_GE(path.getStateCount(), 2u);
        EXPECT_TRUE(path.check());
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            EXPECT_NE(space->classify(path.getState(i - 1), path.getState(i)), ManipulationStateSpace::Motion::Other)
                << "states " << i - 1 << " and " << i;
        ManipulationPath mp;
        ASSERT_NO_THROW(mp = toManipulationPath(si, path));
        const PathValidationReport report = validatePath(*setup.problem(), mp);
        std::string errors;
        for (const std::string &e : report.errors)
            errors += e + "\n";
        EXPECT_TRUE(report.valid) << errors;
    }

    using PathTool = std::function<void(ManipulationSetup &, og::PathGeometric &)>;

    const std::map<std::string, PathTool> &pathTools()
    {
        static const std::map<std::string, PathTool> tools = {
            {"reduceVertices", [](ManipulationSetup &s, og::PathGeometric &p)
             { og::PathSimplifier(s.spaceInformation()).reduceVertices(p); }},
            {"shortcutPath", [](ManipulationSetup &s, og::PathGeometric &p)
             { og::PathSimplifier(s.spaceInformation()).shortcutPath(p); }},
            {"collapseCloseVertices", [](ManipulationSetup &s, og::PathGeometric &p)
             { og::PathSimplifier(s.spaceInformation()).collapseCloseVertices(p); }},
            {"smoothBSpline", [](ManipulationSetup &s, og::PathGeometric &p)
             { og::PathSimplifier(s.spaceInformation()).smoothBSpline(p); }},
            {"smoothBSplineThenCollapse",
             [](ManipulationSetup &s, og::PathGeometric &p)
             {
                 og::PathSimplifier ps(s.spaceInformation());
                 ps.smoothBSpline(p, 3, p.length() / 100.0);
                 ps.collapseCloseVertices(p);
             }},
            {"findBetterGoal",
             [](ManipulationSetup &s, og::PathGeometric &p)
             {
                 og::PathSimplifier(s.spaceInformation(), s.simpleSetup().getProblemDefinition()->getGoal())
                     .findBetterGoal(p, ob::plannerNonTerminatingCondition());
             }},
            {"perturbPath", [](ManipulationSetup &s, og::PathGeometric &p)
             { og::PathSimplifier(s.spaceInformation()).perturbPath(p, 0.1); }},
            {"simplifyMax",
             [](ManipulationSetup &s, og::PathGeometric &p) {
                 og::PathSimplifier(s.spaceInformation(), s.simpleSetup().getProblemDefinition()->getGoal())
                     .simplifyMax(p);
             }},
            // SimpleSetup::simplifySolution() as ompl::tools::Benchmark calls it with its default Request
            {"SimpleSetup::simplifySolution",
             [](ManipulationSetup &s, og::PathGeometric &p)
             {
                 auto pdef = s.simpleSetup().getProblemDefinition();
                 pdef->clearSolutionPaths();
                 pdef->addSolutionPath(std::make_shared<og::PathGeometric>(p));
                 s.simpleSetup().simplifySolution();
                 p = s.simpleSetup().getSolutionPath();
             }},
            {"interpolate", [](ManipulationSetup &, og::PathGeometric &p) { p.interpolate(); }},
            {"interpolate(500)", [](ManipulationSetup &, og::PathGeometric &p) { p.interpolate(500); }},
        };
        return tools;
    }
}  // namespace

class PathToolTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>>
{
};

// Each of OMPL's path tools on a planned path: the result is still a manipulation solution (no motion crosses a
// grasp or a release), from the same start to the same goal, no longer (lengths on the space's distance, i.e. of
// the joint path), and with no more regrasps.
TEST_P(PathToolTest, KeepsAValidManipulationSolutionNoLonger)
{
    const auto &[problem, tool] = GetParam();
    Planned &p = planned(problem);
    ASSERT_TRUE(p.path) << problem << " not solved";
    const ob::SpaceInformationPtr &si = p.setup->spaceInformation();
    og::PathGeometric path = *p.path;
    pathTools().at(tool)(*p.setup, path);
    // smoothBSpline (path.subdivide()) and interpolate() insert points of checked motions without checking them: a
    // sampled motion check (the only kind OMPL has) may have stepped over a grazing contact thinner than its step,
    // which such a point can land on. For them the modes are what must hold; the tools that check each state they
    // add (and SimpleSetup::simplifySolution(), which on this space only removes states) must give a solution.
    const bool checksWhatItAdds = tool.rfind("smoothBSpline", 0) != 0 && tool.rfind("interpolate", 0) != 0;
    if (checksWhatItAdds)
        expectManipulationSolution(*p.setup, path);
    else
    {
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            EXPECT_NE(space->classify(path.getState(i - 1), path.getState(i)), ManipulationStateSpace::Motion::Other)
                << "states " << i - 1 << " and " << i;
    }
    EXPECT_LE(path.length(), p.path->length() + 1e-9);
    EXPECT_LE(regrasps(si, path), regrasps(si, *p.path));
    EXPECT_EQ(si->distance(path.getState(0), p.path->getState(0)), 0.0);
    EXPECT_EQ(si->distance(path.getStates().back(), p.path->getStates().back()), 0.0);
    if (tool.rfind("interpolate", 0) == 0)
    {
        EXPECT_NEAR(path.length(), p.path->length(), 1e-9);  // interpolation states lie on the motions
        EXPECT_GT(path.getStateCount(), p.path->getStateCount());
    }
    if (tool == "interpolate(500)")
    {
        EXPECT_EQ(path.getStateCount(), 500u);
    }
}

INSTANTIATE_TEST_SUITE_P(
    PlannedPaths, PathToolTest,
    ::testing::Combine(::testing::Values("pick_place", "regrasp"),
                       ::testing::Values("reduceVertices", "shortcutPath", "collapseCloseVertices", "smoothBSpline",
                                         "smoothBSplineThenCollapse", "findBetterGoal", "perturbPath", "simplifyMax",
                                         "SimpleSetup::simplifySolution", "interpolate", "interpolate(500)")),
    [](const auto &info)
    {
        std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
        for (char &c : name)
            if (std::isalnum(static_cast<unsigned char>(c)) == 0)
                c = '_';
        return name;
    });

// The planner's path and its conversion back: toManipulationPath(toPathGeometric(path)) has the same segments
// (kinds and waypoints), so the validator sees the same solution; a motion of neither mode is reported by index.
TEST(ToManipulationPath, InvertsToPathGeometricAndNamesAMixedMotion)
{
    Planned &p = planned("regrasp");
    ASSERT_TRUE(p.path);
    const ob::SpaceInformationPtr &si = p.setup->spaceInformation();
    const ManipulationPath &planner = p.setup->manipulationPath();
    const ManipulationPath back = toManipulationPath(si, *toPathGeometric(si, planner));
    ASSERT_EQ(back.segments.size(), planner.segments.size());
    EXPECT_GE(back.numRegrasps(), 1u);
    for (std::size_t s = 0; s < back.segments.size(); ++s)
    {
        const PathSegment &a = back.segments[s], &b = planner.segments[s];
        EXPECT_EQ(a.kind, b.kind) << s;
        ASSERT_EQ(a.waypoints.size(), b.waypoints.size()) << s;
        for (std::size_t i = 0; i < a.waypoints.size(); ++i)
            EXPECT_LT((a.waypoints[i] - b.waypoints[i]).norm(), 1e-12) << s << " " << i;
        if (a.kind == PathSegment::Kind::Transit)
        {
            EXPECT_EQ(a.placement.region, b.placement.region);
            EXPECT_NEAR(a.placement.x, b.placement.x, 1e-6);
            EXPECT_NEAR(a.placement.y, b.placement.y, 1e-6);
        }
        else
        {
            EXPECT_EQ(a.grasp.graspClass, b.grasp.graspClass);
            EXPECT_LT((a.grasp.params - b.grasp.params).norm(), 1e-5) << s;
        }
    }
    EXPECT_TRUE(validatePath(*p.setup->problem(), back).valid);

    // the object jumps between the first and the last state
    og::PathGeometric jump(si, p.path->getState(0), p.path->getStates().back());
    try
    {
        toManipulationPath(si, jump);
        FAIL() << "no exception";
    }
    catch (const ompl_manip::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("the motion from state 0 to state 1 is neither a transit"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(toManipulationPath(si, og::PathGeometric(si, p.path->getState(0))), ompl_manip::Exception);
    EXPECT_TRUE(toManipulationPath(si, og::PathGeometric(si)).segments.empty());
}
