// SPDX-License-Identifier: GPL-3.0-or-later
// The Monte-Carlo tolerance band: seeded, independent of the thread count, each
// sample the exact stroke of its own printed design, the statistics those of the samples.
#include "dextra/design/tolerance.h"

#include "dextra/design/loadprediction.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

ToleranceSpec smallSpec(int samples = 2000)
{
    ToleranceSpec spec;
    spec.samples = samples;
    return spec;
}

void expectSameSamples(const ToleranceBand &a, const ToleranceBand &b)
{
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (size_t i = 0; i < a.samples.size(); ++i) {
        const ToleranceSample &x = a.samples[i], &y = b.samples[i];
        ASSERT_EQ(x.dRA, y.dRA) << i;
        ASSERT_EQ(x.dTip, y.dTip) << i;
        ASSERT_EQ(x.deltaThetaA, y.deltaThetaA) << i;
        ASSERT_EQ(x.strokeTime, y.strokeTime) << i;
        ASSERT_EQ(x.feasible, y.feasible) << i;
    }
}

} // namespace

TEST(ToleranceBand, SameSeedSameBandWhateverTheThreadCount)
{
    const Design d;
    ToleranceSpec spec = smallSpec();
    spec.seed = 42;
    spec.threads = 1;
    auto one = computeToleranceBand(d, spec);
    spec.threads = 2;
    auto two = computeToleranceBand(d, spec);
    spec.threads = 5;
    auto five = computeToleranceBand(d, spec);
    ASSERT_TRUE(one.ok() && two.ok() && five.ok()) << one.errorString().toStdString();
    expectSameSamples(*one, *two);
    expectSameSamples(*one, *five);
    EXPECT_EQ(one->deltaThetaA.q95, five->deltaThetaA.q95);
    EXPECT_EQ(one->band.q05, five->band.q05);

    spec.seed = 43;
    auto other = computeToleranceBand(d, spec);
    ASSERT_TRUE(other.ok());
    EXPECT_NE(other->samples[0].dRA, one->samples[0].dRA);
    EXPECT_NE(other->deltaThetaA.mean, one->deltaThetaA.mean);
}

TEST(ToleranceBand, EachSampleIsTheExactStrokeOfItsPrintedDesign)
{
    const Design d;
    auto band = computeToleranceBand(d, smallSpec(300));
    ASSERT_TRUE(band.ok()) << band.errorString().toStdString();
    const Stroke nominal = sweep(d)->best;
    EXPECT_DOUBLE_EQ(band->nominal.thetaA0, nominal.thetaA0); // the commanded angle: the optimum
    for (size_t i = 0; i < band->samples.size(); i += 37) {
        const ToleranceSample &s = band->samples[i];
        for (double offset : {s.dRA, s.dRB, s.dH, s.dL, s.dTip})
            EXPECT_LE(std::abs(offset), 0.0002);
        Design printed = d;
        printed.geometry.rA += s.dRA;
        printed.geometry.rB += s.dRB;
        printed.geometry.h += s.dH;
        printed.geometry.l += s.dL;
        // The anchor hole's offset along the arc turns the lever by δ/R_A at the same command.
        const Stroke expected = evaluateStroke(printed, nominal.thetaA0 + s.dTip / printed.geometry.rA);
        ASSERT_EQ(s.feasible, expected.feasible) << i;
        EXPECT_EQ(s.deltaThetaA, expected.deltaThetaA) << i;
        EXPECT_EQ(s.cosPhi0, expected.cosPhi0) << i;
        const LoadPrediction load = predictLoad(printed, expected);
        EXPECT_EQ(s.strokeTime, load.strokeTime) << i;
        EXPECT_EQ(s.forceMargin, load.forceMarginMin) << i;
        EXPECT_EQ(s.closes, load.closes) << i;
    }
}

TEST(ToleranceBand, StatisticsAreThoseOfTheFeasibleSamples)
{
    const Design d;
    auto band = computeToleranceBand(d, smallSpec(1001));
    ASSERT_TRUE(band.ok());
    std::vector<double> deltas;
    double sum = 0;
    for (const ToleranceSample &s : band->samples)
        if (s.feasible) {
            deltas.push_back(s.deltaThetaA);
            sum += s.deltaThetaA;
        }
    ASSERT_EQ(band->deltaThetaA.count, int(deltas.size()));
    EXPECT_NEAR(band->deltaThetaA.mean, sum / double(deltas.size()), 1e-15);
    std::sort(deltas.begin(), deltas.end());
    EXPECT_EQ(band->deltaThetaA.min, deltas.front());
    EXPECT_EQ(band->deltaThetaA.max, deltas.back());
    // Type-7 quantile: position q·(n − 1) between order statistics.
    const double pos = 0.95 * double(deltas.size() - 1);
    const size_t k = size_t(pos);
    EXPECT_NEAR(band->deltaThetaA.q95, deltas[k] + (pos - double(k)) * (deltas[k + 1] - deltas[k]), 1e-15);
    EXPECT_LE(band->deltaThetaA.q05, band->deltaThetaA.q95);
    EXPECT_GT(band->deltaThetaA.std, 0);
    EXPECT_DOUBLE_EQ(band->feasibleProbability, double(deltas.size()) / 1001.0);
}

