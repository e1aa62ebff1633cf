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
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <atomic>
#include <functional>

#include "simlinks.h"

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::play;

namespace {

HandPositions defaultPositions()
{
    auto p = handPositionsFor(DesignDocument{});
    EXPECT_TRUE(p) << p.errorString().toStdString();
    return *p;
}

std::unique_ptr<BusHandOutput> simOutput(SimTransport **sim = nullptr)
{
    auto t = std::make_unique<SimTransport>(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual);
    if (sim)
        *sim = t.get();
    return std::make_unique<BusHandOutput>(std::move(t), calibrationsFor(DesignDocument{}), defaultPositions());
}

/// Polls until arrival (virtual clock: instant in wall time).
std::optional<Arrival> waitArrival(HandOutput &out)
{
    for (int i = 0; i < 2000; ++i) {
        auto r = out.poll();
        if (!r)
            return std::nullopt;
        if (*r)
            return **r;
    }
    return std::nullopt;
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

TEST(HandPositions, FromTheDesignStrokeAndCalibration)
{
    const HandPositions p = defaultPositions();
    const auto cals = calibrationsFor(DesignDocument{});
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(p.motors[i].id, int(i) + 1);
        EXPECT_EQ(p.motors[i].extension, cals[i].thetaToStep(p.thetaA0));
        EXPECT_EQ(p.motors[i].flexion, cals[i].thetaToStep(p.thetaA0 + p.deltaThetaA + p.overFlex));
    }
    // Motor 2 is mirrored: flexion lowers its step.
    EXPECT_GT(p.motors[0].flexion, p.motors[0].extension);
    EXPECT_LT(p.motors[1].flexion, p.motors[1].extension);
    const auto rock = p.goalsFor(Symbol::Rock), paper = p.goalsFor(Symbol::Paper), sc = p.goalsFor(Symbol::Scissors);
    EXPECT_EQ(rock[0].step, p.motors[0].flexion);
    EXPECT_EQ(rock[1].step, p.motors[1].flexion);
    EXPECT_EQ(paper[0].step, p.motors[0].extension);
    EXPECT_EQ(paper[1].step, p.motors[1].extension);
    EXPECT_EQ(sc[0].step, p.motors[0].extension);
    EXPECT_EQ(sc[1].step, p.motors[1].flexion);
}

TEST(HandPositions, OutsideTheSoftLimitsIsRefusedWithTheNumbers)
{
    DesignDocument doc;
    doc.motors = {MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    doc.motors[0].maxStep = 2100; // flexion of motor 1 lies beyond
    auto p = handPositionsFor(doc);
    ASSERT_FALSE(p);
    const QString e = p.errorString();
    EXPECT_TRUE(e.contains(QLatin1String("motor 1")) && e.contains(QLatin1String("2100"))) << e.toStdString();
    EXPECT_FALSE(handPositionsFor(DesignDocument{}, std::nan("")));
    EXPECT_FALSE(handPositionsFor(DesignDocument{}, std::nullopt, -1));
}

TEST(BusHandOutput, ShowsEverySymbolOnTheSimulator)
{
    SimTransport *sim = nullptr;
    auto out = simOutput(&sim);
    ASSERT_TRUE(out->open());
    EXPECT_EQ(out->kind(), QStringLiteral("sim"));
    EXPECT_FALSE(out->torqueOn()); // torque-safe after open
    EXPECT_FALSE(sim->simulator()->servo(0).torqueOn());
    const HandPositions &p = out->positions();
    for (Symbol s : {Symbol::Rock, Symbol::Scissors, Symbol::Paper}) {
        ASSERT_TRUE(out->show(s));
        const auto a = waitArrival(*out);
        ASSERT_TRUE(a);
        EXPECT_FALSE(a->timedOut);
        const double took = a->time - out->lastCommandTime();
        // Response latency 18 ms plus motion: 20–300 ms on the simulated hand.
        EXPECT_GT(took, 0.018) << symbolName(s).toStdString();
        EXPECT_LT(took, 0.3);
        const auto goals = p.goalsFor(s);
        for (int m = 0; m < 2; ++m) {
            const double raw = sim->simulator()->servo(m).rawPosition();
            // Flexion may stop on the palm (stalled); extension arrives within tolerance.
            if (!poseOf(s).flexed(m)) {
                EXPECT_NEAR(raw, goals[std::size_t(m)].step, 4) << m;
            }
        }
    }
    EXPECT_TRUE(out->torqueOn());
    ASSERT_TRUE(out->safeState());
    EXPECT_FALSE(sim->simulator()->servo(0).torqueOn());
    EXPECT_FALSE(sim->simulator()->servo(1).torqueOn());
}

TEST(BusHandOutput, TheSamePoseAgainIsNoMotionNotAnEndlessWait)
{
    // Regression: scissors after scissors (a tie after a beat with the same answer) leaves
    // motor 2 on the palm, at or short of its goal, and nothing moves; the throw used to
    // wait for the 1 s timeout and be superseded instead of being reported.
    SimTransport *sim = nullptr;
    auto out = simOutput(&sim);
    ASSERT_TRUE(out->open());
    ASSERT_TRUE(out->show(Symbol::Scissors));
    const auto first = waitArrival(*out);
    ASSERT_TRUE(first);
    EXPECT_FALSE(first->noMotion);
    ASSERT_TRUE(out->show(Symbol::Scissors));
    const auto again = waitArrival(*out);
    ASSERT_TRUE(again);
    EXPECT_TRUE(again->noMotion);
    EXPECT_FALSE(again->timedOut);
    EXPECT_LT(again->time - out->lastCommandTime(), 0.2);
}

TEST(BusHandOutput, NonWaitingPollsNeverSleepAndSkipEarlyCalls)
{
    // The GUI's configuration: polls paced by the session's timer, not by sleeping. A poll
    // before the next poll time returns at once without a bus transaction; the clock is the
    // virtual one here, so "no sleep" shows as "no time passed".
    auto t = std::make_unique<SimTransport>(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual);
    SimTransport *sim = t.get();
    BusOutputOptions o;
    o.waitForPollTime = false;
    BusHandOutput out(std::move(t), calibrationsFor(DesignDocument{}), defaultPositions(), o);
    ASSERT_TRUE(out.open());
    ASSERT_TRUE(out.show(Symbol::Rock));
    const std::uint64_t transactions = out.bus()->counters().transactions;
    const double t0 = sim->now();
    auto early = out.poll();
    ASSERT_TRUE(early);
    EXPECT_FALSE(*early);
    EXPECT_EQ(out.bus()->counters().transactions, transactions); // nothing sent
    EXPECT_DOUBLE_EQ(sim->now(), t0);                            // nothing waited
    std::optional<Arrival> arrival;
    for (int i = 0; i < 1000 && !arrival; ++i) {
        sim->waitUntil(sim->now() + o.pollInterval); // the timer's tick
        auto r = out.poll();
        ASSERT_TRUE(r) << r.errorString().toStdString();
        arrival = *r;
    }
    ASSERT_TRUE(arrival);
    EXPECT_FALSE(arrival->timedOut);
    EXPECT_GT(arrival->time - out.lastCommandTime(), 0.018);
    EXPECT_GT(out.bus()->counters().transactions, transactions + 5);
}

TEST(BusHandOutput, AGoalOutsideTheLimitsNeverReachesTheBus)
{
    // Positions made by hand that bypass handPositionsFor(): the bus controller refuses them.
    HandPositions p = defaultPositions();
    p.motors[0].flexion = 4000;
    std::vector<MotorCalibration> cals = calibrationsFor(DesignDocument{});
    cals[0].maxStep = 2600;
    auto t = std::make_unique<SimTransport>(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual);
    SimTransport *sim = t.get();
    BusHandOutput out(std::move(t), cals, p);
    ASSERT_TRUE(out.open());
    const double before = sim->simulator()->servo(0).rawPosition();
    const int goalBefore = sim->simulator()->servo(0).regWord(sts::RegGoalPosition);
    auto s = out.show(Symbol::Rock);
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QLatin1String("4000"))) << s.errorString().toStdString();
    EXPECT_FALSE(out.torqueOn()); // refused before torque-on
    EXPECT_TRUE(out.isOpen());   // a refusal is not a link failure
    sim->waitUntil(sim->now() + 0.2);
    EXPECT_DOUBLE_EQ(sim->simulator()->servo(0).rawPosition(), before);
    EXPECT_EQ(sim->simulator()->servo(0).regWord(sts::RegGoalPosition), goalBefore);
    // Paper is within the limits and still works.
    EXPECT_TRUE(out.show(Symbol::Paper));
}

