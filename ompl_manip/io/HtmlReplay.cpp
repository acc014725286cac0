// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/io/HtmlReplay.h"

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "ompl_manip/collision/ConvexHull.h"
#include "ompl_manip/io/GraphExport.h"
#include "ompl_manip/io/ViewerAssets.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/TextFile.h"

namespace ompl_manip
{
    namespace
    {
        using nlohmann::json;

        /** \e v rounded to a multiple of \e quantum (a power of ten <= 1), printed shortest by the JSON writer. */
        double roundTo(double v, double quantum)
        {
            const double inverse = std::round(1.0 / quantum);  // an exact integer: the division is correctly rounded
            const double r = std::round(v * inverse) / inverse;
            return r == 0.0 ? 0.0 : r;  // no "-0"
        }

        /** [x, y, z, qx, qy, qz, qw]: positions to 1e-5 m, quaternion to 1e-6. */
        json poseJson(const Pose &p)
        {
            Eigen::Quaterniond q(p.rotation());
            q.normalize();
            const Eigen::Vector3d t = p.translation();
            return json::array({roundTo(t.x(), 1e-5), roundTo(t.y(), 1e-5), roundTo(t.z(), 1e-5), roundTo(q.x(), 1e-6),
                                roundTo(q.y(), 1e-6), roundTo(q.z(), 1e-6), roundTo(q.w(), 1e-6)});
        }

        json vectorJson(const Eigen::Ref<const Eigen::VectorXd> &v)
        {
            json a = json::array();
            for (Eigen::Index i = 0; i < v.size(); ++i)
                a.push_back(roundTo(v[i], 1e-9));
            return a;
        }

        /** Meshes shared between geometries are written once. */
        class MeshTable
        {
        public:
            int add(const TriangleMeshPtr &mesh, bool asHull)
            {
                const auto key = std::make_pair(mesh.get(), asHull);
                auto it = index_.find(key);
                if (it != index_.end())
                    return it->second;
                std::shared_ptr<const TriangleMesh> drawn = mesh;
                bool isHull = false;
                if (asHull)
                {
                    // Exactly what CollisionWorld checks: the hull, or the mesh itself when it spans no volume.
                    auto hull = std::make_shared<TriangleMesh>();
                    if (computeConvexHull(mesh->vertices, *hull))
                    {
                        hull->source = mesh->source;
                        drawn = hull;
                        isHull = true;
                    }
                }
                json vertices = json::array(), triangles = json::array();
                for (const Eigen::Vector3d &v : drawn->vertices)
                    for (int k = 0; k < 3; ++k)
                        vertices.push_back(roundTo(v[k], 1e-6));
                for (const Eigen::Vector3i &t : drawn->triangles)
                    for (int k = 0; k < 3; ++k)
                        triangles.push_back(t[k]);
                const int id = static_cast<int>(meshes_.size());
                meshes_.push_back({{"source", mesh->source},
                                   {"convexHull", isHull},
                                   {"vertices", std::move(vertices)},
                                   {"triangles", std::move(triangles)}});
                index_.emplace(key, id);
                return id;
            }
            json &meshes()
            {
                return meshes_;
            }

        private:
            std::map<std::pair<const TriangleMesh *, bool>, int> index_;
            json meshes_ = json::array();
        };

        json geometryJson(const CollisionGeometry &g, MeshTable &meshes, bool meshAsHull)
        {
            json j = {{"shape", g.shape.typeName()}, {"origin", poseJson(g.origin)}, {"label", g.label}};
            switch (g.shape.type)
            {
                case Shape::Type::Box:
                    j["size"] = {g.shape.size.x(), g.shape.size.y(), g.shape.size.z()};
                    break;
                case Shape::Type::Sphere:
                    j["radius"] = g.shape.radius;
                    break;
                case Shape::Type::Cylinder:
                    j["radius"] = g.shape.radius;
                    j["length"] = g.shape.length;
                    break;
                case Shape::Type::Mesh:
                    if (!g.shape.mesh)
                        throw Exception("writeHtmlReplay: mesh geometry '" + g.label + "' has no mesh");
                    j["mesh"] = meshes.add(g.shape.mesh, meshAsHull);
                    break;
            }
            return j;
        }

        std::string segmentKind(PathSegment::Kind k)
        {
            return k == PathSegment::Kind::Transit ? "transit" : "transfer";
        }

