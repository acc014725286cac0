// SPDX-License-Identifier: BSD-3-Clause
// IK round trips (random configuration -> pose -> IK from a random seed) on 4, 6, 7 and 9 DOF groups; every returned
// solution is re-checked by forward kinematics and against the limits. Fixed seeds.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "kinematics/kinematics_test_models.h"
#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/util/Exception.h"

using namespace ompl_manip;
using namespace ompl_manip_test;

namespace
{
    /** \brief Asserts that \e q is inside the group's domain and reaches \e target; returns false otherwise. */
    bool checkSolution(const PlanningGroup &group, const IKOptions &options, const Pose &target,
                       const Eigen::VectorXd &q)
    {
        bool ok = q.size() == static_cast<Eigen::Index>(group.dimension());
        for (std::size_t i = 0; ok && i < group.dimension(); ++i)
        {
            if (group.bounded(i))
                ok = q[i] >= group.lowerBounds()[i] && q[i] <= group.upperBounds()[i];
            else if (group.model().joints()[group.model().variables()[group.variables()[i]].joint].type !=
                     Joint::Type::Prismatic)
                ok = q[i] >= -M_PI && q[i] <= M_PI;
            EXPECT_TRUE(ok) << "variable " << i << " = " << q[i] << " outside [" << group.lowerBounds()[i] << ", "
                            << group.upperBounds()[i] << "]";
        }
        if (!ok)
            return false;
        KinematicsData data(group.model());
        forwardKinematics(group, q, data);
        double dt, da;
        poseDistance(gripperPose(group, data), target, dt, da);
        EXPECT_LE(dt, options.positionTolerance * (1 + 1e-9));
        EXPECT_LE(da, options.orientationTolerance * (1 + 1e-9));
        return dt <= options.positionTolerance * (1 + 1e-9) && da <= options.orientationTolerance * (1 + 1e-9);
    }

    /** \brief Default options, but a time budget that is never reached: results depend only on the seed. */
    IKOptions deterministicOptions()
    {
        IKOptions o;
        o.maxTime = 10.0;
        return o;
    }

    /** \brief Number of successful round trips out of \e trials. */
    int roundTrips(const PlanningGroup::ConstPtr &group, int trials, std::uint_fast32_t seed,
                   const IKOptions &options = deterministicOptions())
    {
        IKSolver ik(group, options);
        ompl::RNG rng(seed);
        KinematicsData data(group->model());
        Eigen::VectorXd solution;
        int successes = 0;
        for (int t = 0; t < trials; ++t)
        {
            const Eigen::VectorXd q = randomConfiguration(*group, rng);
            forwardKinematics(*group, q, data);
            const Pose target = gripperPose(*group, data);
            const Eigen::VectorXd seedConf = randomConfiguration(*group, rng);
            if (ik.solve(target, seedConf, rng, data, solution))
            {
                if (checkSolution(*group, options, target, solution))
                    ++successes;
            }
        }
        std::cout << group->model().name() << ": " << successes << " / " << trials << " round trips solved\n";
        return successes;
    }
}  // namespace

TEST(IKSolver, Ur5RoundTrips)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const int n = 300, ok = roundTrips(ur5Group(), n, 21);
    EXPECT_GE(ok, 294) << ok << " / " << n;
}

TEST(IKSolver, IiwaRoundTrips)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const int n = 200, ok = roundTrips(iiwaGroup(), n, 22);
    EXPECT_GE(ok, 196) << ok << " / " << n;
}

TEST(IKSolver, PrimitiveArm6DofRoundTrips)
{
    const int n = 200, ok = roundTrips(primitiveArmGroup(), n, 23);
    EXPECT_GE(ok, 196) << ok << " / " << n;
}

TEST(IKSolver, MobileArm9DofRoundTrips)
{
    auto group = mobileArmGroup();
    ASSERT_EQ(group->dimension(), 9u);
    const int n = 200, ok = roundTrips(group, n, 24);
    EXPECT_GE(ok, 196) << ok << " / " << n;
}

