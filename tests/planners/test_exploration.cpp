// SPDX-License-Identifier: BSD-3-Clause
// How ManipulationPlanner's exploration ends: an infeasible problem with "no expansion in MAX_NTRY tries", an opt-in
// node cap with "node cap reached", and a stall (max_ntry tries failed in a row) that the stall moves get past to a
// solution the independent validator accepts. Fixed seeds; no timed assertion.
#include <gtest/gtest.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "test_util.h"

namespace ob = ompl::base;
using namespace ompl_manip;

namespace
{
    ManipulationProblem::Ptr load(const std::string &name)
    {
        return loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
    }

    /** A fresh run of \e problem with \e params and OMPL seeded by \e seed, at most \e seconds (never reached by the
        runs below: each ends by itself first). */
    ob::PlannerStatus run(ManipulationSetup &setup, const std::map<std::string, std::string> &params,
                          std::uint_fast32_t seed, double seconds = 120.0)
    {
        ompl_manip_test::seedOmpl(seed);
        setup.applyParameters(params);
        setup.planner()->clear();
        return setup.solve(ompl_manip_test::timeLimit(seconds));
    }

    std::string exploreEnd(const ManipulationSetup &setup)
    {
        const auto &info = setup.manipulationPath().info;
        const auto it = info.find("exploration end");
        return it == info.end() ? std::string() : it->second;
    }

    void expectValid(const ManipulationSetup &setup)
    {
        const PathValidationReport report = validatePath(*setup.problem(), setup.manipulationPath());
        std::string errors;
        for (const std::string &e : report.errors)
            errors += e + "\n";
        EXPECT_TRUE(report.valid) << errors;
    }
}  // namespace

TEST(Exploration, InfeasibleEndsWithNoExpansion)
{
    // infeasible.yaml: the goal table is out of the arm's reach (closed-form bound in the file), so no grasp exists
    // at the goal's placement and the graph cannot grow to the goal however long it runs
    for (std::uint_fast32_t seed : {1u, 2u})
    {
        ManipulationSetup setup(load("infeasible"));
        ompl_manip_test::MessageLog log;
        const ob::PlannerStatus st = run(setup, {}, seed);
        EXPECT_EQ(st, ob::PlannerStatus::ABORT) << "seed " << seed << ": " << st.asString();
        EXPECT_EQ(exploreEnd(setup), "no expansion in MAX_NTRY tries") << "seed " << seed;
        EXPECT_EQ(log.count(ompl::msg::LOG_INFO,
                            "no expansion in MAX_NTRY tries (max_ntry = 500): no grasp is "
                            "reachable at the goal's placement"),
                  1u)
            << log.all();
        EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
        EXPECT_TRUE(setup.manipulationPath().segments.empty());
    }
}

TEST(Exploration, InfeasibleStartEndsWithNoExpansion)
{
    // the same problem with start and goal swapped: now the start's placement is the one without a grasp
    auto problem = load("infeasible");
    std::swap(problem->start, problem->goal);
    ManipulationSetup setup(problem);
    ompl_manip_test::MessageLog log;
    EXPECT_EQ(run(setup, {}, 3), ob::PlannerStatus::ABORT);
    EXPECT_EQ(exploreEnd(setup), "no expansion in MAX_NTRY tries");
    EXPECT_EQ(log.count(ompl::msg::LOG_INFO, "no grasp is reachable at the start's placement"), 1u) << log.all();
}

TEST(Exploration, NodeCapEndsWithItsOwnMessage)
{
    // regrasp.yaml needs a regrasp; with at most 3 nodes (start, goal and one grasping node) the query cannot even
    // attach a node, and once the transfers of that node have all failed, the cap is what ends the run
    ManipulationSetup setup(load("regrasp"));
    ompl_manip_test::MessageLog log;
    const ob::PlannerStatus st = run(setup, {{"max_nodes", "3"}, {"max_ntry", "20"}}, 1);
    EXPECT_EQ(st, ob::PlannerStatus::ABORT) << st.asString();
    EXPECT_EQ(exploreEnd(setup), "node cap reached");
    EXPECT_EQ(log.count(ompl::msg::LOG_INFO, "node cap reached (max_nodes = 3)"), 1u) << log.all();
    EXPECT_EQ(log.count(ompl::msg::LOG_INFO, "no expansion in MAX_NTRY tries"), 0u) << log.all();
    EXPECT_LE(setup.planner()->statistics().nodes, 3u);
}

