// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/IndexedIntervalSpace.h"

namespace ompl_manip
{
    /** \brief Uniform random grasp of class \e gc (index \e cls): each parameter uniform in [lower, upper] by
        sampleIntervalUniform(), in order. Used by GraspSpace's sampler and ManipulationContext::sampleGrasp(). */
    Grasp sampleGraspOfClass(const GraspClass &gc, int cls, ompl::RNG &rng);

    /** \brief The grasp space G = union of the continuous grasp classes G_i (paper section 2): state = (class index,
        class parameters in metres / radians), each parameter bounded by its own interval. A rotation parameter whose
        interval spans a full turn (2 pi) wraps (angular distance, short-way interpolation); every other parameter,
        including rotations over a smaller interval, is a plain bounded interval. Distance and interpolation: see
        IndexedIntervalSpace (different classes are classDistance() apart; interpolation jumps at t >= 0.5). */
    class GraspSpace : public IndexedIntervalSpace
    {
    public:
        /** \brief Built from problem->grasps (copied at construction). Throws Exception if there is no grasp class
            or an interval is invalid. */
        explicit GraspSpace(ManipulationProblem::ConstPtr problem);

        const ManipulationProblem &problem() const
        {
            return *problem_;
        }
        /** \brief Writes \e g into \e state. Throws Exception if the class index is out of range or the parameter
            count differs from the class's dimension. Values are copied as they are (no clamping). */
        void graspToState(const Grasp &g, ompl::base::State *state) const;
        /** \brief The grasp stored in \e state (throws Exception if its class index is out of range). */
        Grasp stateToGrasp(const ompl::base::State *state) const;

    private:
        ManipulationProblem::ConstPtr problem_;
    };
}  // namespace ompl_manip
