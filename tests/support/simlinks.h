// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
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
            sim::MadeLink link = sim::makeLink(port, baud, SimTransport::Clock::RealTime);
            m_hand = link.simulator;
            return BusLink{std::move(link.transport), link.flex};
        };
    }
    sim::SimulatedHand *hand() const { return m_hand; }

private:
    std::atomic<sim::SimulatedHand *> m_hand{nullptr};
};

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
