// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "control/controlworkspace.h"

#include <QSignalSpy>

namespace dextra {

/// Connects the workspace to the simulated hand and waits for the connection.
inline bool connectToSim(ControlWorkspace &w)
{
    QSignalSpy connection(&w, &ControlWorkspace::connectionChanged);
    w.connectToHand(QStringLiteral("sim"));
    return connection.wait(3000);
}

} // namespace dextra
