// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the scene tests (test_scenes.cpp, test_suite.cpp): collision queries, IK and sampling on a loaded
// problem (SceneProbe), and hand-made manipulation paths built segment by segment (PathBuilder).
#pragma once
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/kinematics/IKSolver.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/path/ManipulationPath.h"
#include "ompl_manip/path/PathValidator.h"
#include "ompl_manip/problem/ManipulationProblem.h"

namespace ompl_manip_test
{
    using namespace ompl_manip;

    /** problems/NAME/NAME.yaml, or for "suite/NAME" problems/suite/NAME/NAME.yaml. */
    inline std::string problemFile(const std::string &name)
    {
        const std::string stem = name.substr(name.rfind('/') + 1);
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/problems/" + name + "/" + stem + ".yaml";
    }

    /** Collision queries, IK and random sampling on one loaded problem (single thread). */
    class SceneProbe
    {
    public:
        /** \brief \e name as for problemFile(), or a path ending in ".yaml". */
        explicit SceneProbe(const std::string &name, unsigned long seed = 7)
        {
            rng_ = std::make_unique<ompl::RNG>(static_cast<std::uint_fast32_t>(seed));
            const bool path = name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0;
            problem = loadProblem(path ? name : problemFile(name));
            data_ = std::make_unique<CollisionData>(*problem->collision);
            IKOptions options;
            options.maxTime = 1.0;  // bounded by restarts and iterations; no wall-clock dependence in tests
            options.maxRestarts = 40;
            ik_ = std::make_unique<IKSolver>(problem->group, options);
        }

        const PlanningGroup &group() const
        {
            return *problem->group;
        }

        /** Robot at q, object at rest at placement p (every robot link, gripper included, checked against it). */
        bool freeAtRest(const Eigen::VectorXd &q, const Placement &p, CollisionReport *report = nullptr)
        {
            return !problem->collision->inCollision(*data_, q, ObjectState::atRest(problem->objectPose(p)), report);
        }

        /** Robot at q, object at rest at world pose \e pose. */
        bool freeAtRestPose(const Eigen::VectorXd &q, const Pose &pose, CollisionReport *report = nullptr)
        {
            return !problem->collision->inCollision(*data_, q, ObjectState::atRest(pose), report);
        }

        /** Robot at q carrying the object at grasp g. */
        bool freeAttached(const Eigen::VectorXd &q, const Grasp &g, CollisionReport *report = nullptr)
        {
            return !problem->collision->inCollision(
                *data_, q, ObjectState::attached(problem->gripperInObject(g).inverse()), report);
        }

        bool freeAbsent(const Eigen::VectorXd &q)
        {
            return !problem->collision->inCollision(*data_, q, ObjectState::absent());
        }

        Grasp randomGrasp(int graspClass = -1)
        {
            Grasp g;
            g.graspClass =
                graspClass >= 0 ? graspClass : rng_->uniformInt(0, static_cast<int>(problem->grasps.size()) - 1);
            const GraspClass &gc = problem->grasps[g.graspClass];
            g.params.resize(static_cast<Eigen::Index>(gc.dimension()));
            for (std::size_t i = 0; i < gc.dimension(); ++i)
                g.params[static_cast<Eigen::Index>(i)] = rng_->uniformReal(gc.params[i].lower, gc.params[i].upper);
            return g;
        }

        Eigen::VectorXd randomConfiguration()
        {
            const PlanningGroup &gr = group();
            Eigen::VectorXd q(static_cast<Eigen::Index>(gr.dimension()));
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = rng_->uniformReal(gr.lowerBounds()[i], gr.upperBounds()[i]);
            return q;
        }

        /** IK for grasp g of the object at rest at placement p from \e seed, accepted only if the solution is
            re-checked by forward kinematics and collision-free with the object at rest (fingers open around it). */
        bool graspAt(const Placement &p, const Grasp &g, const Eigen::VectorXd &seed, Eigen::VectorXd &q)
        {
            const Pose target = problem->objectPose(p) * problem->gripperInObject(g);
            if (!ik_->solve(target, seed, *rng_, data_->kinematics, q))
                return false;
            forwardKinematics(group(), q, data_->kinematics);
            double dt = 0.0, da = 0.0;
            poseDistance(gripperPose(group(), data_->kinematics), target, dt, da);
            EXPECT_LT(dt, 1e-4);
            EXPECT_LT(da, 1e-3);
            return dt < 1e-4 && da < 1e-3 && freeAtRest(q, p);
        }

