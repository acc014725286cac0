// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/IndexedIntervalSpace.h"

namespace ompl_manip
{
    /** \brief Uniform random placement of region \e r (index \e region): x, y, theta each uniform in its interval
        by sampleIntervalUniform(), in that order. Used by PlacementSpace's sampler and
        ManipulationContext::samplePlacement(). */
    Placement samplePlacementOfRegion(const PlacementRegion &r, int region, ompl::RNG &rng);

    /** \brief The placement space P = union of the continuous placement regions P_j (paper section 2): state =
        (region index, x (m), y (m), theta (rad)) with x in [xMin, xMax], y in [yMin, yMax], theta in
        [thetaMin, thetaMax] of that region, in the region's support frame. theta wraps (angular distance,
        short-way interpolation) iff the region's theta interval spans a full turn (2 pi). Distance and
        interpolation: see IndexedIntervalSpace (different regions are classDistance() apart; interpolation jumps
        at t >= 0.5). */
    class PlacementSpace : public IndexedIntervalSpace
    {
    public:
        /** \brief Built from problem->placements (copied at construction). Throws Exception if there is no region
            or an interval is invalid. */
        explicit PlacementSpace(ManipulationProblem::ConstPtr problem);

        const ManipulationProblem &problem() const
        {
            return *problem_;
        }
        /** \brief Writes \e p into \e state (throws Exception if its region index is out of range). Values are
            copied as they are (no clamping). */
        void placementToState(const Placement &p, ompl::base::State *state) const;
        /** \brief The placement stored in \e state (throws Exception if its region index is out of range). */
        Placement stateToPlacement(const ompl::base::State *state) const;

    private:
        ManipulationProblem::ConstPtr problem_;
    };
}  // namespace ompl_manip