        /** Checks the options and the path against the problem; throws Exception saying what is wrong. */
        void checkInputs(const ManipulationProblem &problem, const ManipulationPath &path, const ReplayOptions &options)
        {
            if (!problem.robot || !problem.group || !problem.object)
                throw Exception("writeHtmlReplay: problem '" + problem.name + "' has no robot, group or object");
            if (!(options.maxStep > 0.0) || !std::isfinite(options.maxStep))
                throw Exception("writeHtmlReplay: ReplayOptions::maxStep must be > 0, got " +
                                std::to_string(options.maxStep));
            if (!(options.samplesPerSecond > 0.0) || !std::isfinite(options.samplesPerSecond))
                throw Exception("writeHtmlReplay: ReplayOptions::samplesPerSecond must be > 0, got " +
                                std::to_string(options.samplesPerSecond));
            if (path.segments.empty())
                throw Exception("writeHtmlReplay: the path has no segment");
            const std::size_t dim = problem.group->dimension();
            for (std::size_t s = 0; s < path.segments.size(); ++s)
            {
                const PathSegment &seg = path.segments[s];
                const std::string where = "writeHtmlReplay: segment " + std::to_string(s);
                if (seg.waypoints.empty())
                    throw Exception(where + " has no waypoint");
                for (std::size_t i = 0; i < seg.waypoints.size(); ++i)
                {
                    const Eigen::VectorXd &q = seg.waypoints[i];
                    if (static_cast<std::size_t>(q.size()) != dim)
                        throw Exception(where + " waypoint " + std::to_string(i) + " has " + std::to_string(q.size()) +
                                        " values, group of robot '" + problem.robot->name() + "' has " +
                                        std::to_string(dim));
                    if (!q.allFinite())
                        throw Exception(where + " waypoint " + std::to_string(i) + " is not finite");
                }
                if (seg.kind == PathSegment::Kind::Transit)
                {
                    if (seg.placement.region < 0 ||
                        static_cast<std::size_t>(seg.placement.region) >= problem.placements.size())
                        throw Exception(where + " (transit): placement region " + std::to_string(seg.placement.region) +
                                        " out of range, the problem has " + std::to_string(problem.placements.size()));
                }
                else
                {
                    if (seg.grasp.graspClass < 0 ||
                        static_cast<std::size_t>(seg.grasp.graspClass) >= problem.grasps.size())
                        throw Exception(where + " (transfer): grasp class " + std::to_string(seg.grasp.graspClass) +
                                        " out of range, the problem has " + std::to_string(problem.grasps.size()));
                    const GraspClass &gc = problem.grasps[static_cast<std::size_t>(seg.grasp.graspClass)];
                    if (static_cast<std::size_t>(seg.grasp.params.size()) != gc.dimension())
                        throw Exception(where + " (transfer): grasp has " + std::to_string(seg.grasp.params.size()) +
                                        " parameters, class '" + gc.name + "' has " + std::to_string(gc.dimension()));
                }
            }
        }

