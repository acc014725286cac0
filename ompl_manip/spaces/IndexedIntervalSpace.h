// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <string>
#include <vector>

namespace ompl_manip
{
    /** \brief One bounded real parameter [lower, upper] of an indexed interval space. If \e wraps (only allowed
        when upper - lower >= 2 pi - 1e-9, i.e. a full turn of a rotation parameter), distances and interpolation
        use the shorter way around the circle and values are wrapped back into the interval. */
    struct IntervalParameter
    {
        double lower{0.0};
        double upper{0.0};
        bool wraps{false};
    };

    /** \brief Uniform value in [lower, upper] through \e rng (lower if the interval is empty or a point). This is
        THE sampling rule shared by the grasp/placement samplers and ManipulationContext. */
    inline double sampleIntervalUniform(ompl::RNG &rng, double lower, double upper)
    {
        return lower < upper ? rng.uniformReal(lower, upper) : lower;
    }

    /** \brief True if [lower, upper] spans a full turn (2 pi, up to 1e-9 rad), so an angle in it may wrap. */
    bool spansFullTurn(double lower, double upper);

    /** \brief The classes of an IndexedIntervalSpace, one per entry of \e items: class i has the parameters
        intervalsOf(items[i]), in order. GraspSpace (a problem's grasp classes) and PlacementSpace (its placement
        regions) build their spaces with it: only the parameters of one entry differ between them. */
    template <typename Item, typename IntervalsOf>
    std::vector<std::vector<IntervalParameter>> classIntervals(const std::vector<Item> &items, IntervalsOf intervalsOf)
    {
        std::vector<std::vector<IntervalParameter>> classes;
        classes.reserve(items.size());
        for (const Item &item : items)
            classes.push_back(intervalsOf(item));
        return classes;
    }

    /** \brief Common base of GraspSpace and PlacementSpace: the disjoint union of boxes ("classes") B_0..B_{n-1},
        class i having its own list of parameters, each bounded by its own interval. A state is (class index,
        values[0..maxDimension())); entries past the class's own dimension are kept at 0.

        Metric (documented choice):
        - same class: Euclidean distance between the parameter vectors, where a wrapping parameter contributes its
          angular distance (in [0, pi]) instead of the plain difference (metres and radians are mixed unweighted,
          like OMPL's compound spaces with unit weights);
        - different classes: the constant classDistance() = 1 + (largest same-class distance of any class), with
          no parameter term. Parameters of different classes are not comparable (different dimension and
          meaning), and adding a parameter term would break the triangle inequality with wrapped angles; this
          constant keeps distance() a true metric and makes every other class farther than any state of one's own.

        Interpolation: within one class, componentwise linear (the short way round for wrapping parameters);
        between classes, a jump: the result is \e from for t < 0.5 and \e to for t >= 0.5. t = 0 and t = 1 give
        exactly \e from and \e to. */
    class IndexedIntervalSpace : public ompl::base::StateSpace
    {
    public:
        class StateType : public ompl::base::State
        {
        public:
            /** \brief Index of the class (grasp class or placement region). */
            int index{0};
            /** \brief maxDimension() parameter values (allocated by the space). */
            double *values{nullptr};
        };

        /** \brief \e classes[i] = the parameters of class i. Throws Exception if there is no class, an interval is
            reversed or not finite, or a wrapping parameter does not span a full turn. \e what names the space in
            error messages. */
        IndexedIntervalSpace(std::vector<std::vector<IntervalParameter>> classes, const std::string &what);

        std::size_t classCount() const
        {
            return classes_.size();
        }
        /** \brief Number of parameters of class \e i. */
        std::size_t classDimension(std::size_t i) const
        {
            return classes_.at(i).size();
        }
        const std::vector<IntervalParameter> &classParameters(std::size_t i) const
        {
            return classes_.at(i);
        }
        /** \brief Number of values stored per state (largest class dimension). */
        std::size_t maxDimension() const
        {
            return maxDim_;
        }
        /** \brief Distance between two states of different classes (see class documentation). */
        double classDistance() const
        {
            return classDistance_;
        }

        /** \brief maxDimension(): the continuous dimension (the class index is discrete and not counted). */
        unsigned int getDimension() const override;
        /** \brief classDistance() with several classes, else the diameter of the single class. */
        double getMaximumExtent() const override;
        /** \brief Sum over classes of the volume of the class's box (a 0-dimensional class counts 1). */
        double getMeasure() const override;
        /** \brief Clamps the index into [0, classCount()), wraps wrapping parameters, clamps every parameter into
            its interval and zeroes the unused entries. NaN values are left as they are. */
        void enforceBounds(ompl::base::State *state) const override;
        /** \brief Index valid and each of the class's parameters finite and within its interval (+-1e-12). */
        bool satisfiesBounds(const ompl::base::State *state) const override;
        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        unsigned int getSerializationLength() const override;
        void serialize(void *serialization, const ompl::base::State *state) const override;
        void deserialize(ompl::base::State *state, const void *serialization) const override;
        /** \brief Same index and the class's parameters equal within 2 machine epsilons. */
        bool equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        void printState(const ompl::base::State *state, std::ostream &out) const override;

    private:
        /** \brief Same-class distance for class \e cls. */
        double paramDistance(int cls, const double *a, const double *b) const;

        std::vector<std::vector<IntervalParameter>> classes_;
        std::size_t maxDim_{0};
        double maxDiameter_{0.0};
        double classDistance_{1.0};
    };

    /** \brief Default sampler of an IndexedIntervalSpace. sampleUniform: class index uniform (all classes equally
        likely, rng_.uniformInt) then each parameter by sampleIntervalUniform() in order. sampleUniformNear and
        sampleGaussian stay in the class of \e near / \e mean and perturb each parameter (uniform in
        [v - distance, v + distance], resp. Gaussian with \e stdDev), then enforceBounds(). */
    class IndexedIntervalSampler : public ompl::base::StateSampler
    {
    public:
        explicit IndexedIntervalSampler(const IndexedIntervalSpace *space);
        void sampleUniform(ompl::base::State *state) override;
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;
        /** \brief This sampler's random generator (e.g. to set a local seed in tests). */
        ompl::RNG &rng()
        {
            return rng_;
        }

    private:
        const IndexedIntervalSpace *space_;
    };
}  // namespace ompl_manip
