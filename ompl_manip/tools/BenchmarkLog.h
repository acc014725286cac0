// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <ostream>
#include <string>

namespace ompl_manip
{
    /** \brief Name of \e status in a benchmark log's "status ENUM" list: PlannerStatus::asString(), except ABORT,
        which OMPL 1.5.2 prints as "Unknown status" and this names "Aborted" (ManipulationPlanner returns it when
        its graph cannot grow any more). */
    std::string benchmarkStatusName(ompl::base::PlannerStatus::StatusType status);

    /** \brief Writes the results of \e benchmark to \e out in OMPL's log format (Benchmark::saveResultsToStream),
        with two lines corrected for Planner Arena and `ompl_benchmark_statistics`: the first line reads
        "OMPL version MAJOR.MINOR.PATCH" (omplVersion(); Debian's OMPL 1.5.2 leaves the version empty) and the
        "status" enum line names every status (benchmarkStatusName()). Throws Exception if \e benchmark holds no
        results (benchmark() not run, or no planner added) or \e out cannot be written. */
    void writeBenchmarkLog(const ompl::tools::Benchmark &benchmark, std::ostream &out);

    /** \brief writeBenchmarkLog() into the file \e file (created or replaced); throws Exception naming \e file if
        it cannot be written or \e benchmark holds no results. The drop-in replacement of
        Benchmark::saveResultsToFile(). */
    void saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &file);
}  // namespace ompl_manip
