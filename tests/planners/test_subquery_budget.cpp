// SPDX-License-Identifier: BSD-3-Clause
// SubQueryBudget: the adaptive sub-query work budget (closed-form values, the full-budget draws, pooling, the bounded
// window of successes, errors). Work is in collision checks; the values below are plain numbers of checks.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <limits>
#include <memory>
#include <string>

#include "ompl_manip/planners/SubQuerySolver.h"
#include "ompl_manip/util/Exception.h"

using ompl_manip::SubQueryBudget;

namespace
{
    /** Records 0.001, 0.002, ..., n * 0.001 (shuffled order does not matter: inserted descending). */
    void recordRamp(SubQueryBudget &b, int n)
    {
        for (int i = n; i >= 1; --i)
            b.record(0.001 * i);
    }
}  // namespace

TEST(SubQueryBudget, FullLimitWithoutSuccessesThenLargestWorkUntilEnough)
{
    SubQueryBudget b;
    b.setFactor(4.0);
    b.setFullRatio(0.0);
    b.setMinWork(0.001);
    ompl::RNG rng(7);
    EXPECT_DOUBLE_EQ(b.budget(0.1, rng), 0.1);  // nothing recorded, no pool: the whole limit
    b.record(0.003);
    EXPECT_NEAR(b.budget(0.1, rng), 4.0 * 0.003, 1e-12);  // factor 4 x the only work
    b.clear();
    // fewer than minSamples(): factor x the largest work (a quantile of so few would be one of the smallest)
    recordRamp(b, static_cast<int>(b.minSamples()) - 1);  // 1..4 (x 0.001)
    EXPECT_NEAR(b.budget(1.0, rng), 4.0 * 0.004, 1e-12);
    b.record(0.001);  // 5 samples 1, 1, 2, 3, 4 (x 0.001): index floor(0.9 * 4) = 3 of the sorted values is 3
    EXPECT_NEAR(b.budget(1.0, rng), 4.0 * 0.003, 1e-12);
}

TEST(SubQueryBudget, FactorTimesNinetyPercentQuantileClamped)
{
    SubQueryBudget b;
    b.setFullRatio(0.0);
    b.setFactor(2.0);
    b.setMinWork(0.001);
    ompl::RNG rng(7);
    recordRamp(b, 11);  // 1..11 (x 0.001): index floor(0.9 * 10) = 9 of the sorted values is 10
    EXPECT_NEAR(b.budget(1.0, rng), 2.0 * 0.010, 1e-12);
    EXPECT_DOUBLE_EQ(b.budget(0.015, rng), 0.015);  // never above the limit
    b.setMinWork(0.05);
    EXPECT_DOUBLE_EQ(b.budget(1.0, rng), 0.05);  // never below the minimum
    b.setFactor(0.0);                            // disabled
    EXPECT_DOUBLE_EQ(b.budget(1.0, rng), 1.0);
    b.clear();
    b.setFactor(2.0);
    EXPECT_DOUBLE_EQ(b.budget(1.0, rng), 1.0);  // forgotten
}

TEST(SubQueryBudget, FullRatioDrawsTheWholeLimit)
{
    SubQueryBudget b;
    b.setFactor(1.0);
    b.setMinWork(0.001);
    recordRamp(b, 20);
    ompl::RNG rng(3);
    b.setFullRatio(1.0);
    for (int i = 0; i < 20; ++i)
        EXPECT_DOUBLE_EQ(b.budget(0.1, rng), 0.1);
    b.setFullRatio(0.25);
    int full = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i)
        full += b.budget(0.1, rng) == 0.1 ? 1 : 0;
    // binomial(4000, 0.25): mean 1000, standard deviation 27; 6 sigma
    EXPECT_NEAR(full, 1000, 165);
    // the same seed draws the same budgets
    ompl::RNG r1(11), r2(11);
    for (int i = 0; i < 50; ++i)
        EXPECT_EQ(b.budget(0.1, r1), b.budget(0.1, r2));
}

