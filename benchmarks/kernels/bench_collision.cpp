// SPDX-License-Identifier: BSD-3-Clause
// Full-state collision checks (FK + all pairs, early exit on the first collision), at random collision-free and
// colliding configurations:
//  - the 6-DOF primitive arm of tests/resources/urdf/arm_6dof_primitives.urdf among 12 boxes;
//  - the UR5 with its collision meshes (as convex hulls, and as triangle BVHs) in the HPP UR benchmark scene;
//  - the robots of the project's problems (problems/<name>/<name>.yaml) in their scenes with the object at rest at
//    the start placement, as a transit checks them.
// Run: bench_collision [--benchmark_filter=UR5] ; the CPU model is printed first.
#include <benchmark/benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/model/BodyLoader.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/ManipulationContext.h"

using namespace ompl_manip;

namespace
{
    std::string sharedData()
    {
        const char *env = std::getenv("OMPL_MANIP_SHARED_DATA");
        return env != nullptr && *env != '\0' ? std::string(env) : std::string(OMPL_MANIP_SHARED_DATA);
    }

    /** \brief A world and pre-sampled free and colliding configurations (fixed seed). */
    struct Case
    {
        std::shared_ptr<const CollisionWorld> world;
        std::vector<Eigen::VectorXd> free, colliding;
        std::string error;
        ObjectState object{ObjectState::absent()};
    };

    void sample(Case &c, std::size_t n)
    {
        CollisionData data(*c.world);
        ompl::RNG rng(1234);
        const PlanningGroup &g = c.world->group();
        Eigen::VectorXd q(static_cast<Eigen::Index>(g.dimension()));
        for (int tries = 0; tries < 200000 && (c.free.size() < n || c.colliding.size() < n); ++tries)
        {
            for (Eigen::Index k = 0; k < q.size(); ++k)
                q[k] = rng.uniformReal(g.lowerBounds()[k], g.upperBounds()[k]);
            auto &bucket = c.world->inCollision(data, q, c.object) ? c.colliding : c.free;
            if (bucket.size() < n)
                bucket.push_back(q);
        }
    }

