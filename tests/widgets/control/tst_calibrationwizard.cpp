// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration wizard of the Control workspace, driven page by page with real clicks and
// keys against the simulated hand (real time, the bus in its own thread).
#include "control/calibrationwizard.h"
#include "control/controlworkspace.h"
#include "control/servopanel.h"
#include "design/designmodel.h"
#include "shell/handworkspaces.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"

#include "dextra/bus/busworker.h"
#include "dextra/bus/calibration.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/bus/controltable.h"
#include "dextra/sim/simhand.h"
#include "clickon.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTabWidget>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <map>

using namespace dextra;

namespace {

/// How long a wizard step may take to show its result, ms: only reached when something is
/// broken (ASan, a loaded machine).
constexpr int kStepWait = 20000;

QAbstractButton *nextButton(CalibrationWizard *wiz)
{
    return wiz->button(QWizard::NextButton);
}

/// Connects the workspace to the simulated hand and opens the wizard with its button.
CalibrationWizard *connectAndOpen(ControlWorkspace &w)
{
    if (w.isWindow()) {
        w.resize(1000, 700);
        w.show();
    }
    QSignalSpy connection(&w, &ControlWorkspace::connectionChanged);
    w.connectToHand(QStringLiteral("sim"));
    EXPECT_TRUE(connection.wait(kStepWait));
    EXPECT_TRUE(waitFor([&] { return w.servoPanel(0)->lastPosition() > 0; }, kStepWait)); // polling runs
    auto *open = w.findChild<QPushButton *>(QStringLiteral("openCalibrationWizard"));
    EXPECT_TRUE(open);
    if (!open)
        return nullptr;
    QTest::mouseClick(open, Qt::LeftButton);
    CalibrationWizard *wiz = w.calibrationWizard();
    EXPECT_TRUE(wiz && wiz->isVisible());
    if (wiz) {
        EXPECT_TRUE(QTest::qWaitForWindowExposed(wiz));
    }
    return wiz;
}

/// Pages 1 and 2 skipped with their check boxes (the sim's IDs are right already).
void skipIdsAndMidpoint(CalibrationWizard *wiz)
{
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::IdsPage);
    click(child(wiz->currentPage(), "skipIds"));
    ASSERT_TRUE(nextButton(wiz)->isEnabled());
    click(nextButton(wiz));
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::MidpointPage);
    EXPECT_FALSE(nextButton(wiz)->isEnabled());
    click(child(wiz->currentPage(), "skipMidpoint"));
    click(nextButton(wiz));
}

/// Reads a register of each servo through the workspace's bus thread.
std::map<int, int> readRegisters(CalibrationWizard *wiz, const QList<int> &ids, int address)
{
    BusWorker *bus = wiz->busWorker();
    QSignalSpy reads(bus, &BusWorker::registerRead);
    for (int id : ids)
        bus->submit(BusPriority::Wizard, [id, address](BusSession &s) { s.readRegister(id, address); });
    std::map<int, int> values;
    waitFor([&] {
        for (const QList<QVariant> &r : reads)
            if (r.at(1).toInt() == address)
                values[r.at(0).toInt()] = r.at(2).toInt();
        return values.size() == size_t(ids.size());
    }, kStepWait);
    return values;
}

