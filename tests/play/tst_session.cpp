// SPDX-License-Identifier: GPL-3.0-or-later
// The whole loop: inputs → vote → policy → hand, with latency figures, the CSV log and
// recovery after a simulated disconnect.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/handconnection.h"
#include "dextra/bus/transport.h"
#include "dextra/play/keyinput.h"
#include "dextra/play/playsession.h"
#include "dextra/play/replayinput.h"
#include "dextra/play/udpinput.h"

#include <QBuffer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>

#include "simlinks.h"
#include "waitfor.h"

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::play;

namespace {

constexpr int kBoundMs = 30000; // only reached when something is broken (ASan, a loaded machine)

/// A play session on the program's one connection to the real-time simulated hand, as the GUI
/// and the kiosk run it; it asks the connection for the link again after a loss.
struct SimSession
{
    test::SimLinks links;
    HandConnection hand{links.factory()};
    PlaySession session;

    explicit SimSession(GameOptions o = beatFast())
    {
        EXPECT_TRUE(hand.connectAndWait(QStringLiteral("sim"), 1000000, 30));
        const std::vector<MotorCalibration> cals = handMotors(DesignDocument{});
        hand.submit(BusPriority::Safety, [cals](BusSession &bus) { bus.setCalibrations(cals); });
        auto positions = operatingPoint(DesignDocument{});
        EXPECT_TRUE(positions);
        session.setOutput(std::make_unique<ConnectionHandOutput>(hand, *positions, BusOutputOptions{}, /*reconnect=*/true));
        PlaySession::Options so;
        so.reconnectInterval = 0.02;
        session.setOptions(so);
        EXPECT_TRUE(session.setGameOptions(o));
    }
    /// Whether servo `motor` of the simulated hand has torque on (read in the bus thread).
    bool torqueOn(int motor)
    {
        bool on = false;
        EXPECT_TRUE(test::onBusThread(hand, [&] { on = links.hand()->servo(motor).torqueOn(); }));
        return on;
    }
    static GameOptions beatFast()
    {
        GameOptions o;
        o.policy = Policy::Beat;
        o.holdOff = 0;
        return o;
    }
    /// Waits (bounded) for `n` completed latency records.
    bool waitLatencies(std::size_t n) { return waitFor([&] { return session.latencies().size() >= n; }, kBoundMs); }
};

Prediction now(Symbol s)
{
    Prediction p;
    p.symbol = s;
    p.receivedAt = monotonicSeconds();
    return p;
}

} // namespace

TEST(PlaySession, KeysDriveTheSimulatedHandAndLatencyIsMeasured)
{
    SimSession s;
    KeyPredictionInput keys;
    keys.setBurst(5);
    s.session.addInput(&keys);
    ASSERT_TRUE(s.session.start());
    ASSERT_EQ(s.session.outputState(), OutputState::Connected);
    QSignalSpy throws(&s.session, &PlaySession::throwMade);
    const QString seq = QStringLiteral("rpsrps");
    for (int i = 0; i < seq.size(); ++i) {
        ASSERT_TRUE(keys.press(seq.at(i)));
        ASSERT_TRUE(s.waitLatencies(std::size_t(i) + 1)) << i;
    }
    ASSERT_EQ(throws.count(), 6);
    EXPECT_EQ(s.session.engine().score().handWins, 6);
    for (const ThrowLatency &l : s.session.latencies()) {
        EXPECT_TRUE(l.sent) << l.error.toStdString();
        EXPECT_EQ(l.hand, beaterOf(l.human));
        EXPECT_EQ(l.output, QStringLiteral("sim"));
        ASSERT_TRUE(l.toArrival) << "throw " << l.throwIndex;
        EXPECT_FALSE(l.timedOut);
        EXPECT_GE(l.toCommand, 0.0);
        EXPECT_LT(l.toCommand, 0.05);   // host: parse → vote → bus write
        // The simulated hand: 18 ms response latency + motion (docs/model.md §6.3).
        EXPECT_GT(*l.toArrival, 0.018);
        EXPECT_LT(*l.toArrival, 0.25);
        EXPECT_NEAR(*l.total(), l.toCommand + *l.toArrival, 1e-12);
    }
    EXPECT_EQ(s.session.arrivalLatency().count(), 6u);
    EXPECT_GT(s.session.arrivalLatency().mean(), 0.018);
    const auto h = histogram(s.session.totalLatency().samples(), 0.005, 60);
    int total = 0;
    for (int c : h)
        total += c;
    EXPECT_EQ(total, 6);
    s.session.stop();
    EXPECT_TRUE(waitFor([&] { return !s.torqueOn(0); }, kBoundMs)); // stop leaves the hand torque-free
}

