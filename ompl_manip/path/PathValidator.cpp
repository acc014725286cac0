// SPDX-License-Identifier: BSD-3-Clause
// The independent validator: uses only the problem (models, kinematics, collision world, grasp classes, placement
// regions) and the path. Nothing here may call planner code or use planner tolerances.
#include "ompl_manip/path/PathValidator.h"

#include <algorithm>
#include <cmath>

#include "ompl_manip/collision/CollisionWorld.h"
#include "ompl_manip/kinematics/Kinematics.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

namespace ompl_manip
{
    namespace
    {
        std::string num(double v)
        {
            return formatNumber(v, 8);
        }

        std::string vec(const Eigen::VectorXd &v)
        {
            return formatVector(v, 8, "(", ")");
        }

        std::string seg(std::size_t s)
        {
            return "segments[" + std::to_string(s) + "]";
        }

        std::string wp(std::size_t s, std::size_t i)
        {
            return seg(s) + ".waypoints[" + std::to_string(i) + "]";
        }

        /** Most states collision-checked along one straight motion: 1e6 states at the default resolution (0.005)
            is a 5,000 rad/m motion. A longer one (a waypoint at 1e10 on any joint) is reported, not checked, so that
            no file makes the validator run for hours. */
        const double MAX_MOTION_STATES = 1e6;

        const char *kindName(PathSegment::Kind k)
        {
            return k == PathSegment::Kind::Transit ? "transit" : "transfer";
        }

        class Validator
        {
        public:
            Validator(const ManipulationProblem &problem, const ManipulationPath &path,
                      const PathValidatorOptions &options)
                : problem_(problem)
                , path_(path)
                , options_(options)
                , group_(*problem.group)
                , names_(group_.variableNames())
                , data_(*problem.collision)
            {
            }

            PathValidationReport run()
            {
                if (path_.segments.empty())
                {
                    error("the path has no segment");
                    return report_;
                }
                const std::size_t ns = path_.segments.size();
                segmentOk_.assign(ns, false);
                for (std::size_t s = 0; s < ns; ++s)
                    segmentOk_[s] = checkSegment(s);
                checkStart();
                checkGoal();
                for (std::size_t s = 0; s + 1 < ns; ++s)
                    if (segmentOk_[s] && segmentOk_[s + 1])
                        checkBoundary(s);
                for (std::size_t s = 0; s < ns; ++s)
                    if (segmentOk_[s])
                        checkCollisions(s);
                for (std::size_t s = 0; s < ns; ++s)
                    if (segmentOk_[s])
                        checkApproachMotions(s);
                return report_;
            }

        private:
            void error(const std::string &message)
            {
                report_.valid = false;
                report_.errors.push_back(message);
            }

            /** Largest |a_j - b_j|, writing j. */
            static double maxJointDifference(const Eigen::VectorXd &a, const Eigen::VectorXd &b, Eigen::Index &j)
            {
                (a - b).cwiseAbs().maxCoeff(&j);
                return std::abs(a[j] - b[j]);
            }

            std::string poseDiff(const Pose &got, const Pose &expected) const
            {
                double dt = 0.0, da = 0.0;
                poseDistance(got, expected, dt, da);
                return "differs by " + num(dt) + " m, " + num(da) + " rad (got " + toString(got) + ", expected " +
                       toString(expected) + ")";
            }

            bool posesEqual(const Pose &a, const Pose &b) const
            {
                double dt = 0.0, da = 0.0;
                poseDistance(a, b, dt, da);
                return dt <= options_.poseTolerance && da <= options_.poseTolerance;
            }

            std::string placementText(const Placement &p) const
            {
                return "region '" + problem_.placements[static_cast<std::size_t>(p.region)].name +
                       "' (x, y, theta) = (" + num(p.x) + ", " + num(p.y) + ", " + num(p.theta) + ")";
            }

            std::string graspText(const Grasp &g) const
            {
                return "class '" + problem_.grasps[static_cast<std::size_t>(g.graspClass)].name + "' params " +
                       vec(g.params);
            }