/// Waits until the motor is where the servo holds it, and still: its samples of the last 0.1 s
/// of the hand's clock (a jog's move is over in a few ms) show one position, within 3 steps of
/// the goal register. The goal is read after the wizard's last request (the same priority, so
/// in order: a torque-on's or a jog's goal), and again whenever the motor stands still away
/// from it, as the palm hold sets it back where a finger on the palm stalls.
int settledPosition(CalibrationWizard *wiz, int motor)
{
    constexpr double kStill = 0.1;
    const int id = wiz->motorId(motor);
    QList<QPointF> trace; // (time, position) of the motor's intact samples
    // Connected after the wizard's own slot: it sees each batch after the wizard took it in.
    const QMetaObject::Connection rows = QObject::connect(wiz->busWorker(), &BusWorker::samples, wiz, [&](const QList<LogRow> &batch) {
        for (const LogRow &row : batch)
            for (const ServoSample &sample : row.servos)
                if (sample.id == id && sample.ok) {
                    if (!trace.isEmpty() && row.time < trace.last().x())
                        trace.clear(); // the log started again
                    trace.append(QPointF(row.time, sample.position));
                }
    });
    const auto heldGoal = [&] {
        const std::map<int, int> held = readRegisters(wiz, {id}, sts::RegGoalPosition);
        trace.clear(); // only samples from after the read count
        return held.count(id) ? held.at(id) : -1;
    };
    int goal = heldGoal();
    const bool settled = waitFor([&] {
        if (!heldStill(trace, kStill))
            return false;
        const int held = int(trace.last().y());
        if (goal >= 0 && std::abs(held - goal) <= 3)
            return wiz->presentPosition(motor) == held;
        goal = heldGoal();
        return false;
    }, kStepWait);
    QObject::disconnect(rows);
    EXPECT_TRUE(settled) << "motor " << motor + 1 << " at " << wiz->presentPosition(motor) << ", goal " << goal;
    return wiz->presentPosition(motor);
}

/// On a record page: torque on, record extension, `jogs` clicks of the `button` jog, record flexion.
void recordMotor(CalibrationWizard *wiz, int motor, const char *button, int jogs)
{
    QWidget *page = wiz->currentPage();
    ASSERT_EQ(page->objectName(), QStringLiteral("recordPage%1").arg(motor + 1));
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(motor) >= 0; }, kStepWait));
    click(child(page, "torque"));
    settledPosition(wiz, motor);
    click(child(page, "recordExtension"));
    EXPECT_FALSE(nextButton(wiz)->isEnabled()); // flexion still missing
    for (int i = 0; i < jogs; ++i) {
        click(child(page, button));
        settledPosition(wiz, motor);
    }
    click(child(page, "recordFlexion"));
    EXPECT_EQ(wiz->recordedFlexion(motor), wiz->presentPosition(motor));
    EXPECT_TRUE(child<QLabel>(page, "recorded")->text().contains(QString::number(wiz->recordedFlexion(motor))));
}

void typeValue(QDoubleSpinBox *box, const QString &text)
{
    box->setFocus();
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Tab);
}

bool said(const QSignalSpy &messages, const QString &what)
{
    for (const QList<QVariant> &m : messages)
        if (m.at(0).toString().contains(what))
            return true;
    return false;
}

} // namespace

