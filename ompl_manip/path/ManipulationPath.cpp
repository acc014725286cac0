// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/path/ManipulationPath.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/TextFile.h"

namespace ompl_manip
{
    namespace
    {
        using Json = nlohmann::ordered_json;

        const char *const FORMAT_NAME = "ompl_manip.path";
        const int FORMAT_VERSION = 1;
        /** Tolerance (m, rad) between the redundant poses of a file and the poses recomputed from its parameters. */
        const double DERIVED_POSE_TOLERANCE = 1e-6;

        std::string num(double v)
        {
            return formatNumber(v, 10);
        }

        std::string index(const std::string &path, std::size_t i)
        {
            return path + "[" + std::to_string(i) + "]";
        }

        std::string member(const std::string &path, const std::string &key)
        {
            return path.empty() ? key : path + "." + key;
        }

        Json poseToJson(const Pose &p)
        {
            Eigen::Quaterniond q(p.rotation());
            q.normalize();
            if (q.w() < 0.0)
                q.coeffs() = -q.coeffs();
            Json j;
            j["xyz"] = {p.translation().x(), p.translation().y(), p.translation().z()};
            j["quat_wxyz"] = {q.w(), q.x(), q.y(), q.z()};
            return j;
        }

        /** Indented JSON with arrays of numbers/strings on one line (a waypoint per line). */
        void prettyPrint(const Json &j, std::ostringstream &out, int indent)
        {
            const std::string pad(static_cast<std::size_t>(2 * (indent + 1)), ' ');
            const std::string close(static_cast<std::size_t>(2 * indent), ' ');
            if (j.is_object() && !j.empty())
            {
                out << "{\n";
                std::size_t k = 0;
                for (const auto &item : j.items())
                {
                    out << pad << Json(item.key()).dump() << ": ";
                    prettyPrint(item.value(), out, indent + 1);
                    out << (++k < j.size() ? ",\n" : "\n");
                }
                out << close << "}";
            }
            else if (j.is_array() && !j.empty() &&
                     std::any_of(j.begin(), j.end(), [](const Json &e) { return e.is_structured(); }))
            {
                out << "[\n";
                for (std::size_t k = 0; k < j.size(); ++k)
                {
                    out << pad;
                    prettyPrint(j[k], out, indent + 1);
                    out << (k + 1 < j.size() ? ",\n" : "\n");
                }
                out << close << "]";
            }
            else if (j.is_array())
            {
                out << "[";
                for (std::size_t k = 0; k < j.size(); ++k)
                    out << (k > 0 ? ", " : "") << j[k].dump();
                out << "]";
            }
            else
                out << j.dump();
        }

        /** What a JSON value is, for "expected X, got Y" messages. */
        std::string describe(const Json &j)
        {
            std::string d = j.dump();
            if (d.size() > 60)
                d = d.substr(0, 57) + "...";
            switch (j.type())
            {
                case Json::value_t::object:
                    return "an object";
                case Json::value_t::array:
                    return "an array of " + std::to_string(j.size()) + " elements";
                case Json::value_t::string:
                    return "the string " + d;
                case Json::value_t::boolean:
                    return "the boolean " + d;
                case Json::value_t::null:
                    return "null";
                default:
                    return d;
            }
        }

        /** Checked access to a parsed path file: every failure is an InputError naming the file and the key path. */
        class Reader
        {
        public:
            explicit Reader(std::string file) : file_(std::move(file))
            {
            }

            [[noreturn]] void fail(const std::string &key, const std::string &message) const
            {
                throw InputError(file_, key, message);
            }

            /** Checks \e j is an object holding every key of \e required and nothing outside required + optional. */
            void object(const Json &j, const std::string &path, const std::vector<std::string> &required,
                        const std::vector<std::string> &optional = {}) const
            {
                if (!j.is_object())
                    fail(path, "expected an object, got " + describe(j));
                std::set<std::string> allowed(required.begin(), required.end());
                allowed.insert(optional.begin(), optional.end());
                for (const auto &item : j.items())
                    if (allowed.count(item.key()) == 0)
                        fail(member(path, item.key()), "unknown key (allowed keys: " + joinNames(allowed) + ")");
                for (const auto &r : required)
                    if (!j.contains(r))
                        fail(member(path, r), "missing required key");
            }

