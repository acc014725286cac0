// SPDX-License-Identifier: BSD-3-Clause
// The ompl_manip command-line tool: plan, validate, info (docs/cli.md).
#include <ompl/util/Console.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "check.h"
#include "ompl_manip/io/PlanRun.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/tools/Version.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/Seed.h"
#include "ompl_manip_git_commit.h"  // generated at build time: OMPL_MANIP_GIT_COMMIT

namespace
{
    using namespace ompl_manip;

    /** Exit codes (docs/cli.md). */
    enum ExitCode : int
    {
        EXIT_OK = 0,
        EXIT_NOT_SOLVED = 1,
        EXIT_BAD_INPUT = 2,
        EXIT_PATH_INVALID = 3,
        EXIT_INVALID_START_GOAL = 4
    };

    const char *const EXIT_CODES_HELP =
        "Exit codes:\n"
        "  0  plan: solved (exact solution, path written); validate: the path is valid; info, params: ok\n"
        "  1  plan: not solved within the time limit (or only an approximate solution), or interrupted (SIGINT); no "
        "path written\n"
        "  2  bad input: unreadable/malformed problem or path file, bad option or parameter (message names the "
        "file and key)\n"
        "  3  validate: the path is invalid (each error is printed)\n"
        "  4  plan: invalid start or goal (planner status INVALID_START / INVALID_GOAL); check: a checked state is "
        "invalid\n";

    const char *const COMMAND_LINE = "command line";

    std::string fmt(double v, int precision = 6)
    {
        return formatNumber(v, precision);
    }

    std::string vec(const Eigen::VectorXd &v)
    {
        return formatVector(v);
    }

    std::string shapeText(const Shape &shape)
    {
        switch (shape.type)
        {
            case Shape::Type::Box:
                return "box " + fmt(shape.size.x()) + " x " + fmt(shape.size.y()) + " x " + fmt(shape.size.z()) + " m";
            case Shape::Type::Sphere:
                return "sphere r=" + fmt(shape.radius) + " m";
            case Shape::Type::Cylinder:
                return "cylinder r=" + fmt(shape.radius) + " m, length " + fmt(shape.length) + " m";
            case Shape::Type::Mesh:
                return std::string("mesh ") + (shape.mesh
                                                   ? "'" + shape.mesh->source + "' (" +
                                                         std::to_string(shape.mesh->triangles.size()) + " triangles)"
                                                   : "(none)");
        }
        return shape.typeName();
    }

    std::string placementText(const ManipulationProblem &problem, const Placement &p)
    {
        const std::string region = p.region >= 0 && static_cast<std::size_t>(p.region) < problem.placements.size()
                                       ? problem.placements[static_cast<std::size_t>(p.region)].name
                                       : "#" + std::to_string(p.region);
        return "region '" + region + "' x=" + fmt(p.x) + " y=" + fmt(p.y) + " theta=" + fmt(p.theta);
    }

    void printBody(std::ostream &out, const RigidBody &body, const std::string &indent)
    {
        for (const auto &g : body.geometries)
            out << indent << shapeText(g.shape) << " at " << toString(g.origin) << "\n";
    }

