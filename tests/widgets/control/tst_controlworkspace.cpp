// SPDX-License-Identifier: GPL-3.0-or-later
// The Control workspace against the simulated hand (real time, bus in its own thread).
#include "control/backuppanel.h"
#include "control/busmonitorpanel.h"
#include "control/controlworkspace.h"
#include "control/calibrationpanel.h"
#include "control/healthpanel.h"
#include "control/controltablepanel.h"
#include "control/servopanel.h"
#include "control/speedtestpanel.h"
#include "recording/recordingplot.h"

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/busworker.h"
#include "dextra/bus/handconnection.h"
#include "dextra/sim/simhand.h"
#include "clickon.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace dextra;

namespace {

int shownPosition(ControlWorkspace &w, int motor)
{
    return w.servoPanel(motor)->lastPosition();
}

} // namespace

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
    QTest::qWait(50);
    p->findChild<QPushButton *>(QStringLiteral("flexion"))->click();
    // It stalls on the palm short of the flexion goal.
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > ext + 150; })) << shownPosition(w, 0);
    EXPECT_FALSE(w.plotData(0).isEmpty());
    if (const QByteArray shot = qgetenv("DEXTRA_SCREENSHOT"); !shot.isEmpty()) {
        QTest::qWait(200); // let the plot catch up
        w.grab().save(QString::fromLocal8Bit(shot));
    }

    // Arrow keys jog the selected motor.
    p->findChild<QPushButton *>(QStringLiteral("extension"))->click();
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - ext) <= 1; }));
    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Right); // +10 steps
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 10)) <= 1; })) << shownPosition(w, 0);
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
    QTest::qWait(100);
    EXPECT_EQ(shownPosition(w, 0), firmwarePositions(0).extension); // it did not move

    w.setFocus();
    QTest::keyClick(&w, Qt::Key_Escape);
    ASSERT_TRUE(waitFor([&] { return said("torque off on every servo"); }));
    // Torque-on is refused until Resume: the check box is disabled, and the bus refuses too.
    EXPECT_FALSE(p->findChild<QCheckBox *>(QStringLiteral("torque"))->isEnabled());
    w.busWorker()->submit(BusPriority::Safety, [](BusSession &s) { s.setTorque(1, true); });
    ASSERT_TRUE(waitFor([&] { return said("emergency stop is active"); }));
}

TEST(ControlWorkspace, RecordsACsvWithCommandMarkers)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.csv"));
    {
        ControlWorkspace w;
        w.setRecordPathProvider([path] { return path; });
        w.show();
        ASSERT_TRUE(connectToSim(w));
        ASSERT_TRUE(waitFor([&] { return shownPosition(w, 1) > 0; }));
        w.findChild<QPushButton *>(QStringLiteral("record"))->click();
        QTest::qWait(100);
        w.servoPanel(1)->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
        w.rock();
        QTest::qWait(300);
        w.findChild<QPushButton *>(QStringLiteral("record"))->click(); // stop
        QTest::qWait(100);
    } // destruction disconnects and switches torque off
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray all = f.readAll();
    EXPECT_TRUE(all.contains("goal 1 2465; goal 2 1672"));
    EXPECT_TRUE(all.contains("id1_voltage"));
    EXPECT_TRUE(all.endsWith('\n'));
}

