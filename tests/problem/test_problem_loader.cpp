// SPDX-License-Identifier: BSD-3-Clause
// loadProblem(): the documented example and the test problems load; every class of bad input gives its documented
// InputError (file, key path, message text, 1-based line).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
namespace fs = std::filesystem;

namespace
{
    /** The InputError \e f throws (an error "no InputError" when it throws none). */
    template <typename F>
    InputError thrown(F f)
    {
        try
        {
            f();
        }
        catch (const InputError &e)
        {
            return e;
        }
        return InputError("", "", "no InputError");
    }

    /** A valid problem; the error tests change one thing in it. The URDF path is filled in by text(). */
    const char *const kBase = R"(name: base
robot:
  urdf: @URDF@
  group:
    base_link: base_link
    tip_link: gripper
    fixed: {finger_joint: 0.0}
  gripper:
    offset: {xyz: [0, 0, -0.07], rpy: [0, 0, 0]}
object:
  name: bar
  shapes:
    - {box: [0.6, 0.04, 0.04]}
scene:
  - name: table
    shapes:
      - {box: [2.4, 2.4, 0.05]}
    pose: {xyz: [0.2, 0.2, -0.025], rpy: [0, 0, 0]}
grasps:
  - name: along
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    params:
      - {name: along, translate: x, interval: [-0.25, 0.25]}
      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}
placements:
  - name: table
    support: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.02], rpy: [0, 0, 0]}
    x: [-0.9, 1.1]
    y: [-0.9, 1.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
start:
  robot: [-1.5, 1.2, 0.05, 0.0]
  object: {region: table, x: 0.45, y: -0.25, theta: 0.4}
goal:
  robot: [1.8, -0.8, 0.05, 0.0]
  object: {region: table, x: -0.15, y: 0.45, theta: -0.6}
planner:
  time_limit: 5
  seed: 1
)";

    class ProblemLoaderTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            dir_ = fs::temp_directory_path() / ("ompl_manip_problem_" + std::to_string(::getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
            fs::create_directories(dir_);
        }
        void TearDown() override
        {
            std::error_code ec;
            fs::remove_all(dir_, ec);
        }

        static std::string base()
        {
            std::string s = kBase;
            const std::string urdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.urdf")).string();
            s.replace(s.find("@URDF@"), 6, urdf);
            return s;
        }
        /** base() with the first occurrence of \e from replaced by \e to (which must exist). */
        static std::string edit(const std::string &from, const std::string &to, std::string s = base())
        {
            const std::size_t p = s.find(from);
            EXPECT_NE(p, std::string::npos) << "test bug: '" << from << "' not in the base problem";
            if (p != std::string::npos)
                s.replace(p, from.size(), to);
            return s;
        }
        /** 1-based line of the first line of \e text containing \e marker. */
        static int lineOf(const std::string &text, const std::string &marker)
        {
            const std::size_t p = text.find(marker);
            if (p == std::string::npos)
                return -1;
            return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
        }
        std::string write(const std::string &text, const std::string &name = "problem.yaml")
        {
            const std::string path = (dir_ / name).string();
            std::ofstream(path) << text;
            return path;
        }

        /** Loads \e text, expects an InputError naming this file, \e key, a message containing \e message and, if
            \e line > 0, that line. */
        void expectError(const std::string &text, const std::string &key, const std::string &message, int line)
        {
            const std::string path = write(text);
            try
            {
                loadProblem(path);
                ADD_FAILURE() << "no error; expected " << key << ": " << message;
            }
            catch (const InputError &e)
            {
                EXPECT_EQ(e.file(), path) << e.what();
                EXPECT_EQ(e.key(), key) << e.what();
                EXPECT_NE(e.message().find(message), std::string::npos)
                    << "message '" << e.message() << "' lacks '" << message << "'";
                if (line > 0)
                {
                    EXPECT_EQ(e.line(), line) << e.what();
                }
                // what() is "FILE:LINE: KEY: MESSAGE".
                EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
            }
            catch (const std::exception &e)
            {
                ADD_FAILURE() << "expected an InputError, got: " << e.what();
            }
        }

        fs::path dir_;
    };
}  // namespace

TEST_F(ProblemLoaderTest, BaseProblemLoads)
{
    const auto pb = loadProblem(write(base()));
    EXPECT_EQ(pb->name, "base");
    EXPECT_EQ(pb->group->dimension(), 4u);
    EXPECT_EQ(pb->grasps.size(), 1u);
    EXPECT_EQ(pb->grasps[0].params[1].kind, GraspParameter::Kind::Rotation);
    EXPECT_EQ(pb->grasps[0].params[1].axis, 2);
    EXPECT_DOUBLE_EQ(pb->grasps[0].params[0].lower, -0.25);
    EXPECT_DOUBLE_EQ(pb->placements[0].clearance, 0.002);
    EXPECT_DOUBLE_EQ(pb->start.object.theta, 0.4);
    EXPECT_DOUBLE_EQ(pb->goal.robot[0], 1.8);
    EXPECT_DOUBLE_EQ(pb->timeLimit, 5.0);
    EXPECT_EQ(pb->seed, 1u);
    ASSERT_TRUE(pb->collision);
    ASSERT_EQ(pb->scene->bodies.size(), 1u);
    EXPECT_EQ(pb->scene->bodies[0].body.name, "table");
    EXPECT_NEAR(pb->scene->bodies[0].pose.translation().z(), -0.025, 1e-15);
    EXPECT_NEAR(pb->group->tipOffset().translation().z(), -0.07, 1e-15);
}

