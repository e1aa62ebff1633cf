// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/speedtestpanel.h"

#include "control/wrappedlabel.h"
#include "common/plotwidget.h"
#include "common/units.h"

#include "dextra/formats/file.h"
#include "dextra/formats/speedtesttable.h"

#include <QColor>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace dextra {

SpeedTestPanel::SpeedTestPanel(QWidget *parent)
    : QWidget(parent)
    , m_motor(new QComboBox)
    , m_trialCount(new QSpinBox)
    , m_run(new QPushButton(tr("Run speed test")))
    , m_csv(new QPushButton(tr("Export CSV…")))
    , m_png(new QPushButton(tr("Export PNG…")))
    , m_progress(new QProgressBar)
    , m_plot(new PlotWidget)
    , m_table(new QTableWidget(0, 3))
    , m_trials(new QTableWidget(0, 5))
    , m_excluded(wrappedLabel({}))
{
    setObjectName(QStringLiteral("speedTestPanel"));
    m_motor->addItem(tr("Motor 1 (ID 1)"), 1);
    m_motor->addItem(tr("Motor 2 (ID 2)"), 2);
    m_trialCount->setRange(1, 200);
    m_trialCount->setValue(20);
    m_trialCount->setSuffix(tr(" trials"));
    m_run->setObjectName(QStringLiteral("runSpeedTest"));
    m_run->setToolTip(tr("Flexion then extension, N times, between the motor's extension and flexion goals. "
                         "Esc stops it."));
    connect(m_run, &QPushButton::clicked, this, [this] {
        m_progress->setValue(0);
        m_progress->setMaximum(m_trialCount->value());
        Q_EMIT runRequested(m_motor->currentData().toInt(), m_trialCount->value());
    });
    m_csv->setObjectName(QStringLiteral("exportSpeedTestCsv"));
    m_png->setObjectName(QStringLiteral("exportSpeedTestPng"));
    connect(m_csv, &QPushButton::clicked, this, &SpeedTestPanel::exportCsv);
    connect(m_png, &QPushButton::clicked, this, &SpeedTestPanel::exportPng);
    m_csv->setEnabled(false);
    m_png->setEnabled(false);

    m_plot->setTitle(tr("Normalised flex signal, mean ± std over the trials (Fig. 9)"));
    m_plot->setAxisTitles(tr("time since the command (ms)"), tr("flexion (0–1)"));
    // The bands first, so the mean lines are drawn on top of them.
    const QColor flexColour(0x1565c0), extColour(0xef6c00);
    m_bands[0] = m_plot->addBand(tr("Flexion ± std"), flexColour);
    m_bands[1] = m_plot->addBand(tr("Extension ± std"), extColour);
    // Medium lines: the trials hardly vary (as in the paper), and a bold line would hide the band.
    m_series[0] = m_plot->addSeries(tr("Flexion"), flexColour, PlotWidget::Style::Solid);
    m_series[1] = m_plot->addSeries(tr("Extension"), extColour, PlotWidget::Style::Solid);
    m_plot->setYTicks(0, 0.25);

    m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("Mean (ms)"), tr("Std (ms)")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->verticalHeader()->setVisible(false);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setMinimumWidth(380);
    m_table->setMaximumWidth(460);
    m_trials->setObjectName(QStringLiteral("speedTestTrials"));
    m_trials->setHorizontalHeaderLabels({tr("Trial"), tr("Latency (ms)"), tr("Motor flexion (ms)"), tr("Flexion (ms)"), tr("Outlier")});
    m_trials->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_trials->horizontalHeader()->setSectionResizeMode(4, QHeaderView::Stretch);
    m_trials->verticalHeader()->setVisible(false);
    m_trials->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_trials->setWordWrap(false);
    m_trials->setMinimumWidth(380);
    m_trials->setMaximumWidth(460);
    m_excluded->setObjectName(QStringLiteral("speedTestExcluded"));
    m_excluded->setMaximumWidth(460);

    auto *controls = new QHBoxLayout;
    controls->addWidget(m_motor);
    controls->addWidget(m_trialCount);
    controls->addWidget(m_run);
    controls->addWidget(m_progress, 1);
    controls->addWidget(m_csv);
    controls->addWidget(m_png);
    auto *body = new QHBoxLayout;
    body->addWidget(m_plot, 1);
    auto *tables = new QVBoxLayout;
    tables->addWidget(m_table);
    tables->addWidget(m_excluded);
    tables->addWidget(m_trials, 1);
    body->addLayout(tables);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(body, 1);
    layout->addWidget(wrappedLabel(tr("Thresholds: flexion from 5 % to 95 % of the flex signal, extension from 95 % to 5 %; "
                                      "latency from the encoder (√d extrapolation of the first motion).")));
    setLinkUp(false);
}

void SpeedTestPanel::setLinkUp(bool up)
{
    m_run->setEnabled(up);
}

void SpeedTestPanel::setProgress(int done, int total)
{
    m_progress->setMaximum(total);
    m_progress->setValue(done);
}

