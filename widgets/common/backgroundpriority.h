// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dextra {

/**
 * Lowers the calling thread's CPU priority for long background work (BackgroundJob calls it at
 * the start of every run), so that the GUI thread gets a core at once when it wants one (the jobs
 * also run on their own pool, backgroundPool(), for the reason given there). On Linux this is the
 * thread's nice value (+10; threads it starts inherit it), elsewhere QThread::LowPriority. A pool
 * thread keeps the lower priority for the background tasks after it: raising it back needs a
 * privilege a user does not have.
 */
void lowerThisThreadsPriority();

} // namespace dextra
