// SPDX-License-Identifier: BSD-3-Clause
// Path JSON (docs/path-format.md): round trip, and each malformed file gives its InputError naming file and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/util/Exception.h"
#include "path/gantry_paths.h"

using namespace ompl_manip;
using Json = nlohmann::ordered_json;

namespace
{
    class PathJsonTest : public ::testing::Test
    {
    protected:
        static void SetUpTestSuite()
        {
            problem_ = loadProblem(gantry::problemFile());
            dir_ = std::filesystem::temp_directory_path() /
                   ("ompl_manip_test_path_json_" + std::to_string(static_cast<long>(getpid())));
            std::filesystem::create_directories(dir_);
        }
        static void TearDownTestSuite()
        {
            std::error_code ec;
            std::filesystem::remove_all(dir_, ec);
            problem_.reset();
        }

        static std::string file(const std::string &name)
        {
            return (dir_ / name).string();
        }

        static std::string writeText(const std::string &name, const std::string &text)
        {
            const std::string f = file(name);
            std::ofstream(f, std::ios::binary) << text;
            return f;
        }

        /** The valid 5-segment path as a JSON document, to corrupt. */
        static Json validJson()
        {
            return Json::parse(pathToJson(*problem_, gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5))));
        }

        /** Writes \e j as \e name and expects readPathJson to throw InputError with that file, \e key and a
            message containing \e message. */
        static void expectError(const std::string &name, const Json &j, const std::string &key,
                                const std::string &message)
        {
            expectErrorText(name, j.dump(1), key, message);
        }

        static void expectErrorText(const std::string &name, const std::string &text, const std::string &key,
                                    const std::string &message, int line = 0)
        {
            const std::string f = writeText(name, text);
            try
            {
                readPathJson(*problem_, f);
                ADD_FAILURE() << name << ": no InputError";
            }
            catch (const InputError &e)
            {
                EXPECT_EQ(e.file(), f) << e.what();
                EXPECT_EQ(e.key(), key) << e.what();
                EXPECT_NE(e.message().find(message), std::string::npos)
                    << name << ": message '" << e.message() << "' lacks '" << message << "'";
                if (line > 0)
                {
                    EXPECT_EQ(e.line(), line) << e.what();
                }
                EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
            }
        }

        static ManipulationProblem::Ptr problem_;
        static std::filesystem::path dir_;
    };
    ManipulationProblem::Ptr PathJsonTest::problem_;
    std::filesystem::path PathJsonTest::dir_;

    void expectSamePath(const ManipulationPath &a, const ManipulationPath &b)
    {
        ASSERT_EQ(a.segments.size(), b.segments.size());
        for (std::size_t s = 0; s < a.segments.size(); ++s)
        {
            const PathSegment &x = a.segments[s], &y = b.segments[s];
            EXPECT_EQ(x.kind, y.kind) << s;
            EXPECT_EQ(x.role, y.role) << s;
            if (x.kind == PathSegment::Kind::Transit)
            {
                EXPECT_EQ(x.placement.region, y.placement.region) << s;
                EXPECT_EQ(x.placement.x, y.placement.x) << s;
                EXPECT_EQ(x.placement.y, y.placement.y) << s;
                EXPECT_EQ(x.placement.theta, y.placement.theta) << s;
            }
            else
            {
                EXPECT_EQ(x.grasp.graspClass, y.grasp.graspClass) << s;
                EXPECT_EQ(x.grasp.params, y.grasp.params) << s;
            }
            ASSERT_EQ(x.waypoints.size(), y.waypoints.size()) << s;
            for (std::size_t i = 0; i < x.waypoints.size(); ++i)
                EXPECT_EQ(x.waypoints[i], y.waypoints[i]) << s << " " << i;  // bit-exact: JSON keeps 17 digits
        }
        EXPECT_EQ(a.info, b.info);
    }
}  // namespace

TEST_F(PathJsonTest, RoundTripIsExact)
{
    ManipulationPath path = gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5));
    path.info["time cgcp REAL"] = "0.125";
    path.segments[0].waypoints[1][3] = 1.0 / 3.0;  // a value without a short decimal form
    const std::string f = file("roundtrip.path.json");
    writePathJson(*problem_, path, f);
    const ManipulationPath back = readPathJson(*problem_, f);
    expectSamePath(path, back);
    EXPECT_EQ(pathToJson(*problem_, back), pathToJson(*problem_, path));
}

