// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ManipulationSetup.h"

#include <ompl/base/ScopedState.h>

#include <vector>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationPlannerImpl.h"
#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    ManipulationSetup::ManipulationSetup(ManipulationProblem::ConstPtr problem) : problem_(std::move(problem))
    {
        if (!problem_)
            throw Exception("ManipulationSetup: null problem");
        context_ = std::make_shared<ManipulationContext>(problem_);
        ob::SpaceInformationPtr si = createManipulationSpaceInformation(context_);
        ss_ = std::make_shared<og::SimpleSetup>(si);
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        ob::ScopedState<> start(si), goal(si);
        space->setAtRest(start.get(), problem_->start.robot, problem_->start.object);
        space->setAtRest(goal.get(), problem_->goal.robot, problem_->goal.object);
        ss_->setStartAndGoalStates(start, goal);
        planner_ = std::make_shared<ManipulationPlanner>(si, problem_);
        ss_->setPlanner(planner_);
    }

    og::SimpleSetup &ManipulationSetup::simpleSetup()
    {
        return *ss_;
    }

    const ob::SpaceInformationPtr &ManipulationSetup::spaceInformation() const
    {
        return ss_->getSpaceInformation();
    }

    std::shared_ptr<ManipulationPlanner> ManipulationSetup::planner() const
    {
        return planner_;
    }

    void ManipulationSetup::applyParameters(const std::map<std::string, std::string> &overrides,
                                            const std::string &overridesSource)
    {
        std::map<std::string, std::string> all = problem_->plannerParams;
        for (const auto &kv : overrides)
            all[kv.first] = kv.second;
        const auto blame = [&](const std::string &name, const std::string &message)
        {
            if (!overridesSource.empty() && overrides.count(name) != 0)
                throw InputError(overridesSource, "--param " + name, message);
            throw InputError(problem_->sourceFile, "planner.params." + name, message);
        };
        // planner names first: selecting a sub-planner declares its own parameters
        std::vector<std::pair<std::string, std::string>> ordered;
        for (const bool names : {true, false})
            for (const auto &kv : all)
                if (selectsSubPlanner(kv.first) == names)
                    ordered.emplace_back(kv);
        ob::ParamSet &ps = planner_->params();
        for (const auto &kv : ordered)
        {
            if (!ps.hasParam(kv.first))
            {
                std::vector<std::string> names;
                ps.getParamNames(names);
                std::string known;
                for (const std::string &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                blame(kv.first, "unknown planner parameter '" + kv.first + "' (known: " + known + ")");
            }
            // the planner's own parameters say why they refuse a value (the value and the range); OMPL's
            // sub-planner parameters return false or throw for a value that does not parse
            bool ok = false;
            std::string why;
            try
            {
                ok = ps.setParam(kv.first, kv.second);
                const auto *checked = dynamic_cast<const CheckedParamBase *>(ps.getParam(kv.first).get());
                if (checked != nullptr)
                    why = checked->error();
            }
            catch (const std::exception &e)
            {
                why = e.what();
            }
            if (!ok)
            {
                const std::string range = ps.getParam(kv.first)->getRangeSuggestion();
                blame(kv.first, "bad value '" + kv.second + "'" +
                                    (why.empty() ? " for planner parameter '" + kv.first + "'" : ": " + why) +
                                    (why.empty() && !range.empty() ? " (range " + range + ")" : ""));
            }
        }
    }

    ob::PlannerStatus ManipulationSetup::solve(double seconds)
    {
        return ss_->solve(seconds);
    }

    ob::PlannerStatus ManipulationSetup::solve(const ob::PlannerTerminationCondition &ptc)
    {
        return ss_->solve(ptc);
    }

    const ManipulationPath &ManipulationSetup::manipulationPath() const
    {
        static const ManipulationPath none;
        const auto *current = dynamic_cast<const ManipulationPlannerBase *>(ss_->getPlanner().get());
        return current != nullptr ? current->manipulationPath() : none;
    }
}  // namespace ompl_manip
