// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/spaces/ManipulationStateSpace.h"

#include <ompl/base/SpaceInformation.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;

namespace ompl_manip
{
    namespace
    {
        using RV = ob::RealVectorStateSpace::StateType;
        using SE3 = ob::SE3StateSpace::StateType;

        /** Gripper poses of the states s1 and s2 (end 1 and 2), each computed (forward kinematics) when first
            asked for. */
        class GripperPoses
        {
        public:
            GripperPoses(const ManipulationStateSpace &space, const ob::State *s1, const ob::State *s2)
                : space_(space), states_{s1, s2}
            {
            }
            const Pose &operator()(int end)
            {
                std::optional<Pose> &g = poses_[end - 1];
                if (!g)
                    g = space_.context().gripperPose(space_.joints(states_[end - 1]));
                return *g;
            }

        private:
            const ManipulationStateSpace &space_;
            std::array<const ob::State *, 2> states_;
            std::array<std::optional<Pose>, 2> poses_;
        };

        /** The object stays put between two states with object poses \e o1, \e o2 and gripper poses \e g1, \e g2
            (world frame): the object poses agree within \e tol, and so do, within tol / 2, the gripper poses
            computed from either object pose at each end (o1 * o2^-1 * g vs g). The second test bounds what the
            independent validator checks at a grasp or release, the gripper against the placement's object pose
            times the grasp: a difference of the object poses turned by a lever arm can exceed it, and OMPL's
            smoothing found such pairs (a short transfer's first state, moved by less than tol, taken for a
            transit). Bit-equal poses (a transit's states copy the object pose) pass without the gripper poses. */
        bool sameObjectPose(const Pose &o1, const Pose &o2, GripperPoses &gripper, double tol)
        {
            if (!o1.matrix().allFinite() || !o2.matrix().allFinite())
                return false;  // samePose() takes a NaN translation for a match
            if (o1.matrix() == o2.matrix())
                return true;
            if (!samePose(o1, o2, tol))
                return false;
            const Pose d = o1 * o2.inverse();
            for (int end : {1, 2})
            {
                const Pose g = gripper(end);
                if (!samePose(d * g, g, 0.5 * tol))
                    return false;
            }
            return true;
        }

        /** The gripper holds the object the same way at two states whose object poses in the gripper frame are
            \e gTo1, \e gTo2: they agree within \e tol, and the relative pose gTo2 * gTo1^-1 (what the validator
            compares at a release, the gripper against the object's rest pose times the grasp of the other end) is
            the identity within tol / 2 either way. */
        bool sameGrasp(const Pose &gTo1, const Pose &gTo2, double tol)
        {
            if (!gTo1.matrix().allFinite() || !gTo2.matrix().allFinite() || !samePose(gTo1, gTo2, tol))
                return false;
            const Pose d = gTo2 * gTo1.inverse();
            return samePose(d, Pose::Identity(), 0.5 * tol) && samePose(d.inverse(), Pose::Identity(), 0.5 * tol);
        }

        /** s1 -> s2 is a transit: the object is static (sameObjectPose, tolerances().sameObject) at a placement,
            written to \e p; \e object is its pose. */
        bool transitMode(const ManipulationStateSpace &space, const ob::State *s1, const ob::State *s2, Placement &p,
                         Pose &object)
        {
            const ManipulationContext &ctx = space.context();
            object = space.objectPose(s1);
            GripperPoses gripper(space, s1, s2);
            return sameObjectPose(object, space.objectPose(s2), gripper, ctx.tolerances().sameObject) &&
                   ctx.findPlacement(object, p);
        }

        /** s1 -> s2 is a transfer: the gripper holds the object the same way (sameGrasp,
            tolerances().sameObject) at a grasp of some class, written to \e g; \e gripper_T_object is the pose of
            the object in the gripper. */
        bool transferMode(const ManipulationStateSpace &space, const ob::State *s1, const ob::State *s2, Grasp &g,
                          Pose &gripper_T_object)
        {
            const ManipulationContext &ctx = space.context();
            gripper_T_object = ctx.gripperPose(space.joints(s1)).inverse() * space.objectPose(s1);
            const Pose g2 = ctx.gripperPose(space.joints(s2)).inverse() * space.objectPose(s2);
            return sameGrasp(gripper_T_object, g2, ctx.tolerances().sameObject) &&
                   ctx.findGrasp(gripper_T_object.inverse(), g);
        }
    }  // namespace