TEST(ControlWorkspace, RecordThenStopLeavesNoGhostTrace)
{
    // Stop restarts polling with a new logger whose clock starts at 0, while the old logger's
    // last rows are still on their way: they once landed seconds in the future and the plot
    // drew a flat line across the whole window back to them.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ghost.csv"));
    ControlWorkspace w;
    w.setRecordPathProvider([path] { return path; });
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return w.plotData(0).size() > 100; }));
    auto *record = w.findChild<QPushButton *>(QStringLiteral("record"));
    auto *plot = w.findChild<RecordingPlot *>(QStringLiteral("livePlot"));
    ASSERT_TRUE(record && plot);
    for (int round = 0; round < 3; ++round) {
        QTest::mouseClick(record, Qt::LeftButton); // record
        QTest::qWait(300);
        QTest::mouseClick(record, Qt::LeftButton); // stop
        QTest::qWait(300);
    }
    // No more rows after this: the plot's next refresh shows the newest of them.
    w.disconnectFromHand();
    const auto newest = [&] {
        double t = -HUGE_VAL;
        for (int motor = 0; motor < 2; ++motor)
            if (const QList<QPointF> trace = w.plotData(motor); !trace.isEmpty())
                t = std::max(t, trace.last().x());
        return t;
    };
    ASSERT_TRUE(waitFor([&] { return plot->viewEnd() == newest(); }));
    EXPECT_TRUE(plot->isFollowing());
    // The newest 5 s (all of it while there is less).
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), std::min(5.0, plot->dataEnd() - plot->dataStart()), 1e-9);
    for (int motor = 0; motor < 2; ++motor) {
        const QList<QPointF> trace = w.plotData(motor);
        ASSERT_GT(trace.size(), 100);
        for (qsizetype i = 1; i < trace.size(); ++i)
            ASSERT_GE(trace[i].x(), trace[i - 1].x()) << "motor " << motor + 1 << ", point " << i;
        // Every point the plot holds lies at or before the shown window's end (now).
        const RecordingPlot::Series &shown = plot->series()[std::size_t(motor)];
        ASSERT_FALSE(shown.time.empty());
        for (double t : shown.time)
            EXPECT_LE(t, plot->viewEnd());
    }
}

// The live plot is the Recordings workspace's plot: wheel, drag and box zoom stop it following
// the newest samples, the pointer reads both motors, a double-click follows again.
TEST(ControlWorkspace, LivePlotZoomsPansAndBoxZoomsThenFollowsAgain)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    auto *plot = w.findChild<RecordingPlot *>(QStringLiteral("livePlot"));
    ASSERT_NE(plot, nullptr);
    ASSERT_TRUE(plot->isVisible());
    // More than the 5 s window, so the plot scrolls.
    ASSERT_TRUE(waitFor([&] { return plot->isFollowing() && plot->viewStart() > plot->dataStart(); }, 30000));
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), 5.0, 1e-9);
    const QPoint centre = plot->rect().center();

    QWheelEvent in(QPointF(centre), QPointF(plot->mapToGlobal(centre)), QPoint(), QPoint(0, 240), Qt::NoButton,
                   Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot, &in); // two notches in
    EXPECT_FALSE(plot->isFollowing());
    const double t0 = plot->viewStart(), t1 = plot->viewEnd();
    EXPECT_NEAR(t1 - t0, 5.0 * 0.64, 0.01);
    const double end = plot->dataEnd();
    ASSERT_TRUE(waitFor([&] { return plot->dataEnd() > end + 0.2; })); // samples keep coming…
    QTest::qWait(100);                                                  // …and frames are drawn
    EXPECT_EQ(plot->viewStart(), t0); // but the view stays where the user put it
    EXPECT_EQ(plot->viewEnd(), t1);

    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseMove(plot, centre + QPoint(100, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, centre + QPoint(100, 0));
    EXPECT_LT(plot->viewStart(), t0); // dragging right shows earlier times
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), t1 - t0, 1e-9);

    const double span = plot->viewEnd() - plot->viewStart();
    QTest::mousePress(plot, Qt::LeftButton, Qt::ShiftModifier, centre - QPoint(50, 0));
    QTest::mouseMove(plot, centre + QPoint(50, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(50, 0));
    EXPECT_LT(plot->viewEnd() - plot->viewStart(), span / 3);
    EXPECT_FALSE(plot->isFollowing());

    QTest::mouseMove(plot, centre);
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("Motor 1"))) << plot->readout().toStdString();
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("Motor 2"))) << plot->readout().toStdString();

    QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, centre);
    EXPECT_TRUE(plot->isFollowing());
    const double followed = plot->dataEnd();
    ASSERT_TRUE(waitFor([&] { return plot->viewEnd() > followed; })); // moving with the samples again
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), 5.0, 1e-9);
}

