// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/problem/ManipulationProblem.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

namespace ompl_manip
{
    namespace
    {
        Eigen::Vector3d unitAxis(int axis)
        {
            Eigen::Vector3d a = Eigen::Vector3d::Zero();
            a[axis] = 1.0;
            return a;
        }

        /** Elementary motion of one grasp parameter: translation along / rotation about an axis. */
        Pose motion(const GraspParameter &p, double value)
        {
            Pose m = Pose::Identity();
            if (p.kind == GraspParameter::Kind::Translation)
                m.translation() = value * unitAxis(p.axis);
            else
                m.linear() = Eigen::AngleAxisd(value, unitAxis(p.axis)).toRotationMatrix();
            return m;
        }

        std::string num(double v)
        {
            return formatNumber(v, 10);
        }

        std::string interval(double lo, double hi)
        {
            return "[" + num(lo) + ", " + num(hi) + "]";
        }

        bool finitePose(const Pose &p)
        {
            return p.matrix().allFinite();
        }

        /** True if the rotation part is orthonormal with determinant 1 (up to 1e-6). */
        bool properRotation(const Pose &p)
        {
            const Eigen::Matrix3d R = p.linear();
            return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                   std::abs(R.determinant() - 1.0) < 1e-6;
        }

        void checkInterval(const std::string &file, const std::string &key, double lo, double hi, bool angle = false)
        {
            if (!std::isfinite(lo) || !std::isfinite(hi))
                throw InputError(file, key, "expected finite [lower, upper], got " + interval(lo, hi));
            if (std::abs(lo) > kMaxMagnitude || std::abs(hi) > kMaxMagnitude)
                throw InputError(
                    file, key,
                    "expected values of magnitude at most " + num(kMaxMagnitude) + ", got " + interval(lo, hi));
            if (lo > hi)
                throw InputError(file, key, "expected [lower, upper] with lower <= upper, got " + interval(lo, hi));
            if (angle && hi - lo > 2.0 * M_PI + 1e-9)
                throw InputError(file, key,
                                 "expected an interval at most 2 pi wide (a rotation repeats every 2 pi), got " +
                                     interval(lo, hi) + " (width " + num(hi - lo) + ")");
        }

        void checkPose(const std::string &file, const std::string &key, const Pose &p)
        {
            if (!finitePose(p))
                throw InputError(file, key, "expected a finite pose, got " + toString(p));
            if (p.translation().cwiseAbs().maxCoeff() > kMaxMagnitude)
                throw InputError(
                    file, key,
                    "expected a translation of magnitude at most " + num(kMaxMagnitude) + ", got " + toString(p));
            if (!properRotation(p))
                throw InputError(file, key, "expected a rotation (orthonormal, determinant 1)");
        }

        void checkState(const ManipulationProblem &pb, const std::string &what, const ProblemState &s)
        {
            const std::string &file = pb.sourceFile;
            const std::size_t n = pb.group->dimension();
            if (static_cast<std::size_t>(s.robot.size()) != n)
            {
                throw InputError(file, what + ".robot",
                                 "expected " + std::to_string(n) + " values (" + joinNames(pb.group->variableNames()) +
                                     "), got " + std::to_string(s.robot.size()));
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                const double v = s.robot[static_cast<Eigen::Index>(i)];
                const std::string key = what + ".robot[" + std::to_string(i) + "]";
                if (!std::isfinite(v))
                    throw InputError(file, key, "expected a finite number, got " + num(v));
                const double lo = pb.group->lowerBounds()[static_cast<Eigen::Index>(i)];
                const double hi = pb.group->upperBounds()[static_cast<Eigen::Index>(i)];
                if (pb.group->bounded(i) && (v < lo - 1e-9 || v > hi + 1e-9))
                    throw InputError(file, key,
                                     "value " + num(v) + " of '" + pb.group->variableNames()[i] +
                                         "' is outside its limits " + interval(lo, hi));
            }
            const Placement &p = s.object;
            if (p.region < 0 || p.region >= static_cast<int>(pb.placements.size()))
                throw InputError(file, what + ".object.region",
                                 "expected a placement region index in [0, " + std::to_string(pb.placements.size()) +
                                     "), got " + std::to_string(p.region));
            const PlacementRegion &r = pb.placements[static_cast<std::size_t>(p.region)];
            const double vals[3] = {p.x, p.y, p.theta};
            const char *names[3] = {"x", "y", "theta"};
            const double los[3] = {r.xMin, r.yMin, r.thetaMin};
            const double his[3] = {r.xMax, r.yMax, r.thetaMax};
            for (int k = 0; k < 3; ++k)
            {
                const std::string key = what + ".object." + names[k];
                if (!std::isfinite(vals[k]))
                    throw InputError(file, key, "expected a finite number, got " + num(vals[k]));
                if (vals[k] < los[k] - 1e-9 || vals[k] > his[k] + 1e-9)
                    throw InputError(file, key,
                                     std::string(names[k]) + " = " + num(vals[k]) + " is outside region '" + r.name +
                                         "' " + names[k] + " interval " + interval(los[k], his[k]));
            }
        }

