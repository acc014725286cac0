// SPDX-License-Identifier: BSD-3-Clause
// GraspSpace and PlacementSpace: sampling inside the class/region intervals, Grasp/Placement <-> state round trips,
// metric properties, interpolation, enforceBounds, OMPL's sanity checks, and agreement with ManipulationContext.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstring>
#include <map>

#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/spaces/GraspSpace.h"
#include "ompl_manip/spaces/ManipulationContext.h"
#include "ompl_manip/spaces/PlacementSpace.h"
#include "ompl_manip/util/Exception.h"
#include "test_util.h"

namespace ob = ompl::base;
using namespace ompl_manip;

namespace
{
    constexpr double kPi = boost::math::constants::pi<double>();

    /** Fixed global seed, set once before any RNG of this process is created. */
    void seedOnce()
    {
        static const bool seeded = []
        {
            ompl::RNG::setSeed(12345);
            return true;
        }();
        (void)seeded;
    }

    ManipulationProblem::ConstPtr loaded(const std::string &name)
    {
        seedOnce();
        static std::map<std::string, ManipulationProblem::ConstPtr> cache;
        auto &p = cache[name];
        if (!p)
            p = loadProblem(ompl_manip_test::resource("problems/" + name + ".yaml"));
        return p;
    }

    /** Hand-built problem (not finalized; the spaces only read grasps and placements): three grasp classes of
        dimensions 2, 3 (one full-turn rotation) and 0, two regions (full-turn theta and theta in [0, 1]). */
    ManipulationProblem::ConstPtr synthetic()
    {
        seedOnce();
        auto p = std::make_shared<ManipulationProblem>();
        p->name = "synthetic";
        GraspClass a;
        a.name = "a";
        a.params = {{"t", GraspParameter::Kind::Translation, 0, -0.1, 0.2},
                    {"r", GraspParameter::Kind::Rotation, 2, -0.5, 0.5}};
        GraspClass b;
        b.name = "b";
        b.params = {{"t", GraspParameter::Kind::Translation, 2, 0.0, 0.05},
                    {"r", GraspParameter::Kind::Rotation, 2, -kPi, kPi},
                    {"u", GraspParameter::Kind::Translation, 1, 0.3, 0.3}};
        GraspClass c;
        c.name = "point";
        p->grasps = {a, b, c};
        PlacementRegion r0;
        r0.name = "table";
        r0.xMin = -1.0, r0.xMax = 1.0, r0.yMin = 0.0, r0.yMax = 0.5, r0.thetaMin = -kPi, r0.thetaMax = kPi;
        PlacementRegion r1;
        r1.name = "shelf";
        r1.xMin = 2.0, r1.xMax = 2.5, r1.yMin = -0.2, r1.yMax = -0.1, r1.thetaMin = 0.0, r1.thetaMax = 1.0;
        p->placements = {r0, r1};
        return p;
    }

    std::vector<ManipulationProblem::ConstPtr> allProblems()
    {
        return {loaded("pick_place"), loaded("regrasp"), synthetic()};
    }

    using IS = IndexedIntervalSpace::StateType;

    /** RAII state. */
    struct St
    {
        const ob::StateSpace *sp;
        ob::State *s;
        explicit St(const ob::StateSpace &space) : sp(&space), s(space.allocState())
        {
        }
        ~St()
        {
            sp->freeState(s);
        }
        IS *operator->() const
        {
            return s->as<IS>();
        }
    };

    bool sameValues(const IndexedIntervalSpace &sp, const ob::State *a, const ob::State *b)
    {
        return a->as<IS>()->index == b->as<IS>()->index &&
               std::memcmp(a->as<IS>()->values, b->as<IS>()->values, sp.maxDimension() * sizeof(double)) == 0;
    }
}  // namespace