TEST_F(PathJsonTest, DocumentHoldsTheDocumentedFields)
{
    const ManipulationPath path = gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5));
    const Json j = Json::parse(pathToJson(*problem_, path));
    EXPECT_EQ(j["format"], "ompl_manip.path");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["problem"]["name"], "validator_gantry");
    EXPECT_EQ(j["problem"]["file"], problem_->sourceFile);
    EXPECT_EQ(j["robot"]["name"], "validator_gantry");
    EXPECT_EQ(j["robot"]["joints"], Json(problem_->group->variableNames()));
    ASSERT_EQ(j["segments"].size(), 5u);
    EXPECT_EQ(j["segments"][0]["kind"], "transit");
    EXPECT_EQ(j["segments"][0]["placement"]["region"], "table");
    EXPECT_EQ(j["segments"][0]["placement"]["x"], -0.3);
    // object_pose = objectPose(placement): (x, y, 0.02 + 0.002), Rz(theta) -> quat (1, 0, 0, 0) at theta 0.
    EXPECT_NEAR(j["segments"][2]["object_pose"]["xyz"][2].get<double>(), 0.022, 1e-15);
    EXPECT_NEAR(j["segments"][2]["object_pose"]["quat_wxyz"][0].get<double>(), std::cos(-0.25), 1e-15);
    EXPECT_NEAR(j["segments"][2]["object_pose"]["quat_wxyz"][3].get<double>(), std::sin(-0.25), 1e-15);
    EXPECT_EQ(j["segments"][1]["kind"], "transfer");
    EXPECT_EQ(j["segments"][1]["grasp"]["class"], "top");
    EXPECT_EQ(j["segments"][1]["grasp"]["params"]["slide"], 0.03);
    EXPECT_EQ(j["segments"][1]["grasp"]["params"]["twist"], 0.1);
    EXPECT_NEAR(j["segments"][1]["gripper_in_object"]["xyz"][0].get<double>(), 0.03, 1e-15);
    EXPECT_EQ(j["segments"][1]["waypoints"].size(), 4u);
    EXPECT_EQ(j["segments"][1]["waypoints"][0].size(), 4u);
    EXPECT_EQ(j["info"]["planner"], "hand-made");
    EXPECT_EQ(j["summary"]["segments"], 5);
    EXPECT_EQ(j["summary"]["transits"], 3);
    EXPECT_EQ(j["summary"]["transfers"], 2);
    EXPECT_EQ(j["summary"]["regrasps"], 1);
    EXPECT_DOUBLE_EQ(j["summary"]["length"].get<double>(), path.length());
}

TEST_F(PathJsonTest, LengthCountsAndObjectPoses)
{
    const ManipulationPath path = gantry::pickPlace(gantry::grasp(0.0, 0.0));
    // Closed form: home (0,0,0.3,0) -> (-0.3,0,0.3,0) -> (-0.3,0,0.022,0) | up 0.278, (0.6, 0.2, 0, pi/2), down
    // 0.278 | up 0.278, (0.3, 0.2, 0, pi/2) back home.
    const double carry = std::sqrt(0.6 * 0.6 + 0.2 * 0.2 + M_PI * M_PI / 4);
    const double back = std::sqrt(0.3 * 0.3 + 0.2 * 0.2 + M_PI * M_PI / 4);
    EXPECT_NEAR(path.segments[0].length(), 0.3 + 0.278, 1e-12);
    EXPECT_NEAR(path.segments[1].length(), 2 * 0.278 + carry, 1e-12);
    EXPECT_NEAR(path.length(), 0.3 + 4 * 0.278 + carry + back, 1e-12);
    EXPECT_EQ(path.numTransfers(), 1u);
    EXPECT_EQ(path.numRegrasps(), 0u);
    ManipulationPath two = path;
    two.segments.insert(two.segments.begin() + 2, two.segments[1]);  // consecutive transfers: still no regrasp
    EXPECT_EQ(two.numRegrasps(), 0u);
    EXPECT_EQ(gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5)).numRegrasps(), 1u);

    KinematicsData data(*problem_->robot);
    // Transit: the placement's pose; transfer: FK of the gantry (closed form Trans(q0, q1, q2) Rz(q3)) * grasp^-1.
    const Pose p0 = path.objectPoseAt(*problem_, data, 0, 1);
    EXPECT_TRUE(p0.isApprox(problem_->objectPose(gantry::startPlacement()), 1e-12));
    const Pose lifted = path.objectPoseAt(*problem_, data, 1, 2);
    EXPECT_NEAR(lifted.translation().x(), 0.3, 1e-12);
    EXPECT_NEAR(lifted.translation().y(), 0.2, 1e-12);
    EXPECT_NEAR(lifted.translation().z(), 0.3, 1e-12);
    EXPECT_NEAR(std::atan2(lifted.rotation()(1, 0), lifted.rotation()(0, 0)), M_PI / 2, 1e-12);
    EXPECT_THROW(path.objectPoseAt(*problem_, data, 3, 0), Exception);
}

