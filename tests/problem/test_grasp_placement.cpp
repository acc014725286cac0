// SPDX-License-Identifier: BSD-3-Clause
// GraspClass and PlacementRegion: closed forms, Jacobians against central finite differences, contains/project.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/Exception.h"

using namespace ompl_manip;

namespace
{
    Pose randomPose(ompl::RNG &rng)
    {
        double q[4];
        rng.quaternion(q);  // x, y, z, w
        return poseFromXyzQuat(Eigen::Vector3d(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1)),
                               Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
    }

    GraspParameter param(const std::string &name, GraspParameter::Kind kind, int axis, double lo, double hi)
    {
        GraspParameter p;
        p.name = name;
        p.kind = kind;
        p.axis = axis;
        p.lower = lo;
        p.upper = hi;
        return p;
    }

    /** Twist (d translation, angular velocity) between two nearby poses by central differences: world frame. */
    Eigen::Matrix<double, 6, 1> centralTwist(const Pose &plus, const Pose &minus, double h)
    {
        Eigen::Matrix<double, 6, 1> t;
        t.head<3>() = (plus.translation() - minus.translation()) / (2.0 * h);
        // R(+h) R(-h)^T = exp(2h [w]) with w expressed in the parent (world/object) frame.
        t.tail<3>() = logSO3(plus.linear() * minus.linear().transpose()) / (2.0 * h);
        return t;
    }

    GraspClass mixedClass(ompl::RNG &rng)
    {
        GraspClass g;
        g.name = "mixed";
        g.base = randomPose(rng);
        using K = GraspParameter::Kind;
        g.params = {param("tx", K::Translation, 0, -0.2, 0.2), param("rz", K::Rotation, 2, -1, 1),
                    param("ty", K::Translation, 1, -0.1, 0.1), param("rx", K::Rotation, 0, -2, 2),
                    param("tz", K::Translation, 2, 0, 0.3),    param("ry", K::Rotation, 1, -0.5, 0.5)};
        return g;
    }
}  // namespace

TEST(GraspClass, ClosedForm)
{
    GraspClass g;
    g.base = poseFromXyzRpy(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(M_PI, 0, 0));  // gripper z pointing down
    g.params = {param("slide", GraspParameter::Kind::Translation, 0, -0.2, 0.2),
                param("yaw", GraspParameter::Kind::Rotation, 2, -M_PI, M_PI)};
    Eigen::Vector2d q(0.15, M_PI / 2);
    const Pose T = g.gripperInObject(q);
    // base * Tx(0.15) * Rz(pi/2): origin at (0.15, 0, 0.1), x axis = base's y axis turned = base * (0, 1, 0)
    EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.15, 0, 0.1), 1e-12));
    EXPECT_TRUE(T.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));  // Rx(pi) maps y to -y
    EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
    EXPECT_EQ(g.dimension(), 2u);
    EXPECT_TRUE(g.contains(q));
    EXPECT_FALSE(g.contains(Eigen::Vector2d(0.25, 0)));
    EXPECT_FALSE(g.contains(Eigen::Vector3d(0, 0, 0)));  // wrong size
    EXPECT_TRUE(g.contains(Eigen::Vector2d(0.2 + 1e-10, 0)));
    EXPECT_FALSE(g.contains(Eigen::Vector2d(0.2 + 1e-6, 0)));

    ManipulationProblem pb;
    pb.grasps.push_back(g);
    Grasp grasp;
    grasp.graspClass = 0;
    grasp.params = q;
    EXPECT_TRUE(pb.gripperInObject(grasp).isApprox(T, 1e-15));
    grasp.graspClass = 1;
    EXPECT_THROW(pb.gripperInObject(grasp), Exception);
}

TEST(GraspClass, JacobianMatchesCentralDifferences)
{
    ompl::RNG rng(7);
    const GraspClass g = mixedClass(rng);
    const double h = 1e-6;
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd q(static_cast<Eigen::Index>(g.dimension()));
        for (std::size_t k = 0; k < g.dimension(); ++k)
            q[static_cast<Eigen::Index>(k)] = rng.uniformReal(g.params[k].lower, g.params[k].upper);
        const auto J = g.jacobian(q);
        ASSERT_EQ(J.rows(), 6);
        ASSERT_EQ(J.cols(), 6);
        for (Eigen::Index k = 0; k < J.cols(); ++k)
        {
            Eigen::VectorXd qp = q, qm = q;
            qp[k] += h;
            qm[k] -= h;
            const auto fd = centralTwist(g.gripperInObject(qp), g.gripperInObject(qm), h);
            EXPECT_LT((J.col(k) - fd).norm(), 1e-7)
                << "column " << k << "\nJ  " << J.col(k).transpose() << "\nfd " << fd.transpose();
        }
    }
}

TEST(GraspClass, NoParametersIsAFixedGrasp)
{
    ompl::RNG rng(3);
    GraspClass g;
    g.base = randomPose(rng);
    const Eigen::VectorXd q(0);
    EXPECT_TRUE(g.gripperInObject(q).isApprox(g.base, 1e-15));
    EXPECT_EQ(g.jacobian(q).cols(), 0);
    EXPECT_TRUE(g.contains(q));
}

