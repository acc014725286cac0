// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/SolutionBuilder.h"

#include <ompl/util/Console.h>

#include <algorithm>

#include "ompl_manip/planners/ApproachMotions.h"
#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    namespace
    {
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
            NoFullDrawsScope(const NoFullDrawsScope &) = delete;
            NoFullDrawsScope &operator=(const NoFullDrawsScope &) = delete;

        private:
            SubQuerySolver &a_, &b_;
        };
    }  // namespace

    bool SolutionBuilder::attachQueryNode(int qn)
    {
        const std::size_t attached = c_.graph.incident(qn).size();
        if (attached >= c_.params.queryNodes || c_.graph.numNodes() >= c_.params.maxNodes)
            return false;
        const ManipulationNode query = c_.graph.node(qn);
        ManipulationNode n;
        if (!nodes_.newNode(n, &query.placement, &query.q))
            return false;
        std::vector<Eigen::VectorXd> path;
        // the transits from a query node all start from its configuration in one scene, and the query tries one at
        // every step: where transit_planner keeps failing from there, query_transit_planner (the transit solver's
        // stall planner) runs, chosen by their success rates there (QueryTransitChoice). On hpp_wall_window the
        // goal's transits (the arm reaching back through the window to the box on the far table) failed with
        // RRTConnect hundreds of times in a run, most of its time.
        QueryTransitChoice &choice = c_.queryTransits[qn == c_.startNode ? 0 : 1];
        const bool second = c_.transit->stallPlannerName() != SubQuerySolver::kNoPlanner && choice.stallPlanner();
        const struct StallScope
        {
            SubQuerySolver &solver;
            StallScope(SubQuerySolver &s, bool on) : solver(s)
            {
                solver.setStalled(on);
            }
            ~StallScope()
            {
                solver.setStalled(false);
            }
        } stall{*c_.transit, second};
        const unsigned int calls = c_.transit->plannerCalls();
        const bool solved = c_.transitPath(query.q, n.q, query.placement, path);
        if (c_.transit->plannerCalls() > calls)
            choice.record(second, solved);
        if (!solved)
            return false;
        std::vector<ManipulationEdge> links;
        if (!links_.linksToComponents(n, links))
            return false;
        const int id = c_.addNodeWithEdges(std::move(n), std::move(links));
        ManipulationEdge t;
        t.a = qn;
        t.b = id;
        t.kind = ManipulationEdgeKind::Transit;
        t.segments.push_back(transitSegment(query.placement, path));
        t.length = segmentsLength(t.segments);
        c_.graph.addEdge(std::move(t));
        c_.updateProgress();
        return true;
    }

    bool SolutionBuilder::verifyAndRepair(PathSegment &s)
    {
        const ManipulationContext &ctx = *c_.ctx;
        const bool transitMode = s.kind == PathSegment::Kind::Transit;
        const ObjectState obj = segmentObject(ctx, s);
        const double res = c_.resolution();
        std::vector<Eigen::VectorXd> out{s.waypoints.front()};
        if (!ctx.withinBounds(out.front()))
            return false;
        for (std::size_t i = 1; i < s.waypoints.size(); ++i)
        {
            if (c_.stop() || !ctx.withinBounds(s.waypoints[i]))
                return false;
            if (solutionMotionValid(ctx, out.back(), s.waypoints[i], obj, res))
            {
                out.push_back(s.waypoints[i]);
                continue;
            }
            std::vector<Eigen::VectorXd> detour;
            const bool ok = transitMode ? c_.transitPath(out.back(), s.waypoints[i], s.placement, detour)
                                        : c_.transferPath(out.back(), s.waypoints[i], s.grasp, detour);
            if (!ok)
                return false;
            for (std::size_t k = 1; k < detour.size(); ++k)
                if (!solutionMotionValid(ctx, detour[k - 1], detour[k], obj, res))
                    return false;
            out.insert(out.end(), detour.begin() + 1, detour.end());
        }
        s.waypoints = std::move(out);
        return true;
    }

    bool SolutionBuilder::refineEdge(int e)
    {
        ManipulationEdge &E = c_.graph.edge(e);
        if (E.kind != ManipulationEdgeKind::CGCP || E.refined)
            return true;
        const ResolutionScope fine(c_, c_.params.finalResolution);
        const ManipulationNode &na = c_.graph.node(E.a);
        std::vector<PathSegment> pieces;
        if (!refiner_.refine(*c_.pairSpace(na.grasp.graspClass, na.placement.region), E.cgcp, pieces))
        {
            if (c_.stop())
                return false;
            c_.graph.disableEdge(e);
            c_.updateProgress();
            return false;
        }
        mergeSegments(pieces);
        E.segments = std::move(pieces);
        E.regrasps = 0;
        for (const PathSegment &s : E.segments)
            E.regrasps += s.kind == PathSegment::Kind::Transit ? 1 : 0;
        E.length = segmentsLength(E.segments);
        E.refined = true;
        E.verified = true;  // refined at the fine resolution
        return true;
    }

    bool SolutionBuilder::costRoute(const std::vector<int> &edges)
    {
        bool changed = false;
        for (int e : edges)
        {
            if (c_.stop())
                return false;
            const ManipulationEdge &E = c_.graph.edge(e);
            if (E.kind != ManipulationEdgeKind::CGCP || E.refined)
                continue;
            const double geodesic = E.length;
            if (!refineEdge(e))
                return !c_.stop();
            changed = changed || E.regrasps > 0 || E.length > geodesic * (1.0 + 1e-9);
        }
        return changed;
    }

    bool SolutionBuilder::edgeSegments(int e, int &cur, std::vector<PathSegment> &segs)
    {
        if (!refineEdge(e))
            return false;
        ManipulationEdge &E = c_.graph.edge(e);
        if (!E.verified)
        {
            if (!links_.planLazySegment(E))
                return false;
            for (PathSegment &seg : E.segments)
                if (!verifyAndRepair(seg))
                    return false;
            E.length = segmentsLength(E.segments);
            E.verified = true;
        }
        const bool forward = E.a == cur;
        const std::vector<PathSegment> s = forward ? E.segments : reversedSegments(E.segments);
        segs.insert(segs.end(), s.begin(), s.end());
        cur = forward ? E.b : E.a;
        return true;
    }

    bool SolutionBuilder::buildSolution(int from, const std::vector<int> &edges, ManipulationPath &path, int &badEdge)
    {
        const ResolutionScope fine(c_, c_.params.finalResolution);
        std::vector<PathSegment> segs;
        int cur = from;
        // each CG∩CP edge by its own refinement (the one its route cost counted); the regrasp removal below carries
        // the object across the nodes between them where one grasp can
        for (int e : edges)
            if (!edgeSegments(e, cur, segs))
            {
                if (!c_.stop())
                    badEdge = e;
                return false;
            }
        mergeSegments(segs);
        // the refinement's pieces were checked at the fine step only, the regrasp removal's at the exploration step:
        // finishSegments() re-checks every motion on both grids, repairing those that fail, then shortcuts each
        // segment inside its own mode (a shortcut that fails its re-check keeps the original waypoints)
        std::size_t failed = 0;
        bool finished = false;
        if (c_.params.removeRegrasps)
        {
            // the route's own segments, each re-checked (and repaired) on both grids by edgeSegments()
            const std::vector<PathSegment> verified = segs;
            // a motion of the removal's result that the finer grids find in collision may have no repair (a transit
            // leaving a new release whose gripper grazes the object between two exploration steps, with no detour
            // out of there). Rejecting the route made every later step build it again and fail the same way
            // (hpp_wall_window seed 2, commit e52ec0a: 18 rejections in a row, each with the whole removal planned
            // again, 6 of the run's 11.9 s; mobile_far_tables seed 1: 23). So the removal is drawn again (its
            // sampled passes differ) up to kRemovalAttempts times at the exploration step, then once at the fine
            // step (slower, and fewer of its sub-queries succeed), else the route's own segments are kept with
            // their regrasps.
            for (unsigned int attempt = 0; attempt <= kRemovalAttempts && !finished && !c_.stop(); ++attempt)
            {
                if (attempt > 0)
                {
                    OMPL_DEBUG("regrasp removal: segment %zu of its result fails the re-check (attempt %u)", failed,
                               attempt);
                    segs = verified;
                }
                {
                    // its sub-queries search at the exploration step like every other one (most of them fail, and a
                    // failing one burns its budget at either step), and without full-budget draws: a removal that
                    // fails costs a regrasp, not the solution
                    const ResolutionScope step(
                        c_, attempt < kRemovalAttempts ? c_.params.exploreStep() : c_.params.finalResolution);
                    const NoFullDrawsScope noFullDraws(*c_.transit, *c_.transfer);
                    remover_.removeRegrasps(segs);
                }
                finished = finishSegments(segs, &failed);
            }
            if (!finished && !c_.stop())
            {
                OMPL_DEBUG(
                    "regrasp removal: segment %zu of its result fails the re-check; the route's own segments "
                    "kept",
                    failed);
                segs = verified;
                finished = finishSegments(segs, &failed);
            }
        }
        else
            finished = finishSegments(segs, &failed);
        if (!finished)
        {
            if (!c_.stop())  // else interrupted (time limit, or another racer won), not rejected
                OMPL_WARN("ManipulationPlanner: segment %zu of the route fails its re-check; route rejected", failed);
            return false;
        }
        // (ApproachMotions.h) the approach, retreat, lift and set-down motions the problem asks for
        // (a no-op when it asks for none); when they cannot be added, badEdge is set like a failed refinement's
        if (!addRouteApproachMotions(c_, edges, segs, badEdge))
            return false;
        path.segments = std::move(segs);
        return true;
    }

    bool SolutionBuilder::finishSegments(std::vector<PathSegment> &segs, std::size_t *failed)
    {
        for (std::size_t k = 0; k < segs.size(); ++k)
        {
            PathSegment &s = segs[k];
            if (!verifyAndRepair(s))
            {
                if (failed != nullptr)
                    *failed = k;
                return false;
            }
            if (c_.stop())
                continue;
            shortcutSegment(*c_.ctx, *c_.transit, *c_.transfer, c_.common->shortcutSteps, *c_.rng,
                            c_.params.exploreStep(), c_.resolution(), s);
        }
        return true;
    }

    bool SolutionBuilder::removeMoreRegrasps(ManipulationPath &path)
    {
        if (!c_.params.removeRegrasps || c_.ctx->problem().asksForApproachMotions() || path.numRegrasps() == 0)
            return false;
        ManipulationPath candidate;
        candidate.segments = path.segments;
        {
            const ResolutionScope explore(c_, c_.params.exploreStep());
            const NoFullDrawsScope noFullDraws(*c_.transit, *c_.transfer);
            remover_.removeRegrasps(candidate.segments);
        }
        if (c_.stop() || candidate.numRegrasps() >= path.numRegrasps())
            return false;
        const ResolutionScope fine(c_, c_.params.finalResolution);
        if (!finishSegments(candidate.segments) || c_.stop())
            return false;
        path.segments = std::move(candidate.segments);
        return true;
    }

    bool SolutionBuilder::tryNewRoute(ManipulationPath &path)
    {
        skipLastRoute_ = true;
        const bool solved = tryQuery(path);
        skipLastRoute_ = false;
        return solved;
    }

    bool SolutionBuilder::tryQuery(ManipulationPath &path)
    {
        for (int qn : {c_.startNode, c_.goalNode})
        {
            if (c_.stop())
                return false;
            if (c_.graph.connected(c_.startNode, c_.goalNode))
                break;
            attachQueryNode(qn);
        }
        if (!c_.graph.connected(c_.startNode, c_.goalNode))
            return false;
        for (int attempt = 0; attempt < 20 && !c_.stop();)
        {
            std::vector<int> edges;
            if (!c_.graph.shortestPath(c_.startNode, c_.goalNode, edges, c_.common->regraspCost))
                return false;
            // each pass refines at least one more CG∩CP edge (or disables one): finitely many passes
            if (costRoute(edges))
            {
                if (!c_.graph.connected(c_.startNode, c_.goalNode))
                    return false;
                continue;
            }
            if (c_.stop() || (skipLastRoute_ && edges == lastRoute_))
                return false;
            ++attempt;
            int bad = -1;
            if (buildSolution(c_.startNode, edges, path, bad))
            {
                lastRoute_ = edges;
                return true;
            }
            if (bad < 0)
                return false;
            c_.graph.disableEdge(bad);
            c_.updateProgress();
            if (!c_.graph.connected(c_.startNode, c_.goalNode))
                return false;
        }
        return false;
    }
}  // namespace ompl_manip