TEST_F(PathJsonTest, MalformedFilesGiveTheirInputError)
{
    Json j = validJson();
    j["version"] = 2;
    expectError("version.json", j, "version", "expected 1");

    j = validJson();
    j["format"] = "something.else";
    expectError("format.json", j, "format", "expected \"ompl_manip.path\"");

    j = validJson();
    j["segments"][2]["placement"]["region"] = "shelf";
    expectError("region.json", j, "segments[2].placement.region", "(table), got 'shelf'");

    j = validJson();
    j["segments"][1]["grasp"]["class"] = "side";
    expectError("class.json", j, "segments[1].grasp.class", "(top), got 'side'");

    j = validJson();
    j["segments"][1]["grasp"]["params"].erase("twist");
    expectError("param.json", j, "segments[1].grasp.params.twist", "missing required key");

    j = validJson();
    j["segments"][3]["kind"] = "carry";
    expectError("kind.json", j, "segments[3].kind", "expected \"transit\" or \"transfer\", got \"carry\"");

    j = validJson();
    j["segments"][1]["waypoints"][2].erase(3);
    expectError("size.json", j, "segments[1].waypoints[2]", "expected 4 joint values (x, y, z, yaw), got 3");

    j = validJson();
    j["segments"][0]["waypoints"][1][2] = std::nan("");  // written as null
    expectError("nan.json", j, "segments[0].waypoints[1][2]", "expected a finite number, got null");

    j = validJson();
    j["segments"][0]["waypoints"][1][2] = "0.3";
    expectError("string.json", j, "segments[0].waypoints[1][2]", "expected a finite number, got the string \"0.3\"");

    j = validJson();
    j["segments"][1].erase("grasp");
    expectError("missing.json", j, "segments[1].grasp", "missing required key");

    j = validJson();
    j["segments"][4]["waypoint"] = j["segments"][4]["waypoints"];
    expectError("typo.json", j, "segments[4].waypoint", "unknown key (allowed keys:");

    j = validJson();
    j["segments"][4]["waypoints"] = Json::array();
    expectError("empty.json", j, "segments[4].waypoints", "expected at least one waypoint");

    j = validJson();
    j["robot"]["joints"][1] = "why";
    expectError("joints.json", j, "robot.joints", "expected the group joints [x, y, z, yaw], got [x, why, z, yaw]");

    j = validJson();
    j["problem"]["name"] = "other";
    expectError("problem.json", j, "problem.name", "expected 'validator_gantry' (the problem given), got 'other'");

    j = validJson();
    j["segments"][0]["object_pose"]["xyz"][0] = 0.5;
    expectError("pose.json", j, "segments[0].object_pose", "does not match the object pose of the placement");

    j = validJson();
    j["segments"][1]["gripper_in_object"]["quat_wxyz"] = {0.6, 0.0, 0.0, 0.6};
    expectError("quat.json", j, "segments[1].gripper_in_object.quat_wxyz", "expected a unit quaternion");

    j = validJson();
    j["summary"]["regrasps"] = 0;
    expectError("summary.json", j, "summary.regrasps", "expected 1 (counted in segments), got 0");

    j = validJson();
    j["segments"][0]["waypoints"][0][0] = 0.01;
    expectError("length.json", j, "summary.length", "(sum of the joint-space distances between waypoints)");

    j = validJson();
    j["info"]["n"] = 3;
    expectError("info.json", j, "info.n", "expected a string, got 3");

    j = validJson();
    j.erase("summary");
    expectError("nosummary.json", j, "summary", "missing required key");

    expectErrorText("notjson.json", "{\n  \"format\": \"ompl_manip.path\",\n  \"version\": 1,,\n}", "",
                    "expected a JSON document", 3);
    expectErrorText("literal_nan.json", "[NaN]", "", "expected a JSON document", 1);
    expectErrorText("overflow.json", "[1e999]", "", "number overflow");
    expectErrorText("array.json", "[1, 2]", "", "expected an object, got an array of 2 elements");
}