TEST(ToleranceBand, SpreadGrowsWithTheTolerance)
{
    // Δθ_A ≈ ΔL/R_A near the optimum: its spread comes from δR_A (and the angle offset),
    // linear in the tolerance for tolerances this small.
    const Design d;
    ToleranceSpec spec = smallSpec(4000);
    spec.load = false;
    spec.tolerance = 0.0001;
    auto narrow = computeToleranceBand(d, spec);
    spec.tolerance = 0.0004;
    auto wide = computeToleranceBand(d, spec);
    ASSERT_TRUE(narrow.ok() && wide.ok());
    EXPECT_NEAR(wide->deltaThetaA.std / narrow->deltaThetaA.std, 4.0, 0.4);
    // Uniform within ±t: σ = t/√3 for each drawn offset.
    double squares = 0;
    for (const ToleranceSample &s : wide->samples)
        squares += s.dRA * s.dRA;
    EXPECT_NEAR(std::sqrt(squares / double(wide->samples.size())), 0.0004 / std::sqrt(3.0), 0.0004 * 0.03);
}

TEST(ToleranceBand, NormalDrawsStayWithinTheToleranceWithSigmaAThird)
{
    const Design d;
    ToleranceSpec spec = smallSpec(4000);
    spec.distribution = ToleranceDistribution::Normal;
    spec.load = false;
    auto band = computeToleranceBand(d, spec);
    ASSERT_TRUE(band.ok());
    double squares = 0;
    for (const ToleranceSample &s : band->samples) {
        EXPECT_LE(std::abs(s.dH), spec.tolerance);
        squares += s.dH * s.dH;
    }
    // Truncation at 3σ lowers σ by about 1.5 %.
    EXPECT_NEAR(std::sqrt(squares / double(band->samples.size())), spec.tolerance / 3, spec.tolerance / 3 * 0.05);
}

TEST(ToleranceBand, FeasibilityProbabilityCountsPrintsThatLoseTheClearance)
{
    // Demand a clearance just below what the nominal stroke has: about half the prints lose it.
    Design d;
    const Stroke nominal = sweep(d)->best;
    d.minClearance = nominal.minClearance - 0.00002;
    ToleranceSpec spec = smallSpec(2000);
    spec.thetaA0 = nominal.thetaA0;
    spec.load = false;
    auto band = computeToleranceBand(d, spec);
    ASSERT_TRUE(band.ok()) << band.errorString().toStdString();
    EXPECT_GT(band->feasibleProbability, 0.1);
    EXPECT_LT(band->feasibleProbability, 0.9);
    int feasible = 0;
    for (const ToleranceSample &s : band->samples)
        feasible += s.feasible;
    EXPECT_EQ(band->deltaThetaA.count, feasible);

    // With the default requirement (none) every print of the built hand still works.
    d.minClearance = 0;
    band = computeToleranceBand(d, spec);
    ASSERT_TRUE(band.ok());
    EXPECT_DOUBLE_EQ(band->feasibleProbability, 1.0);
}

TEST(ToleranceBand, CosPhiBandHoldsTheNominalCurveBetweenItsExtremes)
{
    const Design d;
    auto band = computeToleranceBand(d, smallSpec(2000));
    ASSERT_TRUE(band.ok());
    const CosPhiBand &b = band->band;
    ASSERT_EQ(b.deltaThetaA.size(), size_t(16));
    EXPECT_DOUBLE_EQ(b.deltaThetaA.back(), band->nominal.deltaThetaA);
    EXPECT_NEAR(b.nominal.front(), band->nominal.cosPhi0, 1e-12);
    for (size_t j = 0; j < b.deltaThetaA.size(); ++j) {
        EXPECT_LE(b.min[j], b.q05[j]);
        EXPECT_LE(b.q05[j], b.median[j]);
        EXPECT_LE(b.median[j], b.q95[j]);
        EXPECT_LE(b.q95[j], b.max[j]);
        EXPECT_LE(b.min[j], b.nominal[j]);
        EXPECT_GE(b.max[j], b.nominal[j]);
        EXPECT_GT(b.q95[j] - b.q05[j], 0); // the prints differ
    }
}

TEST(ToleranceBand, LoadNumbersSpreadAroundTheNominalPrediction)
{
    const Design d;
    auto band = computeToleranceBand(d, smallSpec(1000));
    ASSERT_TRUE(band.ok());
    const LoadPrediction nominal = predictLoad(d, band->nominal);
    EXPECT_DOUBLE_EQ(band->nominalStrokeTime, nominal.strokeTime);
    EXPECT_GT(band->strokeTime.count, 0);
    EXPECT_LE(band->strokeTime.min, nominal.strokeTime);
    EXPECT_GE(band->strokeTime.max, nominal.strokeTime);
    EXPECT_LE(band->forceMargin.min, nominal.forceMarginMin);
    EXPECT_GE(band->forceMargin.max, nominal.forceMarginMin);
    EXPECT_TRUE(std::isfinite(band->strokeTime.std) && std::isfinite(band->forceMargin.std));
    EXPECT_LE(band->closesProbability, band->feasibleProbability);
}

