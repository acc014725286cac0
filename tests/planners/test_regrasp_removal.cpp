// SPDX-License-Identifier: BSD-3-Clause
// The steps of the query (section 3.3 of the paper) on their own: the route cost of ManipulationGraph on a
// hand-built graph, and the regrasp removal by tracking (RegraspRemover) on a hand-built path of the pick_place
// problem whose one regrasp is unnecessary, its shortcut pass on paths with two regrasps, and the refinement of a
// sliding CG∩CP edge (CGCPRefiner).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>

#include "core_fixture.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/CGCPRefinement.h"
#include "ompl_manip/planners/ManipulationGraph.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/planners/RegraspRemoval.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/ManipulationContext.h"
#include "test_util.h"

using namespace ompl_manip;

namespace
{
    ManipulationNode node(ManipulationNode::Kind kind)
    {
        ManipulationNode n;
        n.kind = kind;
        n.q = Eigen::VectorXd::Zero(2);
        n.grasp.graspClass = 0;
        n.placement.region = 0;
        return n;
    }

    int addEdge(ManipulationGraph &G, int a, int b, ManipulationEdgeKind kind, double length, unsigned int regrasps)
    {
        ManipulationEdge e;
        e.a = a;
        e.b = b;
        e.kind = kind;
        e.length = length;
        e.regrasps = regrasps;
        return G.addEdge(std::move(e));
    }
}  // namespace

// S -(transit 1)- A -(CG∩CP 1)- G, and S -(transit 2)- B -(transfer 2)- G. Before A-G is refined its regrasps are
// unknown (0) and the short route wins; once its refinement counts 3 regrasps, 2 + 3 * 5 > 4 and the route via B
// wins at regrasp_cost 5, while at regrasp_cost 0.5 (2 + 1.5 < 4) the short one still does.
TEST(RouteCost, RefinedRegraspsOfACGCPEdgeChangeTheRoute)
{
    ManipulationGraph G;
    G.reset(1, 1);
    const int S = G.addNode(node(ManipulationNode::Kind::Start));
    const int A = G.addNode(node(ManipulationNode::Kind::CGCP));
    const int B = G.addNode(node(ManipulationNode::Kind::CGCP));
    const int T = G.addNode(node(ManipulationNode::Kind::Goal));
    const int sa = addEdge(G, S, A, ManipulationEdgeKind::Transit, 1.0, 0);
    const int ag = addEdge(G, A, T, ManipulationEdgeKind::CGCP, 1.0, 0);
    const int sb = addEdge(G, S, B, ManipulationEdgeKind::Transit, 2.0, 0);
    const int bg = addEdge(G, B, T, ManipulationEdgeKind::Transfer, 2.0, 0);
    std::vector<int> route;
    ASSERT_TRUE(G.shortestPath(S, T, route, 5.0));
    EXPECT_EQ(route, (std::vector<int>{sa, ag}));
    G.edge(ag).regrasps = 3;
    G.edge(ag).refined = true;
    ASSERT_TRUE(G.shortestPath(S, T, route, 5.0));
    EXPECT_EQ(route, (std::vector<int>{sb, bg}));
    ASSERT_TRUE(G.shortestPath(S, T, route, 0.5));
    EXPECT_EQ(route, (std::vector<int>{sa, ag}));
    G.disableEdge(bg);
    ASSERT_TRUE(G.shortestPath(S, T, route, 5.0));
    EXPECT_EQ(route, (std::vector<int>{sa, ag}));
}

class RegraspRemovalTest : public PickPlaceCoreTest
{
protected:
    /** start -> \e mids -> goal, the object carried to each placement by the next of \e grasps (one more than
        \e mids) and regrasped there: transits and transfers by sub-queries, joints by IK. */
    std::vector<PathSegment> regraspPath(const std::vector<Placement> &mids, const std::vector<Grasp> &grasps)
    {
        std::vector<Placement> at{problem_->start.object};
        at.insert(at.end(), mids.begin(), mids.end());
        at.push_back(problem_->goal.object);
        Eigen::VectorXd q = problem_->start.robot;
        std::vector<PathSegment> segs;
        for (std::size_t k = 0; k < grasps.size(); ++k)
        {
            const Eigen::VectorXd pick = holding(grasps[k], at[k], q);
            const Eigen::VectorXd drop = holding(grasps[k], at[k + 1], pick);
            segs.push_back(transit(at[k], q, pick));
            segs.push_back(transfer(grasps[k], pick, drop));
            q = drop;
        }
        segs.push_back(transit(at.back(), q, problem_->goal.robot));
        return segs;
    }