            /** Structure, region/class membership, waypoint sizes, finite values and joint limits of one segment.
                Returns false when the segment cannot be used by the geometric checks. */
            bool checkSegment(std::size_t s)
            {
                const PathSegment &sg = path_.segments[s];
                bool ok = true;
                if (sg.waypoints.empty())
                {
                    error(seg(s) + " (" + kindName(sg.kind) + "): no waypoint");
                    ok = false;
                }
                const bool modeUsable =
                    sg.kind == PathSegment::Kind::Transit ? checkPlacement(s, sg.placement) : checkGrasp(s, sg.grasp);
                if (!modeUsable)
                    return false;
                const bool waypointsUsable = checkWaypoints(s);
                return ok && waypointsUsable;
            }

            /** The placement \e p of transit segment \e s: an existing region, finite, inside the region (an error
                only). Returns false when the placement cannot be used (no such region, not finite). */
            bool checkPlacement(std::size_t s, const Placement &p)
            {
                if (p.region < 0 || static_cast<std::size_t>(p.region) >= problem_.placements.size())
                {
                    error(seg(s) + ".placement: region index " + std::to_string(p.region) +
                          " does not exist (the problem has " + std::to_string(problem_.placements.size()) +
                          " placement regions)");
                    return false;
                }
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
                {
                    error(seg(s) + ".placement: (x, y, theta) = (" + num(p.x) + ", " + num(p.y) + ", " + num(p.theta) +
                          ") is not finite");
                    return false;
                }
                const PlacementRegion &r = problem_.placements[static_cast<std::size_t>(p.region)];
                if (!r.contains(p.x, p.y, p.theta, options_.poseTolerance))
                    error(seg(s) + ".placement: " + placementText(p) + " is outside its region: x in [" + num(r.xMin) +
                          ", " + num(r.xMax) + "], y in [" + num(r.yMin) + ", " + num(r.yMax) + "], theta in [" +
                          num(r.thetaMin) + ", " + num(r.thetaMax) + "]");
                return true;
            }

            /** The grasp \e g of transfer segment \e s: an existing class, as many parameters as the class has,
                finite, inside the class (an error naming each parameter outside its interval, only). Returns false
                when the grasp cannot be used (no such class, wrong size, not finite). */
            bool checkGrasp(std::size_t s, const Grasp &g)
            {
                if (g.graspClass < 0 || static_cast<std::size_t>(g.graspClass) >= problem_.grasps.size())
                {
                    error(seg(s) + ".grasp: class index " + std::to_string(g.graspClass) +
                          " does not exist (the problem has " + std::to_string(problem_.grasps.size()) +
                          " grasp classes)");
                    return false;
                }
                const GraspClass &gc = problem_.grasps[static_cast<std::size_t>(g.graspClass)];
                if (static_cast<std::size_t>(g.params.size()) != gc.dimension())
                {
                    error(seg(s) + ".grasp: " + std::to_string(g.params.size()) + " parameters, class '" + gc.name +
                          "' has " + std::to_string(gc.dimension()));
                    return false;
                }
                if (!g.params.allFinite())
                {
                    error(seg(s) + ".grasp: parameters " + vec(g.params) + " are not finite");
                    return false;
                }
                if (!gc.contains(g.params, options_.poseTolerance))
                {
                    std::string which;
                    for (std::size_t k = 0; k < gc.dimension(); ++k)
                    {
                        const double v = g.params[static_cast<Eigen::Index>(k)];
                        const GraspParameter &gp = gc.params[k];
                        if (v < gp.lower - options_.poseTolerance || v > gp.upper + options_.poseTolerance)
                            which += (which.empty() ? "" : "; ") + gp.name + " = " + num(v) + " not in [" +
                                     num(gp.lower) + ", " + num(gp.upper) + "]";
                    }
                    error(seg(s) + ".grasp: " + graspText(g) + " is outside its class" +
                          (which.empty() ? std::string() : ": " + which));
                }
                return true;
            }

