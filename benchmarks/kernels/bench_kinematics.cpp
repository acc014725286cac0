// SPDX-License-Identifier: BSD-3-Clause
// Kernel benchmarks of the kinematics module: forward kinematics, gripper Jacobian and IK (success rate and median
// time per solve as counters) on the UR5 (shared data), the KUKA iiwa (shared data), a primitive-geometry 6-DOF arm,
// a 9-DOF mobile arm and a 4-DOF gantry (tests/resources/urdf).
//   bench_kinematics [--benchmark_filter=IK]
#include <benchmark/benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/model/PlanningGroup.h"
#include "ompl_manip/model/RobotModel.h"

using namespace ompl_manip;

namespace
{
    std::string sharedData()
    {
        const char *env = std::getenv("OMPL_MANIP_SHARED_DATA");
        return env != nullptr && *env != '\0' ? std::string(env) : std::string(OMPL_MANIP_SHARED_DATA);
    }
    std::string resource(const std::string &rel)
    {
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/resources/" + rel;
    }

    /** \brief The robots, loaded once; null when their files are absent. */
    PlanningGroup::ConstPtr group(const std::string &name)
    {
        static std::map<std::string, PlanningGroup::ConstPtr> cache;
        auto it = cache.find(name);
        if (it != cache.end())
            return it->second;
        PlanningGroup::ConstPtr g;
        if (name == "ur5")
        {
            const std::string urdf = sharedData() + "/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf";
            if (std::filesystem::exists(urdf))
            {
                ResourceResolver resolver;
                resolver.addPackage("example-robot-data", sharedData() + "/robots/ur5");
                g = std::make_shared<const PlanningGroup>(RobotModel::loadUrdfFile(urdf, resolver), "base_link",
                                                          "tool0");
            }
        }
        else if (name == "iiwa")
        {
            const std::string urdf = sharedData() + "/robots/kuka_iiwa_pybullet/data/kuka_iiwa/model.urdf";
            if (std::filesystem::exists(urdf))
                g = std::make_shared<const PlanningGroup>(RobotModel::loadUrdfFile(urdf), "lbr_iiwa_link_0",
                                                          "lbr_iiwa_link_7");
        }
        else if (name == "arm6")
            g = std::make_shared<const PlanningGroup>(
                RobotModel::loadUrdfFile(resource("urdf/arm_6dof_primitives.urdf")), "base_link", "tool");
        else if (name == "mobile9")
            g = std::make_shared<const PlanningGroup>(RobotModel::loadUrdfFile(resource("urdf/mobile_arm_9dof.urdf")),
                                                      "world", "tool");
        else if (name == "gantry4")
            g = std::make_shared<const PlanningGroup>(RobotModel::loadUrdfFile(resource("urdf/gantry_4dof.urdf")),
                                                      "frame", "tool");
        cache[name] = g;
        return g;
    }

    /** \brief group(\e name), or null after marking the benchmark skipped when the robot's files are absent. */
    PlanningGroup::ConstPtr groupOrSkip(benchmark::State &state, const std::string &name)
    {
        PlanningGroup::ConstPtr g = group(name);
        if (!g)
            state.SkipWithError("robot data not found");
        return g;
    }

    Eigen::VectorXd randomConfiguration(const PlanningGroup &g, ompl::RNG &rng)
    {
        Eigen::VectorXd q(g.dimension());
        for (std::size_t i = 0; i < g.dimension(); ++i)
            q[i] = rng.uniformReal(g.lowerBounds()[i], g.upperBounds()[i]);
        return q;
    }

    std::vector<Eigen::VectorXd> configurations(const PlanningGroup &g, std::size_t n, std::uint_fast32_t seed)
    {
        ompl::RNG rng(seed);
        std::vector<Eigen::VectorXd> qs;
        for (std::size_t i = 0; i < n; ++i)
            qs.push_back(randomConfiguration(g, rng));
        return qs;
    }

    void BM_ForwardKinematics(benchmark::State &state, const std::string &robot)
    {
        const auto g = groupOrSkip(state, robot);
        if (!g)
            return;
        KinematicsData data(g->model());
        const auto qs = configurations(*g, 256, 1);
        std::size_t i = 0;
        for (auto _ : state)
        {
            forwardKinematics(*g, qs[i++ & 255], data);
            benchmark::DoNotOptimize(data.linkPoses.back());
        }
    }

    void BM_GripperJacobian(benchmark::State &state, const std::string &robot)
    {
        const auto g = groupOrSkip(state, robot);
        if (!g)
            return;
        KinematicsData data(g->model());
        Eigen::MatrixXd J(6, g->dimension());
        forwardKinematics(*g, configurations(*g, 1, 2)[0], data);
        for (auto _ : state)
        {
            gripperJacobian(*g, data, J);
            benchmark::DoNotOptimize(J.data());
        }
    }

