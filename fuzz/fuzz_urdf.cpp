// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the URDF and SRDF reader (RobotModel::loadUrdfString). An input is a URDF, optionally
// followed by a line "--- srdf ---" and an SRDF. Relative mesh URIs resolve from tests/resources/urdf.
// Seeds: tests/resources/urdf/*.urdf (and the .srdf files appended to their URDF).
#include <ompl/util/Console.h>

#include "FuzzCommon.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string input(reinterpret_cast<const char *>(data), size);
    const std::string separator = "\n--- srdf ---\n";
    const std::size_t at = input.find(separator);
    std::string srdf;
    if (at != std::string::npos)
    {
        const std::string text = input.substr(at + separator.size());
        srdf = ompl_manip_fuzz::writeScratch("problems/fuzz.srdf", reinterpret_cast<const std::uint8_t *>(text.data()),
                                             text.size());
    }
    try
    {
        ompl_manip::RobotModel::loadUrdfString(input.substr(0, at), "fuzz.urdf",
                                               (ompl_manip_fuzz::scratch() / "urdf").string(),
                                               ompl_manip::ResourceResolver(), srdf);
    }
    catch (const ompl_manip::Exception &)
    {
    }
    return 0;
}
