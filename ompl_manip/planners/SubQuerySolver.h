// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ompl_manip/spaces/ManipulationContext.h"

namespace ompl_manip
{
    /** \brief Allocates an OMPL geometric planner by name on \e si: RRTConnect, RRT, RRTstar, LazyRRT, TRRT, BiTRRT,
        PRM, PRMstar, LazyPRM, LazyPRMstar, SPARS, SPARStwo, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, SBL, STRIDE,
        PDST. Throws Exception listing the known names otherwise. */
    ompl::base::PlannerPtr allocateGeometricPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief Names accepted by allocateGeometricPlanner(). */
    const std::vector<std::string> &geometricPlannerNames();

    /** \brief Adaptive time budget of planner sub-queries (ManipulationPlanner gives its transit solver one and its
        transfer solver another). Successful queries record their planning time (straight-line successes
        0 s: where nearly every feasible transfer is a straight line, as on MobM, planner transfers mostly fail);
        a query gets min(limit, max(minTime(), factor() * q)) with q the 90 % quantile of the recorded times (their
        largest while there are fewer than minSamples(); while there is none, the pooled budget, or the whole limit,
        halved for each failure of this kind), except a fraction fullRatio() of queries (drawn with the given RNG, so
        a seeded run is reproducible) that get the whole limit, as long as the lost ones of those took at most
        fullShare() of the planning time of this kind. Rationale: in every problem measured, successful
        sub-queries take a few milliseconds while failing ones (mostly infeasible: a transfer the object cannot make)
        burn their whole budget; the full-budget draws keep hard but feasible queries possible. factor() = 0 disables
        it. */
    class SubQueryBudget
    {
    public:
        void setFactor(double f);
        double factor() const
        {
            return factor_;
        }
        void setMinTime(double seconds);
        double minTime() const
        {
            return minTime_;
        }
        void setFullRatio(double r);
        double fullRatio() const
        {
            return fullRatio_;
        }
        /** \brief Caps the time of lost full-budget draws: a draw happens only while the lost ones took at most
            \e share of this kind's planner time (recordPlanningTime()); in [0, 1]. */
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
            first transfers use the transits' times). */
        void setPooled(std::shared_ptr<SubQueryBudget> pooled)
        {
            pooled_ = std::move(pooled);
        }
        /** \brief The budget of the next query whose fixed limit is \e limit (seconds). With \e adaptive (if
            not null), the budget the query would have had without a full-budget draw (equal to the result when
            there was none). */
        double budget(double limit, ompl::RNG &rng, double *adaptive = nullptr) const;
        /** \brief Records the planning time of a successful query. */
        void record(double seconds);
        /** \brief Records a query that failed (not one interrupted from outside). While none of this kind has
            succeeded, each failure halves the budget (not below minTime(); full-budget draws still happen). */
        void recordFailure();
        /** \brief Records the outcome of a query that had a full-budget draw and took \e seconds: \e won if it
            succeeded after more than the adaptive budget (it needed the draw). The draws become rarer while they
            keep losing: their probability is fullRatio() * min(1, 10 (wins + 1) / (draws + 10)), so after 40 draws
            that all lost it is a fifth of fullRatio(); every win raises it again. The seconds of lost draws count
            against fullShare(). */
        void recordFullDraw(bool won, double seconds);
        /** \brief Records the planning time of a planner query of this kind that ran to its end (solved or not;
            not a straight line): the time that fullShare() is a share of. */
        void recordPlanningTime(double seconds);
        /** \brief The current probability of a full-budget draw (see recordFullDraw()). */
        double fullDrawProbability() const;
        /** \brief Whether the lost full-budget draws leave room for another: their seconds <= fullShare() x the
            recorded planning time (true before the first lost draw). */
        bool fullDrawAffordable() const
        {
            return lostFullSeconds_ <= fullShare_ * plannedSeconds_;
        }
        /** \brief Forgets the recorded times and draws (a new problem), also the pooled ones. */
        void clear()
        {
            times_.clear();
            fullDraws_ = fullWins_ = failures_ = 0;
            lostFullSeconds_ = plannedSeconds_ = 0.0;
            if (pooled_ != nullptr)
                pooled_->clear();
        }

    private:
        double factor_{4.0}, minTime_{0.01}, fullRatio_{0.2}, fullShare_{0.1};
        double lostFullSeconds_{0.0}, plannedSeconds_{0.0};
        unsigned int minSamples_{5};
        unsigned int fullDraws_{0}, fullWins_{0}, failures_{0};
        std::vector<double> times_;
        std::shared_ptr<SubQueryBudget> pooled_;
    };

    /** \brief Transit or transfer sub-query solver on the group's joint space with the object in a fixed
        ObjectState (at rest at a placement, or attached at a grasp). Tries the straight joint-space motion first,
        then an OMPL planner chosen by name (RRTConnect by default) within a time budget, then shortcuts the path.
        The planner's parameters live on one prototype instance per planner name (prototype()->params()); each query
        runs a fresh instance with the prototype's values copied. Not thread-safe (one solver per planner thread). */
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
        /** \brief Maximum time of one planner query, seconds. */
        void setTimeLimit(double seconds);
        double timeLimit() const
        {
            return timeLimit_;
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
        /** \brief Uses \e budget (null: none) for the planner's time, drawing with \e rng (must outlive the solver). */
        void setBudget(std::shared_ptr<SubQueryBudget> budget, ompl::RNG *rng)
        {
            budget_ = std::move(budget);
            budgetRng_ = rng;
        }
        /** \brief Time spent shortcutting one result, seconds (0: no simplification). */
        void setSimplifyTime(double seconds)
        {
            simplifyTime_ = seconds;
        }
        double simplifyTime() const
        {
            return simplifyTime_;
        }

        /** \brief Joint-space path from \e a to \e b (both included) collision-free with \e object, checked at the
            context's resolution. The planner stops after timeLimit() (or the budget's share of it) or when \e outer
            (if not null) becomes true. */
        bool solve(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                   std::vector<Eigen::VectorXd> &path, const ompl::base::PlannerTerminationCondition *outer = nullptr);
        /** \brief The straight joint-space motion from \e a to \e b (both within bounds, every state collision-free
            with \e object at the context's resolution): \e path = {a, b}. No planner, no budget record; solve() tries
            it first. */
        bool straightLine(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                          std::vector<Eigen::VectorXd> &path) const;
        /** \brief Shortcuts \e path (endpoints kept) for at most \e seconds with \e object. */
        void simplify(std::vector<Eigen::VectorXd> &path, const ObjectState &object, double seconds);

        /** \brief The joint-space SpaceInformation (validity = bounds + no collision with the current object). */
        const ompl::base::SpaceInformationPtr &spaceInformation() const
        {
            return si_;
        }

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
        ManipulationContext::ConstPtr context_;
        ompl::base::SpaceInformationPtr si_;
        std::shared_ptr<ObjectState> object_;
        std::string plannerName_;
        std::map<std::string, ompl::base::PlannerPtr> prototypes_;
        std::shared_ptr<SubQueryBudget> budget_;
        ompl::RNG *budgetRng_{nullptr};
        bool fullDraws_{true};
        double timeLimit_{0.1};
        double simplifyTime_{0.02};
        unsigned int plannerCalls_{0}, straightLines_{0};
    };
}  // namespace ompl_manip
