// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstddef>

namespace ompl_manip
{
    namespace viewer_assets
    {
        /** \brief The minified viewer bundle (viewer/src/ with three.js and OrbitControls), generated at build
            time by cmake/ompl_manipViewer.cmake; NUL-terminated. */
        extern const char *const bundleJs;
        extern const std::size_t bundleJsSize;
        /** \brief The page template (viewer/src/replay.html) with the placeholders the writer fills. */
        extern const char *const templateHtml;
        extern const std::size_t templateHtmlSize;
    }  // namespace viewer_assets
}  // namespace ompl_manip
