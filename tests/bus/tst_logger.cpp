// SPDX-License-Identifier: GPL-3.0-or-later
// Data logger and speed test on the simulated hand (virtual clock).
#include "dextra/sim/simtransport.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/speedtest.h"
#include "wrappedtransport.h"

#include <QFile>

#include <algorithm>
#include <cmath>
#include <QTemporaryDir>

#include "simlinks.h"

#include <gtest/gtest.h>

using namespace dextra;

namespace {

struct Csv
{
    QList<QByteArray> comments;
    QByteArray header;
    QList<QList<QByteArray>> rows;
    bool endsWithNewline = false;
};

Csv readCsv(const QString &path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray all = f.readAll();
    Csv csv;
    csv.endsWithNewline = all.endsWith('\n');
    for (const QByteArray &line : all.split('\n')) {
        if (line.isEmpty())
            continue;
        if (line.startsWith('#'))
            csv.comments << line;
        else if (csv.header.isEmpty())
            csv.header = line;
        else
            csv.rows << line.split(',');
    }
    return csv;
}

} // namespace

TEST(DataLogger, LogsBothServosAtTheRateWithMonotonicTime)
{
    QTemporaryDir dir;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    LogOptions o;
    o.rate = 500;
    o.duration = 1.0;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    ASSERT_TRUE(logger.openCsv(path));
    const LogSummary s = logger.run();
    EXPECT_EQ(s.rows, 500u);
    EXPECT_EQ(s.lost, 0u);
    EXPECT_EQ(s.lateTicks, 0u);
    EXPECT_NEAR(s.achievedRate, 500, 1);
    EXPECT_NEAR(s.maxInterval, 0.002, 1e-6);
    const Csv csv = readCsv(path);
    EXPECT_TRUE(csv.endsWithNewline);
    EXPECT_EQ(csv.header + '\n', logColumnLine(o.ids, o.block));
    ASSERT_EQ(csv.rows.size(), 500);
    const int columns = int(csv.header.split(',').size());
    double last = -1;
    for (const auto &row : csv.rows) {
        ASSERT_EQ(row.size(), columns);
        const double t = row[0].toDouble();
        EXPECT_GT(t, last);
        last = t;
        EXPECT_EQ(row[1], "1");
        EXPECT_FALSE(row.join(',').contains("nan"));
    }
    EXPECT_EQ(csv.rows[0][2].toInt(), firmwarePositions(0).extension);
    EXPECT_FALSE(csv.rows[10][columns - 3].isEmpty()); // flex merged
    bool hasUnits = false, hasCalibration = false;
    for (const QByteArray &c : csv.comments) {
        hasUnits = hasUnits || c.startsWith("# units:");
        hasCalibration = hasCalibration || c.startsWith("# calibration id=1");
    }
    EXPECT_TRUE(hasUnits);
    EXPECT_TRUE(hasCalibration);
}

TEST(DataLogger, CatchesUpAfterAStallSoTheRateHolds)
{
    SimTransport sim;
    StallingTransport wire(sim);
    ASSERT_TRUE(wire.open());
    BusController bus(wire);
    LogOptions o;
    o.rate = 1000;
    o.duration = 1.0;
    wire.stallAtWait = 300; // the process sleeps through 50 ticks
    wire.stall = 0.05;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const LogSummary s = logger.run();
    EXPECT_EQ(s.rows, 1000u);
    EXPECT_EQ(s.lost, 0u);
    EXPECT_EQ(s.lateTicks, 0u);
    // The 50 missed ticks are taken back to back (≈ 0.4 ms each over the virtual wire) until
    // the schedule is reached again.
    EXPECT_GE(s.caughtUpTicks, 50u);
    EXPECT_LE(s.caughtUpTicks, 100u);
    EXPECT_NEAR(s.maxInterval, 0.051, 0.002);
    EXPECT_NEAR(s.duration, 0.999, 0.002); // back on schedule: the last row is on time
}

TEST(DataLogger, SkipsABacklogOlderThanTheCatchUpWindow)
{
    SimTransport sim;
    StallingTransport wire(sim);
    ASSERT_TRUE(wire.open());
    BusController bus(wire);
    LogOptions o;
    o.rate = 500;
    o.duration = 2.0;
    o.maxCatchUp = 0.1;
    wire.stallAtWait = 100;
    wire.stall = 0.4; // 200 ticks behind: 150 skipped, the last 50 caught up
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const double start = wire.now();
    const LogSummary s = logger.run();
    // The duration is 2 s of clock time: the skipped ticks are not made up for afterwards.
    EXPECT_NEAR(double(s.rows + s.lateTicks), 1000, 2);
    EXPECT_LE(wire.now() - start, o.duration + 1 / o.rate + bus.options().timeout);
    EXPECT_EQ(s.lost, 0u);
    EXPECT_NEAR(double(s.lateTicks), 150, 2);
    EXPECT_GE(s.caughtUpTicks, 45u);
    EXPECT_NEAR(s.maxInterval, 0.402, 0.003);
}

