// SPDX-License-Identifier: BSD-3-Clause
// Cost of loading robot models: URDF parsing + tree building (meshes come from the cache after the first load).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "ompl_manip/model/MeshLoader.h"
#include "ompl_manip/model/RobotModel.h"

namespace
{
    const std::string ur5Dir = std::string(OMPL_MANIP_SHARED_DATA) + "/robots/ur5";

    void BM_LoadUr5WithSrdf(benchmark::State &state)
    {
        const std::string dir = ur5Dir + "/robots/ur_description";
        if (!std::filesystem::exists(dir))
        {
            state.SkipWithError("shared robot data not found");
            return;
        }
        ompl_manip::ResourceResolver resolver;
        resolver.addPackage("example-robot-data", ur5Dir);
        for (auto _ : state)
            benchmark::DoNotOptimize(ompl_manip::RobotModel::loadUrdfFile(dir + "/urdf/ur5_gripper.urdf", resolver,
                                                                          dir + "/srdf/ur5_gripper.srdf"));
    }
    BENCHMARK(BM_LoadUr5WithSrdf)->Unit(benchmark::kMillisecond);

    void BM_LoadPr2Like(benchmark::State &state)
    {
        const std::string path = std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/resources/urdf/pr2_like.urdf";
        for (auto _ : state)
            benchmark::DoNotOptimize(ompl_manip::RobotModel::loadUrdfFile(path));
    }
    BENCHMARK(BM_LoadPr2Like)->Unit(benchmark::kMicrosecond);

    void BM_LoadMeshCached(benchmark::State &state)
    {
        const std::string path = std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/resources/meshes/pyramid.obj";
        ompl_manip::loadMesh(path);
        for (auto _ : state)
            benchmark::DoNotOptimize(ompl_manip::loadMesh(path));
    }
    BENCHMARK(BM_LoadMeshCached)->Unit(benchmark::kMicrosecond);

    /** \brief Uncached assimp load: a new scale each iteration is a new cache entry. */
    void BM_LoadUr5ForearmStlUncached(benchmark::State &state)
    {
        const std::string path = ur5Dir + "/robots/ur_description/meshes/ur5/collision/forearm.stl";
        if (!std::filesystem::exists(path))
        {
            state.SkipWithError("shared robot data not found");
            return;
        }
        double s = 1.0;
        for (auto _ : state)
        {
            s += 1e-6;
            benchmark::DoNotOptimize(ompl_manip::loadMesh(path, Eigen::Vector3d::Constant(s)));
        }
    }
    BENCHMARK(BM_LoadUr5ForearmStlUncached)->Unit(benchmark::kMillisecond)->Iterations(50);
}  // namespace

BENCHMARK_MAIN();
