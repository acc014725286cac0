// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/planners/ManipulationGraphData.h"

namespace ompl_manip
{
    /** \brief A node of the manipulation graph MG: a configuration in CG∩CP (robot q grasping the object at grasp g
        while it rests at placement p), or the query's start/goal (object at rest, robot not grasping: grasp class
        -1). */
    struct ManipulationNode
    {
        enum class Kind
        {
            CGCP,
            Start,
            Goal
        };
        Kind kind{Kind::CGCP};
        Eigen::VectorXd q;
        Grasp grasp;
        Placement placement;
    };

    /** \brief An edge of MG. CGCP: \e cgcp holds the ambient CG∩CP states (joints + grasp params + x, y, theta of the
        pair of its end nodes) from node a to node b. Transit / Transfer / TransitTransfer: \e segments holds the
        elementary paths from a to b. \e length is the joint-space length. */
    struct ManipulationEdge
    {
        int a{-1}, b{-1};
        ManipulationEdgeKind kind{ManipulationEdgeKind::CGCP};
        std::vector<Eigen::VectorXd> cgcp;
        std::vector<PathSegment> segments;
        double length{0.0};
        /** \brief Regrasps the edge makes (a release and a new grasp): 1 for a transit edge between two CG∩CP nodes
            or a transit-transfer edge, the transits of its refinement for a refined CGCP edge (0 until then);
            counted by shortestPath()'s regrasp cost. */
        unsigned int regrasps{0};
        /** \brief CGCP: set once the edge is refined alone (SolutionBuilder::refineEdge()): \e segments then hold
            its transfer and transit pieces, \e regrasps and \e length are theirs. */
        bool refined{false};
        /** \brief Set once the planner has re-checked (and repaired) the segments at its final resolution. */
        bool verified{false};
        /** \brief Set when refinement of the edge failed: ignored by shortestPath(). */
        bool disabled{false};
        /** \brief Index in \e segments of a transit not planned yet (lazy_transits; -1: none): its waypoints are only
            its two ends (both valid at rest), the straight line between them is in collision, and the planner plans
            it by a transit sub-query when the edge is first on a route (the edge is disabled if that fails). Its
            length until then is the straight line's, a lower bound. */
        int lazySegment{-1};
    };

    /** \brief The manipulation graph: nodes, undirected edges, connected components (union-find with path
        compression and union by size) and shortest routes (Dijkstra on edge lengths). Nodes are indexed per
        (grasp class, placement region) pair for LINKED_IN_GnP. */
    class ManipulationGraph
    {
    public:
        /** \brief \e numClasses x \e numRegions pair buckets. */
        void reset(int numClasses, int numRegions);

        int addNode(ManipulationNode node);
        /** \brief Adds an edge and merges the components of its ends; returns its index. */
        int addEdge(ManipulationEdge edge);

        std::size_t numNodes() const
        {
            return nodes_.size();
        }
        std::size_t numEdges() const
        {
            return edges_.size();
        }
        const ManipulationNode &node(int i) const
        {
            return nodes_[i];
        }
        const ManipulationEdge &edge(int i) const
        {
            return edges_[i];
        }
        ManipulationEdge &edge(int i)
        {
            return edges_[i];
        }
        const std::vector<int> &incident(int node) const
        {
            return adjacency_[node];
        }
        /** \brief CGCP nodes of the pair (class, region). */
        const std::vector<int> &pairNodes(int cls, int region) const;

        /** \brief Component representative of node \e i. */
        int component(int i) const;
        void merge(int i, int j);
        bool connected(int i, int j) const
        {
            return component(i) == component(j);
        }
        /** \brief Number of connected components. */
        std::size_t numComponents() const
        {
            return numComponents_;
        }
        /** \brief Representatives of the components, ascending. */
        std::vector<int> components() const;

        /** \brief Dijkstra from \e from to \e to over enabled edges, an edge costing its length plus \e regraspCost
            (joint-space length units) per regrasp; edge indices in order (empty if unreachable or from == to).
            Returns false when unreachable. */
        bool shortestPath(int from, int to, std::vector<int> &edgePath, double regraspCost = 0.0) const;

        /** \brief Disables edge \e e (shortestPath() ignores it) and recomputes the components from the enabled
            edges. */
        void disableEdge(int e);

        /** \brief Number of edges of each kind. */
        std::size_t countEdges(ManipulationEdgeKind kind) const;

    private:
        std::vector<ManipulationNode> nodes_;
        std::vector<ManipulationEdge> edges_;
        std::vector<std::vector<int>> adjacency_;
        mutable std::vector<int> parent_;
        std::vector<int> size_;
        std::size_t numComponents_{0};
        int numRegions_{0};
        std::vector<std::vector<int>> pairs_;
    };
}  // namespace ompl_manip