TEST_F(ProblemLoaderTest, DocumentedExampleLoads)
{
    const std::string file = std::string(OMPL_MANIP_SOURCE_DIR) + "/docs/example-problem.yaml";
    const auto pb = loadProblem(file);
    EXPECT_EQ(pb->name, "example");
    EXPECT_EQ(pb->sourceFile, file);
    EXPECT_EQ(pb->robot->name(), "test_scara_4dof");
    EXPECT_EQ(pb->group->dimension(), 4u);
    EXPECT_EQ(pb->group->gripperLinks().size(), 3u);
    EXPECT_EQ(pb->object->name, "bar");
    ASSERT_EQ(pb->scene->bodies.size(), 4u);
    EXPECT_EQ(pb->scene->bodies[1].body.geometries.size(), 2u);
    EXPECT_EQ(pb->scene->bodies[1].body.geometries[0].shape.type, Shape::Type::Cylinder);
    EXPECT_EQ(pb->scene->bodies[1].body.geometries[1].shape.type, Shape::Type::Sphere);
    ASSERT_EQ(pb->scene->bodies[2].body.geometries.size(), 1u);
    const Shape &mesh = pb->scene->bodies[2].body.geometries[0].shape;
    ASSERT_EQ(mesh.type, Shape::Type::Mesh);
    ASSERT_TRUE(mesh.mesh);
    EXPECT_EQ(mesh.mesh->triangles.size(), 4u);
    double zmax = 0.0;
    for (const auto &v : mesh.mesh->vertices)
        zmax = std::max(zmax, v.z());
    EXPECT_NEAR(zmax, 0.2, 1e-6);                            // scale [1, 1, 2] applied (assimp stores floats)
    EXPECT_EQ(pb->scene->bodies[3].body.name, "spare_bar");  // URDF body renamed by the problem
    ASSERT_EQ(pb->grasps.size(), 3u);
    EXPECT_EQ(pb->grasps[1].dimension(), 1u);
    EXPECT_NEAR(pb->grasps[1].base.linear()(0, 0), -1.0, 1e-12);
    // The grasp about an offset axis: at roll r the gripper frame is 0.02 m from the bar's axis, at (0, -0.02 sin r,
    // 0.02 cos r) for along = 0.
    const Pose around = pb->grasps[2].gripperInObject(Eigen::Vector3d(0.0, 0.5, 0.02));
    EXPECT_LT((around.translation() - Eigen::Vector3d(0, -0.02 * std::sin(0.5), 0.02 * std::cos(0.5))).norm(), 1e-12);
    EXPECT_GE(pb->robot->findLink("camera"), 0);
    EXPECT_EQ(pb->group->upperBounds()[1], 2.5);
    EXPECT_EQ(pb->placements[0].supportBody, "table");
    ASSERT_TRUE(pb->grasps[0].approach.has_value());
    EXPECT_DOUBLE_EQ(pb->grasps[0].approach->maxDistance, 0.06);
    EXPECT_TRUE(pb->grasps[0].retreatMotion()->direction.isApprox(Eigen::Vector3d::UnitZ()));  // reversed approach
    ASSERT_TRUE(pb->grasps[1].retreat.has_value());
    EXPECT_FALSE(pb->grasps[1].approach.has_value());
    EXPECT_DOUBLE_EQ(pb->placements[0].liftDistance, 0.03);
    EXPECT_EQ(pb->seed, 42u);
    EXPECT_EQ(pb->plannerParams.at("max_nodes"), "200");
    EXPECT_TRUE(pb->collisionOptions.robotMeshesAsConvexHulls);
    // fixed: finger_joint = 0 is a full-configuration entry outside the group.
    EXPECT_EQ(pb->group->fixedConfiguration().size(), static_cast<Eigen::Index>(pb->robot->numVariables()));
}

TEST_F(ProblemLoaderTest, TestProblemsLoad)
{
    for (const char *name : {"pick_place", "regrasp", "infeasible"})
    {
        SCOPED_TRACE(name);
        const auto pb = loadProblem(ompl_manip_test::resource(std::string("problems/") + name + ".yaml"));
        EXPECT_EQ(pb->name, name);
        EXPECT_EQ(pb->group->dimension(), 4u);
        EXPECT_TRUE(pb->collision);
    }
}

TEST_F(ProblemLoaderTest, SharedDataVariableAndFixedValuesAndQuaternions)
{
    // ${OMPL_MANIP_SHARED_DATA} expands to the environment variable.
    const std::string urdfDir = fs::absolute(ompl_manip_test::resource("urdf")).string();
    const char *old = std::getenv("OMPL_MANIP_SHARED_DATA");
    const std::string saved = old != nullptr ? old : "";
    const bool wasSet = old != nullptr;
    ::setenv("OMPL_MANIP_SHARED_DATA", urdfDir.c_str(), 1);
    std::string text = base();
    const std::string urdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.urdf")).string();
    text.replace(text.find(urdf), urdf.size(), "${OMPL_MANIP_SHARED_DATA}/test_scara_4dof.urdf");
    text = edit("fixed: {finger_joint: 0.0}", "fixed: {finger_joint: 0.005}", text);
    text =
        edit("offset: {xyz: [0, 0, -0.07], rpy: [0, 0, 0]}", "offset: {xyz: [0, 0, -0.07], quat: [0, 0, 0, 2]}", text);
    const auto pb = loadProblem(write(text));
    if (wasSet)
        ::setenv("OMPL_MANIP_SHARED_DATA", saved.c_str(), 1);
    else
        ::unsetenv("OMPL_MANIP_SHARED_DATA");
    const int j = pb->robot->jointIndex("finger_joint");
    EXPECT_DOUBLE_EQ(pb->group->fixedConfiguration()[pb->robot->joints()[j].variable], 0.005);
    // quat [w, x, y, z] = [0, 0, 0, 2] normalised: half a turn about z.
    EXPECT_NEAR(pb->group->tipOffset().linear()(0, 0), -1.0, 1e-12);
    EXPECT_NEAR(pb->group->tipOffset().linear()(1, 1), -1.0, 1e-12);
}