            /** The waypoints of segment \e s: the group's size and finite (else the waypoint cannot be used), within
                the joint limits (an error only). Returns false when some waypoint cannot be used. */
            bool checkWaypoints(std::size_t s)
            {
                const PathSegment &sg = path_.segments[s];
                const std::size_t n = group_.dimension();
                bool ok = true;
                for (std::size_t i = 0; i < sg.waypoints.size(); ++i)
                {
                    const Eigen::VectorXd &q = sg.waypoints[i];
                    if (static_cast<std::size_t>(q.size()) != n)
                    {
                        error(wp(s, i) + ": " + std::to_string(q.size()) + " joint values, the group has " +
                              std::to_string(n));
                        ok = false;
                        continue;
                    }
                    if (!q.allFinite())
                    {
                        error(wp(s, i) + ": values " + vec(q) + " are not finite");
                        ok = false;
                        continue;
                    }
                    for (std::size_t j = 0; j < n; ++j)
                    {
                        const auto jj = static_cast<Eigen::Index>(j);
                        if (!group_.bounded(j))
                            continue;
                        const double lo = group_.lowerBounds()[jj], hi = group_.upperBounds()[jj];
                        if (q[jj] < lo - options_.jointTolerance || q[jj] > hi + options_.jointTolerance)
                            error(wp(s, i) + ": joint '" + names_[j] + "' = " + num(q[jj]) + " outside its limits [" +
                                  num(lo) + ", " + num(hi) + "]");
                    }
                }
                return ok;
            }

            /** World pose of the object at waypoint i of segment s (segment already checked). */
            Pose objectPose(std::size_t s, std::size_t i)
            {
                const PathSegment &sg = path_.segments[s];
                if (sg.kind == PathSegment::Kind::Transit)
                    return problem_.objectPose(sg.placement);
                return gripper(sg.waypoints[i]) * problem_.gripperInObject(sg.grasp).inverse();
            }

            Pose gripper(const Eigen::VectorXd &q)
            {
                forwardKinematics(group_, q, data_.kinematics);
                return gripperPose(group_, data_.kinematics);
            }

            void checkEnd(const std::string &what, const ProblemState &state, std::size_t s, std::size_t i)
            {
                if (!segmentOk_[s])
                    return;
                const Eigen::VectorXd &q = path_.segments[s].waypoints[i];
                if (static_cast<std::size_t>(state.robot.size()) != group_.dimension())
                {
                    error("problem " + what + ".robot has " + std::to_string(state.robot.size()) +
                          " values, the group has " + std::to_string(group_.dimension()));
                    return;
                }
                Eigen::Index j = 0;
                const double d = maxJointDifference(q, state.robot, j);
                if (d > options_.jointTolerance)
                    error(wp(s, i) + ": the robot is not at " + what + ".robot: joint '" +
                          names_[static_cast<std::size_t>(j)] + "' = " + num(q[j]) + ", expected " +
                          num(state.robot[j]) + " (difference " + num(d) + " > tolerance " +
                          num(options_.jointTolerance) + ")");
                if (state.object.region < 0 ||
                    static_cast<std::size_t>(state.object.region) >= problem_.placements.size())
                {
                    error("problem " + what + ".object: region index " + std::to_string(state.object.region) +
                          " does not exist");
                    return;
                }
                const Pose expected = problem_.objectPose(state.object);
                const Pose got = objectPose(s, i);
                if (!posesEqual(got, expected))
                    error(wp(s, i) + ": the object is not at " + what + ".object " + placementText(state.object) +
                          ": its pose " + poseDiff(got, expected));
            }

            void checkStart()
            {
                checkEnd("start", problem_.start, 0, 0);
            }

            void checkGoal()
            {
                const std::size_t s = path_.segments.size() - 1;
                if (!path_.segments[s].waypoints.empty())
                    checkEnd("goal", problem_.goal, s, path_.segments[s].waypoints.size() - 1);
            }

