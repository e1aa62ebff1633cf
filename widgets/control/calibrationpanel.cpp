// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/calibrationpanel.h"

#include "control/overflexbox.h"
#include "control/wrappedlabel.h"
#include "dextra/bus/calibration.h"
#include "dextra/design/operatingpoint.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <numbers>

namespace dextra {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

} // namespace

CalibrationPanel::CalibrationPanel(QWidget *parent)
    : QWidget(parent)
    , m_overFlex(overFlexBox())
{
    setObjectName(QStringLiteral("calibrationPanel"));
    for (int i = 0; i < 2; ++i)
        m_calibrations << MotorCalibration::defaultFor(i);
    auto *grid = new QHBoxLayout;
    for (int m = 0; m < 2; ++m) {
        auto *box = new QGroupBox(tr("Motor %1").arg(m + 1));
        auto *g = new QGridLayout(box);
        auto *ext = new QPushButton(tr("Record extension"));
        auto *flex = new QPushButton(tr("Record flexion"));
        auto *build = new QPushButton(tr("Build calibration"));
        ext->setObjectName(QStringLiteral("recordExtension%1").arg(m + 1));
        flex->setObjectName(QStringLiteral("recordFlexion%1").arg(m + 1));
        build->setObjectName(QStringLiteral("build%1").arg(m + 1));
        ext->setToolTip(tr("Jog the finger to full extension first"));
        flex->setToolTip(tr("Jog the finger onto the palm first"));
        connect(ext, &QPushButton::clicked, this, [this, m] { recordExtension(m); });
        connect(flex, &QPushButton::clicked, this, [this, m] { recordFlexion(m); });
        connect(build, &QPushButton::clicked, this, [this, m] { buildCalibration(m); });
        m_buttons << ext << flex << build;
        m_reference[m] = new QDoubleSpinBox;
        m_reference[m]->setRange(0, 360);
        m_reference[m]->setDecimals(2);
        m_reference[m]->setSuffix(QStringLiteral("°"));
        m_reference[m]->setValue(m_calibrations[m].stepToTheta(m_calibrations[m].stepRef) * kDeg);
        m_reference[m]->setToolTip(tr("Lever angle θ_A at the recorded extension (the reference pose)"));
        m_recorded[m] = new QLabel;
        m_result[m] = new QLabel;
        m_result[m]->setWordWrap(true);
        g->addWidget(ext, 0, 0);
        g->addWidget(flex, 0, 1);
        g->addWidget(new QLabel(tr("θ_A at extension")), 1, 0);
        g->addWidget(m_reference[m], 1, 1);
        g->addWidget(m_recorded[m], 2, 0, 1, 2);
        g->addWidget(build, 3, 0, 1, 2);
        g->addWidget(m_result[m], 4, 0, 1, 2);
        grid->addWidget(box);
    }
    m_overFlex->setObjectName(QStringLiteral("overFlex"));
    auto *apply = new QPushButton(tr("Apply design"));
    apply->setObjectName(QStringLiteral("applyDesign"));
    apply->setToolTip(tr("Drive both motors to θ_A0 (extension), then use Flexion for θ_A0 + Δθ_A + over-flex"));
    connect(apply, &QPushButton::clicked, this, &CalibrationPanel::applyDesign);
    m_buttons << apply;
    auto *row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Over-flex")));
    row->addWidget(m_overFlex);
    row->addWidget(apply);
    row->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(wrappedLabel(tr("1. Give each servo its ID and run the midpoint calibration (Control table tab), "
                                      "one servo on the bus at a time. 2. Jog to extension and record, jog to flexion and "
                                      "record. 3. Build: the direction and soft limits follow. 4. Apply the design.")));
    layout->addLayout(grid);
    layout->addLayout(row);
    layout->addStretch();
    setLinkUp(false);
    refresh();
}

void CalibrationPanel::setLinkUp(bool up)
{
    for (QPushButton *b : m_buttons)
        b->setEnabled(up);
}