TEST(Exploration, NoCapByDefault)
{
    ManipulationSetup setup(load("regrasp"));
    EXPECT_EQ(setup.planner()->params().getParam("max_nodes")->getValue(), "0");
    setup.applyParameters({{"max_nodes", "40"}});
    EXPECT_EQ(setup.planner()->params().getParam("max_nodes")->getValue(), "40");
    setup.applyParameters({{"max_nodes", "0"}});
    EXPECT_EQ(setup.planner()->params().getParam("max_nodes")->getValue(), "0");
}

TEST(Exploration, StallMovesGetPastAStall)
{
    // max_ntry = 2: the exploration stalls again and again (two failed tries in a row are common on regrasp.yaml,
    // where most transfers cannot cross the wall). Each stall (expandGraph() false) used to end the run ("graph
    // exhausted"); now the stall moves go on and the run solves. The same seed twice gives the same path.
    std::vector<std::vector<Eigen::VectorXd>> paths;
    for (int k = 0; k < 2; ++k)
    {
        ManipulationSetup setup(load("regrasp"));
        ompl_manip_test::MessageLog log;
        const ob::PlannerStatus st = run(setup, {{"max_ntry", "2"}}, 2);
        ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << st.asString() << "\n" << log.all();
        EXPECT_GE(log.count(ompl::msg::LOG_DEBUG, "2 expansion tries failed in a row: stall moves at level"), 1u)
            << log.all();
        EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
        EXPECT_TRUE(exploreEnd(setup).empty());
        expectValid(setup);
        std::vector<Eigen::VectorXd> w;
        for (const PathSegment &s : setup.manipulationPath().segments)
            w.insert(w.end(), s.waypoints.begin(), s.waypoints.end());
        paths.push_back(std::move(w));
        // the stall moves are off again once solve() returns: the budgets' parameter reads as it was set
        EXPECT_EQ(setup.planner()->params().getParam("subquery_min_checks")->getValue(),
                  ManipulationSetup(load("regrasp")).planner()->params().getParam("subquery_min_checks")->getValue());
    }
    ASSERT_EQ(paths[0].size(), paths[1].size());
    for (std::size_t i = 0; i < paths[0].size(); ++i)
        EXPECT_EQ(paths[0][i], paths[1][i]) << "waypoint " << i;
}

namespace
{
    /** LBKPIECE1 counting its solve() calls, selected by name through registerGeometricPlanner(). */
    class CountingLBKPIECE1 : public ompl::geometric::LBKPIECE1
    {
    public:
        explicit CountingLBKPIECE1(const ob::SpaceInformationPtr &si) : ompl::geometric::LBKPIECE1(si)
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            ++calls;
            return ompl::geometric::LBKPIECE1::solve(ptc);
        }
        static std::atomic<int> calls;
    };
    std::atomic<int> CountingLBKPIECE1::calls{0};

    /** A sub-planner that never finds a path (and counts its calls): as transfer_planner, only straight transfers
        succeed until a stall. */
    class FailingPlanner : public ob::Planner
    {
    public:
        explicit FailingPlanner(const ob::SpaceInformationPtr &si) : ob::Planner(si, "FailingPlanner")
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
        {
            ++calls;
            return ob::PlannerStatus::TIMEOUT;
        }
        static std::atomic<int> calls;
    };
    std::atomic<int> FailingPlanner::calls{0};

    void registerTestPlanners()
    {
        registerGeometricPlanner("CountingLBKPIECE1", [](const ob::SpaceInformationPtr &si)
                                 { return std::make_shared<CountingLBKPIECE1>(si); });
        registerGeometricPlanner(
            "FailingPlanner", [](const ob::SpaceInformationPtr &si) { return std::make_shared<FailingPlanner>(si); });
    }

}  // namespace

