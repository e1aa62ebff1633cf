// SPDX-License-Identifier: GPL-3.0-or-later
// The speed test analysed offline: a speed test on the simulated hand recorded to a log, read
// back, gives the very numbers the live test gave (one analysis, the same samples).
#include "dextra/sim/simtransport.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/transport.h"
#include "dextra/recording/analysis.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

void expectSame(const MeanStd &offline, const MeanStd &live, const char *what)
{
    EXPECT_EQ(offline.mean, live.mean) << what;
    EXPECT_EQ(offline.std, live.std) << what;
}

} // namespace

TEST(SpeedTestLog, TheOfflineAnalysisOfARecordedSpeedTestEqualsTheLiveOne)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("speedtest.csv"));
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 6;
    o.logPath = path;
    o.flexSource = &sim.flexSource();
    Result<SpeedTestResult> live = runSpeedTest(bus, o);
    ASSERT_TRUE(live) << live.errorString().toStdString();
    ASSERT_TRUE(live->hasFlex);

    Result<Recording> log = readRecording(path);
    ASSERT_TRUE(log) << log.errorString().toStdString();
    EXPECT_TRUE(log->finished());
    SpeedTestOptions offlineOptions; // the steps come from the log's goals
    offlineOptions.id = o.id;
    Result<SpeedTestResult> offline = speedTestFromRecording(*log, offlineOptions);
    ASSERT_TRUE(offline) << offline.errorString().toStdString();

    ASSERT_EQ(offline->trials.size(), live->trials.size());
    // The live command times are on the bus clock, the log's since its start: same durations.
    const double origin = live->trials[0].flexionCommand - offline->trials[0].flexionCommand;
    for (std::size_t i = 0; i < live->trials.size(); ++i) {
        const TrialTimings &a = offline->trials[i], &b = live->trials[i];
        SCOPED_TRACE(testing::Message() << "trial " << i + 1);
        EXPECT_NEAR(a.flexionCommand + origin, b.flexionCommand, 1e-9);
        EXPECT_NEAR(a.extensionCommand + origin, b.extensionCommand, 1e-9);
        EXPECT_EQ(a.latency, b.latency);
        EXPECT_EQ(a.extensionLatency, b.extensionLatency);
        EXPECT_EQ(a.motorFlexion, b.motorFlexion);
        EXPECT_EQ(a.motorExtension, b.motorExtension);
        EXPECT_EQ(a.hasFlex, b.hasFlex);
        EXPECT_EQ(a.flexion, b.flexion);
        EXPECT_EQ(a.extension, b.extension);
        EXPECT_EQ(a.backlash, b.backlash);
        EXPECT_EQ(a.excludedBecause, b.excludedBecause);
    }
    expectSame(offline->latency, live->latency, "latency");
    expectSame(offline->extensionLatency, live->extensionLatency, "extension latency");
    expectSame(offline->motorFlexion, live->motorFlexion, "motor flexion");
    expectSame(offline->motorExtension, live->motorExtension, "motor extension");
    expectSame(offline->flexion, live->flexion, "flexion");
    expectSame(offline->extension, live->extension, "extension");
    expectSame(offline->backlash, live->backlash, "backlash");
    EXPECT_EQ(offline->excludedTrials, live->excludedTrials);
    EXPECT_EQ(offline->timingResolution, live->timingResolution);
    EXPECT_EQ(offline->lostSamples, live->lostSamples);
    ASSERT_EQ(offline->bandTime, live->bandTime);
    ASSERT_EQ(offline->flexionBand.size(), live->flexionBand.size());
    for (std::size_t k = 0; k < live->flexionBand.size(); ++k) {
        EXPECT_EQ(offline->flexionBand[k].mean, live->flexionBand[k].mean) << k;
        EXPECT_EQ(offline->flexionBand[k].std, live->flexionBand[k].std) << k;
        EXPECT_EQ(offline->extensionBand[k].mean, live->extensionBand[k].mean) << k;
        EXPECT_EQ(offline->extensionBand[k].std, live->extensionBand[k].std) << k;
    }
    // And the numbers are the simulator's (the live test's own check, tst_logger).
    EXPECT_NEAR(offline->latency.mean, 0.018, 0.002);
}

TEST(SpeedTestLog, ALogWithoutTrialsOrWithAmbiguousGoalsSaysWhy)
{
    const QByteArray head = "# dextra-log 1\n# rate_hz: 1000\n# design: none\n"
                            "time_s,id1_ok,id1_position,id1_theta_rad,flex_time_s,flex1_mv,flex2_mv,event\n";
    QByteArray rows;
    for (int i = 0; i < 20; ++i)
        rows += QByteArray::number(i * 0.001, 'f', 6) + ",1,2185,0.1,,,,"
                + (i == 2 ? "goal 1 2185" : i == 5 ? "goal 1 2465" : i == 9 ? "goal 1 2300" : "") + "\n";
    Result<Recording> log = parseRecording(head + rows + "# summary: rows=20 lost=0\n", QStringLiteral("three.csv"));
    ASSERT_TRUE(log) << log.errorString().toStdString();
    SpeedTestOptions o;
    Result<SpeedTestResult> r = speedTestFromRecording(*log, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("3 different steps (2185, 2465, 2300)"))) << r.errorString().toStdString();
    o.extensionStep = 2185;
    o.flexionStep = 2465;
    r = speedTestFromRecording(*log, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("no trial"))) << r.errorString().toStdString();
    o.id = 3;
    r = speedTestFromRecording(*log, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("servo 3 is not in the log (it has 1)"))) << r.errorString().toStdString();
    // The servo never moves between its flexion and its extension goal: the live test's error.
    o.id = 1;
    rows.replace("goal 1 2300", "goal 1 2185");
    log = parseRecording(head + rows, QStringLiteral("still.csv"));
    ASSERT_TRUE(log);
    r = speedTestFromRecording(*log, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("did not move during trial 1"))) << r.errorString().toStdString();
}