TEST(PlaySession, ReplayThroughTheWholeLoopWritesTheCsv)
{
    QTemporaryDir dir;
    SimSession s;
    QByteArray text = "# test\n";
    double t = 0;
    for (Symbol sym : {Symbol::Rock, Symbol::Paper, Symbol::Scissors}) {
        for (int i = 0; i < 5; ++i) {
            Prediction p;
            p.symbol = sym;
            p.confidence = 0.9;
            p.senderTime = t * 1000;
            text += formatReplayLine(t, p);
            t += 0.01;
        }
        t += 0.3;
    }
    text += "12000 bogus line\n5 paper\n";
    ReplayPredictionInput replay(parseReplayLog(text), QStringLiteral("test"));
    replay.setSpeed(3); // 0.1 s between symbols: each throw arrives before the next
    EXPECT_EQ(replay.counters().unknownSymbol + replay.counters().malformed, 2u);
    s.session.addInput(&replay);
    const QString csv = dir.filePath(QStringLiteral("lat.csv"));
    ASSERT_TRUE(s.session.openLatencyLog(csv, {QStringLiteral("test run")}));
    QSignalSpy done(&replay, &PredictionInput::finished);
    ASSERT_TRUE(s.session.start());
    ASSERT_TRUE(done.wait(kBoundMs));
    ASSERT_TRUE(s.waitLatencies(3));
    s.session.stop();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    ASSERT_GE(lines.size(), 6);
    EXPECT_TRUE(lines.at(1).startsWith("# test run"));
    EXPECT_EQ(lines.at(2), latencyLogColumnLine().trimmed());
    int rows = 0;
    for (int i = 3; i < lines.size(); ++i) {
        if (lines.at(i).isEmpty())
            continue;
        ++rows;
        EXPECT_FALSE(lines.at(i).contains("nan")) << lines.at(i).toStdString();
        const QList<QByteArray> f2 = lines.at(i).split(',');
        ASSERT_EQ(f2.size(), 17) << lines.at(i).toStdString();
        EXPECT_EQ(f2.at(7), "1");                  // sent
        EXPECT_FALSE(f2.at(9).isEmpty());          // to_arrival_ms
        EXPECT_GT(f2.at(9).toDouble(), 18.0);
    }
    EXPECT_EQ(rows, 3);
}

TEST(PlaySession, UdpPredictionsPlayTheGame)
{
    SimSession s;
    UdpPredictionInput udp(0, QHostAddress::LocalHost);
    s.session.addInput(&udp);
    ASSERT_TRUE(s.session.start());
    QUdpSocket sender;
    for (int i = 0; i < 5; ++i)
        sender.writeDatagram(QByteArray("scissors 0.9 ") + QByteArray::number(i), QHostAddress::LocalHost, udp.boundPort());
    sender.writeDatagram("garbage", QHostAddress::LocalHost, udp.boundPort());
    ASSERT_TRUE(s.waitLatencies(1));
    const ThrowLatency l = s.session.latencies().front();
    EXPECT_EQ(l.human, Symbol::Scissors);
    EXPECT_EQ(l.hand, Symbol::Rock);
    ASSERT_TRUE(l.senderTime);
    EXPECT_DOUBLE_EQ(*l.senderTime, 4.0);
    // "garbage", sent last, is a word, not a symbol; once it is counted, every datagram was read.
    ASSERT_TRUE(waitFor([&] { return udp.counters().unknownSymbol >= 1; }, kBoundMs));
    EXPECT_EQ(udp.counters().unknownSymbol, 1u);
    EXPECT_EQ(s.session.engine().score().throws(), 1);
}