TEST_F(ProblemLoaderTest, MalformedYamlGivesTheLine)
{
    const std::string text = edit("  seed: 1\n", "  seed: [1, 2\n");
    const std::string path = write(text);
    try
    {
        loadProblem(path);
        ADD_FAILURE() << "no error";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.key(), "");
        EXPECT_NE(e.message().find("malformed YAML"), std::string::npos) << e.what();
        EXPECT_GE(e.line(), lineOf(text, "seed: [1, 2")) << e.what();
    }
}

TEST_F(ProblemLoaderTest, MissingProblemFile)
{
    const std::string path = (dir_ / "nope.yaml").string();
    try
    {
        loadProblem(path);
        ADD_FAILURE() << "no error";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.message(), "problem file not found");
    }
}

TEST_F(ProblemLoaderTest, UnknownKeysListTheAllowedOnes)
{
    std::string t = edit("name: base\n", "name: base\nnmae: typo\n");
    expectError(t, "nmae", "unknown key 'nmae' (allowed keys: name, resource_paths, packages, robot, object", 2);
    t = edit("{name: along, translate: x, interval: [-0.25, 0.25]}",
             "{name: along, translate: x, intervall: [-0.25, 0.25]}");
    expectError(t, "grasps[0].params[0].intervall",
                "unknown key 'intervall' (allowed keys: name, translate, rotate, interval)", lineOf(t, "intervall"));
    t = edit("    clearance: 0.002\n", "    clearence: 0.002\n");
    expectError(t, "placements[0].clearence", "unknown key 'clearence'", lineOf(t, "clearence"));
    t = edit("  time_limit: 5\n", "  time_limit: 5\n  time_limit: 6\n");
    expectError(t, "planner.time_limit", "duplicate key 'time_limit'", lineOf(t, "time_limit: 6"));
}

TEST_F(ProblemLoaderTest, MissingRequiredKeys)
{
    std::string t = base();
    t = t.substr(0, t.find("goal:"));
    expectError(t, "goal", "missing required key 'goal'", 0);
    t = edit("    tip_link: gripper\n", "");
    expectError(t, "robot.group.tip_link", "missing required key 'tip_link'", lineOf(t, "base_link: base_link"));
    t = edit("    x: [-0.9, 1.1]\n", "");
    expectError(t, "placements[0].x", "missing required key 'x'", 0);
    t = edit("{region: table, x: 0.45, y: -0.25, theta: 0.4}", "{region: table, x: 0.45, y: -0.25}");
    expectError(t, "start.object.theta", "missing required key 'theta'", lineOf(t, "{region: table, x: 0.45"));
}

TEST_F(ProblemLoaderTest, WrongTypes)
{
    std::string t = edit("x: 0.45, y: -0.25", "x: abc, y: -0.25");
    expectError(t, "start.object.x", "expected a number, got 'abc'", lineOf(t, "x: abc"));
    t = edit("{box: [0.6, 0.04, 0.04]}", "{box: [0.6, 0.04]}");
    expectError(t, "object.shapes[0].box", "expected [size_x, size_y, size_z], got a list of 2 values",
                lineOf(t, "[0.6, 0.04]"));
    t = edit("{box: [0.6, 0.04, 0.04]}", "{box: [0.6, -0.04, 0.04]}");
    expectError(t, "object.shapes[0].box[1]", "expected a side length > 0, got -0.04", 0);
    t = edit("{box: [0.6, 0.04, 0.04]}", "{box: [0.6, 0.04, 0.04], sphere: 0.1}");
    expectError(t, "object.shapes[0]", "expected exactly one of box, sphere, cylinder, mesh, got 2", 0);
    t = edit("translate: x,", "translate: w,");
    expectError(t, "grasps[0].params[0].translate", "expected an axis x, y or z, got 'w'", lineOf(t, "translate: w"));
    t = edit("  seed: 1\n", "  seed: -3\n");
    expectError(t, "planner.seed", "expected a non-negative integer, got '-3'", lineOf(t, "seed: -3"));
    t = edit("  time_limit: 5\n", "  time_limit: 0\n");
    expectError(t, "planner.time_limit", "expected a number > 0, got 0", lineOf(t, "time_limit: 0"));
    t = edit("  time_limit: 5\n", "  time_limit: 5\n  collision: {robot_meshes: hull}\n");
    expectError(t, "planner.collision.robot_meshes", "expected convex_hull or mesh, got 'hull'",
                lineOf(t, "robot_meshes"));
    t = edit("rpy: [0, 0, 0]}\nobject", "rpy: [0, 0, 0], quat: [1, 0, 0, 0]}\nobject");
    expectError(t, "robot.gripper.offset.quat", "expected either 'rpy' or 'quat', not both", 0);
    t = edit("  name: bar\n", "  name: [bar]\n");
    expectError(t, "object.name", "expected a non-empty string, got a list", lineOf(t, "name: [bar]"));
    t = edit("  shapes:\n    - {box: [0.6", "  urdf: bar.urdf\n  shapes:\n    - {box: [0.6");
    expectError(t, "object", "expected exactly one of 'urdf' or 'shapes'", 0);
}

TEST_F(ProblemLoaderTest, NanAndInfinityAreRejected)
{
    std::string t = edit("theta: 0.4}", "theta: .nan}");
    expectError(t, "start.object.theta", "expected a finite number, got '.nan'", lineOf(t, ".nan"));
    t = edit("robot: [1.8, -0.8, 0.05, 0.0]", "robot: [1.8, -0.8, .inf, 0.0]");
    expectError(t, "goal.robot[2]", "expected a finite number, got '.inf'", lineOf(t, ".inf"));
    t = edit("interval: [-0.5, 0.5]", "interval: [-0.5, .NaN]");
    expectError(t, "grasps[0].params[1].interval[1]", "expected a finite number, got '.NaN'", lineOf(t, ".NaN"));
}

