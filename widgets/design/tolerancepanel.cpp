// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/tolerancepanel.h"

#include "design/designmodel.h"
#include "common/readouthost.h"
#include "common/units.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace dextra {

TolerancePanel::TolerancePanel(DesignModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_tolerance(new QDoubleSpinBox(this))
    , m_samples(new QSpinBox(this))
    , m_seed(new QSpinBox(this))
    , m_distribution(new QComboBox(this))
    , m_run(new QPushButton(tr("Run"), this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_progress(new QProgressBar(this))
    , m_result(new QLabel(this))
{
    m_tolerance->setObjectName(QStringLiteral("toleranceMm"));
    m_samples->setObjectName(QStringLiteral("toleranceSamples"));
    m_seed->setObjectName(QStringLiteral("toleranceSeed"));
    m_distribution->setObjectName(QStringLiteral("toleranceDistribution"));
    m_run->setObjectName(QStringLiteral("toleranceRun"));
    m_cancel->setObjectName(QStringLiteral("toleranceCancel"));
    m_progress->setObjectName(QStringLiteral("toleranceProgress"));
    m_result->setObjectName(QStringLiteral("toleranceResult"));

    m_tolerance->setRange(0.01, units::toMm(ToleranceLimits::maxTolerance));
    m_tolerance->setDecimals(2);
    m_tolerance->setSingleStep(0.05);
    m_tolerance->setValue(0.2);
    m_tolerance->setSuffix(tr(" mm"));
    m_tolerance->setToolTip(tr("± band of every printed dimension: R_A, R_B, H, L and the lever's anchor hole"));
    m_samples->setRange(100, 1000000);
    m_samples->setSingleStep(1000);
    m_samples->setValue(10000);
    m_seed->setRange(0, 1 << 30);
    m_seed->setValue(1);
    m_seed->setToolTip(tr("The same seed gives the same band"));
    m_distribution->addItem(tr("uniform"), int(ToleranceDistribution::Uniform));
    m_distribution->addItem(tr("normal (σ = tolerance/3)"), int(ToleranceDistribution::Normal));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_cancel->setEnabled(false);
    m_result->setTextFormat(Qt::RichText);
    m_result->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *form = new QFormLayout;
    form->addRow(tr("Printing tolerance"), m_tolerance);
    form->addRow(tr("Distribution"), m_distribution);
    form->addRow(tr("Samples"), m_samples);
    form->addRow(tr("Seed"), m_seed);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_progress, 1);
    auto *left = new QVBoxLayout;
    left->addLayout(form);
    left->addLayout(buttons);
    left->addStretch();
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(left);
    layout->addWidget(new ReadoutHost(m_result, this), 1);

    connect(m_run, &QPushButton::clicked, this, &TolerancePanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &TolerancePanel::cancel);
    m_job.onProgress([this](int permille) { m_progress->setValue(permille); });
    m_job.onFinished([this](Result<ToleranceBand> band) { finished(std::move(band)); });
    // A band is the band of one design: an edit makes it wrong, so it goes (and a run in flight
    // for the old design is stopped and its result dropped).
    connect(m_model, &DesignModel::stateChanged, this, [this] {
        const bool running = m_job.isRunning();
        m_job.discard();
        showRunning();
        // Only when there was something to take back: a new text lays the window out again,
        // which a drag must not do on every move.
        if (m_band || running) {
            m_band.reset();
            Q_EMIT bandChanged();
            m_result->setText(tr("The design changed: Run again for its band."));
        }
    });
    m_result->setText(tr("Run draws the printed hands and shows how much their strokes spread."));
}

void TolerancePanel::run()
{
    if (m_job.isRunning())
        return;
    ToleranceSpec spec;
    spec.tolerance = units::fromMm(m_tolerance->value());
    spec.samples = m_samples->value();
    spec.seed = std::uint64_t(m_seed->value());
    spec.distribution = ToleranceDistribution(m_distribution->currentData().toInt());
    // The band holds the start angle the user sees: a manual θ_A0 when one is chosen.
    spec.thetaA0 = m_model->state().document.thetaA0;
    const Design design = m_model->design();
    m_progress->setValue(0);
    m_job.start([design, spec](auto &run) {
        return computeToleranceBand(design, spec, run.cancelFlag(), [&run](int done, int total) {
            run.progress(int(1000.0 * done / std::max(1, total)));
            return true;
        });
    });
    showRunning();
}

void TolerancePanel::cancel()
{
    m_job.cancel();
}

void TolerancePanel::showRunning()
{
    m_run->setEnabled(!m_job.isRunning());
    m_cancel->setEnabled(m_job.isRunning());
}

void TolerancePanel::finished(Result<ToleranceBand> band)
{
    showRunning();
    if (!band) {
        m_result->setText(band.errorString().toHtmlEscaped());
        return;
    }
    if (band->cancelled) {
        m_result->setText(tr("Cancelled after %1 of %2 samples.").arg(band->completed).arg(band->spec.samples));
        return;
    }
    m_progress->setValue(1000);
    m_band = std::move(band).value();
    showBand();
    Q_EMIT bandChanged();
}

void TolerancePanel::showBand()
{
    const ToleranceBand &b = *m_band;
    const auto row = [](const QString &name, const Spread &s, double scale, int decimals) {
        return QStringLiteral("<tr><td>%1</td><td align=right>%2</td><td align=right>%3</td><td align=right>%4 – %5</td>"
                              "<td align=right>%6 – %7</td></tr>")
            .arg(name, units::number(s.mean * scale, decimals), units::number(s.std * scale, decimals),
                 units::number(s.q05 * scale, decimals), units::number(s.q95 * scale, decimals),
                 units::number(s.min * scale, decimals), units::number(s.max * scale, decimals));
    };
    const double degrees = units::toAngle(1.0, AngleUnit::Degrees);
    QString html = QStringLiteral("<table cellspacing=0 cellpadding=2><tr><th></th><th>%1</th><th>%2</th><th>%3</th>"
                                  "<th>%4</th></tr>")
                       .arg(tr("mean"), tr("std"), tr("5–95 %"), tr("min – max"));
    html += row(tr("Δθ_A (°)"), b.deltaThetaA, degrees, 3);
    html += row(tr("cos φ0"), b.cosPhi0, 1, 4);
    html += row(tr("stroke time (ms)"), b.strokeTime, 1000, 1);
    html += row(tr("force margin (×)"), b.forceMargin, 1, 2);
    html += QStringLiteral("</table><p>");
    html += tr("Still feasible: <b>%1 %</b> of %2 prints; the finger closes in <b>%3 %</b>.")
                .arg(units::number(100 * b.feasibleProbability, 1))
                .arg(b.completed)
                .arg(units::number(100 * b.closesProbability, 1));
    html += QStringLiteral("</p>");
    m_result->setText(html);
}

} // namespace dextra
