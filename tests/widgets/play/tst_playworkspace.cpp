// SPDX-License-Identifier: GPL-3.0-or-later
// The Play workspace driven by real key events on the offscreen platform, against the
// simulated hand on its virtual clock: displays, score, exhibition mode, idle animation and
// surviving a disconnect.
#include "play/playworkspace.h"
#include "play/symboldisplay.h"

#include "dextra/bus/handconnection.h"
#include "dextra/sim/link.h"
#include "dextra/sim/simtransport.h"
#include "simlinks.h"
#include "waitfor.h"
#include "dextra/bus/transport.h"
#include "dextra/play/keyinput.h"

#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QUdpSocket>

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::play;

namespace {

constexpr int kBound = 30000; // only reached when something is broken (ASan, a loaded machine)

/// The Play workspace on the window's one link to the real-time simulated hand ("Simulated
/// hand" in its panel), connected.
struct Fixture
{
    test::SimLinks links;
    HandConnection hand{links.factory()};
    PlayWorkspace ws;

    Fixture()
    {
        ws.setHandConnection(&hand);
        ws.resize(1000, 800);
        ws.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&ws));
        PlaySession::Options o = ws.session().options();
        o.reconnectInterval = 0.02;
        ws.session().setOptions(o);
        ws.findChild<QSpinBox *>(QStringLiteral("holdOff"))->setValue(0);
        ws.connectOutput(); // the link comes up first, then Play follows it
        EXPECT_TRUE(waitFor([&] { return ws.session().outputState() == OutputState::Connected; }, kBound))
            << ws.stateText().toStdString();
        ws.setFocus();
    }
    /// Whether servo `motor` has torque on, read in the bus thread.
    bool torqueOn(int motor)
    {
        bool on = false;
        EXPECT_TRUE(test::onBusThread(hand, [&] { on = links.hand()->servo(motor).torqueOn(); }));
        return on;
    }
    bool waitThrows(int n)
    {
        return waitFor([&] { return ws.session().latencies().size() >= std::size_t(n); }, kBound);
    }
    /// The vote strip, which only the workspace's refresh (30 ms after a change) writes.
    QString voteStrip() const { return ws.findChild<QLabel *>(QStringLiteral("voteWindow"))->text(); }
    /// Waits for the refresh that shows `strip` as the vote window.
    bool waitRefreshed(const QString &strip)
    {
        return waitFor([&] { return voteStrip() == strip; }, kBound);
    }
};

} // namespace

TEST(PlayWorkspace, KeysPlayAgainstTheSimulatedHand)
{
    Fixture f;
    ASSERT_EQ(f.ws.session().outputState(), OutputState::Connected) << f.ws.stateText().toStdString();
    EXPECT_TRUE(f.ws.stateText().contains(QLatin1String("connected")));
    QTest::keyClick(&f.ws, Qt::Key_R);
    ASSERT_TRUE(f.waitThrows(1));
    EXPECT_TRUE(f.waitRefreshed(QStringLiteral("R R R R R"))) << f.voteStrip().toStdString(); // the 30 ms refresh
    EXPECT_EQ(f.ws.humanDisplay().symbol(), Symbol::Rock);
    const auto hand = f.ws.handDisplay().symbol();
    ASSERT_TRUE(hand);
    EXPECT_TRUE(*hand == Symbol::Rock || *hand == Symbol::Paper); // tie or beat
    EXPECT_TRUE(f.ws.scoreText().contains(QLatin1String("Hand"))) << f.ws.scoreText().toStdString();
    EXPECT_EQ(f.voteStrip(), QStringLiteral("R R R R R"));
    ASSERT_TRUE(f.ws.session().latencies().front().toArrival);
    EXPECT_GT(*f.ws.session().latencies().front().toArrival, 0.018);
    QTest::keyClick(&f.ws, Qt::Key_S);
    ASSERT_TRUE(f.waitThrows(2));
    EXPECT_EQ(f.ws.session().engine().score().throws(), 2);
    // DEXTRA_PLAY_SCREENSHOT=file.png saves the workspace as the test left it (docs, review).
    if (const QString shot = qEnvironmentVariable("DEXTRA_PLAY_SCREENSHOT"); !shot.isEmpty()) {
        EXPECT_TRUE(f.waitRefreshed(QStringLiteral("S S S S S")));
        EXPECT_TRUE(f.ws.grab().save(shot));
    }
    // Other keys are counted as unknown, never played.
    QTest::keyClick(&f.ws, Qt::Key_X);
    EXPECT_EQ(f.ws.session().engine().score().throws(), 2);
}

