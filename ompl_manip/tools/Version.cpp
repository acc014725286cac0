// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/tools/Version.h"

#include <ompl/config.h>

namespace ompl_manip
{
    std::string version()
    {
        return OMPL_MANIP_VERSION;
    }

    std::string omplVersion()
    {
        const std::string configured = OMPL_VERSION;
        if (!configured.empty())
            return configured;
        return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
               std::to_string(OMPL_PATCH_VERSION);
    }

    std::string versionText(const std::string &gitCommit)
    {
        std::string text = "ompl_manip " + version() + "\nOMPL " + omplVersion();
        if (!gitCommit.empty())
            text += "\ngit commit " + gitCommit;
        return text;
    }
}  // namespace ompl_manip