    ScenePtr twelveBoxes()
    {
        auto scene = std::make_shared<Scene>();
        for (int i = 0; i < 12; ++i)
        {
            const double angle = i * (2.0 * M_PI / 12.0) + 0.1 * (i % 3);
            const double r = 0.35 + 0.03 * ((i * 7) % 12);
            SceneBody b;
            b.body.name = "box" + std::to_string(i);
            CollisionGeometry g;
            g.shape = Shape::box({0.06 + 0.01 * (i % 4), 0.08 + 0.01 * ((i + 1) % 5), 0.1 + 0.02 * (i % 3)});
            g.origin = Pose::Identity();
            g.origin.translation() =
                Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.1 + 0.07 * ((i * 5) % 12));
            g.origin.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            b.body.geometries.push_back(g);
            scene->bodies.push_back(b);
        }
        return scene;
    }

    Case &primitiveArm()
    {
        static Case c = []
        {
            Case k;
            try
            {
                auto model = RobotModel::loadUrdfFile(std::string(OMPL_MANIP_SOURCE_DIR) +
                                                      "/tests/resources/urdf/arm_6dof_primitives.urdf");
                auto group = std::make_shared<PlanningGroup>(model, "base_link", "tool");
                k.world = std::make_shared<CollisionWorld>(group, nullptr, twelveBoxes());
                sample(k, 1000);
            }
            catch (const std::exception &e)
            {
                k.error = e.what();
            }
            return k;
        }();
        return c;
    }

    Case &ur5(bool hulls)
    {
        static Case cases[2];
        static bool made[2] = {false, false};
        Case &c = cases[hulls ? 1 : 0];
        if (made[hulls ? 1 : 0])
            return c;
        made[hulls ? 1 : 0] = true;
        try
        {
            const std::string robots = sharedData() + "/robots";
            ResourceResolver resolver;
            resolver.addPackage("example-robot-data", robots + "/ur5");
            const std::string ur = robots + "/ur5/robots/ur_description";
            auto model =
                RobotModel::loadUrdfFile(ur + "/urdf/ur5_gripper.urdf", resolver, ur + "/srdf/ur5_gripper.srdf");
            auto group = std::make_shared<PlanningGroup>(model, "base_link", "tool0");
            auto scene = std::make_shared<Scene>();
            for (const char *name : {"ground", "table", "wall", "obstacles", "obstacle_sphere"})
            {
                SceneBody b;
                b.body = loadRigidBodyUrdf(robots + "/hpp_ur_benchmark_scene/urdf/ur_benchmark/" + name + ".urdf");
                scene->bodies.push_back(b);
            }
            CollisionOptions options;
            options.robotMeshesAsConvexHulls = hulls;
            c.world = std::make_shared<CollisionWorld>(group, nullptr, scene, options);
            sample(c, 1000);
        }
        catch (const std::exception &e)
        {
            c.error = e.what();
        }
        return c;
    }

    /** \brief The robot, scene and object of problems/<name>/<name>.yaml, the object at rest at the start. */
    Case &problem(const std::string &name)
    {
        static std::map<std::string, Case> cases;
        auto it = cases.find(name);
        if (it != cases.end())
            return it->second;
        Case &c = cases[name];
        try
        {
            auto context = std::make_shared<const ManipulationContext>(
                loadProblem(std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/" + name + "/" + name + ".yaml"));
            c.world = std::shared_ptr<const CollisionWorld>(context, &context->collision());
            c.object = context->atRest(context->problem().start.object);
            sample(c, 1000);
        }
        catch (const std::exception &e)
        {
            c.error = e.what();
        }
        return c;
    }

    void run(benchmark::State &state, Case &c, bool colliding)
    {
        if (!c.error.empty())
        {
            state.SkipWithError(c.error.c_str());
            return;
        }
        const auto &qs = colliding ? c.colliding : c.free;
        if (qs.empty())
        {
            state.SkipWithError("no configuration of this kind found");
            return;
        }
        CollisionData data(*c.world);
        std::size_t i = 0, hits = 0;
        for (auto _ : state)
        {
            const bool hit = c.world->inCollision(data, qs[i], c.object);
            benchmark::DoNotOptimize(hit);
            hits += hit ? 1 : 0;
            i = (i + 1) % qs.size();
        }
        state.counters["pairs"] = static_cast<double>(c.world->numPairs(c.object.mode));
        state.counters["states"] = static_cast<double>(qs.size());
        state.counters["hit_rate"] =
            static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(1, state.iterations()));
    }

    void runClearance(benchmark::State &state, Case &c)
    {
        if (!c.error.empty() || c.free.empty())
        {
            state.SkipWithError(c.error.empty() ? "no free configuration" : c.error.c_str());
            return;
        }
        CollisionData data(*c.world);
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(c.world->clearance(data, c.free[i], ObjectState::absent()));
            i = (i + 1) % c.free.size();
        }
    }

    void BM_PrimitiveArm12Boxes_Free(benchmark::State &s)
    {
        run(s, primitiveArm(), false);
    }
    void BM_PrimitiveArm12Boxes_Colliding(benchmark::State &s)
    {
        run(s, primitiveArm(), true);
    }
    void BM_UR5_ConvexHull_Free(benchmark::State &s)
    {
        run(s, ur5(true), false);
    }
    void BM_UR5_ConvexHull_Colliding(benchmark::State &s)
    {
        run(s, ur5(true), true);
    }
    void BM_UR5_MeshBVH_Free(benchmark::State &s)
    {
        run(s, ur5(false), false);
    }
    void BM_UR5_MeshBVH_Colliding(benchmark::State &s)
    {
        run(s, ur5(false), true);
    }
    void BM_UR5_ConvexHull_Clearance(benchmark::State &s)
    {
        runClearance(s, ur5(true));
    }
    void BM_UR5_MeshBVH_Clearance(benchmark::State &s)
    {
        runClearance(s, ur5(false));
    }
    void BM_Problem_Free(benchmark::State &s, const std::string &name)
    {
        run(s, problem(name), false);
    }
    void BM_Problem_Colliding(benchmark::State &s, const std::string &name)
    {
        run(s, problem(name), true);
    }
}  // namespace

BENCHMARK(BM_PrimitiveArm12Boxes_Free);
BENCHMARK(BM_PrimitiveArm12Boxes_Colliding);
BENCHMARK(BM_UR5_ConvexHull_Free);
BENCHMARK(BM_UR5_ConvexHull_Colliding);
BENCHMARK(BM_UR5_MeshBVH_Free);
BENCHMARK(BM_UR5_MeshBVH_Colliding);
BENCHMARK(BM_UR5_ConvexHull_Clearance);
BENCHMARK_CAPTURE(BM_Problem_Free, cage, std::string("cage"));
BENCHMARK_CAPTURE(BM_Problem_Colliding, cage, std::string("cage"));
BENCHMARK_CAPTURE(BM_Problem_Free, mobm, std::string("mobm"));
BENCHMARK_CAPTURE(BM_Problem_Colliding, mobm, std::string("mobm"));
BENCHMARK_CAPTURE(BM_Problem_Free, robr, std::string("robr"));
BENCHMARK_CAPTURE(BM_Problem_Colliding, robr, std::string("robr"));
BENCHMARK(BM_UR5_MeshBVH_Clearance);

int main(int argc, char **argv)
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0)
        {
            std::cout << "CPU " << line.substr(line.find(':') + 2) << "\n";
            break;
        }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
