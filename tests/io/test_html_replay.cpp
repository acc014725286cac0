// SPDX-License-Identifier: BSD-3-Clause
// The HTML replay: embedded JSON re-checked against an independent computation (frame count from the waypoints,
// segment list from the path, link poses from forward kinematics, object poses from placements and grasps).
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/ReplayFixture.h"
#include "ompl_manip/io/GraphExport.h"
#include "ompl_manip/io/HtmlReplay.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/planners/ManipulationGraphData.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

namespace ob = ompl::base;
using namespace ompl_manip;
using nlohmann::json;

namespace
{
    const ompl_manip_test::ReplayFixture &fixture()
    {
        static const ompl_manip_test::ReplayFixture f =
            ompl_manip_test::makeReplayFixture(ompl_manip_test::resource("problems/pick_place.yaml"));
        return f;
    }

    json embeddedData(const std::string &html)
    {
        const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
        const std::size_t a = html.find(open);
        EXPECT_NE(a, std::string::npos);
        EXPECT_EQ(html.find(open, a + 1), std::string::npos) << "one data block";
        const std::size_t b = html.find("</script>", a);
        return json::parse(html.substr(a + open.size(), b - a - open.size()));
    }

    Pose poseOf(const json &flat, std::size_t body)
    {
        const std::size_t o = 7 * body;
        Pose p = Pose::Identity();
        p.translation() = Eigen::Vector3d(flat[o], flat[o + 1], flat[o + 2]);
        p.linear() =
            Eigen::Quaterniond(flat[o + 6], flat[o + 3], flat[o + 4], flat[o + 5]).normalized().toRotationMatrix();
        return p;
    }

    void expectPoseNear(const Pose &a, const Pose &b, const std::string &what)
    {
        double t = 0, r = 0;
        poseDistance(a, b, t, r);
        EXPECT_LT(t, 2e-5) << what;
        EXPECT_LT(r, 1e-5) << what;
    }
}  // namespace

