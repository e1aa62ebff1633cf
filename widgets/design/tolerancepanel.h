// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/tolerance.h"

#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace dextra {

class DesignModel;

/// What a band run gave: the band, or the core's error message.
struct ToleranceOutcome
{
    bool ok = false;
    QString error;
    ToleranceBand band;
    bool stale = false; ///< the design was edited during the run: the band is another design's
};

/**
 * The printing-tolerance band of the current design: tolerance, samples, seed
 * and distribution; Run computes the core's computeToleranceBand() on a pool thread with a
 * progress bar and Cancel, and shows the spread of Δθ_A, cos φ0, stroke time and force margin
 * and the probability the print still works. The band belongs to the design it was computed
 * for: any edit clears it (band() becomes nullopt, bandChanged()). GUI thread only.
 */
class TolerancePanel : public QWidget
{
    Q_OBJECT

public:
    explicit TolerancePanel(DesignModel *model, QWidget *parent = nullptr);
    ~TolerancePanel() override;

    const std::optional<ToleranceBand> &band() const { return m_band; }
    bool isRunning() const { return m_running; }

public Q_SLOTS:
    void run();
    void cancel();

Q_SIGNALS:
    /// A band arrived or was cleared.
    void bandChanged();

private:
    void finished(const ToleranceOutcome &outcome);
    void showBand();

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
    QFutureWatcher<ToleranceOutcome> *m_watcher;
    std::shared_ptr<std::atomic_bool> m_cancelRun;
    bool m_running = false;
    std::atomic<quint64> m_generation{0}; ///< bumped by every edit: a band of an older design is dropped
};

} // namespace dextra
