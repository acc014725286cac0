// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/MeshLoader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>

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

    void collect(const aiScene *scene, const aiNode *node, const Eigen::Matrix4d &parent, ompl_manip::TriangleMesh &out)
    {
        const Eigen::Matrix4d T = parent * toEigen(node->mTransformation);
        const bool mirrored = T.topLeftCorner<3, 3>().determinant() < 0.0;
        for (unsigned int k = 0; k < node->mNumMeshes; ++k)
        {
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
                Eigen::Vector3i t(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
                if (mirrored)
                    std::swap(t[1], t[2]);
                out.triangles.push_back(t);
            }
        }
        for (unsigned int c = 0; c < node->mNumChildren; ++c)
            collect(scene, node->mChildren[c], T, out);
    }

    std::string cacheKey(const std::string &path, const Eigen::Vector3d &scale)
    {
        char buf[128];
        std::snprintf(buf, sizeof(buf), "|%.17g|%.17g|%.17g", scale.x(), scale.y(), scale.z());
        return path + buf;
    }
}  // namespace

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
    std::string ext = std::filesystem::path(path).extension().string();
    for (auto &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".dae")
        rootT.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    collect(scene, scene->mRootNode, rootT, *mesh);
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
