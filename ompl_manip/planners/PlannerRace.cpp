// SPDX-License-Identifier: BSD-3-Clause
// ManipulationPlanner::solve() with threads > 1: independent planners race, the first exact solution wins.
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <atomic>
#include <exception>
#include <thread>

#include "ompl_manip/planners/ManipulationPlannerImpl.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    void ManipulationPlanner::prepareRacers()
    {
        auto &racers = impl_->racers;
        const unsigned int threads = impl_->core.params.threads;
        if (racers.size() + 1 > threads)
            racers.resize(threads - 1);
        while (racers.size() + 1 < threads)
        {
            racers.push_back(std::make_unique<ManipulationSetup>(problem_));
            racers.back()->planner()->setName(getName() + "[racer " + std::to_string(racers.size()) + "]");
        }
        // our parameters, re-applied at every solve() (those that differ from the racer's, sub-planner names first:
        // selecting one declares its parameters)
        for (const auto &r : racers)
        {
            ob::ParamSet &theirs = r->planner()->params();
            for (const bool names : {true, false})
                for (const auto &kv : params().getParams())
                {
                    if (selectsSubPlanner(kv.first) != names || kv.first == "threads" || !theirs.hasParam(kv.first))
                        continue;
                    const std::string v = kv.second->getValue();
                    if (theirs.getParam(kv.first)->getValue() != v)
                        theirs.setParam(kv.first, v);
                }
        }
        // this problem definition's start and goal (the racers' spaces are built the same way as ours)
        const auto *goalState = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        for (const auto &r : racers)
        {
            og::SimpleSetup &ss = r->simpleSetup();
            const ob::StateSpacePtr &space = ss.getStateSpace();
            ss.getProblemDefinition()->clearSolutionPaths();
            if (pdef_->getStartStateCount() > 0 && goalState != nullptr)
            {
                ob::ScopedState<> s(space), g(space);
                ob::copyStateData(space, s.get(), si_->getStateSpace(), pdef_->getStartState(0));
                ob::copyStateData(space, g.get(), si_->getStateSpace(), goalState->getState());
                ss.setStartAndGoalStates(s, g);
            }
            r->planner()->setProblemDefinition(ss.getProblemDefinition());
        }
    }

    void ManipulationPlanner::adoptRacer(const ManipulationPlanner &winner, const ompl::time::point &t0)
    {
        PlannerCore &c = impl_->core;
        const PlannerCore &w = winner.impl_->core;
        c.graph = w.graph;
        c.startNode = w.startNode;
        c.goalNode = w.goalNode;
        c.graphInitialized = w.graphInitialized;
        c.triedPairs = w.triedPairs;
        c.strategySuccesses = w.strategySuccesses;
        c.strategyCost = w.strategyCost;
        c.updateProgress();
        ManipulationPath path = winner.manipulationPath();
        const ManipulationStatistics st = winner.statistics();
        counters_.timeCGCP = st.timeCGCP;
        counters_.timeTransit = st.timeTransit;
        counters_.timeTransfer = st.timeTransfer;
        finishSolve(ob::PlannerStatus::EXACT_SOLUTION, &path, t0);
    }

    ob::PlannerStatus ManipulationPlanner::solveRace(const ob::PlannerTerminationCondition &ptc)
    {
        const ompl::time::point t0 = ompl::time::now();
        prepareRacers();
        auto &racers = impl_->racers;
        // the first exact solution ends the race (-1: this planner, k: racer k)
        std::atomic<int> winner{-2};
        auto claim = [&winner](int who)
        {
            int none = -2;
            winner.compare_exchange_strong(none, who);
        };
        const ob::PlannerTerminationCondition raceOver([&winner] { return winner.load() != -2; });
        const ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(ptc, raceOver);
        std::vector<ob::PlannerStatus> status(racers.size(), ob::PlannerStatus::UNKNOWN);
        std::vector<std::exception_ptr> errors(racers.size());
        std::vector<std::thread> threads;
        for (std::size_t k = 0; k < racers.size(); ++k)
            threads.emplace_back(
                [&, k]
                {
                    try
                    {
                        status[k] = racers[k]->planner()->solve(stop);
                    }
                    catch (...)
                    {
                        errors[k] = std::current_exception();
                    }
                    if (status[k] == ob::PlannerStatus::EXACT_SOLUTION)
                        claim(static_cast<int>(k));
                });
        ob::PlannerStatus own;
        try
        {
            own = solveHere(stop);
        }
        catch (...)
        {
            claim(-1);
            for (std::thread &t : threads)
                t.join();
            throw;
        }
        // a start or goal this planner rejects is rejected by every racer: stop them too
        if (own == ob::PlannerStatus::EXACT_SOLUTION || own == ob::PlannerStatus::INVALID_START ||
            own == ob::PlannerStatus::INVALID_GOAL || own == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
            claim(-1);
        for (std::thread &t : threads)
            t.join();
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
        const int w = winner.load();
        if (w == -1)
            return own;
        if (w >= 0)
        {
            // the winner's graph, path and figures become ours
            adoptRacer(*racers[static_cast<std::size_t>(w)]->planner(), t0);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        // nobody solved it: aborted only if every racer exhausted its graph
        if (own == ob::PlannerStatus::ABORT)
            for (const ob::PlannerStatus &st : status)
                if (st != ob::PlannerStatus::ABORT)
                    return st;
        return own;
    }
}  // namespace ompl_manip
