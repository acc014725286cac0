// SPDX-License-Identifier: BSD-3-Clause
// Mesh loading (binary STL, binary STL whose header starts with "solid", ASCII STL, OBJ, COLLADA with units and
// up axis, scale), resource resolution, and rigid bodies from URDF.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "ompl_manip/model/BodyLoader.h"
#include "ompl_manip/model/MeshLoader.h"
#include "ompl_manip/model/ResourceResolver.h"
#include "ompl_manip/model/RobotModel.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

using namespace ompl_manip;
using ompl_manip_test::resource;
namespace fs = std::filesystem;

namespace
{
    /** \brief A fresh directory for this test under the system temp dir. */
    fs::path tempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        fs::path d = fs::temp_directory_path() / ("ompl_manip_model_" + std::to_string(::getpid()) + "_" +
                                                  info->test_suite_name() + "_" + info->name());
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }

    void writeFile(const fs::path &p, const std::string &content)
    {
        fs::create_directories(p.parent_path());
        std::ofstream out(p, std::ios::binary);
        out << content;
    }

    // Tetrahedron (0,0,0) (1,0,0) (0,2,0) (0,0,3), outward faces: volume 1.
    const float tetra[4][3][3] = {{{0, 0, 0}, {0, 2, 0}, {1, 0, 0}},
                                  {{0, 0, 0}, {1, 0, 0}, {0, 0, 3}},
                                  {{0, 0, 0}, {0, 0, 3}, {0, 2, 0}},
                                  {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}}};

    /** \brief Binary STL: 80-byte header, uint32 count, 50 bytes per facet (normal, 3 vertices, attribute). */
    void writeBinaryStl(const fs::path &p, const std::string &header)
    {
        std::string data(80, ' ');
        std::memcpy(&data[0], header.data(), std::min<std::size_t>(header.size(), 80));
        const std::uint32_t n = 4;
        data.append(reinterpret_cast<const char *>(&n), 4);
        for (const auto &f : tetra)
        {
            const float normal[3] = {0, 0, 0};
            data.append(reinterpret_cast<const char *>(normal), 12);
            data.append(reinterpret_cast<const char *>(f), 36);
            data.append(2, '\0');
        }
        ASSERT_EQ(data.size(), 84u + 50u * n);
        writeFile(p, data);
    }

    /** \brief Signed volume (divergence theorem): positive for a closed mesh with outward triangles. */
    double signedVolume(const TriangleMesh &m)
    {
        double v = 0.0;
        for (const auto &t : m.triangles)
            v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
        return v;
    }

    std::set<std::tuple<double, double, double>> vertexSet(const TriangleMesh &m, double round = 1e6)
    {
        std::set<std::tuple<double, double, double>> s;
        for (const auto &v : m.vertices)
            s.emplace(std::round(v.x() * round) / round, std::round(v.y() * round) / round,
                      std::round(v.z() * round) / round);
        return s;
    }

    using V = std::tuple<double, double, double>;

    void expectTetra(const TriangleMesh &m, const Eigen::Vector3d &s)
    {
        EXPECT_EQ(m.triangles.size(), 4u);
        EXPECT_EQ(m.vertices.size(), 4u);  // corners joined
        EXPECT_EQ(vertexSet(m), (std::set<V>{{0, 0, 0}, {s.x(), 0, 0}, {0, 2 * s.y(), 0}, {0, 0, 3 * s.z()}}));
        EXPECT_NEAR(signedVolume(m), std::abs(s.prod()), 1e-9);
    }

    std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(MeshLoader, BinaryStl)
{
    const fs::path d = tempDir();
    writeBinaryStl(d / "tetra.stl", "binary tetra");
    expectTetra(*loadMesh((d / "tetra.stl").string()), Eigen::Vector3d::Ones());
    expectTetra(*loadMesh((d / "tetra.stl").string(), Eigen::Vector3d(2, 3, 0.5)), Eigen::Vector3d(2, 3, 0.5));
    fs::remove_all(d);
}

TEST(MeshLoader, BinaryStlWhoseHeaderStartsWithSolid)
{
    const fs::path d = tempDir();
    writeBinaryStl(d / "solid_header.stl", "solid tetra exported by a CAD tool");
    const auto m = loadMesh((d / "solid_header.stl").string());
    expectTetra(*m, Eigen::Vector3d::Ones());
    fs::remove_all(d);
}

