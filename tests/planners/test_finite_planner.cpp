// SPDX-License-Identifier: BSD-3-Clause
// FiniteManipulationPlanner (K grasps per class x K placements per region, lazy transit/transfer search) on the
// test problems (SCARA-like 4-DOF arm + bar on a table): solutions re-checked by the independent path validator and
// by OMPL's PathGeometric::check(); determinism, failure on the infeasible problem, parameters, termination.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdlib>
#include <set>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/FiniteManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/planners/ManipulationSetup.h"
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

    /** A ManipulationSetup whose SimpleSetup runs a FiniteManipulationPlanner with parameter k. */
    struct FiniteSetup
    {
        explicit FiniteSetup(const std::string &problemName, int k = 4)
        {
            // the planner's RNG is made at its first solve(): seeded here, a run is reproducible
            ompl_manip_test::seedOmpl(1);
            setup = std::make_unique<ManipulationSetup>(load(problemName));
            planner = std::make_shared<FiniteManipulationPlanner>(setup->spaceInformation(), setup->problem());
            EXPECT_TRUE(planner->params().setParam("k", std::to_string(k)));
            setup->simpleSetup().setPlanner(planner);
        }

        ob::PlannerStatus solve(double seconds, double *elapsed = nullptr)
        {
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus st = setup->simpleSetup().solve(ompl_manip_test::timeLimit(seconds));
            if (elapsed != nullptr)
                *elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return st;
        }

        std::unique_ptr<ManipulationSetup> setup;
        std::shared_ptr<FiniteManipulationPlanner> planner;
    };

    /** The independent validator and PathGeometric::check() accept the solution, which starts and ends at the query
        states and alternates transit and transfer motions only. */
    void expectValidSolution(FiniteSetup &fs)
    {
        const ManipulationPath &mp = fs.planner->manipulationPath();
        ASSERT_FALSE(mp.segments.empty());
        const PathValidationReport report = validatePath(*fs.setup->problem(), mp);
        std::string errors;
        for (const std::string &e : report.errors)
            errors += e + "\n";
        EXPECT_TRUE(report.valid) << errors;
        for (std::size_t s = 1; s < mp.segments.size(); ++s)
            EXPECT_NE(mp.segments[s].kind, mp.segments[s - 1].kind) << "segments " << s - 1 << " and " << s;

        auto &ss = fs.setup->simpleSetup();
        ASSERT_TRUE(ss.haveExactSolutionPath());
        og::PathGeometric path = ss.getSolutionPath();
        EXPECT_TRUE(path.check());
        const ob::SpaceInformationPtr &si = fs.setup->spaceInformation();
        EXPECT_LT(si->distance(path.getState(0), ss.getProblemDefinition()->getStartState(0)), 1e-6);
        const auto *goal = ss.getProblemDefinition()->getGoal()->as<ob::GoalState>();
        EXPECT_LT(si->distance(path.getState(path.getStateCount() - 1), goal->getState()), 1e-6);
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            EXPECT_NE(space->classify(path.getState(i - 1), path.getState(i)), ManipulationStateSpace::Motion::Other)
                << "state " << i;
        path.interpolate();
        EXPECT_TRUE(path.check());
    }

    std::vector<Eigen::VectorXd> allWaypoints(const ManipulationPath &mp)
    {
        std::vector<Eigen::VectorXd> w;
        for (const PathSegment &s : mp.segments)
            w.insert(w.end(), s.waypoints.begin(), s.waypoints.end());
        return w;
    }
}  // namespace

class FinitePlannerTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const char *v = std::getenv("OMPL_MANIP_VERBOSE");
        ompl::msg::setLogLevel(v == nullptr ? ompl::msg::LOG_WARN
                                            : (std::string(v) == "2" ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_INFO));
    }
};