TEST_F(PathJsonTest, MissingFileAndUnwritableFile)
{
    const std::string f = file("does_not_exist.json");
    try
    {
        readPathJson(*problem_, f);
        ADD_FAILURE() << "no InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), f);
        EXPECT_EQ(e.message(), "cannot open the file for reading: No such file or directory");
    }
    EXPECT_THROW(writePathJson(*problem_, gantry::pickPlace(), file("no_such_dir/x.json")), Exception);
    ManipulationPath bad = gantry::pickPlace();
    bad.segments[0].waypoints[0][0] = std::nan("");
    EXPECT_THROW(pathToJson(*problem_, bad), Exception);
}

TEST_F(PathJsonTest, DeeplyNestedDocumentIsRejectedWhileParsing)
{
    // 100,000 nested arrays or objects: walking such a document recursively (dump(), the destructor of older
    // nlohmann versions) overflows the stack; the reader stops at MAX_PATH_JSON_DEPTH.
    std::string deepArrays(100000, '[');
    deepArrays += std::string(100000, ']');
    std::string prefix;
    for (int d = 0; d < MAX_PATH_JSON_DEPTH; ++d)
        prefix += "[0]";
    expectErrorText("deep_arrays.json", deepArrays, prefix, "nested deeper than 16 levels (a path file needs 5)");
    std::string deepObjects;
    for (int d = 0; d < 100000; ++d)
        deepObjects += "{\"a\": ";
    deepObjects += "1" + std::string(100000, '}');
    std::string objectPath = "a";
    for (int d = 1; d < MAX_PATH_JSON_DEPTH; ++d)
        objectPath += ".a";
    expectErrorText("deep_objects.json", deepObjects, objectPath, "nested deeper than 16 levels");
    // Cut short after the depth limit: still the depth error, not a syntax error.
    expectErrorText("deep_unterminated.json", std::string(100000, '['), prefix, "nested deeper than");
    // The valid path nests 5 deep and reads.
    EXPECT_NO_THROW(readPathJson(*problem_, writeText("valid.json", validJson().dump())));
}

TEST_F(PathJsonTest, DuplicateKeyIsAnErrorNamingItsKeyPath)
{
    // nlohmann keeps the last of two equal keys; a path file must not mean two things.
    const std::string text = validJson().dump();
    const std::string twice = "{\"version\": 1, " + text.substr(1);
    expectErrorText("duplicate_version.json", twice, "version",
                    "duplicate key (each key may appear once in an object)");
    // Deep inside: the first grasp parameter of segments[1] given twice.
    const Json j = validJson();
    ASSERT_EQ(j["segments"][1]["kind"], "transfer");
    const std::string param = j["segments"][1]["grasp"]["params"].items().begin().key();
    const std::string params = "\"params\":{";
    const std::size_t at = text.find(params);
    ASSERT_NE(at, std::string::npos);
    const std::string paramTwice =
        text.substr(0, at + params.size()) + "\"" + param + "\":0.0," + text.substr(at + params.size());
    expectErrorText("duplicate_param.json", paramTwice, "segments[1].grasp.params." + param, "duplicate key");
    // The same key in two different objects is fine (every segment has "kind").
    EXPECT_NO_THROW(readPathJson(*problem_, writeText("kinds.json", text)));
}

TEST_F(PathJsonTest, TimingIsWrittenOnlyWhenAskedAndReadBack)
{
    ManipulationPath a = gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5));
    a.info["nodes"] = "12";
    ManipulationPath b = a;
    a.timing = {{"total", 1.25}, {"cgcp", 0.5}};
    b.timing = {{"total", 3.5}};
    // Two runs that found the same path write the same bytes: the wall-clock figures stay out by default.
    EXPECT_EQ(pathToJson(*problem_, a), pathToJson(*problem_, b));
    EXPECT_EQ(pathToJson(*problem_, a).find("timing"), std::string::npos);
    PathJsonOptions withTiming;
    withTiming.timing = true;
    const std::string text = pathToJson(*problem_, a, withTiming);
    EXPECT_NE(text, pathToJson(*problem_, b, withTiming));
    const Json j = Json::parse(text);
    ASSERT_TRUE(j.contains("timing"));
    EXPECT_EQ(j["timing"]["total"].get<double>(), 1.25);
    const ManipulationPath read = readPathJson(*problem_, writeText("timing.json", text));
    EXPECT_EQ(read.timing, a.timing);
    EXPECT_EQ(read.info, a.info);
    Json badTiming = j;
    badTiming["timing"]["total"] = "1.25 s";
    expectError("timing_string.json", badTiming, "timing.total", "expected a finite number, got the string");
    a.timing["total"] = std::nan("");
    EXPECT_THROW(pathToJson(*problem_, a, withTiming), Exception);
}

