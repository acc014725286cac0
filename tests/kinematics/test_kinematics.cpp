// SPDX-License-Identifier: BSD-3-Clause
// Forward kinematics and Jacobians: closed forms, an independent composition, UR5 DH parameters, finite differences,
// and no heap allocation per call.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "kinematics/kinematics_test_models.h"
#include "ompl_manip/kinematics/Kinematics.h"

using namespace ompl_manip;
using namespace ompl_manip_test;

// ---- counting heap allocations (glibc: malloc is interposable; operator new and Eigen both go through it).
// Not with sanitizers, which replace malloc themselves.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define OMPL_MANIP_COUNT_MALLOC 1
namespace
{
    std::atomic<long> mallocCount{0};
}
extern "C" void *__libc_malloc(std::size_t size);
extern "C" void *malloc(std::size_t size)
{
    mallocCount.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(size);
}
#endif

namespace
{
    Pose translation(const Eigen::Vector3d &t)
    {
        Pose p = Pose::Identity();
        p.translation() = t;
        return p;
    }
    Pose rotation(const Eigen::Vector3d &axis, double angle)
    {
        Pose p = Pose::Identity();
        p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
        return p;
    }

    void expectPoseNear(const Pose &a, const Pose &b, double tol, const std::string &what)
    {
        EXPECT_LT((a.translation() - b.translation()).norm(), tol) << what;
        EXPECT_LT((a.linear() - b.linear()).norm(), tol) << what;
    }

    void checkJacobianAgainstFiniteDifferences(const PlanningGroup &group, int link, const Pose &offset, int samples,
                                               std::uint_fast32_t seed, double tol)
    {
        ompl::RNG rng(seed);
        KinematicsData data(group.model());
        Eigen::MatrixXd J(6, group.dimension());
        for (int s = 0; s < samples; ++s)
        {
            const Eigen::VectorXd q = randomConfiguration(group, rng);
            forwardKinematics(group, q, data);
            frameJacobian(group, data, link, offset, J);
            const Eigen::MatrixXd Jn = numericalJacobian(group, q, link, offset);
            EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), tol) << group.model().name() << " sample " << s << "\nanalytic\n"
                                                           << J << "\nnumerical\n"
                                                           << Jn;
        }
    }
}  // namespace

TEST(ForwardKinematics, PlanarTwoLinkClosedForm)
{
    using T = Joint::Type;
    const double l1 = 0.7, l2 = 0.4;
    ModelBuilder b("ground");
    b.addJoint("j1", T::Revolute, "ground", "link1", Pose::Identity(), Eigen::Vector3d::UnitZ());
    b.addJoint("j2", T::Revolute, "link1", "link2", translation(Eigen::Vector3d(l1, 0, 0)), Eigen::Vector3d::UnitZ());
    b.addJoint("tip", T::Fixed, "link2", "tip_link", translation(Eigen::Vector3d(l2, 0, 0)));
    auto model = b.build("planar2r");
    KinematicsData data(*model);
    ompl::RNG rng(1);
    const int tip = model->linkIndex("tip_link");
    for (int s = 0; s < 50; ++s)
    {
        const double q1 = rng.uniformReal(-M_PI, M_PI), q2 = rng.uniformReal(-M_PI, M_PI);
        forwardKinematics(*model, Eigen::Vector2d(q1, q2), Pose::Identity(), data);
        const Eigen::Vector3d p = data.linkPoses[tip].translation();
        EXPECT_NEAR(p.x(), l1 * std::cos(q1) + l2 * std::cos(q1 + q2), 1e-12);
        EXPECT_NEAR(p.y(), l1 * std::sin(q1) + l2 * std::sin(q1 + q2), 1e-12);
        EXPECT_NEAR(p.z(), 0.0, 1e-12);
        const Eigen::Matrix3d R = data.linkPoses[tip].linear();
        EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), std::remainder(q1 + q2, 2 * M_PI), 1e-12);
    }
}

