// SPDX-License-Identifier: BSD-3-Clause
// The manipulation planners as drop-in ompl::base::Planner objects: parameters that refuse bad values by setParam()
// returning false, typed setters with the same checks, specs, solve() that never throws (a throwing sub-planner, a
// NaN start), PlannerData that outlives the next export, planners made from the SpaceInformation alone (SimpleSetup,
// Benchmark allocators), the setup's path from its current planner, and the status names.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/FiniteManipulationPlanner.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/tools/BenchmarkLog.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

namespace ob = ompl::base;
using namespace ompl_manip;

namespace
{
    ManipulationProblem::Ptr load(const std::string &name)
    {
        return loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
    }

    /** Collects OMPL's log messages of level ERROR while alive. */
    class ErrorLog : public ompl::msg::OutputHandler
    {
    public:
        ErrorLog()
        {
            ompl::msg::useOutputHandler(this);
        }
        ~ErrorLog() override
        {
            ompl::msg::restorePreviousOutputHandler();
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level == ompl::msg::LOG_ERROR)
                errors.push_back(text);
        }
        bool contains(const std::string &part) const
        {
            for (const std::string &e : errors)
                if (e.find(part) != std::string::npos)
                    return true;
            return false;
        }
        std::vector<std::string> errors;
    };

    /** A sub-planner whose solve() throws, selected by name through registerGeometricPlanner(). */
    class ThrowingPlanner : public ob::Planner
    {
    public:
        explicit ThrowingPlanner(const ob::SpaceInformationPtr &si) : ob::Planner(si, "ThrowingPlanner")
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
        {
            ++calls;
            throw std::runtime_error("ThrowingPlanner fails on purpose");
        }
        static std::atomic<int> calls;
    };
    std::atomic<int> ThrowingPlanner::calls{0};

    void expectValid(const ManipulationProblem &problem, const ManipulationPath &path)
    {
        ASSERT_FALSE(path.segments.empty());
        const PathValidationReport report = validatePath(problem, path);
        std::string errors;
        for (const std::string &e : report.errors)
            errors += e + "\n";
        EXPECT_TRUE(report.valid) << errors;
    }
}  // namespace

TEST(PlannerParameters, IntegersAreParsedStrictly)
{
    ManipulationSetup setup(load("pick_place"));
    ob::ParamSet &ps = setup.planner()->params();
    ErrorLog log;
    // OMPL's own lexical cast would store "-3" as 4294967293, "2.5" and "1e30" as 2 and 1, "10abc" as 10
    for (const char *bad : {"-3", "2.5", "1e30", "10abc", "", " 5", "99999999999999999999"})
    {
        EXPECT_FALSE(ps.setParam("max_nodes", bad)) << bad;
        EXPECT_EQ(ps.getParam("max_nodes")->getValue(), "0") << bad;  // 0: no node cap
    }
    EXPECT_TRUE(
        log.contains("max_nodes: '-3' is not a non-negative integer (expected a non-negative integer in "
                     "[0, 1000000000])"));
    EXPECT_FALSE(ps.setParam("max_ntry", "0"));
    EXPECT_EQ(ps.getParam("max_ntry")->getValue(), "500");
    EXPECT_TRUE(log.contains("max_ntry: 0 is out of range: expected an integer in [1, 1000000000]"));
    EXPECT_TRUE(ps.setParam("max_nodes", "+400"));
    EXPECT_EQ(ps.getParam("max_nodes")->getValue(), "400");
    EXPECT_FALSE(ps.setParam("use_visibility", "2"));
    EXPECT_TRUE(ps.setParam("use_visibility", "false"));
    EXPECT_EQ(ps.getParam("use_visibility")->getValue(), "0");
}

