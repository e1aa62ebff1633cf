// SPDX-License-Identifier: GPL-3.0-or-later
// The bus in its own thread (the GUI's path), against the simulated hand in real time.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/busmonitor.h"
#include "dextra/sim/replay.h"
#include "dextra/bus/busworker.h"
#include "dextra/bus/handconnection.h"
#include "dextra/sim/simhand.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/transport.h"
#include "waitfor.h"

#include <QTest>

#include <atomic>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QBuffer>
#include <QFile>

#include "simlinks.h"

#include <gtest/gtest.h>

using namespace dextra;

namespace {
/// How long a test waits for a signal before it fails: the signal ends the wait, so this only
/// matters when something is broken; generous enough for ASan on a loaded machine.
constexpr int kSignalBoundMs = 30000;

/// Both servos at `rate` Hz, with `block`.
LogOptions logOptions(double rate, LogBlock block = LogBlock::Motion)
{
    LogOptions o;
    o.rate = rate;
    o.ids = {1, 2};
    o.block = block;
    return o;
}
} // namespace

TEST(BusWorker, RunsOffTheCallingThreadAndEmergencyStopTurnsTorqueOff)
{
    test::SimLinks links;
    BusThread thread(links.factory());
    BusWorker *w = thread.worker();
    EXPECT_NE(w->thread(), QThread::currentThread());
    QSignalSpy connected(w, &BusWorker::connected);
    QSignalSpy found(w, &BusWorker::servosFound);
    QSignalSpy samples(w, &BusWorker::samples);
    QSignalSpy failed(w, &BusWorker::commandFailed);
    QSignalSpy stopped(w, &BusWorker::emergencyStopDone);
    QSignalSpy disconnected(w, &BusWorker::disconnected);

    w->submit(BusPriority::Safety, [](BusSession &s) { (void)s.connectBus(QStringLiteral("sim")); });
    ASSERT_TRUE(waitForSignals(connected, 1, kSignalBoundMs));
    w->submit(BusPriority::Scan, [](BusSession &s) { s.scan(0, 3); });
    ASSERT_TRUE(waitForSignals(found, 1, kSignalBoundMs));
    EXPECT_EQ(found.at(0).at(0).value<QList<ServoInfo>>().size(), 2);

    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("gui.csv"));
    QSignalSpy polling(w, &BusWorker::pollingChanged);
    w->submit(BusPriority::Logging, [csv](BusSession &s) { (void)s.startPolling(logOptions(500), csv); });
    ASSERT_TRUE(waitForSignals(polling, 1, kSignalBoundMs)); // the goals below go into the log
    w->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    w->submit(BusPriority::Motion, [](BusSession &s) { s.setGoal(1, 2300); });
    // A goal outside the limits is refused with a message, the polling goes on.
    w->submit(BusPriority::Motion, [](BusSession &s) { s.setGoal(1, 9000); });
    ASSERT_TRUE(waitForSignals(failed, 1, kSignalBoundMs));
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("soft limits")));
    ASSERT_TRUE(waitForSignals(samples, 1, kSignalBoundMs));
    // Wait for the move to show up in the samples.
    int position = 0;
    waitFor([&] {
        while (!samples.isEmpty()) {
            const auto rows = samples.takeFirst().at(0).value<QList<LogRow>>();
            if (!rows.isEmpty() && rows.last().servos[0].ok)
                position = rows.last().servos[0].position;
        }
        return std::abs(position - 2300) <= 2;
    }, kSignalBoundMs);
    EXPECT_NEAR(position, 2300, 2);

    w->requestEmergencyStop(); // thread-safe, from this thread
    ASSERT_TRUE(waitForSignals(stopped, 1, kSignalBoundMs));
    EXPECT_TRUE(stopped.at(0).at(0).toBool()) << stopped.at(0).at(1).toString().toStdString();
    // After the stop, torque-on is refused.
    failed.clear();
    w->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    ASSERT_TRUE(waitForSignals(failed, 1, kSignalBoundMs));
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("emergency stop")));

    w->submit(BusPriority::Safety, [](BusSession &s) { s.disconnectBus(); });
    ASSERT_TRUE(waitForSignals(disconnected, 1, kSignalBoundMs));
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray all = f.readAll();
    EXPECT_TRUE(all.contains("emergency stop"));
    EXPECT_TRUE(all.contains("goal 1 2300"));
    EXPECT_TRUE(all.endsWith('\n'));
}

