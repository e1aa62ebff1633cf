// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/link.h"

namespace dextra {

BusLink serialLink(const QString &port, int baud)
{
    return {std::make_unique<SerialTransport>(PortSettings{port, baud}), nullptr};
}

} // namespace dextra
