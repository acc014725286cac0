// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Small helpers shared by the planners of this module (ManipulationPlanner, FiniteManipulationPlanner).
#include <ompl/util/Time.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief Two placements (grasps) of one region (class) whose coordinates differ by at most this are the same
        sample: a query node's placement and the node generated there, or two segments that may be merged. The
        values come from one sample and are copied, never recomputed, so the tolerance only absorbs rounding. */
    constexpr double kSameSampleTolerance = 1e-12;

    /** \brief The collision-checking step of exploratory motion checks (rad/m): ManipulationPlanner's default
        explore_resolution, and the step at which both planners test shortcut candidates before confirming an accepted
        one at the solution's step. */
    constexpr double kExploreResolution = 0.02;
    /** \brief The planners' default step for the solution's checks (rad/m, "resolution"): a fifth of the independent
        validator's default step (PathValidatorOptions::resolution = 0.005), so that the validator's samples, which
        fall between ours, rarely find grazing contacts we stepped over. */
    constexpr double kFinalResolution = 0.001;

    /** \brief Same region and x, y, theta within kSameSampleTolerance. */
    inline bool samePlacement(const Placement &a, const Placement &b)
    {
        return a.region == b.region && std::abs(a.x - b.x) <= kSameSampleTolerance &&
               std::abs(a.y - b.y) <= kSameSampleTolerance && std::abs(a.theta - b.theta) <= kSameSampleTolerance;
    }

    /** \brief Same class and parameters within kSameSampleTolerance. */
    inline bool sameGrasp(const Grasp &a, const Grasp &b)
    {
        return a.graspClass == b.graspClass && a.params.size() == b.params.size() &&
               (a.params.size() == 0 || (a.params - b.params).cwiseAbs().maxCoeff() <= kSameSampleTolerance);
    }

    /** \brief Sum of the joint-space lengths of \e segments. */
    inline double segmentsLength(const std::vector<PathSegment> &segments)
    {
        double l = 0.0;
        for (const PathSegment &s : segments)
            l += s.length();
        return l;
    }

    /** \brief A free segment of \e kind along \e waypoints in the mode \e placement (a transit: where the object
        rests) or \e grasp (a transfer: how it is held); the other mode field is the default one. transitSegment()
        and transferSegment() are its two uses. */
    inline PathSegment modeSegment(PathSegment::Kind kind, const Placement &placement, const Grasp &grasp,
                                   std::vector<Eigen::VectorXd> waypoints)
    {
        PathSegment s;
        s.kind = kind;
        s.placement = placement;
        s.grasp = grasp;
        s.waypoints = std::move(waypoints);
        return s;
    }

    /** \brief A transit segment at \e p along \e waypoints. */
    inline PathSegment transitSegment(const Placement &p, std::vector<Eigen::VectorXd> waypoints)
    {
        return modeSegment(PathSegment::Kind::Transit, p, Grasp(), std::move(waypoints));
    }

    /** \brief A transfer segment holding \e g along \e waypoints. */
    inline PathSegment transferSegment(const Grasp &g, std::vector<Eigen::VectorXd> waypoints)
    {
        return modeSegment(PathSegment::Kind::Transfer, Placement(), g, std::move(waypoints));
    }

    /** \brief The object state of a segment's mode: at rest at its placement (transit) or held at its grasp. */
    inline ObjectState segmentObject(const ManipulationContext &ctx, const PathSegment &s)
    {
        return s.kind == PathSegment::Kind::Transit ? ctx.atRest(s.placement) : ctx.attached(s.grasp);
    }

    /** \brief The segments from b to a, given the segments from a to b. */
    inline std::vector<PathSegment> reversedSegments(std::vector<PathSegment> segments)
    {
        std::reverse(segments.begin(), segments.end());
        for (PathSegment &s : segments)
            std::reverse(s.waypoints.begin(), s.waypoints.end());
        return segments;
    }

    /** \brief The motion from \e a to \e b collision-free with \e object at \e resolution and, when that is finer,
        on the sample grid of the independent validator's default resolution too (PathValidatorOptions::resolution):
        sampled checks at two steps find different grazing contacts (a sliver of collision narrower than the step
        between samples), and checking the validator's own grid means a path a planner returns passes the
        validator's default check. */
    bool solutionMotionValid(const ManipulationContext &ctx, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                             const ObjectState &object, double resolution);

    /** \brief Joint-space distance (rad/m) below which a motion of a solution counts as none: its waypoints are the
        same configuration up to IK and projection round-off. */
    constexpr double kTinyMotion = 1e-6;

    /** \brief Removes from \e s each inner waypoint closer than kTinyMotion to a neighbour, where the straight motion
        between its neighbours is valid (solutionMotionValid() at \e resolution); the ends stay. A motion that short
        moves neither robot nor object measurably, so a converted path (toPathGeometric()) cannot tell its mode:
        toManipulationPath() would put it into the neighbouring segment. */
    void dropTinyMotions(const ManipulationContext &ctx, PathSegment &s, double resolution);

    /** \brief Every waypoint of \e s within bounds and every motion valid (solutionMotionValid()) in its mode. */
    bool verifySegment(const ManipulationContext &ctx, const PathSegment &s, double resolution);

    /** \brief A transit or transfer sub-query of \e solver from \e a to \e b with \e object, as both planners run it:
        continuous revolute joints shifted by whole turns so that both ends lie in the planner's sampling bounds
        ([-pi, pi]; OMPL planners reject a start or goal outside them) and the path shifted back, its ends exactly
        \e a and \e b; where no whole turn does but the ends are within a turn of each other, that joint sampled in
        the turn centred between them (SamplingWindowScope); only the straight motion when neither exists. Bounded by
       the solver's work budget and \e ptc (if not null). */
    bool solveSubQuery(const ManipulationContext &ctx, SubQuerySolver &solver, const Eigen::VectorXd &a,
                       const Eigen::VectorXd &b, const ObjectState &object, std::vector<Eigen::VectorXd> &path,
                       const ompl::base::PlannerTerminationCondition *ptc);

    /** \brief Shortcuts \e s inside its own mode (SubQuerySolver::shortcut() of \e transit or \e transfer,
        \e steps attempts drawn with \e rng; 0: nothing): candidates checked at \e coarse, the result kept if the
        whole segment passes verifySegment() at \e resolution; else drawn again with each accepted candidate
        confirmed by solutionMotionValid() at \e resolution, that result kept only if it passes verifySegment(). */
    void shortcutSegment(const ManipulationContext &ctx, SubQuerySolver &transit, SubQuerySolver &transfer,
                         unsigned int steps, ompl::RNG &rng, double coarse, double resolution, PathSegment &s);

    /** \brief Adds the wall-clock time of its scope to an atomic accumulator (seconds): the time columns of the
        statistics. Never a limit: nothing in the planners depends on the value. */
    class ScopedTimer
    {
    public:
        explicit ScopedTimer(std::atomic<double> &total) : total_(total), start_(ompl::time::now())
        {
        }
        ~ScopedTimer()
        {
            const double dt = ompl::time::seconds(ompl::time::now() - start_);
            double cur = total_.load();
            while (!total_.compare_exchange_weak(cur, cur + dt))
            {
            }
        }
        ScopedTimer(const ScopedTimer &) = delete;
        ScopedTimer &operator=(const ScopedTimer &) = delete;

    private:
        std::atomic<double> &total_;
        ompl::time::point start_;
    };
}  // namespace ompl_manip
