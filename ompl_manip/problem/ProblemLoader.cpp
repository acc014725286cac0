// SPDX-License-Identifier: BSD-3-Clause
// loadProblem(): the YAML problem format of docs/problem-format.md, read with yaml-cpp.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "ompl_manip/model/BodyLoader.h"
#include "ompl_manip/model/MeshLoader.h"
#include "ompl_manip/model/ResourceResolver.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

#ifndef OMPL_MANIP_DEFAULT_SHARED_DATA
#define OMPL_MANIP_DEFAULT_SHARED_DATA ""
#endif

namespace fs = std::filesystem;

namespace ompl_manip
{
    namespace
    {
        const char *const kSharedDataVar = "OMPL_MANIP_SHARED_DATA";

        std::string num(double v)
        {
            return formatNumber(v, 10);
        }

        /** Reads one problem file; every error names the file, the key path and the 1-based line. */
        class Reader
        {
        public:
            explicit Reader(std::string file) : file_(std::move(file))
            {
                dir_ = fs::path(file_).parent_path().string();
                if (dir_.empty())
                    dir_ = ".";
            }

            ManipulationProblem::Ptr read();

        private:
            // ---- errors and bookkeeping
            static int lineOf(const YAML::Node &n)
            {
                const YAML::Mark m = n.Mark();
                return m.is_null() ? 0 : m.line + 1;
            }
            [[noreturn]] void fail(const std::string &key, const std::string &message, const YAML::Node &at) const
            {
                throw InputError(file_, key, message, lineOf(at));
            }
            [[noreturn]] void fail(const std::string &key, const std::string &message, int line) const
            {
                throw InputError(file_, key, message, line);
            }
            void record(const std::string &key, const YAML::Node &n) const
            {
                const int l = lineOf(n);
                if (l > 0)
                    lines_[key] = l;
            }
            /** Line of \e key, or of its closest recorded parent ("a.b[2].c" -> "a.b[2]" -> "a.b" -> "a"). */
            int lineFor(std::string key) const
            {
                while (!key.empty())
                {
                    auto it = lines_.find(key);
                    if (it != lines_.end())
                        return it->second;
                    const std::size_t cut = key.find_last_of(".[");
                    if (cut == std::string::npos)
                        break;
                    key = key.substr(0, cut);
                }
                return 0;
            }

            static std::string describe(const YAML::Node &n)
            {
                switch (n.Type())
                {
                    case YAML::NodeType::Null:
                        return "null";
                    case YAML::NodeType::Scalar:
                        // A long scalar (a whole document that is not a map) is cut to what identifies it.
                        return "'" + (n.Scalar().size() > 60 ? n.Scalar().substr(0, 57) + "..." : n.Scalar()) + "'";
                    case YAML::NodeType::Sequence:
                        return "a list";
                    case YAML::NodeType::Map:
                        return "a map";
                    default:
                        return "nothing";
                }
            }

            // ---- structure
            /** \e n must be a map whose keys are all in \e allowed (no duplicates); records their lines. */
            void checkMap(const YAML::Node &n, const std::string &key, const std::vector<std::string> &allowed)
            {
                if (!n.IsMap())
                    fail(key, "expected a map with keys {" + joinNames(allowed) + "}, got " + describe(n), n);
                record(key, n);
                std::set<std::string> seen;
                for (auto it = n.begin(); it != n.end(); ++it)
                {
                    const std::string k = it->first.Scalar();
                    const std::string path = key.empty() ? k : key + "." + k;
                    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
                        fail(path, "unknown key '" + k + "' (allowed keys: " + joinNames(allowed) + ")", it->first);
                    if (!seen.insert(k).second)
                        fail(path, "duplicate key '" + k + "'", it->first);
                    record(path, it->second.IsNull() ? it->first : it->second);
                }
            }
            static std::string child(const std::string &key, const std::string &name)
            {
                return key.empty() ? name : key + "." + name;
            }
            static std::string index(const std::string &key, std::size_t i)
            {
                return key + "[" + std::to_string(i) + "]";
            }
            YAML::Node require(const YAML::Node &map, const std::string &key, const std::string &name) const
            {
                const YAML::Node n = map[name];
                if (!n)
                    fail(child(key, name), "missing required key '" + name + "'", map);
                return n;
            }
            YAML::Node sequence(const YAML::Node &n, const std::string &key, bool allowEmpty = true) const
            {
                if (!n.IsSequence())
                    fail(key, "expected a list, got " + describe(n), n);
                if (!allowEmpty && n.size() == 0)
                    fail(key, "expected a non-empty list", n);
                return n;
            }

            /** The required 'name' of map \e n at \e key, which no entry of \e earlier has ("duplicate WHAT name"). */
            template <typename T>
            std::string uniqueName(const YAML::Node &n, const std::string &key, const std::vector<T> &earlier,
                                   const std::string &what) const
            {
                const std::string name = getString(require(n, key, "name"), child(key, "name"));
                for (const auto &other : earlier)
                    if (other.name == name)
                        fail(child(key, "name"), "duplicate " + what + " name '" + name + "'", n["name"]);
                return name;
            }

