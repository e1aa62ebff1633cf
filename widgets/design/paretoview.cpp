// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/paretoview.h"

#include "common/plotwidget.h"
#include "common/units.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace dextra {

namespace {

QPointF plotPoint(const ParetoPoint &p)
{
    return {1000 * p.strokeTime, p.forceMargin}; // x in ms
}

} // namespace

ParetoView::ParetoView(DesignModel *model, DesignCanvas *canvas, QWidget *parent)
    : QDialog(parent)
    , m_model(model)
    , m_canvas(canvas)
    , m_plot(new PlotWidget(this))
    , m_points(new QSpinBox(this))
    , m_progress(new QProgressBar(this))
    , m_status(new QLabel(this))
    , m_previewText(new QLabel(this))
    , m_run(new QPushButton(tr("Trace front"), this))
    , m_cancel(new QPushButton(tr("Cancel run"), this))
    , m_apply(new QPushButton(tr("Apply previewed design"), this))
{
    setObjectName(QStringLiteral("paretoDialog"));
    setWindowTitle(tr("Trade-off: stroke time against force margin"));
    setModal(false);

    m_plot->setObjectName(QStringLiteral("paretoPlot"));
    m_plot->setTitle(tr("Pareto front"));
    m_plot->setAxisTitles(tr("Stroke time (ms)"), tr("Force margin min (available / required tension)"));
    m_frontSeries = m_plot->addSeries(tr("Pareto front"), QColor(0x1c, 0x7e, 0xd6), PlotWidget::Style::Solid);
    m_pointSeries = m_plot->addSeries(tr("Designs on the front"), QColor(0x1c, 0x7e, 0xd6), PlotWidget::Style::Marker,
                                      false);
    m_previewSeries = m_plot->addSeries(tr("Previewed"), QColor(0x2b, 0x8a, 0x3e), PlotWidget::Style::Marker);
    m_currentSeries = m_plot->addSeries(tr("Current design"), QColor(0xc2, 0x25, 0x5c), PlotWidget::Style::Marker);
    m_plot->setMessage(tr("Trace the front to see how much faster a stroke gets for each bit of force margin given up."));

    m_points->setObjectName(QStringLiteral("paretoPoints"));
    m_points->setRange(2, 200);
    m_points->setValue(9);
    m_points->setToolTip(tr("Optimisations along the front, its two ends included"));
    m_progress->setObjectName(QStringLiteral("paretoProgress"));
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    m_status->setObjectName(QStringLiteral("paretoStatus"));
    m_status->setWordWrap(true);
    m_previewText->setObjectName(QStringLiteral("paretoPreview"));
    m_previewText->setWordWrap(true);
    m_previewText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_previewText->setText(tr("Click a point of the front to preview its design on the canvas."));
    m_run->setObjectName(QStringLiteral("paretoRun"));
    m_cancel->setObjectName(QStringLiteral("paretoCancel"));
    m_apply->setObjectName(QStringLiteral("paretoApply"));
    m_run->setDefault(true);

    auto *form = new QFormLayout;
    form->addRow(tr("Points on the front"), m_points);
    auto *buttons = new QDialogButtonBox(this);
    buttons->addButton(m_run, QDialogButtonBox::ActionRole);
    buttons->addButton(m_cancel, QDialogButtonBox::ActionRole);
    buttons->addButton(m_apply, QDialogButtonBox::ActionRole);
    buttons->addButton(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::hide);
    connect(m_run, &QPushButton::clicked, this, &ParetoView::run);
    connect(m_cancel, &QPushButton::clicked, this, &ParetoView::cancel);
    connect(m_apply, &QPushButton::clicked, this, &ParetoView::applyPreview);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_previewText);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);
    resize(640, 560);

    connect(m_plot, &PlotWidget::clicked, this, [this](const QPointF &, const QPoint &pos) { onPlotClicked(pos); });
    m_job.onProgress([this](const ParetoProgress &p) {
        m_progress->setMaximum(std::max(p.maxEvaluations, 1));
        m_progress->setValue(std::min(p.evaluation, m_progress->maximum()));
        m_status->setText(tr("Optimisation %1 of %2, %3 designs so far").arg(p.run).arg(p.runs).arg(p.pointsFound));
    });
    m_job.onFinished([this](Result<ParetoFront> front) { onFinished(outcomeOf(std::move(front), &ParetoOutcome::front)); });
    connect(m_model, &DesignModel::analysisChanged, this, &ParetoView::showCurrentDesign);
    setRunning(false);
    showCurrentDesign();
}

void ParetoView::setSpec(const DesignOptimizationSpec &base)
{
    m_base = base;
}

ParetoSpec ParetoView::spec() const
{
    ParetoSpec s;
    s.base = m_base;
    s.points = m_points->value();
    return s;
}

