// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the mesh loader (loadMesh: STL ASCII and binary, OBJ, COLLADA through assimp, then our
// checks). The first byte of an input picks the extension (0: .stl, 1: .obj, 2: .dae), the rest is the file.
// Seeds: tests/resources/meshes/* and tests/resources/bad/*.stl, prefixed by their extension byte.
#include "FuzzCommon.h"
#include "ompl_manip/model/MeshLoader.h"
#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    // Defined in ompl_manip/model/MeshLoader.cpp (not declared in MeshLoader.h yet): every input is written to
    // the same file, which the cache would otherwise answer from the first load.
    void clearMeshCache();
}  // namespace ompl_manip

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    static const char *const extensions[] = {".stl", ".obj", ".dae"};
    const std::string file =
        ompl_manip_fuzz::writeScratch(std::string("problems/fuzz") + extensions[data[0] % 3], data + 1, size - 1);
    ompl_manip::clearMeshCache();
    try
    {
        ompl_manip::loadMesh(file);
    }
    catch (const ompl_manip::Exception &)
    {
    }
    return 0;
}