            void checkBoundary(std::size_t s)
            {
                const PathSegment &a = path_.segments[s];
                const PathSegment &b = path_.segments[s + 1];
                const std::size_t last = a.waypoints.size() - 1;
                const Eigen::VectorXd &qa = a.waypoints[last];
                const Eigen::VectorXd &qb = b.waypoints.front();
                Eigen::Index j = 0;
                const double d = maxJointDifference(qa, qb, j);
                if (d > options_.jointTolerance)
                    error("gap between " + seg(s) + " and " + seg(s + 1) + ": " + wp(s, last) + " and " + wp(s + 1, 0) +
                          " differ by " + num(d) + " at joint '" + names_[static_cast<std::size_t>(j)] + "' (" +
                          num(qa[j]) + " vs " + num(qb[j]) + "; tolerance " + num(options_.jointTolerance) + ")");

                const std::string between =
                    seg(s) + " (" + kindName(a.kind) + ") -> " + seg(s + 1) + " (" + kindName(b.kind) + ")";
                if (a.kind == PathSegment::Kind::Transit && b.kind == PathSegment::Kind::Transit)
                {
                    const Pose pa = problem_.objectPose(a.placement), pb = problem_.objectPose(b.placement);
                    if (!posesEqual(pb, pa))
                        error(between + ": the object moves while nobody holds it: placement " +
                              placementText(b.placement) + " vs " + placementText(a.placement) + ", object pose " +
                              poseDiff(pb, pa));
                }
                else if (a.kind == PathSegment::Kind::Transfer && b.kind == PathSegment::Kind::Transfer)
                {
                    const Pose ga = problem_.gripperInObject(a.grasp), gb = problem_.gripperInObject(b.grasp);
                    if (!posesEqual(gb, ga))
                        error(between + ": the grasp changes without a release: grasp " + graspText(b.grasp) + " vs " +
                              graspText(a.grasp) + ", gripper in object " + poseDiff(gb, ga));
                }
                else
                {
                    // Grasp (transit -> transfer) or release (transfer -> transit): the gripper must be exactly at
                    // objectPose(placement) * gripperInObject(grasp), at both ends of the boundary.
                    const PathSegment &transit = a.kind == PathSegment::Kind::Transit ? a : b;
                    const PathSegment &transfer = a.kind == PathSegment::Kind::Transit ? b : a;
                    const Pose expected =
                        problem_.objectPose(transit.placement) * problem_.gripperInObject(transfer.grasp);
                    const char *action = a.kind == PathSegment::Kind::Transit ? "grasp" : "release";
                    // The transfer's own boundary waypoint first; the transit's too when they differ (gap).
                    std::pair<std::string, const Eigen::VectorXd *> ends[2] = {{wp(s + 1, 0), &qb}, {wp(s, last), &qa}};
                    if (a.kind == PathSegment::Kind::Transfer)
                        std::swap(ends[0], ends[1]);
                    for (int e = 0; e < (d > options_.jointTolerance ? 2 : 1); ++e)
                    {
                        const Pose got = gripper(*ends[e].second);
                        if (!posesEqual(got, expected))
                            error(between + " (" + action + "): at " + ends[e].first +
                                  " the gripper is not at objectPose(placement) * gripperInObject(grasp) for " +
                                  placementText(transit.placement) + " and " + graspText(transfer.grasp) +
                                  ": the robot does not hold the object where it lies; gripper pose " +
                                  poseDiff(got, expected));
                    }
                }
            }

            void checkCollisions(std::size_t s)
            {
                const PathSegment &sg = path_.segments[s];
                const ObjectState object = sg.kind == PathSegment::Kind::Transit
                                               ? ObjectState::atRest(problem_.objectPose(sg.placement))
                                               : ObjectState::attached(problem_.gripperInObject(sg.grasp).inverse());
                const std::string mode = sg.kind == PathSegment::Kind::Transit ? "object at rest" : "object attached";
                CollisionReport cr;
                if (problem_.collision->inCollision(data_, sg.waypoints[0], object, &cr))
                    error(wp(s, 0) + ": collision between '" + cr.bodyA + "' and '" + cr.bodyB + "' (" + mode +
                          ") at q = " + vec(sg.waypoints[0]));
                for (std::size_t i = 0; i + 1 < sg.waypoints.size(); ++i)
                {
                    const Eigen::VectorXd &qa = sg.waypoints[i];
                    const Eigen::VectorXd &qb = sg.waypoints[i + 1];
                    const double dist = (qb - qa).norm();
                    const double states = std::ceil(dist / options_.resolution - 1e-12);
                    if (!(states <= MAX_MOTION_STATES))
                    {
                        error(seg(s) + " motion waypoints[" + std::to_string(i) + "] -> waypoints[" +
                              std::to_string(i + 1) + "]: " + num(dist) + " long, more than " + num(MAX_MOTION_STATES) +
                              " states at resolution " + num(options_.resolution) + ": not checked for collisions");
                        continue;
                    }
                    const auto steps = std::max<long>(1, static_cast<long>(states));
                    for (long k = 1; k <= steps; ++k)
                    {
                        const double t = static_cast<double>(k) / static_cast<double>(steps);
                        const Eigen::VectorXd q = k == steps ? qb : Eigen::VectorXd(qa + t * (qb - qa));
                        CollisionReport r;
                        if (problem_.collision->inCollision(data_, q, object, &r))
                        {
                            error(seg(s) + " motion waypoints[" + std::to_string(i) + "] -> waypoints[" +
                                  std::to_string(i + 1) + "]: collision between '" + r.bodyA + "' and '" + r.bodyB +
                                  "' (" + mode + ") at t = " + num(t) + ", q = " + vec(q));
                            break;
                        }
                    }
                }
            }

