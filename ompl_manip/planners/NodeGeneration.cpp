// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/NodeGeneration.h"

#include <algorithm>
#include <limits>
#include <map>

#include "ompl_manip/planners/ApproachMotions.h"
#include "ompl_manip/planners/PlannerUtil.h"

namespace ompl_manip
{
    bool NodeGenerator::solveNode(const CGCPSpace &sp, const Placement &p, const Grasp &g, const Eigen::VectorXd &seed,
                                  ManipulationNode &out)
    {
        Eigen::VectorXd q;
        if (!c_.ctx->ik().solve(c_.ctx->graspTarget(p, g), seed, *c_.rng, c_.ctx->data().kinematics, q))
            return false;
        Eigen::VectorXd x = sp.pack(q, g, p);
        if (!sp.constraint()->projectJoints(x) || !sp.isValid(x))
            return false;
        // (ApproachMotions.h) a node without its approach, retreat or lift is not kept (a no-op when
        // the problem asks for none of them)
        if (!approachMotionsFeasible(*c_.ctx, x.head(c_.ctx->dimension()), g, p, c_.resolution()))
            return false;
        out.kind = ManipulationNode::Kind::CGCP;
        out.q = x.head(c_.ctx->dimension());
        out.grasp = g;
        out.placement = p;
        return true;
    }

    bool NodeGenerator::newNode(ManipulationNode &out, const Placement *fixedPlacement, const Eigen::VectorXd *seed)
    {
        ScopedTimer timer(*c_.timeCGCP);
        for (unsigned int attempt = 0; attempt < c_.common->ikRetries && !c_.stop(); ++attempt)
        {
            Eigen::VectorXd s;
            bool seeded = attempt == 0 && seed != nullptr;
            if (seeded)
                s = *seed;
            // while the exploration is stalled, half the draws are uniform (no sample near a component, no IK seed
            // from a node): fresh components away from those that stopped growing
            const bool uniform = c_.stallLevel > 0 && c_.rng->uniform01() < 0.5;
            Placement p;
            if (fixedPlacement != nullptr)
                p = *fixedPlacement;
            else if (!seeded && !uniform && placementNearComponent(p, s))
                seeded = true;
            else
                p = c_.ctx->samplePlacement(*c_.rng);
            const Grasp g = c_.ctx->sampleGrasp(*c_.rng);
            const CGCPSpace *sp = c_.pairSpace(g.graspClass, p.region);
            if (sp == nullptr)
                continue;
            if (!seeded && (uniform || !nearestPairSeed(*sp, g, p, s)))
                s = c_.ctx->sampleConfiguration(*c_.rng);
            if (solveNode(*sp, p, g, s, out))
                return true;
        }
        return false;
    }

