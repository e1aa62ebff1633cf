// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/session.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/realtime.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>

namespace dextra {

namespace {

/// Log rows go to the observer in batches this far apart (s on the bus's clock).
constexpr double kBatchInterval = 0.02;

} // namespace

BusSession::BusSession(LinkFactory links)
    : m_links(std::move(links))
{
}

BusSession::~BusSession()
{
    stopPolling();
    if (m_bus)
        m_bus->shutdown();
}

// ---- the link -------------------------------------------------------------------------------

Status BusSession::connectBus(const QString &port, int baud)
{
    if (m_bus)
        disconnectBus();
    BusLink link = m_links(port, baud);
    auto tap = std::make_unique<MonitoredTransport>(std::move(link.transport));
    tap->setMonitor(m_monitor);
    m_tap = tap.get();
    m_transport = std::move(tap);
    m_linkFlex = link.flex;
    if (Status s = m_transport->open(); !s) {
        m_transport.reset();
        m_linkFlex = nullptr;
        m_tap = nullptr;
        m_observer->disconnected(s.errorString());
        return s;
    }
    m_baud = baud;
    m_guard.linkReset();
    m_lastHealthRead = -1e9;
    m_bus = std::make_unique<BusController>(*m_transport, m_options);
    m_bus->setCalibrations(m_calibrations);
    if (m_stopLatched)
        (void)m_bus->emergencyStop(); // latches the new controller (and switches torque off once more)
    m_observer->connected(m_transport->description());
    return Ok{};
}

void BusSession::disconnectBus()
{
    stopPolling();
    if (!m_bus)
        return;
    m_bus->shutdown();
    m_bus.reset();
    m_transport.reset();
    m_linkFlex = nullptr;
    m_tap = nullptr;
    m_observer->disconnected(tr("Disconnected; torque switched off."));
}

void BusSession::linkFailed(const QString &why)
{
    stopPolling(why);
    if (m_bus)
        m_bus->shutdown(); // torque off if the link still carries it
    m_bus.reset();
    m_transport.reset();
    m_linkFlex = nullptr;
    m_tap = nullptr;
    m_observer->disconnected(why);
}

bool BusSession::ready()
{
    if (isConnected())
        return true;
    m_observer->commandFailed(tr("Not connected to the hand."));
    return false;
}

Status BusSession::transact(const std::function<Status(BusController &)> &transaction)
{
    if (!isConnected())
        return Error{tr("Not connected to the hand.")};
    const Status s = transaction(*m_bus);
    if (!s && m_bus->linkLost())
        linkFailed(s.errorString());
    return s;
}

void BusSession::wait(double seconds)
{
    if (m_transport)
        m_transport->waitUntil(m_transport->now() + seconds);
}

double BusSession::busTime() const
{
    return m_transport ? m_transport->now() : 0.0;
}

QString BusSession::description() const
{
    return m_transport ? m_transport->description() : QString();
}

void BusSession::setBusOptions(const BusOptions &options)
{
    m_options = options;
    if (m_bus)
        m_bus->setOptions(options);
}

void BusSession::setMonitor(std::shared_ptr<BusMonitor> monitor)
{
    m_monitor = std::move(monitor);
    if (m_tap)
        m_tap->setMonitor(m_monitor);
}

void BusSession::setRequestSource(const QString &source)
{
    if (m_monitor)
        m_monitor->setSource(source);
}

// ---- what the bus knows of the hand -----------------------------------------------------------

void BusSession::setCalibrations(const std::vector<MotorCalibration> &calibrations)
{
    m_calibrations = calibrations;
    if (m_bus)
        m_bus->setCalibrations(calibrations);
}

void BusSession::setGuard(const HealthThresholds &thresholds, const ProtectionOptions &protection)
{
    m_guard.setThresholds(thresholds);
    m_guard.setProtection(protection);
}

void BusSession::publishAlarms()
{
    m_observer->alarmsChanged(m_guard.alarms());
}

void BusSession::acknowledgeAlarm(int id, AlarmKind kind)
{
    std::vector<GuardAction> restore;
    if (!m_guard.acknowledge(id, kind, &restore))
        return;
    logEvent(QStringLiteral("acknowledged %1 %2").arg(id).arg(alarmKindName(kind)));
    if (isConnected() && !restore.empty()) {
        auto done = m_guard.apply(*m_bus, restore);
        if (!done)
            return linkFailed(done.errorString());
        for (const GuardReport &r : *done) {
            logEvent(r.event);
            m_observer->guardActed(r);
            m_observer->info(r.message);
        }
    }
    publishAlarms();
}

void BusSession::acknowledgeAllAlarms()
{
    for (const Alarm &a : m_guard.alarms())
        acknowledgeAlarm(a.id, a.kind);
}

void BusSession::watchHealth(const std::vector<int> &ids, double interval)
{
    m_healthIds = ids;
    m_healthInterval = std::clamp(interval, 0.01, 10.0);
}

bool BusSession::guardRow(const LogRow &row)
{
    const HealthUpdate u = m_guard.update(row);
    for (const Alarm &a : u.raised) {
        logEvent(alarmEvent(a));
        m_observer->alarmRaised(a);
    }
    if (!u.actions.empty()) {
        auto done = m_guard.apply(*m_bus, u.actions);
        if (!done) {
            linkFailed(done.errorString());
            return false;
        }
        for (const GuardReport &r : *done) {
            logEvent(r.event);
            m_observer->guardActed(r);
            m_observer->info(r.message);
        }
    }
    if (u.changed)
        publishAlarms();
    return true;
}

void BusSession::healthTick()
{
    if (m_logger || !isConnected() || m_healthIds.empty())
        return; // a log feeds the guard itself while it runs
    if (m_monitor)
        m_monitor->setSource(QStringLiteral("health"));
    auto row = readHealthRow(*m_bus, m_healthIds, m_transport->now());
    if (!row)
        return linkFailed(tr("The link failed while reading the servos' health: %1").arg(row.errorString()));
    m_lastHealthRead = m_transport->now();
    guardRow(*row);
}

// ---- commands -------------------------------------------------------------------------------

std::vector<ServoInfo> BusSession::scan(int first, int last)
{
    if (!ready())
        return {};
    const std::vector<ServoInfo> found = m_bus->scan(first, last, 0.003);
    if (m_bus->linkLost()) {
        linkFailed(tr("The link failed during the scan."));
        return {};
    }
    m_observer->servosFound(found);
    m_observer->countersChanged(m_bus->counters());
    return found;
}

std::vector<ServoInfo> BusSession::scanAllBauds(int first, int last)
{
    if (!ready())
        return {};
    m_abort = false;
    std::vector<ServoInfo> all;
    int best = m_baud;      // where most servos answer; fastest first, so a tie goes to the faster
    std::size_t most = 0;
    int ratesAnswered = 0;  // rates at which any servo answered
    for (int i = 0; i < sts::kBaudIndexCount && !m_abort; ++i) {
        const int baud = sts::baudForIndex(i);
        if (Status s = m_transport->setBaud(baud); !s) {
            m_observer->commandFailed(s.errorString());
            return {};
        }
        m_observer->info(tr("Scanning IDs %1–%2 at %3 baud…").arg(first).arg(last).arg(baud));
        const std::vector<ServoInfo> found = m_bus->scan(first, last, 0.003);
        if (m_bus->linkLost()) {
            linkFailed(tr("The link failed during the scan."));
            return {};
        }
        for (ServoInfo f : found) {
            f.baud = baud;
            all.push_back(f);
        }
        ratesAnswered += found.empty() ? 0 : 1;
        if (found.size() > most) {
            most = found.size();
            best = baud;
        }
    }
    if (Status s = m_transport->setBaud(best); !s) {
        m_observer->commandFailed(s.errorString());
        return {};
    }
    m_baud = best;
    m_observer->baudChanged(best);
    if (m_abort)
        m_observer->info(tr("Scan across baud rates cancelled."));
    if (ratesAnswered > 1) {
        QStringList where;
        for (const ServoInfo &f : all)
            where << tr("ID %1 at %2").arg(f.id).arg(f.baud);
        m_observer->info(tr("Servos answer at different baud rates (%1); staying at %2 baud. Set them to one rate in "
                            "the control table (register 6) to use them together.")
                             .arg(where.join(QStringLiteral(", ")))
                             .arg(best));
    }
    m_observer->servosFound(all);
    m_observer->countersChanged(m_bus->counters());
    return all;
}

Status BusSession::setTorque(int id, bool on)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    const Status s = m_bus->setTorque(id, on);
    if (!s) {
        m_observer->commandFailed(s.errorString());
        if (m_bus->linkLost())
            linkFailed(s.errorString());
    }
    return s;
}

