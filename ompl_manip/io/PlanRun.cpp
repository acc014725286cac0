// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/io/PlanRun.h"

#include <ompl/base/PlannerData.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "ompl_manip/io/GraphExport.h"
#include "ompl_manip/io/HtmlReplay.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/Seed.h"
#include "ompl_manip/util/TextFile.h"

namespace ompl_manip
{
    namespace
    {
        const char *const COMMAND_LINE = "command line";

        /** Lower-case extension of a graph file, checked: ".graphml", ".dot", ".gv" or ".png". */
        std::string graphFormat(const std::string &file)
        {
            std::string ext = std::filesystem::path(file).extension().string();
            for (char &c : ext)
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (ext != ".graphml" && ext != ".dot" && ext != ".gv" && ext != ".png")
                throw InputError(COMMAND_LINE, "--graph",
                                 "expected a file ending in .graphml, .dot, .gv or .png, got '" + file + "'");
            if (ext == ".png" && findDotProgram().empty())
                throw InputError(COMMAND_LINE, "--graph",
                                 "writing a PNG needs graphviz's 'dot' on the PATH (scripts/install_deps.sh)");
            return ext;
        }
    }  // namespace

    double checkTimeLimit(double seconds, const std::string &source, const std::string &key)
    {
        if (!(seconds > 0.0 && seconds <= MAX_TIME_LIMIT))
            throw InputError(source, key,
                             "expected a time limit in seconds in (0, " + formatNumber(MAX_TIME_LIMIT) + "], got " +
                                 formatNumber(seconds));
        return seconds;
    }

    double parseTimeLimit(const std::string &text, const std::string &source, const std::string &key)
    {
        const std::string shown = text.size() > 40 ? text.substr(0, 37) + "..." : text;
        const char *begin = text.c_str();
        char *end = nullptr;
        const double seconds =
            text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ? 0.0 : std::strtod(begin, &end);
        if (end == nullptr || end == begin || *end != '\0')
            throw InputError(
                source, key,
                "expected a time limit in seconds in (0, " + formatNumber(MAX_TIME_LIMIT) + "], got '" + shown + "'");
        return checkTimeLimit(seconds, source, key);
    }

    std::map<std::string, std::string> parseParameterOverrides(const std::vector<std::string> &nameValues)
    {
        std::map<std::string, std::string> overrides;
        for (const std::string &kv : nameValues)
        {
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0)
                throw InputError(COMMAND_LINE, "--param", "expected name=value, got '" + kv + "'");
            const std::string name = kv.substr(0, eq);
            if (!overrides.emplace(name, kv.substr(eq + 1)).second)
                throw InputError(COMMAND_LINE, "--param " + name,
                                 "given twice ('" + name + "=" + overrides[name] + "' and '" + kv + "')");
        }
        return overrides;
    }

    PlanRun::PlanRun(ManipulationProblem::Ptr problem, PlanRunOptions options)
        : problem_(std::move(problem)), options_(std::move(options))
    {
        if (!problem_)
            throw Exception("PlanRun: null problem");
        timeLimit_ = options_.time ? checkTimeLimit(*options_.time, COMMAND_LINE, "--time")
                                   : checkTimeLimit(problem_->timeLimit, problem_->sourceFile, "planner.time_limit");
        if (options_.seed)
        {
            if (*options_.seed < 1 || *options_.seed > MAX_SEED)
                throw InputError(COMMAND_LINE, "--seed",
                                 "expected an integer in [1, " + std::to_string(MAX_SEED) + "], got " +
                                     std::to_string(*options_.seed));
            problem_->seed = *options_.seed;
        }
        else if (problem_->seed > MAX_SEED)
            throw InputError(
                problem_->sourceFile, "planner.seed",
                "expected an integer in [0, " + std::to_string(MAX_SEED) + "], got " + std::to_string(problem_->seed));
        seed_ = problem_->seed;
        for (const std::string &g : options_.graphFiles)
        {
            graphFormat(g);
            checkWritable(g, COMMAND_LINE, "--graph");
        }
        if (!options_.pathFile.empty())
            checkWritable(options_.pathFile, COMMAND_LINE, "--out");
        if (!options_.htmlFile.empty())
            checkWritable(options_.htmlFile, COMMAND_LINE, "--html");

        setSeed(seed_);
        setup_ = std::make_unique<ManipulationSetup>(problem_);
        std::map<std::string, std::string> params = options_.params;
        if (!options_.planner.empty())
        {
            const auto &ps = setup_->planner()->params();
            if (!ps.hasParam("transit_planner") && !ps.hasParam("transfer_planner"))
                throw InputError(COMMAND_LINE, "--planner",
                                 "the planner has no parameter transit_planner / transfer_planner");
            for (const char *name : {"transit_planner", "transfer_planner"})
                if (ps.hasParam(name))
                    params.emplace(name, options_.planner);  // an explicit --param NAME=... wins
        }
        setup_->applyParameters(params, COMMAND_LINE);
    }

    ompl::base::PlannerStatus PlanRun::solve(const ompl::base::PlannerTerminationCondition &stop)
    {
        return setup_->solve(
            ompl::base::plannerOrTerminationCondition(ompl::base::timedPlannerTerminationCondition(timeLimit_), stop));
    }

    ManipulationPath PlanRun::path() const
    {
        ManipulationPath path = setup_->manipulationPath();
        const ManipulationStatistics st = setup_->planner()->statistics();
        // The planner's info "time" is a wall-clock figure: it goes with the others into timing.
        path.info.erase("time");
        path.timing = {
            {"total", st.timeTotal}, {"cgcp", st.timeCGCP}, {"transit", st.timeTransit}, {"transfer", st.timeTransfer}};
        return path;
    }

    std::vector<std::string> PlanRun::writeOutputs(const ompl::base::PlannerStatus &status) const
    {
        std::vector<std::string> written;
        const auto planner = setup_->planner();
        std::unique_ptr<ompl::base::PlannerData> data;
        if (!options_.graphFiles.empty() || !options_.htmlFile.empty())
        {
            data = std::make_unique<ompl::base::PlannerData>(setup_->spaceInformation());
            planner->getPlannerData(*data);
        }
        for (const std::string &g : options_.graphFiles)
        {
            const std::string format = graphFormat(g);
            if (format == ".graphml")
                writeGraphML(*data, g);
            else if (format == ".png")
                writeGraphPng(*data, g);
            else
                writeGraphviz(*data, g);
            written.push_back("graph written to " + g + " (" + std::to_string(data->numVertices()) + " vertices, " +
                              std::to_string(data->numEdges()) + " edges)");
        }
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return written;
        const ManipulationPath solution = path();
        if (solution.segments.empty())
            throw Exception("the planner reported an exact solution but returned an empty manipulation path");
        if (!options_.pathFile.empty())
        {
            PathJsonOptions jo;
            jo.timing = options_.pathTiming;
            writePathJson(*problem_, solution, options_.pathFile, jo);
            written.push_back("path written to " + options_.pathFile);
        }
        if (!options_.htmlFile.empty())
        {
            ReplayOptions ro;
            ro.title = options_.replayTitle;
            ro.graph = data.get();
            writeHtmlReplay(*problem_, solution, options_.htmlFile, ro);
            written.push_back("replay written to " + options_.htmlFile);
        }
        return written;
    }
}  // namespace ompl_manip