    /** ompl_manip info PROBLEM.yaml */
    int runInfo(const std::string &problemFile)
    {
        const ManipulationProblem::Ptr problem = loadProblem(problemFile);
        const ManipulationProblem &p = *problem;
        std::ostream &out = std::cout;
        out << "problem: " << p.name << " (" << p.sourceFile << ")\n";
        out << "robot: " << p.robot->name() << " (" << p.robot->sourceFile() << "), " << p.robot->links().size()
            << " links, " << p.robot->numVariables() << " variables\n";
        const PlanningGroup &g = *p.group;
        const auto names = g.variableNames();
        out << "group: " << g.dimension() << " joints, base link '" << p.robot->links()[g.baseLink()].name
            << "', tip link '" << p.robot->links()[g.tipLink()].name << "', root pose " << toString(g.rootPose())
            << "\n";
        for (std::size_t i = 0; i < g.dimension(); ++i)
        {
            const auto ii = static_cast<Eigen::Index>(i);
            out << "  " << names[i] << ": "
                << (g.bounded(i) ? "[" + fmt(g.lowerBounds()[ii]) + ", " + fmt(g.upperBounds()[ii]) + "]"
                                 : std::string("unbounded"))
                << "\n";
        }
        out << "gripper: frame = tip link * " << toString(g.tipOffset()) << "; links touching a grasped object:";
        for (int l : g.gripperLinks())
            out << " " << p.robot->links()[static_cast<std::size_t>(l)].name;
        out << "\n";
        out << "object: " << (p.object ? p.object->name : std::string("(none)")) << "\n";
        if (p.object)
            printBody(out, *p.object, "  ");
        out << "scene: " << (p.scene ? p.scene->bodies.size() : 0) << " bodies\n";
        if (p.scene)
            for (const auto &b : p.scene->bodies)
            {
                out << "  " << b.body.name << " at " << toString(b.pose) << "\n";
                printBody(out, b.body, "    ");
            }
        out << "grasp classes: " << p.grasps.size() << "\n";
        for (const auto &gc : p.grasps)
        {
            out << "  " << gc.name << ": base (gripper in object) " << toString(gc.base) << "\n";
            for (const auto &gp : gc.params)
                out << "    " << gp.name << ": "
                    << (gp.kind == GraspParameter::Kind::Translation ? "translate " : "rotate ") << "xyz"[gp.axis]
                    << " in [" << fmt(gp.lower) << ", " << fmt(gp.upper) << "]\n";
            const auto line = [&out](const char *what, const GripperLine &l)
            {
                out << "    " << what << ": " << fmt(l.minDistance) << " to " << fmt(l.maxDistance) << " m along ("
                    << fmt(l.direction.x()) << ", " << fmt(l.direction.y()) << ", " << fmt(l.direction.z())
                    << ") in the gripper frame\n";
            };
            if (gc.approach)
                line("approach", *gc.approach);
            if (const auto retreat = gc.retreatMotion())
                line(gc.retreat ? "retreat" : "retreat (the approach reversed)", *retreat);
        }
        out << "placement regions: " << p.placements.size() << "\n";
        for (const auto &r : p.placements)
            out << "  " << r.name << ": support " << toString(r.support) << ", stable " << toString(r.stable)
                << "\n    x in [" << fmt(r.xMin) << ", " << fmt(r.xMax) << "], y in [" << fmt(r.yMin) << ", "
                << fmt(r.yMax) << "], theta in [" << fmt(r.thetaMin) << ", " << fmt(r.thetaMax) << "], clearance "
                << fmt(r.clearance) << " m"
                << (r.hasLift()
                        ? ", lift " + fmt(r.liftDistance) + " m along (" + fmt(r.liftDirectionWorld().x()) + ", " +
                              fmt(r.liftDirectionWorld().y()) + ", " + fmt(r.liftDirectionWorld().z()) + ")"
                        : std::string())
                << "\n";
        out << "start: robot " << vec(p.start.robot) << ", object " << placementText(p, p.start.object) << "\n";
        out << "goal:  robot " << vec(p.goal.robot) << ", object " << placementText(p, p.goal.object) << "\n";
        out << "planner: time limit " << fmt(p.timeLimit) << " s, seed " << p.seed << ", robot meshes checked as "
            << (p.collisionOptions.robotMeshesAsConvexHulls ? "convex hulls" : "triangle meshes") << "\n";
        for (const auto &kv : p.plannerParams)
            out << "  " << kv.first << " = " << kv.second << "\n";
        return EXIT_OK;
    }

    void printPathSummary(std::ostream &out, const ManipulationPath &path)
    {
        const unsigned int transfers = path.numTransfers();
        out << "segments: " << path.segments.size() << " (transits " << path.segments.size() - transfers
            << ", transfers " << transfers << "), regrasps " << path.numRegrasps() << "\n";
        out << "path length: " << fmt(path.length()) << " (joint space)\n";
        if (path.numApproachMotions() == 0)
            return;
        unsigned int counts[5] = {0, 0, 0, 0, 0};
        for (const PathSegment &s : path.segments)
            ++counts[static_cast<int>(s.role)];
        out << "approach motions: " << path.numApproachMotions() << " (approaches "
            << counts[static_cast<int>(PathSegment::Role::Approach)] << ", retreats "
            << counts[static_cast<int>(PathSegment::Role::Retreat)] << ", lifts "
            << counts[static_cast<int>(PathSegment::Role::Lift)] << ", set-downs "
            << counts[static_cast<int>(PathSegment::Role::SetDown)] << ")\n";
    }

