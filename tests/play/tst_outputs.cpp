// SPDX-License-Identifier: GPL-3.0-or-later
// Hand outputs: the gesture firmware's exact bytes, bus/simulator poses from the design and
// the calibration, soft limits that keep every refused goal off the bus.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/handconnection.h"
#include "dextra/sim/simhand.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/transport.h"
#include "dextra/play/game.h"
#include "dextra/play/handoutput.h"

#include <QBuffer>
#include <QSignalSpy>
#include <QTest>

#include <atomic>
#include <functional>

#include "simlinks.h"
#include "waitfor.h"

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::play;

namespace {

OperatingPoint defaultPositions()
{
    auto p = operatingPoint(DesignDocument{});
    EXPECT_TRUE(p) << p.errorString().toStdString();
    return *p;
}

} // namespace

TEST(GestureOutput, WritesExactlyTheFirmwareBytes)
{
    QBuffer buffer;
    GestureOutput out(&buffer, QStringLiteral("buffer"));
    ASSERT_TRUE(out.open());
    EXPECT_EQ(buffer.data(), QByteArray("1")); // safe state: open hand
    buffer.buffer().clear();
    buffer.seek(0);
    for (Symbol s : {Symbol::Rock, Symbol::Paper, Symbol::Scissors, Symbol::Rock})
        ASSERT_TRUE(out.show(s));
    EXPECT_EQ(buffer.data(), QByteArray("3123")); // no newline, nothing else
    EXPECT_FALSE(out.tracksArrival());
    EXPECT_EQ(out.kind(), QStringLiteral("gesture"));
}

TEST(GestureOutput, ClosedDeviceIsReportedNotWritten)
{
    QBuffer buffer;
    GestureOutput out(&buffer, QStringLiteral("buffer"));
    ASSERT_TRUE(out.open());
    buffer.close();
    EXPECT_FALSE(out.isOpen());
    auto s = out.show(Symbol::Rock);
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QLatin1String("buffer")));
}

TEST(Play, GoalsForEachSymbolAreTheOperatingPointsPoses)
{
    const OperatingPoint p = defaultPositions();
    const auto rock = goalsFor(p, Symbol::Rock), paper = goalsFor(p, Symbol::Paper), sc = goalsFor(p, Symbol::Scissors);
    for (std::size_t m = 0; m < 2; ++m) {
        EXPECT_EQ(rock[m].id, p.poses[m].id);
        EXPECT_EQ(rock[m].step, p.poses[m].flexion);
        EXPECT_EQ(paper[m].step, p.poses[m].extension);
    }
    EXPECT_EQ(sc[0].step, p.poses[0].extension);
    EXPECT_EQ(sc[1].step, p.poses[1].flexion);
}

namespace {

constexpr int kBoundMs = 30000; // only reached when something is broken (ASan, a loaded machine)

/// Runs `job` on the bus thread and waits for it.
void onBus(HandConnection &hand, std::function<void(BusSession &)> job)
{
    std::atomic<bool> done{false};
    hand.submit(BusPriority::Motion, [&](BusSession &bus) {
        job(bus);
        done = true;
    });
    ASSERT_TRUE(waitFor([&] { return done.load(); }, kBoundMs));
}

bool connectSim(HandConnection &hand, const std::vector<MotorCalibration> &calibrations)
{
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    hand.connectTo(QStringLiteral("sim"));
    if (!state.wait(kBoundMs) || !hand.isConnected())
        return false;
    hand.submit(BusPriority::Safety, [calibrations](BusSession &bus) { bus.setCalibrations(calibrations); });
    return true;
}

/// Polls in the event loop every 1 ms, as the session's timer does, until arrival or an error.
Result<std::optional<Arrival>> waitArrivalLive(HandOutput &out)
{
    Result<std::optional<Arrival>> r = std::optional<Arrival>{};
    waitFor([&] {
        r = out.poll();
        return !r || *r;
    }, kBoundMs, 1);
    return r;
}

} // namespace

TEST(ConnectionHandOutput, ThrowsThroughTheSharedLinkWhileTheLoggerRuns)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, handMotors(DesignDocument{})));
    QSignalSpy samples(hand.worker(), &BusWorker::samples);
    hand.submit(BusPriority::Logging, [](BusSession &bus) {
        LogOptions o;
        o.rate = 500;
        (void)bus.startPolling(o);
    });
    ASSERT_TRUE(samples.wait(kBoundMs));

    ConnectionHandOutput out(hand, defaultPositions());
    ASSERT_TRUE(out.open());
    EXPECT_EQ(out.kind(), QStringLiteral("sim"));
    const OperatingPoint &p = out.operatingPoint();
    for (Symbol s : {Symbol::Rock, Symbol::Paper}) {
        const double before = monotonicSeconds();
        ASSERT_TRUE(out.show(s));
        EXPECT_LT(monotonicSeconds() - before, 0.005); // queued, not waited for
        auto a = waitArrivalLive(out);
        ASSERT_TRUE(a) << a.errorString().toStdString();
        ASSERT_TRUE(*a) << symbolName(s).toStdString();
        EXPECT_FALSE((*a)->timedOut);
        const double took = (*a)->time - out.lastCommandTime();
        EXPECT_GT(took, 0.018) << symbolName(s).toStdString(); // the servo's response latency
        EXPECT_LT(took, 0.5);
        ASSERT_TRUE(out.commandDelay());
        EXPECT_GE(*out.commandDelay(), 0.0);
    }
    // Paper is every motor extended: on the simulated hand, within the tolerance.
    onBus(hand, [&](BusSession &) {
        for (int m = 0; m < 2; ++m)
            EXPECT_NEAR(links.hand()->servo(m).rawPosition(), goalsFor(p, Symbol::Paper)[std::size_t(m)].step, 4);
    });
    // The logger kept going beside the throws, and closing Play leaves the link to the others.
    samples.clear();
    ASSERT_TRUE(samples.wait(kBoundMs));
    out.close();
    EXPECT_TRUE(hand.isConnected());
    onBus(hand, [&links](BusSession &) {
        EXPECT_FALSE(links.hand()->servo(0).torqueOn());
        EXPECT_FALSE(links.hand()->servo(1).torqueOn());
    });
}

