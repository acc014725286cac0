// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief Allocates a geometric planner by name on \e si: one of OMPL's (RRTConnect, RRT, RRTstar, LazyRRT, TRRT,
        BiTRRT, PRM, PRMstar, LazyPRM, LazyPRMstar, SPARS, SPARStwo, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, SBL,
        STRIDE, PDST) or one given to registerGeometricPlanner(). Throws Exception listing the known names
        otherwise. */
    ompl::base::PlannerPtr allocateGeometricPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief Names accepted by allocateGeometricPlanner(): OMPL's planners, then the registered ones. */
    std::vector<std::string> geometricPlannerNames();

    /** \brief Makes "transit_planner" / "transfer_planner" / "stall_transfer_planner" (and allocateGeometricPlanner())
        accept \e name, a planner
        of the caller's made by \e allocator on the sub-queries' joint-space SpaceInformation (a RealVectorStateSpace
        of the group's joints, with a validity checker and a motion validator that count the collision checks).
        A second registration of \e name replaces the first; OMPL's names cannot be replaced, and "none" (no stall
        planner) is no name (Exception). Register
        before the planners that select it are made: their parameter's range suggestion lists the names known then.
        Thread-safe. */
    void registerGeometricPlanner(const std::string &name, const ompl::base::PlannerAllocator &allocator);

    /** \brief Adaptive work budget of planner sub-queries (ManipulationPlanner gives its transit solver one and its
        transfer solver another). Work is counted in collision checks (CollisionData::checks: configurations checked
        by the sub-query's validity checker and motion validator), never in seconds, so that a seed fixes the run on
        any machine and under any load. Successful queries record their work (straight-line successes 0: where
        nearly every feasible transfer is a straight line, as on MobM, planner transfers mostly fail); a query gets
        min(limit, max(minWork(), factor() * q)) with q the 90 % quantile of the recorded work of the last
        kWindow successes (their largest while there are fewer than minSamples(); while there is none, the pooled
        budget, or the whole limit, halved for each failure of this kind), except a fraction fullRatio() of queries
        (drawn with the given RNG) that get the whole limit, as long as the lost ones of those did at most
        fullShare() of the planning work of this kind. Rationale: in every problem measured, successful sub-queries
        are short while failing ones (mostly infeasible: a transfer the object cannot make) use their whole budget;
        the full-budget draws keep hard but feasible queries possible. factor() = 0 disables it. */
    class SubQueryBudget
    {
    public:
        /** \brief The successes the quantile is taken over (the most recent ones): memory stays bounded however long
            a run lasts. */
        static constexpr std::size_t kWindow = 1024;

        void setFactor(double f);
        double factor() const
        {
            return factor_;
        }
        /** \brief The least budget of a query (collision checks, > 0). */
        void setMinWork(double checks);
        double minWork() const
        {
            return minWork_;
        }
        void setFullRatio(double r);
        double fullRatio() const
        {
            return fullRatio_;
        }
        /** \brief Caps the work of lost full-budget draws: a draw happens only while the lost ones did at most
            \e share of this kind's planning work (recordPlanningWork()); in [0, 1]. */
        void setFullShare(double share);
        double fullShare() const
        {
            return fullShare_;
        }
        unsigned int minSamples() const
        {
            return minSamples_;
        }
        /** \brief Also records into \e pooled, and uses its budget while this one has recorded nothing (e.g. the
            first transfers use the transits' work). */
        void setPooled(std::shared_ptr<SubQueryBudget> pooled)
        {
            pooled_ = std::move(pooled);
        }
        /** \brief The budget (collision checks) of the next query whose fixed limit is \e limit. With \e adaptive
            (if not null), the budget the query would have had without a full-budget draw (equal to the result when
            there was none). */
        double budget(double limit, ompl::RNG &rng, double *adaptive = nullptr) const;
        /** \brief Records the work of a successful query. */
        void record(double checks);
        /** \brief Records a query that failed (not one interrupted from outside). While none of this kind has
            succeeded, each failure halves the budget (not below minWork(); full-budget draws still happen). */
        void recordFailure();
        /** \brief Records the outcome of a query that had a full-budget draw and did \e checks of work: \e won if it
            succeeded after more than the adaptive budget (it needed the draw). The draws become rarer while they
            keep losing: their probability is fullRatio() * min(1, 10 (wins + 1) / (draws + 10)), so after 40 draws
            that all lost it is a fifth of fullRatio(); every win raises it again. The work of lost draws counts
            against fullShare(). */
        void recordFullDraw(bool won, double checks);
        /** \brief Records the work of a planner query of this kind that ran to its end (solved or not; not a
            straight line): the work that fullShare() is a share of. */
        void recordPlanningWork(double checks);
        /** \brief The current probability of a full-budget draw (see recordFullDraw()). */
        double fullDrawProbability() const;
        /** \brief Whether the lost full-budget draws leave room for another: their work <= fullShare() x the recorded
            planning work (true before the first lost draw). */
        bool fullDrawAffordable() const
        {
            return lostFullWork_ <= fullShare_ * plannedWork_;
        }
        /** \brief Forgets the recorded work and draws (a new problem), also the pooled ones. */
        void clear();

    private:
        /** \brief The adaptive budget from this kind's own successes (there is at least one). */
        double fromSuccesses(double limit) const;

        double factor_{8.0}, minWork_{4000.0}, fullRatio_{0.2}, fullShare_{0.1};
        double lostFullWork_{0.0}, plannedWork_{0.0};
        unsigned int minSamples_{5};
        unsigned int fullDraws_{0}, fullWins_{0}, failures_{0};
        /** \brief The last kWindow successes' work, in the order recorded (a ring) and sorted. */
        std::vector<double> recent_, sorted_;
        std::size_t next_{0};
        std::shared_ptr<SubQueryBudget> pooled_;
    };

    /** \brief Transit or transfer sub-query solver on the group's joint space with the object in a fixed
        ObjectState (at rest at a placement, or attached at a grasp). Tries the straight joint-space motion first,
        then an OMPL planner chosen by name (RRTConnect by default) within a work budget (collision checks, see
        SubQueryBudget), then shortcuts the path; while stalled (setStalled()), a stall planner chosen by name runs
        instead, if one is set. The planner's parameters live on one prototype instance per planner
        name (prototype()->params()); each query runs a fresh instance with the prototype's values copied, and its
        state sampler is seeded from the budget's RNG, so that a query's outcome depends only on its inputs and that
        RNG (for RRTConnect, whose only randomness is its sampler, even when other threads plan at the same time).
        Not thread-safe (one solver per planner thread). */
    class SubQuerySolver
    {
    public:
        explicit SubQuerySolver(ManipulationContext::ConstPtr context, const std::string &plannerName = "RRTConnect");

        /** \brief Selects the planner by name (throws Exception for an unknown name). */
        void setPlannerName(const std::string &name);
        const std::string &plannerName() const
        {
            return plannerName_;
        }
        /** \brief Declares on \e owner's params() the parameter \e name that selects this solver's planner, and
            includes the selected planner's parameters there as "name.PARAM" (again after each selection). The
            solver must live as long as \e owner. */
        void declarePlannerParameter(ompl::base::Planner &owner, const std::string &name);
        /** \brief The prototype of the selected planner (whose params() are copied onto each query's planner). */
        const ompl::base::PlannerPtr &prototype() const;

        /** \brief Selects the planner that runs the planner queries instead of the selected one while the solver is
            stalled (setStalled()), by name; "none" (or an empty name): the selected one runs then too. Throws
            Exception for an unknown name. Unlike the selected planner, whose every query runs a fresh instance,
            the stall planner's queries share one instance (cleared after each, set up again only when its
            prototype's values change: OMPL warns at a second setup()), made when the RNG is set (or the
            name changes with one set): a planner with generators of its own (LBKPIECE1's cell choices) seeds them
            from OMPL's seed sequence when it is made, and the solvers of racing planners make theirs on the calling
            thread, before the race, in a fixed order, so that a seed fixes their runs too. */
        void setStallPlannerName(const std::string &name);
        /** \brief The stall planner's name, "none" for none. */
        const std::string &stallPlannerName() const
        {
            return stallPlannerName_;
        }
        /** \brief As declarePlannerParameter(), for the stall planner ("none" accepted, no parameters then). */
        void declareStallPlannerParameter(ompl::base::Planner &owner, const std::string &name);
        /** \brief While \e on, planner queries run the stall planner (if there is one). */
        void setStalled(bool on)
        {
            stalled_ = on;
        }
        /** \brief The planner the next planner query runs: the stall planner while stalled, else the selected one. */
        const std::string &activePlannerName() const
        {
            return stalled_ && stallPlannerName_ != kNoPlanner ? stallPlannerName_ : plannerName_;
        }
        /** \brief The name that selects no stall planner. */
        static const std::string kNoPlanner;
        /** \brief The joint-space step (rad/m) at which this solver checks motions: its sub-planners' motion
            validator, straightLine() and shortcut() without an explicit one. The solver's own (a planner sets it on
            its solvers, ResolutionScope), so that planners on one SpaceInformation never change each other's; a new
            solver starts at the context's resolution(). Throws Exception unless \e step is finite and > 0. */
        void setResolution(double step);
        double resolution() const
        {
            return resolution_->load();
        }
        /** \brief Maximum work of one planner query (collision checks, >= 1). */
        void setWorkLimit(double checks);
        double workLimit() const
        {
            return workLimit_;
        }
        /** \brief With false, queries get the adaptive budget even when a full-budget draw comes up (queries whose
            failure costs little, e.g. ManipulationPlanner's regrasp removal). */
        void setFullDraws(bool on)
        {
            fullDraws_ = on;
        }
        bool fullDraws() const
        {
            return fullDraws_;
        }
        /** \brief Uses \e budget (null: none, every query gets workLimit()) for the planner's work. */
        void setBudget(std::shared_ptr<SubQueryBudget> budget)
        {
            budget_ = std::move(budget);
        }
        const std::shared_ptr<SubQueryBudget> &budget() const
        {
            return budget_;
        }
        /** \brief The RNG that draws the budgets' full-budget draws, seeds each query's state sampler and draws the
            shortcuts of its result (must outlive its use; null: no query may run). Setting one also makes the stall
            planner's instance (see setStallPlannerName()). */
        void setRng(ompl::RNG *rng);
        /** \brief Shortcut attempts on each planned result (0: none). */
        void setShortcutSteps(unsigned int steps)
        {
            shortcutSteps_ = steps;
        }
        unsigned int shortcutSteps() const
        {
            return shortcutSteps_;
        }

        /** \brief Joint-space path from \e a to \e b (both included) collision-free with \e object, checked at the
            solver's resolution(). The planner stops after workLimit() collision checks (or the budget's share of
            them) or when \e outer (if not null) becomes true. */
        bool solve(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                   std::vector<Eigen::VectorXd> &path, const ompl::base::PlannerTerminationCondition *outer = nullptr);
        /** \brief The straight joint-space motion from \e a to \e b (both within bounds, every state collision-free
            with \e object at resolution()): \e path = {a, b}. No planner, no budget record; solve() tries
            it first. */
        bool straightLine(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                          std::vector<Eigen::VectorXd> &path) const;
        /** \brief A check of a straight joint-space motion from its first to its second argument. */
        using MotionCheck = std::function<bool(const Eigen::VectorXd &, const Eigen::VectorXd &)>;
        /** \brief Shortcuts \e path (endpoints kept) with \e object: \e steps times, two points drawn uniformly
            along the path's length (with \e rng) are joined by a straight motion if it is shorter than the path
            between them, collision-free at \e resolution (0: resolution()) and, if given, passes \e confirm (e.g. a
            finer check: candidates are cheap, only accepted ones pay for it). As OMPL's
            PathSimplifier::shortcutPath, but with the given RNG and a count instead of a time. The path never gets
            longer. */
        void shortcut(std::vector<Eigen::VectorXd> &path, const ObjectState &object, unsigned int steps, ompl::RNG &rng,
                      double resolution = 0.0, const MotionCheck &confirm = {});

        /** \brief The joint-space SpaceInformation (validity = bounds + no collision with the current object). */
        const ompl::base::SpaceInformationPtr &spaceInformation() const
        {
            return si_;
        }

        /** \brief Collision checks of this solver's queries so far (planner and straight-line, on every thread the
            planner uses). */
        std::uint64_t work() const;

        /** \brief Number of planner calls (straight-line successes excluded) and straight-line successes. */
        unsigned int plannerCalls() const
        {
            return plannerCalls_;
        }
        unsigned int straightLines() const
        {
            return straightLines_;
        }

    private:
        /** \brief The active planner for the query a -> b: a fresh instance with its prototype's parameters, or the
            stall planner's instance; \e setUp tells whether it needs setup() (a fresh one, or the stall planner's
            instance when new or when the prototype's values changed). */
        ompl::base::PlannerPtr makePlanner(const Eigen::VectorXd &a, const Eigen::VectorXd &b, bool &setUp);
        /** \brief Makes stallInstance_ (or drops it: no stall planner, or no RNG). */
        void makeStallInstance();
        /** \brief The prototype of \e name (allocated on first use; throws Exception for an unknown name). */
        const ompl::base::PlannerPtr &prototypeOf(const std::string &name);
        /** \brief Declares on \e owner's params() the string parameter \e name read by \e get and set by \e select
            (an error names the parameter), including the parameters of the planner \e included() returns (none if
            null) as "name.PARAM", again after each selection. */
        void declareSelector(ompl::base::Planner &owner, const std::string &name,
                             std::function<void(const std::string &)> select, std::function<std::string()> get,
                             std::function<const ompl::base::Planner *()> included, const std::string &range);

        ManipulationContext::ConstPtr context_;
        ompl::base::SpaceInformationPtr si_;
        std::shared_ptr<ObjectState> object_;
        std::shared_ptr<std::atomic<std::uint64_t>> work_;
        /** \brief Shared with the motion validator of si_. */
        std::shared_ptr<std::atomic<double>> resolution_;
        std::string plannerName_, stallPlannerName_{kNoPlanner};
        /** \brief The stall planner's instance (null while there is no stall planner or no RNG). */
        ompl::base::PlannerPtr stallInstance_;
        /** \brief The prototype's parameter values the stall planner's instance was last set up with. */
        std::map<std::string, std::string> stallInstanceParams_;
        bool stalled_{false};
        std::map<std::string, ompl::base::PlannerPtr> prototypes_;
        std::shared_ptr<SubQueryBudget> budget_;
        ompl::RNG *rng_{nullptr};
        bool fullDraws_{true};
        double workLimit_{50000.0};
        unsigned int shortcutSteps_{20};
        /** \brief The seed of the state sampler the next planner query allocates. */
        std::uint_fast32_t samplerSeed_{1};
        unsigned int plannerCalls_{0}, straightLines_{0};
    };

    /** \brief While it exists, the planner queries of a solver sample each given variable (a continuous joint, whose
        sampling bounds are one turn wide) in the turn centred on the given value instead of the space's own bounds:
        a query whose ends lie within a turn of each other but on either side of a bound (3.0 and 3.5 rad about
        [-pi, pi]) then starts inside its planner's bounds without a shift of its ends. The space's bounds are
        restored when it goes. */
    class SamplingWindowScope
    {
    public:
        /** \brief \e centres: (variable index, centre) pairs; none: nothing changes. */
        SamplingWindowScope(SubQuerySolver &solver, const std::vector<std::pair<unsigned int, double>> &centres);
        ~SamplingWindowScope();
        SamplingWindowScope(const SamplingWindowScope &) = delete;
        SamplingWindowScope &operator=(const SamplingWindowScope &) = delete;

    private:
        ompl::base::RealVectorStateSpace *space_{nullptr};
        ompl::base::RealVectorBounds saved_{0};
    };
}  // namespace ompl_manip