TEST_F(ProblemLoaderTest, EmptyOrInvertedIntervals)
{
    std::string t = edit("interval: [-0.25, 0.25]", "interval: [0.4, 0.1]");
    expectError(t, "grasps[0].params[0].interval", "expected [lower, upper] with lower <= upper, got [0.4, 0.1]",
                lineOf(t, "[0.4, 0.1]"));
    t = edit("    y: [-0.9, 1.1]\n", "    y: []\n");
    expectError(t, "placements[0].y", "expected [lower, upper] with lower <= upper, got an empty list",
                lineOf(t, "y: []"));
    t = edit("    theta: [-3.14159265358979, 3.14159265358979]\n", "    theta: [1, 2, 3]\n");
    expectError(t, "placements[0].theta", "expected [lower, upper] with lower <= upper, got a list of 3 values",
                lineOf(t, "theta: [1, 2, 3]"));
    t = edit("    clearance: 0.002\n", "    clearance: -0.002\n");
    expectError(t, "placements[0].clearance", "expected a height >= 0 (m), got -0.002", lineOf(t, "clearance"));
}

TEST_F(ProblemLoaderTest, UnknownNames)
{
    std::string t = edit("{region: table, x: 0.45", "{region: shelf, x: 0.45");
    expectError(t, "start.object.region", "unknown placement region 'shelf' (regions: table)", lineOf(t, "shelf"));
    t = edit("tip_link: gripper", "tip_link: hand");
    expectError(t, "robot.group.tip_link", "robot 'test_scara_4dof' has no link 'hand' (links: base_link, upper_arm",
                lineOf(t, "tip_link: hand"));
    t = edit("fixed: {finger_joint: 0.0}", "fixed: {finger: 0.0}");
    expectError(t, "robot.group.fixed.finger", "robot 'test_scara_4dof' has no joint 'finger' (joints: shoulder",
                lineOf(t, "fixed:"));
    t = edit("    fixed: {finger_joint: 0.0}\n", "    fixed: {finger_joint: 0.0}\n    extra_joints: [rail]\n");
    expectError(t, "robot.group.extra_joints[0]", "has no joint 'rail'", lineOf(t, "extra_joints"));
    t = edit("rpy: [0, 0, 0]}\nobject", "rpy: [0, 0, 0]}\n    links: [gripper, thumb]\nobject");
    expectError(t, "robot.gripper.links[1]", "has no link 'thumb'", lineOf(t, "thumb"));
    t = edit("fixed: {finger_joint: 0.0}", "fixed: {elbow: 0.1}");
    expectError(t, "robot.group.fixed.elbow", "joint is part of the planning group", lineOf(t, "elbow: 0.1"));
    t = edit("fixed: {finger_joint: 0.0}", "fixed: {finger_joint: 0.5}");
    expectError(t, "robot.group.fixed.finger_joint", "value 0.5 is outside the limits [-0.015, 0.01]",
                lineOf(t, "finger_joint: 0.5"));
    t = edit("  - name: table\n    shapes",
             "  - name: table\n    shapes:\n      - {sphere: 0.1}\n  - name: table\n    shapes");
    expectError(t, "scene[1].name", "duplicate scene body name 'table'", 0);
}

TEST_F(ProblemLoaderTest, StartAndGoalSizesLimitsAndRegions)
{
    std::string t = edit("robot: [-1.5, 1.2, 0.05, 0.0]", "robot: [-1.5, 1.2, 0.05]");
    expectError(t, "start.robot", "expected 4 values (shoulder, elbow, wrist_slide, wrist), got 3",
                lineOf(t, "robot: [-1.5, 1.2, 0.05]"));
    t = edit("robot: [1.8, -0.8, 0.05, 0.0]", "robot: [1.8, 3.0, 0.05, 0.0]");
    expectError(t, "goal.robot[1]", "value 3 of 'elbow' is outside its limits [-2.6, 2.6]", lineOf(t, "3.0, 0.05"));
    t = edit("robot: [-1.5, 1.2, 0.05, 0.0]", "robot: [-1.5, 1.2, -0.05, 0.0]");
    expectError(t, "start.robot[2]", "value -0.05 of 'wrist_slide' is outside its limits [0, 0.3]", lineOf(t, "-0.05"));
    t = edit("x: 0.45, y: -0.25", "x: 1.5, y: -0.25");
    expectError(t, "start.object.x", "x = 1.5 is outside region 'table' x interval [-0.9, 1.1]", lineOf(t, "x: 1.5"));
    t = edit("theta: -0.6}", "theta: -3.5}");
    expectError(t, "goal.object.theta",
                "theta = -3.5 is outside region 'table' theta interval [-3.141592654, 3.141592654]",
                lineOf(t, "theta: -3.5"));
}

TEST_F(ProblemLoaderTest, MissingFilesNameTheResolvedPath)
{
    const std::string urdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.urdf")).string();
    std::string t = edit(urdf, "missing/robot.urdf");
    expectError(t, "robot.urdf", "file not found: " + (dir_ / "missing/robot.urdf").string(), lineOf(t, "missing/"));
    t = edit("  shapes:\n    - {box: [0.6, 0.04, 0.04]}", "  shapes:\n    - {mesh: {file: bar.stl}}");
    expectError(t, "object.shapes[0].mesh.file", "file not found: " + (dir_ / "bar.stl").string(), 0);
    t = edit("name: base\n", "name: base\nresource_paths: [nowhere]\n");
    expectError(t, "resource_paths[0]", "directory not found: " + (dir_ / "nowhere").string(), 2);
    t = edit(urdf, "${HOME}/robot.urdf");
    expectError(t, "robot.urdf", "unknown variable in '${HOME}/robot.urdf'", 0);
}

