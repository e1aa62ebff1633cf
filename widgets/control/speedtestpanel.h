// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/speedtest.h"

#include <QWidget>

#include <functional>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace dextra {

class PlotWidget;

/**
 * The speed test of Fig. 9 in the Control workspace: N trials of flexion then extension;
 * the normalised flex signal's mean ± std over time for flexion and extension (the band),
 * a summary table (latency, flexion, extension, backlash, motor travel; mean ± std), the
 * trials with the outliers flagged (the core's flagOutliers(): shown, left out of the summary
 * and the band, kept in the CSV) and CSV / PNG export. Runs in the bus thread; this panel only asks and shows. GUI thread only.
 */
class SpeedTestPanel : public QWidget
{
    Q_OBJECT

public:
    explicit SpeedTestPanel(QWidget *parent = nullptr);

    void setLinkUp(bool up);
    void setProgress(int done, int total);
    void showResult(const SpeedTestResult &result);
    const SpeedTestResult &result() const { return m_result; }
    /// Asks for an export path (default: a file dialog); for tests.
    void setPathProvider(std::function<QString(const QString &filter)> provider) { m_path = std::move(provider); }
    PlotWidget *plot() const { return m_plot; }
    /// One row per trial: its timings and, for an outlier, why it is left out of the summary.
    QTableWidget *trialsTable() const { return m_trials; }

Q_SIGNALS:
    void runRequested(int id, int trials);
    void message(const QString &text);

private:
    void exportCsv();
    void exportPng();

    QComboBox *m_motor;
    QSpinBox *m_trialCount;
    QPushButton *m_run;
    QPushButton *m_csv;
    QPushButton *m_png;
    QProgressBar *m_progress;
    PlotWidget *m_plot;
    QTableWidget *m_table;
    QTableWidget *m_trials;
    QLabel *m_excluded;
    int m_series[2] = {}; ///< the mean lines: flexion, extension
    int m_bands[2] = {};  ///< mean ± std: flexion, extension
    SpeedTestResult m_result;
    bool m_haveResult = false;
    std::function<QString(const QString &)> m_path;
};

} // namespace dextra