            double number(const Json &j, const std::string &path) const
            {
                if (!j.is_number())
                    fail(path, "expected a finite number, got " + describe(j));
                const double v = j.get<double>();
                if (!std::isfinite(v))
                    fail(path, "expected a finite number, got " + num(v));
                return v;
            }

            long integer(const Json &j, const std::string &path) const
            {
                if (!j.is_number_integer())
                    fail(path, "expected an integer, got " + describe(j));
                if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(LONG_MAX))
                    fail(path, "expected an integer up to " + std::to_string(LONG_MAX) + ", got " + j.dump());
                return j.get<long>();
            }

            std::string string(const Json &j, const std::string &path) const
            {
                if (!j.is_string())
                    fail(path, "expected a string, got " + describe(j));
                return j.get<std::string>();
            }

            const Json &array(const Json &j, const std::string &path) const
            {
                if (!j.is_array())
                    fail(path, "expected an array, got " + describe(j));
                return j;
            }

            Eigen::VectorXd vector(const Json &j, const std::string &path, std::size_t size,
                                   const std::string &what) const
            {
                array(j, path);
                if (j.size() != size)
                    fail(path, "expected " + std::to_string(size) + " " + what + ", got " + std::to_string(j.size()));
                Eigen::VectorXd v(static_cast<Eigen::Index>(size));
                for (std::size_t i = 0; i < size; ++i)
                    v[static_cast<Eigen::Index>(i)] = number(j[i], index(path, i));
                return v;
            }

            Pose pose(const Json &j, const std::string &path) const
            {
                object(j, path, {"xyz", "quat_wxyz"});
                const Eigen::VectorXd xyz = vector(j["xyz"], member(path, "xyz"), 3, "coordinates (x, y, z)");
                const Eigen::VectorXd q = vector(j["quat_wxyz"], member(path, "quat_wxyz"), 4, "values (w, x, y, z)");
                if (std::abs(q.norm() - 1.0) > 1e-6)
                    fail(member(path, "quat_wxyz"), "expected a unit quaternion, got norm " + num(q.norm()));
                return poseFromXyzQuat(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]),
                                       Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
            }

            /** Checks that \e stored (from the file) equals \e computed (from the file's parameters). */
            void samePose(const Pose &stored, const Pose &computed, const std::string &path,
                          const std::string &what) const
            {
                double dt = 0.0, da = 0.0;
                poseDistance(stored, computed, dt, da);
                if (dt > DERIVED_POSE_TOLERANCE || da > DERIVED_POSE_TOLERANCE)
                    fail(path, "does not match " + what + ": expected " + toString(computed) + ", got " +
                                   toString(stored) + " (differs by " + num(dt) + " m, " + num(da) + " rad)");
            }

