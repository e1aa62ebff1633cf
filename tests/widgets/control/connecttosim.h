// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "control/controlworkspace.h"
#include "simlinks.h"

#include "dextra/bus/handconnection.h"

#include <QMetaObject>
#include <QSignalSpy>

#include <functional>

namespace dextra {

/// Connects the workspace to the simulated hand and waits for the connection.
inline bool connectToSim(ControlWorkspace &w)
{
    QSignalSpy connection(&w, &ControlWorkspace::connectionChanged);
    w.connectToHand(QStringLiteral("sim"));
    return connection.wait(3000);
}

/// The Control workspace on a link of its own whose simulated hand the test can reach.
struct SimControl
{
    test::SimLinks links;
    HandConnection hand{links.factory()};
    ControlWorkspace w{&hand};
};

/// Runs `f` on the simulated hand in the bus thread, and waits for it.
inline void onSimHand(SimControl &c, const std::function<void(sim::SimulatedHand &)> &f)
{
    QMetaObject::invokeMethod(c.w.busWorker(), [&] { f(*c.links.hand()); }, Qt::BlockingQueuedConnection);
}

} // namespace dextra
