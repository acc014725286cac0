// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/CGCPRefinement.h"

#include <ompl/util/Console.h>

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
                                   std::vector<Eigen::VectorXd> &W) const
    {
        const Sample si = at(sp, X, i);
        const ObjectState held = c_.ctx->attached(si.g);
        W = {si.q};
        std::size_t j = i;
        while (j + 1 < X.size())
        {
            const Sample sn = at(sp, X, j + 1);
            Eigen::VectorXd qn;
            if (!fixJoints(sp, W.back(), si.g, sn.p, qn))
            {
                OMPL_DEBUG("refine: transfer stops at %zu/%zu: no joint solution", j + 1, X.size());
                break;
            }
            if (!c_.ctx->validAttached(qn, si.g))
            {
                OMPL_DEBUG("refine: transfer stops at %zu/%zu: invalid held state", j + 1, X.size());
                break;
            }
            if (!c_.ctx->collision().motionValid(c_.ctx->data(), W.back(), qn, held, c_.ctx->resolution()))
            {
                OMPL_DEBUG("refine: transfer stops at %zu/%zu: motion in collision", j + 1, X.size());
                break;
            }
            W.push_back(qn);
            ++j;
        }
        return j;
    }

    std::size_t CGCPRefiner::release(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                     const std::vector<Eigen::VectorXd> &W, std::vector<PathSegment> &out)
    {
        const Grasp g = at(sp, X, i).g;
        const std::size_t j = i + W.size() - 1;
        for (std::size_t k = j; k > i; --k)
        {
            // release at p_k and move to the geodesic's grasp there: for the longest transfer a transit sub-query
            // (straight line, then the transit planner), for shorter ones the straight line only
            const Sample sk = at(sp, X, k);
            std::vector<Eigen::VectorXd> transit;
            const bool ok = k == j ? c_.transitPath(W[k - i], sk.q, sk.p, transit)
                                   : c_.ctx->collision().motionValid(c_.ctx->data(), W[k - i], sk.q,
                                                                     c_.ctx->atRest(sk.p), c_.ctx->resolution());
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

    bool CGCPRefiner::singleStep(const CGCPSpace &sp, const std::vector<Eigen::VectorXd> &X, std::size_t i,
                                 std::vector<PathSegment> &out) const
    {
        const ManipulationContext &ctx = *c_.ctx;
        const CollisionWorld &cw = ctx.collision();
        const double res = ctx.resolution();
        const Sample si = at(sp, X, i), sn = at(sp, X, i + 1);
        Eigen::VectorXd qv;
        if (fixJoints(sp, sn.q, sn.g, si.p, qv) && ctx.validAtRest(qv, si.p) &&
            cw.motionValid(ctx.data(), si.q, qv, ctx.atRest(si.p), res) &&
            cw.motionValid(ctx.data(), qv, sn.q, ctx.attached(sn.g), res))
        {
            out.push_back(transitSegment(si.p, {si.q, qv}));
            out.push_back(transferSegment(sn.g, {qv, sn.q}));
            return true;
        }
        if (fixJoints(sp, sn.q, si.g, sn.p, qv) && ctx.validAttached(qv, si.g) &&
            cw.motionValid(ctx.data(), si.q, qv, ctx.attached(si.g), res) &&
            cw.motionValid(ctx.data(), qv, sn.q, ctx.atRest(sn.p), res))
        {
            out.push_back(transferSegment(si.g, {si.q, qv}));
            out.push_back(transitSegment(sn.p, {qv, sn.q}));
            return true;
        }
        return false;
    }

    bool CGCPRefiner::refine(const CGCPSpace &sp, std::vector<Eigen::VectorXd> X, std::vector<PathSegment> &out)
    {
        unsigned int insertions = 0;
        std::size_t i = 0;
        while (i + 1 < X.size())
        {
            if (c_.stop())
                return false;
            std::vector<Eigen::VectorXd> W;
            carry(sp, X, i, W);
            const std::size_t k = release(sp, X, i, W, out);
            if (k > i)
            {
                i = k;
                continue;
            }
            if (singleStep(sp, X, i, out))
            {
                ++i;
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
}  // namespace ompl_manip
