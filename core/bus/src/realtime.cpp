// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/realtime.h"

#include <QCoreApplication>

#if defined(Q_OS_LINUX)
#include <pthread.h>
#include <sched.h>
#include <cstring>
#endif

namespace dextra {

Status RealtimeScheduling::request(int priority)
{
#if defined(Q_OS_LINUX)
    if (priority < 1 || priority > 99)
        return Error{QCoreApplication::translate("dextra", "real-time priority: must be in 1…99, got %1").arg(priority)};
    sched_param param{};
    param.sched_priority = priority;
    if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); err != 0)
        return Error{QCoreApplication::translate("dextra", "real-time scheduling (SCHED_FIFO %1) refused: %2")
                         .arg(priority)
                         .arg(QString::fromLocal8Bit(std::strerror(err)))};
    return Ok{};
#else
    Q_UNUSED(priority);
    return Error{QCoreApplication::translate("dextra", "real-time scheduling is only supported on Linux")};
#endif
}

void RealtimeScheduling::release()
{
#if defined(Q_OS_LINUX)
    sched_param param{};
    param.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
#endif
}

QString RealtimeScheduling::describe()
{
#if defined(Q_OS_LINUX)
    int policy = 0;
    sched_param param{};
    if (pthread_getschedparam(pthread_self(), &policy, &param) == 0 && (policy == SCHED_FIFO || policy == SCHED_RR))
        return QStringLiteral("%1 priority %2")
            .arg(policy == SCHED_FIFO ? QStringLiteral("SCHED_FIFO") : QStringLiteral("SCHED_RR"))
            .arg(param.sched_priority);
#endif
    return QStringLiteral("normal (SCHED_OTHER)");
}

} // namespace dextra