TEST(ControlWorkspace, SpeedTestTabRunsAndExports)
{
    ControlWorkspace w;
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    SpeedTestPanel *panel = w.speedTestPanel();
    panel->findChild<QSpinBox *>()->setValue(1);
    QPushButton *run = panel->findChild<QPushButton *>(QStringLiteral("runSpeedTest"));
    ASSERT_TRUE(run->isEnabled());
    run->click();
    ASSERT_TRUE(waitFor([&] { return !panel->result().trials.empty(); }, 10000));
    const SpeedTestResult &r = panel->result();
    if (const QByteArray shot = qgetenv("DEXTRA_SCREENSHOT"); !shot.isEmpty()) {
        w.findChild<QTabWidget *>()->setCurrentWidget(panel);
        QTest::qWait(100);
        w.grab().save(QString::fromLocal8Bit(shot));
    }
    EXPECT_TRUE(r.hasFlex);
    EXPECT_NEAR(r.latency.mean, 0.018, 0.003); // real time: a loaded machine adds jitter
    EXPECT_NEAR(r.flexion.mean, 0.054, 0.006);
    const QByteArray text = speedTestTable(r, outlierRuleText(r.timingResolution));
    EXPECT_TRUE(text.contains("trial,latency_ms"));
    EXPECT_TRUE(text.contains("\nmean,"));
    EXPECT_FALSE(text.contains("nan"));
}

TEST(ControlWorkspace, SpeedTestPanelShowsTheOutliersAndLeavesThemOutOfTheSummary)
{
    SpeedTestResult r;
    for (int i = 0; i < 6; ++i) {
        TrialTimings t;
        t.latency = 0.018 + 0.0001 * i;
        t.extensionLatency = 0.018;
        t.motorFlexion = 0.062;
        t.motorExtension = 0.110;
        r.trials.push_back(t);
    }
    r.trials[2].latency = 0.116;
    r.trials[2].motorFlexion = 0; // not timed
    r.timingResolution = 0.001;
    ASSERT_EQ(flagOutliers(r.trials, r.timingResolution), 1);
    summarise(r);
    SpeedTestPanel panel;
    panel.resize(1000, 600);
    panel.show();
    panel.showResult(r);
    QTableWidget *trials = panel.trialsTable();
    ASSERT_EQ(trials->rowCount(), 6);
    EXPECT_TRUE(trials->item(2, 4)->text().contains(QStringLiteral("motor flexion not timed"))) << trials->item(2, 4)->text().toStdString();
    EXPECT_EQ(trials->item(2, 2)->text(), QStringLiteral("—")); // no made-up 0.0 ms
    EXPECT_EQ(trials->item(1, 4)->text(), QStringLiteral("—"));
    EXPECT_NE(trials->item(2, 0)->foreground().color(), trials->item(1, 0)->foreground().color());
    auto *excluded = panel.findChild<QLabel *>(QStringLiteral("speedTestExcluded"));
    ASSERT_TRUE(excluded);
    EXPECT_TRUE(excluded->text().startsWith(QStringLiteral("1 of 6"))) << excluded->text().toStdString();
    // The summary is over the five included trials.
    EXPECT_NEAR(r.latency.mean, 0.01826, 1e-5);
    const QByteArray csv = speedTestTable(r, outlierRuleText(r.timingResolution));
    EXPECT_TRUE(csv.contains("# outliers: 1 of 6 trials excluded")) << csv.toStdString();
    EXPECT_TRUE(csv.contains("motor_extension_ms,excluded,excluded_reason\n"));
    EXPECT_TRUE(csv.contains("\n3,116.000,18.000,,,,,110.000,1,\"motor flexion not timed")) << csv.toStdString();
    EXPECT_TRUE(csv.contains("\nmean,18.260,")) << csv.toStdString();
    EXPECT_FALSE(csv.contains("nan"));
}

