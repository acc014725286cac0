// SPDX-License-Identifier: BSD-3-Clause
// ompl_manip check: why a start, goal or given configuration is invalid, and the reachability of each grasp class
// in each placement region (library: ompl_manip/problem/Diagnostics.h).
#include "check.h"

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/problem/Diagnostics.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

namespace
{
    using namespace ompl_manip;

    constexpr int kExitOk = 0;
    constexpr int kExitInvalid = 4;

    struct CheckOptions
    {
        std::string problemFile;
        bool start{false};
        bool goal{false};
        std::string joints;
        std::string placement;
        std::string grasp;
        bool reachability{false};
        unsigned int samples{20};
        long long seed{-1};
    };

    /** "a,b,c" -> the strings between commas (spaces around them removed). */
    std::vector<std::string> splitCommas(const std::string &s)
    {
        std::vector<std::string> parts;
        std::stringstream in(s);
        std::string item;
        while (std::getline(in, item, ','))
        {
            const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
            parts.push_back(b == std::string::npos ? std::string() : item.substr(b, e - b + 1));
        }
        if (!s.empty() && s.back() == ',')
            parts.emplace_back();
        return parts;
    }

    double parseNumber(const std::string &text, const std::string &option, const std::string &what)
    {
        double v = 0.0;
        const char *b = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
        const char *e = text.data() + text.size();
        const auto r = std::from_chars(b, e, v);
        if (text.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
            throw InputError("command line", option, "expected a finite number for " + what + ", got '" + text + "'");
        return v;
    }

    Eigen::VectorXd parseJoints(const ManipulationProblem &pb, const std::string &text)
    {
        const std::vector<std::string> parts = splitCommas(text);
        const std::vector<std::string> names = pb.group->variableNames();
        if (parts.size() != names.size())
            throw InputError("command line", "--joints",
                             "expected " + std::to_string(names.size()) + " comma-separated values (" +
                                 joinNames(names) + "), got " + std::to_string(parts.size()));
        Eigen::VectorXd q(static_cast<Eigen::Index>(parts.size()));
        for (std::size_t i = 0; i < parts.size(); ++i)
            q[static_cast<Eigen::Index>(i)] = parseNumber(parts[i], "--joints", "'" + names[i] + "'");
        return q;
    }

    template <typename T>
    int indexByName(const std::vector<T> &items, const std::string &name, const std::string &option,
                    const std::string &what)
    {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < items.size(); ++i)
        {
            if (items[i].name == name)
                return static_cast<int>(i);
            names.push_back(items[i].name);
        }
        throw InputError("command line", option,
                         "unknown " + what + " '" + name + "' (" + what + "s: " + joinNames(names) + ")");
    }

    Placement parsePlacement(const ManipulationProblem &pb, const std::string &text)
    {
        const std::vector<std::string> parts = splitCommas(text);
        if (parts.size() != 4)
            throw InputError("command line", "--placement", "expected region,x,y,theta, got '" + text + "'");
        Placement p;
        p.region = indexByName(pb.placements, parts[0], "--placement", "placement region");
        p.x = parseNumber(parts[1], "--placement", "x");
        p.y = parseNumber(parts[2], "--placement", "y");
        p.theta = parseNumber(parts[3], "--placement", "theta");
        return p;
    }

    Grasp parseGrasp(const ManipulationProblem &pb, const std::string &text)
    {
        const std::vector<std::string> parts = splitCommas(text);
        Grasp g;
        g.graspClass = indexByName(pb.grasps, parts.empty() ? "" : parts[0], "--grasp", "grasp class");
        const GraspClass &c = pb.grasps[static_cast<std::size_t>(g.graspClass)];
        if (parts.size() != c.dimension() + 1)
            throw InputError("command line", "--grasp",
                             "expected class,p1,...: grasp class '" + c.name + "' has " +
                                 std::to_string(c.dimension()) + " parameters, got " +
                                 std::to_string(parts.size() - 1));
        g.params.resize(static_cast<Eigen::Index>(c.dimension()));
        for (std::size_t k = 0; k < c.dimension(); ++k)
            g.params[static_cast<Eigen::Index>(k)] = parseNumber(parts[k + 1], "--grasp", "'" + c.params[k].name + "'");
        return g;
    }

    /** Prints "NAME: valid" or "NAME: INVALID", the reasons and the gripper's world pose; true when valid. */
    bool report(const ManipulationProblem &pb, const std::string &name, const Eigen::VectorXd &q,
                const std::vector<std::string> &reasons)
    {
        std::cout << name << ": " << (reasons.empty() ? "valid" : "INVALID") << "\n";
        for (const std::string &r : reasons)
            std::cout << "  " << r << "\n";
        if (static_cast<std::size_t>(q.size()) == pb.group->dimension() && q.allFinite())
        {
            KinematicsData kd(*pb.robot);
            forwardKinematics(*pb.group, q, kd);
            std::cout << "  gripper frame in the world: " << toString(gripperPose(*pb.group, kd)) << "\n";
        }
        return reasons.empty();
    }

    std::string percent(unsigned int n, unsigned int of)
    {
        return std::to_string(n) + "/" + std::to_string(of) + " (" +
               formatNumber(of == 0 ? 0.0 : std::round(100.0 * n / of), 3) + " %)";
    }