TEST(BusWorker, ConnectFailureSaysWhy)
{
    test::SimLinks links;
    BusThread thread(links.factory());
    QSignalSpy disconnected(thread.worker(), &BusWorker::disconnected);
    thread.worker()->submit(BusPriority::Safety, [](BusSession &s) { (void)s.connectBus(QStringLiteral("/dev/no-such-port")); });
    ASSERT_TRUE(waitForSignals(disconnected, 1, kSignalBoundMs));
    EXPECT_TRUE(disconnected.at(0).at(0).toString().contains(QStringLiteral("/dev/no-such-port")));
}

TEST(BusWorker, ReportsTheOutcomeOfIdChangesAndMidpointCalibrations)
{
    // The worker emits from its own thread, possibly before a wait() would start: count.
    const auto reach = [](QSignalSpy &spy, qsizetype n) { return waitForSignals(spy, n, kSignalBoundMs); };
    test::SimLinks links;
    BusThread thread(links.factory());
    BusWorker *w = thread.worker();
    QSignalSpy connected(w, &BusWorker::connected);
    QSignalSpy ids(w, &BusWorker::idChangeDone);
    QSignalSpy midpoints(w, &BusWorker::midpointDone);
    // Not connected: a refusal, with the reason.
    w->submit(BusPriority::Wizard, [](BusSession &s) { s.changeId(1, 5); });
    ASSERT_TRUE(reach(ids, 1));
    EXPECT_FALSE(ids.at(0).at(2).toBool());
    EXPECT_TRUE(ids.at(0).at(3).toString().contains(QStringLiteral("Not connected")));
    ids.clear();

    w->submit(BusPriority::Safety, [](BusSession &s) { (void)s.connectBus(QStringLiteral("sim")); });
    ASSERT_TRUE(reach(connected, 1));
    w->submit(BusPriority::Wizard, [](BusSession &s) { s.changeId(1, 2); }); // 2 answers: refused
    ASSERT_TRUE(reach(ids, 1));
    EXPECT_EQ(ids.at(0).at(0).toInt(), 1);
    EXPECT_EQ(ids.at(0).at(1).toInt(), 2);
    EXPECT_FALSE(ids.at(0).at(2).toBool());
    EXPECT_TRUE(ids.at(0).at(3).toString().contains(QStringLiteral("already used")));
    w->submit(BusPriority::Wizard, [](BusSession &s) { s.changeId(2, 7); });
    ASSERT_TRUE(reach(ids, 2));
    EXPECT_TRUE(ids.at(1).at(2).toBool()) << ids.at(1).at(3).toString().toStdString();
    w->submit(BusPriority::Wizard, [](BusSession &s) { s.calibrateMidpoint(7); });
    ASSERT_TRUE(reach(midpoints, 1));
    EXPECT_EQ(midpoints.at(0).at(0).toInt(), 7);
    EXPECT_TRUE(midpoints.at(0).at(1).toBool()) << midpoints.at(0).at(2).toString().toStdString();
    w->submit(BusPriority::Wizard, [](BusSession &s) { s.calibrateMidpoint(2); }); // no servo 2 any more
    ASSERT_TRUE(reach(midpoints, 2));
    EXPECT_FALSE(midpoints.at(1).at(1).toBool());
}

namespace {

/// Connects the worker to the real-time simulated hand, finds both servos, polls the full block.
bool connectAndPoll(BusWorker *w)
{
    QSignalSpy connected(w, &BusWorker::connected);
    QSignalSpy found(w, &BusWorker::servosFound);
    w->submit(BusPriority::Safety, [](BusSession &s) { (void)s.connectBus(QStringLiteral("sim")); });
    if (!waitForSignals(connected, 1, kSignalBoundMs))
        return false;
    w->submit(BusPriority::Scan, [](BusSession &s) { s.scan(0, 3); });
    if (!waitForSignals(found, 1, kSignalBoundMs))
        return false;
    w->submit(BusPriority::Logging, [](BusSession &s) { (void)s.startPolling(logOptions(500, LogBlock::Full)); });
    return true;
}

template<typename F>
auto onBusThread(BusWorker *w, const test::SimLinks &links, F f)
{
    decltype(f(links.hand())) out{};
    QMetaObject::invokeMethod(w, [&] { out = f(links.hand()); }, Qt::BlockingQueuedConnection);
    return out;
}

} // namespace