TEST(IKSolver, Gantry4DofRoundTrips)
{
    auto group = gantryGroup();
    ASSERT_EQ(group->dimension(), 4u);
    const int n = 200, ok = roundTrips(group, n, 25);
    EXPECT_GE(ok, 198) << ok << " / " << n;
}

TEST(IKSolver, ContinuousJointIsWrapped)
{
    auto group = mobileArmGroup();
    const std::size_t yaw = 2;  // base_x, base_y, base_yaw, then the arm
    ASSERT_FALSE(group->bounded(yaw));
    IKSolver ik(group, deterministicOptions());
    ompl::RNG rng(26);
    KinematicsData data(group->model());
    Eigen::VectorXd q = randomConfiguration(*group, rng), solution;
    forwardKinematics(*group, q, data);
    const Pose target = gripperPose(*group, data);
    // A seed far outside [-pi, pi] on the continuous joint: the solver wraps it and the answer stays in range.
    Eigen::VectorXd seedConf = q;
    seedConf[yaw] += 6 * M_PI + 0.01;
    ASSERT_TRUE(ik.solve(target, seedConf, rng, data, solution));
    EXPECT_TRUE(checkSolution(*group, ik.options(), target, solution));
    EXPECT_LE(std::abs(solution[yaw]), M_PI);
}

TEST(IKSolver, SeedThatSolvesIsReturned)
{
    auto group = primitiveArmGroup();
    IKSolver ik(group);
    ompl::RNG rng(27);
    KinematicsData data(group->model());
    const Eigen::VectorXd q = randomConfiguration(*group, rng);
    forwardKinematics(*group, q, data);
    const Pose target = gripperPose(*group, data);
    Eigen::VectorXd solution;
    ASSERT_TRUE(ik.solve(target, q, rng, data, solution));
    EXPECT_EQ(solution, q);
}

TEST(IKSolver, NearbySeedConvergesToTheNearbySolution)
{
    auto group = primitiveArmGroup();
    IKSolver ik(group, deterministicOptions());
    ompl::RNG rng(28);
    KinematicsData data(group->model());
    Eigen::VectorXd solution;
    int near = 0;
    const int n = 50;
    for (int t = 0; t < n; ++t)
    {
        Eigen::VectorXd q = randomConfiguration(*group, rng);
        // keep away from the limits so that the perturbed seed stays inside
        q = 0.8 * q;
        forwardKinematics(*group, q, data);
        const Pose target = gripperPose(*group, data);
        Eigen::VectorXd seedConf = q;
        for (Eigen::Index i = 0; i < q.size(); ++i)
            seedConf[i] += rng.uniformReal(-0.03, 0.03);
        ASSERT_TRUE(ik.solve(target, seedConf, rng, data, solution));
        if ((solution - q).cwiseAbs().maxCoeff() < 1e-4)
            ++near;
    }
    EXPECT_GE(near, 48) << near << " / " << n;
}

TEST(IKSolver, UnreachablePoseFailsWithinTheTimeBudget)
{
    auto group = primitiveArmGroup();
    IKOptions options;
    options.maxTime = 0.05;
    options.maxRestarts = 1000000;  // only the deadline can stop it
    IKSolver ik(group, options);
    ompl::RNG rng(29);
    KinematicsData data(group->model());
    Eigen::VectorXd solution;
    const Pose far = xyzRpy(3.0, 0.0, 0.5, 0.0, 0.0, 0.0);  // reach is about 1 m
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(ik.solve(far, Eigen::VectorXd::Zero(6), rng, data, solution));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(elapsed, 5.0) << "no hang";  // generous: this checks termination, not speed
}

