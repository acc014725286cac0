// SPDX-License-Identifier: BSD-3-Clause
// The Benchmark log helper (ompl_manip/tools/BenchmarkLog.h) and the version strings (ompl_manip/tools/Version.h),
// on a Benchmark of two small planners in an empty plane: one solves, one returns ABORT.
#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_manip/tools/BenchmarkLog.h"
#include "ompl_manip/tools/Version.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** A planner that gives up at once, as ManipulationPlanner does when its graph cannot grow. */
    class AbortingPlanner : public ob::Planner
    {
    public:
        explicit AbortingPlanner(const ob::SpaceInformationPtr &si) : ob::Planner(si, "Aborting")
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition & /*ptc*/) override
        {
            return ob::PlannerStatus::ABORT;
        }
    };

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    class BenchmarkLogTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(0.0, 1.0);
            ss = std::make_unique<og::SimpleSetup>(space);
            ss->setStateValidityChecker([](const ob::State *) { return true; });
            ob::ScopedState<> start(space), goal(space);
            start[0] = start[1] = 0.1;
            goal[0] = goal[1] = 0.9;
            ss->setStartAndGoalStates(start, goal);
            benchmark = std::make_unique<ompl::tools::Benchmark>(*ss, "plane");
            benchmark->addPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
            benchmark->addPlanner(std::make_shared<AbortingPlanner>(ss->getSpaceInformation()));
        }
        void run()
        {
            ompl::tools::Benchmark::Request req(1.0, 512.0, 2);
            req.displayProgress = false;
            benchmark->benchmark(req);
        }
        std::unique_ptr<og::SimpleSetup> ss;
        std::unique_ptr<ompl::tools::Benchmark> benchmark;
    };
}  // namespace

TEST(Version, NamesTheProjectAndOmplVersions)
{
    EXPECT_EQ(ompl_manip::omplVersion(), std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                                             "." + std::to_string(OMPL_PATCH_VERSION));
    EXPECT_EQ(ompl_manip::versionText(), "ompl_manip " + ompl_manip::version() + "\nOMPL " + ompl_manip::omplVersion());
    EXPECT_EQ(ompl_manip::versionText("0123456789ab"), "ompl_manip " + ompl_manip::version() + "\nOMPL " +
                                                           ompl_manip::omplVersion() + "\ngit commit 0123456789ab");
    // "MAJOR.MINOR.PATCH"
    const std::string v = ompl_manip::version();
    EXPECT_EQ(std::count(v.begin(), v.end(), '.'), 2) << v;
}

TEST(BenchmarkStatusName, NamesAbortAndKeepsOmplsOtherNames)
{
    EXPECT_EQ(ompl_manip::benchmarkStatusName(ob::PlannerStatus::ABORT), "Aborted");
    for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
    {
        const auto s = static_cast<ob::PlannerStatus::StatusType>(i);
        if (s != ob::PlannerStatus::ABORT)
        {
            EXPECT_EQ(ompl_manip::benchmarkStatusName(s), ob::PlannerStatus(s).asString()) << i;
        }
        if (s != ob::PlannerStatus::UNKNOWN)
        {
            EXPECT_NE(ompl_manip::benchmarkStatusName(s), "Unknown status") << i;
        }
    }
}

TEST_F(BenchmarkLogTest, FixesTheVersionAndStatusLinesAndKeepsTheRest)
{
    run();
    std::ostringstream omplLog, ours;
    ASSERT_TRUE(benchmark->saveResultsToStream(omplLog));
    ompl_manip::writeBenchmarkLog(*benchmark, ours);
    const std::vector<std::string> a = lines(omplLog.str()), b = lines(ours.str());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(b.size(), 20u);
    EXPECT_EQ(b[0], "OMPL version " + ompl_manip::omplVersion());
    std::string expectedStatus = "status";
    for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
        expectedStatus += "|" + ompl_manip::benchmarkStatusName(static_cast<ob::PlannerStatus::StatusType>(i));
    std::size_t statusLine = 0, changed = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        if (b[i].rfind("status|", 0) == 0)
        {
            statusLine = i;
            EXPECT_EQ(b[i - 1], "1 enum type");
            EXPECT_EQ(b[i], expectedStatus);
            // OMPL 1.5.2 names ABORT, the last status, "Unknown status"
            EXPECT_EQ(a[i].substr(a[i].rfind('|')), "|Unknown status") << a[i];
        }
        if (a[i] != b[i])
            ++changed;
    }
    ASSERT_GT(statusLine, 0u);
    EXPECT_EQ(changed, a[0] == b[0] ? 1u : 2u);  // only the version and status lines differ
    // the aborting planner's runs record ABORT's value, which the enum line now names "Aborted"
    const auto planner = std::find(b.begin(), b.end(), "geometric_Aborting");
    ASSERT_NE(planner, b.end());
    auto it = planner + 1;
    it += 1 + std::stoi(*it);  // "N common properties" and their lines
    const int numProperties = std::stoi(*it);
    const auto names = it + 1;
    const auto statusName = std::find(names, names + numProperties, "status ENUM");
    ASSERT_NE(statusName, names + numProperties);
    it = names + numProperties;
    ASSERT_EQ(*it, "2 runs");
    std::vector<std::string> values;
    std::istringstream run(*(it + 1));
    for (std::string v; std::getline(run, v, ';');)
        values.push_back(v.empty() || v[0] != ' ' ? v : v.substr(1));
    const std::string status = values.at(static_cast<std::size_t>(statusName - names));
    EXPECT_EQ(status, std::to_string(ob::PlannerStatus::ABORT));
    std::vector<std::string> enumNames;
    std::istringstream enumLine(b[statusLine]);
    for (std::string v; std::getline(enumLine, v, '|');)
        enumNames.push_back(v);
    EXPECT_EQ(enumNames.at(1 + std::stoul(status)), "Aborted");
}

TEST_F(BenchmarkLogTest, SavesTheFileAndNamesAFileThatCannotBeWritten)
{
    run();
    const std::string file = (std::filesystem::temp_directory_path() / "ompl_manip_test_benchmark.log").string();
    ompl_manip::saveBenchmarkLog(*benchmark, file);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::ostringstream expected;
    ompl_manip::writeBenchmarkLog(*benchmark, expected);
    EXPECT_EQ(text.str(), expected.str());
    std::filesystem::remove(file);

    const std::string bad = "/nonexistent-directory/run.log";
    try
    {
        ompl_manip::saveBenchmarkLog(*benchmark, bad);
        FAIL() << "no exception";
    }
    catch (const ompl_manip::Exception &e)
    {
        EXPECT_EQ(std::string(e.what()), bad + ": cannot open the benchmark log for writing");
    }
}

TEST_F(BenchmarkLogTest, ABenchmarkWithoutResultsIsAnError)
{
    std::ostringstream out;
    try
    {
        ompl_manip::writeBenchmarkLog(*benchmark, out);
        FAIL() << "no exception";
    }
    catch (const ompl_manip::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("benchmark log of experiment 'plane': no results to write"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(out.str().empty());
}
