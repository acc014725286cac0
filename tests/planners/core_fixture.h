// SPDX-License-Identifier: BSD-3-Clause
// A PlannerCore on the pick_place problem without a planner around it, for the tests of the planner's steps on their
// own (test_regrasp_removal, test_expansion_steps): the problem and its context, transit and transfer sub-query
// solvers at the solution's step, the CG∩CP space of the problem's one (class, region) pair, an empty graph and the
// core's RNG seeded.
#pragma once
#include <gtest/gtest.h>

#include <atomic>
#include <memory>

#include "ompl_manip/planners/ManipulationPlanner.h"
#include "ompl_manip/planners/PlannerCore.h"
#include "ompl_manip/planners/PlannerUtil.h"
#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/spaces/ManipulationContext.h"
#include "test_util.h"

class PickPlaceCoreTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        using namespace ompl_manip;
        ompl_manip_test::seedOmpl(7);
        problem_ = loadProblem(ompl_manip_test::resource("problems/pick_place.yaml"));
        ctx_ = std::make_shared<ManipulationContext>(problem_);
        transit_ = std::make_unique<SubQuerySolver>(ctx_);
        transfer_ = std::make_unique<SubQuerySolver>(ctx_);
        transit_->setResolution(core_.params.finalResolution);
        transfer_->setResolution(core_.params.finalResolution);
        core_.problem = problem_;
        core_.ctx = ctx_;
        core_.common = &common_;
        core_.transit = transit_.get();
        core_.transfer = transfer_.get();
        core_.progressNodes = &nodes_;
        core_.progressComponents = &components_;
        core_.progressPaths = &paths_;
        core_.timeCGCP = &timeCGCP_;
        core_.timeTransit = &timeTransit_;
        core_.timeTransfer = &timeTransfer_;
        core_.pairSpaces.resize(1);
        core_.pairSpaces[0].push_back(std::make_shared<CGCPSpace>(ctx_, 0, 0));
        core_.pairSpaces[0][0]->setDelta(core_.params.geodesicStep);
        core_.resetGraph();
        core_.resetRng(7);
    }

    /** Joints holding \e g with the object at \e p, by IK from \e seed, valid at rest. */
    Eigen::VectorXd holding(const ompl_manip::Grasp &g, const ompl_manip::Placement &p, const Eigen::VectorXd &seed)
    {
        Eigen::VectorXd q;
        ompl::RNG rng(3);
        EXPECT_TRUE(ctx_->ik().solve(ctx_->graspTarget(p, g), seed, rng, ctx_->data().kinematics, q));
        EXPECT_TRUE(ctx_->validAtRest(q, p));
        return q;
    }

    /** transit at \e p or transfer holding \e g from \e a to \e b by a sub-query. */
    ompl_manip::PathSegment transit(const ompl_manip::Placement &p, const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        std::vector<Eigen::VectorXd> w;
        EXPECT_TRUE(transit_->solve(a, b, ctx_->atRest(p), w, nullptr));
        return ompl_manip::transitSegment(p, std::move(w));
    }
    ompl_manip::PathSegment transfer(const ompl_manip::Grasp &g, const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        std::vector<Eigen::VectorXd> w;
        EXPECT_TRUE(transfer_->solve(a, b, ctx_->attached(g), w, nullptr));
        return ompl_manip::transferSegment(g, std::move(w));
    }

    /** \e like moved to (x, y, theta) in its region. */
    static ompl_manip::Placement placementAt(const ompl_manip::Placement &like, double x, double y, double theta)
    {
        ompl_manip::Placement p = like;
        p.x = x;
        p.y = y;
        p.theta = theta;
        return p;
    }
    /** Whether every motion of \e s is valid in its mode at the solution's step. */
    bool motionsValid(const ompl_manip::PathSegment &s) const
    {
        for (std::size_t i = 1; i < s.waypoints.size(); ++i)
            if (!ompl_manip::solutionMotionValid(*ctx_, s.waypoints[i - 1], s.waypoints[i],
                                                 ompl_manip::segmentObject(*ctx_, s), ctx_->resolution()))
                return false;
        return true;
    }

    /** The grasp (along, yaw) of pick_place's one class. */
    ompl_manip::Grasp grasp(double along, double yaw) const
    {
        ompl_manip::Grasp g;
        g.graspClass = 0;
        g.params = Eigen::Vector2d(along, yaw);
        return g;
    }

    ompl_manip::ManipulationProblem::Ptr problem_;
    ompl_manip::ManipulationContext::Ptr ctx_;
    std::unique_ptr<ompl_manip::SubQuerySolver> transit_, transfer_;
    ompl_manip::PlannerCommonParams common_;
    std::atomic<unsigned int> nodes_{0}, components_{0}, paths_{0};
    std::atomic<double> timeCGCP_{0.0}, timeTransit_{0.0}, timeTransfer_{0.0};
    ompl_manip::PlannerCore core_;
};