    /** start -> a middle placement (0.3, 0.15, 0) -> goal with a regrasp in the middle, from grasp (along 0, yaw 0)
        to (0.08, 0.1), that the first grasp does not need. */
    std::vector<PathSegment> needlessRegraspPath()
    {
        return regraspPath({placementAt(problem_->start.object, 0.3, 0.15, 0.0)}, {grasp(0.0, 0.0), grasp(0.08, 0.1)});
    }
    /** start -> mid1_ -> mid2_ -> goal with grasps (0, 0), (0.08, 0.1), last2_: two regrasps. */
    std::vector<PathSegment> twoRegraspPath()
    {
        return regraspPath({mid1_, mid2_}, {grasp(0.0, 0.0), grasp(0.08, 0.1), last2_});
    }
    void SetUp() override
    {
        PickPlaceCoreTest::SetUp();
        mid1_ = placementAt(problem_->start.object, 0.3, 0.15, 0.0);
        mid2_ = placementAt(problem_->start.object, 0.25, 0.3, -0.2);
        last2_ = grasp(0.04, -0.05);
    }
    Placement mid1_, mid2_;
    Grasp last2_;
};

// The object goes start -> a middle placement -> goal with a regrasp in the middle (grasp along = 0 then along =
// 0.08, yaw 0.1) that the first grasp does not need: the removal leaves one transfer holding the first grasp, no
// regrasp, and a path the independent validator accepts.
TEST_F(RegraspRemovalTest, TrackingRemovesARegraspTheFirstGraspDoesNotNeed)
{
    const Grasp g1 = grasp(0.0, 0.0);
    ManipulationPath path;
    path.segments = needlessRegraspPath();
    ASSERT_EQ(path.numRegrasps(), 1u);
    const PathValidationReport before = validatePath(*problem_, path);
    ASSERT_TRUE(before.valid) << before.errors.front();

    RegraspRemover remover(core_);
    remover.removeRegrasps(path.segments);
    EXPECT_EQ(path.numRegrasps(), 0u);
    ASSERT_EQ(path.segments.size(), 3u);
    EXPECT_TRUE(sameGrasp(path.segments[1].grasp, g1));
    const PathValidationReport after = validatePath(*problem_, path);
    EXPECT_TRUE(after.valid) << (after.errors.empty() ? "" : after.errors.front());
}

