// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: "unnecessary regrasps removed" (section 3.3 of the paper).
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief Removes regrasps from a solution (segments alternating transit, transfer, ..., transit, as
        mergeSegments() leaves them) by carrying the object along the solution's own object trajectory with fewer
        grasps.

        Tracking: a grasp g follows the object through a transfer made with another grasp when, at each step of that
        transfer (its motions subdivided into joint steps of at most kTrackStep), the gripper pose the object's pose
        asks of g is reached by damped least squares from the previous joints (moveGripperTo(), no restart: the arm
        stays on its branch), each joint moving at most CartesianLineOptions::maxJointStep, within the bounds, and
        every motion collision-free with the object held at g. The tracked joints are then thinned (each waypoint
        joined to the furthest later one the straight motion reaches).

        Forward pass: each transfer's grasp tracks the later transfers as far as it can; the furthest reach first,
        the release there (a transit sub-query to the configuration the solution reaches at the end of that release)
        replaces every segment in between. Backward pass: each transfer's grasp tracks the earlier transfers
        backwards, and a transit sub-query from the start of the release before the earliest one reached replaces
        the segments in between (the final grasp carrying the object from an early placement: the case the forward
        pass cannot see). Sampled pass: at each remaining regrasp, kSampledGrasps grasps of the class are sampled (IK
        at the regrasp's placement, seeded by the release); the one whose tracking reaches furthest over the
        transfers on both sides (at least two of them) replaces them, joined by transit sub-queries at both ends.
        Meeting pass: at two regrasps in a row, the grasp before them tracks the transfer between them forwards and
        the grasp after them backwards; where the two reaches overlap at a placement of the object, one regrasp
        there (a transit sub-query) replaces both.
        Planned pass: at each regrasp still left, the earlier grasp tracks the next transfer as far as it can and a
        transfer sub-query carries the object on to where that transfer leaves it (then a transit sub-query to the
        next release's end), else the later grasp the same way backwards; its sub-queries get the whole
        subquery_checks (FullBudgetScope, as the meeting pass's), since a success removes a regrasp.
        At most removal_queries releases are tried per transfer and direction.
        Shortcut pass, last, with the adaptive budgets: for two placements of the path (the furthest apart first),
        one grasp held at both carries the object from the one to the other and replaces every regrasp in between
        (a CG∩CP path that slides along the edge of the arm's reach, refined into many small re-grips, becomes one
        carry); where no grasp is held at both, one regrasp at a new placement where the grasps at both ends hold
        the object.
        When the problem asks for approach motions, a new grasp or release is kept only where they are feasible
        (approachMotionsFeasible()). */
    class RegraspRemover
    {
    public:
        explicit RegraspRemover(PlannerCore &core) : c_(core), shortcutPlans_(core.params.removalQueries)
        {
        }

        /** \brief Rewrites \e segs (then merged by mergeSegments()). Bounded by the sub-query budgets and the
            termination condition; a removal that fails leaves the segments it would have replaced as they were. */
        void removeRegrasps(std::vector<PathSegment> &segs);

        /** \brief Largest joint step (rad or m, max norm) of the tracked transfer's motions between two tracking
            steps. */
        static constexpr double kTrackStep = 0.02;
        /** \brief Grasps sampled at each regrasp by the sampled pass. */
        static constexpr unsigned int kSampledGrasps = 8;

        /** \brief Tracking (see the class): grasp \e g follows the object through transfer \e s, forwards from its
            first waypoint or (\e backward) from its last; \e W holds the joints holding \e g where the tracking
            starts (W.back()) and gets one configuration per tracking step appended. False at the first step that
            fails (W then holds the steps before it). */
        bool track(const PathSegment &s, const Grasp &g, bool backward, std::vector<Eigen::VectorXd> &W) const;

        /** \brief \e W (motions holding \e g, each valid) with as few waypoints as greedy furthest jumps give: from
            each kept waypoint, the furthest later one (found by doubling the jump) the straight motion reaches. */
        std::vector<Eigen::VectorXd> thin(const std::vector<Eigen::VectorXd> &W, const Grasp &g) const;

        // The passes on their own (removeRegrasps() runs them in this order: forward, backward, sampled, meeting,
        // planned, shortcut); each takes segments that alternate transit, transfer, ..., transit and leaves them so.

        /** \brief Forward pass from transfer \e a; true when it removed a regrasp (segs rewritten). */
        bool extendForward(std::vector<PathSegment> &segs, std::size_t a);
        /** \brief Backward pass from transfer \e b; returns the index of the rewritten transfer, or \e b. */
        std::size_t extendBackward(std::vector<PathSegment> &segs, std::size_t b);
        /** \brief Sampled pass at the regrasp transit \e k (between transfers k - 1 and k + 1); true when it removed
            a regrasp (segs rewritten). */
        bool replaceAround(std::vector<PathSegment> &segs, std::size_t k);
        /** \brief Planned pass at the regrasp transit \e k: the grasp of transfer k - 1 carries the object on to
            where transfer k + 1 leaves it (IK there, a transfer sub-query, a transit sub-query to the release's end);
            true when it removed the regrasp (segs rewritten). */
        bool bridgeForward(std::vector<PathSegment> &segs, std::size_t k);
        /** \brief Planned pass backwards: the grasp of transfer k + 1 takes the object where transfer k - 1 takes it
            (IK there, a transit sub-query from the earlier release's start, a transfer sub-query to transfer k + 1). */
        bool bridgeBackward(std::vector<PathSegment> &segs, std::size_t k);
        /** \brief Meeting pass at the regrasps \e k and k + 2: where the earlier grasp's forward and the later grasp's
            backward tracking of transfer k + 1 overlap at a placement, one regrasp there replaces both. */
        bool meetAcross(std::vector<PathSegment> &segs, std::size_t k);
        /** \brief Shortcut pass from transit \e i to transit \e j (both even, j >= i + 4): one grasp held at both
            placements (the grasp of transfer i + 1, that of transfer j - 1, then kSampledGrasps sampled in their
            classes) carries the object from the one to the other by a transfer sub-query, joined to the path by
            transit sub-queries; replaces the (j - i) / 2 - 1 regrasps in between. At most removal_queries grasps
            held at both ends are tried, the first by sub-queries while the pass has some left (shortcutPlans_), the
            others by straight motions only (most pairs of placements far apart have no carry: sub-queries for each
            would cost more than the rest of the solution); then regraspAcross(). */
        bool shortcutAcross(std::vector<PathSegment> &segs, std::size_t i, std::size_t j);
        /** \brief The rest of shortcutAcross() when no one grasp carries the object from transit \e i to transit \e j
            (j >= i + 6): one regrasp instead of the (j - i) / 2 - 1 in between, at a placement sampled in the
            regions (up to kShortcutPlacements draws) where the grasp of transfer i + 1 and that of transfer j - 1
            both hold the object; two transfers and a transit there, by sub-queries for the first placement held by
            both (as in shortcutAcross()), by straight motions for the others (at most removal_queries). */
        bool regraspAcross(std::vector<PathSegment> &segs, std::size_t i, std::size_t j);
        /** \brief Placements drawn by regraspAcross() for one pair of transits. */
        static constexpr unsigned int kShortcutPlacements = 32;
        /** \brief shortcutAcross() over every pair of transits, the widest spans first, again after each success. */
        void shortcutRegrasps(std::vector<PathSegment> &segs);
        /** \brief A configuration \e q (IK seeded at \e seed) holding the object at rest at \e p with \e g, valid at
            rest and held, keeping the approach motions the problem asks for. */
        bool graspAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed, Eigen::VectorXd &q) const;
        /** \brief The new grasp or release of \e g with joints \e q and the object at rest at \e p keeps the motions
            the problem asks for. */
        bool keepsApproachMotions(const Eigen::VectorXd &q, const Grasp &g, const Placement &p) const;

    private:
        /** \brief A transfer holding \e g (non-null) or a transit at \e p from \e a to \e b: a sub-query when
            \e plan, else the straight motion only. */
        bool carryOrTransit(bool plan, const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp *g,
                            const Placement *p, std::vector<Eigen::VectorXd> &path);

        PlannerCore &c_;
        /** \brief Pairs of transits the shortcut pass may still try by sub-queries (removal_queries per pass, the
            widest spans first); the others get straight motions only. */
        unsigned int shortcutPlans_{0};
    };
}  // namespace ompl_manip
