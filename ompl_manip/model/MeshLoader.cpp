// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/MeshLoader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "ompl_manip/util/Exception.h"

namespace
{
    std::mutex cacheMutex;
    std::map<std::string, ompl_manip::TriangleMeshPtr> cache;

    Eigen::Matrix4d toEigen(const aiMatrix4x4 &m)
    {
        Eigen::Matrix4d r;
        r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
        return r;
    }

    /** Appends the triangles of \e node and its children to \e out; indices assimp got wrong throw InputError. */
    void collect(const std::string &path, const aiScene *scene, const aiNode *node, const Eigen::Matrix4d &parent,
                 ompl_manip::TriangleMesh &out)
    {
        const Eigen::Matrix4d T = parent * toEigen(node->mTransformation);
        const bool mirrored = T.topLeftCorner<3, 3>().determinant() < 0.0;
        for (unsigned int k = 0; k < node->mNumMeshes; ++k)
        {
            if (node->mMeshes[k] >= scene->mNumMeshes)
                throw ompl_manip::InputError(path, "",
                                             "node '" + std::string(node->mName.C_Str()) + "' refers to mesh " +
                                                 std::to_string(node->mMeshes[k]) + " of " +
                                                 std::to_string(scene->mNumMeshes));
            const aiMesh *mesh = scene->mMeshes[node->mMeshes[k]];
            const int base = static_cast<int>(out.vertices.size());
            for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
            {
                const aiVector3D &p = mesh->mVertices[v];
                out.vertices.emplace_back((T * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
            }
            for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
            {
                const aiFace &face = mesh->mFaces[f];
                if (face.mNumIndices != 3)
                    continue;  // points and lines carry no volume
                for (unsigned int i = 0; i < 3; ++i)
                    if (face.mIndices[i] >= mesh->mNumVertices)
                        throw ompl_manip::InputError(path, "",
                                                     "a face refers to vertex " + std::to_string(face.mIndices[i]) +
                                                         " of " + std::to_string(mesh->mNumVertices));
                Eigen::Vector3i t(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
                if (mirrored)
                    std::swap(t[1], t[2]);
                out.triangles.push_back(t);
            }
        }
        for (unsigned int c = 0; c < node->mNumChildren; ++c)
            collect(path, scene, node->mChildren[c], T, out);
    }

    /** True when \e bytes is a binary STL by assimp's own rule: its size is 84 + 50 * (the triangle count at byte
        80). */
    bool binaryStlSize(const std::string &bytes)
    {
        if (bytes.size() < 84)
            return false;
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, sizeof(count));  // little-endian in the file, as on x86 and ARM
        return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
    }

    /** \e word as a message shows it: at most 20 characters, bytes outside printable ASCII as '?'. */
    std::string shown(const std::string &word)
    {
        std::string w = word.size() > 20 ? word.substr(0, 17) + "..." : word;
        for (char &c : w)
            if (c < 0x20 || c > 0x7e)
                c = '?';
        return "'" + w + "'";
    }

    /** What is wrong with an ASCII STL ("" if nothing), by its grammar: solid NAME, then facets "facet normal
        N N N / outer loop / vertex X Y Z (three times) / endloop / endfacet", then endsolid NAME; several solids
        may follow each other; lower-case keywords, tokens separated by any white space (what assimp reads). assimp
       reads a file cut short up to its last complete facet and drops the rest without a word (a truncated mesh would
       load as a smaller one), and leaks what it built when it fails on a malformed one: both never reach it. */
    std::string asciiStlProblem(const std::string &text)
    {
        struct Token
        {
            std::string word;
            int line;
        };
        std::vector<Token> tokens;
        {
            std::istringstream in(text);
            std::string line, word;
            for (int lineNo = 1; std::getline(in, line); ++lineNo)
            {
                std::istringstream words(line);
                bool name = false;  // the words after "solid" / "endsolid" on its line are the solid's name
                while (words >> word)
                {
                    if (!name)
                        tokens.push_back({word, lineNo});
                    name = name || word == "solid" || word == "endsolid";
                }
            }
        }
        std::size_t k = 0;
        int facets = 0, facetLine = 0;
        const auto atLine = [&](std::size_t i) { return " at line " + std::to_string(tokens[i].line); };
        // expect(WORD): the next token is the keyword WORD, else the message says what came.
        std::string problem;
        const auto expect = [&](const char *word) -> bool
        {
            if (k >= tokens.size())
            {
                problem = facetLine > 0
                              ? "truncated: the file ends inside the facet of line " + std::to_string(facetLine) +
                                    " (after " + std::to_string(facets) + " complete facets)"
                              : "truncated: no 'endsolid' after the last facet (" + std::to_string(facets) +
                                    " complete facets)";
                return false;
            }
            if (tokens[k].word != word)
            {
                problem = std::string("expected '") + word + "'" + atLine(k) + ", got " + shown(tokens[k].word);
                return false;
            }
            ++k;
            return true;
        };
        const auto numbers = [&](int count, const char *what) -> bool
        {
            for (int n = 0; n < count; ++n)
            {
                if (k >= tokens.size())
                {
                    expect("a number");  // the truncation message
                    return false;
                }
                const char *begin = tokens[k].word.c_str();
                char *end = nullptr;
                std::strtod(begin, &end);
                if (end == begin || *end != '\0')
                {
                    problem = std::string("expected ") + std::to_string(count) + " numbers after '" + what + "'" +
                              atLine(k) + ", got " + shown(tokens[k].word);
                    return false;
                }
                ++k;
            }
            return true;
        };
        if (tokens.empty())
            return "empty file";
        while (k < tokens.size())
        {
            if (!expect("solid"))
                return problem;
            while (true)
            {
                if (k < tokens.size() && tokens[k].word == "endsolid")
                {
                    ++k;
                    break;
                }
                if (k >= tokens.size())
                {
                    expect("endsolid");  // the truncation message
                    return problem;
                }
                facetLine = tokens[k].line;
                if (!expect("facet") || !expect("normal") || !numbers(3, "normal") || !expect("outer") ||
                    !expect("loop"))
                    return problem;
                for (int v = 0; v < 3; ++v)
                {
                    if (k < tokens.size() && tokens[k].word == "endloop")
                        return "the facet of line " + std::to_string(facetLine) + " has " + std::to_string(v) +
                               " vertices, expected 3";
                    if (!expect("vertex") || !numbers(3, "vertex"))
                        return problem;
                }
                if (!expect("endloop") || !expect("endfacet"))
                    return problem;
                facetLine = 0;
                ++facets;
            }
        }
        return "";
    }

    /** Checks an STL file before assimp reads it (see asciiStlProblem); throws InputError naming it. */
    void checkStl(const std::string &path, const std::string &bytes)
    {
        const std::size_t first = bytes.find_first_not_of(" \t\r\n");
        if (binaryStlSize(bytes) || first == std::string::npos || bytes.compare(first, 5, "solid") != 0)
            return;  // binary, or not STL at all: assimp decides
        const std::string problem = asciiStlProblem(bytes);
        if (!problem.empty())
            throw ompl_manip::InputError(path, "", "malformed ASCII STL: " + problem);
    }

    /** Checks a COLLADA file before assimp reads it: well-formed XML, and the elements that hold lists of numbers
        (<p>, <v>, <vcount>, <float_array>, <int_array>, transforms) hold nothing else. assimp 5.2 does not
        advance over a stray character in such a list: a 1.3 KB file with "0$3" in a <p> made it allocate until
        std::bad_alloc (12 GB in 40 s). Throws InputError naming the file and the line. */
    void checkCollada(const std::string &path, const std::string &text)
    {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
            throw ompl_manip::InputError(path, "", std::string("malformed XML: ") + doc.ErrorStr(), doc.ErrorLineNum());
        static const std::set<std::string> numeric = {"p",      "v",      "vcount", "float_array", "int_array",
                                                      "matrix", "rotate", "scale",  "translate",   "lookat",
                                                      "skew",   "h",      "ph"};
        std::vector<const tinyxml2::XMLElement *> stack = {doc.RootElement()};
        while (!stack.empty())
        {
            const tinyxml2::XMLElement *e = stack.back();
            stack.pop_back();
            if (e == nullptr)
                continue;
            if (numeric.count(e->Name()) != 0 && e->GetText() != nullptr)
            {
                const std::string t = e->GetText();
                const std::size_t bad = t.find_first_not_of("0123456789+-.eE \t\r\n");
                if (bad != std::string::npos)
                    throw ompl_manip::InputError(path, "",
                                                 "COLLADA <" + std::string(e->Name()) + "> holds " +
                                                     shown(t.substr(bad, 1)) + " where only numbers belong",
                                                 e->GetLineNum());
            }
            for (const tinyxml2::XMLElement *c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
                stack.push_back(c);
        }
    }

    std::string cacheKey(const std::string &path, const Eigen::Vector3d &scale)
    {
        char buf[128];
        std::snprintf(buf, sizeof(buf), "|%.17g|%.17g|%.17g", scale.x(), scale.y(), scale.z());
        return path + buf;
    }
}  // namespace

namespace ompl_manip
{
    /** Forgets every cached mesh (meshes in use stay alive through their shared pointers). For the mesh fuzz
        target, which loads every input from one file name; its declaration belongs in MeshLoader.h. */
    void clearMeshCache();
}  // namespace ompl_manip

void ompl_manip::clearMeshCache()
{
    std::lock_guard<std::mutex> lock(cacheMutex);
    cache.clear();
}

ompl_manip::TriangleMeshPtr ompl_manip::loadMesh(const std::string &path, const Eigen::Vector3d &scale)
{
    if (!scale.allFinite() || scale.x() == 0.0 || scale.y() == 0.0 || scale.z() == 0.0)
        throw InputError(path, "",
                         "invalid mesh scale (" + std::to_string(scale.x()) + ", " + std::to_string(scale.y()) + ", " +
                             std::to_string(scale.z()) + "): expected finite non-zero factors");
    std::error_code ec;
    const std::string abs = std::filesystem::absolute(path, ec).lexically_normal().string();
    const std::string key = cacheKey(ec ? path : abs, scale);
    {
        std::lock_guard<std::mutex> lock(cacheMutex);
        auto it = cache.find(key);
        if (it != cache.end())
            return it->second;
    }
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path, "", "mesh file does not exist or is not a regular file");

    std::string ext = std::filesystem::path(path).extension().string();
    for (auto &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".stl" || ext == ".dae")
    {
        std::ifstream in(path, std::ios::binary);
        std::stringstream buffer;
        buffer << in.rdbuf();
        if (ext == ".stl")
            checkStl(path, buffer.str());
        else
            checkCollada(path, buffer.str());
    }

    Assimp::Importer importer;
    // Only positions matter for collision: dropping normals etc. lets JoinIdenticalVertices merge shared corners.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                            aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                            aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                            aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                            aiComponent_CAMERAS | aiComponent_MATERIALS);
    const aiScene *scene =
        importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr || scene->mRootNode == nullptr)
        throw InputError(path, "", std::string("assimp could not read the mesh: ") + importer.GetErrorString());

    auto mesh = std::make_shared<TriangleMesh>();
    mesh->source = ec ? path : abs;
    // assimp turns COLLADA scenes to its Y-up convention (after applying <unit meter=>); URDF frames are Z-up, so
    // rotate by +90 deg about x: a Z_UP file keeps its own coordinates, a Y_UP file gets its up axis on +z.
    Eigen::Matrix4d rootT = Eigen::Matrix4d::Identity();
    if (ext == ".dae")
        rootT.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    collect(path, scene, scene->mRootNode, rootT, *mesh);
    if (mesh->triangles.empty())
        throw InputError(path, "", "mesh holds no triangles");
    for (auto &v : mesh->vertices)
    {
        v = v.cwiseProduct(scale);
        if (!v.allFinite())
            throw InputError(path, "", "mesh has a non-finite vertex");
    }
    if (scale.prod() < 0.0)
        for (auto &t : mesh->triangles)
            std::swap(t[1], t[2]);

    std::lock_guard<std::mutex> lock(cacheMutex);
    auto inserted = cache.emplace(key, mesh);
    return inserted.first->second;
}
