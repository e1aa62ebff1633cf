// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <functional>

/**
 * The core's one way to spread CPU work over the machine's cores (a design map, a tolerance
 * band, a large log's parse). Workers come from a thread pool of the core's own, never Qt's
 * global one: the GUI's raster engine fills large areas on the global pool and waits for it, so
 * a job holding that pool would stall every repaint.
 */
namespace dextra {

/// Worker threads for CPU-bound work on this machine (QThread::idealThreadCount(), at least 1).
int machineThreads();

struct ParallelRun
{
    int completed = 0;    ///< indices [0, completed) were all run
    bool stopped = false; ///< cancelled, or the progress callback returned false
};

/**
 * Runs body(i) for every i in [0, n) on `threads` threads (the calling one included; 0: every
 * core), handing out chunks of `chunk` indices in order. The calling thread runs the first chunk
 * (so index 0 always runs there). `cancel` is polled before each chunk is taken; a chunk taken
 * is always finished, so a stopped run has run a prefix of whole chunks. `progress(done, n)` is
 * called on the calling thread only, after each of its chunks; returning false stops the run.
 * body must only write what index i owns. Safe to call from a pool thread: helpers that never
 * got a thread are taken back, not waited for.
 */
ParallelRun parallelFor(int n, int threads, int chunk, const std::atomic_bool *cancel,
                        const std::function<bool(int done, int total)> &progress,
                        const std::function<void(int index)> &body);

/// body(k) for every part k in [0, parts), all at once, part 0 on the calling thread.
void parallelParts(int parts, const std::function<void(int part)> &body);

} // namespace dextra