TEST(PlayWorkspace, UdpMessagesAreCountedInTheDisplay)
{
    Fixture f;
    ASSERT_TRUE(f.ws.listenUdp(0));
    QUdpSocket s;
    for (int i = 0; i < 5; ++i)
        s.writeDatagram("paper 0.9", QHostAddress::LocalHost, f.ws.udpPort());
    s.writeDatagram("{broken", QHostAddress::LocalHost, f.ws.udpPort());
    ASSERT_TRUE(f.waitThrows(1));
    // "{broken", sent last, read and rejected.
    EXPECT_TRUE(waitFor([&] { return f.ws.countersText().contains(QLatin1String("Last rejected")); }, kBound));
    EXPECT_TRUE(f.ws.countersText().contains(QLatin1String("malformed 1"))) << f.ws.countersText().toStdString();
    EXPECT_TRUE(f.ws.countersText().contains(QLatin1String("Last rejected: malformed"))) << f.ws.countersText().toStdString();
    EXPECT_EQ(f.ws.humanDisplay().symbol(), Symbol::Paper);
}

TEST(PlayWorkspace, ANewRoundDoesNotShowThePreviousOutcome)
{
    Fixture f;
    GameOptions g = f.ws.session().gameOptions();
    g.idleReset = 0.3; // a new player after 0.3 s without predictions (3 s by default)
    ASSERT_TRUE(f.ws.session().setGameOptions(g));
    ASSERT_TRUE(f.ws.listenUdp(0));
    QSignalSpy accepted(&f.ws.session(), &PlaySession::predictionAccepted);
    QUdpSocket s;
    for (int i = 0; i < 5; ++i)
        s.writeDatagram("scissors 0.9", QHostAddress::LocalHost, f.ws.udpPort());
    ASSERT_TRUE(f.waitThrows(1));
    EXPECT_TRUE(f.waitRefreshed(QStringLiteral("S S S S S"))) << f.voteStrip().toStdString(); // the 30 ms refresh
    const QString outcome = f.ws.handDisplay().detail();
    EXPECT_TRUE(outcome == QLatin1String("tie") || outcome == QLatin1String("hand wins")) << outcome.toStdString();

    // The player leaves: the idle reset's 0.3 s pass on the clock the predictions are stamped
    // with, after the last one.
    ASSERT_TRUE(waitForSignals(accepted, 5, kBound));
    const double last = accepted.last().at(0).value<Prediction>().receivedAt;
    ASSERT_TRUE(waitFor([&] { return monotonicSeconds() - last > g.idleReset; }, kBound));
    s.writeDatagram("paper 0.9", QHostAddress::LocalHost, f.ws.udpPort());
    ASSERT_TRUE(waitFor([&] { return f.ws.humanDisplay().symbol() == Symbol::Paper; }, kBound));
    EXPECT_EQ(f.ws.session().engine().counters().idleResets, 1u); // a new round, not the old one going on
    EXPECT_TRUE(f.waitRefreshed(QStringLiteral("P · · · ·"))) << f.voteStrip().toStdString();
    EXPECT_EQ(f.voteStrip(), QStringLiteral("P · · · ·"));
    // The hand still holds its last symbol, but the old outcome is not shown next to paper.
    EXPECT_TRUE(f.ws.handDisplay().symbol().has_value());
    EXPECT_NE(f.ws.handDisplay().detail(), outcome);
    EXPECT_TRUE(f.ws.handDisplay().detail().contains(QLatin1String("4 more prediction")))
        << f.ws.handDisplay().detail().toStdString();

    // The window full again: the new throw's outcome.
    for (int i = 0; i < 4; ++i)
        s.writeDatagram("paper 0.9", QHostAddress::LocalHost, f.ws.udpPort());
    ASSERT_TRUE(f.waitThrows(2));
    EXPECT_TRUE(f.waitRefreshed(QStringLiteral("P P P P P"))) << f.voteStrip().toStdString();
    const QString next = f.ws.handDisplay().detail();
    EXPECT_TRUE(next == QLatin1String("tie") || next == QLatin1String("hand wins")) << next.toStdString();
}