TEST(PlacementRegion, ClosedForm)
{
    PlacementRegion r;
    r.support = poseFromXyzRpy(Eigen::Vector3d(1, 2, 0.5), Eigen::Vector3d(0, 0, M_PI / 2));
    r.stable = poseFromXyzRpy(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0, 0, 0));
    r.clearance = 0.003;
    const Pose P = r.objectPose(0.1, 0.2, M_PI / 2);
    // support yaw 90 deg: local (0.1, 0.2) -> world (1 - 0.2, 2 + 0.1); height 0.5 + 0.003 + 0.02; yaw 180 deg.
    EXPECT_TRUE(P.translation().isApprox(Eigen::Vector3d(0.8, 2.1, 0.523), 1e-12));
    EXPECT_TRUE(P.linear().isApprox(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));

    ManipulationProblem pb;
    pb.placements.push_back(r);
    Placement p;
    p.region = 0;
    p.x = 0.1;
    p.y = 0.2;
    p.theta = M_PI / 2;
    EXPECT_TRUE(pb.objectPose(p).isApprox(P, 1e-15));
    p.region = -1;
    EXPECT_THROW(pb.objectPose(p), Exception);
}

TEST(PlacementRegion, JacobianMatchesCentralDifferences)
{
    ompl::RNG rng(11);
    const double h = 1e-6;
    for (int trial = 0; trial < 20; ++trial)
    {
        PlacementRegion r;
        r.support = randomPose(rng);
        r.stable = randomPose(rng);
        r.clearance = 0.002;
        const double x = rng.uniformReal(-1, 1), y = rng.uniformReal(-1, 1), t = rng.uniformReal(-M_PI, M_PI);
        const auto J = r.jacobian(x, y, t);
        const Eigen::Matrix<double, 6, 1> fd[3] = {
            centralTwist(r.objectPose(x + h, y, t), r.objectPose(x - h, y, t), h),
            centralTwist(r.objectPose(x, y + h, t), r.objectPose(x, y - h, t), h),
            centralTwist(r.objectPose(x, y, t + h), r.objectPose(x, y, t - h), h)};
        for (int k = 0; k < 3; ++k)
            EXPECT_LT((J.col(k) - fd[k]).norm(), 1e-7)
                << "column " << k << "\nJ  " << J.col(k).transpose() << "\nfd " << fd[k].transpose();
    }
}

TEST(PlacementRegion, ContainsAndProject)
{
    ompl::RNG rng(5);
    PlacementRegion r;
    r.support = randomPose(rng);
    r.stable = randomPose(rng);
    r.xMin = -0.5;
    r.xMax = 0.5;
    r.yMin = -0.2;
    r.yMax = 0.3;
    r.thetaMin = 0.0;
    r.thetaMax = 2.0 * M_PI;  // theta representatives beyond pi must come back in [0, 2 pi]
    EXPECT_TRUE(r.contains(0.5, -0.2, 0.0));
    EXPECT_FALSE(r.contains(0.51, 0, 1));
    EXPECT_FALSE(r.contains(0, 0.31, 1));
    EXPECT_FALSE(r.contains(0, 0, -0.1));

    for (int trial = 0; trial < 20; ++trial)
    {
        const double x = rng.uniformReal(r.xMin, r.xMax), y = rng.uniformReal(r.yMin, r.yMax),
                     t = rng.uniformReal(r.thetaMin, r.thetaMax);
        double px = 0, py = 0, pt = 0;
        ASSERT_TRUE(r.project(r.objectPose(x, y, t), px, py, pt));
        EXPECT_NEAR(px, x, 1e-9);
        EXPECT_NEAR(py, y, 1e-9);
        EXPECT_NEAR(pt, t, 1e-9);
    }
    double px, py, pt;
    const Pose P = r.objectPose(0.1, 0.1, 4.0);
    // Lifted off the support, tilted, or outside the rectangle: not a pose of the region.
    Pose lifted = P;
    lifted.translation() += r.support.linear().col(2) * 0.01;
    EXPECT_FALSE(r.project(lifted, px, py, pt));
    Pose tilted = P;
    tilted.linear() = P.linear() * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_FALSE(r.project(tilted, px, py, pt));
    EXPECT_FALSE(r.project(r.objectPose(0.7, 0.1, 1.0), px, py, pt));
    // A theta interval that does not contain any representative.
    PlacementRegion narrow = r;
    narrow.thetaMin = -0.1;
    narrow.thetaMax = 0.1;
    EXPECT_FALSE(narrow.project(r.objectPose(0, 0, 1.0), px, py, pt));
    ASSERT_TRUE(narrow.project(r.objectPose(0, 0, 2.0 * M_PI + 0.05), px, py, pt));
    EXPECT_NEAR(pt, 0.05, 1e-9);
}