TEST(BusHandOutput, DisconnectIsAFailureAndReopenRecovers)
{
    SimTransport *sim = nullptr;
    auto out = simOutput(&sim);
    ASSERT_TRUE(out->open());
    ASSERT_TRUE(out->show(Symbol::Rock));
    sim->simulator()->setConnected(false);
    auto r = out->poll();
    EXPECT_FALSE(r);
    EXPECT_FALSE(out->isOpen());
    EXPECT_FALSE(out->open()); // still unplugged
    sim->simulator()->setConnected(true);
    ASSERT_TRUE(out->open());
    EXPECT_FALSE(out->torqueOn());
    EXPECT_FALSE(sim->simulator()->servo(0).torqueOn());
    ASSERT_TRUE(out->show(Symbol::Paper));
    EXPECT_TRUE(waitArrival(*out));
}

namespace {

constexpr int kBoundMs = 30000; // only reached when something is broken (ASan, a loaded machine)

/// Runs `job` on the bus thread and waits for it.
void onBus(HandConnection &hand, std::function<void(BusWorker &)> job)
{
    std::atomic<bool> done{false};
    hand.submit(BusPriority::Motion, [&](BusWorker &w) {
        job(w);
        done = true;
    });
    QElapsedTimer waited;
    waited.start();
    while (!done && waited.elapsed() < kBoundMs)
        QTest::qWait(1);
    ASSERT_TRUE(done);
}

bool connectSim(HandConnection &hand, const std::vector<MotorCalibration> &calibrations)
{
    QSignalSpy state(&hand, &HandConnection::stateChanged);
    hand.connectTo(QStringLiteral("sim"));
    if (!state.wait(kBoundMs) || !hand.isConnected())
        return false;
    const QList<MotorCalibration> list(calibrations.begin(), calibrations.end());
    hand.submit(BusPriority::Safety, [list](BusWorker &w) { w.setCalibrations(list); });
    return true;
}

/// Polls in the event loop, as the session's timer does, until arrival or an error.
Result<std::optional<Arrival>> waitArrivalLive(HandOutput &out)
{
    QElapsedTimer waited;
    waited.start();
    while (waited.elapsed() < kBoundMs) {
        auto r = out.poll();
        if (!r || *r)
            return r;
        QTest::qWait(1);
    }
    return std::optional<Arrival>{};
}

} // namespace

