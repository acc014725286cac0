// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the planners module: what the steps of ManipulationPlanner (node generation, links, expansion
// strategies, query and refinement; one file each) share.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "ompl_manip/planners/ManipulationGraph.h"
#include "ompl_manip/planners/ManipulationPlannerBase.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/CGCPSpace.h"
#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief The parameters of ManipulationPlanner that its steps read, with their defaults (the planner declares
        each one; docs/architecture.md, "The planner loop", "Exploration" and "Budgets in work counts", say what each
       addition to the paper does). */
    struct ManipulationPlannerParams
    {
        unsigned int maxNtry{500};
        /** \brief The opt-in node cap ("max_nodes"; 0 there = none, stored as the largest unsigned value, so that a
            comparison with the graph's size never stops anything). */
        unsigned int maxNodes{std::numeric_limits<unsigned int>::max()};
        double inGnPBias{0.5};
        double regraspRatio{0.8};
        double existingNodeRatio{0.5};
        double geodesicStep{0.05};
        bool useVisibility{true};
        bool lazyTransits{true};
        unsigned int removalQueries{4};
        bool expandInCGCP{true};
        bool removeRegrasps{true};
        unsigned int linkCandidates{4};
        unsigned int transferCandidates{1};
        unsigned int transferComponents{3};
        unsigned int queryNodes{4};
        /** \brief Collision-checking steps (rad/m): the exploration (sub-queries, CG∩CP links) at the coarse one;
            the solution (its edges, the refinement, the regrasp removal's result and the shortcuts) re-checked and
            repaired at the fine one. */
        double exploreResolution{kExploreResolution};
        double finalResolution{kFinalResolution};
        /** \brief The step the exploration checks at: explore_resolution, never finer than the solution's. */
        double exploreStep() const
        {
            return std::max(exploreResolution, finalResolution);
        }
        double ikSeedRatio{0.5};
        double nearSampleRatio{0.3};
        double nearSampleStd{0.05};
        double frontierRatio{0.8};
        double axisWalkRatio{0.5};
        bool keepFrontierRegrasps{true};
        bool adaptiveStrategy{true};
        unsigned int threads{1};
        /** \brief Stall rounds after which the stall moves stop escalating (GraphExpansion::escalate()). */
        unsigned int maxStallLevel{3};
    };

    /** \brief Why the exploration of a solve() ended without a solution (ManipulationPlanner::solveHere()). */
    enum class ExplorationEnd
    {
        None = 0,     ///< not ended (solved, or still running)
        NodeCap,      ///< the opt-in max_nodes cap is reached and no expansion is left (status ABORT)
        NoExpansion,  ///< the graph provably cannot grow to the query (status ABORT)
        TimeLimit     ///< the termination condition (status TIMEOUT)
    };

    /** \brief The text of \e end for messages and the CLI's status line: "node cap reached", "no expansion in
        MAX_NTRY tries", "time limit" ("" for None). */
    const char *explorationEndString(ExplorationEnd end);

    /** \brief The expansion strategies of EXPAND_GRAPH (Figure 4 of the paper). */
    enum class Strategy
    {
        InGnP = 0,       ///< EXPAND_IN_GnP (Figure 5)
        Regrasping = 1,  ///< EXPAND_USING_REGRASPING (Figure 6)
        Transfer = 2     ///< EXPAND_USING_TRANSFER (Figure 7)
    };
    constexpr std::size_t kNumStrategies = 3;

    /** \brief The choice between the transit solver's planner (transit_planner) and its stall planner
        (query_transit_planner) for the transits from one query node to new nodes (SolutionBuilder::attachQueryNode()):
        each planner's planned transits from there and their successes; the one with the higher success rate, each
        counted from a prior of one success in two tries (Laplace's rule of succession), runs the next planned
        transit, transit_planner on a tie. So transit_planner runs until it fails there, the other is tried then, and
        the one that succeeds more often keeps running. Transits that need no planner (a straight line) count for
        neither. */
    struct QueryTransitChoice
    {
        std::array<unsigned int, 2> tries{{0, 0}}, successes{{0, 0}};
        double rate(std::size_t k) const
        {
            return (successes[k] + 1.0) / (tries[k] + 2.0);
        }
        /** \brief Whether the next planned transit runs the stall planner. */
        bool stallPlanner() const
        {
            return rate(1) > rate(0);
        }
        void record(bool stallPlanner, bool solved)
        {
            ++tries[stallPlanner ? 1 : 0];
            if (solved)
                ++successes[stallPlanner ? 1 : 0];
        }
    };

    /** \brief The state the steps of ManipulationPlanner share: the problem and its context, the parameters, the
        planner's RNG, the manipulation graph and its query nodes, the CG∩CP space of every (class, region) pair,
        the transit and transfer sub-query solvers (owned by the planner) and the counters. */
    struct PlannerCore
    {
        ManipulationProblem::ConstPtr problem;
        ManipulationContext::ConstPtr ctx;
        ManipulationPlannerParams params;
        /** \brief The planner's shortcut_steps, ik_retries, regrasp_cost. */
        const PlannerCommonParams *common{nullptr};
        std::unique_ptr<ompl::RNG> rng;
        ManipulationGraph graph;
        bool graphInitialized{false};
        int startNode{-1}, goalNode{-1};
        /** \brief [class][region]; null where the pair has no CG∩CP freedom. */
        std::vector<std::vector<CGCPSpace::Ptr>> pairSpaces;
        SubQuerySolver *transit{nullptr}, *transfer{nullptr};
        /** \brief The planner's current collision-checking step (rad/m): its solvers' (ResolutionScope). */
        double resolution() const
        {
            return transit->resolution();
        }
        /** \brief One budget per kind (transits, e.g. a mobile base driving around, may need far more time than
            transfers), pooled while one kind has too few successes. */
        std::shared_ptr<SubQueryBudget> pooledBudget{std::make_shared<SubQueryBudget>()},
            transitBudget{std::make_shared<SubQueryBudget>()}, transferBudget{std::make_shared<SubQueryBudget>()};
        /** \brief Node pairs LINKED_OUT_OF_GnP has tried (a pair that failed is not tried again). */
        std::set<std::pair<int, int>> triedPairs;
        /** \brief Per strategy on this graph: successes, and cost (one per try plus one per sub-query that needed a
            planner), for adaptive_strategy. */
        std::array<unsigned int, kNumStrategies> strategySuccesses{{0, 0, 0}}, strategyCost{{0, 0, 0}};
        /** \brief Rounds of max_ntry failed tries in a row since the last expansion (0: not stalled); while > 0 the
            stall moves are on (GraphExpansion::escalate()). */
        unsigned int stallLevel{0};
        /** \brief The fewest components the graph has had (progress towards one holding the start and the goal), and
            the expansions since that number last went down. */
        std::size_t fewestComponents{std::numeric_limits<std::size_t>::max()};
        unsigned int expansionsWithoutJoin{0};
        /** \brief Per query node (0: start, 1: goal): whether a CG∩CP node at its placement was ever made, and the
            grasps tried there in vain so far (GraphExpansion::queryEndReachable()). */
        std::array<bool, 2> queryEndFound{{false, false}};
        std::array<unsigned int, 2> queryEndFailures{{0, 0}};
        /** \brief Per query node (0: start, 1: goal): the choice of the planner of its transits to new nodes. */
        std::array<QueryTransitChoice, 2> queryTransits;
        /** \brief The termination condition of the solve() in progress (null outside solve()). */
        const ompl::base::PlannerTerminationCondition *ptc{nullptr};
        /** \brief Progress counters and time columns (the planner's). */
        std::atomic<unsigned int> *progressNodes{nullptr}, *progressComponents{nullptr}, *progressPaths{nullptr};
        std::atomic<double> *timeCGCP{nullptr}, *timeTransit{nullptr}, *timeTransfer{nullptr};

        std::array<SubQueryBudget *, 3> budgets() const
        {
            return {{pooledBudget.get(), transitBudget.get(), transferBudget.get()}};
        }
        bool stop() const
        {
            return ptc != nullptr && (*ptc)();
        }
        const CGCPSpace *pairSpace(int cls, int region) const
        {
            return pairSpaces[cls][region].get();
        }
        /** \brief The ambient CG∩CP vector of node \e n (a CGCP node). */
        Eigen::VectorXd pack(const ManipulationNode &n) const
        {
            return pairSpace(n.grasp.graspClass, n.placement.region)->pack(n.q, n.grasp, n.placement);
        }
        /** \brief Copies the graph's size into the progress counters. */
        void updateProgress();
        /** \brief A fresh RNG, seeded by OMPL's seed sequence (\e seed 0) or by \e seed, also drawn by the sub-query
            solvers (budgets, sampler seeds, shortcuts). */
        void resetRng(std::uint_fast32_t seed = 0);
        /** \brief Drops the RNG: the next solve() creates one (so that a seed set after the planner was made,
            before it solves, still fixes the run). */
        void dropRng();
        /** \brief Forgets the graph and everything learnt on it. */
        void resetGraph();

        /** \brief TRANSIT_PATH: robot path from \e a to \e b with the object at rest at \e p (a sub-query). */
        bool transitPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                         std::vector<Eigen::VectorXd> &path);
        /** \brief Transfer path from \e a to \e b with the object held at \e g (a sub-query). */
        bool transferPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                          std::vector<Eigen::VectorXd> &path);
        /** \brief A sub-query of \e solver from \e a to \e b with \e object: ends outside the planner's sampling
            bounds on a continuous joint are shifted by whole turns for the planner (and the path shifted back), and
            where no shift brings them in, only the straight motion is tried (an OMPL planner would reject the start
            with an error message). */
        bool subQuery(SubQuerySolver &solver, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                      const ObjectState &object, std::vector<Eigen::VectorXd> &path);
        /** \brief The straight joint-space transfer from \e a to \e b holding \e g, if collision-free. */
        bool straightTransfer(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                              std::vector<Eigen::VectorXd> &path);
        /** \brief Adds node \e n with its \e links (edge.b set, edge.a filled here); returns the node index. */
        int addNodeWithEdges(ManipulationNode n, std::vector<ManipulationEdge> links);
        /** \brief A CG∩CP edge to node \e b along the ambient states \e geo (from the edge's a, set when it is added,
            to b); its length is the joint-space length of the states. */
        ManipulationEdge cgcpEdge(int b, std::vector<Eigen::VectorXd> geo) const;
    };

    /** \brief Sets the collision-checking step of a planner's transit and transfer solvers (the planner's own, never
        the context's: SubQuerySolver::setResolution()) for the scope of the object, and restores the previous one. */
    class ResolutionScope
    {
    public:
        ResolutionScope(SubQuerySolver &transit, SubQuerySolver &transfer, double r)
            : transit_(transit), transfer_(transfer), saved_(transit.resolution())
        {
            transit_.setResolution(r);
            transfer_.setResolution(r);
        }
        ResolutionScope(PlannerCore &c, double r) : ResolutionScope(*c.transit, *c.transfer, r)
        {
        }
        ~ResolutionScope()
        {
            transit_.setResolution(saved_);
            transfer_.setResolution(saved_);
        }
        ResolutionScope(const ResolutionScope &) = delete;
        ResolutionScope &operator=(const ResolutionScope &) = delete;

    private:
        SubQuerySolver &transit_;
        SubQuerySolver &transfer_;
        double saved_;
    };
    /** \brief Queries of a planner's transit and transfer solvers get the whole subquery_checks
        (SubQuerySolver::workLimit()) for the scope of the object, outside their adaptive budgets (which learn nothing
        from them), and the budgets are restored after. For the few queries worth more than a typical one: a
        success of the regrasp removal's planned pass removes a regrasp, and the adaptive budget, learnt from the
        exploration's short sub-queries, is mostly too small for its long carries. */
    class FullBudgetScope
    {
    public:
        explicit FullBudgetScope(PlannerCore &c)
            : transit_(*c.transit)
            , transfer_(*c.transfer)
            , transitBudget_(transit_.budget())
            , transferBudget_(transfer_.budget())
        {
            transit_.setBudget(nullptr);
            transfer_.setBudget(nullptr);
        }
        ~FullBudgetScope()
        {
            transit_.setBudget(transitBudget_);
            transfer_.setBudget(transferBudget_);
        }
        FullBudgetScope(const FullBudgetScope &) = delete;
        FullBudgetScope &operator=(const FullBudgetScope &) = delete;

    private:
        SubQuerySolver &transit_;
        SubQuerySolver &transfer_;
        std::shared_ptr<SubQueryBudget> transitBudget_, transferBudget_;
    };
}  // namespace ompl_manip