        /** Tries up to \e grasps random grasps (of class \e graspClass, or any) with a few IK seeds each. */
        bool someGraspAt(const Placement &p, int grasps, Eigen::VectorXd &q, Grasp &g, int graspClass = -1,
                         const Eigen::VectorXd *seed = nullptr)
        {
            for (int i = 0; i < grasps; ++i)
            {
                g = randomGrasp(graspClass);
                if (graspAt(p, g, seed != nullptr ? *seed : problem->start.robot, q))
                    return true;
            }
            return false;
        }

        ompl::RNG &rng()
        {
            return *rng_;
        }

        ManipulationProblem::Ptr problem;

    private:
        std::unique_ptr<ompl::RNG> rng_;
        std::unique_ptr<CollisionData> data_;
        std::unique_ptr<IKSolver> ik_;
    };

    inline Placement placement(int region, double x, double y, double theta)
    {
        Placement p;
        p.region = region;
        p.x = x;
        p.y = y;
        p.theta = theta;
        return p;
    }

    inline int regionIndex(const ManipulationProblem &pb, const std::string &name)
    {
        for (std::size_t i = 0; i < pb.placements.size(); ++i)
            if (pb.placements[i].name == name)
                return static_cast<int>(i);
        ADD_FAILURE() << "no placement region " << name;
        return 0;
    }

    inline int graspIndex(const ManipulationProblem &pb, const std::string &name)
    {
        for (std::size_t i = 0; i < pb.grasps.size(); ++i)
            if (pb.grasps[i].name == name)
                return static_cast<int>(i);
        ADD_FAILURE() << "no grasp class " << name;
        return 0;
    }

    /** Start and goal: inside their regions, robot within limits, both collision-free (robot, object at rest). */
    inline void expectValidStartGoal(SceneProbe &probe)
    {
        const ManipulationProblem &pb = *probe.problem;
        for (const ProblemState *s : {&pb.start, &pb.goal})
        {
            const PlacementRegion &r = pb.placements[s->object.region];
            EXPECT_TRUE(r.contains(s->object.x, s->object.y, s->object.theta));
            EXPECT_NO_THROW(pb.group->checkConfiguration(s->robot, "state"));
            CollisionReport report;
            EXPECT_TRUE(probe.freeAtRest(s->robot, s->object, &report))
                << pb.name << (s == &pb.start ? " start" : " goal") << ": " << report.bodyA << " touches "
                << report.bodyB;
        }
    }

    /** Builds a manipulation path by hand, segment by segment, with straight joint-space motions and Cartesian
        lines of the gripper followed by IK (each step seeded by the previous configuration). Used to show that a
        problem is solvable: the independent validator (validatePath) must accept the result. */
    class PathBuilder
    {
    public:
        explicit PathBuilder(SceneProbe &probe) : pb_(*probe.problem), q_(pb_.start.robot)
        {
            beginTransit(pb_.start.object);
            IKOptions options;
            options.maxRestarts = 0;  // stay on the seed's branch
            options.maxIterations = 300;
            options.maxTime = 1.0;
            ik_ = std::make_unique<IKSolver>(pb_.group, options);
        }

        /** Starts a transit with the object at rest at \e p (the current configuration is the first waypoint). */
        void beginTransit(const Placement &p)
        {
            PathSegment s;
            s.kind = PathSegment::Kind::Transit;
            s.placement = p;
            s.waypoints.push_back(q_);
            path.segments.push_back(s);
        }

        /** Starts a transfer holding the object with grasp \e g. */
        void beginTransfer(const Grasp &g)
        {
            PathSegment s;
            s.kind = PathSegment::Kind::Transfer;
            s.grasp = g;
            s.waypoints.push_back(q_);
            path.segments.push_back(s);
        }

        /** Straight joint-space motion to \e q. */
        void jointTo(const Eigen::VectorXd &q)
        {
            q_ = q;
            path.segments.back().waypoints.push_back(q_);
        }

        Pose gripper()
        {
            KinematicsData kd(pb_.group->model());
            forwardKinematics(*pb_.group, q_, kd);
            return gripperPose(*pb_.group, kd);
        }

