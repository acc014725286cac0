// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/IndexedIntervalSpace.h"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * boost::math::constants::pi<double>();
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kBoundsTolerance = 1e-12;

        using StateType = IndexedIntervalSpace::StateType;

        const StateType *cast(const ompl::base::State *s)
        {
            return static_cast<const StateType *>(s);
        }
        StateType *cast(ompl::base::State *s)
        {
            return static_cast<StateType *>(s);
        }

        /** Wraps then clamps \e v into the parameter's interval. */
        double bound(const IntervalParameter &p, double v)
        {
            if (std::isnan(v))
                return v;
            if (p.wraps && std::isfinite(v) && (v < p.lower || v >= p.lower + kTwoPi))
                v -= kTwoPi * std::floor((v - p.lower) / kTwoPi);
            return std::clamp(v, p.lower, p.upper);
        }
    }  // namespace

    bool spansFullTurn(double lower, double upper)
    {
        return upper - lower >= kTwoPi - 1e-9;
    }

    IndexedIntervalSpace::IndexedIntervalSpace(std::vector<std::vector<IntervalParameter>> classes,
                                               const std::string &what)
        : classes_(std::move(classes))
    {
        setName(what + "Space" + getName());
        if (classes_.empty())
            throw Exception(what + "Space: no " + what + " class/region to build the space from");
        for (std::size_t i = 0; i < classes_.size(); ++i)
        {
            maxDim_ = std::max(maxDim_, classes_[i].size());
            double sq = 0.0;
            for (std::size_t k = 0; k < classes_[i].size(); ++k)
            {
                const IntervalParameter &p = classes_[i][k];
                if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || p.lower > p.upper)
                    throw Exception(what + "Space: class/region " + std::to_string(i) + " parameter " +
                                    std::to_string(k) + ": expected a finite interval lower <= upper, got [" +
                                    std::to_string(p.lower) + ", " + std::to_string(p.upper) + "]");
                if (p.wraps && !spansFullTurn(p.lower, p.upper))
                    throw Exception(what + "Space: class/region " + std::to_string(i) + " parameter " +
                                    std::to_string(k) + ": a wrapping parameter must span 2 pi");
                const double span = p.wraps ? kPi : p.upper - p.lower;
                sq += span * span;
            }
            maxDiameter_ = std::max(maxDiameter_, std::sqrt(sq));
        }
        classDistance_ = 1.0 + maxDiameter_;
    }

    unsigned int IndexedIntervalSpace::getDimension() const
    {
        return static_cast<unsigned int>(maxDim_);
    }

    double IndexedIntervalSpace::getMaximumExtent() const
    {
        return classes_.size() > 1 ? classDistance_ : maxDiameter_;
    }

    double IndexedIntervalSpace::getMeasure() const
    {
        double m = 0.0;
        for (const auto &c : classes_)
        {
            double v = 1.0;
            for (const IntervalParameter &p : c)
                v *= p.upper - p.lower;
            m += v;
        }
        return m;
    }

    void IndexedIntervalSpace::enforceBounds(ompl::base::State *state) const
    {
        StateType *s = cast(state);
        s->index = std::clamp(s->index, 0, static_cast<int>(classes_.size()) - 1);
        const auto &c = classes_[s->index];
        for (std::size_t k = 0; k < c.size(); ++k)
            s->values[k] = bound(c[k], s->values[k]);
        for (std::size_t k = c.size(); k < maxDim_; ++k)
            s->values[k] = 0.0;
    }

    bool IndexedIntervalSpace::satisfiesBounds(const ompl::base::State *state) const
    {
        const StateType *s = cast(state);
        if (s->index < 0 || s->index >= static_cast<int>(classes_.size()))
            return false;
        const auto &c = classes_[s->index];
        for (std::size_t k = 0; k < c.size(); ++k)
        {
            const double v = s->values[k];
            if (!(v >= c[k].lower - kBoundsTolerance && v <= c[k].upper + kBoundsTolerance))
                return false;
        }
        return true;
    }

    void IndexedIntervalSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
    {
        StateType *d = cast(destination);
        const StateType *s = cast(source);
        d->index = s->index;
        std::copy(s->values, s->values + maxDim_, d->values);
    }

    double IndexedIntervalSpace::paramDistance(int cls, const double *a, const double *b) const
    {
        const auto &c = classes_[cls];
        double sq = 0.0;
        for (std::size_t k = 0; k < c.size(); ++k)
        {
            const double d = c[k].wraps ? std::remainder(b[k] - a[k], kTwoPi) : b[k] - a[k];
            sq += d * d;
        }
        return std::sqrt(sq);
    }

    double IndexedIntervalSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        const StateType *a = cast(state1);
        const StateType *b = cast(state2);
        if (a->index != b->index)
            return classDistance_;
        return paramDistance(a->index, a->values, b->values);
    }

    unsigned int IndexedIntervalSpace::getSerializationLength() const
    {
        return static_cast<unsigned int>(sizeof(int) + maxDim_ * sizeof(double));
    }

    void IndexedIntervalSpace::serialize(void *serialization, const ompl::base::State *state) const
    {
        const StateType *s = cast(state);
        auto *out = static_cast<char *>(serialization);
        std::memcpy(out, &s->index, sizeof(int));
        std::memcpy(out + sizeof(int), s->values, maxDim_ * sizeof(double));
    }

    void IndexedIntervalSpace::deserialize(ompl::base::State *state, const void *serialization) const
    {
        StateType *s = cast(state);
        const auto *in = static_cast<const char *>(serialization);
        std::memcpy(&s->index, in, sizeof(int));
        std::memcpy(s->values, in + sizeof(int), maxDim_ * sizeof(double));
    }

    bool IndexedIntervalSpace::equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        const StateType *a = cast(state1);
        const StateType *b = cast(state2);
        if (a->index != b->index)
            return false;
        if (a->index < 0 || a->index >= static_cast<int>(classes_.size()))
            return std::equal(a->values, a->values + maxDim_, b->values);
        const std::size_t n = classes_[a->index].size();
        for (std::size_t k = 0; k < n; ++k)
            if (std::fabs(a->values[k] - b->values[k]) > 2.0 * std::numeric_limits<double>::epsilon())
                return false;
        return true;
    }

    void IndexedIntervalSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                           ompl::base::State *state) const
    {
        const StateType *a = cast(from);
        const StateType *b = cast(to);
        if (a->index != b->index || t <= 0.0 || t >= 1.0)
        {
            // different classes: jump at t >= 0.5; same class: exact endpoints
            const bool useTo = a->index != b->index ? t >= 0.5 : t >= 1.0;
            copyState(state, useTo ? to : from);
            return;
        }
        StateType *s = cast(state);
        const auto &c = classes_[a->index];
        for (std::size_t k = 0; k < c.size(); ++k)
        {
            const double va = a->values[k];
            const double vb = b->values[k];
            if (c[k].wraps)
                s->values[k] = bound(c[k], va + t * std::remainder(vb - va, kTwoPi));
            else
                s->values[k] = (1.0 - t) * va + t * vb;
        }
        for (std::size_t k = c.size(); k < maxDim_; ++k)
            s->values[k] = 0.0;
        s->index = a->index;
    }

    ompl::base::StateSamplerPtr IndexedIntervalSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<IndexedIntervalSampler>(this);
    }

    ompl::base::State *IndexedIntervalSpace::allocState() const
    {
        auto *s = new StateType();
        s->values = new double[std::max<std::size_t>(maxDim_, 1)]();
        return s;
    }

    void IndexedIntervalSpace::freeState(ompl::base::State *state) const
    {
        StateType *s = cast(state);
        delete[] s->values;
        delete s;
    }

    void IndexedIntervalSpace::printState(const ompl::base::State *state, std::ostream &out) const
    {
        const StateType *s = cast(state);
        out << getName() << " [class " << s->index << ":";
        for (std::size_t k = 0; k < maxDim_; ++k)
            out << " " << s->values[k];
        out << "]" << std::endl;
    }

    IndexedIntervalSampler::IndexedIntervalSampler(const IndexedIntervalSpace *space)
        : ompl::base::StateSampler(space), space_(space)
    {
    }

    void IndexedIntervalSampler::sampleUniform(ompl::base::State *state)
    {
        StateType *s = cast(state);
        s->index = rng_.uniformInt(0, static_cast<int>(space_->classCount()) - 1);
        const auto &c = space_->classParameters(s->index);
        for (std::size_t k = 0; k < c.size(); ++k)
            s->values[k] = sampleIntervalUniform(rng_, c[k].lower, c[k].upper);
        for (std::size_t k = c.size(); k < space_->maxDimension(); ++k)
            s->values[k] = 0.0;
    }

    void IndexedIntervalSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                   double distance)
    {
        StateType *s = cast(state);
        const StateType *n = cast(near);
        s->index = n->index;
        for (std::size_t k = 0; k < space_->maxDimension(); ++k)
            s->values[k] = rng_.uniformReal(n->values[k] - distance, n->values[k] + distance);
        space_->enforceBounds(state);
    }

    void IndexedIntervalSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
    {
        StateType *s = cast(state);
        const StateType *m = cast(mean);
        s->index = m->index;
        for (std::size_t k = 0; k < space_->maxDimension(); ++k)
            s->values[k] = rng_.gaussian(m->values[k], stdDev);
        space_->enforceBounds(state);
    }
}  // namespace ompl_manip