TEST(CalibrationWizard, WalksEveryStepAgainstTheSimulatedHand)
{
    ControlWorkspace w;
    // The design file says motor 2 is ID 3: the sim's servo 2 has to be given that ID.
    QList<MotorCalibration> calibrations{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    calibrations[1].id = 3;
    w.setCalibrations(calibrations);
    Stroke stroke;
    stroke.feasible = true;
    stroke.thetaA0 = 1.78;
    stroke.deltaThetaA = 0.15; // 98 steps: fits a recorded travel of ~150+ steps
    w.setDesignStroke(stroke);
    QSignalSpy calibrated(&w, &ControlWorkspace::calibrationsChanged);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);

    // ---- 1. IDs: scan, give servo 2 motor 2's ID 3, and a duplicate is refused.
    QWidget *page = wiz->currentPage();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::IdsPage);
    EXPECT_FALSE(nextButton(wiz)->isEnabled()); // ID 3 has not answered
    EXPECT_TRUE(child<QLabel>(page, "idState1")->text().contains(QStringLiteral("✓")));
    click(child(page, "scanIds"));
    ASSERT_TRUE(waitFor([&] { return wiz->found().size() == 2; }, kStepWait));
    const QString found = child<QLabel>(page, "foundServos")->text();
    EXPECT_TRUE(found.contains(QStringLiteral("ID 1 (model 6410"))) << found.toStdString();
    EXPECT_TRUE(found.contains(QStringLiteral("ID 2 (model 6410"))) << found.toStdString();
    auto *servo = child<QComboBox>(page, "foundServo");
    ASSERT_EQ(servo->count(), 2);
    servo->setFocus();
    QTest::keyClick(servo, Qt::Key_Down);
    ASSERT_EQ(servo->currentData().toInt(), 2);
    click(child(page, "assignMotor2"));
    ASSERT_TRUE(waitFor([&] {
        return wiz->found().size() == 2 && wiz->found()[0].id == 1 && wiz->found()[1].id == 3;
    }, kStepWait)) << wiz->found().size();
    EXPECT_TRUE(child<QLabel>(page, "idState2")->text().contains(QStringLiteral("✓")));
    EXPECT_TRUE(nextButton(wiz)->isEnabled());
    // Servo 1 → ID 3: ID 3 answers already, so the bus refuses and nothing changes.
    servo->setFocus();
    QTest::keyClick(servo, Qt::Key_Up);
    ASSERT_EQ(servo->currentData().toInt(), 1);
    click(child(page, "assignMotor2"));
    ASSERT_TRUE(waitFor([&] { return said(messages, QStringLiteral("already used by another servo")); }, kStepWait));
    EXPECT_TRUE(child<QLabel>(wiz, "wizardMessage")->text().contains(QStringLiteral("refused")));
    QSignalSpy scanned(wiz->busWorker(), &BusWorker::servosFound);
    click(child(page, "scanIds"));
    ASSERT_TRUE(waitForSignals(scanned, 1, kStepWait));
    ASSERT_TRUE(waitFor([&] { return child<QWidget>(page, "scanIds")->isEnabled(); }, kStepWait));
    ASSERT_EQ(wiz->found().size(), 2);
    EXPECT_EQ(wiz->found()[0].id, 1);
    EXPECT_EQ(wiz->found()[1].id, 3);
    click(nextButton(wiz));

    // ---- 2. Midpoint: torque off first, then each servo reads 2048.
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::MidpointPage);
    page = wiz->currentPage();
    EXPECT_FALSE(nextButton(wiz)->isEnabled());
    EXPECT_FALSE(child<QWidget>(page, "midpoint1")->isEnabled());
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(1) >= 0; }, kStepWait)); // ID 3 is polled now
    EXPECT_NEAR(wiz->presentPosition(0), firmwarePositions(0).extension, 2);
    for (int m = 0; m < 2; ++m) {
        click(child(page, m == 0 ? "torqueOff1" : "torqueOff2"));
        click(child(page, m == 0 ? "midpoint1" : "midpoint2"));
        ASSERT_TRUE(waitFor([&] { return std::abs(wiz->presentPosition(m) - kCentreStep) <= 3; }, kStepWait)) << wiz->presentPosition(m);
    }
    ASSERT_TRUE(waitFor([&] { return nextButton(wiz)->isEnabled(); }, kStepWait));
    click(nextButton(wiz));

    // ---- 3. Jog and record: motor 1 flexes towards larger steps, motor 2 towards smaller.
    recordMotor(wiz, 0, "jog+100", 3);
    EXPECT_NEAR(wiz->recordedExtension(0), kCentreStep, 3);
    EXPECT_GT(wiz->recordedFlexion(0) - wiz->recordedExtension(0), 150);
    ASSERT_TRUE(nextButton(wiz)->isEnabled());
    EXPECT_EQ(readRegisters(wiz, {1}, sts::RegTorqueEnable)[1], 1);
    EXPECT_TRUE(w.servoPanel(0)->findChild<QCheckBox *>(QStringLiteral("torque"))->isChecked()); // the panel agrees
    click(nextButton(wiz));
    // Leaving the page switched motor 1's torque off (it was pressing on the palm).
    ASSERT_TRUE(waitFor([&] { return readRegisters(wiz, {1}, sts::RegTorqueEnable)[1] == 0; }, kStepWait));
    recordMotor(wiz, 1, "jog-100", 3);
    EXPECT_LT(wiz->recordedFlexion(1) - wiz->recordedExtension(1), -150);
    click(nextButton(wiz));

    // ---- 4. Direction, reference pose, limits: what the core computes from the record.
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::ResultPage);
    page = wiz->currentPage();
    EXPECT_NEAR(wiz->referenceTheta(1), stroke.thetaA0, 1e-4); // default: the design's θ_A0
    typeValue(child<QDoubleSpinBox>(page, "reference1"), QStringLiteral("100"));
    EXPECT_NEAR(wiz->referenceTheta(0), 100 / (180 / std::numbers::pi), 1e-9);
    QList<MotorCalibration> expected;
    for (int m = 0; m < 2; ++m) {
        CalibrationRecord r;
        r.id = m == 0 ? 1 : 3;
        r.extensionStep = wiz->recordedExtension(m);
        r.flexionStep = wiz->recordedFlexion(m);
        r.referenceTheta = wiz->referenceTheta(m);
        const auto c = calibrationFromRecord(r);
        ASSERT_TRUE(c) << c.errorString().toStdString();
        expected << *c;
    }
    EXPECT_EQ(expected[0].direction, 1);
    EXPECT_EQ(expected[1].direction, -1);
    EXPECT_EQ(expected[0].minStep, wiz->recordedExtension(0) - 20);
    EXPECT_EQ(expected[1].maxStep, wiz->recordedExtension(1) + 20);
    const QString shown = child<QLabel>(page, "result1")->text();
    EXPECT_TRUE(shown.contains(QStringLiteral("Soft limits: %1…%2").arg(expected[0].minStep).arg(expected[0].maxStep)))
        << shown.toStdString();
    EXPECT_TRUE(shown.contains(QStringLiteral("100.00°"))) << shown.toStdString();
    EXPECT_TRUE(child<QLabel>(page, "result2")->text().contains(QStringLiteral("−1")));
    ASSERT_TRUE(nextButton(wiz)->isEnabled());
    click(nextButton(wiz));

    // ---- 5. Save (one emission, the core's values), then apply the design.
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::FinishPage);
    page = wiz->currentPage();
    EXPECT_FALSE(child<QWidget>(page, "driveExtension")->isEnabled()); // not saved yet
    click(child(page, "saveCalibration"));
    ASSERT_EQ(calibrated.size(), 1);
    const auto saved = calibrated.at(0).at(0).value<QList<MotorCalibration>>();
    EXPECT_EQ(saved, expected);
    EXPECT_EQ(w.servoPanel(1)->id(), 3);

    // Too much over-flex: the flexion goal would leave the limits, so nothing is sent.
    const std::map<int, int> before = readRegisters(wiz, {1, 3}, sts::RegGoalPosition);
    typeValue(child<QDoubleSpinBox>(page, "overFlex"), QStringLiteral("34")); // degrees, like every angle here
    click(child(page, "driveExtension"));
    EXPECT_TRUE(child<QLabel>(wiz, "wizardMessage")->text().contains(QStringLiteral("Apply design refused")));
    EXPECT_EQ(readRegisters(wiz, {1, 3}, sts::RegGoalPosition), before);

    typeValue(child<QDoubleSpinBox>(page, "overFlex"), QStringLiteral("3"));
    const double overFlex = 3 / (180 / std::numbers::pi);
    EXPECT_FALSE(child<QWidget>(page, "driveFlexion")->isEnabled()); // extension first
    click(child(page, "driveExtension"));
    const auto goals = [&](int m) { return motorPoses(saved[m], stroke, overFlex); };
    ASSERT_TRUE(goals(0) && goals(1)) << goals(0).errorString().toStdString() << goals(1).errorString().toStdString();
    std::map<int, int> reg;
    ASSERT_TRUE(waitFor([&] {
        reg = readRegisters(wiz, {1, 3}, sts::RegGoalPosition);
        return reg[1] == goals(0)->extension && reg[3] == goals(1)->extension;
    }, kStepWait)) << reg[1] << " " << reg[3];
    EXPECT_EQ(goals(0)->extension, saved[0].thetaToStep(stroke.thetaA0));
    click(child(page, "driveFlexion"));
    ASSERT_TRUE(waitFor([&] {
        reg = readRegisters(wiz, {1, 3}, sts::RegGoalPosition);
        return reg[1] == goals(0)->flexion && reg[3] == goals(1)->flexion;
    }, kStepWait)) << reg[1] << " " << reg[3];
    for (int m = 0; m < 2; ++m) {
        EXPECT_TRUE(saved[m].withinLimits(reg[saved[m].id]));
        EXPECT_EQ(w.servoPanel(m)->flexionStep(), goals(m)->flexion);
    }
    EXPECT_EQ(goals(0)->flexion, saved[0].thetaToStep(stroke.thetaA0 + stroke.deltaThetaA + overFlex));

    // Finish closes; it does not save the same calibration twice.
    click(wiz->button(QWizard::FinishButton));
    ASSERT_TRUE(waitFor([&] { return w.calibrationWizard() == nullptr; }, kStepWait));
    EXPECT_EQ(calibrated.size(), 1);
}

