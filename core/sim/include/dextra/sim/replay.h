// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QString>
#include <QStringList>

namespace dextra {

/// A capture's requests replayed into a fresh simulated hand, replies compared.
struct CaptureReplay
{
    int requests = 0;      ///< requests sent to the simulator
    int matched = 0;       ///< requests whose replies were byte for byte the captured ones
    QStringList mismatches; ///< one line per request that differed (the first 20)
};

/**
 * Reads a capture file (BusMonitor::startCapture()) and sends its requests, at their
 * captured times, to a fresh simulated built hand on the virtual clock; each request's
 * replies are compared with the whole frames captured after it. Error (naming the line and
 * the field) for a file that is not a capture, or is truncated or malformed.
 */
Result<CaptureReplay> replayCapture(const QString &path);

} // namespace dextra