TEST(ControlWorkspace, ControlTableReadsAndWritesEepromWithReadBack)
{
    ControlWorkspace w;
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    ControlTablePanel *panel = w.controlTablePanel();
    QTableWidget *table = panel->table();
    const auto valueOf = [table](const char *name) -> QTableWidgetItem * {
        for (int row = 0; row < table->rowCount(); ++row)
            if (table->item(row, 1)->text() == QLatin1String(name))
                return table->item(row, 5);
        return nullptr;
    };
    panel->findChild<QPushButton *>()->click(); // "Read all"
    // Reads come back in address order: wait for the last one.
    ASSERT_TRUE(waitFor([&] { return valueOf("present_current")->text() != QStringLiteral("—"); }));
    EXPECT_EQ(valueOf("model_high")->text(), QStringLiteral("25"));
    EXPECT_EQ(valueOf("firmware_minor")->text(), QStringLiteral("20"));
    EXPECT_EQ(valueOf("lock")->text(), QStringLiteral("1"));
    // Edit an EEPROM register: written unlocked, locked again, and read back.
    valueOf("return_delay")->setText(QStringLiteral("4"));
    ASSERT_TRUE(waitFor([&] { return valueOf("return_delay")->text() == QLatin1String("4"); }));
    // An out-of-range value is refused with the register's range.
    valueOf("max_angle_limit")->setText(QStringLiteral("9000"));
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("max_angle_limit (11): 9000 outside 1…4095")))
                return true;
        return false;
    }));
    EXPECT_FALSE(valueOf("present_position")->flags() & Qt::ItemIsEditable);
}

TEST(ControlWorkspace, CalibrationTabBuildsCalibrationsAndAppliesTheDesign)
{
    ControlWorkspace w;
    w.show();
    QSignalSpy calibrated(&w, &ControlWorkspace::calibrationsChanged);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    const int ext = firmwarePositions(0).extension;
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) == ext; }));
    CalibrationPanel *cal = w.calibrationPanel();
    cal->findChild<QPushButton *>(QStringLiteral("recordExtension1"))->click();
    ServoPanel *p = w.servoPanel(0);
    p->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
    p->jog(150);
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 150)) <= 1; }));
    QTest::qWait(50);
    cal->findChild<QPushButton *>(QStringLiteral("recordFlexion1"))->click();
    cal->findChild<QPushButton *>(QStringLiteral("build1"))->click();
    ASSERT_EQ(calibrated.size(), 1);
    const auto c = calibrated.at(0).at(0).value<QList<MotorCalibration>>();
    EXPECT_EQ(c[0].direction, 1);
    EXPECT_EQ(c[0].stepRef, ext);
    EXPECT_NEAR(c[0].minStep, ext - 20, 1);
    EXPECT_NEAR(c[0].maxStep, ext + 170, 1);
    // The new limits hold at once: a jog past them is refused.
    p->jog(400);
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("soft limits")))
                return true;
        return false;
    }));
    // Apply design: a stroke that fits motor 1's recorded travel (motor 2 keeps its default).
    Stroke s;
    s.feasible = true;
    s.thetaA0 = c[0].thetaRef + 10 * kRadPerStep;
    s.deltaThetaA = 40 * kRadPerStep; // + the default 0.15 rad over-flex (98 steps) stays inside
    w.setDesignStroke(s);
    cal->findChild<QPushButton *>(QStringLiteral("applyDesign"))->click();
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 10)) <= 1; })) << shownPosition(w, 0);
    EXPECT_EQ(p->flexionStep(), c[0].thetaToStep(s.thetaA0 + s.deltaThetaA + 0.15));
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

TEST(ControlWorkspace, FitsAnOrdinaryWindowWithoutScrollingSideways)
{
    // Every tab's page counts towards the minimum width: one unwrapped note once made it
    // 1429 px, wider than the default window.
    ControlWorkspace w;
    w.show();
    EXPECT_LE(w.minimumSizeHint().width(), 1200);
}

