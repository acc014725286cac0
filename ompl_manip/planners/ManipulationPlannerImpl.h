// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: the parts of ManipulationPlanner (its shell in ManipulationPlanner.cpp, the
// race of threads > 1 in PlannerRace.cpp).
#include <atomic>
#include <memory>
#include <vector>

#include "ompl_manip/planners/ExpansionStrategies.h"
#include "ompl_manip/planners/GraphLinks.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationSetup.h"
#include "ompl_manip/planners/NodeGeneration.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/SolutionBuilder.h"

namespace ompl_manip
{
    struct ManipulationPlanner::Impl
    {
        PlannerCore core;
        NodeGenerator nodes{core};
        GraphLinker links{core, nodes};
        GraphExpansion expansion{core, nodes, links};
        SolutionBuilder query{core, nodes, links};
        /** \brief threads > 1: the other racers (created at the first racing solve(), cleared with this planner). */
        std::vector<std::unique_ptr<ManipulationSetup>> racers;
        /** \brief optimize: the anytime improvement after the first solution (AnytimeImprovement.cpp). */
        bool optimize{false};
        /** \brief The best solution's regrasps (-1: none yet) and length, for the progress properties. */
        std::atomic<int> bestRegrasps{-1};
        std::atomic<double> bestLength{0.0};
        std::atomic<unsigned int> improvements{0};
    };

    /** \brief Parameters that select a sub-planner (and so declare its "<name>." parameters): set before the
        others. */
    inline bool selectsSubPlanner(const std::string &param)
    {
        return param == "transit_planner" || param == "transfer_planner" || param == "stall_transfer_planner" ||
               param == "query_transit_planner";
    }
}  // namespace ompl_manip