    /** \brief CPU time of this thread, microseconds (robust to other processes on a loaded machine). */
    double threadCpuMicros()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
    }

    /** \brief Wall-clock and thread CPU time (us) and result of each call of a step, one per iteration. */
    struct TimedRuns
    {
        std::vector<double> times, cpu;
        std::vector<bool> ok;
    };

    /** \brief Runs \e step (returning bool) once per benchmark iteration, timing each call. */
    template <typename Step>
    TimedRuns timedIterations(benchmark::State &state, Step step)
    {
        TimedRuns r;
        for (auto _ : state)
        {
            const double c0 = threadCpuMicros();
            const auto t0 = std::chrono::steady_clock::now();
            r.ok.push_back(step());
            r.times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
            r.cpu.push_back(threadCpuMicros() - c0);
        }
        return r;
    }

    /** \brief Counters of timed runs: success rate, median / p95 / mean wall-clock and median / mean CPU time. */
    void setRunCounters(benchmark::State &state, const TimedRuns &runs)
    {
        std::vector<double> times = runs.times, cpu = runs.cpu;
        state.counters["success_rate"] =
            static_cast<double>(std::count(runs.ok.begin(), runs.ok.end(), true)) / static_cast<double>(times.size());
        std::sort(times.begin(), times.end());
        std::sort(cpu.begin(), cpu.end());
        state.counters["median_us"] = times[times.size() / 2];
        state.counters["p95_us"] = times[std::min(times.size() - 1, times.size() * 95 / 100)];
        state.counters["mean_us"] =
            std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
        state.counters["median_cpu_us"] = cpu[cpu.size() / 2];
        state.counters["mean_cpu_us"] = std::accumulate(cpu.begin(), cpu.end(), 0.0) / static_cast<double>(cpu.size());
        state.counters["solves"] = static_cast<double>(times.size());
    }

    /** \brief One iteration = one solve of a reachable target (FK of a random configuration) from a random seed. */
    void BM_IK(benchmark::State &state, const std::string &robot)
    {
        const auto g = groupOrSkip(state, robot);
        if (!g)
            return;
        IKSolver ik(g);
        KinematicsData data(g->model());
        const std::size_t n = 2000;
        const auto qs = configurations(*g, n, 3);
        const auto seeds = configurations(*g, n, 4);
        std::vector<Pose> targets;
        for (const auto &q : qs)
        {
            forwardKinematics(*g, q, data);
            targets.push_back(gripperPose(*g, data));
        }
        ompl::RNG rng(5);
        Eigen::VectorXd solution;
        std::size_t i = 0;
        const TimedRuns runs = timedIterations(state,
                                               [&]
                                               {
                                                   const std::size_t k = i++ % n;
                                                   return ik.solve(targets[k], seeds[k], rng, data, solution);
                                               });
        std::size_t timeouts = 0;
        for (std::size_t k = 0; k < runs.times.size(); ++k)
            // failures that used the whole wall-clock budget (on a loaded machine: preempted, not unsolvable)
            timeouts += (!runs.ok[k] && runs.times[k] >= 1e6 * ik.options().maxTime) ? 1 : 0;
        state.counters["timeouts"] = static_cast<double>(timeouts);
        setRunCounters(state, runs);
    }

    /** \brief One iteration = one failing solve (default options) of a target 2 m beyond the robot's reach: the
        cost of an unreachable IK query, as met by a planner sampling grasps and placements. */
    void BM_IKUnreachable(benchmark::State &state, const std::string &robot)
    {
        const auto g = groupOrSkip(state, robot);
        if (!g)
            return;
        IKSolver ik(g);
        KinematicsData data(g->model());
        const auto seeds = configurations(*g, 64, 6);
        ompl::RNG rng(7);
        Pose target = Pose::Identity();
        target.translation() = Eigen::Vector3d(3.0, 0.0, 0.5);
        Eigen::VectorXd solution;
        std::size_t i = 0;
        const TimedRuns runs =
            timedIterations(state, [&] { return ik.solve(target, seeds[i++ & 63], rng, data, solution); });
        setRunCounters(state, runs);
    }
}  // namespace

BENCHMARK_CAPTURE(BM_ForwardKinematics, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(BM_ForwardKinematics, arm6_primitives, std::string("arm6"));
BENCHMARK_CAPTURE(BM_ForwardKinematics, iiwa, std::string("iiwa"));
BENCHMARK_CAPTURE(BM_ForwardKinematics, mobile9, std::string("mobile9"));
BENCHMARK_CAPTURE(BM_GripperJacobian, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(BM_GripperJacobian, arm6_primitives, std::string("arm6"));
BENCHMARK_CAPTURE(BM_GripperJacobian, iiwa, std::string("iiwa"));
BENCHMARK_CAPTURE(BM_GripperJacobian, mobile9, std::string("mobile9"));
BENCHMARK_CAPTURE(BM_IK, ur5, std::string("ur5"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IK, arm6_primitives, std::string("arm6"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IK, iiwa, std::string("iiwa"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IK, mobile9, std::string("mobile9"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IK, gantry4, std::string("gantry4"))->Iterations(2000)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_IKUnreachable, ur5, std::string("ur5"))->Iterations(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IKUnreachable, arm6_primitives, std::string("arm6"))
    ->Iterations(200)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
