// SPDX-License-Identifier: GPL-3.0-or-later
// Min/max decimation against a brute-force reference: the same extremes at every zoom.
#include "dextra/recording/decimation.h"

#include <QRandomGenerator>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace dextra;

namespace {

/// Every sample against every bucket's [t0, t1): the definition, with no search and no index.
std::vector<MinMaxBucket> bruteForce(const std::vector<double> &t, const std::vector<double> &v,
                                     const std::vector<MinMaxBucket> &spans)
{
    std::vector<MinMaxBucket> out = spans;
    for (MinMaxBucket &b : out) {
        b.count = 0;
        b.lost = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (t[i] < b.t0 || t[i] >= b.t1)
                continue;
            if (!std::isfinite(v[i])) {
                ++b.lost;
                continue;
            }
            if (b.count == 0 || v[i] < b.min) {
                b.min = v[i];
                b.tMin = t[i];
            }
            if (b.count == 0 || v[i] > b.max) {
                b.max = v[i];
                b.tMax = t[i];
            }
            ++b.count;
        }
    }
    return out;
}

void expectSameBuckets(const std::vector<MinMaxBucket> &got, const std::vector<MinMaxBucket> &want, int trial)
{
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t b = 0; b < got.size(); ++b) {
        const MinMaxBucket &g = got[b], &w = want[b];
        ASSERT_EQ(g.count, w.count) << "trial " << trial << " bucket " << b;
        ASSERT_EQ(g.lost, w.lost) << "trial " << trial << " bucket " << b;
        if (w.count == 0)
            continue;
        EXPECT_EQ(g.min, w.min) << "trial " << trial << " bucket " << b;
        EXPECT_EQ(g.max, w.max) << "trial " << trial << " bucket " << b;
        EXPECT_EQ(g.tMin, w.tMin) << "trial " << trial << " bucket " << b;
        EXPECT_EQ(g.tMax, w.tMax) << "trial " << trial << " bucket " << b;
    }
}

} // namespace

TEST(Decimation, MatchesBruteForceAtEveryZoomWithGapsAndSpikes)
{
    QRandomGenerator rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t n = 1 + rng.bounded(3000u);
        std::vector<double> t(n), v(n);
        double now = rng.generateDouble();
        for (std::size_t i = 0; i < n; ++i) {
            now += 0.0005 + 0.002 * rng.generateDouble();
            t[i] = now;
            v[i] = rng.bounded(50) == 0 ? std::numeric_limits<double>::quiet_NaN()       // lost
                   : rng.bounded(200) == 0 ? 1e4 * (rng.generateDouble() - 0.5)          // spike
                                           : std::sin(now * 20) + 0.01 * rng.generateDouble();
        }
        const double from = t.front() + (t.back() - t.front()) * rng.generateDouble() * 0.5 - 0.01;
        const double to = from + (t.back() - from) * (0.1 + rng.generateDouble());
        const int buckets = 1 + int(rng.bounded(1500u));
        const std::vector<MinMaxBucket> got = decimateMinMax(t, v, from, to, buckets);
        ASSERT_EQ(got.size(), std::size_t(buckets));
        EXPECT_EQ(got.front().t0, from);
        EXPECT_EQ(got.back().t1, to);
        expectSameBuckets(got, bruteForce(t, v, got), trial);
    }
}

