// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/RegraspRemoval.h"

#include <algorithm>
#include <cmath>

#include "ompl_manip/planners/ApproachMotions.h"
#include "ompl_manip/planners/CGCPRefinement.h"
#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    namespace
    {
        /** Whether \e segs alternates transit, transfer, ..., transit (transfers at the odd indices). */
        bool alternates(const std::vector<PathSegment> &segs)
        {
            if (segs.size() < 3 || segs.size() % 2 == 0)
                return false;
            for (std::size_t k = 0; k < segs.size(); ++k)
                if ((segs[k].kind == PathSegment::Kind::Transfer) != (k % 2 == 1))
                    return false;
            return true;
        }

        /** The tracking steps of the motion from \e a to \e b: joint steps of at most kTrackStep (max norm). */
        int trackSteps(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
        {
            return std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / RegraspRemover::kTrackStep)));
        }

        /** \e a followed by \e b without b's first waypoint (the same configuration as a's last). */
        std::vector<Eigen::VectorXd> joined(std::vector<Eigen::VectorXd> a, const std::vector<Eigen::VectorXd> &b)
        {
            a.insert(a.end(), b.begin() + (b.empty() ? 0 : 1), b.end());
            return a;
        }
    }  // namespace

    bool RegraspRemover::track(const PathSegment &s, const Grasp &g, bool backward,
                               std::vector<Eigen::VectorXd> &W) const
    {
        const ManipulationContext &ctx = *c_.ctx;
        const ManipulationProblem &pb = ctx.problem();
        // gripper of g = object * gripperInObject(g), object = gripper of s.grasp * gripperInObject(s.grasp)^-1
        const Pose change = pb.gripperInObject(s.grasp).inverse() * pb.gripperInObject(g);
        const ObjectState held = ctx.attached(g);
        const double res = c_.resolution();
        const CartesianLineOptions options;
        std::vector<Eigen::VectorXd> source = s.waypoints;
        if (backward)
            std::reverse(source.begin(), source.end());
        for (std::size_t k = 1; k < source.size(); ++k)
        {
            const Eigen::VectorXd &a = source[k - 1], &b = source[k];
            const int n = trackSteps(a, b);
            for (int t = 1; t <= n; ++t)
            {
                if (c_.stop())
                    return false;
                const Pose target = ctx.gripperPose(a + (b - a) * (static_cast<double>(t) / n)) * change;
                const Eigen::VectorXd &last = W.back();
                // first-order prediction from the last step: fewer iterations, and the same branch of the arm
                Eigen::VectorXd q = W.size() < 2 ? last : Eigen::VectorXd(2.0 * last - W[W.size() - 2]);
                if (!moveGripperTo(ctx, target, q, options) ||
                    (q - last).cwiseAbs().maxCoeff() > options.maxJointStep || !ctx.withinBounds(q) ||
                    !solutionMotionValid(ctx, last, q, held, res))
                    return false;
                W.push_back(std::move(q));
            }
        }
        return true;
    }

    std::vector<Eigen::VectorXd> RegraspRemover::thin(const std::vector<Eigen::VectorXd> &W, const Grasp &g) const
    {
        const ManipulationContext &ctx = *c_.ctx;
        const ObjectState held = ctx.attached(g);
        const double res = c_.resolution();
        std::vector<Eigen::VectorXd> out;
        if (W.empty())
            return out;
        out.push_back(W.front());
        std::size_t i = 0;
        while (i + 1 < W.size())
        {
            std::size_t best = i + 1;
            for (std::size_t jump = 2; i + jump < W.size(); jump *= 2)
            {
                if (!solutionMotionValid(ctx, W[i], W[i + jump], held, res))
                    break;
                best = i + jump;
            }
            out.push_back(W[best]);
            i = best;
        }
        return out;
    }

    bool RegraspRemover::keepsApproachMotions(const Eigen::VectorXd &q, const Grasp &g, const Placement &p) const
    {
        return !c_.ctx->problem().asksForApproachMotions() ||
               approachMotionsFeasible(*c_.ctx, q, g, p, c_.resolution());
    }

    bool RegraspRemover::extendForward(std::vector<PathSegment> &segs, std::size_t a)
    {
        const Grasp g = segs[a].grasp;
        // W: the joints holding g through the later transfers; ends[r]: W's size at the end of transfer a + 2 (r + 1)
        std::vector<Eigen::VectorXd> W{segs[a].waypoints.back()};
        std::vector<std::size_t> ends;
        for (std::size_t b = a + 2; b + 1 < segs.size() && track(segs[b], g, false, W); b += 2)
            ends.push_back(W.size());
        unsigned int tries = 0;
        for (std::size_t r = ends.size(); r-- > 0 && tries < c_.params.removalQueries && !c_.stop();)
        {
            const std::size_t b = a + 2 * (r + 1);
            const PathSegment &release = segs[b + 1];
            const Eigen::VectorXd &q = W[ends[r] - 1];
            if (!keepsApproachMotions(q, g, release.placement))
                continue;
            ++tries;
            std::vector<Eigen::VectorXd> transit;
            if (!c_.transitPath(q, release.waypoints.back(), release.placement, transit))
                continue;
            const std::vector<Eigen::VectorXd> carried(W.begin(), W.begin() + static_cast<long>(ends[r]));
            PathSegment carry = transferSegment(g, joined(segs[a].waypoints, thin(carried, g)));
            std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(a));
            out.push_back(std::move(carry));
            out.push_back(transitSegment(release.placement, std::move(transit)));
            out.insert(out.end(), segs.begin() + static_cast<long>(b) + 2, segs.end());
            segs = std::move(out);
            return true;
        }
        return false;
    }

    std::size_t RegraspRemover::extendBackward(std::vector<PathSegment> &segs, std::size_t b)
    {
        const Grasp g = segs[b].grasp;
        // W: the joints holding g back through the earlier transfers; starts[r]: W's size at the start of b - 2 (r + 1)
        std::vector<Eigen::VectorXd> W{segs[b].waypoints.front()};
        std::vector<std::size_t> starts;
        for (std::size_t a = b; a >= 3 && track(segs[a - 2], g, true, W); a -= 2)
            starts.push_back(W.size());
        unsigned int tries = 0;
        for (std::size_t r = starts.size(); r-- > 0 && tries < c_.params.removalQueries && !c_.stop();)
        {
            const std::size_t a = b - 2 * (r + 1);
            const PathSegment &grasp = segs[a - 1];
            const Eigen::VectorXd &q = W[starts[r] - 1];
            if (!keepsApproachMotions(q, g, grasp.placement))
                continue;
            ++tries;
            std::vector<Eigen::VectorXd> transit;
            if (!c_.transitPath(grasp.waypoints.front(), q, grasp.placement, transit))
                continue;
            std::vector<Eigen::VectorXd> carried(W.begin(), W.begin() + static_cast<long>(starts[r]));
            std::reverse(carried.begin(), carried.end());
            PathSegment carry = transferSegment(g, joined(thin(carried, g), segs[b].waypoints));
            std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(a) - 1);
            out.push_back(transitSegment(grasp.placement, std::move(transit)));
            out.push_back(std::move(carry));
            out.insert(out.end(), segs.begin() + static_cast<long>(b) + 1, segs.end());
            segs = std::move(out);
            return a;
        }
        return b;
    }

    bool RegraspRemover::replaceAround(std::vector<PathSegment> &segs, std::size_t k)
    {
        const ManipulationContext &ctx = *c_.ctx;
        const Placement p = segs[k].placement;
        const int cls = segs[k - 1].grasp.graspClass;
        struct Candidate
        {
            Grasp g;
            // joints tracked from the regrasp's placement backwards and forwards, cut at the last whole transfer
            std::vector<Eigen::VectorXd> back, forward;
            std::size_t nb{0}, nf{0};  // whole transfers tracked backwards and forwards
        };
        std::vector<Candidate> candidates;
        for (unsigned int i = 0; i < kSampledGrasps && !c_.stop(); ++i)
        {
            Candidate cand;
            cand.g = ctx.sampleGrasp(*c_.rng, cls);
            Eigen::VectorXd q;
            if (!ctx.ik().solve(ctx.graspTarget(p, cand.g), segs[k].waypoints.front(), *c_.rng, ctx.data().kinematics,
                                q) ||
                !ctx.validAtRest(q, p) || !ctx.validAttached(q, cand.g))
                continue;
            cand.back.assign(1, q);
            std::size_t whole = 1;
            // transfers k - 1, k - 3, ..., 1 (odd indices), backwards
            for (std::size_t a = k; a >= 2 && track(segs[a - 1], cand.g, true, cand.back); a -= 2, ++cand.nb)
                whole = cand.back.size();
            cand.back.resize(whole);
            cand.forward.assign(1, q);
            whole = 1;
            for (std::size_t b = k + 1; b + 1 < segs.size() && track(segs[b], cand.g, false, cand.forward);
                 b += 2, ++cand.nf)
                whole = cand.forward.size();
            cand.forward.resize(whole);
            if (cand.nb + cand.nf >= 2)
                candidates.push_back(std::move(cand));
        }
        // the furthest reaching first (stable: ties keep the sampling order)
        std::stable_sort(candidates.begin(), candidates.end(),
                         [](const Candidate &x, const Candidate &y) { return x.nb + x.nf > y.nb + y.nf; });
        unsigned int tries = 0;
        for (Candidate &cand : candidates)
        {
            if (tries >= c_.params.removalQueries || c_.stop())
                break;
            const std::size_t before = k - 2 * cand.nb, after = k + 2 * cand.nf;  // the transits around the carry
            const Eigen::VectorXd &first = cand.back.back(), &last = cand.forward.back();
            const Placement &pb = segs[before].placement, &pa = segs[after].placement;
            if (!keepsApproachMotions(first, cand.g, pb) || !keepsApproachMotions(last, cand.g, pa))
                continue;
            ++tries;
            std::vector<Eigen::VectorXd> in, out;
            if (!c_.transitPath(segs[before].waypoints.front(), first, pb, in) ||
                !c_.transitPath(last, segs[after].waypoints.back(), pa, out))
                continue;
            std::vector<Eigen::VectorXd> carried =
                thin(std::vector<Eigen::VectorXd>(cand.back.rbegin(), cand.back.rend()), cand.g);
            carried = joined(std::move(carried), thin(cand.forward, cand.g));
            std::vector<PathSegment> rewritten(segs.begin(), segs.begin() + static_cast<long>(before));
            rewritten.push_back(transitSegment(pb, std::move(in)));
            rewritten.push_back(transferSegment(cand.g, std::move(carried)));
            rewritten.push_back(transitSegment(pa, std::move(out)));
            rewritten.insert(rewritten.end(), segs.begin() + static_cast<long>(after) + 1, segs.end());
            segs = std::move(rewritten);
            return true;
        }
        return false;
    }

    bool RegraspRemover::graspAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed,
                                 Eigen::VectorXd &q) const
    {
        const ManipulationContext &ctx = *c_.ctx;
        return ctx.ik().solve(ctx.graspTarget(p, g), seed, *c_.rng, ctx.data().kinematics, q) &&
               ctx.validAtRest(q, p) && ctx.validAttached(q, g) && keepsApproachMotions(q, g, p);
    }

    bool RegraspRemover::bridgeForward(std::vector<PathSegment> &segs, std::size_t k)
    {
        const Grasp g = segs[k - 1].grasp;
        const Placement p = segs[k + 2].placement;  // where transfer k + 1 leaves the object
        Eigen::VectorXd q;
        if (!graspAt(p, g, segs[k + 1].waypoints.back(), q))
            return false;
        // g follows transfer k + 1's object as far as it can; the sub-query carries it on from there
        std::vector<Eigen::VectorXd> W{segs[k - 1].waypoints.back()}, carry, transit;
        track(segs[k + 1], g, false, W);
        if (c_.stop() || !c_.transferPath(W.back(), q, g, carry) ||
            !c_.transitPath(q, segs[k + 2].waypoints.back(), p, transit))
            return false;
        std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(k) - 1);
        out.push_back(transferSegment(g, joined(joined(segs[k - 1].waypoints, thin(W, g)), carry)));
        out.push_back(transitSegment(p, std::move(transit)));
        out.insert(out.end(), segs.begin() + static_cast<long>(k) + 3, segs.end());
        segs = std::move(out);
        return true;
    }

    bool RegraspRemover::bridgeBackward(std::vector<PathSegment> &segs, std::size_t k)
    {
        const Grasp g = segs[k + 1].grasp;
        const Placement p = segs[k - 2].placement;  // where transfer k - 1 takes the object from
        Eigen::VectorXd q;
        if (!graspAt(p, g, segs[k - 1].waypoints.front(), q))
            return false;
        // g follows transfer k - 1's object backwards as far as it can; the sub-query brings it there
        std::vector<Eigen::VectorXd> W{segs[k + 1].waypoints.front()}, carry, transit;
        track(segs[k - 1], g, true, W);
        if (c_.stop() || !c_.transferPath(q, W.back(), g, carry) ||
            !c_.transitPath(segs[k - 2].waypoints.front(), q, p, transit))
            return false;
        std::reverse(W.begin(), W.end());
        std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(k) - 2);
        out.push_back(transitSegment(p, std::move(transit)));
        out.push_back(transferSegment(g, joined(joined(std::move(carry), thin(W, g)), segs[k + 1].waypoints)));
        out.insert(out.end(), segs.begin() + static_cast<long>(k) + 2, segs.end());
        segs = std::move(out);
        return true;
    }

    bool RegraspRemover::meetAcross(std::vector<PathSegment> &segs, std::size_t k)
    {
        const ManipulationContext &ctx = *c_.ctx;
        const PathSegment &mid = segs[k + 1];
        const Grasp g1 = segs[k - 1].grasp, g3 = segs[k + 3].grasp;
        // the earlier grasp forwards and the later one backwards over the transfer between the two regrasps: step i
        // of the one is step n - i of the other (track() subdivides each motion the same way in both directions)
        std::vector<Eigen::VectorXd> W1{segs[k - 1].waypoints.back()}, W3{segs[k + 3].waypoints.front()};
        track(mid, g1, false, W1);
        track(mid, g3, true, W3);
        std::vector<Eigen::VectorXd> steps{mid.waypoints.front()};
        for (std::size_t m = 1; m < mid.waypoints.size(); ++m)
        {
            const Eigen::VectorXd &a = mid.waypoints[m - 1], &b = mid.waypoints[m];
            const int n = trackSteps(a, b);
            for (int t = 1; t <= n; ++t)
                steps.push_back(a + (b - a) * (static_cast<double>(t) / n));
        }
        const std::size_t n = steps.size() - 1;
        if (W1.size() + W3.size() < n + 2)
            return false;  // the two reaches do not overlap
        const Pose inObject2 = ctx.problem().gripperInObject(mid.grasp).inverse();
        unsigned int tries = 0;
        for (std::size_t j = W1.size() - 1; j + W3.size() >= n + 1 && tries < c_.params.removalQueries && !c_.stop();
             --j)
        {
            // at either end of the transfer the object rests where the path releases it already, held there by the
            // path's own joints (W1[0] before the transfer, W3[0] after it): kept as they are, no gap to the segments
            // kept; inside it, IK at the placement found corrects the tracked joints
            const bool first = j == 0, last = j == n;
            Placement p;
            if (first)
                p = segs[k].placement;
            else if (last)
                p = segs[k + 2].placement;
            else if (!ctx.findPlacement(ctx.gripperPose(steps[j]) * inObject2, p))
                continue;
            Eigen::VectorXd q1 = W1[j], q3 = W3[n - j];
            const bool ok = (first || (graspAt(p, g1, W1[j], q1) &&
                                       solutionMotionValid(ctx, W1[j - 1], q1, ctx.attached(g1), c_.resolution()))) &&
                            (last || (graspAt(p, g3, W3[n - j], q3) &&
                                      solutionMotionValid(ctx, q3, W3[n - j - 1], ctx.attached(g3), c_.resolution())));
            ++tries;
            std::vector<Eigen::VectorXd> transit;
            if (ok && c_.transitPath(q1, q3, p, transit))
            {
                std::vector<Eigen::VectorXd> carry1(W1.begin(), W1.begin() + static_cast<long>(j));
                carry1.push_back(q1);
                std::vector<Eigen::VectorXd> carry3(W3.begin(), W3.begin() + static_cast<long>(n - j));
                carry3.push_back(q3);
                std::reverse(carry3.begin(), carry3.end());
                std::vector<PathSegment> out(segs.begin(), segs.begin() + static_cast<long>(k) - 1);
                out.push_back(transferSegment(g1, joined(segs[k - 1].waypoints, thin(carry1, g1))));
                out.push_back(transitSegment(p, std::move(transit)));
                out.push_back(transferSegment(g3, joined(thin(carry3, g3), segs[k + 3].waypoints)));
                out.insert(out.end(), segs.begin() + static_cast<long>(k) + 4, segs.end());
                segs = std::move(out);
                return true;
            }
            if (j == 0)
                break;
        }
        return false;
    }

    bool RegraspRemover::carryOrTransit(bool plan, const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Grasp *g,
                                        const Placement *p, std::vector<Eigen::VectorXd> &path)
    {
        if (plan)
            return g != nullptr ? c_.transferPath(a, b, *g, path) : c_.transitPath(a, b, *p, path);
        if (g != nullptr)
            return c_.straightTransfer(a, b, *g, path);
        ScopedTimer timer(*c_.timeTransit);
        return c_.transit->straightLine(a, b, c_.ctx->atRest(*p), path);
    }

    bool RegraspRemover::shortcutAcross(std::vector<PathSegment> &segs, std::size_t i, std::size_t j)
    {
        const ManipulationContext &ctx = *c_.ctx;
        const PathSegment &pick = segs[i], &drop = segs[j];
        const PathSegment &after = segs[i + 1], &before = segs[j - 1];
        unsigned int queries = 0;
        for (unsigned int d = 0; d < kSampledGrasps + 2 && queries < c_.params.removalQueries && !c_.stop(); ++d)
        {
            // the path's own grasps first, each held where the path holds it already (its joints kept: no new
            // transit at that end), then grasps sampled in the classes of the two ends
            const bool ownI = d == 0, ownJ = d == 1;
            const Grasp g = ownI   ? after.grasp
                            : ownJ ? before.grasp
                                   : ctx.sampleGrasp(*c_.rng, (d % 2 == 0 ? after : before).grasp.graspClass);
            Eigen::VectorXd qi = after.waypoints.front(), qj = before.waypoints.back();
            if ((!ownI && !graspAt(pick.placement, g, after.waypoints.front(), qi)) ||
                (!ownJ && !graspAt(drop.placement, g, before.waypoints.back(), qj)))
                continue;
            const bool plan = queries++ == 0 && shortcutPlans_ > 0;
            shortcutPlans_ -= plan ? 1 : 0;
            std::vector<Eigen::VectorXd> carry, in, out;
            if (!carryOrTransit(plan, qi, qj, &g, nullptr, carry) ||
                (!ownI && !carryOrTransit(plan, pick.waypoints.front(), qi, nullptr, &pick.placement, in)) ||
                (!ownJ && !carryOrTransit(plan, qj, drop.waypoints.back(), nullptr, &drop.placement, out)))
                continue;
            std::vector<PathSegment> rewritten(segs.begin(), segs.begin() + static_cast<long>(i));
            rewritten.push_back(ownI ? pick : transitSegment(pick.placement, std::move(in)));
            rewritten.push_back(transferSegment(g, std::move(carry)));
            rewritten.push_back(ownJ ? drop : transitSegment(drop.placement, std::move(out)));
            rewritten.insert(rewritten.end(), segs.begin() + static_cast<long>(j) + 1, segs.end());
            segs = std::move(rewritten);
            return true;
        }
        return j >= i + 6 && regraspAcross(segs, i, j);
    }

    bool RegraspRemover::regraspAcross(std::vector<PathSegment> &segs, std::size_t i, std::size_t j)
    {
        const ManipulationContext &ctx = *c_.ctx;
        const PathSegment &after = segs[i + 1], &before = segs[j - 1];
        const Grasp &ga = after.grasp, &gb = before.grasp;
        unsigned int queries = 0;
        for (unsigned int d = 0; d < kShortcutPlacements && queries < c_.params.removalQueries && !c_.stop(); ++d)
        {
            // a placement where the grasp the path picks the object up with at i and the one it puts it down with at
            // j both hold it, IK seeded by their joints at the other end of their transfers
            const Placement p = ctx.samplePlacement(*c_.rng);
            Eigen::VectorXd qa, qb;
            if (!graspAt(p, ga, after.waypoints.back(), qa) || !graspAt(p, gb, before.waypoints.front(), qb))
                continue;
            const bool plan = queries++ == 0 && shortcutPlans_ > 0;
            shortcutPlans_ -= plan ? 1 : 0;
            std::vector<Eigen::VectorXd> carryA, transit, carryB;
            if (!carryOrTransit(plan, after.waypoints.front(), qa, &ga, nullptr, carryA) ||
                !carryOrTransit(plan, qb, before.waypoints.back(), &gb, nullptr, carryB) ||
                !carryOrTransit(plan, qa, qb, nullptr, &p, transit))
                continue;
            std::vector<PathSegment> rewritten(segs.begin(), segs.begin() + static_cast<long>(i) + 1);
            rewritten.push_back(transferSegment(ga, std::move(carryA)));
            rewritten.push_back(transitSegment(p, std::move(transit)));
            rewritten.push_back(transferSegment(gb, std::move(carryB)));
            rewritten.insert(rewritten.end(), segs.begin() + static_cast<long>(j), segs.end());
            segs = std::move(rewritten);
            return true;
        }
        return false;
    }

    void RegraspRemover::shortcutRegrasps(std::vector<PathSegment> &segs)
    {
        shortcutPlans_ = c_.params.removalQueries;
        for (bool changed = true; changed && !c_.stop();)
        {
            changed = false;
            const std::size_t m = segs.size() / 2;  // transits 0, 2, ..., 2m
            for (std::size_t span = m; span >= 2 && !changed && !c_.stop(); --span)
                for (std::size_t i = 0; i + span <= m && !changed && !c_.stop(); ++i)
                    changed = shortcutAcross(segs, 2 * i, 2 * (i + span));
        }
    }

    void RegraspRemover::removeRegrasps(std::vector<PathSegment> &segs)
    {
        mergeSegments(segs);
        if (!alternates(segs))
            return;
        for (std::size_t a = 1; a + 2 < segs.size() && !c_.stop();)
            if (!extendForward(segs, a))
                a += 2;
        for (std::size_t b = segs.size() - 2; b >= 3 && !c_.stop();)
        {
            const std::size_t moved = extendBackward(segs, b);
            b = moved == b ? b - 2 : moved;
        }
        for (std::size_t k = 2; k + 2 < segs.size() && !c_.stop();)
            if (!replaceAround(segs, k))
                k += 2;
        {
            // meeting and planned passes, with the whole budget: a success removes a regrasp
            const FullBudgetScope full(c_);
            for (std::size_t k = 2; k + 4 < segs.size() && !c_.stop();)
                if (!meetAcross(segs, k))
                    k += 2;
            // both rewrites leave a later regrasp (if any) at transit k
            for (std::size_t k = 2; k + 2 < segs.size() && !c_.stop();)
                if (!bridgeForward(segs, k) && !bridgeBackward(segs, k))
                    k += 2;
        }
        // the shortcut pass last and with the adaptive budgets: it tries many pairs of placements, most of them in
        // vain, and it removes what the passes above could not (a run of short re-grips)
        shortcutRegrasps(segs);
        mergeSegments(segs);
    }
}  // namespace ompl_manip
