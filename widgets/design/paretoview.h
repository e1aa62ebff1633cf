// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/design/pareto.h"

#include <QDialog>

#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QThread;

namespace dextra {

class DesignCanvas;
class DesignModel;
class PlotWidget;

/// What a run of paretoFront() gave: a front, or the core's error message.
struct ParetoOutcome
{
    bool ok = false;
    QString error;
    ParetoFront front;
};

/**
 * The trade-off between speed and strength: the Pareto front of stroke time (x, ms) against force margin (y)
 * over the optimise dialog's variables, bounds and constraints, traced by the core's
 * paretoFront() as a BackgroundJob with progress and Cancel (the destructor cancels and waits).
 * Clicking near a point previews that design: its numbers here and its ghost on the canvas,
 * the document untouched. Apply makes the previewed geometry one undoable step. The current
 * design is marked on the plot. Non-modal; GUI thread only.
 */
class ParetoView : public QDialog
{
    Q_OBJECT

public:
    ParetoView(DesignModel *model, DesignCanvas *canvas, QWidget *parent = nullptr);

    /// The variables, bounds, constraints and NLopt settings to trace the front over.
    void setSpec(const DesignOptimizationSpec &base);
    ParetoSpec spec() const;

    const ParetoFront &front() const { return m_front; }
    std::optional<int> previewIndex() const { return m_preview; }
    bool isRunning() const { return m_job.isRunning(); }
    /// The thread the last run's evaluations ran on (tests check it is not the GUI thread).
    QThread *lastWorkerThread() const { return m_job.lastWorkerThread(); }

    PlotWidget *plot() const { return m_plot; }
    QPushButton *runButton() const { return m_run; }
    QPushButton *cancelButton() const { return m_cancel; }
    QPushButton *applyButton() const { return m_apply; }
    QSpinBox *pointsBox() const { return m_points; }
    QProgressBar *progressBar() const { return m_progress; }
    QLabel *statusLabel() const { return m_status; }
    QLabel *previewLabel() const { return m_previewText; }

    /// Where front point `index` is drawn, in plot()->plotArea() coordinates.
    QPoint pointPosition(int index) const;
    /// How far from a point (pixels) a click still picks it.
    static constexpr int kPickRadius = 14;

public Q_SLOTS:
    void run();
    void cancel();
    void previewPoint(int index);
    void clearPreview();
    void applyPreview();

Q_SIGNALS:
    void finished(const dextra::ParetoOutcome &outcome);

protected:
    void hideEvent(QHideEvent *event) override;

private:
    void onFinished(const ParetoOutcome &outcome);
    void onPlotClicked(const QPoint &pos);
    void showFront();
    void showCurrentDesign();
    void setRunning(bool running);

    DesignModel *m_model;
    DesignCanvas *m_canvas;
    DesignOptimizationSpec m_base;
    ParetoFront m_front;
    std::optional<int> m_preview;

    PlotWidget *m_plot;
    int m_frontSeries = -1;
    int m_pointSeries = -1;
    int m_previewSeries = -1;
    int m_currentSeries = -1;
    QSpinBox *m_points;
    QProgressBar *m_progress;
    QLabel *m_status;
    QLabel *m_previewText;
    QPushButton *m_run;
    QPushButton *m_cancel;
    QPushButton *m_apply;

    BackgroundJob<ParetoFront, ParetoProgress> m_job;
};

} // namespace dextra

Q_DECLARE_METATYPE(dextra::ParetoOutcome)