TEST(ControlWorkspace, TheTabAndTheBusMonitorLastSetWithTheMouseComeBack)
{
    // The other tests of this process start from the defaults again.
    const auto forget = qScopeGuard([] {
        QSettings().remove(QStringLiteral("control/tab"));
        QSettings().remove(QStringLiteral("control/monitorOn"));
    });
    {
        ControlWorkspace w;
        w.show();
        auto *tabs = w.findChild<QTabWidget *>();
        ASSERT_TRUE(tabs);
        EXPECT_EQ(tabs->currentIndex(), 0) << "Live, the first time";
        ASSERT_NO_FATAL_FAILURE(clickTab(w.busMonitorPanel()));
        auto *on = child<QCheckBox>(w.busMonitorPanel(), "monitorOn");
        ASSERT_TRUE(on && !on->isChecked()) << "off, the first time";
        click(on);
        ASSERT_TRUE(on->isChecked());
        ASSERT_NO_FATAL_FAILURE(clickTab(w.healthPanel()));
    }
    ControlWorkspace again;
    again.show();
    EXPECT_EQ(again.findChild<QTabWidget *>()->currentWidget(), again.healthPanel());
    EXPECT_TRUE(child<QCheckBox>(again.busMonitorPanel(), "monitorOn")->isChecked());
    EXPECT_TRUE(child(again.busMonitorPanel(), "capture")->isEnabled()) << "the monitor records again";
    // A name the app no longer knows (a settings file from another version) opens Live.
    QSettings().setValue(QStringLiteral("control/tab"), QStringLiteral("no-such-tab"));
    ControlWorkspace other;
    EXPECT_EQ(other.findChild<QTabWidget *>()->currentIndex(), 0);
}

TEST(ControlWorkspace, ABaudChangeInTheControlTableTakesTheLinkAlong)
{
    struct ForgetBaud { ~ForgetBaud() { QSettings().remove(QStringLiteral("control/baud")); } } forget;
    ControlWorkspace w;
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    QTableWidget *table = w.controlTablePanel()->table();
    QTableWidgetItem *baudItem = nullptr;
    for (int row = 0; row < table->rowCount(); ++row)
        if (table->item(row, 1)->text() == QLatin1String("baud_rate"))
            baudItem = table->item(row, 5);
    ASSERT_TRUE(baudItem);
    baudItem->setText(QStringLiteral("4")); // servo 1 (the table's servo) to 115200
    auto *baud = w.findChild<QComboBox *>(QStringLiteral("baud"));
    ASSERT_TRUE(waitFor([&] { return baud->currentData().toInt() == 115200; }));
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("Servo 1 now talks at 115200 baud")))
                return true;
        return false;
    }));
    EXPECT_TRUE(waitFor([&] { return baudItem->text() == QLatin1String("4"); })); // read back at the new rate
}

namespace {

template<typename T = QWidget>
T *named(QWidget *parent, const char *name)
{
    T *found = parent->findChild<T *>(QLatin1String(name));
    EXPECT_TRUE(found) << "no " << name << " in " << parent->objectName().toStdString();
    return found;
}

/// A real click; check boxes on their indicator.
void clickOn(QWidget *w)
{
    ASSERT_TRUE(w);
    ASSERT_TRUE(w->isEnabled()) << w->objectName().toStdString();
    const QPoint at = qobject_cast<QCheckBox *>(w) ? QPoint(8, w->height() / 2) : w->rect().center();
    QTest::mouseClick(w, Qt::LeftButton, {}, at);
}

/// Waits until the motor's shown position has not changed for 400 ms, longer than a stall
/// takes to back off (the guard's palm hold: 0.3 s), at most 4 s.
int settled(ControlWorkspace &w, int motor)
{
    int previous = -2;
    int still = 0;
    for (int i = 0; i < 40 && still < 4; ++i) {
        QTest::qWait(100);
        const int p = shownPosition(w, motor);
        still = p >= 0 && p == previous ? still + 1 : 0;
        previous = p;
    }
    return shownPosition(w, motor);
}

bool saidIn(const QSignalSpy &messages, const QString &what)
{
    for (const auto &m : messages)
        if (m.at(0).toString().contains(what))
            return true;
    return false;
}

} // namespace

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
    QTest::qWait(100);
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
    QTest::qWait(100);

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