TEST(HtmlReplay, EmbeddedFramesAndSegmentsMatchThePath)
{
    const auto &f = fixture();
    const ManipulationProblem &pb = *f.problem;
    ReplayOptions options;
    options.maxStep = 0.05;
    options.samplesPerSecond = 20;
    options.title = "pick & place <test>";
    const std::string html = htmlReplay(pb, f.path, options);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<title>pick &amp; place &lt;test&gt;</title>"), std::string::npos);
    EXPECT_EQ(html.find("@OMPL_MANIP_"), std::string::npos) << "every placeholder filled";
    const json d = embeddedData(html);
    EXPECT_EQ(d["format"], "ompl_manip.replay");
    EXPECT_EQ(d["version"], 1);
    EXPECT_EQ(d["title"], "pick & place <test>");

    // Bodies: one per robot link with geometry (moving), the object (moving), the scene bodies (fixed).
    std::vector<int> geometryLinks;
    for (std::size_t l = 0; l < pb.robot->links().size(); ++l)
        if (!pb.robot->links()[l].collisions.empty())
            geometryLinks.push_back(static_cast<int>(l));
    ASSERT_FALSE(geometryLinks.empty());
    const std::size_t moving = geometryLinks.size() + 1;
    EXPECT_EQ(d["movingBodies"], moving);
    ASSERT_EQ(d["bodies"].size(), moving + pb.scene->bodies.size());
    for (std::size_t b = 0; b < geometryLinks.size(); ++b)
    {
        EXPECT_EQ(d["bodies"][b]["link"], geometryLinks[b]);
        EXPECT_EQ(d["bodies"][b]["geometries"].size(), pb.robot->links()[geometryLinks[b]].collisions.size());
    }
    EXPECT_EQ(d["bodies"][moving - 1]["kind"], "object");
    EXPECT_EQ(d["bodies"][moving]["kind"], "scene");
    EXPECT_EQ(d["bodies"][moving]["geometries"][0]["shape"], "box");
    EXPECT_DOUBLE_EQ(d["bodies"][moving]["geometries"][0]["size"][0].get<double>(), 2.4);

    // Frames, computed independently: the first waypoint, then ceil(step / maxStep) frames per straight motion;
    // the boundary waypoint shared by consecutive segments once.
    std::size_t expected = 1;
    std::vector<std::size_t> lastFrame;
    for (const PathSegment &s : f.path.segments)
    {
        for (std::size_t i = 1; i < s.waypoints.size(); ++i)
            expected += static_cast<std::size_t>(
                std::max(1.0, std::ceil((s.waypoints[i] - s.waypoints[i - 1]).norm() / options.maxStep)));
        lastFrame.push_back(expected - 1);
    }
    ASSERT_EQ(d["frameCount"], expected);
    ASSERT_EQ(d["framePoses"].size(), expected);
    ASSERT_EQ(d["frameSegment"].size(), expected);
    for (const json &poses : d["framePoses"])
        ASSERT_EQ(poses.size(), 7 * moving);

    // Segment list: kinds, contiguous frame ranges, regrasp only for the transit between the two transfers.
    const json &segs = d["segments"];
    ASSERT_EQ(segs.size(), f.path.segments.size());
    const char *kinds[] = {"transit", "transfer", "transit", "transfer", "transit"};
    const bool regrasp[] = {false, false, true, false, false};
    std::size_t next = 0;
    for (std::size_t s = 0; s < segs.size(); ++s)
    {
        EXPECT_EQ(segs[s]["kind"], kinds[s]);
        EXPECT_EQ(segs[s]["regrasp"], regrasp[s]);
        EXPECT_EQ(segs[s]["startFrame"], next);
        EXPECT_EQ(segs[s]["endFrame"], lastFrame[s]);
        const std::size_t n = lastFrame[s] + 1 - next;
        EXPECT_DOUBLE_EQ(segs[s]["duration"].get<double>(), n / options.samplesPerSecond);
        EXPECT_NEAR(segs[s]["length"].get<double>(), f.path.segments[s].length(), 1e-9);
        for (std::size_t k = next; k <= lastFrame[s]; ++k)
            ASSERT_EQ(d["frameSegment"][k], s);
        next = lastFrame[s] + 1;
    }
    EXPECT_EQ(segs[2]["placement"]["region"], "table");
    EXPECT_EQ(segs[3]["grasp"]["class"], "along");
    EXPECT_NEAR(segs[3]["grasp"]["params"][0].get<double>(), 0.12, 1e-12);
    EXPECT_EQ(d["summary"]["regrasps"], 1);
    EXPECT_EQ(d["summary"]["transfers"], 2);

    // Poses at every segment's last frame = FK of its last waypoint; the object where the segment says.
    KinematicsData kd(*pb.robot);
    for (std::size_t s = 0; s < f.path.segments.size(); ++s)
    {
        const PathSegment &seg = f.path.segments[s];
        const json &poses = d["framePoses"][lastFrame[s]];
        forwardKinematics(*pb.group, seg.waypoints.back(), kd);
        for (std::size_t b = 0; b < geometryLinks.size(); ++b)
            expectPoseNear(poseOf(poses, b), kd.linkPoses[geometryLinks[b]],
                           "segment " + std::to_string(s) + " link " + pb.robot->links()[geometryLinks[b]].name);
        const Pose object = seg.kind == PathSegment::Kind::Transit
                                ? pb.objectPose(seg.placement)
                                : Pose(gripperPose(*pb.group, kd) * pb.gripperInObject(seg.grasp).inverse());
        expectPoseNear(poseOf(poses, moving - 1), object, "segment " + std::to_string(s) + " object");
    }
    // Frame 0 is the start: the object at its start placement.
    expectPoseNear(poseOf(d["framePoses"][0], moving - 1), pb.objectPose(pb.start.object), "start object");
}