TEST(ToleranceBand, BadInputNamesFieldValueAndLimit)
{
    const Design d;
    const auto errorOf = [&](ToleranceSpec spec) {
        auto r = computeToleranceBand(d, spec);
        return r.ok() ? std::string() : r.errorString().toStdString();
    };
    ToleranceSpec spec;
    spec.tolerance = 0;
    EXPECT_NE(errorOf(spec).find("tolerance: must be in (0, 5] mm, got 0 mm"), std::string::npos) << errorOf(spec);
    spec.tolerance = -0.0001;
    EXPECT_NE(errorOf(spec).find("tolerance"), std::string::npos);
    spec.tolerance = std::nan("");
    EXPECT_NE(errorOf(spec).find("tolerance"), std::string::npos);
    spec.tolerance = 0.01;
    EXPECT_NE(errorOf(spec).find("got 10 mm"), std::string::npos);
    spec = {};
    spec.samples = 0;
    EXPECT_NE(errorOf(spec).find("samples: must be in [1, 10000000], got 0"), std::string::npos) << errorOf(spec);
    spec.samples = ToleranceLimits::maxSamples + 1;
    EXPECT_NE(errorOf(spec).find("samples"), std::string::npos);
    spec = {};
    spec.bandPoints = 1;
    EXPECT_NE(errorOf(spec).find("band_points"), std::string::npos);
    spec = {};
    spec.threads = -1;
    EXPECT_NE(errorOf(spec).find("threads"), std::string::npos);
    spec = {};
    spec.thetaA0 = 0.0; // the lever points away: no stroke from there
    EXPECT_NE(errorOf(spec).find("theta_a0"), std::string::npos) << errorOf(spec);
    for (const std::string &e : {errorOf(spec)})
        EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(ToleranceBand, CancelKeepsAPrefixOfTheSeededSamples)
{
    const Design d;
    ToleranceSpec spec = smallSpec(5000);
    spec.threads = 2;
    int calls = 0;
    auto cancelled = computeToleranceBand(d, spec, nullptr, [&](int done, int total) {
        EXPECT_EQ(total, 5000);
        EXPECT_GT(done, 0);
        return ++calls < 3;
    });
    ASSERT_TRUE(cancelled.ok());
    EXPECT_TRUE(cancelled->cancelled);
    EXPECT_LT(cancelled->completed, 5000);
    EXPECT_EQ(int(cancelled->samples.size()), cancelled->completed);
    auto full = computeToleranceBand(d, spec);
    ASSERT_TRUE(full.ok());
    EXPECT_FALSE(full->cancelled);
    EXPECT_EQ(full->completed, 5000);
    for (int i = 0; i < cancelled->completed; ++i)
        ASSERT_EQ(cancelled->samples[size_t(i)].deltaThetaA, full->samples[size_t(i)].deltaThetaA) << i;

    std::atomic_bool stop{true};
    auto none = computeToleranceBand(d, spec, &stop);
    ASSERT_TRUE(none.ok());
    EXPECT_TRUE(none->cancelled);
    EXPECT_EQ(none->completed, 0);
}

TEST(RobustObjective, QuantilesOfTheBandOrderedAndFinite)
{
    const Design d;
    RobustSpec spec;
    spec.tolerance.samples = 400;
    spec.tolerance.threads = 2;
    auto band = computeToleranceBand(d, spec.tolerance);
    ASSERT_TRUE(band.ok());
    spec.quantile = 1.0;
    const double worst = robustObjective(d, spec);
    EXPECT_DOUBLE_EQ(worst, robustValue(*band, spec));
    EXPECT_DOUBLE_EQ(worst, band->costJ.max);
    spec.quantile = 0.5;
    const double median = robustObjective(d, spec);
    EXPECT_LT(median, worst);
    EXPECT_NEAR(median, band->nominal.costJ, 5 * band->costJ.std);

    spec.metric = RobustMetric::StrokeTime;
    spec.quantile = 0.95;
    const double time95 = robustObjective(d, spec);
    EXPECT_GT(time95, 0);
    EXPECT_LT(time95, spec.infeasiblePenalty);

    Design broken = d;
    broken.targetPull = -1;
    EXPECT_EQ(robustObjective(broken, spec), spec.infeasiblePenalty);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics)
{
    std::vector<double> v{5, 1, 4, 2, 3};
    EXPECT_DOUBLE_EQ(quantile(v, 0), 1);
    EXPECT_DOUBLE_EQ(quantile(v, 1), 5);
    EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3);
    EXPECT_DOUBLE_EQ(quantile(v, 0.125), 1.5);
    std::vector<double> empty;
    EXPECT_EQ(quantile(empty, 0.5), 0);
}
