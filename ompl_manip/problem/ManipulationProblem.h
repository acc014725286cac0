// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/model/Geometry.h"
#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"

namespace ompl_manip
{
    /** \brief One parameter of a grasp class: a translation along, or a rotation about, axis x/y/z of the grasp
        frame, ranging over [lower, upper] (metres or radians). */
    struct GraspParameter
    {
        enum class Kind
        {
            Translation,
            Rotation
        };
        std::string name;
        Kind kind{Kind::Translation};
        /** \brief 0, 1, 2 for x, y, z. */
        int axis{0};
        double lower{0.0};
        double upper{0.0};
    };

    /** \brief A straight Cartesian motion of the gripper at a grasp, its orientation fixed: the approach that ends
        at the grasp pose, or the retreat that starts there. */
    struct GripperLine
    {
        /** \brief Unit direction of the gripper's motion, in the gripper frame (finalize() normalises it). */
        Eigen::Vector3d direction{0.0, 0.0, 1.0};
        /** \brief Length of the motion (m): in [minDistance, maxDistance], 0 <= minDistance <= maxDistance,
            maxDistance > 0. */
        double minDistance{0.0};
        double maxDistance{0.0};
    };

    /** \brief A continuous grasp class G_i (paper section 2): pose of the gripper frame in the object frame
        object_T_gripper(q) = base * M_1(q_1) * ... * M_k(q_k), each M a translation along / rotation about an axis
        of the frame built so far. */
    struct GraspClass
    {
        std::string name;
        /** \brief T_gi: pose of the gripper frame in the object frame for all parameters at 0. */
        Pose base{Pose::Identity()};
        std::vector<GraspParameter> params;
        /** \brief If set, every grasp of this class is preceded by an approach with the fingers open (object at
            rest): the gripper pose moves along \e approach->direction (gripper frame) by a distance in [min, max] and
            ends at the grasp pose, i.e. it starts at grasp * Trans(-d * direction). */
        std::optional<GripperLine> approach;
        /** \brief If set, every release of this class is followed by a retreat: the gripper leaves the grasp pose
            along \e retreat->direction (gripper frame) by a distance in [min, max]. Unset: the reverse of the
            approach (see retreatMotion()). */
        std::optional<GripperLine> retreat;

        std::size_t dimension() const
        {
            return params.size();
        }
        /** \brief The retreat that applies: \e retreat if set, else the approach reversed (-direction, the same
            distances), else none. */
        std::optional<GripperLine> retreatMotion() const;
        /** \brief object_T_gripper for parameter values \e q (size dimension()). */
        Pose gripperInObject(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        /** \brief Derivative twists: column k = (d translation/dq_k, angular velocity/dq_k) of object_T_gripper,
            expressed in the object frame (6 x dimension()). */
        Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::Ref<const Eigen::VectorXd> &q) const;
        bool contains(const Eigen::Ref<const Eigen::VectorXd> &q, double tolerance = 1e-9) const;
    };

    /** \brief A continuous placement region P_j (paper section 2): object pose
        world_T_object(x, y, theta) = support * Trans(x, y, clearance) * Rz(theta) * stable, with (x, y) in a
        rectangle and theta in an interval. */
    struct PlacementRegion
    {
        std::string name;
        /** \brief Pose of the support frame in the world; its x-y plane is the support surface, z points up. */
        Pose support{Pose::Identity()};
        /** \brief T_pj: a stable pose of the object in the support frame at (x, y, theta) = 0 (resting on z = 0). */
        Pose stable{Pose::Identity()};
        double xMin{0}, xMax{0}, yMin{0}, yMax{0}, thetaMin{0}, thetaMax{0};
        /** \brief Height (m) the object is held above the support, so that resting is not a collision. */
        double clearance{0.001};
        /** \brief Name of the scene body the object rests on in this region; "" for any scene body. Checked by
            ManipulationProblem::finalize() (see checkSupport()). */
        std::string supportBody;
        /** \brief Distance (m) the object is lifted straight along liftDirectionWorld() when it leaves this region,
            and set down along it when it arrives (the object held); 0: no lift (e.g. a push along the floor). */
        double liftDistance{0.0};
        /** \brief Direction of the lift in the world frame (finalize() normalises it); unset: the support normal (the
            support frame's +z). */
        std::optional<Eigen::Vector3d> liftDirection;

