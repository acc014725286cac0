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
        motions. Consecutive segments share their boundary waypoint. The role says what the motion is for: a free
        motion, or one of the straight Cartesian motions a problem may ask for (GraspClass::approach / retreat,
        PlacementRegion::liftDistance): approach and retreat are transits, lift and set-down are transfers. */
    struct PathSegment
    {
        enum class Kind
        {
            Transit,
            Transfer
        };
        enum class Role
        {
            /** \brief Any motion of its kind (the only role of a problem that asks for no approach motions). */
            Free,
            /** \brief Transit ending at a grasp: the gripper moves straight along the grasp class's approach. */
            Approach,
            /** \brief Transit starting at a release: the gripper leaves straight along the class's retreat. */
            Retreat,
            /** \brief Transfer starting at a placement: the object moves straight along the region's lift. */
            Lift,
            /** \brief Transfer ending at a placement: the object comes down straight along the region's lift. */
            SetDown
        };
        Kind kind{Kind::Transit};
        Role role{Role::Free};
        /** \brief Transit: where the object rests. */
        Placement placement;
        /** \brief Transfer: how the object is held. */
        Grasp grasp;
        std::vector<Eigen::VectorXd> waypoints;

        /** \brief Sum of joint-space Euclidean distances between waypoints. */
        double length() const;
    };

    /** \brief Name of a role in path files: "free", "approach", "retreat", "lift", "set_down". */
    const char *roleName(PathSegment::Role role);
    /** \brief The role named \e name (roleName()); false if there is none. */
    bool roleFromName(const std::string &name, PathSegment::Role &role);
    /** \brief The kind a segment of \e role has (Free: either; returns \e kind itself). */
    PathSegment::Kind roleKind(PathSegment::Role role, PathSegment::Kind kind);

    /** \brief Sum of the Euclidean distances between consecutive \e waypoints (joint space; pairs of different sizes,
        which no valid path has, count 0). */
    double waypointsLength(const std::vector<Eigen::VectorXd> &waypoints);

    /** \brief The solution of a manipulation query: alternating transit and transfer segments. */
    struct ManipulationPath
    {
        std::vector<PathSegment> segments;
        /** \brief Free-form figures of the run that produced it (planner name, graph sizes), written to JSON. What a
            fixed seed reproduces: no wall-clock time belongs here (see \e timing). */
        std::map<std::string, std::string> info;
        /** \brief Wall-clock figures of the run (s) by name, e.g. "total", "cgcp", "transit", "transfer". They differ
            between two runs of one seed, so they are written only when asked (PathJsonOptions::timing): two runs
            that find the same path write byte-identical files. */
        std::map<std::string, double> timing;

        /** \brief Number of transfers minus one, for transfers separated by a transit (each is a release + regrasp). */
        unsigned int numRegrasps() const;
        unsigned int numTransfers() const;
        /** \brief Number of segments whose role is not Free (approaches, retreats, lifts and set-downs). */
        unsigned int numApproachMotions() const;
        double length() const;
        /** \brief World pose of the object at waypoint \e i of segment \e s (FK for transfers). */
        Pose objectPoseAt(const ManipulationProblem &problem, KinematicsData &data, std::size_t s, std::size_t i) const;
    };

    /** \brief What writePathJson() writes besides the path. */
    struct PathJsonOptions
    {
        /** \brief Also write ManipulationPath::timing, as the object "timing" (seconds by name). */
        bool timing{false};
    };

    /** \brief Deepest nesting of arrays and objects readPathJson() accepts (a path file needs 5: document, segments,
        segment, waypoints, waypoint); deeper documents are rejected while parsing, before they can exhaust the
        stack of code that walks them. */
    constexpr int MAX_PATH_JSON_DEPTH = 16;

    /** \brief Writes \e path as JSON (docs/path-format.md, "format": "ompl_manip.path", "version": 1).
        Throws Exception if the file cannot be written. */
    void writePathJson(const ManipulationProblem &problem, const ManipulationPath &path, const std::string &file,
                       const PathJsonOptions &options = PathJsonOptions());
    /** \brief JSON text of writePathJson. */
    std::string pathToJson(const ManipulationProblem &problem, const ManipulationPath &path,
                           const PathJsonOptions &options = PathJsonOptions());
    /** \brief Reads a path file written by writePathJson, resolving region and class names against \e problem.
        Throws InputError naming the file and key (unknown region, wrong waypoint size, NaN, wrong version, a
        duplicate key, nesting deeper than MAX_PATH_JSON_DEPTH...). */
    ManipulationPath readPathJson(const ManipulationProblem &problem, const std::string &file);
    /** \brief readPathJson() of the text \e text of a file named \e file (only used in messages). */
    ManipulationPath readPathJsonText(const ManipulationProblem &problem, const std::string &text,
                                      const std::string &file);
}  // namespace ompl_manip
