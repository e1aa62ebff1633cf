// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/sim/link.h"

namespace dextra::sim {

MadeLink makeLink(const QString &port, int baud, SimTransport::Clock clock)
{
    MadeLink link;
    if (port != QLatin1String("sim")) {
        static_cast<BusLink &>(link) = serialLink(port, baud);
        return link;
    }
    auto hand = std::make_unique<SimTransport>(HandConfig::builtHand(), clock);
    (void)hand->setBaud(baud);
    link.simulator = hand->simulator();
    link.flex = &hand->flexSource();
    link.transport = std::move(hand);
    return link;
}

LinkFactory linkFactory(SimTransport::Clock clock)
{
    return [clock](const QString &port, int baud) -> BusLink { return makeLink(port, baud, clock); };
}

} // namespace dextra::sim