Status BusSession::setGoal(int id, int step, int speed, int acceleration)
{
    return setGoals({{id, step}}, speed, acceleration);
}

Status BusSession::setGoals(const std::vector<GoalCommand> &goals, int speed, int acceleration)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    QStringList event;
    for (const GoalCommand &g : goals) {
        m_guard.goalSent(g.id);
        event << QStringLiteral("goal %1 %2").arg(g.id).arg(g.step);
    }
    // One goal is a WRITE that the servo acknowledges, several one SYNC_WRITE.
    const Status s = goals.size() == 1 ? m_bus->setGoal(goals[0].id, goals[0].step, speed, acceleration)
                                       : m_bus->setGoals(goals, speed, acceleration);
    if (!s) {
        m_observer->commandFailed(s.errorString());
        if (m_bus->linkLost())
            linkFailed(s.errorString());
        return s;
    }
    logEvent(event.join(QStringLiteral("; ")));
    reportTorqueOff(goals);
    return s;
}

void BusSession::reportTorqueOff(const std::vector<GoalCommand> &goals)
{
    for (const GoalCommand &g : goals) {
        if (g.id == sts::kBroadcastId || !m_bus)
            continue;
        auto on = m_bus->torqueEnabled(g.id);
        if (on && !*on)
            m_observer->info(tr("Torque is off on servo %1: goal %2 was written but nothing moves, and switching torque on "
                                "holds the present position. Switch torque on, then send the goal again.")
                                 .arg(g.id)
                                 .arg(g.step));
    }
}

