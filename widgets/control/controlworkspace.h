// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/datalogger.h"
#include "dextra/design/designfile.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/common/servounits.h"

#include <QList>
#include <QPointF>
#include <QPointer>
#include <QStringList>
#include <QWidget>

#include <functional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace dextra {

class BackupPanel;
class BusSession;
class BusMonitorPanel;
class HealthPanel;
class BusWorker;
class HandConnection;
enum class BusPriority;
class RecordingPlot;
class ServoPanel;
class SpeedTestPanel;
class ControlTablePanel;
class CalibrationPanel;
class CalibrationWizard;
struct BusCounters;
struct ServoInfo;

/**
 * The Control workspace: connect to the hand (a serial port or the simulated hand,
 * the default), scan, one panel per servo (live feedback, torque, jog, slider, extension /
 * flexion), Rock / Paper / Scissors (motor 1 drives index and middle, motor 2 the others),
 * speed and acceleration, a live position plot with command markers, CSV recording, and an
 * emergency stop (Esc or the red button) that switches torque off on every servo.
 *
 * The bus is the program's one HandConnection (its own thread), shared with Play and the
 * Design workspace's twin; this widget only sends requests (BusPriority: torque and the
 * emergency stop first, then jogs and gestures, scans, the logger's polls) and shows results,
 * so a busy bus never stalls the GUI. Soft limits are enforced by the bus: a goal outside
 * them is refused and the message shown. GUI thread only.
 */
class ControlWorkspace : public QWidget
{
    Q_OBJECT

public:
    /// `hand`: the program's connection (not owned); null: the workspace makes its own.
    explicit ControlWorkspace(HandConnection *hand = nullptr, QWidget *parent = nullptr);
    ~ControlWorkspace() override;

    /// Calibrations (soft limits, step ↔ θ_A) of the two motors, e.g. from the design file.
    void setCalibrations(const QList<MotorCalibration> &calibrations);
    /// Extension / flexion goals of a motor (0 or 1); default: the published firmware's.
    void setStrokeSteps(int motor, int extension, int flexion);
    /// The design's operating point: the stroke the calibration wizard applies and each motor's
    /// extension and flexion steps. None: `why` says why the design gives no poses, and the
    /// motors' Extension and Flexion are off.
    void setOperatingPoint(const std::optional<OperatingPoint> &op, const QString &why = {});
    bool isConnected() const { return m_connected; }
    /// The emergency stop is latched: the banner shows and nothing that moves is enabled.
    bool emergencyStopLatched() const { return m_stopLatched; }
    /// Where "Record…" writes (default: a file dialog); empty = cancelled. For tests.
    void setRecordPathProvider(std::function<QString()> provider) { m_recordPath = std::move(provider); }
    ServoPanel *servoPanel(int motor) const;
    SpeedTestPanel *speedTestPanel() const { return m_speedTest; }
    ControlTablePanel *controlTablePanel() const { return m_table; }
    CalibrationPanel *calibrationPanel() const { return m_calibration; }
    BusMonitorPanel *busMonitorPanel() const { return m_monitor; }
    BackupPanel *backupPanel() const { return m_backup; }
    HealthPanel *healthPanel() const { return m_health; }
    /// The open calibration wizard, or null.
    CalibrationWizard *calibrationWizard() const;
    /// The design's stroke, for the calibration's reference angle and "apply design".
    void setDesignStroke(const Stroke &stroke);
    /// The open design file: recorded CSVs carry it (and its calibrations) in their header.
    void setDesignDocument(const DesignDocument &doc);
    /// Plot points (time s, position steps) of a motor, for tests.
    QList<QPointF> plotData(int motor) const;
    /// The worker in the bus thread: queued or blocking-queued calls only. For tests.
    BusWorker *busWorker() const;
    HandConnection *handConnection() const { return m_hand; }

public Q_SLOTS:
    /// "sim" (the simulated hand) or a serial port path.
    void connectToHand(const QString &port = QStringLiteral("sim"));
    void disconnectFromHand();
    /// Connect to the port chosen in the workspace, or disconnect when connected.
    void toggleConnection();
    void emergencyStop();
    /// Clears a latched emergency stop (the Resume button).
    void resume();
    void rock();
    void paper();
    void scissors();
    /// Opens (or raises) the calibration wizard; modeless, on the same bus.
    void openCalibrationWizard();

Q_SIGNALS:
    void statusMessage(const QString &text);
    void connectionChanged(bool connected);
    /// The measured lever angle of a motor (the live twin on the design canvas), ≤ 25 Hz.
    void leverAngleMeasured(int motor, double thetaA);
    /// New calibrations built in the Calibration tab: for the design file's `motors` section.
    void calibrationsChanged(const QList<dextra::MotorCalibration> &calibrations);

protected:
    void keyPressEvent(QKeyEvent *event) override;

private:
    void buildUi();
    void refreshPorts();
    void onConnected(const QString &description);
    void onDisconnected(const QString &reason);
    void onServosFound(const QList<ServoInfo> &servos);
    void onSamples(const QList<LogRow> &rows);
    void onCounters(const BusCounters &c);
    void say(const QString &text);
    void sendGoal(int id, int step);
    void sendJog(int id, int delta);
    /// Enables what moves the hand only while servos answer and no emergency stop is latched.
    void refreshMotionControls();
    void sendGoals(const QList<int> &ids, const QList<int> &steps);
    void restartPolling(const QString &csvPath);
    void toggleRecording();
    void refreshPlot();
    /// Hands the traces to the live plot; `follow`: let it move to the newest samples.
    void showLiveData(bool follow);
    void selectMotor(int motor);

