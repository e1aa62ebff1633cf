// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/sim/simtransport.h"

#include <QCoreApplication>

#include <algorithm>

namespace dextra {

SimTransport::SimTransport(const sim::HandConfig &config, Clock clock)
    : m_hand(config)
    , m_clock(clock)
{
    m_wall.start();
}

Status SimTransport::open()
{
    m_open = true;
    return Ok{};
}

void SimTransport::close()
{
    m_open = false;
}

QString SimTransport::description() const
{
    return m_clock == Clock::Virtual ? QStringLiteral("simulated hand (virtual clock)")
                                     : QStringLiteral("simulated hand");
}

double SimTransport::now() const
{
    return m_clock == Clock::Virtual ? m_time : double(m_wall.nsecsElapsed()) * 1e-9;
}

void SimTransport::advance(double t)
{
    if (m_clock == Clock::Virtual) {
        m_time = std::max(m_time, t);
    } else {
        sleepSeconds(t - now());
    }
    m_hand.advanceTo(now());
}

Status SimTransport::write(const QByteArray &bytes)
{
    callTransportWriteHook();
    if (!m_open)
        return Error{QCoreApplication::translate("dextra", "simulated hand: not open")};
    if (!m_hand.connected())
        return Error{QCoreApplication::translate("dextra", "simulated hand: device disconnected")};
    if (m_overhead > 0)
        advance(now() + m_overhead);
    m_hand.advanceTo(now());
    m_hand.receive(bytes, now());
    return Ok{};
}

Result<QByteArray> SimTransport::read(double timeout)
{
    if (!m_open)
        return Error{QCoreApplication::translate("dextra", "simulated hand: not open")};
    if (m_overhead > 0)
        advance(now() + m_overhead);
    const double deadline = now() + std::max(0.0, timeout);
    for (;;) {
        if (!m_hand.connected())
            return Error{QCoreApplication::translate("dextra", "simulated hand: device disconnected")};
        const auto next = m_hand.nextOutputTime();
        if (next && *next <= now())
            return m_hand.takeOutput(now());
        if (next && *next <= deadline) {
            advance(*next);
            continue;
        }
        advance(deadline);
        return m_hand.takeOutput(now());
    }
}

void SimTransport::waitUntil(double t)
{
    advance(t);
}

Status SimTransport::setBaud(int baud)
{
    if (baud <= 0)
        return Error{QCoreApplication::translate("dextra", "baud: must be > 0, got %1").arg(baud)};
    m_hand.setLineBaud(baud);
    return Ok{};
}

std::vector<FlexSample> SimTransport::takeFlexSamples()
{
    m_hand.advanceTo(now());
    return m_hand.takeFlexSamples();
}

} // namespace dextra