TEST(SubQueryBudget, PooledWorkUntilOwnExists)
{
    auto pooled = std::make_shared<SubQueryBudget>();
    SubQueryBudget transit, transfer;
    for (SubQueryBudget *b : {pooled.get(), &transit, &transfer})
    {
        b->setFullRatio(0.0);
        b->setFactor(1.0);
        b->setMinWork(0.001);
    }
    transit.setPooled(pooled);
    transfer.setPooled(pooled);
    ompl::RNG rng(5);
    for (int i = 0; i < 10; ++i)
        transit.record(0.02);  // also recorded in the pool
    EXPECT_NEAR(transit.budget(1.0, rng), 0.02, 1e-12);
    EXPECT_NEAR(transfer.budget(1.0, rng), 0.02, 1e-12);  // no transfer success yet: the pool's work
    transfer.record(0.004);
    EXPECT_NEAR(transfer.budget(1.0, rng), 0.004, 1e-12);  // one of its own: no longer the pool's
    for (int i = 0; i < 9; ++i)
        transfer.record(0.004);
    EXPECT_NEAR(transfer.budget(1.0, rng), 0.004, 1e-12);  // its own
    EXPECT_NEAR(transit.budget(1.0, rng), 0.02, 1e-12);
}

TEST(SubQueryBudget, FullDrawsThinOutWhileTheyLoseAndRecoverWhenTheyWin)
{
    SubQueryBudget b;
    b.setFactor(4.0);
    b.setFullRatio(0.2);
    EXPECT_DOUBLE_EQ(b.fullDrawProbability(), 0.2);
    for (int i = 0; i < 40; ++i)
        b.recordFullDraw(false, 0.0);
    // 0.2 * min(1, 10 * (0 + 1) / (40 + 10))
    EXPECT_NEAR(b.fullDrawProbability(), 0.2 * 10.0 / 50.0, 1e-12);
    b.recordFullDraw(true, 0.0);
    EXPECT_NEAR(b.fullDrawProbability(), 0.2 * 20.0 / 51.0, 1e-12);
    for (int i = 0; i < 10; ++i)
        b.recordFullDraw(true, 0.0);
    EXPECT_DOUBLE_EQ(b.fullDrawProbability(), 0.2);  // capped at the ratio
    b.clear();
    EXPECT_DOUBLE_EQ(b.fullDrawProbability(), 0.2);

    // the draws follow the probability: 4000 budgets after 40 lost draws, p = 0.04 (sd 12.4; 6 sigma)
    b.setMinWork(0.001);
    recordRamp(b, 20);
    for (int i = 0; i < 40; ++i)
        b.recordFullDraw(false, 0.0);
    ompl::RNG rng(9);
    int full = 0;
    for (int i = 0; i < 4000; ++i)
    {
        double adaptive = 0.0;
        const double got = b.budget(1.0, rng, &adaptive);
        EXPECT_NEAR(adaptive, 4.0 * 0.018, 1e-12);  // 20 samples 1..20 (x 0.001): index floor(0.9 * 19) = 17 -> 18
        full += got == 1.0 ? 1 : 0;
    }
    EXPECT_NEAR(full, 160, 75);
}

TEST(SubQueryBudget, LostFullDrawsTakeAtMostTheirShareOfThePlanningWork)
{
    SubQueryBudget b;
    b.setFactor(4.0);
    b.setFullRatio(1.0);   // every query would be a full draw
    b.setFullShare(0.25);  // (binary fractions: the comparisons below are exact)
    b.setMinWork(0.001);
    b.record(0.002);  // adaptive budget 4 x 0.002
    ompl::RNG rng(3);
    double adaptive = 0.0;
    EXPECT_DOUBLE_EQ(b.budget(0.5, rng, &adaptive), 0.5);  // nothing lost yet
    EXPECT_DOUBLE_EQ(adaptive, 0.008);
    b.recordPlanningWork(0.25);
    b.recordFullDraw(false, 0.25);  // lost 0.25 of 0.25 planned: over the share
    EXPECT_FALSE(b.fullDrawAffordable());
    EXPECT_DOUBLE_EQ(b.budget(0.5, rng, &adaptive), 0.008);
    b.recordPlanningWork(0.5);  // 0.25 <= 0.25 x 0.75? no
    EXPECT_DOUBLE_EQ(b.budget(0.5, rng), 0.008);
    b.recordPlanningWork(0.25);  // 0.25 <= 0.25 x 1: room for one more
    EXPECT_TRUE(b.fullDrawAffordable());
    EXPECT_DOUBLE_EQ(b.budget(0.5, rng), 0.5);
    b.recordFullDraw(true, 0.05);  // a win costs nothing against the share
    EXPECT_TRUE(b.fullDrawAffordable());
    b.clear();
    b.recordFullDraw(false, 1.0);
    b.setFullShare(1.0);
    EXPECT_FALSE(b.fullDrawAffordable());  // cleared: nothing planned, 1 lost
    b.recordPlanningWork(1.0);
    EXPECT_TRUE(b.fullDrawAffordable());
    b.setFullShare(0.0);  // no full draw after a lost one
    EXPECT_FALSE(b.fullDrawAffordable());
}