TEST(CalibrationWizard, TravelAcrossTheEncoderWrapIsRefused)
{
    ControlWorkspace w;
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    // Shift servo 1's frame so its extension reads 4070 (offset register, torque is off).
    BusWorker *bus = wiz->busWorker();
    const int offset = firmwarePositions(0).extension - 4070;
    bus->submit(BusPriority::Wizard, [offset](BusSession &s) { s.writeRegister(1, 31, offset); });
    ASSERT_TRUE(waitFor([&] { return std::abs(wiz->presentPosition(0) - 4070) <= 1; }, kStepWait)) << wiz->presentPosition(0);
    recordMotor(wiz, 0, "jog+10", 2); // 4070 → 4090: the 20-step margin reaches past 4095
    click(nextButton(wiz));
    recordMotor(wiz, 1, "jog-100", 1);
    click(nextButton(wiz));
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::ResultPage);
    EXPECT_FALSE(wiz->result(0).has_value());
    EXPECT_TRUE(wiz->result(1).has_value());
    const QString text = child<QLabel>(wiz->currentPage(), "result1")->text();
    EXPECT_TRUE(text.contains(QStringLiteral("0/4095 wrap"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("midpoint calibration"))) << text.toStdString();
    EXPECT_FALSE(nextButton(wiz)->isEnabled());
}