        /** Moves the gripper along the straight line (translation, and slerp of the rotation) to \e target in
            \e steps IK steps. Returns false (and records why) if an IK step fails or jumps. */
        bool lineTo(const Pose &target, int steps, double maxJump = 0.35)
        {
            const Pose from = gripper();
            const Eigen::Quaterniond qa(from.linear()), qb(target.linear());
            KinematicsData kd(pb_.group->model());
            ompl::RNG rng(1);
            for (int i = 1; i <= steps; ++i)
            {
                const double t = static_cast<double>(i) / steps;
                Pose p = Pose::Identity();
                p.linear() = qa.slerp(t, qb).toRotationMatrix();
                p.translation() = (1 - t) * from.translation() + t * target.translation();
                Eigen::VectorXd q;
                if (!ik_->solve(p, q_, rng, kd, q))
                {
                    failure = "IK failed at step " + std::to_string(i) + " towards " + toString(target);
                    return false;
                }
                if ((q - q_).norm() > maxJump)
                {
                    std::ostringstream os;
                    os << "IK jumped by " << (q - q_).norm() << " at step " << i << " towards " << toString(target)
                       << " from q = " << q_.transpose() << " to " << q.transpose();
                    failure = os.str();
                    return false;
                }
                jointTo(q);
            }
            return true;
        }

        /** Straight joint-space motion to an IK solution for \e target: of 20 solutions (from \e seed, then random
            restarts), the one nearest to \e seed. */
        bool jointToPose(const Pose &target, const Eigen::VectorXd &seed)
        {
            IKOptions options;
            options.maxTime = 1.0;
            const IKSolver ik(pb_.group, options);
            KinematicsData kd(pb_.group->model());
            ompl::RNG rng(3);
            Eigen::VectorXd q, best;
            for (int i = 0; i < 20; ++i)
            {
                Eigen::VectorXd s = seed;
                if (i > 0)
                    for (Eigen::Index j = 0; j < s.size(); ++j)
                        s[j] = rng.uniformReal(pb_.group->lowerBounds()[j], pb_.group->upperBounds()[j]);
                if (ik.solve(target, s, rng, kd, q) && (best.size() == 0 || (q - seed).norm() < (best - seed).norm()))
                    best = q;
            }
            if (best.size() == 0)
            {
                failure = "no IK solution for " + toString(target);
                return false;
            }
            jointTo(best);
            return true;
        }

        /** Gripper pose for grasp \e g of the object at placement \e p, shifted by \e offset in the world. */
        Pose graspPose(const Placement &p, const Grasp &g,
                       const Eigen::Vector3d &offset = Eigen::Vector3d::Zero()) const
        {
            Pose t = pb_.objectPose(p) * pb_.gripperInObject(g);
            t.translation() += offset;
            return t;
        }

        const Eigen::VectorXd &q() const
        {
            return q_;
        }

        /** Ends at the goal configuration (a transit at the goal placement must be the current segment). */
        PathValidationReport finish()
        {
            jointTo(pb_.goal.robot);
            double length = 0.0;
            EXPECT_EQ(collidingMotions(length), 0);
            EXPECT_GT(length, 0.5);
            return validatePath(pb_, path);
        }

        /** Own re-check of every straight motion with CollisionWorld::motionValid (object at rest at the segment's
            placement, or attached at its grasp); returns the number of colliding motions, adds the length. */
        int collidingMotions(double &length) const
        {
            CollisionData data(*pb_.collision);
            int bad = 0;
            length = 0.0;
            for (const PathSegment &s : path.segments)
            {
                const ObjectState o = s.kind == PathSegment::Kind::Transit
                                          ? ObjectState::atRest(pb_.objectPose(s.placement))
                                          : ObjectState::attached(pb_.gripperInObject(s.grasp).inverse());
                for (std::size_t i = 0; i + 1 < s.waypoints.size(); ++i)
                {
                    length += (s.waypoints[i + 1] - s.waypoints[i]).norm();
                    bad += pb_.collision->motionValid(data, s.waypoints[i], s.waypoints[i + 1], o, 0.01) ? 0 : 1;
                }
            }
            return bad;
        }

        ManipulationPath path;
        std::string failure;

    private:
        const ManipulationProblem &pb_;
        Eigen::VectorXd q_;
        std::unique_ptr<IKSolver> ik_;
    };

    inline Grasp grasp(int graspClass, std::initializer_list<double> params)
    {
        Grasp g;
        g.graspClass = graspClass;
        g.params.resize(static_cast<Eigen::Index>(params.size()));
        Eigen::Index i = 0;
        for (double v : params)
            g.params[i++] = v;
        return g;
    }

    inline std::string errors(const PathValidationReport &r)
    {
        std::string s;
        for (std::size_t i = 0; i < r.errors.size() && i < 8; ++i)
            s += "\n  " + r.errors[i];
        return s;
    }
}  // namespace ompl_manip_test
