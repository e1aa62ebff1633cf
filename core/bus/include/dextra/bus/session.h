// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/configrestore.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/link.h"
#include "dextra/bus/servohealth.h"
#include "dextra/bus/speedtest.h"
#include "dextra/common/servounits.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace dextra {

/**
 * The servo bus of one program: the one owner of its link. A session opens the link a port
 * name stands for (LinkFactory), runs every transaction through its BusController (the soft
 * limits, the emergency-stop latch, torque off on failure), records logs, runs the speed test,
 * and feeds every sample it reads to its protection guard (ServoGuard), whose actions it
 * carries out on the bus.
 *
 * Qt-free in its workings (no event loop, no timers, no threads): used from one thread, and
 * driven by step(), which takes the log rows and health reads that are due. The GUI runs it in
 * its own thread behind BusWorker (the priority queue and Qt signals); the command-line tool
 * runs it synchronously. What happens is reported to an Observer, in the bus thread.
 *
 * Safety: a disconnect and a lost link switch torque off where the link still allows it; an
 * emergency stop latches until clearEmergencyStop(), across a reconnect too. A goal written to
 * a servo with torque off is reported (info), since it moves nothing.
 */
class BusSession
{
    Q_DECLARE_TR_FUNCTIONS(dextra::BusSession)

public:
    /// What a session reports, in its own thread. Every method does nothing by default.
    class Observer
    {
    public:
        virtual ~Observer() = default;
        virtual void connected(const QString &description) { (void)description; }
        virtual void disconnected(const QString &reason) { (void)reason; }
        virtual void servosFound(const std::vector<ServoInfo> &servos) { (void)servos; }
        /// Log rows, in batches (about every 20 ms while logging).
        virtual void samples(const std::vector<LogRow> &rows) { (void)rows; }
        virtual void registerRead(int id, int address, int value) { (void)id, (void)address, (void)value; }
        /// A command failed or was refused; the text says what and why.
        virtual void commandFailed(const QString &message) { (void)message; }
        virtual void info(const QString &message) { (void)message; }
        virtual void emergencyStopDone(bool confirmed, const QString &message) { (void)confirmed, (void)message; }
        virtual void countersChanged(const BusCounters &counters) { (void)counters; }
        virtual void pollingChanged(bool running) { (void)running; }
        /// The line's baud rate changed (a scan across rates, a baud write that the link followed).
        virtual void baudChanged(int baud) { (void)baud; }
        virtual void idChangeDone(int oldId, int newId, bool ok, const QString &message)
        {
            (void)oldId, (void)newId, (void)ok, (void)message;
        }
        virtual void midpointDone(int id, bool ok, const QString &message) { (void)id, (void)ok, (void)message; }
        /// An ID or offset change carried a calibration along: the calibrations now in force,
        /// in the order setCalibrations() gave them (for the design file's `motors`).
        virtual void calibrationsCarried(const std::vector<MotorCalibration> &calibrations) { (void)calibrations; }
        /// An alarm began (also written into the recording's events).
        virtual void alarmRaised(const Alarm &alarm) { (void)alarm; }
        /// The guard acted (held, limited the torque, switched it off, restored it).
        virtual void guardActed(const GuardReport &report) { (void)report; }
        /// The alarms listed now: raised, cleared or acknowledged.
        virtual void alarmsChanged(const std::vector<Alarm> &alarms) { (void)alarms; }
        virtual void speedTestProgress(int trialsDone, int trials) { (void)trialsDone, (void)trials; }
        virtual void speedTestDone(const SpeedTestResult &result) { (void)result; }
    };

    /// `links` makes the link a port name stands for (serial ports only by default).
    explicit BusSession(LinkFactory links = serialLink);
    ~BusSession(); ///< disconnects: torque off
    BusSession(const BusSession &) = delete;
    BusSession &operator=(const BusSession &) = delete;

    /// Where events go from now on (not owned; null: nowhere).
    void setObserver(Observer *observer) { m_observer = observer ? observer : &m_silent; }

