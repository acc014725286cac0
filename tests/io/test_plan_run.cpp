// SPDX-License-Identifier: BSD-3-Clause
// PlanRun (the run of `ompl_manip plan` and the demos): every option checked before planning, the planner
// parameters blamed on their source, the stop condition, the outputs and what the path file holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "ompl_manip/io/PlanRun.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/Seed.h"
#include "test_util.h"
#include "util/input_error.h"

using namespace ompl_manip;
using ompl_manip_test::inputErrorOf;
namespace fs = std::filesystem;

namespace
{
    ManipulationProblem::Ptr pickPlace()
    {
        return loadProblem(ompl_manip_test::resource("problems/pick_place.yaml"));
    }

    fs::path tempDir()
    {
        const fs::path d = fs::temp_directory_path() / ("ompl_manip_test_plan_run_" + std::to_string(getpid()));
        fs::create_directories(d);
        return d;
    }

    const std::string TIME_RANGE = "expected a time limit in seconds in (0, 1e+09], got ";
}  // namespace

TEST(PlanRun, TimeLimitsOutsideTheRangeAreRejected)
{
    EXPECT_EQ(parseTimeLimit("0.5", "command line", "--time"), 0.5);
    EXPECT_EQ(parseTimeLimit("1e9", "command line", "--time"), MAX_TIME_LIMIT);
    EXPECT_EQ(checkTimeLimit(2.0, "f.yaml", "planner.time_limit"), 2.0);
    for (const std::string t : {"nan", "0", "-1", "1e10", "inf", "1e308"})
        EXPECT_EQ(inputErrorOf([&] { parseTimeLimit(t, "command line", "--time"); }),
                  (std::vector<std::string>{"command line", "--time",
                                            TIME_RANGE + formatNumber(std::strtod(t.c_str(), nullptr))}))
            << t;
    for (const std::string t : {"", "5s", " 5", "ten", "5 "})
        EXPECT_EQ(inputErrorOf([&] { parseTimeLimit(t, "command line", "--time"); })[2], TIME_RANGE + "'" + t + "'");

    // The problem's planner.time_limit is checked the same way, and blamed on the problem file.
    auto problem = pickPlace();
    problem->timeLimit = 1e308;
    EXPECT_EQ(inputErrorOf([&] { PlanRun(problem, PlanRunOptions()); }),
              (std::vector<std::string>{problem->sourceFile, "planner.time_limit", TIME_RANGE + "1e+308"}));
    PlanRunOptions o;
    o.time = 1.0;  // --time wins over the problem's
    EXPECT_EQ(PlanRun(problem, o).timeLimit(), 1.0);
}

TEST(PlanRun, ParameterOverridesAndTheirSource)
{
    EXPECT_EQ(parseParameterOverrides({"max_nodes=5", "transit_planner=PRM", "empty="}),
              (std::map<std::string, std::string>{{"max_nodes", "5"}, {"transit_planner", "PRM"}, {"empty", ""}}));
    EXPECT_EQ(inputErrorOf([] { parseParameterOverrides({"oops"}); }),
              (std::vector<std::string>{"command line", "--param", "expected name=value, got 'oops'"}));
    EXPECT_EQ(inputErrorOf([] { parseParameterOverrides({"=1"}); })[2], "expected name=value, got '=1'");
    EXPECT_EQ(inputErrorOf(
                  [] {
                      parseParameterOverrides({"a=1", "a=2"});
                  }),
              (std::vector<std::string>{"command line", "--param a", "given twice ('a=1' and 'a=2')"}));

    // An unknown override is the command line's; an unknown planner.params entry the problem file's.
    PlanRunOptions o;
    o.params = {{"foo", "1"}};
    const auto e = inputErrorOf([&] { PlanRun(pickPlace(), o); });
    EXPECT_EQ(e[0], "command line");
    EXPECT_EQ(e[1], "--param foo");
    EXPECT_EQ(e[2].rfind("unknown planner parameter 'foo' (known: ", 0), 0u) << e[2];
    auto problem = pickPlace();
    problem->plannerParams["bar"] = "1";
    const auto f = inputErrorOf([&] { PlanRun(problem, PlanRunOptions()); });
    EXPECT_EQ(f[0], problem->sourceFile);
    EXPECT_EQ(f[1], "planner.params.bar");
    // A bad value of a known override too.
    o.params = {{"transit_planner", "NoSuchPlanner"}};
    EXPECT_EQ(inputErrorOf([&] { PlanRun(pickPlace(), o); })[1], "--param transit_planner");
    // --planner sets both sub-planners unless a --param names one.
    o.params = {{"transfer_planner", "PRM"}};
    o.planner = "LazyPRM";
    PlanRun run(pickPlace(), o);
    EXPECT_EQ(run.setup().planner()->params().getParam("transit_planner")->getValue(), "LazyPRM");
    EXPECT_EQ(run.setup().planner()->params().getParam("transfer_planner")->getValue(), "PRM");
}

