// SPDX-License-Identifier: BSD-3-Clause
// ManipulationPlanner on the test problems (SCARA-like 4-DOF arm + bar on a table): solutions re-checked by the
// independent path validator and by OMPL's PathGeometric::check(), OMPL planner contract, Benchmark properties.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_manip;

namespace
{
    ManipulationProblem::Ptr load(const std::string &name)
    {
        return loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
    }

    struct RunResult
    {
        ob::PlannerStatus status;
        double seconds;
    };

    /** A fresh run: OMPL seeded with the problem's seed, the planner cleared, then solved. */
    RunResult solve(ManipulationSetup &setup, double seconds)
    {
        ompl_manip_test::seedOmpl(static_cast<std::uint_fast32_t>(std::max<unsigned long>(1, setup.problem()->seed)));
        setup.planner()->clear();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus st = setup.solve(ompl_manip_test::timeLimit(seconds));
        return {st, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
    }

    std::string describe(const ob::SpaceInformationPtr &si, const og::PathGeometric &p)
    {
        std::string out;
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        for (std::size_t i = 0; i < p.getStateCount(); ++i)
        {
            if (!si->isValid(p.getState(i)))
                out += "state " + std::to_string(i) + " invalid\n";
            if (i > 0 && !si->checkMotion(p.getState(i - 1), p.getState(i)))
                out += "motion " + std::to_string(i - 1) + "->" + std::to_string(i) + " invalid, mode " +
                       std::to_string(int(space->classify(p.getState(i - 1), p.getState(i)))) + "\n";
        }
        return out;
    }

    /** The planner's contract for a solution: the independent validator accepts it, and the PathGeometric passes
        check() and starts and ends at the query states. */
    void expectValidPath(ManipulationSetup &setup)
    {
        const ManipulationProblem &problem = *setup.problem();
        const ManipulationPath &mp = setup.manipulationPath();
        ASSERT_FALSE(mp.segments.empty());
        const PathValidationReport report = validatePath(problem, mp);
        std::string errors;
        for (const std::string &e : report.errors)
            errors += e + "\n";
        EXPECT_TRUE(report.valid) << errors;

        auto &ss = setup.simpleSetup();
        ASSERT_TRUE(ss.haveExactSolutionPath());
        og::PathGeometric path = ss.getSolutionPath();
        EXPECT_TRUE(path.check());
        // starts and ends at the query states
        const ob::SpaceInformationPtr &si = setup.spaceInformation();
        EXPECT_LT(si->distance(path.getState(0), ss.getProblemDefinition()->getStartState(0)), 1e-6);
        const auto *goal = ss.getProblemDefinition()->getGoal()->as<ob::GoalState>();
        EXPECT_LT(si->distance(path.getState(path.getStateCount() - 1), goal->getState()), 1e-6);
    }

    /** Every check a solution must pass: expectValidPath(), and the same after OMPL's PathSimplifier and
        PathGeometric::interpolate() (on the test problems). */
    void expectValidSolution(ManipulationSetup &setup)
    {
        expectValidPath(setup);
        if (::testing::Test::HasFatalFailure())
            return;
        const ob::SpaceInformationPtr &si = setup.spaceInformation();
        og::PathGeometric path = setup.simpleSetup().getSolutionPath();
        og::PathGeometric simplified = path;
        og::PathSimplifier simplifier(si);
        simplifier.reduceVertices(simplified);
        simplifier.shortcutPath(simplified);
        EXPECT_TRUE(simplified.check()) << describe(si, simplified);
        EXPECT_LE(simplified.length(), path.length() + 1e-9);
        // interpolation states are valid and keep the modes: each consecutive pair is a transit or a transfer. (Not
        // check(): a piece of a motion that passed its sampled collision check is sampled at other points, and may
        // touch a sliver of collision between the first check's samples; that is so for any sampled checker.)
        simplified.interpolate();
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        for (std::size_t i = 0; i < simplified.getStateCount(); ++i)
        {
            EXPECT_TRUE(si->isValid(simplified.getState(i))) << "state " << i;
            if (i > 0)
            {
                EXPECT_NE(space->classify(simplified.getState(i - 1), simplified.getState(i)),
                          ManipulationStateSpace::Motion::Other)
                    << "state " << i;
            }
        }
    }
}  // namespace

class PlannerTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const char *v = std::getenv("OMPL_MANIP_VERBOSE");
        ompl::msg::setLogLevel(v == nullptr ? ompl::msg::LOG_WARN
                                            : (std::string(v) == "2" ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_INFO));
    }
};

