// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/geometric/SimpleSetup.h>

#include <map>
#include <memory>
#include <string>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    class ManipulationPlanner;

    /** \brief SimpleSetup for a ManipulationProblem: builds the top-level space (group joints + object pose), its
        mode-aware validity checker and motion validator, start and goal states, and a ManipulationPlanner. */
    class ManipulationSetup
    {
    public:
        /** \brief \e problem must be finalized. Builds the space, start/goal states and the planner. */
        explicit ManipulationSetup(ManipulationProblem::ConstPtr problem);

        ompl::geometric::SimpleSetup &simpleSetup();
        const ompl::base::SpaceInformationPtr &spaceInformation() const;
        std::shared_ptr<ManipulationPlanner> planner() const;
        /** \brief Applies problem->plannerParams and \e overrides (name -> value) to the planner's params();
            throws InputError naming the unknown parameter or bad value: for a problem parameter the problem file and
            key planner.params.NAME; for an override the same, unless \e overridesSource is given (e.g. "command
            line"): then that source and the key "--param NAME". */
        void applyParameters(const std::map<std::string, std::string> &overrides = {},
                             const std::string &overridesSource = "");
        /** \brief SimpleSetup::solve() for at most \e seconds: continues from the planner's graph (clear() the
            planner to start afresh). The run is fixed by the seed of OMPL's RNG (ompl::RNG::setSeed, called by the
            program before it makes anything of OMPL's; the CLI and the demos use the problem's planner.seed), up to
            the time limit: nothing inside planning is limited by time, so a run that ends with a solution or with an
            exhausted graph is the same on any machine. */
        ompl::base::PlannerStatus solve(double seconds);
        /** \brief SimpleSetup::solve() until \e ptc (e.g. ORed with an interrupt flag). */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief The manipulation path of the last solution. */
        const ManipulationPath &manipulationPath() const;
        const ManipulationProblem::ConstPtr &problem() const
        {
            return problem_;
        }
        const ManipulationContext::ConstPtr &context() const
        {
            return context_;
        }

    private:
        ManipulationProblem::ConstPtr problem_;
        ManipulationContext::ConstPtr context_;
        std::shared_ptr<ompl::geometric::SimpleSetup> ss_;
        std::shared_ptr<ManipulationPlanner> planner_;
    };
}  // namespace ompl_manip