TEST(HtmlReplay, RolesLabelledAndTheirLinesTraced)
{
    const auto &f = fixture();
    const ManipulationProblem &pb = *f.problem;
    const ManipulationPath path = ompl_manip_test::withRoles(f.path);
    ASSERT_EQ(path.segments.size(), 13u);
    const json d = embeddedData(htmlReplay(pb, path));
    const json &segs = d["segments"];
    ASSERT_EQ(segs.size(), path.segments.size());
    EXPECT_EQ(d["summary"]["approachMotions"], path.numApproachMotions());
    EXPECT_EQ(path.numApproachMotions(), 8u);
    KinematicsData kd(*pb.robot);
    for (std::size_t s = 0; s < segs.size(); ++s)
    {
        const PathSegment &seg = path.segments[s];
        EXPECT_EQ(segs[s]["role"], roleName(seg.role)) << s;
        if (seg.role == PathSegment::Role::Free)
        {
            EXPECT_FALSE(segs[s].contains("trace")) << s;
            continue;
        }
        // labelled by the role, the trace through the gripper (approach, retreat) or the object (lift, set-down)
        const std::string role = seg.role == PathSegment::Role::SetDown ? "set-down" : roleName(seg.role);
        EXPECT_EQ(segs[s]["label"].get<std::string>().rfind(role + ": ", 0), 0u) << segs[s]["label"];
        ASSERT_EQ(segs[s]["trace"].size(), seg.waypoints.size()) << s;
        for (std::size_t i = 0; i < seg.waypoints.size(); ++i)
        {
            forwardKinematics(*pb.group, seg.waypoints[i], kd);
            Pose at = gripperPose(*pb.group, kd);
            if (seg.kind == PathSegment::Kind::Transfer)
                at = at * pb.gripperInObject(seg.grasp).inverse();
            const json &p = segs[s]["trace"][i];
            EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - at.translation()).norm(), 1e-9) << s << " " << i;
        }
    }
    EXPECT_EQ(segs[1]["role"], "approach");
    EXPECT_EQ(segs[2]["role"], "lift");
    EXPECT_EQ(segs[4]["role"], "set_down");
    EXPECT_EQ(segs[5]["role"], "retreat");
}

TEST(HtmlReplay, WritesTheFile)
{
    const auto &f = fixture();
    const std::string file = (std::filesystem::temp_directory_path() / "ompl_manip_test_replay.html").string();
    writeHtmlReplay(*f.problem, f.path, file);
    std::ifstream in(file, std::ios::binary);
    const std::string html((std::istreambuf_iterator<char>(in)), {});
    EXPECT_GT(html.size(), 100000u) << "three.js is bundled into the page";
    EXPECT_EQ(html, htmlReplay(*f.problem, f.path));
    EXPECT_EQ(embeddedData(html)["title"], f.problem->name);
    std::filesystem::remove(file);
    EXPECT_THROW(writeHtmlReplay(*f.problem, f.path, "/nonexistent_ompl_manip_dir/r.html"), Exception);
}

TEST(HtmlReplay, RejectsBadPathsAndOptions)
{
    const auto &f = fixture();
    auto message = [&](const ManipulationPath &p, const ReplayOptions &o = ReplayOptions()) -> std::string
    {
        try
        {
            replayDataJson(*f.problem, p, o);
        }
        catch (const Exception &e)
        {
            return e.what();
        }
        return "no exception";
    };
    EXPECT_EQ(message(ManipulationPath()), "writeHtmlReplay: the path has no segment");
    ManipulationPath p = f.path;
    p.segments[1].waypoints[2] = Eigen::VectorXd::Zero(3);
    EXPECT_EQ(message(p), "writeHtmlReplay: segment 1 waypoint 2 has 3 values, group of robot 'test_scara_4dof' has 4");
    p = f.path;
    p.segments[0].waypoints[1][0] = std::nan("");
    EXPECT_EQ(message(p), "writeHtmlReplay: segment 0 waypoint 1 is not finite");
    p = f.path;
    p.segments[2].placement.region = 3;
    EXPECT_EQ(message(p), "writeHtmlReplay: segment 2 (transit): placement region 3 out of range, the problem has 1");
    p = f.path;
    p.segments[3].grasp.params = Eigen::VectorXd::Zero(1);
    EXPECT_EQ(message(p), "writeHtmlReplay: segment 3 (transfer): grasp has 1 parameters, class 'along' has 2");
    ReplayOptions o;
    o.maxStep = 0.0;
    EXPECT_NE(message(f.path, o).find("maxStep must be > 0"), std::string::npos);
}