TEST(MeshLoader, AsciiStlAndScale)
{
    expectTetra(*loadMesh(resource("meshes/tetra_ascii.stl")), Eigen::Vector3d::Ones());
    expectTetra(*loadMesh(resource("meshes/tetra_ascii.stl"), Eigen::Vector3d(0.001, 0.001, 0.001)),
                Eigen::Vector3d(0.001, 0.001, 0.001));
}

TEST(MeshLoader, MirroringScaleKeepsTrianglesOutward)
{
    const auto m = loadMesh(resource("meshes/tetra_ascii.stl"), Eigen::Vector3d(-1, 1, 1));
    EXPECT_EQ(vertexSet(*m), (std::set<V>{{0, 0, 0}, {-1, 0, 0}, {0, 2, 0}, {0, 0, 3}}));
    EXPECT_NEAR(signedVolume(*m), 1.0, 1e-9);
}

TEST(MeshLoader, ObjWithAQuadIsTriangulated)
{
    const auto m = loadMesh(resource("meshes/pyramid.obj"), Eigen::Vector3d(1, 1, 0.5));
    EXPECT_EQ(m->triangles.size(), 6u);
    EXPECT_EQ(m->vertices.size(), 5u);
    EXPECT_EQ(vertexSet(*m), (std::set<V>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}}));
    // pyramid volume = base * height / 3 = 4 * 1 / 3
    EXPECT_NEAR(std::abs(signedVolume(*m)), 4.0 / 3.0, 1e-9);
}