// Tracking: each configuration grasp g1 gets while following the transfer made with g2 holds the object where that
// transfer holds it at the same step (object pose = gripper pose * gripperInObject^-1, compared with the transfer's
// own object pose at the interpolated joints).
TEST_F(RegraspRemovalTest, TrackedConfigurationsHoldTheObjectOnTheTransfersTrajectory)
{
    const Placement P0 = problem_->start.object;
    Placement Pm = P0;
    Pm.x = 0.3;
    Pm.y = 0.15;
    Pm.theta = 0.0;
    const Grasp g1 = grasp(0.0, 0.0), g2 = grasp(0.08, 0.1);
    const Eigen::VectorXd c = holding(g2, P0, problem_->start.robot);
    const Eigen::VectorXd d = holding(g2, Pm, c);
    const PathSegment carried = transferSegment(g2, {c, d});  // the straight motion (checked below)
    ASSERT_TRUE(solutionMotionValid(*ctx_, c, d, ctx_->attached(g2), ctx_->resolution()));
    RegraspRemover remover(core_);
    std::vector<Eigen::VectorXd> W{holding(g1, P0, c)};
    ASSERT_TRUE(remover.track(carried, g1, false, W));
    const int n = static_cast<int>(std::ceil((d - c).cwiseAbs().maxCoeff() / RegraspRemover::kTrackStep));
    ASSERT_EQ(W.size(), static_cast<std::size_t>(n) + 1);
    const Pose in1 = problem_->gripperInObject(g1).inverse(), in2 = problem_->gripperInObject(g2).inverse();
    for (int t = 0; t <= n; ++t)
    {
        const Pose expected = ctx_->gripperPose(c + (d - c) * (static_cast<double>(t) / n)) * in2;
        const Pose got = ctx_->gripperPose(W[static_cast<std::size_t>(t)]) * in1;
        EXPECT_LT((got.translation() - expected.translation()).norm(), 1e-7) << "step " << t;
        EXPECT_LT((got.linear() - expected.linear()).norm(), 1e-7) << "step " << t;
    }
    // backwards from the end gives the same object poses in the reverse order
    std::vector<Eigen::VectorXd> V{W.back()};
    ASSERT_TRUE(remover.track(carried, g1, true, V));
    ASSERT_EQ(V.size(), W.size());
    EXPECT_LT((ctx_->gripperPose(V.back()).translation() - ctx_->gripperPose(W.front()).translation()).norm(), 1e-7);
    // the thinned carry keeps its ends and only motions that are valid
    const std::vector<Eigen::VectorXd> thinned = remover.thin(W, g1);
    ASSERT_GE(thinned.size(), 2u);
    EXPECT_LE(thinned.size(), W.size());
    EXPECT_EQ((thinned.front() - W.front()).norm(), 0.0);
    EXPECT_EQ((thinned.back() - W.back()).norm(), 0.0);
    for (std::size_t k = 1; k < thinned.size(); ++k)
        EXPECT_TRUE(solutionMotionValid(*ctx_, thinned[k - 1], thinned[k], ctx_->attached(g1), ctx_->resolution()));
}

// The planned pass on its own, both directions, on the path of TrackingRemovesARegraspTheFirstGraspDoesNotNeed:
// forwards the first grasp carries the object on to the goal placement (one transfer holding g1), backwards the second
// grasp takes it at the start placement (one transfer holding g2); each result has no regrasp and is valid.
TEST_F(RegraspRemovalTest, PlannedPassCarriesThroughARegraspInBothDirections)
{
    const Placement P0 = problem_->start.object, P1 = problem_->goal.object;
    const Grasp g1 = grasp(0.0, 0.0), g2 = grasp(0.08, 0.1);
    const std::vector<PathSegment> original = needlessRegraspPath();
    RegraspRemover remover(core_);
    for (const bool forward : {true, false})
    {
        ManipulationPath path;
        path.segments = original;
        ASSERT_TRUE(forward ? remover.bridgeForward(path.segments, 2) : remover.bridgeBackward(path.segments, 2))
            << (forward ? "forward" : "backward");
        EXPECT_EQ(path.numRegrasps(), 0u);
        ASSERT_EQ(path.segments.size(), 3u);
        EXPECT_TRUE(sameGrasp(path.segments[1].grasp, forward ? g1 : g2));
        EXPECT_TRUE(samePlacement(path.segments[0].placement, P0));
        EXPECT_TRUE(samePlacement(path.segments[2].placement, P1));
        const PathValidationReport rep = validatePath(*problem_, path);
        EXPECT_TRUE(rep.valid) << (forward ? "forward: " : "backward: ")
                               << (rep.errors.empty() ? "" : rep.errors.front());
    }
}