TEST(GraspPlacementSpaces, SamplesInsideTheirIntervals)
{
    for (const auto &prob : allProblems())
    {
        GraspSpace gs(prob);
        PlacementSpace ps(prob);
        auto gsam = gs.allocDefaultStateSampler();
        auto psam = ps.allocDefaultStateSampler();
        St g(gs), p(ps);
        std::vector<int> gHits(prob->grasps.size(), 0), pHits(prob->placements.size(), 0);
        for (int i = 0; i < 1000; ++i)
        {
            gsam->sampleUniform(g.s);
            ASSERT_GE(g->index, 0);
            ASSERT_LT(g->index, static_cast<int>(prob->grasps.size()));
            ++gHits[g->index];
            const Grasp grasp = gs.stateToGrasp(g.s);
            const GraspClass &gc = prob->grasps[grasp.graspClass];
            ASSERT_EQ(grasp.params.size(), static_cast<Eigen::Index>(gc.dimension()));
            for (std::size_t k = 0; k < gc.dimension(); ++k)
            {
                ASSERT_GE(grasp.params[k], gc.params[k].lower) << prob->name;
                ASSERT_LE(grasp.params[k], gc.params[k].upper) << prob->name;
            }
            ASSERT_TRUE(gc.contains(grasp.params, 0.0));
            for (std::size_t k = gc.dimension(); k < gs.maxDimension(); ++k)
                ASSERT_EQ(g->values[k], 0.0);
            ASSERT_TRUE(gs.satisfiesBounds(g.s));

            psam->sampleUniform(p.s);
            const Placement pl = ps.stateToPlacement(p.s);
            ASSERT_GE(pl.region, 0);
            ASSERT_LT(pl.region, static_cast<int>(prob->placements.size()));
            ++pHits[pl.region];
            const PlacementRegion &r = prob->placements[pl.region];
            ASSERT_TRUE(pl.x >= r.xMin && pl.x <= r.xMax && pl.y >= r.yMin && pl.y <= r.yMax &&
                        pl.theta >= r.thetaMin && pl.theta <= r.thetaMax)
                << prob->name << " " << pl.x << " " << pl.y << " " << pl.theta;
            ASSERT_TRUE(ps.satisfiesBounds(p.s));
        }
        // classes/regions equally likely: each gets roughly its share (binomial, 1000 draws, very loose bounds)
        for (int h : gHits)
            EXPECT_GT(h, 1000 / static_cast<int>(gHits.size()) / 2) << prob->name;
        for (int h : pHits)
            EXPECT_GT(h, 1000 / static_cast<int>(pHits.size()) / 2) << prob->name;
    }
}

TEST(GraspPlacementSpaces, RoundTripIsExact)
{
    ompl::RNG rng;
    for (const auto &prob : allProblems())
    {
        GraspSpace gs(prob);
        PlacementSpace ps(prob);
        St g(gs), g2(gs), p(ps), p2(ps);
        for (int i = 0; i < 200; ++i)
        {
            const int cls = rng.uniformInt(0, static_cast<int>(prob->grasps.size()) - 1);
            const Grasp grasp = sampleGraspOfClass(prob->grasps[cls], cls, rng);
            gs.graspToState(grasp, g.s);
            const Grasp back = gs.stateToGrasp(g.s);
            ASSERT_EQ(back.graspClass, grasp.graspClass);
            ASSERT_EQ(back.params.size(), grasp.params.size());
            for (Eigen::Index k = 0; k < grasp.params.size(); ++k)
                ASSERT_EQ(back.params[k], grasp.params[k]);
            gs.graspToState(back, g2.s);
            ASSERT_TRUE(sameValues(gs, g.s, g2.s));

            const int reg = rng.uniformInt(0, static_cast<int>(prob->placements.size()) - 1);
            const Placement pl = samplePlacementOfRegion(prob->placements[reg], reg, rng);
            ps.placementToState(pl, p.s);
            const Placement pb = ps.stateToPlacement(p.s);
            ASSERT_EQ(pb.region, pl.region);
            ASSERT_EQ(pb.x, pl.x);
            ASSERT_EQ(pb.y, pl.y);
            ASSERT_EQ(pb.theta, pl.theta);
            ps.placementToState(pb, p2.s);
            ASSERT_TRUE(sameValues(ps, p.s, p2.s));
        }
        Grasp bad;
        bad.graspClass = static_cast<int>(prob->grasps.size());
        EXPECT_THROW(gs.graspToState(bad, g.s), Exception);
        bad.graspClass = 0;
        bad.params = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(prob->grasps[0].dimension()) + 1);
        EXPECT_THROW(gs.graspToState(bad, g.s), Exception);
        Placement badP;
        badP.region = -1;
        EXPECT_THROW(ps.placementToState(badP, p.s), Exception);
    }
}