TEST(SubQueryBudget, FailuresWithoutASuccessHalveTheBudget)
{
    auto pooled = std::make_shared<SubQueryBudget>();
    SubQueryBudget transfer;
    for (SubQueryBudget *b : {pooled.get(), &transfer})
    {
        b->setFactor(4.0);
        b->setFullRatio(0.0);
        b->setMinWork(0.01);
    }
    transfer.setPooled(pooled);
    ompl::RNG rng(1);
    pooled->record(0.05);  // e.g. a transit: factor 4 x 0.05, capped at the limit 0.1
    EXPECT_DOUBLE_EQ(transfer.budget(0.1, rng), 0.1);
    transfer.recordFailure();
    EXPECT_DOUBLE_EQ(transfer.budget(0.1, rng), 0.05);
    transfer.recordFailure();
    EXPECT_DOUBLE_EQ(transfer.budget(0.1, rng), 0.025);
    for (int i = 0; i < 10; ++i)
        transfer.recordFailure();
    EXPECT_DOUBLE_EQ(transfer.budget(0.1, rng), 0.01);  // not below the minimum
    // a success: its own times from then on, failures no longer count
    transfer.record(0.004);
    transfer.recordFailure();
    EXPECT_NEAR(transfer.budget(0.1, rng), 4.0 * 0.004, 1e-12);
    // without a pool: the whole limit, halved likewise
    SubQueryBudget alone;
    alone.setFullRatio(0.0);
    alone.setMinWork(0.01);
    EXPECT_DOUBLE_EQ(alone.budget(0.1, rng), 0.1);
    alone.recordFailure();
    EXPECT_DOUBLE_EQ(alone.budget(0.1, rng), 0.05);
}

TEST(SubQueryBudget, BadValuesRejectedWithTheirName)
{
    SubQueryBudget b;
    try
    {
        b.setFactor(-1.0);
        FAIL() << "negative factor accepted";
    }
    catch (const ompl_manip::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("factor must be a finite number >= 0, got -1"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(b.setFactor(std::numeric_limits<double>::quiet_NaN()), ompl_manip::Exception);
    EXPECT_THROW(b.setMinWork(0.0), ompl_manip::Exception);
    EXPECT_THROW(b.setMinWork(-5.0), ompl_manip::Exception);
    EXPECT_THROW(b.setMinWork(std::numeric_limits<double>::infinity()), ompl_manip::Exception);
    EXPECT_THROW(b.setFullRatio(1.5), ompl_manip::Exception);
    EXPECT_THROW(b.setFullRatio(std::numeric_limits<double>::quiet_NaN()), ompl_manip::Exception);
    EXPECT_THROW(b.setFullShare(-0.1), ompl_manip::Exception);
    EXPECT_THROW(b.setFullShare(std::numeric_limits<double>::quiet_NaN()), ompl_manip::Exception);
    EXPECT_DOUBLE_EQ(b.factor(), 8.0);  // the default, unchanged by the rejected values
}

TEST(SubQueryBudget, QuantileOverTheLastWindowOfSuccesses)
{
    SubQueryBudget b;
    b.setFullRatio(0.0);
    b.setFactor(1.0);
    b.setMinWork(1.0);
    ompl::RNG rng(2);
    // a window of large successes, then as many small ones: the large ones leave the window one by one
    for (std::size_t i = 0; i < SubQueryBudget::kWindow; ++i)
        b.record(1000.0);
    EXPECT_DOUBLE_EQ(b.budget(1e9, rng), 1000.0);
    for (std::size_t i = 0; i < SubQueryBudget::kWindow / 2; ++i)
        b.record(10.0);
    EXPECT_DOUBLE_EQ(b.budget(1e9, rng), 1000.0);  // half the window still large: its 90 % quantile too
    for (std::size_t i = 0; i < SubQueryBudget::kWindow / 2; ++i)
        b.record(10.0);
    EXPECT_DOUBLE_EQ(b.budget(1e9, rng), 10.0);  // every large one has left
    // 90 % quantile of the window: 95 % small, 5 % large -> small
    for (std::size_t i = 0; i < SubQueryBudget::kWindow / 20; ++i)
        b.record(500.0);
    EXPECT_DOUBLE_EQ(b.budget(1e9, rng), 10.0);
    // 15 % large -> the quantile is large
    for (std::size_t i = 0; i < SubQueryBudget::kWindow / 10; ++i)
        b.record(500.0);
    EXPECT_DOUBLE_EQ(b.budget(1e9, rng), 500.0);
}
