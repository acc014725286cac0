// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/collision/ConvexHull.h"

#include <libqhull_r/qhull_ra.h>

#include <cstdio>
#include <memory>
#include <unordered_map>

namespace ompl_manip
{
    namespace
    {
        struct FileCloser
        {
            void operator()(FILE *f) const
            {
                if (f != nullptr)
                    std::fclose(f);
            }
        };
    }  // namespace

    bool computeConvexHull(const std::vector<Eigen::Vector3d> &points, TriangleMesh &hull, std::string *why)
    {
        hull.vertices.clear();
        hull.triangles.clear();
        if (points.size() < 4)
        {
            if (why != nullptr)
                *why = "a convex hull needs at least 4 points, got " + std::to_string(points.size());
            return false;
        }
        std::vector<coordT> coords(3 * points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            for (int k = 0; k < 3; ++k)
                coords[3 * i + k] = points[i][k];

        // qhull reports errors on a stream: keep them for the message instead of printing them.
        std::unique_ptr<FILE, FileCloser> err(std::tmpfile());
        qhT qhStorage;
        qhT *qh = &qhStorage;
        qh_zero(qh, err.get());
        char options[] = "qhull Qt";
        const int exitCode =
            qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, err.get());
        bool ok = exitCode == 0;
        if (ok)
        {
            std::unordered_map<int, int> remap;
            auto index = [&](vertexT *v)
            {
                const int id = qh_pointid(qh, v->point);
                auto it = remap.find(id);
                if (it != remap.end())
                    return it->second;
                const int n = static_cast<int>(hull.vertices.size());
                remap.emplace(id, n);
                hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
                return n;
            };
            facetT *facet;
            FORALLfacets
            {
                if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3)
                {
                    ok = false;
                    break;
                }
                int ids[3];
                int k = 0;
                vertexT *vertex, **vertexp;
                FOREACHvertex_(facet->vertices)
                {
                    ids[k++] = index(vertex);
                }
                const Eigen::Vector3d &a = hull.vertices[ids[0]], &b = hull.vertices[ids[1]],
                                      &c = hull.vertices[ids[2]];
                const Eigen::Vector3d normal(facet->normal[0], facet->normal[1], facet->normal[2]);
                if ((b - a).cross(c - a).dot(normal) < 0.0)
                    std::swap(ids[1], ids[2]);
                hull.triangles.emplace_back(ids[0], ids[1], ids[2]);
            }
            if (!ok && why != nullptr)
                *why = "qhull returned a non-triangular facet";
        }
        else if (why != nullptr)
        {
            std::string msg;
            std::rewind(err.get());
            char buf[256];
            while (msg.size() < 400 && std::fgets(buf, sizeof buf, err.get()) != nullptr)
                msg += buf;
            while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
                msg.pop_back();
            *why = "qhull failed (exit code " + std::to_string(exitCode) + ", points coplanar or degenerate?)" +
                   (msg.empty() ? std::string() : ": " + msg);
        }
        qh_freeqhull(qh, !qh_ALL);
        int curLong = 0, totLong = 0;
        qh_memfreeshort(qh, &curLong, &totLong);
        if (!ok)
        {
            hull.vertices.clear();
            hull.triangles.clear();
        }
        return ok;
    }
}  // namespace ompl_manip
