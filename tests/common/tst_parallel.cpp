// SPDX-License-Identifier: GPL-3.0-or-later
// parallelFor() and parallelParts(): every index run once, a stopped run a prefix of whole
// chunks, index 0 on the calling thread, and safe to call from a pool thread.
#include "dextra/common/parallel.h"

#include <QThread>
#include <QThreadPool>

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

using namespace dextra;

TEST(Parallel, EveryIndexRunsExactlyOnce)
{
    for (const int threads : {1, 2, 3, 8}) {
        for (const int chunk : {1, 7, 1000}) {
            std::vector<std::atomic_int> runs(997);
            const ParallelRun run = parallelFor(int(runs.size()), threads, chunk, nullptr, {}, [&](int i) { ++runs[std::size_t(i)]; });
            EXPECT_FALSE(run.stopped);
            EXPECT_EQ(run.completed, int(runs.size()));
            for (std::size_t i = 0; i < runs.size(); ++i)
                ASSERT_EQ(runs[i].load(), 1) << "index " << i << ", " << threads << " threads, chunks of " << chunk;
        }
    }
}

TEST(Parallel, IndexZeroAndTheProgressRunOnTheCallingThread)
{
    const std::thread::id caller = std::this_thread::get_id();
    std::thread::id ranZero;
    bool progressElsewhere = false;
    parallelFor(64, 4, 4, nullptr,
                [&](int done, int total) {
                    progressElsewhere = progressElsewhere || std::this_thread::get_id() != caller;
                    EXPECT_LE(done, total);
                    return true;
                },
                [&](int i) {
                    if (i == 0)
                        ranZero = std::this_thread::get_id();
                });
    EXPECT_EQ(ranZero, caller);
    EXPECT_FALSE(progressElsewhere);
}

TEST(Parallel, AStoppedRunHasRunAPrefixOfWholeChunks)
{
    // Stopped from the progress callback at its third call: on one thread, after three chunks.
    int calls = 0;
    std::vector<std::atomic_int> runs(10000);
    const ParallelRun alone = parallelFor(int(runs.size()), 1, 10, nullptr, [&](int, int) { return ++calls < 3; },
                                          [&](int i) { ++runs[std::size_t(i)]; });
    EXPECT_TRUE(alone.stopped);
    EXPECT_EQ(alone.completed, 30);
    for (std::size_t i = 0; i < runs.size(); ++i)
        ASSERT_EQ(runs[i].load(), i < 30 ? 1 : 0) << i;

    // On several threads the others finish the chunks they took: what ran is still a prefix
    // of whole chunks, each index once.
    for (auto &r : runs)
        r = 0;
    calls = 0;
    const ParallelRun shared = parallelFor(int(runs.size()), 4, 10, nullptr, [&](int, int) { return ++calls < 3; },
                                           [&](int i) { ++runs[std::size_t(i)]; });
    EXPECT_TRUE(shared.stopped);
    EXPECT_TRUE(shared.completed % 10 == 0 || shared.completed == int(runs.size())) << shared.completed;
    for (std::size_t i = 0; i < runs.size(); ++i)
        ASSERT_EQ(runs[i].load(), int(i) < shared.completed ? 1 : 0) << i;

    // A cancel flag set before the run: nothing runs.
    const std::atomic_bool cancelled{true};
    std::atomic_int any{0};
    const ParallelRun none = parallelFor(100, 2, 1, &cancelled, {}, [&](int) { ++any; });
    EXPECT_TRUE(none.stopped);
    EXPECT_EQ(none.completed, 0);
    EXPECT_EQ(any.load(), 0);
}

TEST(Parallel, PartsRunOnceEachWithPartZeroHere)
{
    const std::thread::id caller = std::this_thread::get_id();
    std::mutex m;
    std::multiset<int> ran;
    std::thread::id zero;
    parallelParts(5, [&](int part) {
        const std::lock_guard lock(m);
        ran.insert(part);
        if (part == 0)
            zero = std::this_thread::get_id();
    });
    EXPECT_EQ(ran, (std::multiset<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(zero, caller);
    parallelParts(0, [&](int) { ADD_FAILURE() << "no parts, no calls"; });
}

TEST(Parallel, ACallFromEveryPoolThreadAtOnceStillFinishes)
{
    // Runs nested inside runs (a design map inside a background job): with every worker busy,
    // the helpers that never got a thread are taken back instead of waited for.
    QThreadPool outer;
    outer.setMaxThreadCount(machineThreads() + 2);
    std::atomic_int total{0};
    for (int k = 0; k < machineThreads() + 2; ++k)
        outer.start([&total] {
            parallelFor(200, 0, 1, nullptr, {}, [&total](int) {
                parallelFor(10, 0, 1, nullptr, {}, [&total](int) { ++total; });
            });
        });
    ASSERT_TRUE(outer.waitForDone(60000));
    EXPECT_EQ(total.load(), (machineThreads() + 2) * 200 * 10);
}