        /** Default vertex position: object pose origin (compound state, 2nd component SE3) or gripper position
            (RealVector state of the group's dimension, or the first component of a compound state). */
        std::function<bool(const ompl::base::State *, Eigen::Vector3d &)> defaultNodePosition(
            const ManipulationProblem &problem, const ompl::base::PlannerData &graph)
        {
            const ompl::base::SpaceInformationPtr &si = graph.getSpaceInformation();
            if (!si)
                throw Exception(
                    "writeHtmlReplay: the graph's PlannerData has no SpaceInformation; set "
                    "ReplayOptions::nodePosition");
            const ompl::base::StateSpacePtr &space = si->getStateSpace();
            const std::size_t dim = problem.group->dimension();
            if (space->isCompound())
            {
                const auto *compound = space->as<ompl::base::CompoundStateSpace>();
                if (compound->getSubspaceCount() >= 2 &&
                    compound->getSubspace(1)->getType() == ompl::base::STATE_SPACE_SE3)
                    return [](const ompl::base::State *st, Eigen::Vector3d &p)
                    {
                        const auto *se3 =
                            st->as<ompl::base::CompoundState>()->as<ompl::base::SE3StateSpace::StateType>(1);
                        p = Eigen::Vector3d(se3->getX(), se3->getY(), se3->getZ());
                        return true;
                    };
            }
            auto kd = std::make_shared<KinematicsData>(*problem.robot);
            auto group = problem.group;
            auto fromReal = [kd, group, dim](const double *values, Eigen::Vector3d &p)
            {
                Eigen::Map<const Eigen::VectorXd> q(values, static_cast<Eigen::Index>(dim));
                forwardKinematics(*group, q, *kd);
                p = gripperPose(*group, *kd).translation();
                return true;
            };
            if (space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR && space->getDimension() == dim)
                return [fromReal](const ompl::base::State *st, Eigen::Vector3d &p)
                { return fromReal(st->as<ompl::base::RealVectorStateSpace::StateType>()->values, p); };
            if (space->isCompound())
            {
                const auto *compound = space->as<ompl::base::CompoundStateSpace>();
                if (compound->getSubspaceCount() >= 1 &&
                    compound->getSubspace(0)->getType() == ompl::base::STATE_SPACE_REAL_VECTOR &&
                    compound->getSubspace(0)->getDimension() == dim)
                    return [fromReal](const ompl::base::State *st, Eigen::Vector3d &p)
                    {
                        return fromReal(st->as<ompl::base::CompoundState>()
                                            ->as<ompl::base::RealVectorStateSpace::StateType>(0)
                                            ->values,
                                        p);
                    };
            }
            throw Exception("writeHtmlReplay: cannot place the graph's vertices: state space '" + space->getName() +
                            "' is neither (joints, SE3) nor the group's joints; set ReplayOptions::nodePosition");
        }

        json graphJson(const ManipulationProblem &problem, const ompl::base::PlannerData &graph,
                       const ReplayOptions &options)
        {
            auto position = options.nodePosition ? options.nodePosition : defaultNodePosition(problem, graph);
            json nodes = json::array(), edges = json::array(), components = json::array();
            std::map<int, unsigned int> rankOf;
            std::vector<int> drawnIndex(graph.numVertices(), -1);
            for (unsigned int i = 0; i < graph.numVertices(); ++i)
            {
                const ompl::base::PlannerDataVertex &v = graph.getVertex(i);
                Eigen::Vector3d p;
                if (v.getState() == nullptr || !position(v.getState(), p) || !p.allFinite())
                    continue;
                auto it = rankOf.find(v.getTag());
                if (it == rankOf.end())
                {
                    it = rankOf.emplace(v.getTag(), static_cast<unsigned int>(components.size())).first;
                    components.push_back({{"tag", v.getTag()}, {"color", componentColor(it->second)}});
                }
                drawnIndex[i] = static_cast<int>(nodes.size());
                nodes.push_back({{"vertex", i},
                                 {"position", {roundTo(p.x(), 1e-5), roundTo(p.y(), 1e-5), roundTo(p.z(), 1e-5)}},
                                 {"component", it->second},
                                 {"start", graph.isStartVertex(i)},
                                 {"goal", graph.isGoalVertex(i)}});
            }
            json kinds = json::object();
            for (const char *k : {"cgcp", "transit", "transfer", "transit_transfer", "unknown"})
                kinds[k] = edgeKindColor(k);
            for (unsigned int i = 0; i < graph.numVertices(); ++i)
            {
                std::vector<unsigned int> out;
                graph.getEdges(i, out);
                for (unsigned int j : out)
                {
                    if ((j < i && graph.edgeExists(j, i)) || drawnIndex[i] < 0 || drawnIndex[j] < 0)
                        continue;
                    edges.push_back({drawnIndex[i], drawnIndex[j], edgeKindName(graph.getEdge(i, j))});
                }
            }
            return {{"nodes", std::move(nodes)},
                    {"edges", std::move(edges)},
                    {"components", std::move(components)},
                    {"edgeKinds", std::move(kinds)}};
        }

