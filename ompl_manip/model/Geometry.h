// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/util/Pose.h"

namespace ompl_manip
{
    /** \brief A triangle mesh, already scaled, in the frame of the geometry that holds it (metres). Immutable once
     * loaded. */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<Eigen::Vector3i> triangles;
        /** \brief Resolved path of the file it came from ("" for generated meshes). */
        std::string source;
    };
    using TriangleMeshPtr = std::shared_ptr<const TriangleMesh>;

    /** \brief One collision shape. Dimensions in metres, in the shape's own frame:
        box centred at the origin with full side lengths \e size; sphere of \e radius; cylinder of \e radius and
        \e length along z, centred; mesh: vertices as given (scale already applied). */
    struct Shape
    {
        enum class Type
        {
            Box,
            Sphere,
            Cylinder,
            Mesh
        };
        Type type{Type::Box};
        Eigen::Vector3d size{Eigen::Vector3d::Zero()};
        double radius{0.0};
        double length{0.0};
        TriangleMeshPtr mesh;

        static Shape box(const Eigen::Vector3d &size);
        static Shape sphere(double radius);
        static Shape cylinder(double radius, double length);
        static Shape fromMesh(TriangleMeshPtr mesh);
        /** \brief "box", "sphere", "cylinder" or "mesh". */
        const char *typeName() const;
    };

    /** \brief A shape placed in a frame: \e origin is the pose of the shape in that frame (URDF <collision><origin>).
     */
    struct CollisionGeometry
    {
        Shape shape;
        Pose origin{Pose::Identity()};
        /** \brief Where it came from, for error messages and the viewer ("link 'forearm_link' collision 0"). */
        std::string label;
    };

    /** \brief A rigid body: geometry in the body frame. Used for the movable object and for each static scene body. */
    struct RigidBody
    {
        std::string name;
        std::vector<CollisionGeometry> geometries;
    };

    /** \brief A static body placed in the world: geometry in world frame is pose * geometry.origin. */
    struct SceneBody
    {
        RigidBody body;
        Pose pose{Pose::Identity()};
    };

    /** \brief The static environment: bodies fixed in the world frame. */
    struct Scene
    {
        std::vector<SceneBody> bodies;
    };

    /** \brief Axis-aligned box around \e g in the frame that holds it (its \e origin applied; for a cylinder the box
        around its own bounding box). */
    Eigen::AlignedBox3d boundingBox(const CollisionGeometry &g);

    /** \brief Axis-aligned box around all geometries of \e body, in the body frame (empty box for no geometry). */
    Eigen::AlignedBox3d boundingBox(const RigidBody &body);

    using RigidBodyPtr = std::shared_ptr<const RigidBody>;
    using ScenePtr = std::shared_ptr<const Scene>;
}  // namespace ompl_manip
