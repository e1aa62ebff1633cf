// SPDX-License-Identifier: GPL-3.0-or-later
// BackgroundJob, the one way a widget runs long work: off the GUI thread on the background pool
// at a lowered priority, results and throttled progress back on the GUI thread for the current
// run only, cancel, errors instead of escaping exceptions, and a destructor that waits.
#include "common/backgroundjob.h"
#include "common/backgroundpool.h"

#include "waitfor.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSemaphore>
#include <QThread>
#include <QThreadPool>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

using namespace dextra;

namespace {

constexpr int kGenerous = 60000; // ms: a loaded 2-core machine shared with the whole team

using IntJob = BackgroundJob<int>;

/// A few microseconds of arithmetic: a chunk of work between two polls of the cancel flag.
double chunk()
{
    volatile double sum = 0;
    for (int i = 1; i < 2000; ++i)
        sum = sum + std::sqrt(double(i));
    return sum;
}

/// The calling thread's nice value (Linux), or 0.
int niceOfThisThread()
{
#ifdef Q_OS_LINUX
    return ::getpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)));
#else
    return 0;
#endif
}

} // namespace

TEST(BackgroundJob, TheResultArrivesOnTheGuiThreadFromALowPriorityThreadOfTheBackgroundPool)
{
    std::atomic<QThread *> worker{nullptr};
    std::atomic<int> nice{-100};
    std::optional<Result<int>> result;
    QThread *deliveredOn = nullptr;
    IntJob job;
    job.onFinished([&](Result<int> r) {
        deliveredOn = QThread::currentThread();
        result.emplace(std::move(r));
    });
    job.start([&worker, &nice](IntJob::Run &) {
        worker = QThread::currentThread();
        nice = niceOfThisThread();
        return 42;
    });
    EXPECT_TRUE(job.isRunning());
    EXPECT_FALSE(result) << "never delivered inside start()";
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, kGenerous));
    ASSERT_TRUE(result->ok());
    EXPECT_EQ(result->value(), 42);
    EXPECT_FALSE(job.isRunning());
    EXPECT_EQ(deliveredOn, QCoreApplication::instance()->thread());
    ASSERT_NE(worker.load(), nullptr);
    EXPECT_NE(worker.load(), QCoreApplication::instance()->thread());
    EXPECT_EQ(job.lastWorkerThread(), worker.load());
    EXPECT_TRUE(backgroundPool()->contains(worker.load()));
    EXPECT_FALSE(QThreadPool::globalInstance()->contains(worker.load())) << "the raster engine's pool stays free";
#ifdef Q_OS_LINUX
    EXPECT_GE(nice.load(), 10) << "the GUI thread gets a core first";
#endif
}

TEST(BackgroundJob, ASupersededRunsProgressPartialsAndResultNeverArrive)
{
    using Job = BackgroundJob<int, int>;
    QSemaphore posted, superseded;
    std::atomic_bool firstSawItsFlag{false}, firstReturned{false}, overlapped{false};
    std::vector<int> progress, partials, results;
    Job job;
    job.onProgress([&](int run) { progress.push_back(run); });
    job.onPartial([&](int run) { partials.push_back(run); });
    job.onFinished([&](Result<int> r) { results.push_back(r.ok() ? r.value() : -1); });

    job.start([&](Job::Run &run) {
        run.progress(1);
        run.partial(1);
        posted.release();
        // Queued to the GUI thread but not delivered yet when the second run supersedes this one.
        superseded.tryAcquire(1, kGenerous);
        firstSawItsFlag = run.isCancelled();
        run.progress(1);
        run.partial(1);
        firstReturned = true;
        return 1;
    });
    ASSERT_TRUE(posted.tryAcquire(1, kGenerous)); // blocks the event loop: nothing of it delivered
    job.start([&](Job::Run &run) {
        overlapped = !firstReturned;
        run.progress(2);
        run.partial(2);
        return 2;
    });
    superseded.release();
    ASSERT_TRUE(waitFor([&] { return !results.empty(); }, kGenerous));
    QCoreApplication::processEvents();

    EXPECT_TRUE(firstSawItsFlag) << "a newer start() sets the superseded run's cancel flag";
    EXPECT_FALSE(overlapped) << "the second run waits until the first has returned";
    EXPECT_EQ(results, std::vector<int>{2});
    EXPECT_EQ(progress, std::vector<int>{2});
    EXPECT_EQ(partials, std::vector<int>{2});
    EXPECT_FALSE(job.isRunning());
}

TEST(BackgroundJob, CancelStopsARunThatPollsTheFlagAndItsResultStillArrives)
{
    QSemaphore started;
    std::optional<Result<int>> result;
    IntJob job;
    job.onFinished([&](Result<int> r) { result.emplace(std::move(r)); });
    job.start([&started](IntJob::Run &run) {
        const std::atomic_bool *cancel = run.cancelFlag(); // as the core's functions take it
        started.release();
        int chunks = 0;
        while (!cancel->load() && chunks < 100'000'000) {
            chunk();
            ++chunks;
        }
        return cancel->load() ? -chunks : chunks;
    });
    ASSERT_TRUE(started.tryAcquire(1, kGenerous));
    EXPECT_TRUE(job.isRunning());
    job.cancel();
    EXPECT_TRUE(job.isRunning()) << "until the cancelled run's result has arrived";
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, kGenerous));
    ASSERT_TRUE(result->ok());
    EXPECT_LE(result->value(), 0) << "the work saw the flag";
    EXPECT_FALSE(job.isRunning());
}

