// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/configrestore.h"
#include "dextra/bus/link.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/servohealth.h"
#include "dextra/common/servounits.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

class QTimer;

namespace dextra {

/**
 * What a bus request is for. Requests waiting for the bus run in this order (the emergency
 * stop first), and in the order they were submitted within one priority; the logger's polls
 * run only when nothing else waits. A request already running is not interrupted, but the
 * long ones (scans, the speed test) stop at the emergency stop's abort flag.
 */
enum class BusPriority { EmergencyStop, Safety, Motion, Wizard, Scan, Logging };

/**
 * The servo bus off the GUI thread. A BusWorker lives in its own QThread (BusThread sets
 * that up); every request is a queued slot, every result a signal, so one transaction at a
 * time runs on the bus and the GUI never waits. Samples come in batches (about every 20 ms).
 *
 * Safety: disconnect and a lost link switch torque off where the link still allows it; an
 * emergency stop latches in the BusController until clearEmergencyStop(), across a disconnect
 * and reconnect too. A goal written to a servo with torque off is reported (info), since it
 * moves nothing: torque-on makes the present position the goal. The emergency stop
 * is also reachable without the event loop (requestEmergencyStop(), thread-safe): a running
 * speed test polls the flag between samples.
 */
class BusWorker : public QObject
{
    Q_OBJECT

public:
    explicit BusWorker(LinkFactory links = serialLink, QObject *parent = nullptr);
    ~BusWorker() override;

    /// Thread-safe: aborts long operations and queues emergencyStop() ahead of everything.
    void requestEmergencyStop();

    using Job = std::function<void(BusWorker &)>;
    /// Thread-safe: `job` runs on the bus thread once every request of a higher priority
    /// (and every earlier one of the same priority) has run. `source` names the part of the
    /// program that sends it, for the bus monitor.
    void submit(BusPriority priority, Job job, const QString &source = {});
    /// Bus thread only: every frame from now on goes to `monitor` (null: none), on this
    /// link and the next ones.
    void setMonitor(std::shared_ptr<BusMonitor> monitor);
    /// Requests submitted but not yet run (thread-safe).
    int pendingJobs() const;

    /// Bus thread only: runs `transaction` on the controller. A failure that lost the link is
    /// handled as for every other request (torque off where possible, disconnected()).
    /// Error when not connected.
    Status transact(const std::function<Status(BusController &)> &transaction);
    /// Bus thread only: the present positions of `ids` (steps) and how long ago (s) they were
    /// read. While polling, the newest log row serves when it has every servo intact and is
    /// at most `maxAge` s old, so a reader adds no transaction to the logger's.
    Result<std::pair<double, std::vector<int>>> presentPositions(const std::vector<int> &ids, double maxAge);
    /// Bus thread only: restoreConfigBackup() at the link's rate; like a control-table write,
    /// a calibration carried along is published and the link's new rate kept for reconnects.
    RestoreReport restoreBackup(const ConfigBackup &backup, RestoreOptions options);
    /// Bus thread only: `event` goes into the recording's next row, if one is being made.
    void logEvent(const QString &event);
    /// Bus thread only: the transport's clock (s); 0 when not connected.
    double busTime() const;

