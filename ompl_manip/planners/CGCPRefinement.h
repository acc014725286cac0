// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: the refinement of a CG∩CP path into transfer and transit pieces with as few
// regrasps as it can find, and the merging of a solution's segments.
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief Section 3.3 of the paper: a CG∩CP path (ambient states of one (class, region) pair: the object at rest
        on its support while the robot holds it) becomes a sequence of transfers (grasp fixed, placement moves) and
        transits (placement fixed, grasp moves), with as few transits (regrasps) as the greedy rule below finds.

        A carry holds one grasp and follows the path's placements, the joints projected onto the grasp at each next
        placement (CGCPConstraint::projectJoints with the grasp fixed), as long as the held state stays valid and the
        motion collision-free. From the start (the path's first grasp), the refiner carries as far as it can; where
        the carry stops before the end it regrasps: among release points (the carry's last placement and one half way)
        and candidate grasps (the grasps of the path's later samples, nearest to the end first, and random grasps of
        the class), it takes the one whose carry reaches furthest (greedy furthest reach, which minimises the number
        of carries when each grasp's reach is an interval of the path), with a transit sub-query from the held
        configuration to the new grasp at the release placement. A grasp that reaches the end is preferred when it is
        the path's last grasp, so that the next segment continues without a regrasp. Where no candidate gets further,
        the path's own samples are used: a release to the path's configuration at the furthest placement the carry
        reached, or one transit + one transfer per geodesic step, subdividing a step whose pieces collide. */
    class CGCPRefiner
    {
    public:
        explicit CGCPRefiner(PlannerCore &core) : c_(core)
        {
        }

        /** \brief Appends the pieces of the CG∩CP path \e X (pair \e sp) to \e out, checked at the context's current
            resolution; false if a step cannot be made valid (or the termination condition became true). */
        bool refine(const CGCPSpace &sp, std::vector<Eigen::VectorXd> X, std::vector<PathSegment> &out);

        /** \brief Candidate grasps tried at each regrasp: this many of the path's later samples, and half as many
            random grasps of the class (at least one each). */
        static constexpr std::size_t kCandidateGrasps = 6;

    private:
        struct Sample
        {
            Eigen::VectorXd q;
            Grasp g;
            Placement p;
        };
        /** \brief A regrasp: at X[k]'s placement, grasp \e g with joints \e q, whose carry reaches X[reach]. */
        struct Regrasp
        {
            std::size_t k{0}, reach{0};
            Grasp g;
            Eigen::VectorXd q;
        };

        Sample at(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t k) const;
        /** \brief \e q = joints holding \e g with the object at \e p, by the joint projection from \e seed. */
        bool fixJoints(const CGCPSpace &sp, const Eigen::VectorXd &seed, const Grasp &g, const Placement &p,
                       Eigen::VectorXd &q) const;
        /** \brief The carry holding \e g from joints \e q0 at X[i]'s placement along the placements of X[i+1], ...,
            motions checked at \e resolution: \e W (if not null) gets the joints at X[i], ..., X[j]; returns j. */
        std::size_t carry(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i, const Grasp &g,
                          const Eigen::VectorXd &q0, double resolution, std::vector<Eigen::VectorXd> *W) const;
        /** \brief The regrasps worth trying after the carry \e W from X[i] (which reaches X[i + W.size() - 1]), the
            furthest reaching first; only those that reach further than the carry itself. */
        std::vector<Regrasp> regraspCandidates(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X,
                                               std::size_t i, const std::vector<Eigen::VectorXd> &W);
        /** \brief Ends the carry \e W (holding \e g from X[i]) at the path's end: the transfer, then the motion to
            the last sample's configuration (a transfer when it holds the same grasp and the motion is free, else a
            transit). */
        bool finish(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i, const Grasp &g,
                    const std::vector<Eigen::VectorXd> &W, std::vector<PathSegment> &out);
        /** \brief Ends the carry \e W from X[i] by a release at the furthest X[k] (k <= i + W.size() - 1) from which
            the robot reaches X[k]'s configuration at rest: a transit sub-query for the longest carry, the straight
            line for shorter ones. Appends transfer + transit and returns k, or returns i when no release works. */
        std::size_t releaseToPath(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                  const Grasp &g, const std::vector<Eigen::VectorXd> &W, std::vector<PathSegment> &out);
        /** \brief One geodesic step from X[i] to X[i+1] as transit + transfer (X[i+1]'s grasp taken at X[i]'s
            placement) or transfer + transit (X[i+1]'s placement reached with X[i]'s grasp); false if neither is
            valid. */
        bool singleStep(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                        std::vector<PathSegment> &out) const;
        /** \brief singleStep()'s two ways from \e a to \e b through one corner configuration (joints projected from
            b's): with \e transitFirst, a transit at a's placement to b's grasp, then a transfer holding it; else a
            transfer holding a's grasp to b's placement, then a transit there. Appends the two pieces when the corner
            is valid and both motions are collision-free; one function, so that both ways make the same checks. */
        bool cornerStep(const CGCPSpace &sp, const Sample &a, const Sample &b, bool transitFirst,
                        std::vector<PathSegment> &out) const;

        PlannerCore &c_;
    };

    /** \brief Joint-space distance (rad, m) below which mergeSegments() takes two consecutive waypoints as one. */
    constexpr double kDuplicateWaypoint = 1e-8;

    /** \brief Merges consecutive segments of the same mode (same placement / grasp) and drops zero-length segments
        whose neighbours then merge (except the first and last: the transits at the start and the goal); removes
        consecutive duplicate waypoints inside segments (closer than kDuplicateWaypoint; the segment's ends are kept
        exactly, at least two waypoints). */
    void mergeSegments(std::vector<PathSegment> &segs);
}  // namespace ompl_manip
