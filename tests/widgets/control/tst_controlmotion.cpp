// SPDX-License-Identifier: GPL-3.0-or-later
// What moves the hand and what stops it: a jog moves only its step whatever was sent before, a goal
// outside the soft limits is refused, Esc latches an emergency stop that outlives a reconnect.
#include "control/controlworkspace.h"
#include "control/servopanel.h"

#include "dextra/bus/busworker.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace dextra;

// The reported sequence, with clicks: Extension → torque off → Flexion (nothing moves, and it
// says so) → torque on → "+1" moves one step, and so does an arrow key its step.
TEST(ControlWorkspace, AJogAfterAGoalSentWithTorqueOffMovesOnlyItsStep)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    const int ext = firmwarePositions(0).extension;
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) == ext; }));
    ServoPanel *p = w.servoPanel(0);
    auto *torque = named<QCheckBox>(p, "torque");
    clickOn(torque);
    ASSERT_TRUE(torque->isChecked());
    clickOn(named(p, "extension"));
    EXPECT_NEAR(settled(w, 0), ext, 1);
    clickOn(torque); // off
    clickOn(named(p, "flexion"));
    ASSERT_TRUE(waitFor([&] { return saidIn(messages, QStringLiteral("Torque is off on servo 1")); }));
    EXPECT_NEAR(settled(w, 0), ext, 1); // nothing moved
    clickOn(torque); // on: the goal becomes the present position
    ASSERT_TRUE(waitForTorqueOn(w, 1));
    clickOn(named(p, "jog+1"));
    EXPECT_NEAR(settled(w, 0), ext + 1, 1); // not a full flexion
    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Right); // +10 steps
    EXPECT_NEAR(settled(w, 0), ext + 11, 1);
}

// Seeded random click sequences on the panel (torque, extension, flexion, jogs, arrow keys,
// emergency stop and Resume): no jog moves the lever more than its step.
TEST(ControlWorkspace, RandomClickSequencesNeverJogMoreThanTheStep)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0 && shownPosition(w, 1) > 0; }));
    std::mt19937 rng(1115);
    const char *jogs[] = {"jog-100", "jog-10", "jog-1", "jog+1", "jog+10", "jog+100"};
    const int steps[] = {100, 10, 1, 1, 10, 100};
    for (int op = 0; op < 20; ++op) {
        const int motor = std::uniform_int_distribution<int>(0, 1)(rng);
        ServoPanel *p = w.servoPanel(motor);
        switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
        case 0: clickOn(named(p, "torque")); break;
        case 1: clickOn(named(p, "extension")); break;
        case 2: clickOn(named(p, "flexion")); break;
        case 3:
            w.setFocus();
            QTest::keyClick(&w, Qt::Key_Escape);
            ASSERT_TRUE(waitFor([&] { return named(&w, "resume")->isEnabled(); }));
            clickOn(named(&w, "resume"));
            break;
        default: break;
        }
        const int before = settled(w, motor);
        if (std::uniform_int_distribution<int>(0, 1)(rng) == 0) {
            const int k = std::uniform_int_distribution<int>(0, 5)(rng);
            clickOn(named(p, jogs[k]));
            EXPECT_LE(std::abs(settled(w, motor) - before), steps[k] + 1) << "op " << op << " " << jogs[k];
        } else {
            w.setFocus();
            QTest::keyClick(&w, motor == 0 ? Qt::Key_Up : Qt::Key_Down); // select the motor
            QTest::keyClick(&w, Qt::Key_Left);                          // −10 steps
            EXPECT_LE(std::abs(settled(w, motor) - before), 10 + 1) << "op " << op << " arrow";
        }
    }
}

TEST(ControlWorkspace, RefusedGoalIsShownAndEscapeStops)
{
    ControlWorkspace w;
    MotorCalibration m1 = MotorCalibration::defaultFor(0);
    m1.maxStep = 2300; // flexion (2465) is outside
    w.setCalibrations({m1, MotorCalibration::defaultFor(1)});
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    ServoPanel *p = w.servoPanel(0);
    p->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
    p->findChild<QPushButton *>(QStringLiteral("flexion"))->click();
    const auto said = [&](const char *what) {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QLatin1String(what)))
                return true;
        return false;
    };
    ASSERT_TRUE(waitFor([&] { return said("soft limits"); }));
    // 0.1 s of samples later (the servo answers a goal within 18 ms), it has not moved.
    ASSERT_TRUE(waitForHandTime(w, 0, 0.1));
    EXPECT_EQ(shownPosition(w, 0), firmwarePositions(0).extension);

    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Escape);
    ASSERT_TRUE(waitFor([&] { return said("torque off on every servo"); }));
    // Torque-on is refused until Resume: the check box is disabled, and the bus refuses too.
    EXPECT_FALSE(p->findChild<QCheckBox *>(QStringLiteral("torque"))->isEnabled());
    w.busWorker()->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    ASSERT_TRUE(waitFor([&] { return said("emergency stop is active"); }));
}

TEST(ControlWorkspace, ALatchedEmergencyStopShowsABannerAndDisablesEveryMoveControl)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    auto *banner = named<QLabel>(&w, "emergencyStopBanner");
    ASSERT_TRUE(banner);
    EXPECT_FALSE(banner->isVisible());
    clickOn(named(w.servoPanel(0), "torque"));
    ASSERT_TRUE(waitForTorqueOn(w, 1));

    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Escape);
    EXPECT_TRUE(banner->isVisible());
    EXPECT_TRUE(w.emergencyStopLatched());
    QList<QWidget *> moving;
    for (int m = 0; m < 2; ++m) {
        ServoPanel *p = w.servoPanel(m);
        for (const char *name : {"torque", "extension", "flexion", "goalSlider", "jog-100", "jog-10", "jog-1", "jog+1",
                                 "jog+10", "jog+100"})
            moving << named(p, name);
    }
    for (QPushButton *b : w.findChildren<QPushButton *>())
        if (QStringList{QStringLiteral("Rock"), QStringLiteral("Paper"), QStringLiteral("Scissors")}.contains(b->text()))
            moving << b;
    moving << named(&w, "applyDesign") << named(&w, "runSpeedTest");
    ASSERT_GE(moving.size(), 2 * 10 + 3 + 1 + 1);
    for (QWidget *c : moving) {
        ASSERT_TRUE(c);
        EXPECT_FALSE(c->isEnabled()) << c->objectName().toStdString() << " " << c->metaObject()->className();
    }
    // The arrow keys do not jog either.
    const int before = settled(w, 0);
    QTest::keyClick(&w, Qt::Key_Right);
    EXPECT_EQ(settled(w, 0), before);
    // Resume: the banner goes and the controls come back.
    clickOn(named(&w, "resume"));
    EXPECT_FALSE(banner->isVisible());
    EXPECT_FALSE(w.emergencyStopLatched());
    for (QWidget *c : moving)
        EXPECT_TRUE(c->isEnabled()) << c->objectName().toStdString();
}

TEST(ControlWorkspace, ALatchedEmergencyStopOutlivesAReconnect)
{
    ControlWorkspace w;
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Escape);
    QSignalSpy connection(&w, &ControlWorkspace::connectionChanged);
    w.disconnectFromHand();
    ASSERT_TRUE(connection.wait(3000));
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    EXPECT_TRUE(named(&w, "emergencyStopBanner")->isVisible());
    EXPECT_FALSE(named(w.servoPanel(0), "torque")->isEnabled());
    // The bus refuses too, not just the window.
    w.busWorker()->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    ASSERT_TRUE(waitFor([&] { return saidIn(messages, QStringLiteral("emergency stop is active")); }));
}
