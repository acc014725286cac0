// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/PlacementSpace.h"

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        /** \brief The x, y, theta intervals of region \e r as a class of the space: theta over a full turn wraps. */
        std::vector<IntervalParameter> regionIntervals(const PlacementRegion &r)
        {
            return {{r.xMin, r.xMax, false},
                    {r.yMin, r.yMax, false},
                    {r.thetaMin, r.thetaMax, spansFullTurn(r.thetaMin, r.thetaMax)}};
        }
    }  // namespace

    Placement samplePlacementOfRegion(const PlacementRegion &r, int region, ompl::RNG &rng)
    {
        Placement p;
        p.region = region;
        p.x = sampleIntervalUniform(rng, r.xMin, r.xMax);
        p.y = sampleIntervalUniform(rng, r.yMin, r.yMax);
        p.theta = sampleIntervalUniform(rng, r.thetaMin, r.thetaMax);
        return p;
    }

    PlacementSpace::PlacementSpace(ManipulationProblem::ConstPtr problem)
        : IndexedIntervalSpace(classIntervals(requireProblem(problem, "PlacementSpace").placements, regionIntervals),
                               "Placement")
        , problem_(std::move(problem))
    {
    }

    void PlacementSpace::placementToState(const Placement &p, ompl::base::State *state) const
    {
        if (p.region < 0 || p.region >= static_cast<int>(classCount()))
            throw Exception("PlacementSpace: placement region index " + std::to_string(p.region) +
                            " out of range [0, " + std::to_string(classCount()) + ")");
        auto *s = state->as<StateType>();
        s->index = p.region;
        s->values[0] = p.x;
        s->values[1] = p.y;
        s->values[2] = p.theta;
    }

    Placement PlacementSpace::stateToPlacement(const ompl::base::State *state) const
    {
        const auto *s = state->as<StateType>();
        if (s->index < 0 || s->index >= static_cast<int>(classCount()))
            throw Exception("PlacementSpace: state has region index " + std::to_string(s->index) +
                            " out of range [0, " + std::to_string(classCount()) + ")");
        Placement p;
        p.region = s->index;
        p.x = s->values[0];
        p.y = s->values[1];
        p.theta = s->values[2];
        return p;
    }
}  // namespace ompl_manip
