// SPDX-License-Identifier: BSD-3-Clause
// ManipulationPlanner::solve() with threads > 1: independent planners race, the exact solution of least work wins.
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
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
        PlannerCore &c = impl_->core;
        if (!c.rng)
            c.resetRng();
        while (racers.size() + 1 < threads)
        {
            racers.push_back(std::make_unique<ManipulationSetup>(problem_));
            racers.back()->planner()->setName(getName() + "[racer " + std::to_string(racers.size()) + "]");
        }
        // a racer without an RNG (new, or cleared) gets one seeded from this planner's RNG, on this thread: from
        // OMPL's seed sequence, the racers' threads would draw in an order that depends on timing
        for (const auto &r : racers)
        {
            PlannerCore &rc = r->planner()->impl_->core;
            if (!rc.rng)
                rc.resetRng(static_cast<std::uint_fast32_t>(c.rng->uniformInt(1, std::numeric_limits<int>::max())));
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
        c.fewestComponents = w.fewestComponents;
        c.expansionsWithoutJoin = w.expansionsWithoutJoin;
        c.queryEndFound = w.queryEndFound;
        c.queryEndFailures = w.queryEndFailures;
        c.updateProgress();
        ManipulationPath path = winner.manipulationPath();
        const ManipulationStatistics st = winner.statistics();
        counters_.timeCGCP = st.timeCGCP;
        counters_.timeTransit = st.timeTransit;
        counters_.timeTransfer = st.timeTransfer;
        finishSolve(ob::PlannerStatus::EXACT_SOLUTION, &path, t0);
    }

    namespace
    {
        /** The race's leader: the racer whose exact solution took the least work (collision checks since its solve()
            began; ties: the lower index, 0 being the planner that races). Work, not time: the same racers with the
            same seeds give the same winner on any machine and under any load. */
        class RaceLeader
        {
        public:
            void offer(int who, double work)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (work < work_ || (work == work_ && who < who_))
                {
                    work_ = work;
                    who_ = who;
                    bound_ = work;
                }
            }
            /** Work beyond which a racer cannot win any more. */
            double bound() const
            {
                return bound_.load();
            }
            int winner() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return who_;
            }

        private:
            mutable std::mutex mutex_;
            double work_{std::numeric_limits<double>::infinity()};
            int who_{std::numeric_limits<int>::max()};
            std::atomic<double> bound_{std::numeric_limits<double>::infinity()};
        };
    }  // namespace

    ob::PlannerStatus ManipulationPlanner::solveRace(const ob::PlannerTerminationCondition &ptc)
    {
        const ompl::time::point t0 = ompl::time::now();
        prepareRacers();
        auto &racers = impl_->racers;
        const int n = static_cast<int>(racers.size()) + 1;  // 0: this planner, k: racer k
        RaceLeader leader;
        std::atomic<bool> rejected{false};  // a start or goal one planner rejects, every planner rejects
        std::vector<ob::PlannerStatus> status(static_cast<std::size_t>(n), ob::PlannerStatus::UNKNOWN);
        std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
        auto run = [&](int who)
        {
            ManipulationPlanner &p = who == 0 ? *this : *racers[static_cast<std::size_t>(who - 1)]->planner();
            // the planner's work: its context's collision checks on this thread (each racer has its own context)
            const ManipulationContext &ctx = *p.context();
            const std::uint64_t start = ctx.data().checks;
            const ob::PlannerTerminationCondition lost(
                [&ctx, start, &leader, &rejected]
                { return rejected.load() || static_cast<double>(ctx.data().checks - start) > leader.bound(); });
            ob::PlannerStatus &st = status[static_cast<std::size_t>(who)];
            try
            {
                st = who == 0 ? p.solveHere(ob::plannerOrTerminationCondition(ptc, lost))
                              : p.solve(ob::plannerOrTerminationCondition(ptc, lost));
            }
            catch (...)
            {
                errors[static_cast<std::size_t>(who)] = std::current_exception();
                rejected = true;
                return;
            }
            if (st == ob::PlannerStatus::EXACT_SOLUTION)
                leader.offer(who, static_cast<double>(ctx.data().checks - start));
            else if (st == ob::PlannerStatus::INVALID_START || st == ob::PlannerStatus::INVALID_GOAL ||
                     st == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
                rejected = true;
        };
        std::vector<std::thread> threads;
        for (int k = 1; k < n; ++k)
            threads.emplace_back(run, k);
        run(0);
        for (std::thread &t : threads)
            t.join();
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
        const int w = leader.winner();
        if (w == 0)
            return status[0];
        if (w > 0 && w < n)
        {
            // the winner's graph, path and figures become ours
            adoptRacer(*racers[static_cast<std::size_t>(w - 1)]->planner(), t0);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        // nobody solved it: aborted only if every racer ended early (no expansion possible, or the node cap)
        for (const ob::PlannerStatus &st : status)
            if (st != ob::PlannerStatus::ABORT)
                return st == ob::PlannerStatus::UNKNOWN ? ob::PlannerStatus(ob::PlannerStatus::TIMEOUT) : st;
        return ob::PlannerStatus::ABORT;
    }
}  // namespace ompl_manip
