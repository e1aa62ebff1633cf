// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/session.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QThread>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <utility>

class QTimer;

namespace dextra {

/**
 * What a bus request is for. Requests waiting for the bus run in this order (the emergency
 * stop first), and in the order they were submitted within one priority; the logger's rows
 * are taken only when nothing else waits. A request already running is not interrupted, but the
 * long ones (scans, the speed test) stop at the emergency stop's abort flag.
 */
enum class BusPriority { EmergencyStop, Safety, Motion, Wizard, Scan, Logging };

/**
 * The program's BusSession in a thread of its own, so the GUI never waits for the bus: the
 * thin adapter between the session and Qt. Every use of the bus is a request submitted with its
 * priority, run on the bus thread against the session (the only way in: the session is never
 * reachable from another thread); everything the session reports comes back as a signal,
 * samples in batches (about every 20 ms). A timer drives the session's step() while it logs or
 * watches the servos' health; while it waits for the next row, a request submitted meanwhile
 * wakes it.
 */
class BusWorker : public QObject
{
    Q_OBJECT

public:
    explicit BusWorker(LinkFactory links = serialLink, QObject *parent = nullptr);
    ~BusWorker() override;

    using Job = std::function<void(BusSession &)>;
    /// Thread-safe: `job` runs on the bus thread once every request of a higher priority
    /// (and every earlier one of the same priority) has run. `source` names the part of the
    /// program that sends it, for the bus monitor.
    void submit(BusPriority priority, Job job, const QString &source = {});
    /// Thread-safe: aborts long operations and queues the emergency stop ahead of everything.
    void requestEmergencyStop();
    /// Requests submitted but not yet run (thread-safe).
    int pendingJobs() const;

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
    /// The line's baud rate changed (a scan across rates, a baud write the link followed).
    void baudChanged(int baud);
    /// The outcome of an ID change (also reported as info / commandFailed), for the wizard.
    void idChangeDone(int oldId, int newId, bool ok, const QString &message);
    /// The outcome of a midpoint calibration (also reported as info / commandFailed).
    void midpointDone(int id, bool ok, const QString &message);
    /// The bus carried a calibration along with an ID or offset change: the calibrations now
    /// in force, in the order they were given (for the design file's `motors`).
    void calibrationsCarried(const QList<dextra::MotorCalibration> &calibrations);
    /// An alarm began (also in the recording's events and the alarm list).
    void alarmRaised(const dextra::Alarm &alarm);
    /// The guard acted (what, whether the bus took it, the log's event, the text for the user;
    /// the text is also sent as info()).
    void guardActed(const dextra::GuardReport &report);
    /// The alarms listed now: raised, cleared or acknowledged.
    void alarmsChanged(const QList<dextra::Alarm> &alarms);

private:
    void runNextJob();
    void tick();
    /// The step timer follows what the session has scheduled (a log's rate, a health watch).
    void followSchedule();

    /// What the session reports, in the bus thread, passed on as the worker's signals.
    class Relay : public BusSession::Observer
    {
    public:
        explicit Relay(BusWorker &worker) : m_worker(worker) {}
        void connected(const QString &description) override;
        void disconnected(const QString &reason) override;
        void servosFound(const std::vector<ServoInfo> &servos) override;
        void samples(const std::vector<LogRow> &rows) override;
        void registerRead(int id, int address, int value) override;
        void commandFailed(const QString &message) override;
        void info(const QString &message) override;
        void emergencyStopDone(bool confirmed, const QString &message) override;
        void countersChanged(const BusCounters &counters) override;
        void pollingChanged(bool running) override;
        void baudChanged(int baud) override;
        void idChangeDone(int oldId, int newId, bool ok, const QString &message) override;
        void midpointDone(int id, bool ok, const QString &message) override;
        void calibrationsCarried(const std::vector<MotorCalibration> &calibrations) override;
        void alarmRaised(const Alarm &alarm) override;
        void guardActed(const GuardReport &report) override;
        void alarmsChanged(const std::vector<Alarm> &alarms) override;
        void speedTestProgress(int trialsDone, int trials) override;
        void speedTestDone(const SpeedTestResult &result) override;

    private:
        BusWorker &m_worker;
    };

    Relay m_relay{*this};
    BusSession m_session;
    QTimer *m_timer = nullptr;
    mutable std::mutex m_jobsMutex;
    std::condition_variable m_jobQueued; ///< notified by submit(): wakes the session waiting for its next row
    struct QueuedJob
    {
        Job job;
        QString source;
    };
    std::map<std::pair<int, std::uint64_t>, QueuedJob> m_jobs; ///< (priority, submission) → job
    std::uint64_t m_jobsSubmitted = 0;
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
Q_DECLARE_METATYPE(dextra::GuardReport)