    /** ompl_manip validate PROBLEM.yaml PATH.json */
    int runValidate(const std::string &problemFile, const std::string &pathFile, const PathValidatorOptions &options)
    {
        const ManipulationProblem::Ptr problem = loadProblem(problemFile);
        const ManipulationPath path = readPathJson(*problem, pathFile);
        std::cout << "path: " << pathFile << "\n";
        printPathSummary(std::cout, path);
        const PathValidationReport report = validatePath(*problem, path, options);
        for (const auto &e : report.errors)
            std::cout << "error: " << e << "\n";
        if (report.valid)
        {
            std::cout << "result: valid\n";
            return EXIT_OK;
        }
        std::cout << "result: INVALID (" << report.errors.size() << " error" << (report.errors.size() == 1 ? "" : "s")
                  << ")\n";
        return EXIT_PATH_INVALID;
    }

    struct PlanOptions
    {
        std::string problemFile;
        std::string time;  // "" : the problem's planner.time_limit
        std::string seed;  // "" : the problem's planner.seed
        std::string planner;
        std::vector<std::string> params;
        std::string out;
        std::string html;
        std::string graph;
        bool timing{false};
        bool optimize{false};
        bool quiet{false};
        bool verbose{false};
    };

    /** "nodes INTEGER" -> "nodes". */
    std::string plainName(const std::string &property)
    {
        const auto pos = property.rfind(' ');
        if (pos == std::string::npos)
            return property;
        const std::string type = property.substr(pos + 1);
        for (char c : type)
            if (c < 'A' || c > 'Z')
                return property;
        return property.substr(0, pos);
    }

    std::string progressLine(const ompl::base::Planner &planner, double elapsed)
    {
        std::string line = "[" + fmt(elapsed, 3) + " s]";
        const auto &props = planner.getPlannerProgressProperties();
        for (const char *wanted : {"nodes", "components", "manipulation paths"})
            for (const auto &kv : props)
                if (plainName(kv.first) == wanted)
                    line += std::string(" ") + wanted + " " + kv.second();
        return line;
    }