TEST_F(ProblemLoaderTest, ResourcePathsAreSearchedForRelativeFiles)
{
    const std::string urdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.urdf")).string();
    const std::string urdfDir = fs::absolute(ompl_manip_test::resource("urdf")).string();
    std::string t = edit(urdf, "test_scara_4dof.urdf");
    t = edit("name: base\n", "name: base\nresource_paths: [" + urdfDir + "]\n", t);
    t = edit("  shapes:\n    - {box: [0.6, 0.04, 0.04]}", "  urdf: test_bar.urdf", t);
    const auto pb = loadProblem(write(t));
    EXPECT_EQ(pb->robot->name(), "test_scara_4dof");
    EXPECT_EQ(pb->object->name, "bar");
    ASSERT_EQ(pb->object->geometries.size(), 1u);
    EXPECT_NEAR(pb->object->geometries[0].shape.size.x(), 0.6, 1e-12);
}

TEST_F(ProblemLoaderTest, FinalizeChecksHandBuiltProblems)
{
    auto pb = loadProblem(write(base()));
    ManipulationProblem copy = *pb;
    copy.sourceFile = "built-in-code";
    copy.grasps[0].params[1].lower = 1.0;
    try
    {
        copy.finalize();
        ADD_FAILURE() << "no error";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), "built-in-code");
        EXPECT_EQ(e.key(), "grasps[0].params[1].interval");
        EXPECT_EQ(e.message(), "expected [lower, upper] with lower <= upper, got [1, 0.5]");
    }
    copy = *pb;
    copy.start.object.region = 3;
    EXPECT_THROW(copy.finalize(), InputError);
    copy = *pb;
    copy.goal.object.y = std::nan("");
    try
    {
        copy.finalize();
        ADD_FAILURE() << "no error";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.key(), "goal.object.y");
        EXPECT_NE(e.message().find("expected a finite number"), std::string::npos);
    }
    copy = *pb;
    copy.placements.push_back(copy.placements[0]);
    try
    {
        copy.finalize();
        ADD_FAILURE() << "no error";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.key(), "placements[1].name");
        EXPECT_EQ(e.message(), "duplicate placement region name 'table'");
    }
}

TEST_F(ProblemLoaderTest, RealRobotThroughSharedDataAndPackages)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const std::string text = R"(name: ur5_on_table
packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5
robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
  base_pose: {xyz: [0, 0, 0.01]}
  group: {base_link: base_link, tip_link: tool0}
  gripper:
    offset: {xyz: [0, 0, 0.1]}
object:
  name: box
  shapes:
    - {box: [0.05, 0.05, 0.1]}
scene:
  - name: table
    shapes:
      - {box: [1.5, 1.5, 0.05], origin: {xyz: [0, 0, -0.025]}}
grasps:
  - name: side
    base: {rpy: [0, 1.5707963267948966, 0]}
    params:
      - {name: turn, rotate: x, interval: [-3.14159, 3.14159]}
placements:
  - name: table
    stable: {xyz: [0, 0, 0.05]}
    x: [0.3, 0.6]
    y: [-0.4, 0.4]
    theta: [-3.14159, 3.14159]
start:
  robot: [0, -1.5707963267948966, 1.5707963267948966, 0, 0, 0]
  object: {region: table, x: 0.4, y: -0.2, theta: 0}
goal:
  robot: [0, -1.5707963267948966, 1.5707963267948966, 0, 0, 0]
  object: {region: table, x: 0.4, y: 0.2, theta: 0}
)";
    const auto pb = loadProblem(write(text));
    EXPECT_EQ(pb->group->dimension(), 6u);
    EXPECT_EQ(pb->group->variableNames().front(), "shoulder_pan_joint");
    EXPECT_FALSE(pb->robot->disabledPairs().empty());  // the SRDF was read
    EXPECT_NEAR(pb->group->rootPose().translation().z(), 0.01, 1e-15);
    EXPECT_NEAR(pb->placements[0].clearance, 0.001, 1e-15);  // documented default
    EXPECT_TRUE(pb->collision);
}

TEST_F(ProblemLoaderTest, HugeValuesAndWideAnglesNameTheKey)
{
    // Formerly OMPL's "Bounds for real vector space seem to be incorrect" without a key.
    std::string t = edit("    x: [-0.9, 1.1]\n", "    x: [-1e308, 1e308]\n");
    expectError(t, "placements[0].x[0]", "expected a number of magnitude at most 1000000, got '-1e308'",
                lineOf(t, "1e308"));
    t = edit("{box: [0.6, 0.04, 0.04]}", "{box: [0.6, 1e308, 0.04]}");
    expectError(t, "object.shapes[0].box[1]", "expected a number of magnitude at most 1000000, got '1e308'",
                lineOf(t, "1e308"));
    t = edit("interval: [-0.25, 0.25]", "interval: [-0.25, 1e308]");
    expectError(t, "grasps[0].params[0].interval[1]", "magnitude at most 1000000", lineOf(t, "1e308"));
    t = edit("  time_limit: 5\n", "  time_limit: 1e308\n");
    expectError(t, "planner.time_limit", "magnitude at most 1000000", lineOf(t, "1e308"));
    // A placement theta interval wider than 2 pi (even 1e6) is an error; [-pi, pi] is the widest.
    t = edit("    theta: [-3.14159265358979, 3.14159265358979]\n", "    theta: [-3.2, 3.2]\n");
    expectError(t, "placements[0].theta",
                "expected an interval at most 2 pi wide (a rotation repeats every 2 pi), got [-3.2, 3.2] (width 6.4)",
                lineOf(t, "[-3.2, 3.2]"));
    t = edit("    theta: [-3.14159265358979, 3.14159265358979]\n", "    theta: [0, 1e6]\n");
    expectError(t, "placements[0].theta", "at most 2 pi wide", lineOf(t, "[0, 1e6]"));
    t = edit("{name: yaw, rotate: z, interval: [-0.5, 0.5]}", "{name: yaw, rotate: z, interval: [-4, 4]}");
    expectError(t, "grasps[0].params[1].interval", "at most 2 pi wide", lineOf(t, "[-4, 4]"));
    // finalize() applies the same limits to problems built in code.
    auto pb = loadProblem(write(base()));
    ManipulationProblem copy = *pb;
    copy.placements[0].yMax = 1e300;
    const InputError e = thrown([&] { copy.finalize(); });
    EXPECT_EQ(e.key(), "placements[0].y");
    EXPECT_EQ(e.message(), "expected values of magnitude at most 1000000, got [-0.9, 1e+300]");
}