            // ---- scalars
            std::string getString(const YAML::Node &n, const std::string &key) const
            {
                if (!n.IsScalar() || n.Scalar().empty())
                    fail(key, "expected a non-empty string, got " + describe(n), n);
                return n.Scalar();
            }
            double getDouble(const YAML::Node &n, const std::string &key) const
            {
                if (!n.IsScalar())
                    fail(key, "expected a number, got " + describe(n), n);
                double v = 0.0;
                try
                {
                    v = n.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    fail(key, "expected a number, got '" + n.Scalar() + "'", n);
                }
                if (!std::isfinite(v))
                    fail(key, "expected a finite number, got '" + n.Scalar() + "'", n);
                if (std::abs(v) > kMaxMagnitude)
                    fail(key,
                         "expected a number of magnitude at most " + num(kMaxMagnitude) + ", got '" + n.Scalar() + "'",
                         n);
                return v;
            }
            double getPositive(const YAML::Node &n, const std::string &key) const
            {
                const double v = getDouble(n, key);
                if (v <= 0.0)
                    fail(key, "expected a number > 0, got " + num(v), n);
                return v;
            }
            unsigned long getUnsigned(const YAML::Node &n, const std::string &key) const
            {
                if (!n.IsScalar() || n.Scalar().empty() ||
                    n.Scalar().find_first_not_of("0123456789") != std::string::npos)
                    fail(key, "expected a non-negative integer, got " + describe(n), n);
                try
                {
                    return std::stoul(n.Scalar());
                }
                catch (const std::exception &)
                {
                    fail(key, "integer out of range: '" + n.Scalar() + "'", n);
                }
            }
            std::vector<double> getNumbers(const YAML::Node &n, const std::string &key, std::size_t count,
                                           const std::string &what) const
            {
                if (!n.IsSequence() || (count > 0 && n.size() != count))
                    fail(key,
                         "expected " + what + ", got " +
                             (n.IsSequence() ? "a list of " + std::to_string(n.size()) + " values" : describe(n)),
                         n);
                std::vector<double> v;
                for (std::size_t i = 0; i < n.size(); ++i)
                {
                    record(index(key, i), n[i]);
                    v.push_back(getDouble(n[i], index(key, i)));
                }
                return v;
            }
            Eigen::Vector3d getVector3(const YAML::Node &n, const std::string &key) const
            {
                const auto v = getNumbers(n, key, 3, "[x, y, z]");
                return {v[0], v[1], v[2]};
            }
            /** [lower, upper] with lower <= upper, both finite. */
            std::pair<double, double> getInterval(const YAML::Node &n, const std::string &key) const
            {
                if (n.IsSequence() && n.size() == 0)
                    fail(key, "expected [lower, upper] with lower <= upper, got an empty list", n);
                const auto v = getNumbers(n, key, 2, "[lower, upper] with lower <= upper");
                if (v[0] > v[1])
                    fail(key, "expected [lower, upper] with lower <= upper, got [" + num(v[0]) + ", " + num(v[1]) + "]",
                         n);
                return {v[0], v[1]};
            }
            int getAxis(const YAML::Node &n, const std::string &key) const
            {
                const std::string s = n.IsScalar() ? n.Scalar() : "";
                if (s == "x")
                    return 0;
                if (s == "y")
                    return 1;
                if (s == "z")
                    return 2;
                fail(key, "expected an axis x, y or z, got " + describe(n), n);
            }