TEST(GraspPlacementSpaces, ConstructionErrors)
{
    EXPECT_THROW(GraspSpace(nullptr), Exception);
    EXPECT_THROW(PlacementSpace(nullptr), Exception);
    auto empty = std::make_shared<ManipulationProblem>();
    EXPECT_THROW((GraspSpace(empty)), Exception);
    EXPECT_THROW((PlacementSpace(empty)), Exception);
    auto reversed = std::make_shared<ManipulationProblem>(*synthetic());
    reversed->placements[1].xMin = 3.0;  // > xMax
    EXPECT_THROW((PlacementSpace(reversed)), Exception);
}

TEST(GraspPlacementSpaces, DistanceIsAMetric)
{
    for (const auto &prob : allProblems())
    {
        GraspSpace gs(prob);
        PlacementSpace ps(prob);
        for (const IndexedIntervalSpace *sp :
             {static_cast<const IndexedIntervalSpace *>(&gs), static_cast<const IndexedIntervalSpace *>(&ps)})
        {
            auto sam = sp->allocDefaultStateSampler();
            St a(*sp), b(*sp), c(*sp);
            int sameClassTriples = 0;
            for (int i = 0; i < 300; ++i)
            {
                sam->sampleUniform(a.s);
                sam->sampleUniform(b.s);
                sam->sampleUniform(c.s);
                if (i % 2 == 0)  // half the triples forced into one class: perturb a within its class
                {
                    b->index = c->index = a->index;
                    sam->sampleUniformNear(b.s, a.s, 0.5);
                    sam->sampleUniformNear(c.s, a.s, 0.5);
                    ++sameClassTriples;
                }
                const double ab = sp->distance(a.s, b.s), ba = sp->distance(b.s, a.s);
                const double bc = sp->distance(b.s, c.s), ac = sp->distance(a.s, c.s);
                ASSERT_EQ(sp->distance(a.s, a.s), 0.0);
                ASSERT_EQ(ab, ba);
                ASSERT_GE(ab, 0.0);
                ASSERT_LE(ac, ab + bc + 1e-12);
                ASSERT_LE(ab, sp->getMaximumExtent() + 1e-12);
                if (a->index != b->index)
                    ASSERT_EQ(ab, sp->classDistance());
                else
                    ASSERT_LT(ab, sp->classDistance());
            }
            EXPECT_EQ(sameClassTriples, 150);
        }
    }

    // closed forms on pick_place: grasp class "along" (along in [-0.25, 0.25] m, yaw in [-0.5, 0.5] rad, no wrap)
    // and the table (theta interval [-3.14159265358979, 3.14159265358979] spans 2 pi, so theta wraps)
    auto prob = loaded("pick_place");
    GraspSpace gs(prob);
    PlacementSpace ps(prob);
    St g1(gs), g2(gs), p1(ps), p2(ps);
    gs.graspToState({0, Eigen::Vector2d(-0.2, 0.4)}, g1.s);
    gs.graspToState({0, Eigen::Vector2d(0.1, -0.4)}, g2.s);
    EXPECT_NEAR(gs.distance(g1.s, g2.s), std::hypot(0.3, 0.8), 1e-15);
    ps.placementToState({0, 0.1, 0.2, 3.1}, p1.s);
    ps.placementToState({0, 0.4, -0.2, -3.1}, p2.s);
    EXPECT_NEAR(ps.distance(p1.s, p2.s), std::sqrt(0.09 + 0.16 + std::pow(2 * kPi - 6.2, 2)), 1e-12);
    // synthetic shelf: theta in [0, 1] does not wrap
    PlacementSpace sps(synthetic());
    St s1(sps), s2(sps);
    sps.placementToState({1, 2.0, -0.2, 0.0}, s1.s);
    sps.placementToState({1, 2.0, -0.2, 1.0}, s2.s);
    EXPECT_NEAR(sps.distance(s1.s, s2.s), 1.0, 1e-15);
}