// Scissors on Table III: motor 2 on the palm. Held where it lies, it neither pushes at stall
// nor trips its overload protection (which would let the finger open).
TEST(BusWorker, AServoStalledOnThePalmHoldsWhereItLies)
{
    test::SimLinks links;
    BusThread thread(links.factory());
    BusWorker *w = thread.worker();
    ASSERT_TRUE(connectAndPoll(w));
    QSignalSpy info(w, &BusWorker::info);
    const FirmwarePositions fw = firmwarePositions(1);
    w->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(2, true); });
    w->submit(BusPriority::Motion, [fw](BusSession &s) { s.setGoal(2, fw.flexion); });
    const auto held = [&] {
        for (const auto &m : info)
            if (m.at(0).toString().contains(QStringLiteral("holds step")))
                return true;
        return false;
    };
    ASSERT_TRUE(waitFor(held, kSignalBoundMs));
    // Past the protection time (register 35: 2 s) on the simulator's own clock, the one its
    // overload protection integrates on: the hand's physics has run that long since the hold.
    const auto simNow = [&] { return onBusThread(w, links, [](sim::SimulatedHand *h) { return h->now(); }); };
    const double heldAt = simNow();
    ASSERT_TRUE(waitFor([&] { return simNow() > heldAt + 2.5; }, kSignalBoundMs)) << simNow() - heldAt << " s";
    const auto [goal, present, load, protectedNow, q] = onBusThread(w, links, [](sim::SimulatedHand *h) {
        const sim::SimServo &s = h->servo(1);
        return std::tuple{s.regWord(sts::RegGoalPosition), s.regWord(sts::RegPresentPosition),
                          sts::decodeSignMagnitude(std::uint16_t(s.regWord(sts::RegPresentLoad)), sts::kLoadSignBit),
                          s.protectionActive(), h->flexion(1)};
    });
    EXPECT_NE(goal, fw.flexion);
    EXPECT_NEAR(goal, present, 3);
    EXPECT_LT(std::abs(load), 800); // under the overload threshold (register 36)
    EXPECT_FALSE(protectedNow);
    EXPECT_GT(q, 0.95); // and the finger still lies on the palm
}

TEST(BusWorker, AGoalSentWithTorqueOffSaysSo)
{
    test::SimLinks links;
    BusThread thread(links.factory());
    BusWorker *w = thread.worker();
    ASSERT_TRUE(connectAndPoll(w));
    QSignalSpy info(w, &BusWorker::info);
    w->submit(BusPriority::Motion, [](BusSession &s) { s.setGoal(1, 2300); });
    ASSERT_TRUE(waitForSignals(info, 1, kSignalBoundMs));
    EXPECT_TRUE(info.at(0).at(0).toString().contains(QStringLiteral("Torque is off on servo 1")));
    // With torque on, nothing is said. The goal's request says it while it runs, so once a
    // request queued behind it (same priority: after it) has run, anything it said is counted.
    info.clear();
    w->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    w->submit(BusPriority::Motion, [](BusSession &s) { s.setGoal(1, 2300); });
    std::atomic<bool> goalDone{false};
    w->submit(BusPriority::Motion, [&goalDone](BusSession &) { goalDone = true; });
    ASSERT_TRUE(waitFor([&] { return goalDone.load(); }, kSignalBoundMs));
    EXPECT_TRUE(info.isEmpty()) << info.first().at(0).toString().toStdString();
}