TEST(DataLogger, UnplugMidLogLeavesAValidCsv)
{
    QTemporaryDir dir;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    LogOptions o;
    o.rate = 1000;
    o.duration = 10;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const QString path = dir.filePath(QStringLiteral("unplug.csv"));
    ASSERT_TRUE(logger.openCsv(path));
    const LogSummary s = logger.run([&](const LogRow &row) {
        if (row.time > 0.7333)
            sim.simulator()->setConnected(false); // the cable comes out
        return true;
    });
    EXPECT_TRUE(s.stopReason.contains(QStringLiteral("disconnected")));
    const Csv csv = readCsv(path);
    EXPECT_TRUE(csv.endsWithNewline);
    const int columns = int(csv.header.split(',').size());
    // Everything logged before the unplug is there, each line complete.
    EXPECT_GE(csv.rows.size(), 733);
    for (const auto &row : csv.rows)
        ASSERT_EQ(row.size(), columns);
    EXPECT_TRUE(csv.comments.last().startsWith("# summary:"));
    EXPECT_TRUE(csv.comments[csv.comments.size() - 2].startsWith("# stopped:"));
}

TEST(DataLogger, FlushesWhileRunningSoACrashLosesAtMost100ms)
{
    QTemporaryDir dir;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    LogOptions o;
    o.rate = 1000;
    auto logger = std::make_unique<DataLogger>(bus, o);
    const QString path = dir.filePath(QStringLiteral("crash.csv"));
    ASSERT_TRUE(logger->openCsv(path));
    for (int i = 0; i < 1000; ++i)
        ASSERT_TRUE(logger->step());
    // Read the file while the logger is still open (as after a crash).
    const Csv csv = readCsv(path);
    EXPECT_TRUE(csv.endsWithNewline);
    EXPECT_GE(csv.rows.size(), 1000 - 100);
    logger.reset();
}

TEST(DataLogger, CorruptedBytesGiveLostSamplesNeverWrongOnes)
{
    QTemporaryDir dir;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    sim.simulator()->faults().corruptRate = 0.01;
    BusController bus(sim);
    LogOptions o;
    o.rate = 1000;
    o.duration = 5;
    o.block = LogBlock::Position;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const QString path = dir.filePath(QStringLiteral("faults.csv"));
    ASSERT_TRUE(logger.openCsv(path));
    const LogSummary s = logger.run();
    EXPECT_GT(s.lost, 100u);
    EXPECT_LT(s.lost, s.samples / 4);
    const Csv csv = readCsv(path);
    const int p1 = firmwarePositions(0).extension;
    const int p2 = firmwarePositions(1).extension;
    std::uint64_t lost = 0;
    for (const auto &row : csv.rows) {
        if (row[1] == "1")
            ASSERT_EQ(row[2].toInt(), p1);
        else {
            ++lost;
            EXPECT_TRUE(row[2].isEmpty());
        }
        if (row[4] == "1")
            ASSERT_EQ(row[5].toInt(), p2);
        else
            ++lost;
    }
    EXPECT_EQ(lost, s.lost);
}