TEST(GraspPlacementSpaces, Interpolation)
{
    for (const auto &prob : allProblems())
    {
        GraspSpace gs(prob);
        PlacementSpace ps(prob);
        for (const IndexedIntervalSpace *sp :
             {static_cast<const IndexedIntervalSpace *>(&gs), static_cast<const IndexedIntervalSpace *>(&ps)})
        {
            auto sam = sp->allocDefaultStateSampler();
            St a(*sp), b(*sp), m(*sp);
            for (int i = 0; i < 200; ++i)
            {
                sam->sampleUniform(a.s);
                sam->sampleUniform(b.s);
                sp->interpolate(a.s, b.s, 0.0, m.s);
                ASSERT_TRUE(sameValues(*sp, a.s, m.s));
                sp->interpolate(a.s, b.s, 1.0, m.s);
                ASSERT_TRUE(sameValues(*sp, b.s, m.s));
                if (a->index != b->index)
                {
                    sp->interpolate(a.s, b.s, 0.49, m.s);
                    ASSERT_TRUE(sameValues(*sp, a.s, m.s));
                    sp->interpolate(a.s, b.s, 0.5, m.s);
                    ASSERT_TRUE(sameValues(*sp, b.s, m.s));
                }
                else
                {
                    for (double t : {0.25, 0.5, 0.8})
                    {
                        sp->interpolate(a.s, b.s, t, m.s);
                        ASSERT_TRUE(sp->satisfiesBounds(m.s));
                        const double d = sp->distance(a.s, b.s);
                        ASSERT_NEAR(sp->distance(a.s, m.s), t * d, 1e-9);
                        ASSERT_NEAR(sp->distance(m.s, b.s), (1 - t) * d, 1e-9);
                    }
                }
            }
        }
    }
    // closed forms: linear grasp midpoint, short-way theta across +-pi on the table
    auto prob = loaded("pick_place");
    GraspSpace gs(prob);
    PlacementSpace ps(prob);
    St g1(gs), g2(gs), gm(gs), p1(ps), p2(ps), pm(ps);
    gs.graspToState({0, Eigen::Vector2d(-0.2, 0.4)}, g1.s);
    gs.graspToState({0, Eigen::Vector2d(0.1, -0.4)}, g2.s);
    gs.interpolate(g1.s, g2.s, 0.5, gm.s);
    EXPECT_NEAR(gm->values[0], -0.05, 1e-15);
    EXPECT_NEAR(gm->values[1], 0.0, 1e-15);
    ps.placementToState({0, 0.0, 0.0, 3.0}, p1.s);
    ps.placementToState({0, 1.0, 0.0, -3.0}, p2.s);
    ps.interpolate(p1.s, p2.s, 0.25, pm.s);
    EXPECT_NEAR(pm->values[0], 0.25, 1e-15);
    EXPECT_NEAR(pm->values[2], 3.0 + 0.25 * (2 * kPi - 6.0), 1e-12);
    ps.interpolate(p1.s, p2.s, 0.75, pm.s);
    EXPECT_NEAR(pm->values[2], -3.0 - 0.25 * (2 * kPi - 6.0), 1e-12);
}