TEST(Exploration, StalledTransfersRunTheStallPlanner)
{
    registerTestPlanners();
    // approach_shelf.yaml, whose transfers into the shelf need a planner: with a transfer_planner that never finds
    // a path the exploration stalls, and then the transfers run stall_transfer_planner, which gets the run to a
    // valid solution
    {
        ManipulationSetup setup(load("approach_shelf"));
        ompl_manip_test::MessageLog log;
        CountingLBKPIECE1::calls = 0;
        FailingPlanner::calls = 0;
        const ob::PlannerStatus st =
            run(setup, {{"transfer_planner", "FailingPlanner"}, {"stall_transfer_planner", "CountingLBKPIECE1"}}, 2);
        ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << log.all();
        expectValid(setup);
        EXPECT_GE(log.count(ompl::msg::LOG_DEBUG, "stall moves at level"), 1u);
        EXPECT_GE(FailingPlanner::calls.load(), 1);
        EXPECT_GE(CountingLBKPIECE1::calls.load(), 2);
        EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
        // its one instance is set up once: no "Planner setup called multiple times" from the second query on
        EXPECT_EQ(log.count(ompl::msg::LOG_WARN, ""), 0u) << log.all();
        EXPECT_EQ(setup.planner()->getTransferPlanner(), "FailingPlanner");
    }
    // a run that never stalls (seed 2 with the default max_ntry) never runs it
    {
        ManipulationSetup setup(load("regrasp"));
        ompl_manip_test::MessageLog log;
        CountingLBKPIECE1::calls = 0;
        const ob::PlannerStatus st = run(setup, {{"stall_transfer_planner", "CountingLBKPIECE1"}}, 2);
        ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << log.all();
        expectValid(setup);
        EXPECT_EQ(log.count(ompl::msg::LOG_DEBUG, "stall moves at level"), 0u);
        EXPECT_EQ(CountingLBKPIECE1::calls.load(), 0);
    }
}

TEST(Exploration, QueryTransitChoiceKeepsThePlannerThatSucceedsMoreOften)
{
    // Laplace's rule, (successes + 1) / (tries + 2), per planner; transit_planner (0) on a tie
    struct Step
    {
        bool stallPlanner, solved;  // the transit recorded
        bool next;                  // the planner chosen after it
        const char *rates;          // transit_planner's against the second's, after it
    };
    const Step steps[] = {{false, true, false, "2/3 against 1/2"},  {false, false, false, "2/4 against 1/2"},
                          {false, false, true, "2/5 against 1/2"},  {true, false, false, "2/5 against 1/3"},
                          {false, false, false, "2/6 against 1/3"}, {false, false, true, "2/7 against 1/3"},
                          {true, true, true, "2/7 against 2/4"}};
    QueryTransitChoice c;
    EXPECT_FALSE(c.stallPlanner());
    for (const Step &step : steps)
    {
        c.record(step.stallPlanner, step.solved);
        EXPECT_EQ(c.stallPlanner(), step.next) << step.rates;
    }
    EXPECT_DOUBLE_EQ(c.rate(0), 2.0 / 7.0);
    EXPECT_DOUBLE_EQ(c.rate(1), 2.0 / 4.0);
}

TEST(Exploration, QueryTransitsRunTheSecondPlannerWhereTheFirstFails)
{
    registerTestPlanners();
    // with a transit_planner that never finds a path, the transits from the start and the goal that need a
    // planner run query_transit_planner after the first failure, and the run gets to a valid solution
    ManipulationSetup setup(load("approach_walls"));
    ompl_manip_test::MessageLog log;
    CountingLBKPIECE1::calls = 0;
    FailingPlanner::calls = 0;
    const ob::PlannerStatus st =
        run(setup, {{"transit_planner", "FailingPlanner"}, {"query_transit_planner", "CountingLBKPIECE1"}}, 1, 30.0);
    ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << log.all();
    expectValid(setup);
    EXPECT_GE(FailingPlanner::calls.load(), 1);
    EXPECT_GE(CountingLBKPIECE1::calls.load(), 1);
    EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
    EXPECT_EQ(log.count(ompl::msg::LOG_WARN, ""), 0u) << log.all();
    EXPECT_EQ(setup.planner()->getQueryTransitPlanner(), "CountingLBKPIECE1");
}