        /** \brief Index of the first entry before \e i named like entry \e i, or -1. */
        template <typename T>
        int earlierNamed(const std::vector<T> &v, std::size_t i)
        {
            for (std::size_t j = 0; j < i; ++j)
                if (v[j].name == v[i].name)
                    return static_cast<int>(j);
            return -1;
        }

        /** \brief The key "LIST[i]" of entry \e i of the problem's list \e v (grasps, placements), after checking
            that no earlier entry has its name (InputError at "LIST[i].name": "duplicate WHAT name 'NAME'"): what
            checkGraspClass() and checkPlacementRegion() start with. */
        template <typename T>
        std::string uniquelyNamedKey(const std::string &file, const std::vector<T> &v, std::size_t i,
                                     const std::string &list, const std::string &what)
        {
            const std::string key = list + "[" + std::to_string(i) + "]";
            if (earlierNamed(v, i) >= 0)
                throw InputError(file, key + ".name", "duplicate " + what + " name '" + v[i].name + "'");
            return key;
        }

        /** \brief A direction (approach, retreat, lift) at \e key: finite, of magnitude at most kMaxMagnitude and
            not zero; normalised in place. */
        void checkDirection(const std::string &file, const std::string &key, Eigen::Vector3d &d)
        {
            const std::string got = "[" + num(d.x()) + ", " + num(d.y()) + ", " + num(d.z()) + "]";
            if (!d.allFinite())
                throw InputError(file, key, "expected a finite direction [x, y, z], got " + got);
            if (d.cwiseAbs().maxCoeff() > kMaxMagnitude)
                throw InputError(file, key,
                                 "expected values of magnitude at most " + num(kMaxMagnitude) + ", got " + got);
            if (!(d.norm() > 1e-9))
                throw InputError(file, key, "expected a non-zero direction [x, y, z], got " + got);
            d.normalize();
        }

        /** \brief A length (m) at \e key: finite, >= 0 (> 0 if \e positive) and at most kMaxMagnitude. */
        void checkLength(const std::string &file, const std::string &key, double v, bool positive)
        {
            if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude || v < 0.0 || (positive && v == 0.0))
                throw InputError(file, key,
                                 std::string("expected a finite distance ") + (positive ? "> 0" : ">= 0") +
                                     " of at most " + num(kMaxMagnitude) + " m, got " + num(v));
        }

        /** \brief An approach or retreat at \e key (its direction normalised in place). */
        void checkGripperLine(const std::string &file, const std::string &key, GripperLine &line)
        {
            checkDirection(file, key + ".direction", line.direction);
            checkLength(file, key + ".min", line.minDistance, false);
            checkLength(file, key + ".max", line.maxDistance, true);
            if (line.minDistance > line.maxDistance)
                throw InputError(
                    file, key,
                    "expected min <= max, got min = " + num(line.minDistance) + ", max = " + num(line.maxDistance));
        }

        void checkGraspClass(ManipulationProblem &pb, std::size_t i)
        {
            const std::string &file = pb.sourceFile;
            GraspClass &g = pb.grasps[i];
            const std::string key = uniquelyNamedKey(file, pb.grasps, i, "grasps", "grasp class");
            checkPose(file, key + ".base", g.base);
            for (std::size_t k = 0; k < g.params.size(); ++k)
            {
                const GraspParameter &p = g.params[k];
                const std::string pk = key + ".params[" + std::to_string(k) + "]";
                if (p.axis < 0 || p.axis > 2)
                    throw InputError(file, pk, "expected axis 0, 1 or 2 (x, y, z), got " + std::to_string(p.axis));
                checkInterval(file, pk + ".interval", p.lower, p.upper, p.kind == GraspParameter::Kind::Rotation);
            }
            if (g.approach)
                checkGripperLine(file, key + ".approach", *g.approach);
            if (g.retreat)
                checkGripperLine(file, key + ".retreat", *g.retreat);
        }