TEST(GraspPlacementSpaces, EnforceBoundsClampsIntoTheClassIntervals)
{
    auto prob = synthetic();
    GraspSpace gs(prob);
    PlacementSpace ps(prob);
    St g(gs), p(ps);
    // class a: t in [-0.1, 0.2], r in [-0.5, 0.5] (no wrap); padding entry must be zeroed
    g->index = 0;
    g->values[0] = 1.0, g->values[1] = -2.0, g->values[2] = 7.0;
    EXPECT_FALSE(gs.satisfiesBounds(g.s));
    gs.enforceBounds(g.s);
    EXPECT_EQ(g->values[0], 0.2);
    EXPECT_EQ(g->values[1], -0.5);
    EXPECT_EQ(g->values[2], 0.0);
    EXPECT_TRUE(gs.satisfiesBounds(g.s));
    // class b: r spans [-pi, pi] and wraps: 4 rad -> 4 - 2 pi; point interval u = 0.3
    g->index = 1;
    g->values[0] = -0.01, g->values[1] = 4.0, g->values[2] = 0.31;
    gs.enforceBounds(g.s);
    EXPECT_EQ(g->values[0], 0.0);
    EXPECT_NEAR(g->values[1], 4.0 - 2 * kPi, 1e-12);
    EXPECT_EQ(g->values[2], 0.3);
    // a state already inside is left untouched
    g->values[0] = 0.02, g->values[1] = -3.0, g->values[2] = 0.3;
    St copy(gs);
    gs.copyState(copy.s, g.s);
    gs.enforceBounds(g.s);
    EXPECT_TRUE(sameValues(gs, g.s, copy.s));
    // bad class index is clamped; an out-of-range index never satisfies bounds
    g->index = 9;
    EXPECT_FALSE(gs.satisfiesBounds(g.s));
    gs.enforceBounds(g.s);
    EXPECT_EQ(g->index, 2);
    EXPECT_EQ(g->values[0], 0.0);
    EXPECT_TRUE(gs.satisfiesBounds(g.s));
    // NaN never satisfies bounds
    g->index = 0;
    g->values[0] = std::nan("");
    EXPECT_FALSE(gs.satisfiesBounds(g.s));

    // shelf: theta in [0, 1] does not wrap, it is clamped
    ps.placementToState({1, 3.0, 0.0, -0.5}, p.s);
    ps.enforceBounds(p.s);
    EXPECT_EQ(p->values[0], 2.5);
    EXPECT_EQ(p->values[1], -0.1);
    EXPECT_EQ(p->values[2], 0.0);
    // table: theta wraps
    ps.placementToState({0, -2.0, 0.25, -4.0}, p.s);
    ps.enforceBounds(p.s);
    EXPECT_EQ(p->values[0], -1.0);
    EXPECT_EQ(p->values[1], 0.25);
    EXPECT_NEAR(p->values[2], 2 * kPi - 4.0, 1e-12);
}

TEST(GraspPlacementSpaces, OmplSanityChecks)
{
    for (const std::string name : {"pick_place", "regrasp"})
    {
        auto prob = loaded(name);
        auto gs = std::make_shared<GraspSpace>(prob);
        auto ps = std::make_shared<PlacementSpace>(prob);
        gs->setup();
        ps->setup();
        EXPECT_NO_THROW(gs->sanityChecks()) << name;
        EXPECT_NO_THROW(ps->sanityChecks()) << name;
    }
    // The synthetic problem has a 0-dimensional grasp class "point" and a point interval (u = 0.3): two samples
    // of class "point" are the same state at distance 0; OMPL only requires a positive distance between states
    // that equalStates() calls different, so no flag needs to be skipped: the default (all) checks run.
    auto prob = synthetic();
    auto gs = std::make_shared<GraspSpace>(prob);
    auto ps = std::make_shared<PlacementSpace>(prob);
    gs->setup();
    ps->setup();
    EXPECT_NO_THROW(gs->sanityChecks());
    EXPECT_NO_THROW(ps->sanityChecks());
}