Result<JogResult> BusSession::jog(int id, int delta, int speed, int acceleration)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    m_guard.goalSent(id);
    auto r = m_bus->jog(id, delta, speed, acceleration);
    if (!r) {
        m_observer->commandFailed(r.errorString());
        if (m_bus->linkLost())
            linkFailed(r.errorString());
        return r;
    }
    logEvent(QStringLiteral("goal %1 %2").arg(id).arg(r->goal));
    return r;
}

Status BusSession::emergencyStop()
{
    m_abort = true;
    m_stopLatched = true;
    if (!m_bus) {
        const QString text = tr("Not connected: nothing to stop.");
        m_observer->emergencyStopDone(false, text);
        return Error{text};
    }
    const Status s = m_bus->emergencyStop();
    logEvent(QStringLiteral("emergency stop"));
    m_observer->emergencyStopDone(bool(s), s ? tr("Emergency stop: torque off on every servo.") : s.errorString());
    if (m_bus->linkLost())
        linkFailed(s.errorString());
    return s;
}

void BusSession::clearEmergencyStop()
{
    m_abort = false;
    m_stopLatched = false;
    if (m_bus)
        m_bus->clearEmergencyStop();
}

Result<const sts::Register *> BusSession::namedRegister(int address)
{
    if (const sts::Register *reg = sts::findRegister(address))
        return reg;
    const QString text = QStringLiteral("no register at address %1").arg(address);
    m_observer->commandFailed(text);
    return Error{text};
}

