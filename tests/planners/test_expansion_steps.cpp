// SPDX-License-Identifier: BSD-3-Clause
// The exploration's steps (section 3.2 of the paper) on their own, on the pick_place problem with a graph built by
// the test: EXPAND_IN_GnP's visibility rule (Figure 5: a new node is kept as a guard when it links no component, as
// a connector when it links several, which it merges, and never when it links exactly one), and LINKED_OUT_OF_GnP
// (Figure 7): a transit then a transfer through the virtual node N_v1 = (p_N, g_M), or a transfer then a transit
// through N_v2 = (p_M, g_N), a transfer alone for one grasp, a transit alone for one placement.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "core_fixture.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/CGCPRefinement.h"
#include "ompl_manip/planners/ExpansionStrategies.h"
#include "ompl_manip/planners/GraphLinks.h"
#include "ompl_manip/planners/NodeGeneration.h"

using namespace ompl_manip;

namespace
{
    /** What EXPAND_IN_GnP did to the graph over a run of calls. */
    struct VisibilityCounts
    {
        unsigned int guards{0}, connectors{0}, singleLinks{0}, notKept{0};
        /** Per call: the number of links of the node kept, -1 when none was. */
        std::vector<int> outcomes;
    };
}  // namespace

class ExpansionStepsTest : public PickPlaceCoreTest
{
protected:
    /** \e calls calls of EXPAND_IN_GnP on the fixture's graph; asserts after each what any call must leave: an
        unchanged graph when it returns false, else one node more whose k edges go to k different components (the
        number of components grows by one for k = 0 and falls by k - 1 otherwise). */
    VisibilityCounts expandInGnP(unsigned int calls)
    {
        GraphExpansion expansion(core_, nodes_, links_);
        ManipulationGraph &G = core_.graph;
        VisibilityCounts counts;
        for (unsigned int i = 0; i < calls; ++i)
        {
            const std::size_t n0 = G.numNodes(), e0 = G.numEdges(), c0 = G.numComponents();
            if (!expansion.expandInGnP())
            {
                EXPECT_EQ(G.numNodes(), n0) << "call " << i;
                EXPECT_EQ(G.numEdges(), e0) << "call " << i;
                ++counts.notKept;
                counts.outcomes.push_back(-1);
                continue;
            }
            EXPECT_EQ(G.numNodes(), n0 + 1) << "call " << i;
            const std::size_t k = G.numEdges() - e0;
            counts.outcomes.push_back(static_cast<int>(k));
            const int added = static_cast<int>(n0);
            std::set<int> otherEnds;
            for (int e : G.incident(added))
                otherEnds.insert(G.edge(e).a == added ? G.edge(e).b : G.edge(e).a);
            EXPECT_EQ(otherEnds.size(), k) << "call " << i << ": one edge per linked node";
            if (k == 0)
            {
                ++counts.guards;
                EXPECT_EQ(G.numComponents(), c0 + 1) << "call " << i;
            }
            else
            {
                (k == 1 ? counts.singleLinks : counts.connectors) += 1;
                EXPECT_EQ(G.numComponents(), c0 - (k - 1)) << "call " << i << ", " << k << " links";
            }
        }
        return counts;
    }

    ManipulationNode cgcpNode(const Grasp &g, const Placement &p, const Eigen::VectorXd &seed)
    {
        ManipulationNode n;
        n.kind = ManipulationNode::Kind::CGCP;
        n.grasp = g;
        n.placement = p;
        n.q = holding(g, p, seed);
        return n;
    }

    NodeGenerator nodes_{core_};
    GraphLinker links_{core_, nodes_};

    /** The distance between where joints \e q hold the object with \e g and where it rests at \e p (m). */
    double heldAt(const Eigen::VectorXd &q, const Grasp &g, const Placement &p) const
    {
        const Pose object = ctx_->gripperPose(q) * problem_->gripperInObject(g).inverse();
        return (object.translation() - problem_->objectPose(p).translation()).norm() +
               (object.linear() - problem_->objectPose(p).linear()).norm();
    }
};