TEST(Decimation, BlockSummariesGiveTheBruteForceBucketsWithTiesGapsAndPartialBlocks)
{
    // Few distinct values, so that equal extremes in one bucket are common and the earliest
    // must be the one reported; whole blocks of NaN; lengths that leave a partial last block.
    QRandomGenerator rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        // Two are long enough for whole blocks of the coarsest level.
        const std::size_t coarsest = MinMaxBlocks::rowsPerBlock(MinMaxBlocks::kLevels - 1);
        const bool huge = trial % 150 == 0;
        const std::size_t n = huge ? 2 * coarsest + rng.bounded(100000u) : 1 + rng.bounded(20000u);
        std::vector<double> t(n), v(n);
        double now = 0;
        for (std::size_t i = 0; i < n; ++i) {
            now += 0.0005 + 0.001 * rng.generateDouble();
            t[i] = now;
            v[i] = double(rng.bounded(7)) - 3;
        }
        for (int gap = 0; gap < 5; ++gap) {
            const std::size_t at = rng.bounded(quint32(n)), len = rng.bounded(huge ? 10000u : 300u);
            for (std::size_t i = at; i < std::min(n, at + len); ++i)
                v[i] = std::numeric_limits<double>::quiet_NaN();
        }
        const MinMaxBlocks blocks = summariseMinMax(v);
        ASSERT_EQ(blocks.rows, n);
        for (int level = 0; level < MinMaxBlocks::kLevels; ++level)
            ASSERT_EQ(blocks.levels[level].size(), n / MinMaxBlocks::rowsPerBlock(level));
        const bool whole = rng.bounded(3) == 0;
        const double from = whole ? t.front() : t.front() + (t.back() - t.front()) * rng.generateDouble() * 0.5 - 0.01;
        const double to = whole ? std::nextafter(t.back(), HUGE_VAL) : from + (t.back() - from) * (0.1 + rng.generateDouble());
        const int buckets = 1 + int(rng.bounded(huge ? 20u : whole ? 50u : 2000u)); // few: many blocks each
        const std::vector<MinMaxBucket> got = decimateMinMax(t, v, from, to, buckets, &blocks);
        ASSERT_EQ(got.size(), std::size_t(buckets));
        expectSameBuckets(got, bruteForce(t, v, got), trial);
        // And the same as the scan without summaries, field by field.
        expectSameBuckets(got, decimateMinMax(t, v, from, to, buckets), trial);
    }
}

TEST(Decimation, BlockSummariesOfAnotherLengthAreIgnored)
{
    std::vector<double> t(1000), v(1000, 0.0);
    for (std::size_t i = 0; i < t.size(); ++i)
        t[i] = double(i);
    const MinMaxBlocks stale = summariseMinMax(v); // summarised before a spike was written
    v[500] = 9;
    v.push_back(0);
    t.push_back(1000);
    const auto b = decimateMinMax(t, v, 0, 1001, 1, &stale);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0].max, 9);
    EXPECT_EQ(b[0].count, 1001u);
}

TEST(Decimation, ASingleSpikeSurvivesTheWidestView)
{
    std::vector<double> t(1'000'000), v(1'000'000, 0.0);
    for (std::size_t i = 0; i < t.size(); ++i)
        t[i] = double(i) * 1e-3;
    v[654'321] = 42;
    const std::vector<MinMaxBucket> b = decimateMinMax(t, v, 0, 1000, 800);
    double highest = 0;
    for (const MinMaxBucket &k : b)
        highest = std::max(highest, k.max);
    EXPECT_EQ(highest, 42);
}

TEST(Decimation, EmptyOrInvalidRangesGiveNothing)
{
    const std::vector<double> t{0, 1, 2}, v{1, 2, 3};
    EXPECT_TRUE(decimateMinMax(t, v, 1, 1, 10).empty());
    EXPECT_TRUE(decimateMinMax(t, v, 2, 1, 10).empty());
    EXPECT_TRUE(decimateMinMax(t, v, 0, 2, 0).empty());
    const std::vector<double> shorter{1, 2};
    EXPECT_TRUE(decimateMinMax(t, shorter, 0, 2, 4).empty());
    // Outside the data: buckets, all gaps.
    const auto gaps = decimateMinMax(t, v, 10, 20, 4);
    ASSERT_EQ(gaps.size(), 4u);
    for (const MinMaxBucket &g : gaps)
        EXPECT_EQ(g.count, 0u);
}