TEST(MeshLoader, ColladaUnitNodeTransformAndUpAxis)
{
    // centimetres, Z_UP, node translated by 5 cm along x: file coordinates kept, in metres
    const auto z = loadMesh(resource("meshes/tetra_cm_zup.dae"));
    EXPECT_EQ(z->triangles.size(), 4u);
    EXPECT_EQ(vertexSet(*z), (std::set<V>{{0.05, 0, 0}, {0.15, 0, 0}, {0.05, 0.2, 0}, {0.05, 0, 0.3}}));
    EXPECT_NEAR(signedVolume(*z), 0.1 * 0.2 * 0.3 / 6.0, 1e-9);  // assimp stores floats

    // the same file declared Y_UP: its +y goes to +z (rotation of +90 deg about x)
    std::ifstream in(resource("meshes/tetra_cm_zup.dae"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto pos = text.find("Z_UP");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, 4, "Y_UP");
    const fs::path d = tempDir();
    writeFile(d / "tetra_yup.dae", text);
    const auto y = loadMesh((d / "tetra_yup.dae").string(), Eigen::Vector3d(1, 1, 2));
    EXPECT_EQ(vertexSet(*y), (std::set<V>{{0.05, 0, 0}, {0.15, 0, 0}, {0.05, 0, 0.4}, {0.05, -0.3, 0}}));
    fs::remove_all(d);
}

TEST(MeshLoader, CachedByPathAndScale)
{
    const auto a = loadMesh(resource("meshes/pyramid.obj"));
    const auto b = loadMesh(resource("meshes/../meshes/pyramid.obj"));
    const auto c = loadMesh(resource("meshes/pyramid.obj"), Eigen::Vector3d(2, 2, 2));
    EXPECT_EQ(a.get(), b.get());
    EXPECT_NE(a.get(), c.get());
    EXPECT_EQ(a->source, fs::absolute(resource("meshes/pyramid.obj")).lexically_normal().string());
}

TEST(MeshLoader, BadFilesNameTheFile)
{
    const fs::path d = tempDir();
    const std::string missing = (d / "missing.stl").string();
    EXPECT_EQ(errorOf([&] { loadMesh(missing); }), missing + ": mesh file does not exist or is not a regular file");
    const char garbage[] = "\x01\x02 not a mesh at all";
    writeFile(d / "garbage.stl", std::string(garbage, sizeof(garbage) - 1));
    const std::string g = errorOf([&] { loadMesh((d / "garbage.stl").string()); });
    EXPECT_EQ(g.rfind((d / "garbage.stl").string() + ": assimp could not read the mesh", 0), 0u) << g;
    writeFile(d / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
    const std::string p = errorOf([&] { loadMesh((d / "points.obj").string()); });
    EXPECT_EQ(p.rfind((d / "points.obj").string() + ": ", 0), 0u) << p;
    EXPECT_FALSE(p.empty());
    EXPECT_EQ(errorOf([&] { loadMesh(resource("meshes/pyramid.obj"), Eigen::Vector3d(1, 0, 1)); }),
              resource("meshes/pyramid.obj") +
                  ": invalid mesh scale (1.000000, 0.000000, 1.000000): expected finite non-zero factors");
    fs::remove_all(d);
}

TEST(ResourceResolver, PackagesFilesAndRelativePaths)
{
    const fs::path d = tempDir();
    writeFile(d / "share" / "my_robot" / "meshes" / "a.stl", "x");
    writeFile(d / "ws" / "src" / "renamed_dir" / "package.xml", "<package><name> other_pkg </name></package>");
    writeFile(d / "ws" / "src" / "renamed_dir" / "meshes" / "b.stl", "x");
    writeFile(d / "urdf" / "robot.urdf", "");
    writeFile(d / "urdf" / "meshes" / "c.stl", "x");
    writeFile(d / "mapped" / "meshes" / "e.stl", "x");
    const std::string referring = (d / "urdf" / "robot.urdf").string();

    ResourceResolver r({(d / "share").string()});
    r.addSearchPath((d / "ws" / "src").string());
    r.addPackage("mapped_pkg", (d / "mapped").string());
    EXPECT_EQ(r.searchPaths().size(), 2u);
    EXPECT_EQ(r.resolve("package://my_robot/meshes/a.stl", referring), (d / "share/my_robot/meshes/a.stl").string());
    EXPECT_EQ(r.resolve("package://other_pkg/meshes/b.stl", referring),
              (d / "ws/src/renamed_dir/meshes/b.stl").string());
    EXPECT_EQ(r.resolve("package://mapped_pkg/meshes/e.stl", referring), (d / "mapped/meshes/e.stl").string());
    // unknown package: the rest relative to the referring file's directory
    EXPECT_EQ(r.resolve("package://unknown/meshes/c.stl", referring), (d / "urdf/meshes/c.stl").string());
    EXPECT_EQ(r.resolve("meshes/c.stl", referring), (d / "urdf/meshes/c.stl").string());
    EXPECT_EQ(r.resolve("my_robot/meshes/a.stl", referring), (d / "share/my_robot/meshes/a.stl").string());
    EXPECT_EQ(r.resolve("file://" + (d / "mapped/meshes/e.stl").string(), referring),
              (d / "mapped/meshes/e.stl").string());

    const std::string msg = errorOf([&] { r.resolve("package://my_robot/meshes/nope.stl", referring); });
    EXPECT_EQ(msg.rfind(referring + ": cannot find resource 'package://my_robot/meshes/nope.stl' (tried: " +
                            (d / "share/my_robot/meshes/nope.stl").string(),
                        0),
              0u)
        << msg;
    EXPECT_EQ(
        errorOf([&] { r.resolve("http://example.org/a.stl", referring); }),
        referring + ": unsupported URI scheme in 'http://example.org/a.stl' (expected package://, file:// or a path)");
    fs::remove_all(d);
}

TEST(BodyLoader, RigidBodyInRootFrameWithMeshAndScale)
{
    const RigidBody b = loadRigidBodyUrdf(resource("urdf/object_two_links.urdf"));
    EXPECT_EQ(b.name, "mug");
    ASSERT_EQ(b.geometries.size(), 2u);
    EXPECT_EQ(b.geometries[0].shape.type, Shape::Type::Cylinder);
    EXPECT_TRUE(b.geometries[0].origin.isApprox(Pose(Eigen::Translation3d(0, 0, 0.05))));
    const CollisionGeometry &h = b.geometries[1];
    EXPECT_EQ(h.label, "link 'handle' collision 0");
    ASSERT_EQ(h.shape.type, Shape::Type::Mesh);
    expectTetra(*h.shape.mesh, Eigen::Vector3d(0.01, 0.01, 0.01));
    // handle frame: translation (0.05, 0, 0.05) then yaw 90 deg; collision origin (0, 0, 0.01) in it
    const Pose expected = Pose(Eigen::Translation3d(0.05, 0, 0.05)) *
                          Pose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())) *
                          Pose(Eigen::Translation3d(0, 0, 0.01));
    EXPECT_TRUE(h.origin.isApprox(expected, 1e-12));
    // a mesh vertex (1, 0, 0) * 0.01 lands at (0.05, 0.01, 0.06) in the body frame
    const Eigen::Vector3d p = h.origin * Eigen::Vector3d(0.01, 0, 0);
    EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.05, 0.01, 0.06), 1e-12));
}

