// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
#include "dextra/bus/transport.h"
#include "dextra/sim/simhand.h"

#include <QElapsedTimer>

namespace dextra {

/**
 * The simulated hand behind the Transport interface, in-process: to the bus it is one more
 * link, and its flex sensors are one more FlexSource (flexSource()).
 * Clock::Virtual: time advances only when the bus waits (read timeouts, waitUntil), so
 * tests and `--port sim` run deterministically and faster than real time.
 * Clock::RealTime: time is the wall clock and waits sleep (the GUI's simulated hand).
 */
class SimTransport : public Transport
{
public:
    enum class Clock { Virtual, RealTime };
    explicit SimTransport(const sim::HandConfig &config = sim::HandConfig::builtHand(),
                          Clock clock = Clock::Virtual);

    Status open() override;
    void close() override;
    bool isOpen() const override { return m_open; }
    Status write(const QByteArray &bytes) override;
    Result<QByteArray> read(double timeout) override;
    double now() const override;
    void waitUntil(double t) override;
    /// The simulated servos answer only at the rate their register 6 selects (1 Mbaud).
    Status setBaud(int baud) override;
    int baud() const override { return m_hand.lineBaud(); }
    QString description() const override;

    /// The hand itself: ground truth and fault injection. Same thread as the transport.
    sim::SimulatedHand *simulator() { return &m_hand; }
    /// The hand's flex sensors, with times on this transport's clock.
    FlexSource &flexSource() { return m_flex; }
    /// Flex samples produced up to now (drained).
    std::vector<FlexSample> takeFlexSamples();

    /// Host-side cost added to every write and read call, s (USB + syscalls); 0 by default.
    void setHostOverhead(double seconds) { m_overhead = seconds; }

private:
    class Flex : public FlexSource
    {
    public:
        explicit Flex(SimTransport &transport) : m_transport(transport) {}
        std::vector<FlexSample> takeFlexSamples() override { return m_transport.takeFlexSamples(); }

    private:
        SimTransport &m_transport;
    };

    void advance(double t);

    sim::SimulatedHand m_hand;
    Clock m_clock;
    Flex m_flex{*this};
    bool m_open = false;
    double m_time = 0;
    double m_overhead = 0;
    QElapsedTimer m_wall;
};

} // namespace dextra