void CalibrationPanel::setPresentPosition(int motor, int step)
{
    m_present[std::clamp(motor, 0, 1)] = step;
}

void CalibrationPanel::setCalibrations(const QList<MotorCalibration> &calibrations)
{
    if (calibrations.size() >= 2)
        m_calibrations = calibrations.mid(0, 2);
    refresh();
}

void CalibrationPanel::setDesignStroke(const Stroke &stroke)
{
    m_stroke = stroke;
    m_haveStroke = stroke.feasible;
    if (m_haveStroke)
        for (QDoubleSpinBox *r : m_reference)
            r->setValue(stroke.thetaA0 * kDeg);
}

void CalibrationPanel::recordExtension(int motor)
{
    if (m_present[motor] < 0)
        return Q_EMIT message(tr("No position from motor %1 yet.").arg(motor + 1));
    m_extension[motor] = m_present[motor];
    refresh();
}

void CalibrationPanel::recordFlexion(int motor)
{
    if (m_present[motor] < 0)
        return Q_EMIT message(tr("No position from motor %1 yet.").arg(motor + 1));
    m_flexion[motor] = m_present[motor];
    refresh();
}

void CalibrationPanel::buildCalibration(int motor)
{
    if (m_extension[motor] < 0 || m_flexion[motor] < 0)
        return Q_EMIT message(tr("Motor %1: record extension and flexion first.").arg(motor + 1));
    CalibrationRecord r;
    r.id = m_calibrations[motor].id;
    r.extensionStep = m_extension[motor];
    r.flexionStep = m_flexion[motor];
    r.referenceTheta = m_reference[motor]->value() / kDeg;
    auto c = calibrationFromRecord(r);
    if (!c)
        return Q_EMIT message(tr("Motor %1: %2").arg(motor + 1).arg(c.errorString()));
    m_calibrations[motor] = *c;
    refresh();
    Q_EMIT calibrationsReady(m_calibrations);
    Q_EMIT message(tr("Motor %1 calibrated: direction %2, soft limits %3…%4.")
                       .arg(motor + 1).arg(c->direction).arg(c->minStep).arg(c->maxStep));
}

void CalibrationPanel::applyDesign()
{
    if (!m_haveStroke)
        return Q_EMIT message(tr("No feasible design stroke to apply."));
    QList<int> ids, steps, flexion;
    for (int m = 0; m < 2; ++m) {
        auto goals = motorPoses(m_calibrations[m], m_stroke, overFlexRadians(m_overFlex));
        if (!goals)
            return Q_EMIT message(tr("Apply design refused: %1").arg(goals.errorString()));
        ids << m_calibrations[m].id;
        steps << goals->extension;
        flexion << goals->flexion;
    }
    for (int m = 0; m < 2; ++m)
        Q_EMIT designStepsChanged(m, steps[m], flexion[m]);
    Q_EMIT goalsRequested(ids, steps);
    Q_EMIT message(tr("Driving to the design's extension θ_A0 = %1°.").arg(m_stroke.thetaA0 * kDeg, 0, 'f', 1));
}

void CalibrationPanel::refresh()
{
    for (int m = 0; m < 2; ++m) {
        m_recorded[m]->setText(tr("extension %1, flexion %2")
                                   .arg(m_extension[m] >= 0 ? QString::number(m_extension[m]) : QStringLiteral("—"))
                                   .arg(m_flexion[m] >= 0 ? QString::number(m_flexion[m]) : QStringLiteral("—")));
        const MotorCalibration &c = m_calibrations[m];
        m_result[m]->setText(tr("ID %1: step %2 ↔ θ_A %3°, direction %4, limits %5…%6")
                                 .arg(c.id).arg(c.stepRef).arg(c.thetaRef * kDeg, 0, 'f', 2).arg(c.direction)
                                 .arg(c.minStep).arg(c.maxStep));
    }
}

} // namespace dextra
