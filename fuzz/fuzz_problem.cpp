// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the problem reader (loadProblem of a YAML file; robot, object and scene models included).
// Seeds: tests/resources/problems/*.yaml and tests/resources/bad/*.yaml.
#include <ompl/util/Console.h>

#include "FuzzCommon.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/Exception.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string file = ompl_manip_fuzz::writeScratch("problems/fuzz.yaml", data, size);
    try
    {
        ompl_manip::loadProblem(file);
    }
    catch (const ompl_manip::Exception &)
    {
        // bad input, reported: what the reader must do
    }
    return 0;
}