TEST(BackgroundJob, AnExceptionInTheWorkArrivesAsAnErrorAndTheJobGoesOn)
{
    std::vector<Result<int>> results;
    IntJob job;
    job.onFinished([&](Result<int> r) { results.push_back(std::move(r)); });
    const auto finish = [&](auto work) {
        const size_t before = results.size();
        job.start(work);
        return waitFor([&] { return results.size() > before; }, kGenerous);
    };

    ASSERT_TRUE(finish([](IntJob::Run &) -> int { throw std::runtime_error("nlopt roundoff-limited"); }));
    ASSERT_TRUE(finish([](IntJob::Run &) -> int { throw 42; }));
    ASSERT_TRUE(finish([](IntJob::Run &) -> Result<int> { return Error{QStringLiteral("the core said no")}; }));
    ASSERT_TRUE(finish([](IntJob::Run &) { return 7; }));
    ASSERT_EQ(results.size(), 4u);
    EXPECT_FALSE(results[0].ok());
    EXPECT_EQ(results[0].errorString(), QStringLiteral("nlopt roundoff-limited"));
    EXPECT_FALSE(results[1].ok());
    EXPECT_FALSE(results[1].errorString().isEmpty()) << "not a std::exception: still a text";
    EXPECT_EQ(results[2].errorString(), QStringLiteral("the core said no"));
    ASSERT_TRUE(results[3].ok());
    EXPECT_EQ(results[3].value(), 7);
}

TEST(BackgroundJob, ProgressIsThrottledOnTheGuiThreadAndItsLastReportComesBeforeTheResult)
{
    using Job = BackgroundJob<int, int>;
    std::vector<int> progress;
    std::vector<QThread *> threads;
    std::atomic<qint64> workedMs{0};
    bool progressAfterResult = false, finished = false;
    Job job;
    job.onProgress([&](int p) {
        progress.push_back(p);
        threads.push_back(QThread::currentThread());
        progressAfterResult = progressAfterResult || finished;
    });
    job.onFinished([&](Result<int>) { finished = true; });
    job.start([&workedMs](Job::Run &run) {
        QElapsedTimer clock;
        clock.start();
        int reports = 0;
        while (clock.elapsed() < 200) { // a report after every chunk, thousands of them
            chunk();
            run.progress(++reports);
        }
        workedMs = clock.elapsed();
        return reports;
    });
    ASSERT_TRUE(waitFor([&] { return finished; }, kGenerous));
    EXPECT_FALSE(progressAfterResult);
    ASSERT_GE(progress.size(), 2u);
    EXPECT_LE(qint64(progress.size()), workedMs / 30 + 2) << "one report per 30 ms at most";
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    EXPECT_GT(progress.back(), 1000) << "the last report, held back by the throttle, arrives";
    for (QThread *t : threads)
        EXPECT_EQ(t, QCoreApplication::instance()->thread());
}

TEST(BackgroundJob, DiscardDropsTheRunAtOnce)
{
    QSemaphore release;
    std::vector<int> results;
    IntJob job;
    job.onFinished([&](Result<int> r) { results.push_back(r.ok() ? r.value() : -1); });
    job.start([&release](IntJob::Run &) {
        release.tryAcquire(1, kGenerous);
        return 1;
    });
    job.discard();
    EXPECT_FALSE(job.isRunning());
    release.release();
    job.start([](IntJob::Run &) { return 2; });
    ASSERT_TRUE(waitFor([&] { return !results.empty(); }, kGenerous));
    QCoreApplication::processEvents();
    EXPECT_EQ(results, std::vector<int>{2});
}

TEST(BackgroundJob, DestructionCancelsAndWaitsForTheRunInFlightAndDropsTheOneWaiting)
{
    QSemaphore started;
    auto ended = std::make_shared<std::atomic_bool>(false);
    auto waitingBegan = std::make_shared<std::atomic_bool>(false);
    bool delivered = false;
    auto job = std::make_unique<IntJob>();
    job->onFinished([&delivered](Result<int>) { delivered = true; });
    job->start([ended, &started](IntJob::Run &run) {
        started.release();
        while (!run.isCancelled())
            chunk();
        // The last chunk after the flag: the destructor must wait for it too.
        for (int i = 0; i < 2000; ++i)
            chunk();
        ended->store(true);
        return 1;
    });
    ASSERT_TRUE(started.tryAcquire(1, kGenerous));
    job->start([waitingBegan](IntJob::Run &) {
        waitingBegan->store(true);
        return 2;
    });
    job.reset();
    EXPECT_TRUE(ended->load()) << "the destructor returned before the run on the pool had ended";
    EXPECT_FALSE(waitingBegan->load()) << "a run that had not begun is dropped";
    QCoreApplication::processEvents();
    EXPECT_FALSE(delivered);
}
