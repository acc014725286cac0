// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/collision/CollisionWorld.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>

#include "ompl_manip/collision/ConvexHull.h"
#include "ompl_manip/collision/FclTables.h"
#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    namespace
    {
        /** \brief Axis-aligned box in the world frame. */
        struct WorldBox
        {
            Eigen::Vector3d lo{Eigen::Vector3d::Zero()};
            Eigen::Vector3d hi{Eigen::Vector3d::Zero()};
        };

        inline bool overlap(const WorldBox &a, const WorldBox &b)
        {
            return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
        }

        /** \brief Lower bound of the distance between anything inside \e a and anything inside \e b. */
        inline double boxDistance(const WorldBox &a, const WorldBox &b)
        {
            const Eigen::Vector3d gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
            return gap.norm();
        }

        std::string quote(const std::string &s)
        {
            return "'" + s + "'";
        }
    }  // namespace

    struct CollisionWorld::Impl
    {
        enum class Owner : std::uint8_t
        {
            Robot,
            Scene,
            Object
        };

        /** \brief One FCL geometry placed in its owner's frame. */
        struct Geom
        {
            std::shared_ptr<const fcl::CollisionGeometryd> fcl;
            Owner owner{Owner::Robot};
            /** \brief Robot: link index; scene: body index; object: -1. */
            int body{-1};
            /** \brief Pose of the geometry in the link frame (robot), in the world (scene), in the object frame. */
            Pose origin{Pose::Identity()};
            /** \brief Robot geometry on a link driven by a group variable. */
            bool moving{false};
            /** \brief Local AABB (centre and half extents) in the geometry frame. */
            Eigen::Vector3d aabbCentre{Eigen::Vector3d::Zero()};
            Eigen::Vector3d aabbHalf{Eigen::Vector3d::Zero()};
            std::string bodyName;
            std::string label;
        };

        struct Pair
        {
            std::uint32_t a{0}, b{0};
            /** \brief Test the geometries' oriented boxes before FCL: not for spheres (their own test is cheaper) nor
                for two boxes (FCL's box-box test is that separating-axis test). */
            bool obb{false};
            fcl_tables::CollideFunction collide{nullptr};
            fcl_tables::DistanceFunction distance{nullptr};
        };

        std::vector<Geom> geoms;
        /** \brief Indices of robot geometries on moving links (their poses are recomputed at each check). */
        std::vector<std::uint32_t> movingRobot;
        /** \brief Indices of robot geometries on links no group variable moves (pose fixed by the group). */
        std::vector<std::uint32_t> staticRobot;
        std::uint32_t objectBegin{0};
        /** \brief Pairs checked in each ObjectState::Mode (Absent, AtRest, Attached). */
        std::vector<Pair> pairs[3];
        /** \brief A run of consecutive pairs of one mode with the same first geometry; when the second geometries
            are all of one scene body with several geometries (\e body >= 0), that body's box is tested first. */
        struct PairGroup
        {
            std::uint32_t a{0}, begin{0}, end{0};
            int body{-1};
        };
        std::vector<PairGroup> groups[3];
        /** \brief Geometry index range [begin, end) of each scene body. */
        std::vector<std::pair<std::uint32_t, std::uint32_t>> sceneBodies;

        static std::size_t modeIndex(ObjectState::Mode m)
        {
            return static_cast<std::size_t>(m);
        }
    };

    struct CollisionData::Impl
    {
        const CollisionWorld::Impl *world{nullptr};
        /** \brief World pose of each geometry (same indexing as CollisionWorld::Impl::geoms). */
        std::vector<Pose, Eigen::aligned_allocator<Pose>> poses;
        std::vector<WorldBox> boxes;
        /** \brief Box around all geometries of each scene body (CollisionWorld::Impl::sceneBodies). */
        std::vector<WorldBox> sceneBodyBoxes;
        fcl_tables::Solver solver;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::DistanceRequestd distanceRequest;
        fcl::DistanceResultd distanceResult;
        Eigen::VectorXd motionState;
        std::vector<std::pair<long, long>> intervals;
    };

    namespace
    {
        using Geom = CollisionWorld::Impl::Geom;
        using Pair = CollisionWorld::Impl::Pair;
        using Owner = CollisionWorld::Impl::Owner;

        void checkPositive(double v, const char *what, const std::string &label)
        {
            if (!std::isfinite(v) || v <= 0.0)
            {
                std::ostringstream s;
                s << label << ": " << what << " must be positive and finite, got " << v;
                throw Exception(s.str());
            }
        }

        /** \brief Builds and caches the FCL geometries (meshes shared by TriangleMesh and representation). */
        class GeometryFactory
        {
        public:
            std::shared_ptr<const fcl::CollisionGeometryd> make(const Shape &shape, bool asConvexHull,
                                                                const std::string &label)
            {
                std::shared_ptr<fcl::CollisionGeometryd> g;
                switch (shape.type)
                {
                    case Shape::Type::Box:
                        for (int k = 0; k < 3; ++k)
                            checkPositive(shape.size[k], "box size", label);
                        g = std::make_shared<fcl::Boxd>(shape.size);
                        break;
                    case Shape::Type::Sphere:
                        checkPositive(shape.radius, "sphere radius", label);
                        g = std::make_shared<fcl::Sphered>(shape.radius);
                        break;
                    case Shape::Type::Cylinder:
                        checkPositive(shape.radius, "cylinder radius", label);
                        checkPositive(shape.length, "cylinder length", label);
                        g = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
                        break;
                    case Shape::Type::Mesh:
                        return mesh(shape, asConvexHull, label);
                }
                if (!g)
                    throw Exception(label + ": unknown shape type");
                g->computeLocalAABB();
                return g;
            }

        private:
            std::shared_ptr<const fcl::CollisionGeometryd> mesh(const Shape &shape, bool asConvexHull,
                                                                const std::string &label)
            {
                if (!shape.mesh || shape.mesh->triangles.empty() || shape.mesh->vertices.empty())
                    throw Exception(label + ": mesh has no triangles");
                const TriangleMesh &m = *shape.mesh;
                const auto key = std::make_pair(shape.mesh.get(), asConvexHull);
                auto it = cache_.find(key);
                if (it != cache_.end())
                    return it->second;
                const int nv = static_cast<int>(m.vertices.size());
                for (const auto &v : m.vertices)
                    if (!v.allFinite())
                        throw Exception(label + ": mesh " + quote(m.source) + " has a non-finite vertex");
                for (const auto &t : m.triangles)
                    if ((t.array() < 0).any() || (t.array() >= nv).any())
                        throw Exception(label + ": mesh " + quote(m.source) + " has a triangle index outside [0, " +
                                        std::to_string(nv) + ")");

                std::shared_ptr<fcl::CollisionGeometryd> g;
                if (asConvexHull)
                {
                    TriangleMesh hull;
                    std::string why;
                    if (computeConvexHull(m.vertices, hull, &why))
                    {
                        auto vertices =
                            std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
                        auto faces = std::make_shared<std::vector<int>>();
                        faces->reserve(4 * hull.triangles.size());
                        for (const auto &t : hull.triangles)
                        {
                            faces->push_back(3);
                            faces->push_back(t[0]);
                            faces->push_back(t[1]);
                            faces->push_back(t[2]);
                        }
                        g = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
                    }
                    // A flat mesh (no volume) has no 3-D hull: it is checked exactly as given, as a BVH.
                }
                if (!g)
                {
                    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                    std::vector<fcl::Vector3d> vertices(m.vertices.begin(), m.vertices.end());
                    std::vector<fcl::Triangle> triangles;
                    triangles.reserve(m.triangles.size());
                    for (const auto &t : m.triangles)
                        triangles.emplace_back(t[0], t[1], t[2]);
                    if (bvh->beginModel(static_cast<int>(triangles.size()), nv) != fcl::BVH_OK ||
                        bvh->addSubModel(vertices, triangles) != fcl::BVH_OK || bvh->endModel() != fcl::BVH_OK)
                        throw Exception(label + ": FCL could not build a BVH of mesh " + quote(m.source));
                    g = bvh;
                }
                g->computeLocalAABB();
                cache_.emplace(key, g);
                return g;
            }

            std::map<std::pair<const TriangleMesh *, bool>, std::shared_ptr<const fcl::CollisionGeometryd>> cache_;
        };

        std::string describe(const Geom &g)
        {
            return g.label + " (" + fcl_tables::nodeTypeName(g.fcl->getNodeType()) + ")";
        }

        /** \brief A pair ordered as fcl::collide() orders it (BVH first against a shape), with FCL's functions;
            throws when FCL 0.7 cannot check it. */
        Pair makePair(const std::vector<Geom> &geoms, std::uint32_t a, std::uint32_t b)
        {
            if (geoms[a].fcl->getObjectType() == fcl::OT_GEOM && geoms[b].fcl->getObjectType() == fcl::OT_BVH)
                std::swap(a, b);
            Pair p;
            p.a = a;
            p.b = b;
            const fcl::NODE_TYPE ta = geoms[a].fcl->getNodeType(), tb = geoms[b].fcl->getNodeType();
            p.obb = ta != fcl::GEOM_SPHERE && tb != fcl::GEOM_SPHERE && !(ta == fcl::GEOM_BOX && tb == fcl::GEOM_BOX);
            p.collide = fcl_tables::collideFunction(ta, tb);
            p.distance = fcl_tables::distanceFunction(ta, tb);
            if (p.collide == nullptr || p.distance == nullptr)
                throw Exception(std::string("FCL 0.7 has no ") + (p.collide == nullptr ? "collision" : "distance") +
                                " function between " + describe(geoms[a]) + " and " + describe(geoms[b]) +
                                ": this pair cannot be checked");
            return p;
        }

        void placeGeom(const Geom &g, const Pose &framePose, Pose &pose, WorldBox &box)
        {
            pose = framePose * g.origin;
            const Eigen::Vector3d c = pose * g.aabbCentre;
            const Eigen::Vector3d h = pose.linear().cwiseAbs() * g.aabbHalf;
            box.lo = c - h;
            box.hi = c + h;
        }

        /** \brief Splits each mode's pairs into runs with the same first geometry and, for the second, one scene body
            (body >= 0 when it has several geometries: its box is then tested before its pairs). The pairs' order is
            kept, so the first colliding pair reported is the same as without the grouping. */
        void groupPairs(CollisionWorld::Impl &w)
        {
            std::vector<int> sceneBodyOf(w.geoms.size(), -1);
            for (std::size_t b = 0; b < w.sceneBodies.size(); ++b)
                for (std::uint32_t i = w.sceneBodies[b].first; i < w.sceneBodies[b].second; ++i)
                    sceneBodyOf[i] = static_cast<int>(b);
            for (std::size_t m = 0; m < 3; ++m)
            {
                const std::vector<Pair> &pairs = w.pairs[m];
                std::vector<CollisionWorld::Impl::PairGroup> &groups = w.groups[m];
                groups.clear();
                for (std::uint32_t i = 0; i < pairs.size();)
                {
                    const int body = sceneBodyOf[pairs[i].b];
                    std::uint32_t j = i + 1;
                    while (body >= 0 && j < pairs.size() && pairs[j].a == pairs[i].a && sceneBodyOf[pairs[j].b] == body)
                        ++j;
                    CollisionWorld::Impl::PairGroup g;
                    g.a = pairs[i].a;
                    g.begin = i;
                    g.end = j;
                    g.body = j - i > 1 ? body : -1;
                    groups.push_back(g);
                    i = j;
                }
            }
        }
    }  // namespace

    namespace
    {
        /** \brief Which links move with the group variables (joints are in topological order). */
        std::vector<bool> movingLinks(const PlanningGroup &group)
        {
            const RobotModel &model = group.model();
            std::vector<bool> groupVariable(model.numVariables(), false);
            for (int v : group.variables())
                groupVariable[static_cast<std::size_t>(v)] = true;
            std::vector<bool> moving(model.links().size(), false);
            for (const Joint &j : model.joints())
            {
                const bool driven = (j.variable >= 0 && groupVariable[static_cast<std::size_t>(j.variable)]) ||
                                    (j.mimicVariable >= 0 && groupVariable[static_cast<std::size_t>(j.mimicVariable)]);
                moving[static_cast<std::size_t>(j.childLink)] =
                    moving[static_cast<std::size_t>(j.parentLink)] || driven;
            }
            return moving;
        }

        void addRobotGeoms(CollisionWorld::Impl &w, const PlanningGroup &group, const CollisionOptions &options,
                           GeometryFactory &factory)
        {
            const RobotModel &model = group.model();
            const std::vector<bool> movingLink = movingLinks(group);
            for (std::size_t l = 0; l < model.links().size(); ++l)
            {
                const Link &link = model.links()[l];
                for (std::size_t c = 0; c < link.collisions.size(); ++c)
                {
                    const CollisionGeometry &cg = link.collisions[c];
                    Geom g;
                    g.owner = Owner::Robot;
                    g.body = static_cast<int>(l);
                    g.origin = cg.origin;
                    g.moving = movingLink[l];
                    g.bodyName = link.name;
                    g.label =
                        cg.label.empty() ? "link " + quote(link.name) + " collision " + std::to_string(c) : cg.label;
                    // Gripper meshes stay exact: the hull of open fingers would fill the space where the object sits
                    // when it is grasped or released (an at-rest object between the fingers is checked against them).
                    const bool hull = options.robotMeshesAsConvexHulls && !group.isGripperLink(static_cast<int>(l));
                    g.fcl = factory.make(cg.shape, hull, g.label);
                    (g.moving ? w.movingRobot : w.staticRobot).push_back(static_cast<std::uint32_t>(w.geoms.size()));
                    w.geoms.push_back(std::move(g));
                }
            }
        }

        void addSceneGeoms(CollisionWorld::Impl &w, const Scene &scene, GeometryFactory &factory)
        {
            for (std::size_t s = 0; s < scene.bodies.size(); ++s)
            {
                const SceneBody &body = scene.bodies[s];
                const auto first = static_cast<std::uint32_t>(w.geoms.size());
                for (std::size_t c = 0; c < body.body.geometries.size(); ++c)
                {
                    const CollisionGeometry &cg = body.body.geometries[c];
                    Geom g;
                    g.owner = Owner::Scene;
                    g.body = static_cast<int>(s);
                    g.origin = body.pose * cg.origin;
                    g.bodyName = body.body.name;
                    g.label = cg.label.empty()
                                  ? "scene body " + quote(body.body.name) + " collision " + std::to_string(c)
                                  : cg.label;
                    g.fcl = factory.make(cg.shape, false, g.label);
                    w.geoms.push_back(std::move(g));
                }
                w.sceneBodies.emplace_back(first, static_cast<std::uint32_t>(w.geoms.size()));
            }
        }

        void addObjectGeoms(CollisionWorld::Impl &w, const RigidBody &object, GeometryFactory &factory)
        {
            if (object.geometries.empty())
                throw Exception("CollisionWorld: object " + quote(object.name) + " has no collision geometry");
            for (std::size_t c = 0; c < object.geometries.size(); ++c)
            {
                const CollisionGeometry &cg = object.geometries[c];
                Geom g;
                g.owner = Owner::Object;
                g.origin = cg.origin;
                g.bodyName = object.name;
                g.label =
                    cg.label.empty() ? "object " + quote(object.name) + " collision " + std::to_string(c) : cg.label;
                g.fcl = factory.make(cg.shape, false, g.label);
                w.geoms.push_back(std::move(g));
            }
        }

        /** \brief The pairs of each mode. Robot links that no group variable moves and the scene form the fixed
            world: pairs among them are never checked (their state cannot change during planning), but each of them
            is checked against every moving link. \e robotEnd: the first geometry after the robot's. */
        void buildPairs(CollisionWorld::Impl &w, const PlanningGroup &group, std::uint32_t robotEnd)
        {
            using Impl = CollisionWorld::Impl;
            const auto end = static_cast<std::uint32_t>(w.geoms.size());
            std::vector<Pair> robotPairs;
            for (std::uint32_t i : w.movingRobot)
                for (std::uint32_t s = robotEnd; s < w.objectBegin; ++s)
                    robotPairs.push_back(makePair(w.geoms, i, s));
            for (std::uint32_t i = 0; i < robotEnd; ++i)
                for (std::uint32_t j = i + 1; j < robotEnd; ++j)
                {
                    const Geom &a = w.geoms[i], &b = w.geoms[j];
                    if (a.body == b.body || (!a.moving && !b.moving))
                        continue;
                    if (group.model().selfCollisionEnabled(a.body, b.body))
                        robotPairs.push_back(makePair(w.geoms, i, j));
                }
            for (auto &p : w.pairs)
                p = robotPairs;
            for (std::uint32_t o = w.objectBegin; o < end; ++o)
            {
                for (std::uint32_t s = robotEnd; s < w.objectBegin; ++s)
                {
                    const Pair p = makePair(w.geoms, o, s);
                    w.pairs[Impl::modeIndex(ObjectState::Mode::AtRest)].push_back(p);
                    w.pairs[Impl::modeIndex(ObjectState::Mode::Attached)].push_back(p);
                }
                for (std::uint32_t r = 0; r < robotEnd; ++r)
                {
                    const Pair p = makePair(w.geoms, o, r);
                    w.pairs[Impl::modeIndex(ObjectState::Mode::AtRest)].push_back(p);
                    if (!group.isGripperLink(w.geoms[r].body))
                        w.pairs[Impl::modeIndex(ObjectState::Mode::Attached)].push_back(p);
                }
            }
        }
    }  // namespace

    CollisionWorld::CollisionWorld(PlanningGroup::ConstPtr group, RigidBodyPtr object, ScenePtr scene,
                                   CollisionOptions options)
        : group_(std::move(group))
        , object_(std::move(object))
        , scene_(std::move(scene))
        , options_(options)
        , impl_(std::make_unique<Impl>())
    {
        if (!group_)
            throw Exception("CollisionWorld: the planning group is null");
        Impl &w = *impl_;
        GeometryFactory factory;
        addRobotGeoms(w, *group_, options_, factory);
        const auto robotEnd = static_cast<std::uint32_t>(w.geoms.size());
        if (scene_)
            addSceneGeoms(w, *scene_, factory);
        w.objectBegin = static_cast<std::uint32_t>(w.geoms.size());
        if (object_)
            addObjectGeoms(w, *object_, factory);
        for (Geom &g : w.geoms)
        {
            g.aabbCentre = g.fcl->aabb_local.center();
            g.aabbHalf = 0.5 * (g.fcl->aabb_local.max_ - g.fcl->aabb_local.min_);
        }
        buildPairs(w, *group_, robotEnd);
        groupPairs(w);
    }

    CollisionWorld::~CollisionWorld() = default;

    std::size_t CollisionWorld::numPairs(ObjectState::Mode mode) const
    {
        return impl_->pairs[Impl::modeIndex(mode)].size();
    }

    std::vector<std::pair<std::string, std::string>> CollisionWorld::checkedPairs(ObjectState::Mode mode) const
    {
        std::vector<std::pair<std::string, std::string>> out;
        for (const Pair &p : impl_->pairs[Impl::modeIndex(mode)])
            out.emplace_back(impl_->geoms[p.a].label, impl_->geoms[p.b].label);
        return out;
    }

    CollisionData::CollisionData(const CollisionWorld &world)
        : kinematics(world.group().model()), impl_(std::make_unique<Impl>())
    {
        const CollisionWorld::Impl &w = world.impl();
        Impl &d = *impl_;
        d.world = &w;
        d.poses.assign(w.geoms.size(), Pose::Identity());
        d.boxes.assign(w.geoms.size(), WorldBox());
        d.request.num_max_contacts = 1;
        d.request.enable_contact = false;
        d.motionState.resize(static_cast<Eigen::Index>(world.group().dimension()));
        // Scene geometries are placed once; so are robot links that no group variable moves (any group
        // configuration gives them the same pose).
        for (std::size_t i = 0; i < w.geoms.size(); ++i)
            if (w.geoms[i].owner == CollisionWorld::Impl::Owner::Scene)
                placeGeom(w.geoms[i], Pose::Identity(), d.poses[i], d.boxes[i]);
        d.sceneBodyBoxes.resize(w.sceneBodies.size());
        for (std::size_t b = 0; b < w.sceneBodies.size(); ++b)
        {
            WorldBox &box = d.sceneBodyBoxes[b];
            box.lo.setConstant(std::numeric_limits<double>::infinity());
            box.hi.setConstant(-std::numeric_limits<double>::infinity());
            for (std::uint32_t i = w.sceneBodies[b].first; i < w.sceneBodies[b].second; ++i)
            {
                box.lo = box.lo.cwiseMin(d.boxes[i].lo);
                box.hi = box.hi.cwiseMax(d.boxes[i].hi);
            }
        }
        if (!w.staticRobot.empty())
        {
            const PlanningGroup &group = world.group();
            const Eigen::VectorXd q = 0.5 * (group.lowerBounds() + group.upperBounds());
            forwardKinematics(group, q, kinematics);
            for (std::uint32_t i : w.staticRobot)
                placeGeom(w.geoms[i], kinematics.linkPoses[static_cast<std::size_t>(w.geoms[i].body)], d.poses[i],
                          d.boxes[i]);
        }
    }

    CollisionData::~CollisionData() = default;

    namespace
    {
        using WorldImpl = CollisionWorld::Impl;
        using DataImpl = CollisionData::Impl;

        void checkData(const WorldImpl &w, const DataImpl &d)
        {
            if (d.world != &w)
                throw Exception("CollisionData was made for another CollisionWorld");
        }

        void checkConfig(const PlanningGroup &group, const Eigen::Ref<const Eigen::VectorXd> &q, const char *what)
        {
            if (static_cast<std::size_t>(q.size()) != group.dimension())
                throw Exception(std::string("collision check: ") + what + " has " + std::to_string(q.size()) +
                                " values, the group of robot " + quote(group.model().name()) + " has " +
                                std::to_string(group.dimension()) + " variables");
            if (!q.allFinite())
                throw Exception(std::string("collision check: ") + what + " has a NaN or infinite value");
        }

        void checkObject(const RigidBodyPtr &object, const ObjectState &state)
        {
            if (state.mode != ObjectState::Mode::Absent && !object)
                throw Exception("collision check: an object state was given but the CollisionWorld has no object");
        }

        /** \brief FK, moving robot geometries, then the object. */
        void place(const PlanningGroup &group, const WorldImpl &w, CollisionData &data,
                   const Eigen::Ref<const Eigen::VectorXd> &q, const ObjectState &object)
        {
            ++data.checks;
            DataImpl &d = data.impl();
            forwardKinematics(group, q, data.kinematics);
            for (std::uint32_t i : w.movingRobot)
                placeGeom(w.geoms[i], data.kinematics.linkPoses[static_cast<std::size_t>(w.geoms[i].body)], d.poses[i],
                          d.boxes[i]);
            if (object.mode == ObjectState::Mode::Absent)
                return;
            const Pose objectPose = object.mode == ObjectState::Mode::AtRest
                                        ? object.pose
                                        : Pose(gripperPose(group, data.kinematics) * object.grasp);
            for (std::size_t i = w.objectBegin; i < w.geoms.size(); ++i)
                placeGeom(w.geoms[i], objectPose, d.poses[i], d.boxes[i]);
        }

        /** \brief Whether the oriented boxes around the pair's geometries (their local AABBs at their poses) are
            disjoint (separating axis test, fcl::obbDisjoint): a cheap exact rejection where the world AABBs of
            rotated shapes overlap but the shapes are apart, before FCL's GJK (a box against a cylinder costs
            ~1 us there, and on MobM the wrist cylinder meets the held frame's bars' boxes far more often than the
            bars; docs/architecture.md, "Hot paths"). */
        bool orientedBoxesDisjoint(const WorldImpl &w, const DataImpl &d, const Pair &p)
        {
            const Geom &ga = w.geoms[p.a], &gb = w.geoms[p.b];
            const Pose &pa = d.poses[p.a], &pb = d.poses[p.b];
            // box b in the frame of box a (the convention of fcl::obbDisjoint: rotation and translation of the second
            // box relative to the first)
            const Eigen::Matrix3d R = pa.linear().transpose() * pb.linear();
            const Eigen::Vector3d T = pa.linear().transpose() * (pb * gb.aabbCentre - pa * ga.aabbCentre);
            return fcl::obbDisjoint<double>(R, T, ga.aabbHalf, gb.aabbHalf);
        }

        const char *ownerName(Owner o)
        {
            switch (o)
            {
                case Owner::Robot:
                    return "link";
                case Owner::Scene:
                    return "scene body";
                case Owner::Object:
                    return "object";
            }
            return "";
        }

        /** \brief FCL test of one pair after its boxes; fills \e report on a collision. */
        bool collidePair(const WorldImpl &w, DataImpl &d, const Pair &p, CollisionReport *report)
        {
            if (!overlap(d.boxes[p.a], d.boxes[p.b]) || (p.obb && orientedBoxesDisjoint(w, d, p)))
                return false;
            d.result.clear();
            p.collide(w.geoms[p.a].fcl.get(), d.poses[p.a], w.geoms[p.b].fcl.get(), d.poses[p.b], &d.solver, d.request,
                      d.result);
            if (!d.result.isCollision())
                return false;
            if (report != nullptr)
            {
                report->collision = true;
                report->bodyA = w.geoms[p.a].bodyName;
                report->bodyB = w.geoms[p.b].bodyName;
                report->geometryA = w.geoms[p.a].label;
                report->geometryB = w.geoms[p.b].label;
                report->kindA = ownerName(w.geoms[p.a].owner);
                report->kindB = ownerName(w.geoms[p.b].owner);
            }
            return true;
        }

        bool anyCollision(const WorldImpl &w, DataImpl &d, ObjectState::Mode mode, CollisionReport *report)
        {
            const std::vector<Pair> &pairs = w.pairs[WorldImpl::modeIndex(mode)];
            for (const WorldImpl::PairGroup &g : w.groups[WorldImpl::modeIndex(mode)])
            {
                if (g.body >= 0 && !overlap(d.boxes[g.a], d.sceneBodyBoxes[static_cast<std::size_t>(g.body)]))
                    continue;
                for (std::uint32_t i = g.begin; i < g.end; ++i)
                    if (collidePair(w, d, pairs[i], report))
                        return true;
            }
            return false;
        }

        void clearReport(CollisionReport *report)
        {
            if (report != nullptr)
                *report = CollisionReport();
        }
    }  // namespace

    bool CollisionWorld::inCollision(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                     const ObjectState &object, CollisionReport *report) const
    {
        checkData(*impl_, data.impl());
        checkConfig(*group_, q, "configuration");
        checkObject(object_, object);
        clearReport(report);
        place(*group_, *impl_, data, q, object);
        return anyCollision(*impl_, data.impl(), object.mode, report);
    }

    std::vector<CollisionReport> CollisionWorld::collidingPairs(CollisionData &data,
                                                                const Eigen::Ref<const Eigen::VectorXd> &q,
                                                                const ObjectState &object) const
    {
        checkData(*impl_, data.impl());
        checkConfig(*group_, q, "configuration");
        checkObject(object_, object);
        place(*group_, *impl_, data, q, object);
        std::vector<CollisionReport> out;
        CollisionReport report;
        for (const Impl::Pair &p : impl_->pairs[Impl::modeIndex(object.mode)])
            if (collidePair(*impl_, data.impl(), p, &report))
                out.push_back(report);
        return out;
    }

    std::vector<std::string> CollisionWorld::sceneBodiesOnSegment(const Eigen::Vector3d &a,
                                                                  const Eigen::Vector3d &b) const
    {
        if (!a.allFinite() || !b.allFinite())
            throw Exception("sceneBodiesOnSegment: a non-finite end point");
        // A box 10 um thick along the segment: FCL checks a box against every shape and BVH.
        const Eigen::Vector3d d = b - a;
        const double length = std::max(d.norm(), 1e-5);
        const fcl::Boxd rod(1e-5, 1e-5, length);
        Pose pose = Pose::Identity();
        pose.translation() = 0.5 * (a + b);
        if (d.norm() > 0.0)
            pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
        fcl_tables::Solver solver;
        fcl::CollisionRequestd request;
        std::vector<std::string> out;
        const Impl &w = *impl_;
        for (std::size_t s = 0; s < w.sceneBodies.size(); ++s)
            for (std::uint32_t i = w.sceneBodies[s].first; i < w.sceneBodies[s].second; ++i)
            {
                const Geom &g = w.geoms[i];
                fcl::CollisionResultd result;
                const bool bvh = g.fcl->getObjectType() == fcl::OT_BVH;
                const fcl_tables::CollideFunction f =
                    bvh ? fcl_tables::collideFunction(g.fcl->getNodeType(), fcl::GEOM_BOX)
                        : fcl_tables::collideFunction(fcl::GEOM_BOX, g.fcl->getNodeType());
                if (f == nullptr)
                    throw Exception("FCL 0.7 has no collision function between a box and " + describe(g));
                if (bvh)
                    f(g.fcl.get(), g.origin, &rod, pose, &solver, request, result);
                else
                    f(&rod, pose, g.fcl.get(), g.origin, &solver, request, result);
                if (result.isCollision())
                {
                    out.push_back(g.bodyName);
                    break;
                }
            }
        return out;
    }

    double CollisionWorld::clearance(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                     const ObjectState &object) const
    {
        if (inCollision(data, q, object))
            return 0.0;
        const Impl &w = *impl_;
        CollisionData::Impl &d = data.impl();
        double best = std::numeric_limits<double>::infinity();
        for (const Impl::Pair &p : w.pairs[Impl::modeIndex(object.mode)])
        {
            if (boxDistance(d.boxes[p.a], d.boxes[p.b]) >= best)
                continue;
            d.distanceResult.clear();
            const double dist = p.distance(w.geoms[p.a].fcl.get(), d.poses[p.a], w.geoms[p.b].fcl.get(), d.poses[p.b],
                                           &d.solver, d.distanceRequest, d.distanceResult);
            best = std::min(best, std::max(0.0, dist));
        }
        return best;
    }

    bool CollisionWorld::motionValid(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &a,
                                     const Eigen::Ref<const Eigen::VectorXd> &b, const ObjectState &object,
                                     double resolution, CollisionReport *report) const
    {
        checkData(*impl_, data.impl());
        checkConfig(*group_, a, "motion start");
        checkConfig(*group_, b, "motion end");
        checkObject(object_, object);
        if (!std::isfinite(resolution) || resolution <= 0.0)
            throw Exception("motionValid: resolution must be positive and finite, got " + std::to_string(resolution));
        clearReport(report);
        CollisionData::Impl &d = data.impl();
        auto collides = [&](const Eigen::VectorXd &q)
        {
            place(*group_, *impl_, data, q, object);
            return anyCollision(*impl_, d, object.mode, report);
        };
        d.motionState = a;
        if (collides(d.motionState))
            return false;
        d.motionState = b;
        if (collides(d.motionState))
            return false;
        const double length = (b - a).norm();
        const double steps = std::ceil(length / resolution);
        if (!(steps < 1e9))
            throw Exception("motionValid: " + std::to_string(steps) + " steps for a motion of length " +
                            std::to_string(length) + " at resolution " + std::to_string(resolution));
        const long n = std::max(1L, static_cast<long>(steps));
        // Interior states i/n, i = 1 .. n-1, in bisection order (midpoints first).
        d.intervals.clear();
        std::size_t head = 0;
        if (n > 1)
            d.intervals.emplace_back(1, n - 1);
        while (head < d.intervals.size())
        {
            const auto [lo, hi] = d.intervals[head++];
            const long mid = lo + (hi - lo) / 2;
            d.motionState = a + (static_cast<double>(mid) / static_cast<double>(n)) * (b - a);
            if (collides(d.motionState))
                return false;
            if (lo <= mid - 1)
                d.intervals.emplace_back(lo, mid - 1);
            if (mid + 1 <= hi)
                d.intervals.emplace_back(mid + 1, hi);
            // Keep the queue's storage bounded: drop the consumed front once it dominates.
            if (head > 1024 && head * 2 > d.intervals.size())
            {
                d.intervals.erase(d.intervals.begin(), d.intervals.begin() + static_cast<long>(head));
                head = 0;
            }
        }
        return true;
    }

    Pose CollisionWorld::objectPose(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                    const ObjectState &object) const
    {
        switch (object.mode)
        {
            case ObjectState::Mode::AtRest:
                return object.pose;
            case ObjectState::Mode::Attached:
                checkConfig(*group_, q, "configuration");
                forwardKinematics(*group_, q, data.kinematics);
                return gripperPose(*group_, data.kinematics) * object.grasp;
            case ObjectState::Mode::Absent:
                break;
        }
        throw Exception("objectPose: the object state is Absent, it has no pose");
    }
}  // namespace ompl_manip