TEST(ForwardKinematics, HandBuiltChainMatchesIndependentComposition)
{
    auto model = handBuiltChain();
    ASSERT_EQ(model->numVariables(), 4u);
    KinematicsData data(*model);
    const Pose root = xyzRpy(1.0, -2.0, 0.5, 0.1, 0.2, -0.3);
    ompl::RNG rng(2);
    const auto &J = model->joints();
    const int slide = model->jointIndex("slide"), shoulder = model->jointIndex("shoulder"),
              spin = model->jointIndex("spin"), mimic = model->jointIndex("elbow_mimic"),
              fixed = model->jointIndex("tool_fixed"), finger = model->jointIndex("finger");
    for (int s = 0; s < 30; ++s)
    {
        Eigen::VectorXd q(4);
        q << rng.uniformReal(-0.5, 0.8), rng.uniformReal(-2, 2), rng.uniformReal(-M_PI, M_PI), rng.uniformReal(0, 0.04);
        forwardKinematics(*model, q, root, data);
        const double qs = q[J[slide].variable], qsh = q[J[shoulder].variable], qsp = q[J[spin].variable],
                     qf = q[J[finger].variable];
        const double qm = -0.7 * qsh + 0.2;
        const Pose carriage = root * J[slide].origin * translation(J[slide].axis * qs);
        const Pose upper = carriage * J[shoulder].origin * rotation(J[shoulder].axis, qsh);
        const Pose fore = upper * J[spin].origin * rotation(J[spin].axis, qsp);
        const Pose wrist = fore * J[mimic].origin * rotation(J[mimic].axis, qm);
        const Pose tool = wrist * J[fixed].origin;
        const Pose fingerLink = upper * J[finger].origin * translation(J[finger].axis * qf);
        expectPoseNear(data.linkPoses[0], root, 1e-12, "root");
        expectPoseNear(data.linkPoses[model->linkIndex("carriage")], carriage, 1e-12, "carriage");
        expectPoseNear(data.linkPoses[model->linkIndex("upper")], upper, 1e-12, "upper");
        expectPoseNear(data.linkPoses[model->linkIndex("fore")], fore, 1e-12, "fore");
        expectPoseNear(data.linkPoses[model->linkIndex("wrist")], wrist, 1e-12, "wrist");
        expectPoseNear(data.linkPoses[model->linkIndex("tool")], tool, 1e-12, "tool");
        expectPoseNear(data.linkPoses[model->linkIndex("finger_link")], fingerLink, 1e-12, "finger");
        expectPoseNear(data.jointFrames[mimic], fore * J[mimic].origin, 1e-12, "mimic joint frame");
        EXPECT_DOUBLE_EQ(data.jointValues[mimic], qm);
        EXPECT_DOUBLE_EQ(data.jointValues[fixed], 0.0);
        EXPECT_DOUBLE_EQ(data.jointValues[spin], qsp);
        EXPECT_EQ(data.q, q);
    }
}

// Revolute joints about every signed coordinate axis, behind origins with and without rotation (forward kinematics
// turns two columns for those instead of a 3x3 product), against the composition of the joint transforms.
TEST(ForwardKinematics, SignedCoordinateAxesMatchIndependentComposition)
{
    using T = Joint::Type;
    const std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitX(),
                                               -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(),
                                               Eigen::Vector3d::UnitX(),  Eigen::Vector3d::UnitY()};
    ModelBuilder b("l0");
    std::vector<Pose> origins;
    for (std::size_t k = 0; k < axes.size(); ++k)
    {
        origins.push_back(k % 2 == 0 ? xyzRpy(0.1 * k, 0.05, 0.2, 0.0, 0.0, 0.0)
                                     : xyzRpy(0.0, 0.1, 0.15 * k, 0.3 * k, -0.2, 0.1 * k));
        b.addJoint("j" + std::to_string(k), T::Revolute, "l" + std::to_string(k), "l" + std::to_string(k + 1),
                   origins.back(), axes[k], -M_PI, M_PI);
    }
    auto model = b.build("signed_axes");
    KinematicsData data(*model);
    ompl::RNG rng(5);
    for (int s = 0; s < 30; ++s)
    {
        Eigen::VectorXd q(static_cast<Eigen::Index>(axes.size()));
        for (Eigen::Index k = 0; k < q.size(); ++k)
            q[k] = rng.uniformReal(-M_PI, M_PI);
        forwardKinematics(*model, q, Pose::Identity(), data);
        Pose expected = Pose::Identity();
        for (std::size_t k = 0; k < axes.size(); ++k)
        {
            const Joint &j = model->joints()[static_cast<std::size_t>(model->jointIndex("j" + std::to_string(k)))];
            expected = expected * origins[k] * rotation(axes[k], q[j.variable]);
            expectPoseNear(data.linkPoses[model->linkIndex("l" + std::to_string(k + 1))], expected, 1e-12,
                           "link " + std::to_string(k + 1));
        }
    }
}

TEST(ForwardKinematics, GroupUsesFixedValuesRootPoseAndTipOffset)
{
    auto model = handBuiltChain();
    Eigen::VectorXd fixedConf = Eigen::VectorXd::Zero(4);
    const int fingerVar = model->joints()[model->jointIndex("finger")].variable;
    fixedConf[fingerVar] = 0.03;
    const Pose root = xyzRpy(0.3, 0.2, 0.1, 0.0, 0.0, 1.0);
    const Pose offset = xyzRpy(0.0, 0.01, 0.05, 0.5, 0.0, 0.0);
    PlanningGroup group(model, "base", "tool", {}, fixedConf, root, offset);
    ASSERT_EQ(group.dimension(), 3u);  // slide, shoulder, spin; the mimic joint has no variable
    KinematicsData groupData(*model), fullData(*model);
    const Eigen::Vector3d q(0.2, -0.4, 2.5);
    forwardKinematics(group, q, groupData);
    Eigen::VectorXd full;
    group.toFull(q, full);
    EXPECT_DOUBLE_EQ(full[fingerVar], 0.03);
    forwardKinematics(*model, full, root, fullData);
    for (std::size_t l = 0; l < model->links().size(); ++l)
        expectPoseNear(groupData.linkPoses[l], fullData.linkPoses[l], 0.0 + 1e-15, model->links()[l].name);
    expectPoseNear(gripperPose(group, groupData), fullData.linkPoses[model->linkIndex("tool")] * offset, 1e-15,
                   "gripper");
}