        /** The replay's bodies: the robot links with geometry, then the object (both move: each frame holds their
            poses, in this order), then the static scene bodies. \e movingLinks gets the indices of the links drawn. */
        json bodiesJson(const ManipulationProblem &problem, MeshTable &meshes, bool hulls,
                        std::vector<int> &movingLinks)
        {
            const RobotModel &robot = *problem.robot;
            json bodies = json::array();
            for (std::size_t l = 0; l < robot.links().size(); ++l)
            {
                const Link &link = robot.links()[l];
                if (link.collisions.empty())
                    continue;
                json geoms = json::array();
                for (const CollisionGeometry &g : link.collisions)
                    geoms.push_back(geometryJson(g, meshes, hulls));
                bodies.push_back({{"name", link.name},
                                  {"kind", problem.group->isGripperLink(static_cast<int>(l)) ? "gripper" : "robot"},
                                  {"link", l},
                                  {"geometries", std::move(geoms)}});
                movingLinks.push_back(static_cast<int>(l));
            }
            {
                json geoms = json::array();
                for (const CollisionGeometry &g : problem.object->geometries)
                    geoms.push_back(geometryJson(g, meshes, false));
                bodies.push_back(
                    {{"name", problem.object->name}, {"kind", "object"}, {"link", -1}, {"geometries", geoms}});
            }
            if (problem.scene)
                for (const SceneBody &sb : problem.scene->bodies)
                {
                    json geoms = json::array();
                    for (const CollisionGeometry &g : sb.body.geometries)
                        geoms.push_back(geometryJson(g, meshes, false));
                    bodies.push_back({{"name", sb.body.name},
                                      {"kind", "scene"},
                                      {"link", -1},
                                      {"pose", poseJson(sb.pose)},
                                      {"geometries", geoms}});
                }
            return bodies;
        }

        /** The replay's frames: every segment's waypoints joined by straight joint-space motions cut at maxStep, a
            frame holding the poses of the moving links and then of the object, and the index of its segment. The
            one KinematicsData also computes the traces of the segments with a role. */
        class ReplayFrames
        {
        public:
            ReplayFrames(const ManipulationProblem &problem, std::vector<int> movingLinks, double maxStep)
                : group_(*problem.group), movingLinks_(std::move(movingLinks)), maxStep_(maxStep), kd_(*problem.robot)
            {
            }

            /** The frames of segment \e s of \e path, the object at rest at \e objectAtRest (transit) or held at
                \e objectInGripper (transfer). Consecutive segments share their boundary waypoint: it is drawn once,
                in the earlier segment. */
            void addSegment(const ManipulationPath &path, std::size_t s, const Pose &objectAtRest,
                            const Pose &objectInGripper)
            {
                const PathSegment &seg = path.segments[s];
                std::size_t first = 0;
                if (s > 0 && seg.waypoints.size() > 1 &&
                    (seg.waypoints.front() - path.segments[s - 1].waypoints.back()).norm() <= 1e-12)
                    first = 1;
                for (std::size_t i = first; i < seg.waypoints.size(); ++i)
                {
                    if (i == 0)
                    {
                        add(seg.waypoints[0], seg, objectAtRest, objectInGripper, s);
                        continue;
                    }
                    const Eigen::VectorXd &a = seg.waypoints[i - 1], &b = seg.waypoints[i];
                    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil((b - a).norm() / maxStep_)));
                    for (std::size_t k = 1; k <= steps; ++k)
                        add(Eigen::VectorXd(a + (b - a) * (static_cast<double>(k) / static_cast<double>(steps))), seg,
                            objectAtRest, objectInGripper, s);
                }
            }

            /** The straight line an approach, retreat, lift or set-down follows, through its waypoints: the gripper's
                positions (transit) or the object's (transfer, held at \e objectInGripper). */
            json trace(const PathSegment &seg, const Pose &objectInGripper)
            {
                json points = json::array();
                for (const Eigen::VectorXd &q : seg.waypoints)
                {
                    forwardKinematics(group_, q, kd_);
                    const Pose g = gripperPose(group_, kd_);
                    const Pose at = seg.kind == PathSegment::Kind::Transit ? g : Pose(g * objectInGripper);
                    points.push_back({at.translation().x(), at.translation().y(), at.translation().z()});
                }
                return points;
            }

            std::size_t count() const
            {
                return count_;
            }
            json &poses()
            {
                return poses_;
            }
            json &segmentOfFrame()
            {
                return segmentOfFrame_;
            }

        private:
            void add(const Eigen::VectorXd &q, const PathSegment &seg, const Pose &objectAtRest,
                     const Pose &objectInGripper, std::size_t s)
            {
                forwardKinematics(group_, q, kd_);
                json f = json::array();
                for (int l : movingLinks_)
                    for (auto &v : poseJson(kd_.linkPoses[static_cast<std::size_t>(l)]))
                        f.push_back(v);
                const Pose object = seg.kind == PathSegment::Kind::Transit
                                        ? objectAtRest
                                        : Pose(gripperPose(group_, kd_) * objectInGripper);
                for (auto &v : poseJson(object))
                    f.push_back(v);
                poses_.push_back(std::move(f));
                segmentOfFrame_.push_back(s);
                ++count_;
            }