TEST(PlaySession, RecoversAfterASimulatedDisconnect)
{
    SimSession s;
    QSignalSpy states(&s.session, &PlaySession::outputStateChanged);
    ASSERT_TRUE(s.session.start());
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Rock));
    ASSERT_TRUE(s.waitLatencies(1));
    EXPECT_TRUE(s.torqueOn(0));

    // Unplug: the link is lost at its next transaction, every attempt to open it again fails,
    // and the session goes to Reconnecting and keeps trying.
    s.links.setPlugged(false);
    ASSERT_TRUE(test::onBusThread(s.hand, [&] { s.links.hand()->setConnected(false); }));
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Paper));
    ASSERT_TRUE(s.waitLatencies(2));
    EXPECT_FALSE(s.session.latencies().back().toArrival); // the throw failed on the bus
    EXPECT_FALSE(s.session.latencies().back().error.isEmpty());
    ASSERT_TRUE(waitFor([&] { return s.session.outputState() == OutputState::Reconnecting; }, kBoundMs));
    const auto attempts = s.hand.connectCount();
    // Several reconnect attempts, all failing: each is the unplugged port refusing the link.
    QSignalSpy linkStates(&s.hand, &HandConnection::stateChanged);
    const auto refusals = [&] {
        int n = 0;
        for (const QList<QVariant> &r : std::as_const(linkStates))
            n += !r.at(0).toBool() && r.at(1).toString().contains(QLatin1String("unplugged")) ? 1 : 0;
        return n;
    };
    ASSERT_TRUE(waitFor([&] { return refusals() >= 3; }, kBoundMs)) << refusals();
    EXPECT_EQ(s.session.outputState(), OutputState::Reconnecting);
    EXPECT_EQ(s.hand.connectCount(), attempts);
    // Predictions while away are voted but not thrown.
    const int throwsBefore = s.session.engine().score().throws();
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Scissors));
    EXPECT_EQ(s.session.engine().score().throws(), throwsBefore);

    // Plug back in: reconnect, torque-safe, then play on.
    s.links.setPlugged(true);
    ASSERT_TRUE(waitFor([&] { return s.session.outputState() == OutputState::Connected; }, kBoundMs))
        << s.session.outputMessage().toStdString();
    EXPECT_EQ(s.session.reconnects(), 1u);
    EXPECT_FALSE(s.torqueOn(0));
    EXPECT_FALSE(s.torqueOn(1));
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Scissors));
    ASSERT_TRUE(s.waitLatencies(3));
    const ThrowLatency &l = s.session.latencies().back();
    EXPECT_TRUE(l.sent) << l.error.toStdString();
    EXPECT_EQ(l.hand, Symbol::Rock);
    EXPECT_TRUE(l.toArrival);
    EXPECT_GE(states.count(), 3);
}

namespace {

/// A session that ties every throw, writing the firmware's gesture bytes into `buffer`.
::testing::AssertionResult startTieSession(PlaySession &session, QBuffer &buffer)
{
    session.setOutput(std::make_unique<GestureOutput>(&buffer, QStringLiteral("buffer")));
    GameOptions o;
    o.policy = Policy::Tie;
    o.holdOff = 0;
    if (Status s = session.setGameOptions(o); !s)
        return ::testing::AssertionFailure() << s.errorString().toStdString();
    if (Status s = session.start(); !s)
        return ::testing::AssertionFailure() << s.errorString().toStdString();
    return ::testing::AssertionSuccess();
}

} // namespace

TEST(PlaySession, GestureOutputThroughTheSession)
{
    QBuffer buffer;
    PlaySession session;
    ASSERT_TRUE(startTieSession(session, buffer));
    for (Symbol sym : {Symbol::Rock, Symbol::Scissors, Symbol::Paper})
        for (int i = 0; i < 5; ++i)
            session.feed(now(sym));
    EXPECT_EQ(buffer.data(), QByteArray("1321")); // safe '1', then rock, scissors, paper
    ASSERT_EQ(session.latencies().size(), 3u);
    EXPECT_FALSE(session.latencies().front().toArrival); // the firmware reports nothing back
    EXPECT_TRUE(session.latencies().front().sent);
}