TEST(ConnectionHandOutput, ThrowsThroughTheSharedLinkWhileTheLoggerRuns)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, calibrationsFor(DesignDocument{})));
    QSignalSpy samples(hand.worker(), &BusWorker::samples);
    hand.submit(BusPriority::Logging, [](BusWorker &w) { w.startPolling(500, {1, 2}); });
    ASSERT_TRUE(samples.wait(kBoundMs));

    ConnectionHandOutput out(hand, defaultPositions());
    ASSERT_TRUE(out.open());
    EXPECT_EQ(out.kind(), QStringLiteral("sim"));
    const HandPositions &p = out.positions();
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
    onBus(hand, [&](BusWorker &) {
        for (int m = 0; m < 2; ++m)
            EXPECT_NEAR(links.hand()->servo(m).rawPosition(), p.goalsFor(Symbol::Paper)[std::size_t(m)].step, 4);
    });
    // The logger kept going beside the throws, and closing Play leaves the link to the others.
    samples.clear();
    ASSERT_TRUE(samples.wait(kBoundMs));
    out.close();
    EXPECT_TRUE(hand.isConnected());
    onBus(hand, [&links](BusWorker &) {
        EXPECT_FALSE(links.hand()->servo(0).torqueOn());
        EXPECT_FALSE(links.hand()->servo(1).torqueOn());
    });
}

TEST(ConnectionHandOutput, APoseOutsideTheBusLimitsNeverReachesTheServo)
{
    HandPositions p = defaultPositions();
    p.motors[0].flexion = 4000;
    std::vector<MotorCalibration> cals = calibrationsFor(DesignDocument{});
    cals[0].maxStep = 2600;
    test::SimLinks links;
    HandConnection hand(links.factory());
    ASSERT_TRUE(connectSim(hand, cals));
    ConnectionHandOutput out(hand, p);
    ASSERT_TRUE(out.open());
    int goalBefore = 0;
    onBus(hand, [&](BusWorker &) { goalBefore = links.hand()->servo(0).regWord(sts::RegGoalPosition); });
    ASSERT_TRUE(out.show(Symbol::Rock)); // queued; the bus's guard answers
    auto a = waitArrivalLive(out);
    ASSERT_FALSE(a);
    EXPECT_TRUE(a.errorString().contains(QLatin1String("4000"))) << a.errorString().toStdString();
    onBus(hand, [&](BusWorker &) {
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
    ASSERT_TRUE(connectSim(hand, calibrationsFor(DesignDocument{})));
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

TEST(ArrivalTracker, APoseAlreadyHeldIsNoMotionAndARealMoveIsAnArrival)
{
    ArrivalTracker held;
    held.start({2465, 1672}, 1.0);
    // The first poll, 2 ms after the command: both motors already within 3 steps of the goals.
    const std::vector<int> there{2463, 1673};
    auto a = held.observe(1.002, &there);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->noMotion);
    EXPECT_FALSE(a->timedOut);

    ArrivalTracker moving;
    moving.start({2465, 1672}, 1.0);
    const std::vector<int> start{2185, 1932};
    EXPECT_FALSE(moving.observe(1.002, &start));
    const std::vector<int> halfway{2300, 1800};
    EXPECT_FALSE(moving.observe(1.040, &halfway));
    a = moving.observe(1.080, &there);
    ASSERT_TRUE(a);
    EXPECT_FALSE(a->noMotion);
    EXPECT_FALSE(a->stalled);
    EXPECT_DOUBLE_EQ(a->time, 1.080);
}
