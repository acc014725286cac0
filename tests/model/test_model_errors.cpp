// SPDX-License-Identifier: BSD-3-Clause
// Bad URDF/SRDF input: each error names the file (and line, key) and says what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
using ompl_manip_test::resource;
namespace fs = std::filesystem;

namespace
{
    fs::path tempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        fs::path d =
            fs::temp_directory_path() / ("ompl_manip_model_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }

    std::string writeFile(const fs::path &p, const std::string &content)
    {
        std::ofstream out(p, std::ios::binary);
        out << content;
        return p.string();
    }

    /** \brief The InputError thrown while loading \e xml as "bad.urdf" (what(), file, line), or what() = "". */
    struct Caught
    {
        std::string what, file, key, message;
        int line{0};
    };

    Caught loadString(const std::string &xml, const std::string &srdf = "")
    {
        Caught c;
        try
        {
            RobotModel::loadUrdfString(xml, "bad.urdf", "", ResourceResolver(), srdf);
        }
        catch (const InputError &e)
        {
            c = {e.what(), e.file(), e.key(), e.message(), e.line()};
        }
        return c;
    }

    /** \brief A two-link robot with \e joint between them (line 3 onwards). */
    std::string robotWith(const std::string &joint, const std::string &linkExtra = "")
    {
        return "<robot name=\"r\">\n"
               "<link name=\"a\">" +
               linkExtra + "</link>" + (joint.empty() ? "" : "<link name=\"b\"/>") + "\n" + joint + "\n</robot>\n";
    }
}  // namespace

TEST(ModelErrors, MalformedXmlGivesFileAndLine)
{
    const fs::path d = tempDir();
    const std::string path = writeFile(d / "broken.urdf",
                                       "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n"
                                       "  <link name=\"a\">\n  </lnk>\n</robot>\n");
    try
    {
        RobotModel::loadUrdfFile(path);
        FAIL() << "no exception";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 3);  // tinyxml2 reports the line of the element left open
        EXPECT_STREQ(e.what(),
                     (path + ":3: malformed XML: XML_ERROR_MISMATCHED_ELEMENT (XMLElement name=link)").c_str());
    }
    const std::string missing = (d / "none.urdf").string();
    EXPECT_EQ(loadString("").what, "bad.urdf: malformed XML: the document is empty");
    try
    {
        RobotModel::loadUrdfFile(missing);
        FAIL() << "no exception";
    }
    catch (const InputError &e)
    {
        EXPECT_STREQ(e.what(), (missing + ": URDF file does not exist or is not a regular file").c_str());
    }
    EXPECT_EQ(loadString("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>").what,
              "bad.urdf:2: expected root element <robot>, got <sdf>");
    fs::remove_all(d);
}

TEST(ModelErrors, MissingMeshListsTheUri)
{
    const Caught c = loadString(robotWith(
        "", "<collision><geometry><mesh filename=\"package://nopkg/meshes/arm.stl\"/></geometry></collision>"));
    EXPECT_EQ(c.file, "bad.urdf");
    EXPECT_EQ(c.key, "link 'a' <collision> 0 <mesh>");
    EXPECT_EQ(c.line, 2);
    EXPECT_EQ(c.message.rfind("cannot find resource 'package://nopkg/meshes/arm.stl' (tried: ", 0), 0u) << c.what;
}

TEST(ModelErrors, UnreadableMeshNamesBoth)
{
    const fs::path d = tempDir();
    writeFile(d / "junk.stl", "not a mesh");
    const std::string urdf = writeFile(
        d / "r.urdf", robotWith("", "<collision><geometry><mesh filename=\"junk.stl\"/></geometry></collision>"));
    try
    {
        RobotModel::loadUrdfFile(urdf);
        FAIL() << "no exception";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), urdf);
        EXPECT_EQ(e.message().rfind("mesh 'junk.stl': " + (d / "junk.stl").string() + ": assimp could not read", 0), 0u)
            << e.what();
    }
    fs::remove_all(d);
}

