// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Interface sketch agreed between modules; the planner module owns and completes this header.
#include <memory>
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip
{
    /** \brief Figures of one solve() (the columns of the paper's Figure 10). Times in seconds. */
    struct ManipulationStatistics
    {
        unsigned int nodes{0};
        unsigned int components{0};
        unsigned int manipulationPaths{0};
        unsigned int regrasps{0};
        double timeTotal{0.0};
        double timeCGCP{0.0};
        double timeTransit{0.0};
        double timeTransfer{0.0};
    };

    /** \brief Sahbani, Cortes, Simeon, "A probabilistic algorithm for manipulation planning under continuous grasps
        and placements", IROS 2002: a manipulation graph of CG∩CP nodes grown by EXPAND_GRAPH, queried for a path
        between the start and goal of a ManipulationProblem. A drop-in ompl::base::Planner on the SpaceInformation
        of a ManipulationSetup (robot joints + object pose). */
    class ManipulationPlanner : public ompl::base::Planner
    {
    public:
        ManipulationPlanner(const ompl::base::SpaceInformationPtr &si, ManipulationProblem::ConstPtr problem);
        ~ManipulationPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The manipulation path of the last solution (empty if none). */
        const ManipulationPath &manipulationPath() const;
        /** \brief Figures of the last solve(). */
        ManipulationStatistics statistics() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /** \brief SimpleSetup for a ManipulationProblem: builds the top-level space (group joints + object pose), its
        mode-aware validity checker and motion validator, start and goal states, and a ManipulationPlanner. */
    class ManipulationSetup
    {
    public:
        explicit ManipulationSetup(ManipulationProblem::ConstPtr problem);

        ompl::geometric::SimpleSetup &simpleSetup();
        const ompl::base::SpaceInformationPtr &spaceInformation() const;
        std::shared_ptr<ManipulationPlanner> planner() const;
        /** \brief Applies problem->plannerParams and \e overrides (name -> value) to the planner's params();
            throws InputError naming the problem file and the unknown parameter or bad value. */
        void applyParameters(const std::map<std::string, std::string> &overrides = {});
        /** \brief Seeds OMPL's RNG (ompl::RNG::setSeed) then solves for at most \e seconds. */
        ompl::base::PlannerStatus solve(double seconds);
        /** \brief The manipulation path of the last solution. */
        const ManipulationPath &manipulationPath() const;

    private:
        ManipulationProblem::ConstPtr problem_;
        std::shared_ptr<ompl::geometric::SimpleSetup> ss_;
        std::shared_ptr<ManipulationPlanner> planner_;
    };
}  // namespace ompl_manip