    int NodeGenerator::nodeOfRandomComponent()
    {
        std::map<int, std::vector<int>> byComponent;
        for (std::size_t i = 0; i < c_.graph.numNodes(); ++i)
            if (c_.graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                byComponent[c_.graph.component(static_cast<int>(i))].push_back(static_cast<int>(i));
        if (byComponent.empty())
            return -1;
        auto it = byComponent.begin();
        std::advance(it, c_.rng->uniformInt(0, static_cast<int>(byComponent.size()) - 1));
        return it->second[c_.rng->uniformInt(0, static_cast<int>(it->second.size()) - 1)];
    }

    int NodeGenerator::existingNode()
    {
        std::vector<int> ids;
        for (std::size_t i = 0; i < c_.graph.numNodes(); ++i)
            if (c_.graph.node(static_cast<int>(i)).kind == ManipulationNode::Kind::CGCP)
                ids.push_back(static_cast<int>(i));
        if (ids.empty())
            return -1;
        return ids[c_.rng->uniformInt(0, static_cast<int>(ids.size()) - 1)];
    }

    bool NodeGenerator::placementNearComponent(Placement &p, Eigen::VectorXd &seed)
    {
        const ManipulationPlannerParams &P = c_.params;
        if (!(P.nearSampleRatio > 0.0) || c_.rng->uniform01() >= P.nearSampleRatio)
            return false;
        const int ni = nodeOfRandomComponent();
        if (ni < 0)
            return false;
        const ManipulationNode &n = c_.graph.node(ni);
        const PlacementRegion &r = c_.problem->placements[n.placement.region];
        p = n.placement;
        p.x = std::clamp(p.x + c_.rng->gaussian(0.0, P.nearSampleStd), r.xMin, r.xMax);
        p.y = std::clamp(p.y + c_.rng->gaussian(0.0, P.nearSampleStd), r.yMin, r.yMax);
        p.theta = std::clamp(p.theta + c_.rng->gaussian(0.0, P.nearSampleStd), r.thetaMin, r.thetaMax);
        seed = n.q;
        return true;
    }

    bool NodeGenerator::nearestPairSeed(const CGCPSpace &sp, const Grasp &g, const Placement &p, Eigen::VectorXd &seed)
    {
        if (!(c_.params.ikSeedRatio > 0.0) || c_.rng->uniform01() >= c_.params.ikSeedRatio)
            return false;
        const std::vector<int> &ids = c_.graph.pairNodes(g.graspClass, p.region);
        if (ids.empty())
            return false;
        const int nq = static_cast<int>(c_.ctx->dimension());
        const Eigen::VectorXd target = sp.pack(Eigen::VectorXd::Zero(nq), g, p).tail(sp.ambientDimension() - nq);
        double best = std::numeric_limits<double>::infinity();
        for (int id : ids)
        {
            const double d = (c_.pack(c_.graph.node(id)).tail(target.size()) - target).norm();
            if (d < best)
            {
                best = d;
                seed = c_.graph.node(id).q;
            }
        }
        return true;
    }

    bool NodeGenerator::nodeAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed, ManipulationNode &out,
                               const Eigen::VectorXd *seed2)
    {
        ScopedTimer timer(*c_.timeCGCP);
        const CGCPSpace *sp = c_.pairSpace(g.graspClass, p.region);
        if (sp == nullptr)
            return false;
        for (unsigned int attempt = 0; attempt < std::max(1u, c_.common->ikRetries / 2) && !c_.stop(); ++attempt)
        {
            const Eigen::VectorXd s = attempt == 0                         ? seed
                                      : (attempt == 1 && seed2 != nullptr) ? *seed2
                                                                           : c_.ctx->sampleConfiguration(*c_.rng);
            if (solveNode(*sp, p, g, s, out))
                return true;
        }
        return false;
    }

    bool NodeGenerator::frontierNode(ManipulationNode &n1, ManipulationEdge &edge)
    {
        const int from = nodeOfRandomComponent();
        if (from < 0 || !c_.params.expandInCGCP)
            return false;
        ScopedTimer timer(*c_.timeCGCP);
        const ManipulationNode &nf = c_.graph.node(from);
        const CGCPSpace *sp = c_.pairSpace(nf.grasp.graspClass, nf.placement.region);
        const Eigen::VectorXd x0 = sp->pack(nf.q, nf.grasp, nf.placement);
        // towards a random grasp and placement with the node's joints: the projection moves the joints only as the
        // object requires (random joints would mostly walk the arm into the nearest obstacle); or (axis_walk_ratio)
        // towards the node's own state with one grasp or placement coordinate redrawn: a walk that moves the object
        // (or the grasp) in one direction only, e.g. the bar slid along the cage, where a random direction would soon
        // turn it into a wall
        Eigen::VectorXd target;
        const int nq = static_cast<int>(c_.ctx->dimension());
        const int dim = static_cast<int>(sp->ambientDimension());
        if (c_.rng->uniform01() < c_.params.axisWalkRatio && dim > nq)
        {
            target = x0;
            const int i = c_.rng->uniformInt(nq, dim - 1);
            target[i] = sp->sampleCoordinate(i, *c_.rng);
        }
        else
        {
            target = sp->sampleAmbient(*c_.rng);
            target.head(nq) = nf.q;
        }
        std::vector<Eigen::VectorXd> geo;
        sp->extend(x0, target, geo);
        if (geo.size() < 2 || !sp->isValid(geo.back()))
            return false;
        n1.kind = ManipulationNode::Kind::CGCP;
        sp->unpack(geo.back(), n1.q, n1.grasp, n1.placement);
        std::reverse(geo.begin(), geo.end());  // the edge goes from N1 (edge.a, set when added) to the node
        edge = c_.cgcpEdge(from, std::move(geo));
        return true;
    }
}  // namespace ompl_manip
