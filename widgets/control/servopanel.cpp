// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/servopanel.h"

#include "control/healthpanel.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStringList>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace dextra {

namespace {
constexpr int kTemperatureMargin = 10; ///< °C below the limit where the panel warns
} // namespace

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
    , m_statusLabel(new QLabel)
    , m_limitsLabel(new QLabel)
    , m_alarmsLabel(new QLabel)
    , m_acknowledge(new QPushButton(tr("Acknowledge")))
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
    form->addRow(tr("Servo status"), m_statusLabel);
    form->addRow(tr("Soft limits"), m_limitsLabel);
    m_positionLabel->setObjectName(QStringLiteral("position"));
    m_loadLabel->setObjectName(QStringLiteral("load"));
    m_voltageLabel->setObjectName(QStringLiteral("voltage"));
    m_temperatureLabel->setObjectName(QStringLiteral("temperature"));
    m_statusLabel->setObjectName(QStringLiteral("servoStatus"));
    m_statusLabel->setWordWrap(true);

    auto *jogRow = new QHBoxLayout;
    for (int delta : {-100, -10, -1, 1, 10, 100}) {
        auto *b = new QPushButton(delta > 0 ? QStringLiteral("+%1").arg(delta) : QString::number(delta).replace(QLatin1Char('-'), QChar(0x2212)));
        b->setToolTip(tr("Jog by %n step(s)", nullptr, delta));
        b->setFocusPolicy(Qt::NoFocus);
        b->setObjectName(QStringLiteral("jog%1%2").arg(delta > 0 ? QStringLiteral("+") : QString()).arg(delta));
        connect(b, &QPushButton::clicked, this, [this, delta] { jog(delta); });
        jogRow->addWidget(b);
        m_jogButtons << b;
    }
    m_slider->setToolTip(tr("Drag to set the goal; released positions are sent"));
    m_slider->setFocusPolicy(Qt::NoFocus);
    m_slider->setObjectName(QStringLiteral("goalSlider"));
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

    m_alarmsLabel->setObjectName(QStringLiteral("alarms"));
    m_alarmsLabel->setWordWrap(true);
    m_acknowledge->setObjectName(QStringLiteral("acknowledgeAlarms"));
    m_acknowledge->setFocusPolicy(Qt::NoFocus);
    m_acknowledge->setToolTip(tr("Acknowledge this servo's alarms (a protection that acted is re-armed)"));
    connect(m_acknowledge, &QPushButton::clicked, this, [this] { Q_EMIT acknowledgeRequested(id()); });
    auto *alarmRow = new QHBoxLayout;
    alarmRow->addWidget(m_alarmsLabel, 1);
    alarmRow->addWidget(m_acknowledge, 0, Qt::AlignTop);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(alarmRow);
    layout->addLayout(jogRow);
    layout->addWidget(m_slider);
    layout->addLayout(goRow);
    setCalibration(m_calibration);
    setLinkUp(false);
    showAlarms({});
}

void ServoPanel::showAlarms(const QList<Alarm> &alarms)
{
    QStringList lines;
    bool unacknowledged = false;
    for (const Alarm &a : alarms) {
        lines << alarmLine(a);
        unacknowledged = unacknowledged || !a.acknowledged;
    }
    m_alarmsLabel->setText(lines.join(QLatin1Char('\n')));
    m_alarmsLabel->setStyleSheet(unacknowledged ? QStringLiteral("color: #c62828; font-weight: bold;")
                                                : QStringLiteral("color: #e65100;"));
    m_alarmsLabel->setVisible(!alarms.isEmpty());
    m_acknowledge->setVisible(!alarms.isEmpty());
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
    m_haveStroke = true;
    m_extend->setToolTip(tr("Go to step %1").arg(extension));
    m_flex->setToolTip(tr("Go to step %1").arg(flexion));
    refreshEnabled();
}

void ServoPanel::clearStrokeSteps(const QString &why)
{
    m_haveStroke = false;
    m_extend->setToolTip(why);
    m_flex->setToolTip(why);
    refreshEnabled();
}

void ServoPanel::setLinkUp(bool up)
{
    m_linkUp = up;
    refreshEnabled();
    if (!up) {
        const QString dash = QStringLiteral("—");
        for (QLabel *l : {m_positionLabel, m_thetaLabel, m_speedLabel, m_loadLabel, m_voltageLabel, m_temperatureLabel,
                          m_statusLabel}) {
            l->setText(dash);
            l->setStyleSheet(QString());
        }
        m_torque->setChecked(false);
        m_position = -1;
    }
}

