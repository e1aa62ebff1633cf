// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/backgroundpriority.h"

#include <QThread>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <cerrno>
#endif

namespace dextra {

void lowerThisThreadsPriority()
{
#ifdef Q_OS_LINUX
    // Linux applies nice per thread (the tid); QThread priorities do nothing under SCHED_OTHER.
    constexpr int kNicer = 10;
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    errno = 0;
    const int now = ::getpriority(PRIO_PROCESS, tid);
    if (errno == 0 && now < kNicer)
        ::setpriority(PRIO_PROCESS, tid, kNicer);
#else
    QThread::currentThread()->setPriority(QThread::LowPriority);
#endif
}

} // namespace dextra