TEST(BusWorker, WaitingRequestsRunHighestPriorityFirstAndTheEmergencyStopBeforeAll)
{
    test::SimLinks links;
    BusThread thread(links.factory());
    BusWorker *w = thread.worker();
    // Hold the bus thread in a first request so that the others queue up behind it.
    std::mutex gate;
    gate.lock();
    std::atomic<bool> holding{false};
    w->submit(BusPriority::Logging, [&](BusSession &) {
        holding = true;
        const std::lock_guard wait(gate);
    });
    ASSERT_TRUE(waitFor([&] { return holding.load(); }, kSignalBoundMs));

    std::vector<std::string> order; // written on the bus thread only, read after it is done
    const auto note = [&order](std::string what) { return [&order, what](BusSession &) { order.push_back(what); }; };
    w->submit(BusPriority::Logging, note("logging"));
    w->submit(BusPriority::Scan, note("scan"));
    w->submit(BusPriority::Wizard, note("wizard"));
    w->submit(BusPriority::Motion, note("jog 1"));
    w->submit(BusPriority::Safety, note("torque"));
    w->submit(BusPriority::Motion, note("jog 2"));
    // Seen on the bus thread itself: a QSignalSpy's wait() would miss a stop emitted before it began.
    std::atomic<bool> stopped{false};
    QObject::connect(w, &BusWorker::emergencyStopDone, w, [&order, &stopped] {
        order.push_back("stop");
        stopped = true;
    }, Qt::DirectConnection);
    w->requestEmergencyStop(); // queued last, runs first
    EXPECT_EQ(w->pendingJobs(), 7);
    gate.unlock();
    ASSERT_TRUE(waitFor([&] { return stopped.load(); }, kSignalBoundMs));
    std::atomic<bool> drained{false};
    w->submit(BusPriority::Logging, [&drained](BusSession &) { drained = true; });
    ASSERT_TRUE(waitFor([&] { return drained.load(); }, kSignalBoundMs));
    EXPECT_EQ(order, (std::vector<std::string>{"stop", "torque", "jog 1", "jog 2", "wizard", "scan", "logging"}));
    EXPECT_EQ(w->pendingJobs(), 0);
}

TEST(BusWorker, ALoggerHeldUpByAnotherJobTakesTheRowsItMissedAndCatchesUp)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    hand.connectTo(QStringLiteral("sim"));
    ASSERT_TRUE(waitForSignals(state, 1, kSignalBoundMs));
    ASSERT_TRUE(hand.isConnected());
    std::mutex mutex;
    std::vector<double> times; // every row's time, in order
    QObject::connect(hand.worker(), &BusWorker::samples, hand.worker(), [&](const QList<LogRow> &rows) {
        const std::lock_guard lock(mutex);
        for (const LogRow &r : rows)
            times.push_back(r.time);
    }, Qt::DirectConnection);
    constexpr double rate = 1000;
    hand.submit(BusPriority::Logging, [](BusSession &s) { (void)s.startPolling(logOptions(rate, LogBlock::Position)); });
    const auto rows = [&] {
        const std::lock_guard lock(mutex);
        return times.size();
    };
    ASSERT_TRUE(waitFor([&] { return rows() >= 200; }, kSignalBoundMs)) << rows() << " rows";
    // A job holds the bus thread for 50 ms: 50 ticks pass without a row. (The sleep is the
    // scenario, a job that takes that long, not a wait for something.)
    std::atomic<bool> stallOver{false};
    std::atomic<std::size_t> rowsAtStallEnd{0};
    hand.submit(BusPriority::Safety, [&](BusSession &) {
        QThread::msleep(50);
        rowsAtStallEnd = rows();
        stallOver = true;
    });
    // The logger's own ticks after the stall, not wall time: 300 more rows (0.3 s of the log),
    // the missed ones and the ones on time again after them.
    ASSERT_TRUE(waitFor([&] { return stallOver && rows() >= rowsAtStallEnd + 300; }, kSignalBoundMs)) << rows() << " rows";
    hand.call(BusPriority::Logging, [](BusSession &w) { w.stopPolling(); }, 10);

    const std::lock_guard lock(mutex);
    ASSERT_GT(times.size(), 300u);
    double longestGap = 0;
    for (std::size_t i = 1; i < times.size(); ++i)
        longestGap = std::max(longestGap, times[i] - times[i - 1]);
    EXPECT_GE(longestGap, 0.045) << "the job did hold the logger up";
    // Row i was due at i / rate: the missed rows were taken back to back afterwards, so the
    // last row is on time again. Taking one row per timer event, the log stayed the 50 ms of
    // the stall (and more, the timer's lateness) behind.
    const double lag = times.back() - times.front() - double(times.size() - 1) / rate;
    EXPECT_LT(lag, 0.02) << times.size() << " rows";
}

