// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the path JSON reader (readPathJsonText) against tests/resources/problems/validator_gantry.yaml;
// a path it accepts is then written back (pathToJson, which must read again to the same path) and checked by
// the independent validator (validatePath), which must report, not crash or hang, whatever the numbers.
// Seeds: tests/resources/paths/*.json and tests/resources/bad/*.json.
#include <ompl/util/Console.h>

#include <cstdlib>

#include "FuzzCommon.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/util/Exception.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    static const ompl_manip::ManipulationProblem::Ptr problem =
        ompl_manip::loadProblem(std::string(OMPL_MANIP_TEST_RESOURCES) + "/problems/validator_gantry.yaml");
    ompl_manip::ManipulationPath path;
    try
    {
        path = ompl_manip::readPathJsonText(*problem, std::string(reinterpret_cast<const char *>(data), size),
                                            "fuzz.path.json");
    }
    catch (const ompl_manip::Exception &)
    {
        return 0;
    }
    const std::string text = ompl_manip::pathToJson(*problem, path);
    if (ompl_manip::pathToJson(*problem, ompl_manip::readPathJsonText(*problem, text, "written.path.json")) != text)
        std::abort();  // written and read back, a path must give the same text
    ompl_manip::validatePath(*problem, path);
    return 0;
}