            /** {xyz: [..], rpy: [..]} or {xyz: [..], quat: [w, x, y, z]}; missing parts are zero / identity. */
            Pose getPose(const YAML::Node &n, const std::string &key)
            {
                checkMap(n, key, {"xyz", "rpy", "quat"});
                Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
                if (n["xyz"])
                    xyz = getVector3(n["xyz"], child(key, "xyz"));
                if (n["rpy"] && n["quat"])
                    fail(child(key, "quat"), "expected either 'rpy' or 'quat', not both", n["quat"]);
                if (n["quat"])
                {
                    const auto q = getNumbers(n["quat"], child(key, "quat"), 4, "[w, x, y, z]");
                    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    if (norm < 1e-9)
                        fail(child(key, "quat"), "expected a non-zero quaternion [w, x, y, z]", n["quat"]);
                    return poseFromXyzQuat(xyz, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
                }
                Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
                if (n["rpy"])
                    rpy = getVector3(n["rpy"], child(key, "rpy"));
                return poseFromXyzRpy(xyz, rpy);
            }

            // ---- paths
            /** Expands ${OMPL_MANIP_SHARED_DATA}; any other ${...} is an error. */
            std::string expand(const YAML::Node &n, const std::string &key) const
            {
                std::string s = getString(n, key);
                const std::string var = std::string("${") + kSharedDataVar + "}";
                std::size_t pos;
                while ((pos = s.find(var)) != std::string::npos)
                {
                    const char *env = std::getenv(kSharedDataVar);
                    const std::string value =
                        env != nullptr && *env != '\0' ? std::string(env) : std::string(OMPL_MANIP_DEFAULT_SHARED_DATA);
                    if (value.empty())
                        fail(key, std::string("${") + kSharedDataVar + "} is not set and has no build-time default", n);
                    s.replace(pos, var.size(), value);
                }
                if ((pos = s.find("${")) != std::string::npos)
                    fail(key,
                         "unknown variable in '" + s + "' (only ${" + std::string(kSharedDataVar) + "} is expanded)",
                         n);
                return s;
            }
            /** A file: package:// and file:// URIs through the resolver; other paths relative to the YAML file. */
            std::string resolveFile(const YAML::Node &n, const std::string &key) const
            {
                const std::string s = expand(n, key);
                if (s.rfind("package://", 0) == 0 || s.rfind("file://", 0) == 0)
                {
                    try
                    {
                        return resolver_.resolve(s, file_);
                    }
                    catch (const InputError &e)
                    {
                        fail(key, e.message(), n);
                    }
                }
                // Absolute, or relative to the YAML file's directory, then to each resource path.
                const fs::path given(s);
                std::vector<fs::path> candidates;
                if (given.is_absolute())
                    candidates.push_back(given);
                else
                {
                    candidates.push_back(fs::path(dir_) / given);
                    for (const auto &sp : resourcePaths_)
                        candidates.push_back(fs::path(sp) / given);
                }
                std::error_code ec;
                for (auto &c : candidates)
                {
                    c = c.lexically_normal();
                    if (fs::is_regular_file(c, ec))
                        return c.string();
                }
                std::string msg = "file not found: " + candidates.front().string();
                if (candidates.size() > 1)
                {
                    msg += " (also looked in:";
                    for (std::size_t i = 1; i < candidates.size(); ++i)
                        msg += " " + candidates[i].string();
                    msg += ")";
                }
                fail(key, msg, n);
            }
            std::string resolveDir(const YAML::Node &n, const std::string &key) const
            {
                fs::path p(expand(n, key));
                if (p.is_relative())
                    p = fs::path(dir_) / p;
                p = p.lexically_normal();
                std::error_code ec;
                if (!fs::is_directory(p, ec))
                    fail(key, "directory not found: " + p.string(), n);
                return p.string();
            }

            // ---- sections
            void readResources(const YAML::Node &root);
            void readRobot(const YAML::Node &n, ManipulationProblem &pb);
            std::vector<std::string> readFiles(const YAML::Node &n, const std::string &key);
            RobotModel::ConstPtr readRobotModel(const YAML::Node &n);
            AttachedTool readTool(const YAML::Node &n, const std::string &key);
            static std::vector<std::string> nonVirtualLinks(const RobotModel &model);
            std::string linkName(const RobotModel &model, const YAML::Node &ln, const std::string &k) const;
            static std::string jointNames(const RobotModel &model);
            PlanningGroup::Chain readChain(const YAML::Node &g, const RobotModel &model);
            Eigen::VectorXd readFixed(const YAML::Node &g, const RobotModel &model,
                                      std::vector<std::pair<int, std::string>> &fixedVars);
            std::vector<CollisionGeometry> readShapes(const YAML::Node &n, const std::string &key,
                                                      const std::string &owner);
            RigidBody readBody(const YAML::Node &n, const std::string &key, bool withPose, Pose *pose);
            void readGrasps(const YAML::Node &n, ManipulationProblem &pb);
            /** {direction: [x, y, z], min: m, max: m} (an approach or a retreat). */
            GripperLine readGripperLine(const YAML::Node &n, const std::string &key);
            void readPlacements(const YAML::Node &n, ManipulationProblem &pb);
            ProblemState readState(const YAML::Node &n, const std::string &key, const ManipulationProblem &pb);
            void readPlanner(const YAML::Node &n, ManipulationProblem &pb);

            std::string file_;
            std::string dir_;
            ResourceResolver resolver_;
            std::vector<std::string> resourcePaths_;
            mutable std::map<std::string, int> lines_;
        };

        void Reader::readResources(const YAML::Node &root)
        {
            if (const YAML::Node rp = root["resource_paths"])
            {
                sequence(rp, "resource_paths");
                for (std::size_t i = 0; i < rp.size(); ++i)
                {
                    resourcePaths_.push_back(resolveDir(rp[i], index("resource_paths", i)));
                    resolver_.addSearchPath(resourcePaths_.back());
                }
            }
            if (const YAML::Node pk = root["packages"])
            {
                if (!pk.IsMap())
                    fail("packages", "expected a map {package name: directory}, got " + describe(pk), pk);
                for (auto it = pk.begin(); it != pk.end(); ++it)
                {
                    const std::string name = it->first.Scalar();
                    resolver_.addPackage(name, resolveDir(it->second, "packages." + name));
                }
            }
        }

