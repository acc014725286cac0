// SPDX-License-Identifier: BSD-3-Clause
// Shared by the libFuzzer targets (fuzz/README.md): a scratch directory laid out like tests/resources, and the
// rule every target checks: a reader either returns or throws ompl_manip::Exception (InputError), nothing else.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ompl_manip_fuzz
{
    /** \brief A directory per process holding problems/ (the fuzzed files) next to links to the test resources
        (urdf/, meshes/, bad/), so that the relative paths of the seed corpus ("../urdf/...") resolve. */
    inline const std::filesystem::path &scratch()
    {
        static const std::filesystem::path dir = []
        {
            namespace fs = std::filesystem;
            const fs::path d = fs::temp_directory_path() / ("ompl_manip_fuzz_" + std::to_string(getpid()));
            fs::create_directories(d / "problems");
            for (const char *sub : {"urdf", "meshes", "bad", "paths"})
            {
                std::error_code ec;
                fs::create_directory_symlink(fs::path(OMPL_MANIP_TEST_RESOURCES) / sub, d / sub, ec);
            }
            std::atexit([] { std::filesystem::remove_all(scratch()); });
            return d;
        }();
        return dir;
    }

    /** \brief Writes \e size bytes of \e data to scratch()/\e rel and returns the full path. */
    inline std::string writeScratch(const std::string &rel, const std::uint8_t *data, std::size_t size)
    {
        const std::string f = (scratch() / rel).string();
        std::ofstream out(f, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
        return f;
    }
}  // namespace ompl_manip_fuzz