TEST(SpeedTest, RecoversTheSimulatorsOwnTimingsWithin2ms)
{
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 20;
    int progress = 0;
    o.flexSource = &sim.flexSource();
    auto r = runSpeedTest(bus, o, nullptr, [&](int t) { progress = t; });
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_EQ(progress, 20);
    ASSERT_EQ(r->trials.size(), 20u);
    EXPECT_TRUE(r->hasFlex);
    const auto &strokes = sim.simulator()->strokes();
    const auto truthAt = [&](double command) -> const sim::StrokeTruth * {
        for (const sim::StrokeTruth &s : strokes)
            if (std::abs(s.commandTime - command) < 0.0005)
                return &s;
        return nullptr;
    };
    for (const TrialTimings &t : r->trials) {
        const sim::StrokeTruth *f = truthAt(t.flexionCommand);
        const sim::StrokeTruth *e = truthAt(t.extensionCommand);
        ASSERT_TRUE(f && e);
        EXPECT_NEAR(t.latency, f->motionStart - f->commandTime, 0.002);
        EXPECT_NEAR(t.extensionLatency, e->motionStart - e->commandTime, 0.002);
        EXPECT_NEAR(t.flexion, f->fingerArrive - f->fingerLeave, 0.002);
        EXPECT_NEAR(t.extension, e->fingerArrive - e->fingerLeave, 0.002);
        EXPECT_NEAR(t.backlash, e->fingerLeave - e->motionStart, 0.002);
    }
    std::printf("latency %.2f ± %.2f ms, flexion %.2f ± %.2f ms, extension %.2f ± %.2f ms, backlash %.2f ms\n",
                r->latency.mean * 1e3, r->latency.std * 1e3, r->flexion.mean * 1e3, r->flexion.std * 1e3,
                r->extension.mean * 1e3, r->extension.std * 1e3, r->backlash.mean * 1e3);
    EXPECT_NEAR(r->latency.mean, 0.018, 0.002);
    EXPECT_NEAR(r->flexion.mean, 0.054, 0.004);
    EXPECT_NEAR(r->extension.mean, 0.097, 0.004);
    // The Fig. 9 band: starts extended, ends flexed, a finite std everywhere.
    ASSERT_EQ(r->flexionBand.size(), r->bandTime.size());
    EXPECT_NEAR(r->flexionBand.front().mean, 0, 0.01);
    EXPECT_NEAR(r->flexionBand.back().mean, 1, 0.01);
    EXPECT_NEAR(r->extensionBand.back().mean, 0, 0.01);
    for (const MeanStd &m : r->flexionBand)
        EXPECT_TRUE(std::isfinite(m.std));
}

TEST(SpeedTest, RefusesPositionsOutsideTheSoftLimits)
{
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    MotorCalibration c = MotorCalibration::defaultFor(0);
    c.maxStep = 2300;
    bus.setCalibrations({c});
    auto r = runSpeedTest(bus, SpeedTestOptions{});
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("soft limits")));
    EXPECT_FALSE(sim.simulator()->servo(0).torqueOn());
}

TEST(SpeedTest, AFlexSensorThatIsRequiredButSilentIsAnError)
{
    // dextra-cli speedtest --flex PORT: the flexion and extension times must
    // come from that sensor; a stream that stops is an error, not a run without flex timings.
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 2;
    test::FunctionFlexSource silent([] { return std::vector<FlexSample>{}; });
    o.flexSource = &silent;
    o.requireFlex = true;
    auto r = runSpeedTest(bus, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("no flex samples during trial 1"))) << r.errorString().toStdString();
}

TEST(SpeedTest, ASensorOnTheOtherFingerGivesNoTimingsNotNoiseCrossings)
{
    // Motor 1 moves, channel 1 is motor 2's finger, which stays extended: only noise and drift.
    // Normalised by its tiny step, that noise would cross 5 % and 95 % at random.
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 3;
    o.flexChannel = 1;
    o.flexSource = &sim.flexSource();
    auto r = runSpeedTest(bus, o);
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_FALSE(r->hasFlex);
    for (const TrialTimings &t : r->trials)
        EXPECT_FALSE(t.hasFlex);
    o.requireFlex = true;
    r = runSpeedTest(bus, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("did not go"))) << r.errorString().toStdString();
    o.flexChannel = 2;
    EXPECT_FALSE(runSpeedTest(bus, o));
}

TEST(SpeedTest, FlexSamplesOutOfOrderAreSortedBeforeTheAnalysis)
{
    // A serial sensor's clock mapping can move samples slightly back in time; reversing each
    // batch is far worse than that and must still give the same timings.
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 3;
    o.requireFlex = true;
    std::vector<FlexSample> held;
    int calls = 0;
    test::FunctionFlexSource reversed([&] {
        const auto v = sim.takeFlexSamples();
        held.insert(held.end(), v.begin(), v.end());
        if (++calls % 8 != 0)
            return std::vector<FlexSample>{};
        std::vector<FlexSample> out(held.rbegin(), held.rend());
        held.clear();
        return out;
    });
    o.flexSource = &reversed;
    auto r = runSpeedTest(bus, o);
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_TRUE(r->hasFlex);
    EXPECT_NEAR(r->flexion.mean, 0.054, 0.004);
    EXPECT_NEAR(r->extension.mean, 0.097, 0.004);
}

TEST(SpeedTest, MotionStartFitRecoversAQuadraticStart)
{
    Series s;
    const double t0 = 0.0183;
    for (int i = 0; i < 60; ++i) {
        const double t = i * 0.001;
        const double d = t > t0 ? 0.5 * 391000 * (t - t0) * (t - t0) : 0;
        s.t.push_back(t);
        s.v.push_back(2185 + std::round(std::min(d, 40.0 + (d - 40.0) * 0.0)));
    }
    const auto start = motionStart(s, 0.0);
    ASSERT_TRUE(start);
    EXPECT_NEAR(*start, t0, 0.0005);
    Series still;
    still.t = {0, 0.001, 0.002};
    still.v = {5, 5, 5};
    EXPECT_FALSE(motionStart(still, 0));
}

