// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/PlannerCore.h"

#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    const char *explorationEndString(ExplorationEnd end)
    {
        switch (end)
        {
            case ExplorationEnd::NodeCap:
                return "node cap reached";
            case ExplorationEnd::NoExpansion:
                return "no expansion in MAX_NTRY tries";
            case ExplorationEnd::TimeLimit:
                return "time limit";
            case ExplorationEnd::None:
                break;
        }
        return "";
    }

    bool PlannerCore::subQuery(SubQuerySolver &solver, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                               const ObjectState &object, std::vector<Eigen::VectorXd> &path)
    {
        return solveSubQuery(*ctx, solver, a, b, object, path, ptc);
    }

    void PlannerCore::updateProgress()
    {
        *progressNodes = static_cast<unsigned int>(graph.numNodes());
        *progressComponents = static_cast<unsigned int>(graph.numComponents());
        *progressPaths = static_cast<unsigned int>(graph.countEdges(ManipulationEdgeKind::Transit) +
                                                   graph.countEdges(ManipulationEdgeKind::Transfer) +
                                                   graph.countEdges(ManipulationEdgeKind::TransitTransfer));
    }

    void PlannerCore::resetRng(std::uint_fast32_t seed)
    {
        rng = seed == 0 ? std::make_unique<ompl::RNG>() : std::make_unique<ompl::RNG>(seed);
        transit->setRng(rng.get());
        transfer->setRng(rng.get());
    }

    void PlannerCore::dropRng()
    {
        transit->setRng(nullptr);
        transfer->setRng(nullptr);
        rng.reset();
    }

    void PlannerCore::resetGraph()
    {
        graph.reset(static_cast<int>(problem->grasps.size()), static_cast<int>(problem->placements.size()));
        graphInitialized = false;
        startNode = goalNode = -1;
        triedPairs.clear();
        stallLevel = 0;
        fewestComponents = std::numeric_limits<std::size_t>::max();
        expansionsWithoutJoin = 0;
        queryEndFound = {{false, false}};
        queryEndFailures = {{0, 0}};
        queryTransits = {};
        strategySuccesses = {{0, 0, 0}};
        strategyCost = {{0, 0, 0}};
        updateProgress();
    }

    bool PlannerCore::transitPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                                  std::vector<Eigen::VectorXd> &path)
    {
        ScopedTimer timer(*timeTransit);
        return subQuery(*transit, a, b, ctx->atRest(p), path);
    }

    bool PlannerCore::transferPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                                   std::vector<Eigen::VectorXd> &path)
    {
        ScopedTimer timer(*timeTransfer);
        return subQuery(*transfer, a, b, ctx->attached(g), path);
    }

    bool PlannerCore::straightTransfer(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                                       std::vector<Eigen::VectorXd> &path)
    {
        ScopedTimer timer(*timeTransfer);
        return transfer->straightLine(a, b, ctx->attached(g), path);
    }

    int PlannerCore::addNodeWithEdges(ManipulationNode n, std::vector<ManipulationEdge> links)
    {
        const int id = graph.addNode(std::move(n));
        for (ManipulationEdge &e : links)
        {
            e.a = id;
            graph.addEdge(std::move(e));
        }
        updateProgress();
        return id;
    }

    ManipulationEdge PlannerCore::cgcpEdge(int b, std::vector<Eigen::VectorXd> geo) const
    {
        ManipulationEdge edge;
        edge.b = b;
        edge.kind = ManipulationEdgeKind::CGCP;
        const int nq = static_cast<int>(ctx->dimension());
        for (std::size_t i = 1; i < geo.size(); ++i)
            edge.length += (geo[i].head(nq) - geo[i - 1].head(nq)).norm();
        edge.cgcp = std::move(geo);
        return edge;
    }
}  // namespace ompl_manip