    /// Bus thread only: the health alarms' thresholds and the protection guard's settings
    /// (ServoGuard), for every sample the logger or the health watch reads from now on.
    void setGuard(const HealthThresholds &thresholds, const ProtectionOptions &protection);
    const ServoGuard &guard() const { return m_guard; }
    /// Bus thread only: acknowledges one alarm (a protection's held torque is restored).
    void acknowledgeAlarm(int id, dextra::AlarmKind kind);
    void acknowledgeAllAlarms();
    /// Bus thread only: reads the health block (temperature, voltage, status, current) of
    /// `ids` every `interval` s for the guard while the logger does not read it itself (the
    /// kiosk, which throws without logging; a log of the motion block). Empty ids: off.
    void watchHealth(const QList<int> &ids, double interval = 0.2);

public Q_SLOTS:
    /// The link the factory makes for `port` (a serial port; "sim", the simulated hand, where
    /// the program's factory knows it).
    void connectBus(const QString &port, int baud = 1000000);
    void disconnectBus();
    void setCalibrations(const QList<dextra::MotorCalibration> &calibrations);
    /// The open design's file as compact JSON: every CSV recorded from now on carries it in its
    /// header (empty: none).
    void setDesignJson(const QByteArray &json);
    void scan(int first = 0, int last = 20);
    /// Scans at every Feetech baud rate (1 M … 38400), then stays at the rate where most
    /// servos answered (the fastest of a tie; the old rate if none). An e-stop cancels it.
    void scanAllBauds(int first = 0, int last = sts::kMaxId);
    void setTorque(int id, bool on);
    void setGoal(int id, int step, int speed = 0, int acceleration = 0);
    void setGoals(const QList<int> &ids, const QList<int> &steps, int speed = 0, int acceleration = 0);
    /// A relative move from the goal the servo holds (BusController::jog()).
    void jog(int id, int delta, int speed = 0, int acceleration = 0);
    void emergencyStop();
    void clearEmergencyStop();
    /// Starts sync-read polling of `ids` at `rate` Hz; records CSV when csvPath is not empty.
    void startPolling(double rate, const QList<int> &ids, const QString &csvPath = {},
                      int block = int(dextra::LogBlock::Motion));
    void stopPolling();
    void readRegister(int id, int address);
    void writeRegister(int id, int address, int value);
    void changeId(int oldId, int newId);
    void calibrateMidpoint(int id);
    /// The Fig. 9 speed test (polling pauses meanwhile); an emergency stop cancels it.
    void runSpeedTest(int id, int trials);

Q_SIGNALS:
    void speedTestProgress(int trialsDone, int trials);
    void speedTestDone(const dextra::SpeedTestResult &result);
    void connected(const QString &description);
    void disconnected(const QString &reason);
    void servosFound(const QList<dextra::ServoInfo> &servos);
    void samples(const QList<dextra::LogRow> &rows);
    void registerRead(int id, int address, int value);
    /// A command that failed or was refused; the text says what and why.
    void commandFailed(const QString &message);
    void info(const QString &message);
    void emergencyStopDone(bool confirmed, const QString &message);
    void countersChanged(const dextra::BusCounters &counters);
    void pollingChanged(bool running);
    /// The line's baud rate changed (after scanAllBauds()).
    void baudChanged(int baud);
    /// The outcome of changeId() (also reported as info / commandFailed), for the wizard.
    void idChangeDone(int oldId, int newId, bool ok, const QString &message);
    /// The outcome of calibrateMidpoint() (also reported as info / commandFailed).
    void midpointDone(int id, bool ok, const QString &message);
    /// The bus carried a calibration along with an ID or offset change: the calibrations now
    /// in force, in the order setCalibrations() gave them (for the design file's `motors`).
    void calibrationsCarried(const QList<dextra::MotorCalibration> &calibrations);
    /// An alarm began (also in the recording's events and the alarm list).
    void alarmRaised(const dextra::Alarm &alarm);
    /// The guard acted (held, limited the torque, switched it off, restored it): the log's
    /// event and the text for the user (also sent as info()).
    void guardActed(const QString &event, const QString &message);
    /// The alarms listed now: raised, cleared or acknowledged.
    void alarmsChanged(const QList<dextra::Alarm> &alarms);

private:
    void runNextJob();
    void pollOnce();
    bool awaitRow(); ///< waits for the logger's next row; false: a job was queued and goes first
    bool pollRow();  ///< one row and its guard; false: stop this turn (the link failed, the guard acted)
    /// Takes what the bus carried along, keeps it for reconnects, tells the user.
    void publishCarried();
    void flushBatch();
    bool ready();
    void linkFailed(const QString &why);
    /// After a goal was written: says so (info) for every servo whose torque is off.
    void reportTorqueOff(const QList<int> &ids, const QList<int> &steps);
    /// Runs the guard on one row and carries out what it asks; false when the link failed.
    bool guardRow(const LogRow &row);
    void healthTick();
    void publishAlarms();

    LinkFactory m_links;
    std::unique_ptr<Transport> m_transport;
    FlexSource *m_flex = nullptr; ///< the link's flex sensors, if it carries any
    int m_baud = 0;
    std::unique_ptr<BusController> m_bus;
    std::unique_ptr<DataLogger> m_logger;
    QList<MotorCalibration> m_calibrations;
    QByteArray m_designJson;
    QTimer *m_pollTimer = nullptr;
    QList<LogRow> m_batch;
    double m_lastEmit = 0;
    std::atomic<bool> m_abort{false};
    ServoGuard m_guard;
    QTimer *m_healthTimer = nullptr;
    std::vector<int> m_healthIds;
    double m_healthInterval = 0.2;
    double m_lastHealthRead = -1e9; ///< transport time of the last health block read
    std::optional<LogRow> m_latestRow;
    double m_latestRowAt = 0; ///< transport time of m_latestRow
    mutable std::mutex m_jobsMutex;
    std::condition_variable m_jobQueued; ///< notified by submit(): wakes a logger waiting for its next row
    struct QueuedJob
    {
        Job job;
        QString source;
    };
    std::map<std::pair<int, std::uint64_t>, QueuedJob> m_jobs; ///< (priority, submission) → job
    std::shared_ptr<BusMonitor> m_monitor;
    MonitoredTransport *m_tap = nullptr; ///< m_transport, which shows its bytes to m_monitor
    std::uint64_t m_jobsSubmitted = 0;
    /// The emergency stop outlives the connection: a reconnect does not clear it, Resume does.
    bool m_stopLatched = false;
};

/// Owns a BusWorker and its thread; destruction disconnects (torque off) and joins.
class BusThread : public QObject
{
    Q_OBJECT

public:
    explicit BusThread(LinkFactory links, QObject *parent = nullptr);
    ~BusThread() override;
    BusWorker *worker() const { return m_worker; }

private:
    QThread m_thread;
    BusWorker *m_worker;
};

} // namespace dextra

Q_DECLARE_METATYPE(dextra::ServoInfo)
Q_DECLARE_METATYPE(dextra::LogRow)
Q_DECLARE_METATYPE(dextra::BusCounters)
Q_DECLARE_METATYPE(dextra::MotorCalibration)
Q_DECLARE_METATYPE(dextra::SpeedTestResult)
Q_DECLARE_METATYPE(dextra::Alarm)