            /** The straight line a segment of a role other than Free follows (docs/path-format.md). */
            struct Line
            {
                /** Gripper pose at the grasp (approach, retreat) or object pose at the placement (lift, set-down). */
                Pose reference{Pose::Identity()};
                /** Unit world direction from the reference to the far end of the segment. */
                Eigen::Vector3d direction{Eigen::Vector3d::UnitZ()};
                double minLength{0.0}, maxLength{0.0};
                /** Approach and set-down end at the reference: their first waypoint is the far end. */
                bool farEndFirst{false};
                /** Lift and set-down: the object follows the line (held at objectInGripper); else the gripper. */
                bool object{false};
                Pose objectInGripper{Pose::Identity()};
                /** "the approach of class 'top'", "the lift of region 'table'". */
                std::string what;
            };

            static std::string vec3(const Eigen::Vector3d &v)
            {
                return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")";
            }

            static std::string roleText(PathSegment::Role role)
            {
                return role == PathSegment::Role::SetDown ? "set-down" : roleName(role);
            }

            const GraspClass &graspClass(const Grasp &g) const
            {
                return problem_.grasps[static_cast<std::size_t>(g.graspClass)];
            }

            const PlacementRegion &region(const Placement &p) const
            {
                return problem_.placements[static_cast<std::size_t>(p.region)];
            }

            /** Where the object rests before segment s (the previous transit's placement, or the start's when s is the
                first) and after it (the next transit's, or the goal's); false when there is none (a transfer). */
            bool placementBefore(std::size_t s, Placement &p) const
            {
                if (s == 0)
                    p = problem_.start.object;
                else if (segmentOk_[s - 1] && path_.segments[s - 1].kind == PathSegment::Kind::Transit)
                    p = path_.segments[s - 1].placement;
                else
                    return false;
                return p.region >= 0 && static_cast<std::size_t>(p.region) < problem_.placements.size();
            }
            bool placementAfter(std::size_t s, Placement &p) const
            {
                if (s + 1 == path_.segments.size())
                    p = problem_.goal.object;
                else if (segmentOk_[s + 1] && path_.segments[s + 1].kind == PathSegment::Kind::Transit)
                    p = path_.segments[s + 1].placement;
                else
                    return false;
                return p.region >= 0 && static_cast<std::size_t>(p.region) < problem_.placements.size();
            }
            /** The transfer next to transit s (before it with \e before), or null. */
            const PathSegment *transferNext(std::size_t s, bool before) const
            {
                if (before ? s == 0 : s + 1 >= path_.segments.size())
                    return nullptr;
                const std::size_t o = before ? s - 1 : s + 1;
                return segmentOk_[o] && path_.segments[o].kind == PathSegment::Kind::Transfer ? &path_.segments[o]
                                                                                              : nullptr;
            }

            static std::string gripperLineText(const GripperLine &l)
            {
                return num(l.minDistance) + " to " + num(l.maxDistance) + " m along " + vec3(l.direction) +
                       " in the gripper frame";
            }
            std::string liftText(const PlacementRegion &r) const
            {
                return num(r.liftDistance) + " m along " + vec3(r.liftDirectionWorld()) + " in the world";
            }