TEST(PlayWorkspace, ExhibitionModeIdlesAndSurvivesADisconnect)
{
    Fixture f;
    QSignalSpy mode(&f.ws, &PlayWorkspace::exhibitionModeChanged);
    f.ws.setIdleTimeout(0.05);
    f.ws.setExhibitionMode(true);
    ASSERT_EQ(mode.count(), 1);
    EXPECT_TRUE(f.ws.exhibitionMode());
    // Idle animation after the timeout.
    ASSERT_TRUE(waitFor([&] { return f.ws.idleAnimating(); }, kBound));
    EXPECT_FALSE(f.ws.handDisplay().detail().isEmpty());
    // A visitor: the animation stops and the game plays.
    f.ws.setFocus();
    QTest::keyClick(&f.ws, Qt::Key_P);
    EXPECT_FALSE(f.ws.idleAnimating());
    ASSERT_TRUE(f.waitThrows(1));

    // Unplug: the throw fails, the workspace reconnects by itself when the hand is back.
    f.links.setPlugged(false);
    ASSERT_TRUE(test::onBusThread(f.hand, [&] { f.links.hand()->setConnected(false); }));
    QSignalSpy linkStates(&f.hand, &HandConnection::stateChanged);
    QTest::keyClick(&f.ws, Qt::Key_R);
    ASSERT_TRUE(waitFor([&] { return f.ws.session().outputState() == OutputState::Reconnecting; }, kBound));
    EXPECT_TRUE(f.ws.stateText().contains(QLatin1String("reconnecting"))) << f.ws.stateText().toStdString();
    // It keeps trying while the hand is away: two attempts refused by the unplugged port.
    const auto refusals = [&] {
        int n = 0;
        for (const QList<QVariant> &r : std::as_const(linkStates))
            n += !r.at(0).toBool() && r.at(1).toString().contains(QLatin1String("unplugged")) ? 1 : 0;
        return n;
    };
    ASSERT_TRUE(waitFor([&] { return refusals() >= 2; }, kBound)) << refusals();
    f.links.setPlugged(true);
    ASSERT_TRUE(waitFor([&] { return f.ws.session().outputState() == OutputState::Connected; }, kBound));
    EXPECT_FALSE(f.torqueOn(0)); // torque-safe after the reconnect
    const std::size_t before = f.ws.session().latencies().size();
    QTest::keyClick(&f.ws, Qt::Key_S);
    ASSERT_TRUE(f.waitThrows(int(before) + 1));
    EXPECT_TRUE(f.ws.session().latencies().back().sent);
    if (const QString shot = qEnvironmentVariable("DEXTRA_PLAY_SCREENSHOT_EXHIBITION"); !shot.isEmpty()) {
        EXPECT_TRUE(f.waitRefreshed(QStringLiteral("S S S S S")));
        EXPECT_TRUE(f.ws.grab().save(shot));
    }
    // Esc leaves exhibition mode.
    QTest::keyClick(&f.ws, Qt::Key_Escape);
    EXPECT_FALSE(f.ws.exhibitionMode());
    EXPECT_EQ(mode.count(), 2);
}

TEST(PlayWorkspace, ThePanelsSimulatedHandPlaysInRealTime)
{
    // The configuration a user gets: "Simulated hand" in the panel, on the window's one link
    // (its bus thread), real-time clock, polls paced by the GUI timer without sleeping.
    HandConnection hand(sim::linkFactory(SimTransport::Clock::RealTime));
    PlayWorkspace ws;
    ws.setHandConnection(&hand);
    ws.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&ws));
    ws.findChild<QSpinBox *>(QStringLiteral("holdOff"))->setValue(0);
    ws.connectOutput(); // brings the link up first, then Play follows it
    waitFor([&] { return ws.session().outputState() == OutputState::Connected; }, kBound);
    ASSERT_EQ(ws.session().outputState(), OutputState::Connected) << ws.stateText().toStdString();
    EXPECT_EQ(ws.session().output()->kind(), QStringLiteral("sim"));
    QTest::keyClick(&ws, Qt::Key_S);
    waitFor([&] { return !ws.session().latencies().empty(); }, kBound);
    ASSERT_EQ(ws.session().latencies().size(), 1u);
    const ThrowLatency &l = ws.session().latencies().front();
    EXPECT_TRUE(l.sent) << l.error.toStdString();
    ASSERT_TRUE(l.toArrival);
    EXPECT_GT(*l.toArrival, 0.018);
    EXPECT_LT(*l.toArrival, 1.0);
    ws.disconnectOutput();
    EXPECT_EQ(ws.session().outputState(), OutputState::None);
}

TEST(PlayWorkspace, GameSettingsPersist)
{
    {
        PlayWorkspace ws;
        ws.findChild<QSpinBox *>(QStringLiteral("window"))->setValue(7);
        ws.findChild<QSpinBox *>(QStringLiteral("holdOff"))->setValue(400);
        EXPECT_EQ(ws.session().gameOptions().window, 7);
        EXPECT_DOUBLE_EQ(ws.session().gameOptions().holdOff, 0.4);
    }
    PlayWorkspace again;
    EXPECT_EQ(again.findChild<QSpinBox *>(QStringLiteral("window"))->value(), 7);
    EXPECT_EQ(again.session().gameOptions().window, 7);
    EXPECT_DOUBLE_EQ(again.session().gameOptions().holdOff, 0.4);
    EXPECT_EQ(again.keys().burst(), 7);
    // Leave the defaults for the other tests.
    again.findChild<QSpinBox *>(QStringLiteral("window"))->setValue(5);
    again.findChild<QSpinBox *>(QStringLiteral("holdOff"))->setValue(250);
}

TEST(PlayWorkspace, OutputSelectionForAKiosk)
{
    PlayWorkspace ws;
    EXPECT_FALSE(ws.setOutputSelection(QStringLiteral("camera")));
    ASSERT_TRUE(ws.setOutputSelection(QStringLiteral("gesture"), QStringLiteral("/dev/nonexistent-esp32")));
    ws.connectOutput();
    // The port does not exist: the session keeps retrying, the state says why.
    EXPECT_EQ(ws.session().outputState(), OutputState::Reconnecting);
    EXPECT_TRUE(ws.stateText().contains(QLatin1String("nonexistent-esp32"))) << ws.stateText().toStdString();
    ws.disconnectOutput();
    ASSERT_TRUE(ws.setOutputSelection(QStringLiteral("sim")));
}
