// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/design/tolerance.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace dextra {

class DesignModel;

/**
 * The printing-tolerance band of the current design: tolerance, samples, seed
 * and distribution; Run computes the core's computeToleranceBand() as a BackgroundJob with a
 * progress bar and Cancel, and shows the spread of Δθ_A, cos φ0, stroke time and force margin
 * and the probability the print still works. The band belongs to the design it was computed
 * for: any edit clears it (band() becomes nullopt, bandChanged()) and drops a run in flight.
 * GUI thread only.
 */
class TolerancePanel : public QWidget
{
    Q_OBJECT

public:
    explicit TolerancePanel(DesignModel *model, QWidget *parent = nullptr);

    const std::optional<ToleranceBand> &band() const { return m_band; }
    bool isRunning() const { return m_job.isRunning(); }

public Q_SLOTS:
    void run();
    void cancel();

Q_SIGNALS:
    /// A band arrived or was cleared.
    void bandChanged();

private:
    void finished(Result<ToleranceBand> band);
    void showBand();
    void showRunning();

    DesignModel *m_model;
    QDoubleSpinBox *m_tolerance;
    QSpinBox *m_samples;
    QSpinBox *m_seed;
    QComboBox *m_distribution;
    QPushButton *m_run;
    QPushButton *m_cancel;
    QProgressBar *m_progress;
    QLabel *m_result;
    std::optional<ToleranceBand> m_band;
    BackgroundJob<ToleranceBand> m_job; ///< progress in ‰ of the samples
};

} // namespace dextra