            /** The motions the problem asks for at segment s: an approach before a grasp, a retreat after a release, a
                lift where a transfer leaves a region with one, a set-down where it reaches one. */
            void checkRequired(std::size_t s)
            {
                const PathSegment &sg = path_.segments[s];
                const std::string head = seg(s) + " (" + kindName(sg.kind) + ", " + roleText(sg.role) + ")";
                if (sg.kind == PathSegment::Kind::Transit)
                {
                    const PathSegment *next = transferNext(s, false), *prev = transferNext(s, true);
                    if (next != nullptr && graspClass(next->grasp).approach && sg.role != PathSegment::Role::Approach)
                        error(head + " ends at the grasp of " + seg(s + 1) + " without an approach: class '" +
                              graspClass(next->grasp).name + "' asks for one (" +
                              gripperLineText(*graspClass(next->grasp).approach) + ")");
                    const std::optional<GripperLine> retreat =
                        prev != nullptr ? graspClass(prev->grasp).retreatMotion() : std::nullopt;
                    if (retreat && sg.role != PathSegment::Role::Retreat)
                        error(head + " starts at the release of " + seg(s - 1) + " without a retreat: class '" +
                              graspClass(prev->grasp).name + "' asks for one (" + gripperLineText(*retreat) + ")");
                    return;
                }
                Placement p;
                if (placementBefore(s, p) && region(p).hasLift() && sg.role != PathSegment::Role::Lift)
                    error(head + " leaves region '" + region(p).name + "' without a lift: the region asks for " +
                          liftText(region(p)));
                if (placementAfter(s, p) && region(p).hasLift() && sg.role != PathSegment::Role::SetDown)
                    error(head + " reaches region '" + region(p).name + "' without a set-down: the region asks for " +
                          liftText(region(p)));
            }

            /** The line segment s of a role other than Free must follow; false (and an error) when the role is not
                where such a motion can be. */
            bool roleLine(std::size_t s, Line &line)
            {
                const PathSegment &sg = path_.segments[s];
                const std::string head = seg(s) + " (" + roleText(sg.role) + ")";
                if (roleKind(sg.role, sg.kind) != sg.kind)
                {
                    error(head + ": a " + kindName(sg.kind) +
                          " cannot have this role (approach and retreat are "
                          "transits, lift and set-down transfers)");
                    return false;
                }
                if (sg.role == PathSegment::Role::Approach || sg.role == PathSegment::Role::Retreat)
                {
                    const bool approach = sg.role == PathSegment::Role::Approach;
                    const PathSegment *t = transferNext(s, !approach);
                    if (t == nullptr)
                    {
                        error(head + (approach ? ": not followed by a transfer (an approach ends at a grasp)"
                                               : ": not preceded by a transfer (a retreat starts at a release)"));
                        return false;
                    }
                    const GraspClass &gc = graspClass(t->grasp);
                    const std::optional<GripperLine> gl = approach ? gc.approach : gc.retreatMotion();
                    if (!gl)
                    {
                        error(head + ": grasp class '" + gc.name + "' has no " + roleText(sg.role));
                        return false;
                    }
                    line.reference = problem_.objectPose(sg.placement) * problem_.gripperInObject(t->grasp);
                    line.direction = (approach ? -1.0 : 1.0) * (line.reference.linear() * gl->direction);
                    line.minLength = gl->minDistance;
                    line.maxLength = gl->maxDistance;
                    line.farEndFirst = approach;
                    line.what = "the " + roleText(sg.role) + " of class '" + gc.name + "'";
                    return true;
                }
                const bool lift = sg.role == PathSegment::Role::Lift;
                Placement p;
                if (!(lift ? placementBefore(s, p) : placementAfter(s, p)))
                {
                    error(head + (lift ? ": not preceded by a transit (a lift starts at a placement)"
                                       : ": not followed by a transit (a set-down ends at a placement)"));
                    return false;
                }
                const PlacementRegion &r = region(p);
                if (!r.hasLift())
                {
                    error(head + ": region '" + r.name + "' has no lift (lift distance 0)");
                    return false;
                }
                line.reference = problem_.objectPose(p);
                line.direction = r.liftDirectionWorld();
                line.minLength = line.maxLength = r.liftDistance;
                line.farEndFirst = !lift;
                line.object = true;
                line.objectInGripper = problem_.gripperInObject(sg.grasp).inverse();
                line.what = "the lift of region '" + r.name + "'";
                return true;
            }