TEST(ConnectionHandOutput, ShowsEverySymbolAndLeavesTheHandTorqueFree)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, handMotors(DesignDocument{})));
    ConnectionHandOutput out(hand, defaultPositions());
    ASSERT_TRUE(out.open());
    onBus(hand, [&](BusSession &) { EXPECT_FALSE(links.hand()->servo(0).torqueOn()); }); // torque-safe after open
    const OperatingPoint &p = out.operatingPoint();
    for (Symbol s : {Symbol::Rock, Symbol::Scissors, Symbol::Paper}) {
        ASSERT_TRUE(out.show(s));
        auto a = waitArrivalLive(out);
        ASSERT_TRUE(a) << a.errorString().toStdString();
        ASSERT_TRUE(*a) << symbolName(s).toStdString();
        EXPECT_FALSE((*a)->timedOut);
        // Response latency 18 ms plus motion on the simulated hand.
        const double took = (*a)->time - out.lastCommandTime();
        EXPECT_GT(took, 0.018) << symbolName(s).toStdString();
        EXPECT_LT(took, 0.5);
        const auto goals = goalsFor(p, s);
        onBus(hand, [&](BusSession &) {
            for (int m = 0; m < 2; ++m) {
                if (!shapeOf(s).flexed(m)) { // flexion may stop on the palm; extension arrives
                    EXPECT_NEAR(links.hand()->servo(m).rawPosition(), goals[std::size_t(m)].step, 4) << m;
                }
            }
        });
    }
    ASSERT_TRUE(out.safeState());
    ASSERT_TRUE(waitFor([&] {
        bool off = false;
        onBus(hand, [&](BusSession &) { off = !links.hand()->servo(0).torqueOn() && !links.hand()->servo(1).torqueOn(); });
        return off;
    }, kBoundMs));
}

TEST(ConnectionHandOutput, TheSamePoseAgainIsNoMotionNotAnEndlessWait)
{
    // Scissors after scissors (a tie after a beat with the same answer) leaves motor 2 on the
    // palm, at or short of its goal, and nothing moves: the throw is reported as the pose held,
    // not waited for until the timeout and superseded.
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, handMotors(DesignDocument{})));
    ConnectionHandOutput out(hand, defaultPositions());
    ASSERT_TRUE(out.open());
    ASSERT_TRUE(out.show(Symbol::Scissors));
    auto first = waitArrivalLive(out);
    ASSERT_TRUE(first && *first);
    EXPECT_FALSE((*first)->noMotion);
    ASSERT_TRUE(out.show(Symbol::Scissors));
    auto again = waitArrivalLive(out);
    ASSERT_TRUE(again && *again);
    EXPECT_TRUE((*again)->noMotion);
    EXPECT_FALSE((*again)->timedOut);
    EXPECT_LT((*again)->time - out.lastCommandTime(), 0.3);
}

TEST(ConnectionHandOutput, APoseOutsideTheBusLimitsNeverReachesTheServo)
{
    OperatingPoint p = defaultPositions();
    p.poses[0].flexion = 4000;
    std::vector<MotorCalibration> cals = handMotors(DesignDocument{});
    cals[0].maxStep = 2600;
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, cals));
    ConnectionHandOutput out(hand, p);
    ASSERT_TRUE(out.open());
    int goalBefore = 0;
    onBus(hand, [&](BusSession &) { goalBefore = links.hand()->servo(0).regWord(sts::RegGoalPosition); });
    ASSERT_TRUE(out.show(Symbol::Rock)); // queued; the bus's guard answers
    auto a = waitArrivalLive(out);
    ASSERT_FALSE(a);
    EXPECT_TRUE(a.errorString().contains(QLatin1String("4000"))) << a.errorString().toStdString();
    onBus(hand, [&](BusSession &) {
        EXPECT_EQ(links.hand()->servo(0).regWord(sts::RegGoalPosition), goalBefore);
        EXPECT_FALSE(links.hand()->servo(0).torqueOn()); // refused before torque-on
    });
    EXPECT_TRUE(hand.isConnected()); // a refusal is not a link failure
}

TEST(ConnectionHandOutput, OpenNeedsTheLinkAndMayAskForItAgain)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    ConnectionHandOutput never(hand, defaultPositions());
    EXPECT_FALSE(never.open());
    EXPECT_FALSE(never.show(Symbol::Rock));
    ASSERT_TRUE(connectSim(hand, handMotors(DesignDocument{})));
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    hand.disconnectFrom();
    ASSERT_TRUE(state.wait(kBoundMs));
    ConnectionHandOutput kiosk(hand, defaultPositions(), {}, /*reconnect=*/true);
    EXPECT_FALSE(kiosk.open()); // not yet: the link is asked for
    state.clear();
    ASSERT_TRUE(state.wait(kBoundMs));
    EXPECT_TRUE(hand.isConnected());
    EXPECT_EQ(hand.connectCount(), 2);
    ASSERT_TRUE(kiosk.open());
    ASSERT_TRUE(kiosk.show(Symbol::Rock));
    auto a = waitArrivalLive(kiosk);
    ASSERT_TRUE(a) << a.errorString().toStdString();
    EXPECT_TRUE(*a);
}