TEST(BodyLoader, SharedSceneBodies)
{
    OMPL_MANIP_REQUIRE_SHARED_DATA();
    const std::string dir = ompl_manip_test::sharedData() + "/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/";
    const RigidBody table = loadRigidBodyUrdf(dir + "table.urdf");
    EXPECT_FALSE(table.geometries.empty());
    for (const auto &g : table.geometries)
        EXPECT_EQ(g.shape.type, Shape::Type::Box);
    const RigidBody obstacles = loadRigidBodyUrdf(dir + "obstacles.urdf");
    EXPECT_FALSE(obstacles.geometries.empty());
}

TEST(BodyLoader, OnlyFixedJointsAndSomeGeometry)
{
    const std::string moving = R"(<robot name="door">
  <link name="frame"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="hinge" type="revolute"><parent link="frame"/><child link="leaf"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <link name="leaf"/>
</robot>)";
    EXPECT_EQ(errorOf([&] { loadRigidBodyUrdfString(moving, "door.urdf", ""); }),
              "door.urdf:3: joint 'hinge': a rigid body may only have fixed joints, got a revolute joint");
    EXPECT_EQ(
        errorOf([&] { loadRigidBodyUrdfString(R"(<robot name="ghost"><link name="a"/></robot>)", "ghost.urdf", ""); }),
        "ghost.urdf: body 'ghost' has no <collision> geometry");
    // Links in a cycle (a traversal that followed the joints would never end): the file, the line and a joint of the
    // cycle.
    const std::string cycle = resource("bad/object_cycle.urdf");
    EXPECT_EQ(
        errorOf([&] { loadRigidBodyUrdf(cycle); }),
        cycle + ":7: joint 'b_c': the joints form a cycle of links b -> c -> b (the links of a URDF form a tree)");
}

TEST(BodyLoader, ConcurrentLoadsShareCachedMeshes)
{
    // Loaders run from several threads (urdfdom's logger is swapped under a lock, the mesh cache is locked).
    const fs::path d = tempDir();
    writeBinaryStl(d / "part.stl", "solid but binary");
    const std::string urdf = (d / "part.urdf").string();
    writeFile(urdf, R"(<robot name="part"><link name="p"><collision><geometry><mesh filename="part.stl"/></geometry>
      </collision></link></robot>)");
    std::vector<RigidBody> bodies(4);
    std::vector<RobotModel::ConstPtr> robots(4);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < 4; ++i)
        threads.emplace_back(
            [&, i]
            {
                bodies[i] = loadRigidBodyUrdf(urdf);
                robots[i] = RobotModel::loadUrdfFile(resource("urdf/pr2_like.urdf"));
            });
    for (auto &t : threads)
        t.join();
    for (std::size_t i = 0; i < 4; ++i)
    {
        ASSERT_EQ(bodies[i].geometries.size(), 1u);
        EXPECT_EQ(bodies[i].geometries[0].shape.mesh.get(), bodies[0].geometries[0].shape.mesh.get());
        ASSERT_TRUE(robots[i]);
        EXPECT_EQ(robots[i]->numVariables(), 8u);
    }
    expectTetra(*bodies[0].geometries[0].shape.mesh, Eigen::Vector3d::Ones());
    fs::remove_all(d);
}

