// SPDX-License-Identifier: GPL-3.0-or-later
// The Control workspace connecting to the simulated hand: live positions and a first drive with
// torque, flexion and the arrow keys, a scan across baud rates, an overheated servo named.
#include "control/controlworkspace.h"
#include "control/servopanel.h"
#include "recording/recordingplot.h"

#include "dextra/bus/busworker.h"
#include "dextra/sim/simhand.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

TEST(ControlWorkspace, ConnectsToTheSimulatedHandAndDrivesIt)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    EXPECT_TRUE(w.isConnected());
    const int ext = firmwarePositions(0).extension;
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) == ext; })) << shownPosition(w, 0);

    // Torque on, then flexion with the panel's button: the finger ends on the palm.
    ServoPanel *p = w.servoPanel(0);
    p->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
    ASSERT_TRUE(waitForTorqueOn(w, 1));
    p->findChild<QPushButton *>(QStringLiteral("flexion"))->click();
    // It stalls on the palm short of the flexion goal.
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > ext + 150; })) << shownPosition(w, 0);
    EXPECT_FALSE(w.plotData(0).isEmpty());
    if (const QByteArray shot = qgetenv("DEXTRA_SCREENSHOT"); !shot.isEmpty()) {
        waitForHandTime(w, 0, 0.2); // the plot shows the stall on the palm
        w.grab().save(QString::fromLocal8Bit(shot));
    }

    // Arrow keys jog the selected motor.
    p->findChild<QPushButton *>(QStringLiteral("extension"))->click();
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - ext) <= 1; }));
    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Right); // +10 steps
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 10)) <= 1; })) << shownPosition(w, 0);
}

TEST(ControlWorkspace, ScanAcrossBaudRatesFindsAServoSetToAnotherRate)
{
    // The workspace remembers the baud it ends at; the tests after this one expect 1 Mbaud.
    struct ForgetBaud { ~ForgetBaud() { QSettings().remove(QStringLiteral("control/baud")); } } forget;
    SimControl sim;
    ControlWorkspace &w = sim.w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    BusWorker *worker = w.busWorker();
    QSignalSpy found(worker, &BusWorker::servosFound);
    // The scan after connecting: it may be over before the spy exists (a spy counts only what
    // comes after it), and the servos it found enable recording.
    auto *record = w.findChild<QPushButton *>(QStringLiteral("record"));
    ASSERT_TRUE(record);
    ASSERT_TRUE(waitFor([&] { return record->isEnabled(); }, 30000));
    // Both servos go to 115200 baud (register 6 = 4), as a servo fresh from another tool may be.
    onSimHand(sim, [](sim::SimulatedHand &hand) {
        for (int motor = 0; motor < 2; ++motor)
            hand.servo(motor).write(6, QByteArray(1, 4), hand.now());
    });

    auto *scan = w.findChild<QPushButton *>(QStringLiteral("scan"));
    auto *allBauds = w.findChild<QCheckBox *>(QStringLiteral("scanAllBauds"));
    auto *baud = w.findChild<QComboBox *>(QStringLiteral("baud"));
    ASSERT_TRUE(scan && allBauds && baud);
    EXPECT_EQ(baud->currentData().toInt(), 1000000);
    found.clear();
    QTest::mouseClick(scan, Qt::LeftButton);
    ASSERT_TRUE(found.wait(5000));
    EXPECT_TRUE(found.last().at(0).value<QList<ServoInfo>>().isEmpty()); // deaf at 1 Mbaud

    QTest::mouseClick(allBauds, Qt::LeftButton);
    ASSERT_TRUE(allBauds->isChecked());
    found.clear();
    QTest::mouseClick(scan, Qt::LeftButton);
    ASSERT_TRUE(found.wait(20000)); // eight rates × 254 IDs
    const auto servos = found.last().at(0).value<QList<ServoInfo>>();
    ASSERT_EQ(servos.size(), 2);
    for (const ServoInfo &s : servos)
        EXPECT_EQ(s.baud, 115200) << s.id;
    EXPECT_EQ(baud->currentData().toInt(), 115200); // the line stays at the rate they answer at
    // And the hand works at it: polling resumes and the panels show live positions.
    const qsizetype before = w.plotData(0).size();
    ASSERT_TRUE(waitFor([&] { return w.plotData(0).size() > before + 50; }));
    EXPECT_TRUE(w.servoPanel(1)->isEnabled());
}

TEST(ControlWorkspace, ThePanelNamesAnOverheatedServoAndItsStatusBits)
{
    SimControl sim;
    ControlWorkspace &w = sim.w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 1) > 0; }));
    auto *temperature = named<QLabel>(w.servoPanel(1), "temperature");
    auto *status = named<QLabel>(w.servoPanel(1), "servoStatus");
    ASSERT_TRUE(temperature && status);
    EXPECT_FALSE(temperature->text().contains(QStringLiteral("70 °C")));
    EXPECT_EQ(status->text(), QStringLiteral("OK"));
    onSimHand(sim, [](sim::SimulatedHand &hand) { hand.servo(1).setTemperature(64); });
    ASSERT_TRUE(waitFor([&] { return temperature->text().contains(QStringLiteral("hot")); })) << temperature->text().toStdString();
    EXPECT_TRUE(temperature->styleSheet().contains(QStringLiteral("#e65100")));
    onSimHand(sim, [](sim::SimulatedHand &hand) { hand.servo(1).setTemperature(76); });
    ASSERT_TRUE(waitFor([&] { return status->text().contains(QStringLiteral("overheat")); })) << status->text().toStdString();
    EXPECT_TRUE(temperature->text().contains(QStringLiteral("over 70 °C")));
    EXPECT_TRUE(temperature->styleSheet().contains(QStringLiteral("#c62828")));
    EXPECT_TRUE(status->styleSheet().contains(QStringLiteral("#c62828")));
    // Motor 1 is fine.
    EXPECT_EQ(named<QLabel>(w.servoPanel(0), "servoStatus")->text(), QStringLiteral("OK"));
}
