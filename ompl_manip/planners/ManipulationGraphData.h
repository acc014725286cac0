// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>

namespace ompl_manip
{
    /** \brief Kind of an edge of the manipulation graph as exported by ManipulationPlanner::getPlannerData(). */
    enum class ManipulationEdgeKind
    {
        /** \brief A path inside CG∩CP (same grasp class and placement region). */
        CGCP = 0,
        /** \brief A transit (re-grasping) path: object at rest, grasp changes. */
        Transit = 1,
        /** \brief A transfer path: grasp fixed, object carried. */
        Transfer = 2,
        /** \brief A transit followed by a transfer, or a transfer followed by a transit (through a virtual node). */
        TransitTransfer = 3
    };

    /** \brief "cgcp", "transit", "transfer", "transit_transfer". */
    inline const char *toString(ManipulationEdgeKind k)
    {
        switch (k)
        {
            case ManipulationEdgeKind::CGCP:
                return "cgcp";
            case ManipulationEdgeKind::Transit:
                return "transit";
            case ManipulationEdgeKind::Transfer:
                return "transfer";
            case ManipulationEdgeKind::TransitTransfer:
                return "transit_transfer";
        }
        return "unknown";
    }

    /** \brief Edge of the exported manipulation graph, tagged by kind. PlannerData vertices carry the component id
        as their tag (PlannerDataVertex::getTag()). \e planned is false for an edge whose transit has not been planned
        yet (lazy_transits: its straight line is blocked, and the planner plans it when a route needs the edge). */
    class ManipulationGraphEdge : public ompl::base::PlannerDataEdge
    {
    public:
        explicit ManipulationGraphEdge(ManipulationEdgeKind kind = ManipulationEdgeKind::CGCP, bool planned = true)
            : kind(kind), planned(planned)
        {
        }
        PlannerDataEdge *clone() const override
        {
            return new ManipulationGraphEdge(*this);
        }
        ManipulationEdgeKind kind;
        bool planned;
    };
}  // namespace ompl_manip
