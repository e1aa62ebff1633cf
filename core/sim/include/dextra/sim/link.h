// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/link.h"
#include "dextra/sim/simtransport.h"

namespace dextra::sim {

/// A link made for a port name; `simulator` is the hand behind it when the name was "sim".
struct MadeLink : BusLink
{
    SimulatedHand *simulator = nullptr;
};

/// "sim": the simulated built hand on `clock` (its flex sensors are the link's); any other name:
/// that serial port.
MadeLink makeLink(const QString &port, int baud, SimTransport::Clock clock);

/// makeLink() on `clock` as the factory a HandConnection or BusSession takes.
LinkFactory linkFactory(SimTransport::Clock clock);

} // namespace dextra::sim
