// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: "unnecessary regrasps removed" (section 3.3 of the paper).
#include "ompl_manip/planners/NodeGeneration.h"
#include "ompl_manip/planners/PlannerCore.h"

namespace ompl_manip
{
    /** \brief Removes regrasps from a solution: for each transfer A (grasp g_A), tries (furthest first; at most 4
        candidates at which g_A is reachable by IK) to carry the object with g_A directly to the placement of a later
        release transit T and to move from there to T's end: transfer(g_A) + transit replace every segment from A to
        T. The carry is the straight joint-space motion, and a transfer sub-query only for the first removal_queries
        carries of a solution whose straight line is blocked; the release is a transit sub-query. */
    class RegraspRemover
    {
    public:
        RegraspRemover(PlannerCore &core, NodeGenerator &nodes) : c_(core), nodes_(nodes)
        {
        }

        /** \brief Rewrites \e segs (then merged by mergeSegments()). */
        void removeRegrasps(std::vector<PathSegment> &segs);

    private:
        /** \brief The transfer holding \e segs[a]'s grasp from its start to the placement of the release segs[t],
            and the transit from there to segs[t]'s end; false if the grasp does not reach that placement (IK) or
            \e reachable is set and a motion fails. \e plannedCarries counts the carries given a sub-query. */
        bool shortcutTo(const std::vector<PathSegment> &segs, std::size_t a, std::size_t t, bool &reachable,
                        unsigned int &plannedCarries, PathSegment &carry, PathSegment &release);

        PlannerCore &c_;
        NodeGenerator &nodes_;
    };
}  // namespace ompl_manip
