// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    class ManipulationStateSpace;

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
        /** \brief Segments of the manipulation path of the last solution (0 if none). */
        unsigned int pathSegments{0};
        /** \brief Approach, retreat, lift and set-down segments of the last solution (0 if none). */
        unsigned int approachMotions{0};
    };

    /** \brief Readable name of a planner status. OMPL 1.5.2's PlannerStatus::asString() has no entry for ABORT
        (it prints "Unknown status"); the manipulation planners return ABORT when their graph cannot grow any more,
        which this names "Aborted", as the Benchmark logs do (benchmarkStatusName(), tools/BenchmarkLog.h): the CLI's
        status line, the planner's log and the Benchmark database read the same. */
    std::string statusString(const ompl::base::PlannerStatus &status);

    /** \brief The parameters both manipulation planners have (besides those of their sub-query solvers). */
    struct PlannerCommonParams
    {
        /** \brief "shortcut_steps": shortcut attempts per solution segment (0: none). */
        unsigned int shortcutSteps{30};
        /** \brief "ik_retries": IK seeds tried for one node (the first from a nearby configuration). */
        unsigned int ikRetries{10};
        /** \brief "regrasp_cost": joint-space length (rad/m) a regrasp costs in the route search. */
        double regraspCost{5.0};
    };

    /** \brief What ManipulationPlanner and FiniteManipulationPlanner share: the checks of the SpaceInformation
        (a ManipulationStateSpace of the planner's problem), the transit and transfer SubQuerySolvers and their
        parameters ("subquery_checks": the most collision checks one planner sub-query may do, "transit_planner",
        "transfer_planner" with the selected planners' parameters as "transit_planner.NAME" /
        "transfer_planner.NAME"), the common parameters "shortcut_steps", "ik_retries" and "regrasp_cost", solve()
        itself (the guard around each planner's solveChecked()), the decoding of the query (start and goal: CS states
        with the object at rest at a placement), the progress properties "nodes INTEGER", "components INTEGER",
        "manipulation paths INTEGER", the statistics of the last solve(), the Benchmark run properties, the re-check
        of a solution segment and the export of a graph as PlannerData. */
    class ManipulationPlannerBase : public ompl::base::Planner
    {
    public:
        ~ManipulationPlannerBase() override;

        /** \brief Plans: checkValidity(), then the planner's solveChecked(), and never throws past the Planner API:
            an exception (a sub-planner's, IK's, the collision check of a NaN configuration, checkValidity()'s)
            becomes PlannerStatus::CRASH with an OMPL_ERROR giving its message. The planner stays usable: clear()
            then solve() plans afresh. Both planners solve through it, so that both are guarded alike. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) final;

        /** \brief The manipulation path of the last solution (empty if none). */
        const ManipulationPath &manipulationPath() const
        {
            return solution_;
        }
        /** \brief Figures of the last solve(). */
        ManipulationStatistics statistics() const;
        const ManipulationContext::ConstPtr &context() const
        {
            return context_;
        }
        const ManipulationProblem::ConstPtr &problem() const
        {
            return problem_;
        }

        /** \brief Typed setters and getters of the common parameters, as OMPL planners have them. Each setter
            checks its value as setParam() does (the range params() lists), but throws Exception naming the
            parameter, the value and its range where setParam() returns false. */
        /** \brief "subquery_checks": the most collision checks one transit or transfer planner sub-query may do,
            in [1, 1e7]. */
        void setSubqueryChecks(double checks);
        double getSubqueryChecks() const;
        /** \brief "shortcut_steps": shortcut attempts per solution segment (0: none), in [0, 10000]. */
        void setShortcutSteps(unsigned int steps);
        unsigned int getShortcutSteps() const;
        /** \brief "ik_retries": IK seeds tried for one node, in [1, 1000]. */
        void setIkRetries(unsigned int retries);
        unsigned int getIkRetries() const;
        /** \brief "regrasp_cost": the joint-space length (rad, m) one regrasp costs in the route search, in [0, 100].
         */
        void setRegraspCost(double cost);
        double getRegraspCost() const;
        /** \brief "transit_planner" / "transfer_planner": the OMPL geometric planner of the transit / transfer
            sub-queries, by name (one of geometricPlannerNames()); its parameters become "transit_planner.NAME" /
            "transfer_planner.NAME". */
        void setTransitPlanner(const std::string &name);
        const std::string &getTransitPlanner() const;
        void setTransferPlanner(const std::string &name);
        const std::string &getTransferPlanner() const;

        /** \brief For ompl::tools::Benchmark::setPostRunEvent: fills "nodes INTEGER", "components INTEGER",
            "manipulation paths INTEGER", "regrasps INTEGER", "time cgcp REAL", "time transit REAL",
            "time transfer REAL", "path segments INTEGER", "approach motions INTEGER" from the planner's statistics()
           (no-op for planners that are not a ManipulationPlannerBase). */
        static void postRunEvent(const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run);

    protected:
        /** \brief \e si must be built on a ManipulationStateSpace (see ManipulationSetup or
            createManipulationSpaceInformation()) for \e problem (null: the space's problem); throws Exception
            otherwise. */
        ManipulationPlannerBase(const ompl::base::SpaceInformationPtr &si, ManipulationProblem::ConstPtr problem,
                                const std::string &name);

        /** \brief Live counters, read by the progress properties (from Benchmark's thread) and the statistics. */
        struct Counters
        {
            std::atomic<unsigned int> nodes{0}, components{0}, manipulationPaths{0};
            std::atomic<double> timeCGCP{0.0}, timeTransit{0.0}, timeTransfer{0.0};
            void reset();
        };

        /** \brief The start and goal of the query: group configurations and placements of the object at rest. */
        struct Query
        {
            Eigen::VectorXd startQ, goalQ;
            Placement startP, goalP;
        };

        /** \brief The planner's own solve() (the work of solve(), after checkValidity()); it may throw: solve()
            turns an exception into PlannerStatus::CRASH. */
        virtual ompl::base::PlannerStatus solveChecked(const ompl::base::PlannerTerminationCondition &ptc) = 0;

        /** \brief What a solve() does first: decodes the problem definition's start (the first) and goal (an
            ompl::base::GoalState) into \e query, then looks at \e ptc. Returns UNKNOWN when both are valid CS
            states at rest at a placement and there is time left, else the status solve() returns: INVALID_START,
            INVALID_GOAL or UNRECOGNIZED_GOAL_TYPE (each with an OMPL_ERROR saying why), or TIMEOUT. */
        ompl::base::PlannerStatus startQuery(const ompl::base::PlannerTerminationCondition &ptc, Query &query) const;

        /** \brief Ends a solve(): records the statistics (counters, regrasps and segments of \e solved if not null,
            timeTotal since \e t0), makes \e solved the solution and adds it to the problem definition (EXACT_SOLUTION
            is then returned), fills the solution's info with the planner name, \e info and the figures, and logs
            the outcome. */
        ompl::base::PlannerStatus finishSolve(ompl::base::PlannerStatus status, ManipulationPath *solved,
                                              const ompl::time::point &t0,
                                              const std::map<std::string, std::string> &info = {});

        /** \brief A node of a graph exported by exportPlannerData(): configuration, placement of the object at rest,
            component tag, and whether it is the query's start or goal. */
        struct DataVertex
        {
            Eigen::VectorXd q;
            Placement placement;
            int tag{0};
            bool start{false}, goal{false};
        };
        /** \brief An edge of a graph exported by exportPlannerData() between vertices a and b (indices into the
            vertex list). */
        struct DataEdge
        {
            int a{0}, b{0};
            ManipulationEdgeKind kind{ManipulationEdgeKind::CGCP};
            bool planned{true};
            double cost{0.0};
        };
        /** \brief Adds \e vertices (states at rest, owned by \e data: it stays valid after the planner changes or is
            destroyed) and \e edges (ManipulationGraphEdge) to \e data, after Planner::getPlannerData(). Of several
            edges from one vertex to another (PlannerData holds one), the planned one, then the cheapest. */
        void exportPlannerData(ompl::base::PlannerData &data, const std::vector<DataVertex> &vertices,
                               const std::vector<DataEdge> &edges) const;

        /** \brief Forgets the solution, the counters and the statistics (clear()). */
        void resetBase();

        ManipulationProblem::ConstPtr problem_;
        ManipulationContext::ConstPtr context_;
        const ManipulationStateSpace *space_{nullptr};
        std::unique_ptr<SubQuerySolver> transit_, transfer_;
        ManipulationPath solution_;
        Counters counters_;
        PlannerCommonParams common_;

    private:
        mutable std::mutex statsMutex_;
        ManipulationStatistics stats_;
    };
}  // namespace ompl_manip
