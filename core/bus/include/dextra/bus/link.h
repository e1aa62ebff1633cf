// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
#include "dextra/bus/transport.h"

#include <QString>

#include <functional>
#include <memory>

namespace dextra {

/// A link to the hand before it is opened: its transport and, when the link carries one, its
/// flex-sensor stream (which lives as long as the transport).
struct BusLink
{
    std::unique_ptr<Transport> transport;
    FlexSource *flex = nullptr;
};

/**
 * Makes the link a port name stands for. The bus itself knows serial ports (serialLink()); the
 * program that puts the bus together adds what else a name may mean (core/sim: "sim", the
 * simulated hand), so the bus never depends on the simulator.
 */
using LinkFactory = std::function<BusLink(const QString &port, int baud)>;

/// `port` as a serial port at `baud` (8N1, no flow control).
BusLink serialLink(const QString &port, int baud);

} // namespace dextra