        /** \brief The unit lift direction in the world frame: liftDirection if set, else support's +z. */
        Eigen::Vector3d liftDirectionWorld() const;
        /** \brief True when objects leave and reach this region by a lift / set-down (liftDistance > 0). */
        bool hasLift() const
        {
            return liftDistance > 0.0;
        }
        Pose objectPose(double x, double y, double theta) const;
        /** \brief Derivative twists (d translation, angular velocity) of world_T_object w.r.t. (x, y, theta),
            in world coordinates (6 x 3). */
        Eigen::Matrix<double, 6, 3> jacobian(double x, double y, double theta) const;
        bool contains(double x, double y, double theta, double tolerance = 1e-9) const;
        /** \brief If \e worldPose is a pose of this region (up to tolerances), writes its (x, y, theta) and returns
            true: on the plane at \e clearance above the support, rotated about the support's z axis only, (x, y) in
            the rectangle and theta taken modulo 2 pi into [thetaMin, thetaMax]. Otherwise returns false and leaves
            x, y, theta unchanged. */
        bool project(const Pose &worldPose, double &x, double &y, double &theta, double tolerance = 1e-6) const;
    };

    /** \brief Largest magnitude accepted for a number of a problem (a coordinate, a length, an interval end, a joint
        value: metres or radians); larger values are input errors, not planning problems. */
    constexpr double kMaxMagnitude = 1e6;

    /** \brief The support rule of a placement region: the vertical segment (along the support frame's z) through
        the centre of the object's bounding box, from 1 mm above to 5 mm below the support plane, must touch a scene
        body (or region.supportBody) at each corner (x, y) of the rectangle, for theta at both ends of its interval
        and at steps of at most 0.1 rad between. For a uniform object whose centre of mass is that centre, resting
        on a convex support top, this says the object does not tip over an edge anywhere in the region. */
    constexpr double kSupportAbove = 0.001, kSupportBelow = 0.005, kSupportThetaStep = 0.1;

    /** \brief A placement: region index and (x, y, theta). */
    struct Placement
    {
        int region{-1};
        double x{0}, y{0}, theta{0};
    };

    /** \brief A grasp: class index and parameter values. */
    struct Grasp
    {
        int graspClass{-1};
        Eigen::VectorXd params;
    };

    /** \brief A start or goal of the manipulation problem: robot configuration (group variables) and object placement.
     */
    struct ProblemState
    {
        Eigen::VectorXd robot;
        Placement object;
    };

    /** \brief Everything a manipulation query needs. Loaded from YAML by loadProblem(), or filled by hand
        followed by finalize(). */
    struct ManipulationProblem
    {
        using Ptr = std::shared_ptr<ManipulationProblem>;
        using ConstPtr = std::shared_ptr<const ManipulationProblem>;

        /** \brief The file it was read from ("" if built in code). */
        std::string sourceFile;
        std::string name;
        RobotModel::ConstPtr robot;
        PlanningGroup::ConstPtr group;
        RigidBodyPtr object;
        ScenePtr scene;
        std::vector<GraspClass> grasps;
        std::vector<PlacementRegion> placements;
        ProblemState start;
        ProblemState goal;
        /** \brief Planner parameters by name (ManipulationPlanner::params()), as strings. */
        std::map<std::string, std::string> plannerParams;
        /** \brief Default time limit (s) and seed for the CLI/demos; the API caller decides. */
        double timeLimit{10.0};
        unsigned long seed{1};
        CollisionOptions collisionOptions;
        /** \brief Built by finalize(). */
        CollisionWorld::ConstPtr collision;

        /** \brief World pose of the object at a placement. */
        Pose objectPose(const Placement &p) const;
        /** \brief True if some grasp class has an approach or a retreat, or some placement region a lift: the planner
            then adds these motions to its solutions and the validator requires them. */
        bool asksForApproachMotions() const;
        /** \brief Pose of the gripper in the object frame for a grasp. */
        Pose gripperInObject(const Grasp &g) const;

        /** \brief Checks consistency (sizes, NaN, magnitudes up to kMaxMagnitude, intervals, theta and rotation
            intervals at most 2 pi wide, indices, start/goal inside bounds and regions, approach / retreat / lift
            directions non-zero (normalised here) and their distances >= 0 with min <= max), builds the collision world
            and checks that each placement region's object is supported (kSupportAbove). Throws InputError naming
            sourceFile and the offending key. */
        void finalize();
    };

    /** \brief *problem; throws Exception "WHO: null problem" when \e problem is null. For what is built from a
        problem before its members are (GraspSpace, PlacementSpace: their base class's intervals). */
    const ManipulationProblem &requireProblem(const ManipulationProblem::ConstPtr &problem, const std::string &who);

    /** \brief Reads a problem file (docs/problem-format.md). Relative paths in it are relative to the file's
        directory; "${OMPL_MANIP_SHARED_DATA}" in a path expands to that environment variable (default: the
        directory configured at build time). Every error is an InputError "FILE:LINE: key.path: expected ...". */
    ManipulationProblem::Ptr loadProblem(const std::string &yamlPath);
}  // namespace ompl_manip