// The meeting pass on its own: start -> Pm1 (grasp g1) -> Pm2 (g2) -> goal (g3), two regrasps. g1 follows the middle
// transfer forwards and g3 backwards; where they meet at a placement one regrasp from g1 to g3 replaces both: two
// transfers, holding g1 then g3, and a valid path.
TEST_F(RegraspRemovalTest, MeetingPassReplacesTwoRegraspsByOne)
{
    const Placement P0 = problem_->start.object, P1 = problem_->goal.object;
    Placement Pm1 = P0, Pm2 = P0;
    Pm1.x = 0.3;
    Pm1.y = 0.15;
    Pm1.theta = 0.0;
    Pm2.x = 0.25;
    Pm2.y = 0.3;
    Pm2.theta = 0.2;
    const Grasp g1 = grasp(0.0, 0.0), g2 = grasp(0.08, 0.1), g3 = grasp(0.04, 0.05);
    const Eigen::VectorXd &start = problem_->start.robot, &goal = problem_->goal.robot;
    const Eigen::VectorXd a = holding(g1, P0, start);
    const Eigen::VectorXd b = holding(g1, Pm1, a);
    const Eigen::VectorXd c = holding(g2, Pm1, b);
    const Eigen::VectorXd d = holding(g2, Pm2, c);
    const Eigen::VectorXd e = holding(g3, Pm2, d);
    const Eigen::VectorXd f = holding(g3, P1, e);
    ManipulationPath path;
    path.segments = {transit(P0, start, a), transfer(g1, a, b), transit(Pm1, b, c),  transfer(g2, c, d),
                     transit(Pm2, d, e),    transfer(g3, e, f), transit(P1, f, goal)};
    ASSERT_EQ(path.numRegrasps(), 2u);
    const PathValidationReport before = validatePath(*problem_, path);
    ASSERT_TRUE(before.valid) << before.errors.front();

    RegraspRemover remover(core_);
    ASSERT_TRUE(remover.meetAcross(path.segments, 2));
    EXPECT_EQ(path.numRegrasps(), 1u);
    ASSERT_EQ(path.segments.size(), 5u);
    EXPECT_TRUE(sameGrasp(path.segments[1].grasp, g1));
    EXPECT_TRUE(sameGrasp(path.segments[3].grasp, g3));
    EXPECT_TRUE(samePlacement(path.segments[4].placement, P1));
    const PathValidationReport after = validatePath(*problem_, path);
    EXPECT_TRUE(after.valid) << (after.errors.empty() ? "" : after.errors.front());
}

// optimize: the planner keeps improving after the first solution until the time limit; the solution it returns
// regrasps no more than the first one of the same seed, is valid, and the progress properties report it.
TEST(AnytimeImprovement, NeverReturnsWorseThanTheFirstSolutionAndReportsTheBest)
{
    auto problem = loadProblem(ompl_manip_test::resource("problems/regrasp.yaml"));
    const auto run = [&](bool optimize, unsigned int &regrasps, double &length)
    {
        ompl_manip_test::seedOmpl(8);
        ManipulationSetup setup(problem);
        setup.applyParameters({{"optimize", optimize ? "1" : "0"}});
        // the first solution takes about 0.2 s; with optimize the run lasts the whole limit
        ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(optimize ? 3.0 : 30.0)),
                  ompl::base::PlannerStatus::EXACT_SOLUTION);
        const ManipulationPath &path = setup.manipulationPath();
        const PathValidationReport rep = validatePath(*problem, path);
        ASSERT_TRUE(rep.valid) << rep.errors.front();
        regrasps = path.numRegrasps();
        length = path.length();
        if (optimize)
        {
            const auto &props = setup.planner()->getPlannerProgressProperties();
            EXPECT_EQ(props.at("best regrasps INTEGER")(), std::to_string(regrasps));
            EXPECT_NEAR(std::stod(props.at("best length REAL")()), length, 1e-6 * length);
        }
    };
    unsigned int first = 0, improved = 0;
    double firstLength = 0.0, improvedLength = 0.0;
    run(false, first, firstLength);
    run(true, improved, improvedLength);
    EXPECT_TRUE(improved < first || (improved == first && improvedLength <= firstLength + 1e-9))
        << first << " regrasps, length " << firstLength << " -> " << improved << ", " << improvedLength;
}