        /** A list of names, or one name. */
        std::vector<std::string> Reader::readFiles(const YAML::Node &n, const std::string &key)
        {
            std::vector<std::string> files;
            if (!n.IsSequence())
                files.push_back(resolveFile(n, key));
            else
                for (std::size_t i = 0; i < n.size(); ++i)
                    files.push_back(resolveFile(n[i], index(key, i)));
            return files;
        }

        RobotModel::ConstPtr Reader::readRobotModel(const YAML::Node &n)
        {
            RobotModelOptions options;
            options.sourceFile = file_;
            const std::string urdf = resolveFile(require(n, "robot", "urdf"), "robot.urdf");
            if (n["srdf"])
                options.srdfFiles = readFiles(n["srdf"], "robot.srdf");
            if (const YAML::Node tools = n["tools"])
            {
                sequence(tools, "robot.tools");
                for (std::size_t i = 0; i < tools.size(); ++i)
                    options.tools.push_back(readTool(tools[i], index("robot.tools", i)));
            }
            if (const YAML::Node ig = n["ignore_collisions"])
            {
                sequence(ig, "robot.ignore_collisions");
                for (std::size_t i = 0; i < ig.size(); ++i)
                {
                    const std::string k = index("robot.ignore_collisions", i);
                    record(k, ig[i]);
                    options.ignoredCollisionLinks.emplace_back(getString(ig[i], k), k);
                }
            }
            if (const YAML::Node jl = n["joint_limits"])
            {
                if (!jl.IsMap())
                    fail("robot.joint_limits", "expected a map {joint name: [lower, upper]}, got " + describe(jl), jl);
                for (auto it = jl.begin(); it != jl.end(); ++it)
                {
                    JointLimitsOverride o;
                    o.joint = it->first.Scalar();
                    o.key = "robot.joint_limits." + o.joint;
                    for (const auto &other : options.jointLimits)
                        if (other.joint == o.joint)
                            fail(o.key, "duplicate key '" + o.joint + "'", it->first);
                    record(o.key, it->second);
                    std::tie(o.lower, o.upper) = getInterval(it->second, o.key);
                    options.jointLimits.push_back(o);
                }
            }
            try
            {
                return RobotModel::load(urdf, resolver_, options);
            }
            catch (const InputError &e)
            {
                if (e.file() == file_ && e.line() == 0)
                    throw InputError(file_, e.key(), e.message(), lineFor(e.key()));
                throw;
            }
        }

        AttachedTool Reader::readTool(const YAML::Node &n, const std::string &key)
        {
            checkMap(n, key, {"name", "parent", "origin", "shapes", "urdf"});
            AttachedTool tool;
            tool.key = key;
            tool.name = getString(require(n, key, "name"), child(key, "name"));
            tool.parentLink = getString(require(n, key, "parent"), child(key, "parent"));
            if (n["origin"])
                tool.origin = getPose(n["origin"], child(key, "origin"));
            if ((n["urdf"] ? 1 : 0) + (n["shapes"] ? 1 : 0) != 1)
                fail(key, "expected exactly one of 'urdf' or 'shapes'", n);
            if (n["urdf"])
                tool.urdf = resolveFile(n["urdf"], child(key, "urdf"));
            else
                tool.geometry = readShapes(n["shapes"], child(key, "shapes"), "tool '" + tool.name + "'");
            return tool;
        }

        std::vector<std::string> Reader::nonVirtualLinks(const RobotModel &model)
        {
            std::vector<std::string> names;
            for (const auto &l : model.links())
                if (!l.isVirtual)
                    names.push_back(l.name);
            return names;
        }

        std::string Reader::linkName(const RobotModel &model, const YAML::Node &ln, const std::string &k) const
        {
            const std::string name = getString(ln, k);
            if (model.findLink(name) < 0)
                fail(k,
                     "robot '" + model.name() + "' has no link '" + name +
                         "' (links: " + joinNames(nonVirtualLinks(model)) + ")",
                     ln);
            return name;
        }

        std::string Reader::jointNames(const RobotModel &model)
        {
            std::vector<std::string> names;
            for (const auto &j : model.joints())
                if (names.empty() || names.back() != j.urdfName)
                    names.push_back(j.urdfName);
            return joinNames(names);
        }

