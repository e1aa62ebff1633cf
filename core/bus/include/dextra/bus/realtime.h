// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QString>

namespace dextra {

/**
 * Real-time scheduling for the thread that polls the bus. A 1 kHz sync-read loop on a busy
 * desktop loses its slot whenever the scheduler runs something else for a few ms; under
 * SCHED_FIFO it preempts ordinary work and wakes on time. The loop sleeps between ticks,
 * so it never takes a core for itself (and Linux caps real-time threads at 95 % of each
 * second regardless).
 *
 * Needs CAP_SYS_NICE or an RLIMIT_RTPRIO ≥ priority (root, or an `@audio - rtprio 20`
 * style line in /etc/security/limits.conf); without it nothing changes and the error says
 * why. Linux only; elsewhere it reports that it is not supported.
 */
class RealtimeScheduling
{
public:
    /// Asks for SCHED_FIFO at `priority` (1…99) for the calling thread.
    static Status request(int priority = kDefaultPriority);
    /// Puts the calling thread back under the normal scheduler (SCHED_OTHER).
    static void release();
    /// The calling thread's policy, e.g. "SCHED_FIFO priority 20" or "normal (SCHED_OTHER)".
    static QString describe();

    /// Above ordinary threads and below the kernel's own real-time work (IRQ threads: 50).
    static constexpr int kDefaultPriority = 20;
};

} // namespace dextra