// Shortcut pass on a path with two regrasps: the first transfer's own grasp, held at the start placement and at
// the goal placement, carries the object from the one to the other (a transfer sub-query): no regrasp left.
TEST_F(RegraspRemovalTest, ShortcutPassCarriesAcrossTwoRegraspsWithOneGrasp)
{
    ManipulationPath path;
    path.segments = twoRegraspPath();
    ASSERT_EQ(path.numRegrasps(), 2u);
    const PathValidationReport before = validatePath(*problem_, path);
    ASSERT_TRUE(before.valid) << before.errors.front();
    RegraspRemover remover(core_);
    remover.shortcutRegrasps(path.segments);
    EXPECT_EQ(path.numRegrasps(), 0u);
    ASSERT_EQ(path.segments.size(), 3u);
    EXPECT_TRUE(sameGrasp(path.segments[1].grasp, grasp(0.0, 0.0)));
    const PathValidationReport after = validatePath(*problem_, path);
    EXPECT_TRUE(after.valid) << (after.errors.empty() ? "" : after.errors.front());
}

// The shortcut pass's regrasp at a new placement on its own: from the start to the goal with the path's first and
// last grasps and one regrasp between them, at a sampled placement both hold, instead of two regrasps.
TEST_F(RegraspRemovalTest, RegraspAcrossReplacesTwoRegraspsByOneAtANewPlacement)
{
    ManipulationPath path;
    path.segments = twoRegraspPath();
    ASSERT_EQ(path.numRegrasps(), 2u);
    RegraspRemover remover(core_);
    ASSERT_TRUE(remover.regraspAcross(path.segments, 0, 6));
    EXPECT_EQ(path.numRegrasps(), 1u);
    ASSERT_EQ(path.segments.size(), 5u);
    EXPECT_TRUE(sameGrasp(path.segments[1].grasp, grasp(0.0, 0.0)));
    EXPECT_TRUE(sameGrasp(path.segments[3].grasp, last2_));
    EXPECT_FALSE(samePlacement(path.segments[2].placement, mid1_));
    EXPECT_FALSE(samePlacement(path.segments[2].placement, mid2_));
    const PathValidationReport after = validatePath(*problem_, path);
    EXPECT_TRUE(after.valid) << (after.errors.empty() ? "" : after.errors.front());
}

class CGCPRefinementTest : public PickPlaceCoreTest
{
};

// The refinement of one CG∩CP edge that slides the bar from the start placement to (0.3, 0.15, 0) while the grasp
// changes from (0, 0) to (0.08, 0.1): on pick_place every grasp of the path carries the bar the whole way, so the
// fewest regrasps is 1 (the end node holds another grasp than the start node), and the refinement makes exactly one.
// Its pieces go from the first node's joints to the second's, alternate transfers and transits, and every motion is
// valid in its mode at the solution's step.
TEST_F(CGCPRefinementTest, SlidingEdgeRefinesIntoTheFewestRegrasps)
{
    const Placement P0 = problem_->start.object, Pm = placementAt(P0, 0.3, 0.15, 0.0);
    const Grasp g0 = grasp(0.0, 0.0), g1 = grasp(0.08, 0.1);
    const Eigen::VectorXd q0 = holding(g0, P0, problem_->start.robot);
    const Eigen::VectorXd q1 = holding(g1, Pm, q0);
    const CGCPSpace &sp = *core_.pairSpace(0, 0);
    std::vector<Eigen::VectorXd> X;
    ASSERT_TRUE(sp.connect(sp.pack(q0, g0, P0), sp.pack(q1, g1, Pm), &X));
    ASSERT_GT(X.size(), 5u) << "the geodesic is a slide of several steps";
    CGCPRefiner refiner(core_);
    std::vector<PathSegment> pieces;
    ASSERT_TRUE(refiner.refine(sp, X, pieces));
    mergeSegments(pieces);
    ASSERT_FALSE(pieces.empty());
    EXPECT_EQ(pieces.front().waypoints.front(), q0);
    EXPECT_EQ(pieces.back().waypoints.back(), q1);
    const auto transits = std::count_if(pieces.begin(), pieces.end(),
                                        [](const PathSegment &s) { return s.kind == PathSegment::Kind::Transit; });
    EXPECT_EQ(transits, 1);
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
        if (k > 0)
        {
            EXPECT_NE(pieces[k].kind, pieces[k - 1].kind) << "piece " << k;
            EXPECT_EQ(pieces[k].waypoints.front(), pieces[k - 1].waypoints.back()) << "piece " << k;
        }
        EXPECT_TRUE(motionsValid(pieces[k])) << "piece " << k;
    }
}