TEST_F(PathJsonTest, ResourcePathFilesMatchTheHandMadePaths)
{
    // tests/resources/paths/ (used by the CLI tests) hold exactly the fixture's paths.
    const ManipulationPath valid =
        readPathJson(*problem_, ompl_manip_test::resource("paths/validator_gantry.path.json"));
    ManipulationPath expected = gantry::pickPlace();
    expected.info["source"] = "tests/path/gantry_paths.h: gantry::pickPlace()";
    expectSamePath(valid, expected);
    EXPECT_TRUE(validatePath(*problem_, valid).valid);

    const ManipulationPath colliding =
        readPathJson(*problem_, ompl_manip_test::resource("paths/validator_gantry_collision.path.json"));
    const PathValidationReport r = validatePath(*problem_, colliding);
    EXPECT_FALSE(r.valid);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].rfind("segments[2] motion waypoints[2] -> waypoints[3]: collision between", 0), 0u)
        << r.errors[0];

    const std::string bad = ompl_manip_test::resource("paths/validator_gantry_bad_region.path.json");
    try
    {
        readPathJson(*problem_, bad);
        ADD_FAILURE() << "no InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.key(), "segments[2].placement.region");
        EXPECT_EQ(e.file(), bad);
    }
}

TEST_F(PathJsonTest, SegmentRoles)
{
    // transit, transfer, transit, transfer, transit
    ManipulationPath path = gantry::withRegrasp(gantry::placement(0.1, 0.4, -0.5));
    path.segments[0].role = PathSegment::Role::Approach;
    path.segments[1].role = PathSegment::Role::Lift;
    path.segments[2].role = PathSegment::Role::Retreat;
    path.segments[3].role = PathSegment::Role::SetDown;
    const std::string f = file("roles.path.json");
    writePathJson(*problem_, path, f);
    const ManipulationPath back = readPathJson(*problem_, f);
    expectSamePath(path, back);
    EXPECT_EQ(back.numApproachMotions(), 4u);
    const Json j = Json::parse(pathToJson(*problem_, path));
    EXPECT_EQ(j["segments"][0]["role"], "approach");
    EXPECT_EQ(j["segments"][3]["role"], "set_down");
    EXPECT_EQ(j["segments"][4]["role"], "free");

    // files without roles (written before roles existed) read as free segments
    Json old = validJson();
    for (Json &seg : old["segments"])
        seg.erase("role");
    const ManipulationPath plain = readPathJson(*problem_, writeText("no_roles.path.json", old.dump(1)));
    for (const PathSegment &seg : plain.segments)
        EXPECT_EQ(seg.role, PathSegment::Role::Free);
    EXPECT_EQ(plain.numApproachMotions(), 0u);

    Json bad = validJson();
    bad["segments"][1]["role"] = "carry";
    expectError("role_name.json", bad, "segments[1].role",
                "expected \"free\", \"approach\", \"retreat\", \"lift\" or \"set_down\", got \"carry\"");
    bad = validJson();
    bad["segments"][1]["role"] = "approach";
    expectError("role_kind.json", bad, "segments[1].role",
                "a transfer cannot be an approach (approach and retreat are transits, lift and set_down transfers)");
    bad = validJson();
    bad["segments"][0]["role"] = "set_down";
    expectError("role_kind2.json", bad, "segments[0].role", "a transit cannot be a set_down");
    bad = validJson();
    bad["segments"][0]["role"] = 3;
    expectError("role_type.json", bad, "segments[0].role", "expected a string, got 3");

    // the writer refuses a role its kind cannot have
    ManipulationPath wrong = path;
    wrong.segments[0].role = PathSegment::Role::Lift;
    EXPECT_THROW(pathToJson(*problem_, wrong), Exception);
}
