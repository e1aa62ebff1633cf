// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/busworker.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/realtime.h"
#include "dextra/bus/stsprotocol.h"

#include <QMetaObject>
#include <QStringList>
#include <QTimer>

#include <algorithm>
#include <chrono>

namespace dextra {

BusWorker::BusWorker(LinkFactory links, QObject *parent)
    : QObject(parent)
    , m_links(std::move(links))
{
    qRegisterMetaType<dextra::ServoInfo>();
    qRegisterMetaType<dextra::LogRow>();
    qRegisterMetaType<dextra::BusCounters>();
    qRegisterMetaType<dextra::MotorCalibration>();
    qRegisterMetaType<dextra::SpeedTestResult>();
    qRegisterMetaType<dextra::Alarm>();
    qRegisterMetaType<QList<dextra::Alarm>>();
    qRegisterMetaType<QList<dextra::ServoInfo>>();
    qRegisterMetaType<QList<dextra::LogRow>>();
    qRegisterMetaType<QList<dextra::MotorCalibration>>();
}

BusWorker::~BusWorker()
{
    if (m_bus)
        m_bus->shutdown();
}

void BusWorker::requestEmergencyStop()
{
    m_abort = true;
    submit(BusPriority::EmergencyStop, [](BusWorker &w) { w.emergencyStop(); });
}

void BusWorker::submit(BusPriority priority, Job job, const QString &source)
{
    {
        const std::lock_guard lock(m_jobsMutex);
        m_jobs.emplace(std::pair{int(priority), m_jobsSubmitted++}, QueuedJob{std::move(job), source});
    }
    m_jobQueued.notify_all();
    // One queued call per job; each runs whichever job is first at that moment.
    QMetaObject::invokeMethod(this, &BusWorker::runNextJob, Qt::QueuedConnection);
}

int BusWorker::pendingJobs() const
{
    const std::lock_guard lock(m_jobsMutex);
    return int(m_jobs.size());
}

void BusWorker::runNextJob()
{
    QueuedJob next;
    {
        const std::lock_guard lock(m_jobsMutex);
        if (m_jobs.empty())
            return;
        auto first = m_jobs.begin();
        next = std::move(first->second);
        m_jobs.erase(first);
    }
    if (m_monitor)
        m_monitor->setSource(next.source);
    next.job(*this);
}

void BusWorker::setMonitor(std::shared_ptr<BusMonitor> monitor)
{
    m_monitor = std::move(monitor);
    if (m_tap)
        m_tap->setMonitor(m_monitor);
}

Status BusWorker::transact(const std::function<Status(BusController &)> &transaction)
{
    if (!m_bus || m_bus->linkLost())
        return Error{tr("Not connected to the hand.")};
    const Status s = transaction(*m_bus);
    if (!s && m_bus->linkLost())
        linkFailed(s.errorString());
    return s;
}

RestoreReport BusWorker::restoreBackup(const ConfigBackup &backup, RestoreOptions options)
{
    if (!m_bus || m_bus->linkLost()) {
        RestoreReport report;
        report.error = tr("Not connected to the hand.");
        return report;
    }
    options.linkBaud = m_baud;
    RestoreReport report = restoreConfigBackup(*m_bus, backup, options);
    publishCarried();
    if (report.linkBaud != m_baud) {
        m_baud = report.linkBaud;
        Q_EMIT baudChanged(m_baud);
    }
    if (m_bus->linkLost())
        linkFailed(report.summary());
    return report;
}

void BusWorker::logEvent(const QString &event)
{
    if (m_logger)
        m_logger->addEvent(event);
}

double BusWorker::busTime() const
{
    return m_transport ? m_transport->now() : 0.0;
}

Result<std::pair<double, std::vector<int>>> BusWorker::presentPositions(const std::vector<int> &ids, double maxAge)
{
    if (!m_bus || m_bus->linkLost())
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

bool BusWorker::ready()
{
    if (m_bus && !m_bus->linkLost())
        return true;
    Q_EMIT commandFailed(tr("Not connected to the hand."));
    return false;
}

void BusWorker::linkFailed(const QString &why)
{
    stopPolling();
    if (m_bus)
        m_bus->shutdown(); // torque off if the link still carries it
    m_bus.reset();
    m_transport.reset();
    m_flex = nullptr;
    m_tap = nullptr;
    Q_EMIT disconnected(why);
}

void BusWorker::connectBus(const QString &port, int baud)
{
    if (m_bus)
        disconnectBus();
    BusLink link = m_links(port, baud);
    auto tap = std::make_unique<MonitoredTransport>(std::move(link.transport));
    tap->setMonitor(m_monitor);
    m_tap = tap.get();
    m_transport = std::move(tap);
    m_flex = link.flex;
    if (Status s = m_transport->open(); !s) {
        m_transport.reset();
        m_flex = nullptr;
        m_tap = nullptr;
        Q_EMIT disconnected(s.errorString());
        return;
    }
    m_baud = baud;
    m_guard.linkReset();
    m_lastHealthRead = -1e9;
    m_bus = std::make_unique<BusController>(*m_transport);
    m_bus->setCalibrations(std::vector<MotorCalibration>(m_calibrations.begin(), m_calibrations.end()));
    if (m_stopLatched)
        (void)m_bus->emergencyStop(); // latches the new controller (and switches torque off once more)
    Q_EMIT connected(m_transport->description());
}

void BusWorker::disconnectBus()
{
    stopPolling();
    if (!m_bus)
        return;
    m_bus->shutdown();
    m_bus.reset();
    m_transport.reset();
    m_flex = nullptr;
    m_tap = nullptr;
    Q_EMIT disconnected(tr("Disconnected; torque switched off."));
}

void BusWorker::setCalibrations(const QList<MotorCalibration> &calibrations)
{
    m_calibrations = calibrations;
    if (m_bus)
        m_bus->setCalibrations(std::vector<MotorCalibration>(calibrations.begin(), calibrations.end()));
}

void BusWorker::setDesignJson(const QByteArray &json)
{
    m_designJson = json;
}

void BusWorker::setGuard(const HealthThresholds &thresholds, const ProtectionOptions &protection)
{
    m_guard.setThresholds(thresholds);
    m_guard.setProtection(protection);
}

void BusWorker::publishAlarms()
{
    const std::vector<Alarm> alarms = m_guard.alarms();
    Q_EMIT alarmsChanged(QList<Alarm>(alarms.begin(), alarms.end()));
}

void BusWorker::acknowledgeAlarm(int id, AlarmKind kind)
{
    std::vector<GuardAction> restore;
    if (!m_guard.acknowledge(id, kind, &restore))
        return;
    logEvent(QStringLiteral("acknowledged %1 %2").arg(id).arg(alarmKindName(kind)));
    if (m_bus && !m_bus->linkLost() && !restore.empty()) {
        auto done = m_guard.apply(*m_bus, restore);
        if (!done)
            return linkFailed(done.errorString());
        for (const GuardReport &r : *done) {
            logEvent(r.event);
            Q_EMIT guardActed(r.event, r.message);
            Q_EMIT info(r.message);
        }
    }
    publishAlarms();
}

void BusWorker::acknowledgeAllAlarms()
{
    for (const Alarm &a : m_guard.alarms())
        acknowledgeAlarm(a.id, a.kind);
}

void BusWorker::watchHealth(const QList<int> &ids, double interval)
{
    m_healthIds.assign(ids.begin(), ids.end());
    m_healthInterval = std::clamp(interval, 0.01, 10.0);
    if (!m_healthTimer) {
        m_healthTimer = new QTimer(this);
        connect(m_healthTimer, &QTimer::timeout, this, &BusWorker::healthTick);
    }
    if (m_healthIds.empty())
        m_healthTimer->stop();
    else
        m_healthTimer->start(int(m_healthInterval * 1000));
}

void BusWorker::healthTick()
{
    if (m_logger || !m_bus || m_bus->linkLost() || m_healthIds.empty())
        return; // the logger feeds the guard itself while it runs
    if (m_monitor)
        m_monitor->setSource(QStringLiteral("health"));
    auto row = readHealthRow(*m_bus, m_healthIds, m_transport->now());
    if (!row)
        return linkFailed(tr("The link failed while reading the servos' health: %1").arg(row.errorString()));
    m_lastHealthRead = m_transport->now();
    guardRow(*row);
}

bool BusWorker::guardRow(const LogRow &row)
{
    const HealthUpdate u = m_guard.update(row);
    for (const Alarm &a : u.raised) {
        logEvent(alarmEvent(a));
        Q_EMIT alarmRaised(a);
    }
    if (!u.actions.empty()) {
        auto done = m_guard.apply(*m_bus, u.actions);
        if (!done) {
            linkFailed(done.errorString());
            return false;
        }
        for (const GuardReport &r : *done) {
            logEvent(r.event);
            Q_EMIT guardActed(r.event, r.message);
            Q_EMIT info(r.message);
        }
    }
    if (u.changed)
        publishAlarms();
    return true;
}

void BusWorker::scan(int first, int last)
{
    if (!ready())
        return;
    const std::vector<ServoInfo> found = m_bus->scan(first, last, 0.003);
    if (m_bus->linkLost())
        return linkFailed(tr("The link failed during the scan."));
    Q_EMIT servosFound(QList<ServoInfo>(found.begin(), found.end()));
    Q_EMIT countersChanged(m_bus->counters());
}

void BusWorker::scanAllBauds(int first, int last)
{
    if (!ready())
        return;
    m_abort = false;
    QList<ServoInfo> all;
    int best = m_baud;      // where most servos answer; fastest first, so a tie goes to the faster
    int most = 0;
    int ratesAnswered = 0;  // rates at which any servo answered
    for (int i = 0; i < sts::kBaudIndexCount && !m_abort; ++i) {
        const int baud = sts::baudForIndex(i);
        if (Status s = m_transport->setBaud(baud); !s)
            return Q_EMIT commandFailed(s.errorString());
        Q_EMIT info(tr("Scanning IDs %1–%2 at %3 baud…").arg(first).arg(last).arg(baud));
        const std::vector<ServoInfo> found = m_bus->scan(first, last, 0.003);
        if (m_bus->linkLost())
            return linkFailed(tr("The link failed during the scan."));
        for (ServoInfo f : found) {
            f.baud = baud;
            all << f;
        }
        ratesAnswered += found.empty() ? 0 : 1;
        if (int(found.size()) > most) {
            most = int(found.size());
            best = baud;
        }
    }
    if (Status s = m_transport->setBaud(best); !s)
        return Q_EMIT commandFailed(s.errorString());
    m_baud = best;
    Q_EMIT baudChanged(best);
    if (m_abort)
        Q_EMIT info(tr("Scan across baud rates cancelled."));
    if (ratesAnswered > 1) {
        QStringList where;
        for (const ServoInfo &f : all)
            where << tr("ID %1 at %2").arg(f.id).arg(f.baud);
        Q_EMIT info(tr("Servos answer at different baud rates (%1); staying at %2 baud. Set them to one rate in the "
                       "control table (register 6) to use them together.")
                        .arg(where.join(QStringLiteral(", ")))
                        .arg(best));
    }
    Q_EMIT servosFound(all);
    Q_EMIT countersChanged(m_bus->counters());
}

void BusWorker::setTorque(int id, bool on)
{
    if (!ready())
        return;
    if (Status s = m_bus->setTorque(id, on); !s) {
        Q_EMIT commandFailed(s.errorString());
        if (m_bus->linkLost())
            linkFailed(s.errorString());
    }
}

void BusWorker::setGoal(int id, int step, int speed, int acceleration)
{
    if (!ready())
        return;
    m_guard.goalSent(id);
    if (Status s = m_bus->setGoal(id, step, speed, acceleration); !s) {
        Q_EMIT commandFailed(s.errorString());
        if (m_bus->linkLost())
            return linkFailed(s.errorString());
        return;
    }
    if (m_logger)
        m_logger->addEvent(QStringLiteral("goal %1 %2").arg(id).arg(step));
    reportTorqueOff({id}, {step});
}

void BusWorker::reportTorqueOff(const QList<int> &ids, const QList<int> &steps)
{
    for (qsizetype i = 0; i < ids.size() && m_bus; ++i) {
        if (ids[i] == sts::kBroadcastId)
            continue;
        auto on = m_bus->torqueEnabled(ids[i]);
        if (on && !*on)
            Q_EMIT info(tr("Torque is off on servo %1: goal %2 was written but nothing moves, and switching torque on "
                           "holds the present position. Switch torque on, then send the goal again.")
                            .arg(ids[i])
                            .arg(steps[i]));
    }
}

void BusWorker::jog(int id, int delta, int speed, int acceleration)
{
    if (!ready())
        return;
    m_guard.goalSent(id);
    auto r = m_bus->jog(id, delta, speed, acceleration);
    if (!r) {
        Q_EMIT commandFailed(r.errorString());
        if (m_bus->linkLost())
            linkFailed(r.errorString());
        return;
    }
    if (m_logger)
        m_logger->addEvent(QStringLiteral("goal %1 %2").arg(id).arg(r->goal));
}

void BusWorker::setGoals(const QList<int> &ids, const QList<int> &steps, int speed, int acceleration)
{
    if (!ready())
        return;
    if (ids.size() != steps.size())
        return Q_EMIT commandFailed(QStringLiteral("setGoals: %1 ids but %2 steps").arg(ids.size()).arg(steps.size()));
    std::vector<GoalCommand> goals;
    QStringList event;
    for (qsizetype i = 0; i < ids.size(); ++i) {
        m_guard.goalSent(ids[i]);
        goals.push_back({ids[i], steps[i]});
        event << QStringLiteral("goal %1 %2").arg(ids[i]).arg(steps[i]);
    }
    if (Status s = m_bus->setGoals(goals, speed, acceleration); !s) {
        Q_EMIT commandFailed(s.errorString());
        if (m_bus->linkLost())
            linkFailed(s.errorString());
        return;
    }
    if (m_logger)
        m_logger->addEvent(event.join(QStringLiteral("; ")));
    reportTorqueOff(ids, steps);
}

void BusWorker::emergencyStop()
{
    m_abort = true;
    m_stopLatched = true;
    if (!m_bus) {
        Q_EMIT emergencyStopDone(false, tr("Not connected: nothing to stop."));
        return;
    }
    const Status s = m_bus->emergencyStop();
    if (m_logger)
        m_logger->addEvent(QStringLiteral("emergency stop"));
    Q_EMIT emergencyStopDone(bool(s), s ? tr("Emergency stop: torque off on every servo.") : s.errorString());
    if (m_bus->linkLost())
        linkFailed(s.errorString());
}

void BusWorker::clearEmergencyStop()
{
    m_abort = false;
    m_stopLatched = false;
    if (m_bus)
        m_bus->clearEmergencyStop();
}

void BusWorker::startPolling(double rate, const QList<int> &ids, const QString &csvPath, int block)
{
    if (!ready())
        return;
    stopPolling();
    // Punctual polling while logging (SCHED_FIFO where permitted; see realtime.h). The CSV
    // header records which scheduling the log ran under.
    (void)RealtimeScheduling::request();
    LogOptions o;
    o.rate = rate;
    o.ids = std::vector<int>(ids.begin(), ids.end());
    o.block = std::clamp(LogBlock(block), LogBlock::Position, LogBlock::Full);
    m_logger = std::make_unique<DataLogger>(*m_bus, o);
    m_logger->setFlexSource(m_flex);
    m_logger->setDesignJson(m_designJson);
    if (!csvPath.isEmpty()) {
        if (Status s = m_logger->openCsv(csvPath); !s) {
            m_logger.reset();
            RealtimeScheduling::release();
            return Q_EMIT commandFailed(s.errorString());
        }
    }
    if (!m_pollTimer) {
        m_pollTimer = new QTimer(this);
        m_pollTimer->setTimerType(Qt::PreciseTimer);
        connect(m_pollTimer, &QTimer::timeout, this, &BusWorker::pollOnce);
    }
    // The logger keeps its own schedule; the timer only hands it the thread between
    // queued commands.
    m_pollTimer->start(std::max(1, int(500.0 / rate)));
    m_lastEmit = m_transport->now();
    Q_EMIT pollingChanged(true);
}

void BusWorker::stopPolling()
{
    if (m_pollTimer)
        m_pollTimer->stop();
    if (m_logger) {
        // The last command (an emergency stop, a goal) waits for a row that would come after
        // it: take that row now, so the log ends with it.
        if (m_logger->hasPendingEvent() && m_bus && !m_bus->linkLost())
            if (auto row = m_logger->step())
                m_batch.append(*row);
        flushBatch();
        m_logger->finish(QStringLiteral("stopped"));
        m_logger.reset();
        m_latestRow.reset();
        RealtimeScheduling::release();
        Q_EMIT pollingChanged(false);
    }
}

void BusWorker::pollOnce()
{
    // One timer event takes every row that is due, not just one: a 1 ms timer fires a little
    // late each time and queued commands (Play's throws, jogs) take turns of the thread, so one
    // row per event fell behind by 5 % at 1 kHz until the logger skipped ticks. A job queued
    // meanwhile (a throw, a jog, an emergency stop) ends the turn, also while the logger waits
    // for a row not yet due: the job waits for at most the row being read, and the rows it
    // delayed are taken in the next turn, each with its true time. A row already due is taken,
    // so that a stream of jobs cannot hold the log up.
    constexpr int kMaxRowsPerTurn = 20;
    for (int n = 0; n < kMaxRowsPerTurn; ++n) {
        if (!awaitRow())
            break;
        if (!pollRow())
            return;
        if (!m_logger || m_logger->nextDue() > m_transport->now() || pendingJobs() > 0)
            break;
    }
    if (m_transport->now() - m_lastEmit >= 0.02)
        flushBatch();
}

bool BusWorker::awaitRow()
{
    if (!m_logger || !m_transport)
        return false;
    // The worker's transports run on the wall clock (connectBus), so a real wait is right;
    // its last part is the transport's own yield-spin (waitUntil), which a sleep would overshoot.
    std::unique_lock lock(m_jobsMutex);
    const auto jobQueued = [this] { return !m_jobs.empty(); }; // an emergency stop is a job too
    const double wait = m_logger->nextDue() - m_transport->now() - kWaitSpinSeconds;
    return wait <= 0 || !m_jobQueued.wait_for(lock, std::chrono::duration<double>(wait), jobQueued);
}

bool BusWorker::pollRow()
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
    m_batch.append(*row);
    m_latestRow = *row;
    m_latestRowAt = m_transport->now();
    // The guard runs on the transport's clock (the health watch's too), not the log's.
    LogRow guarded = *row;
    guarded.time = m_transport->now();
    if (!guardRow(guarded))
        return false;
    // The logger's block may lack temperature and voltage: the guard reads them itself,
    // one sync read every health interval (a tick the logger then takes back to back).
    if (!row->servos.empty() && !row->servos.front().full && m_guard.protection().enabled
        && m_transport->now() - m_lastHealthRead >= m_healthInterval) {
        m_lastHealthRead = m_transport->now();
        auto health = readHealthRow(*m_bus, m_logger->options().ids, m_transport->now());
        if (!health) {
            linkFailed(tr("The link failed while reading the servos' health: %1").arg(health.errorString()));
            return false;
        }
        if (!guardRow(*health))
            return false;
    }
    return true;
}

void BusWorker::flushBatch()
{
    if (!m_transport)
        return;
    m_lastEmit = m_transport->now();
    if (m_batch.isEmpty())
        return;
    Q_EMIT samples(m_batch);
    m_batch.clear();
    if (m_bus)
        Q_EMIT countersChanged(m_bus->counters());
}

void BusWorker::readRegister(int id, int address)
{
    if (!ready())
        return;
    const sts::Register *reg = sts::findRegister(address);
    if (!reg)
        return Q_EMIT commandFailed(QStringLiteral("no register at address %1").arg(address));
    auto v = m_bus->readRegister(id, *reg);
    if (!v)
        return Q_EMIT commandFailed(v.errorString());
    Q_EMIT registerRead(id, address, *v);
}

void BusWorker::writeRegister(int id, int address, int value)
{
    if (!ready())
        return;
    const sts::Register *reg = sts::findRegister(address);
    if (!reg)
        return Q_EMIT commandFailed(QStringLiteral("no register at address %1").arg(address));
    if (reg->address == sts::RegGoalPosition)
        return setGoal(id, value);
    if (reg->address == sts::RegBaudRate) {
        auto switched = m_bus->changeBaud(id, value);
        if (!switched)
            return Q_EMIT commandFailed(switched.errorString());
        if (*switched) {
            m_baud = sts::baudForIndex(value);
            Q_EMIT baudChanged(m_baud);
            Q_EMIT info(tr("Servo %1 now talks at %2 baud and the link followed. Servos still at the old rate no "
                           "longer answer until they are changed too (or scan with every baud rate).")
                            .arg(id)
                            .arg(m_baud));
        }
        return readRegister(id, address);
    }
    const Status written = m_bus->writeRegister(id, *reg, value);
    publishCarried();
    if (!written)
        return Q_EMIT commandFailed(written.errorString());
    readRegister(id, address);
}

void BusWorker::publishCarried()
{
    const std::vector<CalibrationCarried> carried = m_bus->takeCarriedCalibrations();
    for (const CalibrationCarried &c : carried) {
        for (MotorCalibration &mine : m_calibrations)
            if (mine.id == c.previousId)
                mine = c.calibration;
        Q_EMIT info(c.text);
    }
    if (!carried.empty())
        Q_EMIT calibrationsCarried(m_calibrations);
}

void BusWorker::changeId(int oldId, int newId)
{
    if (!ready())
        return Q_EMIT idChangeDone(oldId, newId, false, tr("Not connected to the hand."));
    const Status changed = m_bus->changeId(oldId, newId);
    publishCarried();
    if (Status s = changed; !s) {
        Q_EMIT commandFailed(s.errorString());
        return Q_EMIT idChangeDone(oldId, newId, false, s.errorString());
    }
    const QString text = tr("Servo %1 is now ID %2.").arg(oldId).arg(newId);
    Q_EMIT info(text);
    Q_EMIT idChangeDone(oldId, newId, true, text);
}

void BusWorker::calibrateMidpoint(int id)
{
    if (!ready())
        return Q_EMIT midpointDone(id, false, tr("Not connected to the hand."));
    const Status calibrated = m_bus->calibrateMidpoint(id);
    publishCarried();
    if (Status s = calibrated; !s) {
        Q_EMIT commandFailed(s.errorString());
        return Q_EMIT midpointDone(id, false, s.errorString());
    }
    const QString text = tr("Servo %1: the present position is now 2048.").arg(id);
    Q_EMIT info(text);
    Q_EMIT midpointDone(id, true, text);
}

void BusWorker::runSpeedTest(int id, int trials)
{
    if (!ready())
        return;
    stopPolling();
    m_abort = false;
    SpeedTestOptions o;
    o.id = id;
    o.trials = trials;
    o.flexSource = m_flex;
    auto r = dextra::runSpeedTest(*m_bus, o, &m_abort, [this, trials](int done) {
        Q_EMIT speedTestProgress(done, trials);
    });
    if (!r) {
        Q_EMIT commandFailed(tr("Speed test: %1").arg(r.errorString()));
        if (m_bus && m_bus->linkLost())
            linkFailed(r.errorString());
        return;
    }
    Q_EMIT speedTestDone(*r);
}

BusThread::BusThread(LinkFactory links, QObject *parent)
    : QObject(parent)
    , m_worker(new BusWorker(std::move(links)))
{
    m_thread.setObjectName(QStringLiteral("dextra-bus"));
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread.start(QThread::HighPriority);
}

BusThread::~BusThread()
{
    QMetaObject::invokeMethod(m_worker, &BusWorker::disconnectBus, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

} // namespace dextra
