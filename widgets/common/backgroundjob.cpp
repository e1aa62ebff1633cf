// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/backgroundjob.h"

#include "common/backgroundpriority.h"

#include <QThread>

namespace dextra {

namespace {

constexpr auto kProgressInterval = std::chrono::milliseconds(30);

} // namespace

BackgroundRun::BackgroundRun(BackgroundJobBase *job, quint64 generation, std::shared_ptr<std::atomic_bool> cancel)
    : m_job(job)
    , m_home(job->thread())
    , m_generation(generation)
    , m_cancel(std::move(cancel))
{
}

void BackgroundRun::enter()
{
    // The destructor's wait runs a run that no pool thread had taken yet on the GUI thread
    // itself (QFuture::waitForFinished() takes it back from the pool); cancelled, it ends at
    // once, and the GUI thread must keep its priority.
    if (QThread::currentThread() == m_home)
        return;
    lowerThisThreadsPriority();
    m_job->m_lastWorkerThread = QThread::currentThread();
}

bool BackgroundRun::progressDue()
{
    const auto now = std::chrono::steady_clock::now();
    if (now - m_lastProgress < kProgressInterval)
        return false;
    m_lastProgress = now;
    return true;
}

void BackgroundRun::post(std::function<void()> f) const
{
    // The job outlives the run (its destructor waits), and a call queued to it is dropped with it.
    QMetaObject::invokeMethod(
        m_job,
        [job = m_job, generation = m_generation, f = std::move(f)] {
            if (job->isCurrent(generation))
                f();
        },
        Qt::QueuedConnection);
}

QString BackgroundRun::failureText(std::exception_ptr exception)
{
    try {
        std::rethrow_exception(std::move(exception));
    } catch (const std::exception &e) {
        return QString::fromLocal8Bit(e.what());
    } catch (...) {
        return BackgroundJobBase::tr("an unexpected error ended the background task");
    }
}

BackgroundJobBase::BackgroundJobBase(QObject *parent)
    : QObject(parent)
{
}

BackgroundJobBase::~BackgroundJobBase()
{
    m_waiting = {};
    if (m_cancel)
        m_cancel->store(true);
    if (m_onPool)
        m_onPool->waitForFinished();
}

void BackgroundJobBase::cancel()
{
    if (m_running)
        m_cancel->store(true);
}

void BackgroundJobBase::discard()
{
    if (m_cancel)
        m_cancel->store(true);
    m_running = false;
    m_waiting = {};
}

BackgroundJobBase::Ticket BackgroundJobBase::supersede()
{
    if (m_cancel)
        m_cancel->store(true);
    m_cancel = std::make_shared<std::atomic_bool>(false);
    m_running = true;
    return {++m_generation, m_cancel};
}

void BackgroundJobBase::whenPoolFree(std::function<void()> submit)
{
    if (m_onPool)
        m_waiting = std::move(submit);
    else
        submit();
}

void BackgroundJobBase::submitted(QFutureWatcherBase *watcher)
{
    m_onPool = watcher;
}

bool BackgroundJobBase::returned(quint64 generation)
{
    m_onPool = nullptr;
    const bool current = isCurrent(generation);
    if (current)
        m_running = false;
    // Only a superseded run can leave one waiting.
    if (m_waiting)
        std::exchange(m_waiting, {})();
    return current;
}

} // namespace dextra