        PlanningGroup::Chain Reader::readChain(const YAML::Node &g, const RobotModel &model)
        {
            const std::string gk = "robot.group";
            checkMap(g, gk, {"base_link", "tip_link", "extra_joints", "srdf_group", "fixed"});
            PlanningGroup::Chain c;
            if (const YAML::Node sg = g["srdf_group"])
            {
                for (const char *other : {"base_link", "extra_joints"})
                    if (g[other])
                        fail(child(gk, other), std::string("'") + other + "' cannot be given with 'srdf_group'",
                             g[other]);
                const std::string name = getString(sg, child(gk, "srdf_group"));
                const std::string tip = g["tip_link"] ? linkName(model, g["tip_link"], child(gk, "tip_link")) : "";
                try
                {
                    return PlanningGroup::srdfGroupChain(model, name, tip);
                }
                catch (const InputError &)
                {
                    throw;
                }
                catch (const Exception &e)
                {
                    fail(child(gk, "srdf_group"), e.what(), sg);
                }
            }
            c.baseLink = linkName(model, require(g, gk, "base_link"), child(gk, "base_link"));
            c.tipLink = linkName(model, require(g, gk, "tip_link"), child(gk, "tip_link"));
            if (const YAML::Node ej = g["extra_joints"])
            {
                sequence(ej, "robot.group.extra_joints");
                for (std::size_t i = 0; i < ej.size(); ++i)
                {
                    const std::string k = index("robot.group.extra_joints", i);
                    const std::string name = getString(ej[i], k);
                    if (model.jointsOfUrdfJoint(name).empty())
                        fail(k,
                             "robot '" + model.name() + "' has no joint '" + name + "' (joints: " + jointNames(model) +
                                 ")",
                             ej[i]);
                    c.extraJoints.push_back(name);
                }
            }
            return c;
        }

        Eigen::VectorXd Reader::readFixed(const YAML::Node &g, const RobotModel &model,
                                          std::vector<std::pair<int, std::string>> &fixedVars)
        {
            Eigen::VectorXd fixed = model.defaultConfiguration();
            const YAML::Node fx = g["fixed"];
            if (!fx)
                return fixed;
            if (!fx.IsMap())
                fail("robot.group.fixed", "expected a map {joint name: value}, got " + describe(fx), fx);
            for (auto it = fx.begin(); it != fx.end(); ++it)
            {
                const std::string name = it->first.Scalar();
                const std::string k = "robot.group.fixed." + name;
                record(k, it->second);
                const int j = model.findJoint(name);
                if (j < 0)
                    fail(k,
                         "robot '" + model.name() + "' has no joint '" + name + "' (joints: " + jointNames(model) + ")",
                         it->first);
                const Joint &joint = model.joints()[static_cast<std::size_t>(j)];
                if (joint.variable < 0)
                    fail(k, "joint '" + name + "' has no degree of freedom of its own (fixed or mimic joint)",
                         it->first);
                if (model.jointsOfUrdfJoint(joint.urdfName).size() > 1 && joint.name != name)
                    fail(k, "joint '" + name + "' has several degrees of freedom; fix its parts by name", it->first);
                const double v = getDouble(it->second, k);
                const Variable &var = model.variables()[static_cast<std::size_t>(joint.variable)];
                if (var.bounded && (v < var.lower - 1e-9 || v > var.upper + 1e-9))
                    fail(k,
                         "value " + num(v) + " is outside the limits [" + num(var.lower) + ", " + num(var.upper) +
                             "] of joint '" + name + "'",
                         it->second);
                fixed[joint.variable] = v;
                fixedVars.emplace_back(joint.variable, k);
            }
            return fixed;
        }

        void Reader::readRobot(const YAML::Node &n, ManipulationProblem &pb)
        {
            checkMap(n, "robot",
                     {"urdf", "srdf", "base_pose", "tools", "ignore_collisions", "joint_limits", "group", "gripper"});
            RobotModel::ConstPtr model = readRobotModel(n);
            pb.robot = model;
            const Pose rootPose = n["base_pose"] ? getPose(n["base_pose"], "robot.base_pose") : Pose::Identity();
            const YAML::Node g = require(n, "robot", "group");
            const PlanningGroup::Chain chain = readChain(g, *model);
            std::vector<std::pair<int, std::string>> fixedVars;  // variable, key
            const Eigen::VectorXd fixed = readFixed(g, *model, fixedVars);

            Pose tipOffset = Pose::Identity();
            std::vector<std::string> gripperLinks;
            if (const YAML::Node gr = n["gripper"])
            {
                checkMap(gr, "robot.gripper", {"offset", "links"});
                if (gr["offset"])
                    tipOffset = getPose(gr["offset"], "robot.gripper.offset");
                if (const YAML::Node gl = gr["links"])
                {
                    sequence(gl, "robot.gripper.links", false);
                    for (std::size_t i = 0; i < gl.size(); ++i)
                        gripperLinks.push_back(linkName(*model, gl[i], index("robot.gripper.links", i)));
                }
            }

            try
            {
                pb.group = std::make_shared<PlanningGroup>(model, chain.baseLink, chain.tipLink, chain.extraJoints,
                                                           fixed, rootPose, tipOffset, gripperLinks);
            }
            catch (const InputError &)
            {
                throw;
            }
            catch (const Exception &e)
            {
                fail("robot.group", e.what(), lineFor("robot.group"));
            }
            for (const auto &fv : fixedVars)
            {
                const auto &vars = pb.group->variables();
                if (std::find(vars.begin(), vars.end(), fv.first) != vars.end())
                    fail(fv.second, "joint is part of the planning group; only other joints can be fixed",
                         lineFor(fv.second));
            }
        }