TEST(CalibrationWizard, EscapeStopsAndADisconnectDisablesTheSteps)
{
    ControlWorkspace w;
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    QWidget *page = wiz->currentPage();
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(0) >= 0; }, kStepWait));
    click(child(page, "torque"));
    ASSERT_TRUE(child<QCheckBox>(page, "torque")->isChecked());

    // Esc in the wizard is the emergency stop, and does not close the wizard.
    QTest::keyClick(wiz, Qt::Key_Escape);
    ASSERT_TRUE(waitFor([&] { return said(messages, QStringLiteral("torque off on every servo")); }, kStepWait));
    EXPECT_TRUE(wiz->isVisible());
    EXPECT_FALSE(child<QCheckBox>(page, "torque")->isChecked());
    const int before = wiz->presentPosition(0);
    EXPECT_FALSE(child<QWidget>(page, "jog+100")->isEnabled()); // torque is off
    click(child(page, "torque"));
    ASSERT_TRUE(waitFor([&] { return said(messages, QStringLiteral("emergency stop is active")); }, kStepWait));
    click(child(page, "jog+100"));
    ASSERT_TRUE(waitFor([&] { return said(messages, QStringLiteral("goal %1 for servo 1 refused").arg(before + 100)); }, kStepWait));
    // Nothing moved: the logger's rows 0.25 s (on its clock) after the refusal, longer than the
    // servo's 18 ms response latency and the whole jog, still show the lever where it was. A
    // slot connected after the wizard's own sees each batch after the wizard has taken it in.
    double first = -1, latest = -1;
    const QMetaObject::Connection rows = QObject::connect(wiz->busWorker(), &BusWorker::samples, wiz, [&](const QList<LogRow> &batch) {
        if (batch.isEmpty())
            return;
        if (first < 0 || batch.back().time < latest) // the first batch, or the log started again
            first = batch.front().time;
        latest = batch.back().time;
    });
    EXPECT_TRUE(waitFor([&] { return first >= 0 && latest > first + 0.25; }, kStepWait)) << first << " " << latest;
    QObject::disconnect(rows);
    EXPECT_NEAR(wiz->presentPosition(0), before, 1); // nothing moved

    // Disconnect mid-wizard: the bus steps disable and the wizard says why.
    click(child(page, "recordExtension"));
    w.disconnectFromHand();
    ASSERT_TRUE(waitFor([&] { return !wiz->linkUp(); }, kStepWait));
    EXPECT_FALSE(child<QWidget>(page, "jog+100")->isEnabled());
    EXPECT_FALSE(child<QWidget>(page, "recordFlexion")->isEnabled());
    EXPECT_FALSE(child<QWidget>(page, "torque")->isEnabled());
    EXPECT_FALSE(nextButton(wiz)->isEnabled());
    EXPECT_TRUE(child<QLabel>(wiz, "wizardLink")->text().contains(QStringLiteral("Not connected: Disconnected")));
    EXPECT_EQ(wiz->recordedExtension(0), before); // kept

    // Reconnected, the steps come back.
    w.connectToHand(QStringLiteral("sim"));
    ASSERT_TRUE(waitFor([&] { return wiz->linkUp() && wiz->presentPosition(0) >= 0; }, kStepWait));
    EXPECT_TRUE(child<QWidget>(page, "recordFlexion")->isEnabled());
}