TEST(PlaySession, TheCommandGoesOutBeforeTheGuiHearsOfThePredictionOrTheThrow)
{
    // Whatever the GUI does with a prediction or a throw (the vote, the animation, the
    // latency table) runs after the hand's command, not between the prediction and it.
    QBuffer buffer;
    PlaySession session;
    ASSERT_TRUE(startTieSession(session, buffer));
    QByteArray atPrediction, atThrow, atVote;
    QObject::connect(&session, &PlaySession::predictionAccepted, [&] { atPrediction = buffer.data(); });
    QObject::connect(&session, &PlaySession::voteChanged, [&] { atVote = buffer.data(); });
    QObject::connect(&session, &PlaySession::throwMade, [&] { atThrow = buffer.data(); });
    for (int i = 0; i < 5; ++i)
        session.feed(now(Symbol::Scissors));
    ASSERT_EQ(buffer.data(), QByteArray("12")); // safe '1', then scissors (a tie)
    EXPECT_EQ(atThrow, QByteArray("12"));
    EXPECT_EQ(atPrediction, QByteArray("12"));
    EXPECT_EQ(atVote, QByteArray("12"));
}

TEST(PlaySession, HoldOffTimerDeliversTheDeferredThrow)
{
    GameOptions o = SimSession::beatFast();
    o.holdOff = 0.05;
    SimSession s(o);
    ASSERT_TRUE(s.session.start());
    QSignalSpy throws(&s.session, &PlaySession::throwMade);
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Rock));
    for (int i = 0; i < 5; ++i)
        s.session.feed(now(Symbol::Paper)); // within the hold-off: deferred
    ASSERT_EQ(throws.count(), 1);
    ASSERT_TRUE(throws.wait(kBoundMs)); // the timer fires at the end of the hold-off
    EXPECT_EQ(throws.last().at(0).value<Throw>().human, Symbol::Paper);
    EXPECT_GE(throws.last().at(0).value<Throw>().time - throws.first().at(0).value<Throw>().time, 0.05 - 1e-3);
}

TEST(PlaySession, TheKioskBringsTheSharedLinkBackAfterADisconnect)
{
    // dextra-cli play and the exhibition mode: the session on the program's one connection,
    // whose link is lost (the port closed under it) and comes back by itself, torque-safe.
    test::SimLinks links;
    HandConnection hand(links.factory());
    QSignalSpy link(&hand, &HandConnection::stateChanged);
    hand.connectTo(QStringLiteral("sim"));
    ASSERT_TRUE(link.wait(30000));
    ASSERT_TRUE(hand.isConnected());
    const std::vector<MotorCalibration> limits = handMotors(DesignDocument{});
    hand.submit(BusPriority::Safety, [limits](BusSession &bus) { bus.setCalibrations(limits); });
    PlaySession session;
    PlaySession::Options so;
    so.reconnectInterval = 0.02;
    session.setOptions(so);
    GameOptions o;
    o.policy = Policy::Beat;
    o.holdOff = 0;
    ASSERT_TRUE(session.setGameOptions(o));
    auto positions = operatingPoint(DesignDocument{});
    ASSERT_TRUE(positions);
    session.setOutput(std::make_unique<ConnectionHandOutput>(hand, *positions, BusOutputOptions{}, /*reconnect=*/true));
    ASSERT_TRUE(session.start());
    for (int i = 0; i < 5; ++i)
        session.feed(now(Symbol::Rock));
    ASSERT_TRUE(waitFor([&] { return session.latencies().size() >= 1; }, kBoundMs));
    EXPECT_TRUE(session.latencies().back().toArrival) << session.latencies().back().error.toStdString();

    hand.disconnectFrom(); // torque off, link closed: as when the port goes away
    ASSERT_TRUE(waitFor([&] { return !hand.isConnected(); }, kBoundMs));
    for (int i = 0; i < 5; ++i)
        session.feed(now(Symbol::Paper));
    ASSERT_TRUE(waitFor([&] { return session.outputState() == OutputState::Connected && session.reconnects() == 1; }, kBoundMs))
        << session.outputMessage().toStdString();
    EXPECT_TRUE(hand.isConnected());
    EXPECT_EQ(hand.connectCount(), 2);
    for (int i = 0; i < 5; ++i)
        session.feed(now(Symbol::Scissors));
    ASSERT_TRUE(waitFor([&] { return !session.latencies().empty() && session.latencies().back().hand == Symbol::Rock; }, kBoundMs));
    EXPECT_TRUE(session.latencies().back().sent) << session.latencies().back().error.toStdString();
    session.stop();
}
