// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <string>
#include "ompl_manip/model/Geometry.h"

namespace ompl_manip
{
    /** \brief Loads a triangle mesh (binary or ASCII STL, including binary STL whose header starts with "solid";
        COLLADA .dae with its unit and up-axis; Wavefront .obj) through assimp, merges all its sub-meshes with
        their node transforms, and applies \e scale per axis. Meshes are cached by (path, scale) so links sharing
        a file share the geometry. Throws InputError naming the file when it is missing, unreadable or holds no
        triangles. */
    TriangleMeshPtr loadMesh(const std::string &path, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());
}  // namespace ompl_manip
