// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/CGCPRefinement.h"

#include <ompl/util/Console.h>

#include <algorithm>

#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    CGCPRefiner::Sample CGCPRefiner::at(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t k) const
    {
        Sample s;
        sp.unpack(X[k], s.q, s.g, s.p);
        return s;
    }

    bool CGCPRefiner::fixJoints(const CGCPSpace &sp, const Eigen::VectorXd &seed, const Grasp &g, const Placement &p,
                                Eigen::VectorXd &q) const
    {
        Eigen::VectorXd x = sp.pack(seed, g, p);
        if (!sp.constraint()->projectJoints(x))
            return false;
        q = x.head(c_.ctx->dimension());
        return true;
    }

    std::size_t CGCPRefiner::carry(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                   const Grasp &g, const Eigen::VectorXd &q0, double resolution,
                                   std::vector<Eigen::VectorXd> *W) const
    {
        const ObjectState held = c_.ctx->attached(g);
        Eigen::VectorXd q = q0;
        if (W != nullptr)
            *W = {q0};
        std::size_t j = i;
        while (j + 1 < X.size())
        {
            const Sample sn = at(sp, X, j + 1);
            Eigen::VectorXd qn;
            if (!fixJoints(sp, q, g, sn.p, qn) || !c_.ctx->validAttached(qn, g) ||
                !c_.ctx->collision().motionValid(c_.ctx->data(), q, qn, held, resolution))
                break;
            q = std::move(qn);
            if (W != nullptr)
                W->push_back(q);
            ++j;
        }
        return j;
    }

    std::vector<CGCPRefiner::Regrasp> CGCPRefiner::regraspCandidates(const CGCPSpace &sp,
                                                                     const std::vector<Eigen::VectorXd> &X,
                                                                     std::size_t i,
                                                                     const std::vector<Eigen::VectorXd> &W)
    {
        const std::size_t j = i + W.size() - 1, last = X.size() - 1;
        // candidates are compared at the exploration step (cheap); the chosen one is carried again at the current one
        const double coarse = std::max(c_.params.exploreResolution, c_.resolution());
        std::vector<std::size_t> releases{j};
        if (j >= i + 2)
            releases.push_back(i + (j - i) / 2);
        // grasps of later samples, from the end towards j, and random ones of the class, each with joints holding it
        std::vector<std::pair<Grasp, Eigen::VectorXd>> grasps;
        const std::size_t n = std::min(kCandidateGrasps, last - j);
        for (std::size_t t = 0; t < n; ++t)
        {
            const Sample sm = at(sp, X, last - t * (last - j - 1) / std::max<std::size_t>(1, n - 1));
            grasps.emplace_back(sm.g, sm.q);
        }
        for (std::size_t t = 0; t < std::max<std::size_t>(1, kCandidateGrasps / 2); ++t)
            grasps.emplace_back(c_.ctx->sampleGrasp(*c_.rng, sp.graspClass()), at(sp, X, j).q);
        std::vector<Regrasp> out;
        for (std::size_t k : releases)
        {
            const Sample sk = at(sp, X, k);
            for (const auto &gs : grasps)
            {
                if (c_.stop())
                    return out;
                Regrasp r;
                r.k = k;
                r.g = gs.first;
                // joints holding the grasp at the release placement: from the sample's own joints, else from the
                // held configuration there
                if (!(fixJoints(sp, gs.second, r.g, sk.p, r.q) && c_.ctx->validAtRest(r.q, sk.p)) &&
                    !(fixJoints(sp, W[k - i], r.g, sk.p, r.q) && c_.ctx->validAtRest(r.q, sk.p)))
                    continue;
                if (!c_.ctx->validAttached(r.q, r.g))
                    continue;
                r.reach = carry(sp, X, k, r.g, r.q, coarse, nullptr);
                if (r.reach > j)
                    out.push_back(std::move(r));
            }
        }
        // furthest reach first; among those reaching the end, the path's last grasp first (no regrasp after it);
        // then the later release
        const Grasp lastGrasp = at(sp, X, last).g;
        std::stable_sort(out.begin(), out.end(),
                         [&](const Regrasp &a, const Regrasp &b)
                         {
                             if (a.reach != b.reach)
                                 return a.reach > b.reach;
                             const bool la = a.reach == last && sameGrasp(a.g, lastGrasp);
                             const bool lb = b.reach == last && sameGrasp(b.g, lastGrasp);
                             if (la != lb)
                                 return la;
                             return a.k > b.k;
                         });
        return out;
    }

    bool CGCPRefiner::finish(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i, const Grasp &g,
                             const std::vector<Eigen::VectorXd> &W, std::vector<PathSegment> &out)
    {
        const Sample sl = at(sp, X, X.size() - 1);
        out.push_back(transferSegment(g, W));
        if ((W.back() - sl.q).norm() == 0.0)
            return true;
        // the graph's node at the end: reached holding the same grasp if the motion is free, else by a regrasp
        if (sameGrasp(g, sl.g) &&
            c_.ctx->collision().motionValid(c_.ctx->data(), W.back(), sl.q, c_.ctx->attached(g), c_.resolution()))
        {
            out.back().waypoints.push_back(sl.q);
            return true;
        }
        std::vector<Eigen::VectorXd> transit;
        if (!c_.transitPath(W.back(), sl.q, sl.p, transit))
        {
            OMPL_DEBUG("refine: no transit to the path's end from the carry of %zu", i);
            return false;
        }
        out.push_back(transitSegment(sl.p, std::move(transit)));
        return true;
    }

    std::size_t CGCPRefiner::releaseToPath(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                           const Grasp &g, const std::vector<Eigen::VectorXd> &W,
                                           std::vector<PathSegment> &out)
    {
        const std::size_t j = i + W.size() - 1;
        for (std::size_t k = j; k > i; --k)
        {
            // release at p_k and move to the geodesic's configuration there: for the longest transfer a transit
            // sub-query (straight line, then the transit planner), for shorter ones the straight line only
            const Sample sk = at(sp, X, k);
            std::vector<Eigen::VectorXd> transit;
            const bool ok = k == j ? c_.transitPath(W[k - i], sk.q, sk.p, transit)
                                   : c_.ctx->collision().motionValid(c_.ctx->data(), W[k - i], sk.q,
                                                                     c_.ctx->atRest(sk.p), c_.resolution());
            if (!ok)
                continue;
            if (transit.empty())
                transit = {W[k - i], sk.q};
            out.push_back(transferSegment(g, std::vector<Eigen::VectorXd>(W.begin(), W.begin() + (k - i) + 1)));
            out.push_back(transitSegment(sk.p, std::move(transit)));
            return k;
        }
        return i;
    }

    bool CGCPRefiner::cornerStep(const CGCPSpace &sp, const Sample &a, const Sample &b, bool transitFirst,
                                 std::vector<PathSegment> &out) const
    {
        const ManipulationContext &ctx = *c_.ctx;
        const CollisionWorld &cw = ctx.collision();
        const double res = c_.resolution();
        // the corner holds b's grasp at a's placement (transit first) or a's grasp at b's placement (transfer first)
        const Grasp &g = transitFirst ? b.g : a.g;
        const Placement &p = transitFirst ? a.p : b.p;
        Eigen::VectorXd qv;
        if (!fixJoints(sp, b.q, g, p, qv) || !(transitFirst ? ctx.validAtRest(qv, p) : ctx.validAttached(qv, g)))
            return false;
        PathSegment first = transitFirst ? transitSegment(p, {a.q, qv}) : transferSegment(g, {a.q, qv});
        PathSegment second = transitFirst ? transferSegment(g, {qv, b.q}) : transitSegment(p, {qv, b.q});
        if (!cw.motionValid(ctx.data(), a.q, qv, segmentObject(ctx, first), res) ||
            !cw.motionValid(ctx.data(), qv, b.q, segmentObject(ctx, second), res))
            return false;
        out.push_back(std::move(first));
        out.push_back(std::move(second));
        return true;
    }

    bool CGCPRefiner::singleStep(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                 std::vector<PathSegment> &out) const
    {
        const Sample si = at(sp, X, i), sn = at(sp, X, i + 1);
        return cornerStep(sp, si, sn, true, out) || cornerStep(sp, si, sn, false, out);
    }

    bool CGCPRefiner::refine(const CGCPSpace &sp, std::vector<Eigen::VectorXd> X, std::vector<PathSegment> &out)
    {
        const double res = c_.resolution();
        unsigned int insertions = 0;
        std::size_t i = 0;
        Sample cur = at(sp, X, 0);  // the grasp held and the joints at X[i]'s placement
        while (i + 1 < X.size())
        {
            if (c_.stop())
                return false;
            std::vector<Eigen::VectorXd> W;
            const std::size_t j = carry(sp, X, i, cur.g, cur.q, res, &W);
            if (j + 1 == X.size())
                return finish(sp, X, i, cur.g, W, out);
            // regrasp to the grasp that carries furthest (checked again at this step: it must get beyond j)
            bool regrasped = false;
            for (const Regrasp &r : regraspCandidates(sp, X, i, W))
            {
                if (carry(sp, X, r.k, r.g, r.q, res, nullptr) <= j)
                    continue;
                const Sample sk = at(sp, X, r.k);
                std::vector<Eigen::VectorXd> transit;
                if (!c_.transitPath(W[r.k - i], r.q, sk.p, transit))
                    continue;
                out.push_back(
                    transferSegment(cur.g, std::vector<Eigen::VectorXd>(W.begin(), W.begin() + (r.k - i) + 1)));
                out.push_back(transitSegment(sk.p, std::move(transit)));
                i = r.k;
                cur = Sample{r.q, r.g, sk.p};
                regrasped = true;
                break;
            }
            if (regrasped)
                continue;
            // no grasp gets further: the path's own samples
            const std::size_t k = releaseToPath(sp, X, i, cur.g, W, out);
            if (k > i)
            {
                i = k;
                cur = at(sp, X, i);
                continue;
            }
            const Sample own = at(sp, X, i);
            if (!sameGrasp(cur.g, own.g) || (cur.q - own.q).norm() > 0.0)
            {
                // held differently from the path at X[i]: back to the path's own grasp there
                std::vector<Eigen::VectorXd> transit;
                if (!c_.transitPath(cur.q, own.q, own.p, transit))
                    return false;
                out.push_back(transitSegment(own.p, std::move(transit)));
                cur = own;
                continue;
            }
            if (singleStep(sp, X, i, out))
            {
                ++i;
                cur = at(sp, X, i);
                continue;
            }
            // subdivide the geodesic step (midpoint projected onto CG∩CP) and try again
            Eigen::VectorXd xm = 0.5 * (X[i] + X[i + 1]);
            if ((X[i + 1] - X[i]).norm() < 1e-4 || ++insertions > 500 || !sp.project(xm) || !sp.isValid(xm))
            {
                OMPL_DEBUG("refine: step %zu/%zu cannot be made valid", i, X.size());
                return false;
            }
            X.insert(X.begin() + static_cast<long>(i) + 1, xm);
        }
        return true;
    }

    namespace
    {
        bool mergeable(const PathSegment &a, const PathSegment &b)
        {
            if (a.kind != b.kind)
                return false;
            return a.kind == PathSegment::Kind::Transit ? samePlacement(a.placement, b.placement)
                                                        : sameGrasp(a.grasp, b.grasp);
        }

        /** One pass: consecutive segments of one mode joined; true if any was. */
        bool joinSameMode(std::vector<PathSegment> &segs)
        {
            bool changed = false;
            std::vector<PathSegment> out;
            for (PathSegment &s : segs)
            {
                if (!out.empty() && mergeable(out.back(), s))
                {
                    out.back().waypoints.insert(out.back().waypoints.end(), s.waypoints.begin() + 1, s.waypoints.end());
                    changed = true;
                }
                else
                    out.push_back(std::move(s));
            }
            segs = std::move(out);
            return changed;
        }

        /** Removes the first zero-length inner segment whose neighbours can then be joined; true if one was. */
        bool dropEmptyBetweenMergeable(std::vector<PathSegment> &segs)
        {
            for (std::size_t k = 1; k + 1 < segs.size(); ++k)
                if (waypointsLength(segs[k].waypoints) == 0.0 && mergeable(segs[k - 1], segs[k + 1]))
                {
                    segs.erase(segs.begin() + static_cast<long>(k));
                    return true;
                }
            return false;
        }
    }  // namespace

    void mergeSegments(std::vector<PathSegment> &segs)
    {
        bool changed = true;
        while (changed)
        {
            changed = joinSameMode(segs);
            if (segs.size() > 1 && dropEmptyBetweenMergeable(segs))
                changed = true;
        }
        // waypoints closer than kDuplicateWaypoint to the previous kept one are dropped (a projection's residual
        // leaves a node's joints and the refinement's first sample 1e-9 apart: a motion in which the object does not
        // move, which the top-level space would read as a transit); the segment keeps its exact ends
        for (PathSegment &s : segs)
        {
            if (s.waypoints.empty())
                continue;
            std::vector<Eigen::VectorXd> w;
            for (const Eigen::VectorXd &q : s.waypoints)
                if (w.empty() || (q - w.back()).norm() > kDuplicateWaypoint)
                    w.push_back(q);
            if (w.size() == 1)
                w.push_back(s.waypoints.back());
            else
                w.back() = s.waypoints.back();
            s.waypoints = std::move(w);
        }
    }
}  // namespace ompl_manip
