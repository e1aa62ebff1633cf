// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/datalogger.h"
#include "dextra/bus/servohealth.h"
#include "dextra/common/servounits.h"

#include <QGroupBox>

class QCheckBox;
class QLabel;
class QPushButton;
class QSlider;

namespace dextra {

/**
 * One servo in the Control workspace: live position, θ_A, speed, load, voltage and
 * temperature; torque; jog buttons and a slider limited to the calibration's soft limits;
 * go to extension / flexion. It only asks (signals); the workspace sends. GUI thread only.
 */
class ServoPanel : public QGroupBox
{
    Q_OBJECT

public:
    ServoPanel(int motorIndex, QWidget *parent = nullptr);

    int motorIndex() const { return m_motor; }
    int id() const { return m_calibration.id; }
    void setCalibration(const MotorCalibration &c);
    void setStrokeSteps(int extension, int flexion);
    /// No pose to go to (the design has no operating point): Extension and Flexion are off,
    /// their tooltip says why.
    void clearStrokeSteps(const QString &why);
    int extensionStep() const { return m_extension; }
    int flexionStep() const { return m_flexion; }
    /// Shows the values, and colours and names a temperature, load or voltage outside its
    /// range and every status bit the servo reports (register 65).
    void showSample(const ServoSample &s);
    /// This servo's alarms (from the guard); hidden when there are none.
    void showAlarms(const QList<Alarm> &alarms);
    void setLinkUp(bool up);
    /// False while the emergency stop is latched: every control that moves is disabled.
    void setMotionAllowed(bool allowed);
    void setSelected(bool selected);
    /// Asks for a jog by `delta` steps; the bus moves from the goal the servo holds.
    void jog(int delta);
    int lastPosition() const { return m_position; }

Q_SIGNALS:
    void goalRequested(int id, int step);
    void jogRequested(int id, int delta);
    void torqueRequested(int id, bool on);
    /// Acknowledge every alarm of this servo.
    void acknowledgeRequested(int id);

private:
    void requestGoal(int step);
    void refreshEnabled();

    int m_motor;
    MotorCalibration m_calibration;
    int m_extension = 0;
    int m_flexion = 0;
    bool m_haveStroke = true;
    int m_position = -1;
    bool m_linkUp = false;
    bool m_motionAllowed = true;
    QLabel *m_positionLabel;
    QLabel *m_thetaLabel;
    QLabel *m_speedLabel;
    QLabel *m_loadLabel;
    QLabel *m_voltageLabel;
    QLabel *m_temperatureLabel;
    QLabel *m_statusLabel;
    QLabel *m_limitsLabel;
    QLabel *m_alarmsLabel;
    QPushButton *m_acknowledge;
    QCheckBox *m_torque;
    QSlider *m_slider;
    QPushButton *m_extend;
    QPushButton *m_flex;
    QList<QPushButton *> m_jogButtons;
};

} // namespace dextra