TEST_F(ProblemLoaderTest, UrdfsThatAreNotTreesNameTheUrdf)
{
    const std::string urdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.urdf")).string();
    const std::string cycle = ompl_manip_test::resource("bad/robot_cycle.urdf");
    for (const std::string &bad : {cycle, ompl_manip_test::resource("bad/two_parents.urdf")})
    {
        const std::string path = write(edit(urdf, bad));
        const InputError e = thrown([&] { loadProblem(path); });
        EXPECT_EQ(e.file(), bad) << e.what();
        EXPECT_GT(e.line(), 0);
    }
    const std::string objectCycle = ompl_manip_test::resource("bad/object_cycle.urdf");
    const std::string path =
        write(edit("  shapes:\n    - {box: [0.6, 0.04, 0.04]}", "  urdf: " + fs::absolute(objectCycle).string()));
    const InputError e = thrown([&] { loadProblem(path); });
    EXPECT_EQ(e.key(), "joint 'b_c'");
    EXPECT_NE(e.message().find("cycle of links b -> c -> b"), std::string::npos) << e.what();
}

TEST_F(ProblemLoaderTest, ToolsIgnoredCollisionsAndJointLimits)
{
    const std::string robotKeys = R"(  tools:
    - name: cup
      parent: gripper
      origin: {xyz: [0, 0, -0.02]}
      shapes:
        - {cylinder: {radius: 0.01, length: 0.02}}
    - name: hook
      parent: upper_arm
      urdf: @HOOK@
  ignore_collisions: [forearm]
  joint_limits: {elbow: [-1.5, 2.0], finger_joint: [-0.01, 0.0]}
  group:
)";
    std::string keys = robotKeys;
    keys.replace(keys.find("@HOOK@"), 6,
                 fs::absolute(ompl_manip_test::resource("urdf/object_two_links.urdf")).string());
    const std::string text = edit("  group:\n", keys);
    const auto pb = loadProblem(write(text));
    const RobotModel &m = *pb->robot;
    const int cup = m.findLink("cup");
    ASSERT_GE(cup, 0);
    EXPECT_GE(m.findLink("handle"), 0);
    EXPECT_TRUE(pb->group->isGripperLink(cup));
    EXPECT_TRUE(m.links()[m.linkIndex("forearm")].collisions.empty());
    EXPECT_EQ(pb->group->lowerBounds()[1], -1.5);
    EXPECT_EQ(pb->group->upperBounds()[1], 2.0);
    // The collision world checks the cup: with the gripper lowered to the table (quill down), the cup hits it.
    CollisionData data(*pb->collision);
    Eigen::VectorXd q = pb->start.robot;
    q[2] = 0.3;  // the cup's centre at z = -0.025, in the table top
    bool cupInTable = false;
    for (const CollisionReport &r : pb->collision->collidingPairs(data, q, ObjectState::absent()))
        cupInTable = cupInTable || (r.bodyA == "cup" && r.bodyB == "table") || (r.bodyA == "table" && r.bodyB == "cup");
    EXPECT_TRUE(cupInTable);
    EXPECT_FALSE(pb->collision->inCollision(data, pb->start.robot, ObjectState::absent()));

    // Errors name the key and its line.
    std::string t = edit("parent: gripper", "parent: flange", text);
    expectError(t, "robot.tools[0].parent", "robot 'test_scara_4dof' has no link 'flange' (links: base_link, ",
                lineOf(t, "parent: flange"));
    t = edit("ignore_collisions: [forearm]", "ignore_collisions: [safety_zone]", text);
    expectError(t, "robot.ignore_collisions[0]", "has no link 'safety_zone'", lineOf(t, "safety_zone"));
    t = edit("elbow: [-1.5, 2.0]", "elbo: [-1.5, 2.0]", text);
    expectError(t, "robot.joint_limits.elbo", "robot 'test_scara_4dof' has no joint 'elbo'", lineOf(t, "elbo:"));
    t = edit("elbow: [-1.5, 2.0]", "elbow: [2.0, -1.5]", text);
    expectError(t, "robot.joint_limits.elbow", "expected [lower, upper] with lower <= upper, got [2, -1.5]",
                lineOf(t, "elbow: [2.0"));
    t = edit("      parent: gripper\n", "      parent: gripper\n      urdf: x.urdf\n", text);
    expectError(t, "robot.tools[0]", "expected exactly one of 'urdf' or 'shapes'", 0);
    // The start must lie inside the new limits.
    t = edit("elbow: [-1.5, 2.0]", "elbow: [1.3, 2.0]", text);
    expectError(t, "start.robot[1]", "value 1.2 of 'elbow' is outside its limits [1.3, 2]", 0);
}

