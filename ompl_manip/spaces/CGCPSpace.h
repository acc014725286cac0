// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief CG∩CP of grasp class i and placement region j as an ompl::base::Constraint (codimension 6) over the
        ambient vector x = [group joints (n), grasp parameters of class i (k), x, y, theta of region j]:
        F(x) = [t_target - t_gripper ; log(R_gripper^T R_target)] with
        target = region.objectPose(x, y, theta) * class.gripperInObject(q_grasp) (world frame, metres and radians).
        The Jacobian is analytic (joints: kinematics frameJacobian; grasp: GraspClass::jacobian; placement:
        PlacementRegion::jacobian; the log term through the inverse right Jacobian of SO(3)). Thread-safe. */
    class CGCPConstraint : public ompl::base::Constraint
    {
    public:
        CGCPConstraint(ManipulationContext::ConstPtr context, int graspClass, int region);

        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;

        /** \brief Newton projection onto the manifold (all coordinates free), ignoring singular directions below 1e-9
            (rank-deficient constraints such as a 4-DOF arm); true when ||F|| <= tolerance. */
        bool project(Eigen::Ref<Eigen::VectorXd> x) const override;
        using ompl::base::Constraint::project;

        /** \brief Newton projection onto the manifold with only the joints free (grasp and placement fixed).
            \e x is modified in place; true when ||F|| <= tolerance within the iteration budget. */
        bool projectJoints(Eigen::Ref<Eigen::VectorXd> x) const;

        /** \brief Number of joints n, grasp parameters k. */
        int numJoints() const
        {
            return nq_;
        }
        int numGraspParams() const
        {
            return nk_;
        }

    private:
        /** \brief Target pose (world) and its derivative twists w.r.t. grasp and placement coordinates. */
        void target(const Eigen::Ref<const Eigen::VectorXd> &x, Pose &T) const;
        /** \brief jacobian() when the context's kinematics data already holds the forward kinematics of x's joints
            (as function() leaves it): the Newton loops evaluate F and J at each iterate with one FK. */
        void jacobianAfterKinematics(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const;
        /** \brief The Newton projection of project() and projectJoints(): steps J^+ F (minimumNormStep()) on the first
            \e freeCoordinates coordinates of \e x only (n_: all; nq_: the joints, grasp and placement fixed), until
            ||F|| <= tolerance or the iteration budget is spent; false at a non-finite step. One loop for both, so
            that the two projections differ only in which coordinates move. */
        bool newtonProject(Eigen::Ref<Eigen::VectorXd> x, int freeCoordinates) const;

        ManipulationContext::ConstPtr context_;
        int cls_, region_;
        int nq_, nk_;
    };

    /** \brief The minimal-norm least-squares solution J^+ f, ignoring directions whose singular value is below 1e-9
        of the largest (rank-deficient constraints: a 4-DOF gantry's roll and pitch errors vanish identically): the
        Newton step of CG∩CP's projections. With at most 6 rows, rows of J that vanish are dropped (the SVD ignores
        them as well) and the rest, when of full rank and well conditioned, is solved through the LDL^T factor of the
        small Gram matrix (J J^T when J is wide, J^T J when it is tall: the same solution, about 3x cheaper per
        projection than the SVD, bench_cgcp); a condition number of J above about 1e5 falls back to the SVD. */
    Eigen::VectorXd minimumNormStep(const Eigen::Ref<const Eigen::MatrixXd> &J, const Eigen::VectorXd &f);

    /** \brief Inverse of the right Jacobian of SO(3) at rotation vector \e phi: d log(R) = Jr^-1 * (R^T dR)^vee. */
    Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d &phi);

    /** \brief The constrained space of one (grasp class, placement region) pair: ambient RealVectorStateSpace
        (joints + grasp parameters + x, y, theta, bounds from the group, the class intervals and the region's
        rectangle), the CGCPConstraint, a ProjectedStateSpace and a ConstrainedSpaceInformation whose validity
        checker requires ambient bounds and no collision with the object at rest at the placement (fingers open,
        strict). Conversions to/from (q, Grasp, Placement). */
    class CGCPSpace
    {
    public:
        using Ptr = std::shared_ptr<CGCPSpace>;

        CGCPSpace(ManipulationContext::ConstPtr context, int graspClass, int region);

        int graspClass() const
        {
            return cls_;
        }
        int region() const
        {
            return region_;
        }
        unsigned int ambientDimension() const
        {
            return static_cast<unsigned int>(dim_);
        }
        const std::shared_ptr<CGCPConstraint> &constraint() const
        {
            return constraint_;
        }
        const std::shared_ptr<ompl::base::ProjectedStateSpace> &space() const
        {
            return css_;
        }
        const std::shared_ptr<ompl::base::ConstrainedSpaceInformation> &spaceInformation() const
        {
            return csi_;
        }

        /** \brief Ambient vector of (q, g, p); g and p must be of this pair. */
        Eigen::VectorXd pack(const Eigen::Ref<const Eigen::VectorXd> &q, const Grasp &g, const Placement &p) const;
        void unpack(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::VectorXd &q, Grasp &g, Placement &p) const;

        /** \brief Projection onto CG∩CP (all coordinates free). */
        bool project(Eigen::Ref<Eigen::VectorXd> x) const;
        /** \brief Within ambient bounds, on the manifold, and collision-free with the object at rest. */
        bool isValid(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** \brief isValid() without the manifold test, for a state that projection just put on the manifold (the
            checker of the geodesics' SpaceInformation). */
        bool isValidProjected(const Eigen::Ref<const Eigen::VectorXd> &x) const;
        /** \brief Within ambient bounds (joints, grasp intervals, region rectangle). */
        bool withinBounds(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** \brief CG∩CP path from \e a to \e b by ProjectedStateSpace::discreteGeodesic (step: setDelta), each state
            valid; on success \e path (if given) holds the states from a to b, both included. */
        bool connect(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                     std::vector<Eigen::VectorXd> *path) const;

        /** \brief Walks the discrete geodesic from \e a towards \e b (ProjectedStateSpace::discreteGeodesic) and
            stops at its first invalid, off-manifold or non-progressing step: \e path holds a and the valid states
            reached, in order (just a if the first step fails). Returns whether b itself was reached. */
        bool extend(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                    std::vector<Eigen::VectorXd> &path) const;

        /** \brief A random ambient vector: joints, grasp parameters and placement uniform in their bounds (not on
            the manifold). */
        Eigen::VectorXd sampleAmbient(ompl::RNG &rng) const;
        /** \brief Coordinate \e i of the ambient vector drawn uniformly in its bounds. */
        double sampleCoordinate(int i, ompl::RNG &rng) const;

        /** \brief Geodesic step (ambient distance) and maximum ratio path length / distance. */
        void setDelta(double delta);
        void setLambda(double lambda);

    private:
        /** \brief The robot at x's joints collision-free with the object at rest at x's placement (fingers open). */
        bool collisionFreeAtRest(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        ManipulationContext::ConstPtr context_;
        int cls_, region_;
        int dim_;
        std::shared_ptr<ompl::base::RealVectorStateSpace> ambient_;
        std::shared_ptr<CGCPConstraint> constraint_;
        std::shared_ptr<ompl::base::ProjectedStateSpace> css_;
        std::shared_ptr<ompl::base::ConstrainedSpaceInformation> csi_;
        Eigen::VectorXd lo_, hi_;
    };
}  // namespace ompl_manip