TEST(CalibrationWizard, FinishWritesTheMotorsSectionAsOneUndoableEdit)
{
    MainWindow window;
    window.design()->newDocument();
    const HandWorkspaces hand = installHandWorkspaces(window);
    window.show();
    window.workspaces()->setCurrentIndex(1); // the Control tab
    DesignModel *model = window.design()->model();
    const std::vector<MotorCalibration> before = model->state().document.motors;
    const int steps = model->undoStack()->count();
    CalibrationWizard *wiz = connectAndOpen(*hand.control);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    recordMotor(wiz, 0, "jog+100", 2);
    click(nextButton(wiz));
    recordMotor(wiz, 1, "jog-100", 2);
    click(nextButton(wiz));
    ASSERT_TRUE(nextButton(wiz)->isEnabled());
    // The reference angle defaults to the open design's θ_A0.
    ASSERT_TRUE(model->analysis().stroke.feasible);
    EXPECT_NEAR(wiz->referenceTheta(0), model->analysis().stroke.thetaA0, 1e-4);
    click(nextButton(wiz));
    click(wiz->button(QWizard::FinishButton)); // Finish saves
    const QList<MotorCalibration> saved = wiz->saved(); // the wizard is deleted once the loop runs
    const int extension = wiz->recordedExtension(0);
    ASSERT_EQ(saved.size(), 2);
    const auto &motors = model->state().document.motors;
    ASSERT_EQ(motors.size(), 2u);
    EXPECT_EQ(motors[0], saved[0]);
    EXPECT_EQ(motors[1], saved[1]);
    EXPECT_EQ(motors[0].stepRef, extension);
    EXPECT_EQ(motors[1].direction, -1);
    EXPECT_EQ(model->undoStack()->count(), steps + 1);
    model->undoStack()->undo();
    EXPECT_EQ(model->state().document.motors, before);
}

