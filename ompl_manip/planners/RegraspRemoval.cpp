// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/RegraspRemoval.h"

#include "ompl_manip/planners/CGCPRefinement.h"
#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    bool RegraspRemover::shortcutTo(const std::vector<PathSegment> &segs, std::size_t a, std::size_t t, bool &reachable,
                                    unsigned int &plannedCarries, PathSegment &carry, PathSegment &release)
    {
        const Grasp gA = segs[a].grasp;
        const Placement pt = segs[t].placement;
        ManipulationNode v;
        // holding g_A at p_t must be possible at all (IK, cheap): placements out of reach with g_A do not use up one
        // of the few sub-query tries
        reachable = nodes_.nodeAt(pt, gA, segs[t].waypoints.front(), v);
        if (!reachable)
            return false;
        std::vector<Eigen::VectorXd> carried, released;
        const Eigen::VectorXd &from = segs[a].waypoints.front();
        const bool ok = c_.straightTransfer(from, v.q, gA, carried) ||
                        (plannedCarries++ < c_.params.removalQueries && c_.transferPath(from, v.q, gA, carried));
        if (!ok || !c_.transitPath(v.q, segs[t].waypoints.back(), pt, released))
            return false;
        carry = transferSegment(gA, std::move(carried));
        release = transitSegment(pt, std::move(released));
        return true;
    }

    void RegraspRemover::removeRegrasps(std::vector<PathSegment> &segs)
    {
        unsigned int plannedCarries = 0;
        for (std::size_t a = 0; a < segs.size(); ++a)
        {
            if (segs[a].kind != PathSegment::Kind::Transfer)
                continue;
            unsigned int tries = 0;
            for (std::size_t t = segs.size() - 1; t > a + 1 && tries < 4; --t)
            {
                if (c_.stop())
                    return;
                if (segs[t].kind != PathSegment::Kind::Transit || segs[t - 1].kind != PathSegment::Kind::Transfer)
                    continue;
                bool reachable = false;
                PathSegment carry, release;
                const bool ok = shortcutTo(segs, a, t, reachable, plannedCarries, carry, release);
                if (reachable)
                    ++tries;
                if (!ok)
                    continue;
                std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(a));
                out.push_back(std::move(carry));
                out.push_back(std::move(release));
                out.insert(out.end(), segs.begin() + static_cast<long>(t) + 1, segs.end());
                segs = std::move(out);
                break;
            }
        }
        mergeSegments(segs);
    }
}  // namespace ompl_manip
