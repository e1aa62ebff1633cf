// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/servopanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace dextra {

ServoPanel::ServoPanel(int motorIndex, QWidget *parent)
    : QGroupBox(parent)
    , m_motor(motorIndex)
    , m_calibration(MotorCalibration::defaultFor(motorIndex))
    , m_positionLabel(new QLabel)
    , m_thetaLabel(new QLabel)
    , m_speedLabel(new QLabel)
    , m_loadLabel(new QLabel)
    , m_voltageLabel(new QLabel)
    , m_temperatureLabel(new QLabel)
    , m_limitsLabel(new QLabel)
    , m_torque(new QCheckBox(tr("Torque")))
    , m_slider(new QSlider(Qt::Horizontal))
    , m_extend(new QPushButton(tr("Extension")))
    , m_flex(new QPushButton(tr("Flexion")))
{
    setObjectName(QStringLiteral("servoPanel%1").arg(motorIndex + 1));
    auto *form = new QFormLayout;
    form->addRow(tr("Position"), m_positionLabel);
    form->addRow(tr("Lever angle θ_A"), m_thetaLabel);
    form->addRow(tr("Speed"), m_speedLabel);
    form->addRow(tr("Load"), m_loadLabel);
    form->addRow(tr("Voltage"), m_voltageLabel);
    form->addRow(tr("Temperature"), m_temperatureLabel);
    form->addRow(tr("Soft limits"), m_limitsLabel);
    m_positionLabel->setObjectName(QStringLiteral("position"));

    auto *jogRow = new QHBoxLayout;
    for (int delta : {-100, -10, -1, 1, 10, 100}) {
        auto *b = new QPushButton(delta > 0 ? QStringLiteral("+%1").arg(delta) : QString::number(delta).replace(QLatin1Char('-'), QChar(0x2212)));
        b->setToolTip(tr("Jog by %n step(s)", nullptr, delta));
        b->setFocusPolicy(Qt::NoFocus);
        connect(b, &QPushButton::clicked, this, [this, delta] { jog(delta); });
        jogRow->addWidget(b);
        m_jogButtons << b;
    }
    m_slider->setToolTip(tr("Drag to set the goal; released positions are sent"));
    m_slider->setFocusPolicy(Qt::NoFocus);
    connect(m_slider, &QSlider::sliderReleased, this, [this] { requestGoal(m_slider->value()); });
    m_torque->setFocusPolicy(Qt::NoFocus);
    connect(m_torque, &QCheckBox::clicked, this, [this](bool on) { Q_EMIT torqueRequested(id(), on); });
    m_extend->setFocusPolicy(Qt::NoFocus);
    m_flex->setFocusPolicy(Qt::NoFocus);
    connect(m_extend, &QPushButton::clicked, this, [this] { requestGoal(m_extension); });
    connect(m_flex, &QPushButton::clicked, this, [this] { requestGoal(m_flexion); });
    m_extend->setObjectName(QStringLiteral("extension"));
    m_flex->setObjectName(QStringLiteral("flexion"));
    m_torque->setObjectName(QStringLiteral("torque"));

    auto *goRow = new QHBoxLayout;
    goRow->addWidget(m_torque);
    goRow->addStretch();
    goRow->addWidget(m_extend);
    goRow->addWidget(m_flex);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(jogRow);
    layout->addWidget(m_slider);
    layout->addLayout(goRow);
    setCalibration(m_calibration);
    setLinkUp(false);
}

void ServoPanel::setCalibration(const MotorCalibration &c)
{
    m_calibration = c;
    setTitle(tr("Motor %1 (ID %2)").arg(m_motor + 1).arg(c.id));
    m_slider->setRange(c.minStep, c.maxStep);
    m_limitsLabel->setText(tr("%1 … %2 steps").arg(c.minStep).arg(c.maxStep));
}

void ServoPanel::setStrokeSteps(int extension, int flexion)
{
    m_extension = extension;
    m_flexion = flexion;
    m_extend->setToolTip(tr("Go to step %1").arg(extension));
    m_flex->setToolTip(tr("Go to step %1").arg(flexion));
}

void ServoPanel::setLinkUp(bool up)
{
    for (QWidget *w : std::initializer_list<QWidget *>{m_torque, m_slider, m_extend, m_flex})
        w->setEnabled(up);
    for (QPushButton *b : m_jogButtons)
        b->setEnabled(up);
    if (!up) {
        const QString dash = QStringLiteral("—");
        for (QLabel *l : {m_positionLabel, m_thetaLabel, m_speedLabel, m_loadLabel, m_voltageLabel, m_temperatureLabel})
            l->setText(dash);
        m_torque->setChecked(false);
        m_position = -1;
        m_goal = -1;
    }
}

void ServoPanel::setSelected(bool selected)
{
    setStyleSheet(selected ? QStringLiteral("QGroupBox { font-weight: bold; }") : QString());
}

void ServoPanel::showSample(const ServoSample &s)
{
    if (!s.ok)
        return; // keep the last good values; a lost sample is never shown as data
    m_position = s.position;
    m_positionLabel->setText(tr("%1 steps").arg(s.position));
    m_thetaLabel->setText(tr("%1°").arg(s.theta * 180 / std::numbers::pi, 0, 'f', 1));
    m_speedLabel->setText(tr("%1 steps/s").arg(s.speed));
    m_loadLabel->setText(tr("%1 %").arg(s.load / 10.0, 0, 'f', 1));
    m_voltageLabel->setText(tr("%1 V").arg(s.voltage, 0, 'f', 1));
    m_temperatureLabel->setText(tr("%1 °C").arg(s.temperature));
    if (!m_slider->isSliderDown())
        m_slider->setValue(s.position);
}

void ServoPanel::jog(int delta)
{
    const int from = m_goal >= 0 ? m_goal : m_position;
    if (from < 0)
        return;
    requestGoal(from + delta);
}

void ServoPanel::requestGoal(int step)
{
    // The bus refuses goals outside the limits (with a message); do not jog on from one.
    if (m_calibration.withinLimits(step))
        m_goal = step;
    Q_EMIT goalRequested(id(), step);
}

} // namespace dextra
