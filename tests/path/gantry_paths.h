// SPDX-License-Identifier: BSD-3-Clause
// Hand-made manipulation paths on tests/resources/problems/validator_gantry.yaml (4-DOF gantry, bar, table,
// pillar). The gantry's gripper pose is Trans(x, y, z) * Rz(yaw), so a configuration holding the bar at placement
// (x, y, theta) with grasp (slide, twist) is the closed form
//   q = (x + slide cos(theta), y + slide sin(theta), 0.022, theta + twist)
// (0.022 = stable height 0.02 + clearance 0.002): no IK, no planner code.
#pragma once
#include <cmath>
#include <string>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "test_util.h"

namespace gantry
{
    using ompl_manip::Grasp;
    using ompl_manip::ManipulationPath;
    using ompl_manip::PathSegment;
    using ompl_manip::Placement;

    inline std::string problemFile()
    {
        return ompl_manip_test::resource("problems/validator_gantry.yaml");
    }

    /** \brief Height (m) of the gripper while moving above the table. */
    constexpr double LIFT = 0.3;

    inline Placement placement(double x, double y, double theta)
    {
        Placement p;
        p.region = 0;
        p.x = x;
        p.y = y;
        p.theta = theta;
        return p;
    }

    inline Grasp grasp(double slide, double twist)
    {
        Grasp g;
        g.graspClass = 0;
        g.params = Eigen::Vector2d(slide, twist);
        return g;
    }

    inline Eigen::VectorXd q(double x, double y, double z, double yaw)
    {
        return Eigen::Vector4d(x, y, z, yaw);
    }

    /** \brief The configuration holding the bar at \e p with \e g (closed form above). */
    inline Eigen::VectorXd holding(const Placement &p, const Grasp &g)
    {
        return q(p.x + g.params[0] * std::cos(p.theta), p.y + g.params[0] * std::sin(p.theta), 0.022,
                 p.theta + g.params[1]);
    }

    inline Eigen::VectorXd lifted(Eigen::VectorXd c, double z = LIFT)
    {
        c[2] = z;
        return c;
    }

    inline Eigen::VectorXd home()
    {
        return q(0, 0, LIFT, 0);
    }

    inline Placement startPlacement()
    {
        return placement(-0.3, 0.0, 0.0);
    }

    inline Placement goalPlacement()
    {
        return placement(0.3, 0.2, M_PI / 2);
    }

    inline PathSegment transit(const Placement &p, std::vector<Eigen::VectorXd> waypoints)
    {
        PathSegment s;
        s.kind = PathSegment::Kind::Transit;
        s.placement = p;
        s.waypoints = std::move(waypoints);
        return s;
    }

    inline PathSegment transfer(const Grasp &g, std::vector<Eigen::VectorXd> waypoints)
    {
        PathSegment s;
        s.kind = PathSegment::Kind::Transfer;
        s.grasp = g;
        s.waypoints = std::move(waypoints);
        return s;
    }

    /** \brief Pick at the start placement with \e g, carry, place at the goal placement, go home: 3 segments. */
    inline ManipulationPath pickPlace(const Grasp &g = grasp(0.03, 0.1))
    {
        const Placement p0 = startPlacement(), p1 = goalPlacement();
        const Eigen::VectorXd a = holding(p0, g), b = holding(p1, g);
        ManipulationPath path;
        path.segments.push_back(transit(p0, {home(), lifted(a), a}));
        path.segments.push_back(transfer(g, {a, lifted(a), lifted(b), b}));
        path.segments.push_back(transit(p1, {b, lifted(b), home()}));
        return path;
    }

    /** \brief Pick with g1, put the bar down at the intermediate placement \e mid, regrasp with g2, carry it to
        the goal, go home: 5 segments, 1 regrasp. */
    inline ManipulationPath withRegrasp(const Placement &mid, const Grasp &g1 = grasp(0.03, 0.1),
                                        const Grasp &g2 = grasp(-0.04, -0.15))
    {
        const Placement p0 = startPlacement(), p1 = goalPlacement();
        const Eigen::VectorXd a = holding(p0, g1), m1 = holding(mid, g1), m2 = holding(mid, g2), b = holding(p1, g2);
        ManipulationPath path;
        path.segments.push_back(transit(p0, {home(), lifted(a), a}));
        path.segments.push_back(transfer(g1, {a, lifted(a), lifted(m1), m1}));
        path.segments.push_back(transit(mid, {m1, lifted(m1), lifted(m2), m2}));
        path.segments.push_back(transfer(g2, {m2, lifted(m2), lifted(b), b}));
        path.segments.push_back(transit(p1, {b, lifted(b), home()}));
        path.info["planner"] = "hand-made";
        path.info["note"] = "validator test path with one regrasp";
        return path;
    }
}  // namespace gantry
