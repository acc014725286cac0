// SPDX-License-Identifier: BSD-3-Clause
// Small hand-built robots, scenes and meshes for the collision tests.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"

namespace ompl_manip_collision_test
{
    using namespace ompl_manip;

    inline Pose translation(double x, double y, double z)
    {
        Pose p = Pose::Identity();
        p.translation() = Eigen::Vector3d(x, y, z);
        return p;
    }

    inline CollisionGeometry geometry(const Shape &shape, const Pose &origin = Pose::Identity(),
                                      const std::string &label = "")
    {
        CollisionGeometry g;
        g.shape = shape;
        g.origin = origin;
        g.label = label;
        return g;
    }

    /** \brief Builds a RobotModel link by link (joints in topological order). */
    class Builder
    {
    public:
        explicit Builder(const std::string &root, std::vector<CollisionGeometry> geometry = {})
        {
            link(root, std::move(geometry));
        }

        /** \brief Adds \e child under \e parent; non-fixed joints get a variable in [lower, upper]. */
        Builder &joint(const std::string &name, Joint::Type type, const std::string &parent, const std::string &child,
                       const Pose &origin, const Eigen::Vector3d &axis, std::vector<CollisionGeometry> geometry = {},
                       double lower = -M_PI, double upper = M_PI)
        {
            const int c = link(child, std::move(geometry));
            const int p = find(parent);
            Joint j;
            j.name = name;
            j.urdfName = name;
            j.type = type;
            j.parentLink = p;
            j.childLink = c;
            j.origin = origin;
            j.axis = axis.normalized();
            const int ji = static_cast<int>(joints_.size());
            if (type != Joint::Type::Fixed)
            {
                Variable v;
                v.name = name;
                v.joint = ji;
                v.lower = lower;
                v.upper = upper;
                v.bounded = type != Joint::Type::Continuous;
                j.variable = static_cast<int>(variables_.size());
                variables_.push_back(v);
            }
            links_[static_cast<std::size_t>(c)].parentJoint = ji;
            links_[static_cast<std::size_t>(p)].childJoints.push_back(ji);
            joints_.push_back(j);
            return *this;
        }

        std::shared_ptr<RobotModel> build(const std::string &name) const
        {
            return std::make_shared<RobotModel>(name, links_, joints_, variables_);
        }

    private:
        int link(const std::string &name, std::vector<CollisionGeometry> geometry)
        {
            Link l;
            l.name = name;
            l.collisions = std::move(geometry);
            links_.push_back(l);
            return static_cast<int>(links_.size()) - 1;
        }
        int find(const std::string &name) const
        {
            for (std::size_t i = 0; i < links_.size(); ++i)
                if (links_[i].name == name)
                    return static_cast<int>(i);
            throw Exception("test builder: no link " + name);
        }

        std::vector<Link> links_;
        std::vector<Joint> joints_;
        std::vector<Variable> variables_;
    };

    /** \brief A free-flying "mover" link carrying \e shape: prismatic x, y, z then revolute about z
        (configuration (x, y, z, yaw)). The root has no geometry. The gripper is the mover itself when
        \e moverIsGripper, else the geometry-less link "pz" (so that mover meshes may become convex hulls). */
    inline PlanningGroup::ConstPtr moverGroup(const Shape &shape, bool moverIsGripper = false)
    {
        Builder b("world");
        b.joint("x", Joint::Type::Prismatic, "world", "px", Pose::Identity(), Eigen::Vector3d::UnitX(), {}, -5, 5);
        b.joint("y", Joint::Type::Prismatic, "px", "py", Pose::Identity(), Eigen::Vector3d::UnitY(), {}, -5, 5);
        b.joint("z", Joint::Type::Prismatic, "py", "pz", Pose::Identity(), Eigen::Vector3d::UnitZ(), {}, -5, 5);
        b.joint("yaw", Joint::Type::Revolute, "pz", "mover", Pose::Identity(), Eigen::Vector3d::UnitZ(),
                {geometry(shape, Pose::Identity(), "mover")});
        return std::make_shared<PlanningGroup>(b.build("mover_robot"), "world", "mover", std::vector<std::string>{},
                                               Eigen::VectorXd(), Pose::Identity(), Pose::Identity(),
                                               std::vector<std::string>{moverIsGripper ? "mover" : "pz"});
    }

    inline ScenePtr sceneOf(const std::vector<std::pair<std::string, CollisionGeometry>> &bodies)
    {
        auto scene = std::make_shared<Scene>();
        for (const auto &[name, g] : bodies)
        {
            SceneBody b;
            b.body.name = name;
            b.body.geometries.push_back(g);
            scene->bodies.push_back(b);
        }
        return scene;
    }

