// SPDX-License-Identifier: GPL-3.0-or-later
// The speed test's outlier rule: impossible trials are flagged with their reason, kept in the
// per-trial results and left out of the summary; ordinary scatter is never flagged.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/transport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

/// A plausible trial: the simulator's timings (dextra-cli speedtest --port sim) with a little
/// scatter (`k` picks the offset).
TrialTimings ordinaryTrial(int k)
{
    const double jitter = 0.0002 * ((k * 7) % 5 - 2); // −0.4 … +0.4 ms
    TrialTimings t;
    t.latency = 0.0179 + jitter;
    t.extensionLatency = 0.0181 - jitter;
    t.motorFlexion = 0.0714 + jitter;
    t.motorExtension = 0.0451 + jitter;
    t.hasFlex = true;
    t.flexion = 0.0542 - jitter;
    t.extension = 0.0977 + jitter;
    t.backlash = 0.0092 + jitter;
    return t;
}

std::vector<TrialTimings> ordinaryTrials(int n)
{
    std::vector<TrialTimings> trials;
    for (int k = 0; k < n; ++k)
        trials.push_back(ordinaryTrial(k));
    return trials;
}

constexpr double kPoll = 0.001; // the default 1 kHz poll

} // namespace

TEST(SpeedTestOutliers, ImpossibleTrialsAreFlaggedAndLeftOutOfTheSummary)
{
    // The two trials seen on a loaded machine: a 116 ms latency whose motor flexion was never
    // timed (0.000 ms), and a 168 ms motor flexion.
    SpeedTestResult r;
    r.trials = ordinaryTrials(20);
    r.trials[4].latency = 0.116;
    r.trials[4].motorFlexion = 0;
    r.trials[11].motorFlexion = 0.168;
    EXPECT_EQ(flagOutliers(r.trials, kPoll), 2);
    for (std::size_t i = 0; i < r.trials.size(); ++i)
        EXPECT_EQ(r.trials[i].excluded(), i == 4 || i == 11) << "trial " << i + 1 << ": "
                                                             << r.trials[i].excludedBecause.toStdString();
    EXPECT_TRUE(r.trials[4].excludedBecause.contains(QStringLiteral("motor flexion not timed")))
        << r.trials[4].excludedBecause.toStdString();
    const QString slow = r.trials[11].excludedBecause;
    EXPECT_TRUE(slow.contains(QStringLiteral("motor flexion 168.0 ms"))) << slow.toStdString();
    EXPECT_TRUE(slow.contains(QStringLiteral("median 71.4 ms"))) << slow.toStdString();
    // The flagged trials keep their values (the CSV shows them).
    EXPECT_DOUBLE_EQ(r.trials[4].latency, 0.116);
    EXPECT_DOUBLE_EQ(r.trials[11].motorFlexion, 0.168);

    summarise(r);
    EXPECT_EQ(r.excludedTrials, 2);
    EXPECT_TRUE(r.hasFlex);
    EXPECT_NEAR(r.latency.mean, 0.0179, 0.0002);
    EXPECT_LT(r.latency.std, 0.0005);
    EXPECT_NEAR(r.motorFlexion.mean, 0.0714, 0.0002);
    EXPECT_LT(r.motorFlexion.std, 0.0005);
}

TEST(SpeedTestOutliers, OrdinaryScatterIsKept)
{
    std::vector<TrialTimings> trials = ordinaryTrials(20);
    EXPECT_EQ(flagOutliers(trials, kPoll), 0);
    // A trial a few poll periods off is within the resolution the clock gives: kept.
    trials[3].latency += 0.003;
    EXPECT_EQ(flagOutliers(trials, kPoll), 0) << trials[3].excludedBecause.toStdString();
    // Wide natural scatter (a real servo under load): the limit grows with the spread.
    for (std::size_t i = 0; i < trials.size(); ++i)
        trials[i].motorFlexion = 0.065 + 0.002 * double(i % 10); // 65 … 83 ms
    EXPECT_EQ(flagOutliers(trials, kPoll), 0);
    trials[7].motorFlexion = 0.145;
    EXPECT_EQ(flagOutliers(trials, kPoll), 1);
    EXPECT_TRUE(trials[7].excluded());
    // Flagging again starts afresh: a fixed value is no longer excluded.
    trials[7].motorFlexion = 0.075;
    EXPECT_EQ(flagOutliers(trials, kPoll), 0);
    EXPECT_FALSE(trials[7].excluded());
}

TEST(SpeedTestOutliers, TooFewTrialsForStatisticsOnlyExcludeUntimedTravel)
{
    std::vector<TrialTimings> trials = ordinaryTrials(2);
    trials[1].latency = 0.116; // with two trials, which one is the outlier?
    EXPECT_EQ(flagOutliers(trials, kPoll), 0);
    trials[0].motorExtension = 0;
    EXPECT_EQ(flagOutliers(trials, kPoll), 1);
    EXPECT_TRUE(trials[0].excludedBecause.contains(QStringLiteral("motor extension not timed")));
}

TEST(SpeedTestOutliers, EveryTrialExcludedGivesNoSummaryRatherThanZeros)
{
    SpeedTestResult r;
    r.trials = ordinaryTrials(3);
    for (TrialTimings &t : r.trials)
        t.motorFlexion = 0;
    EXPECT_EQ(flagOutliers(r.trials, kPoll), 3);
    summarise(r);
    EXPECT_EQ(r.excludedTrials, 3);
    EXPECT_FALSE(r.hasFlex);
    EXPECT_TRUE(std::isnan(r.latency.mean));
    EXPECT_TRUE(std::isnan(r.motorFlexion.mean));
}

TEST(SpeedTestOutliers, TheSimulatorsTrialsAreAllKept)
{
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 10;
    o.flexSource = &sim.flexSource();
    auto r = runSpeedTest(bus, o);
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_EQ(r->excludedTrials, 0);
    for (const TrialTimings &t : r->trials)
        EXPECT_FALSE(t.excluded()) << t.excludedBecause.toStdString();
    EXPECT_FALSE(outlierRuleText(kPoll).isEmpty());
}