TEST(HandConnection, OneLinkForEveryUserThatOnlyItOpensAndCloses)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    EXPECT_FALSE(hand.isConnected());
    hand.connectTo(QStringLiteral("sim"));
    EXPECT_TRUE(hand.isConnecting());
    ASSERT_TRUE(waitForSignals(state, 1, kSignalBoundMs));
    EXPECT_TRUE(state.at(0).at(0).toBool());
    EXPECT_TRUE(hand.isConnected());
    EXPECT_EQ(hand.port(), QStringLiteral("sim"));
    EXPECT_EQ(hand.connectCount(), 1);

    // Two users on the one link: a jog and a reading, each through submit().
    QSignalSpy found(hand.worker(), &BusWorker::servosFound);
    hand.submit(BusPriority::Scan, [](BusSession &w) { w.scan(0, 3); });
    ASSERT_TRUE(waitForSignals(found, 1, kSignalBoundMs));
    std::atomic<int> position{-1};
    hand.submit(BusPriority::Motion, [](BusSession &w) {
        (void)w.transact([](BusController &bus) { return bus.setTorque(1, true); });
        (void)w.transact([](BusController &bus) { return bus.setGoal(1, 2300); });
    });
    // The reading user: one position read at a time, until the move shows.
    std::atomic<bool> reading{false};
    waitFor([&] {
        if (std::abs(position - 2300) <= 2)
            return true;
        if (!reading.exchange(true))
            hand.submit(BusPriority::Logging, [&position, &reading](BusSession &w) {
                if (auto r = w.presentPositions({1}, 0))
                    position = r->second.at(0);
                reading = false;
            });
        return false;
    }, kSignalBoundMs);
    EXPECT_NEAR(position.load(), 2300, 2);
    // A goal outside the soft limits is refused by the bus, whoever sends it.
    std::atomic<bool> refused{false};
    hand.submit(BusPriority::Motion, [&refused](BusSession &w) {
        refused = !w.transact([](BusController &bus) { return bus.setGoal(1, 9000); });
    });
    waitFor([&] { return refused.load(); }, kSignalBoundMs);
    EXPECT_TRUE(refused);

    state.clear();
    hand.disconnectFrom();
    ASSERT_TRUE(waitForSignals(state, 1, kSignalBoundMs));
    EXPECT_FALSE(state.at(0).at(0).toBool());
    EXPECT_FALSE(hand.isConnected());
    // Reconnect goes back to the same port.
    state.clear();
    hand.reconnect();
    ASSERT_TRUE(waitForSignals(state, 1, kSignalBoundMs));
    EXPECT_TRUE(hand.isConnected());
    EXPECT_EQ(hand.connectCount(), 2);
}