TEST(CalibrationWizard, OldLimitsThatExcludeThePositionAreShownAndJogsRefused)
{
    ControlWorkspace w;
    QList<MotorCalibration> calibrations{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    calibrations[0].minStep = 2300; // an old calibration: the sim's 2185 lies outside
    calibrations[0].maxStep = 2600;
    w.setCalibrations(calibrations);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    QWidget *page = wiz->currentPage();
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(0) >= 0; }, kStepWait));
    bool shown = false;
    for (QLabel *l : page->findChildren<QLabel *>())
        shown = shown || l->text().contains(QStringLiteral("outside the present soft limits 2300…2600"));
    EXPECT_TRUE(shown);
    click(child(page, "torque"));
    const int present = wiz->presentPosition(0);
    click(child(page, "jog+10"));
    ASSERT_TRUE(waitFor([&] {
        return said(messages, QStringLiteral("goal %1 for servo 1 outside its soft limits 2300…2600").arg(present + 10));
    }, kStepWait));
    // The refused goal is not the base of the next jog: the lever did not move.
    messages.clear();
    click(child(page, "jog+10"));
    ASSERT_TRUE(waitFor([&] {
        return said(messages, QStringLiteral("goal %1 for servo 1 outside its soft limits 2300…2600").arg(present + 10));
    }, kStepWait));
    // By hand (torque off) recording still works.
    click(child(page, "torque"));
    click(child(page, "recordExtension"));
    EXPECT_EQ(wiz->recordedExtension(0), wiz->presentPosition(0));
}

