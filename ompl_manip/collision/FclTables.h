// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <fcl/narrowphase/detail/collision_func_matrix.h>
#include <fcl/narrowphase/detail/distance_func_matrix.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

namespace ompl_manip
{
    namespace fcl_tables
    {
        /** \brief The narrow-phase solver used by every check (FCL's default, as fcl::collide uses it). */
        using Solver = fcl::detail::GJKSolver_libccd<double>;
        using CollideFunction = fcl::detail::CollisionFunctionMatrix<Solver>::CollisionFunc;
        using DistanceFunction = fcl::detail::DistanceFunctionMatrix<Solver>::DistanceFunc;

        /** \brief FCL 0.7's own collision function for node types (\e a, \e b), taken from the same table
            fcl::collide() dispatches through; nullptr when FCL does not support the pair. As in fcl::collide, a
            BVH must be passed first when the other geometry is a shape. */
        CollideFunction collideFunction(fcl::NODE_TYPE a, fcl::NODE_TYPE b);

        /** \brief Same for fcl::distance(). */
        DistanceFunction distanceFunction(fcl::NODE_TYPE a, fcl::NODE_TYPE b);

        /** \brief "box", "sphere", "convex", "mesh (OBBRSS BVH)", ... for messages. */
        const char *nodeTypeName(fcl::NODE_TYPE t);
    }  // namespace fcl_tables
}  // namespace ompl_manip