TEST(ControlWorkspace, AnOffsetEditInTheControlTableCarriesTheCalibrationAndModeChangesAreRefused)
{
    ControlWorkspace w;
    w.show();
    QList<MotorCalibration> limits{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    limits[0].minStep = 1800;
    limits[0].maxStep = 2900;
    limits[1].minStep = 1200;
    limits[1].maxStep = 2300;
    w.setCalibrations(limits);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    QSignalSpy carried(&w, &ControlWorkspace::calibrationsChanged);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    QTableWidget *table = w.controlTablePanel()->table();
    for (QWidget *p = w.controlTablePanel(); p; p = p->parentWidget())
        if (auto *tabs = qobject_cast<QTabWidget *>(p))
            tabs->setCurrentWidget(w.controlTablePanel());
    QApplication::setActiveWindow(&w);
    const auto edit = [table](const char *name, const QString &value) {
        for (int row = 0; row < table->rowCount(); ++row) {
            if (table->item(row, 1)->text() != QLatin1String(name))
                continue;
            QTableWidgetItem *item = table->item(row, 5);
            table->scrollToItem(item);
            const QPoint at = table->visualItemRect(item).center();
            QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, at);
            QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, at);
            QWidget *editor = QApplication::focusWidget();
            ASSERT_TRUE(editor && editor != table && editor != table->viewport()) << "no cell editor for " << name;
            QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(editor, value);
            QTest::keyClick(editor, Qt::Key_Return);
            return;
        }
        FAIL() << name;
    };
    const auto said = [&](const QString &text) {
        return waitFor([&] {
            for (const auto &m : messages)
                if (m.at(0).toString().contains(text))
                    return true;
            return false;
        });
    };
    // The audit's repro: offset −1500 would put the limits 1800…2900 off the encoder: refused.
    edit("position_offset", QStringLiteral("-1500"));
    EXPECT_TRUE(said(QStringLiteral("would move its soft limits to 3300…4400")));
    // −300 fits: the limits move with the offset, and the design file hears of it.
    edit("position_offset", QStringLiteral("-300"));
    ASSERT_TRUE(waitFor([&] { return !carried.isEmpty(); }));
    const auto now = carried.last().at(0).value<QList<MotorCalibration>>();
    ASSERT_EQ(now.size(), 2);
    EXPECT_EQ(now[0].minStep, 2100);
    EXPECT_EQ(now[0].maxStep, 3200);
    EXPECT_EQ(now[1], limits[1]);
    EXPECT_TRUE(said(QStringLiteral("its calibration moved with it: soft limits 2100…3200")));
    // Wheel mode would make the limits meaningless.
    edit("operating_mode", QStringLiteral("1"));
    EXPECT_TRUE(said(QStringLiteral("operating_mode (33) = 1 for servo 1 refused")));
}

