// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/tools/BenchmarkLog.h"

#include <ompl/util/Console.h>

#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

#include "ompl_manip/tools/Version.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    namespace
    {
        bool startsWith(const std::string &s, const std::string &prefix)
        {
            return s.compare(0, prefix.size(), prefix) == 0;
        }

        /** "N enum type" or "N enum types" (N digits). */
        bool isEnumCountLine(const std::string &line)
        {
            std::size_t i = 0;
            while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i])) != 0)
                ++i;
            return i > 0 && (line.compare(i, std::string::npos, " enum type") == 0 ||
                             line.compare(i, std::string::npos, " enum types") == 0);
        }

        std::string statusEnumLine()
        {
            std::string line = "status";
            for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
                line += "|" + benchmarkStatusName(static_cast<ob::PlannerStatus::StatusType>(i));
            return line;
        }
    }  // namespace

    std::string benchmarkStatusName(ob::PlannerStatus::StatusType status)
    {
        if (status == ob::PlannerStatus::ABORT)
            return "Aborted";
        return ob::PlannerStatus(status).asString();
    }

    void writeBenchmarkLog(const ompl::tools::Benchmark &benchmark, std::ostream &out)
    {
        std::ostringstream original;
        {
            // saveResultsToStream() warns and returns false without results; the exception below says it instead
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const bool saved = benchmark.saveResultsToStream(original);
            ompl::msg::setLogLevel(level);
            if (!saved)
                throw Exception("benchmark log of experiment '" + benchmark.getRecordedExperimentData().name +
                                "': no results to write (run Benchmark::benchmark() with at least one planner)");
        }
        std::istringstream in(original.str());
        std::string line;
        bool versionFixed = false, statusFixed = false, inBlock = false, enumNext = false;
        std::size_t lineNumber = 0;
        while (std::getline(in, line))
        {
            ++lineNumber;
            if (lineNumber == 1)
            {
                if (!startsWith(line, "OMPL version"))
                    throw Exception("benchmark log: OMPL wrote '" + line +
                                    "' as the first line, expected 'OMPL version ...'");
                line = "OMPL version " + omplVersion();
                versionFixed = true;
            }
            else if (inBlock)
                inBlock = line.size() < 4 || line.compare(line.size() - 4, 4, "|>>>") != 0;
            else if (line == "<<<|")
                inBlock = true;
            else if (enumNext)
            {
                enumNext = false;
                if (startsWith(line, "status|"))
                {
                    line = statusEnumLine();
                    statusFixed = true;
                }
            }
            else if (!statusFixed && isEnumCountLine(line))
                enumNext = true;
            out << line << '\n';
        }
        if (!versionFixed || !statusFixed)
            throw Exception("benchmark log: OMPL's log has no " +
                            std::string(versionFixed ? "'status|...' enum line" : "'OMPL version' line") +
                            " (not the OMPL 1.5 log format)");
        out.flush();
        if (!out)
            throw Exception("benchmark log: the output stream cannot be written");
    }

    void saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &file)
    {
        std::ostringstream text;
        writeBenchmarkLog(benchmark, text);
        std::ofstream out(file);
        if (!out)
            throw Exception(file + ": cannot open the benchmark log for writing");
        out << text.str();
        out.close();
        if (!out)
            throw Exception(file + ": writing the benchmark log failed");
    }
}  // namespace ompl_manip