            const PlanningGroup &group_;
            const std::vector<int> movingLinks_;
            const double maxStep_;
            KinematicsData kd_;
            json poses_ = json::array(), segmentOfFrame_ = json::array();
            std::size_t count_{0};
        };

        /** Writes the mode of \e seg into its replay JSON \e j and returns its label: a transit's placement and
            whether it is a regrasp (\e regrasp: it lies between two transfers), a transfer's grasp.
            \e objectAtRest / \e objectInGripper get the object's pose at rest (transit) or in the gripper
            (transfer). */
        std::string segmentMode(const ManipulationProblem &problem, const PathSegment &seg, bool regrasp, json &j,
                                Pose &objectAtRest, Pose &objectInGripper)
        {
            if (seg.kind == PathSegment::Kind::Transit)
            {
                objectAtRest = problem.objectPose(seg.placement);
                const PlacementRegion &r = problem.placements[static_cast<std::size_t>(seg.placement.region)];
                j["placement"] = {
                    {"region", r.name}, {"x", seg.placement.x}, {"y", seg.placement.y}, {"theta", seg.placement.theta}};
                j["regrasp"] = regrasp;
                return "object on '" + r.name + "' at (" + formatFixed(seg.placement.x) + ", " +
                       formatFixed(seg.placement.y) + ", " + formatFixed(seg.placement.theta) + ")";
            }
            objectInGripper = problem.gripperInObject(seg.grasp).inverse();
            const GraspClass &gc = problem.grasps[static_cast<std::size_t>(seg.grasp.graspClass)];
            j["grasp"] = {{"class", gc.name}, {"params", vectorJson(seg.grasp.params)}};
            j["regrasp"] = false;
            std::string label = "grasp '" + gc.name + "'";
            if (seg.grasp.params.size() > 0)
            {
                label += " (";
                for (Eigen::Index k = 0; k < seg.grasp.params.size(); ++k)
                    label += (k ? ", " : "") + formatFixed(seg.grasp.params[k]);
                label += ")";
            }
            return label;
        }

        /** Segment \e s of \e path as replay JSON (kind, role, mode, label, the trace of a segment with a role,
            its frames and duration), its frames added to \e frames. */
        json segmentJson(const ManipulationProblem &problem, const ManipulationPath &path, std::size_t s, bool regrasp,
                         ReplayFrames &frames, double samplesPerSecond)
        {
            const PathSegment &seg = path.segments[s];
            Pose objectAtRest = Pose::Identity(), objectInGripper = Pose::Identity();
            json j = {{"index", s}, {"kind", segmentKind(seg.kind)}, {"role", roleName(seg.role)}};
            std::string label = segmentMode(problem, seg, regrasp, j, objectAtRest, objectInGripper);
            if (seg.role != PathSegment::Role::Free)
            {
                // an approach, retreat, lift or set-down: labelled first, and the straight line it follows drawn
                label = std::string(seg.role == PathSegment::Role::SetDown ? "set-down" : roleName(seg.role)) + ": " +
                        label;
                j["trace"] = frames.trace(seg, objectInGripper);
            }
            j["label"] = label;
            const std::size_t startFrame = frames.count();
            frames.addSegment(path, s, objectAtRest, objectInGripper);
            j["startFrame"] = startFrame;
            j["endFrame"] = frames.count() - 1;
            j["frames"] = frames.count() - startFrame;
            j["waypoints"] = seg.waypoints.size();
            j["length"] = seg.length();
            j["duration"] = static_cast<double>(frames.count() - startFrame) / samplesPerSecond;
            return j;
        }
    }  // namespace

    std::string replayDataJson(const ManipulationProblem &problem, const ManipulationPath &path,
                               const ReplayOptions &options)
    {
        checkInputs(problem, path, options);
        const bool hulls = problem.collisionOptions.robotMeshesAsConvexHulls;
        MeshTable meshes;
        std::vector<int> movingLinks;
        json bodies = bodiesJson(problem, meshes, hulls, movingLinks);
        const std::size_t numMoving = movingLinks.size() + 1;  // the drawn links and the object
        ReplayFrames frames(problem, std::move(movingLinks), options.maxStep);
        json segments = json::array();
        const std::size_t numTransfers = path.numTransfers();
        unsigned int transfersSoFar = 0;
        for (std::size_t s = 0; s < path.segments.size(); ++s)
        {
            if (path.segments[s].kind == PathSegment::Kind::Transfer)
                ++transfersSoFar;
            // a transit between two transfers is a release + regrasp
            const bool regrasp = transfersSoFar > 0 && transfersSoFar < numTransfers;
            segments.push_back(segmentJson(problem, path, s, regrasp, frames, options.samplesPerSecond));
        }
        const std::size_t frame = frames.count();

        json data = {{"format", "ompl_manip.replay"},
                     {"version", 1},
                     {"title", options.title.empty() ? problem.name : options.title},
                     {"problem", problem.name},
                     {"source", problem.sourceFile},
                     {"robot", problem.robot->name()},
                     {"robotMeshesAsConvexHulls", hulls},
                     {"samplesPerSecond", options.samplesPerSecond},
                     {"maxStep", options.maxStep},
                     {"meshes", std::move(meshes.meshes())},
                     {"bodies", std::move(bodies)},
                     {"movingBodies", numMoving},
                     {"frameCount", frame},
                     {"framePoses", std::move(frames.poses())},
                     {"frameSegment", std::move(frames.segmentOfFrame())},
                     {"segments", std::move(segments)},
                     {"summary",
                      {{"segments", path.segments.size()},
                       {"transfers", numTransfers},
                       {"regrasps", path.numRegrasps()},
                       {"approachMotions", path.numApproachMotions()},
                       {"length", path.length()},
                       {"duration", static_cast<double>(frame) / options.samplesPerSecond}}},
                     {"info", path.info}};
        if (options.graph != nullptr)
            data["graph"] = graphJson(problem, *options.graph, options);
        return data.dump();
    }

    std::string htmlReplay(const ManipulationProblem &problem, const ManipulationPath &path,
                           const ReplayOptions &options)
    {
        std::string data = replayDataJson(problem, path, options);
        // Inside <script> nothing may read "</": JSON allows "\/" for "/" and "<" only occurs inside strings.
        std::string safeData;
        safeData.reserve(data.size());
        for (std::size_t i = 0; i < data.size(); ++i)
        {
            safeData += data[i];
            if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/')
                safeData += '\\';
        }
        std::string title = options.title.empty() ? problem.name : options.title;
        std::string safeTitle;
        for (char c : title)
        {
            if (c == '<')
                safeTitle += "&lt;";
            else if (c == '>')
                safeTitle += "&gt;";
            else if (c == '&')
                safeTitle += "&amp;";
            else
                safeTitle += c;
        }
        std::string html(viewer_assets::templateHtml, viewer_assets::templateHtmlSize);
        auto replace = [&html](const std::string &placeholder, const std::string &value)
        {
            const std::size_t at = html.find(placeholder);
            if (at == std::string::npos)
                throw Exception("htmlReplay: the viewer template has no placeholder " + placeholder);
            html.replace(at, placeholder.size(), value);
        };
        // Order matters: the data and the bundle are inserted last, so their text is never searched.
        replace("@OMPL_MANIP_TITLE@", safeTitle.empty() ? "ompl_manip replay" : safeTitle);
        const std::size_t dataAt = html.find("@OMPL_MANIP_DATA@");
        const std::size_t scriptAt = html.find("@OMPL_MANIP_SCRIPT@");
        if (dataAt == std::string::npos || scriptAt == std::string::npos || scriptAt < dataAt)
            throw Exception("htmlReplay: the viewer template lacks @OMPL_MANIP_DATA@ before @OMPL_MANIP_SCRIPT@");
        std::string out;
        out.reserve(html.size() + safeData.size() + viewer_assets::bundleJsSize);
        out.append(html, 0, dataAt);
        out += safeData;
        out.append(html, dataAt + 17, scriptAt - dataAt - 17);
        out.append(viewer_assets::bundleJs, viewer_assets::bundleJsSize);
        out.append(html, scriptAt + 19, std::string::npos);
        return out;
    }

    void writeHtmlReplay(const ManipulationProblem &problem, const ManipulationPath &path, const std::string &file,
                         const ReplayOptions &options)
    {
        writeTextFile(file, htmlReplay(problem, path, options));
    }
}  // namespace ompl_manip