TEST(HtmlReplay, GraphNodesAtGripperOrObjectPositions)
{
    const auto &f = fixture();
    const ManipulationProblem &pb = *f.problem;
    const std::size_t dim = pb.group->dimension();

    // Joint space only: nodes at the gripper position (FK).
    auto joints = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dim));
    joints->setBounds(-4, 4);
    auto si = std::make_shared<ob::SpaceInformation>(joints);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ob::PlannerData graph(si);
    std::vector<ob::State *> states;
    const Eigen::VectorXd qs[] = {f.path.segments[0].waypoints[0], f.path.segments[1].waypoints[0],
                                  f.path.segments[3].waypoints[0]};
    const int tags[] = {3, 3, 8};
    for (int i = 0; i < 3; ++i)
    {
        ob::State *s = si->allocState();
        for (std::size_t k = 0; k < dim; ++k)
            s->as<ob::RealVectorStateSpace::StateType>()->values[k] = qs[i][k];
        graph.addVertex(ob::PlannerDataVertex(s, tags[i]));
        states.push_back(s);
    }
    graph.addEdge(0, 1, ManipulationGraphEdge(ManipulationEdgeKind::Transit));
    graph.addEdge(1, 0, ManipulationGraphEdge(ManipulationEdgeKind::Transit));
    graph.addEdge(1, 2, ManipulationGraphEdge(ManipulationEdgeKind::TransitTransfer));
    ReplayOptions options;
    options.graph = &graph;
    json d = json::parse(replayDataJson(pb, f.path, options));
    ASSERT_EQ(d["graph"]["nodes"].size(), 3u);
    ASSERT_EQ(d["graph"]["edges"].size(), 2u);
    EXPECT_EQ(d["graph"]["edges"][1][2], "transit_transfer");
    ASSERT_EQ(d["graph"]["components"].size(), 2u);
    EXPECT_EQ(d["graph"]["components"][1]["tag"], 8);
    EXPECT_EQ(d["graph"]["components"][1]["color"], componentColor(1));
    KinematicsData kd(*pb.robot);
    for (int i = 0; i < 3; ++i)
    {
        forwardKinematics(*pb.group, qs[i], kd);
        const Eigen::Vector3d g = gripperPose(*pb.group, kd).translation();
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(d["graph"]["nodes"][i]["position"][k].get<double>(), g[k], 1e-5);
    }
    EXPECT_EQ(d["graph"]["nodes"][2]["component"], 1);
    for (ob::State *s : states)
        si->freeState(s);

    // (joints, SE3): nodes at the object pose origin.
    auto compound = std::make_shared<ob::CompoundStateSpace>();
    compound->addSubspace(joints, 1.0);
    auto se3 = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(-2);
    b.setHigh(2);
    se3->setBounds(b);
    compound->addSubspace(se3, 1.0);
    auto si2 = std::make_shared<ob::SpaceInformation>(compound);
    si2->setStateValidityChecker([](const ob::State *) { return true; });
    si2->setup();
    ob::PlannerData graph2(si2);
    ob::State *s = si2->allocState();
    auto *pose = s->as<ob::CompoundState>()->as<ob::SE3StateSpace::StateType>(1);
    pose->setXYZ(0.25, -0.5, 0.125);
    pose->rotation().setIdentity();
    graph2.addVertex(ob::PlannerDataVertex(s, 1));
    options.graph = &graph2;
    d = json::parse(replayDataJson(pb, f.path, options));
    ASSERT_EQ(d["graph"]["nodes"].size(), 1u);
    EXPECT_EQ(d["graph"]["nodes"][0]["position"], json::array({0.25, -0.5, 0.125}));
    si2->freeState(s);

    // A custom position function wins.
    options.nodePosition = [](const ob::State *, Eigen::Vector3d &p)
    {
        p = Eigen::Vector3d(1, 2, 3);
        return true;
    };
    d = json::parse(replayDataJson(pb, f.path, options));
    EXPECT_EQ(d["graph"]["nodes"][0]["position"], json::array({1, 2, 3}));
}