TEST(BusMonitor, ShowsEveryFrameWithItsSenderVerdictRoundTripAndValues)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    const std::shared_ptr<BusMonitor> monitor = hand.startMonitor(60);
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    hand.connectTo(QStringLiteral("sim"));
    ASSERT_TRUE(waitForSignals(state, 1, kSignalBoundMs));
    QTemporaryDir dir;
    const QString capture = dir.filePath(QStringLiteral("bus.capture"));
    ASSERT_TRUE(monitor->startCapture(capture));
    ASSERT_TRUE(hand.call(BusPriority::Motion, [](BusSession &w) {
        (void)w.transact([](BusController &bus) { return bus.ping(1); });
        (void)w.transact([](BusController &bus) { return bus.setTorque(1, true); });
        (void)w.transact([](BusController &bus) { return bus.setGoal(1, 2300); });
    }, 30, QStringLiteral("test")));
    monitor->stopCapture();
    std::vector<BusFrame> frames = monitor->framesAfter(0);
    ASSERT_GE(frames.size(), 6u);
    const BusFrame &ping = frames[0];
    EXPECT_EQ(ping.direction, BusFrame::Direction::Request);
    EXPECT_EQ(ping.id, 1);
    EXPECT_EQ(ping.decoded, QStringLiteral("PING"));
    EXPECT_EQ(ping.raw, QByteArray::fromHex("FFFF010201FB"));
    EXPECT_EQ(ping.source, QStringLiteral("test"));
    const BusFrame &pong = frames[1];
    EXPECT_EQ(pong.direction, BusFrame::Direction::Reply);
    EXPECT_EQ(pong.id, 1);
    EXPECT_EQ(pong.verdict, BusFrame::Verdict::Ok);
    EXPECT_GT(pong.roundTrip, 0.0);
    EXPECT_LT(pong.roundTrip, 0.1);
    EXPECT_EQ(pong.source, QStringLiteral("test")); // its request's sender
    bool goalShown = false;
    for (const BusFrame &f : frames)
        goalShown = goalShown || (f.direction == BusFrame::Direction::Request && f.decoded.contains(QStringLiteral("goal_position=2300")));
    EXPECT_TRUE(goalShown);

    // The capture holds the same frames, one line each.
    QFile file(capture);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    ASSERT_GE(lines.size(), 8);
    EXPECT_EQ(lines[0], QByteArray(kCaptureHeader));
    EXPECT_TRUE(lines[2].endsWith(" tx 1 1 ok - test FF FF 01 02 01 FB")) << lines[2].toStdString();
    EXPECT_TRUE(lines[3].contains(" rx 1 0 ok ")) << lines[3].toStdString();

    // Corrupted replies are shown as rejected bytes, raw.
    hand.call(BusPriority::Motion, [&links](BusSession &) { links.hand()->faults().corruptRate = 0.05; }, 30);
    hand.call(BusPriority::Motion, [&links](BusSession &w) {
        for (int i = 0; i < 60; ++i)
            (void)w.transact([](BusController &bus) { return bus.ping(1); });
        links.hand()->faults().corruptRate = 0;
    }, 60, QStringLiteral("test"));
    bool rejected = false;
    for (const BusFrame &f : monitor->framesAfter(0))
        rejected = rejected || (f.verdict == BusFrame::Verdict::Rejected && !f.raw.isEmpty() && !f.reason.isEmpty());
    EXPECT_TRUE(rejected);

    // The logger's polls are named too, and the ring stays at its size.
    const std::uint64_t before = monitor->seen();
    QSignalSpy samples(hand.worker(), &BusWorker::samples);
    hand.submit(BusPriority::Logging, [](BusSession &s) { (void)s.startPolling(logOptions(500)); });
    ASSERT_TRUE(waitForSignals(samples, 2, kSignalBoundMs));
    hand.call(BusPriority::Logging, [](BusSession &w) { w.stopPolling(); }, 30);
    frames = monitor->framesAfter(before);
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.back().source, QStringLiteral("logger"));
    EXPECT_TRUE(frames.back().decoded.contains(QStringLiteral("present_position"))) << frames.back().decoded.toStdString();
    EXPECT_EQ(monitor->framesAfter(0).size(), 60u);
    EXPECT_EQ(monitor->dropped(), monitor->seen() - 60);
}