TEST_F(FinitePlannerTest, PickPlaceSolvedAndValid)
{
    FiniteSetup fs("pick_place", 4);
    ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(fs);
    // K = 4 grasps of the one class; K = 4 placements of the one region + start + goal
    EXPECT_EQ(fs.planner->numSampledGrasps(), 4u);
    EXPECT_EQ(fs.planner->numSampledPlacements(), 6u);
    const ManipulationStatistics st = fs.planner->statistics();
    EXPECT_GE(st.nodes, 4u);              // start, goal and at least one grasping node at each of their placements
    EXPECT_LE(st.nodes, 2u + 4u * 6u);    // at most one node per (grasp, placement)
    EXPECT_GE(st.manipulationPaths, 3u);  // transit, transfer, transit at least
    EXPECT_EQ(st.pathSegments, fs.planner->manipulationPath().segments.size());
    EXPECT_GE(fs.planner->manipulationPath().numTransfers(), 1u);
    EXPECT_EQ(st.regrasps, fs.planner->manipulationPath().numRegrasps());
    EXPECT_GT(st.timeCGCP, 0.0);
    EXPECT_LE(st.timeCGCP + st.timeTransit + st.timeTransfer, st.timeTotal + 1e-6);

    // the progress properties and the Benchmark run keys agree with statistics()
    const auto &props = fs.planner->getPlannerProgressProperties();
    EXPECT_EQ(props.at("nodes INTEGER")(), std::to_string(st.nodes));
    EXPECT_EQ(props.at("components INTEGER")(), std::to_string(st.components));
    EXPECT_EQ(props.at("manipulation paths INTEGER")(), std::to_string(st.manipulationPaths));
    ompl::tools::Benchmark::RunProperties run;
    FiniteManipulationPlanner::postRunEvent(fs.planner, run);
    EXPECT_EQ(run.at("nodes INTEGER"), std::to_string(st.nodes));
    EXPECT_EQ(run.at("regrasps INTEGER"), std::to_string(st.regrasps));
    EXPECT_EQ(run.at("path segments INTEGER"), std::to_string(st.pathSegments));
    EXPECT_EQ(run.count("time cgcp REAL"), 1u);
    EXPECT_EQ(run.count("time transit REAL"), 1u);
    EXPECT_EQ(run.count("time transfer REAL"), 1u);
    // the shared event ignores planners that are not manipulation planners
    ompl::tools::Benchmark::RunProperties other;
    ManipulationPlannerBase::postRunEvent(std::make_shared<og::RRTConnect>(fs.setup->spaceInformation()), other);
    EXPECT_TRUE(other.empty());

    // planner data: one vertex per node, valid edges only, each a transit or a transfer; start and goal connected
    ob::PlannerData data(fs.setup->spaceInformation());
    fs.planner->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), st.nodes);
    EXPECT_EQ(data.numEdges(), st.manipulationPaths);
    ASSERT_EQ(data.numStartVertices(), 1u);
    ASSERT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.getStartVertex(0).getTag(), data.getGoalVertex(0).getTag());
    std::set<int> tags;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        tags.insert(data.getVertex(i).getTag());
    EXPECT_EQ(tags.size(), st.components);
}