TEST_F(ProblemLoaderTest, SrdfListsAndSrdfGroups)
{
    const std::string srdfText = R"(<robot name="test_scara_4dof">
  <virtual_joint name="rail" type="planar" parent_frame="world" child_link="base_link"/>
  <group name="arm"><chain base_link="base_link" tip_link="gripper"/></group>
  <group name="mobile"><joint name="rail"/><group name="arm"/></group>
</robot>
)";
    std::ofstream(dir_ / "mobile.srdf") << srdfText;
    const std::string scaraSrdf = fs::absolute(ompl_manip_test::resource("urdf/test_scara_4dof.srdf")).string();
    std::string text = edit("    base_link: base_link\n    tip_link: gripper\n", "    srdf_group: mobile\n");
    text = edit("  group:\n", "  srdf: [" + scaraSrdf + ", mobile.srdf]\n  joint_limits: {rail/x: [-3, 3]}\n  group:\n",
                text);
    text = edit("robot: [-1.5, 1.2, 0.05, 0.0]", "robot: [0.5, 0, 0, -1.5, 1.2, 0.05, 0.0]", text);
    text = edit("robot: [1.8, -0.8, 0.05, 0.0]", "robot: [0, 0.5, 0, 1.8, -0.8, 0.05, 0.0]", text);
    const auto pb = loadProblem(write(text));
    EXPECT_EQ(pb->group->variableNames(), (std::vector<std::string>{"rail/x", "rail/y", "rail/theta", "shoulder",
                                                                    "elbow", "wrist_slide", "wrist"}));
    EXPECT_TRUE(pb->group->bounded(0));
    EXPECT_FALSE(pb->group->bounded(1));
    EXPECT_EQ(pb->robot->disabledPairs().size(), 1u);  // from the first SRDF
    std::string t = edit("srdf_group: mobile", "srdf_group: legs", text);
    expectError(t, "robot.group.srdf_group", "robot 'test_scara_4dof' has no SRDF group 'legs' (groups: arm, mobile)",
                lineOf(t, "legs"));
    t = edit("srdf_group: mobile", "srdf_group: mobile\n    base_link: base_link", text);
    expectError(t, "robot.group.base_link", "'base_link' cannot be given with 'srdf_group'", lineOf(t, "base_link: b"));
    t = edit("mobile.srdf]", "nowhere.srdf]", text);
    expectError(t, "robot.srdf[1]", "file not found: " + (dir_ / "nowhere.srdf").string(), lineOf(t, "nowhere"));
}

TEST_F(ProblemLoaderTest, PlacementsMustBeSupported)
{
    // The table top spans x, y in [-1.0, 1.4]: a region reaching x = 1.5 puts the bar's centre beyond its edge.
    std::string t = edit("    x: [-0.9, 1.1]\n", "    x: [-0.9, 1.5]\n");
    expectError(
        t, "placements[0]",
        "the object is not supported at x = 1.5, y = -0.9, theta = -3.141592654: the centre of its bounding box "
        "is over (1.5, -0.9, 0) in the world, and no scene body is within 5 mm below the support plane there",
        lineOf(t, "- name: table\n    support"));
    // Raised 1 cm over the table, the support plane has nothing under it.
    t = edit("    support: {xyz: [0, 0, 0], rpy: [0, 0, 0]}", "    support: {xyz: [0, 0, 0.01], rpy: [0, 0, 0]}");
    t = edit("    theta: [-3.14159265358979, 3.14159265358979]", "    theta: [0, 0.5]", t);
    t = edit("theta: 0.4}", "theta: 0.3}", t);
    t = edit("theta: -0.6}", "theta: 0.1}", t);
    expectError(t, "placements[0]", "the object is not supported at x = -0.9, y = -0.9, theta = 0:", 0);
    // support_body names the body that must be under it.
    std::string s = edit("    clearance: 0.002\n", "    clearance: 0.002\n    support_body: table\n");
    EXPECT_EQ(loadProblem(write(s))->placements[0].supportBody, "table");
    s = edit("support_body: table", "support_body: shelf", s);
    expectError(s, "placements[0].support_body", "no scene body is named 'shelf' (scene bodies: table)",
                lineOf(s, "shelf"));
    s = edit("scene:\n", "scene:\n  - name: post\n    shapes: [{sphere: 0.01}]\n    pose: {xyz: [3, 3, 3]}\n");
    s = edit("    clearance: 0.002\n", "    clearance: 0.002\n    support_body: post\n", s);
    expectError(s, "placements[0]", "and scene body 'post' is within 5 mm below the support plane there (only table)",
                0);
}

TEST_F(ProblemLoaderTest, ApproachRetreatAndLift)
{
    // absent keys: no approach, no retreat, no lift (today's behaviour)
    const auto plain = loadProblem(write(base()));
    EXPECT_FALSE(plain->grasps[0].approach.has_value());
    EXPECT_FALSE(plain->grasps[0].retreatMotion().has_value());
    EXPECT_FALSE(plain->placements[0].hasLift());
    EXPECT_FALSE(plain->asksForApproachMotions());

    std::string t = edit("      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}\n",
                         "      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}\n"
                         "    approach: {direction: [0, 0, -2], min: 0.02, max: 0.06}\n");
    t = edit("    clearance: 0.002\n", "    clearance: 0.002\n    lift: {distance: 0.03}\n", t);
    auto pb = loadProblem(write(t));
    ASSERT_TRUE(pb->grasps[0].approach.has_value());
    EXPECT_TRUE(pb->grasps[0].approach->direction.isApprox(Eigen::Vector3d(0, 0, -1)));  // normalised
    EXPECT_DOUBLE_EQ(pb->grasps[0].approach->minDistance, 0.02);
    EXPECT_DOUBLE_EQ(pb->grasps[0].approach->maxDistance, 0.06);
    // the default retreat: the approach reversed, the same distances
    const auto retreat = pb->grasps[0].retreatMotion();
    ASSERT_TRUE(retreat.has_value());
    EXPECT_FALSE(pb->grasps[0].retreat.has_value());
    EXPECT_TRUE(retreat->direction.isApprox(Eigen::Vector3d(0, 0, 1)));
    EXPECT_DOUBLE_EQ(retreat->maxDistance, 0.06);
    // the default lift direction: the support's +z
    EXPECT_TRUE(pb->placements[0].hasLift());
    EXPECT_DOUBLE_EQ(pb->placements[0].liftDistance, 0.03);
    EXPECT_TRUE(pb->placements[0].liftDirectionWorld().isApprox(Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(pb->asksForApproachMotions());

    // an explicit retreat, a tilted support with its own lift direction, and a lift of 0: no lift
    t = edit("      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}\n",
             "      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}\n"
             "    retreat: {direction: [1, 0, 1], min: 0, max: 0.1}\n");
    t = edit("    clearance: 0.002\n", "    clearance: 0.002\n    lift: {direction: [0, 3, 4], distance: 0}\n", t);
    pb = loadProblem(write(t));
    EXPECT_FALSE(pb->grasps[0].approach.has_value());
    ASSERT_TRUE(pb->grasps[0].retreatMotion().has_value());
    EXPECT_TRUE(pb->grasps[0].retreatMotion()->direction.isApprox(Eigen::Vector3d(1, 0, 1).normalized()));
    EXPECT_FALSE(pb->placements[0].hasLift());
    EXPECT_TRUE(pb->placements[0].liftDirectionWorld().isApprox(Eigen::Vector3d(0, 0.6, 0.8)));
    EXPECT_TRUE(pb->asksForApproachMotions());  // the retreat
    pb->placements[0].support = poseFromXyzRpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, 0, 0));
    pb->placements[0].liftDirection.reset();
    EXPECT_TRUE(pb->placements[0].liftDirectionWorld().isApprox(Eigen::Vector3d(0, -std::sin(0.3), std::cos(0.3))));
}