Result<int> BusSession::readRegister(int id, int address)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    const Result<const sts::Register *> named = namedRegister(address);
    if (!named)
        return named.error();
    const sts::Register *reg = *named;
    auto v = m_bus->readRegister(id, *reg);
    if (!v) {
        m_observer->commandFailed(v.errorString());
        if (m_bus->linkLost())
            linkFailed(v.errorString());
        return v;
    }
    m_observer->registerRead(id, address, *v);
    return v;
}

Status BusSession::writeRegister(int id, int address, int value)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    const Result<const sts::Register *> named = namedRegister(address);
    if (!named)
        return named.error();
    const sts::Register *reg = *named;
    if (reg->address == sts::RegGoalPosition)
        return setGoal(id, value);
    if (reg->address == sts::RegBaudRate) {
        auto switched = m_bus->changeBaud(id, value);
        if (!switched) {
            m_observer->commandFailed(switched.errorString());
            return switched.error();
        }
        if (*switched) {
            m_baud = sts::baudForIndex(value);
            m_observer->baudChanged(m_baud);
            m_observer->info(tr("Servo %1 now talks at %2 baud and the link followed. Servos still at the old rate "
                                "no longer answer until they are changed too (or scan with every baud rate).")
                                 .arg(id)
                                 .arg(m_baud));
        }
        auto back = readRegister(id, address);
        return back ? Status(Ok{}) : Status(back.error());
    }
    const Status written = m_bus->writeRegister(id, *reg, value);
    publishCarried();
    if (!written) {
        m_observer->commandFailed(written.errorString());
        if (m_bus->linkLost())
            linkFailed(written.errorString());
        return written;
    }
    auto back = readRegister(id, address);
    return back ? Status(Ok{}) : Status(back.error());
}

void BusSession::publishCarried()
{
    const std::vector<CalibrationCarried> carried = m_bus->takeCarriedCalibrations();
    for (const CalibrationCarried &c : carried) {
        for (MotorCalibration &mine : m_calibrations)
            if (mine.id == c.previousId)
                mine = c.calibration;
        m_observer->info(c.text);
    }
    if (!carried.empty())
        m_observer->calibrationsCarried(m_calibrations);
}

Status BusSession::changeId(int oldId, int newId)
{
    if (!isConnected()) {
        const QString text = tr("Not connected to the hand.");
        m_observer->idChangeDone(oldId, newId, false, text);
        return Error{text};
    }
    const Status changed = m_bus->changeId(oldId, newId);
    publishCarried();
    if (!changed) {
        m_observer->commandFailed(changed.errorString());
        m_observer->idChangeDone(oldId, newId, false, changed.errorString());
        return changed;
    }
    const QString text = tr("Servo %1 is now ID %2.").arg(oldId).arg(newId);
    m_observer->info(text);
    m_observer->idChangeDone(oldId, newId, true, text);
    return changed;
}

Status BusSession::calibrateMidpoint(int id)
{
    if (!isConnected()) {
        const QString text = tr("Not connected to the hand.");
        m_observer->midpointDone(id, false, text);
        return Error{text};
    }
    const Status calibrated = m_bus->calibrateMidpoint(id);
    publishCarried();
    if (!calibrated) {
        m_observer->commandFailed(calibrated.errorString());
        m_observer->midpointDone(id, false, calibrated.errorString());
        return calibrated;
    }
    const QString text = tr("Servo %1: the present position is now 2048.").arg(id);
    m_observer->info(text);
    m_observer->midpointDone(id, true, text);
    return calibrated;
}

Result<SpeedTestResult> BusSession::runSpeedTest(SpeedTestOptions options)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    stopPolling();
    m_abort = false;
    if (!options.flexSource)
        options.flexSource = flexSource();
    const int trials = options.trials;
    auto r = dextra::runSpeedTest(*m_bus, options, &m_abort,
                                  [this, trials](int done) { m_observer->speedTestProgress(done, trials); });
    if (!r) {
        m_observer->commandFailed(tr("Speed test: %1").arg(r.errorString()));
        if (m_bus && m_bus->linkLost())
            linkFailed(r.errorString());
        return r;
    }
    m_observer->speedTestDone(*r);
    return r;
}