    // ---- the link ------------------------------------------------------------------------
    /// Opens the link for `port` at `baud`; a link already open is closed first. The error
    /// (also reported as disconnected()) says why the link did not come up.
    Status connectBus(const QString &port, int baud = 1000000);
    void disconnectBus();
    bool isConnected() const { return m_bus && !m_bus->linkLost(); }
    /// The controller of the open link (null when there is none), for a job that needs a
    /// transaction of its own; transact() handles a failure that lost the link.
    BusController *controller() { return m_bus.get(); }
    /// Waits `seconds` on the link's clock (a virtual clock advances; the wall clock sleeps).
    void wait(double seconds);
    /// Runs `transaction` on the controller; a failure that lost the link is handled as for
    /// every other request (torque off where possible, disconnected()). Error when not connected.
    Status transact(const std::function<Status(BusController &)> &transaction);
    /// The transport's clock (s); 0 when not connected.
    double busTime() const;
    /// The line's baud rate as last set or followed.
    int baud() const { return m_baud; }
    /// "simulated hand", "/dev/ttyACM0 at 1000000 baud"; empty when not connected.
    QString description() const;
    /// Options of the next link's controller (timeouts, echo), and of the open one.
    void setBusOptions(const BusOptions &options);
    /// Every frame from now on goes to `monitor` (null: none), on this link and the next ones.
    void setMonitor(std::shared_ptr<BusMonitor> monitor);
    /// The part of the program whose request runs now, as the monitor shows it.
    void setRequestSource(const QString &source);
    /// Flex samples for the logger and the speed test from `source` (a sensor on a port of its
    /// own; not owned) instead of the link's own; null: the link's own.
    void setFlexSource(FlexSource *source) { m_extraFlex = source; }

    // ---- what the bus knows of the hand --------------------------------------------------
    /// Soft limits (and the step ↔ θ mapping) per servo ID, on this link and the next ones.
    void setCalibrations(const std::vector<MotorCalibration> &calibrations);
    const std::vector<MotorCalibration> &calibrations() const { return m_calibrations; }
    /// The open design's file as compact JSON: every log recorded from now on carries it in
    /// its header (empty: none).
    void setDesignJson(const QByteArray &json) { m_designJson = json; }
    /// The health alarms' thresholds and the protection guard's settings, for every sample read
    /// from now on.
    void setGuard(const HealthThresholds &thresholds, const ProtectionOptions &protection);
    const ServoGuard &guard() const { return m_guard; }
    /// Acknowledges one alarm (a protection's held torque is restored).
    void acknowledgeAlarm(int id, AlarmKind kind);
    void acknowledgeAllAlarms();
    /// Reads the health block of `ids` every `interval` s for the guard while no log reads it
    /// (the kiosk, which throws without logging). Empty ids: off.
    void watchHealth(const std::vector<int> &ids, double interval = 0.2);

    // ---- commands ------------------------------------------------------------------------
    std::vector<ServoInfo> scan(int first = 0, int last = 20);
    /// Scans at every Feetech baud rate (1 M … 38400), then stays at the rate where most
    /// servos answered (the fastest of a tie; the old rate if none). An abort cancels it.
    std::vector<ServoInfo> scanAllBauds(int first = 0, int last = sts::kMaxId);
    Status setTorque(int id, bool on);
    Status setGoal(int id, int step, int speed = 0, int acceleration = 0);
    Status setGoals(const std::vector<GoalCommand> &goals, int speed = 0, int acceleration = 0);
    /// A relative move from the goal the servo holds (BusController::jog()).
    Result<JogResult> jog(int id, int delta, int speed = 0, int acceleration = 0);
    /// Torque off on every servo, latched until clearEmergencyStop(); also aborts a long
    /// operation. Works without a link too (latched for the next one).
    Status emergencyStop();
    void clearEmergencyStop();
    /// Thread-safe: a running scan across rates or speed test stops at its next sample.
    void requestAbort() { m_abort = true; }
    Result<int> readRegister(int id, int address);
    /// A named register; the goal position through setGoal(), the baud rate and the ID through
    /// their own procedures (the link follows a baud change when the servo did).
    Status writeRegister(int id, int address, int value);
    Status changeId(int oldId, int newId);
    Status calibrateMidpoint(int id);
    /// The Fig. 9 speed test (a log running meanwhile stops); an abort cancels it.
    Result<SpeedTestResult> runSpeedTest(SpeedTestOptions options);
    /// restoreConfigBackup() at the link's rate; a calibration carried along is reported and
    /// the link's new rate kept.
    RestoreReport restoreBackup(const ConfigBackup &backup, RestoreOptions options);
    /// The present positions of `ids` (steps) and how long ago (s) they were read. While
    /// logging, the newest row serves when it has every servo intact and is at most `maxAge` s
    /// old, so a reader adds no transaction to the log's.
    Result<std::pair<double, std::vector<int>>> presentPositions(const std::vector<int> &ids, double maxAge);
    /// The whole feedback block of `ids` as one row at the bus's time, fed to the guard like a
    /// log row (the command-line jog's watch on its move). Error when the link failed.
    Result<LogRow> readAndGuard(const std::vector<int> &ids);
    /// `event` goes into the recording's next row, if one is being made.
    void logEvent(const QString &event);