TEST_F(ProblemLoaderTest, BadApproachAndLiftValues)
{
    const std::string params = "      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}\n";
    // each case: the line added to the grasp class (or the region), the key and message of its error; the error
    // is reported at the line of the entry
    struct Case
    {
        bool region;
        const char *line, *key, *message;
    };
    const Case cases[] = {
        {false, "approach: {direction: [0, 0, 0], min: 0.01, max: 0.05}", "grasps[0].approach.direction",
         "expected a non-zero direction [x, y, z], got [0, 0, 0]"},
        {false, "approach: {direction: [0, 0, 1], min: 0.2, max: 0.1}", "grasps[0].approach",
         "expected min <= max, got min = 0.2, max = 0.1"},
        {false, "approach: {direction: [0, 0, 1], min: -0.01, max: 0.1}", "grasps[0].approach.min",
         "expected a finite distance >= 0 of at most 1000000 m, got -0.01"},
        {false, "approach: {direction: [0, 0, 1], min: 0, max: 0}", "grasps[0].approach.max",
         "expected a finite distance > 0 of at most 1000000 m, got 0"},
        {false, "approach: {direction: [0, 0, 1], min: 0, max: .nan}", "grasps[0].approach.max",
         "expected a finite number, got '.nan'"},
        {false, "approach: {direction: [0, 2e6, 1], min: 0, max: 0.1}", "grasps[0].approach.direction[1]",
         "expected a number of magnitude at most 1000000, got '2e6'"},
        {false, "approach: {direction: [0, 0, 1], min: 0, dist: 0.1}", "grasps[0].approach.dist",
         "unknown key 'dist' (allowed keys: direction, min, max)"},
        {false, "approach: {direction: [0, 0, 1], max: 0.1}", "grasps[0].approach.min", "missing required key 'min'"},
        {false, "retreat: {direction: [0, 0], min: 0, max: 0.1}", "grasps[0].retreat.direction",
         "expected [x, y, z], got a list of 2 values"},
        {false, "retreat: {direction: [0, 0, 0], min: 0, max: 0.1}", "grasps[0].retreat.direction",
         "expected a non-zero direction"},
        {true, "lift: {distance: -0.05}", "placements[0].lift.distance",
         "expected a finite distance >= 0 of at most 1000000 m, got -0.05"},
        {true, "lift: {distance: 1e7}", "placements[0].lift.distance",
         "expected a number of magnitude at most 1000000, got '1e7'"},
        {true, "lift: {direction: [0, 0, 0], distance: 0.05}", "placements[0].lift.direction",
         "expected a non-zero direction [x, y, z], got [0, 0, 0]"},
        {true, "lift: {direction: [0, 0, .inf], distance: 0.05}", "placements[0].lift.direction[2]",
         "expected a finite number, got '.inf'"},
        {true, "lift: 0.05", "placements[0].lift", "expected a map with keys {direction, distance}, got '0.05'"},
    };
    for (const Case &c : cases)
    {
        const std::string added = std::string("    ") + c.line + "\n";
        const std::string t =
            c.region ? edit("    clearance: 0.002\n", "    clearance: 0.002\n" + added) : edit(params, params + added);
        expectError(t, c.key, c.message, lineOf(t, c.line));
    }

    // a problem built in code is checked by finalize() with the same keys
    auto pb = loadProblem(write(base()));
    ManipulationProblem copy = *pb;
    copy.sourceFile = "built-in-code";
    GripperLine line;
    line.direction = Eigen::Vector3d(std::nan(""), 0, 1);
    line.maxDistance = 0.1;
    copy.grasps[0].approach = line;
    const InputError e1 = thrown([&] { copy.finalize(); });
    EXPECT_EQ(e1.file(), "built-in-code");
    EXPECT_EQ(e1.key(), "grasps[0].approach.direction");
    EXPECT_NE(e1.message().find("expected a finite direction"), std::string::npos) << e1.what();
    copy = *pb;
    copy.placements[0].liftDistance = std::nan("");
    const InputError e2 = thrown([&] { copy.finalize(); });
    EXPECT_EQ(e2.key(), "placements[0].lift.distance");
    copy = *pb;
    line.direction = Eigen::Vector3d(0, 0, 5);
    copy.grasps[0].retreat = line;
    copy.finalize();
    EXPECT_TRUE(copy.grasps[0].retreat->direction.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
}
