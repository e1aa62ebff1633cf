// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/common/parallel.h"

#include <QRunnable>
#include <QThread>
#include <QThreadPool>

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

namespace dextra {

namespace {

QThreadPool &computePool()
{
    static QThreadPool *pool = [] {
        auto *p = new QThreadPool; // lives as long as the program: pool threads may outlive main()'s objects
        p->setMaxThreadCount(machineThreads());
        p->setExpiryTimeout(30000);
        return p;
    }();
    return *pool;
}

/// One helper's share of a run: the work loop, and a flag the caller waits on once it started.
class Helper : public QRunnable
{
public:
    explicit Helper(std::function<void()> work) : m_work(std::move(work)) { setAutoDelete(false); }

    void run() override
    {
        m_work();
        const std::lock_guard lock(m_mutex);
        m_done = true;
        m_finished.notify_all();
    }
    void wait()
    {
        std::unique_lock lock(m_mutex);
        m_finished.wait(lock, [this] { return m_done; });
    }

private:
    std::function<void()> m_work;
    std::mutex m_mutex;
    std::condition_variable m_finished;
    bool m_done = false;
};

} // namespace

int machineThreads()
{
    return std::max(1, QThread::idealThreadCount());
}

ParallelRun parallelFor(int n, int threads, int chunk, const std::atomic_bool *cancel,
                        const std::function<bool(int, int)> &progress, const std::function<void(int)> &body)
{
    chunk = std::max(1, chunk);
    std::atomic_int next{0};
    std::atomic_int done{0};
    std::atomic_bool stop{false};
    const auto work = [&](bool reports) {
        for (;;) {
            if (stop.load(std::memory_order_relaxed) || (cancel && cancel->load(std::memory_order_relaxed))) {
                stop = true;
                return;
            }
            const int first = next.fetch_add(chunk);
            if (first >= n)
                return;
            const int last = std::min(n, first + chunk);
            for (int i = first; i < last; ++i)
                body(i);
            const int now = done.fetch_add(last - first) + (last - first);
            if (reports && progress && !progress(now, n))
                stop = true;
        }
    };
    int count = threads > 0 ? threads : machineThreads();
    count = std::clamp(count, 1, std::max(1, (n + chunk - 1) / chunk));
    // With helpers, the first chunk is kept for the calling thread (index 0 always runs there).
    const int reserved = count > 1 ? std::min(n, chunk) : 0;
    next = reserved;
    std::vector<std::unique_ptr<Helper>> helpers;
    QThreadPool &pool = computePool();
    for (int t = 1; t < count; ++t) {
        helpers.push_back(std::make_unique<Helper>([&work] { work(false); }));
        pool.start(helpers.back().get());
    }
    bool ranReserved = true;
    if (reserved > 0) {
        if (cancel && cancel->load()) {
            stop = true;
            ranReserved = false;
        } else {
            for (int i = 0; i < reserved; ++i)
                body(i);
            const int now = done.fetch_add(reserved) + reserved;
            if (progress && !progress(now, n))
                stop = true;
        }
    }
    work(true);
    // A helper still queued (every pool thread busy, e.g. this run is itself on one) has nothing
    // left to do: take it back instead of waiting for a thread that may never come.
    for (auto &h : helpers)
        if (!pool.tryTake(h.get()))
            h->wait();
    return {ranReserved ? std::min(n, next.load()) : 0, stop.load()};
}

void parallelParts(int parts, const std::function<void(int)> &body)
{
    if (parts <= 0)
        return;
    (void)parallelFor(parts, parts, 1, nullptr, {}, body);
}

} // namespace dextra