TEST_F(FinitePlannerTest, SameSeedSamePath)
{
    std::vector<std::vector<Eigen::VectorXd>> runs;
    for (int r = 0; r < 2; ++r)
    {
        FiniteSetup fs("pick_place", 4);
        ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        runs.push_back(allWaypoints(fs.planner->manipulationPath()));
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    for (std::size_t i = 0; i < runs[0].size(); ++i)
        EXPECT_EQ(runs[0][i], runs[1][i]) << "waypoint " << i;
}

TEST_F(FinitePlannerTest, InfeasibleNotSolved)
{
    FiniteSetup fs("infeasible", 4);
    double elapsed = 0.0;
    const ob::PlannerStatus st = fs.solve(2.0, &elapsed);
    EXPECT_TRUE(st == ob::PlannerStatus::TIMEOUT || st == ob::PlannerStatus::ABORT) << st.asString();
    EXPECT_LT(elapsed, ompl_manip_test::timeLimit(2.0) + 1.0);
    EXPECT_TRUE(fs.planner->manipulationPath().segments.empty());
    EXPECT_FALSE(fs.setup->simpleSetup().haveSolutionPath());
    // the goal placement is out of reach: no grasping node there, so the goal stays alone
    if (st == ob::PlannerStatus::ABORT)
    {
        EXPECT_GE(fs.planner->statistics().components, 2u);
    }
}

TEST_F(FinitePlannerTest, ContinuousJointsBeyondPiWithoutPlannerErrors)
{
    // the start turns the continuous wrist a whole turn further (2 + 2 pi rad). The sub-queries run as
    // ManipulationPlanner's (solveSubQuery): ends shifted by whole turns into the sub-query planner's bounds, or only
    // the straight motion tried where no shift puts both ends there (here every edge of the start: the finite nodes
    // come from IK, inside [-pi, pi]), never a planner started outside its bounds (OMPL's "start tree could not be
    // initialized" error)
    ManipulationProblem::Ptr problem = load("pick_place_continuous");
    problem->start.robot[3] += 2.0 * M_PI;
    ompl_manip_test::seedOmpl(1);
    ManipulationSetup setup(problem);
    auto planner = std::make_shared<FiniteManipulationPlanner>(setup.spaceInformation(), setup.problem());
    ASSERT_TRUE(planner->params().setParam("k", "8"));
    setup.simpleSetup().setPlanner(planner);
    ompl_manip_test::MessageLog log;
    const ob::PlannerStatus st = setup.simpleSetup().solve(ompl_manip_test::timeLimit(30.0));
    EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
    if (st == ob::PlannerStatus::EXACT_SOLUTION)
    {
        const ManipulationPath &mp = planner->manipulationPath();
        ASSERT_FALSE(mp.segments.empty());
        EXPECT_NEAR(mp.segments.front().waypoints.front()[3], 2.0 + 2.0 * M_PI, 1e-12);
        const PathValidationReport report = validatePath(*setup.problem(), mp);
        EXPECT_TRUE(report.valid) << (report.errors.empty() ? std::string() : report.errors.front());
    }
    else
    {
        EXPECT_EQ(st, ob::PlannerStatus::ABORT) << st.asString();
    }
}

TEST_F(FinitePlannerTest, RegraspSolvedWithRegrasp)
{
    // no grasp works at both the start and the goal placement (see regrasp.yaml): an intermediate placement of the
    // finite set is needed
    FiniteSetup fs("regrasp", 16);
    double elapsed = 0.0;
    ASSERT_EQ(fs.solve(15.0, &elapsed), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(fs);
    EXPECT_GE(fs.planner->manipulationPath().numRegrasps(), 1u);
    EXPECT_GE(fs.planner->statistics().regrasps, 1u);
    std::cout << "[finite] regrasp k=16 solved in " << elapsed << " s, " << fs.planner->statistics().nodes << " nodes"
              << std::endl;
}

TEST_F(FinitePlannerTest, BadParametersRefused)
{
    FiniteSetup fs("pick_place", 4);
    ob::ParamSet &ps = fs.planner->params();
    // refused by setParam() returning false (OMPL's convention), the value unchanged
    for (const char *bad : {"0", "-3", "four", "2.5", "65", "1e30", "10abc"})
        EXPECT_FALSE(ps.setParam("k", bad)) << bad;
    EXPECT_EQ(ps.getParam("k")->getValue(), "4");
    EXPECT_FALSE(ps.setParam("ik_retries", "0"));
    EXPECT_EQ(ps.getParam("ik_retries")->getValue(), "10");
    EXPECT_FALSE(ps.setParam("subquery_checks", "0"));
    EXPECT_FALSE(ps.setParam("regrasp_cost", "-1"));
    EXPECT_EQ(ps.getParam("regrasp_cost")->getValue(), "5");
    EXPECT_FALSE(ps.setParam("transit_planner", "NoSuchPlanner"));
    EXPECT_EQ(ps.getParam("transit_planner")->getValue(), "RRTConnect");
    // the typed setter refuses the same values, by an Exception naming the value and the range
    try
    {
        fs.planner->setK(0);
        FAIL() << "k = 0 accepted";
    }
    catch (const Exception &e)
    {
        EXPECT_STREQ(e.what(), "k: 0 is out of range: expected an integer in [1, 64]");
    }
    EXPECT_EQ(fs.planner->getK(), 4);
    EXPECT_TRUE(ps.setParam("k", "16"));
    EXPECT_EQ(ps.getParam("k")->getValue(), "16");
    EXPECT_TRUE(ps.setParam("transfer_planner", "PRM"));
    EXPECT_TRUE(ps.hasParam("transfer_planner.max_nearest_neighbors"));
    // the wrong space or problem is a setup error
    auto otherProblem = load("pick_place");
    EXPECT_THROW(FiniteManipulationPlanner(fs.setup->spaceInformation(), otherProblem), Exception);
}

TEST_F(FinitePlannerTest, TerminationConditionAlreadyTrue)
{
    FiniteSetup fs("pick_place", 4);
    auto &ss = fs.setup->simpleSetup();
    ss.setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = fs.planner->solve(ob::PlannerTerminationCondition([] { return true; }));
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(st, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(dt, 0.1);
    EXPECT_EQ(fs.planner->numSampledGrasps(), 0u);
}

TEST_F(FinitePlannerTest, SolveTwiceContinuesAndClearForgets)
{
    FiniteSetup fs("pick_place", 4);
    auto &ss = fs.setup->simpleSetup();
    ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const ManipulationStatistics first = fs.planner->statistics();
    const std::vector<Eigen::VectorXd> w1 = allWaypoints(fs.planner->manipulationPath());
    // the second solve reuses the nodes and the cached edges: same graph, same route, no new sub-query
    ss.getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const ManipulationStatistics second = fs.planner->statistics();
    EXPECT_EQ(second.nodes, first.nodes);
    EXPECT_EQ(second.manipulationPaths, first.manipulationPaths);
    EXPECT_EQ(second.timeCGCP, first.timeCGCP);
    EXPECT_EQ(allWaypoints(fs.planner->manipulationPath()).front(), w1.front());
    EXPECT_EQ(allWaypoints(fs.planner->manipulationPath()).back(), w1.back());
    // clear forgets the graph
    ss.clear();
    EXPECT_EQ(fs.planner->numSampledGrasps(), 0u);
    EXPECT_TRUE(fs.planner->manipulationPath().segments.empty());
    EXPECT_EQ(fs.planner->getPlannerProgressProperties().at("nodes INTEGER")(), "0");
    ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
}

TEST_F(FinitePlannerTest, InterruptedSolveContinues)
{
    // a termination condition that becomes true after n polls interrupts the run at a reproducible point (with seed
    // 1 and k = 16: n = 3 and 400 during node generation, 1400 and 1600 during edge evaluations); the next solve()
    // resumes (an interrupted combination is tried again, an interrupted edge is not cached as invalid) and solves
    for (unsigned int n : {3u, 400u, 1400u, 1600u})
    {
        FiniteSetup fs("regrasp", 16);
        // a generous budget per edge: which edges are feasible is not what this test is about
        ASSERT_TRUE(fs.planner->params().setParam("subquery_checks", "500000"));
        auto &ss = fs.setup->simpleSetup();
        ss.setup();
        unsigned int polls = 0;
        const ob::PlannerStatus first =
            fs.planner->solve(ob::PlannerTerminationCondition([&polls, n] { return ++polls > n; }));
        EXPECT_TRUE(first == ob::PlannerStatus::TIMEOUT || first == ob::PlannerStatus::EXACT_SOLUTION)
            << "n = " << n << ": " << first.asString();
        EXPECT_EQ(fs.planner->numSampledGrasps(), 16u) << "n = " << n;
        ss.getProblemDefinition()->clearSolutionPaths();
        ASSERT_EQ(fs.solve(ompl_manip_test::timeLimit(15.0)), ob::PlannerStatus::EXACT_SOLUTION) << "n = " << n;
        expectValidSolution(fs);
    }
}
