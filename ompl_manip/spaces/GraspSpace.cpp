// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/GraspSpace.h"

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        /** \brief The parameters of grasp class \e gc as a class of the space: a rotation over a full turn wraps. */
        std::vector<IntervalParameter> graspClassIntervals(const GraspClass &gc)
        {
            std::vector<IntervalParameter> c;
            for (const GraspParameter &p : gc.params)
                c.push_back(
                    {p.lower, p.upper, p.kind == GraspParameter::Kind::Rotation && spansFullTurn(p.lower, p.upper)});
            return c;
        }
    }  // namespace

    Grasp sampleGraspOfClass(const GraspClass &gc, int cls, ompl::RNG &rng)
    {
        Grasp g;
        g.graspClass = cls;
        g.params.resize(static_cast<Eigen::Index>(gc.dimension()));
        for (std::size_t d = 0; d < gc.dimension(); ++d)
            g.params[static_cast<Eigen::Index>(d)] = sampleIntervalUniform(rng, gc.params[d].lower, gc.params[d].upper);
        return g;
    }

    GraspSpace::GraspSpace(ManipulationProblem::ConstPtr problem)
        : IndexedIntervalSpace(classIntervals(requireProblem(problem, "GraspSpace").grasps, graspClassIntervals),
                               "Grasp")
        , problem_(std::move(problem))
    {
    }

    void GraspSpace::graspToState(const Grasp &g, ompl::base::State *state) const
    {
        if (g.graspClass < 0 || g.graspClass >= static_cast<int>(classCount()))
            throw Exception("GraspSpace: grasp class index " + std::to_string(g.graspClass) + " out of range [0, " +
                            std::to_string(classCount()) + ")");
        const std::size_t n = classDimension(static_cast<std::size_t>(g.graspClass));
        if (static_cast<std::size_t>(g.params.size()) != n)
            throw Exception("GraspSpace: grasp class " + std::to_string(g.graspClass) + " expects " +
                            std::to_string(n) + " parameters, got " + std::to_string(g.params.size()));
        auto *s = state->as<StateType>();
        s->index = g.graspClass;
        for (std::size_t k = 0; k < maxDimension(); ++k)
            s->values[k] = k < n ? g.params[static_cast<Eigen::Index>(k)] : 0.0;
    }

    Grasp GraspSpace::stateToGrasp(const ompl::base::State *state) const
    {
        const auto *s = state->as<StateType>();
        if (s->index < 0 || s->index >= static_cast<int>(classCount()))
            throw Exception("GraspSpace: state has grasp class index " + std::to_string(s->index) +
                            " out of range [0, " + std::to_string(classCount()) + ")");
        const std::size_t n = classDimension(static_cast<std::size_t>(s->index));
        Grasp g;
        g.graspClass = s->index;
        g.params = Eigen::Map<const Eigen::VectorXd>(s->values, static_cast<Eigen::Index>(n));
        return g;
    }
}  // namespace ompl_manip