void SpeedTestPanel::showResult(const SpeedTestResult &r)
{
    m_result = r;
    m_haveResult = true;
    m_csv->setEnabled(true);
    m_png->setEnabled(true);
    const auto band = [this, &r](const std::vector<MeanStd> &b, int which) {
        QList<QPointF> mean, lo, hi;
        for (std::size_t i = 0; i < b.size() && i < r.bandTime.size(); ++i) {
            const double t = r.bandTime[i] * 1000;
            // A non-finite point never reaches the plot (PlotWidget drops it too).
            if (!std::isfinite(t) || !std::isfinite(b[i].mean) || !std::isfinite(b[i].std))
                continue;
            mean.append({t, b[i].mean});
            lo.append({t, b[i].mean - b[i].std});
            hi.append({t, b[i].mean + b[i].std});
        }
        m_plot->setSeriesData(m_series[which], mean);
        m_plot->setBandData(m_bands[which], lo, hi);
    };
    band(r.flexionBand, 0);
    band(r.extensionBand, 1);
    m_plot->fitRanges();
    // 0…1 with a little room for the overshoot on the palm and the band; fitRanges' nice steps
    // would give −0.5…1.5 for a signal just past 0 and 1. A signal far outside stays fitted.
    double lo = 0, hi = 1;
    for (int b = 0; b < 2; ++b) {
        for (const QPointF &p : m_plot->bandLower(m_bands[b]))
            lo = std::min(lo, p.y());
        for (const QPointF &p : m_plot->bandUpper(m_bands[b]))
            hi = std::max(hi, p.y());
    }
    if (lo >= -0.1 && hi <= 1.1)
        m_plot->setYRange(-0.1, 1.1);
    const struct { QString name; MeanStd value; bool flex; } rows[] = {
        {tr("Response latency"), r.latency, false},
        {tr("Extension latency"), r.extensionLatency, false},
        {tr("Flexion (limit to limit)"), r.flexion, true},
        {tr("Extension (limit to limit)"), r.extension, true},
        {tr("Backlash latency"), r.backlash, true},
        {tr("Motor travel, flexion"), r.motorFlexion, false},
        {tr("Motor travel, extension"), r.motorExtension, false},
    };
    m_table->setRowCount(0);
    for (const auto &row : rows) {
        if (row.flex && !r.hasFlex)
            continue;
        const int i = m_table->rowCount();
        m_table->insertRow(i);
        m_table->setItem(i, 0, new QTableWidgetItem(row.name));
        m_table->setItem(i, 1, new QTableWidgetItem(units::number(row.value.mean * 1000, 1)));
        m_table->setItem(i, 2, new QTableWidgetItem(units::number(row.value.std * 1000, 1)));
    }
    // Every summary row in sight; the trials table below takes the rest of the height.
    m_table->resizeRowsToContents();
    int height = m_table->horizontalHeader()->sizeHint().height() + 2 * m_table->frameWidth();
    for (int i = 0; i < m_table->rowCount(); ++i)
        height += m_table->rowHeight(i);
    m_table->setFixedHeight(height);
    const int n = int(r.trials.size());
    m_excluded->setStyleSheet(r.excludedTrials > 0 ? QStringLiteral("color: #c62828;") : QString());
    m_excluded->setText(r.excludedTrials > 0
                            ? tr("%1 of %n trial(s) excluded from the summary and the band as outliers (reason below).", nullptr, n)
                                  .arg(r.excludedTrials)
                            : tr("All %n trial(s) in the summary: no outliers.", nullptr, n));
    m_trials->setRowCount(0);
    const auto msOrDash = [](double seconds, bool valid) {
        return valid ? units::number(seconds * 1000, 1) : QStringLiteral("—");
    };
    for (int i = 0; i < n; ++i) {
        const TrialTimings &t = r.trials[size_t(i)];
        m_trials->insertRow(i);
        const QString cells[] = {QString::number(i + 1), msOrDash(t.latency, true), msOrDash(t.motorFlexion, t.motorFlexion > 0),
                                 msOrDash(t.flexion, t.hasFlex), t.excluded() ? t.excludedBecause : tr("—")};
        for (int c = 0; c < 5; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (t.excluded()) {
                item->setForeground(QColor(0xc62828));
                item->setToolTip(tr("Excluded from the summary: %1").arg(t.excludedBecause));
            }
            m_trials->setItem(i, c, item);
        }
    }
    const QString done = r.hasFlex ? tr("Speed test done: latency %1 ms, flexion %2 ms, extension %3 ms.")
                                         .arg(units::number(r.latency.mean * 1000, 1), units::number(r.flexion.mean * 1000, 1),
                                              units::number(r.extension.mean * 1000, 1))
                                   : tr("Speed test done (no flex sensor): latency %1 ms.").arg(units::number(r.latency.mean * 1000, 1));
    Q_EMIT message(r.excludedTrials > 0 ? done + QLatin1Char(' ') + tr("%n outlier trial(s) excluded.", nullptr, r.excludedTrials)
                                        : done);
}

void SpeedTestPanel::exportCsv()
{
    if (!m_haveResult)
        return;
    const QString filter = tr("CSV files (*.csv)");
    const QString path = m_path ? m_path(filter) : QFileDialog::getSaveFileName(this, tr("Export speed test"), QString(), filter);
    if (path.isEmpty())
        return;
    const Status s = writeFileAtomically(path, speedTestTable(m_result, outlierRuleText(m_result.timingResolution)));
    Q_EMIT message(s ? tr("Saved %1.").arg(path) : s.errorString());
}

void SpeedTestPanel::exportPng()
{
    if (!m_haveResult)
        return;
    const QString filter = tr("PNG images (*.png)");
    const QString path = m_path ? m_path(filter) : QFileDialog::getSaveFileName(this, tr("Export speed-test plot"), QString(), filter);
    if (path.isEmpty())
        return;
    Q_EMIT message(m_plot->savePng(path) ? tr("Saved %1.").arg(path) : tr("Could not write %1.").arg(path));
}

} // namespace dextra
