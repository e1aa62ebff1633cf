// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/design.h"
#include "dextra/common/servounits.h"

#include <QList>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace dextra {

/**
 * The calibration steps of the Control workspace, per motor: (IDs and the midpoint are in the
 * Control table tab) record extension and flexion after jogging there, give the lever angle
 * of the reference pose (default: the design's θ_A0), build the calibration (direction, soft
 * limits; the 0/4095 wrap is refused), and "apply design": extension at θ_A0, flexion at
 * θ_A0 + Δθ_A + over-flex. Built calibrations are offered with calibrationsReady() for the
 * design file's `motors` section.
 */
class CalibrationPanel : public QWidget
{
    Q_OBJECT

public:
    explicit CalibrationPanel(QWidget *parent = nullptr);

    void setLinkUp(bool up);
    /// The present positions, to record from.
    void setPresentPosition(int motor, int step);
    void setCalibrations(const QList<MotorCalibration> &calibrations);
    /// The design's stroke (θ_A0, Δθ_A) for the reference angle and "apply design".
    void setDesignStroke(const Stroke &stroke);
    const QList<MotorCalibration> &calibrations() const { return m_calibrations; }

    void recordExtension(int motor);
    void recordFlexion(int motor);
    void buildCalibration(int motor);
    void applyDesign();

Q_SIGNALS:
    void calibrationsReady(const QList<dextra::MotorCalibration> &calibrations);
    void goalsRequested(const QList<int> &ids, const QList<int> &steps);
    /// Per motor, the design's extension and flexion goals in steps (after "apply design").
    void designStepsChanged(int motor, int extension, int flexion);
    void message(const QString &text);

private:
    void refresh();

    QList<MotorCalibration> m_calibrations;
    Stroke m_stroke;
    bool m_haveStroke = false;
    int m_present[2] = {-1, -1};
    int m_extension[2] = {-1, -1};
    int m_flexion[2] = {-1, -1};
    QDoubleSpinBox *m_reference[2];
    QLabel *m_recorded[2];
    QLabel *m_result[2];
    QDoubleSpinBox *m_overFlex;
    QList<QPushButton *> m_buttons;
};

} // namespace dextra
