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

#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/CGCPSpace.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    namespace
    {
        double pathLength(const std::vector<Eigen::VectorXd> &w)
        {
            double l = 0.0;
            for (std::size_t i = 1; i < w.size(); ++i)
                l += (w[i] - w[i - 1]).norm();
            return l;
        }

        bool identicalPlacement(const Placement &a, const Placement &b)
        {
            return a.region == b.region && a.x == b.x && a.y == b.y && a.theta == b.theta;
        }

        /** Adds the elapsed wall-clock time of its scope to an atomic accumulator (seconds). */
        class AccumulatingTimer
        {
        public:
            explicit AccumulatingTimer(std::atomic<double> &total) : total_(total), start_(ompl::time::now())
            {
            }
            ~AccumulatingTimer()
            {
                const double dt = ompl::time::seconds(ompl::time::now() - start_);
                double cur = total_.load();
                while (!total_.compare_exchange_weak(cur, cur + dt))
                {
                }
            }
            AccumulatingTimer(const AccumulatingTimer &) = delete;
            AccumulatingTimer &operator=(const AccumulatingTimer &) = delete;

        private:
            std::atomic<double> &total_;
            ompl::time::point start_;
        };
    }  // namespace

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
        const ManipulationStateSpace *space{nullptr};
        std::unique_ptr<ompl::RNG> rng;
        std::unique_ptr<SubQuerySolver> transit, transfer;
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
        ManipulationPath solution;
        mutable std::vector<ob::State *> dataStates;

        // parameters
        int k{4};
        int ikRetries{3};
        double simplifyTime{0.05};
        double regraspCost{5.0};

        // progress and statistics
        std::atomic<unsigned int> numNodes{0}, numComponents{0}, numValidEdges{0};
        std::atomic<double> timeCGCP{0.0}, timeTransit{0.0}, timeTransfer{0.0};
        mutable std::mutex statsMutex;
        ManipulationStatistics stats;

        bool stop() const
        {
            return ptc != nullptr && (*ptc)();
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
            solution = ManipulationPath();
            freeDataStates();
            timeCGCP = 0.0;
            timeTransit = 0.0;
            timeTransfer = 0.0;
            updateProgress();
        }

        void freeDataStates() const
        {
            for (ob::State *s : dataStates)
                owner->getSpaceInformation()->freeState(s);
            dataStates.clear();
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
            numNodes = static_cast<unsigned int>(nodes.size());
            const std::vector<int> label = componentLabels();
            unsigned int comps = 0;
            for (std::size_t i = 0; i < label.size(); ++i)
                if (label[i] == static_cast<int>(i))
                    ++comps;
            numComponents = comps;
            unsigned int valid = 0;
            for (const auto &e : edges)
                if (e.second.state == EdgeState::Valid)
                    ++valid;
            numValidEdges = valid;
        }

        // ------------------------------------------------------------------------------------------------
        // Sampling and nodes

        /** Samples the finite sets (K grasps per class, K placements per region, plus the query's placements) and
            creates the start and goal nodes. */
        void sample(const Eigen::VectorXd &qs, const Placement &ps, const Eigen::VectorXd &qg, const Placement &pg)
        {
            AccumulatingTimer timer(timeCGCP);
            startQ = qs;
            startP = ps;
            goalQ = qg;
            goalP = pg;
            placements.push_back(ps);
            goalPlacement = 0;
            if (!identicalPlacement(ps, pg))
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
            for (int attempt = 0; attempt < ikRetries && !stop(); ++attempt)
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
                    AccumulatingTimer timer(timeCGCP);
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
                    numNodes = static_cast<unsigned int>(nodes.size());
                    ++numComponents;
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
                c += regraspCost;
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
                AccumulatingTimer timer(timeTransit);
                ok = transit->solve(nodes[a].q, nodes[b].q, edgeObject(a, b), path, ptc);
            }
            else
            {
                AccumulatingTimer timer(timeTransfer);
                ok = transfer->solve(nodes[a].q, nodes[b].q, edgeObject(a, b), path, ptc);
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
                e.length = pathLength(path);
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

        /** Every waypoint within bounds and every motion collision-free at the context's resolution in the segment's
            mode. */
        bool verifySegment(const PathSegment &s) const
        {
            const ObjectState obj =
                s.kind == PathSegment::Kind::Transit ? ctx->atRest(s.placement) : ctx->attached(s.grasp);
            for (std::size_t i = 0; i < s.waypoints.size(); ++i)
            {
                if (!ctx->withinBounds(s.waypoints[i]))
                    return false;
                if (i > 0 && !ctx->collision().motionValid(ctx->data(), s.waypoints[i - 1], s.waypoints[i], obj,
                                                           ctx->resolution()))
                    return false;
            }
            return true;
        }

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
                if (!verifySegment(s))
                {
                    OMPL_WARN("%s: segment %zu of the route fails its re-check; its edges are invalidated",
                              owner->getName().c_str(), i);
                    for (const auto &key : segEdges[i])
                        invalidate(key);
                    return false;
                }
                if (stop() || simplifyTime <= 0.0)
                    continue;
                std::vector<Eigen::VectorXd> original = s.waypoints;
                if (s.kind == PathSegment::Kind::Transit)
                {
                    AccumulatingTimer timer(timeTransit);
                    transit->simplify(s.waypoints, ctx->atRest(s.placement), simplifyTime);
                }
                else
                {
                    AccumulatingTimer timer(timeTransfer);
                    transfer->simplify(s.waypoints, ctx->attached(s.grasp), simplifyTime);
                }
                if (!verifySegment(s))
                    s.waypoints = std::move(original);
            }
            out.segments = std::move(segs);
            return true;
        }

        /** Decodes a CS state at rest: joints and placement; false if not a valid state at rest at a placement. */
        bool decodeQueryState(const ob::State *s, Eigen::VectorXd &q, Placement &p) const
        {
            if (!owner->getSpaceInformation()->isValid(s))
                return false;
            q = space->joints(s);
            return ctx->findPlacement(space->objectPose(s), p);
        }
    };

    FiniteManipulationPlanner::FiniteManipulationPlanner(const ob::SpaceInformationPtr &si,
                                                         ManipulationProblem::ConstPtr problem)
        : ob::Planner(si, "FiniteManipulationPlanner"), impl_(std::make_unique<Impl>())
    {
        Impl &I = *impl_;
        I.owner = this;
        I.problem = std::move(problem);
        I.space = dynamic_cast<const ManipulationStateSpace *>(si->getStateSpace().get());
        if (I.space == nullptr)
            throw Exception(
                "FiniteManipulationPlanner: the SpaceInformation must be built on a "
                "ManipulationStateSpace (use ManipulationSetup or createManipulationSpaceInformation)");
        I.ctx = I.space->contextPtr();
        if (I.problem == nullptr)
            I.problem = I.ctx->problemPtr();
        if (I.problem != I.ctx->problemPtr())
            throw Exception("FiniteManipulationPlanner: the problem differs from the one of the SpaceInformation");
        I.transit = std::make_unique<SubQuerySolver>(I.ctx);
        I.transfer = std::make_unique<SubQuerySolver>(I.ctx);
        I.transit->setTimeLimit(0.25);
        I.transfer->setTimeLimit(0.25);
        I.transit->setSimplifyTime(0.02);
        I.transfer->setSimplifyTime(0.02);
        // the same collision-checking resolution as ManipulationPlanner (a fifth of the validator's default step)
        I.ctx->setResolution(0.001);
        I.rng = std::make_unique<ompl::RNG>();

        specs_.approximateSolutions = false;
        specs_.multithreaded = false;
        specs_.optimizingPaths = false;
        specs_.directed = false;

        Impl *p = impl_.get();
        declarePlannerParam<int>(
            params(), "k",
            [p](int v)
            {
                if (v < 1)
                    throw Exception("FiniteManipulationPlanner: k must be >= 1, got " + std::to_string(v));
                if (v != p->k)
                {
                    p->k = v;
                    p->resetGraph();
                }
            },
            [p] { return p->k; }, "1:1:64");
        declarePlannerParam<int>(
            params(), "ik_retries",
            [p](int v)
            {
                if (v < 1)
                    throw Exception("FiniteManipulationPlanner: ik_retries must be >= 1, got " + std::to_string(v));
                p->ikRetries = v;
            },
            [p] { return p->ikRetries; }, "1:1:100");
        declarePlannerParam<double>(
            params(), "subquery_time",
            [p](double v)
            {
                p->transit->setTimeLimit(v);
                p->transfer->setTimeLimit(v);
            },
            [p] { return p->transit->timeLimit(); }, "0.01:0.01:10.");
        declareNonNegativeParam(params(), "simplify_time", &p->simplifyTime, "0.:0.01:10.",
                                "FiniteManipulationPlanner: ");
        declareNonNegativeParam(params(), "regrasp_cost", &p->regraspCost, "0.:0.5:100.",
                                "FiniteManipulationPlanner: ");
        I.transit->declarePlannerParameter(*this, "transit_planner");
        I.transfer->declarePlannerParameter(*this, "transfer_planner");

        addPlannerProgressProperty("nodes INTEGER", [p] { return std::to_string(p->numNodes.load()); });
        addPlannerProgressProperty("components INTEGER", [p] { return std::to_string(p->numComponents.load()); });
        addPlannerProgressProperty("manipulation paths INTEGER",
                                   [p] { return std::to_string(p->numValidEdges.load()); });
    }

    FiniteManipulationPlanner::~FiniteManipulationPlanner()
    {
        impl_->freeDataStates();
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
        impl_->resetGraph();
        impl_->rng = std::make_unique<ompl::RNG>();
        std::lock_guard<std::mutex> lock(impl_->statsMutex);
        impl_->stats = ManipulationStatistics();
    }

    ob::PlannerStatus FiniteManipulationPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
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

        const ob::State *start = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
        Eigen::VectorXd qs, qg;
        Placement ps, pg;
        if (start == nullptr || !I.decodeQueryState(start, qs, ps))
        {
            OMPL_ERROR("%s: start state is not valid (collision, bounds, or the object not at rest at a placement)",
                       getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        const auto *goalState = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        if (goalState == nullptr)
        {
            OMPL_ERROR("%s: the goal must be an ompl::base::GoalState", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (!I.decodeQueryState(goalState->getState(), qg, pg))
        {
            OMPL_ERROR("%s: goal state is not valid (collision, bounds, or the object not at rest at a placement)",
                       getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (ptc())
            return ob::PlannerStatus::TIMEOUT;

        // the samples include the query's placements: another query needs another graph
        if (I.sampled &&
            (I.startQ != qs || I.goalQ != qg || !identicalPlacement(I.startP, ps) || !identicalPlacement(I.goalP, pg)))
            I.resetGraph();
        if (!I.sampled)
            I.sample(qs, ps, qg, pg);

        ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
        ManipulationPath path;
        bool solved = false;
        if (I.generateNodes())
        {
            I.updateProgress();
            while (!ptc())
            {
                const std::vector<int> route = I.shortestRoute();
                if (route.empty())
                {
                    OMPL_INFORM("%s: no route of untested or valid edges is left: the finite graph is exhausted",
                                getName().c_str());
                    status = ob::PlannerStatus::ABORT;
                    break;
                }
                // evaluate the route's unknown edges in order until one fails; the costs of the evaluated edges
                // change (path length, or invalid), so the route is accepted only when the search returns it with
                // every edge already known valid
                bool allKnownValid = true, interrupted = false;
                for (std::size_t i = 0; i + 1 < route.size(); ++i)
                {
                    if (I.known(route[i], route[i + 1]) == Impl::EdgeState::Valid)
                        continue;
                    allKnownValid = false;
                    const Impl::EdgeState e = I.evaluate(route[i], route[i + 1]);
                    if (e == Impl::EdgeState::Unknown)
                        interrupted = true;
                    if (e != Impl::EdgeState::Valid)
                        break;
                }
                if (interrupted)
                    break;
                if (allKnownValid && I.buildSolution(route, path))
                {
                    solved = true;
                    break;
                }
            }
        }

        ManipulationStatistics st;
        st.nodes = I.numNodes.load();
        st.components = I.numComponents.load();
        st.manipulationPaths = I.numValidEdges.load();
        st.timeCGCP = I.timeCGCP.load();
        st.timeTransit = I.timeTransit.load();
        st.timeTransfer = I.timeTransfer.load();
        if (solved)
        {
            I.solution = std::move(path);
            st.regrasps = I.solution.numRegrasps();
            st.pathSegments = static_cast<unsigned int>(I.solution.segments.size());
            pdef_->addSolutionPath(toPathGeometric(si_, I.solution), false, 0.0, getName());
            status = ob::PlannerStatus::EXACT_SOLUTION;
        }
        st.timeTotal = ompl::time::seconds(ompl::time::now() - t0);
        I.solution.info["planner"] = getName();
        I.solution.info["k"] = std::to_string(I.k);
        I.solution.info["nodes"] = std::to_string(st.nodes);
        I.solution.info["components"] = std::to_string(st.components);
        I.solution.info["manipulation paths"] = std::to_string(st.manipulationPaths);
        I.solution.info["time"] = std::to_string(st.timeTotal);
        {
            std::lock_guard<std::mutex> lock(I.statsMutex);
            I.stats = st;
        }
        OMPL_INFORM("%s: %s after %.3f s: %u nodes, %u components, %u valid edges", getName().c_str(),
                    statusString(status).c_str(), st.timeTotal, st.nodes, st.components, st.manipulationPaths);
        return status;
    }

    void FiniteManipulationPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        const Impl &I = *impl_;
        I.freeDataStates();
        const std::vector<int> label = I.componentLabels();
        std::vector<ob::State *> states(I.nodes.size());
        for (std::size_t i = 0; i < I.nodes.size(); ++i)
        {
            states[i] = si_->allocState();
            I.space->setAtRest(states[i], I.nodes[i].q, I.placements[I.nodes[i].placement]);
            I.dataStates.push_back(states[i]);
            const ob::PlannerDataVertex v(states[i], label[i]);
            if (i == 0)
                data.addStartVertex(v);
            else if (i == 1)
                data.addGoalVertex(v);
            else
                data.addVertex(v);
        }
        for (const auto &e : I.edges)
        {
            if (e.second.state != Impl::EdgeState::Valid)
                continue;
            const int a = e.first.first, b = e.first.second;
            const ManipulationEdgeKind kind =
                I.isTransit(a, b) ? ManipulationEdgeKind::Transit : ManipulationEdgeKind::Transfer;
            data.addEdge(ob::PlannerDataVertex(states[a], label[a]), ob::PlannerDataVertex(states[b], label[b]),
                         ManipulationGraphEdge(kind), ob::Cost(e.second.length));
        }
    }

    const ManipulationPath &FiniteManipulationPlanner::manipulationPath() const
    {
        return impl_->solution;
    }

    ManipulationStatistics FiniteManipulationPlanner::statistics() const
    {
        std::lock_guard<std::mutex> lock(impl_->statsMutex);
        return impl_->stats;
    }

    std::size_t FiniteManipulationPlanner::numSampledGrasps() const
    {
        return impl_->grasps.size();
    }

    std::size_t FiniteManipulationPlanner::numSampledPlacements() const
    {
        return impl_->placements.size();
    }

    const ManipulationContext::ConstPtr &FiniteManipulationPlanner::context() const
    {
        return impl_->ctx;
    }

    void FiniteManipulationPlanner::postRunEvent(const ob::PlannerPtr &planner,
                                                 ompl::tools::Benchmark::RunProperties &run)
    {
        const auto *fp = dynamic_cast<const FiniteManipulationPlanner *>(planner.get());
        if (fp == nullptr)
            return;
        const ManipulationStatistics st = fp->statistics();
        run["nodes INTEGER"] = std::to_string(st.nodes);
        run["components INTEGER"] = std::to_string(st.components);
        run["manipulation paths INTEGER"] = std::to_string(st.manipulationPaths);
        run["regrasps INTEGER"] = std::to_string(st.regrasps);
        run["time cgcp REAL"] = std::to_string(st.timeCGCP);
        run["time transit REAL"] = std::to_string(st.timeTransit);
        run["time transfer REAL"] = std::to_string(st.timeTransfer);
        run["path segments INTEGER"] = std::to_string(st.pathSegments);
    }
}  // namespace ompl_manip
