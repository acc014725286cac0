// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/Geometry.h"

ompl_manip::Shape ompl_manip::Shape::box(const Eigen::Vector3d &size)
{
    Shape s;
    s.type = Type::Box;
    s.size = size;
    return s;
}

ompl_manip::Shape ompl_manip::Shape::sphere(double radius)
{
    Shape s;
    s.type = Type::Sphere;
    s.radius = radius;
    return s;
}

ompl_manip::Shape ompl_manip::Shape::cylinder(double radius, double length)
{
    Shape s;
    s.type = Type::Cylinder;
    s.radius = radius;
    s.length = length;
    return s;
}

ompl_manip::Shape ompl_manip::Shape::fromMesh(TriangleMeshPtr mesh)
{
    Shape s;
    s.type = Type::Mesh;
    s.mesh = std::move(mesh);
    return s;
}

const char *ompl_manip::Shape::typeName() const
{
    switch (type)
    {
        case Type::Box:
            return "box";
        case Type::Sphere:
            return "sphere";
        case Type::Cylinder:
            return "cylinder";
        case Type::Mesh:
            return "mesh";
    }
    return "unknown";
}

Eigen::AlignedBox3d ompl_manip::boundingBox(const CollisionGeometry &g)
{
    Eigen::AlignedBox3d box;
    const Shape &s = g.shape;
    if (s.type == Shape::Type::Mesh)
    {
        if (s.mesh)
            for (const auto &v : s.mesh->vertices)
                box.extend(g.origin * v);
        return box;
    }
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (s.type)
    {
        case Shape::Type::Box:
            half = 0.5 * s.size;
            break;
        case Shape::Type::Sphere:
            // A sphere's box does not depend on its orientation.
            return Eigen::AlignedBox3d(g.origin.translation() - Eigen::Vector3d::Constant(s.radius),
                                       g.origin.translation() + Eigen::Vector3d::Constant(s.radius));
        case Shape::Type::Cylinder:
            half = Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length);
            break;
        case Shape::Type::Mesh:
            break;
    }
    for (int corner = 0; corner < 8; ++corner)
        box.extend(g.origin * Eigen::Vector3d((corner & 1) ? half.x() : -half.x(), (corner & 2) ? half.y() : -half.y(),
                                              (corner & 4) ? half.z() : -half.z()));
    return box;
}

Eigen::AlignedBox3d ompl_manip::boundingBox(const RigidBody &body)
{
    Eigen::AlignedBox3d box;
    for (const auto &g : body.geometries)
        box.extend(boundingBox(g));
    return box;
}