        void checkPlacementRegion(ManipulationProblem &pb, std::size_t i)
        {
            const std::string &file = pb.sourceFile;
            PlacementRegion &r = pb.placements[i];
            const std::string key = uniquelyNamedKey(file, pb.placements, i, "placements", "placement region");
            checkPose(file, key + ".support", r.support);
            checkPose(file, key + ".stable", r.stable);
            checkInterval(file, key + ".x", r.xMin, r.xMax);
            checkInterval(file, key + ".y", r.yMin, r.yMax);
            checkInterval(file, key + ".theta", r.thetaMin, r.thetaMax, true);
            if (!std::isfinite(r.clearance) || r.clearance < 0.0 || r.clearance > kMaxMagnitude)
                throw InputError(file, key + ".clearance",
                                 "expected a finite number >= 0 (m), got " + num(r.clearance));
            checkLength(file, key + ".lift.distance", r.liftDistance, false);
            if (r.liftDirection)
                checkDirection(file, key + ".lift.direction", *r.liftDirection);
            if (r.supportBody.empty())
                return;
            std::vector<std::string> names;
            for (const SceneBody &b : pb.scene->bodies)
            {
                if (b.body.name == r.supportBody)
                    return;
                names.push_back(b.body.name);
            }
            throw InputError(file, key + ".support_body",
                             "no scene body is named '" + r.supportBody +
                                 "' (scene bodies: " + (names.empty() ? std::string("none") : joinNames(names)) + ")");
        }

        /** \brief Sizes of the body's shapes within kMaxMagnitude (a shape too large to be a scene is a typo). */
        void checkBody(const std::string &file, const std::string &key, const RigidBody &body)
        {
            const Eigen::AlignedBox3d box = boundingBox(body);
            if (!box.isEmpty() &&
                (!box.min().allFinite() || !box.max().allFinite() || box.min().cwiseAbs().maxCoeff() > kMaxMagnitude ||
                 box.max().cwiseAbs().maxCoeff() > kMaxMagnitude))
                throw InputError(file, key,
                                 "body '" + body.name + "' extends beyond " + num(kMaxMagnitude) +
                                     " m from its frame (a size or an origin is too large)");
        }

