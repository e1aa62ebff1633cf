// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/design.h"
#include "dextra/common/result.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/common/servounits.h"

#include <QList>
#include <QPointer>
#include <QWizard>

#include <optional>

class QLabel;
class QPushButton;

namespace dextra {

class BusWorker;
class HandConnection;
class IdsWizardPage;
class MidpointWizardPage;
class RecordWizardPage;
class ResultWizardPage;
class FinishWizardPage;

/**
 * The calibration wizard of the Control workspace, one step per page:
 *  1. IDs: one servo on the bus at a time, scan, give the servo found motor 1's or motor 2's
 *     ID (the bus refuses an ID that already answers); skippable when both IDs answer;
 *  2. midpoint: torque off, the lever moved by hand to the middle of its travel, then the
 *     bus's midpoint calibration (that position becomes step 2048);
 *  3. per motor: jog (or move by hand, torque off) to extension and record, to flexion and
 *     record, the present position shown live;
 *  4. the result: direction from the recorded pair, the reference lever angle θ_A (default: the
 *     design's θ_A0), soft limits and the step ↔ θ_A mapping, all from the core's
 *     calibrationFromRecord() (travel across the encoder's 0/4095 wrap is refused there);
 *  5. finish: calibrationsReady() (the workspace turns it into one undoable edit of the design
 *     file's `motors`) and, optionally, "apply design" with the core's motorPoses().
 *
 * Every bus request goes through the hand's one connection (HandConnection, its own thread)
 * at the wizard's priority; results come
 * back as its signals. A disconnect disables the bus steps and says why; Esc and the red
 * button ask for the emergency stop. Next is enabled only when the page's step is done.
 * The wizard is modeless, so Connect and Resume stay usable in the workspace. GUI thread only.
 */
class CalibrationWizard : public QWizard
{
    Q_OBJECT

public:
    enum PageId { IdsPage, MidpointPage, RecordMotor1Page, RecordMotor2Page, ResultPage, FinishPage };

    /// `calibrations`: the motors' present calibrations (their IDs are the targets);
    /// `linkUp` / `servoIds`: whether the workspace is connected and which IDs it found.
    CalibrationWizard(HandConnection *hand, const QList<MotorCalibration> &calibrations, const Stroke &designStroke,
                      bool linkUp, const QList<int> &servoIds, QWidget *parent = nullptr);

    BusWorker *busWorker() const;
    bool linkUp() const { return m_linkUp; }
    /// The motor's bus ID (0 or 1), from the calibrations given.
    int motorId(int motor) const { return m_motorIds[motor]; }
    int presentPosition(int motor) const { return m_present[motor]; }
    int recordedExtension(int motor) const { return m_extension[motor]; }
    int recordedFlexion(int motor) const { return m_flexion[motor]; }
    /// The reference lever angle θ_A at the recorded extension, rad.
    double referenceTheta(int motor) const;
    /// The calibration built from the motor's record, or nullopt (the reason in resultError()).
    std::optional<MotorCalibration> result(int motor) const;
    QString resultError(int motor) const;
    /// The calibrations saved so far (empty until "Save").
    const QList<MotorCalibration> &saved() const { return m_saved; }

    /// The servos found on the bus (id, model), for page 1.
    const QList<ServoInfo> &found() const { return m_found; }
    /// The over-flex beyond Δθ_A for "apply design" (entered in ° on the last page), rad.
    double overFlex() const;
    /// Why "apply design" would refuse the motor's record with the design's stroke and the
    /// over-flex (e.g. a recorded travel shorter than Δθ_A + over-flex); empty when it fits
    /// or there is nothing to check yet. Shown on the record page, before the last step.
    QString designFitWarning(int motor) const;

public Q_SLOTS:
    /// Torque of servo `id` was switched elsewhere (the workspace's panels): the pages follow.
    void showServoTorque(int id, bool on);

Q_SIGNALS:
    /// Both motors' new calibrations: for the workspace and the design file's `motors`.
    void calibrationsReady(const QList<dextra::MotorCalibration> &calibrations);
    /// "Apply design": per motor the design's extension and flexion goals in steps.
    void designStepsChanged(int motor, int extension, int flexion);
    /// The wizard asked the bus for torque on / off of a motor (for the workspace's panels).
    void torqueRequested(int motor, bool on);
    void emergencyStopRequested();
    void message(const QString &text);

private:
    friend class IdsWizardPage;
    friend class MidpointWizardPage;
    friend class RecordWizardPage;
    friend class ResultWizardPage;
    friend class FinishWizardPage;

    /// Queues `call(session)` on the bus thread.
    template<typename F>
    void onBus(F call);
    /// The core's calibrationFromRecord() of the motor's record (the only place it is built).
    Result<MotorCalibration> build(int motor) const;
    void scan();
    void changeId(int oldId, int newId);
    void torqueOff(int motor);
    void setTorque(int motor, bool on);
    /// What the pages show as the motor's torque state (the midpoint button, the check box).
    void showTorque(int motor, bool on);
    void calibrateMidpoint(int motor);
    void jog(int motor, int delta);
    void record(int motor, bool flexion);
    void save();
    void driveDesign(bool flexion, double overFlex);

    void setLinkUp(bool up, const QString &why = {});
    void onServosFound(const QList<ServoInfo> &servos);
    void onSamples(const QList<LogRow> &rows);
    void say(const QString &text, bool error = false);
    void refreshPages();

    QPointer<HandConnection> m_hand;
    QPointer<BusWorker> m_bus;
    QList<MotorCalibration> m_calibrations;
    Stroke m_stroke;
    bool m_haveStroke = false;
    bool m_linkUp = false;
    int m_motorIds[2] = {1, 2};
    bool m_idConfirmed[2] = {false, false};
    std::optional<bool> m_torqueOn[2]; ///< as last asked for; unknown until then
    bool m_midpointDone[2] = {false, false};
    bool m_scanning = false;
    bool m_scanned = false;
    int m_present[2] = {-1, -1};
    int m_extension[2] = {-1, -1};
    int m_flexion[2] = {-1, -1};
    QList<MotorCalibration> m_saved;
    QList<ServoInfo> m_found;
    QLabel *m_link;
    QLabel *m_message;
    QPushButton *m_stop;
    IdsWizardPage *m_idsPage;
    MidpointWizardPage *m_midpointPage;
    RecordWizardPage *m_recordPages[2];
    ResultWizardPage *m_resultPage;
    FinishWizardPage *m_finishPage;
};

} // namespace dextra