TEST(DataLogger, TheDurationIsClockTimeOnAFaultyBus)
{
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.faults.corruptRate = 0.01;
    config.faults.dropRate = 0.01;
    SimTransport sim(config);
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    LogOptions o;
    o.rate = 1000; // faster than the faulty bus can keep up with: ticks are skipped
    o.duration = 3;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const double start = sim.now();
    const LogSummary s = logger.run();
    EXPECT_TRUE(s.stopReason.isEmpty());
    EXPECT_GT(s.lateTicks, 0u);
    const double elapsed = sim.now() - start;
    EXPECT_GE(elapsed, o.duration - 1 / o.rate);
    EXPECT_LE(elapsed, o.duration + 1 / o.rate + bus.options().timeout + bus.options().drainTime);
}

TEST(DataLogger, TheSummaryCountsThisRecordingOnlyAndAScanIsNoFault)
{
    QTemporaryDir dir;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    ASSERT_EQ(bus.scan(0, 20).size(), 2u); // 19 silent IDs
    EXPECT_EQ(bus.counters().timeouts, 0u);
    EXPECT_EQ(bus.counters().scanSilent, 19u);
    sim.simulator()->faults().dropRate = 1.0; // a dead link before the recording
    (void)bus.syncRead(sts::kFeedbackAddress, 2, {1, 2});
    ASSERT_GT(bus.counters().timeouts, 0u);
    sim.simulator()->faults().dropRate = 0;
    LogOptions o;
    o.rate = 500;
    o.duration = 0.5;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const QString path = dir.filePath(QStringLiteral("clean.csv"));
    ASSERT_TRUE(logger.openCsv(path));
    const LogSummary s = logger.run();
    EXPECT_EQ(s.lost, 0u);
    EXPECT_EQ(s.bus.timeouts, 0u);
    EXPECT_EQ(s.bus.transactions, s.rows);
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_TRUE(text.contains(" timeouts=0 ")) << text.right(200).toStdString();
}

TEST(DataLogger, AMovingHandOnACleanBusLosesNoSample)
{
    // The plausibility checks must never reject a real sample on a clean bus: full strokes
    // at top speed, every field logged.
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    bus.setCalibrations({MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)});
    ASSERT_TRUE(bus.setTorque(1, true));
    ASSERT_TRUE(bus.setTorque(2, true));
    LogOptions o;
    o.rate = 1000;
    o.block = LogBlock::Full;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const auto fw0 = firmwarePositions(0);
    const auto fw1 = firmwarePositions(1);
    std::uint64_t moving = 0;
    for (int i = 0; i < 3000; ++i) {
        if (i % 500 == 0) {
            const bool flex = (i / 500) % 2 == 0;
            ASSERT_TRUE(bus.setGoal(1, flex ? fw0.flexion : fw0.extension));
            ASSERT_TRUE(bus.setGoal(2, flex ? fw1.flexion : fw1.extension));
        }
        auto row = logger.step();
        ASSERT_TRUE(row);
        for (const ServoSample &s : row->servos)
            moving += s.ok && s.speed != 0 ? 1 : 0;
    }
    EXPECT_GT(moving, 500u);
    EXPECT_EQ(logger.summary().lost, 0u);
    EXPECT_EQ(bus.counters().implausible, 0u);
    EXPECT_EQ(bus.counters().unconfirmed, 0u);
}

TEST(DataLogger, AMovingHandOnANoisyBusKeepsTheSamplesTheChannelAllows)
{
    // While the bus is noisy, each frame must agree with the previous one within what the
    // servo can physically do; real motion at top speed must still agree.
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.faults.corruptRate = 0.001;
    SimTransport sim(config);
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    bus.setCalibrations({MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)});
    ASSERT_TRUE(bus.setTorque(1, true));
    ASSERT_TRUE(bus.setTorque(2, true));
    LogOptions o;
    o.rate = 1000;
    o.block = LogBlock::Full;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    const auto fw0 = firmwarePositions(0);
    for (int i = 0; i < 6000; ++i) {
        if (i % 500 == 0) {
            ASSERT_TRUE(bus.setGoal(1, (i / 500) % 2 == 0 ? fw0.flexion : fw0.extension));
        }
        ASSERT_TRUE(logger.step());
    }
    const LogSummary &s = logger.summary();
    // A sample needs its 10-byte request and its 21-byte reply: 97 % come through intact.
    const double intact = std::pow(0.999, 31);
    EXPECT_GT(double(s.samples - s.lost) / double(s.samples), intact - 0.03);
}