TEST(ModelErrors, UnknownSrdfLinkNamesFileAndLink)
{
    const fs::path d = tempDir();
    const std::string srdf = writeFile(d / "r.srdf",
                                       "<robot name=\"pr2_like\">\n"
                                       "  <disable_collisions link1=\"base_link\" link2=\"torso_link\"/>\n"
                                       "  <disable_collisions link1=\"base_link\" link2=\"l_hand\"/>\n"
                                       "</robot>\n");
    try
    {
        RobotModel::loadUrdfFile(resource("urdf/pr2_like.urdf"), ResourceResolver(), srdf);
        FAIL() << "no exception";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), srdf);
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "disable_collisions link2");
        EXPECT_EQ(e.message().rfind("unknown link 'l_hand' (robot 'pr2_like' has: base_link, torso_link, ", 0), 0u)
            << e.what();
    }
    const std::string noAttr = writeFile(d / "n.srdf", "<robot name=\"x\"><disable_collisions link1=\"a\"/></robot>");
    const Caught c = loadString(robotWith(""), noAttr);
    EXPECT_EQ(c.what, noAttr + ":1: disable_collisions link2: missing attribute");
    const Caught m = loadString(robotWith(""), (d / "missing.srdf").string());
    EXPECT_EQ(m.what, (d / "missing.srdf").string() + ": SRDF file does not exist or is not a regular file");
    const std::string broken =
        writeFile(d / "b.srdf", "<robot>\n<disable_collisions link1=\"a\" link2=\"b\">\n</robot>");
    EXPECT_EQ(loadString(robotWith(""), broken).what,
              broken + ":2: malformed XML: XML_ERROR_MISMATCHED_ELEMENT (XMLElement name=disable_collisions)");
    fs::remove_all(d);
}

TEST(ModelErrors, NonFiniteValuesNameJointOrLink)
{
    const std::string j =
        "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<origin xyz=\"nan 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
    EXPECT_EQ(loadString(robotWith(j)).what,
              "bad.urdf:3: joint 'j1' <origin> xyz: expected 3 finite numbers, got 'nan 0 0' (NaN or infinite)");
    const std::string k =
        "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<limit lower=\"-inf\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
    EXPECT_EQ(loadString(robotWith(k)).what,
              "bad.urdf:3: joint 'j1' <limit> lower: expected a finite number, got '-inf' (NaN or infinite)");
    const std::string rpy =
        "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
        "<origin rpy=\"0 0\"/></joint>";
    EXPECT_EQ(loadString(robotWith(rpy)).what,
              "bad.urdf:3: joint 'j1' <origin> rpy: expected 3 finite numbers, got '0 0'");
    EXPECT_EQ(loadString(robotWith("",
                                   "<collision><origin xyz=\"0 0 x\"/><geometry><sphere radius=\"1\"/></geometry>"
                                   "</collision>"))
                  .what,
              "bad.urdf:2: link 'a' <collision> 0 <origin> xyz: expected 3 finite numbers, got '0 0 x'");
    EXPECT_EQ(loadString(robotWith("", "<collision><geometry><box size=\"1 -1 1\"/></geometry></collision>")).what,
              "bad.urdf:2: link 'a' <collision> 0 <box> size: expected positive values, got '1 -1 1'");
    EXPECT_EQ(loadString(robotWith("",
                                   "<collision><geometry><mesh filename=\"m.stl\" scale=\"1 0 1\"/></geometry>"
                                   "</collision>"))
                  .what,
              "bad.urdf:2: link 'a' <collision> 0 <mesh> scale: expected non-zero factors, got '1 0 1'");
}

TEST(ModelErrors, InvalidLimitsAndAxes)
{
    const std::string j =
        "<joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint>";
    EXPECT_EQ(loadString(robotWith(j)).what,
              "bad.urdf:3: joint 'elbow' <limit>: expected lower <= upper, got lower=1 > upper=-1");
    const std::string a =
        "<joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
        "<axis xyz=\"0 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
    EXPECT_EQ(loadString(robotWith(a)).what,
              "bad.urdf:3: joint 'slide' <axis> xyz: expected a non-zero axis, got '0 0 0'");
}

