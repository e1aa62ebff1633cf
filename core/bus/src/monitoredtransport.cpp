// SPDX-License-Identifier: GPL-3.0-or-later
// Where the bus monitor meets a transport: its tap on a live link.
#include "dextra/bus/busmonitor.h"

namespace dextra {

MonitoredTransport::MonitoredTransport(std::unique_ptr<Transport> inner)
    : m_inner(std::move(inner))
{
}

Status MonitoredTransport::write(const QByteArray &bytes)
{
    if (m_monitor)
        m_monitor->sent(m_inner->now(), bytes);
    return m_inner->write(bytes);
}

Result<QByteArray> MonitoredTransport::read(double timeout)
{
    auto r = m_inner->read(timeout);
    if (m_monitor && r && !r->isEmpty())
        m_monitor->received(m_inner->now(), *r);
    return r;
}

} // namespace dextra