// With the rule, no call keeps a node that links exactly one component; the first node of the empty pair is a guard.
// The same seed without the rule: the calls go the same way up to the first node one component sees, which is kept
// there (one link) and not with the rule.
TEST_F(ExpansionStepsTest, VisibilityRuleRejectsTheNodesOneComponentSees)
{
    core_.params.useVisibility = false;
    const VisibilityCounts without = expandInGnP(60);
    EXPECT_EQ(core_.graph.numNodes(), without.guards + without.connectors + without.singleLinks);
    const auto single = std::find(without.outcomes.begin(), without.outcomes.end(), 1);
    ASSERT_NE(single, without.outcomes.end()) << "no node was seen by exactly one component";
    const auto first = static_cast<std::size_t>(single - without.outcomes.begin());

    core_.resetGraph();
    core_.resetRng(7);
    core_.params.useVisibility = true;
    const VisibilityCounts with = expandInGnP(60);
    EXPECT_EQ(with.singleLinks, 0u);
    EXPECT_GE(with.guards, 1u);
    EXPECT_EQ(with.outcomes.front(), 0) << "the first node of the empty pair is a guard";
    EXPECT_EQ(core_.graph.numNodes(), with.guards + with.connectors);
    for (std::size_t i = 0; i < first; ++i)
        EXPECT_EQ(with.outcomes[i], without.outcomes[i]) << "call " << i;
    EXPECT_EQ(with.outcomes[first], -1) << "call " << first << ": the node one component sees is not kept";
}

// N at the start placement with grasp (0, 0), M at the goal placement with grasp (0.08, 0.1): LINKED_OUT_OF_GnP
// goes through a virtual node that holds one node's grasp at the other's placement, as a transit and a transfer that
// meet there; the start's transit to N, those two and M's transit to the goal form a path the validator accepts.
TEST_F(ExpansionStepsTest, LinkedOutOfGnPGoesThroughAVirtualNode)
{
    core_.params.lazyTransits = false;
    const Placement P0 = problem_->start.object, P1 = problem_->goal.object;
    const Grasp gN = grasp(0.0, 0.0), gM = grasp(0.08, 0.1);
    const ManipulationNode N = cgcpNode(gN, P0, problem_->start.robot);
    const ManipulationNode M = cgcpNode(gM, P1, problem_->goal.robot);
    std::vector<PathSegment> segs;
    int lazy = 0;
    ASSERT_TRUE(links_.linkedOutOfGnPPair(N, M, segs, lazy));
    EXPECT_EQ(lazy, -1);
    ASSERT_EQ(segs.size(), 2u);
    const PathSegment &first = segs[0], &second = segs[1];
    EXPECT_EQ(first.waypoints.front(), N.q);
    EXPECT_EQ(second.waypoints.back(), M.q);
    const Eigen::VectorXd &v = first.waypoints.back();
    EXPECT_EQ(second.waypoints.front(), v) << "the two motions meet at the virtual node";
    if (first.kind == PathSegment::Kind::Transit)
    {
        // N_v1 = (p_N, g_M): at rest at N's placement, M's grasp
        EXPECT_TRUE(samePlacement(first.placement, P0));
        ASSERT_EQ(second.kind, PathSegment::Kind::Transfer);
        EXPECT_TRUE(sameGrasp(second.grasp, gM));
        EXPECT_LT(heldAt(v, gM, P0), 1e-6);
    }
    else
    {
        // N_v2 = (p_M, g_N)
        EXPECT_TRUE(sameGrasp(first.grasp, gN));
        ASSERT_EQ(second.kind, PathSegment::Kind::Transit);
        EXPECT_TRUE(samePlacement(second.placement, P1));
        EXPECT_LT(heldAt(v, gN, P1), 1e-6);
    }
    ManipulationPath path;
    path.segments.push_back(transit(P0, problem_->start.robot, N.q));
    path.segments.insert(path.segments.end(), segs.begin(), segs.end());
    path.segments.push_back(transit(P1, M.q, problem_->goal.robot));
    mergeSegments(path.segments);
    EXPECT_EQ(path.numRegrasps(), 0u);
    const PathValidationReport report = validatePath(*problem_, path);
    EXPECT_TRUE(report.valid) << (report.errors.empty() ? "" : report.errors.front());
}

