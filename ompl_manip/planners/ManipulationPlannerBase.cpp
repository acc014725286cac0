// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/ManipulationPlannerBase.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include "ompl_manip/planners/PlannerParams.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/spaces/ManipulationStateSpace.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    std::string statusString(const ob::PlannerStatus &status)
    {
        if (status == ob::PlannerStatus::ABORT)
            return "Aborted";
        return status.asString();
    }

    void ManipulationPlannerBase::Counters::reset()
    {
        nodes = 0;
        components = 0;
        manipulationPaths = 0;
        timeCGCP = 0.0;
        timeTransit = 0.0;
        timeTransfer = 0.0;
    }

    ManipulationPlannerBase::ManipulationPlannerBase(const ob::SpaceInformationPtr &si,
                                                     ManipulationProblem::ConstPtr problem, const std::string &name)
        : ob::Planner(si, name), problem_(std::move(problem))
    {
        space_ = dynamic_cast<const ManipulationStateSpace *>(si->getStateSpace().get());
        if (space_ == nullptr)
            throw Exception(name +
                            ": the SpaceInformation must be built on a ManipulationStateSpace (use ManipulationSetup "
                            "or createManipulationSpaceInformation)");
        context_ = space_->contextPtr();
        if (problem_ == nullptr)
            problem_ = context_->problemPtr();
        if (problem_ != context_->problemPtr())
            throw Exception(name + ": the problem differs from the one of the SpaceInformation");
        transit_ = std::make_unique<SubQuerySolver>(context_);
        transfer_ = std::make_unique<SubQuerySolver>(context_);
        // the planner's own step, never the shared context's (several planners may use one SpaceInformation)
        transit_->setResolution(kFinalResolution);
        transfer_->setResolution(kFinalResolution);

        specs_.recognizedGoal = ob::GOAL_STATE;
        specs_.approximateSolutions = false;
        specs_.multithreaded = false;
        specs_.optimizingPaths = false;
        specs_.directed = false;

        declarePlannerParam<double>(
            params(), "subquery_checks",
            [this](double v)
            {
                transit_->setWorkLimit(v);
                transfer_->setWorkLimit(v);
            },
            [this] { return transit_->workLimit(); }, "1.:1000.:10000000.");
        declareValueParam(params(), "shortcut_steps", &common_.shortcutSteps, "0:10000");
        declareValueParam(params(), "regrasp_cost", &common_.regraspCost, "0.:0.5:100.");
        declareValueParam(params(), "ik_retries", &common_.ikRetries, "1:1000");
        transit_->declarePlannerParameter(*this, "transit_planner");
        transfer_->declarePlannerParameter(*this, "transfer_planner");

        Counters *c = &counters_;
        addPlannerProgressProperty("nodes INTEGER", [c] { return std::to_string(c->nodes.load()); });
        addPlannerProgressProperty("components INTEGER", [c] { return std::to_string(c->components.load()); });
        addPlannerProgressProperty("manipulation paths INTEGER",
                                   [c] { return std::to_string(c->manipulationPaths.load()); });
    }

    ManipulationPlannerBase::~ManipulationPlannerBase() = default;

    void ManipulationPlannerBase::setSubqueryChecks(double checks)
    {
        setCheckedParam(params(), "subquery_checks", checks);
    }
    double ManipulationPlannerBase::getSubqueryChecks() const
    {
        return transit_->workLimit();
    }
    void ManipulationPlannerBase::setShortcutSteps(unsigned int steps)
    {
        setCheckedParam(params(), "shortcut_steps", steps);
    }
    unsigned int ManipulationPlannerBase::getShortcutSteps() const
    {
        return common_.shortcutSteps;
    }
    void ManipulationPlannerBase::setIkRetries(unsigned int retries)
    {
        setCheckedParam(params(), "ik_retries", retries);
    }
    unsigned int ManipulationPlannerBase::getIkRetries() const
    {
        return common_.ikRetries;
    }
    void ManipulationPlannerBase::setRegraspCost(double cost)
    {
        setCheckedParam(params(), "regrasp_cost", cost);
    }
    double ManipulationPlannerBase::getRegraspCost() const
    {
        return common_.regraspCost;
    }
    void ManipulationPlannerBase::setTransitPlanner(const std::string &name)
    {
        setCheckedParam(params(), "transit_planner", name);
    }
    const std::string &ManipulationPlannerBase::getTransitPlanner() const
    {
        return transit_->plannerName();
    }
    void ManipulationPlannerBase::setTransferPlanner(const std::string &name)
    {
        setCheckedParam(params(), "transfer_planner", name);
    }
    const std::string &ManipulationPlannerBase::getTransferPlanner() const
    {
        return transfer_->plannerName();
    }

    ManipulationStatistics ManipulationPlannerBase::statistics() const
    {
        std::lock_guard<std::mutex> lock(statsMutex_);
        return stats_;
    }

    void ManipulationPlannerBase::resetBase()
    {
        solution_ = ManipulationPath();
        counters_.reset();
        std::lock_guard<std::mutex> lock(statsMutex_);
        stats_ = ManipulationStatistics();
    }

    ob::PlannerStatus ManipulationPlannerBase::solve(const ob::PlannerTerminationCondition &ptc)
    {
        try
        {
            checkValidity();
            return solveChecked(ptc);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: planning stopped by an error: %s", getName().c_str(), e.what());
        }
        catch (...)
        {
            OMPL_ERROR("%s: planning stopped by an exception of an unknown type", getName().c_str());
        }
        return ob::PlannerStatus::CRASH;
    }

    ob::PlannerStatus ManipulationPlannerBase::startQuery(const ob::PlannerTerminationCondition &ptc,
                                                          Query &query) const
    {
        auto decode = [this](const ob::State *s, Eigen::VectorXd &q, Placement &p)
        {
            // a NaN or infinite coordinate is no configuration (the collision checks refuse it)
            q = space_->joints(s);
            if (!q.allFinite() || !space_->objectPose(s).matrix().allFinite() || !si_->isValid(s))
                return false;
            return context_->findPlacement(space_->objectPose(s), p);
        };
        const ob::State *start = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
        if (start == nullptr || !decode(start, query.startQ, query.startP))
        {
            OMPL_ERROR(
                "%s: start state is not valid (not finite, collision, bounds, or the object not at rest at a "
                "placement)",
                getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        const auto *goalState = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        if (goalState == nullptr)
        {
            OMPL_ERROR("%s: the goal must be an ompl::base::GoalState", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (!decode(goalState->getState(), query.goalQ, query.goalP))
        {
            OMPL_ERROR(
                "%s: goal state is not valid (not finite, collision, bounds, or the object not at rest at a placement)",
                getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::UNKNOWN;
    }

    ob::PlannerStatus ManipulationPlannerBase::finishSolve(ob::PlannerStatus status, ManipulationPath *solved,
                                                           const ompl::time::point &t0,
                                                           const std::map<std::string, std::string> &info)
    {
        ManipulationStatistics st;
        st.nodes = counters_.nodes.load();
        st.components = counters_.components.load();
        st.manipulationPaths = counters_.manipulationPaths.load();
        st.timeCGCP = counters_.timeCGCP.load();
        st.timeTransit = counters_.timeTransit.load();
        st.timeTransfer = counters_.timeTransfer.load();
        if (solved != nullptr)
        {
            solution_ = std::move(*solved);
            for (PathSegment &s : solution_.segments)
                dropTinyMotions(*context_, s, transit_->resolution());
            st.regrasps = solution_.numRegrasps();
            st.pathSegments = static_cast<unsigned int>(solution_.segments.size());
            st.approachMotions = solution_.numApproachMotions();
            pdef_->addSolutionPath(toPathGeometric(si_, solution_), false, 0.0, getName());
            status = ob::PlannerStatus::EXACT_SOLUTION;
        }
        st.timeTotal = ompl::time::seconds(ompl::time::now() - t0);
        solution_.info["planner"] = getName();
        for (const auto &kv : info)
            solution_.info[kv.first] = kv.second;
        solution_.info["nodes"] = std::to_string(st.nodes);
        solution_.info["components"] = std::to_string(st.components);
        solution_.info["manipulation paths"] = std::to_string(st.manipulationPaths);
        solution_.info["time"] = std::to_string(st.timeTotal);
        {
            std::lock_guard<std::mutex> lock(statsMutex_);
            stats_ = st;
        }
        OMPL_INFORM("%s: %s after %.3f s: %u nodes, %u components, %u manipulation paths", getName().c_str(),
                    statusString(status).c_str(), st.timeTotal, st.nodes, st.components, st.manipulationPaths);
        return status;
    }

    void ManipulationPlannerBase::exportPlannerData(ob::PlannerData &data, const std::vector<DataVertex> &vertices,
                                                    const std::vector<DataEdge> &edges) const
    {
        std::vector<ob::State *> states(vertices.size());
        std::vector<unsigned int> index(vertices.size());
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
            states[i] = si_->allocState();
            space_->setAtRest(states[i], vertices[i].q, vertices[i].placement);
            const ob::PlannerDataVertex v(states[i], vertices[i].tag);
            index[i] = vertices[i].start  ? data.addStartVertex(v)
                       : vertices[i].goal ? data.addGoalVertex(v)
                                          : data.addVertex(v);
        }
        // PlannerData holds one edge per ordered pair of vertices: of parallel edges the planned one, then the
        // cheapest, is exported
        std::map<std::pair<int, int>, const DataEdge *> chosen;
        for (const DataEdge &e : edges)
        {
            const DataEdge *&c = chosen[{e.a, e.b}];
            if (c == nullptr || (e.planned && !c->planned) || (e.planned == c->planned && e.cost < c->cost))
                c = &e;
        }
        for (const auto &kv : chosen)
        {
            const DataEdge &e = *kv.second;
            data.addEdge(index[static_cast<std::size_t>(e.a)], index[static_cast<std::size_t>(e.b)],
                         ManipulationGraphEdge(e.kind, e.planned), ob::Cost(e.cost));
        }
        // the data owns copies of the states, so that it stays valid when the planner changes or goes away
        data.decoupleFromPlanner();
        for (ob::State *s : states)
            si_->freeState(s);
    }

    void ManipulationPlannerBase::postRunEvent(const ob::PlannerPtr &planner,
                                               ompl::tools::Benchmark::RunProperties &run)
    {
        const auto *mp = dynamic_cast<const ManipulationPlannerBase *>(planner.get());
        if (mp == nullptr)
            return;
        const ManipulationStatistics st = mp->statistics();
        run["nodes INTEGER"] = std::to_string(st.nodes);
        run["components INTEGER"] = std::to_string(st.components);
        run["manipulation paths INTEGER"] = std::to_string(st.manipulationPaths);
        run["regrasps INTEGER"] = std::to_string(st.regrasps);
        run["time cgcp REAL"] = std::to_string(st.timeCGCP);
        run["time transit REAL"] = std::to_string(st.timeTransit);
        run["time transfer REAL"] = std::to_string(st.timeTransfer);
        run["path segments INTEGER"] = std::to_string(st.pathSegments);
        run["approach motions INTEGER"] = std::to_string(st.approachMotions);
    }
}  // namespace ompl_manip