TEST(BusCapture, ReplayedIntoTheSimulatorGivesTheCapturedRepliesAndBadFilesAreNamed)
{
    // A session on the virtual clock, captured through the monitor's tap.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("session.capture"));
    {
        auto monitor = std::make_shared<BusMonitor>();
        ASSERT_TRUE(monitor->startCapture(path));
        MonitoredTransport tap(std::make_unique<SimTransport>(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual));
        tap.setMonitor(monitor);
        ASSERT_TRUE(tap.open());
        BusController bus(tap);
        ASSERT_TRUE(bus.ping(1));
        ASSERT_TRUE(bus.ping(2));
        ASSERT_TRUE(bus.setTorque(1, true));
        ASSERT_TRUE(bus.setGoal(1, 2300));
        for (int i = 0; i < 50; ++i) {
            tap.waitUntil(tap.now() + 0.002);
            ASSERT_TRUE(bus.syncRead(sts::RegPresentPosition, 2, {1, 2}));
        }
        monitor->stopCapture();
    }
    auto replay = replayCapture(path);
    ASSERT_TRUE(replay) << replay.errorString().toStdString();
    EXPECT_GE(replay->requests, 54);
    EXPECT_EQ(replay->matched, replay->requests) << replay->mismatches.join(QLatin1Char('\n')).toStdString();

    // A reply changed in the file is found.
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QList<QByteArray> lines = f.readAll().split('\n');
    f.close();
    const qsizetype pong = 3; // file line 4: the reply to PING 1 (line 3)
    ASSERT_TRUE(lines[pong].contains(" rx ")) << lines[pong].toStdString();
    lines[pong] = lines[pong].left(lines[pong].size() - 2) + "00";
    const QString tampered = dir.filePath(QStringLiteral("tampered.capture"));
    QFile t(tampered);
    ASSERT_TRUE(t.open(QIODevice::WriteOnly));
    t.write(lines.join('\n'));
    t.close();
    replay = replayCapture(tampered);
    ASSERT_TRUE(replay);
    EXPECT_EQ(replay->matched, replay->requests - 1);
    ASSERT_EQ(replay->mismatches.size(), 1);
    EXPECT_TRUE(replay->mismatches[0].startsWith(QStringLiteral("line 3 "))) << replay->mismatches[0].toStdString();

    // Not a capture, a malformed line, a truncated byte: errors that name the line and field.
    const auto write = [&](const char *name, const QByteArray &text) {
        const QString p = dir.filePath(QLatin1String(name));
        QFile out(p);
        EXPECT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(text);
        return p;
    };
    auto bad = replayCapture(write("none.capture", "hello\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("not a bus capture")));
    bad = replayCapture(write("dir.capture", QByteArray(kCaptureHeader) + "\n12 up 1 1 ok - x FF FF 01 02 01 FB\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("line 2: dir 'up'"))) << bad.errorString().toStdString();
    bad = replayCapture(write("cut.capture", QByteArray(kCaptureHeader) + "\n12 tx 1 1 ok - x FF FF 01 02 01 F\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("byte 'F'"))) << bad.errorString().toStdString();
    bad = replayCapture(write("short.capture", QByteArray(kCaptureHeader) + "\n12 tx 1\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("line 2: 3 fields"))) << bad.errorString().toStdString();
    // A capture whose times jump days ahead is refused rather than simulated second by second.
    bad = replayCapture(write("gap.capture", QByteArray(kCaptureHeader)
                                                 + "\n0 tx 1 1 ok - x FF FF 01 02 01 FB\n900000000000 tx 1 1 ok - x FF FF 01 02 01 FB\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("line 3: time_us 900000000000 is 900000 s after the first request, more than the 3600 s")))
        << bad.errorString().toStdString();
    bad = replayCapture(write("back.capture", QByteArray(kCaptureHeader)
                                                  + "\n5000 tx 1 1 ok - x FF FF 01 02 01 FB\n4000 tx 1 1 ok - x FF FF 01 02 01 FB\n"));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("line 3: time_us 4000 is before"))) << bad.errorString().toStdString();
}

TEST(BusCapture, EveryFieldIsReadBackAsWrittenAndCheckedAgainstItsRange)
{
    const auto read = [](const QByteArray &text) {
        QBuffer in;
        in.setData(QByteArray(kCaptureHeader) + '\n' + text);
        in.open(QIODevice::ReadOnly | QIODevice::Text);
        return readCapture(in, QStringLiteral("t.capture"));
    };
    BusFrame request;
    request.time = 1000250 * 1e-6; // a capture keeps whole µs
    request.id = 254;
    request.code = 0x82;
    request.raw = QByteArray::fromHex("FFFFFE0482380201");
    request.source = QStringLiteral("packet builder 100%1"); // a sender's text is not a format string
    BusFrame rejected;
    rejected.time = 1000700 * 1e-6;
    rejected.direction = BusFrame::Direction::Reply;
    rejected.raw = QByteArray::fromHex("00FF7E");
    rejected.verdict = BusFrame::Verdict::Rejected;
    rejected.reason = QStringLiteral("checksum,overlap");
    rejected.roundTrip = 450 * 1e-6;
    const QByteArray text = captureLine(request) + "\n# a comment\n" + captureLine(rejected) + '\n';
    EXPECT_EQ(captureLine(request), QByteArray("1000250 tx 254 130 ok - packet_builder_100%1 FF FF FE 04 82 38 02 01"));
    auto frames = read(text);
    ASSERT_TRUE(frames) << frames.errorString().toStdString();
    ASSERT_EQ(frames->size(), 2u);
    EXPECT_EQ((*frames)[0].line, 2);
    EXPECT_EQ((*frames)[1].line, 4);
    request.source = QStringLiteral("packet_builder_100%1"); // spaces are written as '_'
    EXPECT_EQ((*frames)[0].frame, request);
    EXPECT_EQ((*frames)[1].frame, rejected);

    const auto refused = [&](const QByteArray &line) {
        const auto r = read(line + '\n');
        return r ? std::string("accepted") : r.errorString().toStdString();
    };
    EXPECT_EQ(refused("12 tx 1 1  - x FF"), "t.capture line 2: field 5 is empty (the fields are separated by one space)");
    EXPECT_EQ(refused("12 tx 256 1 ok - x FF"), "t.capture line 2: id '256' is neither '-' nor 0…255");
    EXPECT_EQ(refused("12 tx 1 x ok - x FF"), "t.capture line 2: code 'x' is neither '-' nor 0…255");
    EXPECT_EQ(refused("12 rx 1 0 ok -3 x FF"),
              "t.capture line 2: rtt_us '-3' is neither '-' nor a time in µs from 0 to 10000000000000");
    EXPECT_EQ(refused("20000000000000 tx 1 1 ok - x FF"),
              "t.capture line 2: time_us '20000000000000' is not a time in µs from 0 to 10000000000000");
    EXPECT_EQ(refused("12 tx 1 1 ok - x 0G"), "t.capture line 2: byte '0G' is not two hex digits");
}

TEST(BusMonitor, AnAdaptersEchoOfEachRequestIsNotShownAsReceivedBytes)
{
    const QByteArray ping = QByteArray::fromHex("FFFF010201FB");
    const QByteArray pong = QByteArray::fromHex("FFFF010200FC");
    const auto framesOf = [&](bool echoCancel, const QByteArray &received) {
        BusMonitor monitor;
        monitor.setEchoCancel(echoCancel);
        monitor.sent(1.0, ping);
        // Split as a USB adapter delivers it: the echo and the reply in pieces.
        monitor.received(1.0001, received.left(4));
        monitor.received(1.0002, received.mid(4));
        monitor.sent(2.0, ping); // the next transaction makes the last one's leftovers final
        return monitor.framesAfter(0);
    };

    // Echo cancel on: the request, its reply, and the next request; nothing rejected.
    std::vector<BusFrame> frames = framesOf(true, ping + pong);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[1].direction, BusFrame::Direction::Reply);
    EXPECT_EQ(frames[1].raw, pong);
    EXPECT_EQ(frames[1].verdict, BusFrame::Verdict::Ok);
    EXPECT_EQ(frames[2].direction, BusFrame::Direction::Request);

    // Echo cancel off, the same bytes: the echoed PING is a well-formed frame, so it is read as
    // one more reply, from servo 1 with status 0x01 (a voltage error that never was). That is
    // what the option is for.
    frames = framesOf(false, ping + pong);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(frames[1].direction, BusFrame::Direction::Reply);
    EXPECT_EQ(frames[1].raw, ping);
    EXPECT_EQ(frames[1].code, 0x01);
    EXPECT_EQ(frames[2].raw, pong);

    // An "echo" that is not the request is not swallowed: its bytes are shown, and why.
    QByteArray wrongEcho = ping;
    wrongEcho[4] = 0x03;
    frames = framesOf(true, wrongEcho + pong);
    bool mismatchShown = false;
    for (const BusFrame &f : frames)
        mismatchShown = mismatchShown || (f.verdict == BusFrame::Verdict::Rejected && f.reason.contains(QStringLiteral("echo")));
    EXPECT_TRUE(mismatchShown);
}
