// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/servohealth.h"

#include <QList>
#include <QWidget>

#include <array>
#include <map>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTimer;
class QTreeWidget;

namespace dextra {

class PlotWidget;

/**
 * Servo health in the Control workspace: the trends of temperature, voltage, load and current
 * over the last minutes (bounded, min/mean/max buckets), the alarm list with acknowledge, and
 * the protection guard's settings. It only shows and asks (signals); the workspace sends the
 * settings and acknowledgements to the bus thread, where the one ServoGuard runs. GUI thread.
 */
class HealthPanel : public QWidget
{
    Q_OBJECT

public:
    explicit HealthPanel(QWidget *parent = nullptr);

    /// One sample row at `time` (s, the workspace's continuous clock) into the trends.
    void addRow(const LogRow &row, double time);
    void showAlarms(const QList<Alarm> &alarms);
    const QList<Alarm> &alarms() const { return m_alarms; }
    HealthThresholds thresholds() const;
    ProtectionOptions protection() const;
    const HealthTrends &trends() const { return m_trends; }
    /// Redraws the plots now (otherwise twice a second).
    void refreshPlots();
    PlotWidget *plot(HealthQuantity q) const { return m_plots.at(std::size_t(q)); }

Q_SIGNALS:
    void acknowledgeRequested(int id, dextra::AlarmKind kind);
    void acknowledgeAllRequested();
    /// A setting was changed: the guard's new thresholds and protection.
    void guardChanged(const dextra::HealthThresholds &thresholds, const dextra::ProtectionOptions &protection);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void emitGuard();
    void refreshButtons();

    HealthTrends m_trends{600, 600};
    double m_now = 0;
    QList<Alarm> m_alarms;
    std::array<PlotWidget *, 4> m_plots{};
    std::map<int, int> m_seriesOfId; ///< servo ID → its series (in order of first sample)
    int m_temperatureLimitSeries = -1;
    int m_protectionLimitSeries = -1;
    QTreeWidget *m_alarmList;
    QPushButton *m_acknowledge;
    QPushButton *m_acknowledgeAll;
    QCheckBox *m_enabled;
    QComboBox *m_action;
    QDoubleSpinBox *m_stallTime;
    QDoubleSpinBox *m_maxTemperature;
    QDoubleSpinBox *m_holdingTorque;
    QDoubleSpinBox *m_alarmTemperature;
    QDoubleSpinBox *m_minVoltage;
    QDoubleSpinBox *m_maxVoltage;
    QLabel *m_summary;
    QTimer *m_timer;
};

/// One line for a servo's alarms, e.g. for the servo panel and the status bar.
QString alarmLine(const Alarm &alarm);

} // namespace dextra