TEST(Exploration, SubQueryProjectionDoesNotDependOnTheSeedSequence)
{
    // the sub-query space's default projection (the grid of the KPIECE family, the stall planners') is drawn from a
    // fixed seed, not from OMPL's seed sequence, which a program may seed only after it made its planner: solvers
    // made at different points of the sequence project a configuration alike; its cell sizes are a twentieth of
    // each projected range of the bounds (closed form: the sum of |row| times the joint ranges)
    ManipulationSetup setup(load("approach_shelf"));
    const auto &ctx = *setup.context();
    const Eigen::Index n = static_cast<Eigen::Index>(ctx.dimension());
    std::vector<Eigen::VectorXd> projected;
    for (const std::uint_fast32_t seed : {1u, 7u})
    {
        ompl_manip_test::seedOmpl(seed);
        SubQuerySolver solver(setup.context());
        const ob::StateSpacePtr &space = solver.spaceInformation()->getStateSpace();
        const ob::ProjectionEvaluatorPtr proj = space->getDefaultProjection();
        const unsigned int rows = std::max(2u, static_cast<unsigned int>(std::ceil(std::log(static_cast<double>(n)))));
        ASSERT_EQ(proj->getDimension(), rows);
        ob::ScopedState<> s(space);
        for (Eigen::Index i = 0; i < n; ++i)
            s[static_cast<unsigned int>(i)] = ctx.lower()[i] + 0.3 * (ctx.upper()[i] - ctx.lower()[i]);
        Eigen::VectorXd out(rows);
        proj->project(s.get(), out);
        projected.push_back(out);
        // the projected range of the bounds: each corner's projection, the extremes per row
        Eigen::VectorXd lo = Eigen::VectorXd::Constant(rows, 1e300), hi = Eigen::VectorXd::Constant(rows, -1e300);
        for (long corner = 0; corner < (1L << n); ++corner)
        {
            for (Eigen::Index i = 0; i < n; ++i)
                s[static_cast<unsigned int>(i)] = (corner >> i) & 1 ? ctx.upper()[i] : ctx.lower()[i];
            proj->project(s.get(), out);
            lo = lo.cwiseMin(out);
            hi = hi.cwiseMax(out);
        }
        for (unsigned int r = 0; r < rows; ++r)
            EXPECT_NEAR(proj->getCellSizes()[r], (hi[r] - lo[r]) / 20.0, 1e-9 * (hi[r] - lo[r])) << r;
    }
    EXPECT_TRUE(projected[0].isApprox(projected[1], 1e-12))
        << projected[0].transpose() << " / " << projected[1].transpose();
}

// That a seed fixes a run whose transfers go through the stall planner, with one thread and with two, is checked
// across processes by cli.same_seed_same_path_under_load (hpp_wall_window, with the shared data):
// in one process, runs of one seed on new or cleared setups can differ (README, Determinism).

TEST(Exploration, ContinuousJointsBeyondPiWithoutPlannerErrors)
{
    // sub-queries whose ends lie beyond pi on a continuous joint are shifted by whole turns into the sub-query
    // planner's bounds (or only their straight motion tried): no "start tree could not be initialized" line
    unsigned int solved = 0;
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        ManipulationSetup setup(load("pick_place_continuous"));
        ompl_manip_test::MessageLog log;
        const ob::PlannerStatus st = run(setup, {}, seed, 30.0);
        EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << "seed " << seed << "\n" << log.all();
        if (st == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ++solved;
            expectValid(setup);
        }
    }
    EXPECT_GE(solved, 1u);
}