RestoreReport BusSession::restoreBackup(const ConfigBackup &backup, RestoreOptions options)
{
    if (!isConnected()) {
        RestoreReport report;
        report.error = tr("Not connected to the hand.");
        return report;
    }
    options.linkBaud = m_baud;
    RestoreReport report = restoreConfigBackup(*m_bus, backup, options);
    publishCarried();
    if (report.linkBaud != m_baud) {
        m_baud = report.linkBaud;
        m_observer->baudChanged(m_baud);
    }
    if (m_bus->linkLost())
        linkFailed(report.summary());
    return report;
}

Result<std::pair<double, std::vector<int>>> BusSession::presentPositions(const std::vector<int> &ids, double maxAge)
{
    if (!isConnected())
        return Error{tr("Not connected to the hand.")};
    if (m_logger && m_latestRow && m_transport->now() - m_latestRowAt <= maxAge) {
        std::vector<int> positions;
        for (int id : ids)
            for (const ServoSample &s : m_latestRow->servos)
                if (s.id == id && s.ok)
                    positions.push_back(s.position);
        if (positions.size() == ids.size())
            return std::pair{m_transport->now() - m_latestRowAt, positions};
    }
    auto items = m_bus->syncRead(sts::RegPresentPosition, 2, ids);
    if (!items) {
        if (m_bus->linkLost())
            linkFailed(items.errorString());
        return items.error();
    }
    std::vector<int> positions;
    for (const SyncReadItem &it : *items) {
        if (!it.ok || it.data.size() < 2)
            return Error{tr("Servo %1: no intact position in the reply.").arg(it.id)};
        positions.push_back(sts::wordAt(it.data, 0));
    }
    return std::pair{0.0, positions};
}

Result<LogRow> BusSession::readAndGuard(const std::vector<int> &ids)
{
    if (!isConnected())
        return Error{tr("Not connected to the hand.")};
    auto row = readHealthRow(*m_bus, ids, m_transport->now());
    if (!row) {
        linkFailed(row.errorString());
        return row;
    }
    if (!guardRow(*row))
        return Error{tr("The link failed while the guard acted.")};
    return row;
}

void BusSession::logEvent(const QString &event)
{
    if (m_logger)
        m_logger->addEvent(event);
}

// ---- logging --------------------------------------------------------------------------------

Status BusSession::startPolling(const LogOptions &options, const QString &csvPath)
{
    if (!ready())
        return Error{tr("Not connected to the hand.")};
    stopPolling();
    // Punctual polling while logging (SCHED_FIFO where permitted; see realtime.h). The CSV
    // header records which scheduling the log ran under.
    const Status realtime = RealtimeScheduling::request();
    m_scheduling = realtime ? RealtimeScheduling::describe() : realtime.errorString();
    m_logger = std::make_unique<DataLogger>(*m_bus, options);
    m_logger->setFlexSource(flexSource());
    m_logger->setDesignJson(m_designJson);
    if (!csvPath.isEmpty()) {
        if (Status s = m_logger->openCsv(csvPath); !s) {
            m_logger.reset();
            RealtimeScheduling::release();
            m_observer->commandFailed(s.errorString());
            return s;
        }
    }
    m_lastSummary.reset();
    m_lastEmit = m_transport->now();
    m_observer->pollingChanged(true);
    return Ok{};
}

std::optional<LogSummary> BusSession::stopPolling(const QString &reason)
{
    if (!m_logger)
        return std::nullopt;
    // The last command (an emergency stop, a goal) waits for a row that would come after it:
    // take that row now, so the log ends with it.
    if (m_logger->hasPendingEvent() && !m_logger->finished() && isConnected())
        if (auto row = m_logger->step())
            m_batch.push_back(*row);
    flushBatch();
    m_logger->finish(reason);
    m_lastSummary = m_logger->summary();
    m_logger.reset();
    m_latestRow.reset();
    RealtimeScheduling::release();
    m_observer->pollingChanged(false);
    return m_lastSummary;
}

