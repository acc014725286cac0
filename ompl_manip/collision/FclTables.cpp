// SPDX-License-Identifier: BSD-3-Clause
// The one translation unit that instantiates FCL's dispatch tables (slow to compile, so kept apart).
#include "ompl_manip/collision/FclTables.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace ompl_manip
{
    namespace fcl_tables
    {
        namespace
        {
            bool valid(fcl::NODE_TYPE t)
            {
                return t >= 0 && t < fcl::NODE_COUNT;
            }
        }  // namespace

        CollideFunction collideFunction(fcl::NODE_TYPE a, fcl::NODE_TYPE b)
        {
            if (!valid(a) || !valid(b))
                return nullptr;
            return fcl::getCollisionFunctionLookTable<Solver>().collision_matrix[a][b];
        }

        DistanceFunction distanceFunction(fcl::NODE_TYPE a, fcl::NODE_TYPE b)
        {
            if (!valid(a) || !valid(b))
                return nullptr;
            return fcl::getDistanceFunctionLookTable<Solver>().distance_matrix[a][b];
        }

        const char *nodeTypeName(fcl::NODE_TYPE t)
        {
            switch (t)
            {
                case fcl::BV_AABB:
                    return "mesh (AABB BVH)";
                case fcl::BV_OBB:
                    return "mesh (OBB BVH)";
                case fcl::BV_RSS:
                    return "mesh (RSS BVH)";
                case fcl::BV_kIOS:
                    return "mesh (kIOS BVH)";
                case fcl::BV_OBBRSS:
                    return "mesh (OBBRSS BVH)";
                case fcl::BV_KDOP16:
                    return "mesh (KDOP16 BVH)";
                case fcl::BV_KDOP18:
                    return "mesh (KDOP18 BVH)";
                case fcl::BV_KDOP24:
                    return "mesh (KDOP24 BVH)";
                case fcl::GEOM_BOX:
                    return "box";
                case fcl::GEOM_SPHERE:
                    return "sphere";
                case fcl::GEOM_ELLIPSOID:
                    return "ellipsoid";
                case fcl::GEOM_CAPSULE:
                    return "capsule";
                case fcl::GEOM_CONE:
                    return "cone";
                case fcl::GEOM_CYLINDER:
                    return "cylinder";
                case fcl::GEOM_CONVEX:
                    return "convex hull";
                case fcl::GEOM_PLANE:
                    return "plane";
                case fcl::GEOM_HALFSPACE:
                    return "halfspace";
                case fcl::GEOM_TRIANGLE:
                    return "triangle";
                case fcl::GEOM_OCTREE:
                    return "octree";
                default:
                    return "unknown FCL node type";
            }
        }
    }  // namespace fcl_tables
}  // namespace ompl_manip