        std::vector<CollisionGeometry> Reader::readShapes(const YAML::Node &n, const std::string &key,
                                                          const std::string &owner)
        {
            sequence(n, key, false);
            std::vector<CollisionGeometry> out;
            for (std::size_t i = 0; i < n.size(); ++i)
            {
                const std::string k = index(key, i);
                const YAML::Node s = n[i];
                checkMap(s, k, {"box", "sphere", "cylinder", "mesh", "origin"});
                int kinds = 0;
                for (const char *t : {"box", "sphere", "cylinder", "mesh"})
                    kinds += s[t] ? 1 : 0;
                if (kinds != 1)
                    fail(k, "expected exactly one of box, sphere, cylinder, mesh, got " + std::to_string(kinds), s);
                CollisionGeometry geom;
                geom.label = owner + " shape " + std::to_string(i);
                if (s["origin"])
                    geom.origin = getPose(s["origin"], child(k, "origin"));
                if (s["box"])
                {
                    const auto v = getNumbers(s["box"], child(k, "box"), 3, "[size_x, size_y, size_z]");
                    for (std::size_t a = 0; a < 3; ++a)
                        if (v[a] <= 0.0)
                            fail(index(child(k, "box"), a), "expected a side length > 0, got " + num(v[a]), s["box"]);
                    geom.shape = Shape::box(Eigen::Vector3d(v[0], v[1], v[2]));
                }
                else if (s["sphere"])
                    geom.shape = Shape::sphere(getPositive(s["sphere"], child(k, "sphere")));
                else if (s["cylinder"])
                {
                    const YAML::Node c = s["cylinder"];
                    const std::string ck = child(k, "cylinder");
                    checkMap(c, ck, {"radius", "length"});
                    const double r = getPositive(require(c, ck, "radius"), child(ck, "radius"));
                    const double l = getPositive(require(c, ck, "length"), child(ck, "length"));
                    geom.shape = Shape::cylinder(r, l);
                }
                else
                {
                    const YAML::Node m = s["mesh"];
                    const std::string mk = child(k, "mesh");
                    checkMap(m, mk, {"file", "scale"});
                    const std::string path = resolveFile(require(m, mk, "file"), child(mk, "file"));
                    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
                    if (m["scale"])
                    {
                        scale = getVector3(m["scale"], child(mk, "scale"));
                        for (int a = 0; a < 3; ++a)
                            if (scale[a] == 0.0)
                                fail(child(mk, "scale"), "expected non-zero scale factors", m["scale"]);
                    }
                    try
                    {
                        geom.shape = Shape::fromMesh(loadMesh(path, scale));
                    }
                    catch (const Exception &e)
                    {
                        fail(child(mk, "file"), e.what(), m["file"]);
                    }
                }
                out.push_back(std::move(geom));
            }
            return out;
        }

        RigidBody Reader::readBody(const YAML::Node &n, const std::string &key, bool withPose, Pose *pose)
        {
            if (withPose)
                checkMap(n, key, {"name", "urdf", "shapes", "pose"});
            else
                checkMap(n, key, {"name", "urdf", "shapes"});
            const std::string name = getString(require(n, key, "name"), child(key, "name"));
            if ((n["urdf"] ? 1 : 0) + (n["shapes"] ? 1 : 0) != 1)
                fail(key, "expected exactly one of 'urdf' or 'shapes'", n);
            RigidBody body;
            if (n["urdf"])
            {
                const std::string urdf = resolveFile(n["urdf"], child(key, "urdf"));
                body = loadRigidBodyUrdf(urdf, resolver_);
                if (body.geometries.empty())
                    fail(child(key, "urdf"), "URDF " + urdf + " has no collision geometry", n["urdf"]);
            }
            else
                body.geometries = readShapes(n["shapes"], child(key, "shapes"), key + " '" + name + "'");
            body.name = name;
            if (pose != nullptr)
                *pose = n["pose"] ? getPose(n["pose"], child(key, "pose")) : Pose::Identity();
            return body;
        }

