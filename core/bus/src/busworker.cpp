// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/busworker.h"

#include <QMetaObject>
#include <QTimer>

#include <algorithm>
#include <chrono>

namespace dextra {

BusWorker::BusWorker(LinkFactory links, QObject *parent)
    : QObject(parent)
    , m_session(std::move(links))
{
    qRegisterMetaType<dextra::ServoInfo>();
    qRegisterMetaType<dextra::LogRow>();
    qRegisterMetaType<dextra::BusCounters>();
    qRegisterMetaType<dextra::MotorCalibration>();
    qRegisterMetaType<dextra::SpeedTestResult>();
    qRegisterMetaType<dextra::Alarm>();
    qRegisterMetaType<dextra::GuardReport>();
    qRegisterMetaType<QList<dextra::Alarm>>();
    qRegisterMetaType<QList<dextra::ServoInfo>>();
    qRegisterMetaType<QList<dextra::LogRow>>();
    qRegisterMetaType<QList<dextra::MotorCalibration>>();
    m_session.setObserver(&m_relay);
    // The session waits for its next row on the condition a submitted request notifies.
    m_session.setWaiter([this](double seconds) {
        std::unique_lock lock(m_jobsMutex);
        return !m_jobQueued.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return !m_jobs.empty(); });
    });
    m_session.setPendingCheck([this] { return pendingJobs() > 0; });
    m_timer = new QTimer(this);
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &BusWorker::tick);
}

BusWorker::~BusWorker()
{
    m_session.setObserver(nullptr); // no signals from a half-destroyed object
}

void BusWorker::requestEmergencyStop()
{
    m_session.requestAbort();
    submit(BusPriority::EmergencyStop, [](BusSession &s) { (void)s.emergencyStop(); });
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
    m_session.setRequestSource(next.source);
    next.job(m_session);
    followSchedule();
}

void BusWorker::tick()
{
    (void)m_session.step();
    followSchedule();
}

void BusWorker::followSchedule()
{
    const std::optional<double> interval = m_session.stepInterval();
    if (!interval) {
        m_timer->stop();
        return;
    }
    // The session keeps its own schedule; the timer only hands it the thread between requests.
    const int ms = std::max(1, int(*interval * 1000));
    if (!m_timer->isActive() || m_timer->interval() != ms)
        m_timer->start(ms);
}

// ---- Relay: the session's reports as signals --------------------------------------------

void BusWorker::Relay::connected(const QString &description) { Q_EMIT m_worker.connected(description); }
void BusWorker::Relay::disconnected(const QString &reason) { Q_EMIT m_worker.disconnected(reason); }
void BusWorker::Relay::servosFound(const std::vector<ServoInfo> &servos)
{
    Q_EMIT m_worker.servosFound(QList<ServoInfo>(servos.begin(), servos.end()));
}
void BusWorker::Relay::samples(const std::vector<LogRow> &rows)
{
    Q_EMIT m_worker.samples(QList<LogRow>(rows.begin(), rows.end()));
}
void BusWorker::Relay::registerRead(int id, int address, int value) { Q_EMIT m_worker.registerRead(id, address, value); }
void BusWorker::Relay::commandFailed(const QString &message) { Q_EMIT m_worker.commandFailed(message); }
void BusWorker::Relay::info(const QString &message) { Q_EMIT m_worker.info(message); }
void BusWorker::Relay::emergencyStopDone(bool confirmed, const QString &message)
{
    Q_EMIT m_worker.emergencyStopDone(confirmed, message);
}
void BusWorker::Relay::countersChanged(const BusCounters &counters) { Q_EMIT m_worker.countersChanged(counters); }
void BusWorker::Relay::pollingChanged(bool running) { Q_EMIT m_worker.pollingChanged(running); }
void BusWorker::Relay::baudChanged(int baud) { Q_EMIT m_worker.baudChanged(baud); }
void BusWorker::Relay::idChangeDone(int oldId, int newId, bool ok, const QString &message)
{
    Q_EMIT m_worker.idChangeDone(oldId, newId, ok, message);
}
void BusWorker::Relay::midpointDone(int id, bool ok, const QString &message) { Q_EMIT m_worker.midpointDone(id, ok, message); }
void BusWorker::Relay::calibrationsCarried(const std::vector<MotorCalibration> &calibrations)
{
    Q_EMIT m_worker.calibrationsCarried(QList<MotorCalibration>(calibrations.begin(), calibrations.end()));
}
void BusWorker::Relay::alarmRaised(const Alarm &alarm) { Q_EMIT m_worker.alarmRaised(alarm); }
void BusWorker::Relay::guardActed(const GuardReport &report) { Q_EMIT m_worker.guardActed(report); }
void BusWorker::Relay::alarmsChanged(const std::vector<Alarm> &alarms)
{
    Q_EMIT m_worker.alarmsChanged(QList<Alarm>(alarms.begin(), alarms.end()));
}
void BusWorker::Relay::speedTestProgress(int trialsDone, int trials) { Q_EMIT m_worker.speedTestProgress(trialsDone, trials); }
void BusWorker::Relay::speedTestDone(const SpeedTestResult &result) { Q_EMIT m_worker.speedTestDone(result); }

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
    m_worker->submit(BusPriority::Safety, [](BusSession &s) { s.disconnectBus(); });
    QMetaObject::invokeMethod(m_worker, [] {}, Qt::BlockingQueuedConnection); // the queue up to here has run
    m_thread.quit();
    m_thread.wait();
}

} // namespace dextra
