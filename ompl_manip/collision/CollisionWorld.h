// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/model/Geometry.h"
#include "ompl_manip/model/PlanningGroup.h"

namespace ompl_manip
{
    /** \brief Where the movable object is during a check. */
    struct ObjectState
    {
        enum class Mode
        {
            /** \brief No object in the world (robot and scene only). */
            Absent,
            /** \brief At rest at world pose \e pose: checked against scene and every robot link. */
            AtRest,
            /** \brief Grasped: world pose = gripper pose * \e grasp; checked against the scene and every robot link
                except the group's gripper links (the grasping gripper touches it). */
            Attached
        };
        Mode mode{Mode::Absent};
        /** \brief AtRest: pose of the object in the world. */
        Pose pose{Pose::Identity()};
        /** \brief Attached: pose of the object in the gripper frame. */
        Pose grasp{Pose::Identity()};

        static ObjectState absent()
        {
            return {};
        }
        static ObjectState atRest(const Pose &worldPose)
        {
            ObjectState s;
            s.mode = Mode::AtRest;
            s.pose = worldPose;
            return s;
        }
        static ObjectState attached(const Pose &gripper_T_object)
        {
            ObjectState s;
            s.mode = Mode::Attached;
            s.grasp = gripper_T_object;
            return s;
        }
    };

    /** \brief How geometry is turned into FCL objects. */
    struct CollisionOptions
    {
        /** \brief Check robot-link meshes as their convex hulls (qhull) instead of triangle BVHs. Meshes of the
            group's gripper links, of the object and of the scene are always checked as given (BVH): a hull of open
            fingers would fill the space where a grasped or released object sits. The README states which is
            checked. */
        bool robotMeshesAsConvexHulls{true};
    };

    /** \brief The names of the first pair found in collision (for messages and tests). */
    struct CollisionReport
    {
        bool collision{false};
        /** \brief Link name, scene body name or object name of each side of the pair. */
        std::string bodyA, bodyB;
        /** \brief Label of each geometry ("link 'forearm_link' collision 0", or the CollisionGeometry's label). */
        std::string geometryA, geometryB;
        /** \brief What each side is: "link", "scene body" or "object". */
        std::string kindA, kindB;
    };

    class CollisionData;

    /** \brief Immutable collision model of robot (group), movable object and static scene (FCL geometry shared by
        every thread). Pairs checked: robot self (RobotModel::selfCollisionEnabled), robot vs scene, object vs scene,
        object vs robot (minus gripper links when attached). Nothing else is excluded: the object rests a clearance
        above its support and grasps leave the fingers open, so no other contact is ever legal. Robot links that no
        group variable moves belong, with the scene, to the fixed world: pairs among them are never checked (they
        cannot change during planning), each of them is checked against every moving link and the object.
        Each pair is culled by a world-AABB overlap test before FCL's narrow phase; a check stops at the first
        collision. At construction every checked pair is verified to be supported by FCL's collision and distance
       tables; an unsupported pair throws Exception naming both geometries (never reported as "no collision"). */
    class CollisionWorld
    {
    public:
        using ConstPtr = std::shared_ptr<const CollisionWorld>;

        /** \brief \e object may be null (no movable object: only ObjectState::Mode::Absent can be checked) and
            \e scene may be null (empty scene). Throws Exception for a null group, a shape with a non-positive or
            non-finite size, a mesh without triangles or with bad indices, or a pair FCL cannot check.
            Scene and object meshes (and robot meshes when options.robotMeshesAsConvexHulls is false) are
            triangle BVHs: their surfaces collide, a body entirely inside one does not. A robot mesh that spans
            no volume (flat) has no convex hull and is checked as its BVH. */
        CollisionWorld(PlanningGroup::ConstPtr group, RigidBodyPtr object, ScenePtr scene,
                       CollisionOptions options = CollisionOptions());
        ~CollisionWorld();

        const PlanningGroup &group() const
        {
            return *group_;
        }
        const PlanningGroup::ConstPtr &groupPtr() const
        {
            return group_;
        }
        const RigidBodyPtr &object() const
        {
            return object_;
        }
        const ScenePtr &scene() const
        {
            return scene_;
        }
        const CollisionOptions &options() const
        {
            return options_;
        }

        /** \brief True if the robot at group configuration \e q with the object in \e object collides.
            Computes forward kinematics into data. Joint limits are not checked here. */
        bool inCollision(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q, const ObjectState &object,
                         CollisionReport *report = nullptr) const;

        /** \brief Every checked geometry pair in collision at group configuration \e q with the object in \e object
            (not only the first one inCollision() stops at), in checking order; empty when the state is
            collision-free. For messages ("Invalid start") and authoring tools. */
        std::vector<CollisionReport> collidingPairs(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                    const ObjectState &object) const;

        /** \brief Names of the scene bodies whose geometry the straight segment from \e a to \e b (world frame, m)
            touches: solid boxes, spheres, cylinders; meshes by their triangles. In scene order, each once. Used to
            check that a placement's object rests on something. */
        std::vector<std::string> sceneBodiesOnSegment(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;

        /** \brief Smallest distance (m) over all checked pairs; <= 0 when in collision (this implementation returns
            exactly 0 then; +infinity when no pair is checked). */
        double clearance(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                         const ObjectState &object) const;

        /** \brief Checks the straight joint-space motion from \e a to \e b (group configurations) at steps of at most
            \e resolution (Euclidean joint-space distance, rad/m), both ends included. With an attached object the
            object follows the gripper. Returns true if every checked state is collision-free. */
        bool motionValid(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &a,
                         const Eigen::Ref<const Eigen::VectorXd> &b, const ObjectState &object, double resolution,
                         CollisionReport *report = nullptr) const;

        /** \brief World pose of the object for a group configuration (FK for attached objects). Throws Exception
            for ObjectState::Mode::Absent. */
        Pose objectPose(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                        const ObjectState &object) const;

        /** \brief Number of geometry pairs checked in \e mode (after removing disabled, adjacent, gripper-object
            and fixed-world pairs). */
        std::size_t numPairs(ObjectState::Mode mode) const;

        /** \brief Labels of the geometry pairs checked in \e mode, in checking order (for tests and debugging). */
        std::vector<std::pair<std::string, std::string>> checkedPairs(ObjectState::Mode mode) const;

        struct Impl;
        const Impl &impl() const
        {
            return *impl_;
        }

    private:
        PlanningGroup::ConstPtr group_;
        RigidBodyPtr object_;
        ScenePtr scene_;
        CollisionOptions options_;
        std::unique_ptr<Impl> impl_;
    };

    /** \brief Per-thread scratch of a CollisionWorld: kinematics buffers, world poses and AABBs of every geometry,
        FCL request/result structs. One per thread, never shared; e.g. PerThread<CollisionData>
        (util/PerThread.h) in a validity checker. Using it with another world throws Exception. */
    class CollisionData
    {
    public:
        explicit CollisionData(const CollisionWorld &world);
        ~CollisionData();
        CollisionData(const CollisionData &) = delete;
        CollisionData &operator=(const CollisionData &) = delete;

        KinematicsData kinematics;
        /** \brief Configurations placed for a collision check with this data so far (each state of inCollision(),
            motionValid(), clearance()): a count of work done, which, unlike seconds, is the same for the same
            inputs on any machine (the planners budget their sub-queries with it). */
        std::uint64_t checks{0};

        struct Impl;
        Impl &impl()
        {
            return *impl_;
        }

    private:
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_manip