TEST(IKSolver, UnreachablePoseFailsOnIterationAndRestartBounds)
{
    auto group = gantryGroup();
    IKOptions options;
    options.maxTime = std::numeric_limits<double>::infinity();
    options.maxRestarts = 5;
    IKSolver ik(group, options);
    ompl::RNG rng(30);
    KinematicsData data(group->model());
    Eigen::VectorXd solution;
    // Reachable position, but tilted: a gantry cannot roll.
    forwardKinematics(*group, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4), data);
    const Pose tilted = gripperPose(*group, data) * xyzRpy(0, 0, 0, 0.3, 0, 0);
    EXPECT_FALSE(ik.solve(tilted, Eigen::Vector4d::Zero(), rng, data, solution));
}

TEST(IKSolver, RejectsBadInput)
{
    auto group = std::make_shared<const PlanningGroup>(handBuiltChain(), "base", "tool");
    IKSolver ik(group);
    ompl::RNG rng(31);
    KinematicsData data(group->model());
    Eigen::VectorXd solution;
    try
    {
        ik.solve(Pose::Identity(), Eigen::VectorXd::Zero(5), rng, data, solution);
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(),
                     "IKSolver::solve: seed has 5 values, the group of robot 'hand_built_chain' has 3 "
                     "variables");
    }
    Eigen::Vector3d nanSeed(0, std::numeric_limits<double>::quiet_NaN(), 0);
    EXPECT_THROW(ik.solve(Pose::Identity(), nanSeed, rng, data, solution), Exception);

    IKOptions bad;
    bad.maxTime = 0.0;
    bad.positionTolerance = -1.0;
    try
    {
        IKSolver tmp(group, bad);
        FAIL() << "expected an exception";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(),
                     "IKOptions: maxTime must be > 0 s, got 0; positionTolerance must be finite and > 0 m, "
                     "got -1");
    }
    EXPECT_THROW(IKSolver(nullptr), Exception);
    // setOptions does not check; solve does.
    IKSolver ik2(group);
    ik2.setOptions(bad);
    EXPECT_THROW(ik2.solve(Pose::Identity(), Eigen::Vector3d::Zero(), rng, data, solution), Exception);
}

TEST(IKSolver, SameRngSeedSameSolution)
{
    auto group = mobileArmGroup();
    IKSolver ik(group, deterministicOptions());
    KinematicsData data(group->model());
    ompl::RNG rng(32);
    const Eigen::VectorXd q = randomConfiguration(*group, rng);
    forwardKinematics(*group, q, data);
    const Pose target = gripperPose(*group, data);
    const Eigen::VectorXd seedConf = Eigen::VectorXd::Zero(9);  // far: restarts are needed in general
    Eigen::VectorXd a, b;
    ompl::RNG r1(33), r2(33);
    ASSERT_TRUE(ik.solve(target, seedConf, r1, data, a));
    ASSERT_TRUE(ik.solve(target, seedConf, r2, data, b));
    EXPECT_EQ(a, b);
}

TEST(IKSolver, PlanarBaseJointRoundTrips)
{
    // The mobile arm with its x, y, yaw chain replaced by one URDF planar joint (expanded by the model into
    // prismatic x, prismatic y, revolute yaw; unbounded).
    std::ifstream in(resource("urdf/mobile_arm_9dof.urdf"));
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string xml = buffer.str();
    const std::size_t a = xml.find("  <joint name=\"base_x\""), b = xml.find("  <link name=\"mobile_base\">");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    xml.replace(
        a, b - a,
        "  <joint name=\"base\" type=\"planar\">\n    <parent link=\"world\"/>\n    <child link=\"mobile_base\"/>\n"
        "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n  </joint>\n");
    auto model = RobotModel::loadUrdfString(xml, "mobile_arm_planar.urdf", resource("urdf"));
    auto group = std::make_shared<const PlanningGroup>(model, "world", "tool");
    ASSERT_EQ(group->dimension(), 9u);
    const int n = 100, ok = roundTrips(group, n, 34);
    EXPECT_GE(ok, 98) << ok << " / " << n;
}