    ManipulationStateSpace::ManipulationStateSpace(ManipulationContext::ConstPtr context) : context_(std::move(context))
    {
        setName("ManipulationCS");
        const std::size_t n = context_->dimension();
        auto joints = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(n));
        ob::RealVectorBounds jb(static_cast<unsigned int>(n));
        for (std::size_t i = 0; i < n; ++i)
        {
            jb.setLow(i, context_->lower()[i]);
            jb.setHigh(i, context_->upper()[i]);
        }
        joints->setBounds(jb);
        joints->setName("joints");
        const std::vector<std::string> names = context_->group().variableNames();
        for (std::size_t i = 0; i < n && i < names.size(); ++i)
            joints->setDimensionName(i, names[i]);

        auto object = std::make_shared<ob::SE3StateSpace>();
        object->setName("object");
        // bounds: every placement region's rectangle and the robot root, 10 m margin
        Eigen::Vector3d lo = context_->group().rootPose().translation(), hi = lo;
        for (const PlacementRegion &r : context_->problem().placements)
            for (double x : {r.xMin, r.xMax})
                for (double y : {r.yMin, r.yMax})
                {
                    const Eigen::Vector3d c = r.support * Eigen::Vector3d(x, y, 0.0);
                    lo = lo.cwiseMin(c);
                    hi = hi.cwiseMax(c);
                }
        ob::RealVectorBounds ob3(3);
        for (int i = 0; i < 3; ++i)
        {
            ob3.setLow(i, lo[i] - 10.0);
            ob3.setHigh(i, hi[i] + 10.0);
        }
        object->setBounds(ob3);
        addSubspace(joints, 1.0);
        addSubspace(object, 1.0);
        lock();
    }

    void ManipulationStateSpace::getJoints(const ob::State *state, Eigen::Ref<Eigen::VectorXd> q) const
    {
        const double *v = state->as<ob::CompoundState>()->as<RV>(0)->values;
        for (int i = 0; i < q.size(); ++i)
            q[i] = v[i];
    }

    Eigen::VectorXd ManipulationStateSpace::joints(const ob::State *state) const
    {
        Eigen::VectorXd q(context_->dimension());
        getJoints(state, q);
        return q;
    }

    void ManipulationStateSpace::setJoints(ob::State *state, const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        double *v = state->as<ob::CompoundState>()->as<RV>(0)->values;
        for (int i = 0; i < q.size(); ++i)
            v[i] = q[i];
    }

    Pose ManipulationStateSpace::objectPose(const ob::State *state) const
    {
        const auto *s = state->as<ob::CompoundState>()->as<SE3>(1);
        const auto &r = s->rotation();
        Pose p = Pose::Identity();
        p.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
        p.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
        return p;
    }

    void ManipulationStateSpace::setObjectPose(ob::State *state, const Pose &pose) const
    {
        auto *s = state->as<ob::CompoundState>()->as<SE3>(1);
        s->setXYZ(pose.translation().x(), pose.translation().y(), pose.translation().z());
        Eigen::Quaterniond q(pose.linear());
        q.normalize();
        s->rotation().w = q.w();
        s->rotation().x = q.x();
        s->rotation().y = q.y();
        s->rotation().z = q.z();
    }

    void ManipulationStateSpace::setAtRest(ob::State *state, const Eigen::Ref<const Eigen::VectorXd> &q,
                                           const Placement &p) const
    {
        setJoints(state, q);
        setObjectPose(state, context_->problem().objectPose(p));
    }

    void ManipulationStateSpace::setAttached(ob::State *state, const Eigen::Ref<const Eigen::VectorXd> &q,
                                             const Grasp &g) const
    {
        setJoints(state, q);
        setObjectPose(state, context_->gripperPose(q) * context_->problem().gripperInObject(g).inverse());
    }

    ManipulationStateSpace::Motion ManipulationStateSpace::classify(const ob::State *a, const ob::State *b,
                                                                    Pose *gripper_T_object) const
    {
        const double tol = context_->tolerances().sameObject;
        const Pose oa = objectPose(a), ob_ = objectPose(b);
        GripperPoses gripper(*this, a, b);
        if (sameObjectPose(oa, ob_, gripper, tol))
            return Motion::Transit;
        const Pose ga = gripper(1).inverse() * oa;
        const Pose gb = gripper(2).inverse() * ob_;
        if (sameGrasp(ga, gb, tol))
        {
            if (gripper_T_object != nullptr)
                *gripper_T_object = ga;
            return Motion::Transfer;
        }
        return Motion::Other;
    }

    void ManipulationStateSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                             ob::State *state) const
    {
        if (t <= 0.0)
        {
            copyState(state, from);
            return;
        }
        if (t >= 1.0)
        {
            copyState(state, to);
            return;
        }
        Pose grasp;
        const Motion m = classify(from, to, &grasp);
        if (m == Motion::Other)
        {
            // neither mode: no state between them is a manipulation state. The joints interpolate, the object pose
            // is NaN, which no validity check or motion check accepts, so that a tool blending states of two modes
            // (OMPL's smoothBSpline blends the midpoints on either side of a grasp) cannot move a grasp or release
            CompoundStateSpace::interpolate(from, to, t, state);
            setObjectPose(state, Pose(Eigen::Matrix4d::Constant(std::numeric_limits<double>::quiet_NaN())));
            return;
        }
        getSubspace(0)->interpolate(from->as<ob::CompoundState>()->components[0],
                                    to->as<ob::CompoundState>()->components[0], t,
                                    state->as<ob::CompoundState>()->components[0]);
        if (m == Motion::Transit)
            getSubspace(1)->copyState(state->as<ob::CompoundState>()->components[1],
                                      from->as<ob::CompoundState>()->components[1]);
        else
            setObjectPose(state, context_->gripperPose(joints(state)) * grasp);
    }

    double ManipulationStateSpace::distance(const ob::State *state1, const ob::State *state2) const
    {
        const auto *a = state1->as<ob::CompoundState>();
        const auto *b = state2->as<ob::CompoundState>();
        const double joints = getSubspace(0)->distance(a->components[0], b->components[0]);
        if (classify(state1, state2) != Motion::Other)
            return joints;
        return joints + getSubspace(1)->distance(a->components[1], b->components[1]);
    }

    ManipulationValidityChecker::ManipulationValidityChecker(const ob::SpaceInformationPtr &si,
                                                             ManipulationContext::ConstPtr context)
        : ob::StateValidityChecker(si)
        , context_(std::move(context))
        , space_(si->getStateSpace()->as<ManipulationStateSpace>())
    {
    }

    bool ManipulationValidityChecker::isValid(const ob::State *state) const
    {
        const Eigen::VectorXd q = space_->joints(state);
        if (!context_->withinBounds(q))
            return false;
        const Pose obj = space_->objectPose(state);
        Placement p;
        if (context_->findPlacement(obj, p))
            return !context_->collision().inCollision(context_->data(), q, ObjectState::atRest(obj));
        const Pose gTo = context_->gripperPose(q).inverse() * obj;
        Grasp g;
        if (context_->findGrasp(gTo.inverse(), g))
            return !context_->collision().inCollision(context_->data(), q, ObjectState::attached(gTo));
        return false;
    }

    ManipulationMotionValidator::ManipulationMotionValidator(const ob::SpaceInformationPtr &si,
                                                             ManipulationContext::ConstPtr context)
        : ob::MotionValidator(si)
        , context_(std::move(context))
        , space_(si->getStateSpace()->as<ManipulationStateSpace>())
    {
    }

    bool ManipulationMotionValidator::motionObject(const ob::State *s1, const ob::State *s2, ObjectState &object) const
    {
        if (!context_->withinBounds(space_->joints(s1)) || !context_->withinBounds(space_->joints(s2)))
            return false;
        Placement p;
        Grasp g;
        Pose pose;
        if (transitMode(*space_, s1, s2, p, pose))
        {
            object = ObjectState::atRest(pose);
            return true;
        }
        if (transferMode(*space_, s1, s2, g, pose))
        {
            object = ObjectState::attached(pose);
            return true;
        }
        return false;
    }

    bool ManipulationMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        ObjectState object;
        if (!motionObject(s1, s2, object))
        {
            invalid_++;
            return false;
        }
        const bool ok = context_->collision().motionValid(context_->data(), space_->joints(s1), space_->joints(s2),
                                                          object, context_->resolution());
        if (ok)
            valid_++;
        else
            invalid_++;
        return ok;
    }

    bool ManipulationMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                                  std::pair<ob::State *, double> &lastValid) const
    {
        ObjectState object;
        if (!motionObject(s1, s2, object))
        {
            if (lastValid.first != nullptr)
                si_->copyState(lastValid.first, s1);
            lastValid.second = 0.0;
            invalid_++;
            return false;
        }
        const Eigen::VectorXd q1 = space_->joints(s1), q2 = space_->joints(s2);
        const int steps = std::max(1, static_cast<int>(std::ceil((q2 - q1).norm() / context_->resolution())));
        Eigen::VectorXd q(q1.size());
        for (int i = 1; i <= steps; ++i)
        {
            const double t = static_cast<double>(i) / steps;
            q = q1 + t * (q2 - q1);
            if (context_->collision().inCollision(context_->data(), q, object))
            {
                lastValid.second = static_cast<double>(i - 1) / steps;
                if (lastValid.first != nullptr)
                    space_->interpolate(s1, s2, lastValid.second, lastValid.first);
                invalid_++;
                return false;
            }
        }
        valid_++;
        return true;
    }

    ob::SpaceInformationPtr createManipulationSpaceInformation(const ManipulationContext::ConstPtr &context)
    {
        auto space = std::make_shared<ManipulationStateSpace>(context);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<ManipulationValidityChecker>(si, context));
        si->setMotionValidator(std::make_shared<ManipulationMotionValidator>(si, context));
        si->setup();
        return si;
    }

    std::shared_ptr<ompl::geometric::PathGeometric> toPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                                    const ManipulationPath &mp)
    {
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        auto pg = std::make_shared<ompl::geometric::PathGeometric>(si);
        ompl::base::State *st = si->allocState();
        const std::size_t ns = mp.segments.size();
        for (std::size_t s = 0; s < ns; ++s)
        {
            const PathSegment &seg = mp.segments[s];
            const std::size_t nw = seg.waypoints.size();
            // the first waypoint of a later segment was emitted as the last one of the previous segment
            for (std::size_t i = (s == 0 ? 0 : 1); i < nw; ++i)
            {
                const Eigen::VectorXd &q = seg.waypoints[i];
                if (seg.kind == PathSegment::Kind::Transit)
                    space->setAtRest(st, q, seg.placement);
                else if (i + 1 == nw && s + 1 < ns && mp.segments[s + 1].kind == PathSegment::Kind::Transit)
                    space->setAtRest(st, q, mp.segments[s + 1].placement);
                else
                    space->setAttached(st, q, seg.grasp);
                pg->append(st);
            }
        }
        si->freeState(st);
        return pg;
    }

    ManipulationPath toManipulationPath(const ob::SpaceInformationPtr &si, const ompl::geometric::PathGeometric &path)
    {
        const auto *space = si->getStateSpace()->as<ManipulationStateSpace>();
        ManipulationPath mp;
        if (path.getStateCount() == 0)
            return mp;
        if (path.getStateCount() == 1)
            throw Exception("toManipulationPath: a path of one state has no motion, so no transit or transfer");
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
        {
            const ob::State *s1 = path.getState(i - 1), *s2 = path.getState(i);
            Placement p;
            Grasp g;
            Pose pose;
            const bool transit = transitMode(*space, s1, s2, p, pose);
            const bool transfer =
                !transit || (!mp.segments.empty() && mp.segments.back().kind == PathSegment::Kind::Transfer);
            const bool held = transfer && transferMode(*space, s1, s2, g, pose);
            if (!transit && !held)
                throw Exception("toManipulationPath: the motion from state " + std::to_string(i - 1) + " to state " +
                                std::to_string(i) +
                                " is neither a transit (object static at a placement) nor a transfer (object held "
                                "at a constant grasp)");
            // a motion that is both (the robot does not move the object) continues the current segment
            const PathSegment::Kind kind = held ? PathSegment::Kind::Transfer : PathSegment::Kind::Transit;
            const Eigen::VectorXd q1 = space->joints(s1), q2 = space->joints(s2);
            if (mp.segments.empty() || mp.segments.back().kind != kind)
            {
                PathSegment seg;
                seg.kind = kind;
                seg.placement = p;
                seg.grasp = g;
                seg.waypoints.push_back(q1);
                mp.segments.push_back(std::move(seg));
            }
            mp.segments.back().waypoints.push_back(q2);
        }
        return mp;
    }
}  // namespace ompl_manip
