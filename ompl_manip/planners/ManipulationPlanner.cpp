// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ManipulationPlanner.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "ompl_manip/planners/ManipulationPlannerImpl.h"
#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    ManipulationPlanner::ManipulationPlanner(const ob::SpaceInformationPtr &si, ManipulationProblem::ConstPtr problem)
        : ManipulationPlannerBase(si, std::move(problem), "ManipulationPlanner"), impl_(std::make_unique<Impl>())
    {
        PlannerCore &c = impl_->core;
        c.problem = problem_;
        c.ctx = context_;
        c.common = &common_;
        c.transit = transit_.get();
        c.transfer = transfer_.get();
        c.progressNodes = &counters_.nodes;
        c.progressComponents = &counters_.components;
        c.progressPaths = &counters_.manipulationPaths;
        c.timeCGCP = &counters_.timeCGCP;
        c.timeTransit = &counters_.timeTransit;
        c.timeTransfer = &counters_.timeTransfer;
        c.transitBudget->setPooled(c.pooledBudget);
        c.transferBudget->setPooled(c.pooledBudget);
        transit_->setBudget(c.transitBudget);
        transfer_->setBudget(c.transferBudget);
        c.dropRng();
        c.graph.reset(static_cast<int>(problem_->grasps.size()), static_cast<int>(problem_->placements.size()));
        // solve() races several planners when threads > 1
        specs_.multithreaded = true;
        declareExplorationParams();
        declareRoutingParams();
        declareBudgetParams();
        declareImprovement();
    }

    ManipulationPlanner::~ManipulationPlanner() = default;

    void ManipulationPlanner::setMaxNtry(unsigned int tries)
    {
        setCheckedParam(params(), "max_ntry", tries);
    }
    unsigned int ManipulationPlanner::getMaxNtry() const
    {
        return impl_->core.params.maxNtry;
    }
    void ManipulationPlanner::setMaxNodes(unsigned int nodes)
    {
        setCheckedParam(params(), "max_nodes", nodes);
    }
    unsigned int ManipulationPlanner::getMaxNodes() const
    {
        return impl_->core.params.maxNodes;
    }
    void ManipulationPlanner::setInGnPBias(double bias)
    {
        setCheckedParam(params(), "in_gnp_bias", bias);
    }
    double ManipulationPlanner::getInGnPBias() const
    {
        return impl_->core.params.inGnPBias;
    }
    void ManipulationPlanner::setResolution(double step)
    {
        setCheckedParam(params(), "resolution", step);
    }
    double ManipulationPlanner::getResolution() const
    {
        return impl_->core.params.finalResolution;
    }
    void ManipulationPlanner::setExploreResolution(double step)
    {
        setCheckedParam(params(), "explore_resolution", step);
    }
    double ManipulationPlanner::getExploreResolution() const
    {
        return impl_->core.params.exploreResolution;
    }
    void ManipulationPlanner::setRemoveRegrasps(bool remove)
    {
        setCheckedParam(params(), "remove_regrasps", remove);
    }
    bool ManipulationPlanner::getRemoveRegrasps() const
    {
        return impl_->core.params.removeRegrasps;
    }
    void ManipulationPlanner::setThreads(unsigned int threads)
    {
        setCheckedParam(params(), "threads", threads);
    }
    unsigned int ManipulationPlanner::getThreads() const
    {
        return impl_->core.params.threads;
    }

    void ManipulationPlanner::setStallTransferPlanner(const std::string &name)
    {
        setCheckedParam(params(), "stall_transfer_planner", name);
    }
    const std::string &ManipulationPlanner::getStallTransferPlanner() const
    {
        return transfer_->stallPlannerName();
    }
    void ManipulationPlanner::setQueryTransitPlanner(const std::string &name)
    {
        setCheckedParam(params(), "query_transit_planner", name);
    }
    const std::string &ManipulationPlanner::getQueryTransitPlanner() const
    {
        return transit_->stallPlannerName();
    }

    void ManipulationPlanner::declareExplorationParams()
    {
        ManipulationPlannerParams *P = &impl_->core.params;
        declareValueParam(params(), "max_ntry", &P->maxNtry, "1:1000000000");
        // max_nodes: an opt-in cap on the graph's nodes; 0 (the default) is none
        constexpr unsigned int kNoCap = std::numeric_limits<unsigned int>::max();
        declarePlannerParam<unsigned int>(
            params(), "max_nodes", [P](unsigned int v) { P->maxNodes = v == 0 ? kNoCap : v; },
            [P] { return P->maxNodes == kNoCap ? 0u : P->maxNodes; }, "0:1000000000");
        // probabilities in [0, 1]: the strategy bias, the choices of SAME_PLACEMENT_NODES and the sample biases
        for (const auto &ratio :
             std::vector<std::pair<const char *, double *>>{{"in_gnp_bias", &P->inGnPBias},
                                                            {"regrasp_ratio", &P->regraspRatio},
                                                            {"existing_node_ratio", &P->existingNodeRatio},
                                                            {"ik_seed_ratio", &P->ikSeedRatio},
                                                            {"near_sample_ratio", &P->nearSampleRatio},
                                                            {"frontier_ratio", &P->frontierRatio},
                                                            {"axis_walk_ratio", &P->axisWalkRatio}})
            declareValueParam(params(), ratio.first, ratio.second, "0.:0.05:1.");
        declareValueParam(params(), "near_sample_std", &P->nearSampleStd, "0.001:0.01:1.");
        PlannerCore *c = &impl_->core;
        declarePlannerParam<double>(
            params(), "geodesic_step",
            [c](double v)
            {
                c->params.geodesicStep = v;
                for (auto &row : c->pairSpaces)
                    for (auto &s : row)
                        if (s)
                            s->setDelta(v);
            },
            [P] { return P->geodesicStep; }, "0.005:0.005:1.");
        for (const auto &flag :
             std::vector<std::pair<const char *, bool *>>{{"use_visibility", &P->useVisibility},
                                                          {"expand_in_cgcp", &P->expandInCGCP},
                                                          {"keep_frontier_regrasps", &P->keepFrontierRegrasps},
                                                          {"adaptive_strategy", &P->adaptiveStrategy},
                                                          {"lazy_transits", &P->lazyTransits}})
            declareValueParam(params(), flag.first, flag.second, "0,1");
        declareValueParam(params(), "threads", &P->threads, "1:64");
        // a stall's transfers: LBKPIECE1's lazy, cell-guided trees got the arm, hand and box of hpp_wall_window
        // through its window where RRTConnect's did not (docs/architecture.md, "Stalls and how a run ends")
        transfer_->setStallPlannerName("LBKPIECE1");
        transfer_->declareStallPlannerParameter(*this, "stall_transfer_planner");
        // the second planner of the start's and the goal's transits to new nodes, as the transit solver's stall
        // planner (SolutionBuilder::attachQueryNode()): LBKPIECE1 for the same reason (hpp_wall_window's arm reaching
        // back through the window to the box on the far table)
        transit_->setStallPlannerName("LBKPIECE1");
        transit_->declareStallPlannerParameter(*this, "query_transit_planner");
    }

    void ManipulationPlanner::declareRoutingParams()
    {
        ManipulationPlannerParams *P = &impl_->core.params;
        declareValueParam(params(), "resolution", &P->finalResolution, "0.001:0.001:1.");
        declareValueParam(params(), "explore_resolution", &P->exploreResolution, "0.001:0.001:1.");
        declareValueParam(params(), "remove_regrasps", &P->removeRegrasps, "0,1");
        // counts: 0 allowed for removal_queries and transfer_components (none / every component)
        declareValueParam(params(), "removal_queries", &P->removalQueries, "0:1000");
        declareValueParam(params(), "link_candidates", &P->linkCandidates, "1:1000");
        declareValueParam(params(), "transfer_candidates", &P->transferCandidates, "1:1000");
        declareValueParam(params(), "transfer_components", &P->transferComponents, "0:1000");
        declareValueParam(params(), "query_nodes", &P->queryNodes, "1:1000");
    }

    void ManipulationPlanner::declareBudgetParams()
    {
        // the budget parameters set all three budgets (transit, transfer, pooled) and read the transit one
        PlannerCore *c = &impl_->core;
        auto declareBudgetParam = [this, c](const char *name, void (SubQueryBudget::*set)(double),
                                            double (SubQueryBudget::*get)() const, const char *range)
        {
            declarePlannerParam<double>(
                params(), name,
                [c, set](double v)
                {
                    for (SubQueryBudget *b : c->budgets())
                        (b->*set)(v);
                },
                [c, get] { return ((*c->transitBudget).*get)(); }, range);
        };
        declareBudgetParam("subquery_budget_factor", &SubQueryBudget::setFactor, &SubQueryBudget::factor,
                           "0.:0.5:100.");
        declareBudgetParam("subquery_min_checks", &SubQueryBudget::setMinWork, &SubQueryBudget::minWork,
                           "1.:100.:10000000.");
        declareBudgetParam("subquery_full_ratio", &SubQueryBudget::setFullRatio, &SubQueryBudget::fullRatio,
                           "0.:0.05:1.");
        declareBudgetParam("subquery_full_share", &SubQueryBudget::setFullShare, &SubQueryBudget::fullShare,
                           "0.:0.05:1.");
    }

    void ManipulationPlanner::setup()
    {
        Planner::setup();
        PlannerCore &c = impl_->core;
        if (!c.pairSpaces.empty())
            return;
        c.pairSpaces.resize(problem_->grasps.size());
        for (std::size_t cls = 0; cls < problem_->grasps.size(); ++cls)
        {
            c.pairSpaces[cls].resize(problem_->placements.size());
            for (std::size_t r = 0; r < problem_->placements.size(); ++r)
            {
                const std::size_t dim = context_->dimension() + problem_->grasps[cls].dimension() + 3;
                if (dim <= 6)
                {
                    OMPL_WARN("%s: grasp class '%s' x region '%s' has no CG∩CP freedom (dimension %zu); skipped",
                              getName().c_str(), problem_->grasps[cls].name.c_str(),
                              problem_->placements[r].name.c_str(), dim);
                    continue;
                }
                c.pairSpaces[cls][r] =
                    std::make_shared<CGCPSpace>(context_, static_cast<int>(cls), static_cast<int>(r));
                c.pairSpaces[cls][r]->setDelta(c.params.geodesicStep);
            }
        }
    }

    void ManipulationPlanner::clear()
    {
        Planner::clear();
        resetBase();
        PlannerCore &c = impl_->core;
        c.resetGraph();
        c.dropRng();
        for (SubQueryBudget *b : c.budgets())
            b->clear();
        for (const auto &r : impl_->racers)
            r->planner()->clear();
        impl_->bestRegrasps = -1;
        impl_->bestLength = 0.0;
        impl_->improvements = 0;
    }

    ob::PlannerStatus ManipulationPlanner::solveChecked(const ob::PlannerTerminationCondition &ptc)
    {
        // the anytime improvement runs on the calling thread: threads races for a first solution only
        return impl_->core.params.threads > 1 && !optimizing() ? solveRace(ptc) : solveHere(ptc);
    }

    void ManipulationPlanner::addQueryNodes(const Query &query)
    {
        PlannerCore &c = impl_->core;
        ManipulationNode s, g;
        s.kind = ManipulationNode::Kind::Start;
        s.q = query.startQ;
        s.placement = query.startP;
        g.kind = ManipulationNode::Kind::Goal;
        g.q = query.goalQ;
        g.placement = query.goalP;
        auto sameQuery = [](const ManipulationNode &a, const ManipulationNode &b)
        { return a.q.size() == b.q.size() && (a.q - b.q).norm() == 0.0 && samePlacement(a.placement, b.placement); };
        if (!c.graphInitialized || !sameQuery(c.graph.node(c.startNode), s))
            c.startNode = c.graph.addNode(s);
        if (!c.graphInitialized || !sameQuery(c.graph.node(c.goalNode), g))
            c.goalNode = c.graph.addNode(g);
        c.graphInitialized = true;
        c.updateProgress();
    }

    bool ManipulationPlanner::stallMove(const char *stalled, ExplorationEnd &end)
    {
        PlannerCore &c = impl_->core;
        // max_ntry tries failed in a row (or expansions without progress): at the node cap the run ends; else the
        // exploration changes what it tries (GraphExpansion::escalate()) and ends only when the graph cannot grow
        // to the query
        if (c.graph.numNodes() >= c.params.maxNodes)
        {
            OMPL_INFORM("%s: %s (max_nodes = %u) and %u expansion tries failed in a row", getName().c_str(),
                        explorationEndString(ExplorationEnd::NodeCap), c.params.maxNodes, c.params.maxNtry);
            end = ExplorationEnd::NodeCap;
            return false;
        }
        std::string why;
        if (!impl_->expansion.escalate(why))
        {
            OMPL_INFORM("%s: %s (max_ntry = %u): %s", getName().c_str(),
                        explorationEndString(ExplorationEnd::NoExpansion), c.params.maxNtry, why.c_str());
            end = ExplorationEnd::NoExpansion;
            return false;
        }
        OMPL_DEBUG("%s: %u %s in a row: stall moves at level %u", getName().c_str(), c.params.maxNtry, stalled,
                   c.stallLevel);
        return true;
    }

    ob::PlannerStatus ManipulationPlanner::solveHere(const ob::PlannerTerminationCondition &ptc)
    {
        PlannerCore &c = impl_->core;
        const ompl::time::point t0 = ompl::time::now();
        c.ptc = &ptc;
        struct Reset
        {
            PlannerCore &c;
            GraphExpansion &expansion;
            ~Reset()
            {
                c.ptc = nullptr;
                expansion.endStall();
            }
        } reset{c, impl_->expansion};
        // explore at the coarse resolution (the planner's own solvers: the context's resolution, that of the
        // SpaceInformation's motion validator, is never changed by a planner)
        const ResolutionScope explore(c, c.params.exploreStep());

        Query query;
        const ob::PlannerStatus early = startQuery(ptc, query);
        if (early != ob::PlannerStatus::UNKNOWN)
            return early;
        if (!c.rng)
            c.resetRng();
        addQueryNodes(query);

        ManipulationPath path;
        bool solved = false;
        ExplorationEnd end = ExplorationEnd::TimeLimit;
        while (!ptc())
        {
            if (impl_->query.tryQuery(path))
            {
                solved = true;
                if (optimizing())
                    improveSolution(ptc, path);
                break;
            }
            if (ptc())
                break;
            const char *stalled = "expansion tries failed";
            if (impl_->expansion.expandGraph())
            {
                // progress: the components fewer than ever (towards one holding the start and the goal); a graph
                // that keeps growing without it for max_ntry expansions is stalled too (e.g. two components on
                // either side of a narrow passage, each growing on its own)
                if (c.graph.numComponents() < c.fewestComponents)
                {
                    c.fewestComponents = c.graph.numComponents();
                    c.expansionsWithoutJoin = 0;
                    if (c.stallLevel > 0)
                        impl_->expansion.endStall();
                    continue;
                }
                if (++c.expansionsWithoutJoin < c.params.maxNtry)
                    continue;
                stalled = "expansions without fewer components";
            }
            c.expansionsWithoutJoin = 0;
            if (ptc() || !stallMove(stalled, end))
                break;
        }
        ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
        std::map<std::string, std::string> info;
        if (!solved)
        {
            if (end != ExplorationEnd::TimeLimit)
                status = ob::PlannerStatus::ABORT;
            else
                OMPL_INFORM("%s: %s", getName().c_str(), explorationEndString(end));
            info["exploration end"] = explorationEndString(end);
        }
        return finishSolve(status, solved ? &path : nullptr, t0, info);
    }

    void ManipulationPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        const ManipulationGraph &G = impl_->core.graph;
        std::vector<DataVertex> vertices(G.numNodes());
        for (std::size_t i = 0; i < G.numNodes(); ++i)
        {
            const ManipulationNode &n = G.node(static_cast<int>(i));
            DataVertex &v = vertices[i];
            v.q = n.q;
            v.placement = n.placement;
            v.tag = G.component(static_cast<int>(i));
            v.start = n.kind == ManipulationNode::Kind::Start;
            v.goal = n.kind == ManipulationNode::Kind::Goal;
        }
        std::vector<DataEdge> edges(G.numEdges());
        for (std::size_t e = 0; e < G.numEdges(); ++e)
        {
            const ManipulationEdge &E = G.edge(static_cast<int>(e));
            edges[e] = DataEdge{E.a, E.b, E.kind, E.lazySegment < 0, E.length};
        }
        exportPlannerData(data, vertices, edges);
    }

    const ManipulationGraph &ManipulationPlanner::graph() const
    {
        return impl_->core.graph;
    }
}  // namespace ompl_manip
