// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/PlannerData.h>
#include <ompl/base/State.h>

#include <Eigen/Core>
#include <functional>
#include <string>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip
{
    /** \brief How a manipulation path is turned into an HTML replay. */
    struct ReplayOptions
    {
        /** \brief Title of the page; "" uses the problem's name. */
        std::string title;
        /** \brief Largest joint-space step (Euclidean, rad/m) between two consecutive frames of the replay.
            Must be > 0. */
        double maxStep{0.02};
        /** \brief Frames shown per second at speed 1x (so a segment of n frames lasts n / samplesPerSecond s).
            Must be > 0. */
        double samplesPerSecond{30.0};
        /** \brief Optional manipulation graph drawn in the scene (nodes coloured by component = vertex tag, edges
            by ManipulationEdgeKind). Not owned; only read during writeHtmlReplay(). */
        const ompl::base::PlannerData *graph{nullptr};
        /** \brief World position (m) at which a graph vertex's state is drawn. Empty: the default, which reads the
            top-level space (robot joints + object pose): the origin of the object pose if the state is a compound
            state whose second component is an SE3 state, otherwise the gripper position from forward kinematics
            of the first component (a RealVector state of the group's dimension). Return false to skip a vertex. */
        std::function<bool(const ompl::base::State *, Eigen::Vector3d &)> nodePosition;
    };

    /** \brief Writes ONE self-contained HTML file replaying \e path on \e problem with three.js (bundled into the
        file at build time: nothing is fetched when it is opened, it works from file:// offline): scene, robot and
        object drawn like their collision model (robot meshes as their convex hulls when
        problem.collisionOptions.robotMeshesAsConvexHulls), play/pause, timeline slider, speed, orbit camera and
        the clickable list of segments. World poses of every link with geometry and of the object are computed
        here with forwardKinematics at steps of at most options.maxStep and embedded as JSON
        (docs/viewer.md describes it). Throws Exception on an empty path, a waypoint of the wrong size or not
        finite, bad options, or when the file cannot be written. */
    void writeHtmlReplay(const ManipulationProblem &problem, const ManipulationPath &path, const std::string &file,
                         const ReplayOptions &options = ReplayOptions());

    /** \brief The HTML text written by writeHtmlReplay(). */
    std::string htmlReplay(const ManipulationProblem &problem, const ManipulationPath &path,
                           const ReplayOptions &options = ReplayOptions());

    /** \brief Only the embedded replay data (JSON text, "format": "ompl_manip.replay", "version": 1). */
    std::string replayDataJson(const ManipulationProblem &problem, const ManipulationPath &path,
                               const ReplayOptions &options = ReplayOptions());
}  // namespace ompl_manip