// A sub-query whose ends lie within a turn of each other but on either side of pi on a continuous joint (the wrist
// at 3.0 and 3.5 rad) has no whole-turn shift into the planner's bounds [-pi, pi]; it runs its planner in a sampling
// window of one turn centred between the ends instead of trying only the straight motion. pick_place_continuous with
// a pillar where the stretched-out arm sweeps at shoulder angle 0: the straight motion from shoulder -0.6 to 0.6
// hits it, the planner folds the elbow past it. The path ends exactly at both ends, its motions are valid, and
// no planner error is printed.
TEST(Exploration, SubQueriesAcrossPiOnAContinuousJointRunTheirPlanner)
{
    std::ifstream in(ompl_manip_test::resource("problems/pick_place_continuous.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string urdfKey = "urdf: ../urdf/test_scara_4dof_continuous.urdf", sceneKey = "scene:\n";
    ASSERT_NE(text.find(urdfKey), std::string::npos);
    text.replace(text.find(urdfKey), urdfKey.size(),
                 "urdf: " + ompl_manip_test::resource("urdf/test_scara_4dof_continuous.urdf"));
    text.replace(text.find(sceneKey), sceneKey.size(),
                 "scene:\n  - name: pillar\n    shapes:\n      - {box: [0.06, 0.06, 0.8]}\n"
                 "    pose: {xyz: [0.62, 0, 0.4]}\n");
    const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                      ("ompl_manip_pillar_continuous_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(tmp) << text;
    const ManipulationProblem::Ptr problem = loadProblem(tmp.string());
    std::filesystem::remove(tmp);
    const auto ctx = std::make_shared<ManipulationContext>(problem);
    SubQuerySolver transit(ctx);
    ompl::RNG rng(5);
    transit.setRng(&rng);
    const Placement p = problem->goal.object;
    const ObjectState rest = ctx->atRest(p);
    Eigen::VectorXd a(4), b(4);
    a << -0.6, 0.0, 0.05, 3.0;
    b << 0.6, 0.0, 0.05, 3.5;
    ASSERT_TRUE(ctx->validAtRest(a, p));
    ASSERT_TRUE(ctx->validAtRest(b, p));
    std::vector<Eigen::VectorXd> path;
    ASSERT_FALSE(transit.straightLine(a, b, rest, path)) << "the pillar must be in the straight motion's way";
    ompl_manip_test::MessageLog log;
    ASSERT_TRUE(solveSubQuery(*ctx, transit, a, b, rest, path, nullptr));
    EXPECT_EQ(transit.plannerCalls(), 1u);
    EXPECT_EQ(log.count(ompl::msg::LOG_ERROR, ""), 0u) << log.all();
    ASSERT_GE(path.size(), 3u);
    EXPECT_EQ(path.front(), a);
    EXPECT_EQ(path.back(), b);
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        EXPECT_TRUE(solutionMotionValid(*ctx, path[i - 1], path[i], rest, ctx->resolution())) << "motion " << i;
        EXPECT_LE(std::abs(path[i][3] - 3.25), M_PI + 1e-9) << "waypoint " << i << ": outside the window";
    }
    // the space's own bounds are back after the query
    const auto &bounds = transit.spaceInformation()->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    EXPECT_DOUBLE_EQ(bounds.low[3], ctx->lower()[3]);
    EXPECT_DOUBLE_EQ(bounds.high[3], ctx->upper()[3]);
}

// The regrasp removal's motions are checked at the exploration step; one that the solution's finer grids find in
// collision may have no repair (a transit leaving a new release whose gripper grazes the object). Such a result
// must not reject the route (which made every later step build the same route and fail again: 23 rejections on
// mobile_far_tables seed 1 at commit e52ec0a): the removal is drawn again, at the fine step last, else the route's own
// segments are kept. On these seeds (2 of seeds 1-40 at commit 85f4b96) a removal result fails its re-check; no route
// is rejected, and each run ends with a path the validator accepts.
TEST(Exploration, RegraspRemovalResultsThatFailTheirRecheckAreDrawnAgain)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    ManipulationSetup setup(
        loadProblem(std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/suite/mobile_far_tables/mobile_far_tables.yaml"));
    std::size_t redrawn = 0;
    for (std::uint_fast32_t seed : {12u, 37u})
    {
        ompl_manip_test::MessageLog log;
        ASSERT_EQ(run(setup, {}, seed, 60.0), ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        expectValid(setup);
        EXPECT_EQ(log.count(ompl::msg::LOG_WARN, "route rejected"), 0u) << "seed " << seed << "\n" << log.all();
        const std::size_t n = log.count(ompl::msg::LOG_DEBUG, "regrasp removal: segment");
        redrawn += n;
    }
    EXPECT_GE(redrawn, 1u) << "no removal result failed its re-check on these seeds: the test checks nothing";
}