    void printReachability(const ManipulationProblem &pb, unsigned int samples, unsigned long seed)
    {
        ompl::RNG rng(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));
        const std::vector<ReachabilityCell> cells = reachabilityReport(pb, samples, rng);
        std::size_t wg = std::string("grasp class").size(), wr = std::string("region").size();
        for (const auto &g : pb.grasps)
            wg = std::max(wg, g.name.size());
        for (const auto &r : pb.placements)
            wr = std::max(wr, r.name.size());
        std::cout << "reachability: " << samples << " samples per grasp class x region (seed " << seed
                  << "); IK from the start configuration, then random restarts; collision-free with the object at "
                     "rest\n";
        std::cout << "  " << std::left << std::setw(static_cast<int>(wg)) << "grasp class"
                  << "  " << std::setw(static_cast<int>(wr)) << "region"
                  << "  " << std::setw(16) << "IK"
                  << "  " << std::setw(16) << "collision-free"
                  << "  blocked most by\n";
        for (const ReachabilityCell &c : cells)
            std::cout << "  " << std::left << std::setw(static_cast<int>(wg))
                      << pb.grasps[static_cast<std::size_t>(c.graspClass)].name << "  "
                      << std::setw(static_cast<int>(wr)) << pb.placements[static_cast<std::size_t>(c.region)].name
                      << "  " << std::setw(16) << percent(c.ikSolved, c.samples) << "  " << std::setw(16)
                      << percent(c.collisionFree, c.samples) << "  "
                      << (c.mostBlockingCount == 0
                              ? std::string("-")
                              : c.mostBlockingPair + " (" + std::to_string(c.mostBlockingCount) + ")")
                      << "\n";
    }

    int runCheck(const CheckOptions &o)
    {
        const bool stateOptions = !o.placement.empty() || !o.grasp.empty();
        if (stateOptions && o.joints.empty())
            throw InputError("command line", o.placement.empty() ? "--grasp" : "--placement",
                             "only with --joints (the start and goal have their own placements)");
        const ManipulationProblem::Ptr pb = loadProblem(o.problemFile);
        const bool any = o.start || o.goal || !o.joints.empty() || o.reachability;
        bool valid = true;
        if (o.start || !any)
            valid = report(*pb, "start", pb->start.robot, explainInvalidEnd(*pb, false)) && valid;
        if (o.goal || !any)
            valid = report(*pb, "goal", pb->goal.robot, explainInvalidEnd(*pb, true)) && valid;
        if (!o.joints.empty())
        {
            const Eigen::VectorXd q = parseJoints(*pb, o.joints);
            ObjectPlacementOrGrasp object;
            std::string what = "object absent";
            if (!o.placement.empty())
            {
                object = ObjectPlacementOrGrasp::atPlacement(parsePlacement(*pb, o.placement));
                what = "object at rest at " + o.placement;
            }
            if (!o.grasp.empty())
            {
                const Grasp g = parseGrasp(*pb, o.grasp);
                object = o.placement.empty() ? ObjectPlacementOrGrasp::held(g)
                                             : ObjectPlacementOrGrasp::graspAtPlacement(g, object.placement);
                what = o.placement.empty() ? "object held with grasp " + o.grasp
                                           : "grasp " + o.grasp + " of the object at rest at " + o.placement;
            }
            valid = report(*pb, "joints (" + what + ")", q, explainInvalid(*pb, q, object)) && valid;
        }
        if (o.reachability)
            printReachability(*pb, o.samples, o.seed >= 0 ? static_cast<unsigned long>(o.seed) : pb->seed);
        return valid ? kExitOk : kExitInvalid;
    }
}  // namespace

std::function<int()> ompl_manip_cli::addCheckCommand(CLI::App &app, const char *exitCodesHelp)
{
    auto o = std::make_shared<CheckOptions>();
    CLI::App *cmd = app.add_subcommand(
        "check",
        "why a start, goal or configuration is invalid (each violated bound and colliding pair), and the "
        "IK reachability of each grasp class in each placement region");
    cmd->add_option("problem", o->problemFile, "problem file (YAML)")->required();
    cmd->add_flag("--start", o->start, "check the start state (default, with --goal, when nothing else is asked)");
    cmd->add_flag("--goal", o->goal, "check the goal state");
    cmd->add_option("--joints", o->joints, "check this group configuration: q1,q2,... (as `info` lists them)");
    cmd->add_option("--placement", o->placement, "with --joints: the object at rest at region,x,y,theta");
    cmd->add_option("--grasp", o->grasp,
                    "with --joints: the object held with grasp class,p1,p2,... (with --placement: that grasp of "
                    "the object resting there)");
    cmd->add_flag("--reachability", o->reachability,
                  "IK reachability per grasp class x placement region (sampled grasps and placements)");
    cmd->add_option("--samples", o->samples, "samples per grasp class x region for --reachability")
        ->capture_default_str()
        ->check(CLI::Range(1u, 100000u));
    cmd->add_option("--seed", o->seed, "seed of the reachability samples (default: the problem's planner.seed)")
        ->check(CLI::Range(0LL, 4294967295LL));
    cmd->footer(exitCodesHelp);
    return [o]() { return runCheck(*o); };
}