TEST(ControlWorkspace, TheBusMonitorShowsFilteredFramesCapturesAndSendsThroughTheGuard)
{
    QTemporaryDir dir;
    const QString capture = dir.filePath(QStringLiteral("bus.capture"));
    ControlWorkspace w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }, 5000)); // the logger polls
    BusMonitorPanel *panel = w.busMonitorPanel();
    ASSERT_TRUE(panel);
    w.findChild<QTabWidget *>()->setCurrentWidget(panel);
    panel->setCapturePathProvider([capture] { return capture; });
    auto *view = panel->findChild<QTableView *>(QStringLiteral("frames"));
    ASSERT_TRUE(view && view->model());
    const QAbstractItemModel *table = view->model();
    const auto cell = [table](int row, int column) { return table->index(row, column).data().toString(); };
    EXPECT_EQ(table->rowCount(), 0);
    click(child(panel, "monitorOn"));
    ASSERT_TRUE(waitFor([&] { return table->rowCount() > 20; }, 5000));
    // The logger's sync reads and the servos' replies, each named with its sender.
    EXPECT_EQ(cell(0, 8), QStringLiteral("logger"));
    bool syncRead = false, reply = false;
    for (int r = 0; r < table->rowCount(); ++r) {
        syncRead = syncRead || cell(r, 3) == QStringLiteral("SYNC_READ");
        reply = reply || (cell(r, 1) == QStringLiteral("←") && cell(r, 6) == QStringLiteral("ok")
                          && !cell(r, 7).isEmpty());
    }
    EXPECT_TRUE(syncRead && reply);

    // Pause freezes the view.
    click(child(panel, "pause"));
    QTest::qWait(150);
    const int frozen = table->rowCount();
    QTest::qWait(300);
    EXPECT_EQ(table->rowCount(), frozen);
    click(child(panel, "pause"));

    // The ID filter: only servo 2's replies from now on (the sync reads go to 0xFE).
    auto *id = child<QSpinBox>(panel, "filterId");
    id->setValue(2);
    const int before = table->rowCount();
    ASSERT_TRUE(waitFor([&] { return table->rowCount() > before + 5; }, 5000));
    for (int r = before; r < table->rowCount(); ++r)
        EXPECT_EQ(cell(r, 2), QStringLiteral("2"));
    id->setValue(-1);

    // Capture, then the packet builder: a PING goes out and is named; a goal past the soft
    // limits is refused by the bus and never shows as a frame.
    click(child(panel, "capture"));
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    auto *instruction = child<QComboBox>(panel, "builderInstruction");
    instruction->setCurrentIndex(instruction->findText(QStringLiteral("PING")));
    click(child(panel, "builderSend"));
    ASSERT_TRUE(waitFor([&] {
        for (int r = 0; r < table->rowCount(); ++r)
            if (cell(r, 3) == QStringLiteral("PING") && cell(r, 8) == QStringLiteral("packet builder"))
                return true;
        return false;
    }, 5000));
    instruction->setCurrentIndex(instruction->findText(QStringLiteral("WRITE")));
    child<QSpinBox>(panel, "builderAddress")->setValue(sts::RegGoalPosition);
    child<QLineEdit>(panel, "builderData")->setText(QStringLiteral("88 13")); // 5000: past the encoder range, motor 1's limits
    click(child(panel, "builderSend"));
    ASSERT_TRUE(waitFor([&] {
        for (const QList<QVariant> &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("soft limits")))
                return true;
        return false;
    }, 5000));
    QTest::qWait(200);
    for (int r = 0; r < table->rowCount(); ++r)
        EXPECT_FALSE(cell(r, 5).contains(QStringLiteral("2A 88 13"))) << r;
    click(child(panel, "capture")); // stop
    QFile f(capture);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_TRUE(text.startsWith(kCaptureHeader));
    EXPECT_TRUE(text.contains(" packet_builder FF FF 01 02 01 FB")) << text.left(400).toStdString();
    EXPECT_FALSE(text.contains("2A 88 13"));
}

namespace {

/// A register of a servo on the workspace's bus, read or written there (blocking, for tests).
std::optional<int> busRegister(ControlWorkspace &w, int id, const char *name, std::optional<int> write = std::nullopt)
{
    auto value = std::make_shared<std::optional<int>>();
    const sts::Register *reg = sts::findRegister(QString::fromLatin1(name));
    EXPECT_TRUE(reg) << name;
    EXPECT_TRUE(w.handConnection()->call(BusPriority::Wizard, [=](BusSession &worker) {
        (void)worker.transact([&](BusController &bus) -> Status {
            if (write)
                if (Status s = bus.writeRegister(id, *reg, *write); !s)
                    return s;
            auto v = bus.readRegister(id, *reg);
            if (v)
                *value = *v;
            return Ok{};
        });
    }, 10));
    return *value;
}

/// Clicks a button of the modal dialog named `dialogName` as soon as it is open.
void answerDialogLater(const char *dialogName, QMessageBox::StandardButton answer)
{
    QTimer::singleShot(0, [name = QString::fromLatin1(dialogName), answer] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        ASSERT_TRUE(box);
        ASSERT_EQ(box->objectName(), name);
        QTest::mouseClick(box->button(answer), Qt::LeftButton);
    });
}

} // namespace

