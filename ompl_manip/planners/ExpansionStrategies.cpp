// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ExpansionStrategies.h"

#include <algorithm>
#include <cmath>

#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    bool GraphExpansion::expandInGnP()
    {
        if (c_.graph.numNodes() >= c_.params.maxNodes)
            return false;
        ManipulationNode n;
        if (!nodes_.newNode(n))
            return false;
        std::vector<ManipulationEdge> links;
        if (!links_.linksToComponents(n, links))
            return false;
        if (c_.params.useVisibility && links.size() == 1)
            return false;
        c_.addNodeWithEdges(std::move(n), std::move(links));
        return true;
    }

    bool GraphExpansion::samePlacementNodes(int &n1Index, ManipulationNode &n1, ManipulationNode &n2,
                                            std::vector<ManipulationEdge> &n1Links, bool &frontier)
    {
        const ManipulationPlannerParams &P = c_.params;
        n1Index = -1;
        frontier = false;
        n1Links.clear();
        const double u = c_.rng->uniform01();
        bool haveN1 = false;
        if (u < P.existingNodeRatio * (1.0 - P.frontierRatio))
        {
            n1Index = nodes_.existingNode();
            if (n1Index >= 0)
            {
                n1 = c_.graph.node(n1Index);
                haveN1 = true;
            }
        }
        else if (u < P.existingNodeRatio && c_.graph.numNodes() + 2 <= P.maxNodes)
        {
            ManipulationEdge e;
            if (nodes_.frontierNode(n1, e))
            {
                n1Links.push_back(std::move(e));
                haveN1 = true;
                frontier = true;
            }
        }
        if (!haveN1)
        {
            if (c_.graph.numNodes() + 2 > P.maxNodes || !nodes_.newNode(n1))
                return false;
            if (!links_.linksToComponents(n1, n1Links))
                return false;
        }
        if (c_.graph.numNodes() + (n1Index >= 0 ? 1 : 2) > P.maxNodes)
            return false;
        for (unsigned int attempt = 0; attempt < std::max(1u, c_.common->ikRetries / 2) && !c_.stop(); ++attempt)
        {
            const Grasp g = c_.ctx->sampleGrasp(*c_.rng);
            if (nodes_.nodeAt(n1.placement, g, n1.q, n2))
                return true;
        }
        return false;
    }

    bool GraphExpansion::regraspInGnP(const ManipulationNode &n1, const ManipulationNode &n2,
                                      std::vector<Eigen::VectorXd> *path)
    {
        if (!c_.params.expandInCGCP || n1.grasp.graspClass != n2.grasp.graspClass)
            return false;
        ScopedTimer timer(*c_.timeCGCP);
        const CGCPSpace *sp = c_.pairSpace(n1.grasp.graspClass, n1.placement.region);
        return sp->connect(sp->pack(n1.q, n1.grasp, n1.placement), sp->pack(n2.q, n2.grasp, n2.placement), path);
    }

    bool GraphExpansion::expandUsingRegrasping()
    {
        int n1Index;
        ManipulationNode n1, n2;
        std::vector<ManipulationEdge> n1Links;
        bool n1IsFrontier = false;
        if (!samePlacementNodes(n1Index, n1, n2, n1Links, n1IsFrontier))
            return false;
        const bool keepFrontier = n1IsFrontier && c_.params.keepFrontierRegrasps;
        std::vector<Eigen::VectorXd> geo;
        if (regraspInGnP(n1, n2, keepFrontier ? &geo : nullptr))
        {
            if (!keepFrontier)
                return false;
            // no regrasp is needed between them, but the frontier state is kept with N2 (linked along CG∩CP): its
            // component now reaches further (in the cage: the bar slid further out, the gripper elsewhere in the
            // slot), and the next walks continue from there
            const int i1 = c_.addNodeWithEdges(n1, std::move(n1Links));
            std::reverse(geo.begin(), geo.end());
            std::vector<ManipulationEdge> e;
            e.push_back(c_.cgcpEdge(i1, std::move(geo)));
            c_.addNodeWithEdges(n2, std::move(e));
            return true;
        }
        // N1's component(s): its own if it is an existing node, else those its links reach
        std::set<int> ownComps;
        if (n1Index >= 0)
            ownComps.insert(c_.graph.component(n1Index));
        for (const ManipulationEdge &e : n1Links)
            ownComps.insert(c_.graph.component(e.b));
        std::vector<ManipulationEdge> links;
        if (!links_.linksToComponents(n2, links, ownComps))
            return false;
        // Figure 6 keeps N1 and N2 only if N2 links another component; a regrasp at a frontier state is kept without
        // one too: it extends its component with a grasp that reaches further (in the cage: the end of the bar that
        // came out), from which later expansions continue
        if (links.empty() && !keepFrontier)
            return false;
        // the transit (a sub-query) only for a regrasp that is kept; the links above are CG∩CP geodesics (tens of
        // microseconds each)
        PathSegment transitSeg;
        bool lazy = false;
        if (!links_.explorationTransit(n1.q, n2.q, n1.placement, transitSeg, lazy))
            return false;
        const int i1 = n1Index >= 0 ? n1Index : c_.addNodeWithEdges(n1, std::move(n1Links));
        const int i2 = c_.addNodeWithEdges(n2, std::move(links));
        ManipulationEdge t;
        t.a = i1;
        t.b = i2;
        t.kind = ManipulationEdgeKind::Transit;
        t.regrasps = 1;
        t.lazySegment = lazy ? 0 : -1;
        t.segments.push_back(std::move(transitSeg));
        t.length = segmentsLength(t.segments);
        c_.graph.addEdge(std::move(t));
        c_.updateProgress();
        return true;
    }

    bool GraphExpansion::expandUsingTransfer()
    {
        const int n = nodes_.existingNode();
        if (n < 0)
            return false;
        // while stalled, candidates beyond the nearest node of a component, and more components
        const unsigned int widen = 1 + c_.stallLevel;
        std::vector<std::pair<double, std::vector<int>>> targets;
        for (auto &kv : links_.transferTargets(n, c_.params.transferCandidates * widen))
            targets.emplace_back(links_.objectDistance(n, kv.second.front()), std::move(kv.second));
        // the components of the query's start and goal first (a link to them is what the query needs), then the
        // nearest others
        for (auto &t : targets)
            if (c_.graph.connected(t.second.front(), c_.startNode) || c_.graph.connected(t.second.front(), c_.goalNode))
                t.first = -1.0;
        std::sort(targets.begin(), targets.end());
        const std::size_t comps = c_.params.transferComponents * widen;
        if (comps > 0 && targets.size() > comps)
            targets.resize(comps);
        bool linked = false;
        for (const auto &t : targets)
        {
            if (c_.stop())
                break;
            if (c_.graph.connected(n, t.second.front()))
                continue;
            ManipulationEdge e;
            if (links_.linkedOutOfGnP(n, t.second, e))
            {
                c_.graph.addEdge(std::move(e));
                linked = true;
            }
        }
        c_.updateProgress();
        return linked;
    }

    Strategy GraphExpansion::randomStrategy(unsigned int ntry)
    {
        const ManipulationPlannerParams &P = c_.params;
        std::size_t cgcpNodes = 0;
        for (std::size_t i = 0; i < c_.graph.numNodes(); ++i)
            if (c_.graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                ++cgcpNodes;
        if (cgcpNodes < 2 && c_.graph.numNodes() < P.maxNodes)
            return Strategy::InGnP;
        const double r = P.maxNtry > 0 ? static_cast<double>(ntry) / P.maxNtry : 1.0;
        double pIn = P.inGnPBias * (1.0 - r) + (1.0 - P.inGnPBias) * r;
        if (c_.graph.numNodes() >= P.maxNodes)
            pIn = 0.0;
        const bool regraspPossible = c_.graph.numNodes() + 1 < P.maxNodes;
        std::array<double, kNumStrategies> w{{pIn, regraspPossible ? P.regraspRatio * (1.0 - pIn) : 0.0,
                                              (regraspPossible ? 1.0 - P.regraspRatio : 1.0) * (1.0 - pIn)}};
        if (P.adaptiveStrategy && c_.stallLevel == 0)
            // each strategy weighted by its successes per unit of cost on this graph so far (Laplace's rule of
            // succession; cost = tries + sub-queries that needed a planner), so that a strategy that keeps failing
            // expensively (e.g. transfers across an obstacle the object cannot pass, each a full sub-query) is tried
            // less, but never ruled out; not while stalled (the paper's weights: the transfers across are what may
            // get past, now with larger budgets)
            for (std::size_t k = 0; k < kNumStrategies; ++k)
                w[k] *= (c_.strategySuccesses[k] + 1.0) / (c_.strategyCost[k] + 2.0);
        const double total = w[0] + w[1] + w[2];
        if (!(total > 0.0))
            return Strategy::Transfer;
        const double u = c_.rng->uniform01() * total;
        if (u < w[0])
            return Strategy::InGnP;
        if (u < w[0] + w[1])
            return Strategy::Regrasping;
        return Strategy::Transfer;
    }

    bool GraphExpansion::expandGraph()
    {
        unsigned int ntry = 0;
        bool expanded = false;
        while (ntry < c_.params.maxNtry && !expanded && !c_.stop())
        {
            const Strategy strategy = randomStrategy(ntry);
            const unsigned int calls0 = c_.transit->plannerCalls() + c_.transfer->plannerCalls();
            switch (strategy)
            {
                case Strategy::InGnP:
                    expanded = expandInGnP();
                    break;
                case Strategy::Regrasping:
                    expanded = expandUsingRegrasping();
                    break;
                case Strategy::Transfer:
                    expanded = expandUsingTransfer();
                    break;
            }
            if (!c_.stop())
            {
                const auto k = static_cast<std::size_t>(strategy);
                c_.strategyCost[k] += 1 + c_.transit->plannerCalls() + c_.transfer->plannerCalls() - calls0;
                if (expanded)
                    ++c_.strategySuccesses[k];
            }
            ++ntry;
        }
        return expanded;
    }

    unsigned int GraphExpansion::queryEndTries() const
    {
        return std::max(c_.params.maxNtry, kMinQueryEndTries);
    }

    bool GraphExpansion::queryEndReachable(int end)
    {
        const int qn = end == 0 ? c_.startNode : c_.goalNode;
        const auto k = static_cast<std::size_t>(end);
        if (c_.queryEndFound[k] || qn < 0)
            return true;
        if (!c_.graph.incident(qn).empty())
        {
            c_.queryEndFound[k] = true;
            return true;
        }
        const ManipulationNode &q = c_.graph.node(qn);
        while (c_.queryEndFailures[k] < queryEndTries())
        {
            if (c_.stop())
                return true;  // not known
            ManipulationNode n;
            if (nodes_.nodeAt(q.placement, c_.ctx->sampleGrasp(*c_.rng), q.q, n))
            {
                c_.queryEndFound[k] = true;
                return true;
            }
            ++c_.queryEndFailures[k];
        }
        return false;
    }

    void GraphExpansion::applyStallLevel()
    {
        c_.transfer->setStalled(c_.stallLevel > 0);
        const std::array<SubQueryBudget *, 3> budgets = c_.budgets();
        for (std::size_t i = 0; i < budgets.size(); ++i)
        {
            if (c_.stallLevel == 0)
            {
                if (savedMinWork_[i] >= 0.0)
                    budgets[i]->setMinWork(savedMinWork_[i]);
                savedMinWork_[i] = -1.0;
                continue;
            }
            if (savedMinWork_[i] < 0.0)
                savedMinWork_[i] = budgets[i]->minWork();
            const double limit = std::min(c_.transit->workLimit(), c_.transfer->workLimit());
            budgets[i]->setMinWork(
                std::max(savedMinWork_[i], std::min(limit, savedMinWork_[i] * std::pow(4.0, c_.stallLevel))));
        }
    }

    void GraphExpansion::endStall()
    {
        c_.stallLevel = 0;
        applyStallLevel();
    }

    bool GraphExpansion::queryEndsReachable(std::string &why)
    {
        for (int end = 0; end < 2; ++end)
            if (!queryEndReachable(end))
            {
                why = std::string("no grasp is reachable at the ") + (end == 0 ? "start" : "goal") + "'s placement (" +
                      std::to_string(queryEndTries()) + " random grasps tried)";
                return false;
            }
        return true;
    }

    bool GraphExpansion::escalate(std::string &why)
    {
        if (!queryEndsReachable(why))
            return false;
        if (c_.stallLevel < c_.params.maxStallLevel)
            ++c_.stallLevel;
        applyStallLevel();
        c_.triedPairs.clear();
        return true;
    }
}  // namespace ompl_manip