// One grasp at two placements: a transfer alone, holding it; two grasps at one placement: a transit alone, at it.
TEST_F(ExpansionStepsTest, LinkedOutOfGnPNeedsNoVirtualNodeForOneGraspOrOnePlacement)
{
    core_.params.lazyTransits = false;
    const Placement P0 = problem_->start.object, P1 = problem_->goal.object;
    const Grasp g = grasp(0.0, 0.0), g2 = grasp(0.08, 0.1);
    const ManipulationNode A = cgcpNode(g, P0, problem_->start.robot);
    const ManipulationNode B = cgcpNode(g, P1, problem_->goal.robot);
    const ManipulationNode C = cgcpNode(g2, P0, A.q);
    std::vector<PathSegment> segs;
    int lazy = 0;
    ASSERT_TRUE(links_.linkedOutOfGnPPair(A, B, segs, lazy));
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_EQ(segs[0].kind, PathSegment::Kind::Transfer);
    EXPECT_TRUE(sameGrasp(segs[0].grasp, g));
    EXPECT_EQ(segs[0].waypoints.front(), A.q);
    EXPECT_EQ(segs[0].waypoints.back(), B.q);
    EXPECT_TRUE(motionsValid(segs[0]));

    ASSERT_TRUE(links_.linkedOutOfGnPPair(A, C, segs, lazy));
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_EQ(segs[0].kind, PathSegment::Kind::Transit);
    EXPECT_TRUE(samePlacement(segs[0].placement, P0));
    EXPECT_EQ(segs[0].waypoints.front(), A.q);
    EXPECT_EQ(segs[0].waypoints.back(), C.q);
    EXPECT_TRUE(motionsValid(segs[0]));
}

// A solution's motions shorter than kTinyMotion (IK and projection round-off) go where their neighbours join: a
// converted path could not tell their mode. Ordinary inner waypoints and the ends stay.
TEST_F(PickPlaceCoreTest, TinyMotionsLeaveASegmentWhereTheirNeighboursJoin)
{
    const Placement P0 = problem_->start.object;
    const Eigen::VectorXd q0 = problem_->start.robot;
    const Eigen::VectorXd q1 = holding(grasp(0.0, 0.0), P0, q0);
    const PathSegment planned = transit(P0, q0, q1);
    ASSERT_TRUE(motionsValid(planned));
    const Eigen::VectorXd tiny = Eigen::VectorXd::Constant(q0.size(), 1e-8);

    PathSegment s = planned;
    s.waypoints.insert(s.waypoints.begin() + 1, q0 + tiny);  // a tiny first motion
    s.waypoints.insert(s.waypoints.end() - 1, q1 - tiny);    // and a tiny last one
    dropTinyMotions(*ctx_, s, ctx_->resolution());
    ASSERT_EQ(s.waypoints.size(), planned.waypoints.size());
    for (std::size_t i = 0; i < s.waypoints.size(); ++i)
        EXPECT_EQ(s.waypoints[i], planned.waypoints[i]) << i;

    // a straight transit through its midpoint: nothing tiny, nothing removed
    PathSegment straight = transitSegment(P0, {q0, 0.5 * (q0 + q1), q1});
    if (motionsValid(straight))
    {
        dropTinyMotions(*ctx_, straight, ctx_->resolution());
        EXPECT_EQ(straight.waypoints.size(), 3u);
    }
}