TEST(PlanRun, SeedAndOutputsAreCheckedBeforePlanning)
{
    PlanRunOptions o;
    o.seed = 3;
    auto problem = pickPlace();
    EXPECT_EQ(PlanRun(problem, o).seed(), 3ul);
    EXPECT_EQ(problem->seed, 3ul);
    o.seed = MAX_SEED + 1;
    EXPECT_EQ(
        inputErrorOf([&] { PlanRun(pickPlace(), o); }),
        (std::vector<std::string>{"command line", "--seed", "expected an integer in [1, 4294967295], got 4294967296"}));
    o.seed.reset();
    problem = pickPlace();
    problem->seed = MAX_SEED + 1;
    EXPECT_EQ(inputErrorOf([&] { PlanRun(problem, o); })[1], "planner.seed");

    const fs::path d = tempDir();
    const std::string missing = (d / "no_dir" / "x.json").string();
    for (const char *which : {"--out", "--html", "--graph"})
    {
        PlanRunOptions w;
        if (std::string(which) == "--out")
            w.pathFile = missing;
        else if (std::string(which) == "--html")
            w.htmlFile = missing;
        else
            w.graphFiles = {(d / "no_dir" / "g.dot").string()};
        const auto e = inputErrorOf([&] { PlanRun(pickPlace(), w); });
        EXPECT_EQ(e[0], "command line");
        EXPECT_EQ(e[1], which);
        EXPECT_NE(e[2].find("directory '" + (d / "no_dir").string() + "' does not exist"), std::string::npos) << e[2];
    }
    PlanRunOptions g;
    g.graphFiles = {(d / "graph.txt").string()};
    EXPECT_EQ(inputErrorOf([&] { PlanRun(pickPlace(), g); })[2],
              "expected a file ending in .graphml, .dot, .gv or .png, got '" + g.graphFiles[0] + "'");
    fs::remove_all(d);
}

TEST(PlanRun, StopConditionEndsTheRunAndOnlyTheGraphIsWritten)
{
    const fs::path d = tempDir();
    PlanRunOptions o;
    o.time = 600.0;
    o.pathFile = (d / "p.path.json").string();
    o.graphFiles = {(d / "g.graphml").string()};
    PlanRun run(loadProblem(ompl_manip_test::resource("problems/infeasible.yaml")), o);
    const ompl::base::PlannerStatus status = run.solve(ompl::base::PlannerTerminationCondition([] { return true; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(
        run.writeOutputs(status),
        (std::vector<std::string>{"graph written to " + o.graphFiles[0] + " (" +
                                  std::to_string(run.setup().planner()->statistics().nodes) + " vertices, 0 edges)"}));
    EXPECT_TRUE(fs::is_regular_file(o.graphFiles[0]));
    EXPECT_FALSE(fs::exists(o.pathFile));
    fs::remove_all(d);
}

TEST(PlanRun, SolvedRunWritesAPathWithoutWallClockFigures)
{
    const fs::path d = tempDir();
    PlanRunOptions o;
    o.seed = 2;
    o.time = 30.0;
    o.pathFile = (d / "p.path.json").string();
    o.htmlFile = (d / "p.html").string();
    PlanRun run(pickPlace(), o);
    const ompl::base::PlannerStatus status = run.solve();
    ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(run.writeOutputs(status),
              (std::vector<std::string>{"path written to " + o.pathFile, "replay written to " + o.htmlFile}));
    const ManipulationPath written = readPathJson(run.problem(), o.pathFile);
    EXPECT_TRUE(validatePath(run.problem(), written).valid);
    EXPECT_EQ(written.info.count("time"), 0u);
    EXPECT_TRUE(written.timing.empty());
    EXPECT_EQ(written.info.at("planner"), "ManipulationPlanner");
    const ManipulationPath path = run.path();
    EXPECT_EQ(path.segments.size(), written.segments.size());
    EXPECT_GT(path.timing.at("total"), 0.0);
    EXPECT_GE(path.timing.at("total"), path.timing.at("cgcp"));
    EXPECT_TRUE(fs::file_size(o.htmlFile) > 0);
    fs::remove_all(d);
}
