// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace dextra {

/// One flex-sensor reading: its time on the bus's clock and up to two sensors' millivolts.
struct FlexSample
{
    double time = 0; ///< s, on the bus transport's clock
    double mv[2] = {0, 0};
};

/**
 * Where a recording's flex-sensor samples come from, beside the servo bus: a sensor streaming
 * lines on a serial port of its own (FlexSerialInput), or the simulated hand's sensors. Used
 * from the bus thread only, like the transport whose clock the times are on.
 */
class FlexSource
{
public:
    virtual ~FlexSource() = default;
    /// The samples that arrived since the last call, in time order.
    virtual std::vector<FlexSample> takeFlexSamples() = 0;
};

} // namespace dextra
