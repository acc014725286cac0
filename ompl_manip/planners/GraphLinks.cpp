// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/GraphLinks.h"

#include <algorithm>
#include <cstddef>
#include <map>

#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    bool GraphLinker::linkToNearest(const CGCPSpace &sp, const Eigen::VectorXd &xn,
                                    std::vector<std::pair<double, int>> cands, ManipulationEdge &edge)
    {
        std::sort(cands.begin(), cands.end());
        if (cands.size() > c_.params.linkCandidates)
            cands.resize(c_.params.linkCandidates);
        for (const auto &cand : cands)
        {
            if (c_.stop())
                return false;
            std::vector<Eigen::VectorXd> geo;
            if (sp.connect(xn, c_.pack(c_.graph.node(cand.second)), &geo))
            {
                edge = c_.cgcpEdge(cand.second, std::move(geo));
                return true;
            }
        }
        return false;
    }

    bool GraphLinker::linkedInGnP(const ManipulationNode &n, int comp, ManipulationEdge &edge, int nodeIndex)
    {
        if (!c_.params.expandInCGCP || n.kind != ManipulationNode::Kind::CGCP)
            return false;
        ScopedTimer timer(*c_.timeCGCP);
        const CGCPSpace *sp = c_.pairSpace(n.grasp.graspClass, n.placement.region);
        const Eigen::VectorXd xn = sp->pack(n.q, n.grasp, n.placement);
        std::vector<std::pair<double, int>> cands;
        for (int m : c_.graph.pairNodes(n.grasp.graspClass, n.placement.region))
            if (m != nodeIndex && c_.graph.component(m) == comp)
                cands.emplace_back((c_.pack(c_.graph.node(m)) - xn).norm(), m);
        return linkToNearest(*sp, xn, std::move(cands), edge);
    }

    bool GraphLinker::linksToComponents(const ManipulationNode &n, std::vector<ManipulationEdge> &links,
                                        const std::set<int> &skip)
    {
        if (c_.stop())
            return false;
        if (!c_.params.expandInCGCP || n.kind != ManipulationNode::Kind::CGCP)
            return true;
        ScopedTimer timer(*c_.timeCGCP);
        const CGCPSpace *sp = c_.pairSpace(n.grasp.graspClass, n.placement.region);
        const Eigen::VectorXd xn = sp->pack(n.q, n.grasp, n.placement);
        // the pair's nodes by component, in one pass (the graph may hold thousands of nodes in hundreds of
        // components); components in ascending order of their representative
        std::map<int, std::vector<std::pair<double, int>>> byComponent;
        for (int m : c_.graph.pairNodes(n.grasp.graspClass, n.placement.region))
        {
            const int comp = c_.graph.component(m);
            if (skip.count(comp) == 0)
                byComponent[comp].emplace_back((c_.pack(c_.graph.node(m)) - xn).norm(), m);
        }
        for (auto &kv : byComponent)
        {
            if (c_.stop())
                return false;
            ManipulationEdge e;
            if (linkToNearest(*sp, xn, std::move(kv.second), e))
                links.push_back(std::move(e));
        }
        return !c_.stop();
    }

    bool GraphLinker::explorationTransit(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Placement &p,
                                         PathSegment &segment, bool &lazy)
    {
        lazy = false;
        std::vector<Eigen::VectorXd> w;
        if (c_.params.lazyTransits)
        {
            ScopedTimer timer(*c_.timeTransit);
            lazy = !c_.transit->straightLine(a, b, c_.ctx->atRest(p), w);
            if (lazy)
                w = {a, b};
        }
        else if (!c_.transitPath(a, b, p, w))
            return false;
        segment = transitSegment(p, std::move(w));
        return true;
    }

    bool GraphLinker::planLazySegment(ManipulationEdge &E)
    {
        if (E.lazySegment < 0)
            return true;
        const ResolutionScope explore(c_, c_.params.exploreStep());
        PathSegment &s = E.segments[static_cast<std::size_t>(E.lazySegment)];
        std::vector<Eigen::VectorXd> w;
        if (!c_.transitPath(s.waypoints.front(), s.waypoints.back(), s.placement, w))
            return false;
        s.waypoints = std::move(w);
        E.lazySegment = -1;
        E.length = segmentsLength(E.segments);
        return true;
    }

    bool GraphLinker::linkedOutOfGnPPair(const ManipulationNode &n, const ManipulationNode &m,
                                         std::vector<PathSegment> &segs, int &lazySegment)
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
        if (n.kind != ManipulationNode::Kind::CGCP || m.kind != ManipulationNode::Kind::CGCP)
            return false;
        if (sameGrasp(n.grasp, m.grasp))
        {
            if (!c_.transferPath(n.q, m.q, n.grasp, p1))
                return false;
            segs.push_back(transferSegment(n.grasp, p1));
            return true;
        }
        ManipulationNode v;
        // transit N -> Nv1 then transfer Nv1 -> Nij; Nv1 holds Nij's grasp: IK seeded by Nij first (a short
        // transfer, the free robot makes the long way), then by N. The transfer is planned first: it is the sub-query
        // that usually fails (the object cannot be carried across), and a transit planned before a failing transfer
        // is wasted.
        if (!c_.stop() && nodes_.nodeAt(n.placement, m.grasp, m.q, v, &n.q) && c_.transferPath(v.q, m.q, m.grasp, p2) &&
            explorationTransit(n.q, v.q, n.placement, t, lazy))
        {
            segs.push_back(std::move(t));
            segs.push_back(transferSegment(m.grasp, p2));
            lazySegment = lazy ? 0 : -1;
            return true;
        }
        // transfer N -> Nv2 then transit Nv2 -> Nij; Nv2 holds N's grasp: seeded by N first
        if (!c_.stop() && nodes_.nodeAt(m.placement, n.grasp, n.q, v, &m.q) && c_.transferPath(n.q, v.q, n.grasp, p1) &&
            explorationTransit(v.q, m.q, m.placement, t, lazy))
        {
            segs.push_back(transferSegment(n.grasp, p1));
            segs.push_back(std::move(t));
            lazySegment = lazy ? 1 : -1;
            return true;
        }
        return false;
    }

    double GraphLinker::objectDistance(int a, int b) const
    {
        return (c_.problem->objectPose(c_.graph.node(a).placement).translation() -
                c_.problem->objectPose(c_.graph.node(b).placement).translation())
            .norm();
    }

    std::map<int, std::vector<int>> GraphLinker::transferTargets(int n, std::size_t k) const
    {
        const int own = c_.graph.component(n);
        std::map<int, std::vector<std::pair<double, int>>> byComponent;
        for (std::size_t m = 0; m < c_.graph.numNodes(); ++m)
        {
            const int mi = static_cast<int>(m);
            const int comp = c_.graph.component(mi);
            if (comp != own && c_.graph.node(mi).kind == ManipulationNode::Kind::CGCP &&
                c_.triedPairs.count(std::minmax(n, mi)) == 0)
                byComponent[comp].emplace_back(objectDistance(n, mi), mi);
        }
        std::map<int, std::vector<int>> out;
        for (auto &kv : byComponent)
        {
            std::vector<std::pair<double, int>> &cands = kv.second;
            const std::size_t keep = std::min(k, cands.size());
            std::partial_sort(cands.begin(), cands.begin() + static_cast<std::ptrdiff_t>(keep), cands.end());
            std::vector<int> &ids = out[kv.first];
            for (std::size_t i = 0; i < keep; ++i)
                ids.push_back(cands[i].second);
        }
        return out;
    }

    bool GraphLinker::linkedOutOfGnP(int n, const std::vector<int> &cands, ManipulationEdge &edge)
    {
        for (int m : cands)
        {
            if (c_.stop())
                return false;
            c_.triedPairs.insert(std::minmax(n, m));
            std::vector<PathSegment> segs;
            int lazySegment = -1;
            if (!linkedOutOfGnPPair(c_.graph.node(n), c_.graph.node(m), segs, lazySegment))
                continue;
            edge = ManipulationEdge();
            edge.a = n;
            edge.b = m;
            if (segs.size() > 1)
                edge.kind = ManipulationEdgeKind::TransitTransfer;
            else
                edge.kind = segs[0].kind == PathSegment::Kind::Transit ? ManipulationEdgeKind::Transit
                                                                       : ManipulationEdgeKind::Transfer;
            edge.length = segmentsLength(segs);
            // a transit between two grasping nodes is a regrasp (a transfer alone is not)
            edge.regrasps = edge.kind == ManipulationEdgeKind::Transfer ? 0 : 1;
            edge.segments = std::move(segs);
            edge.lazySegment = lazySegment;
            return true;
        }
        return false;
    }
}  // namespace ompl_manip
