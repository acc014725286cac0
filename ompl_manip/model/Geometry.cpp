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
