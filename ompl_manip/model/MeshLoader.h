// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <string>

#include "ompl_manip/model/Geometry.h"

namespace ompl_manip
{
    /** \brief Loads a triangle mesh (binary or ASCII STL, including binary STL whose header starts with "solid";
        COLLADA .dae with its unit and up-axis: the file's up axis becomes +z, so a Z_UP file keeps its own
        coordinates; Wavefront .obj) through assimp, merges all its sub-meshes with their node transforms, joins
        identical vertices, and applies \e scale per axis (a mirroring scale flips the triangles so they stay
        outward). Meshes are cached by (absolute path, scale) so links sharing a file share the geometry; thread-safe.
        Throws InputError naming the file when it is missing, unreadable or holds no triangles, or when \e scale
        has a zero or non-finite factor. */
    TriangleMeshPtr loadMesh(const std::string &path, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());
}  // namespace ompl_manip