TEST(PlannerParameters, InputErrorNamesTheRange)
{
    auto problem = load("pick_place");
    ManipulationSetup setup(problem);
    try
    {
        setup.applyParameters({{"threads", "65"}}, "command line");
        FAIL() << "threads = 65 accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), "command line");
        EXPECT_NE(std::string(e.what()).find("--param threads"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("expected an integer in [1, 64]"), std::string::npos) << e.what();
    }
    problem->plannerParams["near_sample_std"] = "-0.1";
    try
    {
        setup.applyParameters();
        FAIL() << "near_sample_std = -0.1 accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), problem->sourceFile);
        EXPECT_NE(std::string(e.what()).find("planner.params.near_sample_std"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("expected a real number in [0.001, 1]"), std::string::npos) << e.what();
    }
    EXPECT_EQ(setup.planner()->params().getParam("near_sample_std")->getValue(), "0.05");
}

TEST(PlannerParameters, TypedSettersShareTheChecks)
{
    ManipulationSetup setup(load("pick_place"));
    ManipulationPlanner &p = *setup.planner();
    p.setMaxNtry(42);
    EXPECT_EQ(p.getMaxNtry(), 42u);
    EXPECT_EQ(p.params().getParam("max_ntry")->getValue(), "42");
    ASSERT_TRUE(p.params().setParam("max_nodes", "123"));
    EXPECT_EQ(p.getMaxNodes(), 123u);
    p.setThreads(2);
    EXPECT_EQ(p.getThreads(), 2u);
    p.setRegraspCost(2.5);
    EXPECT_DOUBLE_EQ(p.getRegraspCost(), 2.5);
    p.setExploreResolution(0.03);
    EXPECT_DOUBLE_EQ(p.getExploreResolution(), 0.03);
    p.setSubqueryChecks(2000.0);
    EXPECT_DOUBLE_EQ(p.getSubqueryChecks(), 2000.0);
    p.setTransitPlanner("PRM");
    EXPECT_EQ(p.getTransitPlanner(), "PRM");
    EXPECT_TRUE(p.params().hasParam("transit_planner.max_nearest_neighbors"));
    auto refusal = [](const std::function<void()> &set)
    {
        try
        {
            set();
        }
        catch (const Exception &e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refusal([&] { p.setThreads(0); }), "threads: 0 is out of range: expected an integer in [1, 64]");
    EXPECT_EQ(refusal([&] { p.setRegraspCost(-1.0); }),
              "regrasp_cost: -1 is out of range: expected a real number in [0, 100]");
    EXPECT_EQ(refusal([&] { p.setInGnPBias(std::numeric_limits<double>::quiet_NaN()); }).find("in_gnp_bias: "), 0u);
    EXPECT_EQ(refusal([&] { p.setTransferPlanner("NoSuchPlanner"); }).find("transfer_planner: unknown planner"), 0u);
    EXPECT_EQ(p.getThreads(), 2u);
    EXPECT_DOUBLE_EQ(p.getRegraspCost(), 2.5);
    EXPECT_EQ(p.getTransferPlanner(), "RRTConnect");

    // the second planners, of the transfers while stalled and of the query's transits: LBKPIECE1 by default, with
    // its parameters; "none" or another name
    struct SecondPlanner
    {
        std::string name;
        std::function<void(const std::string &)> set;
        std::function<std::string()> get;
    };
    const std::vector<SecondPlanner> second{
        {"stall_transfer_planner", [&](const std::string &v) { p.setStallTransferPlanner(v); },
         [&] { return p.getStallTransferPlanner(); }},
        {"query_transit_planner", [&](const std::string &v) { p.setQueryTransitPlanner(v); },
         [&] { return p.getQueryTransitPlanner(); }}};
    for (const SecondPlanner &sp : second)
    {
        SCOPED_TRACE(sp.name);
        EXPECT_EQ(sp.get(), "LBKPIECE1");
        EXPECT_EQ(p.params().getParam(sp.name)->getValue(), "LBKPIECE1");
        EXPECT_TRUE(p.params().hasParam(sp.name + ".range"));
        // (planners registered by other tests follow OMPL's in the list)
        EXPECT_EQ(refusal([&] { sp.set("NoSuchPlanner"); })
                      .find(sp.name +
                            ": unknown planner 'NoSuchPlanner' (expected one of: RRTConnect, RRT, RRTstar, LazyRRT, "
                            "TRRT, BiTRRT, PRM, PRMstar, LazyPRM, LazyPRMstar, SPARS, SPARStwo, KPIECE1, BKPIECE1, "
                            "LBKPIECE1, EST, BiEST, SBL, STRIDE, PDST"),
                  0u);
        EXPECT_EQ(sp.get(), "LBKPIECE1");
        sp.set("none");
        EXPECT_EQ(sp.get(), "none");
        EXPECT_EQ(p.params().getParam(sp.name)->getValue(), "none");
        ASSERT_TRUE(p.params().setParam(sp.name, "BiEST"));
        EXPECT_EQ(sp.get(), "BiEST");
        EXPECT_TRUE(p.params().hasParam(sp.name + ".range"));
    }
    EXPECT_EQ(p.getTransferPlanner(), "RRTConnect");
    EXPECT_EQ(p.getTransitPlanner(), "PRM");
    EXPECT_EQ(p.getTransferPlanner(), "RRTConnect");
}

TEST(PlannerSpecs, GoalStateOnlyAndMultithreaded)
{
    ManipulationSetup setup(load("pick_place"));
    const ob::PlannerSpecs &specs = setup.planner()->getSpecs();
    EXPECT_EQ(specs.recognizedGoal, ob::GOAL_STATE);
    EXPECT_TRUE(specs.multithreaded);
    FiniteManipulationPlanner finite(setup.spaceInformation());
    EXPECT_EQ(finite.getSpecs().recognizedGoal, ob::GOAL_STATE);
    EXPECT_FALSE(finite.getSpecs().multithreaded);
}

TEST(PlannerSolve, ThrowingSubPlannerIsACrashAndThePlannerStaysUsable)
{
    registerGeometricPlanner("ThrowingPlanner",
                             [](const ob::SpaceInformationPtr &si) { return std::make_shared<ThrowingPlanner>(si); });
    EXPECT_THROW(registerGeometricPlanner("RRTConnect", [](const ob::SpaceInformationPtr &si)
                                          { return std::make_shared<ThrowingPlanner>(si); }),
                 Exception);
    EXPECT_THROW(registerGeometricPlanner(
                     "none", [](const ob::SpaceInformationPtr &si) { return std::make_shared<ThrowingPlanner>(si); }),
                 Exception);
    const std::vector<std::string> names = geometricPlannerNames();
    EXPECT_EQ(names.back(), "ThrowingPlanner");

    // both planners, on the problem whose transfers need a planner (not only straight lines)
    for (const int which : {0, 1})
    {
        ompl_manip_test::seedOmpl(1);
        ManipulationSetup setup(load("regrasp"));
        std::shared_ptr<ManipulationPlannerBase> planner = setup.planner();
        if (which == 1)
        {
            auto finite = std::make_shared<FiniteManipulationPlanner>(setup.spaceInformation());
            finite->setK(16);
            setup.simpleSetup().setPlanner(finite);
            planner = finite;
        }
        planner->setTransitPlanner("ThrowingPlanner");
        planner->setTransferPlanner("ThrowingPlanner");
        ob::PlannerStatus st;
        {
            ErrorLog log;
            ThrowingPlanner::calls = 0;
            EXPECT_NO_THROW(st = setup.solve(ompl_manip_test::timeLimit(60.0)));
            EXPECT_EQ(ThrowingPlanner::calls.load(), 1) << planner->getName();
            EXPECT_EQ(st, ob::PlannerStatus::CRASH) << planner->getName();
            EXPECT_TRUE(
                log.contains(planner->getName() + ": planning stopped by an error: ThrowingPlanner fails on purpose"));
        }
        planner->setTransitPlanner("RRTConnect");
        planner->setTransferPlanner("RRTConnect");
        planner->clear();
        st = setup.solve(ompl_manip_test::timeLimit(60.0));
        EXPECT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << planner->getName();
        expectValid(*setup.problem(), setup.manipulationPath());
        EXPECT_EQ(setup.manipulationPath().info.at("planner"), planner->getName());
    }
}

TEST(PlannerSolve, NanStartIsInvalidStartNotAnException)
{
    ManipulationSetup setup(load("pick_place"));
    auto &ss = setup.simpleSetup();
    const auto *space = setup.spaceInformation()->getStateSpace()->as<ManipulationStateSpace>();
    const ManipulationProblem &pb = *setup.problem();
    ob::ScopedState<> start(setup.spaceInformation()), goal(setup.spaceInformation());
    Eigen::VectorXd q = pb.start.robot;
    q[1] = std::numeric_limits<double>::quiet_NaN();
    space->setAtRest(start.get(), q, pb.start.object);
    space->setAtRest(goal.get(), pb.goal.robot, pb.goal.object);
    ss.setStartAndGoalStates(start, goal);
    for (const std::shared_ptr<ManipulationPlannerBase> &planner :
         std::vector<std::shared_ptr<ManipulationPlannerBase>>{
             setup.planner(), std::make_shared<FiniteManipulationPlanner>(setup.spaceInformation())})
    {
        ss.setPlanner(planner);
        ob::PlannerStatus st;
        EXPECT_NO_THROW(st = ss.solve(ompl_manip_test::timeLimit(5.0))) << planner->getName();
        EXPECT_EQ(st, ob::PlannerStatus::INVALID_START) << planner->getName();
    }
    // the same planner then solves the valid query
    space->setAtRest(start.get(), pb.start.robot, pb.start.object);
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(setup.planner());
    ompl_manip_test::seedOmpl(1);
    setup.planner()->clear();
    EXPECT_EQ(ss.solve(ompl_manip_test::timeLimit(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    expectValid(pb, setup.manipulationPath());
}

TEST(PlannerData, EarlierExportStaysReadable)
{
    ompl_manip_test::seedOmpl(1);
    auto setup = std::make_unique<ManipulationSetup>(load("pick_place"));
    ASSERT_EQ(setup->solve(ompl_manip_test::timeLimit(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const ob::SpaceInformationPtr si = setup->spaceInformation();
    const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
    ob::PlannerData first(si);
    setup->planner()->getPlannerData(first);
    ASSERT_GT(first.numVertices(), 2u);
    std::vector<Eigen::VectorXd> joints;
    for (unsigned int i = 0; i < first.numVertices(); ++i)
        joints.push_back(space->joints(first.getVertex(i).getState()));

    // a second export (of a larger graph, after another solve) and the planner gone leave the first one intact
    setup->planner()->clear();
    ASSERT_EQ(setup->solve(ompl_manip_test::timeLimit(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData second(si);
    setup->planner()->getPlannerData(second);
    ASSERT_GT(second.numVertices(), 2u);
    setup.reset();
    ASSERT_EQ(first.numVertices(), joints.size());
    for (unsigned int i = 0; i < first.numVertices(); ++i)
    {
        const ob::State *s = first.getVertex(i).getState();
        EXPECT_EQ(space->joints(s), joints[i]) << "vertex " << i;
        EXPECT_TRUE(si->satisfiesBounds(s)) << "vertex " << i;
    }
    EXPECT_GT(second.numEdges(), 0u);
}

TEST(PlannerAllocation, FromTheSpaceInformationAlone)
{
    ManipulationSetup setup(load("pick_place"));
    const ob::SpaceInformationPtr &si = setup.spaceInformation();
    // OMPL's PlannerAllocator: the problem comes from the SpaceInformation's ManipulationStateSpace
    const ob::PlannerAllocator manipulation = [](const ob::SpaceInformationPtr &s)
    { return std::make_shared<ManipulationPlanner>(s); };
    const ob::PlannerAllocator finite = [](const ob::SpaceInformationPtr &s)
    { return std::make_shared<FiniteManipulationPlanner>(s); };
    const ob::PlannerPtr p = manipulation(si);
    EXPECT_EQ(std::dynamic_pointer_cast<ManipulationPlannerBase>(p)->problem(), setup.problem());

    // the setup's path is its current planner's
    ompl_manip_test::seedOmpl(1);
    setup.simpleSetup().setPlanner(finite(si));
    ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(setup.manipulationPath().info.at("planner"), "FiniteManipulationPlanner");
    expectValid(*setup.problem(), setup.manipulationPath());
    EXPECT_TRUE(setup.planner()->manipulationPath().segments.empty());
    setup.simpleSetup().setPlanner(p);
    ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(setup.manipulationPath().info.at("planner"), "ManipulationPlanner");

    // a Benchmark of both through addPlannerAllocator, one run each
    ompl::tools::Benchmark benchmark(setup.simpleSetup(), "allocators");
    benchmark.addPlannerAllocator(manipulation);
    benchmark.addPlannerAllocator(finite);
    benchmark.setPostRunEvent(&ManipulationPlannerBase::postRunEvent);
    ompl::tools::Benchmark::Request request(20.0, 4096.0, 1);
    request.displayProgress = false;
    request.simplify = false;
    benchmark.benchmark(request);
    const auto &exp = benchmark.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 2u);
    for (const auto &planner : exp.planners)
    {
        ASSERT_EQ(planner.runs.size(), 1u) << planner.name;
        EXPECT_EQ(planner.runs[0].at("solved BOOLEAN"), "1") << planner.name;
        EXPECT_NE(planner.runs[0].at("nodes INTEGER"), "0") << planner.name;
    }
}

TEST(PlannerAllocation, SeveralPlannersOnOneSpaceInformation)
{
    // as a Benchmark runs them: one after the other on one SpaceInformation, each cleared between its runs
    // (the seed fixes every planner's draws here; with seed 2, since the query transits' second planner made the
    // random stream another, the finite planner's 16-sample graph of round 2 had no route: a legitimate ABORT of
    // that planner, not what this test checks)
    ompl_manip_test::seedOmpl(3);
    ManipulationSetup setup(load("regrasp"));
    const ob::SpaceInformationPtr &si = setup.spaceInformation();
    const double fine = setup.context()->resolution();
    auto coarse = std::make_shared<ManipulationPlanner>(si);
    coarse->setExploreResolution(0.03);
    auto finite = std::make_shared<FiniteManipulationPlanner>(si);
    finite->setK(16);
    // each planner's steps are its own: set after the others exist, they change neither the others' nor the
    // SpaceInformation's motion validator's
    coarse->setResolution(0.004);
    EXPECT_EQ(coarse->getResolution(), 0.004);
    EXPECT_EQ(setup.planner()->getResolution(), 0.001);
    EXPECT_EQ(setup.context()->resolution(), fine);
    const std::vector<std::shared_ptr<ManipulationPlannerBase>> planners{setup.planner(), coarse, finite};
    for (int round = 0; round < 2; ++round)
        for (const auto &planner : planners)
        {
            planner->clear();
            setup.simpleSetup().setPlanner(planner);
            ASSERT_EQ(setup.solve(ompl_manip_test::timeLimit(60.0)), ob::PlannerStatus::EXACT_SOLUTION)
                << planner->getName() << " " << round;
            expectValid(*setup.problem(), setup.manipulationPath());
            EXPECT_EQ(setup.manipulationPath().info.at("planner"), planner->getName());
            // the SpaceInformation's motion validator (users' PathGeometric::check()) is never changed by a planner
            EXPECT_EQ(setup.context()->resolution(), fine) << planner->getName();
            EXPECT_TRUE(setup.simpleSetup().getSolutionPath().check()) << planner->getName();
        }
}

TEST(PlannerStatusNames, CliLogAndBenchmarkAgree)
{
    for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
    {
        const auto status = static_cast<ob::PlannerStatus::StatusType>(i);
        EXPECT_EQ(statusString(status), benchmarkStatusName(status)) << i;
    }
    EXPECT_EQ(statusString(ob::PlannerStatus::ABORT), "Aborted");
}