    // ---- logging -------------------------------------------------------------------------
    /// Starts recording `options.ids` at `options.rate` Hz (a CSV at `csvPath` when not empty);
    /// step() takes the rows. A log already running stops first.
    Status startPolling(const LogOptions &options, const QString &csvPath = {});
    /// Ends the log (its CSV ends with the summary); the summary of the log it stopped.
    std::optional<LogSummary> stopPolling(const QString &reason = QStringLiteral("stopped"));
    bool polling() const { return m_logger != nullptr; }
    /// The summary of the last log that ended (by stopPolling(), its duration, or a failure).
    const std::optional<LogSummary> &lastLogSummary() const { return m_lastSummary; }
    /// The scheduling the log runs under ("SCHED_FIFO priority 20"), or why it got no better.
    const QString &loggingScheduling() const { return m_scheduling; }

    /**
     * Takes what is due: log rows (several when the log fell behind) and health reads. Waits for
     * a log row that is due soon through the waiter (setWaiter()), so a request that arrives
     * meanwhile goes first. Returns when step() wants to run next (s on the bus's clock), or
     * nullopt when nothing is scheduled.
     */
    std::optional<double> step();
    /// How often the caller should call step() while something is scheduled (s; the log's half
    /// period, or the health watch's interval); nullopt: never.
    std::optional<double> stepInterval() const;
    /**
     * How step() waits for a row due within `seconds`: returns false when woken early because
     * a request is waiting (then step() returns and leaves the row to the next call). Without
     * one (the command line), the logger waits on the transport's own clock.
     */
    void setWaiter(std::function<bool(double seconds)> wait) { m_wait = std::move(wait); }
    /// Whether a request is waiting (step() ends its turn early for it).
    void setPendingCheck(std::function<bool()> pending) { m_pending = std::move(pending); }

private:
    bool ready();
    void linkFailed(const QString &why);
    /// The named register at `address`; an error (reported as a failed command) when there is none.
    Result<const sts::Register *> namedRegister(int address);
    void flushBatch();
    bool awaitRow();
    bool pollRow();
    /// The guard on one row, and what it asks done; false when the link failed meanwhile.
    bool guardRow(const LogRow &row);
    void healthTick();
    void publishAlarms();
    void publishCarried();
    void reportTorqueOff(const std::vector<GoalCommand> &goals);
    FlexSource *flexSource() const { return m_extraFlex ? m_extraFlex : m_linkFlex; }

    LinkFactory m_links;
    Observer m_silent;
    Observer *m_observer = &m_silent;
    std::unique_ptr<Transport> m_transport;
    MonitoredTransport *m_tap = nullptr; ///< m_transport, which shows its bytes to m_monitor
    FlexSource *m_linkFlex = nullptr;    ///< the link's own flex sensors, if any
    FlexSource *m_extraFlex = nullptr;
    std::unique_ptr<BusController> m_bus;
    BusOptions m_options;
    int m_baud = 0;
    std::vector<MotorCalibration> m_calibrations;
    QByteArray m_designJson;
    std::unique_ptr<DataLogger> m_logger;
    std::optional<LogSummary> m_lastSummary;
    QString m_scheduling;
    std::vector<LogRow> m_batch;
    double m_lastEmit = 0;
    std::optional<LogRow> m_latestRow;
    double m_latestRowAt = 0; ///< transport time of m_latestRow
    ServoGuard m_guard;
    std::vector<int> m_healthIds;
    double m_healthInterval = 0.2;
    double m_lastHealthRead = -1e9; ///< transport time of the last health block read
    std::shared_ptr<BusMonitor> m_monitor;
    std::function<bool(double)> m_wait;
    std::function<bool()> m_pending;
    std::atomic<bool> m_abort{false};
    /// The emergency stop outlives the connection: a reconnect does not clear it, Resume does.
    bool m_stopLatched = false;
};

} // namespace dextra