TEST(CalibrationWizard, TheRecordPageWarnsWhenTheTravelCannotTakeTheDesign)
{
    // Table III's stroke, Δθ_A = 16.0°, plus the default over-flex (8.6°) needs about 280 steps
    // of travel; 100 steps (8.8°) once passed every page and only "Apply design" refused it.
    ControlWorkspace w;
    Stroke stroke;
    stroke.feasible = true;
    stroke.thetaA0 = 1.6302;
    stroke.deltaThetaA = 0.27897;
    w.setDesignStroke(stroke);
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    QWidget *page = wiz->currentPage();
    recordMotor(wiz, 0, "jog+100", 1);
    auto *warning = child<QLabel>(page, "travelWarning");
    ASSERT_TRUE(warning);
    ASSERT_TRUE(warning->isVisible());
    const QString text = warning->text();
    const double travel = std::abs(wiz->recordedFlexion(0) - wiz->recordedExtension(0)) * 360.0 / 4096;
    EXPECT_TRUE(text.contains(QStringLiteral("recorded travel %1°").arg(travel, 0, 'f', 1))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("16.0° + 8.6° = 24.6°"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Apply design will be refused"))) << text.toStdString();
    EXPECT_TRUE(nextButton(wiz)->isEnabled()); // a warning: the calibration itself is fine

    // Onto the palm: the simulated finger stops there after ~190 steps (16.9°), still short of
    // the 24.6° the design asks for with the default over-flex.
    click(child(page, "jog+100"));
    settledPosition(wiz, 0);
    click(child(page, "recordFlexion"));
    ASSERT_TRUE(warning->isVisible());
    click(nextButton(wiz));
    recordMotor(wiz, 1, "jog-100", 2);
    click(nextButton(wiz));
    click(nextButton(wiz));
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::FinishPage);
    // Less over-flex, entered in degrees: now the stroke fits the recorded travel and its
    // 20-step margin, the warning goes, and "Apply design" is accepted.
    auto *overFlex = child<QDoubleSpinBox>(wiz->currentPage(), "overFlex");
    EXPECT_EQ(overFlex->suffix(), QStringLiteral("°"));
    typeValue(overFlex, QStringLiteral("1"));
    EXPECT_TRUE(warning->text().isEmpty()) << warning->text().toStdString();
    EXPECT_TRUE(warning->isHidden());
    click(child(wiz->currentPage(), "saveCalibration"));
    click(child(wiz->currentPage(), "driveExtension"));
    EXPECT_TRUE(child<QLabel>(wiz, "wizardMessage")->text().startsWith(QStringLiteral("Driving to θ_A0")))
        << child<QLabel>(wiz, "wizardMessage")->text().toStdString();
}

TEST(CalibrationWizard, TheTorqueButtonFollowsTheState)
{
    ControlWorkspace w;
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    click(child(wiz->currentPage(), "skipIds"));
    click(nextButton(wiz));
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::MidpointPage);
    QWidget *page = wiz->currentPage();
    auto *torque1 = child<QPushButton>(page, "torqueOff1");
    auto *torque2 = child<QPushButton>(page, "torqueOff2");
    ASSERT_TRUE(torque1 && torque2);
    EXPECT_EQ(torque1->text(), QStringLiteral("Torque off"));
    click(torque1);
    EXPECT_EQ(torque1->text(), QStringLiteral("Torque on")); // it is off: a click switches it on
    EXPECT_TRUE(child<QWidget>(page, "midpoint1")->isEnabled());
    EXPECT_TRUE(child<QLabel>(page, "midpointPosition1")->text().contains(QStringLiteral("torque off")));
    ASSERT_TRUE(waitFor([&] { return readRegisters(wiz, {1}, sts::RegTorqueEnable)[1] == 0; }, kStepWait));
    click(torque1);
    EXPECT_EQ(torque1->text(), QStringLiteral("Torque off"));
    EXPECT_FALSE(child<QWidget>(page, "midpoint1")->isEnabled()); // torque on: not by hand
    ASSERT_TRUE(waitFor([&] { return readRegisters(wiz, {1}, sts::RegTorqueEnable)[1] == 1; }, kStepWait));

    // Switched in the workspace's servo panel: the wizard follows.
    auto *panelTorque = w.servoPanel(0)->findChild<QCheckBox *>(QStringLiteral("torque"));
    ASSERT_TRUE(panelTorque->isChecked());
    QTest::mouseClick(panelTorque, Qt::LeftButton, {}, QPoint(8, panelTorque->height() / 2));
    EXPECT_EQ(torque1->text(), QStringLiteral("Torque on"));

    // The emergency stop switches every servo off: both buttons say so.
    click(torque2);
    EXPECT_EQ(torque2->text(), QStringLiteral("Torque on"));
    click(torque2);
    EXPECT_EQ(torque2->text(), QStringLiteral("Torque off"));
    QTest::keyClick(wiz, Qt::Key_Escape);
    EXPECT_EQ(torque1->text(), QStringLiteral("Torque on"));
    EXPECT_EQ(torque2->text(), QStringLiteral("Torque on"));
}

// A goal sent from the workspace while the wizard is open: the wizard's jog starts from what
// the servo holds, not from the wizard's own last jog.
TEST(CalibrationWizard, AJogStartsFromTheGoalTheServoHolds)
{
    ControlWorkspace w;
    CalibrationWizard *wiz = connectAndOpen(w);
    ASSERT_TRUE(wiz);
    skipIdsAndMidpoint(wiz);
    QWidget *page = wiz->currentPage();
    ASSERT_EQ(page->objectName(), QStringLiteral("recordPage1"));
    click(child(page, "torque"));
    const int extension = settledPosition(wiz, 0);
    click(child(page, "jog+100"));
    ASSERT_NEAR(settledPosition(wiz, 0), extension + 100, 2);
    // Back to extension from the Control workspace's panel.
    QTest::mouseClick(child(w.servoPanel(0), "extension"), Qt::LeftButton);
    ASSERT_NEAR(settledPosition(wiz, 0), extension, 2);
    click(child(page, "jog-10"));
    EXPECT_NEAR(settledPosition(wiz, 0), extension - 10, 2); // not extension + 90
}
