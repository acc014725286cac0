// SPDX-License-Identifier: BSD-3-Clause
// A hand-made manipulation path on tests/resources/problems/pick_place.yaml for the replay tests: pick the bar at
// its start placement, put it down at an intermediate placement, regrasp it at another grasp, carry it to the goal
// placement, go to the goal configuration (5 segments: transit, transfer, transit = regrasp, transfer, transit).
// Grasp configurations come from the IK solver; nothing is collision-checked (the replay does not need it).
#pragma once
#include <ompl/util/RandomNumbers.h>

#include <stdexcept>
#include <string>

#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip_test
{
    struct ReplayFixture
    {
        ompl_manip::ManipulationProblem::Ptr problem;
        ompl_manip::ManipulationPath path;
    };

    /** \brief Group configuration grasping the object at placement \e p with grasp \e g (IK seeded at \e seed). */
    inline Eigen::VectorXd graspConfiguration(const ompl_manip::ManipulationProblem &problem,
                                              const ompl_manip::Placement &p, const ompl_manip::Grasp &g,
                                              const Eigen::VectorXd &seed)
    {
        ompl_manip::IKOptions options;
        options.maxTime = 1.0;
        options.maxRestarts = 200;
        ompl_manip::IKSolver ik(problem.group, options);
        ompl_manip::KinematicsData data(*problem.robot);
        ompl::RNG rng(42);
        Eigen::VectorXd q;
        const ompl_manip::Pose target = problem.objectPose(p) * problem.gripperInObject(g);
        if (!ik.solve(target, seed, rng, data, q))
            throw std::runtime_error("ReplayFixture: no IK solution for a grasp configuration");
        return q;
    }

    /** \brief \e q with the wrist slide (variable 2 of the SCARA) raised to \e slide metres. */
    inline Eigen::VectorXd lifted(Eigen::VectorXd q, double slide = 0.04)
    {
        q[2] = slide;
        return q;
    }

    inline ReplayFixture makeReplayFixture(const std::string &problemFile)
    {
        using namespace ompl_manip;
        ReplayFixture f;
        f.problem = loadProblem(problemFile);
        const ManipulationProblem &pb = *f.problem;
        Placement middle;
        middle.region = 0;
        middle.x = 0.35;
        middle.y = 0.25;
        middle.theta = 0.0;
        Grasp centre;
        centre.graspClass = 0;
        centre.params = Eigen::VectorXd::Zero(2);
        Grasp shifted = centre;
        shifted.params << 0.12, 0.3;

        const Eigen::VectorXd q0 = pb.start.robot;
        const Eigen::VectorXd pick = graspConfiguration(pb, pb.start.object, centre, q0);
        const Eigen::VectorXd drop = graspConfiguration(pb, middle, centre, pick);
        const Eigen::VectorXd regrasp = graspConfiguration(pb, middle, shifted, drop);
        const Eigen::VectorXd place = graspConfiguration(pb, pb.goal.object, shifted, regrasp);
        const Eigen::VectorXd q1 = pb.goal.robot;

        PathSegment s;
        s.kind = PathSegment::Kind::Transit;
        s.placement = pb.start.object;
        s.waypoints = {q0, lifted(pick), pick};
        f.path.segments.push_back(s);

        s = PathSegment();
        s.kind = PathSegment::Kind::Transfer;
        s.grasp = centre;
        s.waypoints = {pick, lifted(pick), lifted(drop), drop};
        f.path.segments.push_back(s);

        s = PathSegment();
        s.kind = PathSegment::Kind::Transit;
        s.placement = middle;
        s.waypoints = {drop, lifted(drop), lifted(regrasp), regrasp};
        f.path.segments.push_back(s);

        s = PathSegment();
        s.kind = PathSegment::Kind::Transfer;
        s.grasp = shifted;
        s.waypoints = {regrasp, lifted(regrasp), lifted(place), place};
        f.path.segments.push_back(s);

        s = PathSegment();
        s.kind = PathSegment::Kind::Transit;
        s.placement = pb.goal.object;
        s.waypoints = {place, lifted(place), q1};
        f.path.segments.push_back(s);
        f.path.info["source"] = "hand-made test path (tests/io/ReplayFixture.h)";
        return f;
    }

    /** \brief The fixture's path with its vertical pieces as approach, retreat, lift and set-down segments (13
        segments): each transit before a grasp ends with the approach (its last motion, straight down), each one after
        a release starts with the retreat, each transfer starts with the lift and ends with the set-down. */
    inline ompl_manip::ManipulationPath withRoles(const ompl_manip::ManipulationPath &path)
    {
        using ompl_manip::PathSegment;
        ompl_manip::ManipulationPath out;
        out.info = path.info;
        for (std::size_t s = 0; s < path.segments.size(); ++s)
        {
            const PathSegment &seg = path.segments[s];
            const std::vector<Eigen::VectorXd> &w = seg.waypoints;
            const bool transit = seg.kind == PathSegment::Kind::Transit;
            const bool first = transit ? s > 0 : true, last = transit ? s + 1 < path.segments.size() : true;
            const auto piece = [&](std::size_t a, std::size_t b, PathSegment::Role role)
            {
                PathSegment p = seg;
                p.role = role;
                p.waypoints.assign(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b) + 1);
                out.segments.push_back(p);
            };
            const std::size_t n = w.size() - 1;
            const std::size_t a = first ? 1 : 0, b = last ? n - 1 : n;
            if (first)
                piece(0, 1, transit ? PathSegment::Role::Retreat : PathSegment::Role::Lift);
            piece(a, b, PathSegment::Role::Free);
            if (last)
                piece(n - 1, n, transit ? PathSegment::Role::Approach : PathSegment::Role::SetDown);
        }
        return out;
    }
}  // namespace ompl_manip_test