void ParetoView::run()
{
    if (m_job.isRunning())
        return;
    m_job.start([design = m_model->design(), spec = spec()](auto &run) {
        return paretoFront(design, spec, [&run](const ParetoProgress &p) {
            run.progress(p);
            return !run.isCancelled();
        });
    });
    setRunning(true);
    clearPreview();
    m_progress->setValue(0);
    m_status->setText(tr("Starting…"));
}

void ParetoView::cancel()
{
    if (m_job.isRunning()) {
        m_job.cancel();
        m_status->setText(tr("Cancelling…"));
    }
}

void ParetoView::setRunning(bool running)
{
    m_run->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_points->setEnabled(!running);
    m_apply->setEnabled(!running && m_preview.has_value());
}

void ParetoView::onFinished(const ParetoOutcome &outcome)
{
    if (!outcome.ok) {
        m_front = {};
        m_status->setText(tr("Not run: %1").arg(outcome.error));
    } else {
        m_front = outcome.front;
        m_progress->setValue(m_front.cancelled ? m_progress->value() : m_progress->maximum());
        m_status->setText(m_front.points.empty() ? tr("No front: %1").arg(m_front.message) : m_front.message);
    }
    setRunning(false);
    showFront();
    Q_EMIT finished(outcome);
}

void ParetoView::showFront()
{
    QList<QPointF> points;
    for (const ParetoPoint &p : m_front.points)
        points << plotPoint(p);
    m_plot->setSeriesData(m_frontSeries, points);
    m_plot->setSeriesData(m_pointSeries, points);
    m_plot->setSeriesData(m_previewSeries, {});
    m_plot->setMessage(points.isEmpty() ? (m_front.message.isEmpty() ? tr("No front.") : m_front.message) : QString());
    m_plot->fitRanges(0.08, PlotWidget::Fit::Tight);
}

void ParetoView::showCurrentDesign()
{
    // The current design's own numbers, from the core's analysis and load prediction.
    const DesignAnalysis &a = m_model->analysis();
    QList<QPointF> current;
    if (a.valid && a.sweep.feasible()) {
        const LoadPrediction load = predictLoad(a.design, a.sweep.best);
        if (load.closes)
            current << QPointF(1000 * load.strokeTime, load.forceMarginMin);
    }
    m_plot->setSeriesData(m_currentSeries, current);
}

QPoint ParetoView::pointPosition(int index) const
{
    if (index < 0 || index >= int(m_front.points.size()))
        return {};
    return m_plot->valueToPlotArea(plotPoint(m_front.points[size_t(index)]));
}

void ParetoView::onPlotClicked(const QPoint &pos)
{
    int best = -1;
    double bestDistance = kPickRadius;
    for (int i = 0; i < int(m_front.points.size()); ++i) {
        const QPoint d = pointPosition(i) - pos;
        const double distance = std::hypot(double(d.x()), double(d.y()));
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = i;
        }
    }
    if (best >= 0)
        previewPoint(best);
}

void ParetoView::previewPoint(int index)
{
    if (index < 0 || index >= int(m_front.points.size()))
        return;
    m_preview = index;
    const ParetoPoint &p = m_front.points[size_t(index)];
    m_plot->setSeriesData(m_previewSeries, {plotPoint(p)});
    const Geometry &g = p.design.geometry;
    m_previewText->setText(tr("Previewed: stroke time %1, force margin %2, J %3 · R_A %4 · R_B %5 · H %6 · L %7")
                               .arg(units::milliseconds(p.strokeTime), units::number(p.forceMargin, 3),
                                    units::number(p.costJ, 5), units::mm(g.rA, 1), units::mm(g.rB, 1),
                                    units::mm(g.h, 1), units::mm(g.l, 1)));
    if (m_canvas)
        m_canvas->setCandidate(CanvasCandidate{g, p.stroke.thetaA0, p.stroke.deltaThetaA});
    m_apply->setEnabled(!m_job.isRunning());
}

void ParetoView::clearPreview()
{
    m_preview.reset();
    m_plot->setSeriesData(m_previewSeries, {});
    if (m_canvas)
        m_canvas->setCandidate(std::nullopt);
    m_apply->setEnabled(false);
}

void ParetoView::applyPreview()
{
    if (!m_preview)
        return;
    const ParetoPoint &p = m_front.points[size_t(*m_preview)];
    // Only the varied geometry: edits made since the run (servo, load, range) stay.
    DesignState next = m_model->state();
    next.document.design.geometry = p.design.geometry;
    next.document.thetaA0.reset();
    const QString text = tr("Apply Pareto design (%1, margin %2)")
                             .arg(units::milliseconds(p.strokeTime), units::number(p.forceMargin, 3));
    clearPreview();
    m_model->apply(next, text);
}

void ParetoView::hideEvent(QHideEvent *event)
{
    // The ghost belongs to this view: it must not stay on the canvas unexplained.
    clearPreview();
    QDialog::hideEvent(event);
}

} // namespace dextra