TEST(ModelErrors, UrdfdomRejectionsCarryItsReason)
{
    // a revolute joint without <limit>
    const Caught c =
        loadString(robotWith("<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>"));
    EXPECT_EQ(c.file, "bad.urdf");
    EXPECT_EQ(c.message.rfind("urdfdom could not parse the URDF: ", 0), 0u) << c.what;
    EXPECT_NE(c.message.find("limit"), std::string::npos) << c.what;
    // two roots
    const Caught r = loadString("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/></robot>");
    EXPECT_EQ(r.message.rfind("urdfdom could not parse the URDF: ", 0), 0u) << r.what;
    EXPECT_NE(r.message.find("root"), std::string::npos) << r.what;
    // joint to an unknown link
    const Caught u =
        loadString(robotWith("<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"zz\"/></joint>"));
    EXPECT_NE(u.message.find("zz"), std::string::npos) << u.what;
}

TEST(ModelErrors, BadMimicJoints)
{
    const std::string xml =
        "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n"
        "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"ghost\"/></joint>\n"
        "</robot>";
    EXPECT_EQ(loadString(xml).what,
              "bad.urdf:3: joint 'j' <mimic>: mimics 'ghost', which is not a 1-DOF joint of the robot");
    const std::string fixedTarget =
        "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
        "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
        "<joint name=\"j\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"f\"/></joint>\n"
        "</robot>";
    EXPECT_EQ(loadString(fixedTarget).what, "bad.urdf:4: joint 'j' <mimic>: mimics fixed joint 'f'");
    const std::string cycle =
        "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
        "<joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><mimic joint=\"j2\"/></joint>\n"
        "<joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"j1\"/></joint>\n"
        "</robot>";
    EXPECT_EQ(loadString(cycle).message, "mimic joints form a cycle");
}

TEST(ModelErrors, LinksThatAreNotATreeNameTheFileAndTheJoint)
{
    auto errorOf = [](const std::string &file)
    {
        try
        {
            RobotModel::loadUrdfFile(file);
        }
        catch (const InputError &e)
        {
            return e;
        }
        return InputError("", "", "no error");
    };
    // A cycle of links apart from the root (each has one parent; a recursive traversal would never end).
    const std::string cycle = resource("bad/robot_cycle.urdf");
    InputError e = errorOf(cycle);
    EXPECT_EQ(e.file(), cycle);
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.key(), "joint 'b_c'");
    EXPECT_EQ(e.message(), "the joints form a cycle of links d -> b -> c -> d (the links of a URDF form a tree)");
    // The root leads into a cycle: the link entered twice has two parents.
    const std::string twoParentsCycle = resource("bad/robot_cycle_two_parents.urdf");
    e = errorOf(twoParentsCycle);
    EXPECT_EQ(e.file(), twoParentsCycle);
    EXPECT_EQ(e.key(), "link 'b'");
    EXPECT_EQ(e.message().rfind("has two parent joints, 'a_b' and 'd_b'", 0), 0u) << e.what();
    // A link with two parents and no cycle: named as such, with the file and the line.
    const std::string twoParents = resource("bad/two_parents.urdf");
    EXPECT_STREQ(errorOf(twoParents).what(),
                 (twoParents + ":13: link 'forearm': has two parent joints, 'elbow' and 'shortcut' (the links of a "
                               "URDF form a tree: each link has at most one parent)")
                     .c_str());
    // Every link has a parent: urdfdom finds no root.
    const Caught loop = loadString(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
        "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
        "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>");
    EXPECT_EQ(loop.file, "bad.urdf");
    EXPECT_NE(loop.message.find("root"), std::string::npos) << loop.what;
}
