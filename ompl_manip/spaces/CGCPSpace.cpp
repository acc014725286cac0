// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/CGCPSpace.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    namespace
    {
        Eigen::Matrix3d skew(const Eigen::Vector3d &v)
        {
            Eigen::Matrix3d S;
            S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
            return S;
        }

        unsigned int ambientDim(const ManipulationContext &c, int cls)
        {
            return static_cast<unsigned int>(c.dimension() + c.problem().grasps.at(cls).dimension() + 3);
        }
    }  // namespace

    Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d &phi)
    {
        const double th = phi.norm();
        const Eigen::Matrix3d S = skew(phi);
        double c;
        if (th < 1e-5)
            c = 1.0 / 12.0 + th * th / 720.0;
        else
            c = 1.0 / (th * th) - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th));
        return Eigen::Matrix3d::Identity() + 0.5 * S + c * S * S;
    }

    Eigen::VectorXd minimumNormStep(const Eigen::Ref<const Eigen::MatrixXd> &J, const Eigen::VectorXd &f)
    {
        using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
        using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, Eigen::Dynamic>;
        // Rows that vanish (a constraint component no coordinate changes) are dropped: the SVD ignores them too.
        if (J.rows() <= 6 && J.rows() == f.size() && J.size() > 0)
        {
            const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> norms = J.rowwise().norm();
            const double largest = norms.maxCoeff();
            int kept = 0;
            Rows Jr(J.rows(), J.cols());
            Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> fr(J.rows());
            for (Eigen::Index i = 0; i < J.rows(); ++i)
                if (norms[i] > 1e-9 * largest)
                {
                    Jr.row(kept) = J.row(i);
                    fr[kept++] = f[i];
                }
            Jr.conservativeResize(kept, Eigen::NoChange);
            fr.conservativeResize(kept);
            const bool wide = Jr.cols() >= Jr.rows();
            if (kept > 0 && (wide || Jr.cols() <= 6))
            {
                const Small gram = wide ? Small(Jr * Jr.transpose()) : Small(Jr.transpose() * Jr);
                const Eigen::LDLT<Small> ldlt(gram);
                const auto d = ldlt.vectorD();
                if (ldlt.info() == Eigen::Success && d.minCoeff() > 1e-10 * d.maxCoeff())
                    return wide ? Eigen::VectorXd(Jr.transpose() * ldlt.solve(fr))
                                : Eigen::VectorXd(ldlt.solve(Jr.transpose() * fr));
            }
        }
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
        svd.setThreshold(1e-9);
        return svd.solve(f);
    }

    CGCPConstraint::CGCPConstraint(ManipulationContext::ConstPtr context, int graspClass, int region)
        : ob::Constraint(ambientDim(*context, graspClass), 6,
                         1e-6)  // ||F|| (m, rad): 10x finer than the validator's 1e-5
        , context_(std::move(context))
        , cls_(graspClass)
        , region_(region)
        , nq_(static_cast<int>(context_->dimension()))
        , nk_(static_cast<int>(context_->problem().grasps.at(graspClass).dimension()))
    {
        if (region < 0 || region >= static_cast<int>(context_->problem().placements.size()))
            throw Exception("CGCPConstraint: no placement region " + std::to_string(region));
        setMaxIterations(50);
    }

    void CGCPConstraint::target(const Eigen::Ref<const Eigen::VectorXd> &x, Pose &T) const
    {
        const PlacementRegion &r = context_->problem().placements[region_];
        const GraspClass &gc = context_->problem().grasps[cls_];
        const int o = nq_ + nk_;
        T = r.objectPose(x[o], x[o + 1], x[o + 2]) * gc.gripperInObject(x.segment(nq_, nk_));
    }

    void CGCPConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const
    {
        Pose T;
        target(x, T);
        const Pose G = context_->gripperPose(x.head(nq_));  // leaves the forward kinematics of x in data()
        out.head<3>() = T.translation() - G.translation();
        out.tail<3>() = logSO3(G.linear().transpose() * T.linear());
    }

    void CGCPConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const
    {
        forwardKinematics(context_->group(), x.head(nq_), context_->data().kinematics);
        jacobianAfterKinematics(x, out);
    }

    void CGCPConstraint::jacobianAfterKinematics(const Eigen::Ref<const Eigen::VectorXd> &x,
                                                 Eigen::Ref<Eigen::MatrixXd> out) const
    {
        const PlacementRegion &r = context_->problem().placements[region_];
        const GraspClass &gc = context_->problem().grasps[cls_];
        const int o = nq_ + nk_;
        const Pose O = r.objectPose(x[o], x[o + 1], x[o + 2]);
        const Eigen::VectorXd qg = x.segment(nq_, nk_);
        const Pose Gr = gc.gripperInObject(qg);
        const Pose T = O * Gr;

        const KinematicsData &kd = context_->data().kinematics;
        const Pose G = gripperPose(context_->group(), kd);
        Eigen::MatrixXd Jq(6, nq_);
        gripperJacobian(context_->group(), kd, Jq);

        const Eigen::Vector3d phi = logSO3(G.linear().transpose() * T.linear());
        const Eigen::Matrix3d A = inverseRightJacobianSO3(phi) * T.linear().transpose();  // maps (w_T - w_G)

        out.setZero();
        // joints: target does not move, gripper moves
        out.block(0, 0, 3, nq_) = -Jq.topRows<3>();
        out.block(3, 0, 3, nq_) = -A * Jq.bottomRows<3>();
        // grasp parameters: twists in the object frame, rotated into the world
        if (nk_ > 0)
        {
            const Eigen::Matrix<double, 6, Eigen::Dynamic> Jg = gc.jacobian(qg);
            out.block(0, nq_, 3, nk_) = O.linear() * Jg.topRows<3>();
            out.block(3, nq_, 3, nk_) = A * O.linear() * Jg.bottomRows<3>();
        }
        // placement: object twist in the world; target point = t_O + R_O t_Gr
        const Eigen::Matrix<double, 6, 3> Jp = r.jacobian(x[o], x[o + 1], x[o + 2]);
        const Eigen::Vector3d arm = O.linear() * Gr.translation();
        for (int c = 0; c < 3; ++c)
        {
            const Eigen::Vector3d v = Jp.block<3, 1>(0, c), w = Jp.block<3, 1>(3, c);
            out.block<3, 1>(0, o + c) = v + w.cross(arm);
            out.block<3, 1>(3, o + c) = A * w;
        }
    }

    bool CGCPConstraint::newtonProject(Eigen::Ref<Eigen::VectorXd> x, int freeCoordinates) const
    {
        Eigen::VectorXd f(6);
        Eigen::MatrixXd J(6, n_);
        const double tol2 = tolerance_ * tolerance_;
        function(x, f);
        unsigned int iter = 0;
        while (f.squaredNorm() > tol2 && iter++ < maxIterations_)
        {
            jacobianAfterKinematics(x, J);  // function(x, f) computed the forward kinematics of x
            const Eigen::VectorXd dx = minimumNormStep(J.leftCols(freeCoordinates), f);
            if (!dx.allFinite())
                return false;
            x.head(freeCoordinates) -= dx;
            function(x, f);
        }
        return f.squaredNorm() <= tol2;
    }

    bool CGCPConstraint::project(Eigen::Ref<Eigen::VectorXd> x) const
    {
        return newtonProject(x, static_cast<int>(n_));
    }

    bool CGCPConstraint::projectJoints(Eigen::Ref<Eigen::VectorXd> x) const
    {
        return newtonProject(x, nq_);
    }

    // ---------------------------------------------------------------------------------------------------------

    CGCPSpace::CGCPSpace(ManipulationContext::ConstPtr context, int graspClass, int region)
        : context_(std::move(context)), cls_(graspClass), region_(region)
    {
        const GraspClass &gc = context_->problem().grasps.at(graspClass);
        const PlacementRegion &r = context_->problem().placements.at(region);
        const int n = static_cast<int>(context_->dimension());
        const int k = static_cast<int>(gc.dimension());
        dim_ = n + k + 3;
        if (dim_ <= 6)
            throw Exception("CGCPSpace: grasp class '" + gc.name + "' x region '" + r.name +
                            "' has ambient dimension " + std::to_string(dim_) +
                            " <= 6 (the codimension of CG∩CP): nothing to plan in");
        lo_.resize(dim_);
        hi_.resize(dim_);
        lo_.head(n) = context_->lower();
        hi_.head(n) = context_->upper();
        for (int d = 0; d < k; ++d)
        {
            lo_[n + d] = gc.params[d].lower;
            hi_[n + d] = gc.params[d].upper;
        }
        lo_.tail<3>() << r.xMin, r.yMin, r.thetaMin;
        hi_.tail<3>() << r.xMax, r.yMax, r.thetaMax;

        ambient_ = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dim_));
        ob::RealVectorBounds b(static_cast<unsigned int>(dim_));
        for (int d = 0; d < dim_; ++d)
        {
            b.setLow(d, lo_[d]);
            b.setHigh(d, hi_[d]);
        }
        ambient_->setBounds(b);
        constraint_ = std::make_shared<CGCPConstraint>(context_, graspClass, region);
        css_ = std::make_shared<ob::ProjectedStateSpace>(ambient_, constraint_);
        css_->setName("CGCP_" + gc.name + "_" + r.name);
        csi_ = std::make_shared<ob::ConstrainedSpaceInformation>(css_);
        const int dim = dim_;
        CGCPSpace *self = this;
        // the geodesics (discreteGeodesic) check a state only right after the constraint's project() brought it
        // within tolerance of the manifold, so their checker skips isValid()'s distance test (one FK per step)
        csi_->setStateValidityChecker(
            [self, dim](const ob::State *s)
            {
                const auto *cs = s->as<ob::ConstrainedStateSpace::StateType>();
                return self->isValidProjected(Eigen::Map<const Eigen::VectorXd>(cs->data(), dim));
            });
        csi_->setup();
    }

    Eigen::VectorXd CGCPSpace::pack(const Eigen::Ref<const Eigen::VectorXd> &q, const Grasp &g,
                                    const Placement &p) const
    {
        const int n = static_cast<int>(context_->dimension());
        Eigen::VectorXd x(dim_);
        x.head(n) = q;
        x.segment(n, dim_ - n - 3) = g.params;
        x.tail<3>() << p.x, p.y, p.theta;
        return x;
    }

    void CGCPSpace::unpack(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::VectorXd &q, Grasp &g, Placement &p) const
    {
        const int n = static_cast<int>(context_->dimension());
        q = x.head(n);
        g.graspClass = cls_;
        g.params = x.segment(n, dim_ - n - 3);
        p.region = region_;
        p.x = x[dim_ - 3];
        p.y = x[dim_ - 2];
        p.theta = x[dim_ - 1];
    }

    bool CGCPSpace::project(Eigen::Ref<Eigen::VectorXd> x) const
    {
        return constraint_->project(x);
    }

    bool CGCPSpace::withinBounds(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const int n = static_cast<int>(context_->dimension());
        if (!x.allFinite())
            return false;
        if (!context_->withinBounds(x.head(n)))
            return false;
        for (int d = n; d < dim_; ++d)
            if (x[d] < lo_[d] - 1e-12 || x[d] > hi_[d] + 1e-12)
                return false;
        return true;
    }

    bool CGCPSpace::isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return withinBounds(x) && constraint_->distance(x) <= 10.0 * constraint_->getTolerance() &&
               collisionFreeAtRest(x);
    }

    bool CGCPSpace::isValidProjected(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return withinBounds(x) && collisionFreeAtRest(x);
    }

    bool CGCPSpace::collisionFreeAtRest(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const int n = static_cast<int>(context_->dimension());
        Placement p;
        p.region = region_;
        p.x = x[dim_ - 3];
        p.y = x[dim_ - 2];
        p.theta = x[dim_ - 1];
        return !context_->collision().inCollision(context_->data(), x.head(n), context_->atRest(p));
    }

    bool CGCPSpace::connect(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                            std::vector<Eigen::VectorXd> *path) const
    {
        ob::State *sa = css_->allocState();
        ob::State *sb = css_->allocState();
        static_cast<Eigen::Map<Eigen::VectorXd> &>(*sa->as<ob::ConstrainedStateSpace::StateType>()) = a;
        static_cast<Eigen::Map<Eigen::VectorXd> &>(*sb->as<ob::ConstrainedStateSpace::StateType>()) = b;
        std::vector<ob::State *> geodesic;
        bool ok = css_->discreteGeodesic(sa, sb, false, &geodesic);
        if (ok && !geodesic.empty())
        {
            // discreteGeodesic stops within delta of b: the end must be b itself, and b must be reachable
            const auto *last = geodesic.back()->as<ob::ConstrainedStateSpace::StateType>();
            ok = (Eigen::VectorXd(*last) - b).norm() <= 2.0 * css_->getDelta() && isValid(b);
        }
        if (ok && path != nullptr)
        {
            path->clear();
            path->reserve(geodesic.size() + 1);
            for (ob::State *s : geodesic)
                path->emplace_back(Eigen::VectorXd(*s->as<ob::ConstrainedStateSpace::StateType>()));
            if (path->empty() || (path->back() - b).norm() > 0.0)
                path->emplace_back(b);
            if ((path->front() - a).norm() > 0.0)
                path->insert(path->begin(), Eigen::VectorXd(a));
        }
        for (ob::State *s : geodesic)
            css_->freeState(s);
        css_->freeState(sa);
        css_->freeState(sb);
        return ok;
    }

    bool CGCPSpace::extend(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                           std::vector<Eigen::VectorXd> &path) const
    {
        ob::State *sa = css_->allocState();
        ob::State *sb = css_->allocState();
        static_cast<Eigen::Map<Eigen::VectorXd> &>(*sa->as<ob::ConstrainedStateSpace::StateType>()) = a;
        static_cast<Eigen::Map<Eigen::VectorXd> &>(*sb->as<ob::ConstrainedStateSpace::StateType>()) = b;
        std::vector<ob::State *> geodesic;
        const bool reached = css_->discreteGeodesic(sa, sb, false, &geodesic);
        path.clear();
        path.emplace_back(a);
        for (ob::State *s : geodesic)
        {
            Eigen::VectorXd x(*s->as<ob::ConstrainedStateSpace::StateType>());
            if ((x - path.back()).norm() > 0.0)
                path.push_back(std::move(x));
            css_->freeState(s);
        }
        css_->freeState(sa);
        css_->freeState(sb);
        return reached && (path.back() - b).norm() <= 2.0 * css_->getDelta();
    }

    Eigen::VectorXd CGCPSpace::sampleAmbient(ompl::RNG &rng) const
    {
        Eigen::VectorXd x(dim_);
        for (int i = 0; i < dim_; ++i)
            x[i] = sampleCoordinate(i, rng);
        return x;
    }

    double CGCPSpace::sampleCoordinate(int i, ompl::RNG &rng) const
    {
        const ob::RealVectorBounds &b = ambient_->getBounds();
        const auto k = static_cast<std::size_t>(i);
        return b.low[k] < b.high[k] ? rng.uniformReal(b.low[k], b.high[k]) : b.low[k];
    }

    void CGCPSpace::setDelta(double delta)
    {
        css_->setDelta(delta);
    }

    void CGCPSpace::setLambda(double lambda)
    {
        css_->setLambda(lambda);
    }
}  // namespace ompl_manip
