// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/strokepreview.h"

#include "design/designmodel.h"
#include "common/readouthost.h"
#include "common/settings.h"

#include "dextra/design/loadprediction.h"
#include "dextra/common/servounits.h"

#include <QHBoxLayout>
#include <QVBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace dextra {

StrokePreview::StrokePreview(DesignModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_slider(new QSlider(Qt::Horizontal, this))
    , m_play(new QToolButton(this))
    , m_slowdown(new QSpinBox(this))
    , m_readout(new QLabel(this))
    , m_timer(new QTimer(this))
{
    m_slider->setObjectName(QStringLiteral("previewSlider"));
    m_slider->setRange(0, kSliderSteps);
    m_slider->setToolTip(tr("Lever position along the stroke"));
    m_play->setObjectName(QStringLiteral("previewPlay"));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play the stroke at the servo's predicted speed (slowed down)"));
    m_play->setCheckable(true);
    m_slowdown->setRange(1, 200);
    m_slowdown->setPrefix(tr("×"));
    m_slowdown->setSuffix(tr(" slower"));
    m_slowdown->setValue(settings::value(settings::kPreviewSlowdown).toInt());
    m_readout->setObjectName(QStringLiteral("previewReadout"));
    m_readout->setWordWrap(true);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_timer->setInterval(15);

    auto *row = new QHBoxLayout;
    row->addWidget(m_play);
    row->addWidget(m_slider, 1);
    row->addWidget(m_slowdown);
    auto *column = new QVBoxLayout;
    column->addLayout(row);
    column->addWidget(new ReadoutHost(m_readout, this)); // changes on every drag step: no relayout
    column->addStretch();
    m_outer = new QHBoxLayout(this);
    m_outer->setContentsMargins(6, 4, 6, 4);
    m_outer->addLayout(column, 1);

    connect(m_slider, &QSlider::valueChanged, this, &StrokePreview::refresh);
    connect(m_play, &QToolButton::toggled, this, [this](bool on) { on ? play() : stop(); });
    connect(m_timer, &QTimer::timeout, this, &StrokePreview::tick);
    connect(m_slowdown, &QSpinBox::valueChanged, this,
            [](int v) { settings::setValue(settings::kPreviewSlowdown, v); });
    connect(m_model, &DesignModel::analysisChanged, this, &StrokePreview::refresh);
    refresh();
}

double StrokePreview::fraction() const
{
    return double(m_slider->value()) / kSliderSteps;
}

void StrokePreview::setFraction(double f)
{
    m_slider->setValue(int(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps)));
}

bool StrokePreview::isPlaying() const
{
    return m_timer->isActive();
}

int StrokePreview::slowdown() const
{
    return m_slowdown->value();
}

void StrokePreview::addSideWidget(QWidget *w)
{
    m_outer->insertWidget(0, w);
}

void StrokePreview::setAngleUnit(AngleUnit unit)
{
    m_unit = unit;
    refresh();
}

void StrokePreview::play()
{
    if (m_timer->isActive())
        return;
    if (m_slider->value() >= kSliderSteps)
        m_slider->setValue(0);
    m_playFrom = fraction();
    m_clock.start();
    m_timer->start();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    QSignalBlocker block(m_play);
    m_play->setChecked(true);
}

void StrokePreview::stop()
{
    m_timer->stop();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    QSignalBlocker block(m_play);
    m_play->setChecked(false);
}

void StrokePreview::tick()
{
    // Played at the predicted, load-aware pace (loadprediction.h), slowed down.
    const DesignAnalysis &a = m_model->analysis();
    const double latency = designServo(a.design).ok() ? designServo(a.design)->latency : 0.0;
    const double motion = a.load.strokeTime - latency;
    const double duration = std::max(motion, 1e-3) * m_slowdown->value();
    const double f = m_playFrom + m_clock.elapsed() / 1000.0 / duration;
    setFraction(f);
    if (f >= 1.0)
        stop();
}

void StrokePreview::refresh()
{
    const DesignAnalysis &a = m_model->analysis();
    const Stroke &s = a.stroke;
    const double delta = std::isfinite(s.deltaThetaA) ? s.deltaThetaA : 0.0;
    if (!a.valid || delta <= 0) {
        m_readout->setText(tr("No stroke to preview: %1").arg(a.problem(m_unit)));
        Q_EMIT previewAngleChanged(std::nullopt);
        return;
    }
    const double f = fraction();
    const double theta = a.thetaA0 + f * delta;
    const Geometry &g = m_model->design().geometry;
    const Pose now = evaluatePose(g, theta);
    const double pulled = now.valid && a.startPose.valid ? now.length - a.startPose.length : 0.0;
    const LoadPrediction &load = a.load;
    const Design &d = m_model->design();
    m_readout->setText(tr("θ_A %1 (+%2) · pulled %3 of %4 · cos φ %5\nPredicted stroke time %6 (flexion %7, force margin %8, %9 at %10 V)")
                           .arg(units::angle(theta, m_unit), units::angle(f * delta, m_unit), units::mm(pulled, 2),
                                units::mm(d.targetPull, 2),
                                now.valid ? units::number(now.cosPhi, 3) : QStringLiteral("—"),
                                units::milliseconds(load.strokeTime), units::milliseconds(load.flexionTime),
                                units::number(load.forceMarginMin, 2), d.servoModel)
                           .arg(units::number(d.supplyVoltage, 1)));
    Q_EMIT previewAngleChanged(f > 0 ? std::optional<double>(theta) : std::nullopt);
}

} // namespace dextra
