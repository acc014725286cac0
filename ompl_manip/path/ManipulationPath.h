// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip
{
    /** \brief One elementary path of a manipulation solution. Transit: the robot moves, the object rests at
        \e placement. Transfer: the robot carries the object at the constant \e grasp (object pose = gripper pose *
        inverse(gripperInObject(grasp))). Waypoints are group configurations joined by straight joint-space
        motions. Consecutive segments share their boundary waypoint. */
    struct PathSegment
    {
        enum class Kind
        {
            Transit,
            Transfer
        };
        Kind kind{Kind::Transit};
        /** \brief Transit: where the object rests. */
        Placement placement;
        /** \brief Transfer: how the object is held. */
        Grasp grasp;
        std::vector<Eigen::VectorXd> waypoints;

        /** \brief Sum of joint-space Euclidean distances between waypoints. */
        double length() const;
    };

    /** \brief Sum of the Euclidean distances between consecutive \e waypoints (joint space; pairs of different sizes,
        which no valid path has, count 0). */
    double waypointsLength(const std::vector<Eigen::VectorXd> &waypoints);

    /** \brief The solution of a manipulation query: alternating transit and transfer segments. */
    struct ManipulationPath
    {
        std::vector<PathSegment> segments;
        /** \brief Free-form figures of the run that produced it (planner properties, times), written to JSON. */
        std::map<std::string, std::string> info;

        /** \brief Number of transfers minus one, for transfers separated by a transit (each is a release + regrasp). */
        unsigned int numRegrasps() const;
        unsigned int numTransfers() const;
        double length() const;
        /** \brief World pose of the object at waypoint \e i of segment \e s (FK for transfers). */
        Pose objectPoseAt(const ManipulationProblem &problem, KinematicsData &data, std::size_t s, std::size_t i) const;
    };

    /** \brief Writes \e path as JSON (docs/path-format.md, "format": "ompl_manip.path", "version": 1).
        Throws Exception if the file cannot be written. */
    void writePathJson(const ManipulationProblem &problem, const ManipulationPath &path, const std::string &file);
    /** \brief JSON text of writePathJson. */
    std::string pathToJson(const ManipulationProblem &problem, const ManipulationPath &path);
    /** \brief Reads a path file written by writePathJson, resolving region and class names against \e problem.
        Throws InputError naming the file and key (unknown region, wrong waypoint size, NaN, wrong version...). */
    ManipulationPath readPathJson(const ManipulationProblem &problem, const std::string &file);
}  // namespace ompl_manip