    /** \brief Closed triangle mesh of an axis-aligned box of full sides \e size centred at \e centre. */
    inline TriangleMeshPtr boxMesh(const Eigen::Vector3d &size, const Eigen::Vector3d &centre = Eigen::Vector3d::Zero())
    {
        auto m = std::make_shared<TriangleMesh>();
        const Eigen::Vector3d h = 0.5 * size;
        for (int i = 0; i < 8; ++i)
            m->vertices.emplace_back(
                centre + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
        const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto &f : faces)
        {
            m->triangles.emplace_back(f[0], f[1], f[2]);
            m->triangles.emplace_back(f[0], f[2], f[3]);
        }
        return m;
    }

    /** \brief Appends \e part's triangles to \e m. */
    inline void append(TriangleMesh &m, const TriangleMesh &part)
    {
        const int offset = static_cast<int>(m.vertices.size());
        m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
        for (const auto &t : part.triangles)
            m.triangles.emplace_back(t + Eigen::Vector3i::Constant(offset));
    }

    /** \brief A "U" (cup) open towards +z: a 0.3 x 0.3 floor 0.02 thick at z in [0, 0.02] and four 0.02-thick
        walls up to z = 0.3 around x, y in [-0.15, 0.15]. Its inside (|x|, |y| < 0.13, z in (0.02, 0.3)) is empty,
        but lies within its convex hull. */
    inline TriangleMeshPtr cupMesh()
    {
        auto m = std::make_shared<TriangleMesh>();
        append(*m, *boxMesh({0.3, 0.3, 0.02}, {0, 0, 0.01}));
        append(*m, *boxMesh({0.02, 0.3, 0.3}, {0.14, 0, 0.15}));
        append(*m, *boxMesh({0.02, 0.3, 0.3}, {-0.14, 0, 0.15}));
        append(*m, *boxMesh({0.3, 0.02, 0.3}, {0, 0.14, 0.15}));
        append(*m, *boxMesh({0.3, 0.02, 0.3}, {0, -0.14, 0.15}));
        return m;
    }

    /** \brief A 6-DOF revolute arm of cylinders, boxes and a sphere (reach about 0.9 m, base at the origin, first
        axis vertical); the last link "hand" is the gripper. */
    inline PlanningGroup::ConstPtr sixDofArm()
    {
        const Eigen::Vector3d Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
        Builder b("base", {geometry(Shape::cylinder(0.08, 0.1), translation(0, 0, 0.05))});
        b.joint("j1", Joint::Type::Revolute, "base", "l1", translation(0, 0, 0.1), Z,
                {geometry(Shape::cylinder(0.06, 0.2), translation(0, 0, 0.1))}, -3.0, 3.0);
        b.joint("j2", Joint::Type::Revolute, "l1", "l2", translation(0, 0, 0.2), Y,
                {geometry(Shape::box({0.08, 0.08, 0.4}), translation(0, 0, 0.2))}, -2.0, 2.0);
        b.joint("j3", Joint::Type::Revolute, "l2", "l3", translation(0, 0, 0.4), Y,
                {geometry(Shape::box({0.06, 0.06, 0.3}), translation(0, 0, 0.15))}, -2.6, 2.6);
        b.joint("j4", Joint::Type::Revolute, "l3", "l4", translation(0, 0, 0.3), Z,
                {geometry(Shape::cylinder(0.03, 0.06), translation(0, 0, 0.03))}, -3.0, 3.0);
        b.joint("j5", Joint::Type::Revolute, "l4", "l5", translation(0, 0, 0.06), Y, {geometry(Shape::sphere(0.035))},
                -2.0, 2.0);
        b.joint("j6", Joint::Type::Revolute, "l5", "hand", translation(0, 0, 0.05), Z,
                {geometry(Shape::box({0.08, 0.02, 0.04}), translation(0, 0, 0.02))}, -3.0, 3.0);
        return std::make_shared<PlanningGroup>(b.build("six_dof_arm"), "base", "hand");
    }

    /** \brief 12 boxes on a ring of radius 0.35 .. 0.7 m around the arm, heights 0.1 .. 0.9 m. */
    inline ScenePtr twelveBoxes()
    {
        std::vector<std::pair<std::string, CollisionGeometry>> bodies;
        for (int i = 0; i < 12; ++i)
        {
            const double angle = i * (2.0 * M_PI / 12.0) + 0.1 * (i % 3);
            const double r = 0.35 + 0.03 * ((i * 7) % 12);
            const double z = 0.1 + 0.07 * ((i * 5) % 12);
            const Eigen::Vector3d size(0.06 + 0.01 * (i % 4), 0.08 + 0.01 * ((i + 1) % 5), 0.1 + 0.02 * (i % 3));
            Pose p = translation(r * std::cos(angle), r * std::sin(angle), z);
            p.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            bodies.emplace_back("box" + std::to_string(i), geometry(Shape::box(size), p));
        }
        return sceneOf(bodies);
    }
}  // namespace ompl_manip_collision_test
