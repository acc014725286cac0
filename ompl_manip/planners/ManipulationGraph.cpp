// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ManipulationGraph.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <string>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    void ManipulationGraph::reset(int numClasses, int numRegions)
    {
        nodes_.clear();
        edges_.clear();
        adjacency_.clear();
        parent_.clear();
        size_.clear();
        numComponents_ = 0;
        numRegions_ = numRegions;
        pairs_.assign(static_cast<std::size_t>(numClasses * numRegions), {});
    }

    int ManipulationGraph::addNode(ManipulationNode node)
    {
        const int id = static_cast<int>(nodes_.size());
        if (node.kind == ManipulationNode::Kind::CGCP)
        {
            if (node.grasp.graspClass < 0 || node.placement.region < 0 ||
                node.grasp.graspClass * numRegions_ + node.placement.region >= static_cast<int>(pairs_.size()))
                throw Exception("ManipulationGraph::addNode: CG∩CP node of grasp class " +
                                std::to_string(node.grasp.graspClass) + " and region " +
                                std::to_string(node.placement.region) + " outside the graph's " +
                                std::to_string(pairs_.size()) + " (class, region) pairs");
            pairs_[node.grasp.graspClass * numRegions_ + node.placement.region].push_back(id);
        }
        nodes_.push_back(std::move(node));
        adjacency_.emplace_back();
        parent_.push_back(id);
        size_.push_back(1);
        ++numComponents_;
        return id;
    }

    int ManipulationGraph::addEdge(ManipulationEdge edge)
    {
        const int id = static_cast<int>(edges_.size());
        adjacency_[edge.a].push_back(id);
        adjacency_[edge.b].push_back(id);
        merge(edge.a, edge.b);
        edges_.push_back(std::move(edge));
        return id;
    }

    const std::vector<int> &ManipulationGraph::pairNodes(int cls, int region) const
    {
        return pairs_[cls * numRegions_ + region];
    }

    int ManipulationGraph::component(int i) const
    {
        int r = i;
        while (parent_[r] != r)
            r = parent_[r];
        while (parent_[i] != r)
        {
            const int next = parent_[i];
            parent_[i] = r;
            i = next;
        }
        return r;
    }

    void ManipulationGraph::merge(int i, int j)
    {
        int a = component(i), b = component(j);
        if (a == b)
            return;
        if (size_[a] < size_[b] || (size_[a] == size_[b] && b < a))
            std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
        --numComponents_;
    }

    std::vector<int> ManipulationGraph::components() const
    {
        std::vector<int> out;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            if (component(static_cast<int>(i)) == static_cast<int>(i))
                out.push_back(static_cast<int>(i));
        return out;
    }

    bool ManipulationGraph::shortestPath(int from, int to, std::vector<int> &edgePath, double regraspCost) const
    {
        edgePath.clear();
        if (from == to)
            return true;
        const std::size_t n = nodes_.size();
        std::vector<double> dist(n, std::numeric_limits<double>::infinity());
        std::vector<int> via(n, -1);
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
        dist[from] = 0.0;
        open.emplace(0.0, from);
        while (!open.empty())
        {
            const auto [d, u] = open.top();
            open.pop();
            if (d > dist[u])
                continue;
            if (u == to)
                break;
            for (int e : adjacency_[u])
            {
                const ManipulationEdge &E = edges_[e];
                if (E.disabled)
                    continue;
                const int v = E.a == u ? E.b : E.a;
                // every edge costs at least a small constant so that equal-length detours never win
                const double nd = d + E.length + regraspCost * E.regrasps + 1e-6;
                if (nd < dist[v])
                {
                    dist[v] = nd;
                    via[v] = e;
                    open.emplace(nd, v);
                }
            }
        }
        if (via[to] < 0)
            return false;
        for (int v = to; v != from;)
        {
            const int e = via[v];
            edgePath.push_back(e);
            v = edges_[e].a == v ? edges_[e].b : edges_[e].a;
        }
        std::reverse(edgePath.begin(), edgePath.end());
        return true;
    }

    void ManipulationGraph::disableEdge(int e)
    {
        edges_[e].disabled = true;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
        {
            parent_[i] = static_cast<int>(i);
            size_[i] = 1;
        }
        numComponents_ = nodes_.size();
        for (const ManipulationEdge &E : edges_)
            if (!E.disabled)
                merge(E.a, E.b);
    }

    std::size_t ManipulationGraph::countEdges(ManipulationEdgeKind kind) const
    {
        return static_cast<std::size_t>(
            std::count_if(edges_.begin(), edges_.end(), [kind](const ManipulationEdge &e) { return e.kind == kind; }));
    }
}  // namespace ompl_manip