std::optional<double> BusSession::stepInterval() const
{
    if (m_logger)
        return std::max(0.001, 0.5 / m_logger->options().rate);
    if (!m_healthIds.empty() && isConnected())
        return m_healthInterval;
    return std::nullopt;
}

std::optional<double> BusSession::step()
{
    if (!m_logger) {
        if (!m_healthIds.empty() && isConnected() && m_transport->now() - m_lastHealthRead >= m_healthInterval - 1e-9)
            healthTick();
        if (m_healthIds.empty() || !isConnected())
            return std::nullopt;
        return m_lastHealthRead + m_healthInterval;
    }
    // One turn takes every row that is due, not just one: a timer fires a little late each
    // time and requests (Play's throws, jogs) take turns of the thread, so one row per turn
    // fell behind at 1 kHz until the logger skipped ticks. A request waiting ends the turn,
    // also while the logger waits for a row not yet due: the request waits for at most the row
    // being read, and the rows it delayed are taken in the next turn, each with its true time.
    // A row already due is taken, so that a stream of requests cannot hold the log up.
    constexpr int kMaxRowsPerTurn = 20;
    for (int n = 0; n < kMaxRowsPerTurn; ++n) {
        if (!awaitRow())
            break;
        if (!pollRow())
            return m_logger ? std::optional<double>(m_logger->nextDue()) : std::nullopt;
        if (!m_logger || m_logger->nextDue() > m_transport->now() || (m_pending && m_pending()))
            break;
    }
    if (m_transport && m_transport->now() - m_lastEmit >= kBatchInterval)
        flushBatch();
    if (!m_logger)
        return std::nullopt;
    return m_logger->nextDue();
}

bool BusSession::awaitRow()
{
    if (!m_logger || !m_transport)
        return false;
    if (!m_wait)
        return true; // the logger waits on the transport's own clock
    // The last part of the wait is the transport's own yield-spin (waitUntil in the logger's
    // step), which a sleep would overshoot.
    const double wait = m_logger->nextDue() - m_transport->now() - kWaitSpinSeconds;
    return wait <= 0 || m_wait(wait);
}

bool BusSession::pollRow()
{
    if (!m_logger || !m_bus)
        return false;
    if (m_monitor)
        m_monitor->setSource(QStringLiteral("logger"));
    auto row = m_logger->step();
    if (!row) {
        linkFailed(tr("The link failed while logging: %1").arg(row.errorString()));
        return false;
    }
    m_batch.push_back(*row);
    m_latestRow = *row;
    m_latestRowAt = m_transport->now();
    // The guard runs on the transport's clock (the health watch's too), not the log's.
    LogRow guarded = *row;
    guarded.time = m_transport->now();
    if (!guardRow(guarded))
        return false;
    // The logger's block may lack temperature and voltage, which the alarms and the protection
    // watch: the guard reads them itself, one sync read every health interval (a tick the
    // logger then takes back to back).
    if (!row->servos.empty() && !row->servos.front().full && m_transport->now() - m_lastHealthRead >= m_healthInterval) {
        m_lastHealthRead = m_transport->now();
        auto health = readHealthRow(*m_bus, m_logger->options().ids, m_transport->now());
        if (!health) {
            linkFailed(tr("The link failed while reading the servos' health: %1").arg(health.errorString()));
            return false;
        }
        if (!guardRow(*health))
            return false;
    }
    if (m_logger->durationReached()) {
        m_logger->finishAtDuration();
        stopPolling(QString());
    }
    return true;
}

void BusSession::flushBatch()
{
    if (!m_transport)
        return;
    m_lastEmit = m_transport->now();
    if (m_batch.empty())
        return;
    m_observer->samples(m_batch);
    m_batch.clear();
    if (m_bus)
        m_observer->countersChanged(m_bus->counters());
}

} // namespace dextra
