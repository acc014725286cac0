// SPDX-License-Identifier: BSD-3-Clause
// Kernel benchmarks of CG∩CP (grasp and placement constraints at once) on the project's own problems: Newton
// projection of a perturbed state (all coordinates free, and joints only) and a discrete geodesic between two
// nodes of one (grasp class, placement region) pair, as LINKED_IN_GnP computes it.
//   bench_cgcp [--benchmark_filter=cage]
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/CGCPSpace.h"

using namespace ompl_manip;

namespace
{
    /** \brief One problem's context, a CG∩CP space of its first pair at the planner's step, and valid nodes at the
        start placement (IK at the grasp target, then joint projection). */
    struct Fixture
    {
        ManipulationContext::ConstPtr context;
        std::unique_ptr<CGCPSpace> space;
        std::vector<Eigen::VectorXd> nodes;
    };

    Fixture &fixture(const std::string &name)
    {
        static std::map<std::string, std::unique_ptr<Fixture>> cache;
        auto &f = cache[name];
        if (f)
            return *f;
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        f = std::make_unique<Fixture>();
        auto problem = loadProblem(std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/" + name + "/" + name + ".yaml");
        ManipulationSetup setup(problem);
        setup.applyParameters();
        f->context = setup.context();
        const Placement p0 = problem->start.object;
        f->space = std::make_unique<CGCPSpace>(f->context, 0, p0.region);
        f->space->setDelta(0.05);
        ompl::RNG rng(1);
        for (int a = 0; a < 2000 && f->nodes.size() < 16; ++a)
        {
            const Grasp g = f->context->sampleGrasp(rng, 0);
            Eigen::VectorXd q;
            if (!f->context->ik().solve(f->context->graspTarget(p0, g), f->context->sampleConfiguration(rng), rng,
                                        f->context->data().kinematics, q))
                continue;
            Eigen::VectorXd x = f->space->pack(q, g, p0);
            if (f->space->constraint()->projectJoints(x) && f->space->isValid(x))
                f->nodes.push_back(x);
        }
        return *f;
    }

    /** \brief Projection of a node perturbed by a Gaussian step of \e sigma in every ambient coordinate. */
    void BM_Project(benchmark::State &state, const std::string &name, bool jointsOnly)
    {
        Fixture &f = fixture(name);
        if (f.nodes.empty())
        {
            state.SkipWithError("no CG∩CP node found at the start placement");
            return;
        }
        ompl::RNG rng(2);
        long ok = 0, n = 0;
        for (auto _ : state)
        {
            state.PauseTiming();
            Eigen::VectorXd x = f.nodes[static_cast<std::size_t>(n) % f.nodes.size()];
            for (int i = 0; i < x.size(); ++i)
                x[i] += rng.gaussian(0.0, 0.05);
            state.ResumeTiming();
            const bool done = jointsOnly ? f.space->constraint()->projectJoints(x) : f.space->constraint()->project(x);
            ok += done ? 1 : 0;
            ++n;
            benchmark::DoNotOptimize(x.data());
        }
        state.counters["success"] = n > 0 ? static_cast<double>(ok) / static_cast<double>(n) : 0.0;
    }

    /** \brief Discrete geodesic (projection + validity at every 0.05 step) between two nodes. */
    void BM_Geodesic(benchmark::State &state, const std::string &name)
    {
        Fixture &f = fixture(name);
        if (f.nodes.size() < 2)
        {
            state.SkipWithError("fewer than two CG∩CP nodes at the start placement");
            return;
        }
        long ok = 0, n = 0, states = 0;
        std::vector<Eigen::VectorXd> path;
        for (auto _ : state)
        {
            const std::size_t i = static_cast<std::size_t>(n) % f.nodes.size();
            const std::size_t j = (i + 1) % f.nodes.size();
            path.clear();
            ok += f.space->extend(f.nodes[i], f.nodes[j], path) ? 1 : 0;
            states += static_cast<long>(path.size());
            ++n;
        }
        state.counters["reached"] = n > 0 ? static_cast<double>(ok) / static_cast<double>(n) : 0.0;
        state.counters["states"] = n > 0 ? static_cast<double>(states) / static_cast<double>(n) : 0.0;
    }
}  // namespace

BENCHMARK_CAPTURE(BM_Project, cage, std::string("cage"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Project, mobm, std::string("mobm"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Project, robr, std::string("robr"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Project, cage_joints, std::string("cage"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Project, mobm_joints, std::string("mobm"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Geodesic, cage, std::string("cage"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Geodesic, mobm, std::string("mobm"))->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
