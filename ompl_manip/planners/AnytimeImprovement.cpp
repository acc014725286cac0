// SPDX-License-Identifier: BSD-3-Clause
// ManipulationPlanner's anytime improvement (optimize, or an optimization objective on the problem definition):
// after the first solution, the graph keeps growing and the cheapest new route is built, until the termination
// condition; the best solution has the fewest regrasps, then the shortest joint-space length.
#include <ompl/base/OptimizationObjective.h>
#include <ompl/util/Console.h>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationPlannerImpl.h"
#include "ompl_manip/planners/PlannerParams.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    namespace
    {
        /** Rounds of the improvement (regrasp removal with new draws) once the graph cannot grow. */
        constexpr unsigned int kRoundsWithoutGrowth = 20;

        /** Fewer regrasps first, then shorter. */
        bool better(const ManipulationPath &a, const ManipulationPath &b)
        {
            const unsigned int ra = a.numRegrasps(), rb = b.numRegrasps();
            return ra < rb || (ra == rb && a.length() < b.length() * (1.0 - 1e-9));
        }
    }  // namespace

    void ManipulationPlanner::declareImprovement()
    {
        Impl *I = impl_.get();
        declarePlannerParam<bool>(
            params(), "optimize", [I](bool v) { I->optimize = v; }, [I] { return I->optimize; }, "0,1");
        specs_.optimizingPaths = true;
        addPlannerProgressProperty("best regrasps INTEGER",
                                   [I] { return std::to_string(std::max(I->bestRegrasps.load(), 0)); });
        addPlannerProgressProperty("best length REAL", [I] { return std::to_string(I->bestLength.load()); });
        addPlannerProgressProperty("improvements INTEGER", [I] { return std::to_string(I->improvements.load()); });
    }

    bool ManipulationPlanner::optimizing() const
    {
        return impl_->optimize || (pdef_ && pdef_->hasOptimizationObjective());
    }

    void ManipulationPlanner::improveSolution(const ob::PlannerTerminationCondition &ptc, ManipulationPath &best)
    {
        PlannerCore &c = impl_->core;
        const ob::OptimizationObjectivePtr objective =
            pdef_ && pdef_->hasOptimizationObjective() ? pdef_->getOptimizationObjective() : nullptr;
        const auto record = [this](const ManipulationPath &p)
        {
            impl_->bestRegrasps = static_cast<int>(p.numRegrasps());
            impl_->bestLength = p.length();
        };
        record(best);
        unsigned int roundsWithoutGrowth = 0;
        while (!ptc())
        {
            if (best.numRegrasps() == 0 && objective && objective->isSatisfied(ob::Cost(best.length())))
                break;
            // the removal again on the best solution: its sampled pass draws new grasps each time
            ManipulationPath removed = best;
            if (impl_->query.removeMoreRegrasps(removed))
            {
                OMPL_INFORM("%s: improved solution by regrasp removal: %u regrasps, length %.3f (was %u, %.3f)",
                            getName().c_str(), removed.numRegrasps(), removed.length(), best.numRegrasps(),
                            best.length());
                removed.info = best.info;
                best = std::move(removed);
                record(best);
                ++impl_->improvements;
                continue;
            }
            // grow the graph by a tenth (at least one node) between two queries: a query rebuilds a route, and
            // with too few new nodes the cheapest route is the last one
            const std::size_t target = c.graph.numNodes() + std::max<std::size_t>(1, c.graph.numNodes() / 10);
            bool grows = true;
            while (grows && !ptc() && c.graph.numNodes() < target)
                grows = impl_->expansion.expandGraph();
            ManipulationPath candidate;
            if (!ptc() && impl_->query.tryNewRoute(candidate) && better(candidate, best))
            {
                OMPL_INFORM("%s: improved solution: %u regrasps, length %.3f (was %u, %.3f)", getName().c_str(),
                            candidate.numRegrasps(), candidate.length(), best.numRegrasps(), best.length());
                best = std::move(candidate);
                record(best);
                ++impl_->improvements;
            }
            // a graph that cannot grow leaves the removal's draws: a few more rounds of those, then stop
            if (!grows && ++roundsWithoutGrowth >= kRoundsWithoutGrowth)
                break;
        }
    }
}  // namespace ompl_manip