TEST(Jacobian, HandBuiltChainPrismaticMimicContinuous)
{
    auto model = handBuiltChain();
    const Pose offset = xyzRpy(0.02, -0.03, 0.05, 0.3, -0.2, 0.1);
    auto group = std::make_shared<const PlanningGroup>(model, "base", "tool", std::vector<std::string>{},
                                                       Eigen::VectorXd(), xyzRpy(0.5, 0.0, 0.2, 0.0, 0.3, 0.0), offset);
    checkJacobianAgainstFiniteDifferences(*group, group->tipLink(), offset, 25, 3, 1e-7);
    // The finger branch: 'spin' (and the mimic joint) are not its ancestors, so their effect must be zero.
    checkJacobianAgainstFiniteDifferences(*group, model->linkIndex("finger_link"), Pose::Identity(), 10, 4, 1e-7);
    KinematicsData data(*model);
    forwardKinematics(*group, Eigen::Vector3d(0.1, 0.5, 1.0), data);
    Eigen::MatrixXd J(6, 3);
    frameJacobian(*group, data, model->linkIndex("finger_link"), Pose::Identity(), J);
    EXPECT_EQ(J.col(2).norm(), 0.0);

    // gripperJacobian == frameJacobian(tip, tipOffset)
    Eigen::MatrixXd Jg(6, 3);
    gripperJacobian(*group, data, Jg);
    frameJacobian(*group, data, group->tipLink(), offset, J);
    EXPECT_EQ(J, Jg);
}

TEST(Jacobian, MimicSourceOutsideGroupIsHeldFixed)
{
    auto model = handBuiltChain();
    // Chain upper -> tool: only 'spin' is a group variable; the mimic joint follows 'shoulder', which is fixed.
    Eigen::VectorXd fixedConf = Eigen::VectorXd::Zero(4);
    fixedConf[model->joints()[model->jointIndex("shoulder")].variable] = 0.6;
    auto group = std::make_shared<const PlanningGroup>(model, "upper", "tool", std::vector<std::string>{}, fixedConf);
    ASSERT_EQ(group->dimension(), 1u);
    checkJacobianAgainstFiniteDifferences(*group, group->tipLink(), Pose::Identity(), 10, 5, 1e-7);
}

TEST(Jacobian, MobileArmAgainstFiniteDifferences)
{
    auto group = mobileArmGroup();
    ASSERT_EQ(group->dimension(), 9u);
    checkJacobianAgainstFiniteDifferences(*group, group->tipLink(), Pose::Identity(), 25, 6, 1e-7);
}

TEST(Jacobian, Ur5AgainstFiniteDifferences)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    auto group = ur5Group();
    ASSERT_EQ(group->dimension(), 6u);
    checkJacobianAgainstFiniteDifferences(*group, group->tipLink(), xyzRpy(0.0, 0.0, 0.15, 0.0, 0.0, 0.0), 25, 7, 1e-7);
}

TEST(Jacobian, IiwaAgainstFiniteDifferences)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    auto group = iiwaGroup();
    ASSERT_EQ(group->dimension(), 7u);
    checkJacobianAgainstFiniteDifferences(*group, group->tipLink(), group->tipOffset(), 25, 8, 1e-7);
    // An intermediate link: columns of joints below it are zero.
    const int link4 = group->model().linkIndex("lbr_iiwa_link_4");
    checkJacobianAgainstFiniteDifferences(*group, link4, Pose::Identity(), 5, 9, 1e-7);
}

