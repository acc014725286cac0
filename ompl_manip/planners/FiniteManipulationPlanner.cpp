// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/FiniteManipulationPlanner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <queue>

#include "ompl_manip/planners/ApproachMotions.h"
#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/CGCPSpace.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    struct FiniteManipulationPlanner::Impl
    {
        /** A node: start (index 0), goal (index 1), or a grasping node (robot at q holding grasps[grasp] while the
            object rests at placements[placement]). */
        struct Node
        {
            int placement{-1};
            int grasp{-1};  // -1: start or goal, not grasping
            Eigen::VectorXd q;
        };

        enum class EdgeState
        {
            Unknown,
            Valid,
            Invalid
        };

        /** A cached edge between nodes a < b: its validity and, if valid, its joint-space path from a to b. */
        struct EdgeInfo
        {
            EdgeState state{EdgeState::Unknown};
            std::vector<Eigen::VectorXd> path;
            double length{0.0};
        };

        FiniteManipulationPlanner *owner{nullptr};
        ManipulationProblem::ConstPtr problem;
        ManipulationContext::ConstPtr ctx;
        std::unique_ptr<ompl::RNG> rng;
        SubQuerySolver *transit{nullptr}, *transfer{nullptr};
        const PlannerCommonParams *common{nullptr};
        std::vector<std::vector<std::shared_ptr<CGCPConstraint>>> constraints;  // [class][region]
        const ob::PlannerTerminationCondition *ptc{nullptr};

        // the finite graph
        bool sampled{false};
        Eigen::VectorXd startQ, goalQ;
        Placement startP, goalP;
        int goalPlacement{0};
        std::vector<Grasp> grasps;
        std::vector<Placement> placements;  // 0: start, then the goal's (unless the same), then K per region
        std::vector<Node> nodes;            // 0: start, 1: goal, then the grasping nodes
        std::size_t nextCombination{0};     // next (grasp, placement) combination to try
        std::vector<std::vector<int>> byPlacement, byGrasp;
        std::map<std::pair<int, int>, EdgeInfo> edges;

        int k{4};

        bool stop() const
        {
            return ptc != nullptr && (*ptc)();
        }

        /** The planner's RNG (null: none yet), also the sub-query solvers'. */
        void setRng(std::unique_ptr<ompl::RNG> r)
        {
            rng = std::move(r);
            transit->setRng(rng.get());
            transfer->setRng(rng.get());
        }

        bool grasping(int n) const
        {
            return nodes[n].grasp >= 0;
        }

        bool isTransit(int a, int b) const
        {
            return nodes[a].placement == nodes[b].placement;
        }

        void resetGraph()
        {
            sampled = false;
            grasps.clear();
            placements.clear();
            nodes.clear();
            nextCombination = 0;
            byPlacement.clear();
            byGrasp.clear();
            edges.clear();
            updateProgress();
        }

        /** Component label of every node in the graph of valid edges (union-find). */
        std::vector<int> componentLabels() const
        {
            std::vector<int> parent(nodes.size());
            std::iota(parent.begin(), parent.end(), 0);
            auto find = [&parent](int x)
            {
                while (parent[x] != x)
                {
                    parent[x] = parent[parent[x]];
                    x = parent[x];
                }
                return x;
            };
            for (const auto &e : edges)
                if (e.second.state == EdgeState::Valid)
                {
                    const int ra = find(e.first.first), rb = find(e.first.second);
                    if (ra != rb)
                        parent[std::max(ra, rb)] = std::min(ra, rb);
                }
            std::vector<int> label(nodes.size());
            for (std::size_t i = 0; i < nodes.size(); ++i)
                label[i] = find(static_cast<int>(i));
            return label;
        }

        void updateProgress()
        {
            owner->counters_.nodes = static_cast<unsigned int>(nodes.size());
            const std::vector<int> label = componentLabels();
            unsigned int comps = 0;
            for (std::size_t i = 0; i < label.size(); ++i)
                if (label[i] == static_cast<int>(i))
                    ++comps;
            owner->counters_.components = comps;
            unsigned int valid = 0;
            for (const auto &e : edges)
                if (e.second.state == EdgeState::Valid)
                    ++valid;
            owner->counters_.manipulationPaths = valid;
        }

        // ------------------------------------------------------------------------------------------------
        // Sampling and nodes

        /** Samples the finite sets (K grasps per class, K placements per region, plus the query's placements) and
            creates the start and goal nodes. */
        void sample(const Eigen::VectorXd &qs, const Placement &ps, const Eigen::VectorXd &qg, const Placement &pg)
        {
            ScopedTimer timer(owner->counters_.timeCGCP);
            startQ = qs;
            startP = ps;
            goalQ = qg;
            goalP = pg;
            placements.push_back(ps);
            goalPlacement = 0;
            if (!samePlacement(ps, pg))
            {
                placements.push_back(pg);
                goalPlacement = 1;
            }
            for (int r = 0; r < static_cast<int>(problem->placements.size()); ++r)
                for (int i = 0; i < k; ++i)
                    placements.push_back(ctx->samplePlacement(*rng, r));
            for (int c = 0; c < static_cast<int>(problem->grasps.size()); ++c)
                for (int i = 0; i < k; ++i)
                    grasps.push_back(ctx->sampleGrasp(*rng, c));
            byPlacement.assign(placements.size(), {});
            byGrasp.assign(grasps.size(), {});
            Node s, g;
            s.placement = 0;
            s.q = qs;
            g.placement = goalPlacement;
            g.q = qg;
            nodes = {s, g};
            byPlacement[0].push_back(0);
            byPlacement[goalPlacement].push_back(1);
            nextCombination = 0;
            sampled = true;
            updateProgress();
        }

        /** A valid CG∩CP configuration for grasp \e gi at placement \e pi (see the class comment). */
        bool makeNode(int gi, int pi, Node &out)
        {
            const Grasp &g = grasps[gi];
            const Placement &p = placements[pi];
            const CGCPConstraint &c = *constraints[g.graspClass][p.region];
            const int nq = static_cast<int>(ctx->dimension());
            const int nk = static_cast<int>(g.params.size());
            const Pose target = ctx->graspTarget(p, g);
            KinematicsData &kd = ctx->data().kinematics;
            Eigen::VectorXd q, x(nq + nk + 3);
            for (unsigned int attempt = 0; attempt < common->ikRetries && !stop(); ++attempt)
            {
                const Eigen::VectorXd seed =
                    attempt == 0 ? (pi == goalPlacement ? goalQ : startQ) : ctx->sampleConfiguration(*rng);
                if (!ctx->ik().solve(target, seed, *rng, kd, q))
                    continue;
                // IK meets the pose up to its tolerance; a Newton projection with the grasp and placement fixed makes
                // the node hold exactly its sampled grasp at exactly its sampled placement
                x.head(nq) = q;
                x.segment(nq, nk) = g.params;
                x.tail<3>() << p.x, p.y, p.theta;
                if (!c.projectJoints(x))
                    continue;
                q = x.head(nq);
                if (!ctx->validAtRest(q, p) || !ctx->validAttached(q, g))
                    continue;
                // the node's approach, retreat and lift, when the problem asks for them (ApproachMotions.h)
                if (!approachMotionsFeasible(*ctx, q, g, p, transit->resolution()))
                    continue;
                out.placement = pi;
                out.grasp = gi;
                out.q = q;
                return true;
            }
            return false;
        }

        /** Tries the remaining (grasp, placement) combinations; false if interrupted by the termination condition. */
        bool generateNodes()
        {
            const std::size_t total = grasps.size() * placements.size();
            while (nextCombination < total)
            {
                if (stop())
                    return false;
                const int gi = static_cast<int>(nextCombination / placements.size());
                const int pi = static_cast<int>(nextCombination % placements.size());
                Node n;
                bool made;
                {
                    ScopedTimer timer(owner->counters_.timeCGCP);
                    made = makeNode(gi, pi, n);
                }
                if (!made && stop())
                    return false;  // interrupted: try this combination again on the next solve()
                if (made)
                {
                    const int id = static_cast<int>(nodes.size());
                    nodes.push_back(std::move(n));
                    byPlacement[pi].push_back(id);
                    byGrasp[gi].push_back(id);
                    owner->counters_.nodes = static_cast<unsigned int>(nodes.size());
                    ++owner->counters_.components;
                }
                ++nextCombination;
            }
            return true;
        }

        // ------------------------------------------------------------------------------------------------
        // Edges and search

        template <typename F>
        void forEachNeighbour(int u, F f) const
        {
            for (int v : byPlacement[nodes[u].placement])
                if (v != u)
                    f(v);
            if (grasping(u))
                for (int v : byGrasp[nodes[u].grasp])
                    if (v != u)
                        f(v);
        }

        /** Cost of the edge u-v for the search: the valid path's length, else the straight joint-space distance;
            plus regrasp_cost for a transit between two grasping nodes. Infinity if known invalid. */
        double edgeCost(int u, int v) const
        {
            double c = (nodes[u].q - nodes[v].q).norm();
            const auto it = edges.find(std::minmax(u, v));
            if (it != edges.end())
            {
                if (it->second.state == EdgeState::Invalid)
                    return std::numeric_limits<double>::infinity();
                if (it->second.state == EdgeState::Valid)
                    c = it->second.length;
            }
            if (isTransit(u, v) && grasping(u) && grasping(v))
                c += common->regraspCost;
            return c;
        }

        /** Dijkstra from the start (0) to the goal (1) over edges not known invalid; the node sequence, or empty. */
        std::vector<int> shortestRoute() const
        {
            const std::size_t n = nodes.size();
            std::vector<double> dist(n, std::numeric_limits<double>::infinity());
            std::vector<int> pred(n, -1);
            std::vector<char> done(n, 0);
            using Item = std::pair<double, int>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
            dist[0] = 0.0;
            open.emplace(0.0, 0);
            while (!open.empty())
            {
                const int u = open.top().second;
                open.pop();
                if (done[u])
                    continue;
                done[u] = 1;
                if (u == 1)
                    break;
                forEachNeighbour(u,
                                 [&](int v)
                                 {
                                     if (done[v])
                                         return;
                                     const double d = dist[u] + edgeCost(u, v);
                                     if (d < dist[v])
                                     {
                                         dist[v] = d;
                                         pred[v] = u;
                                         open.emplace(d, v);
                                     }
                                 });
            }
            std::vector<int> route;
            if (!done[1])
                return route;
            for (int v = 1; v != -1; v = pred[v])
                route.push_back(v);
            std::reverse(route.begin(), route.end());
            return route;
        }

        ObjectState edgeObject(int a, int b) const
        {
            return isTransit(a, b) ? ctx->atRest(placements[nodes[a].placement])
                                   : ctx->attached(grasps[nodes[a].grasp]);
        }

        /** The cached state of edge u-v (Unknown if never evaluated). */
        EdgeState known(int u, int v) const
        {
            const auto it = edges.find(std::minmax(u, v));
            return it == edges.end() ? EdgeState::Unknown : it->second.state;
        }

        /** Evaluates edge u-v with the transit or transfer sub-query solver and caches the outcome; Unknown (not
            cached) when the termination condition interrupted it. */
        EdgeState evaluate(int u, int v)
        {
            const std::pair<int, int> key = std::minmax(u, v);
            EdgeInfo &cached = edges[key];
            if (cached.state != EdgeState::Unknown)
                return cached.state;
            const int a = key.first, b = key.second;
            std::vector<Eigen::VectorXd> path;
            bool ok;
            if (isTransit(a, b))
            {
                ScopedTimer timer(owner->counters_.timeTransit);
                ok = solveSubQuery(*ctx, *transit, nodes[a].q, nodes[b].q, edgeObject(a, b), path, ptc);
            }
            else
            {
                ScopedTimer timer(owner->counters_.timeTransfer);
                ok = solveSubQuery(*ctx, *transfer, nodes[a].q, nodes[b].q, edgeObject(a, b), path, ptc);
            }
            if (!ok && stop())
            {
                edges.erase(key);
                return EdgeState::Unknown;
            }
            EdgeInfo &e = edges[key];
            e.state = ok ? EdgeState::Valid : EdgeState::Invalid;
            if (ok)
            {
                e.length = waypointsLength(path);
                e.path = std::move(path);
            }
            updateProgress();
            return e.state;
        }

        void invalidate(const std::pair<int, int> &key)
        {
            EdgeInfo &e = edges[key];
            e.state = EdgeState::Invalid;
            e.path.clear();
            updateProgress();
        }

        // ------------------------------------------------------------------------------------------------
        // Solution

        /** Builds the manipulation path along the all-valid \e route; false (and the edges of the failing segment
            invalidated) when a segment fails its re-check. */
        bool buildSolution(const std::vector<int> &route, ManipulationPath &out)
        {
            std::vector<PathSegment> segs;
            std::vector<std::vector<std::pair<int, int>>> segEdges;
            std::vector<int> segMode;  // placement index (transit) or grasp index (transfer)
            for (std::size_t i = 0; i + 1 < route.size(); ++i)
            {
                const int u = route[i], v = route[i + 1];
                const std::pair<int, int> key = std::minmax(u, v);
                std::vector<Eigen::VectorXd> w = edges.at(key).path;
                if (u > v)
                    std::reverse(w.begin(), w.end());
                const bool tr = isTransit(u, v);
                const PathSegment::Kind kind = tr ? PathSegment::Kind::Transit : PathSegment::Kind::Transfer;
                const int mode = tr ? nodes[u].placement : nodes[u].grasp;
                if (!segs.empty() && segs.back().kind == kind && segMode.back() == mode)
                {
                    segs.back().waypoints.insert(segs.back().waypoints.end(), w.begin() + 1, w.end());
                    segEdges.back().push_back(key);
                    continue;
                }
                PathSegment s;
                s.kind = kind;
                if (tr)
                    s.placement = placements[mode];
                else
                    s.grasp = grasps[mode];
                s.waypoints = std::move(w);
                segs.push_back(std::move(s));
                segEdges.push_back({key});
                segMode.push_back(mode);
            }
            // safety net: re-check every motion; then shortcut each segment inside its own mode, keeping the original
            // waypoints if the shortcut version fails its re-check
            for (std::size_t i = 0; i < segs.size(); ++i)
            {
                PathSegment &s = segs[i];
                if (!verifySegment(*ctx, s, transit->resolution()))
                {
                    OMPL_WARN("%s: segment %zu of the route fails its re-check; its edges are invalidated",
                              owner->getName().c_str(), i);
                    for (const auto &key : segEdges[i])
                        invalidate(key);
                    return false;
                }
                if (stop())
                    continue;
                ScopedTimer timer(s.kind == PathSegment::Kind::Transit ? owner->counters_.timeTransit
                                                                       : owner->counters_.timeTransfer);
                shortcutSegment(*ctx, *transit, *transfer, common->shortcutSteps, *rng, kExploreResolution,
                                transit->resolution(), s);
            }
            // the approach motions the problem asks for (ApproachMotions.h); when a segment's cannot
            // be added (a re-planned motion failed), its edges are invalidated
            std::size_t failed = 0;
            if (!addApproachMotions(*ctx, *transit, *transfer, segs, ptc, &failed))
            {
                if (!stop())
                    for (const auto &key : segEdges[failed])
                        invalidate(key);
                return false;
            }
            out.segments = std::move(segs);
            return true;
        }
    };

    FiniteManipulationPlanner::FiniteManipulationPlanner(const ob::SpaceInformationPtr &si,
                                                         ManipulationProblem::ConstPtr problem)
        : ManipulationPlannerBase(si, std::move(problem), "FiniteManipulationPlanner"), impl_(std::make_unique<Impl>())
    {
        Impl &I = *impl_;
        I.owner = this;
        I.problem = problem_;
        I.ctx = context_;
        I.transit = transit_.get();
        I.transfer = transfer_.get();
        I.common = &common_;
        Impl *p = impl_.get();
        declarePlannerParam<int>(
            params(), "k",
            [p](int v)
            {
                if (v != p->k)
                {
                    p->k = v;
                    p->resetGraph();
                }
            },
            [p] { return p->k; }, "1:1:64");
    }

    FiniteManipulationPlanner::~FiniteManipulationPlanner() = default;

    void FiniteManipulationPlanner::setK(int k)
    {
        setCheckedParam(params(), "k", k);
    }

    int FiniteManipulationPlanner::getK() const
    {
        return impl_->k;
    }

    void FiniteManipulationPlanner::setup()
    {
        Planner::setup();
        Impl &I = *impl_;
        if (I.constraints.empty())
        {
            I.constraints.resize(I.problem->grasps.size());
            for (std::size_t c = 0; c < I.problem->grasps.size(); ++c)
                for (std::size_t r = 0; r < I.problem->placements.size(); ++r)
                    I.constraints[c].push_back(
                        std::make_shared<CGCPConstraint>(I.ctx, static_cast<int>(c), static_cast<int>(r)));
        }
    }

    void FiniteManipulationPlanner::clear()
    {
        Planner::clear();
        resetBase();
        impl_->resetGraph();
        impl_->setRng(nullptr);
    }

    bool FiniteManipulationPlanner::searchRoutes(const ob::PlannerTerminationCondition &ptc, ManipulationPath &path,
                                                 ob::PlannerStatus &status)
    {
        Impl &I = *impl_;
        while (!ptc())
        {
            const std::vector<int> route = I.shortestRoute();
            if (route.empty())
            {
                OMPL_INFORM("%s: no route of untested or valid edges is left: the finite graph is exhausted",
                            getName().c_str());
                status = ob::PlannerStatus::ABORT;
                return false;
            }
            // evaluate the route's unknown edges in order until one fails; the costs of the evaluated edges change
            // (path length, or invalid), so the route is accepted only when the search returns it with every edge
            // already known valid
            bool allKnownValid = true;
            for (std::size_t i = 0; i + 1 < route.size(); ++i)
            {
                if (I.known(route[i], route[i + 1]) == Impl::EdgeState::Valid)
                    continue;
                allKnownValid = false;
                const Impl::EdgeState e = I.evaluate(route[i], route[i + 1]);
                if (e == Impl::EdgeState::Unknown)
                    return false;  // interrupted
                if (e != Impl::EdgeState::Valid)
                    break;
            }
            if (allKnownValid && I.buildSolution(route, path))
                return true;
        }
        return false;
    }

    ob::PlannerStatus FiniteManipulationPlanner::solveChecked(const ob::PlannerTerminationCondition &ptc)
    {
        Impl &I = *impl_;
        const ompl::time::point t0 = ompl::time::now();
        I.ptc = &ptc;
        struct ResetPtc
        {
            Impl &I;
            ~ResetPtc()
            {
                I.ptc = nullptr;
            }
        } resetPtc{I};

        Query query;
        const ob::PlannerStatus early = startQuery(ptc, query);
        if (early != ob::PlannerStatus::UNKNOWN)
            return early;
        // made at the first solve() after construction or clear(), so that a seed set before it fixes the run
        if (!I.rng)
            I.setRng(std::make_unique<ompl::RNG>());

        // the samples include the query's placements: another query needs another graph
        if (I.sampled && (I.startQ != query.startQ || I.goalQ != query.goalQ ||
                          !samePlacement(I.startP, query.startP) || !samePlacement(I.goalP, query.goalP)))
            I.resetGraph();
        if (!I.sampled)
            I.sample(query.startQ, query.startP, query.goalQ, query.goalP);

        ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
        ManipulationPath path;
        bool solved = false;
        if (I.generateNodes())
        {
            I.updateProgress();
            solved = searchRoutes(ptc, path, status);
        }
        return finishSolve(status, solved ? &path : nullptr, t0, {{"k", std::to_string(I.k)}});
    }

    void FiniteManipulationPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        const Impl &I = *impl_;
        const std::vector<int> label = I.componentLabels();
        std::vector<DataVertex> vertices(I.nodes.size());
        for (std::size_t i = 0; i < I.nodes.size(); ++i)
        {
            DataVertex &v = vertices[i];
            v.q = I.nodes[i].q;
            v.placement = I.placements[I.nodes[i].placement];
            v.tag = label[i];
            v.start = i == 0;
            v.goal = i == 1;
        }
        std::vector<DataEdge> edges;
        for (const auto &e : I.edges)
        {
            if (e.second.state != Impl::EdgeState::Valid)
                continue;
            const int a = e.first.first, b = e.first.second;
            edges.push_back(DataEdge{a, b,
                                     I.isTransit(a, b) ? ManipulationEdgeKind::Transit : ManipulationEdgeKind::Transfer,
                                     true, e.second.length});
        }
        exportPlannerData(data, vertices, edges);
    }

    std::size_t FiniteManipulationPlanner::numSampledGrasps() const
    {
        return impl_->grasps.size();
    }

    std::size_t FiniteManipulationPlanner::numSampledPlacements() const
    {
        return impl_->placements.size();
    }
}  // namespace ompl_manip
