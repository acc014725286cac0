// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ManipulationPlanner.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <thread>

#include "ompl_manip/path/PathValidator.h"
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
        /** Parameters that select a sub-planner (and so declare its "<name>." parameters): set before the others. */
        bool selectsSubPlanner(const std::string &param)
        {
            return param == "transit_planner" || param == "transfer_planner";
        }

        double jointLength(const std::vector<Eigen::VectorXd> &w)
        {
            double l = 0.0;
            for (std::size_t i = 1; i < w.size(); ++i)
                l += (w[i] - w[i - 1]).norm();
            return l;
        }

        double segmentsLength(const std::vector<PathSegment> &s)
        {
            double l = 0.0;
            for (const PathSegment &x : s)
                l += jointLength(x.waypoints);
            return l;
        }

        PathSegment transitSegment(const Placement &p, std::vector<Eigen::VectorXd> w)
        {
            PathSegment s;
            s.kind = PathSegment::Kind::Transit;
            s.placement = p;
            s.waypoints = std::move(w);
            return s;
        }

        PathSegment transferSegment(const Grasp &g, std::vector<Eigen::VectorXd> w)
        {
            PathSegment s;
            s.kind = PathSegment::Kind::Transfer;
            s.grasp = g;
            s.waypoints = std::move(w);
            return s;
        }

        bool sameGrasp(const Grasp &a, const Grasp &b)
        {
            return a.graspClass == b.graspClass && a.params.size() == b.params.size() &&
                   (a.params.size() == 0 || (a.params - b.params).cwiseAbs().maxCoeff() <= 1e-12);
        }

        bool samePlacement(const Placement &a, const Placement &b)
        {
            return a.region == b.region && std::abs(a.x - b.x) <= 1e-12 && std::abs(a.y - b.y) <= 1e-12 &&
                   std::abs(a.theta - b.theta) <= 1e-12;
        }

        /** Segments from b to a given segments from a to b. */
        std::vector<PathSegment> reversed(std::vector<PathSegment> s)
        {
            std::reverse(s.begin(), s.end());
            for (PathSegment &x : s)
                std::reverse(x.waypoints.begin(), x.waypoints.end());
            return s;
        }

        class ScopedTimer
        {
        public:
            explicit ScopedTimer(std::atomic<double> &acc) : acc_(acc), t0_(ompl::time::now())
            {
            }
            ~ScopedTimer()
            {
                const double dt = ompl::time::seconds(ompl::time::now() - t0_);
                double cur = acc_.load();
                while (!acc_.compare_exchange_weak(cur, cur + dt))
                {
                }
            }

        private:
            std::atomic<double> &acc_;
            ompl::time::point t0_;
        };
    }  // namespace

    struct ManipulationPlanner::Impl
    {
        ManipulationPlanner *owner{nullptr};
        ManipulationProblem::ConstPtr problem;
        ManipulationContext::ConstPtr ctx;
        const ManipulationStateSpace *space{nullptr};
        std::unique_ptr<ompl::RNG> rng;
        ManipulationGraph graph;
        bool graphInitialized{false};
        int startNode{-1}, goalNode{-1};
        std::vector<std::vector<CGCPSpace::Ptr>> pairSpaces;  // [class][region], null if degenerate
        std::unique_ptr<SubQuerySolver> transit, transfer;
        // one budget per kind: transits (a mobile base driving around) may need far more time than transfers
        // (pooled while one kind has too few successes)
        std::shared_ptr<SubQueryBudget> pooledBudget{std::make_shared<SubQueryBudget>()},
            transitBudget{std::make_shared<SubQueryBudget>()}, transferBudget{std::make_shared<SubQueryBudget>()};
        std::array<SubQueryBudget *, 3> budgets() const
        {
            return {{pooledBudget.get(), transitBudget.get(), transferBudget.get()}};
        }
        ManipulationPath solution;
        const ob::PlannerTerminationCondition *ptc{nullptr};

        // parameters
        unsigned int maxNtry{500};
        unsigned int maxNodes{300};
        double inGnPBias{0.5};
        double regraspRatio{0.8};
        double existingNodeRatio{0.5};
        unsigned int ikRetries{10};
        double simplifyTime{0.05};
        double geodesicStep{0.05};
        bool useVisibility{true};
        bool lazyTransits{true};
        unsigned int removalQueries{4};
        bool expandInCGCP{true};
        bool removeUnneededRegrasps{true};
        unsigned int linkCandidates{4};
        unsigned int transferCandidates{1};
        unsigned int transferComponents{3};
        // node pairs LINKED_OUT_OF_GnP has tried (a failed pair is not tried again)
        std::set<std::pair<int, int>> triedPairs;
        unsigned int queryNodes{4};
        double regraspCost{5.0};
        // collision-checking steps (rad/m): exploration (sub-queries, CG∩CP links) at the coarse one, the solution
        // (its edges, the refinement, the regrasp removal's result and the shortcuts) re-checked and repaired at the
        // fine one
        double exploreResolution{0.02};
        double finalResolution{0.001};
        double ikSeedRatio{0.5};
        double nearSampleRatio{0.3};
        double frontierRatio{0.8};
        double axisWalkRatio{0.5};
        bool keepFrontierRegrasps{true};
        double nearSampleStd{0.05};
        bool adaptiveStrategy{true};
        // per strategy (in G∩P, regrasping, transfer): successes and cost on this graph, for adaptive_strategy
        // cost: one per try plus one per sub-query that needed the planner (the straight line failed)
        std::array<unsigned int, 3> strategySuccesses{{0, 0, 0}}, strategyCost{{0, 0, 0}};

        // progress and statistics
        std::atomic<unsigned int> nodes{0}, components{0}, manipulationPaths{0};
        std::atomic<double> timeCGCP{0.0}, timeTransit{0.0}, timeTransfer{0.0};
        // threads > 1: the other racers (created at the first racing solve(), cleared with this planner)
        unsigned int threads{1};
        std::vector<std::unique_ptr<ManipulationSetup>> racers;
        mutable std::mutex statsMutex;
        ManipulationStatistics stats;
        std::vector<ob::State *> dataStates;

        void updateProgress()
        {
            nodes = static_cast<unsigned int>(graph.numNodes());
            components = static_cast<unsigned int>(graph.numComponents());
            manipulationPaths = static_cast<unsigned int>(graph.countEdges(ManipulationEdgeKind::Transit) +
                                                          graph.countEdges(ManipulationEdgeKind::Transfer) +
                                                          graph.countEdges(ManipulationEdgeKind::TransitTransfer));
        }

        bool stop() const
        {
            return ptc != nullptr && (*ptc)();
        }

        const CGCPSpace *pairSpace(int cls, int region) const
        {
            return pairSpaces[cls][region].get();
        }

        Eigen::VectorXd pack(const ManipulationNode &n) const
        {
            return pairSpace(n.grasp.graspClass, n.placement.region)->pack(n.q, n.grasp, n.placement);
        }

        // ------------------------------------------------------------------------------------------------
        // Node generation

        /** NEW_NODE (Figure 5): random region and placement (unless \e fixedPlacement), random class and grasp
            parameters, IK seeded by \e seed then random configurations, then a CG∩CP projection; the node must be
            valid in CG∩CP (bounds, object at rest, no collision). */
        bool newNode(ManipulationNode &out, const Placement *fixedPlacement = nullptr,
                     const Eigen::VectorXd *seed = nullptr)
        {
            ScopedTimer timer(timeCGCP);
            KinematicsData &kd = ctx->data().kinematics;
            Eigen::VectorXd q;
            for (unsigned int attempt = 0; attempt < ikRetries && !stop(); ++attempt)
            {
                Eigen::VectorXd s;
                bool seeded = attempt == 0 && seed != nullptr;
                if (seeded)
                    s = *seed;
                Placement p;
                if (fixedPlacement != nullptr)
                    p = *fixedPlacement;
                else if (!seeded && placementNearComponent(p, s))
                    seeded = true;
                else
                    p = ctx->samplePlacement(*rng);
                const Grasp g = ctx->sampleGrasp(*rng);
                const CGCPSpace *sp = pairSpace(g.graspClass, p.region);
                if (sp == nullptr)
                    continue;
                if (!seeded && !nearestPairSeed(*sp, g, p, s))
                    s = ctx->sampleConfiguration(*rng);
                if (!ctx->ik().solve(ctx->graspTarget(p, g), s, *rng, kd, q))
                    continue;
                // IK satisfies the pose up to its tolerance: refine with the grasp and placement fixed so that
                // the node has exactly its sampled placement (start/goal placements must stay exact)
                Eigen::VectorXd x = sp->pack(q, g, p);
                if (!sp->constraint()->projectJoints(x) || !sp->isValid(x))
                    continue;
                out.kind = ManipulationNode::Kind::CGCP;
                sp->unpack(x, out.q, out.grasp, out.placement);
                return true;
            }
            return false;
        }

        /** A fresh RNG (seeded by OMPL's seed sequence), also drawn by the sub-query budget. */
        void resetRng()
        {
            rng = std::make_unique<ompl::RNG>();
            transit->setBudget(transitBudget, rng.get());
            transfer->setBudget(transferBudget, rng.get());
        }

        /** A CG∩CP node drawn uniformly in a component drawn uniformly among those with CG∩CP nodes; -1 if none. */
        int nodeOfRandomComponent()
        {
            std::map<int, std::vector<int>> byComponent;
            for (std::size_t i = 0; i < graph.numNodes(); ++i)
                if (graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                    byComponent[graph.component(static_cast<int>(i))].push_back(static_cast<int>(i));
            if (byComponent.empty())
                return -1;
            auto it = byComponent.begin();
            std::advance(it, rng->uniformInt(0, static_cast<int>(byComponent.size()) - 1));
            return it->second[rng->uniformInt(0, static_cast<int>(it->second.size()) - 1)];
        }

        /** With probability near_sample_ratio: a component drawn uniformly (so that a small one, e.g. around a
            start placement in a narrow place, gets as many samples as a big one), a node drawn uniformly in it, and
            \e p = its placement moved by a Gaussian step (standard deviation near_sample_std in x and y, the same in
            radians for theta) kept inside its region; \e seed = the node's configuration. False when not drawn. */
        bool placementNearComponent(Placement &p, Eigen::VectorXd &seed)
        {
            if (!(nearSampleRatio > 0.0) || rng->uniform01() >= nearSampleRatio)
                return false;
            const int ni = nodeOfRandomComponent();
            if (ni < 0)
                return false;
            const ManipulationNode &n = graph.node(ni);
            const PlacementRegion &r = problem->placements[n.placement.region];
            p = n.placement;
            p.x = std::clamp(p.x + rng->gaussian(0.0, nearSampleStd), r.xMin, r.xMax);
            p.y = std::clamp(p.y + rng->gaussian(0.0, nearSampleStd), r.yMin, r.yMax);
            p.theta = std::clamp(p.theta + rng->gaussian(0.0, nearSampleStd), r.thetaMin, r.thetaMax);
            seed = n.q;
            return true;
        }

        /** With probability ik_seed_ratio, \e seed = the configuration of the node of the pair (\e g's class,
            \e p's region) nearest to (g, p) in grasp and placement coordinates, so that the IK solution lies on the
            same branch (for a redundant robot: near the same self-motion) as an existing node, where LINKED_IN_GnP's
            geodesics can reach it; random IK seeds give configurations far apart in joint space even for nearly equal
            grasps and placements. False when not drawn or the pair has no node. */
        bool nearestPairSeed(const CGCPSpace &sp, const Grasp &g, const Placement &p, Eigen::VectorXd &seed)
        {
            if (!(ikSeedRatio > 0.0) || rng->uniform01() >= ikSeedRatio)
                return false;
            const std::vector<int> &ids = graph.pairNodes(g.graspClass, p.region);
            if (ids.empty())
                return false;
            const int nq = static_cast<int>(ctx->dimension());
            const Eigen::VectorXd target = sp.pack(Eigen::VectorXd::Zero(nq), g, p).tail(sp.ambientDimension() - nq);
            double best = std::numeric_limits<double>::infinity();
            for (int id : ids)
            {
                const double d = (pack(graph.node(id)).tail(target.size()) - target).norm();
                if (d < best)
                {
                    best = d;
                    seed = graph.node(id).q;
                }
            }
            return true;
        }

        /** Node at placement \e p with grasp \e g (a virtual node of Figure 7, or N2 of SAME_PLACEMENT_NODES),
            IK seeded by \e seed first, then by \e seed2 (if not null), then by random configurations. */
        bool nodeAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed, ManipulationNode &out,
                    const Eigen::VectorXd *seed2 = nullptr)
        {
            ScopedTimer timer(timeCGCP);
            const CGCPSpace *sp = pairSpace(g.graspClass, p.region);
            if (sp == nullptr)
                return false;
            KinematicsData &kd = ctx->data().kinematics;
            Eigen::VectorXd q;
            for (unsigned int attempt = 0; attempt < std::max(1u, ikRetries / 2) && !stop(); ++attempt)
            {
                const Eigen::VectorXd s = attempt == 0                         ? seed
                                          : (attempt == 1 && seed2 != nullptr) ? *seed2
                                                                               : ctx->sampleConfiguration(*rng);
                if (!ctx->ik().solve(ctx->graspTarget(p, g), s, *rng, kd, q))
                    continue;
                Eigen::VectorXd x = sp->pack(q, g, p);
                if (!sp->constraint()->projectJoints(x) || !sp->isValid(x))
                    continue;
                out.kind = ManipulationNode::Kind::CGCP;
                out.q = x.head(ctx->dimension());
                out.grasp = g;
                out.placement = p;
                return true;
            }
            return false;
        }

        // ------------------------------------------------------------------------------------------------
        // CG∩CP links

        /** LINKED_IN_GnP (Figure 5): tries CG∩CP paths from node \e n to the nodes of the same (G_i, P_j) in the
            component \e comp (nearest first, at most link_candidates); on success returns the edge. */
        bool linkedInGnP(const ManipulationNode &n, int comp, ManipulationEdge &edge, int nodeIndex = -1)
        {
            if (!expandInCGCP || n.kind != ManipulationNode::Kind::CGCP)
                return false;
            ScopedTimer timer(timeCGCP);
            const CGCPSpace *sp = pairSpace(n.grasp.graspClass, n.placement.region);
            const Eigen::VectorXd xn = sp->pack(n.q, n.grasp, n.placement);
            std::vector<std::pair<double, int>> cands;
            for (int m : graph.pairNodes(n.grasp.graspClass, n.placement.region))
                if (m != nodeIndex && graph.component(m) == comp)
                    cands.emplace_back((pack(graph.node(m)) - xn).norm(), m);
            std::sort(cands.begin(), cands.end());
            if (cands.size() > linkCandidates)
                cands.resize(linkCandidates);
            for (const auto &c : cands)
            {
                if (stop())
                    return false;
                std::vector<Eigen::VectorXd> geo;
                if (sp->connect(xn, pack(graph.node(c.second)), &geo))
                {
                    edge = cgcpEdge(c.second, std::move(geo));
                    return true;
                }
            }
            return false;
        }

        /** A CG∩CP edge to node \e b along the ambient states \e geo (from the edge's a, set when it is added, to
            b); its length is the joint-space length of the states. */
        ManipulationEdge cgcpEdge(int b, std::vector<Eigen::VectorXd> geo) const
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

        /** Adds node \e n with its \e links (edge.b set, edge.a filled here); returns the node index. */
        int addNodeWithEdges(ManipulationNode n, std::vector<ManipulationEdge> links)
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

        // ------------------------------------------------------------------------------------------------
        // Transit and transfer

        /** TRANSIT_PATH (Figure 6): robot path from \e a to \e b with the object at rest at \e p. */
        bool transitPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                         std::vector<Eigen::VectorXd> &path)
        {
            ScopedTimer timer(timeTransit);
            return transit->solve(a, b, ctx->atRest(p), path, ptc);
        }

        /** Transfer path from \e a to \e b with the object held at \e g. */
        bool transferPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                          std::vector<Eigen::VectorXd> &path)
        {
            ScopedTimer timer(timeTransfer);
            return transfer->solve(a, b, ctx->attached(g), path, ptc);
        }

        /** The transit of an exploration edge from \e a to \e b at \e p (both valid at rest): the straight line if it
            is collision-free; else with lazy_transits a segment of the two ends only, planned when its edge is first
            on a route (\e lazy set; most transits of the exploration are feasible but never on the solution's
            route: MobM, 8 seeds, 380 successful exploration transits of 20 ms on average were 27 % of the run time,
            1 in 13 failed), else a transit sub-query now. False if the sub-query fails. */
        bool explorationTransit(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                                PathSegment &segment, bool &lazy)
        {
            lazy = false;
            std::vector<Eigen::VectorXd> w;
            if (lazyTransits)
            {
                ScopedTimer timer(timeTransit);
                lazy = !transit->straightLine(a, b, ctx->atRest(p), w);
                if (lazy)
                    w = {a, b};
            }
            else if (!transitPath(a, b, p, w))
                return false;
            segment = transitSegment(p, std::move(w));
            return true;
        }

        /** The straight joint-space transfer from \e a to \e b with the object held at \e g, if collision-free. */
        bool straightTransfer(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp &g,
                              std::vector<Eigen::VectorXd> &path)
        {
            ScopedTimer timer(timeTransfer);
            return transfer->straightLine(a, b, ctx->attached(g), path);
        }

        /** Plans the lazy transit of edge \e E (explorationTransit) at the exploration step; false if it fails. */
        bool planLazySegment(ManipulationEdge &E)
        {
            if (E.lazySegment < 0)
                return true;
            const ResolutionScope explore(*ctx, std::max(exploreResolution, finalResolution));
            PathSegment &s = E.segments[static_cast<std::size_t>(E.lazySegment)];
            std::vector<Eigen::VectorXd> w;
            if (!transitPath(s.waypoints.front(), s.waypoints.back(), s.placement, w))
                return false;
            s.waypoints = std::move(w);
            E.lazySegment = -1;
            E.length = segmentsLength(E.segments);
            return true;
        }

        /** LINKED_OUT_OF_GnP (Figure 7) between nodes \e n and \e m through the virtual nodes
            Nv1 = (p_n, g_m) (transit n -> Nv1, transfer Nv1 -> m) and Nv2 = (p_m, g_n) (transfer n -> Nv2, transit
            Nv2 -> m). Same placement: a transit only; same grasp: a transfer only. */
        bool linkedOutOfGnPPair(const ManipulationNode &n, const ManipulationNode &m, std::vector<PathSegment> &segs,
                                int &lazySegment)
        {
            segs.clear();
            lazySegment = -1;
            std::vector<Eigen::VectorXd> p1, p2;
            PathSegment t;
            bool lazy = false;
            if (samePlacement(n.placement, m.placement))
            {
                if (!explorationTransit(n.q, m.q, n.placement, t, lazy))
                    return false;
                segs.push_back(std::move(t));
                lazySegment = lazy ? 0 : -1;
                return true;
            }
            if (n.kind == ManipulationNode::Kind::CGCP && m.kind == ManipulationNode::Kind::CGCP &&
                sameGrasp(n.grasp, m.grasp))
            {
                if (!transferPath(n.q, m.q, n.grasp, p1))
                    return false;
                segs.push_back(transferSegment(n.grasp, p1));
                return true;
            }
            if (n.kind != ManipulationNode::Kind::CGCP || m.kind != ManipulationNode::Kind::CGCP)
                return false;
            ManipulationNode v;
            // transit N -> Nv1 then transfer Nv1 -> Nij; Nv1 holds Nij's grasp: IK seeded by Nij first (a short
            // transfer, the free robot makes the long way), then by N. The transfer is planned first: it is the
            // sub-query that usually fails (the object cannot be carried across; MobM: 2 of 3 transfers fail, 1 of 5
            // transits), and a transit planned before a failing transfer is wasted.
            if (!stop() && nodeAt(n.placement, m.grasp, m.q, v, &n.q) && transferPath(v.q, m.q, m.grasp, p2) &&
                explorationTransit(n.q, v.q, n.placement, t, lazy))
            {
                segs.push_back(std::move(t));
                segs.push_back(transferSegment(m.grasp, p2));
                lazySegment = lazy ? 0 : -1;
                return true;
            }
            // transfer N -> Nv2 then transit Nv2 -> Nij; Nv2 holds N's grasp: seeded by N first
            if (!stop() && nodeAt(m.placement, n.grasp, n.q, v, &m.q) && transferPath(n.q, v.q, n.grasp, p1) &&
                explorationTransit(v.q, m.q, m.placement, t, lazy))
            {
                segs.push_back(transferSegment(n.grasp, p1));
                segs.push_back(std::move(t));
                lazySegment = lazy ? 1 : -1;
                return true;
            }
            return false;
        }

        /** Distance between the object's positions at the placements of nodes \e a and \e b (m). */
        double objectDistance(int a, int b) const
        {
            return (problem->objectPose(graph.node(a).placement).translation() -
                    problem->objectPose(graph.node(b).placement).translation())
                .norm();
        }

        /** Candidates of LINKED_OUT_OF_GnP from node \e n into component \e comp: its CG∩CP nodes not yet tried with
            \e n, nearest object position first, at most transfer_candidates. */
        std::vector<int> transferCandidatesOf(int n, int comp) const
        {
            std::vector<std::pair<double, int>> c;
            for (std::size_t m = 0; m < graph.numNodes(); ++m)
            {
                const int mi = static_cast<int>(m);
                if (graph.component(mi) == comp && graph.node(mi).kind == ManipulationNode::Kind::CGCP &&
                    triedPairs.count(std::minmax(n, mi)) == 0)
                    c.emplace_back(objectDistance(n, mi), mi);
            }
            std::sort(c.begin(), c.end());
            std::vector<int> out;
            for (std::size_t i = 0; i < c.size() && i < transferCandidates; ++i)
                out.push_back(c[i].second);
            return out;
        }

        /** LINKED_OUT_OF_GnP (Figure 7): tries the nodes \e cands (of one component) until one is linked to \e n by
            transfer/transit paths. A pair that failed once is not tried again on this graph. */
        bool linkedOutOfGnP(int n, const std::vector<int> &cands, ManipulationEdge &edge)
        {
            for (int m : cands)
            {
                if (stop())
                    return false;
                triedPairs.insert(std::minmax(n, m));
                std::vector<PathSegment> segs;
                int lazySegment = -1;
                if (linkedOutOfGnPPair(graph.node(n), graph.node(m), segs, lazySegment))
                {
                    edge = ManipulationEdge();
                    edge.a = n;
                    edge.b = m;
                    edge.kind = segs.size() == 1
                                    ? (segs[0].kind == PathSegment::Kind::Transit ? ManipulationEdgeKind::Transit
                                                                                  : ManipulationEdgeKind::Transfer)
                                    : ManipulationEdgeKind::TransitTransfer;
                    edge.length = segmentsLength(segs);
                    // a transit between two grasping nodes is a regrasp (a transfer alone is not)
                    edge.regrasps = edge.kind == ManipulationEdgeKind::Transfer ? 0 : 1;
                    edge.segments = std::move(segs);
                    edge.lazySegment = lazySegment;
                    return true;
                }
            }
            return false;
        }

        std::vector<int> componentsSnapshot() const
        {
            return graph.components();
        }

        /** A random existing CG∩CP node, -1 if none. */
        int existingNode()
        {
            std::vector<int> ids;
            for (std::size_t i = 0; i < graph.numNodes(); ++i)
                if (graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                    ids.push_back(static_cast<int>(i));
            if (ids.empty())
                return -1;
            return ids[rng->uniformInt(0, static_cast<int>(ids.size()) - 1)];
        }

        // ------------------------------------------------------------------------------------------------
        // Expansion strategies (Figures 4-7)

        /** EXPAND_IN_GnP (Figure 5): NEW_NODE, LINKED_IN_GnP to every component, visibility rule: keep N if it
            links none or several components (then merged). */
        bool expandInGnP()
        {
            if (graph.numNodes() >= maxNodes)
                return false;
            ManipulationNode n;
            if (!newNode(n))
                return false;
            std::vector<ManipulationEdge> links;
            for (int comp : componentsSnapshot())
            {
                if (stop())
                    return false;
                ManipulationEdge e;
                if (linkedInGnP(n, comp, e))
                    links.push_back(std::move(e));
            }
            if (useVisibility && links.size() == 1)
                return false;
            addNodeWithEdges(std::move(n), std::move(links));
            return true;
        }

        /** Frontier of a component in CG∩CP: from a random existing node, walks the geodesic towards a random
            ambient point (CGCPSpace::extend) as far as it stays valid; \e n1 is the last state reached (at least
            one geodesic step away) and \e edge the CG∩CP path to it from the node (edge.b = the node). Such a
            state lies where the node's component ends in that direction (e.g. the bar slid as far out of the cage
            as the jaws allow), which is where a regrasp is needed. */
        bool frontierNode(ManipulationNode &n1, ManipulationEdge &edge)
        {
            const int from = nodeOfRandomComponent();
            if (from < 0 || !expandInCGCP)
                return false;
            ScopedTimer timer(timeCGCP);
            const ManipulationNode &nf = graph.node(from);
            const CGCPSpace *sp = pairSpace(nf.grasp.graspClass, nf.placement.region);
            const Eigen::VectorXd x0 = sp->pack(nf.q, nf.grasp, nf.placement);
            // towards a random grasp and placement with the node's joints: the projection moves the joints only as
            // the object requires (random joints would mostly walk the arm into the nearest obstacle)
            // or (axis_walk_ratio) towards the node's own state with one grasp or placement coordinate redrawn: a
            // walk that moves the object (or the grasp) in one direction only, e.g. the bar slid along the cage,
            // where a random direction would soon turn it into a wall
            Eigen::VectorXd target;
            const int nq = static_cast<int>(ctx->dimension());
            const int dim = static_cast<int>(sp->ambientDimension());
            if (rng->uniform01() < axisWalkRatio && dim > nq)
            {
                target = x0;
                const int i = rng->uniformInt(nq, dim - 1);
                target[i] = sp->sampleCoordinate(i, *rng);
            }
            else
            {
                target = sp->sampleAmbient(*rng);
                target.head(nq) = nf.q;
            }
            std::vector<Eigen::VectorXd> geo;
            sp->extend(x0, target, geo);
            if (geo.size() < 2 || !sp->isValid(geo.back()))
                return false;
            n1.kind = ManipulationNode::Kind::CGCP;
            sp->unpack(geo.back(), n1.q, n1.grasp, n1.placement);
            std::reverse(geo.begin(), geo.end());  // the edge goes from N1 (edge.a, set when added) to the node
            edge = cgcpEdge(from, std::move(geo));
            return true;
        }

        /** SAME_PLACEMENT_NODES (Figure 6): N1 is an existing node (probability existing_node_ratio; half of these
            draws take instead a frontier state reached from an existing node along CG∩CP, see frontierNode()) or a
            new node at a new placement; N2 has the same placement and a random grasp (any class). \e n1Links: the
            edges N1 gets when it is added (its CG∩CP path to the node it was reached from, or LINKED_IN_GnP links of
            a new node). */
        bool sameplacementNodes(int &n1Index, ManipulationNode &n1, ManipulationNode &n2,
                                std::vector<ManipulationEdge> &n1Links, bool &frontier)
        {
            n1Index = -1;
            frontier = false;
            n1Links.clear();
            const double u = rng->uniform01();
            bool haveN1 = false;
            if (u < existingNodeRatio * (1.0 - frontierRatio))
            {
                n1Index = existingNode();
                if (n1Index >= 0)
                {
                    n1 = graph.node(n1Index);
                    haveN1 = true;
                }
            }
            else if (u < existingNodeRatio && graph.numNodes() + 2 <= maxNodes)
            {
                ManipulationEdge e;
                if (frontierNode(n1, e))
                {
                    n1Links.push_back(std::move(e));
                    haveN1 = true;
                    frontier = true;
                }
            }
            if (!haveN1)
            {
                if (graph.numNodes() + 2 > maxNodes || !newNode(n1))
                    return false;
                for (int comp : componentsSnapshot())
                {
                    if (stop())
                        return false;
                    ManipulationEdge e;
                    if (linkedInGnP(n1, comp, e))
                        n1Links.push_back(std::move(e));
                }
            }
            if (graph.numNodes() + (n1Index >= 0 ? 1 : 2) > maxNodes)
                return false;
            for (unsigned int attempt = 0; attempt < std::max(1u, ikRetries / 2) && !stop(); ++attempt)
            {
                const Grasp g = ctx->sampleGrasp(*rng);
                if (nodeAt(n1.placement, g, n1.q, n2))
                    return true;
            }
            return false;
        }

        /** REGRASP_IN_GnP (Figure 6): whether N1 and N2 (same placement) are linked by a CG∩CP path (its ambient
            states from N1 to N2 in \e path, if given). */
        bool regraspInGnP(const ManipulationNode &n1, const ManipulationNode &n2,
                          std::vector<Eigen::VectorXd> *path = nullptr)
        {
            if (!expandInCGCP || n1.grasp.graspClass != n2.grasp.graspClass)
                return false;
            ScopedTimer timer(timeCGCP);
            const CGCPSpace *sp = pairSpace(n1.grasp.graspClass, n1.placement.region);
            return sp->connect(sp->pack(n1.q, n1.grasp, n1.placement), sp->pack(n2.q, n2.grasp, n2.placement), path);
        }

        /** EXPAND_USING_REGRASPING (Figure 6). */
        bool expandUsingRegrasping()
        {
            int n1Index;
            ManipulationNode n1, n2;
            std::vector<ManipulationEdge> n1Links;
            bool n1IsFrontier = false;
            if (!sameplacementNodes(n1Index, n1, n2, n1Links, n1IsFrontier))
                return false;
            const bool keepFrontier = n1IsFrontier && keepFrontierRegrasps;
            std::vector<Eigen::VectorXd> geo;
            if (regraspInGnP(n1, n2, keepFrontier ? &geo : nullptr))
            {
                if (!keepFrontier)
                    return false;
                // no regrasp is needed between them, but the frontier state is kept with N2 (linked along CG∩CP):
                // its component now reaches further (in the cage: the bar slid further out, the gripper elsewhere
                // in the slot), and the next walks continue from there
                const int i1 = addNodeWithEdges(n1, std::move(n1Links));
                std::reverse(geo.begin(), geo.end());
                std::vector<ManipulationEdge> e;
                e.push_back(cgcpEdge(i1, std::move(geo)));
                addNodeWithEdges(n2, std::move(e));
                return true;
            }
            // N1's component(s): its own if it is an existing node, else those its links reach
            std::set<int> ownComps;
            if (n1Index >= 0)
                ownComps.insert(graph.component(n1Index));
            for (const ManipulationEdge &e : n1Links)
                ownComps.insert(graph.component(e.b));
            std::vector<ManipulationEdge> links;
            for (int comp : componentsSnapshot())
            {
                if (stop())
                    return false;
                if (ownComps.count(comp) > 0)
                    continue;
                ManipulationEdge e;
                if (linkedInGnP(n2, comp, e))
                    links.push_back(std::move(e));
            }
            // Figure 6 keeps N1 and N2 only if N2 links another component; a regrasp at a frontier state is kept
            // without one too: it extends its component with a grasp that reaches further (in the cage: the end of
            // the bar that came out), from which later expansions continue
            if (links.empty() && !(n1IsFrontier && keepFrontierRegrasps))
                return false;
            // the transit (a sub-query, milliseconds to the whole budget) only for a regrasp that is kept; the links
            // above are CG∩CP geodesics (tens of microseconds each)
            PathSegment transitSeg;
            bool lazy = false;
            if (!explorationTransit(n1.q, n2.q, n1.placement, transitSeg, lazy))
                return false;
            const int i1 = n1Index >= 0 ? n1Index : addNodeWithEdges(n1, std::move(n1Links));
            const int i2 = addNodeWithEdges(n2, std::move(links));
            ManipulationEdge t;
            t.a = i1;
            t.b = i2;
            t.kind = ManipulationEdgeKind::Transit;
            t.regrasps = 1;
            t.lazySegment = lazy ? 0 : -1;
            t.segments.push_back(std::move(transitSeg));
            t.length = segmentsLength(t.segments);
            graph.addEdge(std::move(t));
            updateProgress();
            return true;
        }

        /** EXPAND_USING_TRANSFER (Figure 7): EXISTING_NODE N, LINKED_OUT_OF_GnP to the other components: those whose
            nearest untried node (object position) is nearest first, at most transfer_components of them (0: all, as
            in the paper). */
        bool expandUsingTransfer()
        {
            const int n = existingNode();
            if (n < 0)
                return false;
            const int own = graph.component(n);
            std::vector<std::pair<double, std::vector<int>>> targets;
            for (int comp : componentsSnapshot())
            {
                if (comp == own)
                    continue;
                std::vector<int> cands = transferCandidatesOf(n, comp);
                if (!cands.empty())
                    targets.emplace_back(objectDistance(n, cands.front()), std::move(cands));
            }
            // the components of the query's start and goal first (a link to them is what the query needs), then
            // the nearest others
            for (auto &t : targets)
                if (graph.connected(t.second.front(), startNode) || graph.connected(t.second.front(), goalNode))
                    t.first = -1.0;
            std::sort(targets.begin(), targets.end());
            if (transferComponents > 0 && targets.size() > transferComponents)
                targets.resize(transferComponents);
            bool linked = false;
            for (const auto &t : targets)
            {
                if (stop())
                    break;
                if (graph.connected(n, t.second.front()))
                    continue;
                ManipulationEdge e;
                if (linkedOutOfGnP(n, t.second, e))
                {
                    graph.addEdge(std::move(e));
                    linked = true;
                }
            }
            updateProgress();
            return linked;
        }

        /** RANDOM_STRATEGY (section 3): 0 = EXPAND_IN_GnP with probability in_gnp_bias * (1 - r) +
            (1 - in_gnp_bias) * r, r = ntry / MAX_NTRY; the rest split by regrasp_ratio between 1 =
            EXPAND_USING_REGRASPING and 2 = EXPAND_USING_TRANSFER. Only 0 while the graph has fewer than 2 nodes;
            never 0 once max_nodes is reached. */
        int randomStrategy(unsigned int ntry)
        {
            std::size_t cgcpNodes = 0;
            for (std::size_t i = 0; i < graph.numNodes(); ++i)
                if (graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                    ++cgcpNodes;
            if (cgcpNodes < 2 && graph.numNodes() < maxNodes)
                return 0;
            const double r = maxNtry > 0 ? static_cast<double>(ntry) / maxNtry : 1.0;
            double pIn = inGnPBias * (1.0 - r) + (1.0 - inGnPBias) * r;
            if (graph.numNodes() >= maxNodes)
                pIn = 0.0;
            const bool regraspPossible = graph.numNodes() + 1 < maxNodes;
            std::array<double, 3> w{{pIn, regraspPossible ? regraspRatio * (1.0 - pIn) : 0.0,
                                     (regraspPossible ? 1.0 - regraspRatio : 1.0) * (1.0 - pIn)}};
            if (adaptiveStrategy)
                // each strategy weighted by its successes per unit of cost on this graph so far (Laplace's rule of
                // succession; cost = tries + sub-queries that needed a planner), so that a strategy that keeps
                // failing expensively (e.g. transfers across an obstacle the object cannot pass, each a full
                // sub-query) is tried less, but never ruled out
                for (std::size_t k = 0; k < 3; ++k)
                    w[k] *= (strategySuccesses[k] + 1.0) / (strategyCost[k] + 2.0);
            const double total = w[0] + w[1] + w[2];
            if (!(total > 0.0))
                return 2;
            const double u = rng->uniform01() * total;
            if (u < w[0])
                return 0;
            if (u < w[0] + w[1])
                return 1;
            return 2;
        }

        /** EXPAND_GRAPH (Figure 4): up to MAX_NTRY random strategies until one expands the graph. */
        bool expandGraph()
        {
            unsigned int ntry = 0;
            bool expanded = false;
            while (ntry < maxNtry && !expanded && !stop())
            {
                const int strategy = randomStrategy(ntry);
                const unsigned int calls0 = transit->plannerCalls() + transfer->plannerCalls();
                switch (strategy)
                {
                    case 0:
                        expanded = expandInGnP();
                        break;
                    case 1:
                        expanded = expandUsingRegrasping();
                        break;
                    default:
                        expanded = expandUsingTransfer();
                        break;
                }
                if (!stop())
                {
                    strategyCost[strategy] += 1 + transit->plannerCalls() + transfer->plannerCalls() - calls0;
                    if (expanded)
                        ++strategySuccesses[strategy];
                }
                ++ntry;
            }
            return expanded;
        }

        // ------------------------------------------------------------------------------------------------
        // Query

        /** Links the query node \e qn (start or goal) by a transit path to a new node at its own placement
            (random grasp, IK seeded by its configuration); that node joins the graph like any node (linked by
            LINKED_IN_GnP to every component, no visibility rule). */
        bool attachQueryNode(int qn)
        {
            std::size_t attached = graph.incident(qn).size();
            if (attached >= queryNodes || graph.numNodes() >= maxNodes)
                return false;
            const ManipulationNode query = graph.node(qn);
            ManipulationNode n;
            if (!newNode(n, &query.placement, &query.q))
                return false;
            std::vector<Eigen::VectorXd> path;
            if (!transitPath(query.q, n.q, query.placement, path))
                return false;
            std::vector<ManipulationEdge> links;
            for (int comp : componentsSnapshot())
            {
                if (stop())
                    return false;
                ManipulationEdge e;
                if (linkedInGnP(n, comp, e))
                    links.push_back(std::move(e));
            }
            const int id = addNodeWithEdges(std::move(n), std::move(links));
            ManipulationEdge t;
            t.a = qn;
            t.b = id;
            t.kind = ManipulationEdgeKind::Transit;
            t.segments.push_back(transitSegment(query.placement, path));
            t.length = segmentsLength(t.segments);
            graph.addEdge(std::move(t));
            updateProgress();
            return true;
        }

        /** Refines a CG∩CP edge (ambient states \e X of pair \e sp) into alternating transfer (grasp fixed,
            placement moves) and transit (placement fixed, grasp moves) pieces: greedily carries the object with the
            current grasp along the edge's placements as far as valid, then regrasps at the last placement; falls back
            to one transit + one transfer per geodesic step. Returns false if a step cannot be made valid. */
        bool refineCGCP(const CGCPSpace &sp, std::vector<Eigen::VectorXd> X, std::vector<PathSegment> &out)
        {
            const CollisionWorld &cw = ctx->collision();
            const double res = ctx->resolution();
            const int nq = static_cast<int>(ctx->dimension());
            auto fixJoints = [&](const Eigen::VectorXd &seed, const Grasp &gg, const Placement &pp, Eigen::VectorXd &qq)
            {
                Eigen::VectorXd x = sp.pack(seed, gg, pp);
                if (!sp.constraint()->projectJoints(x))
                    return false;
                qq = x.head(nq);
                return true;
            };
            struct Sample
            {
                Eigen::VectorXd q;
                Grasp g;
                Placement p;
            };
            auto at = [&](std::size_t k)
            {
                Sample s;
                sp.unpack(X[k], s.q, s.g, s.p);
                return s;
            };
            unsigned int insertions = 0;
            std::size_t i = 0;
            while (i + 1 < X.size())
            {
                if (stop())
                    return false;
                const Sample si = at(i);
                const ObjectState held = ctx->attached(si.g);
                // carry the object with the grasp of X[i] along the placements of X[i+1], X[i+2], ...
                std::vector<Eigen::VectorXd> W{si.q};
                std::size_t j = i;
                while (j + 1 < X.size())
                {
                    const Sample sn = at(j + 1);
                    Eigen::VectorXd qn;
                    if (!fixJoints(W.back(), si.g, sn.p, qn))
                    {
                        OMPL_DEBUG("refine: transfer stops at %zu/%zu: no joint solution", j + 1, X.size());
                        break;
                    }
                    if (!ctx->validAttached(qn, si.g))
                    {
                        OMPL_DEBUG("refine: transfer stops at %zu/%zu: invalid held state (bounds %d)", j + 1, X.size(),
                                   int(ctx->withinBounds(qn)));
                        break;
                    }
                    if (!cw.motionValid(ctx->data(), W.back(), qn, held, res))
                    {
                        OMPL_DEBUG("refine: transfer stops at %zu/%zu: motion in collision", j + 1, X.size());
                        break;
                    }
                    W.push_back(qn);
                    ++j;
                }
                bool done = false;
                for (std::size_t k = j; k > i && !done; --k)
                {
                    // release at p_k and move to the geodesic's grasp there: for the longest transfer a transit
                    // sub-query (straight line, then the transit planner), for shorter ones the straight line only
                    const Sample sk = at(k);
                    std::vector<Eigen::VectorXd> release;
                    const bool ok = k == j ? transitPath(W[k - i], sk.q, sk.p, release)
                                           : cw.motionValid(ctx->data(), W[k - i], sk.q, ctx->atRest(sk.p), res);
                    if (ok)
                    {
                        if (release.empty())
                            release = {W[k - i], sk.q};
                        out.push_back(
                            transferSegment(si.g, std::vector<Eigen::VectorXd>(W.begin(), W.begin() + (k - i) + 1)));
                        out.push_back(transitSegment(sk.p, std::move(release)));
                        i = k;
                        done = true;
                    }
                }
                if (done)
                    continue;
                // one step: transit at p_i to grasp g_{i+1}, then transfer to X[i+1]; or the other order
                const Sample sn = at(i + 1);
                Eigen::VectorXd qv;
                if (fixJoints(sn.q, sn.g, si.p, qv) && ctx->validAtRest(qv, si.p) &&
                    cw.motionValid(ctx->data(), si.q, qv, ctx->atRest(si.p), res) &&
                    cw.motionValid(ctx->data(), qv, sn.q, ctx->attached(sn.g), res))
                {
                    out.push_back(transitSegment(si.p, {si.q, qv}));
                    out.push_back(transferSegment(sn.g, {qv, sn.q}));
                    ++i;
                }
                else if (fixJoints(sn.q, si.g, sn.p, qv) && ctx->validAttached(qv, si.g) &&
                         cw.motionValid(ctx->data(), si.q, qv, held, res) &&
                         cw.motionValid(ctx->data(), qv, sn.q, ctx->atRest(sn.p), res))
                {
                    out.push_back(transferSegment(si.g, {si.q, qv}));
                    out.push_back(transitSegment(sn.p, {qv, sn.q}));
                    ++i;
                }
                else
                {
                    // subdivide the geodesic step (midpoint projected onto CG∩CP) and try again
                    Eigen::VectorXd xm = 0.5 * (X[i] + X[i + 1]);
                    if ((X[i + 1] - X[i]).norm() < 1e-4 || ++insertions > 500 || !sp.project(xm) || !sp.isValid(xm))
                    {
                        OMPL_DEBUG("refine: step %zu/%zu cannot be made valid", i, X.size());
                        return false;
                    }
                    X.insert(X.begin() + static_cast<long>(i) + 1, xm);
                }
            }
            return true;
        }

        /** Merges consecutive segments of the same mode (same placement / grasp) and drops zero-length segments
            whose neighbours then merge (or that begin or end the path). */
        static void mergeSegments(std::vector<PathSegment> &segs)
        {
            auto mergeable = [](const PathSegment &a, const PathSegment &b)
            {
                if (a.kind != b.kind)
                    return false;
                return a.kind == PathSegment::Kind::Transit ? samePlacement(a.placement, b.placement)
                                                            : sameGrasp(a.grasp, b.grasp);
            };
            bool changed = true;
            while (changed)
            {
                changed = false;
                std::vector<PathSegment> out;
                for (PathSegment &s : segs)
                {
                    if (!out.empty() && mergeable(out.back(), s))
                    {
                        out.back().waypoints.insert(out.back().waypoints.end(), s.waypoints.begin() + 1,
                                                    s.waypoints.end());
                        changed = true;
                    }
                    else
                        out.push_back(std::move(s));
                }
                segs = std::move(out);
                for (std::size_t k = 0; k < segs.size() && segs.size() > 1; ++k)
                {
                    if (jointLength(segs[k].waypoints) > 0.0)
                        continue;
                    const bool ends = k == 0 || k + 1 == segs.size();
                    // the first and last segments are the transits at the start / goal: keep those
                    if (ends)
                        continue;
                    if (mergeable(segs[k - 1], segs[k + 1]))
                    {
                        segs.erase(segs.begin() + static_cast<long>(k));
                        changed = true;
                        break;
                    }
                }
            }
            // remove consecutive duplicate waypoints inside segments (keeps at least two)
            for (PathSegment &s : segs)
            {
                std::vector<Eigen::VectorXd> w;
                for (const Eigen::VectorXd &q : s.waypoints)
                    if (w.empty() || (q - w.back()).norm() > 0.0)
                        w.push_back(q);
                if (w.size() == 1)
                    w.push_back(w.front());
                s.waypoints = std::move(w);
            }
        }

        /** "Unnecessary regrasps removed": for each transfer A (grasp g_A), tries (furthest first; at most
            4 candidates at which g_A is reachable by IK) to carry the object with g_A directly to the placement of a
            later release transit T and to move from there to T's end: transfer(g_A) + transit replace every segment
            from A to T. The carry is the straight joint-space motion, and a transfer sub-query only for the first
            removal_queries carries of the solution whose straight line is blocked (on Cage such sub-queries nearly
            always failed, each burning its budget: 8 seeds, 8 of 322 succeeded, 10 % of the run time; the UR5's
            carries around the obstacles need them); the release is a transit sub-query. */
        void removeRegrasps(std::vector<PathSegment> &segs)
        {
            unsigned int plannedCarries = 0;
            for (std::size_t a = 0; a < segs.size(); ++a)
            {
                if (segs[a].kind != PathSegment::Kind::Transfer)
                    continue;
                unsigned int tries = 0;
                for (std::size_t t = segs.size() - 1; t > a + 1 && tries < 4; --t)
                {
                    if (stop())
                        return;
                    if (segs[t].kind != PathSegment::Kind::Transit || segs[t - 1].kind != PathSegment::Kind::Transfer)
                        continue;
                    const Grasp gA = segs[a].grasp;
                    const Placement pt = segs[t].placement;
                    ManipulationNode v;
                    std::vector<Eigen::VectorXd> carry, release;
                    // holding g_A at p_t must be possible at all (IK, cheap): placements out of reach with g_A do
                    // not use up one of the few sub-query tries
                    if (!nodeAt(pt, gA, segs[t].waypoints.front(), v))
                        continue;
                    ++tries;
                    const bool carried =
                        straightTransfer(segs[a].waypoints.front(), v.q, gA, carry) ||
                        (plannedCarries++ < removalQueries && transferPath(segs[a].waypoints.front(), v.q, gA, carry));
                    if (!carried || !transitPath(v.q, segs[t].waypoints.back(), pt, release))
                        continue;
                    std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(a));
                    out.push_back(transferSegment(gA, std::move(carry)));
                    out.push_back(transitSegment(pt, std::move(release)));
                    out.insert(out.end(), segs.begin() + static_cast<long>(t) + 1, segs.end());
                    segs = std::move(out);
                    break;
                }
            }
            mergeSegments(segs);
        }

        /** Sets the context's collision-checking resolution for the scope of the object. */
        class ResolutionScope
        {
        public:
            ResolutionScope(const ManipulationContext &c, double r) : c_(c), saved_(c.resolution())
            {
                c_.setResolution(r);
            }
            ~ResolutionScope()
            {
                c_.setResolution(saved_);
            }

        private:
            const ManipulationContext &c_;
            double saved_;
        };

        /** Queries of the two sub-query solvers without full-budget draws for the scope of the object. */
        class NoFullDrawsScope
        {
        public:
            NoFullDrawsScope(SubQuerySolver &a, SubQuerySolver &b) : a_(a), b_(b)
            {
                a_.setFullDraws(false);
                b_.setFullDraws(false);
            }
            ~NoFullDrawsScope()
            {
                a_.setFullDraws(true);
                b_.setFullDraws(true);
            }

        private:
            SubQuerySolver &a_, &b_;
        };

        /** Re-checks \e s at the current (fine) resolution and repairs each motion that fails it by a sub-query
            between its two waypoints (the exploration checked it at a coarser step, so a grazing contact may have
            been stepped over). False if a waypoint is out of bounds or in collision, or a repair fails. */
        bool verifyAndRepair(PathSegment &s)
        {
            const bool transitMode = s.kind == PathSegment::Kind::Transit;
            const ObjectState obj = transitMode ? ctx->atRest(s.placement) : ctx->attached(s.grasp);
            std::vector<Eigen::VectorXd> out{s.waypoints.front()};
            if (!ctx->withinBounds(out.front()))
                return false;
            for (std::size_t i = 1; i < s.waypoints.size(); ++i)
            {
                if (stop() || !ctx->withinBounds(s.waypoints[i]))
                    return false;
                if (solutionMotionValid(out.back(), s.waypoints[i], obj))
                {
                    out.push_back(s.waypoints[i]);
                    continue;
                }
                std::vector<Eigen::VectorXd> detour;
                const bool ok = transitMode ? transitPath(out.back(), s.waypoints[i], s.placement, detour)
                                            : transferPath(out.back(), s.waypoints[i], s.grasp, detour);
                if (!ok)
                    return false;
                for (std::size_t k = 1; k < detour.size(); ++k)
                    if (!solutionMotionValid(detour[k - 1], detour[k], obj))
                        return false;
                out.insert(out.end(), detour.begin() + 1, detour.end());
            }
            s.waypoints = std::move(out);
            return true;
        }

        /** Every waypoint within bounds and every motion collision-free in the segment's mode. */
        bool verifySegment(const PathSegment &s) const
        {
            const ObjectState obj =
                s.kind == PathSegment::Kind::Transit ? ctx->atRest(s.placement) : ctx->attached(s.grasp);
            for (std::size_t i = 0; i < s.waypoints.size(); ++i)
            {
                if (!ctx->withinBounds(s.waypoints[i]))
                    return false;
                if (i > 0 && !solutionMotionValid(s.waypoints[i - 1], s.waypoints[i], obj))
                    return false;
            }
            return true;
        }

        /** A motion of the solution: collision-free at the current (fine) resolution and on the sample grid of the
            independent validator's default resolution (PathValidatorOptions::resolution). Sampled checks at two
            steps find different grazing contacts (a sliver of collision narrower than the step between samples);
            checking the validator's own grid too means a path this planner returns passes the validator's default
            check, and the fine grid keeps the slivers that either can miss small. */
        bool solutionMotionValid(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &obj) const
        {
            const CollisionWorld &cw = ctx->collision();
            const double validatorStep = PathValidatorOptions().resolution;
            return cw.motionValid(ctx->data(), a, b, obj, ctx->resolution()) &&
                   (ctx->resolution() >= validatorStep || cw.motionValid(ctx->data(), a, b, obj, validatorStep));
        }

        /** Builds the manipulation path along \e edges from \e from; false (and \e badEdge set) when a CG∩CP edge
            cannot be refined. */
        bool buildSolution(int from, const std::vector<int> &edges, ManipulationPath &path, int &badEdge)
        {
            const ResolutionScope fine(*ctx, finalResolution);
            std::vector<PathSegment> segs;
            int cur = from;
            for (std::size_t k = 0; k < edges.size(); ++k)
            {
                ManipulationEdge &E = graph.edge(edges[k]);
                if (E.kind != ManipulationEdgeKind::CGCP)
                {
                    if (!E.verified)
                    {
                        if (!planLazySegment(E))
                        {
                            if (!stop())
                                badEdge = edges[k];
                            return false;
                        }
                        for (PathSegment &seg : E.segments)
                            if (!verifyAndRepair(seg))
                            {
                                if (!stop())
                                    badEdge = edges[k];
                                return false;
                            }
                        E.length = segmentsLength(E.segments);
                        E.verified = true;
                    }
                    const bool forward = E.a == cur;
                    std::vector<PathSegment> s = forward ? E.segments : reversed(E.segments);
                    segs.insert(segs.end(), s.begin(), s.end());
                    cur = forward ? E.b : E.a;
                    continue;
                }
                // a chain of consecutive CG∩CP edges (all of one (class, region) pair: they share nodes) is refined
                // as one geodesic, so that the object is carried across the nodes in between without a regrasp at
                // each of them
                const ManipulationNode &na = graph.node(E.a);
                const CGCPSpace *sp = pairSpace(na.grasp.graspClass, na.placement.region);
                std::vector<Eigen::VectorXd> X;
                const std::size_t first = k;
                for (; k < edges.size() && graph.edge(edges[k]).kind == ManipulationEdgeKind::CGCP; ++k)
                {
                    const ManipulationEdge &C = graph.edge(edges[k]);
                    const bool forward = C.a == cur;
                    std::vector<Eigen::VectorXd> Y = C.cgcp;
                    if (!forward)
                        std::reverse(Y.begin(), Y.end());
                    X.insert(X.end(), Y.begin() + (X.empty() ? 0 : 1), Y.end());
                    cur = forward ? C.b : C.a;
                }
                --k;
                if (!refineCGCP(*sp, std::move(X), segs))
                {
                    // the chain fails as a whole: disable its first edge that fails alone (or its first edge)
                    badEdge = edges[first];
                    for (std::size_t c = first; c <= k && k > first; ++c)
                    {
                        const ManipulationEdge &C = graph.edge(edges[c]);
                        std::vector<PathSegment> scratch;
                        if (!refineCGCP(*sp, C.cgcp, scratch))
                        {
                            badEdge = edges[c];
                            break;
                        }
                    }
                    return false;
                }
            }
            mergeSegments(segs);
            if (removeUnneededRegrasps)
            {
                // its sub-queries search at the exploration step like every other one (most of them fail, and a
                // failing one burns its budget at either step); the loop below re-checks its result on both grids
                const ResolutionScope explore(*ctx, std::max(exploreResolution, finalResolution));
                // and without full-budget draws: a removal that fails costs a regrasp, not the solution (Cage: its
                // failing transfers, most of them infeasible, were up to 40 % of a run)
                const NoFullDrawsScope noFullDraws(*transit, *transfer);
                removeRegrasps(segs);
            }
            // shortcut each segment inside its own mode; every motion is re-checked (safety net: a segment whose
            // shortcut version fails keeps its original waypoints, and an invalid original fails the query)
            for (std::size_t k = 0; k < segs.size(); ++k)
            {
                PathSegment &s = segs[k];
                // the refinement's pieces were checked at the fine step only, the regrasp removal's at the
                // exploration step: re-check every motion on both grids, repairing those that fail (see
                // solutionMotionValid)
                if (!verifyAndRepair(s))
                {
                    if (!stop())  // else interrupted (time limit, or another racer won), not rejected
                        OMPL_WARN("ManipulationPlanner: segment %zu of the route fails its re-check; route rejected",
                                  k);
                    return false;
                }
                if (stop())
                    continue;
                std::vector<Eigen::VectorXd> original = s.waypoints;
                if (s.kind == PathSegment::Kind::Transit)
                    transit->simplify(s.waypoints, ctx->atRest(s.placement), simplifyTime);
                else
                    transfer->simplify(s.waypoints, ctx->attached(s.grasp), simplifyTime);
                if (!verifySegment(s))
                {
                    OMPL_DEBUG("ManipulationPlanner: shortcut of segment %zu fails its re-check; kept original", k);
                    s.waypoints = std::move(original);
                }
            }
            path.segments = std::move(segs);
            return true;
        }

        /** The query: attaches start and goal, then searches the graph (Dijkstra) and refines the route. */
        bool tryQuery(ManipulationPath &path)
        {
            for (int qn : {startNode, goalNode})
            {
                if (stop())
                    return false;
                if (graph.connected(startNode, goalNode))
                    break;
                attachQueryNode(qn);
            }
            if (!graph.connected(startNode, goalNode))
                return false;
            for (int attempt = 0; attempt < 20 && !stop(); ++attempt)
            {
                std::vector<int> edges;
                if (!graph.shortestPath(startNode, goalNode, edges, regraspCost))
                    return false;
                int bad = -1;
                if (buildSolution(startNode, edges, path, bad))
                    return true;
                if (bad < 0)
                    return false;
                graph.disableEdge(bad);
                updateProgress();
                if (!graph.connected(startNode, goalNode))
                    return false;
            }
            return false;
        }

        void resetGraph()
        {
            graph.reset(static_cast<int>(problem->grasps.size()), static_cast<int>(problem->placements.size()));
            graphInitialized = false;
            startNode = goalNode = -1;
            solution = ManipulationPath();
            freeDataStates();
            triedPairs.clear();
            strategySuccesses = {{0, 0, 0}};
            strategyCost = {{0, 0, 0}};
            timeCGCP = 0.0;
            timeTransit = 0.0;
            timeTransfer = 0.0;
            updateProgress();
        }

        void freeDataStates()
        {
            for (ob::State *s : dataStates)
                owner->getSpaceInformation()->freeState(s);
            dataStates.clear();
        }

        /** Decodes a CS state at rest: joints and placement; false if not a valid state at rest at a placement. */
        bool decodeQueryState(const ob::State *s, ManipulationNode &n) const
        {
            if (!owner->getSpaceInformation()->isValid(s))
                return false;
            n.q = space->joints(s);
            if (!ctx->findPlacement(space->objectPose(s), n.placement))
                return false;
            return true;
        }
    };

    ManipulationPlanner::ManipulationPlanner(const ob::SpaceInformationPtr &si, ManipulationProblem::ConstPtr problem)
        : ob::Planner(si, "ManipulationPlanner"), impl_(std::make_unique<Impl>())
    {
        Impl &I = *impl_;
        I.owner = this;
        I.problem = std::move(problem);
        I.space = dynamic_cast<const ManipulationStateSpace *>(si->getStateSpace().get());
        if (I.space == nullptr)
            throw Exception(
                "ManipulationPlanner: the SpaceInformation must be built on a ManipulationStateSpace "
                "(use ManipulationSetup or createManipulationSpaceInformation)");
        I.ctx = I.space->contextPtr();
        if (I.problem == nullptr)
            I.problem = I.ctx->problemPtr();
        if (I.problem != I.ctx->problemPtr())
            throw Exception("ManipulationPlanner: the problem differs from the one of the SpaceInformation");
        I.transit = std::make_unique<SubQuerySolver>(I.ctx);
        I.transfer = std::make_unique<SubQuerySolver>(I.ctx);
        I.transit->setTimeLimit(0.1);
        I.transfer->setTimeLimit(0.1);
        I.transit->setSimplifyTime(0.02);
        I.transfer->setSimplifyTime(0.02);
        // a fifth of the independent validator's default step (PathValidatorOptions::resolution = 0.005), so that
        // the validator's samples, which fall between ours, rarely find grazing contacts we stepped over
        I.ctx->setResolution(0.001);
        I.transitBudget->setPooled(I.pooledBudget);
        I.transferBudget->setPooled(I.pooledBudget);
        I.resetRng();
        I.graph.reset(static_cast<int>(I.problem->grasps.size()), static_cast<int>(I.problem->placements.size()));

        specs_.approximateSolutions = false;
        specs_.multithreaded = false;
        specs_.optimizingPaths = false;
        specs_.directed = false;

        Impl *p = impl_.get();
        declarePlannerParam<unsigned int>(
            params(), "max_ntry", [p](unsigned int v) { p->maxNtry = std::max(1u, v); }, [p] { return p->maxNtry; },
            "1:10000");
        declarePlannerParam<unsigned int>(
            params(), "max_nodes", [p](unsigned int v) { p->maxNodes = std::max(3u, v); }, [p] { return p->maxNodes; },
            "3:100000");
        // probabilities in [0, 1]: the strategy bias and the two choices of SAME_PLACEMENT_NODES
        auto declareRatio = [this](const std::string &name, double *value)
        {
            declarePlannerParam<double>(
                params(), name,
                [name, value](double v)
                {
                    if (!(v >= 0.0 && v <= 1.0))
                        throw Exception(name + " must be in [0, 1], got " + std::to_string(v));
                    *value = v;
                },
                [value] { return *value; }, "0.:0.05:1.");
        };
        declareRatio("in_gnp_bias", &p->inGnPBias);
        declareRatio("regrasp_ratio", &p->regraspRatio);
        declareRatio("existing_node_ratio", &p->existingNodeRatio);
        declareRatio("ik_seed_ratio", &p->ikSeedRatio);
        declareRatio("near_sample_ratio", &p->nearSampleRatio);
        declareRatio("frontier_ratio", &p->frontierRatio);
        declareRatio("axis_walk_ratio", &p->axisWalkRatio);
        declarePlannerParam<double>(
            params(), "near_sample_std",
            [p](double v)
            {
                if (!(v > 0.0) || !std::isfinite(v))
                    throw Exception("near_sample_std must be a positive number (m, rad), got " + std::to_string(v));
                p->nearSampleStd = v;
            },
            [p] { return p->nearSampleStd; }, "0.001:0.01:1.");
        declarePlannerParam<unsigned int>(
            params(), "ik_retries", [p](unsigned int v) { p->ikRetries = std::max(1u, v); },
            [p] { return p->ikRetries; }, "1:1000");
        declarePlannerParam<double>(
            params(), "subquery_time",
            [p](double v)
            {
                p->transit->setTimeLimit(v);
                p->transfer->setTimeLimit(v);
            },
            [p] { return p->transit->timeLimit(); }, "0.01:0.01:10.");
        // the budget parameters set all three budgets (transit, transfer, pooled) and read the transit one
        auto declareBudgetParam = [this, p](const char *name, void (SubQueryBudget::*set)(double),
                                            double (SubQueryBudget::*get)() const, const char *range)
        {
            declarePlannerParam<double>(
                params(), name,
                [p, set](double v)
                {
                    for (SubQueryBudget *b : p->budgets())
                        (b->*set)(v);
                },
                [p, get] { return ((*p->transitBudget).*get)(); }, range);
        };
        declareBudgetParam("subquery_budget_factor", &SubQueryBudget::setFactor, &SubQueryBudget::factor,
                           "0.:0.5:100.");
        declareBudgetParam("subquery_min_time", &SubQueryBudget::setMinTime, &SubQueryBudget::minTime,
                           "0.001:0.001:10.");
        declareBudgetParam("subquery_full_ratio", &SubQueryBudget::setFullRatio, &SubQueryBudget::fullRatio,
                           "0.:0.05:1.");
        declareBudgetParam("subquery_full_share", &SubQueryBudget::setFullShare, &SubQueryBudget::fullShare,
                           "0.:0.05:1.");
        declarePlannerParam<double>(
            params(), "simplify_time", [p](double v) { p->simplifyTime = std::max(0.0, v); },
            [p] { return p->simplifyTime; }, "0.:0.01:10.");
        declarePlannerParam<double>(
            params(), "resolution",
            [p](double v)
            {
                p->ctx->setResolution(v);
                p->finalResolution = v;
            },
            [p] { return p->finalResolution; }, "0.001:0.001:1.");
        declarePlannerParam<double>(
            params(), "explore_resolution",
            [p](double v)
            {
                if (!(v > 0.0) || !std::isfinite(v))
                    throw Exception("explore_resolution must be a positive number (rad/m), got " + std::to_string(v));
                p->exploreResolution = v;
            },
            [p] { return p->exploreResolution; }, "0.001:0.001:1.");
        declarePlannerParam<double>(
            params(), "geodesic_step",
            [p](double v)
            {
                if (!(v > 0.0))
                    throw Exception("geodesic_step must be positive, got " + std::to_string(v));
                p->geodesicStep = v;
                for (auto &row : p->pairSpaces)
                    for (auto &s : row)
                        if (s)
                            s->setDelta(v);
            },
            [p] { return p->geodesicStep; }, "0.005:0.005:1.");
        declarePlannerParam<bool>(
            params(), "use_visibility", [p](bool v) { p->useVisibility = v; }, [p] { return p->useVisibility; }, "0,1");
        declarePlannerParam<unsigned int>(
            params(), "removal_queries", [p](unsigned int v) { p->removalQueries = v; },
            [p] { return p->removalQueries; }, "0:1000");
        declarePlannerParam<bool>(
            params(), "lazy_transits", [p](bool v) { p->lazyTransits = v; }, [p] { return p->lazyTransits; }, "0,1");
        declarePlannerParam<bool>(
            params(), "expand_in_cgcp", [p](bool v) { p->expandInCGCP = v; }, [p] { return p->expandInCGCP; }, "0,1");
        declarePlannerParam<bool>(
            params(), "remove_regrasps", [p](bool v) { p->removeUnneededRegrasps = v; },
            [p] { return p->removeUnneededRegrasps; }, "0,1");
        declarePlannerParam<unsigned int>(
            params(), "link_candidates", [p](unsigned int v) { p->linkCandidates = std::max(1u, v); },
            [p] { return p->linkCandidates; }, "1:1000");
        declarePlannerParam<unsigned int>(
            params(), "transfer_candidates", [p](unsigned int v) { p->transferCandidates = std::max(1u, v); },
            [p] { return p->transferCandidates; }, "1:1000");
        declarePlannerParam<unsigned int>(
            params(), "transfer_components", [p](unsigned int v) { p->transferComponents = v; },
            [p] { return p->transferComponents; }, "0:1000");
        declarePlannerParam<unsigned int>(
            params(), "query_nodes", [p](unsigned int v) { p->queryNodes = std::max(1u, v); },
            [p] { return p->queryNodes; }, "1:1000");
        declarePlannerParam<bool>(
            params(), "keep_frontier_regrasps", [p](bool v) { p->keepFrontierRegrasps = v; },
            [p] { return p->keepFrontierRegrasps; }, "0,1");
        declarePlannerParam<bool>(
            params(), "adaptive_strategy", [p](bool v) { p->adaptiveStrategy = v; },
            [p] { return p->adaptiveStrategy; }, "0,1");
        declareNonNegativeParam(params(), "regrasp_cost", &p->regraspCost, "0.:0.5:100.");
        declarePlannerParam<unsigned int>(
            params(), "threads",
            [p](unsigned int v)
            {
                if (v < 1 || v > 64)
                    throw Exception("threads must be in [1, 64], got " + std::to_string(v));
                p->threads = v;
            },
            [p] { return p->threads; }, "1:64");
        I.transit->declarePlannerParameter(*this, "transit_planner");
        I.transfer->declarePlannerParameter(*this, "transfer_planner");

        addPlannerProgressProperty("nodes INTEGER", [p] { return std::to_string(p->nodes.load()); });
        addPlannerProgressProperty("components INTEGER", [p] { return std::to_string(p->components.load()); });
        addPlannerProgressProperty("manipulation paths INTEGER",
                                   [p] { return std::to_string(p->manipulationPaths.load()); });
    }

    ManipulationPlanner::~ManipulationPlanner()
    {
        impl_->freeDataStates();
    }

    void ManipulationPlanner::setup()
    {
        Planner::setup();
        Impl &I = *impl_;
        if (I.pairSpaces.empty())
        {
            I.pairSpaces.resize(I.problem->grasps.size());
            for (std::size_t c = 0; c < I.problem->grasps.size(); ++c)
            {
                I.pairSpaces[c].resize(I.problem->placements.size());
                for (std::size_t r = 0; r < I.problem->placements.size(); ++r)
                {
                    const std::size_t dim = I.ctx->dimension() + I.problem->grasps[c].dimension() + 3;
                    if (dim <= 6)
                    {
                        OMPL_WARN("%s: grasp class '%s' x region '%s' has no CG∩CP freedom (dimension %zu); skipped",
                                  getName().c_str(), I.problem->grasps[c].name.c_str(),
                                  I.problem->placements[r].name.c_str(), dim);
                        continue;
                    }
                    I.pairSpaces[c][r] = std::make_shared<CGCPSpace>(I.ctx, static_cast<int>(c), static_cast<int>(r));
                    I.pairSpaces[c][r]->setDelta(I.geodesicStep);
                }
            }
        }
    }

    void ManipulationPlanner::clear()
    {
        Planner::clear();
        impl_->resetGraph();
        impl_->resetRng();
        for (SubQueryBudget *b : impl_->budgets())
            b->clear();
        for (const auto &r : impl_->racers)
            r->planner()->clear();
        std::lock_guard<std::mutex> lock(impl_->statsMutex);
        impl_->stats = ManipulationStatistics();
    }

    ob::PlannerStatus ManipulationPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        return impl_->threads > 1 ? solveRace(ptc) : solveHere(ptc);
    }

    ob::PlannerStatus ManipulationPlanner::solveRace(const ob::PlannerTerminationCondition &ptc)
    {
        Impl &I = *impl_;
        const ompl::time::point t0 = ompl::time::now();
        // the racers (one thread each): same problem; our parameters, re-applied at every solve() (those that
        // differ from the racer's, sub-planner names first: selecting one declares its parameters)
        if (I.racers.size() + 1 > I.threads)
            I.racers.resize(I.threads - 1);
        while (I.racers.size() + 1 < I.threads)
        {
            I.racers.push_back(std::make_unique<ManipulationSetup>(I.problem));
            I.racers.back()->planner()->setName(getName() + "[racer " + std::to_string(I.racers.size()) + "]");
        }
        for (const auto &r : I.racers)
        {
            ob::ParamSet &theirs = r->planner()->params();
            for (const bool names : {true, false})
                for (const auto &kv : params().getParams())
                {
                    if (selectsSubPlanner(kv.first) != names || kv.first == "threads" || !theirs.hasParam(kv.first))
                        continue;
                    const std::string v = kv.second->getValue();
                    if (theirs.getParam(kv.first)->getValue() != v)
                        theirs.setParam(kv.first, v);
                }
        }
        // this problem definition's start and goal (the racers' spaces are built the same way as ours)
        const auto *goalState = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        for (const auto &r : I.racers)
        {
            og::SimpleSetup &ss = r->simpleSetup();
            const ob::StateSpacePtr &space = ss.getStateSpace();
            ss.getProblemDefinition()->clearSolutionPaths();
            if (pdef_->getStartStateCount() > 0 && goalState != nullptr)
            {
                ob::ScopedState<> s(space), g(space);
                ob::copyStateData(space, s.get(), si_->getStateSpace(), pdef_->getStartState(0));
                ob::copyStateData(space, g.get(), si_->getStateSpace(), goalState->getState());
                ss.setStartAndGoalStates(s, g);
            }
            r->planner()->setProblemDefinition(ss.getProblemDefinition());
        }

        // the first exact solution ends the race (-1: this planner, k: racer k)
        std::atomic<int> winner{-2};
        auto claim = [&winner](int who)
        {
            int none = -2;
            winner.compare_exchange_strong(none, who);
        };
        const ob::PlannerTerminationCondition raceOver([&winner] { return winner.load() != -2; });
        const ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(ptc, raceOver);
        std::vector<ob::PlannerStatus> status(I.racers.size(), ob::PlannerStatus::UNKNOWN);
        std::vector<std::exception_ptr> errors(I.racers.size());
        std::vector<std::thread> threads;
        for (std::size_t k = 0; k < I.racers.size(); ++k)
            threads.emplace_back(
                [&, k]
                {
                    try
                    {
                        status[k] = I.racers[k]->planner()->solve(stop);
                    }
                    catch (...)
                    {
                        errors[k] = std::current_exception();
                    }
                    if (status[k] == ob::PlannerStatus::EXACT_SOLUTION)
                        claim(static_cast<int>(k));
                });
        ob::PlannerStatus own;
        try
        {
            own = solveHere(stop);
        }
        catch (...)
        {
            claim(-1);
            for (std::thread &t : threads)
                t.join();
            throw;
        }
        // a start or goal this planner rejects is rejected by every racer: stop them too
        if (own == ob::PlannerStatus::EXACT_SOLUTION || own == ob::PlannerStatus::INVALID_START ||
            own == ob::PlannerStatus::INVALID_GOAL || own == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
            claim(-1);
        for (std::thread &t : threads)
            t.join();
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
        const int w = winner.load();
        if (w == -1)
            return own;
        if (w >= 0)
        {
            // the winner's graph, path and figures become ours
            const Impl &R = *I.racers[w]->planner()->impl_;
            I.graph = R.graph;
            I.startNode = R.startNode;
            I.goalNode = R.goalNode;
            I.graphInitialized = R.graphInitialized;
            I.triedPairs = R.triedPairs;
            I.strategySuccesses = R.strategySuccesses;
            I.strategyCost = R.strategyCost;
            I.solution = R.solution;
            I.solution.info["planner"] = getName();
            I.updateProgress();
            ManipulationStatistics st = I.racers[w]->planner()->statistics();
            st.timeTotal = ompl::time::seconds(ompl::time::now() - t0);
            {
                std::lock_guard<std::mutex> lock(I.statsMutex);
                I.stats = st;
            }
            pdef_->addSolutionPath(toPathGeometric(si_, I.solution), false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        // nobody solved it: aborted only if every racer exhausted its graph
        if (own == ob::PlannerStatus::ABORT)
            for (const ob::PlannerStatus &st : status)
                if (st != ob::PlannerStatus::ABORT)
                    return st;
        return own;
    }

    ob::PlannerStatus ManipulationPlanner::solveHere(const ob::PlannerTerminationCondition &ptc)
    {
        Impl &I = *impl_;
        const ompl::time::point t0 = ompl::time::now();
        I.ptc = &ptc;
        struct Reset
        {
            Impl &I;
            ~Reset()
            {
                I.ptc = nullptr;
            }
        } reset{I};
        // explore at the coarse resolution; the context is back at the fine one (that of the SpaceInformation's
        // motion validator, which users' PathGeometric::check() runs) when solve() returns
        const Impl::ResolutionScope explore(*I.ctx, std::max(I.exploreResolution, I.finalResolution));

        // start and goal: CS states with the object at rest at a placement
        const ob::State *start = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
        ManipulationNode s, g;
        s.kind = ManipulationNode::Kind::Start;
        g.kind = ManipulationNode::Kind::Goal;
        if (start == nullptr || !I.decodeQueryState(start, s))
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
        if (!I.decodeQueryState(goalState->getState(), g))
        {
            OMPL_ERROR("%s: goal state is not valid (collision, bounds, or the object not at rest at a placement)",
                       getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (ptc())
            return ob::PlannerStatus::TIMEOUT;

        auto sameQuery = [](const ManipulationNode &a, const ManipulationNode &b)
        { return a.q.size() == b.q.size() && (a.q - b.q).norm() == 0.0 && samePlacement(a.placement, b.placement); };
        if (!I.graphInitialized || !sameQuery(I.graph.node(I.startNode), s))
        {
            if (!I.graphInitialized && I.graph.numNodes() == 0)
                I.resetRng();
            I.startNode = I.graph.addNode(s);
        }
        if (!I.graphInitialized || !sameQuery(I.graph.node(I.goalNode), g))
            I.goalNode = I.graph.addNode(g);
        I.graphInitialized = true;
        I.updateProgress();

        ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
        ManipulationPath path;
        bool solved = false;
        while (!ptc())
        {
            if (I.tryQuery(path))
            {
                solved = true;
                break;
            }
            if (ptc())
                break;
            if (!I.expandGraph())
            {
                if (!ptc())
                {
                    OMPL_INFORM("%s: %u expansion tries failed in a row: the graph is exhausted", getName().c_str(),
                                I.maxNtry);
                    status = ob::PlannerStatus::ABORT;
                }
                break;
            }
        }

        ManipulationStatistics st;
        st.nodes = static_cast<unsigned int>(I.graph.numNodes());
        st.components = static_cast<unsigned int>(I.graph.numComponents());
        st.manipulationPaths = I.manipulationPaths.load();
        st.timeCGCP = I.timeCGCP.load();
        st.timeTransit = I.timeTransit.load();
        st.timeTransfer = I.timeTransfer.load();
        if (solved)
        {
            I.solution = std::move(path);
            st.regrasps = I.solution.numRegrasps();
            st.pathSegments = static_cast<unsigned int>(I.solution.segments.size());
            auto pg = toPathGeometric(si_, I.solution);
            pdef_->addSolutionPath(pg, false, 0.0, getName());
            status = ob::PlannerStatus::EXACT_SOLUTION;
        }
        st.timeTotal = ompl::time::seconds(ompl::time::now() - t0);
        I.solution.info["planner"] = getName();
        I.solution.info["nodes"] = std::to_string(st.nodes);
        I.solution.info["components"] = std::to_string(st.components);
        I.solution.info["manipulation paths"] = std::to_string(st.manipulationPaths);
        I.solution.info["time"] = std::to_string(st.timeTotal);
        {
            std::lock_guard<std::mutex> lock(I.statsMutex);
            I.stats = st;
        }
        OMPL_INFORM("%s: %s after %.3f s: %u nodes, %u components, %u manipulation paths", getName().c_str(),
                    statusString(status).c_str(), st.timeTotal, st.nodes, st.components, st.manipulationPaths);
        return status;
    }

    void ManipulationPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        Impl &I = *impl_;
        I.freeDataStates();
        const ManipulationGraph &G = I.graph;
        std::vector<ob::State *> states(G.numNodes());
        for (std::size_t i = 0; i < G.numNodes(); ++i)
        {
            const ManipulationNode &n = G.node(static_cast<int>(i));
            states[i] = si_->allocState();
            I.space->setAtRest(states[i], n.q, n.placement);
            I.dataStates.push_back(states[i]);
            const ob::PlannerDataVertex v(states[i], G.component(static_cast<int>(i)));
            if (n.kind == ManipulationNode::Kind::Start)
                data.addStartVertex(v);
            else if (n.kind == ManipulationNode::Kind::Goal)
                data.addGoalVertex(v);
            else
                data.addVertex(v);
        }
        for (std::size_t e = 0; e < G.numEdges(); ++e)
        {
            const ManipulationEdge &E = G.edge(static_cast<int>(e));
            const ob::PlannerDataVertex va(states[E.a], G.component(E.a)), vb(states[E.b], G.component(E.b));
            data.addEdge(va, vb, ManipulationGraphEdge(E.kind, E.lazySegment < 0), ob::Cost(E.length));
        }
    }

    const ManipulationPath &ManipulationPlanner::manipulationPath() const
    {
        return impl_->solution;
    }

    ManipulationStatistics ManipulationPlanner::statistics() const
    {
        std::lock_guard<std::mutex> lock(impl_->statsMutex);
        return impl_->stats;
    }

    const ManipulationGraph &ManipulationPlanner::graph() const
    {
        return impl_->graph;
    }

    const ManipulationContext::ConstPtr &ManipulationPlanner::context() const
    {
        return impl_->ctx;
    }

    void ManipulationPlanner::postRunEvent(const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
    {
        const auto *mp = dynamic_cast<const ManipulationPlanner *>(planner.get());
        if (mp == nullptr)
            return;
        const ManipulationStatistics st = mp->statistics();
        run["nodes INTEGER"] = std::to_string(st.nodes);
        run["components INTEGER"] = std::to_string(st.components);
        run["manipulation paths INTEGER"] = std::to_string(st.manipulationPaths);
        run["regrasps INTEGER"] = std::to_string(st.regrasps);
        run["time cgcp REAL"] = std::to_string(st.timeCGCP);
        run["time transit REAL"] = std::to_string(st.timeTransit);
        run["time transfer REAL"] = std::to_string(st.timeTransfer);
        run["path segments INTEGER"] = std::to_string(st.pathSegments);
    }

    // -------------------------------------------------------------------------------------------------------------

    ManipulationSetup::ManipulationSetup(ManipulationProblem::ConstPtr problem) : problem_(std::move(problem))
    {
        if (!problem_)
            throw Exception("ManipulationSetup: null problem");
        context_ = std::make_shared<ManipulationContext>(problem_);
        ob::SpaceInformationPtr si = createManipulationSpaceInformation(context_);
        ss_ = std::make_shared<og::SimpleSetup>(si);
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        ob::ScopedState<> start(si), goal(si);
        space->setAtRest(start.get(), problem_->start.robot, problem_->start.object);
        space->setAtRest(goal.get(), problem_->goal.robot, problem_->goal.object);
        ss_->setStartAndGoalStates(start, goal);
        planner_ = std::make_shared<ManipulationPlanner>(si, problem_);
        ss_->setPlanner(planner_);
    }

    ompl::geometric::SimpleSetup &ManipulationSetup::simpleSetup()
    {
        return *ss_;
    }

    const ob::SpaceInformationPtr &ManipulationSetup::spaceInformation() const
    {
        return ss_->getSpaceInformation();
    }

    std::shared_ptr<ManipulationPlanner> ManipulationSetup::planner() const
    {
        return planner_;
    }

    void ManipulationSetup::applyParameters(const std::map<std::string, std::string> &overrides,
                                            const std::string &overridesSource)
    {
        std::map<std::string, std::string> all = problem_->plannerParams;
        for (const auto &kv : overrides)
            all[kv.first] = kv.second;
        const auto blame = [&](const std::string &name, const std::string &message)
        {
            if (!overridesSource.empty() && overrides.count(name) != 0)
                throw InputError(overridesSource, "--param " + name, message);
            throw InputError(problem_->sourceFile, "planner.params." + name, message);
        };
        // planner names first: selecting a sub-planner declares its own parameters
        std::vector<std::pair<std::string, std::string>> ordered;
        for (const bool names : {true, false})
            for (const auto &kv : all)
                if (selectsSubPlanner(kv.first) == names)
                    ordered.emplace_back(kv);
        ob::ParamSet &ps = planner_->params();
        for (const auto &kv : ordered)
        {
            if (!ps.hasParam(kv.first))
            {
                std::vector<std::string> names;
                ps.getParamNames(names);
                std::string known;
                for (const std::string &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                blame(kv.first, "unknown planner parameter '" + kv.first + "' (known: " + known + ")");
            }
            bool ok = false;
            try
            {
                ok = ps.setParam(kv.first, kv.second);
            }
            catch (const std::exception &e)
            {
                blame(kv.first, "bad value '" + kv.second + "': " + e.what());
            }
            if (!ok)
                blame(kv.first, "bad value '" + kv.second + "' for planner parameter '" + kv.first + "'");
        }
    }

    std::string statusString(const ompl::base::PlannerStatus &status)
    {
        if (status == ompl::base::PlannerStatus::ABORT)
            return "Aborted (graph exhausted)";
        return status.asString();
    }

    ob::PlannerStatus ManipulationSetup::solve(double seconds)
    {
        return solve(ob::timedPlannerTerminationCondition(seconds));
    }

    ob::PlannerStatus ManipulationSetup::solve(const ob::PlannerTerminationCondition &ptc)
    {
        // Re-seeding after some RNG exists makes OMPL print an error saying sampling will not be deterministic; it
        // is, here, because every RNG the planner uses from now on (its own, recreated by clear(), and those of the
        // per-query sub-planners) is created after this call. So the message is silenced for this one call.
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(problem_->seed == 0 ? 1 : problem_->seed));
        ompl::msg::setLogLevel(level);
        planner_->clear();
        return ss_->solve(ptc);
    }

    const ManipulationPath &ManipulationSetup::manipulationPath() const
    {
        return planner_->manipulationPath();
    }
}  // namespace ompl_manip