namespace
{
    /** \brief Compares the UR5's tool0 with its DH model at 100 random configurations, after estimating the constant
        base rotation (about z) and flange offset at one configuration. Returns max position / angle errors. */
    void compareUr5WithDh(const PlanningGroup &group, double &maxPosition, double &maxAngle)
    {
        const double d[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
        const double a[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
        const double alpha[6] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
        auto dh = [&](const Eigen::VectorXd &q)
        {
            Pose T = Pose::Identity();
            for (int i = 0; i < 6; ++i)
                T = T * rotation(Eigen::Vector3d::UnitZ(), q[i]) * translation(Eigen::Vector3d(a[i], 0, d[i])) *
                    rotation(Eigen::Vector3d::UnitX(), alpha[i]);
            return T;
        };
        KinematicsData data(group.model());
        const int flange = group.model().linkIndex("tool0");
        ompl::RNG rng(10);

        const Eigen::VectorXd q0 = randomConfiguration(group, rng);
        forwardKinematics(group, q0, data);
        const Pose D0 = dh(q0);
        const Pose U0 = data.linkPoses[flange];
        const double yaw = std::atan2(U0.translation().y(), U0.translation().x()) -
                           std::atan2(D0.translation().y(), D0.translation().x());
        const Pose base = rotation(Eigen::Vector3d::UnitZ(), yaw);
        const Pose flangeOffset = (base * D0).inverse() * U0;
        // UR's base_link is rotated by pi about z w.r.t. the DH base; DH frame 6 and tool0 share their origin.
        EXPECT_NEAR(std::abs(std::remainder(yaw, 2 * M_PI)), M_PI, 1e-8);
        EXPECT_LT(flangeOffset.translation().norm(), 5e-9);

        maxPosition = 0.0;
        maxAngle = 0.0;
        for (int s = 0; s < 100; ++s)
        {
            const Eigen::VectorXd q = randomConfiguration(group, rng);
            forwardKinematics(group, q, data);
            const Pose U = data.linkPoses[flange];
            const Pose D = base * dh(q);
            maxPosition = std::max(maxPosition, (U.translation() - D.translation()).norm());
            maxAngle = std::max(maxAngle, logSO3(U.linear().transpose() * (D * flangeOffset).linear()).norm());
        }
    }
}  // namespace

TEST(ForwardKinematics, Ur5MatchesDenavitHartenberg)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    double maxPosition, maxAngle;
    compareUr5WithDh(*ur5Group(), maxPosition, maxAngle);
    std::cout << "UR5 URDF vs DH, 100 configurations: max position error " << maxPosition
              << " m, max orientation error " << maxAngle << " rad\n";
    // The URDF writes pi/2 as 1.570796325 (error 1.8e-9 rad, on the 4 rotated origins between base_link and tool0),
    // so the file itself only agrees with DH to a few nanometres / nanoradians.
    EXPECT_LT(maxPosition, 5e-9);
    EXPECT_LT(maxAngle, 2e-8);

    // The same URDF with pi/2 written in full precision agrees exactly.
    std::ifstream in(ur5Urdf());
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string xml = buffer.str();
    auto replaceAll = [&xml](const std::string &from, const std::string &to)
    {
        int count = 0;
        for (std::size_t pos = xml.find(from); pos != std::string::npos; pos = xml.find(from, pos + to.size()))
        {
            xml.replace(pos, from.size(), to);
            ++count;
        }
        return count;
    };
    EXPECT_GT(replaceAll("1.570796325", "1.5707963267948966"), 0);
    auto exactModel = RobotModel::loadUrdfString(
        xml, "ur5_gripper_exact_pi.urdf", sharedData() + "/robots/ur5/robots/ur_description/urdf", sharedResolver());
    double exactPosition, exactAngle;
    compareUr5WithDh(PlanningGroup(exactModel, "base_link", "tool0"), exactPosition, exactAngle);
    std::cout << "UR5 URDF with full-precision pi vs DH: max position error " << exactPosition
              << " m, max orientation error " << exactAngle << " rad\n";
    EXPECT_LT(exactPosition, 1e-12);
    EXPECT_LT(exactAngle, 1e-12);
}

TEST(ForwardKinematics, NoHeapAllocationPerCall)
{
#ifndef OMPL_MANIP_COUNT_MALLOC
    GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#else
    auto group = mobileArmGroup();
    KinematicsData data(group->model());
    Eigen::MatrixXd J(6, group->dimension());
    ompl::RNG rng(11);
    std::vector<Eigen::VectorXd> qs;
    for (int s = 0; s < 20; ++s)
        qs.push_back(randomConfiguration(*group, rng));
    Pose sum = Pose::Identity();
    const long before = mallocCount.load();
    for (const auto &q : qs)
    {
        forwardKinematics(*group, q, data);
        gripperJacobian(*group, data, J);
        sum.translation() += gripperPose(*group, data).translation() + J.col(0).head<3>();
        forwardKinematics(group->model(), data.q, group->rootPose(), data);
    }
    const long after = mallocCount.load();
    EXPECT_EQ(after - before, 0) << "forwardKinematics / gripperJacobian allocated";
    EXPECT_TRUE(sum.translation().allFinite());
    // The counter works.
    const long b2 = mallocCount.load();
    KinematicsData other(group->model());
    EXPECT_GT(mallocCount.load(), b2);
    EXPECT_EQ(other.linkPoses.size(), data.linkPoses.size());
#endif
}