TEST(HtmlReplay, RobotMeshesDrawnAsTheirHullsSharedMeshesOnce)
{
    // A dented tetrahedron: 5 vertices, the 5th inside; its convex hull is the plain tetrahedron.
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}, {0.02, 0.02, 0.02}};
    mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}};
    mesh->source = "dented_tetra";
    CollisionGeometry g;
    g.shape = Shape::fromMesh(mesh);
    g.label = "link 'arm' collision 0";
    std::vector<Link> links(2);
    links[0].name = "base";
    links[0].childJoints = {0};
    links[1].name = "arm";
    links[1].parentJoint = 0;
    links[1].collisions = {g, g};  // two geometries sharing one mesh
    Joint j;
    j.name = j.urdfName = "j";
    j.type = Joint::Type::Revolute;
    j.parentLink = 0;
    j.childLink = 1;
    j.variable = 0;
    Variable v;
    v.name = "j";
    v.joint = 0;
    v.lower = -1;
    v.upper = 1;
    auto robot = std::make_shared<const RobotModel>("meshbot", links, std::vector<Joint>{j}, std::vector<Variable>{v});

    ManipulationProblem pb;
    pb.name = "meshes";
    pb.robot = robot;
    pb.group = std::make_shared<const PlanningGroup>(robot, "base", "arm");
    auto object = std::make_shared<RigidBody>();
    object->name = "obj";
    object->geometries = {g};
    pb.object = object;
    auto scene = std::make_shared<Scene>();
    scene->bodies.resize(1);
    scene->bodies[0].body.name = "rock";
    scene->bodies[0].body.geometries = {g};
    pb.scene = scene;
    pb.placements.resize(1);
    pb.placements[0].name = "floor";
    ManipulationPath path;
    PathSegment s;
    s.placement.region = 0;
    s.waypoints = {Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.5)};
    path.segments.push_back(s);

    pb.collisionOptions.robotMeshesAsConvexHulls = true;
    json d = json::parse(replayDataJson(pb, path));
    ASSERT_EQ(d["meshes"].size(), 2u) << "robot hull once, object/scene mesh once";
    EXPECT_EQ(d["bodies"][0]["geometries"][0]["mesh"], 0);
    EXPECT_EQ(d["bodies"][0]["geometries"][1]["mesh"], 0);
    EXPECT_EQ(d["bodies"][1]["geometries"][0]["mesh"], 1);
    EXPECT_EQ(d["bodies"][2]["geometries"][0]["mesh"], 1);
    const json &hull = d["meshes"][0];
    EXPECT_TRUE(hull["convexHull"].get<bool>());
    ASSERT_EQ(hull["vertices"].size(), 12u) << "the interior vertex is not on the hull";
    ASSERT_EQ(hull["triangles"].size(), 12u);
    // Every hull triangle faces outwards: its normal points away from the hull's centroid.
    std::vector<Eigen::Vector3d> hv;
    for (std::size_t k = 0; k < 4; ++k)
        hv.emplace_back(hull["vertices"][3 * k], hull["vertices"][3 * k + 1], hull["vertices"][3 * k + 2]);
    const Eigen::Vector3d centroid = (hv[0] + hv[1] + hv[2] + hv[3]) / 4;
    for (std::size_t t = 0; t < 4; ++t)
    {
        const Eigen::Vector3d &a = hv[hull["triangles"][3 * t].get<int>()],
                              &b = hv[hull["triangles"][3 * t + 1].get<int>()],
                              &c = hv[hull["triangles"][3 * t + 2].get<int>()];
        EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - centroid), 0.0) << "triangle " << t;
    }
    EXPECT_FALSE(d["meshes"][1]["convexHull"].get<bool>());
    EXPECT_EQ(d["meshes"][1]["vertices"].size(), 15u);
    EXPECT_EQ(d["meshes"][1]["triangles"].size(), 18u);
    EXPECT_TRUE(d["robotMeshesAsConvexHulls"].get<bool>());

    pb.collisionOptions.robotMeshesAsConvexHulls = false;
    d = json::parse(replayDataJson(pb, path));
    ASSERT_EQ(d["meshes"].size(), 1u) << "one mesh shared by robot, object and scene";
    EXPECT_FALSE(d["meshes"][0]["convexHull"].get<bool>());
    EXPECT_EQ(d["bodies"][0]["geometries"][1]["mesh"], 0);
    // One transit, two waypoints 0.5 rad apart: 1 + ceil(0.5 / 0.02) frames, the arm rotating about z.
    ASSERT_EQ(d["frameCount"], 26);
    const Pose last = poseOf(d["framePoses"][25], 0);
    EXPECT_NEAR(Eigen::AngleAxisd(last.rotation()).angle(), 0.5, 1e-5);
}