    /// Queues `job` on the bus at `priority`.
    void onBus(BusPriority priority, std::function<void(BusSession &)> job);

    HandConnection *m_hand;
    QList<MotorCalibration> m_calibrations;
    ServoPanel *m_panels[2];
    QComboBox *m_port;
    QComboBox *m_baud;
    QPushButton *m_connect;
    QPushButton *m_scan;
    QCheckBox *m_scanAllBauds;
    QString m_scanRange; ///< what the last scan covered, for its message
    QPushButton *m_stop;
    QPushButton *m_resume;
    QLabel *m_stopBanner;
    QSpinBox *m_speed;
    QSpinBox *m_acceleration;
    QComboBox *m_jogStep;
    QDoubleSpinBox *m_rate;
    QPushButton *m_record;
    QCheckBox *m_pausePlot;
    QLabel *m_status;
    QLabel *m_counters;
    QList<QPushButton *> m_gestures;
    RecordingPlot *m_plot;
    SpeedTestPanel *m_speedTest;
    ControlTablePanel *m_table;
    CalibrationPanel *m_calibration;
    BusMonitorPanel *m_monitor;
    BackupPanel *m_backup;
    HealthPanel *m_health;
    QPointer<CalibrationWizard> m_wizard;
    Stroke m_designStroke;
    QTimer *m_plotTimer;
    std::vector<double> m_traceTime[2];     ///< plot time of each intact sample, s
    std::vector<double> m_tracePosition[2]; ///< its position, steps
    std::vector<double> m_markerTimes;      ///< commands sent
    QStringList m_markerTexts;
    double m_latestTheta[2] = {0, 0};
    bool m_haveTheta[2] = {false, false};
    double m_timeOffset = 0;   ///< plot time of the present logger's 0
    double m_lastTime = 0;     ///< plot time of the newest row
    double m_lastRowTime = 0;  ///< the newest row's own (logger) time
    bool m_connected = false;
    bool m_recording = false;
    bool m_stopLatched = false;
    bool m_servosAnswer = false; ///< the last scan found a calibrated motor
    int m_selected = 0;
    QList<int> m_ids;
    std::function<QString()> m_recordPath;
};

} // namespace dextra