        private:
            std::string file_;
        };

        void requireProblem(const ManipulationProblem &problem, const char *fn)
        {
            if (!problem.robot || !problem.group)
                throw Exception(std::string(fn) + ": the problem has no robot or planning group");
        }

        /** The optional "role" of a segment of \e kind (docs/path-format.md). */
        PathSegment::Role readRole(const Reader &r, const Json &j, const std::string &path, PathSegment::Kind kind)
        {
            const std::string name = r.string(j, path);
            PathSegment::Role role = PathSegment::Role::Free;
            if (!roleFromName(name, role))
                r.fail(path,
                       "expected \"free\", \"approach\", \"retreat\", \"lift\" or \"set_down\", got \"" + name + "\"");
            if (roleKind(role, kind) != kind)
                r.fail(path, "a " + std::string(kind == PathSegment::Kind::Transit ? "transit" : "transfer") +
                                 " cannot be a" + (role == PathSegment::Role::Approach ? "n " : " ") + roleName(role) +
                                 " (approach and retreat are transits, lift and set_down transfers)");
            return role;
        }

        Json segmentToJson(const ManipulationProblem &problem, const PathSegment &seg, std::size_t s)
        {
            const std::string where = "path segment " + std::to_string(s);
            const std::size_t n = problem.group->dimension();
            if (roleKind(seg.role, seg.kind) != seg.kind)
                throw Exception(where + ": a " + (seg.kind == PathSegment::Kind::Transit ? "transit" : "transfer") +
                                " cannot have the role '" + roleName(seg.role) + "'");
            Json j;
            if (seg.kind == PathSegment::Kind::Transit)
            {
                const Placement &p = seg.placement;
                if (p.region < 0 || static_cast<std::size_t>(p.region) >= problem.placements.size())
                    throw Exception(where + ": placement region index " + std::to_string(p.region) +
                                    " out of range (problem has " + std::to_string(problem.placements.size()) +
                                    " regions)");
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
                    throw Exception(where + ": placement (x, y, theta) is not finite");
                j["kind"] = "transit";
                j["role"] = roleName(seg.role);
                Json pl;
                pl["region"] = problem.placements[static_cast<std::size_t>(p.region)].name;
                pl["x"] = p.x;
                pl["y"] = p.y;
                pl["theta"] = p.theta;
                j["placement"] = pl;
                j["object_pose"] = poseToJson(problem.objectPose(p));
            }
            else
            {
                const Grasp &g = seg.grasp;
                if (g.graspClass < 0 || static_cast<std::size_t>(g.graspClass) >= problem.grasps.size())
                    throw Exception(where + ": grasp class index " + std::to_string(g.graspClass) +
                                    " out of range (problem has " + std::to_string(problem.grasps.size()) +
                                    " grasp classes)");
                const GraspClass &gc = problem.grasps[static_cast<std::size_t>(g.graspClass)];
                if (static_cast<std::size_t>(g.params.size()) != gc.dimension())
                    throw Exception(where + ": grasp has " + std::to_string(g.params.size()) + " parameters, class '" +
                                    gc.name + "' has " + std::to_string(gc.dimension()));
                if (!g.params.allFinite())
                    throw Exception(where + ": grasp parameters are not finite");
                j["kind"] = "transfer";
                j["role"] = roleName(seg.role);
                Json gr;
                gr["class"] = gc.name;
                Json params = Json::object();
                for (std::size_t k = 0; k < gc.dimension(); ++k)
                    params[gc.params[k].name] = g.params[static_cast<Eigen::Index>(k)];
                gr["params"] = params;
                j["grasp"] = gr;
                j["gripper_in_object"] = poseToJson(problem.gripperInObject(g));
            }
            Json wps = Json::array();
            for (std::size_t i = 0; i < seg.waypoints.size(); ++i)
            {
                const Eigen::VectorXd &q = seg.waypoints[i];
                if (static_cast<std::size_t>(q.size()) != n)
                    throw Exception(where + " waypoint " + std::to_string(i) + ": " + std::to_string(q.size()) +
                                    " values, the group has " + std::to_string(n) + " joints");
                if (!q.allFinite())
                    throw Exception(where + " waypoint " + std::to_string(i) + ": values are not finite");
                wps.push_back(std::vector<double>(q.data(), q.data() + q.size()));
            }
            j["waypoints"] = wps;
            return j;
        }
    }  // namespace

    const char *roleName(PathSegment::Role role)
    {
        switch (role)
        {
            case PathSegment::Role::Approach:
                return "approach";
            case PathSegment::Role::Retreat:
                return "retreat";
            case PathSegment::Role::Lift:
                return "lift";
            case PathSegment::Role::SetDown:
                return "set_down";
            case PathSegment::Role::Free:
                break;
        }
        return "free";
    }

    bool roleFromName(const std::string &name, PathSegment::Role &role)
    {
        for (PathSegment::Role r : {PathSegment::Role::Free, PathSegment::Role::Approach, PathSegment::Role::Retreat,
                                    PathSegment::Role::Lift, PathSegment::Role::SetDown})
            if (name == roleName(r))
            {
                role = r;
                return true;
            }
        return false;
    }

    PathSegment::Kind roleKind(PathSegment::Role role, PathSegment::Kind kind)
    {
        if (role == PathSegment::Role::Approach || role == PathSegment::Role::Retreat)
            return PathSegment::Kind::Transit;
        if (role == PathSegment::Role::Lift || role == PathSegment::Role::SetDown)
            return PathSegment::Kind::Transfer;
        return kind;
    }

    double waypointsLength(const std::vector<Eigen::VectorXd> &waypoints)
    {
        double l = 0.0;
        for (std::size_t i = 1; i < waypoints.size(); ++i)
            if (waypoints[i].size() == waypoints[i - 1].size())
                l += (waypoints[i] - waypoints[i - 1]).norm();
        return l;
    }

    double PathSegment::length() const
    {
        return waypointsLength(waypoints);
    }

    unsigned int ManipulationPath::numTransfers() const
    {
        return static_cast<unsigned int>(std::count_if(segments.begin(), segments.end(),
                                                       [](const PathSegment &s)
                                                       { return s.kind == PathSegment::Kind::Transfer; }));
    }

    unsigned int ManipulationPath::numApproachMotions() const
    {
        return static_cast<unsigned int>(std::count_if(
            segments.begin(), segments.end(), [](const PathSegment &s) { return s.role != PathSegment::Role::Free; }));
    }

    unsigned int ManipulationPath::numRegrasps() const
    {
        // Runs of consecutive transfers count as one (the object is never released inside a run).
        unsigned int runs = 0;
        bool inTransfer = false;
        for (const auto &s : segments)
        {
            const bool t = s.kind == PathSegment::Kind::Transfer;
            if (t && !inTransfer)
                ++runs;
            inTransfer = t;
        }
        return runs > 0 ? runs - 1 : 0;
    }

    double ManipulationPath::length() const
    {
        double l = 0.0;
        for (const auto &s : segments)
            l += s.length();
        return l;
    }

    Pose ManipulationPath::objectPoseAt(const ManipulationProblem &problem, KinematicsData &data, std::size_t s,
                                        std::size_t i) const
    {
        if (s >= segments.size() || i >= segments[s].waypoints.size())
            throw Exception("ManipulationPath::objectPoseAt: no waypoint " + std::to_string(i) + " in segment " +
                            std::to_string(s) + " (path has " + std::to_string(segments.size()) + " segments)");
        const PathSegment &seg = segments[s];
        if (seg.kind == PathSegment::Kind::Transit)
            return problem.objectPose(seg.placement);
        requireProblem(problem, "ManipulationPath::objectPoseAt");
        forwardKinematics(*problem.group, seg.waypoints[i], data);
        return gripperPose(*problem.group, data) * problem.gripperInObject(seg.grasp).inverse();
    }

    std::string pathToJson(const ManipulationProblem &problem, const ManipulationPath &path,
                           const PathJsonOptions &options)
    {
        requireProblem(problem, "pathToJson");
        Json j;
        j["format"] = FORMAT_NAME;
        j["version"] = FORMAT_VERSION;
        j["problem"] = {{"name", problem.name}, {"file", problem.sourceFile}};
        j["robot"] = {{"name", problem.robot->name()}, {"joints", problem.group->variableNames()}};
        Json segs = Json::array();
        for (std::size_t s = 0; s < path.segments.size(); ++s)
            segs.push_back(segmentToJson(problem, path.segments[s], s));
        j["segments"] = segs;
        Json info = Json::object();
        for (const auto &kv : path.info)
            info[kv.first] = kv.second;
        j["info"] = info;
        if (options.timing)
        {
            Json timing = Json::object();
            for (const auto &kv : path.timing)
            {
                if (!std::isfinite(kv.second))
                    throw Exception("pathToJson: timing '" + kv.first + "' is not finite");
                timing[kv.first] = kv.second;
            }
            j["timing"] = timing;
        }
        Json summary;
        summary["segments"] = path.segments.size();
        summary["transits"] = path.segments.size() - path.numTransfers();
        summary["transfers"] = path.numTransfers();
        summary["regrasps"] = path.numRegrasps();
        summary["length"] = path.length();
        j["summary"] = summary;
        std::ostringstream out;
        prettyPrint(j, out, 0);
        out << "\n";
        return out.str();
    }

    void writePathJson(const ManipulationProblem &problem, const ManipulationPath &path, const std::string &file,
                       const PathJsonOptions &options)
    {
        writeTextFile(file, pathToJson(problem, path, options));
    }

    namespace
    {
        /** JSON text -> document, as nlohmann parses it but with two more rules checked while parsing (by its parser
            callback, which sees every key and every start and end of an array or object): no key twice in one
            object, and no nesting deeper than MAX_PATH_JSON_DEPTH. Knows the key path of the current value. */
        class ParseGuard
        {
        public:
            explicit ParseGuard(std::string file) : file_(std::move(file))
            {
            }

            bool operator()(int /*depth*/, Json::parse_event_t event, Json &parsed)
            {
                switch (event)
                {
                    case Json::parse_event_t::object_start:
                    case Json::parse_event_t::array_start:
                        if (frames_.size() >= static_cast<std::size_t>(MAX_PATH_JSON_DEPTH))
                            throw InputError(file_, childPath(),
                                             "arrays and objects nested deeper than " +
                                                 std::to_string(MAX_PATH_JSON_DEPTH) +
                                                 " levels (a path file needs 5): not a path file");
                        frames_.push_back({event == Json::parse_event_t::array_start, childPath(), 0, "", {}});
                        break;
                    case Json::parse_event_t::key:
                    {
                        Frame &f = frames_.back();
                        f.key = parsed.get<std::string>();
                        if (!f.keys.insert(f.key).second)
                            throw InputError(file_, member(f.path, f.key),
                                             "duplicate key (each key may appear once in an object)");
                        break;
                    }
                    case Json::parse_event_t::object_end:
                    case Json::parse_event_t::array_end:
                        frames_.pop_back();
                        nextElement();
                        break;
                    case Json::parse_event_t::value:
                        nextElement();
                        break;
                }
                return true;
            }

        private:
            struct Frame
            {
                bool array;
                std::string path;
                std::size_t next;  // array: index of the next element
                std::string key;   // object: the current key
                std::set<std::string> keys;
            };

            std::string childPath() const
            {
                if (frames_.empty())
                    return "";
                const Frame &f = frames_.back();
                return f.array ? index(f.path, f.next) : member(f.path, f.key);
            }

            void nextElement()
            {
                if (!frames_.empty() && frames_.back().array)
                    ++frames_.back().next;
            }

            std::string file_;
            std::vector<Frame> frames_;
        };

        /** nlohmann's message without its "[json.exception.parse_error.101] " prefix. */
        std::string jsonMessage(const Json::exception &e)
        {
            std::string what = e.what();
            const auto pos = what.find("] ");
            return pos != std::string::npos ? what.substr(pos + 2) : what;
        }

        Json parseDocument(const std::string &text, const std::string &file)
        {
            try
            {
                return Json::parse(text, ParseGuard(file));
            }
            catch (const Json::parse_error &e)
            {
                const std::size_t byte = std::min<std::size_t>(e.byte, text.size());
                const int line =
                    1 + static_cast<int>(
                            std::count(text.begin(), text.begin() + static_cast<long>(byte > 0 ? byte - 1 : 0), '\n'));
                throw InputError(file, "", "expected a JSON document: " + jsonMessage(e), line);
            }
            catch (const Json::exception &e)
            {
                // e.g. out_of_range.406 "number overflow parsing '1e999'"
                throw InputError(file, "", "expected a JSON document of finite numbers: " + jsonMessage(e));
            }
        }

        /** format, version, problem and robot; returns the group's joint names. */
        std::vector<std::string> readHeader(const Reader &r, const Json &root, const ManipulationProblem &problem)
        {
            r.object(root, "", {"format", "version", "problem", "robot", "segments", "summary"}, {"info", "timing"});
            const std::string format = r.string(root["format"], "format");
            if (format != FORMAT_NAME)
                r.fail("format", std::string("expected \"") + FORMAT_NAME + "\", got \"" + format + "\"");
            const long version = r.integer(root["version"], "version");
            if (version != FORMAT_VERSION)
                r.fail("version", "expected " + std::to_string(FORMAT_VERSION) +
                                      " (the only version this reader knows), got " + std::to_string(version));

            const Json &jp = root["problem"];
            r.object(jp, "problem", {"name", "file"});
            const std::string problemName = r.string(jp["name"], "problem.name");
            if (problemName != problem.name)
                r.fail("problem.name",
                       "expected '" + problem.name + "' (the problem given), got '" + problemName + "'");
            r.string(jp["file"], "problem.file");

            const Json &jr = root["robot"];
            r.object(jr, "robot", {"name", "joints"});
            const std::string robotName = r.string(jr["name"], "robot.name");
            if (robotName != problem.robot->name())
                r.fail("robot.name", "expected '" + problem.robot->name() + "', got '" + robotName + "'");
            const std::vector<std::string> names = problem.group->variableNames();
            r.array(jr["joints"], "robot.joints");
            std::vector<std::string> fileNames;
            for (std::size_t i = 0; i < jr["joints"].size(); ++i)
                fileNames.push_back(r.string(jr["joints"][i], index("robot.joints", i)));
            if (fileNames != names)
                r.fail("robot.joints",
                       "expected the group joints [" + joinNames(names) + "], got [" + joinNames(fileNames) + "]");
            return names;
        }

        /** Index of the element of \e items (placement regions, grasp classes) named \e name, the first if several;
            fails naming the known ones. */
        template <typename Items>
        int indexByName(const Reader &r, const Items &items, const std::string &name, const std::string &key,
                        const std::string &what, const ManipulationProblem &problem)
        {
            std::vector<std::string> names;
            for (const auto &item : items)
                names.push_back(item.name);
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end())
                r.fail(key, "expected a " + what + " of problem '" + problem.name + "' (" + joinNames(names) +
                                "), got '" + name + "'");
            return static_cast<int>(it - names.begin());
        }

        void readTransit(const Reader &r, const Json &js, const std::string &sp, const ManipulationProblem &problem,
                         PathSegment &seg)
        {
            seg.kind = PathSegment::Kind::Transit;
            r.object(js, sp, {"kind", "placement", "object_pose", "waypoints"}, {"role"});
            const std::string pp = member(sp, "placement");
            const Json &jpl = js["placement"];
            r.object(jpl, pp, {"region", "x", "y", "theta"});
            seg.placement.region = indexByName(r, problem.placements, r.string(jpl["region"], member(pp, "region")),
                                               member(pp, "region"), "placement region", problem);
            seg.placement.x = r.number(jpl["x"], member(pp, "x"));
            seg.placement.y = r.number(jpl["y"], member(pp, "y"));
            seg.placement.theta = r.number(jpl["theta"], member(pp, "theta"));
            const Pose stored = r.pose(js["object_pose"], member(sp, "object_pose"));
            r.samePose(stored, problem.objectPose(seg.placement), member(sp, "object_pose"),
                       "the object pose of the placement");
        }

        void readTransfer(const Reader &r, const Json &js, const std::string &sp, const ManipulationProblem &problem,
                          PathSegment &seg)
        {
            seg.kind = PathSegment::Kind::Transfer;
            r.object(js, sp, {"kind", "grasp", "gripper_in_object", "waypoints"}, {"role"});
            const std::string gp = member(sp, "grasp");
            const Json &jg = js["grasp"];
            r.object(jg, gp, {"class", "params"});
            seg.grasp.graspClass = indexByName(r, problem.grasps, r.string(jg["class"], member(gp, "class")),
                                               member(gp, "class"), "grasp class", problem);
            const GraspClass &gc = problem.grasps[static_cast<std::size_t>(seg.grasp.graspClass)];
            std::vector<std::string> paramNames;
            for (const auto &p : gc.params)
                paramNames.push_back(p.name);
            const std::string pp = member(gp, "params");
            r.object(jg["params"], pp, paramNames);
            seg.grasp.params.resize(static_cast<Eigen::Index>(gc.dimension()));
            for (std::size_t k = 0; k < gc.dimension(); ++k)
                seg.grasp.params[static_cast<Eigen::Index>(k)] =
                    r.number(jg["params"][gc.params[k].name], member(pp, gc.params[k].name));
            const Pose stored = r.pose(js["gripper_in_object"], member(sp, "gripper_in_object"));
            r.samePose(stored, problem.gripperInObject(seg.grasp), member(sp, "gripper_in_object"),
                       "the gripper pose of the grasp in class '" + gc.name + "'");
        }

        PathSegment readSegment(const Reader &r, const Json &js, const std::string &sp,
                                const ManipulationProblem &problem, const std::vector<std::string> &names)
        {
            if (!js.is_object())
                r.fail(sp, "expected an object, got " + describe(js));
            if (!js.contains("kind"))
                r.fail(member(sp, "kind"), "missing required key");
            const std::string kind = r.string(js["kind"], member(sp, "kind"));
            PathSegment seg;
            if (kind == "transit")
                readTransit(r, js, sp, problem, seg);
            else if (kind == "transfer")
                readTransfer(r, js, sp, problem, seg);
            else
                r.fail(member(sp, "kind"), "expected \"transit\" or \"transfer\", got \"" + kind + "\"");
            if (js.contains("role"))
                seg.role = readRole(r, js["role"], member(sp, "role"), seg.kind);

            const std::string wp = member(sp, "waypoints");
            const Json &jw = r.array(js["waypoints"], wp);
            if (jw.empty())
                r.fail(wp, "expected at least one waypoint, got an empty array");
            for (std::size_t i = 0; i < jw.size(); ++i)
                seg.waypoints.push_back(
                    r.vector(jw[i], index(wp, i), names.size(), "joint values (" + joinNames(names) + ")"));
            return seg;
        }

        /** The optional "info" (strings) and "timing" (numbers) objects. */
        void readInfo(const Reader &r, const Json &root, ManipulationPath &path)
        {
            if (root.contains("info"))
            {
                const Json &ji = root["info"];
                if (!ji.is_object())
                    r.fail("info", "expected an object of strings, got " + describe(ji));
                for (const auto &item : ji.items())
                    path.info[item.key()] = r.string(item.value(), member("info", item.key()));
            }
            if (root.contains("timing"))
            {
                const Json &jt = root["timing"];
                if (!jt.is_object())
                    r.fail("timing", "expected an object of numbers (seconds), got " + describe(jt));
                for (const auto &item : jt.items())
                    path.timing[item.key()] = r.number(item.value(), member("timing", item.key()));
            }
        }

        /** "summary" must agree with the segments read. */
        void checkSummary(const Reader &r, const Json &jsum, const ManipulationPath &path)
        {
            r.object(jsum, "summary", {"segments", "transits", "transfers", "regrasps", "length"});
            const auto expectCount = [&](const char *key, std::size_t expected)
            {
                const long got = r.integer(jsum[key], member("summary", key));
                if (got < 0 || static_cast<std::size_t>(got) != expected)
                    r.fail(member("summary", key), "expected " + std::to_string(expected) +
                                                       " (counted in segments), got " + std::to_string(got));
            };
            expectCount("segments", path.segments.size());
            expectCount("transits", path.segments.size() - path.numTransfers());
            expectCount("transfers", path.numTransfers());
            expectCount("regrasps", path.numRegrasps());
            const double length = r.number(jsum["length"], "summary.length");
            const double expectedLength = path.length();
            if (std::abs(length - expectedLength) > 1e-9 * std::max(1.0, expectedLength))
                r.fail("summary.length", "expected " + num(expectedLength) +
                                             " (sum of the joint-space distances between waypoints), got " +
                                             num(length));
        }
    }  // namespace

    ManipulationPath readPathJsonText(const ManipulationProblem &problem, const std::string &text,
                                      const std::string &file)
    {
        requireProblem(problem, "readPathJson");
        const Json root = parseDocument(text, file);
        const Reader r(file);
        const std::vector<std::string> names = readHeader(r, root, problem);
        ManipulationPath path;
        const Json &jsegs = r.array(root["segments"], "segments");
        for (std::size_t s = 0; s < jsegs.size(); ++s)
            path.segments.push_back(readSegment(r, jsegs[s], index("segments", s), problem, names));
        readInfo(r, root, path);
        checkSummary(r, root["summary"], path);
        return path;
    }

    ManipulationPath readPathJson(const ManipulationProblem &problem, const std::string &file)
    {
        requireProblem(problem, "readPathJson");
        return readPathJsonText(problem, readTextFile(file), file);
    }
}  // namespace ompl_manip
