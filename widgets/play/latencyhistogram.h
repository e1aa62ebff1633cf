// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

#include <vector>

class QChart;
class QChartView;
class QBarSet;
class QBarSeries;
class QBarCategoryAxis;
class QValueAxis;
class QTimer;

namespace dextra {

/**
 * Live histogram of throw latencies (ms) — the only Qt Charts user of the Play workspace
 * (Charts is deprecated from Qt 6.10: replace this one class). Redraws at most every
 * 100 ms however fast throws come.
 */
class LatencyHistogram : public QWidget
{
    Q_OBJECT
public:
    explicit LatencyHistogram(QWidget *parent = nullptr);

    /// Bins of `binMs` from 0; the last bin is the overflow (≥ bins·binMs).
    void setBinning(double binMs, int bins);
    /// Replaces the data: latencies in seconds.
    void setSamples(const std::vector<double> &seconds);
    const std::vector<int> &counts() const { return m_counts; }

private:
    void redraw();

    double m_binMs = 10;
    int m_bins = 25;
    std::vector<double> m_samples;
    std::vector<int> m_counts;
    QChartView *m_view;
    QBarSet *m_set;
    QBarSeries *m_series;
    QBarCategoryAxis *m_axisX;
    QValueAxis *m_axisY;
    QTimer *m_throttle;
};

} // namespace dextra