void ServoPanel::setMotionAllowed(bool allowed)
{
    m_motionAllowed = allowed;
    refreshEnabled();
}

void ServoPanel::refreshEnabled()
{
    const bool on = m_linkUp && m_motionAllowed;
    for (QWidget *w : std::initializer_list<QWidget *>{m_torque, m_slider})
        w->setEnabled(on);
    for (QWidget *w : std::initializer_list<QWidget *>{m_extend, m_flex})
        w->setEnabled(on && m_haveStroke);
    for (QPushButton *b : m_jogButtons)
        b->setEnabled(on);
}

void ServoPanel::setSelected(bool selected)
{
    setStyleSheet(selected ? QStringLiteral("QGroupBox { font-weight: bold; }") : QString());
}

namespace {

const QString kWarnStyle = QStringLiteral("color: #e65100; font-weight: bold;");
const QString kErrorStyle = QStringLiteral("color: #c62828; font-weight: bold;");

/// The factory value of a protection register: what the servo enforces unless changed.
int factoryValue(int address)
{
    const sts::Register *r = sts::findRegister(address);
    return r ? r->defaultValue : 0;
}

/// Shows `value` with a style and, when out of range, why.
void showChecked(QLabel *label, const QString &value, const QString &style, const QString &why)
{
    label->setText(why.isEmpty() ? value : QStringLiteral("%1 — %2").arg(value, why));
    label->setStyleSheet(style);
}

} // namespace

void ServoPanel::showSample(const ServoSample &s)
{
    if (!s.ok)
        return; // keep the last good values; a lost sample is never shown as data
    m_position = s.position;
    m_positionLabel->setText(tr("%1 steps").arg(s.position));
    m_thetaLabel->setText(tr("%1°").arg(s.theta * 180 / std::numbers::pi, 0, 'f', 1));
    m_speedLabel->setText(tr("%1 steps/s").arg(s.speed));

    // Ranges of the servo's own protections (control table defaults, docs/protocol.md §4.2).
    const int maxTemperature = factoryValue(sts::RegMaxTemperature);
    const double minVoltage = factoryValue(sts::RegMinVoltage) / 10.0;
    const double maxVoltage = factoryValue(sts::RegMaxVoltage) / 10.0;
    const int overload = factoryValue(sts::RegOverloadTorque);
    const double protectionTime = factoryValue(sts::RegProtectionTime) / 100.0;

    const double loadPercent = s.load / 10.0;
    const QString load = tr("%1 %").arg(loadPercent, 0, 'f', 1);
    if (std::abs(loadPercent) >= overload)
        showChecked(m_loadLabel, load, kWarnStyle,
                    tr("overload: at least %1 % for %2 s trips the protection").arg(overload).arg(protectionTime));
    else
        showChecked(m_loadLabel, load, {}, {});

    const QString volts = tr("%1 V").arg(s.voltage, 0, 'f', 1);
    if (s.voltage < minVoltage || s.voltage > maxVoltage)
        showChecked(m_voltageLabel, volts, kErrorStyle,
                    tr("outside %1…%2 V").arg(minVoltage, 0, 'f', 1).arg(maxVoltage, 0, 'f', 1));
    else
        showChecked(m_voltageLabel, volts, {}, {});

    const QString celsius = tr("%1 °C").arg(s.temperature);
    if (s.temperature > maxTemperature)
        showChecked(m_temperatureLabel, celsius, kErrorStyle,
                    tr("over %1 °C: the servo switches its torque off").arg(maxTemperature));
    else if (s.temperature >= maxTemperature - kTemperatureMargin)
        showChecked(m_temperatureLabel, celsius, kWarnStyle, tr("hot: the limit is %1 °C").arg(maxTemperature));
    else
        showChecked(m_temperatureLabel, celsius, {}, {});

    if (s.status != 0)
        showChecked(m_statusLabel, sts::statusBitsText(std::uint8_t(s.status)), kErrorStyle, {});
    else
        showChecked(m_statusLabel, tr("OK"), {}, {});

    if (!m_slider->isSliderDown())
        m_slider->setValue(s.position);
}

void ServoPanel::jog(int delta)
{
    if (!m_linkUp || !m_motionAllowed)
        return;
    Q_EMIT jogRequested(id(), delta);
}

void ServoPanel::requestGoal(int step)
{
    Q_EMIT goalRequested(id(), step);
}

} // namespace dextra
