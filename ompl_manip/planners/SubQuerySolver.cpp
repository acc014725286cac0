// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/SubQuerySolver.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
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
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_manip
{
    namespace
    {
        template <typename P>
        ob::PlannerAllocator allocatorOf()
        {
            return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }

        /** The planners allocateGeometricPlanner() knows: OMPL's, then the registered ones, in that order. */
        struct PlannerRegistry
        {
            std::mutex mutex;
            std::vector<std::pair<std::string, ob::PlannerAllocator>> planners{
                {"RRTConnect", allocatorOf<og::RRTConnect>()},
                {"RRT", allocatorOf<og::RRT>()},
                {"RRTstar", allocatorOf<og::RRTstar>()},
                {"LazyRRT", allocatorOf<og::LazyRRT>()},
                {"TRRT", allocatorOf<og::TRRT>()},
                {"BiTRRT", allocatorOf<og::BiTRRT>()},
                {"PRM", allocatorOf<og::PRM>()},
                {"PRMstar", allocatorOf<og::PRMstar>()},
                {"LazyPRM", allocatorOf<og::LazyPRM>()},
                {"LazyPRMstar", allocatorOf<og::LazyPRMstar>()},
                {"SPARS", allocatorOf<og::SPARS>()},
                {"SPARStwo", allocatorOf<og::SPARStwo>()},
                {"KPIECE1", allocatorOf<og::KPIECE1>()},
                {"BKPIECE1", allocatorOf<og::BKPIECE1>()},
                {"LBKPIECE1", allocatorOf<og::LBKPIECE1>()},
                {"EST", allocatorOf<og::EST>()},
                {"BiEST", allocatorOf<og::BiEST>()},
                {"SBL", allocatorOf<og::SBL>()},
                {"STRIDE", allocatorOf<og::STRIDE>()},
                {"PDST", allocatorOf<og::PDST>()}};
            const std::size_t builtins{planners.size()};
        };

        PlannerRegistry &plannerRegistry()
        {
            static PlannerRegistry registry;
            return registry;
        }

        /** The names of geometricPlannerNames() separated by \e separator ("," : OMPL's range suggestion of an
            enum). */
        std::string joinedPlannerNames(const std::string &separator)
        {
            std::string known;
            for (const std::string &n : geometricPlannerNames())
                known += (known.empty() ? "" : separator) + n;
            return known;
        }
    }  // namespace

    std::vector<std::string> geometricPlannerNames()
    {
        PlannerRegistry &r = plannerRegistry();
        std::lock_guard<std::mutex> lock(r.mutex);
        std::vector<std::string> names;
        for (const auto &p : r.planners)
            names.push_back(p.first);
        return names;
    }

    void registerGeometricPlanner(const std::string &name, const ob::PlannerAllocator &allocator)
    {
        if (name.empty() || !allocator)
            throw Exception("registerGeometricPlanner: a planner needs a name and an allocator");
        if (name == SubQuerySolver::kNoPlanner)
            throw Exception("registerGeometricPlanner: '" + name + "' selects no stall planner, it cannot name one");
        PlannerRegistry &r = plannerRegistry();
        std::lock_guard<std::mutex> lock(r.mutex);
        for (std::size_t i = 0; i < r.planners.size(); ++i)
            if (r.planners[i].first == name)
            {
                if (i < r.builtins)
                    throw Exception("registerGeometricPlanner: '" + name + "' is one of OMPL's planners");
                r.planners[i].second = allocator;
                return;
            }
        r.planners.emplace_back(name, allocator);
    }

    ob::PlannerPtr allocateGeometricPlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        ob::PlannerAllocator allocator;
        {
            PlannerRegistry &r = plannerRegistry();
            std::lock_guard<std::mutex> lock(r.mutex);
            for (const auto &p : r.planners)
                if (p.first == name)
                    allocator = p.second;
        }
        if (!allocator)
            throw Exception("unknown planner '" + name + "' (expected one of: " + joinedPlannerNames(", ") + ")");
        ob::PlannerPtr planner = allocator(si);
        if (planner == nullptr)
            throw Exception("the allocator of planner '" + name + "' returned no planner");
        return planner;
    }

    namespace
    {
        /** Straight joint-space motions checked by CollisionWorld::motionValid at the solver's resolution. */
        class JointMotionValidator : public ob::MotionValidator
        {
        public:
            JointMotionValidator(const ob::SpaceInformationPtr &si, ManipulationContext::ConstPtr context,
                                 std::shared_ptr<ObjectState> object, std::shared_ptr<std::atomic<std::uint64_t>> work,
                                 std::shared_ptr<const std::atomic<double>> resolution)
                : ob::MotionValidator(si)
                , context_(std::move(context))
                , object_(std::move(object))
                , work_(std::move(work))
                , resolution_(std::move(resolution))
            {
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2) const override
            {
                const unsigned int n = si_->getStateDimension();
                Eigen::Map<const Eigen::VectorXd> a(s1->as<ob::RealVectorStateSpace::StateType>()->values, n);
                Eigen::Map<const Eigen::VectorXd> b(s2->as<ob::RealVectorStateSpace::StateType>()->values, n);
                CollisionData &data = context_->data();  // this thread's: counts the checks of this motion exactly
                const std::uint64_t before = data.checks;
                const bool ok = context_->withinBounds(b) &&
                                context_->collision().motionValid(data, a, b, *object_, resolution_->load());
                *work_ += data.checks - before;
                ok ? valid_++ : invalid_++;
                return ok;
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2,
                             std::pair<ob::State *, double> &lastValid) const override
            {
                const unsigned int n = si_->getStateDimension();
                Eigen::Map<const Eigen::VectorXd> a(s1->as<ob::RealVectorStateSpace::StateType>()->values, n);
                Eigen::Map<const Eigen::VectorXd> b(s2->as<ob::RealVectorStateSpace::StateType>()->values, n);
                const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution_->load())));
                Eigen::VectorXd q(n);
                for (int i = 1; i <= steps; ++i)
                {
                    const double t = static_cast<double>(i) / steps;
                    q = a + t * (b - a);
                    ++*work_;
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
            std::shared_ptr<std::atomic<std::uint64_t>> work_;
            std::shared_ptr<const std::atomic<double>> resolution_;
        };

        /** A uniform sampler whose RNG has a given seed (OMPL's own samplers draw theirs from the global seed sequence,
            which planners on other threads draw from at the same time). */
        class SeededSampler : public ob::RealVectorStateSampler
        {
        public:
            SeededSampler(const ob::StateSpace *space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space)
            {
                rng_.setLocalSeed(seed);
            }
        };

        /** The joint space's default projection (the grid of the KPIECE family, the stall planners'): a random linear
            projection as OMPL's own default (max(2, ceil(ln n)) orthonormal rows, each column divided by its joint's
            range), but drawn from a fixed seed, and with its cell sizes, a twentieth of each projected range
            (OMPL's PROJECTION_DIMENSION_SPLITS), computed from the bounds instead of sampled. OMPL draws its matrix
            and its samples from the global seed sequence when the space is set up, which a program or a test may
            seed only after it made the planner: a seed set then did not fix the runs of those planners. */
        ob::ProjectionEvaluatorPtr fixedProjection(const ob::RealVectorStateSpace &space)
        {
            const unsigned int n = space.getDimension();
            const auto rows =
                n <= 2 ? n : std::max(2u, static_cast<unsigned int>(std::ceil(std::log(static_cast<double>(n)))));
            const std::vector<double> range = space.getBounds().getDifference();
            ompl::RNG rng(1);
            Eigen::MatrixXd m(rows, n);
            for (unsigned int i = 0; i < rows; ++i)
            {
                for (unsigned int j = 0; j < n; ++j)
                    m(i, j) = n <= 2 ? (i == j ? 1.0 : 0.0) : rng.gaussian01();
                for (unsigned int k = 0; k < i; ++k)
                    m.row(i) -= m.row(i).dot(m.row(k)) * m.row(k);
                m.row(i).normalize();
            }
            std::vector<double> cells(rows);
            for (unsigned int j = 0; j < n; ++j)
                if (range[j] > 1e-12)
                    m.col(j) /= range[j];
            for (unsigned int i = 0; i < rows; ++i)
            {
                double width = 0.0;
                for (unsigned int j = 0; j < n; ++j)
                    width += std::abs(m(i, j)) * range[j];
                cells[i] = width > 0.0 ? width / 20.0 : 1.0;
            }
            return std::make_shared<ob::RealVectorLinearProjectionEvaluator>(&space, cells, m);
        }
    }  // namespace

    SubQuerySolver::SubQuerySolver(ManipulationContext::ConstPtr context, const std::string &plannerName)
        : context_(std::move(context))
        , object_(std::make_shared<ObjectState>())
        , work_(std::make_shared<std::atomic<std::uint64_t>>(0))
        , resolution_(std::make_shared<std::atomic<double>>(context_->resolution()))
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
        space->setStateSamplerAllocator([this](const ob::StateSpace *sp)
                                        { return std::make_shared<SeededSampler>(sp, samplerSeed_); });
        // given cell sizes make it "user configured": the space's setup() keeps it
        space->registerDefaultProjection(fixedProjection(*space));
        si_ = std::make_shared<ob::SpaceInformation>(space);
        const ManipulationContext *ctx = context_.get();
        std::shared_ptr<ObjectState> object = object_;
        std::shared_ptr<std::atomic<std::uint64_t>> work = work_;
        // the checks are counted here, whichever thread the planner runs them on (PRM grows its roadmap on one)
        si_->setStateValidityChecker(
            [ctx, object, work, n](const ob::State *s)
            {
                Eigen::Map<const Eigen::VectorXd> q(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
                ++*work;
                return ctx->withinBounds(q) && !ctx->collision().inCollision(ctx->data(), q, *object);
            });
        si_->setMotionValidator(std::make_shared<JointMotionValidator>(si_, context_, object_, work_, resolution_));
        si_->setup();
        setPlannerName(plannerName);
    }

    const std::string SubQuerySolver::kNoPlanner = "none";

    const ob::PlannerPtr &SubQuerySolver::prototypeOf(const std::string &name)
    {
        auto it = prototypes_.find(name);
        if (it == prototypes_.end())
            it = prototypes_.emplace(name, allocateGeometricPlanner(name, si_)).first;
        return it->second;
    }

    void SubQuerySolver::setPlannerName(const std::string &name)
    {
        prototypeOf(name);
        plannerName_ = name;
    }

    void SubQuerySolver::setStallPlannerName(const std::string &name)
    {
        const std::string chosen = name.empty() ? kNoPlanner : name;
        if (chosen == stallPlannerName_)
            return;
        if (chosen != kNoPlanner)
            prototypeOf(chosen);
        stallPlannerName_ = chosen;
        makeStallInstance();
    }

    void SubQuerySolver::setRng(ompl::RNG *rng)
    {
        rng_ = rng;
        makeStallInstance();
    }

    void SubQuerySolver::makeStallInstance()
    {
        stallInstance_.reset();
        stallInstanceParams_.clear();
        if (rng_ != nullptr && stallPlannerName_ != kNoPlanner)
            stallInstance_ = allocateGeometricPlanner(stallPlannerName_, si_);
    }

    void SubQuerySolver::declareSelector(ob::Planner &owner, const std::string &name,
                                         std::function<void(const std::string &)> select,
                                         std::function<std::string()> get,
                                         std::function<const ob::Planner *()> included, const std::string &range)
    {
        ob::ParamSet &ps = owner.params();
        auto include = [&ps, name, included]
        {
            if (const ob::Planner *p = included())
                ps.include(p->params(), name);
        };
        declarePlannerParam<std::string>(
            ps, name,
            [select, include, name](const std::string &v)
            {
                try
                {
                    select(v);
                }
                catch (const Exception &e)
                {
                    throw Exception(name + ": " + e.what());
                }
                include();
            },
            std::move(get), range);
        include();
    }

    void SubQuerySolver::declarePlannerParameter(ob::Planner &owner, const std::string &name)
    {
        declareSelector(
            owner, name, [this](const std::string &v) { setPlannerName(v); }, [this] { return plannerName_; },
            [this] { return prototype().get(); }, joinedPlannerNames(","));
    }

    void SubQuerySolver::declareStallPlannerParameter(ob::Planner &owner, const std::string &name)
    {
        declareSelector(
            owner, name, [this](const std::string &v) { setStallPlannerName(v); }, [this] { return stallPlannerName_; },
            [this]() -> const ob::Planner *
            { return stallPlannerName_ == kNoPlanner ? nullptr : prototypeOf(stallPlannerName_).get(); },
            kNoPlanner + "," + joinedPlannerNames(","));
    }

    void SubQueryBudget::setFactor(double f)
    {
        if (!(f >= 0.0) || !std::isfinite(f))
            throw Exception("SubQueryBudget: factor must be a finite number >= 0, got " + std::to_string(f));
        factor_ = f;
    }

    void SubQueryBudget::setMinWork(double checks)
    {
        if (!(checks > 0.0) || !std::isfinite(checks))
            throw Exception("SubQueryBudget: minimum work must be a positive number of collision checks, got " +
                            std::to_string(checks));
        minWork_ = checks;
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
            throw Exception("SubQueryBudget: full-budget work share must be in [0, 1], got " + std::to_string(share));
        fullShare_ = share;
    }

    void SubQueryBudget::clear()
    {
        recent_.clear();
        sorted_.clear();
        next_ = 0;
        fullDraws_ = fullWins_ = failures_ = 0;
        lostFullWork_ = plannedWork_ = 0.0;
        if (pooled_ != nullptr)
            pooled_->clear();
    }

    double SubQueryBudget::fullDrawProbability() const
    {
        return fullRatio_ * std::min(1.0, 10.0 * (fullWins_ + 1.0) / (fullDraws_ + 10.0));
    }

    void SubQueryBudget::recordFullDraw(bool won, double checks)
    {
        ++fullDraws_;
        if (won)
            ++fullWins_;
        else
            lostFullWork_ += std::max(0.0, checks);
    }

    void SubQueryBudget::recordPlanningWork(double checks)
    {
        plannedWork_ += std::max(0.0, checks);
    }

    double SubQueryBudget::fromSuccesses(double limit) const
    {
        // the 90 % quantile; the largest while there are fewer than minSamples_
        const std::size_t n = sorted_.size();
        const std::size_t k = n < minSamples_ ? n - 1 : static_cast<std::size_t>(0.9 * static_cast<double>(n - 1));
        return std::min(limit, std::max(minWork_, factor_ * sorted_[k]));
    }

    double SubQueryBudget::budget(double limit, ompl::RNG &rng, double *adaptive) const
    {
        double a = limit;  // the adaptive budget
        bool full = false;
        if (factor_ > 0.0 && !sorted_.empty())
        {
            full = rng.uniform01() < fullDrawProbability();
            a = fromSuccesses(limit);
        }
        else if (factor_ > 0.0)
        {
            // no success of this kind yet: the pool's budget (or the whole limit), halved for each failure of this
            // kind (the first transfers of a problem where they are all infeasible would otherwise have the budget
            // that the first transits needed)
            if (pooled_ != nullptr)
            {
                const double b = pooled_->budget(limit, rng, &a);
                full = b > a;
            }
            if (failures_ > 0)
            {
                if (pooled_ == nullptr)
                    full = rng.uniform01() < fullDrawProbability();
                a = std::max(std::min(a, minWork_), a / std::pow(2.0, std::min(failures_, 60u)));
            }
        }
        if (adaptive != nullptr)
            *adaptive = a;
        return full && fullDrawAffordable() ? limit : a;
    }

    void SubQueryBudget::recordFailure()
    {
        if (sorted_.empty())
            ++failures_;
    }

    void SubQueryBudget::record(double checks)
    {
        if (recent_.size() < kWindow)
            recent_.push_back(checks);
        else
        {
            // the oldest success leaves the window
            sorted_.erase(std::lower_bound(sorted_.begin(), sorted_.end(), recent_[next_]));
            recent_[next_] = checks;
            next_ = (next_ + 1) % kWindow;
        }
        sorted_.insert(std::upper_bound(sorted_.begin(), sorted_.end(), checks), checks);
        if (pooled_ != nullptr)
            pooled_->record(checks);
    }

    const ob::PlannerPtr &SubQuerySolver::prototype() const
    {
        return prototypes_.at(plannerName_);
    }

    void SubQuerySolver::setWorkLimit(double checks)
    {
        if (!(checks >= 1.0) || !std::isfinite(checks))
            throw Exception("SubQuerySolver: work limit must be a finite number of collision checks >= 1, got " +
                            std::to_string(checks));
        workLimit_ = checks;
    }

    void SubQuerySolver::setResolution(double step)
    {
        if (!(step > 0.0) || !std::isfinite(step))
            throw Exception("SubQuerySolver: resolution must be a finite step > 0 (rad/m), got " +
                            std::to_string(step));
        resolution_->store(step);
    }

    std::uint64_t SubQuerySolver::work() const
    {
        return work_->load();
    }

    ob::PlannerPtr SubQuerySolver::makePlanner(const Eigen::VectorXd &a, const Eigen::VectorXd &b, bool &setUp)
    {
        const std::string &name = activePlannerName();
        // the stall planner's instance exists whenever a stall planner is set (and an RNG, which solve() requires)
        const bool reused = stalled_ && stallInstance_ != nullptr;
        ob::PlannerPtr planner = reused ? stallInstance_ : allocateGeometricPlanner(name, si_);
        std::map<std::string, std::string> values;
        for (const auto &p : prototypes_.at(name)->params().getParams())
            values[p.first] = p.second->getValue();
        // the stall planner's instance, set up once with the prototype's values, keeps its configuration (clear()
        // keeps it, and OMPL warns at a second setup()) until those values change
        setUp = !(reused && planner->isSetup() && values == stallInstanceParams_);
        if (setUp)
        {
            // copy only the values that differ from a fresh instance's: a getter read before setup() may report a
            // value its setter would take literally (OMPL 1.5's PRM reports max_nearest_neighbors = 0 until its
            // connection strategy exists, and setting 0 leaves its roadmap without a single edge)
            for (const auto &kv : values)
                if (planner->params().hasParam(kv.first) &&
                    planner->params().getParam(kv.first)->getValue() != kv.second)
                    planner->params().setParam(kv.first, kv.second);
            if (reused)
                stallInstanceParams_ = std::move(values);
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
        return planner;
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
                budget_->record(0.0);  // a success that needed no planning
            return true;
        }
        if (outer != nullptr && (*outer)())
            return false;
        if (rng_ == nullptr)
            throw Exception("SubQuerySolver: no RNG set (setRng) before a planner query");
        ++plannerCalls_;
        bool setUp = true;
        ob::PlannerPtr planner = makePlanner(a, b, setUp);
        // clear() after each query: some OMPL 1.5 planners (LazyPRM, LazyPRMstar) free their roadmap's states only
        // in clear(), not in their destructor, and the stall planner's instance runs the next stalled query
        const struct ClearOnExit
        {
            ob::Planner &planner;
            ~ClearOnExit()
            {
                planner.clear();
            }
        } clearOnExit{*planner};
        double adaptive = workLimit_;
        double limit = budget_ != nullptr ? budget_->budget(workLimit_, *rng_, &adaptive) : workLimit_;
        if (!fullDraws_)
            limit = adaptive;
        samplerSeed_ = static_cast<std::uint_fast32_t>(rng_->uniformInt(1, std::numeric_limits<int>::max()));
        const std::uint64_t start = work();
        const ompl::time::point t0 = ompl::time::now();
        if (setUp)
            planner->setup();
        const ob::PlannerTerminationCondition counted([this, start, limit]
                                                      { return static_cast<double>(work() - start) >= limit; });
        const ob::PlannerStatus st =
            planner->solve(outer != nullptr ? ob::plannerOrTerminationCondition(*outer, counted) : counted);
        const double used = static_cast<double>(work() - start);
        const bool solved = st == ob::PlannerStatus::EXACT_SOLUTION;
        OMPL_DEBUG("sub-query %s: %s after %.0f of %.0f collision checks, %.4f s", activePlannerName().c_str(),
                   solved ? "solved" : "failed", used, limit, ompl::time::seconds(ompl::time::now() - t0));
        // a query stopped from outside (time limit, another racer) tells nothing about its budget
        if (budget_ != nullptr && (solved || !(outer != nullptr && (*outer)())))
        {
            budget_->recordPlanningWork(used);
            // a full-budget draw (the budget is above the adaptive one) wins if it needed more than the latter
            if (limit > adaptive)
                budget_->recordFullDraw(solved && used > adaptive, used);
            if (!solved)
                budget_->recordFailure();
        }
        if (!solved)
            return false;
        if (budget_ != nullptr)
            budget_->record(used);
        const auto *pg = planner->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
        const unsigned int n = si_->getStateDimension();
        path.reserve(pg->getStateCount());
        for (std::size_t k = 0; k < pg->getStateCount(); ++k)
            path.emplace_back(Eigen::Map<const Eigen::VectorXd>(
                pg->getState(k)->as<ob::RealVectorStateSpace::StateType>()->values, n));
        path.front() = a;
        path.back() = b;
        shortcut(path, object, shortcutSteps_, *rng_);
        return true;
    }

    bool SubQuerySolver::straightLine(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const ObjectState &object,
                                      std::vector<Eigen::VectorXd> &path) const
    {
        const ManipulationContext &c = *context_;
        CollisionData &data = c.data();
        const std::uint64_t before = data.checks;
        const bool ok =
            c.withinBounds(a) && c.withinBounds(b) && c.collision().motionValid(data, a, b, object, resolution());
        *work_ += data.checks - before;
        if (!ok)
            return false;
        path = {a, b};
        return true;
    }

    void SubQuerySolver::shortcut(std::vector<Eigen::VectorXd> &path, const ObjectState &object, unsigned int steps,
                                  ompl::RNG &rng, double resolution, const MotionCheck &confirm)
    {
        const ManipulationContext &c = *context_;
        const double res = resolution > 0.0 ? resolution : this->resolution();
        for (unsigned int step = 0; step < steps && path.size() > 2; ++step)
        {
            // cumulative lengths along the path
            std::vector<double> at(path.size(), 0.0);
            for (std::size_t i = 1; i < path.size(); ++i)
                at[i] = at[i - 1] + (path[i] - path[i - 1]).norm();
            double t1 = rng.uniformReal(0.0, at.back()), t2 = rng.uniformReal(0.0, at.back());
            if (t1 > t2)
                std::swap(t1, t2);
            // the segments [at[k], at[k+1]] holding t1 and t2
            const auto k1 = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), t1) - at.begin()) - 1;
            const auto k2 = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), t2) - at.begin()) - 1;
            if (k1 >= k2 || k2 + 1 >= path.size())
                continue;  // one straight piece already (or t2 at the very end)
            auto point = [&](std::size_t k, double t)
            {
                const double len = at[k + 1] - at[k];
                return Eigen::VectorXd(len > 0.0 ? path[k] + (t - at[k]) / len * (path[k + 1] - path[k]) : path[k]);
            };
            const Eigen::VectorXd p1 = point(k1, t1), p2 = point(k2, t2);
            if ((p2 - p1).norm() >= (t2 - t1) * (1.0 - 1e-9))
                continue;  // no shorter
            if (!c.withinBounds(p1) || !c.withinBounds(p2) ||
                !c.collision().motionValid(c.data(), p1, p2, object, res) || (confirm && !confirm(p1, p2)))
                continue;
            std::vector<Eigen::VectorXd> out(path.begin(), path.begin() + static_cast<long>(k1) + 1);
            if ((p1 - out.back()).norm() > 0.0)
                out.push_back(p1);
            if ((p2 - path[k2 + 1]).norm() > 0.0)
                out.push_back(p2);
            out.insert(out.end(), path.begin() + static_cast<long>(k2) + 1, path.end());
            path = std::move(out);
        }
    }

    SamplingWindowScope::SamplingWindowScope(SubQuerySolver &solver,
                                             const std::vector<std::pair<unsigned int, double>> &centres)
    {
        if (centres.empty())
            return;
        space_ = solver.spaceInformation()->getStateSpace()->as<ob::RealVectorStateSpace>();
        saved_ = space_->getBounds();
        ob::RealVectorBounds window = saved_;
        for (const auto &[i, centre] : centres)
        {
            const double half = 0.5 * (saved_.high[i] - saved_.low[i]);
            window.setLow(i, centre - half);
            window.setHigh(i, centre + half);
        }
        space_->setBounds(window);
    }

    SamplingWindowScope::~SamplingWindowScope()
    {
        if (space_ != nullptr)
            space_->setBounds(saved_);
    }
}  // namespace ompl_manip
