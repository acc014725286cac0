// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: the refinement of a CG∩CP path into transfer and transit pieces, and the
// merging of a solution's segments.
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief Section 3.3 of the paper: a CG∩CP path (ambient states of one (class, region) pair) becomes a
        sequence of transfers (grasp fixed, placement moves) and transits (placement fixed, grasp moves). Greedy:
        from state i, carry the object with X[i]'s grasp along the path's next placements as far as the held state
        stays valid (joints projected with the grasp fixed), then release at the furthest placement from which the
        robot can move to the path's own configuration there; where no carry is possible, one transit + one transfer
        (or transfer + transit) per geodesic step, subdividing a step whose pieces collide. */
    class CGCPRefiner
    {
    public:
        explicit CGCPRefiner(PlannerCore &core) : c_(core)
        {
        }

        /** \brief Appends the pieces of the CG∩CP path \e X (pair \e sp) to \e out, checked at the context's current
            resolution; false if a step cannot be made valid (or the termination condition became true). */
        bool refine(const CGCPSpace &sp, std::vector<Eigen::VectorXd> X, std::vector<PathSegment> &out);

    private:
        struct Sample
        {
            Eigen::VectorXd q;
            Grasp g;
            Placement p;
        };
        Sample at(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t k) const;
        /** \brief \e q = joints holding \e g with the object at \e p, by the joint projection from \e seed. */
        bool fixJoints(const CGCPSpace &sp, const Eigen::VectorXd &seed, const Grasp &g, const Placement &p,
                       Eigen::VectorXd &q) const;
        /** \brief The carry from X[i] with its grasp along the placements of X[i+1], X[i+2], ...: \e W holds the
            joints at X[i], X[i+1], ..., X[j]; returns j. */
        std::size_t carry(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                          std::vector<Eigen::VectorXd> &W) const;
        /** \brief Ends the carry \e W from X[i] by a release at the furthest X[k] (k <= i + W.size() - 1) from which
            the robot reaches X[k]'s configuration at rest: a transit sub-query for the longest carry, the straight
            line for shorter ones. Appends transfer + transit and returns k, or returns i when no release works. */
        std::size_t release(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                            const std::vector<Eigen::VectorXd> &W, std::vector<PathSegment> &out);
        /** \brief One geodesic step from X[i] to X[i+1] as transit + transfer (X[i+1]'s grasp taken at X[i]'s
            placement) or transfer + transit (X[i+1]'s placement reached with X[i]'s grasp); false if neither is
            valid. */
        bool singleStep(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                        std::vector<PathSegment> &out) const;

        PlannerCore &c_;
    };

    /** \brief Merges consecutive segments of the same mode (same placement / grasp) and drops zero-length segments
        whose neighbours then merge (except the first and last: the transits at the start and the goal); removes
        consecutive duplicate waypoints inside segments (keeping at least two). */
    void mergeSegments(std::vector<PathSegment> &segs);
}  // namespace ompl_manip