TEST(GraspPlacementSpaces, SamplerMatchesManipulationContext)
{
    auto prob = loaded("pick_place");
    auto ctx = std::make_shared<ManipulationContext>(prob);
    for (const auto &p : {prob, synthetic()})
    {
        GraspSpace gs(p);
        PlacementSpace ps(p);
        auto gsam = std::dynamic_pointer_cast<IndexedIntervalSampler>(gs.allocDefaultStateSampler());
        auto psam = std::dynamic_pointer_cast<IndexedIntervalSampler>(ps.allocDefaultStateSampler());
        ASSERT_TRUE(gsam && psam);
        gsam->rng().setLocalSeed(42);
        psam->rng().setLocalSeed(43);
        ompl::RNG rg(42), rp(43);
        St g(gs), pl(ps);
        for (int i = 0; i < 100; ++i)
        {
            gsam->sampleUniform(g.s);
            psam->sampleUniform(pl.s);
            // the same draws as ManipulationContext::sampleGrasp(rng) / samplePlacement(rng)
            const int cls = rg.uniformInt(0, static_cast<int>(p->grasps.size()) - 1);
            const Grasp eg = sampleGraspOfClass(p->grasps[cls], cls, rg);
            const int reg = rp.uniformInt(0, static_cast<int>(p->placements.size()) - 1);
            const Placement ep = samplePlacementOfRegion(p->placements[reg], reg, rp);
            const Grasp sg = gs.stateToGrasp(g.s);
            ASSERT_EQ(sg.graspClass, eg.graspClass);
            ASSERT_TRUE(sg.params == eg.params);
            const Placement sp = ps.stateToPlacement(pl.s);
            ASSERT_EQ(sp.region, ep.region);
            ASSERT_EQ(sp.x, ep.x);
            ASSERT_EQ(sp.y, ep.y);
            ASSERT_EQ(sp.theta, ep.theta);
        }
    }
    // and ManipulationContext itself (pick_place) draws the same sequence
    GraspSpace gs(prob);
    PlacementSpace ps(prob);
    auto gsam = std::dynamic_pointer_cast<IndexedIntervalSampler>(gs.allocDefaultStateSampler());
    auto psam = std::dynamic_pointer_cast<IndexedIntervalSampler>(ps.allocDefaultStateSampler());
    gsam->rng().setLocalSeed(7);
    psam->rng().setLocalSeed(8);
    ompl::RNG rg(7), rp(8);
    St g(gs), pl(ps);
    for (int i = 0; i < 100; ++i)
    {
        gsam->sampleUniform(g.s);
        psam->sampleUniform(pl.s);
        const Grasp eg = ctx->sampleGrasp(rg);
        const Placement ep = ctx->samplePlacement(rp);
        const Grasp sg = gs.stateToGrasp(g.s);
        ASSERT_EQ(sg.graspClass, eg.graspClass);
        ASSERT_TRUE(sg.params == eg.params);
        const Placement sp = ps.stateToPlacement(pl.s);
        ASSERT_EQ(sp.region, ep.region);
        ASSERT_EQ(sp.x, ep.x);
        ASSERT_EQ(sp.y, ep.y);
        ASSERT_EQ(sp.theta, ep.theta);
    }
    // independent re-check: the context's draws equal the pre-refactoring rule written out by hand
    ompl::RNG rc(9), rh(9);
    for (int i = 0; i < 100; ++i)
    {
        const Grasp cg = ctx->sampleGrasp(rc);
        const Placement cp = ctx->samplePlacement(rc);
        const int cls = rh.uniformInt(0, static_cast<int>(prob->grasps.size()) - 1);
        ASSERT_EQ(cg.graspClass, cls);
        for (std::size_t d = 0; d < prob->grasps[cls].dimension(); ++d)
        {
            const GraspParameter &gp = prob->grasps[cls].params[d];
            ASSERT_EQ(cg.params[d], gp.lower < gp.upper ? rh.uniformReal(gp.lower, gp.upper) : gp.lower);
        }
        const int reg = rh.uniformInt(0, static_cast<int>(prob->placements.size()) - 1);
        const PlacementRegion &r = prob->placements[reg];
        ASSERT_EQ(cp.region, reg);
        ASSERT_EQ(cp.x, r.xMin < r.xMax ? rh.uniformReal(r.xMin, r.xMax) : r.xMin);
        ASSERT_EQ(cp.y, r.yMin < r.yMax ? rh.uniformReal(r.yMin, r.yMax) : r.yMin);
        ASSERT_EQ(cp.theta, r.thetaMin < r.thetaMax ? rh.uniformReal(r.thetaMin, r.thetaMax) : r.thetaMin);
    }
}