    /** ompl_manip params PROBLEM.yaml [--param name=value ...]: every planner parameter with the value the planner
        would use (its default, then the problem's planner.params, then the overrides) and its range. */
    int runParams(const std::string &problemFile, const std::vector<std::string> &params)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const std::map<std::string, std::string> overrides = parseParameterOverrides(params);
        ManipulationSetup setup(loadProblem(problemFile));
        setup.applyParameters(overrides, COMMAND_LINE);
        std::cout << "planner parameters of " << setup.planner()->getName() << " for '" << setup.problem()->name
                  << "' (name = value  [range]):\n";
        for (const auto &kv : setup.planner()->params().getParams())
        {
            std::cout << "  " << kv.first << " = " << kv.second->getValue();
            if (!kv.second->getRangeSuggestion().empty())
                std::cout << "  [" << kv.second->getRangeSuggestion() << "]";
            std::cout << "\n";
        }
        return EXIT_OK;
    }

    /** Set by SIGINT while `plan` runs; the solve's termination condition reads it. */
    std::atomic<bool> interrupted{false};
    static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler may only touch a lock-free atomic");

    extern "C" void onInterrupt(int)
    {
        interrupted.store(true);
    }

    /** SIGINT sets \e interrupted while it lives (once: SA_RESETHAND restores the default, so a second Ctrl-C
        kills the process as usual). */
    class InterruptHandler
    {
    public:
        InterruptHandler()
        {
            interrupted.store(false);
            struct sigaction sa = {};
            sa.sa_handler = onInterrupt;
            sigemptyset(&sa.sa_mask);
            sa.sa_flags = SA_RESETHAND;
            sigaction(SIGINT, &sa, &previous_);
        }
        ~InterruptHandler()
        {
            sigaction(SIGINT, &previous_, nullptr);
        }
        InterruptHandler(const InterruptHandler &) = delete;
        InterruptHandler &operator=(const InterruptHandler &) = delete;

    private:
        struct sigaction previous_ = {};
    };

    /** Solves on another thread, printing the progress line about every 0.5 s on stderr. */
    ompl::base::PlannerStatus solveWithProgress(PlanRun &run, bool quiet)
    {
        const auto planner = run.setup().planner();
        const auto t0 = std::chrono::steady_clock::now();
        const ompl::base::PlannerTerminationCondition stop([]() { return interrupted.load(); });
        auto future = std::async(std::launch::async, [&run, &stop]() { return run.solve(stop); });
        const bool tty = isatty(fileno(stderr)) != 0;
        bool printed = false;
        while (future.wait_for(std::chrono::milliseconds(500)) != std::future_status::ready)
        {
            if (quiet)
                continue;
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const std::string line = progressLine(*planner, elapsed);
            if (tty)
                std::cerr << "\r\033[K" << line << std::flush;
            else
                std::cerr << line << "\n";
            printed = true;
        }
        if (printed && tty)
            std::cerr << "\n";
        return future.get();
    }

    /** ompl_manip plan PROBLEM.yaml ... */
    int runPlan(const PlanOptions &opt)
    {
        ompl::msg::setLogLevel(opt.verbose ? ompl::msg::LOG_INFO
                                           : (opt.quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN));
        // From here on a Ctrl-C stops the solve (at once if it comes before): the outputs are still written.
        const InterruptHandler interruptHandler;
        // Every option is checked before the (possibly long) planning run.
        PlanRunOptions ro;
        if (!opt.time.empty())
            ro.time = parseTimeLimit(opt.time, COMMAND_LINE, "--time");
        if (!opt.seed.empty())
            ro.seed = parseSeed(opt.seed, COMMAND_LINE, "--seed");
        ro.planner = opt.planner;
        ro.params = parseParameterOverrides(opt.params);
        if (opt.optimize)
            ro.params["optimize"] = "1";
        ro.pathFile =
            !opt.out.empty() ? opt.out : std::filesystem::path(opt.problemFile).stem().string() + ".path.json";
        ro.pathTiming = opt.timing;
        ro.htmlFile = opt.html;
        if (!opt.graph.empty())
            ro.graphFiles.push_back(opt.graph);
        PlanRun run(loadProblem(opt.problemFile), ro);

        if (!opt.quiet)
            std::cerr << "planning " << run.problem().name << " for at most " << fmt(run.timeLimit()) << " s (seed "
                      << run.seed() << ")\n";
        const ompl::base::PlannerStatus status = solveWithProgress(run, opt.quiet);
        const bool solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        // A solution found at the moment of the interrupt is kept: the run is reported as solved.
        const bool stopped = interrupted.load() && !solved;
        const ManipulationStatistics st = run.setup().planner()->statistics();

        std::string statusLine = stopped ? std::string("interrupted") : ompl_manip::statusString(status);
        if (!stopped && !solved)
        {
            // how the exploration ended: "node cap reached", "no expansion in MAX_NTRY tries", "time limit"
            const auto &info = run.setup().manipulationPath().info;
            const auto end = info.find("exploration end");
            if (end != info.end())
                statusLine += " (" + end->second + ")";
        }
        std::cout << "status: " << statusLine << "\n";
        if (solved)
            printPathSummary(std::cout, run.setup().manipulationPath());
        std::cout << "time: total " << fmt(st.timeTotal, 4) << " s (CG∩CP " << fmt(st.timeCGCP, 4) << " s, transit "
                  << fmt(st.timeTransit, 4) << " s, transfer " << fmt(st.timeTransfer, 4) << " s)\n";
        std::cout << "graph: nodes " << st.nodes << ", components " << st.components << ", manipulation paths "
                  << st.manipulationPaths << "\n";
        for (const std::string &line : run.writeOutputs(status))
            std::cout << line << "\n";

        if (stopped)
        {
            std::cout << "interrupted: no path written\n";
            return EXIT_NOT_SOLVED;
        }
        if (status == ompl::base::PlannerStatus::INVALID_START || status == ompl::base::PlannerStatus::INVALID_GOAL)
            return EXIT_INVALID_START_GOAL;
        if (!solved)
        {
            std::cout << "not solved: no path written\n";
            return EXIT_NOT_SOLVED;
        }
        return EXIT_OK;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "ompl_manip: manipulation planning under continuous grasps and placements (Sahbani, Cortes, Simeon, "
        "IROS 2002) on OMPL"};
    app.require_subcommand(1);
    app.footer(EXIT_CODES_HELP);
    app.set_version_flag("--version", ompl_manip::versionText(OMPL_MANIP_GIT_COMMIT),
                         "print the ompl_manip and OMPL versions and the git commit built from, then exit");

    PlanOptions plan;
    CLI::App *planCmd = app.add_subcommand("plan", "plan a manipulation problem and write the path as JSON");
    planCmd->add_option("problem", plan.problemFile, "problem file (YAML, docs/problem-format.md)")->required();
    planCmd->add_option("--time", plan.time,
                        "time limit in seconds, in (0, 1e9] (default: the problem's planner.time_limit)");
    planCmd->add_option("--seed", plan.seed, "random seed in [1, 4294967295] (default: the problem's planner.seed)");
    planCmd->add_option("--planner", plan.planner,
                        "OMPL planner of the transit and transfer sub-queries (e.g. RRTConnect, PRM, LazyPRM, BiTRRT)");
    planCmd->add_option("--param", plan.params, "planner parameter name=value (repeatable; overrides the problem's)")
        ->allow_extra_args(false);  // one value per --param, so a later positional is not swallowed
    planCmd->add_option("--out", plan.out,
                        "path file to write (default: <problem stem>.path.json in the current "
                        "directory)");
    planCmd->add_option("--html", plan.html, "also write a self-contained HTML replay of the path");
    planCmd->add_option("--graph", plan.graph, "also write the manipulation graph (.graphml, .dot/.gv or .png)");
    planCmd->add_flag("--timing", plan.timing,
                      "also write the run's wall-clock times into the path file (then two runs of one seed differ)");
    planCmd->add_flag("--optimize", plan.optimize,
                      "keep improving the solution until the time limit: fewer regrasps, then shorter (--param "
                      "optimize=1)");
    planCmd->add_flag("--quiet,-q", plan.quiet, "no progress on stderr, only OMPL errors");
    planCmd->add_flag("--verbose,-v", plan.verbose, "OMPL informational messages too");
    planCmd->footer(EXIT_CODES_HELP);

    std::string vProblem, vPath;
    PathValidatorOptions vOptions;
    CLI::App *validateCmd =
        app.add_subcommand("validate", "re-check a path file against its problem, independently of the planner");
    validateCmd->add_option("problem", vProblem, "problem file (YAML)")->required();
    validateCmd->add_option("path", vPath, "path file (JSON, docs/path-format.md)")->required();
    validateCmd
        ->add_option("--resolution", vOptions.resolution,
                     "largest joint-space step between collision-checked states (rad/m)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    validateCmd
        ->add_option("--joint-tolerance", vOptions.jointTolerance,
                     "tolerance on joint values for continuity, start and goal (rad/m)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    validateCmd
        ->add_option("--pose-tolerance", vOptions.poseTolerance, "tolerance on object and gripper poses (m and rad)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    validateCmd
        ->add_option(
            "--line-tolerance", vOptions.lineTolerance,
            "tolerance of approach, retreat, lift and set-down segments on their lines and lengths (m and rad)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    validateCmd->footer(EXIT_CODES_HELP);

    std::string iProblem;
    CLI::App *infoCmd = app.add_subcommand("info", "print what a problem file holds");
    infoCmd->add_option("problem", iProblem, "problem file (YAML)")->required();
    infoCmd->footer(EXIT_CODES_HELP);

    std::string pProblem;
    std::vector<std::string> pParams;
    CLI::App *paramsCmd =
        app.add_subcommand("params", "list the planner parameters with the values a plan would use, and their ranges");
    paramsCmd->add_option("problem", pProblem, "problem file (YAML)")->required();
    paramsCmd->add_option("--param", pParams, "planner parameter name=value (repeatable; overrides the problem's)")
        ->allow_extra_args(false);
    paramsCmd->footer(EXIT_CODES_HELP);

    const std::function<int()> runCheck = ompl_manip_cli::addCheckCommand(app, EXIT_CODES_HELP);

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        const int code = app.exit(e);
        return code == 0 ? EXIT_OK : EXIT_BAD_INPUT;
    }

    try
    {
        if (*planCmd)
            return runPlan(plan);
        if (*validateCmd)
            return runValidate(vProblem, vPath, vOptions);
        if (*infoCmd)
            return runInfo(iProblem);
        if (*paramsCmd)
            return runParams(pProblem, pParams);
        if (app.got_subcommand("check"))
            return runCheck();
    }
    catch (const ompl_manip::Exception &e)
    {
        std::cerr << "error: " << e.what() << std::endl;
        return EXIT_BAD_INPUT;
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << std::endl;
        return EXIT_BAD_INPUT;
    }
    return EXIT_BAD_INPUT;
}
