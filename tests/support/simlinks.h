// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
#include "dextra/bus/busworker.h"
#include "dextra/bus/link.h"
#include "dextra/sim/link.h"

#include <atomic>
#include <functional>
#include <utility>
#include <vector>

namespace dextra::test {

/**
 * The links a test's bus thread opens: "sim" is the real-time simulated hand (as in the
 * program), and the last one made stays reachable here, so the test can inject faults and
 * read the ground truth. hand() is for the bus thread only (a job or a blocking call there).
 */
class SimLinks
{
public:
    LinkFactory factory()
    {
        return [this](const QString &port, int baud) {
            if (!m_plugged)
                return BusLink{std::make_unique<Unplugged>(), nullptr};
            sim::MadeLink link = sim::makeLink(port, baud, SimTransport::Clock::RealTime);
            m_hand = link.simulator;
            return BusLink{std::move(link.transport), link.flex};
        };
    }
    sim::SimulatedHand *hand() const { return m_hand; }
    /// false: every link made from now on fails to open, as a port whose cable is out.
    void setPlugged(bool plugged) { m_plugged = plugged; }

private:
    /// A port with nothing behind it.
    class Unplugged : public Transport
    {
    public:
        Status open() override { return Error{QStringLiteral("sim: unplugged")}; }
        void close() override {}
        bool isOpen() const override { return false; }
        Status write(const QByteArray &) override { return Error{QStringLiteral("sim: unplugged")}; }
        Result<QByteArray> read(double) override { return Error{QStringLiteral("sim: unplugged")}; }
        double now() const override { return 0; }
        void waitUntil(double) override {}
        QString description() const override { return QStringLiteral("unplugged"); }
    };

    std::atomic<sim::SimulatedHand *> m_hand{nullptr};
    std::atomic<bool> m_plugged{true};
};

/// Runs `f` on the bus thread of `hand` and waits for it (at most `seconds`).
template<class Connection, class F>
bool onBusThread(Connection &hand, F f, double seconds = 30)
{
    return hand.call(BusPriority::Safety, [f](BusSession &) { f(); }, seconds);
}

/// A flex source a test writes as a function.
class FunctionFlexSource : public FlexSource
{
public:
    explicit FunctionFlexSource(std::function<std::vector<FlexSample>()> take) : m_take(std::move(take)) {}
    std::vector<FlexSample> takeFlexSamples() override { return m_take(); }

private:
    std::function<std::vector<FlexSample>()> m_take;
};

} // namespace dextra::test
