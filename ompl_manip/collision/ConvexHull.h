// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_manip/model/Geometry.h"

namespace ompl_manip
{
    /** \brief Convex hull of \e points (qhull, triangulated output) as a closed triangle mesh whose triangles are
        ordered counter-clockwise seen from outside, holding only the hull's vertices, in the frame of the points.
        Returns false, with the reason in \e why, when the points span no volume (fewer than 4 points, or all
        coplanar) or qhull fails; \e hull is then left empty. */
    bool computeConvexHull(const std::vector<Eigen::Vector3d> &points, TriangleMesh &hull, std::string *why = nullptr);
}  // namespace ompl_manip
