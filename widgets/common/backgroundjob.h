// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundpool.h"

#include "dextra/common/result.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

class QThread;

namespace dextra {

class BackgroundJobBase;

/**
 * What the work of one BackgroundJob run holds on its pool thread: the run's cancel flag, in the
 * form the core functions take. BackgroundJob<T, Progress>::Run adds progress() and partial(),
 * which are for the thread the work runs on (the core calls its callbacks there); the flag may
 * be polled from any thread (the core's helpers do).
 */
class BackgroundRun
{
public:
    /// Set by cancel(), discard(), a newer start() and the job's destruction.
    const std::atomic_bool *cancelFlag() const { return m_cancel.get(); }
    bool isCancelled() const { return m_cancel->load(); }

protected:
    BackgroundRun(BackgroundJobBase *job, quint64 generation, std::shared_ptr<std::atomic_bool> cancel);

    /// At the start of the work: the pool thread's priority lowered, the thread noted.
    void enter();
    /// Whether a progress report may go now: one per 30 ms at most (a few tens a second are
    /// smooth; more would only queue up in the GUI thread's event loop).
    bool progressDue();
    /// Queues `f` to the job's thread, where it runs only if this run is still the current one.
    void post(std::function<void()> f) const;
    /// The text an exception thrown by the work arrives as.
    static QString failureText(std::exception_ptr exception);

private:
    BackgroundJobBase *m_job;
    QThread *m_home; ///< the job's thread
    quint64 m_generation;
    std::shared_ptr<std::atomic_bool> m_cancel;
    std::chrono::steady_clock::time_point m_lastProgress{};
};

/**
 * The untyped part of BackgroundJob: the generation counter, the cancel flag of the current run
 * and the one run on the pool. See BackgroundJob.
 */
class BackgroundJobBase : public QObject
{
    Q_OBJECT

public:
    /// Cancels the current run and waits for the run on the pool (see BackgroundJob).
    ~BackgroundJobBase() override;

    /// From start() until the current run's result has been delivered, or discard().
    bool isRunning() const { return m_running; }
    /// Sets the current run's cancel flag: the work stops at its next poll and what it returns
    /// then (the core's functions mark such a result cancelled, or give their error) still
    /// arrives. Nothing when no run is current.
    void cancel();
    /// Cancels the current run and drops it: nothing of it arrives any more, and isRunning()
    /// is false at once (its thread may still be winding down; the next start() waits for it).
    void discard();
    /// The pool thread the last run worked on; null before the first.
    QThread *lastWorkerThread() const { return m_lastWorkerThread.load(); }

protected:
    explicit BackgroundJobBase(QObject *parent);

    struct Ticket
    {
        quint64 generation = 0;
        std::shared_ptr<std::atomic_bool> cancel;
    };
    /// A new current run: the previous one's flag set, the generation counted up.
    Ticket supersede();
    /// Calls `submit` now, or keeps it (only the latest) until the run on the pool has returned.
    void whenPoolFree(std::function<void()> submit);
    /// `watcher` watches the run just put on the pool.
    void submitted(QFutureWatcherBase *watcher);
    /// The run on the pool of `generation` has returned and its watcher said so. True when it
    /// is the current run (then isRunning() is false from here): its result is to be delivered.
    bool returned(quint64 generation);

private:
    friend class BackgroundRun;
    bool isCurrent(quint64 generation) const { return m_running && generation == m_generation; }