        void Reader::readGrasps(const YAML::Node &n, ManipulationProblem &pb)
        {
            sequence(n, "grasps", false);
            for (std::size_t i = 0; i < n.size(); ++i)
            {
                const std::string k = index("grasps", i);
                const YAML::Node g = n[i];
                checkMap(g, k, {"name", "base", "params", "approach", "retreat"});
                GraspClass gc;
                gc.name = uniqueName(g, k, pb.grasps, "grasp class");
                if (g["base"])
                    gc.base = getPose(g["base"], child(k, "base"));
                if (const YAML::Node ps = g["params"])
                {
                    const std::string pk = child(k, "params");
                    sequence(ps, pk);
                    for (std::size_t j = 0; j < ps.size(); ++j)
                    {
                        const std::string jk = index(pk, j);
                        const YAML::Node p = ps[j];
                        checkMap(p, jk, {"name", "translate", "rotate", "interval"});
                        GraspParameter gp;
                        gp.name = getString(require(p, jk, "name"), child(jk, "name"));
                        if ((p["translate"] ? 1 : 0) + (p["rotate"] ? 1 : 0) != 1)
                            fail(jk, "expected exactly one of 'translate: x|y|z' or 'rotate: x|y|z'", p);
                        if (p["translate"])
                        {
                            gp.kind = GraspParameter::Kind::Translation;
                            gp.axis = getAxis(p["translate"], child(jk, "translate"));
                        }
                        else
                        {
                            gp.kind = GraspParameter::Kind::Rotation;
                            gp.axis = getAxis(p["rotate"], child(jk, "rotate"));
                        }
                        const auto iv = getInterval(require(p, jk, "interval"), child(jk, "interval"));
                        gp.lower = iv.first;
                        gp.upper = iv.second;
                        gc.params.push_back(gp);
                    }
                }
                if (g["approach"])
                    gc.approach = readGripperLine(g["approach"], child(k, "approach"));
                if (g["retreat"])
                    gc.retreat = readGripperLine(g["retreat"], child(k, "retreat"));
                pb.grasps.push_back(std::move(gc));
            }
        }

        GripperLine Reader::readGripperLine(const YAML::Node &n, const std::string &key)
        {
            // zero directions, negative distances and min > max are rejected by finalize(), with this line
            checkMap(n, key, {"direction", "min", "max"});
            GripperLine line;
            line.direction = getVector3(require(n, key, "direction"), child(key, "direction"));
            line.minDistance = getDouble(require(n, key, "min"), child(key, "min"));
            line.maxDistance = getDouble(require(n, key, "max"), child(key, "max"));
            return line;
        }

        void Reader::readPlacements(const YAML::Node &n, ManipulationProblem &pb)
        {
            sequence(n, "placements", false);
            for (std::size_t i = 0; i < n.size(); ++i)
            {
                const std::string k = index("placements", i);
                const YAML::Node p = n[i];
                checkMap(p, k, {"name", "support", "stable", "x", "y", "theta", "clearance", "support_body", "lift"});
                PlacementRegion r;
                r.name = uniqueName(p, k, pb.placements, "placement region");
                if (p["support"])
                    r.support = getPose(p["support"], child(k, "support"));
                if (p["stable"])
                    r.stable = getPose(p["stable"], child(k, "stable"));
                std::tie(r.xMin, r.xMax) = getInterval(require(p, k, "x"), child(k, "x"));
                std::tie(r.yMin, r.yMax) = getInterval(require(p, k, "y"), child(k, "y"));
                std::tie(r.thetaMin, r.thetaMax) = getInterval(require(p, k, "theta"), child(k, "theta"));
                if (p["clearance"])
                {
                    r.clearance = getDouble(p["clearance"], child(k, "clearance"));
                    if (r.clearance < 0.0)
                        fail(child(k, "clearance"), "expected a height >= 0 (m), got " + num(r.clearance),
                             p["clearance"]);
                }
                if (p["support_body"])
                    r.supportBody = getString(p["support_body"], child(k, "support_body"));
                if (const YAML::Node l = p["lift"])
                {
                    // zero directions and negative distances are rejected by finalize(), with this line
                    const std::string lk = child(k, "lift");
                    checkMap(l, lk, {"direction", "distance"});
                    if (l["direction"])
                        r.liftDirection = getVector3(l["direction"], child(lk, "direction"));
                    if (l["distance"])
                        r.liftDistance = getDouble(l["distance"], child(lk, "distance"));
                }
                pb.placements.push_back(r);
            }
        }

        ProblemState Reader::readState(const YAML::Node &n, const std::string &key, const ManipulationProblem &pb)
        {
            checkMap(n, key, {"robot", "object"});
            ProblemState s;
            const YAML::Node rn = require(n, key, "robot");
            const auto q = getNumbers(rn, child(key, "robot"), 0, "a list of joint values");
            s.robot = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
            const std::string ok = child(key, "object");
            const YAML::Node on = require(n, key, "object");
            checkMap(on, ok, {"region", "x", "y", "theta"});
            const YAML::Node regionNode = require(on, ok, "region");
            const std::string region = getString(regionNode, child(ok, "region"));
            std::vector<std::string> names;
            for (std::size_t i = 0; i < pb.placements.size(); ++i)
            {
                names.push_back(pb.placements[i].name);
                if (pb.placements[i].name == region)
                    s.object.region = static_cast<int>(i);
            }
            if (s.object.region < 0)
                fail(child(ok, "region"),
                     "unknown placement region '" + region + "' (regions: " + joinNames(names) + ")", regionNode);
            s.object.x = getDouble(require(on, ok, "x"), child(ok, "x"));
            s.object.y = getDouble(require(on, ok, "y"), child(ok, "y"));
            s.object.theta = getDouble(require(on, ok, "theta"), child(ok, "theta"));
            return s;
        }