TEST(MeshLoader, ColladaWithAStrayCharacterInANumberListIsRejected)
{
    // Found by fuzz_mesh: "0$3" in a <p> makes assimp 5.2 allocate until std::bad_alloc (12 GB in 40 s).
    const std::string dae = resource("bad/stray_character.dae");
    EXPECT_EQ(errorOf([&] { loadMesh(dae); }), dae + ":21: COLLADA <p> holds '$' where only numbers belong");
    const fs::path d = tempDir();
    writeFile(d / "cut.dae", "<?xml version=\"1.0\"?>\n<COLLADA>\n  <library_geometries>\n");
    const std::string cut = errorOf([&] { loadMesh((d / "cut.dae").string()); });
    EXPECT_EQ(cut.rfind((d / "cut.dae").string() + ":", 0), 0u) << cut;
    EXPECT_NE(cut.find("malformed XML"), std::string::npos) << cut;
    fs::remove_all(d);
}

TEST(MeshLoader, BrokenAsciiStlNamesTheFileAndTheFacet)
{
    // assimp alone loads an ASCII STL cut short up to its last complete facet and says nothing.
    const std::string truncated = resource("bad/truncated_ascii.stl");
    EXPECT_EQ(errorOf([&] { loadMesh(truncated); }),
              truncated +
                  ": malformed ASCII STL: truncated: the file ends inside the facet of line 16 (after 2 "
                  "complete facets)");
    const std::string noEnd = resource("bad/no_endsolid.stl");
    EXPECT_EQ(errorOf([&] { loadMesh(noEnd); }),
              noEnd + ": malformed ASCII STL: truncated: no 'endsolid' after the last facet (4 complete facets)");
    const std::string twoVertices = resource("bad/two_vertex_facet.stl");
    EXPECT_EQ(errorOf([&] { loadMesh(twoVertices); }),
              twoVertices + ": malformed ASCII STL: the facet of line 2 has 2 vertices, expected 3");
    // Found by fuzz_mesh (fuzz/corpus/fuzz_mesh/assimp_leak_malformed_ascii_stl): bytes where "outer loop" belongs;
    // assimp failed on it ("Normal buffer size does not match position buffer size") and leaked what it had built.
    const std::string garbage = resource("bad/garbage_in_facet.stl");
    EXPECT_EQ(errorOf([&] { loadMesh(garbage); }),
              garbage + ": malformed ASCII STL: expected 'outer' at line 3, got 'ou" + std::string(8, '?') + "'");
    const fs::path d = tempDir();
    writeFile(d / "nan_normal.stl", "solid x\nfacet normal 0 0 one\nouter loop\nendloop\nendfacet\nendsolid\n");
    EXPECT_EQ(errorOf([&] { loadMesh((d / "nan_normal.stl").string()); }),
              (d / "nan_normal.stl").string() +
                  ": malformed ASCII STL: expected 3 numbers after 'normal' at line 2, got 'one'");
    // A facet on one line (the name of a solid is the rest of its line, for assimp too).
    writeFile(d / "one_line.stl",
              "solid a\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop "
              "endfacet endsolid a");
    EXPECT_EQ(loadMesh((d / "one_line.stl").string())->triangles.size(), 1u);
    // The same facets with their end load: 4 triangles.
    EXPECT_EQ(loadMesh(resource("meshes/tetra_ascii.stl"))->triangles.size(), 4u);

    // A binary STL whose header starts with "solid" (BinaryStlWhoseHeaderStartsWithSolid loads it) one byte short
    // is neither binary nor ASCII STL.
    writeBinaryStl(d / "solid_header.stl", "solid tetra exported by a CAD tool");
    std::ifstream in(d / "solid_header.stl", std::ios::binary);
    const std::string binary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    writeFile(d / "short_binary.stl", binary.substr(0, binary.size() - 1));
    const std::string s = errorOf([&] { loadMesh((d / "short_binary.stl").string()); });
    EXPECT_EQ(s.rfind((d / "short_binary.stl").string() + ": malformed ASCII STL: ", 0), 0u) << s;
    writeFile(d / "empty.stl", "");
    const std::string e = errorOf([&] { loadMesh((d / "empty.stl").string()); });
    EXPECT_EQ(e.rfind((d / "empty.stl").string() + ": assimp could not read the mesh", 0), 0u) << e;
    fs::remove_all(d);
}