        /** \brief The support rule of kSupportAbove for region \e i. */
        void checkSupport(const ManipulationProblem &pb, std::size_t i)
        {
            const PlacementRegion &r = pb.placements[i];
            const Eigen::Vector3d centre = boundingBox(*pb.object).center();
            const Eigen::Vector3d up = r.support.linear().col(2);
            const int steps = std::max(1, static_cast<int>(std::ceil((r.thetaMax - r.thetaMin) / kSupportThetaStep)));
            for (int k = 0; k <= steps; ++k)
            {
                const double theta = r.thetaMin + (r.thetaMax - r.thetaMin) * k / steps;
                for (double x : {r.xMin, r.xMax})
                    for (double y : {r.yMin, r.yMax})
                    {
                        const Eigen::Vector3d c = r.objectPose(x, y, theta) * centre;
                        // The point of the support plane under (or over) the centre.
                        const Eigen::Vector3d onPlane = c - up * up.dot(c - r.support.translation());
                        const std::vector<std::string> bodies = pb.collision->sceneBodiesOnSegment(
                            onPlane + kSupportAbove * up, onPlane - kSupportBelow * up);
                        if (r.supportBody.empty()
                                ? !bodies.empty()
                                : std::find(bodies.begin(), bodies.end(), r.supportBody) != bodies.end())
                            continue;
                        throw InputError(
                            pb.sourceFile, "placements[" + std::to_string(i) + "]",
                            "the object is not supported at x = " + num(x) + ", y = " + num(y) + ", theta = " +
                                num(theta) + ": the centre of its bounding box is over (" + num(onPlane.x()) + ", " +
                                num(onPlane.y()) + ", " + num(onPlane.z()) + ") in the world, and " +
                                (r.supportBody.empty() ? std::string("no scene body")
                                                       : "scene body '" + r.supportBody + "'") +
                                " is within " + num(kSupportBelow * 1000) + " mm below the support plane there" +
                                (bodies.empty() ? std::string() : " (only " + joinNames(bodies) + ")"));
                    }
            }
        }
    }  // namespace

    std::optional<GripperLine> GraspClass::retreatMotion() const
    {
        if (retreat)
            return retreat;
        if (!approach)
            return std::nullopt;
        GripperLine reverse = *approach;
        reverse.direction = Eigen::Vector3d::Zero() - approach->direction;  // no -0 in messages
        return reverse;
    }

    Pose GraspClass::gripperInObject(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        assert(static_cast<std::size_t>(q.size()) == params.size());
        Pose T = base;
        for (std::size_t k = 0; k < params.size(); ++k)
            T = T * motion(params[k], q[static_cast<Eigen::Index>(k)]);
        return T;
    }

    Eigen::Matrix<double, 6, Eigen::Dynamic> GraspClass::jacobian(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        assert(static_cast<std::size_t>(q.size()) == params.size());
        const Pose end = gripperInObject(q);
        Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, static_cast<Eigen::Index>(params.size()));
        Pose T = base;  // frame before parameter k
        for (std::size_t k = 0; k < params.size(); ++k)
        {
            const Eigen::Vector3d a = T.linear() * unitAxis(params[k].axis);
            const auto c = static_cast<Eigen::Index>(k);
            if (params[k].kind == GraspParameter::Kind::Translation)
            {
                J.block<3, 1>(0, c) = a;
                J.block<3, 1>(3, c).setZero();
            }
            else
            {
                // Rotation about the axis through the origin of T: every point downstream moves by a x (p - o).
                J.block<3, 1>(0, c) = a.cross(end.translation() - T.translation());
                J.block<3, 1>(3, c) = a;
            }
            T = T * motion(params[k], q[c]);
        }
        return J;
    }

    bool GraspClass::contains(const Eigen::Ref<const Eigen::VectorXd> &q, double tolerance) const
    {
        if (static_cast<std::size_t>(q.size()) != params.size())
            return false;
        for (std::size_t k = 0; k < params.size(); ++k)
        {
            const double v = q[static_cast<Eigen::Index>(k)];
            if (!(v >= params[k].lower - tolerance && v <= params[k].upper + tolerance))
                return false;
        }
        return true;
    }

    Eigen::Vector3d PlacementRegion::liftDirectionWorld() const
    {
        return liftDirection ? liftDirection->normalized() : Eigen::Vector3d(support.linear().col(2));
    }

    Pose PlacementRegion::objectPose(double x, double y, double theta) const
    {
        Pose local = Pose::Identity();
        local.translation() = Eigen::Vector3d(x, y, clearance);
        local.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return support * local * stable;
    }

    Eigen::Matrix<double, 6, 3> PlacementRegion::jacobian(double x, double y, double theta) const
    {
        const Pose obj = objectPose(x, y, theta);
        // Pivot of the theta rotation: support * (x, y, clearance).
        const Eigen::Vector3d pivot = support * Eigen::Vector3d(x, y, clearance);
        const Eigen::Matrix3d Rs = support.linear();
        Eigen::Matrix<double, 6, 3> J;
        J.setZero();
        J.block<3, 1>(0, 0) = Rs.col(0);
        J.block<3, 1>(0, 1) = Rs.col(1);
        const Eigen::Vector3d w = Rs.col(2);
        J.block<3, 1>(0, 2) = w.cross(obj.translation() - pivot);
        J.block<3, 1>(3, 2) = w;
        return J;
    }

    bool PlacementRegion::contains(double x, double y, double theta, double tolerance) const
    {
        return x >= xMin - tolerance && x <= xMax + tolerance && y >= yMin - tolerance && y <= yMax + tolerance &&
               theta >= thetaMin - tolerance && theta <= thetaMax + tolerance;
    }

    bool PlacementRegion::project(const Pose &worldPose, double &x, double &y, double &theta, double tolerance) const
    {
        // local = Trans(x, y, clearance) * Rz(theta) when worldPose belongs to the region.
        const Pose local = support.inverse() * worldPose * stable.inverse();
        const Eigen::Matrix3d R = local.linear();
        const double th = std::atan2(R(1, 0), R(0, 0));
        const Eigen::Matrix3d Rz = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        if (logSO3(Rz.transpose() * R).norm() > tolerance)
            return false;
        if (std::abs(local.translation().z() - clearance) > tolerance)
            return false;
        const double px = local.translation().x();
        const double py = local.translation().y();
        // Choose the representative of theta (modulo 2 pi) that lies in [thetaMin, thetaMax], if any.
        double best = th;
        bool found = false;
        for (int k = -3; k <= 3 && !found; ++k)
        {
            const double t = th + 2.0 * M_PI * k;
            if (t >= thetaMin - tolerance && t <= thetaMax + tolerance)
            {
                best = t;
                found = true;
            }
        }
        if (!found || !contains(px, py, best, tolerance))
            return false;
        x = px;
        y = py;
        theta = best;
        return true;
    }

    Pose ManipulationProblem::objectPose(const Placement &p) const
    {
        if (p.region < 0 || p.region >= static_cast<int>(placements.size()))
            throw Exception("placement region index " + std::to_string(p.region) + " out of range [0, " +
                            std::to_string(placements.size()) + ")");
        return placements[static_cast<std::size_t>(p.region)].objectPose(p.x, p.y, p.theta);
    }

    bool ManipulationProblem::asksForApproachMotions() const
    {
        return std::any_of(grasps.begin(), grasps.end(),
                           [](const GraspClass &g) { return g.approach.has_value() || g.retreat.has_value(); }) ||
               std::any_of(placements.begin(), placements.end(), [](const PlacementRegion &r) { return r.hasLift(); });
    }

    Pose ManipulationProblem::gripperInObject(const Grasp &g) const
    {
        if (g.graspClass < 0 || g.graspClass >= static_cast<int>(grasps.size()))
            throw Exception("grasp class index " + std::to_string(g.graspClass) + " out of range [0, " +
                            std::to_string(grasps.size()) + ")");
        const GraspClass &c = grasps[static_cast<std::size_t>(g.graspClass)];
        if (static_cast<std::size_t>(g.params.size()) != c.dimension())
            throw Exception("grasp of class '" + c.name + "' has " + std::to_string(g.params.size()) +
                            " parameters, expected " + std::to_string(c.dimension()));
        return c.gripperInObject(g.params);
    }

    void ManipulationProblem::finalize()
    {
        const std::string &file = sourceFile;
        if (!robot)
            throw InputError(file, "robot", "no robot model");
        if (!group)
            throw InputError(file, "robot.group", "no planning group");
        if (group->modelPtr().get() != robot.get())
            throw InputError(
                file, "robot.group",
                "the planning group belongs to robot '" + group->model().name() + "', not to '" + robot->name() + "'");
        if (!object)
            throw InputError(file, "object", "no object");
        if (object->geometries.empty())
            throw InputError(file, "object", "object '" + object->name + "' has no collision geometry");
        if (!scene)
            scene = std::make_shared<Scene>();
        if (grasps.empty())
            throw InputError(file, "grasps", "expected at least one grasp class");
        if (placements.empty())
            throw InputError(file, "placements", "expected at least one placement region");
        if (!std::isfinite(timeLimit) || timeLimit <= 0.0)
            throw InputError(file, "planner.time_limit",
                             "expected a positive number of seconds, got " + num(timeLimit));

        for (std::size_t i = 0; i < grasps.size(); ++i)
            checkGraspClass(*this, i);
        for (std::size_t i = 0; i < placements.size(); ++i)
            checkPlacementRegion(*this, i);
        checkBody(file, "object", *object);
        for (std::size_t i = 0; i < scene->bodies.size(); ++i)
        {
            const std::string key = "scene[" + std::to_string(i) + "]";
            checkPose(file, key + ".pose", scene->bodies[i].pose);
            checkBody(file, key, scene->bodies[i].body);
        }
        checkState(*this, "start", start);
        checkState(*this, "goal", goal);

        try
        {
            collision = std::make_shared<CollisionWorld>(group, object, scene, collisionOptions);
        }
        catch (const InputError &)
        {
            throw;
        }
        catch (const Exception &e)
        {
            throw InputError(file, "", std::string("cannot build the collision world: ") + e.what());
        }
        for (std::size_t i = 0; i < placements.size(); ++i)
            checkSupport(*this, i);
    }

    const ManipulationProblem &requireProblem(const ManipulationProblem::ConstPtr &problem, const std::string &who)
    {
        if (!problem)
            throw Exception(who + ": null problem");
        return *problem;
    }
}  // namespace ompl_manip