        void Reader::readPlanner(const YAML::Node &n, ManipulationProblem &pb)
        {
            checkMap(n, "planner", {"time_limit", "seed", "params", "collision"});
            if (n["time_limit"])
                pb.timeLimit = getPositive(n["time_limit"], "planner.time_limit");
            if (n["seed"])
                pb.seed = getUnsigned(n["seed"], "planner.seed");
            if (const YAML::Node ps = n["params"])
            {
                if (!ps.IsMap())
                    fail("planner.params", "expected a map {parameter name: value}, got " + describe(ps), ps);
                for (auto it = ps.begin(); it != ps.end(); ++it)
                {
                    const std::string name = it->first.Scalar();
                    const std::string k = "planner.params." + name;
                    if (!it->second.IsScalar())
                        fail(k, "expected a scalar value, got " + describe(it->second), it->second);
                    if (pb.plannerParams.count(name) != 0)
                        fail(k, "duplicate key '" + name + "'", it->first);
                    pb.plannerParams[name] = it->second.Scalar();
                    record(k, it->second);
                }
            }
            if (const YAML::Node c = n["collision"])
            {
                checkMap(c, "planner.collision", {"robot_meshes"});
                if (const YAML::Node rm = c["robot_meshes"])
                {
                    const std::string v = rm.IsScalar() ? rm.Scalar() : "";
                    if (v == "convex_hull")
                        pb.collisionOptions.robotMeshesAsConvexHulls = true;
                    else if (v == "mesh")
                        pb.collisionOptions.robotMeshesAsConvexHulls = false;
                    else
                        fail("planner.collision.robot_meshes", "expected convex_hull or mesh, got " + describe(rm), rm);
                }
            }
        }

        ManipulationProblem::Ptr Reader::read()
        {
            std::error_code ec;
            if (!fs::is_regular_file(file_, ec))
                throw InputError(file_, "", "problem file not found");
            YAML::Node loaded;
            try
            {
                loaded = YAML::LoadFile(file_);
            }
            catch (const YAML::ParserException &e)
            {
                throw InputError(file_, "", "malformed YAML: " + e.msg, e.mark.is_null() ? 0 : e.mark.line + 1);
            }
            catch (const YAML::BadFile &)
            {
                throw InputError(file_, "", "cannot read the file");
            }
            const YAML::Node &root = loaded;
            checkMap(root, "",
                     {"name", "resource_paths", "packages", "robot", "object", "scene", "grasps", "placements", "start",
                      "goal", "planner"});

            auto pb = std::make_shared<ManipulationProblem>();
            pb->sourceFile = file_;
            pb->name = getString(require(root, "", "name"), "name");
            readResources(root);
            readRobot(require(root, "", "robot"), *pb);

            pb->object = std::make_shared<RigidBody>(readBody(require(root, "", "object"), "object", false, nullptr));

            auto scene = std::make_shared<Scene>();
            if (const YAML::Node sc = root["scene"])
            {
                sequence(sc, "scene");
                for (std::size_t i = 0; i < sc.size(); ++i)
                {
                    SceneBody sb;
                    sb.body = readBody(sc[i], index("scene", i), true, &sb.pose);
                    for (const auto &other : scene->bodies)
                        if (other.body.name == sb.body.name)
                            fail(index("scene", i) + ".name", "duplicate scene body name '" + sb.body.name + "'",
                                 sc[i]["name"]);
                    scene->bodies.push_back(std::move(sb));
                }
            }
            pb->scene = scene;

            readGrasps(require(root, "", "grasps"), *pb);
            readPlacements(require(root, "", "placements"), *pb);
            pb->start = readState(require(root, "", "start"), "start", *pb);
            pb->goal = readState(require(root, "", "goal"), "goal", *pb);
            if (const YAML::Node pl = root["planner"])
                readPlanner(pl, *pb);

            try
            {
                pb->finalize();
            }
            catch (const InputError &e)
            {
                // finalize() knows the key but not the line: add it.
                if (e.file() == file_ && e.line() == 0)
                    throw InputError(file_, e.key(), e.message(), lineFor(e.key()));
                throw;
            }
            return pb;
        }
    }  // namespace

    ManipulationProblem::Ptr loadProblem(const std::string &yamlPath)
    {
        try
        {
            return Reader(yamlPath).read();
        }
        catch (const YAML::Exception &e)
        {
            // Every access is checked before it is made; this is a safety net, not a path the tests know of.
            throw InputError(yamlPath, "", "unexpected YAML structure: " + e.msg,
                             e.mark.is_null() ? 0 : e.mark.line + 1);
        }
    }
}  // namespace ompl_manip