    quint64 m_generation = 0;
    std::shared_ptr<std::atomic_bool> m_cancel; ///< the current run's
    bool m_running = false;
    QFutureWatcherBase *m_onPool = nullptr;     ///< the run on the pool, current or superseded
    std::function<void()> m_waiting;            ///< the current run, waiting for m_onPool
    std::atomic<QThread *> m_lastWorkerThread{nullptr};
};

/**
 * One long job of a widget (a design map, a tolerance band, an optimisation, an STL render, a
 * recording loaded or analysed): the work on a pool thread, a value of type T (or an Error) back
 * on the GUI thread, progress of type Progress in between. A member (or child) of the widget
 * whose job it is; created, used and destroyed on the GUI thread.
 *
 * The work. start(work) runs `work(run)` on backgroundPool(), never Qt's global pool (see
 * backgroundpool.h), with the thread's priority lowered (lowerThisThreadsPriority()). It gets
 * its inputs by value: capture copies, never the widget, which it must not touch. It returns a
 * T or a Result<T>. `run` (a Run) gives it the cancel flag (cancelFlag(), the
 * `const std::atomic_bool *` of the core's functions) and two ways back to the GUI thread:
 * progress(), throttled to one per 30 ms (the last one held back arrives just before the result),
 * and partial(), every one (a map's coarse-to-fine levels).
 *
 * Runs and generations. start() supersedes the current run: its cancel flag is set and nothing of
 * it arrives any more (progress, partial values, result), even what it had sent already but the
 * event loop had not yet delivered. A job has one run on the pool at a time: a run started while a
 * superseded one winds down (until its next poll of the flag) waits for it, and of several waiting
 * only the latest runs. So a burst of starts (a drag) costs one run after the one going, and two
 * runs of a job never compete for the cores.
 *
 * Callbacks, set once before the first start(), all on the GUI thread from the event loop (never
 * inside start(), cancel() or discard()), and only for the current run: onProgress(),
 * onPartial(), and onFinished(Result<T>) exactly once for every run that was neither superseded
 * nor discarded, cancelled or not; isRunning() is already false then, and the callback may
 * start() again.
 *
 * Errors. The work's own Error arrives as the Result's error. Any exception thrown by the work
 * (NLopt's, std::bad_alloc, anything) is caught on the pool thread and arrives the same way, with
 * std::exception::what() as the message: nothing escapes the pool thread.
 *
 * Destruction cancels the current run and waits for the run on the pool (a run still waiting
 * for it is dropped), and no callback comes after it: `this` of the widget captured in the
 * callbacks stays valid as long as the job is the widget's member or child. It blocks only until
 * the work's next poll of the flag, so the work must poll it (or be short). A run that no pool
 * thread had taken yet runs then, cancelled, on the GUI thread itself (Qt's wait takes it back
 * from the pool).
 *
 * QFutureWatcher, not QFuture::then(context): in Qt 6.4 a continuation asserts that its context
 * still exists, and the pool thread runs it after waitForFinished() has already returned, so a
 * job destroyed just after its run could not promise that.
 */
template<typename T, typename Progress = int>
class BackgroundJob : public BackgroundJobBase
{
    // The result is moved out of its QFuture only when moving cannot throw, else copied (a
    // recording of 10⁷ rows must not be).
    static_assert(std::is_nothrow_move_constructible_v<Result<T>>, "T must move without throwing");

public:
    /// The run as its work sees it (see BackgroundRun).
    class Run : public BackgroundRun
    {
    public:
        /// Throttled; the latest report held back arrives just before the result.
        void progress(Progress p)
        {
            if (!progressDue()) {
                m_held = std::move(p);
                return;
            }
            m_held.reset();
            deliver(&BackgroundJob::m_onProgress, std::move(p));
        }
        /// A value on the way to the result (a coarser map); every one arrives, in order.
        void partial(T value) { deliver(&BackgroundJob::m_onPartial, std::move(value)); }

    private:
        friend class BackgroundJob;
        Run(BackgroundJob *job, const Ticket &ticket)
            : BackgroundRun(job, ticket.generation, ticket.cancel)
            , m_typedJob(job)
        {
        }

        template<typename Work>
        Result<T> execute(Work &work)
        {
            enter();
            Result<T> out = guarded(work);
            if (m_held)
                deliver(&BackgroundJob::m_onProgress, *std::exchange(m_held, std::nullopt));
            return out;
        }

        template<typename Work>
        Result<T> guarded(Work &work)
        {
            try {
                return work(*this);
            } catch (...) {
                return Error{failureText(std::current_exception())};
            }
        }

        /// `value` to the job's `callback`, on the job's thread.
        template<typename Callback, typename Value>
        void deliver(Callback BackgroundJob::*callback, Value value)
        {
            post([job = m_typedJob, callback, value = std::move(value)] {
                if (job->*callback)
                    (job->*callback)(value);
            });
        }

        BackgroundJob *m_typedJob; ///< only for the callbacks, which run on the job's thread
        std::optional<Progress> m_held;
    };

    explicit BackgroundJob(QObject *parent = nullptr)
        : BackgroundJobBase(parent)
    {
    }

    void onFinished(std::function<void(Result<T>)> f) { m_onFinished = std::move(f); }
    void onProgress(std::function<void(const Progress &)> f) { m_onProgress = std::move(f); }
    void onPartial(std::function<void(const T &)> f) { m_onPartial = std::move(f); }

    /// Starts `work(Run &)` (returning T or Result<T>), superseding the current run.
    template<typename Work>
    void start(Work work)
    {
        static_assert(std::is_convertible_v<std::invoke_result_t<Work &, Run &>, Result<T>>,
                      "the work returns a T or a Result<T>");
        const Ticket ticket = supersede();
        whenPoolFree([this, ticket, work = std::move(work)]() mutable { submit(ticket, std::move(work)); });
    }

private:
    template<typename Work>
    void submit(const Ticket &ticket, Work work)
    {
        auto *watcher = new QFutureWatcher<Result<T>>(this);
        connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, generation = ticket.generation] {
            Result<T> result = watcher->future().takeResult();
            watcher->deleteLater();
            if (returned(generation) && m_onFinished)
                m_onFinished(std::move(result));
        });
        submitted(watcher);
        auto task = [run = Run(this, ticket), work = std::move(work)]() mutable { return run.execute(work); };
        watcher->setFuture(QtConcurrent::run(backgroundPool(), std::move(task)));
    }

    std::function<void(Result<T>)> m_onFinished;
    std::function<void(const Progress &)> m_onProgress;
    std::function<void(const T &)> m_onPartial;
};

/**
 * A job's result as an outcome struct {ok, error, value} for a signal (queued signals and
 * QSignalSpy need a default-constructible type, which Result<T> is not): the value goes to
 * `field`.
 */
template<typename Outcome, typename T>
Outcome outcomeOf(Result<T> result, T Outcome::*field)
{
    Outcome out;
    out.ok = result.ok();
    out.error = result.errorString();
    if (result.ok())
        out.*field = std::move(result).value();
    return out;
}

} // namespace dextra