            /** Segment s follows \e line: every waypoint and the states between them at steps of resolution stay on
                it (distance and turn within lineTolerance, never behind its reference), and its length is in range. */
            void checkLine(std::size_t s, const Line &line)
            {
                const PathSegment &sg = path_.segments[s];
                const double tol = options_.lineTolerance;
                const std::string head = seg(s) + " (" + roleText(sg.role) + ")";
                const char *moving = line.object ? "the object" : "the gripper";
                // offset along the line of the moving frame at q; false (and an error) when it leaves the line
                auto onLine = [&](const Eigen::VectorXd &q, const std::string &where, double &along)
                {
                    const Pose x = line.object ? Pose(gripper(q) * line.objectInGripper) : gripper(q);
                    const Eigen::Vector3d off = x.translation() - line.reference.translation();
                    along = off.dot(line.direction);
                    const double away = (off - along * line.direction).norm();
                    const double turn = logSO3(line.reference.linear().transpose() * x.linear()).norm();
                    if (away > tol)
                        error(head + ": " + moving + " leaves " + line.what + " at " + where + ": " + num(away) +
                              " m from the line through " + vec3(line.reference.translation()) + " along " +
                              vec3(line.direction) + " (tolerance " + num(tol) + " m)");
                    else if (turn > tol)
                        error(head + ": " + moving + " turns by " + num(turn) + " rad on " + line.what + " at " +
                              where + " (tolerance " + num(tol) + " rad)");
                    else if (along < -tol)
                        error(head + ": " + moving + " is " + num(-along) + " m behind the start of " + line.what +
                              " at " + where);
                    else
                        return true;
                    return false;
                };
                double along = 0.0;
                for (std::size_t i = 0; i < sg.waypoints.size(); ++i)
                {
                    if (!onLine(sg.waypoints[i], wp(s, i), along))
                        return;
                    if (i + 1 == sg.waypoints.size())
                        break;
                    const Eigen::VectorXd &qa = sg.waypoints[i], &qb = sg.waypoints[i + 1];
                    const auto steps =
                        std::max<long>(1, static_cast<long>(std::ceil((qb - qa).norm() / options_.resolution - 1e-12)));
                    for (long k = 1; k < steps; ++k)
                    {
                        const double t = static_cast<double>(k) / static_cast<double>(steps);
                        if (!onLine(qa + t * (qb - qa),
                                    "t = " + num(t) + " of motion waypoints[" + std::to_string(i) + "] -> waypoints[" +
                                        std::to_string(i + 1) + "]",
                                    along))
                            return;
                    }
                }
                const std::size_t far = line.farEndFirst ? 0 : sg.waypoints.size() - 1;
                onLine(sg.waypoints[far], wp(s, far), along);
                if (along < line.minLength - tol || along > line.maxLength + tol)
                    error(head + ": " + moving + " moves " + num(along) + " m along " + line.what + ", expected " +
                          (line.minLength == line.maxLength
                               ? num(line.minLength)
                               : "[" + num(line.minLength) + ", " + num(line.maxLength) + "]") +
                          " m (tolerance " + num(tol) + " m)");
            }

            void checkApproachMotions(std::size_t s)
            {
                checkRequired(s);
                Line line;
                if (path_.segments[s].role != PathSegment::Role::Free && roleLine(s, line))
                    checkLine(s, line);
            }

            const ManipulationProblem &problem_;
            const ManipulationPath &path_;
            const PathValidatorOptions &options_;
            const PlanningGroup &group_;
            const std::vector<std::string> names_;
            CollisionData data_;
            std::vector<bool> segmentOk_;
            PathValidationReport report_;
        };
    }  // namespace

    PathValidationReport validatePath(const ManipulationProblem &problem, const ManipulationPath &path,
                                      const PathValidatorOptions &options)
    {
        if (!problem.group || !problem.collision)
            throw Exception(
                "validatePath: the problem is not finalized (no planning group or collision world; call "
                "ManipulationProblem::finalize())");
        if (!(options.resolution > 0.0) || !std::isfinite(options.resolution))
            throw Exception("validatePath: resolution must be a positive number, got " + num(options.resolution));
        if (!(options.jointTolerance >= 0.0) || !(options.poseTolerance >= 0.0) || !(options.lineTolerance >= 0.0))
            throw Exception("validatePath: tolerances must be >= 0, got joint " + num(options.jointTolerance) +
                            ", pose " + num(options.poseTolerance) + ", line " + num(options.lineTolerance));
        Validator v(problem, path, options);
        return v.run();
    }
}  // namespace ompl_manip
