// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>

namespace ompl_manip
{
    /** \brief Version of the ompl_manip library, "MAJOR.MINOR.PATCH" (the CMake project version). */
    std::string version();

    /** \brief Version of the OMPL this library was built against, "MAJOR.MINOR.PATCH". Debian's OMPL 1.5.2
        defines OMPL_VERSION as "" in ompl/config.h, so this is made from OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION
        and OMPL_PATCH_VERSION. */
    std::string omplVersion();

    /** \brief What `ompl_manip --version` prints: "ompl_manip VERSION" and "OMPL VERSION" lines, then
        "git commit COMMIT" when \e gitCommit is not empty (the commit the program was built from, known only to
        programs built in the source tree); no newline at the end. */
    std::string versionText(const std::string &gitCommit = "");
}  // namespace ompl_manip
