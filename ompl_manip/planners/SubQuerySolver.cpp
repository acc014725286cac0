// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/SubQuerySolver.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>

#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    const std::vector<std::string> &geometricPlannerNames()
    {
        static const std::vector<std::string> names{"RRTConnect", "RRT",      "RRTstar", "LazyRRT",  "TRRT",
                                                    "BiTRRT",     "PRM",      "PRMstar", "LazyPRM",  "LazyPRMstar",
                                                    "SPARS",      "SPARStwo", "KPIECE1", "BKPIECE1", "LBKPIECE1",
                                                    "EST",        "BiEST",    "SBL",     "STRIDE",   "PDST"};
        return names;
    }

    ob::PlannerPtr allocateGeometricPlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        if (name == "RRTConnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "RRT")
            return std::make_shared<og::RRT>(si);
        if (name == "RRTstar")
            return std::make_shared<og::RRTstar>(si);
        if (name == "LazyRRT")
            return std::make_shared<og::LazyRRT>(si);
        if (name == "TRRT")
            return std::make_shared<og::TRRT>(si);
        if (name == "BiTRRT")
            return std::make_shared<og::BiTRRT>(si);
        if (name == "PRM")
            return std::make_shared<og::PRM>(si);
        if (name == "PRMstar")
            return std::make_shared<og::PRMstar>(si);
        if (name == "LazyPRM")
            return std::make_shared<og::LazyPRM>(si);
        if (name == "LazyPRMstar")
            return std::make_shared<og::LazyPRMstar>(si);
        if (name == "SPARS")
            return std::make_shared<og::SPARS>(si);
        if (name == "SPARStwo")
            return std::make_shared<og::SPARStwo>(si);
        if (name == "KPIECE1")
            return std::make_shared<og::KPIECE1>(si);
        if (name == "BKPIECE1")
            return std::make_shared<og::BKPIECE1>(si);
        if (name == "LBKPIECE1")
            return std::make_shared<og::LBKPIECE1>(si);
        if (name == "EST")
            return std::make_shared<og::EST>(si);
        if (name == "BiEST")
            return std::make_shared<og::BiEST>(si);
        if (name == "SBL")
            return std::make_shared<og::SBL>(si);
        if (name == "STRIDE")
            return std::make_shared<og::STRIDE>(si);
        if (name == "PDST")
            return std::make_shared<og::PDST>(si);
        std::string known;
        for (const std::string &n : geometricPlannerNames())
            known += (known.empty() ? "" : ", ") + n;
        throw Exception("unknown planner '" + name + "' (expected one of: " + known + ")");
    }

    namespace
    {
        /** Straight joint-space motions checked by CollisionWorld::motionValid at the context's resolution. */
        class JointMotionValidator : public ob::MotionValidator
        {
        public:
            JointMotionValidator(const ob::SpaceInformationPtr &si, ManipulationContext::ConstPtr context,
                                 std::shared_ptr<ObjectState> object)
                : ob::MotionValidator(si), context_(std::move(context)), object_(std::move(object))
            {
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2) const override
            {
                const unsigned int n = si_->getStateDimension();
                Eigen::Map<const Eigen::VectorXd> a(s1->as<ob::RealVectorStateSpace::StateType>()->values, n);
                Eigen::Map<const Eigen::VectorXd> b(s2->as<ob::RealVectorStateSpace::StateType>()->values, n);
                const bool ok =
                    context_->withinBounds(b) &&
                    context_->collision().motionValid(context_->data(), a, b, *object_, context_->resolution());
                ok ? valid_++ : invalid_++;
                return ok;
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2,
                             std::pair<ob::State *, double> &lastValid) const override
            {
                const unsigned int n = si_->getStateDimension();
                Eigen::Map<const Eigen::VectorXd> a(s1->as<ob::RealVectorStateSpace::StateType>()->values, n);
                Eigen::Map<const Eigen::VectorXd> b(s2->as<ob::RealVectorStateSpace::StateType>()->values, n);
                const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / context_->resolution())));
                Eigen::VectorXd q(n);
                for (int i = 1; i <= steps; ++i)
                {
                    const double t = static_cast<double>(i) / steps;
                    q = a + t * (b - a);
                    if (!context_->withinBounds(q) || context_->collision().inCollision(context_->data(), q, *object_))
                    {
                        lastValid.second = static_cast<double>(i - 1) / steps;
                        if (lastValid.first != nullptr)
                            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
                        invalid_++;
                        return false;
                    }
                }
                valid_++;
                return true;
            }

        private:
            ManipulationContext::ConstPtr context_;
            std::shared_ptr<ObjectState> object_;
        };
    }  // namespace

    SubQuerySolver::SubQuerySolver(ManipulationContext::ConstPtr context, const std::string &plannerName)
        : context_(std::move(context)), object_(std::make_shared<ObjectState>())
    {
        const unsigned int n = static_cast<unsigned int>(context_->dimension());
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        ob::RealVectorBounds b(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            b.setLow(i, context_->lower()[i]);
            b.setHigh(i, context_->upper()[i]);
        }
        space->setBounds(b);
        si_ = std::make_shared<ob::SpaceInformation>(space);
        const ManipulationContext *ctx = context_.get();
        std::shared_ptr<ObjectState> object = object_;
        si_->setStateValidityChecker(
            [ctx, object, n](const ob::State *s)
            {
                Eigen::Map<const Eigen::VectorXd> q(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
                return ctx->withinBounds(q) && !ctx->collision().inCollision(ctx->data(), q, *object);
            });
        si_->setMotionValidator(std::make_shared<JointMotionValidator>(si_, context_, object_));
        si_->setup();
        setPlannerName(plannerName);
    }

    void SubQuerySolver::setPlannerName(const std::string &name)
    {
        if (prototypes_.find(name) == prototypes_.end())
            prototypes_[name] = allocateGeometricPlanner(name, si_);
        plannerName_ = name;
    }

    void SubQuerySolver::declarePlannerParameter(ob::Planner &owner, const std::string &name)
    {
        ob::ParamSet &ps = owner.params();
        ps.declareParam<std::string>(
            name,
            [this, &ps, name](const std::string &v)
            {
                setPlannerName(v);
                ps.include(prototype()->params(), name);
            },
            [this] { return plannerName_; });
        ps.include(prototype()->params(), name);
    }

    void SubQueryBudget::setFactor(double f)
    {
        if (!(f >= 0.0) || !std::isfinite(f))
            throw Exception("SubQueryBudget: factor must be a finite number >= 0, got " + std::to_string(f));
        factor_ = f;
    }

    void SubQueryBudget::setMinTime(double seconds)
    {
        if (!(seconds > 0.0) || !std::isfinite(seconds))
            throw Exception("SubQueryBudget: minimum time must be a positive number of seconds, got " +
                            std::to_string(seconds));
        minTime_ = seconds;
    }

    void SubQueryBudget::setFullRatio(double r)
    {
        if (!(r >= 0.0 && r <= 1.0))
            throw Exception("SubQueryBudget: full-budget ratio must be in [0, 1], got " + std::to_string(r));
        fullRatio_ = r;
    }

    void SubQueryBudget::setFullShare(double share)
    {
        if (!(share >= 0.0 && share <= 1.0))
            throw Exception("SubQueryBudget: full-budget time share must be in [0, 1], got " + std::to_string(share));
        fullShare_ = share;
    }

    double SubQueryBudget::fullDrawProbability() const
    {
        return fullRatio_ * std::min(1.0, 10.0 * (fullWins_ + 1.0) / (fullDraws_ + 10.0));
    }

    void SubQueryBudget::recordFullDraw(bool won, double seconds)
    {
        ++fullDraws_;
        if (won)
            ++fullWins_;
        else
            lostFullSeconds_ += std::max(0.0, seconds);
    }

    void SubQueryBudget::recordPlanningTime(double seconds)
    {
        plannedSeconds_ += std::max(0.0, seconds);
    }

    double SubQueryBudget::budget(double limit, ompl::RNG &rng, double *adaptive) const
    {
        double a = limit;  // the adaptive budget
        bool full = false;
        if (factor_ > 0.0 && !times_.empty())
        {
            // drawn before the quantile so that the number of RNG draws does not depend on the recorded times
            full = rng.uniform01() < fullDrawProbability();
            std::vector<double> t = times_;
            // the 90 % quantile; the largest time while there are fewer than minSamples_
            const auto k = t.size() < minSamples_ ? t.size() - 1
                                                  : static_cast<std::size_t>(0.9 * static_cast<double>(t.size() - 1));
            std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(k), t.end());
            a = std::min(limit, std::max(minTime_, factor_ * t[k]));
        }
        else if (factor_ > 0.0)
        {
            // no success of this kind yet: the pool's budget (or the whole limit), halved for each failure of this
            // kind (the first Cage transfers, all infeasible, had the 0.1 s that the first transits had needed)
            if (pooled_ != nullptr)
            {
                const double b = pooled_->budget(limit, rng, &a);
                full = b > a;
            }
            if (failures_ > 0)
            {
                if (pooled_ == nullptr)
                    full = rng.uniform01() < fullDrawProbability();
                a = std::max(std::min(a, minTime_), a / std::pow(2.0, std::min(failures_, 60u)));
            }
        }
        if (adaptive != nullptr)
            *adaptive = a;
        return full && fullDrawAffordable() ? limit : a;
    }

    void SubQueryBudget::recordFailure()
    {
        if (times_.empty())
            ++failures_;
    }

    void SubQueryBudget::record(double seconds)
    {
        times_.push_back(seconds);
        if (pooled_ != nullptr)
            pooled_->record(seconds);
    }

    const ob::PlannerPtr &SubQuerySolver::prototype() const
    {
        return prototypes_.at(plannerName_);
    }

    void SubQuerySolver::setTimeLimit(double seconds)
    {
        if (!(seconds > 0.0))
            throw Exception("SubQuerySolver: time limit must be positive, got " + std::to_string(seconds));
        timeLimit_ = seconds;
    }

    bool SubQuerySolver::solve(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                               std::vector<Eigen::VectorXd> &path, const ob::PlannerTerminationCondition *outer)
    {
        path.clear();
        *object_ = object;
        const ManipulationContext &c = *context_;
        if (!c.withinBounds(a) || !c.withinBounds(b))
            return false;
        if (c.collision().inCollision(c.data(), a, object) || c.collision().inCollision(c.data(), b, object))
            return false;
        if (straightLine(a, b, object, path))
        {
            ++straightLines_;
            if (budget_ != nullptr)
                budget_->record(0.0);  // a success that needed no planning time
            return true;
        }
        if (outer != nullptr && (*outer)())
            return false;
        ++plannerCalls_;
        ob::PlannerPtr planner = allocateGeometricPlanner(plannerName_, si_);
        // copy only the values that differ from a fresh instance's: a getter read before setup() may report a
        // value its setter would take literally (OMPL 1.5's PRM reports max_nearest_neighbors = 0 until its
        // connection strategy exists, and setting 0 leaves its roadmap without a single edge)
        for (const auto &p : prototype()->params().getParams())
        {
            const std::string value = p.second->getValue();
            if (planner->params().hasParam(p.first) && planner->params().getParam(p.first)->getValue() != value)
                planner->params().setParam(p.first, value);
        }
        auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
        const unsigned int n = si_->getStateDimension();
        ob::ScopedState<> s(si_), g(si_);
        for (unsigned int i = 0; i < n; ++i)
        {
            s[i] = a[i];
            g[i] = b[i];
        }
        pdef->setStartAndGoalStates(s, g);
        planner->setProblemDefinition(pdef);
        double adaptive = timeLimit_;
        double limit = budget_ != nullptr && budgetRng_ != nullptr ? budget_->budget(timeLimit_, *budgetRng_, &adaptive)
                                                                   : timeLimit_;
        if (!fullDraws_)
            limit = adaptive;
        const ompl::time::point start = ompl::time::now();
        planner->setup();
        const ob::PlannerTerminationCondition timed = ob::timedPlannerTerminationCondition(limit);
        const ob::PlannerStatus st =
            planner->solve(outer != nullptr ? ob::plannerOrTerminationCondition(*outer, timed) : timed);
        const double seconds = ompl::time::seconds(ompl::time::now() - start);
        const bool solved = st == ob::PlannerStatus::EXACT_SOLUTION;
        // a query stopped from outside (time limit, another racer) tells nothing about its budget
        if (budget_ != nullptr && (solved || !(outer != nullptr && (*outer)())))
        {
            budget_->recordPlanningTime(seconds);
            // a full-budget draw (the budget is above the adaptive one) wins if it needed more than the latter
            if (limit > adaptive)
                budget_->recordFullDraw(solved && seconds > adaptive, seconds);
            if (!solved)
                budget_->recordFailure();
        }
        if (!solved)
            return false;
        if (budget_ != nullptr)
            budget_->record(seconds);
        const auto *pg = pdef->getSolutionPath()->as<og::PathGeometric>();
        path.reserve(pg->getStateCount());
        for (std::size_t k = 0; k < pg->getStateCount(); ++k)
            path.emplace_back(Eigen::Map<const Eigen::VectorXd>(
                pg->getState(k)->as<ob::RealVectorStateSpace::StateType>()->values, n));
        path.front() = a;
        path.back() = b;
        simplify(path, object, simplifyTime_);
        return true;
    }

    bool SubQuerySolver::straightLine(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                                      std::vector<Eigen::VectorXd> &path) const
    {
        const ManipulationContext &c = *context_;
        if (!c.withinBounds(a) || !c.withinBounds(b) ||
            !c.collision().motionValid(c.data(), a, b, object, c.resolution()))
            return false;
        path = {a, b};
        return true;
    }

    void SubQuerySolver::simplify(std::vector<Eigen::VectorXd> &path, const ObjectState &object, double seconds)
    {
        if (path.size() <= 2 || seconds <= 0.0)
            return;
        *object_ = object;
        const unsigned int n = si_->getStateDimension();
        og::PathGeometric pg(si_);
        ob::State *st = si_->allocState();
        for (const Eigen::VectorXd &q : path)
        {
            for (unsigned int i = 0; i < n; ++i)
                st->as<ob::RealVectorStateSpace::StateType>()->values[i] = q[i];
            pg.append(st);
        }
        si_->freeState(st);
        og::PathSimplifier simplifier(si_);
        const ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(seconds);
        simplifier.reduceVertices(pg);
        if (!ptc)
            simplifier.shortcutPath(pg);
        const Eigen::VectorXd a = path.front(), b = path.back();
        path.clear();
        for (std::size_t k = 0; k < pg.getStateCount(); ++k)
            path.emplace_back(Eigen::Map<const Eigen::VectorXd>(
                pg.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values, n));
        path.front() = a;
        path.back() = b;
    }
}  // namespace ompl_manip
