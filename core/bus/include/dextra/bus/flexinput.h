// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
#include "dextra/bus/transport.h"
#include "dextra/common/result.h"

#include <QByteArray>

#include <cstdint>
#include <memory>
#include <vector>

namespace dextra {

/**
 * How to read a flex sensor that streams text lines over a serial port, e.g. an Arduino
 * printing `micros(),analogRead()` or dextra-sim's `micros,mv1,mv2`. Fields are separated by
 * commas, semicolons, tabs or spaces.
 */
struct FlexLineFormat
{
    int timeColumn = 0;           ///< −1: no device time, stamp lines on arrival
    double timeScale = 1e-6;      ///< device time unit in seconds (micros(): 1e-6)
    int valueColumns[2] = {1, -1}; ///< up to two sensors; −1 = unused
    double valueScale = 1.0;      ///< to mV (Arduino 10-bit at 5 V: 5000/1023)
    double valueOffset = 0.0;     ///< mV added after scaling
};

/// Parses one line; nullopt when it does not fit the format (counted by the caller).
struct FlexLine
{
    bool hasTime = false;
    double deviceTime = 0; ///< s
    double mv[2] = {0, 0};
};
std::optional<FlexLine> parseFlexLine(const QByteArray &line, const FlexLineFormat &format);

/**
 * Reads flex lines from a Transport without ever blocking (read(0)), splits them, parses
 * them and maps the device's clock to the bus clock: host = device + offset, with offset the
 * smallest (arrival − device time) seen, which removes the USB delivery jitter; a 32-bit
 * micros() wrap is unwrapped. Samples come out in time order.
 */
class FlexSerialInput : public FlexSource
{
public:
    FlexSerialInput(std::unique_ptr<Transport> transport, FlexLineFormat format);

    Status open();
    /// Samples that have arrived, with times on `clock` (the bus transport's clock) or, if
    /// null, on this port's own clock.
    std::vector<FlexSample> poll(const Transport *clock = nullptr);
    /// The clock takeFlexSamples() puts the times on (the bus transport's); null: the port's own.
    void setClock(const Transport *clock) { m_clock = clock; }
    std::vector<FlexSample> takeFlexSamples() override { return poll(m_clock); }

    std::uint64_t lines() const { return m_lines; }
    std::uint64_t badLines() const { return m_badLines; }
    /// The last line that did not fit the format (trimmed, at most 80 bytes), for messages.
    QByteArray lastBadLine() const { return m_lastBadLine; }
    Transport &transport() { return *m_transport; }

private:
    std::unique_ptr<Transport> m_transport;
    const Transport *m_clock = nullptr;
    FlexLineFormat m_format;
    QByteArray m_partial;
    std::uint64_t m_lines = 0;
    std::uint64_t m_badLines = 0;
    QByteArray m_lastBadLine;
    bool m_haveOffset = false;
    double m_offset = 0;
    double m_lastDevice = -1;
    double m_wrap = 0;
    double m_clockShift = 0; ///< clock − own clock
};

} // namespace dextra