TEST_F(PlannerTest, PickPlaceSolvedAndValid)
{
    ManipulationSetup setup(load("pick_place"));
    setup.applyParameters();
    const RunResult r = solve(setup, 5.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(setup);
    const ManipulationStatistics st = setup.planner()->statistics();
    EXPECT_GE(st.nodes, 2u);
    EXPECT_GE(setup.manipulationPath().numTransfers(), 1u);
}

TEST_F(PlannerTest, RegraspSolvedWithRegrasp)
{
    ManipulationSetup setup(load("regrasp"));
    setup.applyParameters();
    const RunResult r = solve(setup, 10.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(setup);
    EXPECT_GE(setup.manipulationPath().numRegrasps(), 1u);
}

TEST_F(PlannerTest, InfeasibleNotSolvedWithinLimit)
{
    ManipulationSetup setup(load("infeasible"));
    setup.applyParameters();
    const RunResult r = solve(setup, 2.0);
    EXPECT_NE(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(r.status == ob::PlannerStatus::TIMEOUT || r.status == ob::PlannerStatus::ABORT) << r.status.asString();
    EXPECT_LT(r.seconds, ompl_manip_test::timeLimit(2.0) + 1.0);
    EXPECT_TRUE(setup.manipulationPath().segments.empty());
}

TEST_F(PlannerTest, SameSeedSamePath)
{
    // regrasp.yaml: sub-queries that fail by reaching their budget, adaptive budgets, a refinement and a regrasp
    // removal; every budget is a count of collision checks, so the runs are the same whatever the load
    auto problem = load("regrasp");
    for (const char *threads : {"1", "2"})
    {
        std::vector<std::vector<Eigen::VectorXd>> runs;
        std::vector<unsigned int> nodes;
        for (int k = 0; k < 2; ++k)
        {
            ManipulationSetup setup(problem);
            setup.applyParameters({{"threads", threads}});
            ASSERT_EQ(solve(setup, 30.0).status, ob::PlannerStatus::EXACT_SOLUTION) << "threads " << threads;
            std::vector<Eigen::VectorXd> w;
            for (const PathSegment &s : setup.manipulationPath().segments)
                w.insert(w.end(), s.waypoints.begin(), s.waypoints.end());
            runs.push_back(w);
            nodes.push_back(setup.planner()->statistics().nodes);
        }
        EXPECT_EQ(nodes[0], nodes[1]) << "threads " << threads;
        ASSERT_EQ(runs[0].size(), runs[1].size()) << "threads " << threads;
        for (std::size_t i = 0; i < runs[0].size(); ++i)
            EXPECT_EQ(runs[0][i], runs[1][i]) << "threads " << threads << ", waypoint " << i;
    }
}

TEST_F(PlannerTest, SolveClearSolveAndContinue)
{
    ManipulationSetup setup(load("pick_place"));
    auto planner = setup.planner();
    auto &ss = setup.simpleSetup();
    ASSERT_EQ(ss.solve(ompl_manip_test::timeLimit(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const std::size_t nodes1 = planner->graph().numNodes();
    EXPECT_GT(nodes1, 2u);
    // solving again continues with the same graph
    ss.getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(ss.solve(ompl_manip_test::timeLimit(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(planner->graph().numNodes(), nodes1);
    // clear, then solve from scratch
    ss.clear();
    EXPECT_EQ(planner->graph().numNodes(), 0u);
    ASSERT_EQ(ss.solve(ompl_manip_test::timeLimit(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
}

TEST_F(PlannerTest, TerminationConditionAlreadyTrue)
{
    ManipulationSetup setup(load("pick_place"));
    auto &ss = setup.simpleSetup();
    ss.setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = ss.getPlanner()->solve(ob::PlannerTerminationCondition([] { return true; }));
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(st, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(dt, 0.1);
}

TEST_F(PlannerTest, StartInCollisionIsInvalidStart)
{
    ManipulationSetup setup(load("pick_place"));
    auto &ss = setup.simpleSetup();
    const auto *space = setup.spaceInformation()->getStateSpace()->as<ManipulationStateSpace>();
    const ManipulationProblem &pb = *setup.problem();
    Eigen::VectorXd q = pb.start.robot;
    q[2] = 0.30;  // wrist slide fully down: the gripper goes through the table
    ob::ScopedState<> start(setup.spaceInformation()), goal(setup.spaceInformation());
    space->setAtRest(start.get(), q, pb.start.object);
    space->setAtRest(goal.get(), pb.goal.robot, pb.goal.object);
    ASSERT_FALSE(setup.spaceInformation()->isValid(start.get()));
    ss.setStartAndGoalStates(start, goal);
    EXPECT_EQ(ss.solve(ompl_manip_test::timeLimit(1.0)), ob::PlannerStatus::INVALID_START);
    // and a goal in collision
    space->setAtRest(start.get(), pb.start.robot, pb.start.object);
    Eigen::VectorXd qg = pb.goal.robot;
    qg[2] = 0.30;
    space->setAtRest(goal.get(), qg, pb.goal.object);
    ss.setStartAndGoalStates(start, goal);
    EXPECT_EQ(ss.solve(ompl_manip_test::timeLimit(1.0)), ob::PlannerStatus::INVALID_GOAL);
}

TEST_F(PlannerTest, UnknownParameterIsInputError)
{
    auto problem = load("pick_place");
    ManipulationSetup setup(problem);
    try
    {
        setup.applyParameters({{"no_such_param", "1"}});
        FAIL() << "expected InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), problem->sourceFile);
        EXPECT_NE(std::string(e.what()).find("no_such_param"), std::string::npos) << e.what();
    }
    EXPECT_THROW(setup.applyParameters({{"transit_planner", "NoSuchPlanner"}}), InputError);
    EXPECT_THROW(setup.applyParameters({{"max_ntry", "many"}}), InputError);
    // known ones are applied, sub-planner parameters included under their prefix
    setup.applyParameters(
        {{"max_ntry", "42"}, {"transit_planner", "PRM"}, {"transit_planner.max_nearest_neighbors", "7"}});
    EXPECT_EQ(setup.planner()->params().getParam("max_ntry")->getValue(), "42");
    EXPECT_EQ(setup.planner()->params().getParam("transit_planner")->getValue(), "PRM");
    EXPECT_EQ(setup.planner()->params().getParam("transit_planner.max_nearest_neighbors")->getValue(), "7");
    EXPECT_TRUE(setup.planner()->params().hasParam("transfer_planner.range"));
}

TEST_F(PlannerTest, RunsUnderBenchmarkWithRunProperties)
{
    ManipulationSetup setup(load("pick_place"));
    ompl::tools::Benchmark b(setup.simpleSetup(), "test");
    b.addPlanner(setup.planner());
    b.setPostRunEvent(&ManipulationPlanner::postRunEvent);
    ompl::tools::Benchmark::Request req(5.0, 1024.0, 1);
    req.displayProgress = false;
    req.simplify = false;
    b.benchmark(req);
    const auto &exp = b.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 1u);
    ASSERT_EQ(exp.planners[0].runs.size(), 1u);
    const auto &run = exp.planners[0].runs[0];
    for (const char *key : {"nodes INTEGER", "components INTEGER", "manipulation paths INTEGER", "regrasps INTEGER",
                            "time cgcp REAL", "time transit REAL", "time transfer REAL", "path segments INTEGER"})
        EXPECT_EQ(run.count(key), 1u) << key;
    ASSERT_EQ(run.count("solved BOOLEAN"), 1u);
    EXPECT_EQ(run.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.at("correct solution BOOLEAN"), "1");
    EXPECT_GT(std::stoi(run.at("nodes INTEGER")), 0);
    EXPECT_GT(std::stoi(run.at("path segments INTEGER")), 0);
}

TEST_F(PlannerTest, PlannerDataTagsComponentsAndEdgeKinds)
{
    ManipulationSetup setup(load("pick_place"));
    ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(setup.spaceInformation());
    setup.planner()->getPlannerData(data);
    const ManipulationGraph &g = setup.planner()->graph();
    ASSERT_EQ(data.numVertices(), g.numNodes());
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    // start and goal are in the same component in a solved graph
    EXPECT_EQ(data.getStartVertex(0).getTag(), data.getGoalVertex(0).getTag());
    std::size_t transit = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int w : out)
        {
            const auto *e = dynamic_cast<const ManipulationGraphEdge *>(&data.getEdge(v, w));
            ASSERT_NE(e, nullptr);
            transit += e->kind == ManipulationEdgeKind::Transit ? 1 : 0;
        }
    }
    EXPECT_GE(transit, 2u);  // start and goal are linked by transit paths
}

TEST(PlannerStatusString, NamesAbortWhichOmpl152Cannot)
{
    // OMPL 1.5.2's asString() prints "Unknown status" for ABORT; ours names it.
    EXPECT_EQ(ompl_manip::statusString(ob::PlannerStatus::ABORT), "Aborted");
    EXPECT_EQ(ompl_manip::statusString(ob::PlannerStatus::TIMEOUT), "Timeout");
    EXPECT_EQ(ompl_manip::statusString(ob::PlannerStatus::EXACT_SOLUTION), "Exact solution");
}

// shortestPath's regrasp cost: a short route through a regrasp loses against a longer one without once the cost of a
// regrasp exceeds the difference in length
TEST(ManipulationGraphRoute, RegraspCostPrefersFewerRegrasps)
{
    ManipulationGraph g;
    g.reset(1, 1);
    ManipulationNode n;
    n.q = Eigen::VectorXd::Zero(2);
    n.grasp.graspClass = 0;
    n.placement.region = 0;
    for (int i = 0; i < 4; ++i)
        g.addNode(n);
    auto edge = [&](int a, int b, double length, unsigned int regrasps)
    {
        ManipulationEdge e;
        e.a = a;
        e.b = b;
        e.kind = regrasps > 0 ? ManipulationEdgeKind::Transit : ManipulationEdgeKind::Transfer;
        e.length = length;
        e.regrasps = regrasps;
        return g.addEdge(e);
    };
    const int viaRegrasp = edge(0, 1, 1.0, 1);
    edge(1, 3, 1.0, 0);
    const int direct1 = edge(0, 2, 2.0, 0);
    const int direct2 = edge(2, 3, 2.0, 0);
    std::vector<int> route;
    ASSERT_TRUE(g.shortestPath(0, 3, route, 0.0));
    ASSERT_EQ(route.size(), 2u);
    EXPECT_EQ(route[0], viaRegrasp);
    ASSERT_TRUE(g.shortestPath(0, 3, route, 1.9));
    EXPECT_EQ(route[0], viaRegrasp);
    ASSERT_TRUE(g.shortestPath(0, 3, route, 2.1));
    EXPECT_EQ(route, (std::vector<int>{direct1, direct2}));
}

TEST_F(PlannerTest, RoutingParametersAreCheckedAndDeclared)
{
    ManipulationSetup setup(load("pick_place"));
    ob::ParamSet &ps = setup.planner()->params();
    for (const char *name :
         {"regrasp_cost", "adaptive_strategy", "transfer_components", "explore_resolution", "ik_seed_ratio",
          "near_sample_ratio", "near_sample_std", "frontier_ratio", "keep_frontier_regrasps", "axis_walk_ratio",
          "subquery_budget_factor", "subquery_min_checks", "subquery_full_ratio", "subquery_full_share", "threads",
          "lazy_transits", "removal_queries"})
        EXPECT_TRUE(ps.hasParam(name)) << name;
    // out-of-range values are refused by setParam() returning false (OMPL's convention), the value unchanged
    const auto refused = [&](const std::string &name, const std::string &value)
    {
        const std::string before = ps.getParam(name)->getValue();
        const bool set = ps.setParam(name, value);
        EXPECT_EQ(ps.getParam(name)->getValue(), before) << name << " = " << value;
        return !set;
    };
    EXPECT_TRUE(refused("explore_resolution", "0"));
    EXPECT_TRUE(refused("axis_walk_ratio", "-0.5"));
    EXPECT_TRUE(refused("subquery_budget_factor", "-1"));
    EXPECT_TRUE(refused("subquery_min_checks", "0"));
    EXPECT_TRUE(refused("subquery_full_ratio", "2"));
    EXPECT_TRUE(refused("subquery_full_share", "-1"));
    ASSERT_TRUE(ps.setParam("subquery_budget_factor", "0"));
    EXPECT_EQ(ps.getParam("subquery_budget_factor")->getValue(), "0");
    EXPECT_TRUE(refused("near_sample_std", "-0.1"));
    EXPECT_TRUE(refused("frontier_ratio", "1.5"));
    // what is not a finite number is refused too (OMPL's own lexical cast would throw for these)
    for (const char *bad : {"-1", "nan", "inf", "abc", "2.5x", ""})
        EXPECT_TRUE(refused("regrasp_cost", bad)) << bad;
    EXPECT_TRUE(ps.setParam("regrasp_cost", "2.5"));
    EXPECT_EQ(ps.getParam("regrasp_cost")->getValue(), "2.5");
    // the paper's non-adaptive strategy and "every component" transfers still solve the problem
    ASSERT_TRUE(ps.setParam("adaptive_strategy", "0"));
    ASSERT_TRUE(ps.setParam("transfer_components", "0"));
    ASSERT_TRUE(ps.setParam("explore_resolution", "0.03"));
    // and the regrasp removal with straight carries only
    ASSERT_TRUE(ps.setParam("removal_queries", "0"));
    EXPECT_EQ(ps.getParam("removal_queries")->getValue(), "0");
    const RunResult r = solve(setup, 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    // explored at 0.03 by the planner's own solvers: the context's resolution (that of the SpaceInformation's motion
    // validator used by PathGeometric::check()) is never changed by a planner
    EXPECT_DOUBLE_EQ(setup.context()->resolution(), 0.001);
    expectValidSolution(setup);
}

// lazy_transits: an exploration transit whose straight line is blocked is stored with its two ends only and planned
// when its edge is first on a route. Every such edge still unplanned after solving is a transit of exactly two valid
// ends whose straight line is in collision at the exploration step (else it would have been a plain edge), no
// edge verified for a route is unplanned, and the solutions stay valid (validator, PathGeometric::check(); the OMPL
// simplifier round trip of expectValidSolution is checked on the test problems: on MobM's 9-DOF paths OMPL's
// shortcutting can lengthen a path by a fraction of a percent); with lazy_transits=0 no edge is lazy.
TEST_F(PlannerTest, LazyTransitsArePlannedOnlyOnTheRoute)
{
    unsigned int lazyEdges = 0, plannedOnRoute = 0;
    for (const char *lazy : {"1", "0"})
        for (int run = 1; run <= (std::string(lazy) == "1" ? 2 : 1); ++run)
        {
            ManipulationSetup setup(loadProblem(std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/mobm/mobm.yaml"));
            setup.applyParameters({{"lazy_transits", lazy}});
            ASSERT_EQ(setup.planner()->params().getParam("lazy_transits")->getValue(), lazy);
            ASSERT_EQ(solve(setup, 30.0).status, ob::PlannerStatus::EXACT_SOLUTION) << "run " << run;
            expectValidPath(setup);
            const ManipulationGraph &G = setup.planner()->graph();
            const ManipulationContext &ctx = *setup.context();
            // the exported graph marks exactly these edges as not planned
            ob::PlannerData data(setup.spaceInformation());
            setup.planner()->getPlannerData(data);
            std::size_t unplannedExported = 0, unplanned = 0;
            for (unsigned int i = 0; i < data.numVertices(); ++i)
            {
                std::vector<unsigned int> out;
                data.getEdges(i, out);
                for (unsigned int j : out)
                {
                    const auto *me = dynamic_cast<const ManipulationGraphEdge *>(&data.getEdge(i, j));
                    unplannedExported += me != nullptr && !me->planned ? 1 : 0;
                }
            }
            // PlannerData holds one edge per ordered pair of nodes; the planned one of parallel edges is exported
            std::map<std::pair<int, int>, bool> allUnplanned;
            for (std::size_t e = 0; e < G.numEdges(); ++e)
            {
                const ManipulationEdge &E = G.edge(static_cast<int>(e));
                auto it = allUnplanned.emplace(std::make_pair(E.a, E.b), true).first;
                it->second = it->second && E.lazySegment >= 0;
            }
            for (const auto &kv : allUnplanned)
                unplanned += kv.second ? 1 : 0;
            EXPECT_EQ(unplannedExported, unplanned);
            for (std::size_t e = 0; e < G.numEdges(); ++e)
            {
                const ManipulationEdge &E = G.edge(static_cast<int>(e));
                if (E.lazySegment < 0)
                {
                    if (E.verified && std::string(lazy) == "1" && E.kind != ManipulationEdgeKind::CGCP)
                        for (const PathSegment &seg : E.segments)
                            plannedOnRoute += seg.waypoints.size() > 2 ? 1 : 0;
                    continue;
                }
                ++lazyEdges;
                EXPECT_EQ(std::string(lazy), "1");
                EXPECT_FALSE(E.verified) << "edge " << e;
                ASSERT_LT(static_cast<std::size_t>(E.lazySegment), E.segments.size());
                const PathSegment &seg = E.segments[static_cast<std::size_t>(E.lazySegment)];
                EXPECT_EQ(seg.kind, PathSegment::Kind::Transit);
                ASSERT_EQ(seg.waypoints.size(), 2u);
                const ObjectState rest = ctx.atRest(seg.placement);
                EXPECT_FALSE(ctx.collision().inCollision(ctx.data(), seg.waypoints.front(), rest));
                EXPECT_FALSE(ctx.collision().inCollision(ctx.data(), seg.waypoints.back(), rest));
                EXPECT_FALSE(
                    ctx.collision().motionValid(ctx.data(), seg.waypoints.front(), seg.waypoints.back(), rest, 0.02))
                    << "edge " << e << ": a collision-free straight line is not left unplanned";
            }
        }
    // MobM (the project's own problem, no shared data): the 9-DOF robot's transits between grasps around the frame
    // and across the wall are mostly blocked on the straight line (RoBr's and the test problems' never are)
    EXPECT_GT(lazyEdges, 0u);
    std::cout << "lazy edges left unplanned: " << lazyEdges << ", planned segments on routes: " << plannedOnRoute
              << "\n";
}

// Roadmap sub-planners solve: PRM's and LazyPRM's max_nearest_neighbors reads 0 before setup(), and copying that
// onto a query's planner would leave its roadmap without edges (SubQuerySolver copies only changed values)
TEST_F(PlannerTest, RoadmapSubPlannersSolve)
{
    for (const char *name : {"PRM", "LazyPRM"})
    {
        ManipulationSetup setup(load("pick_place"));
        setup.applyParameters({{"transit_planner", name}, {"transfer_planner", name}});
        const RunResult r = solve(setup, 20.0);
        ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << name;
        expectValidSolution(setup);
    }
}

// threads = 2: two planners race (each with its own context and graph); whichever solves first, this planner ends up
// with a valid path, the winner's graph (start and goal connected in it, its node count in the statistics), and
// the ordinary statuses for bad queries and infeasible problems
TEST_F(PlannerTest, RacingThreadsGiveAValidPathAndTheWinnersGraph)
{
    ManipulationSetup setup(load("regrasp"));
    setup.applyParameters({{"threads", "2"}, {"regrasp_cost", "4"}});
    EXPECT_EQ(setup.planner()->params().getParam("threads")->getValue(), "2");
    for (int run = 0; run < 3; ++run)
    {
        setup.simpleSetup().clear();
        const RunResult r = solve(setup, 20.0);
        ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << "run " << run;
        expectValidSolution(setup);
        EXPECT_GE(setup.manipulationPath().numRegrasps(), 1u);
        const ManipulationGraph &g = setup.planner()->graph();
        int start = -1, goal = -1;
        for (std::size_t i = 0; i < g.numNodes(); ++i)
        {
            if (g.node(static_cast<int>(i)).kind == ManipulationNode::Kind::Start)
                start = static_cast<int>(i);
            if (g.node(static_cast<int>(i)).kind == ManipulationNode::Kind::Goal)
                goal = static_cast<int>(i);
        }
        ASSERT_GE(start, 0);
        ASSERT_GE(goal, 0);
        EXPECT_TRUE(g.connected(start, goal)) << "run " << run;
        EXPECT_EQ(setup.planner()->statistics().nodes, g.numNodes());
        EXPECT_EQ(setup.manipulationPath().info.at("planner"), "ManipulationPlanner");
    }

    ob::ParamSet &ps = setup.planner()->params();
    for (const char *bad : {"0", "65", "-1", "2.5"})
        EXPECT_FALSE(ps.setParam("threads", bad)) << bad;
    EXPECT_EQ(ps.getParam("threads")->getValue(), "2");

    // a start in collision: INVALID_START from the race too (the racers get this problem definition's states)
    const auto *space = setup.spaceInformation()->getStateSpace()->as<ManipulationStateSpace>();
    const ManipulationProblem &pb = *setup.problem();
    Eigen::VectorXd q = pb.start.robot;
    q[2] = 0.30;  // wrist slide fully down: through the table
    ob::ScopedState<> start(setup.spaceInformation()), goal(setup.spaceInformation());
    space->setAtRest(start.get(), q, pb.start.object);
    space->setAtRest(goal.get(), pb.goal.robot, pb.goal.object);
    ASSERT_FALSE(setup.spaceInformation()->isValid(start.get()));
    setup.simpleSetup().setStartAndGoalStates(start, goal);
    EXPECT_EQ(setup.simpleSetup().solve(ompl_manip_test::timeLimit(5.0)), ob::PlannerStatus::INVALID_START);

    ManipulationSetup infeasible(load("infeasible"));
    infeasible.applyParameters({{"threads", "2"}});
    const RunResult r = solve(infeasible, 2.0);
    EXPECT_TRUE(r.status == ob::PlannerStatus::TIMEOUT || r.status == ob::PlannerStatus::ABORT) << r.status.asString();
    EXPECT_LT(r.seconds, ompl_manip_test::timeLimit(2.0) + 1.0);
    EXPECT_TRUE(infeasible.manipulationPath().segments.empty());
}