TEST(ControlWorkspace, TheBackupTabBacksUpComparesWithTheServosAndRestoresTheTickedRows)
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("servos.backup.json"));
    ControlWorkspace w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    BackupPanel *panel = w.backupPanel();
    ASSERT_TRUE(panel);
    w.findChild<QTabWidget *>()->setCurrentWidget(panel);
    panel->setPathProviders([file] { return file; }, [file] { return file; });
    auto *result = child<QLabel>(panel, "backupResult");
    QTableWidget *table = panel->table();

    click(child(panel, "backUp"));
    ASSERT_TRUE(waitFor([&] { return result->text().startsWith(QStringLiteral("Backed up servos 1, 2")); }, 10000))
        << result->text().toStdString();
    ASSERT_TRUE(QFile::exists(file));
    ASSERT_TRUE(panel->backup());

    // Two registers change on the servos; the comparison lists both, ticked.
    ASSERT_EQ(busRegister(w, 1, "max_temperature", 60), 60);
    ASSERT_EQ(busRegister(w, 2, "return_delay", 9), 9);
    click(child(panel, "compareLive"));
    ASSERT_TRUE(waitFor([&] { return table->rowCount() == 2; }, 10000)) << result->text().toStdString();
    EXPECT_EQ(table->item(0, BackupPanel::ColRegister)->text(), QStringLiteral("max_temperature"));
    EXPECT_EQ(table->item(0, BackupPanel::ColBackup)->text(), QStringLiteral("70"));
    EXPECT_EQ(table->item(0, BackupPanel::ColOther)->text(), QStringLiteral("60"));
    EXPECT_EQ(table->item(1, BackupPanel::ColServo)->text(), QStringLiteral("2"));
    EXPECT_EQ(table->item(0, BackupPanel::ColServo)->checkState(), Qt::Checked);

    // Untick servo 2's row with the keyboard, then restore: a Cancel writes nothing, Yes the ticked row.
    const QRect second = table->visualItemRect(table->item(1, BackupPanel::ColServo));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, second.center() + QPoint(second.width() / 4, 0));
    QTest::keyClick(table, Qt::Key_Space);
    ASSERT_EQ(table->item(1, BackupPanel::ColServo)->checkState(), Qt::Unchecked);
    answerDialogLater("restoreConfirm", QMessageBox::Cancel);
    click(child(panel, "restoreSelected"));
    QTest::qWait(200);
    EXPECT_EQ(busRegister(w, 1, "max_temperature"), 60);
    answerDialogLater("restoreConfirm", QMessageBox::Yes);
    click(child(panel, "restoreSelected"));
    ASSERT_TRUE(waitFor([&] { return result->text().startsWith(QStringLiteral("Registers restored: 1 ")); }, 10000))
        << result->text().toStdString();
    EXPECT_TRUE(result->text().contains(QStringLiteral("max_temperature 60→70 (servo 1)"))) << result->text().toStdString();
    EXPECT_TRUE(result->text().contains(QStringLiteral("EEPROM locked")));
    auto *progress = child<QProgressBar>(panel, "restoreProgress");
    EXPECT_EQ(progress->value(), progress->maximum());
    // The comparison after it: only the unticked row is left.
    ASSERT_TRUE(waitFor([&] { return table->rowCount() == 1; }, 10000));
    EXPECT_EQ(table->item(0, BackupPanel::ColRegister)->text(), QStringLiteral("return_delay"));
    EXPECT_EQ(busRegister(w, 1, "max_temperature"), 70);
    EXPECT_EQ(busRegister(w, 2, "return_delay"), 9);
    EXPECT_EQ(busRegister(w, 1, "lock"), 1);

    // A damaged file is refused with its field, and the loaded backup stays.
    QFile damaged(dir.filePath(QStringLiteral("damaged.json")));
    ASSERT_TRUE(damaged.open(QIODevice::WriteOnly));
    damaged.write(R"({"format":"dextra-servo-backup","version":3})");
    damaged.close();
    panel->setPathProviders([file] { return file; }, [&damaged] { return damaged.fileName(); });
    click(child(panel, "compareFile"));
    EXPECT_TRUE(result->text().contains(QStringLiteral("version: 3"))) << result->text().toStdString();
    EXPECT_EQ(table->rowCount(), 1);
}
