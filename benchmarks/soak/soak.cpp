// SPDX-License-Identifier: BSD-3-Clause
// Soak benchmark (benchmarks/soak/README.md): N planning runs in one process over the problems of problems/,
// problems/suite/NAME/ (when present) and tests/resources/problems, one after the other with seeds 1..N, each through
// PlanRun (the run of `ompl_manip plan`). Every solution is re-checked by the independent validator
// (validatePath), before and after a JSON round trip; the resident memory is sampled after every run. The report
// gives, per problem and in total, the statuses, the invalid paths, the exceptions, and the memory growth (RSS
// after 100 runs against the end).
#include <ompl/util/Console.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_manip/io/PlanRun.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/util/Format.h"

using namespace ompl_manip;
namespace fs = std::filesystem;

namespace
{
    /** Resident set size of this process (MiB), from /proc/self/statm. */
    double residentMiB()
    {
        std::ifstream statm("/proc/self/statm");
        long pages = 0, resident = 0;
        statm >> pages >> resident;
        return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    /** The problem files of the soak, sorted: every YAML file below problems/ (its folders, problems/suite/NAME/
        included) and those of tests/resources/problems. */
    std::vector<std::string> problemFiles(const fs::path &source)
    {
        std::vector<std::string> files;
        std::error_code ec;
        if (fs::is_directory(source / "problems", ec))
            for (const auto &e : fs::recursive_directory_iterator(source / "problems"))
                if (e.is_regular_file() && e.path().extension() == ".yaml")
                    files.push_back(e.path().string());
        if (fs::is_directory(source / "tests/resources/problems", ec))
            for (const auto &e : fs::directory_iterator(source / "tests/resources/problems"))
                if (e.is_regular_file() && e.path().extension() == ".yaml")
                    files.push_back(e.path().string());
        std::sort(files.begin(), files.end());
        return files;
    }

    struct Tally
    {
        unsigned int runs{0}, solved{0}, invalid{0}, errors{0};
        std::map<std::string, unsigned int> statuses;
        double seconds{0.0};
    };

    void printRow(std::ostream &out, const std::string &name, const Tally &t)
    {
        std::string statuses;
        for (const auto &kv : t.statuses)
            statuses += (statuses.empty() ? "" : ", ") + kv.first + " " + std::to_string(kv.second);
        out << "| " << name << " | " << t.runs << " | " << t.solved << " | " << t.invalid << " | " << t.errors << " | "
            << formatNumber(t.runs > 0 ? t.seconds / t.runs : 0.0, 3) << " | " << statuses << " |\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    unsigned int runs = 1000;
    double time = 10.0;
    std::string source = OMPL_MANIP_SOURCE_DIR, report, only;
    std::vector<std::string> params;
    CLI::App app{
        "Soak benchmark: N in-process planning runs, every path re-checked by the independent validator, "
        "resident memory sampled (benchmarks/soak/README.md)"};
    app.add_option("--runs,-n", runs, "number of runs (default 1000)")->check(CLI::PositiveNumber);
    app.add_option("--time,-t", time, "time limit of each run in seconds (default 10)")->check(CLI::PositiveNumber);
    app.add_option("--source", source, "source tree holding problems/ and tests/resources/problems");
    app.add_option("--only", only, "only the problem files whose path contains this text");
    app.add_option("--param,-p", params, "planner parameter NAME=VALUE for every run (repeatable)");
    app.add_option("--report", report, "also write the report (markdown) to this file");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    std::vector<std::string> files = problemFiles(source);
    files.erase(std::remove_if(files.begin(), files.end(),
                               [&](const std::string &f) { return f.find(only) == std::string::npos; }),
                files.end());
    if (files.empty())
    {
        std::cerr << "no problem file under " << source << "\n";
        return 2;
    }
    std::vector<ManipulationProblem::Ptr> problems;
    for (const std::string &f : files)
        problems.push_back(loadProblem(f));
    const std::map<std::string, std::string> overrides = parseParameterOverrides(params);

    std::map<std::string, Tally> tallies;
    Tally total;
    std::vector<std::string> failures;
    double rssAt100 = 0.0, rssMax = 0.0;
    const double rssStart = residentMiB();
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned int r = 0; r < runs; ++r)
    {
        const std::size_t k = r % problems.size();
        ManipulationProblem &problem = *problems[k];
        Tally &t = tallies[problem.name];
        ++t.runs;
        ++total.runs;
        const auto r0 = std::chrono::steady_clock::now();
        try
        {
            PlanRunOptions o;
            o.time = time;
            o.seed = r + 1;
            o.params = overrides;
            PlanRun run(problems[k], o);
            const ompl::base::PlannerStatus status = run.solve();
            const std::string s = statusString(status);
            ++t.statuses[s];
            ++total.statuses[s];
            if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            {
                ++t.solved;
                ++total.solved;
                const ManipulationPath path = run.path();
                const PathValidationReport direct = validatePath(problem, path);
                const ManipulationPath read = readPathJsonText(problem, pathToJson(problem, path), "soak.path.json");
                const PathValidationReport fromFile = validatePath(problem, read);
                if (!direct.valid || !fromFile.valid)
                {
                    ++t.invalid;
                    ++total.invalid;
                    const auto &errs = direct.valid ? fromFile.errors : direct.errors;
                    failures.push_back(problem.name + " seed " + std::to_string(r + 1) +
                                       ": invalid path: " + (errs.empty() ? std::string("?") : errs.front()));
                }
            }
        }
        catch (const std::exception &e)
        {
            ++t.errors;
            ++total.errors;
            failures.push_back(problem.name + " seed " + std::to_string(r + 1) + ": exception: " + e.what());
        }
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
        t.seconds += dt;
        total.seconds += dt;
        const double rss = residentMiB();
        rssMax = std::max(rssMax, rss);
        if (r + 1 == 100)
            rssAt100 = rss;
        if ((r + 1) % 50 == 0 || r + 1 == runs)
            std::fprintf(stderr, "[soak] %u/%u runs, %u solved, %u invalid, %u exceptions, RSS %.1f MiB, %.0f s\n",
                         r + 1, runs, total.solved, total.invalid, total.errors, rss,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double rssEnd = residentMiB();

    std::ostringstream out;
    out << "Soak: " << runs << " runs over " << problems.size() << " problems (seeds 1.." << runs << ", at most "
        << formatNumber(time) << " s each";
    for (const auto &kv : overrides)
        out << ", " << kv.first << "=" << kv.second;
    out << "), " << formatNumber(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 4)
        << " s in all\n\n";
    out << "| problem | runs | solved | invalid paths | exceptions | mean time (s) | statuses |\n";
    out << "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto &kv : tallies)
        printRow(out, kv.first, kv.second);
    printRow(out, "**all**", total);
    out << "\nResident memory (MiB): " << formatNumber(rssStart, 4) << " before the first run, "
        << (runs >= 100 ? formatNumber(rssAt100, 4) : std::string("-")) << " after 100 runs, "
        << formatNumber(rssEnd, 4) << " at the end (max " << formatNumber(rssMax, 4) << ")";
    if (runs >= 100 && rssAt100 > 0.0)
        out << ": growth from run 100 to the end " << formatNumber(100.0 * (rssEnd - rssAt100) / rssAt100, 3) << " %";
    out << "\n";
    for (const std::string &f : failures)
        out << "- " << f << "\n";
    std::cout << out.str();
    if (!report.empty())
        std::ofstream(report) << out.str();
    return total.invalid == 0 && total.errors == 0 ? 0 : 1;
}
